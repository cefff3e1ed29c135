"""Peer segmentations on the same frames (issue item 8): cv2.kmeans and scikit-image SLIC.

Both get the thesis scheme's cluster count (two, or three once a mixed zone exists, by
:func:`camless.imaging.segmentation.mixed_zone_present`) and the same median-filtered frame;
their clusters are named by increasing mean intensity like the thesis's (mixed, sparse, dense).

- ``cv2_kmeans``: OpenCV's K-means (squared Euclidean cost, k-means++ seeding, fixed RNG seed) on
  the intensities alone;
- ``slic``: SLIC superpixels (Achanta et al. 2012) of the intensity image, then cv2.kmeans of
  the superpixels' mean intensities over the scored pixels.
"""

from __future__ import annotations

import numpy as np

from camless.imaging.segmentation import DENSE, MIXED, SPARSE

__all__ = ["cv2_kmeans_labels", "slic_labels"]


def _codes(k: int) -> np.ndarray:
    return np.array([MIXED, SPARSE, DENSE]) if k == 3 else np.array([SPARSE, DENSE])


def _kmeans_1d(values: np.ndarray, k: int, seed: int = 0) -> np.ndarray:
    """cv2.kmeans of 1-D values; labels ranked by cluster mean (0 darkest)."""
    import cv2

    cv2.setRNGSeed(seed)
    data = np.ascontiguousarray(values, dtype=np.float32).reshape(-1, 1)
    crit = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 100, 1e-4)
    _, lab, centers = cv2.kmeans(data, k, None, crit, 1, cv2.KMEANS_PP_CENTERS)
    order = np.argsort(centers.ravel())
    rank = np.empty(k, np.int64)
    rank[order] = np.arange(k)
    return rank[lab.ravel()]


def cv2_kmeans_labels(filtered: np.ndarray, scored: np.ndarray, k: int) -> np.ndarray:
    """Codes (0 not scored, 1 mixed, 2 sparse, 3 dense) from cv2.kmeans on intensity."""
    labels = np.zeros(filtered.shape, np.int8)
    labels[scored] = _codes(k)[_kmeans_1d(filtered[scored], k)]
    return labels


def slic_labels(filtered: np.ndarray, scored: np.ndarray, k: int, n_segments: int,
                compactness: float) -> np.ndarray:
    """Codes from SLIC superpixels, clustered by their mean intensity."""
    from skimage.segmentation import slic

    img = filtered.astype(np.float64)
    lo, hi = np.percentile(img[scored], [1.0, 99.0])
    img = (img - lo) / max(hi - lo, 1e-12)
    # the whole frame (SLIC's masked path is ~4x slower); superpixel means over scored pixels
    sp = slic(np.clip(img, 0.0, 1.0), n_segments=n_segments, compactness=compactness,
              channel_axis=None, start_label=1)
    ids = sp[scored]
    n = int(ids.max()) + 1
    cnt = np.bincount(ids, minlength=n)
    means = np.bincount(ids, weights=img[scored], minlength=n) / np.maximum(cnt, 1)
    present = np.flatnonzero(cnt > 0)
    sp_lab = np.zeros(n, np.int64)
    sp_lab[present] = _kmeans_1d(means[present], min(k, present.size))
    labels = np.zeros(filtered.shape, np.int8)
    labels[scored] = _codes(k)[sp_lab[ids]]
    return labels
