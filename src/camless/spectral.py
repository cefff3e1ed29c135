"""Spectra of sampled signals: DFT amplitude spectra, harmonics, and the short-time Fourier
transform with a Gaussian window, thesis (4.11)-(4.12).

Amplitude convention: a component ``a cos(2 pi f t + phi)`` appears with magnitude ``a`` (the DC
component with its mean), so that time traces and spectra read in the same unit.
"""

from __future__ import annotations

import numpy as np

__all__ = ["amplitude_spectrum", "gaussian_window", "harmonics", "stft"]


def amplitude_spectrum(x, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
    """One-sided DFT amplitude spectrum ``|X_m|`` of ``x`` sampled at ``dt_s``.

    Returns
    -------
    f : ndarray
        Frequencies ``m / (N dt)`` [Hz].
    A : ndarray
        ``2 |DFT_m| / N`` (``|DFT_0| / N`` at DC) [unit of x].
    """
    x = np.asarray(x, dtype=float)
    N = x.size
    X = np.fft.rfft(x) / N
    X[1:] *= 2.0
    if N % 2 == 0:
        X[-1] /= 2.0
    return np.fft.rfftfreq(N, dt_s), np.abs(X)


def harmonics(x, dt_s: float, f0_hz: float, n_harmonics: int, t0_s: float = 0.0) -> np.ndarray:
    """Complex amplitudes of harmonics ``m = 0..n_harmonics`` of ``f0_hz`` over the window.

    ``X_m = (2 / N) sum_n x_n exp(-j 2 pi m f0 t_n)`` (``1/N`` at ``m = 0``), ``t_n = t0 + n dt``
    (phases relative to ``t = 0``); exact when the window spans an integer number of periods.
    """
    x = np.asarray(x, dtype=float)
    t = t0_s + np.arange(x.size) * dt_s
    m = np.arange(n_harmonics + 1)
    X = np.exp(-2j * np.pi * np.outer(m, t) * f0_hz) @ x / x.size
    X[1:] *= 2.0
    return X


def gaussian_window(t, width_s: float) -> np.ndarray:
    """Gaussian window ``a(t) = exp(-t^2 / (2 width^2))``, ``a(0) = 1`` as (4.11) requires."""
    t = np.asarray(t, dtype=float)
    return np.exp(-0.5 * (t / width_s) ** 2)


def stft(x, dt_s: float, times_s, f_hz, width_s: float, *, reach: float = 6.0) -> np.ndarray:
    """Short-time Fourier transform (4.11) with a Gaussian window, as amplitudes.

    ``Y(t, f) = sum_n x_n a(t - t_n) exp(-j 2 pi f t_n) dt``, normalized by ``int a = width
    sqrt(2 pi)`` and doubled (not at DC), so that a stationary ``a cos(2 pi f t)`` reads ``a`` at
    ``f``.  The window is cut at ``reach * width`` (``a < 1.6e-8`` beyond 6 widths).

    Parameters
    ----------
    x : array_like, shape (N,)
        Samples at ``t_n = n dt``.
    times_s : array_like, shape (T,)
        Window centres [s].
    f_hz : array_like, shape (F,)
        Analysis frequencies [Hz].
    width_s : float
        Standard deviation of the Gaussian window [s].

    Returns
    -------
    ndarray of complex, shape (T, F)
    """
    x = np.asarray(x, dtype=float)
    f = np.asarray(f_hz, dtype=float)
    tc = np.atleast_1d(np.asarray(times_s, dtype=float))
    half = int(np.ceil(reach * width_s / dt_s))
    out = np.zeros((tc.size, f.size), dtype=complex)
    norm = width_s * np.sqrt(2.0 * np.pi)
    scale = np.where(f == 0.0, 1.0, 2.0)
    for i, c in enumerate(tc):
        k = int(round(c / dt_s))
        lo, hi = max(k - half, 0), min(k + half + 1, x.size)
        tn = np.arange(lo, hi) * dt_s
        seg = x[lo:hi] * gaussian_window(c - tn, width_s)
        out[i] = np.exp(-2j * np.pi * np.outer(f, tn)) @ seg * dt_s / norm * scale
    return out
