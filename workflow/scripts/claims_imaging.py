"""Imaging claims from the artifacts -> results/imaging/claims.h5.

eta recovered by each route against the true eta of the synthetic frames (NaN for user frames:
no truth), the trusted route's eta beside the thesis's 8, and the segmentation's ARI."""

import numpy as np

from camless.artifacts import read_artifact, write_artifact
from camless.claims import claims_data
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    ec = read_artifact(snakemake.input.eta_calibration, stage="imaging_eta_calibration",
                       require=["eta", "routes"])
    peers = read_artifact(snakemake.input.peers, stage="imaging_peers",
                          require=["crank_angle_cad", "thesis_cost/ari_zone"])
    truth = (read_artifact(snakemake.input.truth, stage="imaging_frames",
                           require=["true_eta", "gas_share"])
             if "truth" in snakemake.input.keys() else None)
    values, holds = {}, {}
    true_eta = float(truth["true_eta"]) if truth is not None else np.nan
    for r in ("temperature", "area_labels", "area_partial"):
        eta, lo, hi = (float(ec[f"route/{r}/{k}"]) for k in ("eta", "lo", "hi"))
        values[f"eta_recovered_{r}"] = eta - true_eta
        if r == "area_partial":
            values["eta_interval_covers_truth"] = hi - lo
            holds["eta_interval_covers_truth"] = bool(lo <= true_eta <= hi)
    values["eta_thesis_value"] = float(ec["eta"])
    late = peers["crank_angle_cad"] >= 50.0
    values["segmentation_ari_50_70"] = float(np.min(peers["thesis_cost/ari_zone"][late]))
    values["mixed_zone_gas_share"] = (float(np.nanmax(truth["gas_share"])) if truth is not None
                                      else np.nan)
    for k, v in values.items():
        log.info("%s = %.6g%s", k, v, f" (holds: {holds[k]})" if k in holds else "")
    write_artifact(snakemake.output[0], stage=snakemake.rule,
                   params={"inputs": {"eta_calibration": ec.attrs["params_sha256"],
                                      "peers": peers.attrs["params_sha256"]}},
                   code_sha256=snakemake.params.code, data=claims_data(values, holds))
