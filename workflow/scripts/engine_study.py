"""One valve-timing study (Figs. 2.12-2.14): every case of engine.studies.<study>
-> results/engine/study_<study>.h5."""

import numpy as np

from camless.artifacts import Data, write_artifact
from camless.engine.calibration import calibrated_engine_from_config
from camless.engine.solver import EngineSolverError
from camless.engine.studies import (
    apply_case,
    common_grid,
    run_case,
    studies_from_config,
    summarize,
)
from camless.imaging.eta_calibration import study_eta
from camless.runlog import stage_log

TRACES = ("m1_kg", "m2_kg", "T1_K", "T2_K", "V1_m3", "V2_m3", "mt_kg", "m_cyl_kg", "T_cyl_K",
          "p_Pa")
UNITS = {"m1_kg": "kg", "m2_kg": "kg", "T1_K": "K", "T2_K": "K", "V1_m3": "m^3",
         "V2_m3": "m^3", "mt_kg": "kg", "m_cyl_kg": "kg", "T_cyl_K": "K", "p_Pa": "Pa"}
SCALARS = {"mixing_degree": "1", "m2_ivo_kg": "kg", "T2_ivo_K": "K", "m2_ivc_kg": "kg",
           "m1_ivc_kg": "kg", "T1_ivc_K": "K", "T2_ivc_K": "K", "ivo_cad": "CAD",
           "ivc_cad": "CAD", "mixed_zone_onset_cad": "CAD"}

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    study = science["study"]
    engine = calibrated_engine_from_config(science["model"], snakemake.input.calibration)
    model, opts = engine.model, engine.options
    eta, eta_source = study_eta(science["model"]["twozone"],
                                snakemake.input.get("eta_calibration"))
    log.info("eta = %g (%s)", eta, eta_source)
    cases = studies_from_config({study: {"cases": science["cases"]}})[study]
    theta = common_grid(model, cases, science["model"]["output_step_cad"])
    n, nv = theta.size, len(model.valves)
    traces = {k: np.full((len(cases), n), np.nan) for k in TRACES}
    scalars = {k: np.full(len(cases), np.nan) for k in SCALARS}
    lifts = np.zeros((len(cases), nv, n))
    valid = np.zeros(len(cases), dtype=bool)
    status = []
    for c, case in enumerate(cases):
        m = apply_case(model, case)
        lifts[c] = np.array([v.lift(theta) for v in m.valves]) * 1e3
        try:
            r = run_case(model, case, eta, opts, flows=False, theta_out=theta)
        except EngineSolverError as exc:
            log.error("%s", exc)
            status.append(str(exc))
            continue
        for k in TRACES:
            traces[k][c] = getattr(r, k)
        summ = summarize(r)
        for k in SCALARS:
            scalars[k][c] = getattr(summ, k)
        valid[c] = True
        status.append("ok")
        log.info("%s: mixing degree %.5f, m2(IVO) %.3f mg, T2(IVO) %.1f K, m2(IVC) %.3f mg",
                 case.label, summ.mixing_degree, summ.m2_ivo_kg * 1e6, summ.T2_ivo_K,
                 summ.m2_ivc_kg * 1e6)
    if not valid.any():
        raise RuntimeError(f"engine study {study!r}: every case failed: {status}")
    science["calibration_params_sha256"] = engine.calibration_sha256
    data = {
        "theta_cad": Data(theta, "CAD", "crank angle"),
        "case": Data([c.name for c in cases], "", "case names"),
        "valve_names": Data([v.name for v in model.valves], "", "valve names"),
        "lift_mm": Data(lifts, "mm", "valve lift per case (n_cases, n_valves, n_theta)"),
        "valid": Data(valid, "", "case integrated successfully"),
        "status": Data(status, "", "'ok' or the solver error (case and crank angle)"),
        "eta": Data(eta, "1", "mixing parameter eta of (2.24)"),
        "eta_source": Data(eta_source, "", "where eta came from (engine.twozone.eta_source)"),
    }
    data |= {k: Data(v, UNITS[k], f"{k} per case (n_cases, n_theta)") for k, v in traces.items()}
    data |= {f"summary/{k}": Data(v, SCALARS[k], f"{k} per case") for k, v in scalars.items()}
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data)
