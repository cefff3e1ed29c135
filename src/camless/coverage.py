"""The coverage page: every thesis figure and claim of chapters 2-4 and what became of it.

Nothing here is typed in by hand but the thesis's own list of figures
(``data/coverage/thesis_figures.csv``).  Everything else is read from the workflow's conventions:

- a figure file is named ``fig_<chapter>_<number>[panel]_<slug>.png``
  (e.g. ``results/engine/fig_2_12_intake_timing.png``, ``fig_3_5a_h1.png``);
- its caption (``workflow/report/fig_<chapter>_<number>[panel].rst``) starts with
  ``Reproduces **thesis Fig. X.Y**`` and has a paragraph starting ``**Matches the thesis:**``
  and, where the figure differs, one starting ``**Differs from the thesis:**``;
- the claims table (``results/claims.csv``) gives each claim's ``thesis_ref``, ``kind`` and
  ``verdict``.

A thesis figure's status is one of :data:`FIGURE_STATUSES`: *reproduced* (every file of it
matches), *reproduced with a stated difference* (a caption says how it differs), *not
reproduced* (a schematic, photograph or block diagram: nothing to compute, with the reason from
the list of figures), or *not yet built* (a computed figure no rule produces yet).  A figure
whose caption states no verdict is shown as *no verdict stated* so that the gap is visible.

Standard library only.
"""

from __future__ import annotations

import csv
import html
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "CLAIM_STATUSES", "COUNTED_KINDS", "CoverageError", "FIGURE_STATUSES", "Caption",
    "FigureFile", "ThesisFigure", "attach_claims", "caption_references", "claim_coverage",
    "config_value", "figure_coverage", "load_thesis_figures", "parse_caption",
    "parse_figure_name", "write_csv", "write_html",
]

REPRODUCED = "reproduced"
DIFFERENCE = "reproduced with a stated difference"
NOT_REPRODUCED = "not reproduced"
NOT_BUILT = "not yet built"
NO_VERDICT = "no verdict stated"
FIGURE_STATUSES = (REPRODUCED, DIFFERENCE, NOT_REPRODUCED, NOT_BUILT, NO_VERDICT)

#: claim kinds that count as reproductions (the others are shown apart)
COUNTED_KINDS = ("independent", "recovery")
HOLDS_NOT_COUNTED = "holds, not counted"
NOT_COMPUTED = "not computed"
CLAIM_STATUSES = (REPRODUCED, HOLDS_NOT_COUNTED, NOT_REPRODUCED, NOT_COMPUTED)

FIGURE_NAME = re.compile(r"^fig_(?P<chapter>\d+)_(?P<number>\d+)(?P<panel>[a-z]?)_"
                         r"(?P<slug>[a-z0-9][a-z0-9_]*)\.png$")
CAPTION_FIRST = re.compile(r"^Reproduces \*\*thesis Figs?\. (?P<chapter>\d+)\.(?P<number>\d+)")
MATCHES = "**Matches the thesis:**"
DIFFERS = "**Differs from the thesis:**"
# a Jinja expression of a config value, as captions use them
CONFIG_EXPR = re.compile(r"\{\{\s*(snakemake\.config((?:\[\s*(?:\"[^\"]*\"|'[^']*'|\d+)\s*\])+))"
                         r"\s*\}\}")
_KEY = re.compile(r"\[\s*(?:\"([^\"]*)\"|'([^']*)'|(\d+))\s*\]")
_REF = re.compile(r"\b(?:Figs?|Table|sec|Sec|eq|eqs)\.?\s*\(?(\d+)\.(\d+)")
_FIG_REF = re.compile(r"\bFigs?\.\s*(\d+)\.(\d+)")
CHAPTERS = (2, 3, 4)


class CoverageError(ValueError):
    """A figure or caption breaks the naming convention, or the list of figures is malformed."""


@dataclass(frozen=True)
class ThesisFigure:
    """One figure of the thesis's List of Figures.

    Attributes
    ----------
    figure : str
        ``"<chapter>.<number>"``, e.g. ``"2.12"``.
    chapter : int
    caption : str
        The thesis's caption, shortened.
    strand : str
        The strand that computes it (or will); empty when nothing is computed.
    not_computed : str
        Why nothing is computed (schematic, photograph, block diagram); empty otherwise.
    """

    figure: str
    chapter: int
    caption: str
    strand: str
    not_computed: str


@dataclass(frozen=True)
class FigureFile:
    """A figure file the workflow produces, read from its name."""

    path: str
    figure: str
    panel: str
    slug: str


@dataclass(frozen=True)
class Caption:
    """What a figure's caption says: the thesis figure and the verdict paragraphs."""

    source: str
    figure: str
    matches: str | None
    differs: str | None


def _figure_key(figure: str) -> tuple[int, int]:
    chapter, number = figure.split(".")
    return int(chapter), int(number)


def load_thesis_figures(path: str | os.PathLike) -> list[ThesisFigure]:
    """Read ``data/coverage/thesis_figures.csv`` (``#`` comment lines allowed), checking it."""
    path = Path(path)
    lines = [ln for ln in path.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    reader = csv.DictReader(lines)
    want = ["figure", "chapter", "caption", "strand", "not_computed"]
    if reader.fieldnames != want:
        raise CoverageError(f"{path}: columns must be {want}, got {reader.fieldnames}")
    out = []
    for lineno, row in enumerate(reader, start=2):
        where = f"{path}: data row {lineno - 1} ({row['figure']!r})"
        if not re.fullmatch(r"\d+\.\d+", row["figure"] or ""):
            raise CoverageError(f"{where}: figure must read '<chapter>.<number>'")
        if row["chapter"] != row["figure"].split(".")[0]:
            raise CoverageError(f"{where}: chapter {row['chapter']!r} is not the figure's")
        if not row["caption"].strip():
            raise CoverageError(f"{where}: empty caption")
        if bool(row["strand"].strip()) == bool(row["not_computed"].strip()):
            raise CoverageError(f"{where}: give either the strand that computes it or why "
                                "nothing is computed (not_computed), not both or neither")
        out.append(ThesisFigure(row["figure"], int(row["chapter"]), row["caption"].strip(),
                                row["strand"].strip(), row["not_computed"].strip()))
    ids = [f.figure for f in out]
    dup = sorted({i for i in ids if ids.count(i) > 1}, key=_figure_key)
    if dup:
        raise CoverageError(f"{path}: figure(s) listed twice: {', '.join(dup)}")
    return sorted(out, key=lambda f: _figure_key(f.figure))


def parse_figure_name(path: str | os.PathLike) -> FigureFile:
    """Read the thesis figure from ``fig_<chapter>_<number>[panel]_<slug>.png``."""
    name = Path(path).name
    m = FIGURE_NAME.match(name)
    if m is None:
        raise CoverageError(f"{path}: a figure file must be named "
                            "fig_<chapter>_<number>[panel letter]_<slug>.png")
    return FigureFile(str(path), f"{int(m['chapter'])}.{int(m['number'])}", m["panel"],
                      m["slug"])


def caption_references(text: str) -> list[str]:
    """The ``snakemake.config[...]`` expressions a caption shows (to be given their values)."""
    return sorted({m.group(1) for m in CONFIG_EXPR.finditer(text)})


def config_value(config: Mapping, expression: str):
    """The value of ``snakemake.config["a"]["b"]`` in ``config`` (KeyError if absent)."""
    value = config
    for m in _KEY.finditer(expression[len("snakemake.config"):]):
        key = m.group(1) if m.group(1) is not None else m.group(2)
        value = value[int(m.group(3))] if key is None else value[key]
    return value


def parse_caption(text: str, source: str = "caption",
                  values: Mapping[str, object] | None = None) -> Caption:
    """Parse a figure caption: first line ``Reproduces **thesis Fig. X.Y**``, verdict paragraphs.

    ``values`` maps a caption's ``snakemake.config[...]`` expressions (see
    :func:`caption_references`) to their values, shown in place of the Jinja expressions.
    """
    values = values or {}

    def render(par: str) -> str:
        return CONFIG_EXPR.sub(lambda m: str(values.get(m.group(1), m.group(0))), par)

    stripped = text.strip()
    first = stripped.splitlines()[0] if stripped else ""
    m = CAPTION_FIRST.match(first)
    if m is None:
        raise CoverageError(f"{source}: a figure caption must start with "
                            f"'Reproduces **thesis Fig. X.Y**', got {first[:60]!r}")
    paragraphs = [" ".join(p.split()) for p in re.split(r"\n\s*\n", stripped)]
    matches = [p for p in paragraphs if p.startswith(MATCHES)]
    differs = [p for p in paragraphs if p.startswith(DIFFERS)]
    if len(matches) > 1 or len(differs) > 1:
        raise CoverageError(f"{source}: at most one '{MATCHES}' and one '{DIFFERS}' paragraph")
    return Caption(
        source, f"{int(m['chapter'])}.{int(m['number'])}",
        render(matches[0][len(MATCHES):].strip()) if matches else None,
        render(differs[0][len(DIFFERS):].strip()) if differs else None,
    )


def figure_coverage(thesis: Sequence[ThesisFigure],
                    produced: Iterable[tuple[FigureFile, Caption]]) -> list[dict[str, str]]:
    """One row per thesis figure: ``figure, chapter, caption, status, detail, files``.

    Raises
    ------
    CoverageError
        If a file's name and its caption name different thesis figures, or a file reproduces a
        figure the thesis does not have, or one listed as not computed.
    """
    by_figure: dict[str, list[tuple[FigureFile, Caption]]] = {}
    known = {f.figure: f for f in thesis}
    for file, caption in produced:
        if caption.figure != file.figure:
            raise CoverageError(f"{file.path} is named for Fig. {file.figure} but its caption "
                                f"{caption.source} reproduces Fig. {caption.figure}")
        if file.figure not in known:
            raise CoverageError(f"{file.path}: the thesis has no Fig. {file.figure} in chapters "
                                f"{', '.join(map(str, CHAPTERS))} "
                                "(data/coverage/thesis_figures.csv)")
        if known[file.figure].not_computed:
            raise CoverageError(f"{file.path}: Fig. {file.figure} is listed as not computed "
                                f"({known[file.figure].not_computed}); update the list")
        by_figure.setdefault(file.figure, []).append((file, caption))
    rows = []
    for fig in thesis:
        files = sorted(by_figure.get(fig.figure, []), key=lambda fc: fc[0].path)
        if fig.not_computed:
            status, detail = NOT_REPRODUCED, fig.not_computed
        elif not files:
            status, detail = NOT_BUILT, f"to come from the {fig.strand} strand"
        else:
            differs = [f"{_panel(f)}{c.differs}" for f, c in files if c.differs]
            silent = [Path(c.source).name for _, c in files if c.matches is None and not c.differs]
            if differs:
                status, detail = DIFFERENCE, " ".join(differs)
            elif silent:
                status = NO_VERDICT
                detail = (f"caption {', '.join(silent)} has no '{MATCHES}' paragraph")
            else:
                status = REPRODUCED
                detail = " ".join(f"{_panel(f)}{c.matches}" for f, c in files)
        rows.append({"figure": fig.figure, "chapter": str(fig.chapter), "caption": fig.caption,
                     "status": status, "detail": detail,
                     "files": " ".join(Path(f.path).name for f, _ in files),
                     "claims": ""})
    return rows


def attach_claims(figures: Sequence[dict[str, str]],
                  claims: Sequence[Mapping[str, str]]) -> list[dict[str, str]]:
    """Each figure row with a ``claims`` summary of the claims that cite it (from
    :func:`claim_coverage`), e.g. ``2 of 3 reproduced; 1 holds, not counted``."""
    out = []
    for row in figures:
        mine = [c for c in claims if c["figure"] == row["figure"]]
        parts = [f"{sum(c['status'] == s for c in mine)} {s}" for s in CLAIM_STATUSES]
        summary = ", ".join(p for p in parts if not p.startswith("0 "))
        out.append({**row, "claims": f"{len(mine)}: {summary}" if mine else ""})
    return out


def _panel(file: FigureFile) -> str:
    return f"({file.panel}) " if file.panel else ""


def _chapter(ref: str) -> int | None:
    m = _REF.search(ref or "")
    return int(m.group(1)) if m else None


def claim_coverage(claims: Iterable[Mapping[str, str]]) -> list[dict[str, str]]:
    """One row per claim of chapters 2-4: ``claim, thesis_ref, figure, kind, verdict, status,
    detail`` from the rows of ``results/claims.csv``.

    Only ``independent`` and ``recovery`` claims that hold count as *reproduced*; a claim of
    another kind that holds (``by construction``, ``structural``) is *holds, not counted*.
    """
    rows = []
    for c in claims:
        chapter = _chapter(c.get("thesis_ref", ""))
        if chapter is not None and chapter not in CHAPTERS:
            continue
        kind = (c.get("kind") or "").strip()
        verdict = (c.get("verdict") or "").strip()
        if verdict == "reproduced":
            status = REPRODUCED if kind in COUNTED_KINDS else HOLDS_NOT_COUNTED
        elif verdict == "not reproduced":
            status = NOT_REPRODUCED
        else:
            status = NOT_COMPUTED
        fig = _FIG_REF.search(c.get("thesis_ref", ""))
        detail = (c.get("our_statement") or c.get("statement") or "").strip()
        rows.append({"claim": c.get("claim", ""), "thesis_ref": c.get("thesis_ref", ""),
                     "figure": f"{fig.group(1)}.{fig.group(2)}" if fig else "",
                     "kind": kind or "not stated", "verdict": verdict, "status": status,
                     "detail": detail})
    return rows


FIGURE_COLUMNS = ("figure", "chapter", "caption", "status", "detail", "claims", "files")
CLAIM_COLUMNS = ("claim", "thesis_ref", "figure", "kind", "verdict", "status", "detail")


def _atomic_write(path: str | os.PathLike, text: str) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)
    return path


def write_csv(figures: Sequence[Mapping[str, str]], claims: Sequence[Mapping[str, str]],
              path: str | os.PathLike) -> Path:
    """One table of both: ``item`` (``Fig. X.Y`` or the claim id), ``type``, ``status``,
    ``thesis_ref``, ``kind``, ``detail``."""
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["item", "type", "status", "thesis_ref", "kind", "detail"])
    for f in figures:
        w.writerow([f"Fig. {f['figure']}", "figure", f["status"], f["caption"], "",
                    f["detail"]])
    for c in claims:
        w.writerow([c["claim"], "claim", c["status"], c["thesis_ref"], c["kind"], c["detail"]])
    return _atomic_write(path, buf.getvalue())


_STYLE = {REPRODUCED: "#d8f0d8", DIFFERENCE: "#fff1c9", NOT_REPRODUCED: "#f6d5d5",
          NOT_BUILT: "#e4e4f4", NO_VERDICT: "#eee", HOLDS_NOT_COUNTED: "#e8eef6",
          NOT_COMPUTED: "#eee"}


def _counts(rows: Sequence[Mapping[str, str]], statuses: Sequence[str]) -> str:
    parts = [f"{sum(r['status'] == s for r in rows)} {s}" for s in statuses]
    return ", ".join(p for p in parts if not p.startswith("0 "))


def _table(rows: Sequence[Mapping[str, str]], columns: Sequence[str],
           style: Mapping[str, str] | None = None) -> str:
    style = {**_STYLE, **(style or {})}
    if not rows:
        return "<p><i>none</i></p>"
    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    body = "".join(
        f'<tr style="background:{style.get(r["status"], "#fff")}">'
        + "".join(f"<td>{html.escape(str(r.get(c, '')))}</td>" for c in columns) + "</tr>"
        for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def write_html(figures: Sequence[Mapping[str, str]], claims: Sequence[Mapping[str, str]],
               path: str | os.PathLike, csv_path: str | os.PathLike | None = None) -> Path:
    """The coverage page for the report: headline counts, then the figures, then the claims
    (reproductions first, the claims that hold but do not count apart); with ``csv_path``, a
    download link of that CSV (:func:`write_csv`)."""
    from camless.report_html import csv_download_link

    link = ""
    if csv_path is not None:
        link = f"<p>{csv_download_link(Path(csv_path).read_text(), Path(csv_path).name)}</p>"
    counted = [c for c in claims if c["status"] == REPRODUCED]
    apart = [c for c in claims if c["status"] == HOLDS_NOT_COUNTED]
    failed = [c for c in claims if c["status"] in (NOT_REPRODUCED, NOT_COMPUTED)]
    page = (
        "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>camless coverage</title>"
        "<style>body{font-family:sans-serif;font-size:13px}table{border-collapse:collapse;"
        "margin-bottom:1em}td,th{border:1px solid #bbb;padding:3px 8px;text-align:left;"
        "vertical-align:top}</style></head><body>"
        "<h2>Coverage: every figure and claim of thesis chapters 2&ndash;4</h2>"
        f"<p><b>Figures</b> ({len(figures)}): {html.escape(_counts(figures, FIGURE_STATUSES))}"
        " (a figure not reproduced is a schematic, photograph or block diagram with nothing "
        "to compute; its row says which).</p>"
        f"<p><b>Claims</b> ({len(claims)}): {len(counted)} reproduced (kinds "
        f"{' and '.join(COUNTED_KINDS)} only); {len(apart)} hold but are not counted as "
        f"reproductions (by construction or structural); {len(failed)} not reproduced or not "
        "computed.</p>"
        "<p>Generated from the workflow: figure files named "
        "<code>fig_&lt;chapter&gt;_&lt;number&gt;[panel]_&lt;slug&gt;.png</code>, their "
        "captions' <i>Matches the thesis</i> / <i>Differs from the thesis</i> paragraphs, the "
        "claims table, and the thesis's list of figures (data/coverage/thesis_figures.csv).</p>"
        + link + "<h3>Figures</h3>"
        # a figure "not reproduced" is a schematic: nothing failed, nothing to compute
        + _table(figures, FIGURE_COLUMNS, {NOT_REPRODUCED: "#f2f2f2"})
        + "<h3>Claims counted as reproductions</h3>" + _table(counted, CLAIM_COLUMNS)
        + "<h3>Claims that hold but are not counted (by construction, structural)</h3>"
        + _table(apart, CLAIM_COLUMNS)
        + "<h3>Claims not reproduced or not computed</h3>" + _table(failed, CLAIM_COLUMNS)
        + "</body></html>\n"
    )
    return _atomic_write(path, page)
