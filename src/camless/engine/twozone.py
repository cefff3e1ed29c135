"""Two-zone charge mixing model, thesis eqs. (2.13)-(2.28).

Formulation
-----------
The thesis writes the zone equations as Sigma X = Pi, (2.25)-(2.28), solved for
X = [dT_1, dT_2, dV_1, dV_2].  Sigma is singular while the mixed zone is empty (m_1 = 0 at IVO)
and ill-conditioned while the unmixed zone empties.  Because every zone shares the cylinder
pressure and obeys p V_i = m_i R T_i, the zone internal energy is m_i c_v T_i = p V_i/(gamma-1),
and (2.15)/(2.19) become

    dV_i/dt = ((gamma - 1)(Q_i + H_i) - V_i dp/dt) / (gamma p),

where H_i is the enthalpy flow into zone i and Q_i its wall heat (2.17)/(2.21) with the
assignment rule (2.22)/(2.23), Q_i = -h A (p V_i/(R m_cyl) - (m_i/m_cyl) T_wall).  The state is
(m_1, m_2, V_1, V_2): no 1/m_1 and no 1/m_2 appear, the zone temperatures T_i = p V_i/(m_i R) are
outputs, and the transfer (2.24) uses the unmixed-zone density m_2/V_2 = p/(R T_2).  Outflow
leaves each zone by mass fraction (2.14)/(2.18), so back-flow at IVO (m_1 = 0) leaves from the
unmixed zone only.  The transfer is multiplied by m_2/(m_2 + m_floor) so that the unmixed zone
empties smoothly instead of going negative.  :func:`sigma_form_derivatives` evaluates the
thesis's Sigma form for cross-checking where it is regular.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camless.engine._kernels import I_M2FLOOR, N_TWO_ZONE, rhs
from camless.engine.geometry import cylinder_volume, wall_area
from camless.engine.heat_transfer import wall_heat_rate, woschni_coefficient
from camless.engine.params import EngineModel
from camless.engine.single_zone import valve_flow_traces
from camless.engine.solver import SolverOptions, integrate, output_grid

__all__ = ["ONSET_MASS_FRACTION", "TwoZoneResult", "mixed_zone_onset_cad",
           "sigma_form_derivatives", "simulate_two_zone"]

#: Share of the cylinder mass at which the mixed zone counts as present (its onset).
ONSET_MASS_FRACTION = 0.01


def mixed_zone_onset_cad(theta_cad, m1_kg, m_cyl_kg, after_cad: float,
                         fraction: float = ONSET_MASS_FRACTION) -> float:
    """First crank angle after ``after_cad`` (IVO) where the mixed zone holds ``fraction`` of
    the cylinder mass [CAD]; nan if it never does (sec. 2.3.1: "the mixed zone is generated
    after 40 CAD because of a back flow in the beginning of IVO")."""
    theta = np.asarray(theta_cad, dtype=float)
    frac = np.asarray(m1_kg, dtype=float) / np.asarray(m_cyl_kg, dtype=float)
    idx = np.flatnonzero((theta > after_cad) & (frac >= fraction))
    return float(theta[idx[0]]) if idx.size else float("nan")


@dataclass(frozen=True)
class TwoZoneResult:
    """Two-zone traces on a crank-angle grid (zone 1 mixed, zone 2 unmixed).

    Attributes
    ----------
    theta_cad : ndarray
        Crank angle [CAD].
    eta : float
        Mixing parameter of (2.24).
    m_cyl_kg, T_cyl_K, p_Pa, V_cyl_m3 : ndarray
        Cylinder volume system.
    m1_kg, m2_kg, V1_m3, V2_m3 : ndarray
        Zone masses and volumes.
    T1_K, T2_K : ndarray
        Zone temperatures p V_i/(m_i R); nan where the zone holds less than 1e-9 of the mass.
    mt_kg : ndarray
        Cumulative transferred mass, the integral of (2.24).
    work_J, heat_J, enthalpy_in_J : ndarray
        Cumulative piston work, wall heat (into the gas) and valve enthalpy flow (into the gas).
    mdot_kg_s : ndarray, shape (n_valves, n_theta)
        Per-valve mass flow, positive into the cylinder.
    ivo_cad, ivc_cad : float
        First intake opening, last intake closing.
    n_steps, n_rhs : int
    """

    theta_cad: np.ndarray
    eta: float
    m_cyl_kg: np.ndarray
    T_cyl_K: np.ndarray
    p_Pa: np.ndarray
    V_cyl_m3: np.ndarray
    m1_kg: np.ndarray
    m2_kg: np.ndarray
    V1_m3: np.ndarray
    V2_m3: np.ndarray
    T1_K: np.ndarray
    T2_K: np.ndarray
    mt_kg: np.ndarray
    work_J: np.ndarray
    heat_J: np.ndarray
    enthalpy_in_J: np.ndarray
    mdot_kg_s: np.ndarray
    ivo_cad: float
    ivc_cad: float
    n_steps: int
    n_rhs: int

    def at(self, name: str, theta_cad: float) -> float:
        """Value of the trace ``name`` at a grid angle (valve events are on the grid)."""
        i = int(np.argmin(np.abs(self.theta_cad - theta_cad)))
        if abs(self.theta_cad[i] - theta_cad) > 1e-9:
            raise KeyError(f"{theta_cad} CAD is not on the output grid")
        return float(getattr(self, name)[i])

    @property
    def mixed_zone_onset_cad(self) -> float:
        """First angle after IVO where the mixed zone holds 1 % of the cylinder mass [CAD]."""
        return mixed_zone_onset_cad(self.theta_cad, self.m1_kg, self.m_cyl_kg, self.ivo_cad)

    @property
    def mixing_degree(self) -> float:
        """m_t(IVC) / m_2(IVO), the thesis's mixing degree (section 2.3.1, Fig. 2.6)."""
        return self.at("mt_kg", self.ivc_cad) / self.at("m2_kg", self.ivo_cad)


def simulate_two_zone(model: EngineModel, eta: float, theta_out: np.ndarray | None = None,
                      options: SolverOptions | None = None,
                      case: str = "two_zone", flows: bool = True) -> TwoZoneResult:
    """Simulate the cylinder volume system together with the two-zone model.

    Starts with all gas in the unmixed (residual) zone: m_1 = V_1 = 0.

    Parameters
    ----------
    model : EngineModel
    eta : float
        Mixing parameter eta of (2.24) [-], >= 0.
    theta_out : ndarray, optional
        Output crank angles starting at the initial angle; must contain IVO and IVC
        (the default grid, 1 CAD plus every valve event, does).
    options : SolverOptions, optional
    case : str
        Name used in error messages.
    flows : bool
        Also compute per-valve flow traces (skip for speed).
    """
    if not eta >= 0:
        raise ValueError(f"eta must be non-negative, got {eta}")
    options = options or SolverOptions()
    theta = output_grid(model) if theta_out is None else np.asarray(theta_out, dtype=float)
    if abs(theta[0] - model.initial.theta_cad) > 1e-12:
        raise ValueError("theta_out must start at the initial crank angle")
    m0 = model.initial_mass_kg
    V0 = model.initial_volume_m3
    y0 = np.zeros(N_TWO_ZONE)
    y0[0], y0[1], y0[3], y0[5] = m0, model.initial.T_K, m0, V0
    Y, nsteps, nrhs = integrate(model, y0, theta, float(eta), options, case)
    R = model.gas.R_J_per_kgK
    V = cylinder_volume(theta, model.geometry)
    m, T = Y[:, 0], Y[:, 1]
    p = m * R * T / V
    m1, m2, V1, V2 = Y[:, 2], Y[:, 3], Y[:, 4], Y[:, 5]
    with np.errstate(invalid="ignore", divide="ignore"):
        T1 = np.where(m1 > 1e-9 * m0, p * V1 / (R * m1), np.nan)
        T2 = np.where(m2 > 1e-9 * m0, p * V2 / (R * m2), np.nan)
    mdot = valve_flow_traces(model, theta, m, T)[0] if flows else np.zeros((0, theta.size))
    return TwoZoneResult(theta, float(eta), m, T, p, V, m1, m2, V1, V2, T1, T2, Y[:, 6],
                         Y[:, 7], Y[:, 8], Y[:, 9], mdot, model.ivo_cad, model.ivc_cad,
                         nsteps, nrhs)


def sigma_form_derivatives(model: EngineModel, eta: float, theta_cad: float,
                           y: np.ndarray) -> np.ndarray:
    """X = [dT_1, dT_2, dV_1, dV_2] per CAD from the thesis's Sigma X = Pi, (2.25)-(2.27).

    Pi is assembled from (2.15), (2.16), (2.19), (2.20) with the flows of (2.14), (2.18),
    (2.24) and the heat of (2.17), (2.21), using the sign convention of (2.8) (Q positive into
    the gas).  Requires m_1 > 0 and m_2 > 0 (Sigma regular).  Used to cross-check the
    singularity-free formulation of :func:`simulate_two_zone`.
    """
    P, VAL = model.pack(eta)
    dy = np.zeros(N_TWO_ZONE)
    rhs(float(theta_cad), np.asarray(y, dtype=float), P, VAL, dy)
    R, g = model.gas.R_J_per_kgK, model.gas.gamma
    cv, cp = model.gas.cv_J_per_kgK, model.gas.cp_J_per_kgK
    V = float(cylinder_volume(theta_cad, model.geometry))
    m, T, m1, m2, V1, V2 = y[:6]
    p = m * R * T / V
    T1, T2 = p * V1 / (m1 * R), p * V2 / (m2 * R)
    dm, dT = dy[0], dy[1]
    dVcyl = (float(cylinder_volume(theta_cad + 1e-4, model.geometry))
             - float(cylinder_volume(theta_cad - 1e-4, model.geometry))) / 2e-4
    dp = (dm * R * T + m * R * dT - p * dVcyl) / V
    dm1, dm2 = dy[2], dy[3]
    # enthalpy and heat flows per CAD, rebuilt from the thesis's case structure
    mdot, vel = valve_flow_traces(model, np.array([theta_cad]), np.array([m]), np.array([T]))
    mdot, vel = mdot[:, 0], vel[:, 0]
    s = 1.0 / (6.0 * model.conditions.speed_rpm)
    h_in1 = h_in2 = 0.0
    mt = 0.0
    mout = 0.0
    for v, md, vv in zip(model.valves, mdot, vel, strict=True):
        if md > 0:
            t_up = model.conditions.T_im_K if v.kind == 0 else model.conditions.T_em_K
            if v.kind == 0 or model.ev_inflow_to_mixed:
                h_in1 += md * cp * t_up
            else:
                h_in2 += md * cp * t_up
            if v.kind == 0:
                mt += eta * (g - 1) / g * md * vv**2 / (2 * R * T2)          # (2.24)
        else:
            mout += md
    fl = m2 / (m2 + P[I_M2FLOOR])
    mt *= fl
    H1 = (h_in1 + mt * cp * T2 + mout * (m1 / m) * cp * T1) * s
    H2 = (h_in2 - mt * cp * T2 + mout * (m2 / m) * cp * T2) * s
    h = woschni_coefficient(model.heat.alpha, model.geometry.bore_m, p, T,
                            model.characteristic_velocity_m_s, model.heat.pressure_unit_Pa)
    A = float(wall_area(theta_cad, model.geometry))
    Tw = model.conditions.T_wall_K
    # assignment rule (2.22)/(2.23): h_i A_i = (m_i/m_cyl) h_cyl A_cyl
    Q1 = wall_heat_rate(h, m1 / m * A, T1, Tw) * s                            # (2.17)
    Q2 = wall_heat_rate(h, m2 / m * A, T2, Tw) * s                            # (2.21)
    sigma = np.array([[m1 * cv, 0, p, 0],                                     # (2.26)
                      [0, m2 * cv, 0, p],
                      [m1 * R, 0, -p, 0],
                      [0, m2 * R, 0, -p]])
    pi_vec = np.array([Q1 + H1 - dm1 * cv * T1,                               # (2.15)
                       Q2 + H2 - dm2 * cv * T2,                               # (2.19)
                       dp * V1 - dm1 * R * T1,                                # (2.16)
                       dp * V2 - dm2 * R * T2])                               # (2.20)
    return np.linalg.solve(sigma, pi_vec)
