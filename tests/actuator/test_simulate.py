"""Steady-state sine sweep: fast RK4 against LSODA, steady-state test, invalid tones."""

import numpy as np
import pytest

from camless.actuator.linear import frequency_response, linearize
from camless.actuator.nonlinear import NonlinearActuator
from camless.actuator.params import InnerLoop, load_table_3_1
from camless.actuator.simulate import SweepSettings, sine_sweep, sine_tone_reference

#: step rates of config.yaml (volterra.sweep.min_rate_Hz): the kink of (3.26) needs a finer step
RATE = {"tanh": 20e3, "sharp": 80e3}


@pytest.fixture(scope="module")
def model(repo):
    params = load_table_3_1(repo / "data/actuator/table_3_1.csv")
    return NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), k_tanh=1000.0)


@pytest.mark.parametrize(("orifice", "f_hz"), [("tanh", 25.0), ("tanh", 70.0), ("sharp", 25.0)])
def test_fast_sweep_agrees_with_lsoda_reference(model, orifice, f_hz):
    m = model.with_orifice(orifice)
    fast = sine_sweep(m, [f_hz], [1.25e-3], SweepSettings(min_rate_hz=RATE[orifice]))
    assert fast.status[0, 0] == 0
    ref, status, _ = sine_tone_reference(m, f_hz, 1.25e-3, rtol=1e-10)
    assert status == 0
    Y = fast.Y[0, 0]
    # fundamental to 1e-6 relative; every harmonic to 1e-6 of the fundamental
    assert abs(Y[1] - ref[1]) <= 1e-6 * abs(ref[1])
    np.testing.assert_allclose(Y, ref, rtol=0, atol=1e-6 * abs(ref[1]))


def test_periodic_steady_state_is_verified(model):
    st = SweepSettings(steady_tol=1e-9)
    res = sine_sweep(model, [5.0, 25.0, 90.0], [0.5e-3, 1.25e-3], st)
    assert np.all(res.status == 0)
    assert np.all(res.steady_error <= st.steady_tol)
    assert np.all(res.periods >= st.min_periods)
    # a tolerance that cannot be met within the time limit is reported, not returned as valid
    tight = SweepSettings(steady_tol=1e-30, max_time_s=0.2)
    bad = sine_sweep(model, [25.0], [1.25e-3], tight)
    assert bad.status[0, 0] == 5 and np.all(np.isnan(bad.Y))
    assert "steady state not reached" in bad.problems()[0]


def test_step_halving_changes_harmonics_below_1e_7(model):
    coarse = sine_sweep(model, [25.0, 60.0], [1.25e-3])
    fine = sine_sweep(model, [25.0, 60.0], [1.25e-3], SweepSettings(min_rate_hz=40e3))
    err = np.abs(coarse.Y - fine.Y).max(axis=-1) / np.abs(fine.Y[..., 1])
    assert np.all(err < 1e-7)


def test_small_amplitude_fundamental_is_h1(model):
    A = 1e-6
    f = np.array([3.0, 25.0, 80.0])
    res = sine_sweep(model, f, [A])
    H1 = frequency_response(linearize(model.params, model.loop), f)
    np.testing.assert_allclose(res.Y[0, :, 1], H1 * (-1j * A), rtol=1e-4)


def test_tones_leaving_the_valid_region_are_flagged(model):
    # 1.75 mm at 25 Hz: |H1| ~ 1.37 drives the piston ~2.4 mm below x_peq = 2 mm (the seat)
    res = sine_sweep(model, [5.0, 25.0], [1.75e-3])
    np.testing.assert_array_equal(res.status[0], [0, 3])
    assert np.all(np.isnan(res.Y[0, 1])) and np.all(np.isfinite(res.Y[0, 0]))
    assert "seat" in res.problems()[0] and "25 Hz" in res.problems()[0]
    # a larger operating point keeps the seat away; then the pressure reaches p_s
    hi = NonlinearActuator(model.params, InnerLoop(100.0, 3.5e-3), 1000.0)
    res = sine_sweep(hi, [25.0], [1.75e-3])
    assert res.status[0, 0] == 1 and "supply pressure" in res.problems()[0]
    _, status, _ = sine_tone_reference(hi, 25.0, 1.75e-3, rtol=1e-8)
    assert status == 1


def test_bad_arguments_raise(model):
    with pytest.raises(ValueError):
        sine_sweep(model, [0.0], [1e-3])
    with pytest.raises(ValueError):
        sine_sweep(model, [10.0], [-1e-3])
    with pytest.raises(ValueError):
        SweepSettings(min_periods=1)


@pytest.mark.slow
@pytest.mark.parametrize("orifice", ["tanh", "sharp"])
def test_whole_band_against_lsoda(model, orifice):
    """Every 9th frequency of 1..100 Hz at 0.50 and 1.25 mm: Y1 to 1e-6, harmonics to 1e-6 Y1."""
    m = model.with_orifice(orifice)
    f = np.arange(1.0, 101.0, 9.0)
    amps = [0.5e-3, 1.25e-3]
    fast = sine_sweep(m, f, amps, SweepSettings(min_rate_hz=RATE[orifice]))
    assert np.all(fast.valid)
    for k, A in enumerate(amps):
        for i, fi in enumerate(f):
            # LSODA's own noise between periods sits near its rtol: a looser steady-state test
            ref, status, _ = sine_tone_reference(m, fi, A, SweepSettings(steady_tol=1e-8),
                                                 rtol=1e-11)
            assert status == 0, (fi, A)
            assert abs(fast.Y[k, i, 1] - ref[1]) <= 1e-6 * abs(ref[1])
            np.testing.assert_allclose(fast.Y[k, i], ref, rtol=0, atol=1e-6 * abs(ref[1]))
