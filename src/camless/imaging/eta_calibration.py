"""Calibration of the mixing parameter eta of (2.24) from image estimates, sec. 2.3.2.

Two routes against the engine strand's eta sweep (Fig. 2.6), side by side:

- ``temperature`` (the thesis's): the eta whose model mixed-zone temperature T_1(theta; eta) best
  matches the estimates of :func:`camless.imaging.thermometry.thesis_thermometry`;
- ``area``: the eta whose model volume fraction V_1/V(theta; eta) best matches the mixed-zone area
  fraction of the window (Chosen: the projected area fraction stands for the volume fraction).

Both fit every imaged angle at once, each angle weighted by its cycle-to-cycle scatter: chi^2(eta)
= sum_theta (mean(theta) - model(theta; eta))^2 / se(theta)^2, se the standard error over cycles;
the model is interpolated in eta (monotone cubic, PCHIP) on a fine grid.  The statistical interval
is chi^2 <= chi^2_min + sigma^2 s (sigma = 2: about 95 %; s = max(1, chi^2_min/dof), widened
when the scatter does not explain the misfit); the systematic allowance is the spread of the
estimates of variant analyses (another soot emissivity, another front treatment), added in
quadrature on each side.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

__all__ = ["EtaEstimate", "ModelTable", "calibrate", "fit_eta", "model_table", "study_eta",
           "per_angle_stats"]


@dataclass(frozen=True)
class ModelTable:
    """Model traces of the eta sweep at the imaged angles.

    eta (k,); theta_cad (m,); T1_K, T2_K, V1_fraction (k, m).
    """

    eta: np.ndarray
    theta_cad: np.ndarray
    T1_K: np.ndarray
    T2_K: np.ndarray
    V1_fraction: np.ndarray

    def curves(self, name: str, eta_grid: np.ndarray) -> np.ndarray:
        """``name`` (T1_K, T2_K or V1_fraction) on ``eta_grid`` x angles (PCHIP in eta)."""
        from scipy.interpolate import PchipInterpolator

        y = getattr(self, name)
        out = np.full((np.size(eta_grid), y.shape[1]), np.nan)
        ok = np.all(np.isfinite(y), axis=0)
        if ok.any():
            out[:, ok] = PchipInterpolator(self.eta, y[:, ok], axis=0,
                                           extrapolate=False)(eta_grid)
        return out


def model_table(sweep_theta_cad, eta, T1_K, T2_K, V1_m3, V_cyl_m3, angles_cad) -> ModelTable:
    """:class:`ModelTable` from the eta sweep's arrays, linear in crank angle."""
    th = np.asarray(sweep_theta_cad, float)
    ang = np.asarray(angles_cad, float)
    if ang.min() < th.min() or ang.max() > th.max():
        raise ValueError(f"imaged angles {ang.min()}..{ang.max()} CAD lie outside the eta "
                         f"sweep's {th.min()}..{th.max()} CAD")

    def at(y):
        y = np.asarray(y, float)
        return np.array([np.interp(ang, th, row) for row in y])

    V1 = np.asarray(V1_m3, float) / np.asarray(V_cyl_m3, float)[None, :]
    return ModelTable(np.asarray(eta, float), ang, at(T1_K), at(T2_K), at(V1))


def per_angle_stats(theta_cad, values, angles) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean, standard error over cycles and count of the finite values at each angle."""
    theta = np.asarray(theta_cad, float)
    v = np.asarray(values, float)
    mean, se, n = [], [], []
    for a in angles:
        x = v[(theta == a) & np.isfinite(v)]
        n.append(x.size)
        mean.append(x.mean() if x.size else np.nan)
        se.append(x.std(ddof=1) / np.sqrt(x.size) if x.size > 1 else np.nan)
    return np.array(mean), np.array(se), np.array(n)


@dataclass(frozen=True)
class EtaEstimate:
    """One route's eta with its intervals.

    route : name; eta : best estimate; lo, hi : interval (statistical and systematic combined);
    stat_lo, stat_hi : statistical interval; systematic : variant name -> its eta;
    at_edge : the estimate lies at an end of the eta sweep (the true minimum may lie beyond);
    angles_cad : the angles fitted; mean, se : per-angle estimate and standard error;
    eta_grid, chi2 : the objective; chi2_min, dof.
    """

    route: str
    eta: float
    lo: float
    hi: float
    stat_lo: float
    stat_hi: float
    at_edge: bool
    angles_cad: np.ndarray
    mean: np.ndarray
    se: np.ndarray
    eta_grid: np.ndarray
    chi2: np.ndarray
    chi2_min: float
    dof: int
    systematic: dict = field(default_factory=dict)


def fit_eta(theta_cad, values, model: ModelTable, name: str, eta_grid: np.ndarray,
            min_frames: int = 2, sigma: float = 2.0) -> tuple:
    """Weighted least squares of ``values`` (per frame) against the model curve ``name``.

    Angles with fewer than ``min_frames`` finite values, without scatter (e.g. no mixed zone in
    any frame), or where the model is undefined (empty mixed zone) at some eta of the grid, are
    left out.

    The statistical interval is chi^2 <= chi^2_min + sigma^2 s (``sigma`` standard errors).

    Returns (eta_hat, stat_lo, stat_hi, chi2 on the grid, chi2_min, dof, angles, mean, se).
    """
    curves = model.curves(name, eta_grid)  # (n_grid, m)
    mean, se, n = per_angle_stats(theta_cad, values, model.theta_cad)
    use = ((n >= min_frames) & np.all(np.isfinite(curves), axis=0) & np.isfinite(se)
           & (np.nan_to_num(se) > 0))
    if not use.any():
        raise ValueError(f"eta fit on {name}: no angle with at least {min_frames} estimates "
                         f"and a defined model")
    se_u = se[use]
    chi2 = np.sum(((mean[use][None, :] - curves[:, use]) / se_u[None, :]) ** 2, axis=1)
    i = int(np.argmin(chi2))
    cmin = float(chi2[i])
    dof = max(int(use.sum()) - 1, 1)
    scale = max(1.0, cmin / dof)
    inside = np.flatnonzero(chi2 <= cmin + sigma**2 * scale)
    return (float(eta_grid[i]), float(eta_grid[inside.min()]), float(eta_grid[inside.max()]),
            chi2, cmin, dof, model.theta_cad[use], mean[use], se[use])


def jackknife_se(theta_cad, values, cycles, model: ModelTable, name: str, eta_grid,
                 min_frames: int = 2) -> tuple[float, int]:
    """Delete-one-cycle jackknife standard error of the fitted eta, and the number of cycles.

    Leaving out whole cycles keeps whatever the frames of one cycle share (the structure of the
    mixed zone) together, which the per-angle chi^2 treats as independent.
    """
    cyc = np.asarray(cycles)
    ids = np.unique(cyc)
    if ids.size < 3:
        return float("nan"), int(ids.size)
    etas = []
    for c in ids:
        keep = cyc != c
        try:
            etas.append(fit_eta(np.asarray(theta_cad)[keep], np.asarray(values)[keep], model,
                                name, eta_grid, min_frames)[0])
        except ValueError:
            return float("nan"), int(ids.size)
    etas = np.array(etas)
    n = etas.size
    return float(np.sqrt((n - 1) / n * np.sum((etas - etas.mean()) ** 2))), n


def calibrate(route: str, theta_cad, values, model: ModelTable, name: str,
              eta_grid: np.ndarray, variants: Mapping[str, np.ndarray] | None = None,
              min_frames: int = 2, sigma: float = 2.0, cycles=None) -> EtaEstimate:
    """Fit eta and add the systematic allowance from ``variants`` (name -> per-frame values).

    With ``cycles`` (per frame) the statistical interval is widened, where needed, to
    eta +- t * SE_jackknife, t the Student quantile of the ``sigma`` coverage for the number of
    cycles less one.
    """
    from scipy.stats import norm, t

    eta, slo, shi, chi2, cmin, dof, ang, mean, se = fit_eta(theta_cad, values, model, name,
                                                            eta_grid, min_frames, sigma)
    if cycles is not None:
        se_j, n_c = jackknife_se(theta_cad, values, cycles, model, name, eta_grid, min_frames)
        if np.isfinite(se_j):
            half = float(t.ppf(norm.cdf(sigma), n_c - 1)) * se_j
            slo, shi = min(slo, eta - half), max(shi, eta + half)
    sys = {}
    for vname, vals in (variants or {}).items():
        sys[vname] = fit_eta(theta_cad, vals, model, name, eta_grid, min_frames)[0]
    below = max([0.0] + [eta - e for e in sys.values()])
    above = max([0.0] + [e - eta for e in sys.values()])
    lo = eta - float(np.hypot(eta - slo, below))
    hi = eta + float(np.hypot(shi - eta, above))
    step = float(eta_grid[1] - eta_grid[0])
    at_edge = eta <= eta_grid[0] + step / 2 or eta >= eta_grid[-1] - step / 2
    return EtaEstimate(route, eta, max(lo, float(eta_grid[0])), min(hi, float(eta_grid[-1])),
                       slo, shi, bool(at_edge), ang, mean, se, eta_grid, chi2, cmin, dof, sys)


def study_eta(twozone: Mapping, eta_calibration_path: str | None) -> tuple[float, str]:
    """The eta a valve-timing study uses and where it came from.

    ``twozone`` is config ``engine.twozone``: with ``eta_source: fixed`` its ``eta``; with
    ``imaging`` the trusted route's eta of ``results/imaging/eta_calibration.h5``.
    """
    source = twozone.get("eta_source", "fixed")
    if source == "fixed":
        return float(twozone["eta"]), "fixed: config engine.twozone.eta"
    if source != "imaging":
        raise ValueError(f"engine.twozone.eta_source must be 'fixed' or 'imaging', got {source!r}")
    if not eta_calibration_path:
        raise ValueError("engine.twozone.eta_source is 'imaging' but no eta calibration artifact "
                         "was given")
    from camless.artifacts import read_artifact

    art = read_artifact(eta_calibration_path, stage="imaging_eta_calibration",
                        require=["eta", "eta_lo", "eta_hi", "trusted_route"])
    eta = float(art["eta"])
    return eta, (f"imaging: {eta_calibration_path} (route {art['trusted_route']}, interval "
                 f"[{float(art['eta_lo']):.3g}, {float(art['eta_hi']):.3g}])")
