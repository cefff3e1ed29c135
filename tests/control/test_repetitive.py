"""Robust RC (4.27): zero-phase ZPETC, peaks at the harmonics, small-gain stability, its
state-space realization and the sampled-data loop's eigenvalues."""

import numpy as np
import pytest

from camless.control.cases import plant_linear
from camless.control.claims import harmonic_peaks
from camless.control.design import closed_loop_eigenvalues


def test_zpetc_is_zero_phase_and_rc_peaks_at_harmonics(designs):
    rc = designs["repetitive"]
    assert rc.period_samples == 1000
    f = np.linspace(0.01, 60.0, 6000)
    mg = rc.mg(f)
    np.testing.assert_allclose(np.imag(rc.m(f) * rc.plant(f)), 0.0, atol=1e-9)
    assert np.all(mg <= 1 + 1e-12) and abs(rc.mg([0.0])[0] - 1) < 1e-12
    peaks = harmonic_peaks(f, np.abs(rc.frequency_response(f)), 10.0, 5, 2.5)
    assert peaks.all()
    # the low-order IMP peaks only at 0 and 10 Hz
    low = designs["low_order"]
    p2 = harmonic_peaks(f, np.abs(low.frequency_response(low.omega_grid[0], f)), 10.0, 5, 2.5)
    assert p2[:2].all() and not p2[2:].any()
    assert rc.small_gain_index(f, rc.plant(f)) < 1


def _ss_response(A, B, C, D, z):
    """``C (zI - A)^-1 B + D`` of a SISO realization, one frequency at a time (n ~ 1700)."""
    eye = np.eye(A.shape[0])
    return np.array([(C @ np.linalg.solve(zk * eye - A, B))[0, 0] + D[0, 0] for zk in z])


def test_state_space_realization_matches_transfer_function(designs):
    """The RC's state-space realization (shift register, FIR Q, M_c from poles/zeros and the
    first Markov parameter) against (4.27) evaluated as a product of frequency responses."""
    rc = designs["repetitive"]
    A, B, C, D = rc.matrices()
    assert A.shape[0] == rc.period_samples + rc.q_order + rc.Phi.shape[0] + rc.zeros_reflected.size
    # near and between harmonics, the Q cutoff and far above it (where |C| underflows)
    f = np.concatenate([np.linspace(0.05, 300.0, 23), [5.0, 10.0, 20.003, 1000.0, 4000.0]])
    h_ss = _ss_response(A, B, C, D, np.exp(2j * np.pi * f * rc.dt_s))
    h_tf = rc.frequency_response(f)
    big = np.abs(h_tf) > 1e-6 * np.max(np.abs(h_tf))
    assert big.sum() >= 20
    np.testing.assert_allclose(h_ss[big], h_tf[big], rtol=1e-8)
    np.testing.assert_allclose(h_ss[~big], h_tf[~big], rtol=0, atol=1e-8 * np.max(np.abs(h_tf)))


@pytest.mark.slow
def test_sampled_data_eigenvalues_agree_with_small_gain(designs, actuator):
    """Closed loop of the RC realization with the plant's own ZOH linearization (as stored by
    control_designs): stable, and its slowest eigenvalue is the delay loop's, contracting per
    period by the small-gain index max |Q (1 - K_r M G)| (the low harmonics set both)."""
    rc = designs["repetitive"]
    Phi, Gam, C = plant_linear(actuator, rc.dt_s)
    ev = closed_loop_eigenvalues(rc, None, Phi, Gam, C)
    A = rc.matrices()[0]
    assert ev.size == A.shape[0] + Phi.shape[0]
    rho = np.max(np.abs(ev))
    f = np.linspace(0.01, 0.5 / rc.dt_s - 1.0, 20000)
    z = np.exp(2j * np.pi * f * rc.dt_s)
    X = np.linalg.solve(z[:, None, None] * np.eye(5) - Phi, np.broadcast_to(Gam, (z.size, 5, 1)))
    sgi = rc.small_gain_index(f, (C @ X)[:, 0, 0])
    assert sgi < 1 and rho < 1
    assert np.max(np.abs(np.linalg.eigvals(Phi))) < rho  # the delay loop is the slowest mode
    assert abs(rho ** rc.period_samples - sgi) < 0.01
