"""Join every strand's thesis claims with its computed values -> results/claims.{csv,html,h5}."""

from camless.artifacts import Data, read_artifact, write_artifact
from camless.claims import (
    COLUMNS,
    build_table,
    headline,
    load_thesis_claims,
    read_claims,
    write_csv,
    write_html,
)
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    rows = []
    for strand, reproduced_h5, thesis_csv in zip(snakemake.params.strands,
                                                 snakemake.input.reproduced,
                                                 snakemake.input.thesis, strict=True):
        art = read_artifact(reproduced_h5, stage=f"claims_{strand}", require=["claim", "value"])
        values, holds = read_claims(art)
        strand_rows = build_table(load_thesis_claims(thesis_csv), values, holds, strand=strand)
        for row in strand_rows:
            log.info("%s (%s, %s): thesis %s %s, ours %s %s -> %s", row["claim"], row["kind"],
                     row["comparison"], row["thesis_value"], row["tolerance"],
                     row["reproduced_value"], row["unit"], row["verdict"])
        rows.extend(strand_rows)
    counts = headline(rows)
    log.info("headline: %(reproduced)d of %(counted)d independent/recovery claims reproduced; "
             "%(other_reproduced)d of %(other)d by-construction/structural claims agree", counts)
    write_csv(rows, snakemake.output.csv)
    write_html(rows, snakemake.output.html, snakemake.output.csv)
    write_artifact(
        snakemake.output.h5,
        stage=snakemake.rule,
        params={"strands": list(snakemake.params.strands)},
        attrs={f"headline_{k}": v for k, v in counts.items()},
        code_sha256=snakemake.params.code,
        data={col: Data([r[col] for r in rows], "", f"claims table column {col}")
              for col in COLUMNS},
    )
