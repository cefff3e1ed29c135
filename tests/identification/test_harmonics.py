"""Harmonic extraction against the steady-state sweep (an independent DFT of the same plant),
its noise estimates against the injected noise, and the synthetic experiment's records."""

import numpy as np
import pytest

from camless.actuator.experiment import Friction, Perturbation, SensorChain
from camless.actuator.nonlinear import NonlinearActuator
from camless.actuator.params import InnerLoop, load_table_3_1
from camless.actuator.simulate import sine_sweep
from camless.identification.harmonics import extract_harmonics
from camless.identification.records import ToneRecord
from camless.identification.synthetic import ExperimentSettings, synthetic_sweep


@pytest.fixture(scope="module")
def model(repo):
    params = load_table_3_1(repo / "data/actuator/table_3_1.csv")
    return NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), k_tanh=1000.0)


def test_extraction_matches_the_sweep_on_a_non_integer_clock(model):
    """3, 7, 33, 70 Hz at 10 kHz: 3333.3, 1428.6, 303.0, 142.9 samples per period."""
    f = np.array([3.0, 7.0, 25.0, 33.0, 70.0])
    ideal = SensorChain(0.0, 32, 10e-3, 1e4)
    recs, invalid, _ = synthetic_sweep(Perturbation().apply(model), ideal, f, [1.25e-3],
                                       ExperimentSettings(settle_min_s=1.0),
                                       np.random.default_rng(0))
    assert not invalid
    hs = extract_harmonics(recs)
    sw = sine_sweep(model, f, [1.25e-3])
    err = np.abs(hs.Y - sw.Y[0, :, :5]).max(axis=1) / np.abs(sw.Y[0, :, 1])
    assert np.all(err < 1e-8), err
    np.testing.assert_allclose(hs.U, -1.25e-3j, rtol=1e-12)


def test_noise_estimates_match_the_injected_noise():
    fs, f, A, sigma = 5000.0, 13.0, 1e-3, 2e-6
    rng = np.random.default_rng(3)
    recs = []
    for k in range(40):
        t = np.arange(int(np.ceil(6 * fs / f))) / fs
        u = A * np.sin(2 * np.pi * f * t)
        y = 0.5 * A * np.sin(2 * np.pi * f * t + 1.0) + sigma * rng.standard_normal(t.size)
        recs.append(ToneRecord(f"r{k}", f, A * (1 + 1e-3 * k), fs, u * (1 + 1e-3 * k), y))
    hs = extract_harmonics(recs)
    expected = 2 * sigma / np.sqrt(6 * fs / f)          # std error of a harmonic over 6 periods
    actual = np.std(hs.Y[:, 1] * np.exp(-1j * np.angle(hs.U)), ddof=1)
    assert np.median(hs.noise_residual[:, 1]) == pytest.approx(expected, rel=0.05)
    assert np.median(hs.noise_scatter[:, 1]) == pytest.approx(expected, rel=0.3)
    # the estimate describes the actual scatter of the fundamental across repeated records
    assert actual == pytest.approx(expected, rel=0.35)


def test_synthetic_experiment_flags_tones_the_plant_cannot_follow(model):
    plant = Perturbation(Friction(1.5, 2.0, 5e-3), Friction(0.05, 1.0, 5e-3), 5e-14,
                         (("beta", -0.2),)).apply(model.with_orifice("sharp"))
    chain = SensorChain(1e-6, 16, 10e-3, 1e4)
    args = (plant, chain, [5.0, 25.0], [0.5e-3, 1.75e-3], ExperimentSettings())
    recs, invalid, rest = synthetic_sweep(*args, np.random.default_rng(5))
    assert [r.label for r in recs] == ["A0.50mm_f0005.00Hz", "A0.50mm_f0025.00Hz",
                                       "A1.75mm_f0005.00Hz"]
    assert len(invalid) == 1 and invalid[0].f_hz == 25.0 and "seat" in invalid[0].reason
    assert rest == pytest.approx(2e-3 + plant.rest_state()[0], abs=1e-7)
    again, _, _ = synthetic_sweep(*args, np.random.default_rng(5))
    for a, b in zip(recs, again, strict=True):
        np.testing.assert_array_equal(a.y, b.y)
    # quantized to the ADC step (minus the sensor zero), records span >= 4 whole periods
    lsb = chain.lsb_m
    q = (recs[0].y + rest) / lsb
    assert np.max(np.abs(q - np.round(q))) < 1e-6
    assert all(r.whole_periods >= 4 for r in recs)
