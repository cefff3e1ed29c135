"""Woschni-type wall heat transfer, thesis eqs. (2.8)-(2.9)."""

from __future__ import annotations

from dataclasses import dataclass

from numba import njit

__all__ = ["WoschniParams", "woschni_coefficient", "wall_heat_rate"]


@dataclass(frozen=True)
class WoschniParams:
    """Parameters of the heat-transfer coefficient (2.9).

    Attributes
    ----------
    alpha : float
        Scale factor alpha of (2.9) [-] (calibrated; thesis value 2.00).
    velocity_coefficient : float
        Characteristic gas velocity as a multiple of the mean piston speed, omega = C1 * S_p
        (Woschni's gas-exchange value C1 = 6.18) [-].
    pressure_unit_Pa : float
        Unit of p in (2.9) [Pa]; 1000 (kPa) is Woschni's original correlation.
    """

    alpha: float = 2.0
    velocity_coefficient: float = 6.18
    pressure_unit_Pa: float = 1000.0

    def __post_init__(self) -> None:
        if not (self.alpha >= 0 and self.velocity_coefficient > 0 and self.pressure_unit_Pa > 0):
            raise ValueError("alpha >= 0, velocity_coefficient > 0 and pressure_unit_Pa > 0")


@njit(cache=True)
def woschni_coefficient(alpha, length_m, p_Pa, T_K, w_m_s, p_unit_Pa):
    """Heat-transfer coefficient h = alpha L^-0.2 p^0.8 T^-0.55 w^0.8, eq. (2.9) [W/(m^2 K)].

    Parameters
    ----------
    alpha : float
        Scale factor.
    length_m : float
        Characteristic length L (the bore) [m].
    p_Pa : float
        Cylinder pressure [Pa]; enters in units of ``p_unit_Pa``.
    T_K : float
        Cylinder temperature [K].
    w_m_s : float
        Characteristic velocity omega [m/s].
    p_unit_Pa : float
        Pressure unit of the correlation [Pa].
    """
    return (alpha * length_m ** -0.2 * (p_Pa / p_unit_Pa) ** 0.8 * T_K ** -0.55
            * w_m_s ** 0.8)


@njit(cache=True)
def wall_heat_rate(h, area_m2, T_K, T_wall_K):
    """Heat rate into the gas, Q = -h A (T - T_wall), eq. (2.8) [W]."""
    return -h * area_m2 * (T_K - T_wall_K)
