"""Cross-field configuration checks of the actuator section (run at Snakefile parse time)."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from camless.actuator.equilibrium import x_peq_range
from camless.actuator.params import TableError, load_table_3_1

__all__ = ["check_actuator_config"]


def check_actuator_config(config: Mapping[str, Any], root: str | Path = ".") -> Iterator[str]:
    """Messages for actuator settings that are individually valid but jointly infeasible.

    - ``actuator.table`` must exist and be a valid Table 3.1;
    - ``actuator.inner_loop.x_peq_mm`` must put p_ceq strictly between p_r and p_s;
    - ``actuator.h1.f_min_Hz`` must be below ``actuator.h1.f_max_Hz``.
    """
    act = config["actuator"]
    table = Path(root) / act["table"]
    if not table.is_file():
        yield f"key 'actuator.table': file {str(table)!r} does not exist"
    else:
        try:
            params = load_table_3_1(table)
        except TableError as exc:
            yield f"key 'actuator.table': {exc}"
        else:
            lo, hi = x_peq_range(params)
            x = act["inner_loop"]["x_peq_mm"] * 1e-3
            if not lo < x < hi:
                yield (f"key 'actuator.inner_loop.x_peq_mm': {x * 1e3:g} mm puts the equilibrium "
                       f"pressure outside (p_r, p_s); allowed: {lo * 1e3:.4g} < x_peq_mm < "
                       f"{hi * 1e3:.4g} for the table {act['table']}")
    h1 = act["h1"]
    if not h1["f_min_Hz"] < h1["f_max_Hz"]:
        yield (f"keys 'actuator.h1.f_min_Hz' ({h1['f_min_Hz']}) and 'actuator.h1.f_max_Hz' "
               f"({h1['f_max_Hz']}): f_min_Hz must be below f_max_Hz")
