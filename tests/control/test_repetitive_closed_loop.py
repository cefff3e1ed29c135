"""The robust RC (4.27) simulated on the nonlinear actuator: its ring-buffer kernel against the
dense state-space realization, the linear loop's decay and steady error against the closed-loop
eigenvalues and the sensitivity, and what the RC does on the stationary and nonstationary
references (sec. 4.3.2: "works very well even for stationary motion control of NTI systems";
a fixed period ``L`` cannot follow a sweeping one)."""

import numpy as np
import pytest
from scipy.sparse import csc_array
from scipy.sparse.linalg import eigs

from camless.control import cases
from camless.control.closed_loop import simulate, simulate_reference
from camless.control.design import closed_loop_matrix
from camless.control.exosystem import Reference


def test_rc_kernel_matches_dense_realization(actuator, designs, settings):
    """Ring buffer + binomial taps + M_c difference equation with RK4 at 20 kHz, against the
    1700-state realization ``matrices()`` with DOP853 (rtol 1e-11) per hold interval, smooth
    orifice, three periods (the delay line has fed back twice)."""
    rc = designs["repetitive"]
    ref = cases.reference(settings, "stationary")
    fast = simulate(actuator, rc, ref, n_sub=2, duration_s=0.3)
    slow = simulate_reference(actuator, rc, ref, 0.3)
    assert fast.status == 0
    # u stays zero until the delay line reaches M (L - delta samples; a few more while the
    # binomial tail taps 2^-2m underflow to 0), in both computations at the same sample
    first = int(np.argmax(slow.u != 0))
    assert rc.period_samples - rc.delta <= first < rc.period_samples
    assert int(np.argmax(fast.u != 0)) == first
    scale_y, scale_u = np.max(np.abs(slow.y)), np.max(np.abs(slow.u))
    assert scale_y > 3e-4 and scale_u > 3e-4   # the RC moves the piston most of its 1 mm
    assert np.max(np.abs(fast.y - slow.y)) < 1e-8 * scale_y
    assert np.max(np.abs(fast.u - slow.u)) < 1e-8 * scale_u
    # and it is learning: the third period's error is well below the first's (= r)
    L = rc.period_samples
    assert np.max(np.abs(fast.e[2 * L:])) < 0.3 * np.max(np.abs(fast.e[:L]))


def _period_dft(x, L, p):
    """Complex 10 Hz amplitude (one bin of the DFT) of period ``p`` of ``x``."""
    k = np.arange(L)
    return 2.0 / L * np.sum(x[p * L:(p + 1) * L] * np.exp(-2j * np.pi * k / L))


def test_rc_linear_decay_and_steady_error_match_eigenvalues(actuator, designs):
    """Smooth plant, 0.05 mm swing (linear): the 10 Hz error converges to its steady value with
    the per-period factor ``|lambda|^L`` of the closed-loop eigenvalue at 10 Hz (the eigenvalue
    of :func:`closed_loop_matrix`, the loop the RC kernel runs), and the steady 10 Hz error is
    the sensitivity ``|1 / (1 + C G)|`` at 10 Hz (nonzero: ``Q(10 Hz) < 1``)."""
    rc = designs["repetitive"]
    L, dt = rc.period_samples, rc.dt_s
    Phi, Gam, Cp = cases.plant_linear(actuator, dt)
    A = closed_loop_matrix(rc, None, Phi, Gam, Cp)
    z10 = np.exp(2j * np.pi * 10.0 * dt)
    lam = eigs(csc_array(A.astype(complex)), k=1, sigma=z10, return_eigenvectors=False)[0]
    assert abs(np.angle(lam) / (2 * np.pi * dt) - 10.0) < 0.01     # the ring mode at 10 Hz
    per_period = abs(lam) ** L
    assert 0.45 < per_period < 0.55                                 # about 1 - K_r = 0.5
    amp = 5e-5
    ref = Reference(2e-3, amp, 10.0, 0.0, 2.0, -np.pi / 2)
    res = simulate(actuator, rc, ref, n_sub=2)
    assert res.status == 0
    E = np.array([_period_dft(res.e, L, p) for p in range(20)])
    R = _period_dft(res.r, L, 19)
    ratios = np.abs(np.diff(E)[2:8]) / np.abs(np.diff(E)[1:7])
    np.testing.assert_allclose(ratios, per_period, rtol=5e-4)
    G = (Cp @ np.linalg.solve(z10 * np.eye(Phi.shape[0]) - Phi, Gam))[0, 0]
    S = 1.0 / (1.0 + rc.frequency_response([10.0])[0] * G)
    assert 0.005 < abs(S) < 0.05
    np.testing.assert_allclose(abs(E[-1] / R), abs(S), rtol=1e-3)


@pytest.fixture(scope="module")
def sharp_runs(actuator, designs, settings):
    """RC and the internal models on the sharp-orifice simulation plant (40 kHz RK4)."""
    plant = actuator.with_orifice("sharp")
    out = {}
    for case, T, after, names in (
            ("stationary", 2.5, 1.0, ("low_order", "high_order", "repetitive")),
            ("nonstationary", 6.0, 2.0, ("tv_low_order", "repetitive"))):
        ref = cases.reference(settings, case)
        for name in names:
            r = simulate(plant, designs[name], ref, n_sub=4, duration_s=T)
            assert r.status == 0, (case, name)
            out[case, name] = cases.metrics(r.t, r.e, r.u, after), r
    return out


def test_rc_reduces_the_stationary_error_on_the_sharp_plant(sharp_runs, designs, actuator):
    m_rc, run = sharp_runs["stationary", "repetitive"]
    m_low, _ = sharp_runs["stationary", "low_order"]
    m_high, _ = sharp_runs["stationary", "high_order"]
    L = designs["repetitive"].period_samples
    first = np.max(np.abs(run.e[:L]))          # first period: u = 0 for L - delta samples
    assert first > 0.9e-3
    # converged: max |e| after 1 s is a few per cent of the 1 mm swing (measured 0.022 mm) and
    # well below the low-order IM's (0.142 mm: reduction ~84 %); the high-order IM, with no Q
    # limiting its gain at 10 Hz, is better still (0.011 mm)
    assert m_rc.max_error_m < 0.04e-3
    assert m_rc.max_error_m < 0.25 * m_low.max_error_m
    assert m_high.max_error_m < m_rc.max_error_m
    # the floor is the 10 Hz sensitivity left by Q(10 Hz) < 1 (linear prediction, 0.0137 mm)
    Phi, Gam, Cp = cases.plant_linear(actuator, designs["repetitive"].dt_s)
    z10 = np.exp(2j * np.pi * 10.0 * designs["repetitive"].dt_s)
    G = (Cp @ np.linalg.solve(z10 * np.eye(Phi.shape[0]) - Phi, Gam))[0, 0]
    S = abs(1.0 / (1.0 + designs["repetitive"].frequency_response([10.0])[0] * G))
    assert m_rc.max_error_m > 0.9 * S * 1e-3


def test_rc_does_not_keep_the_nonstationary_error_down(sharp_runs):
    """5 -> 20 Hz at 1 Hz/s: the RC's period is the 10 Hz one; its error after 2 s exceeds the
    low-order time-varying IM's many times (measured 1.28 mm against 0.14 mm) and its own
    stationary error by two orders of magnitude."""
    m_rc, _ = sharp_runs["nonstationary", "repetitive"]
    m_tv, _ = sharp_runs["nonstationary", "tv_low_order"]
    m_st, _ = sharp_runs["stationary", "repetitive"]
    assert m_rc.max_error_m > 5 * m_tv.max_error_m
    assert m_rc.max_error_m > 20 * m_st.max_error_m
    assert m_rc.max_error_m > 0.5e-3


def test_rc_claims_from_the_runs(sharp_runs):
    """The claims stage's function on these runs: every RC claim holds, with the values above."""
    from camless.control.claims import rc_against_internal_models

    mx = {k: v[0].max_error_m for k, v in sharp_runs.items()}
    out = rc_against_internal_models(mx["stationary", "repetitive"], mx["stationary", "low_order"],
                                     mx["stationary", "high_order"],
                                     mx["nonstationary", "repetitive"],
                                     mx["nonstationary", "tv_low_order"])
    assert all(ok for _, ok in out.values())
    assert out["rc_stationary_reduces_error"][0] > 75.0           # measured ~84 %
    assert -10.0 < out["rc_stationary_like_high_order"][0] < 0.0  # RC ~8 points short
    assert out["rc_fails_nonstationary"][0] > 5.0                 # measured ~9x
    # the claim can fail: the RC's nonstationary error (1.28 mm) in place of its stationary one
    # does not beat the low-order IM
    worse = rc_against_internal_models(mx["nonstationary", "repetitive"],
                                       mx["stationary", "low_order"],
                                       mx["stationary", "high_order"], 1.0, 1.0)
    assert not worse["rc_stationary_reduces_error"][1]


def test_rc_round_trip_through_the_design_artifact(designs, tmp_path):
    """control_run_rc rebuilds the RC from design_repetitive.h5: the same controller."""
    from camless.artifacts import read_artifact, write_artifact
    from camless.control.repetitive import repetitive_data, repetitive_from_artifact

    rc = designs["repetitive"]
    path = tmp_path / "design_repetitive.h5"
    write_artifact(path, stage="control_designs", params={}, code_sha256="0",
                   data=repetitive_data(rc))
    back = repetitive_from_artifact(read_artifact(path, stage="control_designs"))
    f = np.linspace(0.05, 200.0, 57)
    np.testing.assert_array_equal(back.frequency_response(f), rc.frequency_response(f))
    for a, b in zip(back.matrices(), rc.matrices(), strict=True):
        np.testing.assert_array_equal(a, b)


def test_rc_leaving_the_valid_region_is_reported(actuator, designs):
    """A 3 mm swing about x_peq = 2 mm: once the RC has learnt enough to drive the piston below
    its seat the run stops with the code (never NaNs carried on)."""
    from camless.actuator.nonlinear import VIOLATIONS

    rc = designs["repetitive"]
    ref = Reference(2e-3, 3e-3, 10.0, 0.0, 1.0, -np.pi / 2)
    r = simulate(actuator, rc, ref, n_sub=2)
    assert r.status in VIOLATIONS and r.status != 0
    assert rc.period_samples - rc.delta < r.n_valid < r.t.size
    assert np.all(np.isfinite(r.y[:r.n_valid])) and np.all(np.isnan(r.y[r.n_valid:]))
