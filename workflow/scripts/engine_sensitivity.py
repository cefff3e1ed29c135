"""One batch of the lift-profile sensitivity: every study case for one maximum lift and every
ramp length -> results/engine/sensitivity/lift_<i>.h5."""

import numpy as np

from camless.artifacts import Data, read_artifact, write_artifact
from camless.engine.params import model_from_config
from camless.engine.solver import EngineSolverError, SolverOptions
from camless.engine.studies import (
    apply_case,
    studies_from_config,
    summarize,
    with_lift_profile,
)
from camless.engine.twozone import simulate_two_zone
from camless.imaging.eta_calibration import study_eta
from camless.runlog import stage_log

FIELDS = ("mixing_degree", "m2_ivo_kg", "T2_ivo_K", "m2_ivc_kg")
UNITS = {"mixing_degree": "1", "m2_ivo_kg": "kg", "T2_ivo_K": "K", "m2_ivc_kg": "kg"}

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    cal = read_artifact(snakemake.input.calibration, stage="engine_calibration",
                        require=["Cd", "alpha"])
    model = model_from_config(science["model"]).with_(Cd=float(cal["Cd"]),
                                                      alpha=float(cal["alpha"]))
    opts = SolverOptions.from_config(science["model"]["solver"])
    eta, eta_source = study_eta(science["model"]["twozone"],
                                snakemake.input.get("eta_calibration"))
    log.info("eta = %g (%s)", eta, eta_source)
    lift_mm = float(science["max_lift_mm"])
    ramps = np.asarray(science["ramp_cad"], dtype=float)
    cases = [c for cs in studies_from_config(science["studies"]).values() for c in cs]
    labels = [c.label for c in cases]
    out = {k: np.full((ramps.size, len(cases)), np.nan) for k in FIELDS}
    feasible = np.zeros(ramps.size, dtype=bool)
    status = []
    for i, ramp in enumerate(ramps):
        try:
            base = with_lift_profile(model, lift_mm * 1e-3, float(ramp))
            models = [apply_case(base, c) for c in cases]
        except ValueError as exc:
            log.warning("lift %g mm, ramp %g CAD infeasible: %s", lift_mm, ramp, exc)
            status.append(f"infeasible: {exc}")
            continue
        feasible[i] = True
        problems = []
        for j, (c, m) in enumerate(zip(cases, models, strict=True)):
            tag = f"sensitivity/lift={lift_mm:g}mm/ramp={ramp:g}CAD/{c.label}"
            try:
                summ = summarize(simulate_two_zone(m, eta, options=opts, case=tag, flows=False))
            except EngineSolverError as exc:
                log.error("%s", exc)
                problems.append(str(exc))
                continue
            for k in FIELDS:
                out[k][i, j] = getattr(summ, k)
        status.append("ok" if not problems else "; ".join(problems))
        log.info("lift %g mm, ramp %g CAD: %d cases", lift_mm, ramp, len(cases))
    science["calibration_params_sha256"] = cal.attrs["params_sha256"]
    data = {
        "max_lift_mm": Data(lift_mm, "mm", "maximum lift of every valve in this batch"),
        "eta": Data(eta, "1", "mixing parameter eta of (2.24)"),
        "eta_source": Data(eta_source, "", "where eta came from (engine.twozone.eta_source)"),
        "ramp_cad": Data(ramps, "CAD", "ramp lengths"),
        "case": Data(labels, "", "study/case labels"),
        "feasible": Data(feasible, "", "ramps fit into every valve opening of every case"),
        "status": Data(status, "", "per ramp: 'ok', 'infeasible: ...' or solver errors"),
    }
    data |= {k: Data(v, UNITS[k], f"{k} (n_ramps, n_cases), nan if infeasible or failed")
             for k, v in out.items()}
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data)
