"""Image process of sec. 2.3.2: median filter, exclusion, beta-weighted K-means of eq. (2.30).

Each pixel i has an intensity U_i and a position P_i; cluster j has means (U_j, P_j).  The cost
(2.30) is

    J_ij = beta |U_i - U_j|^2 + (1 - beta) ||P_i - P_j||,

minimized by the thesis's iteration: assign every pixel to its cheapest cluster, update the means,
repeat until no assignment changes.  Intensities are scaled to [0, 1] by the 1st and 99th
percentiles of the scored pixels and positions by the window radius, so that beta weighs
dimensionless terms.  The thesis's scheme: two clusters (dense and sparse soot of the unmixed
zone) before inflow, a third for the mixed zone once it exists; the decision whether it exists is
:func:`mixed_zone_present`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = ["SegmentationParams", "FrameSegmentation", "kmeans_thesis",
           "kmeans_thesis_reference", "median_filter",
           "mixed_zone_present", "segment_frame", "mixture_fraction_map", "label_codes"]

#: segmentation labels (as the truth's): 0 not scored, 1 mixed, 2 sparse soot, 3 dense soot
NOT_SCORED, MIXED, SPARSE, DENSE = 0, 1, 2, 3


def label_codes() -> dict[str, int]:
    return {"not_scored": NOT_SCORED, "mixed": MIXED, "sparse": SPARSE, "dense": DENSE}


@dataclass(frozen=True)
class SegmentationParams:
    """Settings of the image process (config ``imaging.processing``).

    median_px : odd aperture of the median filter (3 or 5: OpenCV's 16-bit median).
    beta : weight of the intensity term of (2.30), in [0, 1].
    max_iterations : cap of the K-means iteration.
    mixed_max_ratio, mixed_min_fraction : a mixed zone exists when at least ``mixed_min_fraction``
        of the scored pixels are darker than ``mixed_max_ratio`` times the piston's intensity
        (the nearly transparent mixed zone shows the coolant-temperature head, as dark as the
        piston at wall temperature; soot-laden residual is several times brighter).
    piston_margin_px : pixels of the window rim left out of the piston (outside-window) mean.
    """

    median_px: int = 5
    beta: float = 0.99
    max_iterations: int = 100
    mixed_max_ratio: float = 3.0
    mixed_min_fraction: float = 0.01
    piston_margin_px: int = 3

    def __post_init__(self) -> None:
        if self.median_px not in (1, 3, 5):
            raise ValueError(f"median_px must be 1, 3 or 5, got {self.median_px}")
        if not 0.0 <= self.beta <= 1.0:
            raise ValueError(f"beta must lie in [0, 1], got {self.beta}")


def median_filter(frame: np.ndarray, ksize: int) -> np.ndarray:
    """Median filter (OpenCV) of a 2-D frame; removes hot/dead pixels and isolated specks."""
    import cv2

    if ksize <= 1:
        return np.asarray(frame)
    arr = np.ascontiguousarray(frame)
    if arr.dtype not in (np.uint8, np.uint16, np.float32):
        arr = arr.astype(np.float32)
    return cv2.medianBlur(arr, ksize)


@njit(cache=True)
def _kmeans_kernel(u, px, py, mu, mx, my, beta, max_iter, labels):  # pragma: no cover - numba
    n = u.size
    k = mu.size
    cnt = np.zeros(k)
    su = np.zeros(k)
    sx = np.zeros(k)
    sy = np.zeros(k)
    it = 0
    for it in range(1, max_iter + 1):
        changed = 0
        for i in range(n):
            best = 0
            bc = 1e300
            for j in range(k):
                du = u[i] - mu[j]
                c = beta * du * du + (1.0 - beta) * np.sqrt((px[i] - mx[j]) ** 2
                                                             + (py[i] - my[j]) ** 2)
                if c < bc:
                    bc = c
                    best = j
            if labels[i] != best:
                labels[i] = best
                changed += 1
        if changed == 0 and it > 1:
            break
        cnt[:] = 0.0
        su[:] = 0.0
        sx[:] = 0.0
        sy[:] = 0.0
        for i in range(n):
            j = labels[i]
            cnt[j] += 1.0
            su[j] += u[i]
            sx[j] += px[i]
            sy[j] += py[i]
        for j in range(k):
            if cnt[j] > 0:
                mu[j] = su[j] / cnt[j]
                mx[j] = sx[j] / cnt[j]
                my[j] = sy[j] / cnt[j]
    return it


def kmeans_thesis(u: np.ndarray, px: np.ndarray, py: np.ndarray, k: int, beta: float,
                  max_iterations: int = 100, init_u: np.ndarray | None = None
                  ) -> tuple[np.ndarray, np.ndarray, int]:
    """K-means with the cost (2.30); clusters returned in order of increasing mean intensity.

    Initial means (step 1 of the thesis's iteration): intensities ``init_u`` if given, else at
    the (j + 1/2)/k quantiles; positions at the common centroid (so the first assignment is by
    intensity alone).  Deterministic.

    Returns
    -------
    labels : ndarray of int (0 .. k-1, darkest first)
    mean_u : ndarray (k,)
    n_iter : int
    """
    u = np.ascontiguousarray(u, dtype=np.float64)
    px = np.ascontiguousarray(px, dtype=np.float64)
    py = np.ascontiguousarray(py, dtype=np.float64)
    mu = (np.quantile(u, (np.arange(k) + 0.5) / k) if init_u is None
          else np.array(init_u, dtype=np.float64))
    mx = np.full(k, px.mean())
    my = np.full(k, py.mean())
    labels = np.full(u.size, -1, dtype=np.int64)
    n_iter = _kmeans_kernel(u, px, py, mu, mx, my, float(beta), int(max_iterations), labels)
    order = np.argsort(mu)
    rank = np.empty(k, dtype=np.int64)
    rank[order] = np.arange(k)
    return rank[labels], mu[order], int(n_iter)


def kmeans_thesis_reference(u, px, py, init_u, beta: float, max_iterations: int = 100
                            ) -> tuple[np.ndarray, np.ndarray, int]:
    """Plain-NumPy K-means with the cost (2.30), the same iteration as :func:`kmeans_thesis`.

    The slow reference for tests and benchmarks (vectorized over pixels and clusters).
    """
    u, px, py = (np.asarray(a, dtype=np.float64) for a in (u, px, py))
    mu = np.array(init_u, dtype=np.float64)
    k = mu.size
    mx, my = np.full(k, px.mean()), np.full(k, py.mean())
    labels = np.full(u.size, -1)
    it = 0
    for it in range(1, max_iterations + 1):
        cost = (beta * (u[:, None] - mu[None, :]) ** 2
                + (1.0 - beta) * np.hypot(px[:, None] - mx[None, :], py[:, None] - my[None, :]))
        new = np.argmin(cost, axis=1)
        if it > 1 and np.array_equal(new, labels):
            break
        labels = new
        for j in range(k):
            sel = labels == j
            if sel.any():
                mu[j], mx[j], my[j] = u[sel].mean(), px[sel].mean(), py[sel].mean()
    order = np.argsort(mu)
    rank = np.empty(k, dtype=np.int64)
    rank[order] = np.arange(k)
    return rank[labels], mu[order], it


def mixed_zone_present(u_scored: np.ndarray, piston_level: float, max_ratio: float,
                       min_fraction: float) -> bool:
    """Decision whether the mixed zone exists yet: enough scored pixels as dark as the wall.

    ``u_scored``: filtered intensities of the scored pixels; ``piston_level``: the mean filtered
    intensity of the piston pixels of the same frame.
    """
    if u_scored.size == 0:
        return False
    return bool(np.mean(u_scored <= max_ratio * piston_level) >= min_fraction)


@dataclass(frozen=True)
class FrameSegmentation:
    """One segmented frame.

    labels (H, W) int8 codes (0 not scored, 1 mixed, 2 sparse, 3 dense); filtered frame;
    cluster_mean[code] the mean filtered intensity of each code 1..3 (nan if absent; index 0
    unused); piston_mean; mixed (bool); n_iter.
    """

    labels: np.ndarray
    filtered: np.ndarray
    cluster_mean: np.ndarray
    piston_mean: float
    mixed: bool
    n_iter: int


def piston_mask(window: np.ndarray, margin_px: int) -> np.ndarray:
    """Pixels outside the window, at least ``margin_px`` away from its rim (the piston crown)."""
    import cv2

    if margin_px <= 0:
        return ~window
    k = np.ones((2 * margin_px + 1, 2 * margin_px + 1), np.uint8)
    return ~cv2.dilate(window.astype(np.uint8), k).astype(bool)


def segment_frame(frame: np.ndarray, window: np.ndarray, exclusion: np.ndarray,
                  params: SegmentationParams, piston: np.ndarray | None = None
                  ) -> FrameSegmentation:
    """The thesis's image process on one frame: filter, exclude, decide, cluster (2.30)."""
    filt = median_filter(frame, params.median_px)
    scored = window & ~exclusion
    if piston is None:
        piston = piston_mask(window, params.piston_margin_px)
    piston_mean = float(filt[piston].mean())
    U = filt[scored].astype(np.float64)
    mixed = mixed_zone_present(U, piston_mean, params.mixed_max_ratio, params.mixed_min_fraction)
    lo, hi = np.percentile(U, [1.0, 99.0])
    u = (U - lo) / max(hi - lo, 1e-12)
    ii, jj = np.nonzero(scored)
    h, w = frame.shape
    r = max(np.sqrt(scored.sum() / np.pi), 1.0)
    py = ((h - 1) / 2.0 - ii) / r
    px = (jj - (w - 1) / 2.0) / r
    # initial means: the unmixed zone's two soot levels at the quartiles of the bright pixels,
    # the mixed zone's at the mean of the dark ones (those that made the decision)
    dark = U <= params.mixed_max_ratio * piston_mean
    bright = u[~dark] if (~dark).any() else u
    init = list(np.quantile(bright, [0.25, 0.75]))
    if mixed:
        init = [float(u[dark].mean())] + init
    lab, _, n_iter = kmeans_thesis(u, px, py, len(init), params.beta, params.max_iterations,
                                   np.array(init))
    codes = np.array([MIXED, SPARSE, DENSE]) if mixed else np.array([SPARSE, DENSE])
    labels = np.zeros(frame.shape, np.int8)
    labels[scored] = codes[lab]
    means = np.full(4, np.nan)
    for c in codes:
        sel = labels == c
        if sel.any():
            means[c] = float(filt[sel].mean())
    return FrameSegmentation(labels, filt, means, piston_mean, mixed, n_iter)


def _box_mean(values: np.ndarray, weights: np.ndarray, radius_px: int) -> np.ndarray:
    import cv2

    k = (2 * radius_px + 1, 2 * radius_px + 1)
    num = cv2.blur((values * weights).astype(np.float64), k, borderType=cv2.BORDER_CONSTANT)
    den = cv2.blur(weights.astype(np.float64), k, borderType=cv2.BORDER_CONSTANT)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den > 1e-9, num / den, np.nan)


def mixture_fraction_map(filtered: np.ndarray, labels: np.ndarray,
                         background: np.ndarray | None, band_px: int, radius_px: int
                         ) -> np.ndarray:
    """Partial-pixel mixture fraction f (1 = mixed) of the scored pixels (nan elsewhere).

    Away from the mixed zone's boundary f is the segmentation label (1 mixed, 0 unmixed).  Within
    ``band_px`` of it, f = (L_u - U)/(L_u - L_m), linear between the local unmixed level L_u (mean
    of the unmixed-labelled pixels outside the band within ``radius_px``; of the pixel's own soot
    class where it is labelled sparse or dense) and the local mixed level L_m: the
    gas-free background map at this angle when given (the mixed zone is nearly transparent), else
    the mean of the mixed-labelled pixels within ``radius_px``.
    """
    import cv2

    scored = labels != NOT_SCORED
    mixed = labels == MIXED
    f = np.where(scored, mixed.astype(float), np.nan)
    if not mixed.any() or band_px <= 0:
        return f
    U = filtered.astype(np.float64)
    k = np.ones((2 * band_px + 1, 2 * band_px + 1), np.uint8)
    m8 = mixed.astype(np.uint8)
    band = (cv2.dilate(m8, k).astype(bool) & ~cv2.erode(m8, k).astype(bool)) & scored
    unm = scored & ~mixed & ~band
    L_u = _box_mean(U, unm, radius_px)
    # an unmixed-labelled pixel is compared with its own soot class (dense or sparse), so that
    # the soot pattern of the unmixed zone does not read as mixing
    for code in (SPARSE, DENSE):
        own = labels == code
        if own.any():
            L_c = _box_mean(U, own & ~band, radius_px)
            use = own & np.isfinite(L_c)
            L_u[use] = L_c[use]
    if background is not None:
        L_m = np.asarray(background, dtype=np.float64)
    else:
        L_m = _box_mean(U, mixed & ~band, radius_px)
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = (L_u - U) / (L_u - L_m)
    ok = band & np.isfinite(frac) & (L_u - L_m > 0)
    f[ok] = frac[ok]
    return f
