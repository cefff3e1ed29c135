"""Thesis Table 2.1 (``data/engine/table_2_1.csv``); standard library only."""

from __future__ import annotations

import csv
import os
from pathlib import Path

__all__ = ["REQUIRED_SYMBOLS", "TableError", "load_table_2_1"]

REQUIRED_SYMBOLS = ("D_iv", "D_ev", "B", "l", "p_im", "p_em", "T_im", "T_em", "T_wall", "N",
                    "r_c", "V_d")


class TableError(ValueError):
    """A parameter table is missing or malformed."""


def load_table_2_1(path: str | os.PathLike) -> dict[str, float]:
    """Read Table 2.1 as ``{symbol: SI value}`` (column ``si_value``).

    Raises
    ------
    TableError
        If the file cannot be read, a row is malformed or a required symbol is absent.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise TableError(f"{path}: cannot read Table 2.1 ({exc})") from exc
    rows = csv.DictReader(line for line in text.splitlines() if not line.startswith("#"))
    out: dict[str, float] = {}
    for row in rows:
        try:
            out[row["symbol"]] = float(row["si_value"])
        except (KeyError, TypeError, ValueError) as exc:
            raise TableError(f"{path}: malformed row {row!r}") from exc
    missing = sorted(set(REQUIRED_SYMBOLS) - out.keys())
    if missing:
        raise TableError(f"{path}: Table 2.1 lacks {missing}")
    return out
