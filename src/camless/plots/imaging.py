"""Figures of the imaging strand (thesis sec. 2.3.2): data in, matplotlib Figure out."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure

from camless.plots._style import new_figure

__all__ = ["plot_intensities", "plot_segmentation", "plot_temperatures"]

# Fig. 2.8's colours: excluded dark blue, mixed light blue, sparse soot yellow, dense soot red
_SEG_CMAP = ListedColormap(["#00008b", "#87cefa", "#ffd700", "#d62728"])


def plot_segmentation(angles_cad: Sequence[float], raw: Sequence[np.ndarray],
                      labels: Sequence[np.ndarray], n_levels: int = 12) -> Figure:
    """Fig. 2.8: raw (left, discontinuous colour map) and segmented (right) frames by row.

    ``labels`` use the codes 0 excluded, 1 mixed, 2 sparse, 3 dense.
    """
    n = len(angles_cad)
    fig, axes = new_figure(n, 2, width_in=6.0, height_in=2.3 * n + 0.4, squeeze=False)
    for r, (a, img, lab) in enumerate(zip(angles_cad, raw, labels, strict=True)):
        lo, hi = np.percentile(img, [1.0, 99.0])
        norm = BoundaryNorm(np.linspace(lo, hi, n_levels + 1), 256, extend="both")
        im = axes[r, 0].imshow(img, cmap="jet", norm=norm, interpolation="nearest")
        fig.colorbar(im, ax=axes[r, 0], shrink=0.85, label="counts")
        axes[r, 1].imshow(lab, cmap=_SEG_CMAP, vmin=-0.5, vmax=3.5, interpolation="nearest")
        axes[r, 0].set_ylabel(f"{a:g} CAD")
        for ax in axes[r]:
            ax.set_xticks([])
            ax.set_yticks([])
            ax.grid(False)
    axes[0, 0].set_title("raw")
    axes[0, 1].set_title("segmented")
    handles = [axes[0, 1].scatter([], [], marker="s", color=_SEG_CMAP(i), label=t)
               for i, t in enumerate(["excluded", "mixed", "sparse soot", "dense soot"])]
    fig.legend(handles=handles, loc="outside lower center", ncol=4)
    return fig


def _by_angle(theta, values):
    ang = np.unique(theta)
    mean = np.array([np.nanmean(values[theta == a]) if np.isfinite(values[theta == a]).any()
                     else np.nan for a in ang])
    std = np.array([np.nanstd(values[theta == a]) if np.isfinite(values[theta == a]).any()
                    else np.nan for a in ang])
    return ang, mean, std


def plot_intensities(theta_cad: np.ndarray, U: Mapping[str, np.ndarray], N_angles: np.ndarray,
                     N: np.ndarray) -> Figure:
    """Fig. 2.10: normalized cluster intensities U~_j (mean and cycle-to-cycle spread) by angle.

    ``U`` has keys ``dense`` (red), ``sparse`` (blue), ``mixed`` (light blue), ``piston``
    (black), each per frame.  A second panel shows N(theta).
    """
    fig, (ax, axn) = new_figure(2, 1, height_in=5.5, sharex=True,
                                gridspec_kw={"height_ratios": [3, 1]})
    styles = {"dense": ("red", "dense soot (unmixed)"), "sparse": ("blue", "sparse soot (unmixed)"),
              "mixed": ("#5bc0eb", "mixed zone"), "piston": ("black", "piston head")}
    for key, (color, label) in styles.items():
        ang, m, s = _by_angle(theta_cad, U[key])
        ax.errorbar(ang, m, yerr=s, color=color, marker="o", ms=4, capsize=3, label=label)
    ax.set_yscale("log")
    ax.set_ylabel("normalized mean intensity U~ [counts]")
    ax.legend(loc="center right", fontsize=7)
    ax.set_title("Normalized intensity (thesis Fig. 2.10)")
    axn.plot(N_angles, N, "k-o", ms=4)
    axn.set_ylabel("N(theta)")
    axn.set_xlabel("crank angle [CAD]")
    return fig


def plot_temperatures(theta_cad: np.ndarray, T1_est: np.ndarray, T2_est: np.ndarray,
                      model_angles: np.ndarray, T1_model: np.ndarray, T2_model: np.ndarray,
                      eta_thesis: float, T1_trusted: np.ndarray | None, eta_trusted: float,
                      routes: Mapping[str, tuple[float, float, float]],
                      true_eta: float | None) -> Figure:
    """Fig. 2.11 (left): model and estimated zone temperatures at the temperature route's eta;
    (right): eta of every route with its interval, beside the true eta when known.

    ``T1_model``, ``T2_model`` at ``eta_thesis``; ``T1_trusted`` the model T1 at the trusted
    route's eta (dashed); ``routes``: name -> (eta, lo, hi).
    """
    fig, (ax, axr) = new_figure(1, 2, width_in=8.0, height_in=4.0,
                                gridspec_kw={"width_ratios": [2.2, 1]})
    ax.plot(model_angles, T1_model, "s-", color="blue", label=f"mixed, model (eta = "
            f"{eta_thesis:.3g})")
    ang, m, s = _by_angle(theta_cad, T1_est)
    ax.errorbar(ang, m, yerr=s, fmt="o", color="#5bc0eb", capsize=3, label="mixed, estimate")
    ax.plot(model_angles, T2_model, "s-", color="red", label="unmixed, model")
    ang, m, s = _by_angle(theta_cad, T2_est)
    ax.errorbar(ang, m, yerr=s, fmt="o", color="magenta", capsize=3, label="unmixed, estimate")
    if T1_trusted is not None:
        ax.plot(model_angles, T1_trusted, "s--", color="blue", alpha=0.5, mfc="none",
                label=f"mixed, model (eta = {eta_trusted:.3g}, area route)")
    ax.set_xlabel("crank angle [CAD]")
    ax.set_ylabel("temperature [K]")
    ax.legend(loc="center right", fontsize=7)
    ax.set_title("Zonal temperatures (thesis Fig. 2.11)")
    names = list(routes)
    for i, name in enumerate(names):
        eta, lo, hi = routes[name]
        axr.errorbar([eta], [i], xerr=[[eta - lo], [hi - eta]], fmt="o", capsize=4,
                     color=f"C{i}")
    if true_eta is not None:
        axr.axvline(true_eta, color="k", ls="--", lw=1, label=f"true eta = {true_eta:g}")
        axr.legend(loc="lower right", fontsize=7)
    axr.axvline(8.0, color="0.5", ls=":", lw=1)
    axr.set_yticks(range(len(names)))
    axr.set_yticklabels([n.replace("_", "\n") for n in names], fontsize=7)
    axr.set_ylim(-0.5, len(names) - 0.5)
    axr.set_xlabel("eta")
    axr.set_title("eta by route")
    return fig
