"""Figures of the analytic Volterra model, thesis Figs. 3.1 and 3.5-3.8 (data in, Figure out)."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from camless.plots._style import new_figure

__all__ = ["fig_3_1_output_dft", "fig_3_5_gfrfs", "fig_3_6_spectra", "fig_3_7_fundamental",
           "fig_3_8_orifice"]

_AMP_STYLES = ("-", "--", "-.")
_AMP_COLORS = ("tab:blue", "tab:red", "tab:green")


def _mask(y, valid):
    return np.where(valid, y, np.nan)


def fig_3_1_output_dft(f_hz, Y, valid, amplitude_m: float) -> Figure:
    """Fig. 3.1: |DFT| of the simulated output at harmonics 0..H of each input frequency.

    Parameters
    ----------
    f_hz : ndarray, shape (F,)
    Y : ndarray of complex, shape (F, H + 1)
        Simulated harmonics [m] (convention of (3.10)).
    valid : ndarray of bool, shape (F,)
    amplitude_m : float
    """
    fig, ax = new_figure(width_in=6.4, height_in=3.6)
    H = Y.shape[1] - 1
    for m in range(H + 1):
        ax.semilogy(f_hz, _mask(np.abs(Y[:, m]) * 1e3, valid), label=f"{m}ω" if m else "0")
    ax.set_xlabel("input frequency [Hz]")
    ax.set_ylabel("|Y(jmω)| [mm]")
    ax.set_title(f"Output DFT of single-tone responses, A = {amplitude_m * 1e3:.2f} mm")
    ax.legend(title="harmonic", ncols=3)
    return fig


def fig_3_5_gfrfs(f_hz, h1, f1_hz, f2_hz, h2, h3_slice, f3_hz: float) -> Figure:
    """Fig. 3.5: (a) |H1(jω)|, (b) |H2(jω1, jω2)|, (c) |H3(jω1, jω2, jω3)| at fixed ω3.

    Parameters
    ----------
    f_hz, h1 : ndarray, shape (F,)
    f1_hz, f2_hz : ndarray, shapes (F1,), (F2,)
    h2, h3_slice : ndarray, shape (F1, F2)
        GFRFs in mm/mm^n.
    f3_hz : float
        Frequency of the third argument of the H3 slice.
    """
    fig, axes = new_figure(1, 3, width_in=11.0, height_in=3.6)
    ax = axes[0]
    ax.plot(f_hz, np.abs(h1))
    i = int(np.argmax(np.abs(h1)))
    ax.axvline(f_hz[i], ls="--", color="0.4", lw=0.8)
    ax.set_xlabel("f [Hz]")
    ax.set_ylabel("|H1| [mm/mm]")
    ax.set_title(f"(a) |H1(jω)|, peak {f_hz[i]:.1f} Hz")
    for ax, h, title in ((axes[1], h2, "(b) |H2(jω1, jω2)| [1/mm]"),
                         (axes[2], h3_slice, f"(c) |H3(jω1, jω2, j2π·{f3_hz:g})| [1/mm²]")):
        mag = np.abs(h)
        pc = ax.pcolormesh(f1_hz, f2_hz, mag.T, norm=LogNorm(vmin=mag.max() * 1e-3,
                                                            vmax=mag.max()), shading="auto")
        fig.colorbar(pc, ax=ax)
        a, b = np.unravel_index(np.argmax(mag), mag.shape)
        ax.plot(f1_hz[a], f2_hz[b], "w+", ms=10)
        ax.set_xlabel("f1 [Hz]")
        ax.set_ylabel("f2 [Hz]")
        ax.set_title(title)
        ax.set_aspect("equal")
        ax.grid(False)
    return fig


def fig_3_6_spectra(f_hz, Y_model, model_valid, Y_sim, sim_valid, amplitude_m: float,
                    Y_sim_alt=None, alt_label: str = "") -> Figure:
    """Fig. 3.6: analytic (dashed red) vs simulated (solid blue) harmonics 0..N.

    Parameters
    ----------
    f_hz : ndarray, shape (F,)
    Y_model, Y_sim : ndarray of complex, shape (F, >= N + 1)
    model_valid, sim_valid : ndarray of bool, shape (F,)
    amplitude_m : float
    Y_sim_alt : ndarray, optional
        A second simulation (e.g. the non-smooth orifice (3.26)), drawn thin grey.
    """
    N = Y_model.shape[1] - 1
    fig, axes = new_figure(N + 1, 1, width_in=6.4, height_in=1.6 * (N + 1), sharex=True)
    for m, ax in enumerate(axes):
        ax.semilogy(f_hz, _mask(np.abs(Y_sim[:, m]) * 1e3, sim_valid), "-", color="tab:blue",
                    label="simulation")
        ax.semilogy(f_hz, _mask(np.abs(Y_model[:, m]) * 1e3, model_valid), "--", color="tab:red",
                    label="estimate (GFRFs)")
        if Y_sim_alt is not None:
            ax.semilogy(f_hz, np.abs(Y_sim_alt[:, m]) * 1e3, "-", color="0.6", lw=0.8,
                        label=alt_label)
        ax.set_ylabel(f"|Y({m}jω)| [mm]" if m else "|Y(0)| [mm]")
    axes[0].set_title(f"Harmonic output spectra, A = {amplitude_m * 1e3:.2f} mm")
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("input frequency [Hz]")
    return fig


def fig_3_7_fundamental(f_hz, amplitudes_m, Y_sim, sim_valid, Y_model, model_valid) -> Figure:
    """Fig. 3.7: normalized fundamental |Y(jω)|/A, simulation (left) and model (right).

    Parameters
    ----------
    f_hz : ndarray, shape (F,)
    amplitudes_m : ndarray, shape (K,)
    Y_sim, Y_model : ndarray of complex, shape (K, F, H)
    sim_valid, model_valid : ndarray of bool, shape (K, F)
    """
    fig, axes = new_figure(1, 2, width_in=9.0, height_in=3.4, sharey=True)
    for ax, Y, valid, title in ((axes[0], Y_sim, sim_valid, "simulation"),
                                (axes[1], Y_model, model_valid, "model (GFRFs)")):
        for k, A in enumerate(amplitudes_m):
            ax.plot(f_hz, _mask(np.abs(Y[k, :, 1]) / A, valid[k]), _AMP_STYLES[k % 3],
                    color=_AMP_COLORS[k % 3], label=f"A = {A * 1e3:.2f} mm")
        ax.set_title(title)
        ax.set_xlabel("input frequency [Hz]")
    axes[0].set_ylabel("|Y(jω)| / A [-]")
    axes[0].legend()
    return fig


def fig_3_8_orifice(xs_m, pc_pa, q_tanh, q_sharp, p_ceq: float, ranges=None) -> Figure:
    """Fig. 3.8: orifice flow q_c against spool position and cylinder pressure.

    Parameters
    ----------
    xs_m : ndarray, shape (X,)
        Spool positions [m].
    pc_pa : ndarray, shape (P,)
        Absolute cylinder pressures [Pa].
    q_tanh, q_sharp : ndarray, shape (X, P)
        Flow of (3.30) and (3.26) [m^3/s].
    p_ceq : float
        Equilibrium pressure [Pa].
    ranges : list of (label, xs_min, xs_max, pc_min, pc_max), optional
        Working ranges (absolute pressure) drawn as rectangles.
    """
    fig, axes = new_figure(1, 2, width_in=10.0, height_in=3.8)
    ax = axes[0]
    cs = ax.contourf(xs_m * 1e3, pc_pa / 1e6, q_tanh.T * 6e4, levels=21, cmap="RdBu_r")
    fig.colorbar(cs, ax=ax, label="q_c [L/min], smooth orifice (3.30)")
    ax.axhline(p_ceq / 1e6, color="k", lw=0.6, ls=":")
    for k, item in enumerate(ranges or []):
        label, x0, x1, p0, p1 = item
        ax.add_patch(Rectangle((x0 * 1e3, p0 / 1e6), (x1 - x0) * 1e3, (p1 - p0) / 1e6,
                               fill=False, ls=_AMP_STYLES[k % 3], ec=_AMP_COLORS[k % 3],
                               lw=1.5, label=label))
    if ranges:
        ax.legend(loc="upper left", fontsize=7)
    ax.set_xlabel("spool position x_s [mm]")
    ax.set_ylabel("cylinder pressure p_c [MPa]")
    ax.set_title("working range grows with the input amplitude")
    ax = axes[1]
    j = int(np.argmin(np.abs(pc_pa - p_ceq)))
    for jj, ls in ((j, "-"), (max(j - len(pc_pa) // 4, 0), "--"), (min(j + len(pc_pa) // 4,
                                                                        len(pc_pa) - 1), "-.")):
        line, = ax.plot(xs_m * 1e3, q_tanh[:, jj] * 6e4, ls,
                        label=f"(3.30), p_c = {pc_pa[jj] / 1e6:.2f} MPa")
        ax.plot(xs_m * 1e3, q_sharp[:, jj] * 6e4, ls, color=line.get_color(), lw=0.7, alpha=0.6)
    ax.set_xlabel("spool position x_s [mm]")
    ax.set_ylabel("q_c [L/min]")
    ax.set_title("smooth (3.30, bold) and sharp (3.26, thin) orifice")
    ax.legend(fontsize=7)
    return fig
