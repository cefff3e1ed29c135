"""Harmonic output spectra of single-tone inputs, thesis (3.10)-(3.11).

For ``u(t) = A sin(w t)`` write ``u = Re(U e^{j w t})`` with ``U = -j A``.  The order-n term of
the Volterra series contributes at the harmonic ``m = 2p - n`` (p probes at ``+w``, ``n - p`` at
``-w``)

    Y_n(j m w) = 1/2^(n-1) * binom(n, p) * H_n(+jw x p, -jw x (n-p)) U^p conj(U)^(n-p),   (3.10)

and ``Y(j m w) = sum_{n <= N} Y_n(j m w)`` (3.11).  Convention (that of (3.10)):
``y(t) = Y(0)/2 + sum_{m >= 1} Re(Y(j m w) e^{j m w t})``, i.e. ``Y(0)`` is *twice* the mean
and ``|Y(j m w)|`` the amplitude of harmonic m -- the same as a one-sided DFT ``2/M sum_i y_i
e^{-j 2 pi m i / M}`` over one period.

Convergence: the series is only summed where the linear estimate of the tone's spool and
pressure excursions lies inside the polydisc of convergence of the orifice's Taylor series
(``k |x_s| < pi/2``, ``|p_c - p_ceq| < min(p_seq, p_req)``).  Tones outside are reported
(``converges == False``, and :class:`SeriesDivergenceError` if asked), never silently summed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from camless.volterra.gfrf import gfrf, state_gfrf
from camless.volterra.taylor import PolynomialSystem

__all__ = ["HarmonicSpectra", "SeriesDivergenceError", "harmonic_spectra", "radius_ratio"]


class SeriesDivergenceError(ValueError):
    """A tone drives the state beyond the radius of convergence of the Taylor series."""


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
        where the series does not converge.
    Y_by_order : ndarray of complex, shape (N, K, F, N + 1)
        Contribution ``Y_n`` of each order n = 1..N (so that partial sums over n give the
        spectra truncated at lower orders).
    radius_ratio : ndarray, shape (K, F)
        Linear estimate of the excursion relative to the radius of convergence (< 1 converges).
    order : int
        Truncation order N.
    """

    f_hz: np.ndarray
    amplitude: np.ndarray
    Y: np.ndarray
    Y_by_order: np.ndarray
    radius_ratio: np.ndarray
    order: int

    @property
    def converges(self) -> np.ndarray:
        """Boolean (K, F): the tone is inside the radius of convergence."""
        return self.radius_ratio < 1.0

    def truncated(self, order: int) -> np.ndarray:
        """``Y`` summed to order ``order <= N`` only, shape (K, F, N + 1)."""
        if not 1 <= order <= self.order:
            raise ValueError(f"order must be in 1..{self.order}, got {order}")
        Y = self.Y_by_order[:order].sum(axis=0)
        return np.where(self.converges[..., None], Y, np.nan)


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


def harmonic_spectra(poly: PolynomialSystem, f_hz, amplitude, *, order: int | None = None,
                     on_divergence: str = "flag", kernel=None) -> HarmonicSpectra:
    """Harmonic output spectra Y(0), Y(jw), ..., Y(jNw) of single tones, (3.10)-(3.11).

    Parameters
    ----------
    poly : PolynomialSystem
        Taylor model (3.37) to order >= ``order``.
    f_hz : array_like, shape (F,)
        Input frequencies [Hz], positive.
    amplitude : array_like, shape (K,)
        Input amplitudes [m], positive.
    order : int, optional
        Truncation order N (default ``poly.order``).
    on_divergence : {"flag", "raise"}
        What to do with tones outside the radius of convergence: set their ``Y`` to NaN and
        report them in ``radius_ratio`` / ``converges``, or raise :class:`SeriesDivergenceError`.
    kernel : callable, optional
        ``kernel(f_tuple_hz) -> H_n`` for one tuple, to evaluate (3.10) with another GFRF method
        (e.g. the literal Carleman formula); default: vectorized harmonic probing.

    Returns
    -------
    HarmonicSpectra
    """
    N = poly.order if order is None else int(order)
    if not 1 <= N <= poly.order:
        raise ValueError(f"truncation order N = {N} must be in 1..{poly.order} (the Taylor order)")
    if on_divergence not in ("flag", "raise"):
        raise ValueError(f"on_divergence must be 'flag' or 'raise', got {on_divergence!r}")
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    amp = np.atleast_1d(np.asarray(amplitude, dtype=float))
    if np.any(f <= 0) or np.any(amp <= 0):
        raise ValueError("frequencies and amplitudes must be positive")
    ratio = radius_ratio(poly, f, amp)
    if on_divergence == "raise" and np.any(ratio >= 1):
        k, i = np.unravel_index(np.argmax(ratio), ratio.shape)
        raise SeriesDivergenceError(
            f"{int(np.sum(ratio >= 1))} tone(s) exceed the radius of convergence of the orifice "
            f"series (worst: A = {amp[k] * 1e3:.3g} mm, f = {f[i]:.4g} Hz, ratio "
            f"{ratio[k, i]:.3g}); the order-{N} Volterra series cannot be summed there")
    sc = poly.scaling
    U = -1j * amp / sc.input  # scaled input phasor of A sin(wt)
    Yn = np.zeros((N, amp.size, f.size, N + 1), dtype=complex)
    for n in range(1, N + 1):
        for p in range((n + 1) // 2, n + 1):
            m = 2 * p - n
            tup = np.concatenate([np.repeat(f[:, None], p, 1), np.repeat(-f[:, None], n - p, 1)],
                                 axis=1)
            if kernel is None:
                H = gfrf(poly, tup)
            else:
                H = np.array([kernel(t) for t in tup])
            weight = math.comb(n, p) / 2 ** (n - 1) * U**p * np.conj(U) ** (n - p)
            Yn[n - 1, :, :, m] = weight[:, None] * H[None, :] * sc.output
    Y = Yn.sum(axis=0)
    Y = np.where((ratio < 1)[..., None], Y, np.nan)
    return HarmonicSpectra(f_hz=f, amplitude=amp, Y=Y, Y_by_order=Yn, radius_ratio=ratio,
                           order=N)
