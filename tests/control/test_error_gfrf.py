"""Error GFRFs (4.21)-(4.24): F1 vanishes at the internal model's frequencies, and the predicted
error harmonics (4.16) match the simulated smooth-orifice closed loop."""

import numpy as np
import pytest

from camless.control import cases
from camless.control.closed_loop import simulate
from camless.control.error_gfrf import ErrorGFRF, predicted_error_spectrum
from camless.spectral import harmonics
from camless.volterra.taylor import polynomial_system


@pytest.fixture(scope="module")
def poly(actuator):
    return polynomial_system(actuator, 3)


def test_f1_is_the_sensitivity(designs, actuator, poly):
    c = designs["low_order"]
    Pp = cases.plant_linear(actuator, c.dt_s)
    eg = ErrorGFRF(c, c.omega_grid[0], poly, *Pp)
    assert np.max(np.abs(eg.F1(np.array([0.0, 10.0, -10.0])))) < 1e-12
    f = np.array([3.0, 17.0, 45.0])
    wdt = 2 * np.pi * f * c.dt_s
    C = c.frequency_response(c.omega_grid[0], f) * (1 - np.exp(-1j * wdt)) / (1j * wdt)
    H1 = np.array([eg._h(x) for x in f])
    np.testing.assert_allclose(eg.F1(f), 1 / (1 + C * H1), rtol=1e-9)
    np.testing.assert_allclose(eg.U1(f), C / (1 + C * H1), rtol=1e-9)


def test_predicted_error_harmonics_match_simulation(designs, actuator, poly, settings):
    c = designs["low_order"]
    ref = cases.reference(settings, "stationary")
    Pp = cases.plant_linear(actuator, c.dt_s)
    eg = ErrorGFRF(c, c.omega_grid[0], poly, *Pp)
    A = {-1: np.exp(-1j * ref.phase_rad), 0: 0.0, 1: np.exp(1j * ref.phase_rad)}
    E = predicted_error_spectrum(eg, 10.0, A, 3, 3).sum(axis=0)
    r = simulate(actuator, c, ref, n_sub=2, duration_s=2.0)
    sel = r.t >= 1.0
    X = harmonics(r.e[sel] * 1e3, c.dt_s, 10.0, 3, t0_s=r.t[sel][0])
    assert abs(X[2]) > 1e-2
    # magnitudes to 5 %, complex values to 10 % (a few degrees of phase): orders >= 4 and the
    # ZOH's images at w +- 2 pi k / dt are left out of the prediction
    np.testing.assert_allclose(np.abs(E[2:]), np.abs(X[2:]), rtol=0.05)
    assert np.all(np.abs(E[2:] - X[2:]) < 0.1 * np.abs(X[2:]))
    assert abs(X[1]) < 1e-9 and abs(E[1]) < 1e-12
    # the high-order IM removes harmonics 2 and 3 in both
    hi = designs["high_order"]
    eh = ErrorGFRF(hi, hi.omega_grid[0], poly, *Pp)
    Eh = predicted_error_spectrum(eh, 10.0, A, 3, 3).sum(axis=0)
    assert np.max(np.abs(Eh)) < 1e-12
