"""The plant the Volterra strand expands and simulates, built from its config sections.

One constructor instead of the same opening lines in every Volterra stage: Table 3.1, the inner
loop of ``actuator.inner_loop`` (k_st, x_peq; section 3.3.1) and the tanh sharpness k of (3.30)
from ``volterra.k_tanh_per_m``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from camless.actuator.nonlinear import NonlinearActuator
from camless.actuator.params import InnerLoop, load_table_3_1

__all__ = ["actuator_from_config"]


def actuator_from_config(table, inner_loop: Mapping[str, Any], k_tanh_per_m: float,
                         orifice: str = "tanh") -> NonlinearActuator:
    """The stabilized actuator (3.31)-(3.33) from a Table 3.1 CSV and config values.

    Parameters
    ----------
    table : path
        Table 3.1 CSV (``actuator.table``).
    inner_loop : mapping
        The ``actuator.inner_loop`` section (:meth:`InnerLoop.from_config`).
    k_tanh_per_m : float
        ``volterra.k_tanh_per_m`` [1/m].
    orifice : {"tanh", "sharp"}
        (3.30) or (3.26).
    """
    return NonlinearActuator(load_table_3_1(table), InnerLoop.from_config(inner_loop),
                             float(k_tanh_per_m), orifice)
