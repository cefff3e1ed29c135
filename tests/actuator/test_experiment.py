"""Measurement stand-in: the unperturbed plant is unchanged bit for bit, the losses act as
modelled (rest state is an equilibrium, friction dissipates), the sensor chain quantizes."""

import json

import numpy as np
import pytest

from camless.actuator import simulate as sim
from camless.actuator.experiment import Friction, Perturbation, SensorChain
from camless.actuator.nonlinear import NonlinearActuator
from camless.actuator.params import InnerLoop, load_table_3_1
from camless.actuator.simulate import SweepSettings, sine_records, sine_sweep

STANDIN = Perturbation(Friction(1.5, 2.0, 5e-3), Friction(0.05, 1.0, 5e-3), 5e-14,
                       (("C_d", -0.1), ("beta", -0.2)))


@pytest.fixture(scope="module")
def model(repo):
    params = load_table_3_1(repo / "data/actuator/table_3_1.csv")
    return NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), k_tanh=1000.0)


def test_unperturbed_sweep_is_bit_for_bit_the_old_kernel(model, repo):
    """Harmonics stored (float.hex) from the kernel before the loss terms were added."""
    ref = json.loads((repo / "tests/actuator/data/unperturbed_sweep_reference.json").read_text())
    for orifice, case in ref["cases"].items():
        res = sine_sweep(model.with_orifice(orifice), ref["f_hz"], ref["amplitude_m"],
                         SweepSettings(min_rate_hz=case["min_rate_hz"]))
        want = np.array([[[complex(float.fromhex(r), float.fromhex(i)) for r, i in tone]
                          for tone in amp] for amp in case["Y"]])
        assert res.Y.tobytes() == want.tobytes(), orifice
        assert res.periods.tolist() == case["periods"]
    # and through the stand-in's code path with a zero perturbation
    zero = Perturbation().apply(model)
    np.testing.assert_array_equal(zero.kernel_parameters(), model.kernel_parameters())
    assert np.all(model.kernel_parameters()[sim.P_FC_P:] == 0)


def test_kernel_layout_names_every_slot(model):
    names = [n for n in dir(sim) if n.startswith("P_")]
    slots = sorted(getattr(sim, n) for n in names)
    assert slots == list(range(sim.N_KERNEL_PARAMETERS))
    prm = model.kernel_parameters()
    assert prm[sim.P_XPEQ] == 2e-3 and prm[sim.P_KTANH] == 1000.0 and prm[sim.P_SHARP] == 0.0


def test_rhs_adds_exactly_the_documented_losses(model):
    pl = STANDIN.apply(model.with_orifice("sharp"))
    prm = pl.kernel_parameters()
    base = pl.plant.kernel_parameters()
    x = (1e-4, 0.02, 3e4, 2e-5, -0.01)
    u = 3e-4
    with_losses = np.array(sim._rhs(*x, u, prm))
    without = np.array(sim._rhs(*x, u, base))
    p = pl.params
    fp = STANDIN.piston_friction.force(x[1]) / p.m_p
    fs = STANDIN.spool_friction.force(x[4]) / p.m_s
    leak = p.beta / p.V_co * STANDIN.leakage_m3_per_s_Pa * (x[2] + pl.eq.p_req)
    np.testing.assert_allclose(without - with_losses, [0, fp, leak, 0, fs], rtol=1e-12,
                               atol=1e-12 * np.abs(without).max())
    # the vector field of the (loss-free) plant agrees with the compiled one
    np.testing.assert_allclose(without, pl.plant.vector_field(np.array(x), u), rtol=1e-12)


def test_rest_state_is_an_equilibrium_and_is_reached(model):
    pl = STANDIN.apply(model)
    rest = pl.rest_state()
    assert rest[0] < 0 and rest[3] > 0       # leakage: spool open, piston slightly lower
    d = np.array(sim._rhs(*rest, 0.0, pl.kernel_parameters()))
    scale = np.array([1e-3, 0.1, 1e6, 1e-3, 0.1])
    assert np.all(np.abs(d) / scale < 1e-6)
    np.testing.assert_array_equal(Perturbation().apply(model).rest_state(), np.zeros(5))
    # a tiny tone started at x = 0 settles onto the rest offset
    rec = sine_records(pl, [50.0], [1e-9], sample_rate_hz=1e4, substeps=2, settle_s=[2.0],
                       n_samples=[200], x_init=np.zeros((1, 5)))
    assert rec.status[0] == 0
    assert abs(rec.y[0].mean() - rest[0]) < 1e-3 * abs(rest[0])


def test_records_agree_with_the_steady_state_sweep(model):
    """Unperturbed plant, 25 Hz at 10 kHz x 2 sub-steps = the sweep's 800 steps per period."""
    res = sine_sweep(model, [25.0], [1.25e-3])
    rec = sine_records(model, [25.0], [1.25e-3], sample_rate_hz=1e4, substeps=2,
                       settle_s=[1.2], n_samples=[400])
    assert rec.status[0] == 0
    y = rec.y[0]
    Y = 2.0 / y.size * np.fft.fft(y)[:6]
    np.testing.assert_allclose(Y, res.Y[0, 0], rtol=0, atol=1e-8 * abs(res.Y[0, 0, 1]))
    np.testing.assert_allclose(rec.u(0)[:3], 1.25e-3 * np.sin(2 * np.pi * 25 * (1.2 + np.arange(3)
                                                                                 / 1e4)))


def test_friction_dissipates_and_leaves_slow_tones_nearly_alone(model):
    fric = Perturbation(Friction(1.5, 2.0, 5e-3), Friction(0.05, 1.0, 5e-3)).apply(model)
    a = sine_sweep(model, [3.0, 25.0], [1.25e-3])
    b = sine_sweep(fric, [3.0, 25.0], [1.25e-3])
    assert np.all(a.valid) and np.all(b.valid)
    # the resonance is damped, the quasi-static tone follows the reference almost as before
    assert abs(b.Y[0, 1, 1]) < 0.999 * abs(a.Y[0, 1, 1])
    assert abs(abs(b.Y[0, 0, 1]) / abs(a.Y[0, 0, 1]) - 1) < 0.03


def test_parameter_errors_and_validation(model):
    pl = Perturbation(parameter_errors=(("beta", -0.2),)).apply(model)
    assert pl.params.beta == pytest.approx(0.8 * model.params.beta)
    assert pl.params.m_p == model.params.m_p
    with pytest.raises(ValueError, match="unknown Table 3.1 symbol"):
        Perturbation(parameter_errors=(("bogus", 0.1),))
    with pytest.raises(ValueError, match="> -1"):
        Perturbation(parameter_errors=(("beta", -1.0),))
    with pytest.raises(ValueError, match="velocity scale"):
        Friction(1.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="leakage"):
        Perturbation(leakage_m3_per_s_Pa=-1.0)


def test_sensor_chain_noise_quantization_and_seed():
    chain = SensorChain(noise_std_m=0.0, adc_bits=16, range_m=10e-3, sample_rate_hz=1e4)
    x = np.linspace(0.5e-3, 3e-3, 100001)
    q = chain.measure(x, np.random.default_rng(0))
    assert np.max(np.abs(q - x)) <= 0.5 * chain.lsb_m * (1 + 1e-9)
    assert np.allclose(np.round(q / chain.lsb_m) * chain.lsb_m, q, rtol=0, atol=1e-15)
    assert len(np.unique(q)) < len(x)
    noisy = SensorChain(1e-6, 16, 10e-3, 1e4)
    r1 = noisy.measure(np.full(20000, 2e-3), np.random.default_rng(7))
    r2 = noisy.measure(np.full(20000, 2e-3), np.random.default_rng(7))
    np.testing.assert_array_equal(r1, r2)
    assert np.std(r1) == pytest.approx(np.hypot(1e-6, chain.lsb_m / np.sqrt(12)), rel=0.03)
    assert chain.measure([-1e-3, 20e-3], np.random.default_rng(0)).tolist() == [0.0, 10e-3]
    assert chain.saturates([11e-3]) and not chain.saturates([5e-3])
