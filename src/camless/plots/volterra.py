"""Figures of the analytic Volterra model, thesis Figs. 3.1 and 3.5-3.8 (data in, Figure out)."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from camless.plots._style import new_figure

__all__ = ["fig_3_1_output_dft", "fig_3_5_gfrfs", "fig_3_6_spectra", "fig_3_7_fundamental",
           "fig_3_8_orifice", "fig_order_errors"]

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


def fig_3_5_gfrfs(f_hz, h1, f1_hz, f2_hz, h2, h3_slice, f3_hz: float,
                  antidiagonal=None) -> Figure:
    """Fig. 3.5: (a) |H1(jω)|, (b) |H2(jω1, jω2)|, (c) |H3(jω1, jω2, jω3)| at fixed ω3.

    Parameters
    ----------
    f_hz, h1 : ndarray, shape (F,)
    f1_hz, f2_hz : ndarray, shapes (F1,), (F2,)
    h2, h3_slice : ndarray, shape (F1, F2)
        GFRFs in mm/mm^n.
    f3_hz : float
        Frequency of the third argument of the H3 slice.
    antidiagonal : (ndarray, ndarray), optional
        ``(f, |H2(f, -f)| / max)``, drawn over |H1| / max in panel (a) on a second axis.
    """
    fig, axes = new_figure(1, 3, width_in=11.5, height_in=3.8)
    ax = axes[0]
    ax.plot(f_hz, np.abs(h1))
    i = int(np.argmax(np.abs(h1)))
    ax.axvline(f_hz[i], ls="--", color="0.4", lw=0.8)
    ax.set_xlabel("f [Hz]")
    ax.set_ylabel("|H1| [mm/mm]")
    ax.set_title(f"(a) |H1(jω)|, peak {f_hz[i]:.1f} Hz")
    ax.lines[0].set_label("|H1|")
    ax.lines[1].set_label("|H1| peak")
    if antidiagonal is not None:
        fa, ma = antidiagonal
        tw = ax.twinx()
        tw.plot(fa, ma, "-.", color="tab:purple", label="|H2(f, −f)| / max")
        tw.set_ylabel("|H2(f, −f)| / max [-]")
        tw.set_ylim(0, 1.05)
        tw.grid(False)
        h, lab = ax.get_legend_handles_labels()
        h2_, lab2 = tw.get_legend_handles_labels()
        ax.legend(h + h2_, lab + lab2, fontsize=6, loc="upper right")
    for ax, h, title in ((axes[1], h2, "(b) |H2(jω1, jω2)| [1/mm]"),
                         (axes[2], h3_slice, f"(c) |H3(jω1, jω2, j2π·{f3_hz:g})| [1/mm²]")):
        mag = np.abs(h)
        pc = ax.pcolormesh(f1_hz, f2_hz, mag.T, norm=LogNorm(vmin=mag.max() * 1e-3,
                                                            vmax=mag.max()), shading="auto")
        fig.colorbar(pc, ax=ax)
        a, b = np.unravel_index(np.argmax(mag), mag.shape)
        ax.plot(f1_hz[a], f2_hz[b], "w+", ms=10, label="maximum")
        ax.plot([-25, 25], [25, -25], "wo", ms=4, mfc="none", label="thesis: (±25, ∓25) Hz")
        ax.legend(fontsize=6, loc="lower left")
        ax.set_xlabel("f1 [Hz]")
        ax.set_ylabel("f2 [Hz]")
        ax.set_title(title)
        ax.set_aspect("equal")
        ax.grid(False)
    return fig


def _withheld_spans(ax, f_hz, withheld, color="0.85", label=None):
    """Shade runs of withheld tones (half a grid step either side); label the first span."""
    f = np.asarray(f_hz, dtype=float)
    w = np.asarray(withheld, bool)
    if not w.any():
        return
    step = np.min(np.diff(f)) if f.size > 1 else 1.0
    edges = np.flatnonzero(np.diff(np.concatenate([[0], w.astype(int), [0]])))
    for j, (i0, i1) in enumerate(zip(edges[::2], edges[1::2], strict=True)):
        ax.axvspan(f[i0] - step / 2, f[i1 - 1] + step / 2, color=color, alpha=0.5, lw=0,
                   label=label if j == 0 else None, zorder=0)


def fig_3_6_spectra(f_hz, Y_model, model_valid, Y_sim, sim_valid, amplitude_m: float,
                    error_estimate=None, meets_target=None, order=None, Y_sim_alt=None,
                    alt_label: str = "", target: float | None = None) -> Figure:
    """Fig. 3.6: analytic (dashed red) vs simulated (solid blue: the thesis's original orifice)
    harmonics 0..H, beside the smooth-orifice plant the series expands (dotted navy).

    Parameters
    ----------
    f_hz : ndarray, shape (F,)
    Y_model : ndarray of complex, shape (F, H + 1)
        Model spectra (NaN or ``model_valid`` False where withheld).
    model_valid : ndarray of bool, shape (F,)
        Tones reported by the model; the others are shaded as withheld.
    Y_sim : ndarray of complex, shape (F, >= H + 1)
        Simulation of the plant the series expands.
    sim_valid : ndarray of bool, shape (F,)
    amplitude_m : float
    error_estimate : ndarray, shape (F, H + 1), optional
        Estimated truncation error [m], drawn as a band around the model.
    meets_target : ndarray of bool, shape (F, H + 1), optional
        Harmonics whose estimate is within the target; the others are drawn as hollow markers.
    order : ndarray of int, shape (F,), optional
        Truncation order per tone, drawn in a bottom panel.
    Y_sim_alt : ndarray, optional
        The thesis's simulation, original orifice (3.26), drawn solid blue.
    target : float, optional
        Relative error target (legend text).
    """
    H = Y_model.shape[1] - 1
    rows = H + 1 + (order is not None)
    fig, axes = new_figure(rows, 1, width_in=6.6, height_in=1.55 * rows + 0.6, sharex=True)
    mv = np.asarray(model_valid, bool)
    for m in range(H + 1):
        ax = axes[m]
        _withheld_spans(ax, f_hz, ~mv, label="withheld: series cannot be summed")
        if Y_sim_alt is not None:
            ax.semilogy(f_hz, np.abs(Y_sim_alt[:, m]) * 1e3, "-", color="tab:blue", lw=1.2,
                        label=alt_label)
        ax.semilogy(f_hz, _mask(np.abs(Y_sim[:, m]) * 1e3, sim_valid),
                    ":" if Y_sim_alt is not None else "-", color="navy", lw=1.0,
                    label="simulation, smooth orifice (3.30) the series expands")
        mag = _mask(np.abs(Y_model[:, m]) * 1e3, mv)
        ax.semilogy(f_hz, mag, "--", color="tab:red", label="estimate (GFRFs)")
        if error_estimate is not None:
            e = np.asarray(error_estimate)[:, m] * 1e3
            lo = np.where(mag - e > 0, mag - e, mag * 1e-3)
            ax.fill_between(f_hz, lo, mag + e, color="tab:red", alpha=0.2, lw=0,
                            label="estimated truncation error")
        if meets_target is not None:
            bad = mv & ~np.asarray(meets_target, bool)[:, m]
            if bad.any():
                ax.plot(np.asarray(f_hz)[bad], mag[bad], "o", mfc="none", mec="tab:red",
                        ms=4, label=f"estimate beyond {target:g} (hollow)" if target
                        else "beyond target (hollow)")
        ax.set_ylabel(f"|Y({m}jω)| [mm]" if m else "|Y(0)| [mm]")
    axes[0].set_title(f"Harmonic output spectra, A = {amplitude_m * 1e3:.2f} mm")
    handles, labels = {}, []
    for ax in axes[:H + 1]:
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if lab not in handles:
                handles[lab] = h
                labels.append(lab)
    fig.legend([handles[lab] for lab in labels], labels, loc="outside lower center", ncols=2,
               fontsize=7)
    if order is not None:
        ax = axes[-1]
        ax.step(f_hz, np.where(mv, order, np.nan), where="mid", color="k",
                label="order N per tone")
        _withheld_spans(ax, f_hz, ~mv)
        ax.set_ylabel("order N")
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("input frequency [Hz]")
    return fig


def fig_3_7_fundamental(f_hz, amplitudes_m, Y_sim, sim_valid, Y_model, model_valid,
                        error_estimate=None, meets_target=None) -> Figure:
    """Fig. 3.7: normalized fundamental |Y(jω)|/A, simulation (left) and model (right).

    Amplitudes in the thesis's styles (0.50 mm solid blue, 1.25 mm dashed red, 1.75 mm
    dash-dot green); the tones a model amplitude withholds are shaded in its colour.

    Parameters
    ----------
    f_hz : ndarray, shape (F,)
    amplitudes_m : ndarray, shape (K,)
    Y_sim, Y_model : ndarray of complex, shape (K, F, H)
    sim_valid, model_valid : ndarray of bool, shape (K, F)
    error_estimate : ndarray, shape (K, F, H), optional
        Model truncation-error estimate [m], drawn as a band.
    meets_target : ndarray of bool, shape (K, F, H), optional
        Model fundamentals whose estimate misses the target are drawn as hollow markers.
    """
    fig, axes = new_figure(1, 2, width_in=9.0, height_in=3.6, sharey=True)
    for ax, Y, valid, title in ((axes[0], Y_sim, sim_valid, "simulation, smooth orifice"),
                                (axes[1], Y_model, model_valid, "model (GFRFs)")):
        for k, A in enumerate(amplitudes_m):
            c = _AMP_COLORS[k % 3]
            y = _mask(np.abs(Y[k, :, 1]) / A, valid[k])
            if ax is axes[1]:
                _withheld_spans(ax, f_hz, ~np.asarray(valid[k], bool), color=c,
                                label=f"A = {A * 1e3:.2f} mm withheld")
                if error_estimate is not None:
                    e = np.asarray(error_estimate)[k, :, 1] / A
                    ax.fill_between(f_hz, y - e, y + e, color=c, alpha=0.25, lw=0,
                                    label=f"A = {A * 1e3:.2f} mm estimated error"
                                    if np.nanmax(e, initial=0.0) > 0 else None)
                if meets_target is not None:
                    bad = np.asarray(valid[k], bool) & ~np.asarray(meets_target, bool)[k, :, 1]
                    if bad.any():
                        ax.plot(np.asarray(f_hz)[bad], y[bad], "o", mfc="none", mec=c, ms=4,
                                label=f"A = {A * 1e3:.2f} mm beyond target (hollow)")
            else:
                _withheld_spans(ax, f_hz, ~np.asarray(valid[k], bool), color=c,
                                label=f"A = {A * 1e3:.2f} mm: no valid steady state")
            ax.plot(f_hz, y, _AMP_STYLES[k % 3], color=c, label=f"A = {A * 1e3:.2f} mm")
        ax.set_title(title)
        ax.set_xlabel("input frequency [Hz]")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("|Y(jω)| / A [-]")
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
    fig, axes = new_figure(1, 2, width_in=10.0, height_in=4.0)
    ax = axes[0]
    cs = ax.contourf(xs_m * 1e3, pc_pa / 1e6, q_tanh.T * 6e4, levels=21, cmap="RdBu_r")
    fig.colorbar(cs, ax=ax, label="q_c [L/min], smooth orifice (3.30)")
    ax.axhline(p_ceq / 1e6, color="k", lw=0.6, ls=":", label="equilibrium p_ceq")
    for k, item in enumerate(ranges or []):
        label, x0, x1, p0, p1 = item
        ax.add_patch(Rectangle((x0 * 1e3, p0 / 1e6), (x1 - x0) * 1e3, (p1 - p0) / 1e6,
                               fill=False, ls=_AMP_STYLES[k % 3], ec=_AMP_COLORS[k % 3],
                               lw=1.5, label=label))
    ax.legend(loc="upper left", fontsize=7)
    ax.set_xlabel("spool position x_s [mm]")
    ax.set_ylabel("cylinder pressure p_c [MPa]")
    ax.set_title("working range grows with A")
    ax = axes[1]
    j = int(np.argmin(np.abs(pc_pa - p_ceq)))
    for jj, ls in ((j, "-"), (max(j - len(pc_pa) // 4, 0), "--"), (min(j + len(pc_pa) // 4,
                                                                        len(pc_pa) - 1), "-.")):
        line, = ax.plot(xs_m * 1e3, q_tanh[:, jj] * 6e4, ls,
                        label=f"(3.30), p_c = {pc_pa[jj] / 1e6:.2f} MPa")
        ax.plot(xs_m * 1e3, q_sharp[:, jj] * 6e4, ls, color=line.get_color(), lw=0.7,
                alpha=0.6, label=f"(3.26), p_c = {pc_pa[jj] / 1e6:.2f} MPa")
    ax.set_xlabel("spool position x_s [mm]")
    ax.set_ylabel("q_c [L/min]")
    ax.set_title("smooth (3.30, bold), sharp (3.26, thin)")
    ax.legend(fontsize=6, ncols=2)
    return fig


def fig_order_errors(orders, harmonics, rel_median, rel_max, n_frequencies, amplitude_m: float,
                     target: float | None = None) -> Figure:
    """Error of each harmonic against the truncation order N (where the series converges).

    Parameters
    ----------
    orders : ndarray of int, shape (N,)
    harmonics : ndarray of int, shape (H + 1,)
    rel_median, rel_max : ndarray, shape (N, H + 1)
        Median / max over the tones summable at N of ``|Y_N - Y_sim| / |Y_sim|``.
    n_frequencies : ndarray of int, shape (N, H + 1)
        Tones compared per order.
    amplitude_m : float
    target : float, optional
        Relative error target, drawn as a line.
    """
    fig, axes = new_figure(1, 2, width_in=9.0, height_in=3.6, sharey=True)
    orders = np.asarray(orders)
    for ax, vals, title in ((axes[0], rel_median, "median over the tones"),
                            (axes[1], rel_max, "max over the tones")):
        for m in harmonics:
            ok = (orders >= max(m, 1)) & (np.asarray(n_frequencies)[:, m] > 0)
            ax.semilogy(orders[ok], np.asarray(vals)[ok, m], "o-", ms=3,
                        label=f"Y({m}jω)" if m else "Y(0)")
        if target:
            ax.axhline(target, color="k", ls=":", lw=0.8, label=f"target {target:g}")
        ax.set_xlabel("truncation order N")
        ax.set_title(title)
        ax.legend(fontsize=7, ncols=2)
    axes[0].set_ylabel("|Y_N − Y_sim| / |Y_sim|")
    fig.suptitle(f"Error of the order-N spectra against the smooth-orifice simulation, "
                 f"A = {amplitude_m * 1e3:.2f} mm", fontsize=9)
    return fig
