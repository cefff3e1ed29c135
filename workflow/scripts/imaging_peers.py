"""Segmentation accuracy (adjusted Rand index against the truth) and time per frame: the
thesis's cost (2.30) beside cv2.kmeans and scikit-image SLIC -> results/imaging/peers.h5, .csv
(accuracy, deterministic) and peers_timing.tsv (wall times of this run, machine-dependent)."""

import csv
import time

import numpy as np

from camless.artifacts import Data, atomic_open, read_artifact, write_artifact
from camless.imaging.metrics import adjusted_rand_index, zone_partition
from camless.imaging.params import segmentation_from_config
from camless.imaging.peers import cv2_kmeans_labels, slic_labels
from camless.imaging.segmentation import median_filter, piston_mask, segment_frame
from camless.runlog import stage_log

METHODS = ("thesis_cost", "cv2_kmeans", "slic")
SCORED_FROM_CAD = 50.0  # issue item 7: ARI >= 0.9 at 50-70 CAD

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    proc = segmentation_from_config(science["processing"])
    peers = science["peers"]
    fr = read_artifact(snakemake.input.frames, stage=("imaging_frames", "imaging_import"),
                       require=["frames", "crank_angle_cad", "window_mask", "exclusion_mask"])
    sg = read_artifact(snakemake.input.segmentation, stage="imaging_segmentation",
                       require=["mixed"])
    truth = (read_artifact(snakemake.input.truth, stage="imaging_frames", require=["labels"])
             if "truth" in snakemake.input.keys() else None)
    frames, theta = fr["frames"], fr["crank_angle_cad"]
    cycle = fr["cycle"]
    slic_cycles = np.unique(cycle)[:int(peers["slic_cycles"])]
    window = fr["window_mask"].astype(bool)
    excl = fr["exclusion_mask"].astype(bool)
    scored = window & ~excl
    piston = piston_mask(window, proc.piston_margin_px)
    n = frames.shape[0]
    ari = {m: np.full(n, np.nan) for m in METHODS}
    ari3 = {m: np.full(n, np.nan) for m in METHODS}
    sec = {m: np.zeros(n) for m in METHODS}
    segment_frame(frames[0], window, excl, proc, piston)  # compile once
    for i in range(n):
        t0 = time.perf_counter()
        lab = {"thesis_cost": segment_frame(frames[i], window, excl, proc, piston).labels}
        sec["thesis_cost"][i] = time.perf_counter() - t0
        k = 3 if bool(sg["mixed"][i]) else 2
        t0 = time.perf_counter()
        lab["cv2_kmeans"] = cv2_kmeans_labels(median_filter(frames[i], proc.median_px), scored, k)
        sec["cv2_kmeans"][i] = time.perf_counter() - t0
        run = list(METHODS)
        if cycle[i] in slic_cycles:
            t0 = time.perf_counter()
            lab["slic"] = slic_labels(median_filter(frames[i], proc.median_px), scored, k,
                                      int(peers["slic_n_segments"]),
                                      float(peers["slic_compactness"]))
            sec["slic"][i] = time.perf_counter() - t0
        else:
            run.remove("slic")
            sec["slic"][i] = np.nan
        if truth is not None:
            t = truth["labels"][i][scored]
            for m in run:
                ari[m][i] = adjusted_rand_index(zone_partition(t), zone_partition(lab[m][scored]))
                ari3[m][i] = adjusted_rand_index(t, lab[m][scored])
    late = theta >= SCORED_FROM_CAD
    rows, times = [], []
    for m in METHODS:
        a = ari[m][late]
        n_run = int(np.isfinite(sec[m]).sum())
        rows.append({"method": m, "frames": n_run,
                     "ari_zone_mean_50_70": f"{np.nanmean(a):.4f}" if truth is not None else "",
                     "ari_zone_min_50_70": f"{np.nanmin(a):.4f}" if truth is not None else "",
                     "ari_3class_mean_50_70": (f"{np.nanmean(ari3[m][late]):.4f}"
                                               if truth is not None else "")})
        times.append({"method": m, "frames": n_run,
                      "ms_per_frame_median": f"{1e3 * np.nanmedian(sec[m]):.2f}",
                      "ms_per_frame_min": f"{1e3 * np.nanmin(sec[m]):.2f}"})
        log.info("%s; %s", rows[-1], times[-1])
    # accuracy: deterministic artifact; wall times: a measurement of this machine and run
    for path, table in ((snakemake.output.csv, rows), (snakemake.output.timing, times)):
        with atomic_open(path, newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(table[0]), delimiter="," if path.endswith(
                ".csv") else "\t")
            w.writeheader()
            w.writerows(table)
    data = {"methods": Data(list(METHODS), "", "segmentation methods"),
            "crank_angle_cad": Data(theta, "CAD", "crank angle of each frame")}
    for m in METHODS:
        data |= {f"{m}/ari_zone": Data(ari[m], "1", "ARI, mixed vs unmixed (nan: no truth)"),
                 f"{m}/ari_3class": Data(ari3[m], "1", "ARI, mixed / sparse / dense"),
                 f"{m}/timed": Data(np.isfinite(sec[m]), "", "frames this method ran on")}
    science["frames_params_sha256"] = fr.attrs["params_sha256"]
    write_artifact(snakemake.output.h5, stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data)
