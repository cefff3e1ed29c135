"""Tail ratio (one definition), the a-posteriori truncation-error estimate and the per-tone
order, against hand computations and against the simulation of the plant the series expands."""

import numpy as np
import pytest

from camless.actuator.simulate import sine_sweep
from camless.volterra.compare import estimate_exceedance
from camless.volterra.spectra import adaptive_spectra, tail_ratio, truncation_error_estimate
from camless.volterra.taylor import polynomial_system


def test_tail_ratio_is_the_larger_same_parity_ratio_of_root_sum_squares():
    """max(||Y_{N+1}|| / ||Y_{N-1}||, ||Y_{N+2}|| / ||Y_N||) -- not the ratio of the joint
    root-sum-square of orders N+1, N+2 over that of orders N-1, N (which differs here)."""
    Y = np.zeros((6, 7), complex)
    Y[2, [1, 3]] = [3.0, 4.0]  # ||Y_3|| = 5
    Y[3, [0, 2]] = [1.0, 0.0]  # ||Y_4|| = 1
    Y[4, 1] = 2.0  # ||Y_5|| = 2
    Y[5, 0] = 0.6j  # ||Y_6|| = 0.6
    assert tail_ratio(Y, 4) == pytest.approx(max(2 / 5, 0.6 / 1))
    joint = np.hypot(2, 0.6) / np.hypot(5, 1)
    assert abs(tail_ratio(Y, 4) - joint) > 0.15  # 0.60 against 0.41
    assert tail_ratio(Y, 1) == np.inf  # ||Y_3|| / ||Y_1|| with Y_1 = 0: x/0
    with pytest.raises(ValueError, match="needs orders up to"):
        tail_ratio(Y, 5)


def test_error_estimate_is_exact_for_a_geometric_tail():
    """Harmonic 1 with terms 1, r, r^2, ... at orders 1, 3, 5, ...: E_N = r^k / (1 - r)."""
    r = 0.3
    Y = np.zeros((12, 3), complex)
    Y[0::2, 1] = r ** np.arange(6)
    Y[1::2, 0] = 0.5 * r ** np.arange(6)  # harmonic 0 from orders 2, 4, ...
    E = truncation_error_estimate(Y, 4, 2)
    assert E[1] == pytest.approx(r**2 / (1 - r))  # orders 5, 7, ... omitted
    assert E[0] == pytest.approx(0.5 * r**2 / (1 - r))  # orders 6, 8, ...
    assert E[2] == 0.0  # harmonic 2 never excited here: 0/0
    Y[6, 1] = 2.0  # order 7 larger than order 5: not shrinking
    assert truncation_error_estimate(Y, 4, 2)[1] == np.inf


@pytest.fixture(scope="module")
def poly20(actuator):
    return polynomial_system(actuator, order=20)


@pytest.fixture(scope="module")
def thesis_amplitude(actuator, poly20):
    f = np.arange(1.0, 101.0, 3.0)
    spec = adaptive_spectra(poly20, f, [1.25e-3, 1.75e-3], harmonics=4, min_order=4,
                            max_order=16, target=0.05, max_tail_ratio=0.7)
    sim = sine_sweep(actuator, f, [1.25e-3, 1.75e-3])
    return f, spec, sim


def test_estimate_bounds_the_simulated_error(thesis_amplitude):
    """On the sweep's tones the simulated error of the chosen-order spectra stays within the
    estimate (plus the simulation's own accuracy, 1e-6 of Y1): at 1.25 mm to 2 % (measured
    1.013 at most; 98 % of the tones strictly inside), at 1.75 mm to 15 % (measured 1.10)."""
    f, spec, sim = thesis_amplitude
    both = spec.reported & sim.valid
    q = estimate_exceedance(spec.Y, spec.error_estimate, sim.Y, both)
    assert both[0].all() and both[1].sum() >= 20
    assert np.nanmax(q[0]) < 1.02, np.nanmax(q[0], axis=0)
    assert np.nanmean(q[0] <= 1.0) > 0.95
    assert np.nanmax(q[1]) < 1.15, np.nanmax(q[1], axis=0)


def test_chosen_orders_put_y2_to_y4_within_5_percent_at_1_25_mm(thesis_amplitude):
    f, spec, sim = thesis_amplitude
    rel = np.abs(spec.Y[0] - sim.Y[0, :, :5]) / np.abs(sim.Y[0, :, :5])
    assert spec.reported[0].all()
    assert rel[:, 2:5].max() < 0.05, rel[:, 2:5].max(axis=0)
    # the order-4 series of the thesis is far off near resonance: the orders are needed
    Y4 = spec.Y_by_order[:4, 0].sum(axis=0)
    rel4 = np.abs(Y4 - sim.Y[0, :, :5]) / np.abs(sim.Y[0, :, :5])
    assert rel4[:, 4].max() > 0.3
    # the smallest order that meets the target: one order less does not (by the estimate)
    with np.errstate(divide="ignore", invalid="ignore"):
        worst = (spec.error_by_order / np.abs(np.cumsum(spec.Y_by_order, axis=0)[:16])).max(-1)
    for i in np.flatnonzero(spec.meets_target[0].all(axis=-1) & (spec.order[0] > 4)):
        N = spec.order[0, i]
        assert worst[N - 2, 0, i] > 0.05 or not spec.converges_by_order[N - 2, 0, i]
    # harmonics the estimate cannot bring within the target are flagged, never hidden
    hollow = ~spec.meets_target[0]
    assert np.all(spec.error_estimate[0][hollow] > 0.05 * np.abs(spec.Y[0][hollow]))


def test_withheld_tones_at_1_75_mm_are_those_the_simulation_cannot_hold(thesis_amplitude):
    f, spec, sim = thesis_amplitude
    assert not np.any(spec.reported[1] & ~sim.valid[1]), f[spec.reported[1] & ~sim.valid[1]]
    assert np.all(np.isnan(spec.Y[1][~spec.reported[1]]))
    assert any("withheld" in line for line in spec.problems())


def test_adaptive_spectra_rejects_a_short_expansion(poly6):
    with pytest.raises(ValueError, match="max_order \\+ 4"):
        adaptive_spectra(poly6, [10.0], [1e-3], harmonics=4, min_order=4, max_order=4,
                         target=0.05)
