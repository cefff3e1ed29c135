"""Actuator claims computed from the artifacts -> results/actuator/claims.h5."""

from camless.actuator.claims import h1_resonance_claims
from camless.artifacts import read_artifact, write_artifact
from camless.claims import claims_data
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    h1 = read_artifact(snakemake.input.h1, stage="actuator_h1", require=["f", "H1"])
    values = h1_resonance_claims(h1["f"], h1["H1"])
    for name, value in values.items():
        log.info("%s = %.6g", name, value)
    write_artifact(
        snakemake.output[0],
        stage=snakemake.rule,
        params={"inputs": {"h1": h1.attrs["params_sha256"]}},
        code_sha256=snakemake.params.code,
        data=claims_data(values),
    )
