"""Figures of the engine strand (thesis chapter 2): data in, matplotlib Figure out."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from camless.plots._style import new_figure

__all__ = ["plot_calibration", "plot_eta_sweep", "plot_sensitivity", "plot_valve_study"]

_STYLES = [("C2", "-"), ("C0", "--"), ("C3", "-."), ("C1", ":"), ("C4", "-")]


def plot_calibration(theta_cad: np.ndarray, lift_mm: np.ndarray, valve_names: Sequence[str],
                     ref: dict[str, np.ndarray], fitted: dict[str, np.ndarray],
                     initial: dict[str, np.ndarray], labels: dict[str, str],
                     window_cad: tuple[float, float]) -> Figure:
    """Fig. 2.5: valve profile, then cylinder p, T and m of the reference, of our model with
    the fitted (C_d, alpha) and with the initial guess.

    Parameters
    ----------
    theta_cad : array (n,)
    lift_mm : array (n_valves, n)
    valve_names : names of the valves
    ref, fitted, initial : dicts with ``p_Pa``, ``T_K``, ``m_kg`` arrays (n,)
    labels : legend labels for ``ref``, ``fitted``, ``initial``
    window_cad : the calibration window, shaded
    """
    fig, axes = new_figure(4, 1, height_in=8.0, sharex=True)
    for k, name in enumerate(valve_names):
        axes[0].plot(theta_cad, lift_mm[k], lw=1.2, ls="-" if k % 2 == 0 else "--", label=name)
    axes[0].set_ylabel("lift [mm]")
    axes[0].legend(ncol=4, loc="upper right")
    axes[0].set_title("Cylinder volume system calibration (thesis Fig. 2.5)")
    rows = (("p_Pa", 1e-5, "p_cyl [bar]"), ("T_K", 1.0, "T_cyl [K]"), ("m_kg", 1e6, "m_cyl [mg]"))
    for ax, (key, scale, ylabel) in zip(axes[1:], rows, strict=True):
        ax.plot(theta_cad, ref[key] * scale, color="k", lw=1.6, label=labels["ref"])
        ax.plot(theta_cad, fitted[key] * scale, color="C3", lw=1.2, ls="--",
                label=labels["fitted"])
        ax.plot(theta_cad, initial[key] * scale, color="C0", lw=0.9, ls=":",
                label=labels["initial"])
        ax.axvspan(*window_cad, color="0.9", zorder=-1)
        ax.set_ylabel(ylabel)
    axes[1].set_yscale("log")
    axes[1].legend(loc="upper right")
    axes[-1].set_xlabel("crank angle [CAD], 0 = TDC of the intake stroke")
    axes[-1].set_xlim(theta_cad[0], theta_cad[-1])
    return fig


def plot_eta_sweep(theta_cad: np.ndarray, etas: np.ndarray, mixing_degree: np.ndarray,
                   T1_K: np.ndarray, T2_K: np.ndarray, xlim_cad: tuple[float, float]) -> Figure:
    """Fig. 2.6: mixed-zone (top) and unmixed-zone (bottom) temperature for several mixing
    degrees m_t(IVC)/m_2(IVO).

    Parameters
    ----------
    theta_cad : array (n,)
    etas, mixing_degree : arrays (k,)
    T1_K, T2_K : arrays (k, n), nan where the zone is empty
    xlim_cad : crank-angle range shown
    """
    fig, (a1, a2) = new_figure(2, 1, height_in=5.6, sharex=True)
    cmap = [f"C{i % 10}" for i in range(len(etas))]
    for i, (eta, mix) in enumerate(zip(etas, mixing_degree, strict=True)):
        lab = f"eta = {eta:g}, mixing degree {mix:.3f}"
        a1.plot(theta_cad, T1_K[i], color=cmap[i], lw=1.2, label=lab)
        a2.plot(theta_cad, T2_K[i], color=cmap[i], lw=1.2)
    a1.set_ylabel("T_1 mixed zone [K]")
    a2.set_ylabel("T_2 unmixed zone [K]")
    a1.set_title("Zonal temperature by mixing degree (thesis Fig. 2.6)")
    a1.legend(loc="upper right", fontsize=7)
    a2.set_xlabel("crank angle [CAD]")
    a2.set_xlim(*xlim_cad)
    window = (theta_cad >= xlim_cad[0]) & (theta_cad <= xlim_cad[1])
    _autoscale_y(a1, T1_K[:, window])
    _autoscale_y(a2, T2_K[:, window])
    return fig


#: Line style of each valve-timing case, as in the thesis's captions: Figs. 2.12/2.13 nominal
#: solid green, 10 CAD advance dashed blue, 10 CAD retard dash-dot red; Fig. 2.14 synchronous
#: solid blue, asynchronous dash-dot red.
CASE_STYLES = {
    "nominal": ("tab:green", "-"),
    "advance": ("tab:blue", "--"),
    "retard": ("tab:red", "-."),
    "synchronous": ("tab:blue", "-"),
    "asynchronous": ("tab:red", "-."),
}


def case_style(name: str, index: int) -> tuple[str, str]:
    """(colour, line style) of a case: the thesis's for its named cases, else a fallback."""
    return CASE_STYLES.get(name, _STYLES[index % len(_STYLES)])


def plot_valve_study(theta_cad: np.ndarray, case_names: Sequence[str], valve_names: Sequence[str],
                     lift_mm: np.ndarray, m1_kg: np.ndarray, m2_kg: np.ndarray,
                     T1_K: np.ndarray, T2_K: np.ndarray, mixing_degree: np.ndarray,
                     title: str, xlim_cad: tuple[float, float],
                     lift_panels: str = "by_kind") -> Figure:
    """Figs. 2.12-2.14: (a) valve profiles of each case, (b) zonal masses and temperatures.

    Parameters
    ----------
    theta_cad : array (n,)
    case_names : names of the c cases (styled by :data:`CASE_STYLES`)
    valve_names : names of the v valves (``intake_*`` / ``exhaust_*``)
    lift_mm : array (c, v, n)
    m1_kg, m2_kg, T1_K, T2_K : arrays (c, n)
    mixing_degree : array (c,)
    title : figure title
    xlim_cad : crank-angle range of panel (b)
    lift_panels : ``"by_kind"``
        Panel (a) as intake (left) and exhaust (right) lifts of every case (Figs. 2.12, 2.13);
        ``"by_case"``: one panel per case (two cases) with all its valves (Fig. 2.14(a):
        synchronous left, asynchronous right; the two valves of a kind are told apart by width).
    """
    if lift_panels not in ("by_kind", "by_case"):
        raise ValueError(f"lift_panels must be 'by_kind' or 'by_case', got {lift_panels!r}")
    if lift_panels == "by_case" and len(case_names) != 2:
        raise ValueError(f"lift_panels='by_case' draws two cases, got {len(case_names)}")
    fig, axes = new_figure(3, 2, height_in=7.6, width_in=8.4)
    lift_axes = list(axes[0])
    zone_axes = axes[1:]
    styles = [case_style(c, i) for i, c in enumerate(case_names)]
    for c, case in enumerate(case_names):
        color, ls = styles[c]
        for k, v in enumerate(valve_names):
            intake = v.startswith("intake")
            if lift_panels == "by_kind":
                ax, lab = lift_axes[0 if intake else 1], f"{case}: {v}"
            else:
                ax, lab = lift_axes[c], v
            ax.plot(theta_cad, lift_mm[c, k], color=color, ls=ls,
                    lw=1.8 if k % 2 == 0 else 0.9, label=lab)
        lab = f"{case} (mixing degree {mixing_degree[c]:.3f})"
        for ax, arr, scale in ((zone_axes[0, 0], m1_kg, 1e6), (zone_axes[0, 1], m2_kg, 1e6),
                               (zone_axes[1, 0], T1_K, 1.0), (zone_axes[1, 1], T2_K, 1.0)):
            ax.plot(theta_cad, arr[c] * scale, color=color, ls=ls, lw=1.3, label=lab)
    if lift_panels == "by_kind":
        lift_axes[0].set_title("(a) intake valve lift")
        lift_axes[1].set_title("(a) exhaust valve lift")
    else:
        for ax, case in zip(lift_axes, case_names, strict=True):
            ax.set_title(f"(a) {case} valve timing")
    for ax in lift_axes:
        ax.set_ylabel("lift [mm]")
        ax.set_xlabel("crank angle [CAD]")
        ax.set_xlim(theta_cad[0], xlim_cad[1])
        ax.set_ylim(top=1.45 * ax.get_ylim()[1])  # room for the legend above the plateau
        ax.legend(fontsize=6, loc="upper left", ncol=2)
    names = (("(b) mixed zone mass", "m_1 [mg]"), ("(b) unmixed zone mass", "m_2 [mg]"),
             ("(b) mixed zone temperature", "T_1 [K]"),
             ("(b) unmixed zone temperature", "T_2 [K]"))
    window = (theta_cad >= xlim_cad[0]) & (theta_cad <= xlim_cad[1])
    for ax, (ttl, ylab), arr, scale in zip(zone_axes.ravel(), names,
                                           (m1_kg, m2_kg, T1_K, T2_K), (1e6, 1e6, 1.0, 1.0),
                                           strict=True):
        ax.set_title(ttl)
        ax.set_ylabel(ylab)
        _autoscale_y(ax, arr[:, window] * scale)
        ax.set_xlim(*xlim_cad)
        ax.set_xlabel("crank angle [CAD]")
    zone_axes[0, 0].legend(fontsize=7, loc="upper left")
    zone_axes[0, 1].legend(fontsize=7, loc="upper right")
    fig.suptitle(title)
    return fig


def _autoscale_y(ax, values: np.ndarray) -> None:
    """Fit the y range to the finite values shown (with a 5 % margin)."""
    finite = values[np.isfinite(values)]
    if finite.size:
        lo, hi = float(finite.min()), float(finite.max())
        pad = 0.05 * (hi - lo) if hi > lo else 0.05 * max(abs(hi), 1.0)
        ax.set_ylim(lo - pad, hi + pad)


def plot_sensitivity(max_lift_mm: np.ndarray, ramp_cad: np.ndarray, claim_names: Sequence[str],
                     holds: np.ndarray, values: np.ndarray | None = None,
                     quantities: Sequence[str] | None = None,
                     units: Sequence[str] | None = None, changed: np.ndarray | None = None,
                     value_change: np.ndarray | None = None,
                     expected: Sequence[str] | None = None) -> Figure:
    """Which conclusion holds for which lift profile: one map per claim.

    Each cell is one (ramp, max lift) profile, bordered, coloured by the verdict (legend) and
    labelled with the claim's measured value and "holds" / "fails".

    Parameters
    ----------
    max_lift_mm, ramp_cad : arrays (n_lifts,), (n_ramps,)
    claim_names : the n_claims conclusions
    holds : array (n_claims, n_lifts, n_ramps)
        1 (holds), 0 (fails), nan (infeasible or not solved).
    values : array like ``holds``, optional
        The measured quantity behind each verdict, printed in the cell.
    quantities, units : per claim, optional
        What the value is (shown under the map's title) and its unit.
    changed : bool array like ``holds``, optional
        Cells whose verdict the port limit of the flow area flips (against the curtain at every
        lift): drawn with a thick border and marked "flipped".
    value_change : array like ``holds``, optional
        |value / curtain-only value - 1|; its maximum is stated beside the legend.
    expected : per claim, optional
        The verdict's condition on the value (e.g. "> 1"), shown in the title.
    """
    import textwrap

    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch, Rectangle

    n = len(claim_names)
    ncols = 3
    nrows = (n + 1 + ncols - 1) // ncols  # one spare cell for the legend
    fig, axes = new_figure(nrows, ncols, width_in=8.6, height_in=3.0 * nrows, squeeze=False)
    cmap = ListedColormap(["#f4a6a6", "#a6dba0"]).with_extremes(bad="white")
    nl, nr = len(max_lift_mm), len(ramp_cad)
    for j, name in enumerate(claim_names):
        ax = axes.flat[j]
        ax.pcolormesh(np.arange(nr + 1) - 0.5, np.arange(nl + 1) - 0.5,
                      np.ma.masked_invalid(holds[j]), cmap=cmap, vmin=0, vmax=1,
                      edgecolors="k", linewidth=0.6)
        for a in range(nl):
            for b in range(nr):
                h = holds[j, a, b]
                if not np.isfinite(h):
                    text = "n/a"
                else:
                    verdict = "holds" if h else "fails"
                    text = verdict if values is None else f"{values[j, a, b]:.3g}\n{verdict}"
                if changed is not None and changed[j, a, b]:
                    text += "\nflipped"
                    ax.add_patch(Rectangle((b - 0.5, a - 0.5), 1, 1, fill=False, lw=2.5,
                                           edgecolor="k"))
                ax.text(b, a, text, ha="center", va="center", fontsize=6)
        ax.set_xticks(range(nr), [f"{r:g}" for r in ramp_cad])
        ax.set_yticks(range(nl), [f"{x:g}" for x in max_lift_mm])
        ax.set_xlim(-0.5, nr - 0.5)
        ax.set_ylim(-0.5, nl - 0.5)
        ttl = textwrap.fill(name.replace("_", " "), 30)
        if quantities is not None:
            unit = f" [{units[j]}]" if units is not None and units[j] not in ("", "1") else ""
            cond = f", holds if {expected[j]}" if expected is not None else ""
            ttl += "\n" + textwrap.fill(f"value: {quantities[j]}{unit}{cond}", 40)
        ax.set_title(ttl, fontsize=7)
        ax.set_xlabel("ramp length [CAD]")
        ax.set_ylabel("maximum lift [mm]")
        ax.grid(False)
    legend_ax = axes.flat[n]
    legend_ax.axis("off")
    legend_ax.legend(handles=[Patch(facecolor="#a6dba0", edgecolor="k", label="holds"),
                              Patch(facecolor="#f4a6a6", edgecolor="k", label="fails"),
                              Patch(facecolor="white", edgecolor="k",
                                    label="n/a: ramps do not fit,\nor a case failed")],
                     loc="upper center", title="verdict of each conclusion", fontsize=7)
    if changed is not None:
        note = (f"port limit of the flow area vs the\ncurtain at every lift: "
                f"{int(np.sum(changed))} verdict(s) flipped")
        if value_change is not None and np.isfinite(value_change).any():
            c, a, b = np.unravel_index(np.nanargmax(value_change), value_change.shape)
            note += (f";\nlargest value change {100 * np.nanmax(value_change):.1f} %\n"
                     f"({textwrap.shorten(claim_names[c].replace('_', ' '), 34)},\n"
                     f"{max_lift_mm[a]:g} mm, {ramp_cad[b]:g} CAD)")
        legend_ax.text(0.5, 0.35, note, ha="center", va="top", fontsize=7,
                       transform=legend_ax.transAxes)
    for ax in list(axes.flat)[n + 1:]:
        ax.axis("off")
    return fig
