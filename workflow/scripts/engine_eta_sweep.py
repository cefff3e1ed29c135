"""eta sweep of the two-zone model (Fig. 2.6), the table for the eta calibration
-> results/engine/eta_sweep.h5."""

import numpy as np

from camless.artifacts import Data, write_artifact
from camless.engine.calibration import calibrated_engine_from_config
from camless.engine.solver import output_grid
from camless.engine.studies import eta_sweep
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    engine = calibrated_engine_from_config(science["model"], snakemake.input.calibration)
    model, opts, cd, alpha = engine.model, engine.options, engine.Cd, engine.alpha
    etas = np.asarray(science["eta_sweep"]["etas"], dtype=float)
    theta = output_grid(model, science["model"]["output_step_cad"])
    runs = eta_sweep(model, etas, opts, theta)
    for r in runs:
        log.info("eta = %g: mixing degree %.6f", r.eta, r.mixing_degree)
    stack = {k: np.array([getattr(r, k) for r in runs]) for k in
             ("m1_kg", "m2_kg", "T1_K", "T2_K", "V1_m3", "V2_m3", "mt_kg")}
    science["calibration_params_sha256"] = engine.calibration_sha256
    write_artifact(
        snakemake.output[0], stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        data={
            "theta_cad": Data(runs[0].theta_cad, "CAD", "crank angle"),
            "eta": Data(etas, "1", "mixing parameter eta of (2.24)"),
            "mixing_degree": Data(np.array([r.mixing_degree for r in runs]), "1",
                                  "m_t(IVC)/m_2(IVO) per eta"),
            "m_cyl_kg": Data(runs[0].m_cyl_kg, "kg", "cylinder mass (independent of eta)"),
            "T_cyl_K": Data(runs[0].T_cyl_K, "K", "cylinder temperature"),
            "p_Pa": Data(runs[0].p_Pa, "Pa", "cylinder pressure"),
            "V_cyl_m3": Data(runs[0].V_cyl_m3, "m^3", "cylinder volume"),
            "m1_kg": Data(stack["m1_kg"], "kg", "mixed-zone mass (n_eta, n_theta)"),
            "m2_kg": Data(stack["m2_kg"], "kg", "unmixed-zone mass (n_eta, n_theta)"),
            "T1_K": Data(stack["T1_K"], "K", "mixed-zone temperature, nan when empty"),
            "T2_K": Data(stack["T2_K"], "K", "unmixed-zone temperature, nan when empty"),
            "V1_m3": Data(stack["V1_m3"], "m^3", "mixed-zone volume"),
            "V2_m3": Data(stack["V2_m3"], "m^3", "unmixed-zone volume"),
            "mt_kg": Data(stack["mt_kg"], "kg", "cumulative transferred mass, (2.24)"),
            "ivo_cad": Data(model.ivo_cad, "CAD", "first intake opening"),
            "ivc_cad": Data(model.ivc_cad, "CAD", "last intake closing"),
            "Cd": Data(cd, "1", "discharge coefficient used (calibrated)"),
            "alpha": Data(alpha, "1", "Woschni factor used (calibrated)"),
        },
    )
