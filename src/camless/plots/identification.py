"""Figures of the identified block models, thesis Figs. 3.10-3.12 (data in, Figure out)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from camless.plots._style import new_figure
from camless.plots.volterra import fig_3_5_gfrfs

__all__ = ["fig_3_10_11_gfrfs", "fig_3_12_spectra", "fig_validation_curve"]

#: Fig. 3.12's caption: measurement solid blue, Wiener dashed red, Hammerstein dash-dotted green
_STYLES = {"measured": ("-", "tab:blue", "measurement"),
           "wiener": ("--", "tab:red", "Wiener model"),
           "hammerstein": ("-.", "tab:green", "Hammerstein model"),
           "analytic": (":", "0.45", "analytic GFRFs (sec. 3.3)")}


def fig_3_10_11_gfrfs(f_hz, h1, f1_hz, f2_hz, h2, h3_slice, f3_hz: float,
                      structure_label: str) -> Figure:
    """Figs. 3.10 / 3.11: |H1|, |H2| and an |H3| slice of one identified structure, on the axes
    of Fig. 3.5 (GFRFs in mm/mm^n)."""
    fig = fig_3_5_gfrfs(f_hz, h1, f1_hz, f2_hz, h2, h3_slice, f3_hz)
    fig.suptitle(f"Identified GFRFs, {structure_label} structure")
    return fig


def fig_3_12_spectra(f_hz, amplitudes_m, tone_amplitude_m, Y: dict, errors: dict) -> Figure:
    """Fig. 3.12: measured harmonic spectra |Y(jmω)|, m = 0..4, against each model.

    Parameters
    ----------
    f_hz, tone_amplitude_m : ndarray, shape (T,)
        Tones (frequency, commanded amplitude).
    amplitudes_m : ndarray, shape (K,)
        Amplitudes, one column each.
    Y : dict of str to ndarray of complex, shape (T, 5)
        ``"measured"`` and the models (``"wiener"``, ``"hammerstein"``, ``"analytic"``); NaN
        where a model is not reported.
    errors : dict of str to ndarray, shape (5,)
        Held-out error per harmonic of each model (shown in the legend of the first column).
    """
    K = len(amplitudes_m)
    fig, axes = new_figure(5, K, width_in=3.3 * K + 0.6, height_in=8.4, sharex=True,
                           squeeze=False)
    grid = np.unique(f_hz)
    for k, A in enumerate(amplitudes_m):
        sel = np.flatnonzero(np.isclose(tone_amplitude_m, A))
        where = np.searchsorted(grid, f_hz[sel])
        for m in range(5):
            ax = axes[m, k]
            for name, (ls, color, label) in _STYLES.items():
                if name not in Y:
                    continue
                lab = label
                if name in errors and k == 0:
                    lab = f"{label} (err {errors[name][m]:.2f})"
                # on the sweep's frequency grid: tones without a record leave a gap
                mag = np.full(grid.size, np.nan)
                mag[where] = np.abs(Y[name][sel, m]) * 1e3
                ax.semilogy(grid, mag, ls, color=color,
                            lw=1.6 if name == "measured" else 1.1, label=lab)
            if k == 0:
                ax.set_ylabel(f"|Y({m}jω)| [mm]" if m else "|Y(0)| [mm]")
                ax.legend(fontsize=6, loc="lower left")
        axes[0, k].set_title(f"A = {A * 1e3:.2f} mm")
        axes[-1, k].set_xlabel("input frequency [Hz]")
    return fig


def fig_validation_curve(degree, train_rms, validation_rms, chosen: int) -> Figure:
    """Order selection: RMS phase error (mod π) against n + m on fitting and held-out tones."""
    fig, ax = new_figure(width_in=4.6, height_in=3.2)
    ax.semilogy(degree, train_rms, "o-", label="fitting tones")
    ax.semilogy(degree, validation_rms, "s--", label="held-out tones")
    ax.axvline(degree[chosen], color="0.4", lw=0.8, ls=":")
    ax.set_xlabel("model order n + m")
    ax.set_ylabel("RMS phase error [rad]")
    ax.set_title(f"order chosen: n + m = {degree[chosen]}")
    ax.legend()
    return fig
