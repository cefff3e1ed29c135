"""The lift-profile sensitivity table: does each sec. 2.4 conclusion survive every (max lift,
ramp)?  -> results/engine/sensitivity.h5, sensitivity.csv, fig_sensitivity.png."""

import csv

import numpy as np

from camless.artifacts import Data, atomic_open, read_artifact, write_artifact
from camless.engine.claims import study_claims
from camless.plots import save_figure
from camless.plots.engine import plot_sensitivity
from camless.runlog import stage_log

FIELDS = ["mixing_degree", "m2_ivo_kg", "T2_ivo_K", "m2_ivc_kg"]

with stage_log(snakemake.log[0], snakemake.rule) as log:
    batches = [read_artifact(p, stage="engine_sensitivity",
                             require=["max_lift_mm", "ramp_cad", "case", "feasible",
                                      "status"] + FIELDS)
               for p in snakemake.input.batches]
    batches.sort(key=lambda a: float(a["max_lift_mm"]))
    lifts = np.array([float(a["max_lift_mm"]) for a in batches])
    ramps = batches[0]["ramp_cad"]
    rows = []
    names: list[str] = []
    holds = None
    values = None
    for i, art in enumerate(batches):
        labels = list(art["case"])
        for j, ramp in enumerate(art["ramp_cad"]):
            feasible = bool(art["feasible"][j])
            ok = feasible and all(np.isfinite(art[k][j]).all() for k in FIELDS)
            if feasible and not ok:
                log.error("lift %g mm, ramp %g CAD: %s", lifts[i], ramp, art["status"][j])
            claims = study_claims(labels, *(art[k][j] if ok else np.ones(len(labels))
                                            for k in FIELDS))
            if holds is None:
                names = [c.claim_id for c in claims]
                holds = np.full((len(names), lifts.size, ramps.size), np.nan)
                values = np.full_like(holds, np.nan)
            for c_i, c in enumerate(claims):
                if ok:
                    holds[c_i, i, j] = float(c.holds)
                    values[c_i, i, j] = c.value
                rows.append({"max_lift_mm": lifts[i], "ramp_cad": float(ramp), "claim": c.claim_id,
                             "quantity": c.quantity, "value": c.value if ok else float("nan"),
                             "unit": c.unit, "expected": c.thesis_value,
                             "holds": (str(c.holds) if ok else
                                       "solver failed" if feasible else "infeasible")})
    for c_i, name in enumerate(names):
        h = holds[c_i]
        log.info("%s holds on %d of %d lift profiles that are feasible and solved", name,
                 int(np.nansum(h)), int(np.isfinite(h).sum()))
    with atomic_open(snakemake.output.csv, newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    save_figure(plot_sensitivity(lifts, ramps, names, holds), snakemake.output.png)
    write_artifact(
        snakemake.output.h5, stage=snakemake.rule,
        params={"inputs": [a.attrs["params_sha256"] for a in batches]},
        code_sha256=snakemake.params.code,
        data={
            "max_lift_mm": Data(lifts, "mm", "maximum lifts (rows)"),
            "ramp_cad": Data(ramps, "CAD", "ramp lengths (columns)"),
            "claim": Data(names, "", "sec. 2.4 conclusions"),
            "holds": Data(holds, "1", "1 holds, 0 fails, nan infeasible or unsolved "
                          "(claim, lift, ramp)"),
            "value": Data(values, "", "claim value (units in the CSV) (claim, lift, ramp)"),
            "fraction_holding": Data(np.nanmean(holds, axis=(1, 2)), "1",
                                     "fraction of feasible, solved profiles where each claim "
                                     "holds"),
        },
    )
