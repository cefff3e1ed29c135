"""Physical parameters of the electrohydraulic valve actuator (thesis Table 3.1)."""

from __future__ import annotations

import math
import os
from dataclasses import asdict, dataclass, fields

from camless.tables import TableError, read_parameter_table

__all__ = ["ActuatorParams", "InnerLoop", "TableError", "load_table_3_1"]


@dataclass(frozen=True)
class ActuatorParams:
    """Physical parameters of the actuator, thesis Table 3.1 (all SI).

    Attributes
    ----------
    m_p : float
        Lumped mass of piston and poppet valve [kg].
    b_p : float
        Piston viscous damping [N s/m].
    k_p : float
        Poppet valve spring constant [N/m].
    A_c : float
        Cylinder cross-section area [m^2].
    V_co : float
        Cylinder volume at equilibrium [m^3]; V_c(t) ~ V_co, see (3.24).
    beta : float
        Oil bulk modulus [Pa].
    p_s, p_r : float
        Supply and return pressure [Pa].
    W : float
        Spool valve area gradient [m].
    m_s : float
        Spool mass [kg].
    b_s : float
        Spool viscous damping [N s/m].
    k_s : float
        Spool spring constant [N/m].
    F_pre : float
        Poppet spring preload [N].
    k_vcm : float
        Voice-coil force sensitivity [N/A].
    C_d : float
        Orifice discharge coefficient [-].
    rho : float
        Oil density [kg/m^3].
    """

    m_p: float
    b_p: float
    k_p: float
    A_c: float
    V_co: float
    beta: float
    p_s: float
    W: float
    m_s: float
    b_s: float
    k_s: float
    F_pre: float
    k_vcm: float
    C_d: float
    p_r: float
    rho: float

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise TableError(f"actuator parameter {f.name} must be a positive finite number, "
                                 f"got {value!r}")
        if self.p_r >= self.p_s:
            raise TableError(f"return pressure p_r={self.p_r} Pa must be below supply pressure "
                             f"p_s={self.p_s} Pa")

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


#: unit of every symbol in Table 3.1, as written in ``data/actuator/table_3_1.csv``
TABLE_3_1_UNITS: dict[str, str] = {
    "m_p": "kg", "b_p": "N*s/m", "k_p": "N/m", "A_c": "m^2", "V_co": "m^3", "beta": "Pa",
    "p_s": "Pa", "W": "m", "m_s": "kg", "b_s": "N*s/m", "k_s": "N/m", "F_pre": "N",
    "k_vcm": "N/A", "C_d": "1", "p_r": "Pa", "rho": "kg/m^3",
}


@dataclass(frozen=True)
class InnerLoop:
    """Inner-loop proportional stabilization and operating point, section 3.3.1.

    The solenoid current is ``i = k_st (r - x_p)`` and the reference offset ``r_o = x_peq``.

    Attributes
    ----------
    k_st : float
        Proportional gain [A/m].
    x_peq : float
        Equilibrium piston position [m].
    """

    k_st: float
    x_peq: float

    @classmethod
    def from_config(cls, section) -> InnerLoop:
        """From the config section ``actuator.inner_loop`` (``k_st_A_per_m`` [A/m],
        ``x_peq_mm`` [mm])."""
        return cls(k_st=float(section["k_st_A_per_m"]), x_peq=float(section["x_peq_mm"]) * 1e-3)

    def __post_init__(self) -> None:
        if not (math.isfinite(self.k_st) and self.k_st > 0):
            raise ValueError(f"inner-loop gain k_st must be positive, got {self.k_st!r} A/m")
        if not (math.isfinite(self.x_peq) and self.x_peq > 0):
            raise ValueError(f"equilibrium position x_peq must be positive, got {self.x_peq!r} m")


def load_table_3_1(path: str | os.PathLike) -> ActuatorParams:
    """Read Table 3.1 from a CSV with columns ``symbol,value,unit,description``.

    Lines starting with ``#`` are comments.  Every symbol of :class:`ActuatorParams` must be
    present exactly once with the unit in :data:`TABLE_3_1_UNITS`.

    Raises
    ------
    TableError
        Naming the file and the offending row or symbol.
    """
    values = read_parameter_table(path, TABLE_3_1_UNITS, what="actuator table (Table 3.1)")
    try:
        return ActuatorParams(**values)
    except TableError as exc:
        raise TableError(f"{path}: {exc}") from None
