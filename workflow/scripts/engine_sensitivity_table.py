"""The lift-profile sensitivity table: does each sec. 2.4 conclusion (and the mixed-zone onset
of sec. 2.3.1) survive every (max lift, ramp), and does its verdict rest on the port limit of
the flow area?  -> results/engine/sensitivity.h5, sensitivity.csv (the map is drawn by
plot_engine_sensitivity)."""

import csv

import numpy as np

from camless.artifacts import Data, atomic_open, read_artifact, write_artifact
from camless.claims import load_thesis_claims, verdict
from camless.engine.claims import ClaimValue, study_claims
from camless.engine.studies import SENSITIVITY_FIELDS
from camless.engine.twozone import ONSET_MASS_FRACTION
from camless.runlog import stage_log

VARIANTS = {"": "port-limited flow area", "curtain_only/": "curtain area at every lift"}
STUDY_FIELDS = ("mixing_degree", "m2_ivo_kg", "T2_ivo_K", "m2_ivc_kg")
ONSET_CASE = "intake_timing/nominal"


def verdicts(art, prefix, j, onset_claim):
    """(claims, ok) of ramp j of one batch for one flow-area variant: the sec. 2.4 conclusions,
    then the mixed-zone onset of the nominal timing judged as in thesis_claims.csv."""
    arrays = [art[f"{prefix}{k}"][j] for k in SENSITIVITY_FIELDS]
    ok = bool(art["feasible"][j]) and all(np.isfinite(a).all() for a in arrays)
    labels = list(art["case"])
    by = dict(zip(SENSITIVITY_FIELDS, arrays, strict=True))
    claims = study_claims(labels, *(by[k] if ok else np.ones(len(labels))
                                    for k in STUDY_FIELDS))
    onset = float(by["mixed_zone_onset_cad"][labels.index(ONSET_CASE)]) if ok else np.nan
    lo = onset_claim.thesis_value - onset_claim.tolerance
    hi = onset_claim.thesis_value + onset_claim.tolerance
    claims.append(ClaimValue(
        "mixed_zone_onset", onset_claim.thesis_statement,
        f"onset (m_1 >= {ONSET_MASS_FRACTION:g} m_cyl), nominal timing", onset, "CAD",
        f"in [{lo:g}, {hi:g}]", ok and verdict(onset_claim, onset) == "reproduced"))
    return claims, ok


with stage_log(snakemake.log[0], snakemake.rule) as log:
    need = ["max_lift_mm", "ramp_cad", "case", "feasible", "status"]
    need += [f"{v}{k}" for v in VARIANTS for k in SENSITIVITY_FIELDS]
    batches = [read_artifact(p, stage="engine_sensitivity", require=need)
               for p in snakemake.input.batches]
    batches.sort(key=lambda a: float(a["max_lift_mm"]))
    lifts = np.array([float(a["max_lift_mm"]) for a in batches])
    ramps = batches[0]["ramp_cad"]
    onset_claim = next(c for c in load_thesis_claims(snakemake.input.thesis_claims)
                       if c.claim == "mixed_zone_onset")
    first, _ = verdicts(batches[0], "", 0, onset_claim)
    names = [c.claim_id for c in first]
    shape = (len(names), lifts.size, ramps.size)
    holds = {v: np.full(shape, np.nan) for v in VARIANTS}
    values = {v: np.full(shape, np.nan) for v in VARIANTS}
    rows = []
    for i, art in enumerate(batches):
        for j, ramp in enumerate(art["ramp_cad"]):
            feasible = bool(art["feasible"][j])
            per = {}
            for v in VARIANTS:
                claims, ok = verdicts(art, v, j, onset_claim)
                if feasible and not ok:
                    log.error("lift %g mm, ramp %g CAD (%s): %s", lifts[i], ramp, VARIANTS[v],
                              art["status"][j])
                for c_i, c in enumerate(claims):
                    if ok:
                        holds[v][c_i, i, j] = float(c.holds)
                        values[v][c_i, i, j] = c.value
                per[v] = (claims, ok)
            for c_i, c in enumerate(per[""][0]):
                row = {"max_lift_mm": lifts[i], "ramp_cad": float(ramp), "claim": c.claim_id,
                       "quantity": c.quantity, "unit": c.unit, "expected": c.thesis_value}
                for v, tag in (("", ""), ("curtain_only/", "_curtain_only")):
                    claims, ok = per[v]
                    row[f"value{tag}"] = claims[c_i].value if ok else float("nan")
                    row[f"holds{tag}"] = (str(claims[c_i].holds) if ok else
                                          "solver failed" if feasible else "infeasible")
                rows.append(row)
    changed = (np.isfinite(holds[""]) & np.isfinite(holds["curtain_only/"])
               & (holds[""] != holds["curtain_only/"]))
    with np.errstate(invalid="ignore", divide="ignore"):
        rel = np.abs(values[""] / values["curtain_only/"] - 1.0)
    for c_i, name in enumerate(names):
        h = holds[""][c_i]
        log.info("%s holds on %d of %d lift profiles that are feasible and solved; the port "
                 "limit changes %d verdicts and the value by up to %.3g %%", name,
                 int(np.nansum(h)), int(np.isfinite(h).sum()), int(changed[c_i].sum()),
                 100 * float(np.nanmax(rel[c_i])) if np.isfinite(rel[c_i]).any() else np.nan)
    with atomic_open(snakemake.output.csv, newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    write_artifact(
        snakemake.output.h5, stage=snakemake.rule,
        params={"inputs": [a.attrs["params_sha256"] for a in batches]},
        code_sha256=snakemake.params.code,
        data={
            "max_lift_mm": Data(lifts, "mm", "maximum lifts (rows)"),
            "ramp_cad": Data(ramps, "CAD", "ramp lengths (columns)"),
            "claim": Data(names, "", "sec. 2.4 conclusions"),
            "quantity": Data([c.quantity for c in first], "", "the value behind each verdict"),
            "unit": Data([c.unit for c in first], "", "unit of each claim's value"),
            "expected": Data([c.thesis_value for c in first], "", "what the thesis says"),
            "holds": Data(holds[""], "1", "1 holds, 0 fails, nan infeasible or unsolved "
                          "(claim, lift, ramp)"),
            "value": Data(values[""], "", "claim value (units in 'unit') (claim, lift, ramp)"),
            "curtain_only/holds": Data(holds["curtain_only/"], "1",
                                       "verdicts with the curtain area at every lift"),
            "curtain_only/value": Data(values["curtain_only/"], "",
                                       "claim values with the curtain area at every lift"),
            "verdict_changed": Data(changed, "", "the port limit flips the verdict "
                                    "(claim, lift, ramp)"),
            "value_change_rel": Data(rel, "1", "|value / curtain-only value - 1|"),
            "fraction_holding": Data(np.nanmean(holds[""], axis=(1, 2)), "1",
                                     "fraction of feasible, solved profiles where each claim "
                                     "holds"),
        },
    )
