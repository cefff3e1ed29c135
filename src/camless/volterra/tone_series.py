"""Order-by-order steady state of a single tone: the Volterra series' terms of (3.10) to high order.

For ``u = a sin(theta)``, ``theta = w t``, the steady state of the polynomial system (3.37)
expands in powers of the (scaled) amplitude, ``z(theta) = sum_n a^n z_n(theta)``, and equating
powers of ``a`` gives the associated linear equations

    dz_1/dt = A_1 z_1 + B sin(theta),
    dz_n/dt = A_1 z_n + sum_{k=2}^{n} [A_k z^(k)]_n,                                    (n >= 2)

where ``[.]_n`` is the coefficient of ``a^n``: only ``z_1 .. z_{n-1}`` enter it.  ``a^n z_n`` is
exactly the order-n Volterra term of the single-tone response, so its harmonic ``m`` is
``Y_n(j m w)`` of (3.10) -- the same numbers as (3.10) with the GFRFs of
:mod:`camless.volterra.gfrf` (tested to round-off), but computed once per frequency for all
amplitudes (order n scales as ``a^n``) and at a cost polynomial in the order: each ``z_n`` is
a trigonometric polynomial of degree n, sampled at ``M = 2 (n_max + 1)`` points per period, so the
products in ``[A_k z^(k)]_n`` are exact pointwise products and the FFT of the right-hand side
gives every harmonic exactly; each harmonic ``m`` is then solved with ``(j m w I - A_1)``.

The nonlinear terms are formed over the states in nonlinear terms only
(:attr:`~camless.volterra.taylor.PolynomialSystem.monomials`: the Kronecker terms restricted to
p_c and x_s, symmetrized into monomials).  With two such states (the actuator) the field is
evaluated in nested form, ``H_0`` with ``H_i = Q_i(u) + v H_{i+1}``, each power-series product one
vectorized Cauchy sum over the orders; otherwise the monomials' products are built recursively
(``[z^alpha]_n = sum_l [z_i]_l [z^(alpha - e_i)]_(n-l)``).  Both give the same numbers (tested).
"""

from __future__ import annotations

import numpy as np

from camless.volterra.taylor import PolynomialSystem

__all__ = ["tone_state_orders"]


def _all_monomials(a: int, degree: int) -> list[tuple[int, ...]]:
    """Multi-indices of every monomial of degree 1..degree in ``a`` variables, by degree."""
    out: list[tuple[int, ...]] = []
    level = [tuple(int(i == j) for i in range(a)) for j in range(a)]
    for _ in range(degree):
        out.extend(level)
        level = sorted({tuple(e + (i == j) for i, e in enumerate(m)) for m in level
                        for j in range(a)}, reverse=True)
    return out


def _as_slice(idx: list[int]):
    """A contiguous increasing index list as a slice (a view, no copy); else an index array."""
    if idx == list(range(idx[0], idx[0] + len(idx))):
        return slice(idx[0], idx[0] + len(idx))
    return np.array(idx)


def tone_state_orders(poly: PolynomialSystem, f_hz, n_max: int, *,
                      _generic: bool = False) -> np.ndarray:
    """Harmonic phasors of the order-n state terms ``z_n`` for the unit tone ``u = sin(wt)``.

    Parameters
    ----------
    poly : PolynomialSystem
        Expansion to order ``>= n_max`` for the terms up to ``n_max`` to be complete (orders
        above ``poly.order`` are those of the truncated system).
    f_hz : array_like, shape (F,)
        Input frequencies [Hz], positive.
    n_max : int
        Highest order computed.

    Returns
    -------
    ndarray of complex, shape (n_max, F, n_max + 1, n_states)
        ``X[n - 1, :, m]`` with ``z_n(t) = X_0/2 + sum_m Re(X_m e^{j m w t})`` (convention of
        (3.10)), in scaled state units per scaled input unit^n; harmonics of the other parity
        than n, and ``m > n``, are exactly 0.  For the amplitude ``A`` multiply order n by
        ``(A / poly.scaling.input)^n``.
    """
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    if f.ndim != 1 or np.any(f <= 0):
        raise ValueError("frequencies must be a 1-d array of positive values")
    if not (isinstance(n_max, (int, np.integer)) and n_max >= 1):
        raise ValueError(f"n_max must be a positive integer, got {n_max!r}")
    F, n_st = f.size, poly.n
    M = 2 * (n_max + 1)  # > 2 n_max: products of degree <= n_max are sampled without aliasing
    theta = 2 * np.pi * np.arange(M) / M
    harm = np.arange(M // 2 + 1)
    w = 2 * np.pi * f
    R = np.linalg.inv(1j * harm[None, :, None, None] * w[:, None, None, None] * np.eye(n_st)
                      - poly.A1)  # (F, M/2 + 1, n, n) resolvents per harmonic
    act = poly.states
    a = act.size
    if a == 2 and not _generic:
        return _two_state_orders(poly, R, theta, harm, n_max)
    monos = _all_monomials(a, n_max)
    index = {m: i for i, m in enumerate(monos)}
    # recursion of each monomial of degree >= 2, z^alpha = z_i z^(alpha - e_i) with i its first
    # variable, grouped by (degree, i); each group's monomials and bases as index arrays
    groups: dict[tuple[int, int], tuple[list[int], list[int]]] = {}
    for m in monos:
        if sum(m) >= 2:
            i = next(j for j, e in enumerate(m) if e)
            g = groups.setdefault((sum(m), i), ([], []))
            g[0].append(index[m])
            g[1].append(index[tuple(e - (j == i) for j, e in enumerate(m))])
    plan = [(deg, i, _as_slice(k), _as_slice(base)) for (deg, i), (k, base) in groups.items()]
    # nonlinear coefficients on the monomial list
    coef = np.zeros((n_st, len(monos)))
    for expo, coeffs in poly.monomials[:n_max - 1]:  # degree > n_max: no order <= n_max
        for row, c in zip(expo, coeffs.T, strict=True):
            coef[:, index[tuple(int(e) for e in row)]] += c
    # z_n(theta + pi) = (-1)^n z_n(theta) (harmonics of n's parity only), and so for every
    # product of order n: the products are formed on the first half period only
    Mh = M // 2
    FM = F * Mh
    degree = np.array([sum(m) for m in monos])
    # P[n][alpha] = [z_a^alpha]_n on the half period; zero unless deg(alpha) <= n
    P = [np.zeros((int(np.sum(degree <= n)), FM)) for n in range(n_max + 1)]
    X = np.zeros((n_max, F, n_max + 1, n_st), dtype=complex)
    parity = (harm[None, :] - np.arange(1, n_max + 1)[:, None]) % 2 == 0
    for n in range(1, n_max + 1):
        if n == 1:
            rhs = poly.B[None, None, :] * np.sin(theta)[None, :, None] * np.ones((F, 1, 1))
        else:
            Pn = P[n]
            for deg, i, k, base in plan:
                if deg > n:
                    continue
                # [z^alpha]_n = sum_{l=1}^{n-deg+1} [z_i]_l [z^base]_(n-l)
                for lo in range(1, n - deg + 2):
                    Pn[k] += P[lo][i] * P[n - lo][base]
            half = (coef[:, :Pn.shape[0]] @ Pn).reshape(n_st, F, Mh).transpose(1, 2, 0)
            rhs = np.concatenate([half, (-1) ** n * half], axis=1)
        Xh = np.fft.rfft(rhs, axis=1)  # (F, M/2 + 1, n)
        keep = parity[n - 1] & (harm <= n)
        Zh = np.where(keep[None, :, None], np.einsum("fhij,fhj->fhi", R, Xh), 0.0)
        zn = np.fft.irfft(Zh, n=M, axis=1)  # (F, M, n)
        P[n][:a] = zn[:, :Mh, act].transpose(2, 0, 1).reshape(a, FM)
        X[n - 1] = 2.0 / M * Zh[:, :n_max + 1]
    return X


def _solve_order(rhs, R, harm, n, M, n_max):
    """Harmonics of z_n from the sampled right-hand side (F, M, n_states): solve each harmonic
    of n's parity with its resolvent; returns (samples (F, M, n), phasors (F, n_max + 1, n))."""
    Xh = np.fft.rfft(rhs, axis=1)
    keep = ((harm - n) % 2 == 0) & (harm <= n)
    Zh = np.where(keep[None, :, None], np.einsum("fhij,fhj->fhi", R, Xh), 0.0)
    return np.fft.irfft(Zh, n=M, axis=1), 2.0 / M * Zh[:, :n_max + 1]


def _two_state_orders(poly: PolynomialSystem, R, theta, harm, n_max: int) -> np.ndarray:
    """:func:`tone_state_orders` for two states in nonlinear terms, u = z[states[0]] and
    v = z[states[1]], in nested (Horner) form: the field is ``H_0`` with
    ``H_i = Q_i(u) + v H_{i+1}``, ``Q_i(u) = sum_j c_ij u^j``, and every power-series product
    is one vectorized Cauchy sum over the orders (the same numbers as the monomial recursion,
    a few array operations per order instead of one per monomial and order)."""
    F, M = R.shape[0], theta.size
    n_st = poly.n
    rows = np.flatnonzero(np.any([np.any(c != 0, axis=1) for _, c in poly.monomials], axis=0)) \
        if poly.monomials else np.array([], dtype=int)
    I = n_max + 1  # powers of v (and of u): 0..n_max
    c = np.zeros((rows.size, I, I))  # c[r, i, j]: coefficient of v^i u^j in row rows[r]
    for expo, coeffs in poly.monomials[:n_max - 1]:
        for (e0, e1), col in zip(expo, coeffs.T, strict=True):
            c[:, int(e1), int(e0)] += col[rows]
    FM = F * M
    U = np.zeros((I, n_max + 1, FM))  # U[j, n] = [u^j]_n
    U[0, 0] = 1.0
    Hs = np.zeros((I + 1, rows.size, n_max + 1, FM))  # Hs[i, :, n] = [H_i]_n; H_I = 0
    Hs[:I, :, 0] = c[:, :, 0].T[:, :, None]
    V = np.zeros((n_max + 1, FM))  # V[n] = v_n
    X = np.zeros((n_max, F, n_max + 1, n_st), dtype=complex)
    ui, vi = poly.states
    for n in range(1, n_max + 1):
        if n == 1:
            rhs = poly.B[None, None, :] * np.sin(theta)[None, :, None] * np.ones((F, 1, 1))
        else:
            # [u^j]_n = sum_{l=1}^{n-1} u_l [u^(j-1)]_(n-l), j = 2..n
            lo = np.arange(1, n)
            U[2:n + 1, n] = np.einsum("lx,jlx->jx", U[1, lo], U[1:n, n - lo])
            # [H_0]_n = sum_j c_0j [u^j]_n + sum_{l=1}^{n-1} v_l [H_1]_(n-l)
            h0 = np.einsum("rj,jx->rx", c[:, 0, 2:n + 1], U[2:n + 1, n]) \
                + np.einsum("lx,rlx->rx", V[lo], Hs[1][:, n - lo])
            rhs = np.zeros((F, M, n_st))
            rhs[:, :, rows] = h0.reshape(rows.size, F, M).transpose(1, 2, 0)
        zn, X[n - 1] = _solve_order(rhs, R, harm, n, M, n_max)
        U[1, n] = zn[:, :, ui].reshape(FM)
        V[n] = zn[:, :, vi].reshape(FM)
        # [Q_i]_n for every i, then [H_i]_n = [Q_i]_n + sum_{l=1}^{n} v_l [H_(i+1)]_(n-l)
        q = np.einsum("rij,jx->irx", c[:, :, 1:n + 1], U[1:n + 1, n])
        lo = np.arange(1, n + 1)
        Hs[1:I, :, n] = q[1:] + np.einsum("lx,irlx->irx", V[lo], Hs[2:I + 1][:, :, n - lo])
    return X
