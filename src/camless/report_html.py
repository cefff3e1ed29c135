"""CSV tables as HTML pages for the Snakemake report.

The report shows PNG, HTML and PDF results in place; any other file (a CSV table) it offers only
as a link to a ``data:`` URL opened in a new tab, and Chromium opens no ``data:`` URL in a
top-level tab (the tab stays blank: "the eye icon shows nothing").  So every CSV the report lists
is rendered here as a self-contained HTML page (the table, and the CSV itself as a download link),
and the report lists that page instead (workflow/rules/report.smk).  Standard library only.
"""

from __future__ import annotations

import base64
import csv
import html
import os
from pathlib import Path

__all__ = ["csv_download_link", "table_page", "write_table_page"]

STYLE = ("body{font-family:sans-serif;font-size:13px}table{border-collapse:collapse}"
         "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left;vertical-align:top}"
         "tbody tr:nth-child(even){background:#f4f4f4}")


def csv_download_link(csv_text: str, filename: str) -> str:
    """An ``<a download>`` link carrying ``csv_text`` as a ``data:`` URL (works inside the
    report's frame, where a top-level ``data:`` tab would not)."""
    b64 = base64.b64encode(csv_text.encode()).decode()
    name = html.escape(filename)
    mime = "text/tab-separated-values" if filename.endswith(".tsv") else "text/csv"
    return (f'<a download="{name}" href="data:{mime};charset=utf-8;base64,{b64}">'
            f"download {name}</a>")


def table_page(csv_text: str, title: str, filename: str, delimiter: str = ",") -> str:
    """The HTML page of a CSV (or, with ``delimiter="\\t"``, TSV) table: a heading, the row
    count, a download link, the table.  ``#`` comment lines are shown above the table.

    Raises
    ------
    ValueError
        If the CSV has no header row.
    """
    lines = csv_text.splitlines()
    comments = [ln[1:].strip() for ln in lines if ln.startswith("#")]
    rows = list(csv.reader((ln for ln in lines if ln.strip() and not ln.startswith("#")),
                           delimiter=delimiter))
    if not rows:
        raise ValueError(f"{filename}: no header row")
    header, body = rows[0], rows[1:]
    head = "".join(f"<th>{html.escape(c)}</th>" for c in header)
    trs = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>"
                  for r in body)
    notes = "".join(f"<p>{html.escape(c)}</p>" for c in comments)
    return (
        "<!DOCTYPE html>\n<html><head><meta charset='utf-8'>"
        f"<title>{html.escape(title)}</title><style>{STYLE}</style></head><body>"
        f"<h2>{html.escape(title)}</h2>{notes}"
        f"<p>{len(body)} rows, {len(header)} columns; {csv_download_link(csv_text, filename)}"
        f"</p><table><thead><tr>{head}</tr></thead><tbody>{trs}</tbody></table>"
        "</body></html>\n"
    )


def write_table_page(csv_path: str | os.PathLike, html_path: str | os.PathLike,
                     title: str | None = None) -> Path:
    """Render ``csv_path`` with :func:`table_page` to ``html_path``, atomically."""
    csv_path, html_path = Path(csv_path), Path(html_path)
    text = csv_path.read_text()
    page = table_page(text, title or csv_path.name, csv_path.name,
                      "\t" if csv_path.suffix == ".tsv" else ",")
    html_path.parent.mkdir(parents=True, exist_ok=True)
    tmp = html_path.with_name(f".{html_path.name}.tmp")
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(page)
    os.replace(tmp, html_path)
    return html_path
