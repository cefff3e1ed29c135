"""Synthetic IR frames (sec. 2.3.2) from the two-zone model at the true eta
-> results/imaging/frames.h5 (what the processing reads) and truth.h5 (kept apart)."""

import numpy as np

from camless.artifacts import Data, read_artifact, write_artifact
from camless.engine.params import model_from_config
from camless.engine.solver import SolverOptions, output_grid
from camless.engine.twozone import simulate_two_zone
from camless.imaging.params import camera_from_config, scene_from_config, view_from_config
from camless.imaging.render import render, zone_states
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    syn, eng = science["synthetic"], science["model"]
    cal = read_artifact(snakemake.input.calibration, stage="engine_calibration",
                        require=["Cd", "alpha"])
    model = model_from_config(eng).with_(Cd=float(cal["Cd"]), alpha=float(cal["alpha"]))
    opts = SolverOptions.from_config(eng["solver"])
    theta = np.union1d(output_grid(model, eng["output_step_cad"]), syn["angles_cad"])
    eta = float(syn["true_eta"])
    result = simulate_two_zone(model, eta, theta, opts, case="imaging/true_eta", flows=False)
    zones = zone_states(result, syn["angles_cad"], model.geometry)
    view = view_from_config(syn, snakemake.input.table)
    frames, truth = render(view, scene_from_config(syn["scene"]), camera_from_config(syn["camera"]),
                           zones, int(syn["n_cycles"]), int(syn["n_background_cycles"]),
                           int(syn["seed"]))
    for a, v, t1, t2 in zip(zones.theta_cad, zones.V1_fraction, zones.T1_K, zones.T2_K,
                            strict=True):
        log.info("%g CAD: V1/V %.4f, T1 %.1f K, T2 %.1f K", a, v, t1, t2)
    log.info("mixed-zone gas share of its pixels' signal: %s",
             np.round(np.nanmean(truth.gas_share.reshape(zones.theta_cad.size, -1), axis=1), 5))
    science["calibration_params_sha256"] = cal.attrs["params_sha256"]
    write_artifact(
        snakemake.output.frames, stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        data={
            "frames": Data(frames.frames, "counts", "IR frames (n, height, width), 14 bit"),
            "crank_angle_cad": Data(frames.crank_angle_cad, "CAD", "crank angle of each frame"),
            "cycle": Data(frames.cycle, "1", "cycle number of each frame"),
            "window_mask": Data(frames.window_mask, "", "pixels inside the optical window"),
            "exclusion_mask": Data(frames.exclusion_mask, "", "pixels excluded (spark plug)"),
            "background": Data(frames.background, "counts", "gas-free (motored) frames"),
            "background_crank_angle_cad": Data(frames.background_crank_angle_cad, "CAD",
                                               "crank angle of each gas-free frame"),
            "pixel_mm": Data(float(syn["pixel_mm"]), "mm", "pixel size on the head"),
        },
    )
    write_artifact(
        snakemake.output.truth, stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        data={
            "true_eta": Data(eta, "1", "eta of (2.24) the frames were rendered with"),
            "mixture_fraction": Data(truth.mixture_fraction, "1",
                                     "mixed-zone fraction of each pixel (n, H, W), float16"),
            "labels": Data(truth.labels, "", "0 not scored, 1 mixed, 2 sparse, 3 dense soot"),
            "area_fraction": Data(truth.area_fraction, "1",
                                  "mean mixture fraction over the scored pixels per frame"),
            "V1_fraction": Data(truth.V1_fraction, "1", "model V1/V at each frame's angle"),
            "T1_K": Data(truth.T1_K, "K", "model mixed-zone temperature (nan if empty)"),
            "T2_K": Data(truth.T2_K, "K", "model unmixed-zone temperature"),
            "gas_share": Data(truth.gas_share, "1",
                              "mixed zone's own emission / its pixels' signal (nan if empty)"),
            "eps_mixed": Data(truth.eps_mixed, "1", "soot emissivity of the mixed zone"),
            "mixing_degree": Data(result.mixing_degree, "1", "m_t(IVC)/m_2(IVO) at true_eta"),
        },
    )
