"""Claims of section 3.4.3 from the identification artifacts -> identification/claims.h5."""

import numpy as np

from camless.artifacts import Data, read_artifact, write_artifact
from camless.claims import claims_data
from camless.identification.claims import comparison_claims, recovery_error
from camless.identification.harmonics import HarmonicSet
from camless.identification.identify import IdentificationSettings
from camless.identification.model_io import read_identified
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    spec = read_artifact(snakemake.input.spectra, stage="identification_spectra")
    hs_art = read_artifact(snakemake.input.harmonics, stage="identification_harmonics")
    hs = HarmonicSet.from_artifact(hs_art)
    models = read_identified(snakemake.input.identified)
    errors = {m: spec[f"errors/{m}/held_out"] for m in ("wiener", "hammerstein", "analytic")}
    for m, e in errors.items():
        log.info("held-out errors per harmonic, %s: %s", m, np.round(e, 4))
    values, holds = comparison_claims(errors)
    fit = science["fit"]
    settings = IdentificationSettings(max_degree=fit["max_degree"],
                                      holdout_every=fit["holdout_every"],
                                      parsimony=fit["parsimony"], sk_max_iter=fit["sk_max_iter"],
                                      sk_tol=fit["sk_tol"], polish=fit["polish"])
    rng = np.random.default_rng(science["seed"])
    rec = {}
    for s, truth in models.items():
        err, back = recovery_error(truth, hs, settings, rng)
        values[f"recovery_{s}"] = err
        rec[s] = (back.block.n, back.block.m)
        log.info("recovery of the identified %s model: H1 within %.3g, order (%d, %d) vs "
                 "(%d, %d)", s, err, back.block.n, back.block.m, truth.block.n, truth.block.m)
    for name, value in values.items():
        log.info("%s = %.6g%s", name, value,
                 f" (holds: {holds[name]})" if name in holds else "")
    write_artifact(
        snakemake.output[0], stage=snakemake.rule,
        params={"science": science,
                "inputs": {"spectra": spec.attrs["params_sha256"],
                           "harmonics": hs_art.attrs["params_sha256"]}},
        code_sha256=snakemake.params.code,
        data={**claims_data(values, holds),
              "recovery/order": Data(np.array([rec[s] for s in sorted(rec)]), "1",
                                     "[n, m] re-identified, structures in sorted order")},
    )
