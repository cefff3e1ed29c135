"""Valve lift profiles, flow area and compressible orifice flow, thesis eqs. (2.10)-(2.12).

Each of the four valves (two intake, two exhaust) has its own lift profile.  The thesis gives the
timing (EVO, EVC, IVO, IVC) but not the lift curve; we use a C^1 profile made of two
raised-cosine ramps and a plateau, parameterized by maximum lift and ramp length (config).

Flow area.  (2.10) uses the curtain area A_c = pi D L, the lateral surface of the cylinder
between valve head and seat.  It limits the flow only while it is smaller than the port,
pi D^2/4, i.e. up to L/D = 1/4; above that the port throat limits it (Heywood, *Internal
Combustion Engine Fundamentals*, ch. 6, flow through poppet valves).  :func:`flow_area` is therefore
min(pi D L, pi D^2/4): (2.10) unchanged where the curtain limits, the port above.  Chosen: D is
the valve diameter of Table 2.1 in both terms and no valve-stem area is subtracted from the
port: Table 2.1 gives no stem or seat diameter, and a typical 6-7 mm stem would take 3-5 % off
the port area of the 30-34 mm valves -- a number we could not source for the thesis's engine.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = [
    "INTAKE",
    "EXHAUST",
    "ValveProfile",
    "critical_pressure_ratio",
    "curtain_area_m2",
    "flow_area",
    "flow_function",
    "orifice_flow",
    "port_limited_lift_cad",
    "valve_lift",
]

INTAKE = 0
EXHAUST = 1


@dataclass(frozen=True)
class ValveProfile:
    """Lift profile and size of one poppet valve.

    Attributes
    ----------
    name : str
        Identifier, e.g. ``"intake_1"``.
    kind : int
        ``INTAKE`` (0) or ``EXHAUST`` (1): which manifold the valve connects to.
    open_cad, close_cad : float
        Crank angles where the lift leaves and returns to zero [CAD].
    max_lift_m : float
        Plateau lift [m].
    ramp_cad : float
        Length of each raised-cosine ramp [CAD]; ``2 * ramp_cad <= close_cad - open_cad``.
    diameter_m : float
        Valve diameter D of the curtain area pi D L and the port area pi D^2/4 [m].
    """

    name: str
    kind: int
    open_cad: float
    close_cad: float
    max_lift_m: float
    ramp_cad: float
    diameter_m: float

    def __post_init__(self) -> None:
        if self.kind not in (INTAKE, EXHAUST):
            raise ValueError(f"{self.name}: kind must be INTAKE or EXHAUST")
        if not self.open_cad < self.close_cad:
            raise ValueError(f"{self.name}: open_cad must precede close_cad")
        if not self.max_lift_m > 0 or not self.diameter_m > 0 or not self.ramp_cad > 0:
            raise ValueError(f"{self.name}: max_lift_m, diameter_m and ramp_cad must be positive")
        if 2.0 * self.ramp_cad > self.close_cad - self.open_cad + 1e-12:
            raise ValueError(f"{self.name}: two ramps are longer than the opening")

    def lift(self, theta_cad):
        """Lift L(theta) [m] (see :func:`valve_lift`)."""
        return valve_lift(np.asarray(theta_cad, dtype=float), self.open_cad, self.close_cad,
                          self.max_lift_m, self.ramp_cad)

    def curtain_area(self, theta_cad):
        """Curtain area A_c = pi D L(theta) of (2.10) [m^2]."""
        return math.pi * self.diameter_m * self.lift(theta_cad)

    @property
    def port_area_m2(self) -> float:
        """Port area pi D^2/4 [m^2], the flow area above L/D = 1/4."""
        return 0.25 * math.pi * self.diameter_m ** 2

    def flow_area(self, theta_cad):
        """Flow area min(pi D L(theta), pi D^2/4) used in (2.10) [m^2] (see :func:`flow_area`)."""
        return np.minimum(self.curtain_area(theta_cad), self.port_area_m2)

    def port_limited_cad(self) -> tuple[float, ...]:
        """Crank angles where the limiting area switches between curtain and port (where the
        flow area has a kink), or ``()`` when the lift never reaches D/4 [CAD]."""
        return port_limited_lift_cad(self.open_cad, self.close_cad, self.max_lift_m,
                                     self.ramp_cad, self.diameter_m)

    def shifted(self, delta_cad: float, name: str | None = None) -> ValveProfile:
        """The same profile moved by ``delta_cad`` (positive = retard)."""
        return ValveProfile(name or self.name, self.kind, self.open_cad + delta_cad,
                            self.close_cad + delta_cad, self.max_lift_m, self.ramp_cad,
                            self.diameter_m)


@njit(cache=True)
def _lift_scalar(theta, t_open, t_close, lmax, ramp):
    if theta <= t_open or theta >= t_close:
        return 0.0
    x = theta - t_open
    z = t_close - theta
    if x < ramp:
        return 0.5 * lmax * (1.0 - math.cos(math.pi * x / ramp))
    if z < ramp:
        return 0.5 * lmax * (1.0 - math.cos(math.pi * z / ramp))
    return lmax


@njit(cache=True)
def valve_lift(theta_cad, t_open, t_close, lmax, ramp):
    """C^1 valve lift: raised-cosine ramps of length ``ramp`` around a plateau ``lmax``.

    Parameters
    ----------
    theta_cad : ndarray
        Crank angles [CAD].
    t_open, t_close : float
        Opening and closing angles (lift zero outside) [CAD].
    lmax : float
        Maximum lift [m].
    ramp : float
        Ramp length [CAD].

    Returns
    -------
    ndarray
        Lift [m]; continuous with continuous first derivative.
    """
    out = np.empty(theta_cad.size)
    flat = theta_cad.ravel()
    for i in range(flat.size):
        out[i] = _lift_scalar(flat[i], t_open, t_close, lmax, ramp)
    return out.reshape(theta_cad.shape)


@njit(cache=True)
def curtain_area_m2(diameter_m, lift_m):
    """Curtain area A_c = pi D L of (2.10) at every lift [m^2] (no port limit)."""
    return math.pi * diameter_m * lift_m


@njit(cache=True)
def flow_area(diameter_m, lift_m):
    """Valve flow area [m^2]: the curtain pi D L of (2.10), capped by the port pi D^2/4.

    Parameters
    ----------
    diameter_m : float
        Valve diameter D [m].
    lift_m : float
        Valve lift L [m].

    Returns
    -------
    float
        ``min(pi D L, pi D^2 / 4)``: the curtain limits up to L/D = 1/4, the port above
        (continuous at the switch, with a kink in dA/dL).
    """
    return math.pi * diameter_m * min(lift_m, 0.25 * diameter_m)


def port_limited_lift_cad(open_cad: float, close_cad: float, max_lift_m: float,
                          ramp_cad: float, diameter_m: float) -> tuple[float, ...]:
    """Angles on the two raised-cosine ramps where the lift crosses D/4 [CAD].

    Empty when ``max_lift_m <= diameter_m / 4`` (the curtain limits throughout).  On the
    opening ramp L = (L_max/2)(1 - cos(pi x / ramp)) = D/4 at
    x = (ramp/pi) arccos(1 - D/(2 L_max)); the closing ramp is its mirror image.
    """
    if max_lift_m <= 0.25 * diameter_m:
        return ()
    x = ramp_cad / math.pi * math.acos(1.0 - diameter_m / (2.0 * max_lift_m))
    return (open_cad + x, close_cad - x)


@njit(cache=True)
def critical_pressure_ratio(gamma):
    """Choking pressure ratio (2/(gamma+1))^(gamma/(gamma-1)) of (2.12)."""
    return (2.0 / (gamma + 1.0)) ** (gamma / (gamma - 1.0))


@njit(cache=True)
def flow_function(r_p, gamma, r_lin):
    """Compressible flow function Phi(r_p), eq. (2.12), with a linear end near r_p = 1.

    Parameters
    ----------
    r_p : float
        Downstream-to-upstream pressure ratio, 0 < r_p <= 1.
    gamma : float
        Heat-capacity ratio.
    r_lin : float
        Above this ratio Phi is continued linearly to Phi(1) = 0 (``r_lin >= 1`` disables it).

    Returns
    -------
    float

    Notes
    -----
    The thesis prints the unchoked branch with ``r_p**gamma``; the standard isentropic nozzle
    (and continuity with the choked branch at the critical ratio) needs ``r_p**(1/gamma)``,
    which is used here.  The linear end removes the infinite slope dPhi/dr_p at r_p -> 1,
    which makes the ODE non-Lipschitz at zero pressure difference.
    """
    rc = critical_pressure_ratio(gamma)
    if r_p <= rc:
        return math.sqrt(gamma * (2.0 / (gamma + 1.0)) ** ((gamma + 1.0) / (gamma - 1.0)))
    if r_p >= 1.0:
        return 0.0
    if r_p > r_lin:
        base = r_lin ** (1.0 / gamma) * math.sqrt(
            2.0 * gamma / (gamma - 1.0) * (1.0 - r_lin ** ((gamma - 1.0) / gamma)))
        return base * (1.0 - r_p) / (1.0 - r_lin)
    return r_p ** (1.0 / gamma) * math.sqrt(
        2.0 * gamma / (gamma - 1.0) * (1.0 - r_p ** ((gamma - 1.0) / gamma)))


@njit(cache=True)
def orifice_flow(cd, area, p_man, t_man, p_cyl, t_cyl, R, gamma, r_lin):
    """Valve mass flow and flow velocity, eqs. (2.10)-(2.11), with flow reversal.

    Parameters
    ----------
    cd : float
        Discharge coefficient C_d.
    area : float
        Flow area [m^2] (:func:`flow_area`: the curtain A_c of (2.10) up to L/D = 1/4).
    p_man, t_man : float
        Manifold pressure [Pa] and temperature [K].
    p_cyl, t_cyl : float
        Cylinder pressure [Pa] and temperature [K].
    R, gamma : float
        Gas constant [J/(kg K)] and heat-capacity ratio.
    r_lin : float
        See :func:`flow_function`.

    Returns
    -------
    mdot : float
        Mass flow [kg/s], positive into the cylinder.
    v : float
        Flow velocity of (2.11) [m/s] (non-negative).
    """
    if area <= 0.0:
        return 0.0, 0.0
    if p_man >= p_cyl:
        phi = flow_function(p_cyl / p_man, gamma, r_lin)
        sq = math.sqrt(R * t_man)
        return cd * area * p_man * phi / sq, cd * sq * phi
    phi = flow_function(p_man / p_cyl, gamma, r_lin)
    sq = math.sqrt(R * t_cyl)
    return -cd * area * p_cyl * phi / sq, cd * sq * phi
