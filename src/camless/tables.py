"""Parameter tables transcribed from the thesis (``data/*/table_*.csv``); standard library only.

A table is a CSV file with one row per symbol, lines starting with ``#`` being comments.  One
reader serves every table so that each gets the same checks, every message naming the file and
the line: the header, unknown and repeated symbols, the unit of every value, numbers that parse
and are finite, physical ranges, the thesis-unit value against the SI value where a table has
both, and required symbols that are present.  A table saved by a spreadsheet (UTF-8 byte-order
mark, CRLF line ends) reads like any other; one in another encoding is named as such.
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Iterable, Mapping
from pathlib import Path

__all__ = ["TO_SI", "TableError", "read_parameter_table"]

#: ``unit -> (SI unit, factor)``: value [unit] x factor = value [SI unit], for the units the
#: thesis's tables print; a unit that is its own SI unit needs no entry
TO_SI: dict[str, tuple[str, float]] = {
    "mm": ("m", 1e-3), "cm": ("m", 1e-2), "bar": ("Pa", 1e5), "kPa": ("Pa", 1e3),
    "MPa": ("Pa", 1e6), "L": ("m^3", 1e-3), "cm^3": ("m^3", 1e-6), "g": ("kg", 1e-3),
    "ms": ("s", 1e-3),
}


class TableError(ValueError):
    """A parameter table is missing, malformed or physically invalid; the message names the file."""


def _read_text(path: Path, what: str) -> str:
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise TableError(f"{path}: cannot read {what} ({exc})") from exc
    try:
        return raw.decode("utf-8-sig")  # a spreadsheet's UTF-8 byte-order mark is dropped
    except UnicodeDecodeError as exc:
        raise TableError(
            f"{path}: cannot read {what}: not UTF-8 text ({exc}); a spreadsheet saved it in "
            f"another encoding: save it as 'CSV UTF-8'") from None


def _si_mismatch(value: float, unit: str, si_value: float, si_unit: str) -> str | None:
    """Why ``value`` [unit] and ``si_value`` [si_unit] disagree, or None when they agree."""
    if unit == si_unit:
        expected = value
    elif unit in TO_SI and TO_SI[unit][0] == si_unit and math.isfinite(TO_SI[unit][1]):
        expected = value * TO_SI[unit][1]
    else:
        return f"its unit {unit!r} cannot be converted to {si_unit!r} to check it"
    if math.isclose(expected, si_value, rel_tol=1e-9, abs_tol=1e-300):
        return None
    return (f"{value:g} {unit} is {expected:g} {si_unit}, but the SI column says {si_value:g} "
            f"{si_unit}")


def read_parameter_table(
    path: str | os.PathLike,
    units: Mapping[str, str],
    *,
    required: Iterable[str] | None = None,
    value_column: str = "value",
    unit_column: str = "unit",
    what: str = "parameter table",
    ranges: Mapping[str, tuple[float, float]] | None = None,
    check_against: tuple[str, str] | None = None,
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
    ranges : mapping, optional
        ``{symbol: (lowest, highest)}`` physical range of a value, in `unit_column`'s unit.
    check_against : (str, str), optional
        A second ``(value, unit)`` column pair (the thesis's own units) that must state the same
        quantity as `value_column` in `unit_column` (converted with :data:`TO_SI`).

    Raises
    ------
    TableError
        Naming the file, the line and the offending symbol.
    """
    path = Path(path)
    text = _read_text(path, what)
    numbered = [(n, ln) for n, ln in enumerate(text.splitlines(), start=1)
                if ln.strip() and not ln.lstrip().startswith("#")]
    reader = csv.DictReader(ln for _, ln in numbered)
    needed = ["symbol", value_column, unit_column, *(check_against or ())]
    if reader.fieldnames is None or not set(needed) <= {f.strip() for f in reader.fieldnames}:
        raise TableError(f"{path}: {what} header must contain {needed}, "
                         f"got {reader.fieldnames}")
    values: dict[str, float] = {}
    for (lineno, _), row in zip(numbered[1:], reader, strict=False):
        row = {(k or "").strip(): v for k, v in row.items()}
        where = f"{path}: line {lineno}"
        sym = (row["symbol"] or "").strip()
        if sym not in units:
            raise TableError(f"{where}: unknown symbol {sym!r} in {what}")
        if sym in values:
            raise TableError(f"{where}: symbol {sym!r} appears twice")
        unit = (row[unit_column] or "").strip()
        if unit != units[sym]:
            raise TableError(f"{where}: {sym} has unit {unit!r}, expected {units[sym]!r}")
        value = _number(row[value_column], where, sym, value_column)
        if ranges and sym in ranges:
            lo, hi = ranges[sym]
            if not lo <= value <= hi:
                raise TableError(f"{where}: {sym} = {value:g} {unit} is outside the physical "
                                 f"range [{lo:g}, {hi:g}] {unit}")
        if check_against:
            other_col, other_unit_col = check_against
            other = _number(row[other_col], where, sym, other_col)
            problem = _si_mismatch(other, (row[other_unit_col] or "").strip(), value, unit)
            if problem:
                raise TableError(f"{where}: {sym}: columns {other_col!r} and {value_column!r} "
                                 f"disagree: {problem}; edit both together")
        values[sym] = value
    missing = sorted(set(units if required is None else required) - values.keys())
    if missing:
        raise TableError(f"{path}: {what} is missing symbol(s) {', '.join(missing)}")
    return values


def _number(text: str | None, where: str, sym: str, column: str) -> float:
    try:
        value = float(text)
    except (TypeError, ValueError):
        raise TableError(f"{where}: value of {sym} is not a number: {text!r}") from None
    if not math.isfinite(value):
        raise TableError(f"{where}: {column} of {sym} is {text.strip()!r}, not a finite number")
    return value
