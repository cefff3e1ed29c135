"""Engine claims computed from the artifacts -> results/engine/claims.h5."""

from camless.artifacts import read_artifact, write_artifact
from camless.claims import claims_data
from camless.engine.claims import (
    eta_monotone_claim,
    eta_proportional_claim,
    eta_unmixed_temperature_claim,
    mixed_zone_onset_claim,
    study_claims,
)
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    cal = read_artifact(snakemake.input.calibration, stage="engine_calibration",
                        require=["Cd", "alpha"])
    sweep = read_artifact(snakemake.input.eta_sweep, stage="engine_eta_sweep",
                          require=["theta_cad", "eta", "mixing_degree", "T2_K", "m1_kg",
                                   "m_cyl_kg", "ivo_cad"])
    labels, cols = [], {k: [] for k in ("mixing_degree", "m2_ivo_kg", "T2_ivo_K", "m2_ivc_kg")}
    for path in snakemake.input.studies:
        st = read_artifact(path, stage="engine_study",
                           require=["case", "valid"] + [f"summary/{k}" for k in cols])
        study = st.params["study"]
        for c, name in enumerate(st["case"]):
            labels.append(f"{study}/{name}")
            for k in cols:
                cols[k].append(st[f"summary/{k}"][c])
    values = {"calibrated_cd": float(cal["Cd"]), "calibrated_alpha": float(cal["alpha"])}
    # onset at the eta used in the studies (the mixed zone grows from fresh charge)
    i_eta = int(abs(sweep["eta"] - snakemake.params.eta).argmin())
    onset = mixed_zone_onset_claim(sweep["theta_cad"], sweep["m1_kg"][i_eta], sweep["m_cyl_kg"],
                                   float(sweep["ivo_cad"]))
    claims = [onset, eta_monotone_claim(sweep["eta"], sweep["mixing_degree"]),
              eta_proportional_claim(sweep["eta"], sweep["mixing_degree"]),
              eta_unmixed_temperature_claim(sweep["T2_K"])]
    claims += study_claims(labels, *(cols[k] for k in cols))
    # mixed_zone_onset is judged by its angle (=±); the others are yes/no statements whose
    # value is the measured quantity behind them
    holds = {}
    for c in claims:
        values[c.claim_id] = c.value
        if c.claim_id != "mixed_zone_onset":
            holds[c.claim_id] = c.holds
        log.info("%s: %s = %.6g %s (holds: %s)", c.claim_id, c.quantity, c.value, c.unit,
                 c.holds)
    write_artifact(
        snakemake.output[0], stage=snakemake.rule,
        params={"inputs": {"calibration": cal.attrs["params_sha256"],
                           "eta_sweep": sweep.attrs["params_sha256"]}},
        code_sha256=snakemake.params.code,
        data=claims_data(values, holds),
    )
