"""The claims table: the thesis's numbers beside the pipeline's, each saying what kind it is.

Each strand keeps the thesis's claims it checks in ``data/<strand>/thesis_claims.csv`` and a stage
``claims_<strand>`` that writes ``results/<strand>/claims.h5`` with the value of each claim,
computed from that strand's artifacts (:func:`claims_data`).  :func:`build_table` joins the two
and decides each verdict.

The thesis-claims file
----------------------
``#`` comment lines are allowed; the columns are :data:`THESIS_COLUMNS`:

``claim``
    stable snake_case identifier.
``thesis_ref``
    where the thesis makes the claim ("Fig. 3.5a, sec. 3.3.2").
``kind``
    what a match would mean (:data:`KINDS`):

    - ``independent``: the thesis's number against a computation that could have come out
      otherwise;
    - ``recovery``: a reference was run with the thesis's (or a known true) value and we recover
      it;
    - ``by construction``: an open choice was set so that it matches;
    - ``structural``: a property the model has by its equations.

    Only ``independent`` and ``recovery`` rows count as reproductions (:data:`COUNTED_KINDS`).
``comparison``
    how the value is judged (:data:`COMPARISONS`): ``=±`` (``|ours - thesis| <= tolerance``),
    ``≤`` / ``≥`` (ours below / above the thesis's bound), ``true`` (a yes/no statement: the
    claims stage says whether it holds and gives the measured quantity behind it as the value).
``thesis_value``, ``tolerance``, ``unit``
    the thesis's number, the accepted difference (``=±`` only) and the unit of the value; both
    numbers are empty for ``true``.
``thesis_statement``, ``our_statement``
    the thesis's sentence or figure reading, and ours: a :meth:`str.format` template in which
    ``{value}`` is the computed value (``"|H1| peaks at {value:.2f} Hz"``).
``tolerance_reason``
    why this tolerance or bound (empty only for ``true``).

The claims artifact
-------------------
``results/<strand>/claims.h5`` holds the string dataset ``claim``, the float dataset ``value``
(NaN: not computed) and the int8 dataset ``holds`` (1/0 for ``true`` claims, -1 otherwise).
"""

from __future__ import annotations

import csv
import html
import io
import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from camless.artifacts import Data

__all__ = [
    "COLUMNS",
    "COMPARISONS",
    "COUNTED_KINDS",
    "KINDS",
    "PEAK_FREQUENCY_REL_TOL",
    "THESIS_COLUMNS",
    "THESIS_FREQUENCY_STEP_HZ",
    "ClaimError",
    "ThesisClaim",
    "build_table",
    "claims_data",
    "headline",
    "load_thesis_claims",
    "peak_frequency_tolerance",
    "read_claims",
    "verdict",
    "write_csv",
    "write_html",
]

THESIS_COLUMNS = ("claim", "thesis_ref", "kind", "comparison", "thesis_value", "tolerance",
                  "unit", "thesis_statement", "our_statement", "tolerance_reason")
#: columns of ``results/claims.csv``
COLUMNS = ("claim", "strand", "thesis_ref", "kind", "statement", "comparison", "thesis_value",
           "tolerance", "reproduced_value", "unit", "verdict", "tolerance_reason")
KINDS = ("independent", "recovery", "by construction", "structural")
COUNTED_KINDS = ("independent", "recovery")
COMPARISONS = ("=±", "≤", "≥", "true")
VERDICTS = ("reproduced", "not reproduced", "not computed")

#: One rule for every peak-frequency claim of every strand: a peak read off a thesis figure is
#: located to about 10 % of its frequency (the figures' linear 0-100 Hz axes, ticked every 10 or
#: 20 Hz), and never more finely than the thesis's own frequency grid (sec. 3.3.2:
#: "omega_k in {1, 2, ..., 100} in Hz").
PEAK_FREQUENCY_REL_TOL = 0.10
THESIS_FREQUENCY_STEP_HZ = 1.0


class ClaimError(ValueError):
    """A thesis-claims file is malformed, or a claim has no (or an inconsistent) value."""


def peak_frequency_tolerance(thesis_hz: float) -> float:
    """Tolerance [Hz] of a peak-frequency claim: ``max(0.1 |f_thesis|, 1 Hz)``.

    See :data:`PEAK_FREQUENCY_REL_TOL` for the reason; the same rule holds in every strand.
    """
    return max(PEAK_FREQUENCY_REL_TOL * abs(float(thesis_hz)), THESIS_FREQUENCY_STEP_HZ)


@dataclass(frozen=True)
class ThesisClaim:
    """One claim of the thesis that the pipeline checks (one row of ``thesis_claims.csv``).

    ``thesis_value`` and ``tolerance`` are ``None`` where the comparison does not use them.
    """

    claim: str
    thesis_ref: str
    kind: str
    comparison: str
    thesis_value: float | None
    tolerance: float | None
    unit: str
    thesis_statement: str
    our_statement: str
    tolerance_reason: str

    @property
    def counted(self) -> bool:
        """Whether a match counts as a reproduction (kind independent or recovery)."""
        return self.kind in COUNTED_KINDS


def _number(text: str, what: str, where: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ClaimError(f"{where}: {what} {text!r} is not a number") from None
    if not math.isfinite(value):
        raise ClaimError(f"{where}: {what} {text!r} is not finite")
    return value


def _parse_row(row: Mapping[str, str], where: str) -> ThesisClaim:
    cid = row["claim"] or ""
    if not cid or not (cid[0].isascii() and cid[0].islower()) or not all(
            ch.isascii() and (ch.islower() or ch.isdigit() or ch == "_") for ch in cid):
        raise ClaimError(f"{where}: claim id {cid!r} is not snake_case")
    kind, comparison = row["kind"], row["comparison"]
    if kind not in KINDS:
        raise ClaimError(f"{where}: kind {kind!r} not in {', '.join(KINDS)}")
    if comparison not in COMPARISONS:
        raise ClaimError(f"{where}: comparison {comparison!r} not in {', '.join(COMPARISONS)}")
    value_text, tol_text = row["thesis_value"].strip(), row["tolerance"].strip()
    reason = row["tolerance_reason"].strip()
    if comparison == "true":
        if value_text or tol_text:
            raise ClaimError(f"{where}: a 'true' claim has no thesis_value or tolerance "
                             "(the claims stage says whether it holds)")
        value = tol = None
    else:
        value = _number(value_text, "thesis_value", where)
        if comparison == "=±":
            tol = _number(tol_text, "tolerance", where)
            if tol < 0:
                raise ClaimError(f"{where}: tolerance {tol_text!r} is negative")
        elif tol_text:
            raise ClaimError(f"{where}: comparison {comparison} is a bound; leave tolerance "
                             "empty")
        else:
            tol = None
        if not reason:
            raise ClaimError(f"{where}: tolerance_reason is empty (say why this tolerance or "
                             "bound)")
    for col in ("thesis_ref", "thesis_statement", "our_statement"):
        if not row[col].strip():
            raise ClaimError(f"{where}: {col} is empty")
    try:
        row["our_statement"].format(value=1.0)
    except (KeyError, IndexError, ValueError) as exc:
        raise ClaimError(f"{where}: our_statement is not a format template with only "
                         f"{{value}} ({exc!r})") from None
    return ThesisClaim(cid, row["thesis_ref"], kind, comparison, value, tol, row["unit"],
                       row["thesis_statement"].strip(), row["our_statement"].strip(), reason)


def load_thesis_claims(path: str | os.PathLike) -> list[ThesisClaim]:
    """Read and check a ``thesis_claims.csv`` (``#`` comment lines allowed).

    Raises
    ------
    ClaimError
        Naming the file and row: wrong columns, an unknown kind or comparison, a missing or
        non-finite number, an empty statement or reason, a duplicate id.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise ClaimError(f"{path}: cannot be read as UTF-8 text ({exc})") from None
    numbered = [(i, ln) for i, ln in enumerate(text.splitlines(), start=1)
                if ln.strip() and not ln.startswith("#")]
    reader = csv.DictReader([ln for _, ln in numbered])
    if reader.fieldnames is None or tuple(reader.fieldnames) != THESIS_COLUMNS:
        raise ClaimError(f"{path}: columns must be {','.join(THESIS_COLUMNS)}; "
                         f"got {','.join(reader.fieldnames or [])}")
    out: list[ThesisClaim] = []
    for k, row in enumerate(reader, start=1):
        where = f"{path}: line {numbered[k][0]}"
        if None in row or any(v is None for v in row.values()):
            raise ClaimError(f"{where}: expected {len(THESIS_COLUMNS)} fields")
        out.append(_parse_row(row, where))
    ids = [c.claim for c in out]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ClaimError(f"{path}: duplicate claim id(s) {', '.join(dup)}")
    return out


def verdict(claim: ThesisClaim, value: float, holds: int = -1) -> str:
    """``reproduced``, ``not reproduced`` or ``not computed`` (NaN value).

    Parameters
    ----------
    claim : ThesisClaim
    value : float
        The computed value (for ``true`` claims the measured quantity behind the statement).
    holds : int
        For ``true`` claims, 1 if the statement holds and 0 if not; -1 otherwise.
    """
    if value is None or math.isnan(value):
        return "not computed"
    if claim.comparison == "true":
        if holds not in (0, 1):
            raise ClaimError(f"claim {claim.claim}: a 'true' claim needs holds = 1 or 0, "
                             f"got {holds}")
        ok = holds == 1
    else:
        if holds != -1:
            raise ClaimError(f"claim {claim.claim}: holds = {holds} given for a "
                             f"'{claim.comparison}' claim (only 'true' claims take it)")
        ok = {"=±": lambda: abs(value - claim.thesis_value) <= claim.tolerance,
              "≤": lambda: value <= claim.thesis_value,
              "≥": lambda: value >= claim.thesis_value}[claim.comparison]()
    return "reproduced" if ok else "not reproduced"


def _fmt(value: float | None) -> str:
    return "" if value is None else f"{value:.6g}"


def build_table(thesis: Iterable[ThesisClaim], values: Mapping[str, float],
                holds: Mapping[str, int] | None = None, *, strand: str = ""
                ) -> list[dict[str, str]]:
    """Rows of the claims table (columns :data:`COLUMNS`), one per thesis claim.

    ``statement`` holds two lines: ``thesis: ...`` and ``ours: ...`` (``our_statement`` with the
    value filled in).

    Raises
    ------
    ClaimError
        If a thesis claim has no value, or a value has no thesis claim.
    """
    thesis = list(thesis)
    holds = dict(holds or {})
    ids = {c.claim for c in thesis}
    missing = sorted(ids - set(values))
    extra = sorted(set(values) - ids)
    if missing:
        raise ClaimError(f"no reproduced value for claim(s): {', '.join(missing)}")
    if extra:
        raise ClaimError(f"reproduced value(s) without a thesis claim: {', '.join(extra)}")
    rows = []
    for c in thesis:
        v = float(values[c.claim])
        h = int(holds.get(c.claim, -1))
        ours = c.our_statement.format(value=v)
        if c.comparison == "true" and h in (0, 1):
            ours += " (holds)" if h == 1 else " (does not hold)"
        rows.append({
            "claim": c.claim,
            "strand": strand,
            "thesis_ref": c.thesis_ref,
            "kind": c.kind,
            "statement": f"thesis: {c.thesis_statement}\nours: {ours}",
            "comparison": c.comparison,
            "thesis_value": _fmt(c.thesis_value),
            "tolerance": _fmt(c.tolerance),
            "reproduced_value": _fmt(v),
            "unit": c.unit,
            "verdict": verdict(c, v, h),
            "tolerance_reason": c.tolerance_reason,
        })
    return rows


def claims_data(values: Mapping[str, float], holds: Mapping[str, bool] | None = None) -> dict:
    """The datasets of a strand's ``claims.h5``, for :func:`camless.artifacts.write_artifact`.

    Parameters
    ----------
    values : mapping of claim id to float
        The computed value of every claim (the measured quantity for ``true`` claims).
    holds : mapping of claim id to bool, optional
        Whether each ``true`` claim holds; the other claims get -1.
    """
    holds = dict(holds or {})
    unknown = sorted(set(holds) - set(values))
    if unknown:
        raise ClaimError(f"holds given for claim(s) without a value: {', '.join(unknown)}")
    ids = list(values)
    return {
        "claim": Data(ids, "", "claim ids, as in data/<strand>/thesis_claims.csv"),
        "value": Data(np.array([float(values[k]) for k in ids]), "",
                      "computed value of each claim (unit in thesis_claims.csv); NaN: not "
                      "computed"),
        "holds": Data(np.array([int(bool(holds[k])) if k in holds else -1 for k in ids],
                               dtype=np.int8), "",
                      "1/0: the yes/no ('true') claim holds / does not; -1: judged by its "
                      "comparison"),
    }


def read_claims(artifact) -> tuple[dict[str, float], dict[str, int]]:
    """``(values, holds)`` of a strand's claims artifact (:class:`camless.artifacts.Artifact`)."""
    ids = [str(c) for c in artifact["claim"].tolist()]
    values = dict(zip(ids, (float(v) for v in artifact["value"].tolist()), strict=True))
    if "holds" in artifact.data:
        holds = dict(zip(ids, (int(h) for h in artifact["holds"].tolist()), strict=True))
    else:
        holds = dict.fromkeys(ids, -1)
    return values, holds


def headline(rows: Iterable[Mapping[str, str]]) -> dict[str, int]:
    """Counts for the report's headline: reproductions count only independent and recovery rows.

    Returns ``counted`` (rows of kind independent or recovery), ``reproduced`` (of those, the
    reproduced ones), ``not_reproduced``, ``not_computed``, and ``other`` /
    ``other_reproduced`` for the by-construction and structural rows, shown apart.
    """
    rows = list(rows)
    counted = [r for r in rows if r["kind"] in COUNTED_KINDS]
    other = [r for r in rows if r["kind"] not in COUNTED_KINDS]
    return {
        "counted": len(counted),
        "reproduced": sum(r["verdict"] == "reproduced" for r in counted),
        "not_reproduced": sum(r["verdict"] == "not reproduced" for r in counted),
        "not_computed": sum(r["verdict"] == "not computed" for r in counted),
        "other": len(other),
        "other_reproduced": sum(r["verdict"] == "reproduced" for r in other),
    }


def _atomic_write_text(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "w", newline="", encoding="utf-8") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    return path


def write_csv(rows: Iterable[Mapping[str, str]], path: str | os.PathLike) -> Path:
    """Write the claims table atomically (UTF-8, ``\\n`` line endings, :data:`COLUMNS`)."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n", extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    return _atomic_write_text(Path(path), buf.getvalue())


_VERDICT_STYLE = {"reproduced": "#d8f0d8", "not reproduced": "#f6d5d5", "not computed": "#eee"}
_HTML_COLUMNS = ("claim", "strand", "thesis_ref", "kind", "statement", "comparison",
                 "thesis_value", "tolerance", "reproduced_value", "unit", "verdict",
                 "tolerance_reason")


def _html_rows(rows: list[Mapping[str, str]]) -> str:
    if not rows:  # an empty table would read as a broken view
        return "<p><i>none</i></p>"
    head = "".join(f"<th>{html.escape(c)}</th>" for c in _HTML_COLUMNS)
    body = []
    for r in rows:
        style = _VERDICT_STYLE.get(r["verdict"], "#fff")
        cells = "".join(
            f"<td>{html.escape(str(r.get(c, ''))).replace(chr(10), '<br>')}</td>"
            for c in _HTML_COLUMNS)
        body.append(f'<tr style="background:{style}">{cells}</tr>')
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def write_html(rows: Iterable[Mapping[str, str]], path: str | os.PathLike,
               csv_path: str | os.PathLike | None = None) -> Path:
    """Write the claims table as a self-contained HTML page (for the report), atomically.

    The headline counts only independent and recovery claims as reproductions; the
    by-construction and structural claims are listed apart, below.  With ``csv_path`` (the
    table :func:`write_csv` wrote), the page links that CSV for download: the report shows
    this page in place of the CSV.
    """
    from camless.report_html import csv_download_link

    rows = list(rows)
    link = ""
    if csv_path is not None:
        link = f"<p>{csv_download_link(Path(csv_path).read_text(), Path(csv_path).name)}</p>"
    h = headline(rows)
    counted = [r for r in rows if r["kind"] in COUNTED_KINDS]
    other = [r for r in rows if r["kind"] not in COUNTED_KINDS]
    page = (
        "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>camless claims</title>"
        "<style>body{font-family:sans-serif;font-size:13px}table{border-collapse:collapse}"
        "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left;vertical-align:top}"
        "</style></head><body>"
        "<h2>Claims: the thesis beside the pipeline</h2>"
        f"<p><b>{h['reproduced']} of {h['counted']}</b> independent and recovery claims "
        f"reproduced ({h['not_reproduced']} not reproduced, {h['not_computed']} not computed)."
        f" Apart from these, {h['other_reproduced']} of {h['other']} claims that hold by "
        "construction (an open choice set to match) or by the model's structure agree; they "
        "are not counted as reproductions.</p>" + link
        + "<h3>Independent and recovery claims</h3>" + _html_rows(counted)
        + "<h3>By construction and structural claims (not counted)</h3>" + _html_rows(other)
        + "</body></html>\n"
    )
    return _atomic_write_text(Path(path), page)
