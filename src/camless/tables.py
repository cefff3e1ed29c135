"""Parameter tables transcribed from the thesis (``data/*/table_*.csv``); standard library only.

A table is a CSV file with one row per symbol, lines starting with ``#`` being comments.  One
reader serves every table so that each gets the same checks: the header, unknown and repeated
symbols, the unit of every value, numbers that parse, and required symbols that are present.
"""

from __future__ import annotations

import csv
import os
from collections.abc import Iterable, Mapping
from pathlib import Path

__all__ = ["TableError", "read_parameter_table"]


class TableError(ValueError):
    """A parameter table is missing, malformed or physically invalid; the message names the file."""


def read_parameter_table(
    path: str | os.PathLike,
    units: Mapping[str, str],
    *,
    required: Iterable[str] | None = None,
    value_column: str = "value",
    unit_column: str = "unit",
    what: str = "parameter table",
) -> dict[str, float]:
    """Read ``{symbol: value}`` from a parameter table, checking every row.

    Parameters
    ----------
    path : path-like
        The CSV file; it needs the columns ``symbol``, `value_column` and `unit_column`.
    units : mapping
        Every symbol the table may hold, with the unit its `unit_column` must state.
    required : iterable of str, optional
        Symbols that must be present; all of `units` by default.
    value_column, unit_column : str
        Columns holding the value and its unit.
    what : str
        Name of the table in messages, e.g. ``"Table 3.1"``.

    Raises
    ------
    TableError
        Naming the file and the offending row or symbol.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise TableError(f"{path}: cannot read {what} ({exc})") from exc
    numbered = [(n, ln) for n, ln in enumerate(text.splitlines(), start=1)
                if ln.strip() and not ln.startswith("#")]
    reader = csv.DictReader(ln for _, ln in numbered)
    needed = ("symbol", value_column, unit_column)
    if reader.fieldnames is None or not set(needed) <= set(reader.fieldnames):
        raise TableError(f"{path}: {what} header must contain {list(needed)}, "
                         f"got {reader.fieldnames}")
    values: dict[str, float] = {}
    for (lineno, _), row in zip(numbered[1:], reader, strict=False):
        sym = (row["symbol"] or "").strip()
        if sym not in units:
            raise TableError(f"{path}: line {lineno}: unknown symbol {sym!r} in {what}")
        if sym in values:
            raise TableError(f"{path}: line {lineno}: symbol {sym!r} appears twice")
        unit = (row[unit_column] or "").strip()
        if unit != units[sym]:
            raise TableError(f"{path}: line {lineno}: {sym} has unit {unit!r}, "
                             f"expected {units[sym]!r}")
        try:
            values[sym] = float(row[value_column])
        except (TypeError, ValueError):
            raise TableError(f"{path}: line {lineno}: value of {sym} is not a number: "
                             f"{row[value_column]!r}") from None
    missing = sorted(set(units if required is None else required) - values.keys())
    if missing:
        raise TableError(f"{path}: {what} is missing symbol(s) {', '.join(missing)}")
    return values
