"""The claims table: the thesis's numbers beside the pipeline's.

Each strand keeps the thesis's claims it checks in ``data/<strand>/thesis_claims.csv`` (columns
``claim, thesis_ref, statement, thesis_value, unit, tolerance, kind``) and a stage that writes
``results/<strand>/claims.h5`` with the reproduced value of each claim, computed from that
strand's artifacts.  :func:`build_table` joins the two and decides each verdict.

Kinds
-----
``numeric``
    reproduced when ``|reproduced - thesis| <= tolerance``.
``upper`` / ``lower``
    reproduced when ``reproduced <= thesis`` / ``reproduced >= thesis`` (a bound).
``boolean``
    a qualitative statement; the reproduced value is 1 (holds) or 0 (does not hold).
"""

from __future__ import annotations

import csv
import html
import math
import os
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

__all__ = ["COLUMNS", "ClaimError", "ThesisClaim", "build_table", "load_thesis_claims",
           "verdict", "write_csv", "write_html"]

COLUMNS = ("claim", "thesis_ref", "thesis_value", "reproduced_value", "unit", "tolerance",
           "verdict")
KINDS = ("numeric", "upper", "lower", "boolean")
_ID = re.compile(r"^[a-z][a-z0-9_]*$")


class ClaimError(ValueError):
    """A thesis-claims file is malformed, or a claim has no reproduced value."""


@dataclass(frozen=True)
class ThesisClaim:
    """One claim of the thesis that the pipeline checks.

    Attributes
    ----------
    claim : str
        Stable snake_case identifier.
    thesis_ref : str
        Where the thesis makes the claim (figure, table, section).
    statement : str
        The claim in words.
    thesis_value : float
        The thesis's number (1 for a boolean claim).
    unit : str
    tolerance : float
        Accepted absolute difference for ``numeric`` claims (0 otherwise).
    kind : str
        One of ``numeric``, ``upper``, ``lower``, ``boolean``.
    """

    claim: str
    thesis_ref: str
    statement: str
    thesis_value: float
    unit: str
    tolerance: float
    kind: str


def load_thesis_claims(path: str | os.PathLike) -> list[ThesisClaim]:
    """Read a ``thesis_claims.csv`` (``#`` comment lines allowed), checking every row."""
    path = Path(path)
    lines = [ln for ln in path.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    reader = csv.DictReader(lines)
    want = {"claim", "thesis_ref", "statement", "thesis_value", "unit", "tolerance", "kind"}
    if reader.fieldnames is None or set(reader.fieldnames) != want:
        raise ClaimError(f"{path}: columns must be {sorted(want)}, got {reader.fieldnames}")
    out: list[ThesisClaim] = []
    for lineno, row in enumerate(reader, start=2):
        where = f"{path}: row {lineno}"
        if not _ID.match(row["claim"] or ""):
            raise ClaimError(f"{where}: claim id {row['claim']!r} is not snake_case")
        if row["kind"] not in KINDS:
            raise ClaimError(f"{where}: kind {row['kind']!r} not in {KINDS}")
        try:
            value, tol = float(row["thesis_value"]), float(row["tolerance"])
        except ValueError:
            raise ClaimError(f"{where}: thesis_value and tolerance must be numbers") from None
        out.append(ThesisClaim(row["claim"], row["thesis_ref"], row["statement"], value,
                               row["unit"], tol, row["kind"]))
    ids = [c.claim for c in out]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ClaimError(f"{path}: duplicate claim id(s) {', '.join(dup)}")
    return out


def verdict(claim: ThesisClaim, reproduced: float) -> str:
    """``reproduced`` or ``not reproduced`` (``not computed`` for NaN)."""
    if reproduced is None or math.isnan(reproduced):
        return "not computed"
    ok = {
        "numeric": abs(reproduced - claim.thesis_value) <= claim.tolerance,
        "upper": reproduced <= claim.thesis_value,
        "lower": reproduced >= claim.thesis_value,
        "boolean": reproduced == 1.0,
    }[claim.kind]
    return "reproduced" if ok else "not reproduced"


def _fmt(value: float, kind: str) -> str:
    if kind == "boolean":
        return {1.0: "true", 0.0: "false"}.get(value, "nan")
    return f"{value:.6g}"


def build_table(thesis: Iterable[ThesisClaim],
                reproduced: Mapping[str, float]) -> list[dict[str, str]]:
    """Rows of the claims table (columns :data:`COLUMNS`, plus the ``statement`` that the HTML
    page shows), one per thesis claim.

    Raises
    ------
    ClaimError
        If a thesis claim has no reproduced value, or a value has no thesis claim.
    """
    thesis = list(thesis)
    ids = {c.claim for c in thesis}
    missing = sorted(ids - set(reproduced))
    extra = sorted(set(reproduced) - ids)
    if missing:
        raise ClaimError(f"no reproduced value for claim(s): {', '.join(missing)}")
    if extra:
        raise ClaimError(f"reproduced value(s) without a thesis claim: {', '.join(extra)}")
    rows = []
    for c in thesis:
        v = float(reproduced[c.claim])
        rows.append({
            "claim": c.claim,
            "statement": c.statement,
            "thesis_ref": c.thesis_ref,
            "thesis_value": _fmt(c.thesis_value, c.kind),
            "reproduced_value": _fmt(v, c.kind),
            "unit": c.unit,
            "tolerance": "" if c.kind == "boolean" else f"{c.tolerance:g}",
            "verdict": verdict(c, v),
        })
    return rows


def write_csv(rows: Iterable[Mapping[str, str]], path: str | os.PathLike) -> Path:
    """Write the claims table atomically (``\\n`` line endings, fixed column order)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS, lineterminator="\n",
                                extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(tmp, path)
    return path


_VERDICT_STYLE = {"reproduced": "#d8f0d8", "not reproduced": "#f6d5d5", "not computed": "#eee"}


def write_html(rows: Iterable[Mapping[str, str]], path: str | os.PathLike) -> Path:
    """Write the claims table as a self-contained HTML page (for the report), atomically."""
    rows = list(rows)
    columns = (*COLUMNS[:1], "statement", *COLUMNS[1:])
    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    body = []
    for r in rows:
        style = _VERDICT_STYLE.get(r["verdict"], "#fff")
        cells = "".join(f"<td>{html.escape(str(r.get(c, '')))}</td>" for c in columns)
        body.append(f'<tr style="background:{style}">{cells}</tr>')
    n_ok = sum(r["verdict"] == "reproduced" for r in rows)
    page = (
        "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>camless claims</title>"
        "<style>body{font-family:sans-serif;font-size:13px}table{border-collapse:collapse}"
        "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}</style></head><body>"
        f"<h2>Claims: the thesis beside the pipeline</h2><p>{n_ok} of {len(rows)} "
        "claims reproduced.</p>"
        f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"
        "</body></html>\n"
    )
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(page)
    os.replace(tmp, path)
    return path
