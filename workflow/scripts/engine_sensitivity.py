"""One batch of the lift-profile sensitivity: every study case for one maximum lift and every
ramp length, with the port-limited flow area and, for comparison, the curtain at every lift
-> results/engine/sensitivity/lift_<i>.h5."""

from dataclasses import replace

from camless.artifacts import Data, write_artifact
from camless.engine.calibration import calibrated_engine_from_config
from camless.engine.studies import SENSITIVITY_FIELDS, sensitivity_grid, studies_from_config
from camless.imaging.eta_calibration import study_eta
from camless.runlog import stage_log

UNITS = {"mixing_degree": "1", "m2_ivo_kg": "kg", "T2_ivo_K": "K", "m2_ivc_kg": "kg",
         "mixed_zone_onset_cad": "CAD"}

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    engine = calibrated_engine_from_config(science["model"], snakemake.input.calibration)
    model, opts = engine.model, engine.options
    eta, eta_source = study_eta(science["model"]["twozone"],
                                snakemake.input.get("eta_calibration"))
    log.info("eta = %g (%s)", eta, eta_source)
    lift_mm = float(science["max_lift_mm"])
    cases = [c for cs in studies_from_config(science["studies"]).values() for c in cs]
    grid = sensitivity_grid(model, cases, eta, [lift_mm * 1e-3], science["ramp_cad"], opts)
    # the counterfactual: the curtain pi D L of (2.10) at every lift, no port limit
    curtain = sensitivity_grid(model.with_(flow=replace(model.flow, port_limited=False)), cases,
                               eta, [lift_mm * 1e-3], science["ramp_cad"], opts)
    for ramp, ok, status in zip(grid.ramp_cad, grid.feasible[0], grid.status[0], strict=True):
        if not ok:
            log.warning("lift %g mm, ramp %g CAD %s", lift_mm, ramp, status)
        elif status != "ok":
            log.error("lift %g mm, ramp %g CAD: %s", lift_mm, ramp, status)
        else:
            log.info("lift %g mm, ramp %g CAD: %d cases", lift_mm, ramp, len(cases))
    science["calibration_params_sha256"] = engine.calibration_sha256
    data = {
        "max_lift_mm": Data(lift_mm, "mm", "maximum lift of every valve in this batch"),
        "eta": Data(eta, "1", "mixing parameter eta of (2.24)"),
        "eta_source": Data(eta_source, "", "where eta came from (engine.twozone.eta_source)"),
        "ramp_cad": Data(grid.ramp_cad, "CAD", "ramp lengths"),
        "case": Data(grid.labels, "", "study/case labels"),
        "feasible": Data(grid.feasible[0], "", "ramps fit into every valve opening of every case"),
        "status": Data(grid.status[0], "", "per ramp: 'ok', 'infeasible: ...' or solver errors"),
    }
    data |= {k: Data(grid.values[k][0], UNITS[k],
                     f"{k} (n_ramps, n_cases), nan if infeasible or failed")
             for k in SENSITIVITY_FIELDS}
    data |= {f"curtain_only/{k}": Data(curtain.values[k][0], UNITS[k],
                                       f"{k} with the curtain area at every lift (no port "
                                       "limit), (n_ramps, n_cases)")
             for k in SENSITIVITY_FIELDS}
    data["curtain_only/status"] = Data(curtain.status[0], "", "per ramp, curtain-only runs")
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data)
