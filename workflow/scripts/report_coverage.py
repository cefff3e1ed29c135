"""Thesis figures and claims of chapters 2-4 against what the workflow produced ->
results/coverage.{html,csv} (camless.coverage)."""

import csv
from pathlib import Path

from camless.coverage import (
    attach_claims,
    claim_coverage,
    figure_coverage,
    load_thesis_figures,
    parse_caption,
    parse_figure_name,
    write_csv,
    write_html,
)
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    thesis = load_thesis_figures(snakemake.input.thesis_figures)
    produced = []
    for figure, caption in snakemake.params.figure_captions.items():
        produced.append((parse_figure_name(figure),
                         parse_caption(Path(caption).read_text(), caption,
                                       snakemake.params.caption_values)))
    figures = figure_coverage(thesis, produced)
    with open(snakemake.input.claims, newline="") as fh:
        claims = claim_coverage(csv.DictReader(fh))
    figures = attach_claims(figures, claims)
    for row in figures:
        log.info("Fig. %s: %s%s", row["figure"], row["status"],
                 f" ({row['files']})" if row["files"] else "")
    for row in claims:
        log.info("claim %s: %s (kind %s)", row["claim"], row["status"], row["kind"])
    write_csv(figures, claims, snakemake.output.csv)
    write_html(figures, claims, snakemake.output.html, snakemake.output.csv)
