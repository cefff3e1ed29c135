"""Imaging strand speed: filtering + segmentation of one 320 x 240 frame with the thesis's cost.

Ours: OpenCV median filter + the numba K-means of (2.30) (target <= 10 ms a frame), the whole
``segment_frame`` of the workflow (decision, exclusion, scaling included).  Baselines on the same
filtered frame in the same run: ``cv2.kmeans`` with K = 3 on the intensities (squared Euclidean
cost, k-means++ seeding, one attempt), and a plain-NumPy implementation of the same (2.30)
iteration.  The frame is a default synthetic frame at 60 CAD (mixed zone about half the window).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import best_time, report  # noqa: E402

from camless.imaging.params import (  # noqa: E402
    camera_from_config,
    scene_from_config,
    segmentation_from_config,
    view_from_config,
)
from camless.imaging.peers import cv2_kmeans_labels  # noqa: E402
from camless.imaging.render import ZoneStates, render  # noqa: E402
from camless.imaging.segmentation import (  # noqa: E402
    kmeans_thesis,
    kmeans_thesis_reference,
    median_filter,
    piston_mask,
    segment_frame,
)

REPO = Path(__file__).resolve().parents[1]


def _frame():
    cfg = yaml.safe_load((REPO / "config.yaml").read_text())
    img, table = cfg["imaging"], REPO / cfg["engine"]["table"]
    syn = img["synthetic"]
    view = view_from_config(syn, table)
    zones = ZoneStates(np.array([60.0]), np.array([0.49]), np.array([311.0]), np.array([663.0]),
                       np.array([0.045]), np.array([0.026]))
    fs, _ = render(view, scene_from_config(syn["scene"]), camera_from_config(syn["camera"]),
                   zones, 1, 0, 1)
    return fs, segmentation_from_config(img["processing"])


def main() -> None:
    fs, proc = _frame()
    frame, win, exc = fs.frames[0], fs.window_mask, fs.exclusion_mask
    piston = piston_mask(win, proc.piston_margin_px)
    scored = win & ~exc
    seg = segment_frame(frame, win, exc, proc, piston)
    print(f"frame {frame.shape[1]} x {frame.shape[0]}, {scored.sum()} scored pixels, mixed zone "
          f"{seg.mixed}, {seg.n_iter} iterations")
    t_ours = best_time(lambda: segment_frame(frame, win, exc, proc, piston), repeat=20)
    t_cv2 = best_time(lambda: cv2_kmeans_labels(median_filter(frame, proc.median_px), scored, 3),
                      repeat=20)
    report("median filter + K-means K=3 of a 320x240 frame", t_ours, "cv2.kmeans", t_cv2,
           "ours <= 10 ms")
    filt = median_filter(frame, proc.median_px)
    u = filt[scored].astype(float)
    u = (u - u.min()) / np.ptp(u)
    ii, jj = np.nonzero(scored)
    py, px = -ii / 100.0, jj / 100.0
    init = np.quantile(u, [0.2, 0.5, 0.8])
    t_fast = best_time(lambda: kmeans_thesis(u, px, py, 3, proc.beta, 100, init), repeat=20)
    t_np = best_time(lambda: kmeans_thesis_reference(u, px, py, init, proc.beta, 100), repeat=5)
    report("cost (2.30) iteration alone", t_fast, "numpy", t_np)
    print(f"  ours {'meets' if t_ours <= 0.010 else 'MISSES'} the 10 ms target")


if __name__ == "__main__":
    main()
