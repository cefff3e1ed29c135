"""Taylor coefficients (3.37): recursion against Cauchy-integral FFT and known series."""

import math
from itertools import permutations

import numpy as np
import pytest

from camless.actuator.linear import linearize
from camless.volterra.taylor import (
    DENSE_MAX_ORDER,
    MAX_ORDER,
    Scaling,
    binomial_sqrt_coefficients,
    flow_coefficients,
    kronecker_power,
    polynomial_system,
    tanh_coefficients,
)


def test_tanh_coefficients_are_the_bernoulli_series():
    t = tanh_coefficients(9)
    expect = [0, 1, 0, -1 / 3, 0, 2 / 15, 0, -17 / 315, 0, 62 / 2835]
    np.testing.assert_allclose(t, expect, rtol=1e-14, atol=1e-16)


def test_binomial_series_sums_to_sqrt():
    c = binomial_sqrt_coefficients(2.0, -1.0, 40)
    p = 0.3
    assert np.polyval(c[::-1], p) == pytest.approx(math.sqrt(2.0 - p), rel=1e-14)


def _flow_complex(actuator, xs, p):
    """(3.30) evaluated with complex arguments (independent of the library's series)."""
    par, eq, k = actuator.params, actuator.eq, actuator.k_tanh
    t = np.tanh(k * xs)
    return par.C_d * par.W * xs * (np.sqrt(2 / par.rho * (eq.p_seq - p)) * (0.5 + 0.5 * t)
                                   + np.sqrt(2 / par.rho * (eq.p_req + p)) * (0.5 - 0.5 * t))


@pytest.mark.parametrize("k_tanh", [300.0, 1000.0, 3000.0])
def test_flow_coefficients_match_cauchy_integral(actuator, k_tanh):
    """2-D Cauchy integral by FFT on a polycircle inside the polydisc of convergence."""
    from camless.actuator.nonlinear import NonlinearActuator

    act = NonlinearActuator(actuator.params, actuator.loop, k_tanh)
    order = 8
    c = flow_coefficients(act, order)
    rx, rp = 0.5 * math.pi / (2 * k_tanh), 0.5 * act.eq.p_seq
    M = 64
    th = 2 * np.pi * np.arange(M) / M
    XS, P = np.meshgrid(rx * np.exp(1j * th), rp * np.exp(1j * th), indexing="ij")
    # real-valued on the real axis
    q_real = _flow_complex(act, np.array([2e-4]), np.array([1e4]))
    assert q_real[0] == pytest.approx(act.flow(2e-4, 1e4), rel=1e-14)
    fft = np.fft.fft2(_flow_complex(act, XS, P)) / M**2
    i, j = np.indices(c.shape)
    cauchy = (fft[: order + 1, : order + 1] / (rx**i * rp**j)).real
    cauchy[i + j > order] = 0.0
    scale = np.abs(c * rx**i * rp**j).max()
    np.testing.assert_allclose(c * rx**i * rp**j / scale, cauchy * rx**i * rp**j / scale,
                               atol=1e-12)


def test_a1_is_the_foundation_linearization_scaled(actuator, poly4):
    sc = Scaling()
    lin = linearize(actuator.params, actuator.loop).scaled(sc.state, sc.input, sc.output)
    np.testing.assert_allclose(poly4.A[0], lin.A, rtol=1e-14, atol=1e-12)
    np.testing.assert_allclose(poly4.B, lin.B[:, 0], rtol=1e-14)
    np.testing.assert_allclose(poly4.C, lin.C[0], rtol=1e-14)


def test_ak_are_symmetric_in_their_kronecker_factors(poly4):
    n = poly4.n
    for k, Ak in enumerate(poly4.A[1:], start=2):
        T = Ak.reshape((n,) + (n,) * k)
        assert np.abs(T).max() > 0
        for perm in permutations(range(1, k + 1)):
            np.testing.assert_array_equal(T, T.transpose((0,) + perm))


def test_polynomial_field_converges_to_scaled_vector_field(actuator, poly4):
    """Truncation error of (3.37) at order N shrinks like |z|^(N+1)."""
    sc = Scaling()
    s = np.asarray(sc.state)
    rng = np.random.default_rng(3)
    z0 = rng.uniform(-1, 1, 5) * np.array([1, 1, 0.2, 0.3, 1])
    errors = {N: [] for N in range(1, 5)}
    eps = np.array([0.1, 0.05, 0.025])
    for e in eps:
        z = e * z0
        exact = actuator.vector_field(z * s, 0.0) / s
        for N in range(1, 5):
            approx = poly4.truncated(N).vector_field(z, 0.0)
            errors[N].append(np.abs(approx - exact).max())
    for N in range(1, 5):
        slope = np.polyfit(np.log(eps), np.log(errors[N]), 1)[0]
        assert abs(slope - (N + 1)) < 0.15, (N, slope)


def test_kronecker_power_matches_numpy_kron():
    z = np.array([1.0, 2.0, -3.0])
    np.testing.assert_array_equal(kronecker_power(z, 3), np.kron(np.kron(z, z), z))


def test_unsupported_requests_raise(actuator):
    with pytest.raises(ValueError, match="no Taylor series"):
        polynomial_system(actuator.with_orifice("sharp"))
    for bad in (0, 25, 2.5):
        with pytest.raises(ValueError, match="truncation order"):
            polynomial_system(actuator, order=bad)


def test_reduced_kronecker_form_is_exact(poly4):
    """Only p_c and x_s enter the nonlinearity, so A_k z^(k) = A_k,red z_a^(k) exactly."""
    assert poly4.nonlinear_states.tolist() == [2, 3]
    z = np.random.default_rng(3).normal(size=(7, poly4.n))
    za = z[:, poly4.nonlinear_states]
    for k, (Ak, Ar) in enumerate(zip(poly4.A[1:], poly4.reduced_A, strict=True), start=2):
        np.testing.assert_allclose(kronecker_power(za, k) @ Ar.T, kronecker_power(z, k) @ Ak.T,
                                   rtol=1e-13, atol=1e-13 * np.abs(Ak).max())


def test_dense_kronecker_matrices_are_formed_from_the_monomials_only_up_to_order_8(actuator):
    """High orders are kept as monomials over (p_c, x_s); the Kronecker matrices of (3.37) are
    formed on request up to DENSE_MAX_ORDER and evaluate the same field."""
    poly = polynomial_system(actuator, order=DENSE_MAX_ORDER)
    z = np.random.default_rng(5).normal(size=(4, poly.n)) * 0.3
    dense = sum(kronecker_power(z, k) @ Ak.T for k, Ak in enumerate(poly.A, start=1))
    np.testing.assert_allclose(dense, poly.vector_field(z, 0.0), rtol=1e-12, atol=1e-12)
    high = polynomial_system(actuator, order=MAX_ORDER)
    assert high.order == MAX_ORDER and len(high.monomials[-1][0]) == MAX_ORDER + 1
    with pytest.raises(ValueError, match="use .monomials"):
        high.reduced_A  # noqa: B018


def test_high_order_field_converges_inside_the_radius(actuator):
    """The order-N field approaches the exact one as N grows, at a point inside the polydisc of
    convergence (k |x_s| = 0.6 rad, |p_c| half its radius)."""
    sc = Scaling()
    s = np.asarray(sc.state)
    x = np.array([1e-4, 0.01, 0.5 * min(actuator.eq.p_seq, actuator.eq.p_req),
                  0.6 / actuator.k_tanh, 0.0])
    exact = actuator.vector_field(x, 0.0) / s
    poly = polynomial_system(actuator, order=20)
    err = [abs(poly.truncated(N).vector_field(x / s, 0.0)[2] - exact[2]) for N in (4, 8, 12, 20)]
    assert err[0] > err[1] > err[2] > err[3] and err[3] < 1e-4 * abs(exact[2]), err
