"""Harmonic output spectra of single-tone inputs, thesis (3.10)-(3.11).

For ``u(t) = A sin(w t)`` write ``u = Re(U e^{j w t})`` with ``U = -j A``.  The order-n term of
the Volterra series contributes at the harmonic ``m = 2p - n`` (p probes at ``+w``, ``n - p`` at
``-w``)

    Y_n(j m w) = 1/2^(n-1) * binom(n, p) * H_n(+jw x p, -jw x (n-p)) U^p conj(U)^(n-p),   (3.10)

and ``Y(j m w) = sum_{n <= N} Y_n(j m w)`` (3.11).  Convention (that of (3.10)):
``y(t) = Y(0)/2 + sum_{m >= 1} Re(Y(j m w) e^{j m w t})``, i.e. ``Y(0)`` is *twice* the mean
and ``|Y(j m w)|`` the amplitude of harmonic m -- the same as a one-sided DFT ``2/M sum_i y_i
e^{-j 2 pi m i / M}`` over one period.

What is reported: a tone's spectrum is summed (and not NaN) only where

1. the linear estimate of its spool and pressure excursions lies inside the polydisc of
   convergence of the orifice's Taylor series (``k |x_s| < pi/2``, ``|p_c - p_ceq| <
   min(p_seq, p_req)``): ``radius_ratio < 1``, a necessary condition;
2. the Volterra series itself is seen to converge: the order-(N+1) and order-(N+2) terms are
   computed as well, and the ratio of the size of each order's contribution to the one two
   orders below (same parity) must stay below ``max_tail_ratio`` (``tail_ratio``; a geometric
   tail with that ratio bounds the truncation error by about ratio / (1 - ratio) of the last
   term kept);
3. the state trajectory the order-N series predicts stays in the plant's valid region
   (``p_r < p_c < p_s``, piston not below its seat, ``x_p > 0``): ``in_valid_region``.

Tones failing any of them are reported (``reported == False``, with the reason in the arrays,
and :class:`SeriesDivergenceError` if asked), never silently summed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from camless.volterra.gfrf import state_gfrf
from camless.volterra.taylor import PolynomialSystem

__all__ = ["HarmonicSpectra", "SeriesDivergenceError", "describe_tone", "harmonic_spectra",
           "radius_ratio"]


class SeriesDivergenceError(ValueError):
    """A tone cannot be summed: beyond the radius of convergence, a tail that does not shrink,
    or a predicted trajectory outside the plant's valid region."""


@dataclass(frozen=True)
class HarmonicSpectra:
    """Harmonic output spectra of single tones.

    Attributes
    ----------
    f_hz : ndarray, shape (F,)
        Input frequencies [Hz].
    amplitude : ndarray, shape (K,)
        Input amplitudes A of ``u = A sin(2 pi f t)`` [m].
    Y : ndarray of complex, shape (K, F, N + 1)
        ``Y(j m w)`` for harmonics m = 0..N [m], convention of (3.10) (module docstring); NaN
        where the tone is not reported.
    Y_by_order : ndarray of complex, shape (N, K, F, N + 1)
        Contribution ``Y_n`` of each order n = 1..N (so that partial sums over n give the
        spectra truncated at lower orders); not masked -- use :attr:`reported` or
        :meth:`truncated`.
    radius_ratio : ndarray, shape (K, F)
        Linear estimate of the excursion relative to the radius of convergence (< 1 needed).
    tail_ratio : ndarray, shape (K, F)
        ``max(|Y_{N+1}| / |Y_{N-1}|, |Y_{N+2}| / |Y_N|)`` with ``|Y_n|`` the root-sum-square over
        harmonics of order n's contribution (``|Y_{N-1}|`` omitted for N = 1); NaN if the
        tail was not computed.
    in_valid_region : ndarray of bool, shape (K, F)
        The order-N prediction of ``x_p(t)`` and ``p_c(t)`` stays in the valid region.
    min_x_p_m : ndarray, shape (K, F)
        Smallest predicted piston position ``x_peq + min_t (x_p - x_peq)`` [m].
    order : int
        Truncation order N.
    max_tail_ratio : float
        Threshold on ``tail_ratio``.
    """

    f_hz: np.ndarray
    amplitude: np.ndarray
    Y: np.ndarray
    Y_by_order: np.ndarray
    radius_ratio: np.ndarray
    tail_ratio: np.ndarray
    in_valid_region: np.ndarray
    min_x_p_m: np.ndarray
    order: int
    max_tail_ratio: float

    @property
    def converges(self) -> np.ndarray:
        """Boolean (K, F): inside the radius of convergence, and the tail (where computed)
        shrinks fast enough."""
        tail_ok = ~(self.tail_ratio >= self.max_tail_ratio)  # NaN (not computed) passes
        return (self.radius_ratio < 1.0) & tail_ok

    @property
    def reported(self) -> np.ndarray:
        """Boolean (K, F): the series converges and its prediction stays in the valid region."""
        return self.converges & self.in_valid_region

    def problems(self) -> list[str]:
        """One line per tone that is not reported, with the reason (as
        :meth:`camless.actuator.simulate.SweepResult.problems`)."""
        return [f"A = {self.amplitude[k] * 1e3:.4g} mm, f = {self.f_hz[i]:.4g} Hz: order-"
                f"{self.order} series not summed: {describe_tone(self, k, i)}"
                for k, i in np.argwhere(~self.reported)]

    def truncated(self, order: int) -> np.ndarray:
        """``Y`` summed to order ``order <= N`` only, shape (K, F, N + 1); NaN where not
        reported."""
        if not 1 <= order <= self.order:
            raise ValueError(f"order must be in 1..{self.order}, got {order}")
        Y = self.Y_by_order[:order].sum(axis=0)
        return np.where(self.reported[..., None], Y, np.nan)


def radius_ratio(poly: PolynomialSystem, f_hz, amplitude) -> np.ndarray:
    """Linear estimate of each tone's excursion over the radius of convergence, shape (K, F).

    ``max(|x_s| / (pi / (2k)), |p_c - p_ceq| / min(p_seq, p_req))`` with the excursion
    amplitudes ``|G_1(j w)| A`` of the first-order state GFRF.
    """
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    amp = np.atleast_1d(np.asarray(amplitude, dtype=float))
    G1 = np.abs(state_gfrf(poly, f[:, None]))  # (F, n), scaled state per scaled input
    sc = poly.scaling
    scale = amp[:, None] / sc.input
    xs = G1[None, :, 3] * scale * sc.state[3]
    pc = G1[None, :, 2] * scale * sc.state[2]
    return np.maximum(xs / poly.radius["x_s"], pc / poly.radius["p_c"])


def _probes(f: np.ndarray, U: np.ndarray, n_max: int):
    """The terms of (3.10) up to order ``n_max``: ``(n, m, tuples, weight)`` with harmonic
    ``m = 2p - n``, the frequency tuples (F, n) of p probes at +f and n - p at -f, and the
    weight ``binom(n, p) / 2^(n-1) U^p conj(U)^(n-p)`` per amplitude (K,)."""
    for n in range(1, n_max + 1):
        for p in range((n + 1) // 2, n + 1):
            tup = np.concatenate([np.repeat(f[:, None], p, 1), np.repeat(-f[:, None], n - p, 1)],
                                 axis=1)
            weight = math.comb(n, p) / 2 ** (n - 1) * U**p * np.conj(U) ** (n - p)
            yield n, 2 * p - n, tup, weight


def _state_terms(poly: PolynomialSystem, f: np.ndarray, U: np.ndarray,
                 n_max: int) -> np.ndarray:
    """Scaled state phasors of each order's contribution, (3.10) applied to the state GFRFs:
    shape (n_max, K, F, n_max + 1, n_states), harmonic m = 2p - n of order n."""
    X = np.zeros((n_max, U.size, f.size, n_max + 1, poly.n), dtype=complex)
    for n, m, tup, weight in _probes(f, U, n_max):
        G = state_gfrf(poly, tup)  # (F, n_states)
        X[n - 1, :, :, m, :] = weight[:, None, None] * G[None, :, :]
    return X


def _ratio(num: np.ndarray, den: np.ndarray) -> np.ndarray:
    """``num / den`` with 0/0 = 0 (an order that vanishes with its predecessor) and x/0 = inf."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(den > 0, num / den, np.where(num > 0, np.inf, 0.0))


def _waveform_extremes(X: np.ndarray, n_points: int = 128) -> tuple[np.ndarray, np.ndarray]:
    """Min and max over one period of ``X0/2 + sum_m Re(X_m e^{j m theta})`` for harmonic
    phasors ``X`` of shape (..., M + 1)."""
    M = X.shape[-1] - 1
    theta = 2 * np.pi * np.arange(n_points) / n_points
    basis = np.exp(1j * np.outer(np.arange(M + 1), theta))  # (M + 1, P)
    wave = np.real(X[..., 1:, None] * basis[1:]).sum(axis=-2) + np.real(X[..., :1]) / 2
    return wave.min(axis=-1), wave.max(axis=-1)


def harmonic_spectra(poly: PolynomialSystem, f_hz, amplitude, *, order: int | None = None,
                     on_divergence: str = "flag", kernel=None, tail_check: bool = False,
                     max_tail_ratio: float = 0.5) -> HarmonicSpectra:
    """Harmonic output spectra Y(0), Y(jw), ..., Y(jNw) of single tones, (3.10)-(3.11).

    Parameters
    ----------
    poly : PolynomialSystem
        Taylor model (3.37) to order >= ``order`` (>= ``order + 2`` with ``tail_check``).
    f_hz : array_like, shape (F,)
        Input frequencies [Hz], positive.
    amplitude : array_like, shape (K,)
        Input amplitudes [m], positive.
    order : int, optional
        Truncation order N (default ``poly.order``, or ``poly.order - 2`` with
        ``tail_check``).
    on_divergence : {"flag", "raise"}
        What to do with tones that are not reported (module docstring): set their ``Y`` to NaN
        and say why in ``radius_ratio``, ``tail_ratio`` and ``in_valid_region``, or raise
        :class:`SeriesDivergenceError`.
    kernel : callable, optional
        ``kernel(f_tuple_hz) -> H_n`` for one tuple, to evaluate (3.10) with another GFRF method
        (e.g. the literal Carleman formula); default: vectorized harmonic probing.
    tail_check : bool
        Also compute orders N+1 and N+2 and judge the series' convergence by them (about 10x
        the cost of the order-4 spectra: order 6 has 2^6 probe subsets).
    max_tail_ratio : float
        Largest accepted ``tail_ratio``.

    Returns
    -------
    HarmonicSpectra
    """
    extra = 2 if tail_check else 0
    N = poly.order - extra if order is None else int(order)
    if not 1 <= N <= poly.order - extra:
        raise ValueError(f"truncation order N = {N} must be in 1..{poly.order - extra} (the "
                         f"Taylor order {poly.order}" + (" minus 2 for the tail check)"
                                                         if tail_check else ")"))
    if on_divergence not in ("flag", "raise"):
        raise ValueError(f"on_divergence must be 'flag' or 'raise', got {on_divergence!r}")
    if not 0 < max_tail_ratio < 1:
        raise ValueError(f"max_tail_ratio must be in (0, 1), got {max_tail_ratio!r}")
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    amp = np.atleast_1d(np.asarray(amplitude, dtype=float))
    if np.any(f <= 0) or np.any(amp <= 0):
        raise ValueError("frequencies and amplitudes must be positive")
    ratio = radius_ratio(poly, f, amp)
    sc = poly.scaling
    U = -1j * amp / sc.input  # scaled input phasor of A sin(wt)
    X = _state_terms(poly, f, U, N + extra)
    Yall = (X @ poly.C) * sc.output  # (N + extra, K, F, N + extra + 1)
    Yn = Yall[:N, :, :, :N + 1].copy()
    if kernel is not None:  # the same (3.10) with another GFRF method
        for n, m, tup, weight in _probes(f, U, N):
            H = np.array([kernel(t) for t in tup])
            Yn[n - 1, :, :, m] = weight[:, None] * H[None, :] * sc.output
    tail = np.full(ratio.shape, np.nan)
    if tail_check:
        size = np.sqrt((np.abs(Yall) ** 2).sum(axis=-1))  # (N + 2, K, F), |Y_n|
        tail = _ratio(size[N + 1], size[N - 1])
        if N >= 2:
            tail = np.maximum(tail, _ratio(size[N], size[N - 2]))
    # the order-N prediction of the physical state deviations
    Xsum = X[:N, :, :, :N + 1].sum(axis=0)  # (K, F, N + 1, n_states)
    xp_lo, _ = _waveform_extremes(Xsum[..., 0] * sc.state[0])
    pc_lo, pc_hi = _waveform_extremes(Xsum[..., 2] * sc.state[2])
    b = poly.bounds
    min_x_p = b["x_peq"] + xp_lo
    valid = (min_x_p > 0.0) & (pc_hi < b["p_seq"]) & (pc_lo > -b["p_req"])
    spec = HarmonicSpectra(f_hz=f, amplitude=amp, Y=Yn.sum(axis=0), Y_by_order=Yn,
                           radius_ratio=ratio, tail_ratio=tail, in_valid_region=valid,
                           min_x_p_m=min_x_p, order=N, max_tail_ratio=float(max_tail_ratio))
    bad = ~spec.reported
    if on_divergence == "raise" and bad.any():
        k, i = np.argwhere(bad)[0]
        raise SeriesDivergenceError(
            f"{int(bad.sum())} tone(s) cannot be summed by the order-{N} Volterra series "
            f"(first: A = {amp[k] * 1e3:.3g} mm, f = {f[i]:.4g} Hz: {describe_tone(spec, k, i)})")
    return replace(spec, Y=np.where(bad[..., None], np.nan, spec.Y))


def describe_tone(spec: HarmonicSpectra, k: int, i: int) -> str:
    """Why tone (amplitude k, frequency i) is or is not reported, in words."""
    why = []
    if not spec.radius_ratio[k, i] < 1:
        why.append(f"linear spool/pressure excursion {spec.radius_ratio[k, i]:.3g} x the "
                   f"radius of convergence")
    if spec.tail_ratio[k, i] >= spec.max_tail_ratio:
        why.append(f"orders N+1, N+2 shrink only by {spec.tail_ratio[k, i]:.3g} (limit "
                   f"{spec.max_tail_ratio:g})")
    if not spec.in_valid_region[k, i]:
        why.append(f"predicted trajectory leaves the valid region (min x_p "
                   f"{spec.min_x_p_m[k, i] * 1e3:.3g} mm)")
    return "; ".join(why) if why else "reported"
