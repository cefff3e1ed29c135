"""Linear dynamic block from phase alone: SK iteration on T(jw) = G(jw) / G(-jw), (3.65)-(3.75).

With ``G = B / A`` (3.48), ``A`` monic of degree ``n`` and ``B`` monic of degree ``m`` (the
thesis's ``b_m = 1``), ``T(s) = D(-s) / D(s)`` with ``D(s) = A(s) B(-s)`` of degree ``n + m``
(3.74), and the measurement is ``T(jw_k) = exp(2 j phi_k)`` with ``phi_k`` the phase (3.65)
(a phase known only modulo pi, since the real bracket of (3.63)/(3.64) may be negative, gives the
same ``T``).  The all-pass ``T`` is fitted by Sanathanan-Koerner (SK) iteration: iteration ``i``
solves the linear least-squares problem

    min_d  sum_k |D_i(-j w_k) - T_k D_i(j w_k)|^2 / |D_{i-1}(j w_k)|^2,      D_0 = 1,

over the real coefficients of ``D_i`` (leading coefficient fixed to 1: ``T`` does not depend on
the scale of ``D``).  At a fixed point ``D_i = D_{i-1}`` this weighted equation error equals the
output error (3.75) ``sum_k |T_hat - T_k|^2``, but the fixed point is not in general the
minimizer of (3.75): with noisy phases it is biased (:func:`polish_allpass` removes the bias by
Gauss-Newton on (3.75) itself).  Frequencies are scaled by ``w_0 = max w_k`` so that the regressor
stays well conditioned.  **Stopping rule:** stop when the largest change of a (scaled)
coefficient is at most ``tol`` times the largest coefficient, or after ``max_iter`` iterations
(then the result is marked not converged and is not used).

Pole/zero assignment (the text after (3.74)): the roots of ``D`` are the poles of ``G`` and the
negated zeros of ``G``.  For a stable, minimum-phase ``G`` the left-half-plane roots are the
poles and the right-half-plane roots, negated, the zeros; a root on the imaginary axis, or fewer
poles than zeros (non-causal ``G``), cannot be assigned: :class:`PhaseSplitError`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["LinearBlock", "OrderSelection", "PhaseSplitError", "SKResult", "fit_linear_block",
           "polish_allpass", "select_orders", "sk_allpass", "split_allpass", "wrapped_phase_error"]


class PhaseSplitError(ValueError):
    """The roots of the fitted T cannot be split into a stable, minimum-phase, causal G."""


@dataclass(frozen=True)
class LinearBlock:
    """``G(s) = prod(s - z_i) / prod(s - p_i)`` (3.48) with monic numerator, s in rad/s.

    Attributes
    ----------
    poles : ndarray of complex, shape (n,)
        Left-half-plane poles [rad/s].
    zeros : ndarray of complex, shape (m,)
        Left-half-plane zeros [rad/s].
    """

    poles: np.ndarray
    zeros: np.ndarray

    @property
    def n(self) -> int:
        return int(self.poles.size)

    @property
    def m(self) -> int:
        return int(self.zeros.size)

    @property
    def numerator(self) -> np.ndarray:
        """``[b_m = 1, b_{m-1}, ..., b_0]`` (descending powers of s)."""
        return np.atleast_1d(np.real(np.poly(self.zeros)))

    @property
    def denominator(self) -> np.ndarray:
        """``[1, a_{n-1}, ..., a_0]`` (descending powers of s)."""
        return np.atleast_1d(np.real(np.poly(self.poles)))

    def __call__(self, s) -> np.ndarray:
        """``G(s)`` for complex ``s`` [rad/s] (any shape), from the factored form."""
        s = np.asarray(s, dtype=complex)
        num = np.ones_like(s)
        for z in self.zeros:
            num = num * (s - z)
        den = np.ones_like(s)
        for p in self.poles:
            den = den * (s - p)
        return num / den

    def response(self, f_hz) -> np.ndarray:
        """``G(j 2 pi f)``."""
        return self(2j * np.pi * np.asarray(f_hz, dtype=float))


@dataclass(frozen=True)
class SKResult:
    """Outcome of :func:`sk_allpass`.

    Attributes
    ----------
    d : ndarray, shape (d + 1,)
        Coefficients of ``D`` in the scaled variable ``s / omega_scale``, ascending, ``d[-1]=1``.
    omega_scale : float
    roots : ndarray of complex
        Roots of ``D`` [rad/s].
    iterations : int
    converged : bool
    cost : float
        Output error ``sum |T_hat - T|^2`` (3.75) at the result.
    """

    d: np.ndarray
    omega_scale: float
    roots: np.ndarray
    iterations: int
    converged: bool
    cost: float


def _powers(x: np.ndarray, degree: int) -> np.ndarray:
    return x[:, None] ** np.arange(degree + 1)[None, :]


def sk_allpass(omega, T, degree: int, *, max_iter: int = 100, tol: float = 1e-12,
               omega_scale: float | None = None) -> SKResult:
    """Fit ``T(jw) = D(-jw) / D(jw)`` with ``deg D = degree`` by SK iteration (module docstring).

    Parameters
    ----------
    omega : array_like, shape (K,)
        Frequencies [rad/s], positive.
    T : array_like of complex, shape (K,)
        Measured ``T(j w_k)`` (3.74), unit modulus.
    degree : int
        ``n + m`` >= 1.
    """
    w = np.asarray(omega, dtype=float)
    T = np.asarray(T, dtype=complex)
    if degree < 1:
        raise ValueError("degree must be >= 1")
    if w.size < degree:
        raise ValueError(f"{w.size} frequencies cannot determine a degree-{degree} all-pass")
    w0 = float(np.max(w)) if omega_scale is None else float(omega_scale)
    sp = _powers(1j * w / w0, degree)            # (j w)^i
    sm = _powers(-1j * w / w0, degree)           # (-j w)^i
    R = sm - T[:, None] * sp                      # residual e_k = sum_i d_i R_ki
    A, b = R[:, :-1], -R[:, -1]
    weight = np.ones(w.size)
    d = np.zeros(degree + 1)
    d[-1] = 1.0
    converged = False
    it = 0
    while it < max_iter:
        it += 1
        Aw, bw = A * weight[:, None], b * weight
        x, *_ = np.linalg.lstsq(np.vstack([Aw.real, Aw.imag]), np.concatenate([bw.real, bw.imag]),
                                rcond=None)
        d_new = np.append(x, 1.0)
        change = np.max(np.abs(d_new - d))
        d = d_new
        Dp = sp @ d
        weight = 1.0 / np.abs(Dp)
        if change <= tol * max(1.0, np.max(np.abs(d))):
            converged = True
            break
    That = (sm @ d) / (sp @ d)
    roots = np.roots(d[::-1]) * w0
    return SKResult(d=d, omega_scale=w0, roots=roots, iterations=it, converged=converged,
                    cost=float(np.sum(np.abs(That - T) ** 2)))


def polish_allpass(res: SKResult, omega, T) -> SKResult:
    """Gauss-Newton (Levenberg-Marquardt) on the output error (3.75) started from SK's result.

    SK's fixed point minimizes a weighted equation error, not (3.75) itself, and is biased when
    the phases are noisy; a few Newton-type steps from it reach the least-squares optimum that
    (3.66) describes, without the initial-guess problem the thesis notes.  Same scaling and
    leading coefficient as :func:`sk_allpass`.
    """
    from scipy.optimize import least_squares

    w = np.asarray(omega, dtype=float)
    T = np.asarray(T, dtype=complex)
    deg = res.d.size - 1
    sp = _powers(1j * w / res.omega_scale, deg)
    sm = _powers(-1j * w / res.omega_scale, deg)

    def resid(x):
        d = np.append(x, 1.0)
        e = (sm @ d) / (sp @ d) - T
        return np.concatenate([e.real, e.imag])

    sol = least_squares(resid, res.d[:-1], method="lm", xtol=1e-14, ftol=1e-14, gtol=1e-14)
    d = np.append(sol.x, 1.0)
    return SKResult(d=d, omega_scale=res.omega_scale, roots=np.roots(d[::-1]) * res.omega_scale,
                    iterations=res.iterations, converged=res.converged and sol.success,
                    cost=float(2 * sol.cost))


def split_allpass(roots, *, axis_rtol: float = 1e-9) -> LinearBlock:
    """Assign the roots of ``D`` to the poles and zeros of a stable, minimum-phase ``G``.

    Raises
    ------
    PhaseSplitError
        If a root lies on the imaginary axis (within ``axis_rtol`` of its modulus) or there
        are more zeros than poles.
    """
    r = np.asarray(roots, dtype=complex)
    on_axis = np.abs(r.real) <= axis_rtol * np.maximum(np.abs(r), 1e-300)
    if np.any(on_axis):
        raise PhaseSplitError(f"T has root(s) {r[on_axis]} on the imaginary axis: neither a "
                              "stable pole nor a minimum-phase zero of G")
    poles = r[r.real < 0]
    zeros = -r[r.real > 0]
    if zeros.size > poles.size:
        raise PhaseSplitError(f"T's roots give {poles.size} stable poles and {zeros.size} "
                              "minimum-phase zeros: G would not be causal (n < m)")
    order = np.lexsort((poles.imag, poles.real))
    zorder = np.lexsort((zeros.imag, zeros.real))
    return LinearBlock(poles=poles[order], zeros=zeros[zorder])


def wrapped_phase_error(block: LinearBlock, omega, phi) -> np.ndarray:
    """Phase error of ``G`` against measured ``phi``, modulo pi, in (-pi/2, pi/2] [rad]."""
    G = block(1j * np.asarray(omega, dtype=float))
    return 0.5 * np.angle(np.exp(2j * (np.angle(G) - np.asarray(phi))))


def fit_linear_block(omega, phi, degree: int, *, max_iter: int = 100, tol: float = 1e-12,
                     polish: bool = False) -> tuple[LinearBlock, SKResult]:
    """SK fit of ``T = exp(2 j phi)`` (3.74)-(3.75) and the pole/zero assignment.

    With ``polish`` the SK result is refined by :func:`polish_allpass` before the assignment.

    Raises
    ------
    PhaseSplitError
        If the roots cannot be assigned, or SK did not converge within ``max_iter``.
    """
    T = np.exp(2j * np.asarray(phi, dtype=float))
    res = sk_allpass(omega, T, degree, max_iter=max_iter, tol=tol)
    if not res.converged:
        raise PhaseSplitError(f"SK iteration of degree {degree} did not converge in "
                              f"{max_iter} iterations")
    if polish:
        res = polish_allpass(res, omega, T)
    return split_allpass(res.roots), res


@dataclass(frozen=True)
class OrderSelection:
    """Validation curve of the model order and the choice made from it.

    Attributes
    ----------
    degree, n, m : ndarray of int, shape (D,)
        ``n + m`` tried and the split found (-1 if none).
    train_rms, validation_rms : ndarray, shape (D,)
        RMS wrapped phase error on the fitting and on the held-out tones [rad]; NaN if the fit
        failed.
    iterations : ndarray of int, shape (D,)
    status : list of str
        "ok" or why the degree was rejected.
    chosen : int
        Index of the chosen degree.
    """

    degree: np.ndarray
    n: np.ndarray
    m: np.ndarray
    train_rms: np.ndarray
    validation_rms: np.ndarray
    iterations: np.ndarray
    status: list
    chosen: int


def select_orders(omega_train, phi_train, omega_val, phi_val, max_degree: int, *,
                  parsimony: float = 0.05, atol: float = 1e-9, max_iter: int = 100,
                  tol: float = 1e-12, polish: bool = False) -> OrderSelection:
    """Choose ``n + m`` (and with it ``(n, m)``) by the phase error on held-out tones.

    Every degree ``1..max_degree`` is fitted on the training tones; the chosen one is the
    smallest whose held-out RMS phase error is within ``(1 + parsimony)`` of the best plus
    ``atol`` [rad] (so that fits exact to rounding are not told apart by rounding).

    Raises
    ------
    PhaseSplitError
        If no degree gives an assignable, converged fit.
    """
    rows = []
    for deg in range(1, max_degree + 1):
        try:
            block, res = fit_linear_block(omega_train, phi_train, deg, max_iter=max_iter, tol=tol,
                                          polish=polish)
        except (PhaseSplitError, ValueError, np.linalg.LinAlgError) as exc:
            rows.append((deg, -1, -1, np.nan, np.nan, 0, str(exc)))
            continue
        tr = float(np.sqrt(np.mean(wrapped_phase_error(block, omega_train, phi_train) ** 2)))
        va = float(np.sqrt(np.mean(wrapped_phase_error(block, omega_val, phi_val) ** 2)))
        rows.append((deg, block.n, block.m, tr, va, res.iterations, "ok"))
    val = np.array([r[4] for r in rows])
    if not np.any(np.isfinite(val)):
        raise PhaseSplitError("no model order 1.." + str(max_degree) + " gives a stable, "
                              "minimum-phase G: " + "; ".join(r[6] for r in rows))
    best = np.nanmin(val)
    ok = np.flatnonzero(np.isfinite(val) & (val <= (1 + parsimony) * best + atol))
    chosen = int(ok[0])
    return OrderSelection(
        degree=np.array([r[0] for r in rows]), n=np.array([r[1] for r in rows]),
        m=np.array([r[2] for r in rows]), train_rms=np.array([r[3] for r in rows]),
        validation_rms=val, iterations=np.array([r[5] for r in rows]),
        status=[r[6] for r in rows], chosen=chosen)
