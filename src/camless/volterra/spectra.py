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
   computed as well, and the tail ratio (:func:`tail_ratio`)

       tail_ratio = max( ||Y_{N+1}|| / ||Y_{N-1}||,  ||Y_{N+2}|| / ||Y_N|| ),
       ||Y_n|| = sqrt( sum_{m=0}^{n} |Y_n(j m w)|^2 )

   (each order against the one two below, i.e. of the same parity, which feeds the same
   harmonics; ``||Y_n||`` the root-sum-square over the harmonics of order n's contribution;
   the first ratio is omitted for N = 1; 0/0 counts as 0, x/0 as infinite) must stay below
   ``max_tail_ratio``;
3. the state trajectory the order-N series predicts stays in the plant's valid region
   (``p_r < p_c < p_s``, piston not below its seat, ``x_p > 0``): ``in_valid_region``.

Tones failing any of them are reported (``reported == False``, with the reason in the arrays,
and :class:`SeriesDivergenceError` if asked), never silently summed.

Truncation error of a reported harmonic (:func:`truncation_error_estimate`): harmonic m
receives only the orders n >= m of m's parity.  With n1 the first such order above N, the error
of the order-N sum is estimated a posteriori by the geometric tail that continues the next two
omitted terms,

    E_N(m) = |Y_{n1}(jmw)| / (1 - rho),   rho = |Y_{n1+2}(jmw)| / |Y_{n1}(jmw)|

(infinite for rho >= 1), which needs the orders up to N + 4.  :func:`adaptive_spectra` picks per
tone the smallest N whose estimate puts every harmonic within a relative target and stores the
estimate beside each harmonic; a harmonic no order brings within the target is flagged.

The terms are computed order by order for the single tone (:mod:`camless.volterra.tone_series`),
equal to (3.10) with the GFRFs of :mod:`camless.volterra.gfrf` (``method="probing"``) to
round-off.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from camless.volterra.gfrf import state_gfrf
from camless.volterra.taylor import PolynomialSystem
from camless.volterra.tone_series import tone_state_orders

__all__ = ["AdaptiveSpectra", "HarmonicSpectra", "SeriesDivergenceError", "adaptive_spectra",
           "describe_tone", "harmonic_spectra", "radius_ratio", "tail_ratio",
           "truncation_error_estimate"]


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
        :func:`tail_ratio` at N; NaN if the tail was not computed.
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


def _state_terms(poly: PolynomialSystem, f: np.ndarray, U: np.ndarray, n_max: int,
                 method: str = "tones") -> np.ndarray:
    """Scaled state phasors of each order's contribution, (3.10) applied to the state GFRFs:
    shape (n_max, K, F, n_max + 1, n_states), harmonic m = 2p - n of order n.

    ``method="tones"``: :func:`~camless.volterra.tone_series.tone_state_orders` (fast, any
    order); ``"probing"``: (3.10) with the harmonic-probing state GFRFs (orders <= 8)."""
    if method == "tones":
        Z = tone_state_orders(poly, f, n_max)  # unit sine: U = -j
        amp = (U / -1j).real  # scaled amplitudes
        powers = amp[None, :] ** np.arange(1, n_max + 1)[:, None]  # (n_max, K)
        return powers[:, :, None, None, None] * Z[:, None]
    if method != "probing":
        raise ValueError(f"method must be 'tones' or 'probing', got {method!r}")
    X = np.zeros((n_max, U.size, f.size, n_max + 1, poly.n), dtype=complex)
    for n, m, tup, weight in _probes(f, U, n_max):
        G = state_gfrf(poly, tup)  # (F, n_states)
        X[n - 1, :, :, m, :] = weight[:, None, None] * G[None, :, :]
    return X


def _ratio(num: np.ndarray, den: np.ndarray) -> np.ndarray:
    """``num / den`` with 0/0 = 0 (an order that vanishes with its predecessor) and x/0 = inf."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(den > 0, num / den, np.where(num > 0, np.inf, 0.0))


#: a term smaller than this fraction of the tone's first-order term is round-off: it counts as 0
#: in the tail ratio and the error estimate (the tone series is exact to ~1e-16 of the largest
#: term; without the floor, ratios of round-off read as a tail that does not shrink)
ROUNDOFF = 1e-12


def _above_roundoff(size: np.ndarray) -> np.ndarray:
    """Sizes of orders 1, 2, ... (first axis) with those below ``ROUNDOFF`` x order 1 set to 0."""
    return np.where(size >= ROUNDOFF * size[:1], size, 0.0)


def tail_ratio(Y_by_order: np.ndarray, order: int) -> np.ndarray:
    """Tail ratio of the order-N series (module docstring, item 2):

    ``max(||Y_{N+1}|| / ||Y_{N-1}||, ||Y_{N+2}|| / ||Y_N||)``, ``||Y_n||`` the root-sum-square
    over all harmonics of order n's contribution; the first ratio omitted for N = 1; 0/0 = 0,
    x/0 = inf; a size below ``ROUNDOFF`` times order 1's counts as 0.

    Parameters
    ----------
    Y_by_order : ndarray of complex, shape (>= N + 2, ..., H)
        Contributions of orders 1, 2, ... with every harmonic they have (H >= N + 3).
    order : int
        N.
    """
    Yn = np.asarray(Y_by_order)
    N = int(order)
    if not 1 <= N <= Yn.shape[0] - 2:
        raise ValueError(f"the tail ratio of order {N} needs orders up to {N + 2}, "
                         f"got {Yn.shape[0]}")
    size = _above_roundoff(np.sqrt((np.abs(Yn) ** 2).sum(axis=-1)))
    tail = _ratio(size[N + 1], size[N - 1])
    if N >= 2:
        tail = np.maximum(tail, _ratio(size[N], size[N - 2]))
    return tail


def _first_omitted(order: int, harmonic: int) -> int:
    """The first order n > N that contributes to harmonic m (n >= m, n - m even)."""
    n = order + 1
    while (n - harmonic) % 2 or n < harmonic:
        n += 1
    return n


def truncation_error_estimate(Y_by_order: np.ndarray, order: int,
                              harmonics: int) -> np.ndarray:
    """A-posteriori truncation error of the order-N sum of harmonics 0..H (module docstring).

    ``E_N(m) = |Y_{n1}(jmw)| / (1 - rho)``, ``rho = |Y_{n1+2}(jmw)| / |Y_{n1}(jmw)|``, with n1
    the first order above N of m's parity (and >= m): the geometric tail continuing the next two
    omitted terms; ``inf`` where rho >= 1 (0/0 = 0, x/0 = inf as for the tail ratio; a term below
    ``ROUNDOFF`` times the tone's first-order fundamental counts as 0).

    Parameters
    ----------
    Y_by_order : ndarray of complex, shape (>= N + 4, ..., >= H + 1)
        Contributions of orders 1, 2, ...
    order : int
        N.
    harmonics : int
        H.

    Returns
    -------
    ndarray, shape (..., H + 1)
        Estimated ``|Y_true(jmw) - Y_N(jmw)|`` in the units of ``Y_by_order``.
    """
    Yn = np.asarray(Y_by_order)
    out = np.empty(Yn.shape[1:-1] + (harmonics + 1,))
    floor = ROUNDOFF * np.abs(Yn[0, ..., 1])
    for m in range(harmonics + 1):
        n1 = _first_omitted(order, m)
        if n1 + 2 > Yn.shape[0]:
            raise ValueError(f"the error estimate of harmonic {m} at order {order} needs "
                             f"orders up to {n1 + 2}, got {Yn.shape[0]}")
        t1, t2 = (np.where(np.abs(Yn[j, ..., m]) >= floor, np.abs(Yn[j, ..., m]), 0.0)
                  for j in (n1 - 1, n1 + 1))
        rho = _ratio(t2, t1)
        with np.errstate(divide="ignore", invalid="ignore"):
            out[..., m] = np.where(rho < 1, t1 / (1 - rho), np.inf)
    return out


def _waveform_extremes(X: np.ndarray, n_points: int = 128) -> tuple[np.ndarray, np.ndarray]:
    """Min and max over one period (``n_points`` samples) of ``X0/2 + sum_m Re(X_m e^{j m
    theta})`` for harmonic phasors ``X`` of shape (..., M + 1), M < n_points / 2."""
    if X.shape[-1] - 1 >= n_points // 2:
        raise ValueError(f"{X.shape[-1] - 1} harmonics need more than {n_points} samples")
    wave = np.fft.irfft(X * (n_points / 2), n=n_points, axis=-1)
    return wave.min(axis=-1), wave.max(axis=-1)


def _valid_region(poly: PolynomialSystem, Xsum: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Does the predicted state (harmonic phasors ``Xsum``, shape (..., M + 1, n_states),
    scaled) stay in the valid region?  Returns (valid, smallest piston position [m])."""
    sc = poly.scaling
    xp_lo, _ = _waveform_extremes(Xsum[..., 0] * sc.state[0])
    pc_lo, pc_hi = _waveform_extremes(Xsum[..., 2] * sc.state[2])
    b = poly.bounds
    min_x_p = b["x_peq"] + xp_lo
    return (min_x_p > 0.0) & (pc_hi < b["p_seq"]) & (pc_lo > -b["p_req"]), min_x_p


def harmonic_spectra(poly: PolynomialSystem, f_hz, amplitude, *, order: int | None = None,
                     on_divergence: str = "flag", kernel=None, tail_check: bool = False,
                     max_tail_ratio: float = 0.5, method: str = "tones") -> HarmonicSpectra:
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
    method : {"tones", "probing"}
        How the terms of (3.10) are computed: order by order for the tone
        (:mod:`camless.volterra.tone_series`), or with the harmonic-probing GFRFs; equal to
        round-off.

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
    X = _state_terms(poly, f, U, N + extra, method)
    Yall = (X @ poly.C) * sc.output  # (N + extra, K, F, N + extra + 1)
    Yn = Yall[:N, :, :, :N + 1].copy()
    if kernel is not None:  # the same (3.10) with another GFRF method
        for n, m, tup, weight in _probes(f, U, N):
            H = np.array([kernel(t) for t in tup])
            Yn[n - 1, :, :, m] = weight[:, None] * H[None, :] * sc.output
    tail = np.full(ratio.shape, np.nan)
    if tail_check:
        tail = tail_ratio(Yall, N)
    valid, min_x_p = _valid_region(poly, X[:N, :, :, :N + 1].sum(axis=0))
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


@dataclass(frozen=True)
class AdaptiveSpectra:
    """Harmonic spectra with the truncation order chosen per tone by the error estimate.

    Attributes
    ----------
    f_hz : ndarray, shape (F,)
    amplitude : ndarray, shape (K,)
    Y : ndarray of complex, shape (K, F, H + 1)
        ``Y(j m w)``, m = 0..H, summed to the tone's :attr:`order` [m]; NaN where the tone is
        not reported.
    order : ndarray of int, shape (K, F)
        Truncation order N chosen for the tone (:func:`adaptive_spectra`).
    error_estimate : ndarray, shape (K, F, H + 1)
        :func:`truncation_error_estimate` at the chosen order [m]; NaN where not reported.
    meets_target : ndarray of bool, shape (K, F, H + 1)
        ``error_estimate <= target * |Y|`` (False where not reported): a harmonic with False is
        drawn hollow, with its estimate.
    Y_by_order : ndarray of complex, shape (N_max + 4, K, F, H + 1)
        Contribution of every order 1..N_max + 4 (not masked).
    error_by_order, tail_by_order : ndarray, shapes (N_max, K, F, H + 1), (N_max, K, F)
        Error estimate and :func:`tail_ratio` of the order-N sum for every N = 1..N_max.
    valid_by_order : ndarray of bool, shape (N_max, K, F)
        The order-N prediction stays in the valid region.
    radius_ratio : ndarray, shape (K, F)
    tail_ratio : ndarray, shape (K, F)
        Largest :func:`tail_ratio` over n = ``min_order..order`` (what :attr:`converges`
        judges).
    in_valid_region : ndarray of bool, shape (K, F)
        At the chosen order.
    min_x_p_m : ndarray, shape (K, F)
        Smallest predicted piston position at the chosen order [m].
    min_order, max_order : int
        Range of N searched.
    target : float
        Relative error target of the estimate.
    max_tail_ratio : float
    """

    f_hz: np.ndarray
    amplitude: np.ndarray
    Y: np.ndarray
    order: np.ndarray
    error_estimate: np.ndarray
    meets_target: np.ndarray
    Y_by_order: np.ndarray
    error_by_order: np.ndarray
    tail_by_order: np.ndarray
    valid_by_order: np.ndarray
    radius_ratio: np.ndarray
    tail_ratio: np.ndarray
    in_valid_region: np.ndarray
    min_x_p_m: np.ndarray
    min_order: int
    max_order: int
    target: float
    max_tail_ratio: float

    @property
    def converges(self) -> np.ndarray:
        """(K, F): inside the radius and the tail ratio below ``max_tail_ratio`` at every n in
        ``min_order..order``."""
        return (self.radius_ratio < 1.0) & (self.tail_ratio < self.max_tail_ratio)

    @property
    def reported(self) -> np.ndarray:
        """(K, F): converges and the order-N prediction stays in the valid region."""
        return self.converges & self.in_valid_region

    @property
    def converges_by_order(self) -> np.ndarray:
        """(N_max, K, F): the order-N sum could be reported (radius, tail at N, valid region)."""
        return ((self.radius_ratio < 1.0)[None] & (self.tail_by_order < self.max_tail_ratio)
                & self.valid_by_order)

    def problems(self) -> list[str]:
        """One line per tone not reported, and per harmonic outside the target, with why."""
        out = []
        for k, i in np.argwhere(~self.reported):
            out.append(f"A = {self.amplitude[k] * 1e3:.4g} mm, f = {self.f_hz[i]:.4g} Hz: "
                       f"withheld (no order {self.min_order}..{self.max_order} can be summed): "
                       f"{describe_tone(self, k, i)}")
        for k, i in np.argwhere(self.reported & ~self.meets_target.all(axis=-1)):
            bad = np.flatnonzero(~self.meets_target[k, i])
            rel = self.error_estimate[k, i, bad] / np.abs(self.Y[k, i, bad])
            out.append(f"A = {self.amplitude[k] * 1e3:.4g} mm, f = {self.f_hz[i]:.4g} Hz: "
                       f"at N = {self.order[k, i]} harmonic(s) {bad.tolist()} estimated "
                       f"{', '.join(f'{r:.2g}' for r in rel)} off (target {self.target:g})")
        return out


def adaptive_spectra(poly: PolynomialSystem, f_hz, amplitude, *, harmonics: int,
                     min_order: int, max_order: int, target: float,
                     max_tail_ratio: float = 0.5) -> AdaptiveSpectra:
    """Harmonic spectra (3.10)-(3.11) summed per tone to the smallest order that is accurate.

    For every tone the orders 1..``max_order + 4`` are computed; for each N in
    ``min_order..max_order`` the tone could be reported at N if its linear excursion is inside
    the radius of convergence, ``tail_ratio(n) < max_tail_ratio`` for n = ``min_order..N`` and
    the order-N prediction stays in the valid region.  The chosen N is the smallest reportable
    one at which the error estimate of every harmonic 0..H is at most ``target`` times its
    magnitude; if there is none,
    the reportable N with the smallest worst relative estimate (its harmonics beyond the target
    are flagged in ``meets_target``); if no N is reportable the tone is withheld.

    Parameters
    ----------
    poly : PolynomialSystem
        Expansion to order ``>= max_order + 4``.
    f_hz, amplitude : array_like, shapes (F,), (K,)
        Tones [Hz], [m], positive.
    harmonics : int
        H: harmonics 0..H are summed and judged (H <= min_order).
    min_order, max_order : int
        Range of the truncation order N.
    target : float
        Relative error target, in (0, 1).
    max_tail_ratio : float
        In (0, 1); the order-N sum is reportable only if ``tail_ratio(n)`` is below it for every
        n in ``min_order..N`` (the orders up to N + 2 are seen to shrink).
    """
    if not (1 <= harmonics <= min_order <= max_order):
        raise ValueError(f"need 1 <= harmonics <= min_order <= max_order, got {harmonics}, "
                         f"{min_order}, {max_order}")
    n_max = max_order + 4
    if poly.order < n_max:
        raise ValueError(f"max_order {max_order} needs the Taylor expansion to order "
                         f"{n_max} (max_order + 4 for the error estimate), got {poly.order}")
    if not 0 < target < 1 or not 0 < max_tail_ratio < 1:
        raise ValueError(f"target and max_tail_ratio must be in (0, 1), got {target!r}, "
                         f"{max_tail_ratio!r}")
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    amp = np.atleast_1d(np.asarray(amplitude, dtype=float))
    if np.any(f <= 0) or np.any(amp <= 0):
        raise ValueError("frequencies and amplitudes must be positive")
    sc = poly.scaling
    ratio = radius_ratio(poly, f, amp)
    X = _state_terms(poly, f, -1j * amp / sc.input, n_max)  # (n_max, K, F, n_max + 1, n)
    Yall = (X @ poly.C) * sc.output  # (n_max, K, F, n_max + 1)
    Xcum = np.cumsum(X, axis=0)
    partial = np.cumsum(Yall[..., :harmonics + 1], axis=0)
    K, F, H1 = amp.size, f.size, harmonics + 1
    err = np.full((max_order, K, F, H1), np.inf)
    tail = np.full((max_order, K, F), np.inf)
    valid = np.zeros((max_order, K, F), dtype=bool)
    min_xp = np.zeros((max_order, K, F))
    for N in range(1, max_order + 1):
        err[N - 1] = truncation_error_estimate(Yall, N, harmonics)
        tail[N - 1] = tail_ratio(Yall, N)
        valid[N - 1], min_xp[N - 1] = _valid_region(poly, Xcum[N - 1, ..., :N + 1, :])
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(np.abs(partial[:max_order]) > 0, err / np.abs(partial[:max_order]),
                       np.inf)
    worst = rel.max(axis=-1)  # (N_max, K, F)
    Ns = np.arange(1, max_order + 1)[:, None, None]
    # the tail shrinks at every n = min_order..N: the orders up to N + 2 are seen to converge
    shrinking = np.cumprod((tail < max_tail_ratio) | (Ns < min_order), axis=0).astype(bool)
    window = (Ns >= min_order) & (ratio < 1.0)[None] & shrinking & valid
    good = window & (worst <= target)
    chosen = np.where(good.any(axis=0), np.argmax(good, axis=0),
                      np.where(window.any(axis=0),
                               np.argmin(np.where(window, worst, np.inf), axis=0),
                               min_order - 1))  # (K, F), N - 1
    kk, ii = np.meshgrid(np.arange(K), np.arange(F), indexing="ij")
    Y = partial[chosen, kk, ii]
    est = err[chosen, kk, ii]
    rep = window[chosen, kk, ii]
    meets = rep[..., None] & (est <= target * np.abs(Y))
    return AdaptiveSpectra(
        f_hz=f, amplitude=amp, Y=np.where(rep[..., None], Y, np.nan), order=chosen + 1,
        error_estimate=np.where(rep[..., None], est, np.nan), meets_target=meets,
        Y_by_order=Yall[..., :H1], error_by_order=err, tail_by_order=tail,
        valid_by_order=valid, radius_ratio=ratio,
        tail_ratio=np.where(Ns >= min_order, tail, 0.0).max(axis=0, where=Ns <= chosen + 1,
                                                            initial=0.0),
        in_valid_region=valid[chosen, kk, ii], min_x_p_m=min_xp[chosen, kk, ii],
        min_order=int(min_order),
        max_order=int(max_order), target=float(target), max_tail_ratio=float(max_tail_ratio))
