"""Generalized frequency response functions (GFRFs) of a polynomial system.

Two exact methods for the symmetric GFRF ``H_n(j w_1, ..., j w_n)``:

- :func:`gfrf_carleman` -- the literal growing-exponential formula (3.44)-(3.47) on the dense
  Carleman bilinearization: a sum over all n! permutations of products of resolvents of the
  780 x 780 matrix A.  Reference only (seconds per frequency tuple).
- :func:`gfrf` -- recursive harmonic probing on the n-state polynomial system (3.37).  With the
  input ``u = sum_i exp(s_i t)`` the coefficient ``X_T`` of ``exp(s_T t)``, ``s_T = sum_{i in T}
  s_i``, in the state satisfies, for every subset ``T`` of the probe indices,

      (s_T I - A_1) X_T = sum_{k=2}^{|T|} A_k sum_{(T_1..T_k)} X_{T_1} (x) ... (x) X_{T_k},

  the inner sum running over the ordered partitions of ``T`` into k non-empty blocks, with
  ``X_{i} = (s_i I - A_1)^{-1} B``.  Then ``H_n = C X_{1..n} / n!``.  This is the same series
  as (3.47) (the Carleman blocks are exactly these Kronecker terms), computed with 5 x 5 solves
  vectorized over all frequency tuples.  The Kronecker products are formed only over the states
  that enter a nonlinear term (:attr:`PolynomialSystem.nonlinear_states`: p_c and x_s), which
  is exact -- every other column of A_k is zero -- and makes order k cost 2^k instead of 5^k.

Frequencies are in Hz (``s = j 2 pi f``); GFRFs are in the scaled units of the
:class:`~camless.volterra.taylor.PolynomialSystem` (output unit per input unit^n).
"""

from __future__ import annotations

import math
from itertools import permutations

import numpy as np
from scipy.linalg import lu_factor, lu_solve

from camless.volterra.carleman import CarlemanSystem
from camless.volterra.taylor import PolynomialSystem

__all__ = ["antidiagonal", "gfrf", "gfrf_carleman", "ridge_summary", "state_gfrf"]


def _submasks(mask: int):
    """Non-empty proper submasks of ``mask``."""
    sub = (mask - 1) & mask
    while sub:
        yield sub
        sub = (sub - 1) & mask


def state_gfrf(poly: PolynomialSystem, f_hz) -> np.ndarray:
    """Symmetric state GFRF ``G_n(j w_1..j w_n)`` (so that ``H_n = C G_n``) by harmonic probing.

    Parameters
    ----------
    poly : PolynomialSystem
    f_hz : array_like, shape (..., n)
        Frequency tuples [Hz]; ``n`` may exceed the truncation order, in which case the terms of
        orders above N are those of the truncated polynomial system.

    Returns
    -------
    ndarray of complex, shape (..., n_states)
    """
    f = np.asarray(f_hz, dtype=float)
    if f.ndim == 0:
        f = f[None]
    n = f.shape[-1]
    lead = f.shape[:-1]
    s = 2j * np.pi * f.reshape(-1, n)
    F = s.shape[0]
    m = poly.n
    A1 = poly.A1
    act = poly.nonlinear_states  # the Kronecker terms need only these components
    A_red = poly.reduced_A if n >= 2 else ()  # formed up to taylor.DENSE_MAX_ORDER
    a = act.size
    eye = np.eye(m)
    X: dict[int, np.ndarray] = {}
    Xa: dict[int, np.ndarray] = {}
    K: dict[tuple[int, int], np.ndarray] = {}
    masks = sorted(range(1, 1 << n), key=lambda q: (bin(q).count("1"), q))
    for mask in masks:
        size = bin(mask).count("1")
        idx = [i for i in range(n) if mask >> i & 1]
        S = s[:, idx].sum(axis=1)
        if size == 1:
            rhs = np.broadcast_to(poly.B.astype(complex), (F, m))
        else:
            rhs = np.zeros((F, m), dtype=complex)
            for k in range(2, min(size, poly.order) + 1):
                acc = np.zeros((F, a**k), dtype=complex)
                for sub in _submasks(mask):
                    rest = mask ^ sub
                    if bin(rest).count("1") < k - 1:
                        continue
                    tail = Xa[rest] if k == 2 else K[(rest, k - 1)]
                    acc += (Xa[sub][:, :, None] * tail[:, None, :]).reshape(F, -1)
                K[(mask, k)] = acc
                rhs += acc @ A_red[k - 2].T
        X[mask] = np.linalg.solve(S[:, None, None] * eye - A1, rhs[:, :, None])[:, :, 0]
        Xa[mask] = X[mask][:, act]
    return (X[(1 << n) - 1] / math.factorial(n)).reshape(lead + (m,))


def gfrf(poly: PolynomialSystem, f_hz) -> np.ndarray:
    """Symmetric GFRF ``H_n(j 2 pi f_1, ..., j 2 pi f_n)`` by recursive harmonic probing.

    Parameters
    ----------
    poly : PolynomialSystem
    f_hz : array_like, shape (..., n)
        Frequency tuples [Hz].

    Returns
    -------
    ndarray of complex, shape (...)
    """
    return state_gfrf(poly, f_hz) @ poly.C


def gfrf_carleman(carl: CarlemanSystem, f_hz, *, reuse_factorizations: bool = True) -> complex:
    """Literal growing-exponential GFRF (3.44)-(3.47) on the dense Carleman system.

    ``H_n = 1/n! sum_pi C (S_n I - A)^-1 D (S_{n-1} I - A)^-1 D ... D (s_pi(1) I - A)^-1 B``
    with ``S_k = s_pi(1) + ... + s_pi(k)``.

    Parameters
    ----------
    carl : CarlemanSystem
        Must have order ``N >= n`` for ``H_n`` to be complete.
    f_hz : array_like, shape (n,)
        One frequency tuple [Hz].
    reuse_factorizations : bool
        Factor each distinct ``S I - A`` once (a subset of the probes gives the same partial
        sum in several permutations); the formula evaluated is unchanged.

    Returns
    -------
    complex
    """
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    if f.ndim != 1:
        raise ValueError("gfrf_carleman takes one frequency tuple of shape (n,)")
    n = f.size
    s = 2j * np.pi * f
    eye = np.eye(carl.dim)
    cache: dict[frozenset, tuple] = {}

    def solve(subset: frozenset, rhs: np.ndarray) -> np.ndarray:
        S = sum(s[i] for i in subset)
        if not reuse_factorizations:
            return np.linalg.solve(S * eye - carl.A, rhs)
        if subset not in cache:
            cache[subset] = lu_factor(S * eye - carl.A)
        return lu_solve(cache[subset], rhs)

    total = 0j
    for perm in permutations(range(n)):
        used = frozenset([perm[0]])
        v = solve(used, carl.B.astype(complex))
        for i in perm[1:]:
            used = used | {i}
            v = solve(used, carl.D @ v)
        total += carl.C @ v
    return complex(total / math.factorial(n))


def antidiagonal(poly: PolynomialSystem, f_hz) -> tuple[np.ndarray, np.ndarray]:
    """``H1(j w)`` and ``H2(j w, -j w)`` at the frequencies ``f_hz`` (Fig. 3.5b's anti-diagonal).

    On it the orifice rectifies the spool motion into a DC flow and the spool follows the
    piston velocity, so ``|H2(f, -f)| ~ const * w^2 |H1(f)|^2`` (tests/volterra/test_gfrf.py).
    """
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    return gfrf(poly, f[:, None]), gfrf(poly, np.stack([f, -f], axis=-1))


def ridge_summary(f_hz, magnitude, f_ref_hz: float, level: float = 0.9) -> dict[str, float]:
    """Where a curve peaks, its value at ``f_ref_hz`` relative to the peak, and the contiguous
    band around the peak where it stays above ``level`` times the peak.

    Returns ``{"f_peak", "ref_fraction", "f_lo", "f_hi"}`` [Hz, 1, Hz, Hz] (grid values; the
    reference value is the nearest grid point's).
    """
    f = np.asarray(f_hz, dtype=float)
    mag = np.asarray(magnitude, dtype=float)
    p = int(np.argmax(mag))
    above = mag >= level * mag[p]
    lo = p
    while lo > 0 and above[lo - 1]:
        lo -= 1
    hi = p
    while hi < f.size - 1 and above[hi + 1]:
        hi += 1
    r = int(np.argmin(np.abs(f - f_ref_hz)))
    return {"f_peak": float(f[p]), "ref_fraction": float(mag[r] / mag[p]),
            "f_lo": float(f[lo]), "f_hi": float(f[hi])}
