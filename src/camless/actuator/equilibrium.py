"""Equilibrium of the inner-loop-stabilized actuator, section 3.3.1 ("Variable shift")."""

from __future__ import annotations

from dataclasses import dataclass

from camless.actuator.params import ActuatorParams, InnerLoop

__all__ = ["Equilibrium", "OperatingPointError", "equilibrium", "x_peq_range"]


class OperatingPointError(ValueError):
    """The requested operating point is outside the actuator's valid region."""


@dataclass(frozen=True)
class Equilibrium:
    """Equilibrium of (3.23)-(3.26) with ``i = k_st (r - x_p)``, ``r_o = x_peq``.

    Attributes
    ----------
    x_peq : float
        Piston position [m].
    p_ceq : float
        Cylinder pressure ``(k_p x_peq + F_pre) / A_c`` [Pa].
    p_seq : float
        Supply-side pressure drop ``p_s - p_ceq`` [Pa], must be > 0.
    p_req : float
        Return-side pressure drop ``p_ceq - p_r`` [Pa], must be > 0.

    The spool position, spool velocity and piston velocity are zero at equilibrium.
    """

    x_peq: float
    p_ceq: float
    p_seq: float
    p_req: float


def x_peq_range(params: ActuatorParams) -> tuple[float, float]:
    """Open interval of ``x_peq`` [m] for which p_r < p_ceq < p_s.

    Solves ``p_r < (k_p x + F_pre)/A_c < p_s`` for ``x`` and intersects with ``x > 0``.
    """
    lo = (params.p_r * params.A_c - params.F_pre) / params.k_p
    hi = (params.p_s * params.A_c - params.F_pre) / params.k_p
    return max(lo, 0.0), hi


def equilibrium(params: ActuatorParams, loop: InnerLoop) -> Equilibrium:
    """Equilibrium pressure and orifice pressure drops, section 3.3.1.

    Raises
    ------
    OperatingPointError
        If ``x_peq`` puts p_ceq at or beyond p_s or p_r (then one orifice pressure drop in
        (3.30) is not positive and the linearization does not exist).
    """
    p_ceq = (params.k_p * loop.x_peq + params.F_pre) / params.A_c
    p_seq = params.p_s - p_ceq
    p_req = p_ceq - params.p_r
    if p_seq <= 0 or p_req <= 0:
        lo, hi = x_peq_range(params)
        raise OperatingPointError(
            f"x_peq = {loop.x_peq * 1e3:.4g} mm gives p_ceq = {p_ceq / 1e6:.4g} MPa outside "
            f"(p_r, p_s) = ({params.p_r / 1e6:.4g}, {params.p_s / 1e6:.4g}) MPa; "
            f"feasible x_peq is ({lo * 1e3:.4g}, {hi * 1e3:.4g}) mm")
    return Equilibrium(x_peq=loop.x_peq, p_ceq=p_ceq, p_seq=p_seq, p_req=p_req)
