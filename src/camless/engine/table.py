"""Thesis Table 2.1 (``data/engine/table_2_1.csv``); standard library only."""

from __future__ import annotations

import os

from camless.tables import TableError, read_parameter_table

__all__ = ["REQUIRED_SYMBOLS", "TABLE_2_1_RANGES", "TABLE_2_1_SI_UNITS", "VALVE_NAMES",
           "TableError", "load_table_2_1"]

#: the engine's four valves (two intake of diameter D_iv, two exhaust of D_ev), as named in
#: the ``engine.valves`` config section
VALVE_NAMES = ("intake_1", "intake_2", "exhaust_1", "exhaust_2")

#: SI unit (column ``si_unit``) of every symbol the table may hold: Table 2.1 itself and the
#: quantities section 2.3.1 states in its text
TABLE_2_1_SI_UNITS: dict[str, str] = {
    "D_iv": "m", "D_ev": "m", "B": "m", "l": "m", "d_win": "m", "p_im": "Pa", "p_em": "Pa",
    "T_im": "K", "T_em": "K", "T_wall": "K", "N": "rpm", "r_c": "1", "V_d": "m^3",
    "EVO": "CAD", "EVC": "CAD", "IVO": "CAD", "IVC": "CAD", "C_d": "1", "alpha": "1",
}

#: physical range of every symbol, in its SI unit: a value outside it is a typo or a unit slip
#: (a bore of 0.86 m, a compression ratio below 1), caught when the table is read
TABLE_2_1_RANGES: dict[str, tuple[float, float]] = {
    "D_iv": (0.005, 0.2), "D_ev": (0.005, 0.2), "B": (0.02, 0.5), "l": (0.03, 2.0),
    "d_win": (0.0, 0.5), "p_im": (1e3, 5e7), "p_em": (1e3, 5e7), "T_im": (150.0, 4000.0),
    "T_em": (150.0, 4000.0), "T_wall": (150.0, 4000.0), "N": (1.0, 20000.0), "r_c": (1.5, 40.0),
    "V_d": (1e-6, 0.1), "EVO": (-720.0, 720.0), "EVC": (-720.0, 720.0), "IVO": (-720.0, 720.0),
    "IVC": (-720.0, 720.0), "C_d": (0.01, 1.0), "alpha": (0.01, 100.0),
}

#: symbols the cylinder model reads
REQUIRED_SYMBOLS = ("D_iv", "D_ev", "B", "l", "p_im", "p_em", "T_im", "T_em", "T_wall", "N",
                    "r_c", "V_d")


def load_table_2_1(path: str | os.PathLike) -> dict[str, float]:
    """Read Table 2.1 as ``{symbol: SI value}`` (columns ``si_value`` and ``si_unit``).

    Every value must be finite and inside :data:`TABLE_2_1_RANGES`, and ``value`` in ``unit``
    (the thesis's units) must state the same quantity as ``si_value`` in ``si_unit``.

    Raises
    ------
    TableError
        If the file cannot be read, a row is malformed, repeated, unknown, in the wrong unit,
        not finite, outside its physical range, or its two values disagree, or a required
        symbol is absent; the message names the file and the line.
    """
    return read_parameter_table(path, TABLE_2_1_SI_UNITS, required=REQUIRED_SYMBOLS,
                                value_column="si_value", unit_column="si_unit",
                                what="engine table (Table 2.1)", ranges=TABLE_2_1_RANGES,
                                check_against=("value", "unit"))
