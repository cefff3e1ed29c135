"""Harmonic extraction from sine-sweep records: DC and harmonics 1..4 with a noise estimate.

Each record is cut into its whole periods (period ``p`` spans samples
``round(p n) .. round((p + 1) n) - 1``, ``n = f_s / f``; the clock need not hold an integer number
of samples per period).  In every period the output is fitted by linear least squares (normal
equations: over a whole period the columns are nearly orthogonal) with DC and harmonics ``1..K``
(``K = n_fit_harmonics`` >= the harmonics reported, so that the unreported ones do not leak into
them on a non-integer window), in the convention of (3.10):

    y(t) ~ Y_0 / 2 + sum_m Re(Y_m e^{j m w t}),      Y_0 = twice the mean.

The tone's harmonics are the mean over its periods, rotated so that the input reads
``u = |U| sin(w t)`` (``U = -j |U|``, the convention of the Volterra spectra (3.10)-(3.11)).
Two noise estimates per harmonic are kept: the period-to-period scatter (standard error of the
mean over periods; needs >= 3 periods) and the off-harmonic residual of the fits
(``2 sigma / sqrt(N)`` for white noise of standard deviation ``sigma`` over ``N`` samples).
``noise`` is the scatter where there are >= 3 periods, else the residual estimate.

A record is periodic-steady if no harmonic moves between its first and last period by more than
``steady_rel_tol |Y_1| + steady_sigma sqrt(2) sigma_period`` (``sigma_period`` the residual
noise of one period's coefficients): a transient still decaying, a drifting offset or a changing
amplitude fails; noise alone passes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from camless.identification.records import RecordError, ToneRecord

__all__ = ["ExtractionSettings", "HarmonicSet", "extract_harmonics", "tone_harmonics"]


@dataclass(frozen=True)
class ExtractionSettings:
    """Settings of the harmonic extraction.

    Attributes
    ----------
    n_harmonics : int
        Highest harmonic reported (4: (3.53)-(3.62) reach 4 omega).
    n_fit_harmonics : int
        Harmonics fitted per period (>= n_harmonics).
    steady_rel_tol : float
        Allowed first-to-last-period change relative to |Y_1|, beyond noise.
    steady_sigma : float
        Allowed change in units of the per-period coefficient noise.
    """

    n_harmonics: int = 4
    n_fit_harmonics: int = 8
    steady_rel_tol: float = 1e-3
    steady_sigma: float = 6.0

    def __post_init__(self) -> None:
        if not (1 <= self.n_harmonics <= self.n_fit_harmonics):
            raise ValueError("need 1 <= n_harmonics <= n_fit_harmonics")
        if not (self.steady_rel_tol > 0 and self.steady_sigma > 0):
            raise ValueError("steady_rel_tol and steady_sigma must be positive")


@dataclass(frozen=True)
class HarmonicSet:
    """Harmonics of every tone of a sweep.

    Attributes
    ----------
    label : ndarray of str, shape (T,)
    f_hz, amplitude_m : ndarray, shape (T,)
        Tone frequency and commanded amplitude.
    U : ndarray of complex, shape (T,)
        Measured input fundamental, ``-j |U|`` after the rotation [m].
    Y : ndarray of complex, shape (T, H + 1)
        Output harmonics 0..H [m], same time origin as ``U``.
    noise, noise_scatter, noise_residual : ndarray, shape (T, H + 1)
        Standard error of each harmonic [m] (see module docstring); scatter is NaN with < 3
        periods.
    periods : ndarray of int, shape (T,)
    drift : ndarray, shape (T,)
        Largest first-to-last-period change of a harmonic over |Y_1| [-].
    """

    label: np.ndarray
    f_hz: np.ndarray
    amplitude_m: np.ndarray
    U: np.ndarray
    Y: np.ndarray
    noise: np.ndarray
    noise_scatter: np.ndarray
    noise_residual: np.ndarray
    periods: np.ndarray
    drift: np.ndarray

    @property
    def omega(self) -> np.ndarray:
        return 2 * np.pi * self.f_hz

    @property
    def phase(self) -> np.ndarray:
        """Phase of the linear block (3.65): angle(Y_1) - angle(U) [rad]."""
        return np.angle(self.Y[:, 1] / self.U)

    @classmethod
    def from_artifact(cls, art) -> HarmonicSet:
        """From a ``harmonics.h5`` artifact (camless.artifacts.Artifact)."""
        return cls(label=np.asarray(art["label"], dtype=object), f_hz=art["f"],
                   amplitude_m=art["amplitude"], U=art["U"], Y=art["Y"], noise=art["noise"],
                   noise_scatter=art["noise_scatter"], noise_residual=art["noise_residual"],
                   periods=art["periods"], drift=art["drift"])

    def subset(self, mask) -> HarmonicSet:
        m = np.asarray(mask)
        return HarmonicSet(*(getattr(self, f)[m] for f in self.__dataclass_fields__))


def _design(t: np.ndarray, w: float, K: int) -> np.ndarray:
    """Columns ``1, cos(m w t), sin(m w t)``, m = 1..K, shape (N, 2K + 1)."""
    X = np.empty((t.size, 2 * K + 1))
    X[:, 0] = 1.0
    ph = np.outer(t * w, np.arange(1, K + 1))
    X[:, 1::2] = np.cos(ph)
    X[:, 2::2] = np.sin(ph)
    return X


def _period_fit(X: np.ndarray, x: np.ndarray):
    """Least squares of ``x`` on the columns of ``X`` (normal equations: the columns are close
    to orthogonal over a whole period); returns ``(Y_0..Y_K, sigma)``."""
    G = X.T @ X
    try:
        coef = np.linalg.solve(G, X.T @ x)
    except np.linalg.LinAlgError:
        raise RecordError("too few samples per period for the fitted harmonics") from None
    if np.linalg.cond(G) > 1e8:
        raise RecordError("too few samples per period for the fitted harmonics")
    resid = x - X @ coef
    dof = max(x.size - X.shape[1], 1)
    sigma = math.sqrt(float(resid @ resid) / dof)
    K = (X.shape[1] - 1) // 2
    Y = np.empty(K + 1, dtype=complex)
    Y[0] = 2.0 * coef[0]
    Y[1:] = coef[1::2] - 1j * coef[2::2]
    return Y, sigma


def tone_harmonics(rec: ToneRecord, settings: ExtractionSettings, where: str = ""):
    """Harmonics of one record; returns ``(U, Y, noise_scatter, noise_residual, P, drift)``.

    Raises
    ------
    RecordError
        If the record is not periodic-steady or has too few samples per period.
    """
    H, K = settings.n_harmonics, settings.n_fit_harmonics
    n = rec.samples_per_period
    K = min(K, max(H, int(n / 2) - 2))
    P = rec.whole_periods
    w = 2 * np.pi * rec.f_hz
    Ys, Us, sig = [], [], []
    n_used = int(round(P * n))
    X_all = _design(np.arange(n_used) / rec.sample_rate_hz, w, K)
    for p in range(P):
        i0, i1 = int(round(p * n)), int(round((p + 1) * n))
        X = X_all[i0:i1]
        try:
            Yp, s = _period_fit(X, rec.y[i0:i1])
            Up, _ = _period_fit(X, rec.u[i0:i1])
        except RecordError as exc:
            raise RecordError(f"{where}tone {rec.label!r}: {exc} ({n:.3g} samples per "
                              "period)") from None
        Ys.append(Yp[: H + 1])
        Us.append(Up[1])
        sig.append(s / math.sqrt(i1 - i0))
    Ys = np.array(Ys)
    U1 = np.mean(Us)
    if abs(U1) == 0:
        raise RecordError(f"{where}tone {rec.label!r}: the input has no component at "
                          f"{rec.f_hz:g} Hz")
    Y = Ys.mean(axis=0)
    sig_p = float(np.median(sig))                       # per-period sigma / sqrt(n)
    change = np.abs(Ys[-1] - Ys[0]).max()
    drift = change / abs(Y[1]) if abs(Y[1]) > 0 else np.inf
    threshold = (settings.steady_rel_tol * abs(Y[1])
                 + settings.steady_sigma * math.sqrt(2) * 2 * sig_p)
    if change > threshold:
        raise RecordError(f"{where}tone {rec.label!r}: not periodic-steady: a harmonic changes "
                          f"by {drift:.3g} of |Y1| between the first and the last of {P} periods "
                          f"(allowed {threshold / abs(Y[1]):.3g})")
    # rotate to u = |U| sin(w t): U -> -j |U|
    rot = np.exp(-1j * (np.angle(U1) + np.pi / 2))
    Y = Y * rot ** np.arange(H + 1)
    U = -1j * abs(U1)
    N = int(round(P * n))
    resid_sigma = float(np.median(np.array(sig) * np.sqrt(n)))
    noise_res = np.full(H + 1, 2 * resid_sigma / math.sqrt(N))
    if P >= 3:
        scatter = np.abs(Ys - Ys.mean(axis=0))
        noise_sc = np.sqrt((scatter ** 2).sum(axis=0) / (P - 1) / P)
    else:
        noise_sc = np.full(H + 1, np.nan)
    return U, Y, noise_sc, noise_res, P, drift


def extract_harmonics(records: list[ToneRecord], settings: ExtractionSettings | None = None,
                      source: str = "") -> HarmonicSet:
    """Harmonics of every record, sorted by (amplitude, frequency).

    Parameters
    ----------
    records : list of ToneRecord
    settings : ExtractionSettings, optional
    source : str
        File name for error messages.
    """
    st = ExtractionSettings() if settings is None else settings
    where = f"{source}: " if source else ""
    rows = []
    for rec in records:
        rows.append((rec, *tone_harmonics(rec, st, where)))
    rows.sort(key=lambda r: (r[0].amplitude_m, r[0].f_hz))
    sc = np.array([r[3] for r in rows])
    res = np.array([r[4] for r in rows])
    P = np.array([r[5] for r in rows])
    noise = np.where((P >= 3)[:, None], sc, res)
    return HarmonicSet(
        label=np.array([r[0].label for r in rows], dtype=object),
        f_hz=np.array([r[0].f_hz for r in rows]),
        amplitude_m=np.array([r[0].amplitude_m for r in rows]),
        U=np.array([r[1] for r in rows]), Y=np.array([r[2] for r in rows]),
        noise=noise, noise_scatter=sc, noise_residual=res, periods=P,
        drift=np.array([r[6] for r in rows]))
