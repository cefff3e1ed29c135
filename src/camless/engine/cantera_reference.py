"""An independent reference engine built with Cantera, standing in for GT-Power (section 2.3.1).

The reference is a Cantera reactor network, not our equations re-run:

* the cylinder is an :class:`cantera.IdealGasReactor` (Cantera's own mass, species and energy
  equations, integrated by CVODES) whose gas has variable properties -- air with NASA-polynomial
  thermodynamics (``air.yaml``, chemistry frozen), so that c_p, gamma and the enthalpy of every
  stream depend on temperature;
* the piston is a moving :class:`cantera.Wall` whose velocity is the slider-crank velocity;
* each of the four valves is a pair of :class:`cantera.MassFlowController` objects (one per
  direction) carrying the compressible orifice flow with the *local* gamma and R of the upstream
  gas;
* the wall heat flux is Woschni's correlation evaluated on the reactor state.

With ``properties="constant"`` the gas is replaced by a single species of constant c_p whose R and
gamma equal ``model.gas``; the network then solves the same physics as the single-zone model with
an independent formulation and integrator, which is what the cross-method test compares.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cantera as ct
import numpy as np

from camless.engine.geometry import cylinder_volume, piston_velocity, wall_area
from camless.engine.heat_transfer import woschni_coefficient
from camless.engine.params import EngineModel
from camless.engine.solver import output_grid
from camless.engine.valves import INTAKE, flow_function

__all__ = ["CanteraResult", "constant_property_gas", "simulate_cantera", "variable_property_gas"]

_R_UNIVERSAL = ct.gas_constant / 1000.0  # J/(mol K)


def constant_property_gas(R_J_per_kgK: float, gamma: float) -> ct.Solution:
    """A one-species ideal gas with constant c_p, molar mass 8.314/R and ratio ``gamma``."""
    w_kg_per_kmol = ct.gas_constant / R_J_per_kgK
    cp_molar = gamma / (gamma - 1.0) * _R_UNIVERSAL
    yaml = f"""
elements:
- symbol: Ai
  atomic-weight: {w_kg_per_kmol!r}
phases:
- name: constant-cp-air
  thermo: ideal-gas
  elements: [Ai]
  species: [AIR]
  state: {{T: 300.0, P: 1 atm}}
species:
- name: AIR
  composition: {{Ai: 1}}
  thermo:
    model: constant-cp
    T0: 298.15
    h0: 0.0
    s0: 0.0
    cp0: {cp_molar!r} J/mol/K
"""
    return ct.Solution(yaml=yaml)


def variable_property_gas() -> ct.Solution:
    """Dry air (79 % N2, 21 % O2 by mole) with NASA-7 polynomial thermodynamics."""
    gas = ct.Solution("air.yaml")
    gas.TPX = 300.0, ct.one_atm, "O2:0.21, N2:0.79"
    return gas


@dataclass(frozen=True)
class CanteraResult:
    """Reference traces on a crank-angle grid.

    Attributes
    ----------
    theta_cad : ndarray
        Crank angle [CAD].
    p_Pa, T_K, m_kg, V_m3 : ndarray
        Cylinder pressure, temperature, mass and volume.
    gamma : ndarray
        Local heat-capacity ratio of the cylinder gas.
    properties : str
        ``"variable"`` or ``"constant"``.
    """

    theta_cad: np.ndarray
    p_Pa: np.ndarray
    T_K: np.ndarray
    m_kg: np.ndarray
    V_m3: np.ndarray
    gamma: np.ndarray
    properties: str


def simulate_cantera(model: EngineModel, properties: str = "variable",
                     theta_out: np.ndarray | None = None, rtol: float = 1e-9,
                     atol: float = 1e-14) -> CanteraResult:
    """Run the Cantera reference engine over the model's window.

    Parameters
    ----------
    model : EngineModel
        Geometry, valves, operating point, Cd, alpha and initial state; for
        ``properties="constant"`` also R and gamma.
    properties : {"variable", "constant"}
    theta_out : ndarray, optional
        Output angles starting at the initial angle (default: 1 CAD grid plus valve events).
    rtol, atol : float
        CVODES tolerances.
    """
    if properties not in ("variable", "constant"):
        raise ValueError("properties must be 'variable' or 'constant'")

    def make_gas() -> ct.Solution:
        if properties == "constant":
            return constant_property_gas(model.gas.R_J_per_kgK, model.gas.gamma)
        return variable_property_gas()

    cond, geom = model.conditions, model.geometry
    theta = output_grid(model) if theta_out is None else np.asarray(theta_out, dtype=float)
    th0 = model.initial.theta_cad
    cad_per_s = 6.0 * cond.speed_rpm

    gas_cyl = make_gas()
    gas_cyl.TP = model.initial.T_K, model.initial.p_Pa
    gas_im, gas_em, gas_env = make_gas(), make_gas(), make_gas()
    gas_im.TP = cond.T_im_K, cond.p_im_Pa
    gas_em.TP = cond.T_em_K, cond.p_em_Pa
    gas_env.TP = 300.0, ct.one_atm
    manifolds = {}
    for kind, g in ((0, gas_im), (1, gas_em)):
        manifolds[kind] = (g.P, g.T, ct.gas_constant / g.mean_molecular_weight,
                           g.cp_mass / g.cv_mass)

    cyl = ct.IdealGasReactor(gas_cyl, clone=False, name="cylinder")
    cyl.chemistry_enabled = False
    cyl.volume = float(cylinder_volume(th0, geom))
    res_im = ct.Reservoir(gas_im, clone=False, name="intake_manifold")
    res_em = ct.Reservoir(gas_em, clone=False, name="exhaust_manifold")
    env = ct.Reservoir(gas_env, clone=False, name="crankcase")
    area_p = geom.piston_area_m2
    piston = ct.Wall(cyl, env, A=area_p, name="piston")
    cyl_phase = cyl.phase

    def theta_of(t: float) -> float:
        return th0 + cad_per_s * t

    piston.velocity = lambda t: float(piston_velocity(theta_of(t), geom, cond.speed_rpm))

    w_char = model.characteristic_velocity_m_s

    def heat_flux(t: float) -> float:
        th = theta_of(t)
        T, p = cyl_phase.T, cyl_phase.P
        h = woschni_coefficient(model.heat.alpha, geom.bore_m, p, T, w_char,
                                model.heat.pressure_unit_Pa)
        return h * float(wall_area(th, geom)) * (T - cond.T_wall_K) / area_p

    piston.heat_flux = heat_flux
    cd = model.flow.Cd
    r_lin = model.flow.linear_pressure_ratio

    def valve_rate(valve, t: float) -> float:
        """Orifice flow of one valve, positive into the cylinder [kg/s], local gamma and R."""
        lift = float(valve.lift(theta_of(t)))
        if lift <= 0.0:
            return 0.0
        area = math.pi * valve.diameter_m * lift
        pm, tm, rm, gm = manifolds[valve.kind]
        pc, tc = cyl_phase.P, cyl_phase.T
        if pm >= pc:
            phi = flow_function(pc / pm, gm, r_lin)
            return cd * area * pm * phi / math.sqrt(rm * tm)
        rc = ct.gas_constant / cyl_phase.mean_molecular_weight
        gc = cyl_phase.cp_mass / cyl_phase.cv_mass
        phi = flow_function(pm / pc, gc, r_lin)
        return -cd * area * pc * phi / math.sqrt(rc * tc)

    devices = []
    for valve in model.valves:
        res = res_im if valve.kind == INTAKE else res_em
        inflow = ct.MassFlowController(res, cyl, name=f"{valve.name}_in")
        outflow = ct.MassFlowController(cyl, res, name=f"{valve.name}_out")
        inflow.mass_flow_rate = (lambda t, v=valve: max(valve_rate(v, t), 0.0))
        outflow.mass_flow_rate = (lambda t, v=valve: max(-valve_rate(v, t), 0.0))
        devices += [inflow, outflow]

    net = ct.ReactorNet([cyl])
    net.rtol = rtol
    net.atol = atol
    net.max_time_step = 0.5 / cad_per_s
    n = theta.size
    p = np.empty(n)
    T = np.empty(n)
    m = np.empty(n)
    V = np.empty(n)
    gam = np.empty(n)
    for i, th in enumerate(theta):
        if i > 0:
            net.advance((th - th0) / cad_per_s)
        p[i], T[i], m[i], V[i] = cyl_phase.P, cyl_phase.T, cyl.mass, cyl.volume
        gam[i] = cyl_phase.cp_mass / cyl_phase.cv_mass
    return CanteraResult(theta, p, T, m, V, gam, properties)
