"""Linearization (3.31)-(3.36) and H1 (3.44), checked by independent methods."""

import control
import numpy as np
import pytest

from camless.actuator.claims import h1_resonance_claims
from camless.actuator.equilibrium import equilibrium
from camless.actuator.linear import frequency_response, linearize, resonance
from camless.actuator.params import InnerLoop, load_table_3_1


@pytest.fixture(scope="module")
def params(repo):
    return load_table_3_1(repo / "data/actuator/table_3_1.csv")


LOOP = InnerLoop(k_st=100.0, x_peq=2e-3)


def _vector_field(params, loop, x, r, k=500.0):
    """Shifted, smoothed, stabilized dynamics (3.30)-(3.33), written out independently."""
    p = params
    eq = equilibrium(p, loop)
    xp, vp, pc, xs, vs = x
    sq_s = np.sqrt(2 / p.rho * (eq.p_seq - pc))
    sq_r = np.sqrt(2 / p.rho * (eq.p_req + pc))
    q = p.C_d * p.W * xs * (sq_s * (0.5 + 0.5 * np.tanh(k * xs))
                            + sq_r * (0.5 - 0.5 * np.tanh(k * xs)))
    k_sv = loop.k_st * p.k_vcm
    return np.array([
        vp,
        (-p.k_p * xp - p.b_p * vp + p.A_c * pc) / p.m_p,
        p.beta * (q - p.A_c * vp) / p.V_co,
        vs,
        (-k_sv * xp - p.k_s * xs - p.b_s * vs + k_sv * r) / p.m_s,
    ])


def test_jacobian_matches_complex_step(params):
    """A_1 and B_0 against the complex-step derivative of the nonlinear field at x = 0."""
    model = linearize(params, LOOP)
    scale = np.array([1e-3, 0.1, 1e6, 1e-3, 0.1])  # complex step per state, in its own units
    h = 1e-30
    jac = np.empty((5, 5))
    for j in range(5):
        dx = np.zeros(5, dtype=complex)
        dx[j] = 1j * h * scale[j]
        jac[:, j] = _vector_field(params, LOOP, dx, 0.0).imag / (h * scale[j])
    b = _vector_field(params, LOOP, np.zeros(5, dtype=complex), 1j * h).imag / h
    np.testing.assert_allclose(model.A, jac, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(model.B[:, 0], b, rtol=1e-12)


def test_h1_equals_python_control(params):
    model = linearize(params, LOOP)
    f = np.linspace(1.0, 100.0, 400)
    ours = frequency_response(model, f)
    sys = control.ss(model.A, model.B, model.C, model.D)
    theirs = sys.frequency_response(2 * np.pi * f).complex.ravel()
    np.testing.assert_allclose(ours, theirs, rtol=1e-10, atol=0)


def test_h1_also_equals_transfer_function_route(params):
    """Third route: numerator/denominator polynomials evaluated at s = j w."""
    model = linearize(params, LOOP)
    tf = control.ss2tf(control.ss(model.A, model.B, model.C, model.D))
    f = np.array([1.0, 10.0, 25.0, 60.0])
    s = 2j * np.pi * f
    ratio = np.polyval(tf.num[0][0], s) / np.polyval(tf.den[0][0], s)
    np.testing.assert_allclose(frequency_response(model, f), ratio, rtol=1e-8)


def test_unit_static_gain_and_stability(params):
    """At DC the spool closes (x_s = 0), so x_p = r exactly: H1(0) = 1."""
    model = linearize(params, LOOP)
    assert abs(frequency_response(model, 0.0) - 1.0) < 1e-12
    assert np.all(model.eigenvalues.real < 0)
    # the lightly damped hydraulic mode near 1 kHz (docs/design.md)
    assert np.max(np.abs(model.eigenvalues.imag)) / (2 * np.pi) == pytest.approx(996.5, abs=5)


def test_resonance_near_25_hz_and_two_peak_finders_agree(params):
    model = linearize(params, LOOP)
    f_res, peak = resonance(model, 1.0, 100.0)
    assert 24.0 < f_res < 26.0
    f = np.linspace(1.0, 100.0, 991)
    f_parab = h1_resonance_claims(f, frequency_response(model, f))["h1_resonance_frequency"]
    assert f_parab == pytest.approx(f_res, abs=0.01)
    assert peak == pytest.approx(np.abs(frequency_response(model, f)).max(), rel=1e-4)


def test_resonance_moves_with_k_st(params):
    """The resonance rises with the inner-loop gain (docs/design.md: it scales with k_st * a34)."""
    f = [resonance(linearize(params, InnerLoop(k, 2e-3)), 1.0, 100.0)[0] for k in (80, 100, 150)]
    assert f[0] < f[1] < f[2]


def test_scaling_preserves_h1(params):
    model = linearize(params, LOOP)
    scaled = model.scaled([1e-3, 0.1, 1e6, 1e-3, 0.1], input_scale=1e-3, output_scale=1e-3)
    f = np.array([1.0, 25.0, 100.0])
    np.testing.assert_allclose(frequency_response(scaled, f), frequency_response(model, f),
                               rtol=1e-12)
    assert np.linalg.cond(scaled.A) < np.linalg.cond(model.A) * 1e-3
