"""Thesis claims of the analytic Volterra model (section 3.3.2), computed from artifact arrays.

Each function takes the arrays stored by the stages (GFRF grids, spectra, sweeps) and returns
``{claim_id: value}``; ids match ``data/volterra/thesis_claims.csv``.
"""

from __future__ import annotations

import numpy as np

from camless.volterra.gfrf import ridge_summary

__all__ = ["chosen_order_claims", "correspondence_claims", "fundamental_amplitude_claims",
           "h2_antidiagonal_claims", "h2_peak_claims", "h3_peak_claims", "harmonic_peak_claims",
           "normalized_fundamental_ratio"]


def _grid_peak(f1_hz, f2_hz, values, prefix: str) -> dict[str, float]:
    mag = np.abs(np.asarray(values))
    i, j = np.unravel_index(np.argmax(mag), mag.shape)
    f1, f2 = float(np.asarray(f1_hz)[i]), float(np.asarray(f2_hz)[j])
    return {f"{prefix}_peak_abs_f1": abs(f1), f"{prefix}_peak_f1_plus_f2": f1 + f2}


def h2_peak_claims(f1_hz, f2_hz, h2) -> dict[str, float]:
    """Location of the largest ``|H2(j w1, j w2)|`` (Fig. 3.5b: "near (25 Hz, -25 Hz)").

    Parameters
    ----------
    f1_hz, f2_hz : ndarray, shapes (F1,), (F2,)
        Grid axes [Hz].
    h2 : ndarray, shape (F1, F2)

    Returns
    -------
    dict
        ``h2_peak_abs_f1`` = ``|f1|`` at the peak [Hz], ``h2_peak_f1_plus_f2`` = ``f1 + f2`` at
        the peak [Hz] (0 on the anti-diagonal, where (3.10) feeds Y(0)).
    """
    return _grid_peak(f1_hz, f2_hz, h2, "h2")


def h3_peak_claims(f1_hz, f2_hz, h3_slice) -> dict[str, float]:
    """Location of the largest ``|H3(j w1, j w2, j w3)|`` on the slice at ``f3`` near the
    resonance (Fig. 3.5c: peaks "near (25 Hz, -25 Hz, 25 Hz) and (-25 Hz, 25 Hz, 25 Hz)").

    Returns ``h3_peak_abs_f1`` and ``h3_peak_f1_plus_f2`` [Hz] as :func:`h2_peak_claims`.
    """
    return _grid_peak(f1_hz, f2_hz, h3_slice, "h3")


def correspondence_claims(relative_median: dict[str, np.ndarray], order: int,
                          nonlinear=(0, 2, 3, 4)) -> dict[str, float]:
    """How well the order-N spectra match simulation (Fig. 3.6: "good correspondence").

    Parameters
    ----------
    relative_median : dict of str to ndarray (N, H)
        Per simulated orifice (``"sharp"``, ``"tanh"``), the median over frequency of
        ``|Y_model - Y_sim| / |Y_sim|`` per truncation order and harmonic
        (:class:`~camless.volterra.compare.HarmonicErrors`).
    order : int
        Truncation order N whose errors are claimed.
    nonlinear : tuple of int
        Harmonics summarized by the worst median.

    Returns
    -------
    dict
        ``spectra_match_<orifice>_orifice_y1``: median relative error of Y(jw);
        ``spectra_match_<orifice>_orifice_harmonics``: the largest median relative error of
        the other harmonics; NaN for an orifice that was not simulated.
    """
    out = {}
    for orifice in ("sharp", "tanh"):
        rel = relative_median.get(orifice)
        if rel is None:
            out[f"spectra_match_{orifice}_orifice_y1"] = float("nan")
            out[f"spectra_match_{orifice}_orifice_harmonics"] = float("nan")
            continue
        row = np.asarray(rel)[order - 1]
        out[f"spectra_match_{orifice}_orifice_y1"] = float(row[1])
        out[f"spectra_match_{orifice}_orifice_harmonics"] = float(
            max(row[m] for m in nonlinear if m < row.size))
    return out


def harmonic_peak_claims(f_hz, Y, valid, harmonics=(0, 2, 3, 4)) -> dict[str, float]:
    """Input frequency [Hz] at which each nonlinear harmonic is largest (Fig. 3.6).

    Parameters
    ----------
    f_hz : ndarray, shape (F,)
    Y : ndarray of complex, shape (F, H)
        Harmonics at one amplitude (model or simulation).
    valid : ndarray of bool, shape (F,)
        Tones to consider.
    """
    f = np.asarray(f_hz, dtype=float)
    mag = np.where(np.asarray(valid, bool)[:, None], np.abs(np.asarray(Y)), -np.inf)
    return {f"y{m}_peak_frequency": float(f[int(np.argmax(mag[:, m]))]) for m in harmonics}


def fundamental_amplitude_claims(f_hz, amplitude, Y, valid, f_resonance_hz):
    """Does the normalized fundamental ``|Y(jw)|/A`` at resonance fall as A grows (Fig. 3.7)?

    Parameters
    ----------
    f_hz : ndarray, shape (F,)
    amplitude : ndarray, shape (K,)
        Increasing input amplitudes [m].
    Y : ndarray of complex, shape (K, F, H)
    valid : ndarray of bool, shape (K, F)
    f_resonance_hz : float
        Resonance of ``|H1|``; the nearest grid frequency is used.

    Returns
    -------
    value : float
        1.0 if ``|Y1|/A`` strictly decreases over the amplitudes whose resonance tone is valid,
        else 0.0; NaN if fewer than two amplitudes are valid there.
    used : ndarray of bool, shape (K,)
        Amplitudes that entered the comparison.
    normalized : ndarray, shape (K,)
        ``|Y1|/A`` at the resonance tone (NaN where invalid).
    """
    f = np.asarray(f_hz, dtype=float)
    amp = np.asarray(amplitude, dtype=float)
    if np.any(np.diff(amp) <= 0):
        raise ValueError("amplitudes must increase")
    i = int(np.argmin(np.abs(f - f_resonance_hz)))
    used = np.asarray(valid, bool)[:, i]
    normalized = np.where(used, np.abs(np.asarray(Y)[:, i, 1]) / amp, np.nan)
    if used.sum() < 2:
        return float("nan"), used, normalized
    x = normalized[used]
    return float(np.all(np.diff(x) < 0)), used, normalized


def normalized_fundamental_ratio(normalized, used) -> float:
    """``|Y1|/A`` at the largest compared amplitude over that at the smallest (Fig. 3.7).

    The measured quantity behind "the normalized fundamental becomes smaller as A grows": below
    1 when it falls.  NaN if fewer than two amplitudes were compared.
    """
    x = np.asarray(normalized, dtype=float)[np.asarray(used, bool)]
    return float(x[-1] / x[0]) if x.size >= 2 else float("nan")


def h2_antidiagonal_claims(f_hz, h1, h2, f_ref_hz: float = 25.0, level: float = 0.9,
                           max_spread: float = 1.05) -> tuple[dict[str, float], dict[str, bool]]:
    """Why the largest ``|H2|`` is not at (25, -25) Hz (Fig. 3.5b), from the anti-diagonal.

    Parameters
    ----------
    f_hz : ndarray, shape (P,)
        Frequencies f > 0 [Hz].
    h1, h2 : ndarray of complex, shape (P,)
        ``H1(j w)`` and ``H2(j w, -j w)`` there.
    f_ref_hz : float
        The thesis's reading of the peak.
    level : float
        Level of the ridge, relative to the peak.
    max_spread : float
        ``h2_antidiagonal_ratio_spread`` holds if the ratio below varies by less than this.

    Returns
    -------
    values : dict
        ``h2_antidiagonal_ratio_spread``: max/min over f of ``|H2(f, -f)| / (w^2 |H1(f)|^2)``;
        ``h2_at_25hz_fraction``: ``|H2(f_ref, -f_ref)|`` over the anti-diagonal maximum;
        ``h2_ridge_low_frequency`` / ``h2_ridge_high_frequency``: ends of the band around the
        maximum where ``|H2(f, -f)|`` stays above ``level`` times it [Hz].
    holds : dict
        The spread is below ``max_spread`` (|H2| follows w^2 |H1|^2); the ridge lies above
        ``f_ref_hz`` (its low end is above it) and contains the peak (its high end is at or
        above it).
    """
    f = np.asarray(f_hz, dtype=float)
    ratio = np.abs(h2) / ((2 * np.pi * f) ** 2 * np.abs(h1) ** 2)
    r = ridge_summary(f, np.abs(h2), f_ref_hz, level)
    values = {"h2_antidiagonal_ratio_spread": float(ratio.max() / ratio.min()),
              "h2_at_25hz_fraction": r["ref_fraction"],
              "h2_ridge_low_frequency": r["f_lo"], "h2_ridge_high_frequency": r["f_hi"]}
    holds = {"h2_antidiagonal_ratio_spread": values["h2_antidiagonal_ratio_spread"] < max_spread,
             "h2_ridge_low_frequency": r["f_lo"] > f_ref_hz,
             "h2_ridge_high_frequency": r["f_hi"] >= r["f_peak"]}
    return values, holds


def chosen_order_claims(relative_error, reported, harmonics=(2, 3, 4)) -> dict[str, float]:
    """Largest relative error of harmonics 2..4 of the chosen-order spectra against the
    smooth-orifice simulation at one amplitude (Fig. 3.6, issue 12 item 2).

    Parameters
    ----------
    relative_error : ndarray, shape (F, H + 1)
        ``|Y - Y_sim| / |Y_sim|`` at the orders chosen per tone (NaN where not compared).
    reported : ndarray of bool, shape (F,)
    """
    rel = np.asarray(relative_error, dtype=float)[np.asarray(reported, bool)]
    cols = [m for m in harmonics if m < rel.shape[1]]
    value = float(np.nanmax(rel[:, cols])) if rel.size and np.isfinite(rel[:, cols]).any() \
        else float("nan")
    return {"spectra_match_tanh_orifice_harmonics_max": value}
