"""Figures of chapter 4 (tracking control): data in, matplotlib Figure out.

Line styles of the thesis's captions: low-order internal model solid blue, high-order dashed red.
Lengths in mm, time in s, frequency in Hz.
"""

from __future__ import annotations

import numpy as np

from camless.plots._style import new_figure

__all__ = ["designs_figure", "error_spectrum_figure", "fig_4_2_stft_illustration",
           "fig_4_3_bode", "fig_4_4_stationary", "fig_4_6_nonstationary", "fig_4_7_stft",
           "order_sweep_figure"]

LOW = {"color": "tab:blue", "linestyle": "-", "label": "low-order IM"}
HIGH = {"color": "tab:red", "linestyle": "--", "label": "high-order IM"}


def fig_4_2_stft_illustration(t, x, window, centre_s: float):
    """Fig. 4.2: nonstationary signal, Gaussian window (4.11), windowed signal."""
    fig, ax = new_figure(3, 1, width_in=6.4, height_in=5.2, sharex=True)
    ax[0].plot(t, x * 1e3, color="tab:blue", lw=0.8)
    ax[0].set_ylabel("signal [mm]")
    ax[0].set_title("nonstationary reference (4.28), 5 -> 20 Hz")
    ax[1].plot(t, window, color="tab:green")
    ax[1].set_ylabel(f"window a(t - {centre_s:.3g} s)")
    ax[2].plot(t, x * window * 1e3, color="tab:blue", lw=0.8)
    ax[2].set_ylabel("windowed [mm]")
    ax[2].set_xlabel("time [s]")
    return fig


def fig_4_3_bode(f, C_imp, C_rc):
    """Fig. 4.3: Bode plot of the low-order IMP controller (solid blue) and robust RC (dashed
    red)."""
    fig, ax = new_figure(2, 1, width_in=6.4, height_in=4.8, sharex=True)
    ax[0].semilogy(f, np.abs(C_imp), color="tab:blue", label="linear IMP (low-order IM)")
    ax[0].semilogy(f, np.abs(C_rc), color="tab:red", linestyle="--", label="robust RC (4.27)")
    ax[0].set_ylabel("|C| [mm/mm]")
    ax[0].legend(loc="upper right")
    ax[1].plot(f, np.degrees(np.angle(C_imp)), color="tab:blue")
    ax[1].plot(f, np.degrees(np.angle(C_rc)), color="tab:red", linestyle="--")
    ax[1].set_ylabel("phase [deg]")
    ax[1].set_xlabel("frequency [Hz]")
    return fig


def _time_rows(axs, t, r, low, high, window):
    sel = (t >= window[0]) & (t <= window[1])
    axs[0].plot(t[sel], r[sel] * 1e3, color="k", lw=1.0, label="reference")
    axs[0].plot(t[sel], (r[sel] - low["e"][sel]) * 1e3, **{**LOW, "label": "output, low"})
    axs[0].plot(t[sel], (r[sel] - high["e"][sel]) * 1e3, **{**HIGH, "label": "output, high"})
    axs[1].plot(t[sel], low["u"][sel] * 1e3, **LOW)
    axs[1].plot(t[sel], high["u"][sel] * 1e3, **HIGH)
    axs[2].plot(t[sel], low["e"][sel] * 1e3, **LOW)
    axs[2].plot(t[sel], high["e"][sel] * 1e3, **HIGH)
    axs[2].set_xlabel("time [s]")


def _dft_rows(axs, f, dft_r, low, high):
    axs[0].semilogy(f, np.maximum(dft_r * 1e3, 1e-12), color="k", lw=1.0)
    axs[0].set_ylabel("|DFT r| [mm]")
    for ax, key in ((axs[1], "dft_u"), (axs[2], "dft_e")):
        ax.semilogy(f, np.maximum(low[key] * 1e3, 1e-12), **LOW)
        ax.semilogy(f, np.maximum(high[key] * 1e3, 1e-12), **HIGH)
    axs[2].set_xlabel("frequency [Hz]")


def _label_rows(ax, dft_col: int, title: str) -> None:
    """Axis labels of the trace columns and the DFT column ``dft_col``, legend and title of
    Figs. 4.4-4.6/4.8."""
    ax[0, 0].set_ylabel("r - x_peq, y [mm]")
    ax[1, 0].set_ylabel("u [mm]")
    ax[2, 0].set_ylabel("e [mm]")
    ax[1, dft_col].set_ylabel("|DFT u| [mm]")
    ax[2, dft_col].set_ylabel("|DFT e| [mm]")
    ax[0, 0].legend(loc="upper right", fontsize=7)
    ax[0, 0].set_title(title)


def fig_4_4_stationary(t, r, low, high, f, dft_r, window, title):
    """Figs. 4.4/4.5: time traces (left) and DFTs (right) of reference, control input, error
    (evaluation window; ``dft_r`` the reference's DFT [m]).

    ``low``/``high``: dicts with ``e``, ``u`` [m] and ``dft_u``, ``dft_e`` [m].
    """
    fig, ax = new_figure(3, 2, width_in=8.0, height_in=6.4)
    _time_rows(ax[:, 0], t, r, low, high, window)
    _dft_rows(ax[:, 1], f, dft_r, low, high)
    _label_rows(ax, 1, title)
    return fig


def fig_4_6_nonstationary(t, r, low, high, f, dft_r, windows, title):
    """Figs. 4.6/4.8: time traces in two windows (first and second columns) and DFTs (third)."""
    fig, ax = new_figure(3, 3, width_in=10.0, height_in=6.4)
    for j, w in enumerate(windows):
        _time_rows(ax[:, j], t, r, low, high, w)
    _dft_rows(ax[:, 2], f, dft_r, low, high)
    _label_rows(ax, 2, title)
    return fig


def fig_4_7_stft(times, f, low, high, f_ref):
    """Figs. 4.7/4.9: |STFT| of control input (left) and error (right) at several times.

    ``low``/``high``: dicts with ``stft_u``, ``stft_e`` [m], shape (T, F); ``f_ref``: the
    reference fundamental at each time [Hz] (dotted verticals at its harmonics).
    """
    T = len(times)
    fig, ax = new_figure(T, 2, width_in=8.0, height_in=1.8 * T + 0.6, squeeze=False)
    for i, tc in enumerate(times):
        for j, key in enumerate(("stft_u", "stft_e")):
            a = ax[i, j]
            a.semilogy(f, np.maximum(low[key][i] * 1e3, 1e-9), **LOW)
            a.semilogy(f, np.maximum(high[key][i] * 1e3, 1e-9), **HIGH)
            for m in range(1, int(f[-1] / f_ref[i]) + 1):
                a.axvline(m * f_ref[i], color="0.6", lw=0.6, linestyle=":")
            a.set_title(f"{'control input' if j == 0 else 'tracking error'}, t = {tc:g} s",
                        fontsize=8)
            a.set_ylabel("|STFT| [mm]")
    ax[-1, 0].set_xlabel("frequency [Hz]")
    ax[-1, 1].set_xlabel("frequency [Hz]")
    ax[0, 1].legend(loc="upper right", fontsize=7)
    return fig


def designs_figure(names, eigenvalues, f, F1):
    """Closed-loop eigenvalues (discrete, near z = 1) and |F1| (4.21) of every design; the names
    may carry the margins (legend below the panels)."""
    fig, ax = new_figure(1, 2, width_in=9.0, height_in=4.6)
    for k, name in enumerate(names):
        col = f"C{k}"
        ev = eigenvalues[k]
        if ev is not None:
            ax[0].plot(ev.real, ev.imag, "x", ms=4, color=col, label=name)
        ax[1].semilogy(f, np.abs(F1[k]), color=col, label=name)
    th = np.linspace(-0.2, 0.2, 200)
    ax[0].plot(np.cos(th), np.sin(th), color="k", lw=0.6)
    ax[0].set_xlim(0.9, 1.005)
    ax[0].set_ylim(-0.07, 0.07)
    ax[0].set_xlabel("Re z")
    ax[0].set_ylabel("Im z")
    ax[0].set_title("sampled-data closed-loop eigenvalues")
    ax[1].set_xscale("log")
    ax[1].set_xlabel("frequency [Hz]")
    ax[1].set_ylabel("|F1|")
    ax[1].set_title("|F1| = |1 / (1 + C G)| (4.21)")
    fig.legend(*ax[1].get_legend_handles_labels(), loc="outside lower center", fontsize=7,
               ncol=2)
    return fig


def error_spectrum_figure(m, pred_low, sim_low, pred_high, sim_high, plant_low=None,
                          plant_high=None, plant_label="simulation plant"):
    """Predicted (4.16) against simulated error harmonics (smooth-orifice runs), low- and
    high-order designs; optionally the simulation plant's harmonics (crosses)."""
    fig, ax = new_figure(1, 1, width_in=7.0, height_in=4.0)
    floor = 1e-12
    if plant_low is not None:
        ax.semilogy(m - 0.2, np.maximum(np.abs(plant_low), floor), "x", color="tab:blue",
                    label=f"{plant_label}, low-order")
        ax.semilogy(m + 0.2, np.maximum(np.abs(plant_high), floor), "x", color="tab:red",
                    label=f"{plant_label}, high-order")
    ax.semilogy(m - 0.08, np.maximum(np.abs(sim_low), floor), "o", color="tab:blue",
                label="smooth-orifice run, low-order")
    ax.semilogy(m - 0.08, np.maximum(np.abs(pred_low), floor), "s", mfc="none", color="tab:blue",
                label="predicted F1..F3, low-order")
    ax.semilogy(m + 0.08, np.maximum(np.abs(sim_high), floor), "o", color="tab:red",
                label="smooth-orifice run, high-order")
    ax.semilogy(m + 0.08, np.maximum(np.abs(pred_high), floor), "s", mfc="none", color="tab:red",
                label="predicted F1..F3, high-order")
    ax.set_xticks(m)
    ax.set_xlabel("harmonic m of the reference")
    ax.set_ylabel("|E(j m w1)| [mm]")
    ax.legend(fontsize=7, loc="lower left")
    return fig


def order_sweep_figure(N, red_stat, red_nonstat, thesis_stat, thesis_nonstat):
    """Reduction of the max error against the internal-model order N."""
    fig, ax = new_figure(1, 1, width_in=6.0, height_in=3.6)
    ax.plot(N, red_stat, "o-", color="tab:red", label="stationary (pole placement)")
    ax.plot(N, red_nonstat, "s--", color="tab:purple", label="nonstationary (LMI)")
    ax.axhline(thesis_stat, color="tab:red", lw=0.8, linestyle=":",
               label=f"thesis, stationary simulation ({thesis_stat:g} %)")
    ax.axhline(thesis_nonstat, color="tab:purple", lw=0.8, linestyle=":",
               label=f"thesis, nonstationary simulation ({thesis_nonstat:g} %)")
    ax.set_xlabel("internal-model order N")
    ax.set_ylabel("reduction of max |e| [%]")
    ax.legend(fontsize=7, loc="lower right")
    return fig
