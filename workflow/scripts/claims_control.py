"""Claims of chapter 4 computed from the artifacts -> results/control/claims.h5."""

import numpy as np

from camless.artifacts import read_artifact, write_artifact
from camless.claims import claims_data
from camless.control.claims import harmonic_peaks, rc_against_internal_models, sweep_grows
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    values, holds = {}, {}
    im_max = {}  # (plant, case) -> (low, high) max |e| after the transient [m]
    for path in snakemake.input.runs:
        a = read_artifact(path, stage="control_run",
                          require=["reduction_max", "low/max_error", "high/max_error"])
        plant, case = a.attrs["plant"], a.attrs["case"]
        im_max[plant, case] = float(a["low/max_error"]), float(a["high/max_error"])
        red = float(a["reduction_max"])
        values[f"reduction_{case}_{plant}"] = red
        if plant == "simulation":
            values[f"high_beats_low_{case}_{plant}"] = red
            holds[f"high_beats_low_{case}_{plant}"] = red > 0
    for key in ("reduction_stationary_experiment", "reduction_nonstationary_experiment"):
        if key not in values:
            values[key] = float("nan")
            log.warning("%s: no experiment-plant run in this workflow (not computed)", key)
    sw = read_artifact(snakemake.input.sweep, stage="control_order_sweep",
                       require=["N", "stationary/reduction_max"])
    ok, grow = sweep_grows(sw["stationary/reduction_max"])
    values["reduction_grows_with_order"] = grow
    holds["reduction_grows_with_order"] = ok
    rc = read_artifact(snakemake.input.rc, stage="control_designs", require=["bode/f", "bode/C"])
    f0 = science["reference"]["stationary"]["f_start_Hz"]
    peaks = harmonic_peaks(rc["bode/f"], np.abs(rc["bode/C"]), f0, 5, 0.25 * f0)
    values["rc_peaks_at_harmonics"] = float(peaks.sum())
    holds["rc_peaks_at_harmonics"] = bool(peaks.all())
    # robust RC (4.27) on the simulation plant against the internal models of the same case
    rc_max, rc_runs = {}, {}
    for path in snakemake.input.rc_runs:
        a = read_artifact(path, stage="control_run_rc", require=["max_error"])
        rc_max[a.attrs["case"]] = float(a["max_error"])
        rc_runs[a.attrs["case"]] = a.attrs["params_sha256"]
    for name, (value, ok) in rc_against_internal_models(
            rc_max["stationary"], *im_max["simulation", "stationary"], rc_max["nonstationary"],
            im_max["simulation", "nonstationary"][0]).items():
        values[name] = value
        holds[name] = ok
    for name, value in values.items():
        log.info("%s = %.6g%s", name, value, f" (holds: {holds[name]})" if name in holds else "")
    write_artifact(snakemake.output[0], stage=snakemake.rule,
                   params={"science": science,
                           "inputs": {"sweep": sw.attrs["params_sha256"],
                                      "rc": rc.attrs["params_sha256"], "rc_runs": rc_runs}},
                   code_sha256=snakemake.params.code, data=claims_data(values, holds))
