"""The compiled sampled-data loop against a tight-tolerance reference integrator, and the
high-order internal model beating the low-order one on the nonlinear plant."""

import dataclasses
import re

import numpy as np
import pytest

from camless.control import cases
from camless.control.closed_loop import Sensor, simulate, simulate_reference
from camless.control.exosystem import Reference


@pytest.mark.parametrize("name", ["high_order", "tv_high_order"])
def test_compiled_loop_matches_reference_integrator(actuator, designs, settings, name):
    """RK4 at 20 kHz with the ZOH against DOP853 (rtol 1e-11) per hold interval."""
    case = "stationary" if name == "high_order" else "nonstationary"
    ref = cases.reference(settings, case)
    c = designs[name]
    fast = simulate(actuator, c, ref, n_sub=2, duration_s=0.12)
    slow = simulate_reference(actuator, c, ref, 0.12)
    assert fast.status == 0
    scale = np.max(np.abs(slow.y))
    assert scale > 3e-4                      # the piston has moved a good part of its swing
    assert np.max(np.abs(fast.y - slow.y)) < 1e-8 * scale
    assert np.max(np.abs(fast.u - slow.u)) < 1e-8 * np.max(np.abs(slow.u))


def test_sharp_orifice_is_the_more_nonlinear_plant(actuator, designs, settings):
    ref = cases.reference(settings, "stationary")
    a = simulate(actuator, designs["low_order"], ref, n_sub=2, duration_s=1.0)
    b = simulate(actuator.with_orifice("sharp"), designs["low_order"], ref, n_sub=4,
                 duration_s=1.0)
    assert a.status == b.status == 0
    late = a.t >= 0.5
    # both track the 1 mm reference to within 20 %; the kink of (3.26) leaves larger harmonics
    # than the smooth (3.30) with k = 1000 1/m (k x_s ~ 0.15 here: nearly linear)
    assert np.max(np.abs(b.e[late])) < 0.2 * np.max(np.abs(b.r))
    assert np.max(np.abs(b.e[late])) > 2 * np.max(np.abs(a.e[late]))


@pytest.mark.parametrize("case", ["stationary", "nonstationary"])
def test_high_order_beats_low_order_on_the_nonlinear_plant(actuator, designs, settings, case):
    lo, hi = cases.STATIONARY if case == "stationary" else cases.TIME_VARYING
    ref = cases.reference(settings, case)
    T = 2.5 if case == "stationary" else 6.0
    after = 1.0 if case == "stationary" else 2.0
    m = {}
    plant = actuator.with_orifice("sharp")
    for name in (lo, hi):
        r = simulate(plant, designs[name], ref, n_sub=4, duration_s=T)
        assert r.status == 0
        m[name] = cases.metrics(r.t, r.e, r.u, after)
    assert m[hi].max_error_m < 0.9 * m[lo].max_error_m
    assert m[hi].rms_error_m < m[lo].rms_error_m
    # errors are a small fraction of the 1 mm reference
    assert m[lo].max_error_m < 0.25 * ref.amplitude_m


def test_leaving_the_valid_region_is_reported(actuator, designs):
    """A 3 mm swing about x_peq = 2 mm drives the piston below its seat: status 3, not NaNs."""
    ref = Reference(2e-3, 3e-3, 10.0, 0.0, 1.0, -np.pi / 2)
    r = simulate(actuator, designs["low_order"], ref, n_sub=2)
    assert r.status != 0 and r.n_valid < r.t.size


def test_sensor_quantization_and_noise(actuator, designs, settings):
    ref = cases.reference(settings, "stationary")
    s = Sensor(noise_std_m=1e-6, bits=16, low_m=-2e-3, high_m=4e-3, seed=3)
    r = simulate(actuator, designs["low_order"], ref, n_sub=2, duration_s=0.2, sensor=s)
    step = 6e-3 / (2**16 - 1)
    q = (r.y_measured + 2e-3) / step
    np.testing.assert_allclose(q, np.round(q), atol=1e-6)
    assert 0 < np.std(r.y_measured - r.y) < 5e-6
    r2 = simulate(actuator, designs["low_order"], ref, n_sub=2, duration_s=0.2, sensor=s)
    np.testing.assert_array_equal(r.y_measured, r2.y_measured)


def test_checked_names_the_run_the_time_and_the_violation():
    from camless.actuator.nonlinear import VIOLATIONS
    from camless.control.closed_loop import ClosedLoopResult

    t = np.arange(10) * 1e-4
    z = np.zeros(10)
    ok = ClosedLoopResult(t=t, r=z, y=z, e=z, u=z, y_measured=z, frequency_hz=z, status=0,
                          n_valid=10, state_min=np.zeros(5), state_max=np.zeros(5))
    assert ok.checked("low order") is ok
    code = next(c for c in VIOLATIONS if c != 0)
    bad = dataclasses.replace(ok, status=code, n_valid=7)
    with pytest.raises(RuntimeError, match=r"low order left the valid region at t = 0\.0007 s: "
                       + re.escape(VIOLATIONS[code])):
        bad.checked("low order")
