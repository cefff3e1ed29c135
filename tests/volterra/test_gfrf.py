"""GFRFs: literal Carleman formula (3.44)-(3.47) against recursive harmonic probing."""

import math
from itertools import permutations

import numpy as np
import pytest

from camless.actuator.linear import frequency_response, linearize
from camless.volterra.carleman import carleman, kronecker_sum
from camless.volterra.gfrf import gfrf, gfrf_carleman


@pytest.fixture(scope="module")
def carl4(poly4):
    return carleman(poly4)


def test_carleman_structure(poly4, carl4):
    assert carl4.dim == 5 + 25 + 125 + 625
    b = carl4.blocks
    for j in range(4):
        for i in range(j):  # block upper triangular A, first-subdiagonal D
            assert not carl4.A[b[j], b[i]].any()
        for i in range(4):
            if i != j - 1:
                assert not carl4.D[b[j], b[i]].any()
    np.testing.assert_array_equal(carl4.A[b[0], b[0]], poly4.A[0])
    np.testing.assert_array_equal(carl4.A[b[0], b[3]], poly4.A[3])
    # (3.40): d/dt (z (x) z) = (A1 (x) I + I (x) A1) z(x)z + ... ; check on a vector
    z = np.random.default_rng(0).normal(size=5)
    lhs = carl4.A[b[1], b[1]] @ np.kron(z, z)
    rhs = np.kron(poly4.A[0] @ z, z) + np.kron(z, poly4.A[0] @ z)
    np.testing.assert_allclose(lhs, rhs, rtol=1e-13, atol=1e-9)
    np.testing.assert_array_equal(carl4.D[b[1], b[0]], kronecker_sum(poly4.B[:, None], 5, 2))


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_literal_and_fast_gfrfs_agree(poly4, carl4, n):
    rng = np.random.default_rng(10 + n)
    for _ in range(3 if n < 4 else 2):
        f = rng.uniform(-100, 100, n)
        ref = gfrf_carleman(carl4, f)
        fast = gfrf(poly4, f)
        assert abs(fast - ref) <= 1e-9 * abs(ref), (f, fast, ref)


def test_literal_formula_without_factorization_reuse(poly4):
    car = carleman(poly4, order=3)
    f = [20.0, -25.0, 31.0]
    assert gfrf_carleman(car, f, reuse_factorizations=False) == pytest.approx(
        gfrf_carleman(car, f), rel=1e-12)


@pytest.mark.parametrize("n", [2, 3, 4])
def test_gfrfs_are_symmetric(poly4, n):
    rng = np.random.default_rng(n)
    f = rng.uniform(-100, 100, n)
    perms = np.array(list(permutations(f)))
    H = gfrf(poly4, perms)
    np.testing.assert_allclose(H, H[0], rtol=1e-12)


def test_h1_is_foundation_frequency_response(actuator, poly4):
    f = np.linspace(0.5, 200, 50)
    H1 = frequency_response(linearize(actuator.params, actuator.loop), f)
    np.testing.assert_allclose(gfrf(poly4, f[:, None]), H1, rtol=1e-12)


def test_hn_depends_only_on_terms_up_to_order_n(poly4):
    """H_n of the order-N expansion equals that of the order-n truncation."""
    f = np.array([[12.0, -25.0, 40.0]])
    assert gfrf(poly4, f)[0] == pytest.approx(gfrf(poly4.truncated(3), f)[0], rel=1e-14)
    assert gfrf(poly4.truncated(2), f)[0] != pytest.approx(gfrf(poly4, f)[0], rel=1e-3)


def test_h2_is_3_22_for_a_quadratic_system(poly4):
    """For x' = A1 x + A2 x(x)x + B u, H2 = C (S-A1)^-1 A2 (X1 (x) X2 + X2 (x) X1) / 2."""
    s1, s2 = 2j * math.pi * 17.0, 2j * math.pi * -23.0
    A1, A2, B, C = poly4.A[0], poly4.A[1], poly4.B, poly4.C
    X = [np.linalg.solve(s * np.eye(5) - A1, B) for s in (s1, s2)]
    rhs = A2 @ (np.kron(X[0], X[1]) + np.kron(X[1], X[0]))
    H2 = C @ np.linalg.solve((s1 + s2) * np.eye(5) - A1, rhs) / 2
    assert gfrf(poly4, [17.0, -23.0]) == pytest.approx(H2, rel=1e-13)


def test_h2_antidiagonal_follows_omega_squared_h1_squared(poly4):
    """Why |H2| peaks near 29-30 Hz and not at |H1|'s 25 Hz (Fig. 3.5b): on the anti-diagonal
    the orifice rectifies the spool motion into a DC flow and the spool follows the piston
    velocity, so |H2(f, -f)| ~ const * w^2 |H1(f)|^2.  The ratio is constant to 2 % over
    1-100 Hz, so the anti-diagonal peak is that of w^2 |H1|^2 (the loop's natural frequency),
    while |H1| peaks at its damped resonance."""
    f = np.arange(1.0, 100.5, 0.5)
    h1 = gfrf(poly4, f[:, None])
    h2 = gfrf(poly4, np.stack([f, -f], axis=-1))
    ratio = np.abs(h2) / ((2 * np.pi * f) ** 2 * np.abs(h1) ** 2)
    assert ratio.max() / ratio.min() < 1.02, (ratio.min(), ratio.max())
    peak_h2 = f[np.argmax(np.abs(h2))]
    assert peak_h2 == f[np.argmax((2 * np.pi * f) ** 2 * np.abs(h1) ** 2)] == 29.5
    assert abs(f[np.argmax(np.abs(h1))] - 25.0) <= 0.5
