"""Band radiance (2.29) against direct quadrature; the in-situ Planck function (2.32)."""

import numpy as np
import pytest
from scipy.integrate import quad

from camless.imaging.planck import (
    C2_M_K,
    Band,
    InSituPlanck,
    band_radiance,
    blackbody_emittance,
    fit_in_situ_planck,
)


def test_band_radiance_matches_adaptive_quadrature():
    band = Band(3.0, 5.0, "photon")
    for T in (300.0, 400.0, 700.0, 1500.0):
        ref = quad(lambda lam, T=T: lam / 5e-6 * blackbody_emittance(lam, T), 3e-6, 5e-6,
                   epsabs=0, epsrel=1e-12)[0]
        assert band_radiance(T, band) == pytest.approx(ref, rel=1e-10)


def test_total_emittance_is_stefan_boltzmann():
    band = Band(0.2, 200.0, "thermal", n_quad=400)
    sigma = 5.670374419e-8
    assert band_radiance(1000.0, band) == pytest.approx(sigma * 1000.0**4, rel=1e-3)


def test_in_situ_planck_recovers_monochromatic_planck():
    lam = 4e-6
    true = InSituPlanck(C2_M_K / lam, 1234.0, 1.0)
    T = np.array([400.0, 700.0])
    fit = fit_in_situ_planck(true.intensity(T), T)
    assert fit.A1_K == pytest.approx(C2_M_K / lam, rel=1e-8)
    assert fit.A2 == pytest.approx(1234.0, rel=1e-8)
    Tq = np.array([320.0, 550.0, 900.0])
    assert fit.temperature(true.intensity(Tq)) == pytest.approx(Tq, rel=1e-8)


def test_in_situ_planck_on_band_radiance_is_close_between_its_samples():
    band = Band(3.0, 5.0)
    T = np.array([400.0, 700.0])
    fit = fit_in_situ_planck(band_radiance(T, band), T)
    assert fit.temperature(band_radiance(550.0, band)) == pytest.approx(550.0, abs=5.0)


def test_in_situ_planck_needs_enough_temperatures():
    with pytest.raises(ValueError, match="2 distinct temperatures"):
        fit_in_situ_planck([1.0, 1.1], [400.0, 400.0])
    with pytest.raises(ValueError, match="3 distinct"):
        fit_in_situ_planck([1.0, 2.0], [400.0, 500.0], A3=None)
    with pytest.raises(ValueError, match="positive"):
        fit_in_situ_planck([0.0, 2.0], [400.0, 500.0])
