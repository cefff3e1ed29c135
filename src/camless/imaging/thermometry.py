"""Zonal temperature estimation of sec. 2.3.2: N(theta), normalized intensities, (2.31)-(2.32).

- N(theta): the piston pixels (outside the window) should stay constant (the piston is at
  coolant-controlled temperature); their mean falls as the ambient gap thickens, so
  tau_amb(theta) = tau~ N(theta) and every mean intensity is normalized, U~ = U/N(theta)
  (Fig. 2.10).  N is the per-angle mean piston intensity over cycles relative to the first angle.
- The unmixed zone's gas intensity is its normalized mean intensity (its soot at T_2 outshines the
  background); the mixed zone's is the thesis's "half of U~_1": U~_gas,1 = eps_soot U~_1 with the
  soot emissivity 0.5 (eq. (2.31) with tau_gas = 1 - eps_gas and eps_bg ~ 1).
- The in-situ Planck function (2.32) is fitted to the unmixed zone before inflow (the model's
  T_2, independent of eta) and the piston (at the wall temperature); it turns gas intensities
  into temperatures (Fig. 2.11).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camless.imaging.planck import InSituPlanck, fit_in_situ_planck

__all__ = ["ZonalIntensities", "normalizing_factor", "zonal_intensities", "thesis_thermometry",
           "Thermometry"]


def normalizing_factor(theta_cad: np.ndarray, piston_mean: np.ndarray) -> tuple[np.ndarray,
                                                                                 np.ndarray]:
    """N(theta) per frame and per distinct angle: piston mean over cycles / that of the first.

    Returns (N per frame, (angles, N per angle) stacked as a (2, n_angles) array).
    """
    theta = np.asarray(theta_cad, dtype=float)
    ang = np.unique(theta)
    per_angle = np.array([np.mean(piston_mean[theta == a]) for a in ang])
    N_ang = per_angle / per_angle[0]
    N = N_ang[np.searchsorted(ang, theta)]
    return N, np.vstack([ang, N_ang])


@dataclass(frozen=True)
class ZonalIntensities:
    """Normalized mean intensities per frame (Fig. 2.10).

    mixed, sparse, dense, piston : ndarray (n,)  (nan where the cluster is absent)
    unmixed : ndarray (n,) pixel-weighted mean over the sparse and dense clusters
    N : ndarray (n,) the normalizing factor of each frame's angle
    """

    mixed: np.ndarray
    sparse: np.ndarray
    dense: np.ndarray
    unmixed: np.ndarray
    piston: np.ndarray
    N: np.ndarray


def zonal_intensities(cluster_mean: np.ndarray, cluster_count: np.ndarray,
                      piston_mean: np.ndarray, N: np.ndarray) -> ZonalIntensities:
    """Normalize cluster means (n, 4; codes 1 mixed, 2 sparse, 3 dense) by N(theta)."""
    cm = np.asarray(cluster_mean, dtype=float) / N[:, None]
    cnt = np.asarray(cluster_count, dtype=float)
    w = cnt[:, 2:4]
    with np.errstate(invalid="ignore"):
        unm = np.nansum(cm[:, 2:4] * w, axis=1) / w.sum(axis=1)
    return ZonalIntensities(cm[:, 1], cm[:, 2], cm[:, 3], unm, piston_mean / N, N)


@dataclass(frozen=True)
class Thermometry:
    """In-situ Planck fit and the zone temperatures it gives (Fig. 2.11).

    planck : InSituPlanck; fit_U, fit_T_K : the samples it was fitted to;
    T1_K, T2_K : ndarray (n,) estimated mixed / unmixed zone temperatures (nan where absent);
    U_gas1 : ndarray (n,) the mixed zone's gas intensity used.
    """

    planck: InSituPlanck
    fit_U: np.ndarray
    fit_T_K: np.ndarray
    T1_K: np.ndarray
    T2_K: np.ndarray
    U_gas1: np.ndarray


def thesis_thermometry(zi: ZonalIntensities, before_inflow: np.ndarray, T2_model_K: np.ndarray,
                       T_piston_K: float, soot_emissivity: float = 0.5,
                       A3: float | None = 1.0) -> Thermometry:
    """The thesis's route from intensities to temperatures, sec. 2.3.2.

    Parameters
    ----------
    zi : ZonalIntensities
    before_inflow : bool array (n,)
        Frames without a mixed zone: their unmixed intensity is paired with the model's T_2.
    T2_model_K : ndarray (n,)
        The model's unmixed-zone (= cylinder, before inflow) temperature at each frame's angle.
    T_piston_K : float
        The piston's assumed temperature, the wall temperature of Table 2.1 (400 K).
    soot_emissivity : float
        U~_gas,1 = soot_emissivity * U~_1 (0.5: "the half of U~_1").
    A3 : float or None
        A_3 of (2.32) held fixed (two temperatures identify two parameters), or None to fit it.
    """
    sel = np.asarray(before_inflow, bool) & np.isfinite(zi.unmixed)
    if not sel.any():
        raise ValueError("in-situ Planck fit: no frame without a mixed zone (before inflow)")
    U = np.concatenate([zi.unmixed[sel], zi.piston])
    T = np.concatenate([np.asarray(T2_model_K, float)[sel], np.full(zi.piston.size,
                                                                    float(T_piston_K))])
    planck = fit_in_situ_planck(U, T, A3=A3)
    U_gas1 = soot_emissivity * zi.mixed
    return Thermometry(planck, U, T, planck.temperature(U_gas1), planck.temperature(zi.unmixed),
                       U_gas1)
