"""The imaging chain on a stack of frames: segment every frame, then calibrate eta by each route.

Shared by the workflow scripts (one stage each) and the accuracy tests (the whole chain at once),
so that what is tested is what runs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camless.imaging.eta_calibration import EtaEstimate, ModelTable, calibrate
from camless.imaging.segmentation import (
    DENSE,
    MIXED,
    SPARSE,
    SegmentationParams,
    median_filter,
    mixture_fraction_map,
    piston_mask,
    segment_frame,
)
from camless.imaging.thermometry import (
    Thermometry,
    ZonalIntensities,
    normalizing_factor,
    thesis_thermometry,
    zonal_intensities,
)

__all__ = ["CalibrationParams", "ROUTES", "StackSegmentation", "background_maps",
           "calibrate_routes", "segment_stack"]

#: the routes scored: the thesis's temperature route, the area route with hard labels, and the
#: area route with partial-pixel mixture fractions at the front (background map where available)
ROUTES = ("temperature", "area_labels", "area_partial")


@dataclass(frozen=True)
class CalibrationParams:
    """Settings of the eta calibration (config ``imaging.calibration``).

    soot_emissivity : the thesis's 0.5 (U~_gas,1 = 0.5 U~_1); soot_emissivity_range : the
    variants for the temperature route's systematic allowance; A3 : fixed A_3 of (2.32) or None;
    T_piston_K : the piston's assumed temperature (the wall's, Table 2.1); eta_step : grid step of
    the fit; front_band_px, level_radius_px : the partial-pixel mixture fraction's band and local
    window, each varied (band +-1 px, radius x0.5 and x2, and a 3 px median for the front's
    intensities) for the area route's systematic allowance, together with the hard-label area
    (as if the front lay within a pixel);
    min_frames : fewest estimates per angle; interval_sigma : standard errors of the statistical
    interval; trusted_route : the route fed to the valve-timing
    studies.
    """

    soot_emissivity: float = 0.5
    soot_emissivity_range: tuple = (0.3, 0.7)
    A3: float | None = 1.0
    T_piston_K: float = 400.0
    eta_step: float = 0.05
    front_band_px: int = 3
    level_radius_px: int = 7
    min_frames: int = 2
    interval_sigma: float = 2.0
    trusted_route: str = "area_partial"


@dataclass(frozen=True)
class StackSegmentation:
    """Every frame segmented (arrays over frames n).

    labels (n, H, W) int8; cluster_mean, cluster_count (n, 4) by code; piston_mean (n,);
    mixed (n,) bool; n_iter (n,); filtered (n, H, W) uint16; area_labels (n,) mixed-labelled
    fraction of the scored pixels; area_partial (n,) mean partial-pixel mixture fraction;
    area_variants: name -> (n,) the same with other band/radius settings; has_background (n,);
    mixed_excess (n,) mean of (U - B)/U over the mixed-labelled pixels, B the gas-free map: the
    part of the mixed cluster's signal that is not the background's (nan without a map).
    """

    labels: np.ndarray
    cluster_mean: np.ndarray
    cluster_count: np.ndarray
    piston_mean: np.ndarray
    mixed: np.ndarray
    n_iter: np.ndarray
    filtered: np.ndarray
    area_labels: np.ndarray
    area_partial: np.ndarray
    area_variants: dict
    has_background: np.ndarray
    mixed_excess: np.ndarray


def background_maps(background: np.ndarray, background_theta: np.ndarray, median_px: int
                    ) -> dict[float, np.ndarray]:
    """Mean median-filtered gas-free frame per crank angle."""
    out = {}
    for a in np.unique(background_theta):
        stack = [median_filter(f, median_px).astype(np.float64)
                 for f in background[background_theta == a]]
        out[float(a)] = np.mean(stack, axis=0)
    return out


def _variants(band: int, radius: int) -> dict[str, tuple[int, int]]:
    return {f"band_{max(band - 1, 1)}px": (max(band - 1, 1), radius),
            f"band_{band + 1}px": (band + 1, radius),
            f"radius_{max(radius // 2, 1)}px": (band, max(radius // 2, 1)),
            f"radius_{2 * radius}px": (band, 2 * radius)}


def segment_stack(frames: np.ndarray, theta_cad: np.ndarray, window: np.ndarray,
                  exclusion: np.ndarray, params: SegmentationParams,
                  calib: CalibrationParams, background: np.ndarray | None = None,
                  background_theta: np.ndarray | None = None) -> StackSegmentation:
    """Segment every frame (thesis scheme) and measure the mixed-zone area fraction."""
    n = frames.shape[0]
    piston = piston_mask(window, params.piston_margin_px)
    no_bg = background is None or len(background) == 0
    bmaps = {} if no_bg else background_maps(background, background_theta, params.median_px)
    # variant: the front's partial fractions from a 3 px median (the filter's own bias)
    alt_px = 3 if params.median_px != 3 else 1
    bmaps_alt = {} if no_bg else background_maps(background, background_theta, alt_px)
    labels = np.zeros(frames.shape, np.int8)
    filtered = np.zeros(frames.shape, frames.dtype)
    cmean = np.full((n, 4), np.nan)
    ccount = np.zeros((n, 4))
    pmean = np.zeros(n)
    mixed = np.zeros(n, bool)
    n_iter = np.zeros(n, np.int64)
    a_lab = np.zeros(n)
    a_par = np.zeros(n)
    var = _variants(calib.front_band_px, calib.level_radius_px)
    a_var = {k: np.zeros(n) for k in list(var) + [f"median_{alt_px}px"]}
    has_bg = np.zeros(n, bool)
    excess = np.full(n, np.nan)
    scored = window & ~exclusion
    for k in range(n):
        seg = segment_frame(frames[k], window, exclusion, params, piston)
        labels[k], filtered[k] = seg.labels, seg.filtered
        cmean[k], pmean[k], mixed[k], n_iter[k] = seg.cluster_mean, seg.piston_mean, seg.mixed, \
            seg.n_iter
        for c in (MIXED, SPARSE, DENSE):
            ccount[k, c] = np.count_nonzero(seg.labels == c)
        a_lab[k] = ccount[k, MIXED] / scored.sum()
        bmap = bmaps.get(float(theta_cad[k]))
        has_bg[k] = bmap is not None
        m = seg.labels == MIXED
        if bmap is not None and m.any():
            u = seg.filtered[m].astype(np.float64)
            excess[k] = float(np.mean((u - bmap[m]) / u))
        f = mixture_fraction_map(seg.filtered, seg.labels, bmap, calib.front_band_px,
                                 calib.level_radius_px)
        a_par[k] = float(np.nanmean(f[scored]))
        for name, (b, r) in var.items():
            a_var[name][k] = float(np.nanmean(mixture_fraction_map(seg.filtered, seg.labels,
                                                                   bmap, b, r)[scored]))
        f_alt = mixture_fraction_map(median_filter(frames[k], alt_px), seg.labels,
                                     bmaps_alt.get(float(theta_cad[k])), calib.front_band_px,
                                     calib.level_radius_px)
        a_var[f"median_{alt_px}px"][k] = float(np.nanmean(f_alt[scored]))
    return StackSegmentation(labels, cmean, ccount, pmean, mixed, n_iter, filtered, a_lab, a_par,
                             a_var, has_bg, excess)


def calibrate_routes(theta_cad: np.ndarray, seg: StackSegmentation, model: ModelTable,
                     calib: CalibrationParams, T2_model_K: np.ndarray, cycles=None
                     ) -> tuple[dict[str, EtaEstimate], ZonalIntensities, Thermometry]:
    """eta by every route of :data:`ROUTES` (frames without a mixed zone count as area 0).

    ``T2_model_K``: the model's unmixed temperature at each frame's angle (eta-independent);
    ``cycles``: each frame's cycle, for the delete-one-cycle jackknife of the intervals.
    """
    theta = np.asarray(theta_cad, float)
    N, _ = normalizing_factor(theta, seg.piston_mean)
    zi = zonal_intensities(seg.cluster_mean, seg.cluster_count, seg.piston_mean, N)
    thermo = thesis_thermometry(zi, ~seg.mixed, T2_model_K, calib.T_piston_K,
                                calib.soot_emissivity, calib.A3)
    grid = np.arange(model.eta.min(), model.eta.max() + calib.eta_step / 2, calib.eta_step)
    t_var = {}
    for eps in calib.soot_emissivity_range:
        t_var[f"soot_emissivity_{eps:g}"] = thesis_thermometry(
            zi, ~seg.mixed, T2_model_K, calib.T_piston_K, eps, calib.A3).T1_K
    routes = {
        "temperature": calibrate("temperature", theta, thermo.T1_K, model, "T1_K", grid, t_var,
                                 calib.min_frames, calib.interval_sigma, cycles),
        "area_labels": calibrate("area_labels", theta, seg.area_labels, model, "V1_fraction",
                                 grid, None, calib.min_frames, calib.interval_sigma, cycles),
        "area_partial": calibrate("area_partial", theta, seg.area_partial, model, "V1_fraction",
                                  grid, seg.area_variants | {"hard_labels": seg.area_labels},
                                  calib.min_frames, calib.interval_sigma, cycles),
    }
    return routes, zi, thermo
