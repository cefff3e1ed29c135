"""Nonlinear actuator model (3.23)-(3.36): vector field, Jacobian, validity checks."""

import numpy as np
import pytest

from camless.actuator.equilibrium import OperatingPointError
from camless.actuator.linear import linearize
from camless.actuator.nonlinear import NonlinearActuator, ValidRegionError, state_violation
from camless.actuator.params import InnerLoop, load_table_3_1


@pytest.fixture(scope="module")
def params(repo):
    return load_table_3_1(repo / "data/actuator/table_3_1.csv")


@pytest.fixture(scope="module")
def model(params):
    return NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), k_tanh=1000.0)


def _states(rng, n):
    scale = np.array([1e-3, 0.1, 3e5, 5e-4, 0.1])
    return rng.uniform(-1, 1, (n, 5)) * scale


def test_equilibrium_is_a_fixed_point(model):
    for m in (model, model.with_orifice("sharp")):
        np.testing.assert_allclose(m.vector_field(np.zeros(5), 0.0), 0.0, atol=1e-9)


def test_jacobian_at_equilibrium_is_foundation_linearization(model, params):
    lin = linearize(params, model.loop)
    np.testing.assert_allclose(model.jacobian(np.zeros(5)), lin.A, rtol=1e-13, atol=1e-9)
    np.testing.assert_array_equal(model.input_vector(), lin.B[:, 0])


@pytest.mark.parametrize("orifice", ["tanh", "sharp"])
def test_jacobian_matches_central_differences(model, orifice):
    m = model.with_orifice(orifice)
    rng = np.random.default_rng(1)
    x = _states(rng, 20)
    if orifice == "sharp":  # stay away from the kink at x_s = 0
        x[:, 3] = np.where(np.abs(x[:, 3]) < 1e-5, 1e-4, x[:, 3])
    J = m.jacobian(x)
    step = np.array([1e-3, 0.1, 1e6, 1e-3, 0.1]) * 1e-6
    for j in range(5):
        dx = np.zeros(5)
        dx[j] = step[j]
        fd = (m.vector_field(x + dx, 0.0) - m.vector_field(x - dx, 0.0)) / (2 * step[j])
        scale = np.abs(J).max(axis=(0, 2)) + 1e-30  # per output row
        np.testing.assert_allclose(J[:, :, j] / scale, fd / scale, atol=1e-7)


def test_tanh_orifice_tends_to_sharp_orifice_far_from_zero(model):
    p = np.linspace(-5e5, 5e5, 7)
    for xs in (-0.02, 0.02):  # k x_s = 20: tanh = +-1 to machine precision
        np.testing.assert_allclose(model.flow(xs, p), model.with_orifice("sharp").flow(xs, p),
                                   rtol=1e-14)


def test_smooth_orifice_is_3_30(model, params):
    xs, pb = 3e-4, 1e5
    eq = model.eq
    t = np.tanh(model.k_tanh * xs)
    expect = params.C_d * params.W * xs * (
        np.sqrt(2 / params.rho * (eq.p_seq - pb)) * (0.5 + 0.5 * t)
        + np.sqrt(2 / params.rho * (eq.p_req + pb)) * (0.5 - 0.5 * t))
    assert model.flow(xs, pb) == pytest.approx(expect, rel=1e-14)


def test_sharp_orifice_is_3_26(model, params):
    m = model.with_orifice("sharp")
    pc = m.eq.p_seq * 0.3
    p_abs = model.eq.p_ceq + pc
    cdw = params.C_d * params.W
    supply = np.sqrt(2 / params.rho * (params.p_s - p_abs))
    ret = np.sqrt(2 / params.rho * (p_abs - params.p_r))
    assert m.flow(2e-4, pc) == pytest.approx(cdw * 2e-4 * supply, rel=1e-14)
    assert m.flow(-2e-4, pc) == pytest.approx(cdw * -2e-4 * ret, rel=1e-14)


def test_state_violations_are_classified(model):
    eq = model.eq
    x = np.zeros((5, 5))
    x[1, 2] = eq.p_seq          # p_c = p_s
    x[2, 2] = -eq.p_req         # p_c = p_r
    x[3, 0] = -2.1e-3           # x_p = -0.1 mm, below the seat
    x[4, 1] = np.nan
    codes = state_violation(x, eq.p_seq, eq.p_req, model.loop.x_peq)
    np.testing.assert_array_equal(codes, [0, 1, 2, 3, 4])
    model.check_state(x[0])
    for row, word in [(1, "supply"), (2, "return"), (3, "seat")]:
        with pytest.raises(ValidRegionError, match=word):
            model.check_state(x[row])


def test_invalid_construction_raises(params):
    with pytest.raises(OperatingPointError, match="feasible x_peq"):
        NonlinearActuator(params, InnerLoop(100.0, 5e-3), 1000.0)
    with pytest.raises(ValueError, match="sharpness"):
        NonlinearActuator(params, InnerLoop(100.0, 2e-3), 0.0)
    with pytest.raises(ValueError, match="orifice"):
        NonlinearActuator(params, InnerLoop(100.0, 2e-3), 1000.0, orifice="linear")
