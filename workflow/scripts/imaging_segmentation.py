"""Median filter, exclusion and the thesis's K-means (2.30) on every frame; mixed-zone area
fractions -> results/imaging/segmentation.h5."""

import time

from camless.artifacts import Data, read_artifact, write_artifact
from camless.imaging.chain import CalibrationParams, segment_stack
from camless.imaging.params import segmentation_from_config
from camless.runlog import stage_log

FRAMES = ("imaging_frames", "imaging_import")

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    fr = read_artifact(snakemake.input.frames, stage=FRAMES,
                       require=["frames", "crank_angle_cad", "window_mask", "exclusion_mask",
                                "background", "background_crank_angle_cad"])
    proc = segmentation_from_config(science["processing"])
    calib = CalibrationParams(front_band_px=int(science["front"]["front_band_px"]),
                              level_radius_px=int(science["front"]["level_radius_px"]))
    t0 = time.perf_counter()
    seg = segment_stack(fr["frames"], fr["crank_angle_cad"], fr["window_mask"].astype(bool),
                        fr["exclusion_mask"].astype(bool), proc, calib, fr["background"],
                        fr["background_crank_angle_cad"])
    dt = time.perf_counter() - t0
    log.info("%d frames in %.2f s; mixed zone in %d; iterations %d..%d", seg.mixed.size, dt,
             seg.mixed.sum(), seg.n_iter.min(), seg.n_iter.max())
    science["frames_params_sha256"] = fr.attrs["params_sha256"]
    data = {
        "labels": Data(seg.labels, "", "0 not scored, 1 mixed, 2 sparse, 3 dense soot"),
        "cluster_mean": Data(seg.cluster_mean, "counts",
                             "mean filtered intensity per code (n, 4; column 0 unused)"),
        "cluster_count": Data(seg.cluster_count, "1", "pixels per code (n, 4)"),
        "piston_mean": Data(seg.piston_mean, "counts", "mean filtered piston intensity"),
        "mixed": Data(seg.mixed, "", "a mixed zone was found (three clusters)"),
        "n_iter": Data(seg.n_iter, "1", "K-means iterations"),
        "area_labels": Data(seg.area_labels, "1", "mixed-labelled fraction of scored pixels"),
        "area_partial": Data(seg.area_partial, "1",
                             "mean partial-pixel mixture fraction of the scored pixels"),
        "has_background": Data(seg.has_background, "", "a gas-free map was used"),
        "mixed_excess": Data(seg.mixed_excess, "1", "mean (U - B)/U over the mixed cluster, B "
                             "the gas-free map: what is not background (nan without a map)"),
        "crank_angle_cad": Data(fr["crank_angle_cad"], "CAD", "crank angle of each frame"),
    }
    data |= {f"area_variants/{k}": Data(v, "1", "partial-pixel area, other band/radius")
             for k, v in seg.area_variants.items()}
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data)
