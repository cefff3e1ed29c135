"""Claim functions and the model-vs-simulation error table on arrays with known answers."""

import numpy as np
import pytest
from scipy.optimize import minimize

from camless.volterra.claims import (
    correspondence_claims,
    fundamental_amplitude_claims,
    h2_peak_claims,
    h3_peak_claims,
    harmonic_peak_claims,
)
from camless.volterra.compare import harmonic_errors
from camless.volterra.gfrf import gfrf


def test_h2_peak_claims_locate_the_maximum():
    g = np.linspace(-50, 50, 101)
    F1, F2 = np.meshgrid(g, g, indexing="ij")
    h2 = np.exp(-((F1 - 20) ** 2 + (F2 + 21) ** 2) / 10)
    assert h2_peak_claims(g, g, h2) == {"h2_peak_abs_f1": 20.0, "h2_peak_f1_plus_f2": -1.0}


def test_h2_of_the_actuator_peaks_on_the_anti_diagonal(poly4):
    """The grid peak of the claim agrees with a continuous maximization of |H2| started
    elsewhere: (-29.5, 29.5) Hz, i.e. 4.5 Hz above the resonance of |H1| -- the thesis's
    "near (25, -25) Hz" is therefore not reproduced (claims table), which this test records."""
    g = np.linspace(-60, 60, 121)
    F1, F2 = np.meshgrid(g, g, indexing="ij")
    c = h2_peak_claims(g, g, gfrf(poly4, np.stack([F1, F2], axis=-1)))
    best = minimize(lambda x: -abs(gfrf(poly4, np.asarray(x))), [-24.0, 24.0],
                    method="Nelder-Mead", options={"xatol": 1e-6, "fatol": 1e-14})
    assert best.success
    assert abs(best.x[0] + best.x[1]) < 1e-3 and abs(abs(best.x[0]) - 29.49) < 0.02
    assert abs(c["h2_peak_f1_plus_f2"]) <= 1.0
    assert abs(c["h2_peak_abs_f1"] - abs(best.x[0])) <= 1.0


def test_h3_peak_and_correspondence_claims():
    g = np.linspace(-50, 50, 101)
    F1, F2 = np.meshgrid(g, g, indexing="ij")
    h3 = np.exp(-((F1 + 25) ** 2 + (F2 - 24) ** 2) / 10)
    assert h3_peak_claims(g, g, h3) == {"h3_peak_abs_f1": 25.0, "h3_peak_f1_plus_f2": -1.0}
    rel = {"tanh": np.array([[1.0, 0.2, 1.0], [0.05, 0.01, 0.3]])}
    c = correspondence_claims(rel, order=2, nonlinear=(0, 2))
    assert c["spectra_match_tanh_orifice_y1"] == 0.01
    assert c["spectra_match_tanh_orifice_harmonics"] == 0.3
    assert np.isnan(c["spectra_match_sharp_orifice_y1"])


def test_harmonic_peaks_skip_invalid_tones():
    f = np.arange(1.0, 6.0)
    Y = np.ones((5, 3)) + 0j
    Y[2, 0] = 10.0  # peak of Y0 at 3 Hz, but that tone is invalid
    Y[4, 0] = 5.0
    Y[1, 2] = 7.0
    valid = np.array([True, True, False, True, True])
    assert harmonic_peak_claims(f, Y, valid, harmonics=(0, 2)) == {
        "y0_peak_frequency": 5.0, "y2_peak_frequency": 2.0}


def test_fundamental_claim_uses_only_valid_amplitudes():
    f = np.array([10.0, 25.0, 40.0])
    amps = np.array([0.5, 1.25, 1.75]) * 1e-3
    Y = np.zeros((3, 3, 2), complex)
    Y[:, 1, 1] = amps * np.array([1.4, 1.3, 1.5])  # would rise at 1.75 mm ...
    valid = np.ones((3, 3), bool)
    value, used, norm = fundamental_amplitude_claims(f, amps, Y, valid, 24.99)
    assert value == 0.0 and used.all()
    valid[2, 1] = False  # ... but that tone is invalid: compared on the first two only
    value, used, norm = fundamental_amplitude_claims(f, amps, Y, valid, 24.99)
    assert value == 1.0 and used.tolist() == [True, True, False] and np.isnan(norm[2])
    valid[1, 1] = False
    assert np.isnan(fundamental_amplitude_claims(f, amps, Y, valid, 24.99)[0])
    with pytest.raises(ValueError, match="increase"):
        fundamental_amplitude_claims(f, amps[::-1], Y, valid, 25.0)


def test_harmonic_errors_per_order():
    F = 4
    Yn = np.zeros((2, F, 3), complex)
    Yn[0, :, 1] = 1.0          # order 1: fundamental
    Yn[1, :, 0] = 0.1          # order 2: DC and second harmonic
    Yn[1, :, 2] = 0.05
    sim = np.zeros((F, 4), complex)
    sim[:, 1] = 1.01
    sim[:, 0] = 0.1
    sim[:, 2] = 0.05
    ok = np.array([True, True, True, False])
    err = harmonic_errors(Yn, sim, ok, np.ones(F, bool))
    np.testing.assert_allclose(err.relative_median[0], [1.0, 0.01 / 1.01, 1.0])
    np.testing.assert_allclose(err.relative_median[1], [0.0, 0.01 / 1.01, 0.0], atol=1e-15)
    np.testing.assert_allclose(err.fundamental_max[0], [0.1 / 1.01, 0.01 / 1.01, 0.05 / 1.01])
    assert err.n_frequencies[0, 0] == 3
    with pytest.raises(ValueError, match="no frequency"):
        harmonic_errors(Yn, sim, np.zeros(F, bool), ok)
