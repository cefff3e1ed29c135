"""Harmonics -> identified.h5: shared linear block by SK on T = G(jw)/G(-jw) (3.65)-(3.75), order
by held-out validation, static blocks c1..c4 of the Wiener and Hammerstein models (3.76)-(3.78).

identified.h5 is the contract the control strand designs from (docs/artifacts.md).
"""

from camless.artifacts import read_artifact, write_artifact
from camless.identification.harmonics import HarmonicSet
from camless.identification.identify import IdentificationSettings, identify
from camless.identification.model_io import identified_data
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    art = read_artifact(snakemake.input.harmonics, stage="identification_harmonics",
                        require=("f", "amplitude", "U", "Y", "noise"))
    hs = HarmonicSet.from_artifact(art)
    fit = science["fit"]
    settings = IdentificationSettings(max_degree=fit["max_degree"],
                                      holdout_every=fit["holdout_every"],
                                      parsimony=fit["parsimony"], sk_max_iter=fit["sk_max_iter"],
                                      sk_tol=fit["sk_tol"], polish=fit["polish"])
    res = identify(hs, settings, source=str(snakemake.input.harmonics))
    sel = res.selection
    for i in range(sel.degree.size):
        log.info("n + m = %d: (n, m) = (%d, %d), phase RMS train %.4g rad, held-out %.4g rad, "
                 "%d SK iterations, %s", sel.degree[i], sel.n[i], sel.m[i], sel.train_rms[i],
                 sel.validation_rms[i], sel.iterations[i], sel.status[i])
    log.info("chosen (n, m) = (%d, %d); SK converged in %d iterations, cost %.4g",
             res.block.n, res.block.m, res.sk.iterations, res.sk.cost)
    for s, m in res.models.items():
        log.info("%s: c = %s", s, m.c)
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, **identified_data(res, hs))
