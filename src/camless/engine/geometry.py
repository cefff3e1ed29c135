"""Slider-crank kinematics and cylinder volume, thesis eqs. (2.1)-(2.4).

Crank angle ``theta`` is in crank-angle degrees (CAD) with 0 at top dead centre (TDC) of the
intake stroke, as in section 2.3.1.  The formula functions are compiled with numba and accept
scalars or NumPy arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = [
    "EngineGeometry",
    "cylinder_volume",
    "cylinder_volume_rate",
    "piston_position",
    "piston_velocity",
    "wall_area",
]


@dataclass(frozen=True)
class EngineGeometry:
    """Single-cylinder geometry (Table 2.1 and section 2.3.1).

    Attributes
    ----------
    bore_m : float
        Cylinder bore B [m].
    conrod_m : float
        Connecting-rod length l [m].
    displacement_m3 : float
        Displacement volume V_d [m^3].
    compression_ratio : float
        Compression ratio r_c [-].
    """

    bore_m: float
    conrod_m: float
    displacement_m3: float
    compression_ratio: float

    def __post_init__(self) -> None:
        for name in ("bore_m", "conrod_m", "displacement_m3"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)}")
        if not self.compression_ratio > 1:
            raise ValueError(f"compression_ratio must exceed 1, got {self.compression_ratio}")
        if not self.conrod_m > self.crank_radius_m:
            raise ValueError("conrod_m must exceed the crank radius")

    @property
    def piston_area_m2(self) -> float:
        """Piston crown area pi B^2/4 [m^2]."""
        return math.pi * self.bore_m**2 / 4.0

    @property
    def stroke_m(self) -> float:
        """Stroke V_d / (pi B^2/4) [m]."""
        return self.displacement_m3 / self.piston_area_m2

    @property
    def crank_radius_m(self) -> float:
        """Crank radius a = stroke/2 [m]."""
        return 0.5 * self.stroke_m

    @property
    def clearance_volume_m3(self) -> float:
        """Clearance volume V_d/(r_c - 1) [m^3]."""
        return self.displacement_m3 / (self.compression_ratio - 1.0)


@njit(cache=True)
def _position(theta_rad, a, l):
    """Piston-pin travel from TDC, eq. (2.1) [m]."""
    st = np.sin(theta_rad)
    return (l + a) - (np.sqrt(l * l - a * a * st * st) + a * np.cos(theta_rad))


@njit(cache=True)
def _velocity_per_rad(theta_rad, a, l):
    """ds/dtheta [m/rad]; eq. (2.2) divided by dtheta/dt."""
    st = np.sin(theta_rad)
    ct = np.cos(theta_rad)
    return a * st + a * a * st * ct / np.sqrt(l * l - a * a * st * st)


@njit(cache=True)
def _volume(theta_rad, a, l, vd, rc):
    """Cylinder volume, eq. (2.3) [m^3]."""
    return vd * (1.0 / (rc - 1.0) + _position(theta_rad, a, l) / (2.0 * a))


@njit(cache=True)
def _volume_per_rad(theta_rad, a, l, vd):
    """dV/dtheta [m^3/rad]; eq. (2.4) divided by dtheta/dt."""
    return vd / (2.0 * a) * _velocity_per_rad(theta_rad, a, l)


@njit(cache=True)
def _wall_area(theta_rad, a, l, bore, vd, rc):
    """Heat-transfer area: head + piston crown + exposed liner [m^2]."""
    ap = np.pi * bore * bore / 4.0
    h_clear = vd / (rc - 1.0) / ap
    return 2.0 * ap + np.pi * bore * (h_clear + _position(theta_rad, a, l))


def piston_position(theta_cad, geom: EngineGeometry):
    """Piston position s(theta) measured from TDC, eq. (2.1).

    Parameters
    ----------
    theta_cad : float or ndarray
        Crank angle [CAD], 0 at TDC of the intake stroke.
    geom : EngineGeometry

    Returns
    -------
    float or ndarray
        s [m].
    """
    return _position(np.deg2rad(theta_cad), geom.crank_radius_m, geom.conrod_m)


def piston_velocity(theta_cad, geom: EngineGeometry, speed_rpm: float):
    """Piston velocity ds/dt, eq. (2.2), at constant engine speed [m/s]."""
    omega = speed_rpm * 2.0 * np.pi / 60.0
    return omega * _velocity_per_rad(np.deg2rad(theta_cad), geom.crank_radius_m, geom.conrod_m)


def cylinder_volume(theta_cad, geom: EngineGeometry):
    """Cylinder volume V_cyl(theta), eq. (2.3) [m^3]."""
    return _volume(np.deg2rad(theta_cad), geom.crank_radius_m, geom.conrod_m,
                   geom.displacement_m3, geom.compression_ratio)


def cylinder_volume_rate(theta_cad, geom: EngineGeometry, speed_rpm: float):
    """Cylinder volume rate dV_cyl/dt, eq. (2.4), at constant engine speed [m^3/s]."""
    omega = speed_rpm * 2.0 * np.pi / 60.0
    return omega * _volume_per_rad(np.deg2rad(theta_cad), geom.crank_radius_m, geom.conrod_m,
                                   geom.displacement_m3)


def wall_area(theta_cad, geom: EngineGeometry):
    """Gas-wall contact area A_cyl(theta) of (2.8) for a flat head and piston [m^2].

    The thesis does not give A_cyl; this takes head and piston crown equal to the bore area and
    adds the liner exposed above the piston.
    """
    return _wall_area(np.deg2rad(theta_cad), geom.crank_radius_m, geom.conrod_m, geom.bore_m,
                      geom.displacement_m3, geom.compression_ratio)
