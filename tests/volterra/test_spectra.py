"""Harmonic output spectra (3.10)-(3.11): conventions, divergence, convergence vs simulation."""

import math

import numpy as np
import pytest

from camless.actuator.nonlinear import NonlinearActuator
from camless.actuator.simulate import SweepSettings, sine_sweep
from camless.volterra.carleman import carleman
from camless.volterra.compare import amplitude_convergence
from camless.volterra.gfrf import gfrf, gfrf_carleman
from camless.volterra.spectra import SeriesDivergenceError, describe_tone, harmonic_spectra
from camless.volterra.taylor import polynomial_system


def test_first_order_spectrum_is_h1_times_input_phasor(poly4):
    f = np.array([5.0, 25.0])
    s = harmonic_spectra(poly4, f, [1e-4], order=1)
    H1 = gfrf(poly4, f[:, None])
    np.testing.assert_allclose(s.Y[0, :, 1], H1 * (-1j * 1e-4), rtol=1e-14)
    assert np.all(s.Y[0, :, 0] == 0)


def test_order_n_terms_scale_with_amplitude_to_the_n(poly4):
    s = harmonic_spectra(poly4, [25.0], [1e-4, 2e-4])
    for n in range(1, 5):
        np.testing.assert_allclose(s.Y_by_order[n - 1, 1], 2**n * s.Y_by_order[n - 1, 0],
                                   rtol=1e-12, atol=1e-30)


def test_3_10_with_the_literal_carleman_kernel(poly4):
    poly3 = poly4.truncated(3)
    car = carleman(poly3)
    a = harmonic_spectra(poly3, [25.0], [1.25e-3])
    b = harmonic_spectra(poly3, [25.0], [1.25e-3], kernel=lambda t: gfrf_carleman(car, t))
    np.testing.assert_allclose(a.Y, b.Y, rtol=1e-9)


def test_divergent_series_is_flagged_not_summed(actuator):
    sharp_k = NonlinearActuator(actuator.params, actuator.loop, k_tanh=4000.0)
    poly = polynomial_system(sharp_k, 4)
    s = harmonic_spectra(poly, [2.0, 25.0], [1.25e-3])
    assert s.converges[0, 0] and not s.converges[0, 1]
    assert np.all(np.isfinite(s.Y[0, 0])) and np.all(np.isnan(s.Y[0, 1]))
    assert "radius of convergence" in describe_tone(s, 0, 1)
    assert describe_tone(s, 0, 0) == "reported"
    with pytest.raises(SeriesDivergenceError, match="radius of convergence"):
        harmonic_spectra(poly, [25.0], [1.25e-3], on_divergence="raise")
    with pytest.raises(ValueError, match="truncation order"):
        harmonic_spectra(poly.truncated(2), [25.0], [1e-3], order=3)


def test_truncation_error_shrinks_with_the_predicted_power_of_amplitude(actuator, poly4):
    """At small amplitude, |Y_model,N(m) - Y_sim(m)| ~ A^p with p the first omitted order
    (the simulation is the independent side: RK4 on the nonlinear model, not the series)."""
    f = np.array([10.0, 25.0])
    amps = np.array([0.05, 0.1, 0.2]) * 1e-3
    sim = sine_sweep(actuator, f, amps, SweepSettings(min_rate_hz=40e3, steady_tol=1e-12))
    assert np.all(sim.status == 0)
    spec = harmonic_spectra(poly4, f, amps)
    conv = amplitude_convergence(spec.Y_by_order, sim.Y, amps)
    assert conv.expected[0].tolist() == [2, 3, 2, 3, 4] and conv.expected[3, 0] == 6
    assert conv.max_deviation < 0.1, conv.slope


def test_model_tracks_simulation_at_thesis_amplitude(actuator, poly4):
    f = np.arange(1.0, 101.0, 3.0)
    sim = sine_sweep(actuator, f, [1.25e-3])
    spec = harmonic_spectra(poly4, f, [1.25e-3])
    rel = np.abs(spec.Y[0, :, 1] - sim.Y[0, :, 1]) / np.abs(sim.Y[0, :, 1])
    assert np.median(rel) < 1e-3 and rel.max() < 5e-2  # measured: 3e-4 and 2.7e-2 (resonance)
    # and the order-4 model beats the linear one everywhere near resonance
    lin = np.abs(spec.truncated(1)[0, :, 1] - sim.Y[0, :, 1])
    near = (f > 15) & (f < 35)
    assert np.all(np.abs(spec.Y[0, near, 1] - sim.Y[0, near, 1]) < lin[near])
    assert math.isclose(spec.amplitude[0], 1.25e-3)


def test_tail_check_needs_two_more_orders(poly4):
    with pytest.raises(ValueError, match="minus 2 for the tail check"):
        harmonic_spectra(poly4, [25.0], [1e-3], order=3, tail_check=True)
    s = harmonic_spectra(poly4, [25.0], [1e-3], tail_check=True)
    assert s.order == 2 and np.isfinite(s.tail_ratio).all()


def test_tail_and_valid_region_checks_against_simulation(actuator, poly6):
    """At 1.75 mm, where the thesis's amplitude range ends: every tone the simulation finds
    outside the valid region is withheld, the predicted-trajectory check raises no false alarm,
    and every tone reported is accurate; at 0.50 mm everything is reported."""
    f = np.array([10.0, 12.0, 14.0, 18.0, 25.0, 29.0, 31.0, 33.0, 36.0, 44.0, 60.0])
    sim = sine_sweep(actuator, f, [1.75e-3])
    spec = harmonic_spectra(poly6, f, [1.75e-3], order=4, tail_check=True)
    sim_valid = sim.status[0] == 0
    rep = spec.reported[0]
    assert not np.any(rep & ~sim_valid), f[rep & ~sim_valid]
    assert not np.any(~spec.in_valid_region[0] & sim_valid), f[~spec.in_valid_region[0]]
    rel = np.abs(spec.Y[0, rep, 1] - sim.Y[0, rep, 1]) / np.abs(sim.Y[0, rep, 1])
    assert rel.max() < 0.025  # measured 0.022 at 44 Hz
    # tones the tail check alone withholds are the inaccurate ones
    tail_only = sim_valid & ~rep & spec.in_valid_region[0]
    assert tail_only.any()
    Y = spec.Y_by_order[:, 0].sum(axis=0)
    rel_tail = np.abs(Y[tail_only, 1] - sim.Y[0, tail_only, 1]) / np.abs(sim.Y[0, tail_only, 1])
    assert rel_tail.min() > rel.max()
    small = harmonic_spectra(poly6, f, [0.5e-3], order=4, tail_check=True)
    assert small.reported.all() and np.nanmax(small.tail_ratio) < 0.1


def test_vanishing_orders_do_not_hide_a_growing_tail():
    from camless.volterra.spectra import _ratio
    r = _ratio(np.array([0.0, 1.0, 0.2]), np.array([0.0, 0.0, 1.0]))
    assert r.tolist() == [0.0, np.inf, 0.2]
