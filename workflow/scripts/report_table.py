"""A CSV result as an HTML table page for the report (camless.report_html)."""

from pathlib import Path

from camless.report_html import write_table_page
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    csv_path = Path(snakemake.input.csv)
    page = write_table_page(csv_path, snakemake.output[0], csv_path.name)
    log.info("table view of %s -> %s", snakemake.input.csv, page)
