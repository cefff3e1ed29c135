"""Ideal-gas properties of the cylinder charge (section 2.2.1: working fluids are ideal gases)."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["IdealGas"]


@dataclass(frozen=True)
class IdealGas:
    """Calorically perfect ideal gas with constant R and gamma, as in (2.6)-(2.28).

    Attributes
    ----------
    R_J_per_kgK : float
        Specific gas constant R [J/(kg K)].
    gamma : float
        Heat-capacity ratio c_p/c_v [-].
    """

    R_J_per_kgK: float = 287.0
    gamma: float = 1.35

    def __post_init__(self) -> None:
        if not self.R_J_per_kgK > 0:
            raise ValueError(f"R_J_per_kgK must be positive, got {self.R_J_per_kgK}")
        if not 1.0 < self.gamma < 5.0 / 3.0 + 1e-12:
            raise ValueError(f"gamma must lie in (1, 5/3], got {self.gamma}")

    @property
    def cp_J_per_kgK(self) -> float:
        """Isobaric specific heat c_p = gamma R/(gamma - 1) [J/(kg K)]."""
        return self.gamma * self.R_J_per_kgK / (self.gamma - 1.0)

    @property
    def cv_J_per_kgK(self) -> float:
        """Isochoric specific heat c_v = R/(gamma - 1) [J/(kg K)]."""
        return self.R_J_per_kgK / (self.gamma - 1.0)
