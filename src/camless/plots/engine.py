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


def plot_valve_study(theta_cad: np.ndarray, case_names: Sequence[str], valve_names: Sequence[str],
                     lift_mm: np.ndarray, m1_kg: np.ndarray, m2_kg: np.ndarray,
                     T1_K: np.ndarray, T2_K: np.ndarray, mixing_degree: np.ndarray,
                     title: str, xlim_cad: tuple[float, float]) -> Figure:
    """Figs. 2.12-2.14: (a) valve profiles of each case, (b) zonal masses and temperatures.

    Parameters
    ----------
    theta_cad : array (n,)
    case_names : names of the c cases
    valve_names : names of the v valves
    lift_mm : array (c, v, n)
    m1_kg, m2_kg, T1_K, T2_K : arrays (c, n)
    mixing_degree : array (c,)
    title : figure title
    xlim_cad : crank-angle range of panel (b)
    """
    fig, axes = new_figure(3, 2, height_in=7.0, width_in=8.0)
    ax_lift = axes[0, 0]
    ax_lift2 = axes[0, 1]
    for c, case in enumerate(case_names):
        color, ls = _STYLES[c % len(_STYLES)]
        for k, v in enumerate(valve_names):
            ax = ax_lift if v.startswith("intake") else ax_lift2
            ax.plot(theta_cad, lift_mm[c, k], color=color, ls=ls, lw=1.2 if k % 2 == 0 else 0.8,
                    label=f"{case}: {v}")
        lab = f"{case} (mixing {mixing_degree[c]:.3f})"
        axes[1, 0].plot(theta_cad, m1_kg[c] * 1e6, color=color, ls=ls, label=lab)
        axes[1, 1].plot(theta_cad, m2_kg[c] * 1e6, color=color, ls=ls)
        axes[2, 0].plot(theta_cad, T1_K[c], color=color, ls=ls)
        axes[2, 1].plot(theta_cad, T2_K[c], color=color, ls=ls)
    ax_lift.set_title("(a) intake valve lift")
    ax_lift2.set_title("(a) exhaust valve lift")
    for ax in (ax_lift, ax_lift2):
        ax.set_ylabel("lift [mm]")
        ax.legend(fontsize=6, loc="upper right")
    axes[1, 0].set_title("(b) mixed zone")
    axes[1, 1].set_title("(b) unmixed zone")
    axes[1, 0].set_ylabel("m_1 [mg]")
    axes[1, 1].set_ylabel("m_2 [mg]")
    axes[2, 0].set_ylabel("T_1 [K]")
    axes[2, 1].set_ylabel("T_2 [K]")
    axes[1, 0].legend(fontsize=7, loc="lower right")
    window = (theta_cad >= xlim_cad[0]) & (theta_cad <= xlim_cad[1])
    for ax, arr, scale in ((axes[1, 0], m1_kg, 1e6), (axes[1, 1], m2_kg, 1e6),
                           (axes[2, 0], T1_K, 1.0), (axes[2, 1], T2_K, 1.0)):
        _autoscale_y(ax, arr[:, window] * scale)
        ax.set_xlim(*xlim_cad)
        ax.set_xlabel("crank angle [CAD]")
    for ax in (ax_lift, ax_lift2):
        ax.set_xlim(theta_cad[0], xlim_cad[1])
        ax.set_xlabel("crank angle [CAD]")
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
                     holds: np.ndarray) -> Figure:
    """Which conclusion holds for which lift profile: one panel per claim.

    ``holds`` has shape (n_claims, n_lifts, n_ramps) with 1 (holds), 0 (fails), nan (infeasible).
    """
    n = len(claim_names)
    fig, axes = new_figure(1, n, width_in=2.2 * n, height_in=2.6, squeeze=False)
    for j, name in enumerate(claim_names):
        ax = axes[0, j]
        ax.imshow(holds[j], origin="lower", cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
        ax.set_xticks(range(len(ramp_cad)), [f"{r:g}" for r in ramp_cad])
        ax.set_yticks(range(len(max_lift_mm)), [f"{x:g}" for x in max_lift_mm])
        ax.set_title(name.replace("_", " "), fontsize=7)
        ax.set_xlabel("ramp [CAD]")
        ax.grid(False)
        if j == 0:
            ax.set_ylabel("max lift [mm]")
    return fig
