"""Claims of the analytic Volterra model (sec. 3.3.2) from the artifacts -> volterra/claims.h5."""

import numpy as np

from camless.artifacts import Data, read_artifact, write_artifact
from camless.claims import claims_data
from camless.runlog import stage_log
from camless.volterra.claims import (
    chosen_order_claims,
    correspondence_claims,
    fundamental_amplitude_claims,
    h2_antidiagonal_claims,
    h2_peak_claims,
    h3_peak_claims,
    harmonic_peak_claims,
    normalized_fundamental_ratio,
)

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    g = read_artifact(snakemake.input.gfrf, stage="volterra_gfrf",
                      require=["f", "H1", "grid_f", "H2", "H3_slice", "antidiagonal/f",
                               "antidiagonal/H1", "antidiagonal/H2"])
    spec = read_artifact(snakemake.input.spectra, stage="volterra_spectra",
                         require=["f", "amplitude", "Y", "reported"])
    sims = [read_artifact(p, stage="volterra_sweep", require=["f", "Y", "valid", "amplitude"])
            for p in snakemake.input.sweeps]
    errors = read_artifact(snakemake.input.errors, stage="volterra_errors",
                           require=["orders", "amplitude", "chosen/relative_error"])
    values = dict(h2_peak_claims(g["grid_f"], g["grid_f"], g["H2"]))
    values.update(h3_peak_claims(g["grid_f"], g["grid_f"], g["H3_slice"]))
    # the spectra as Fig. 3.6 shows them: every tone at the order its error estimate chooses
    # (one row, "order 1" of correspondence_claims)
    rel = {o: errors[f"{o}/chosen_relative_median"][None, :] for o in ("sharp", "tanh")
           if f"{o}/chosen_relative_median" in errors.data}
    values.update(correspondence_claims(rel, 1))
    k = int(np.argmin(np.abs(spec["amplitude"] - science["report_amplitude_mm"] * 1e-3)))
    ke = int(np.argmin(np.abs(errors["amplitude"] - spec["amplitude"][k])))
    values.update(chosen_order_claims(errors["chosen/relative_error"][ke],
                                      spec["reported"][k]))
    anti, anti_holds = h2_antidiagonal_claims(g["antidiagonal/f"], g["antidiagonal/H1"],
                                              g["antidiagonal/H2"])
    values.update(anti)
    values.update(harmonic_peak_claims(spec["f"], spec["Y"][k], spec["reported"][k]))
    f_res = float(g["f"][int(np.argmax(np.abs(g["H1"])))])
    amps = np.array([float(s["amplitude"]) for s in sims])
    v_sim, used_sim, norm_sim = fundamental_amplitude_claims(
        spec["f"], amps, np.stack([s["Y"] for s in sims]), np.stack([s["valid"] for s in sims]),
        f_res)
    v_mod, used_mod, norm_mod = fundamental_amplitude_claims(
        spec["f"], spec["amplitude"], spec["Y"], spec["reported"], f_res)
    # yes/no claims: the value is the measured quantity, |Y1|/A at the largest compared
    # amplitude over |Y1|/A at the smallest; holds when |Y1|/A falls strictly
    holds = {}
    for name, v, norm, used in (("sim", v_sim, norm_sim, used_sim),
                                ("model", v_mod, norm_mod, used_mod)):
        cid = f"fundamental_falls_with_amplitude_{name}"
        values[cid] = normalized_fundamental_ratio(norm, used)
        if not np.isnan(v):
            holds[cid] = bool(v == 1.0)
    holds.update(anti_holds)
    for name, norm, used in (("simulation", norm_sim, used_sim), ("model", norm_mod, used_mod)):
        log.info("|Y1|/A at %.2f Hz (%s): %s; amplitudes compared: %s", f_res, name,
                 np.array2string(norm, precision=4), np.array2string(amps[used] * 1e3))
        if not used.all():
            log.warning("%s: amplitude(s) %s mm excluded from the Fig. 3.7 claim: resonance tone "
                        "invalid (plant left its valid region / series not convergent)", name,
                        np.array2string(amps[~used] * 1e3))
    for name, value in values.items():
        log.info("%s = %.6g", name, value)
    write_artifact(
        snakemake.output[0], stage=snakemake.rule,
        params={"science": science,
                "inputs": {"gfrf": g.attrs["params_sha256"],
                           "spectra": spec.attrs["params_sha256"],
                           "errors": errors.attrs["params_sha256"],
                           "sweeps": [s.attrs["params_sha256"] for s in sims]}},
        code_sha256=snakemake.params.code,
        data={
            **claims_data(values, holds),
            "fig_3_7/f_resonance": Data(f_res, "Hz", "grid argmax of |H1|"),
            "fig_3_7/normalized_sim": Data(norm_sim, "1", "|Y1|/A at resonance, simulation"),
            "fig_3_7/normalized_model": Data(norm_mod, "1", "|Y1|/A at resonance, model"),
            "fig_3_7/used_sim": Data(used_sim, "", "amplitudes compared (simulation)"),
            "fig_3_7/used_model": Data(used_mod, "", "amplitudes compared (model)"),
        },
    )
