"""An independent reference engine built with Cantera, standing in for GT-Power (section 2.3.1).

The reference is a Cantera reactor network, not our equations re-run.

What is independent of the single-zone model
--------------------------------------------

* **Gas thermodynamics.**  The cylinder is a :class:`cantera.IdealGasReactor` (Cantera's own
  mass, species and energy equations) whose gas has variable properties -- dry air (N2/O2)
  with the NASA-7 polynomial thermodynamics of ``air.yaml`` (made continuous in h and s at
  1000 K, see :func:`variable_property_gas`; chemistry frozen), so that c_p, gamma and the
  enthalpy of every stream depend on temperature.  Stream enthalpies are carried by Cantera's
  :class:`cantera.MassFlowController`.
* **Valve flow.**  Each valve is an isentropic nozzle of the real (variable-c_p) gas, computed
  from Cantera's thermodynamics (:mod:`camless.engine.nozzle`): from the upstream stagnation
  state (T0, p0, entropy s0, enthalpy h0) the gas expands at constant entropy to the throat
  pressure p_t = max(p_d, p*), and the mass flux is G = rho_t sqrt(2 (h0 - h_t)); the choking
  pressure p* is where the throat velocity equals the throat sound speed (the maximum of G).
  None of the closed-form constant-gamma relations (2.12) are used.  Because Cantera SP solves
  at every right-hand-side evaluation would be slow, the dimensionless flux
  Psi(T0, r) = G sqrt(R T0) / p0 is tabulated once per run (:func:`build_nozzle_table`) and
  interpolated by bicubic splines (choked and unchoked branches tabulated separately,
  the unchoked one as Psi / sqrt(1 - r), which is smooth up to r = 1); worst relative error
  against direct SP evaluation ~2e-7, typical 1e-10.  States outside the table fall back to
  direct evaluation.
* **Integrator.**  CVODES through :class:`cantera.ReactorNet`, with the network's own state
  vector (mass, volume, temperature, mass fractions).
* **Wall heat flux.**  Woschni's correlation (2.9) is written out here
  (:func:`woschni_heat_transfer_coefficient`), not imported from
  :mod:`camless.engine.heat_transfer`, and evaluated on the reactor state.  It is the same
  correlation h = alpha B^-0.2 p[kPa]^0.8 T^-0.55 w^0.8 (Woschni's 3.26 absorbed in alpha,
  as in the thesis), so that the constant-property cross-check compares like with like.

What is shared with the single-zone model
-----------------------------------------

* geometry (:func:`~camless.engine.geometry.cylinder_volume`,
  :func:`~camless.engine.geometry.piston_velocity`, :func:`~camless.engine.geometry.wall_area`,
  tested separately), the valve lift profiles and the flow area of (2.10) (the curtain
  pi D L(theta), capped by the port pi D^2/4 above L/D = 1/4:
  :func:`camless.engine.valves.flow_area`);
* the structure m_dot = C_d A_c x (ideal nozzle flux) of (2.10) with one C_d for all valves,
  and the parameter values: C_d, alpha, the Woschni characteristic velocity
  (``model.characteristic_velocity_m_s``) and pressure unit, the operating point and the
  initial state;
* the pressure-ratio regularization ``model.flow.linear_pressure_ratio``: above r_lin the flux
  is continued linearly to zero at r = 1, Psi(r) = Psi(r_lin) (1 - r) / (1 - r_lin), exactly as
  :func:`camless.engine.valves.flow_function` does.  The true nozzle has dPsi/dr -> -inf as
  r -> 1 (Psi ~ sqrt(2 (1 - r))), which makes the ODE non-Lipschitz at zero pressure
  difference; using the same continuation keeps the reference well-posed and means that with
  ``properties="constant"`` the network solves exactly the single-zone model's physics.

With ``properties="constant"`` the gas is replaced by a single species of constant c_p whose R and
gamma equal ``model.gas``; the nozzle then reduces to the constant-gamma orifice equation (2.12)
(to the table's interpolation error, ~5e-9), which is what the cross-method test compares.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cantera as ct
import numpy as np

from camless.engine.geometry import cylinder_volume, piston_velocity, wall_area
from camless.engine.nozzle import (
    NozzleTable,
    build_nozzle_table,
    isentropic_flux_function,
    psi_eval,
    specific_gas_constant,
)
from camless.engine.params import EngineModel
from camless.engine.solver import output_grid
from camless.engine.valves import INTAKE

__all__ = [
    "CanteraResult",
    "constant_property_gas",
    "simulate_cantera",
    "variable_property_gas",
    "woschni_heat_transfer_coefficient",
]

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


def _continuous_nasa7(species: ct.Species) -> ct.Species:
    """``species`` with its high-temperature NASA-7 constants a6, a7 shifted so that h and s are
    continuous at the mid temperature (c_p is left as fitted).

    The air.yaml fits jump at 1000 K (for the O2/N2 mixture: h by -0.14 J/kg, s by
    +4e-4 J/(kg K)).  Negligible in the cylinder's energy balance, but the nozzle flux depends on
    differences h0 - h_t of nearby states, and the jump would make Psi discontinuous across
    T_t = 1000 K by up to ~1e-4 relative near r = 1; with continuous h and s it is continuous.
    """
    thermo = species.thermo
    if not isinstance(thermo, ct.NasaPoly2):
        return species
    c = np.array(thermo.coeffs, dtype=float)
    t_mid, hi, lo = c[0], c[1:8], c[8:15]

    def h_over_R(a):  # h / R at t_mid
        return t_mid * (a[0] + t_mid * (a[1] / 2 + t_mid * (a[2] / 3 + t_mid * (
            a[3] / 4 + t_mid * a[4] / 5)))) + a[5]

    def s_over_R(a):  # s / R at t_mid and the reference pressure
        return a[0] * math.log(t_mid) + t_mid * (a[1] + t_mid * (a[2] / 2 + t_mid * (
            a[3] / 3 + t_mid * a[4] / 4))) + a[6]

    c[6] += h_over_R(lo) - h_over_R(hi)
    c[7] += s_over_R(lo) - s_over_R(hi)
    out = ct.Species(species.name, species.composition)
    out.thermo = ct.NasaPoly2(thermo.min_temp, thermo.max_temp, thermo.reference_pressure, c)
    return out


def variable_property_gas() -> ct.Solution:
    """Dry air (79 % N2, 21 % O2 by mole) with NASA-7 polynomial thermodynamics.

    The N2 and O2 fits of Cantera's ``air.yaml``, with the high-temperature branch shifted by a
    constant enthalpy and entropy so that h and s are continuous at 1000 K
    (:func:`_continuous_nasa7`; the shift is 0.14 J/kg in h).  Frozen composition, no kinetics.
    """
    base = ct.Solution("air.yaml")
    species = [_continuous_nasa7(base.species(name)) for name in ("N2", "O2")]
    gas = ct.Solution(thermo="ideal-gas", species=species, name="air-N2-O2")
    gas.TPX = 300.0, ct.one_atm, "O2:0.21, N2:0.79"
    return gas


# -- Woschni heat transfer, eq. (2.9) -------------------------------------------------------------


def woschni_heat_transfer_coefficient(alpha: float, bore_m: float, p_Pa: float, T_K: float,
                                      w_m_s: float, p_unit_Pa: float) -> float:
    """Woschni's heat-transfer coefficient, eq. (2.9), evaluated independently [W/(m^2 K)].

    h = alpha B^-0.2 (p / p_unit)^0.8 T^-0.55 w^0.8, with B the bore [m], p the cylinder
    pressure in units of ``p_unit_Pa`` (1000 Pa: Woschni's kPa), T the cylinder temperature [K]
    and w the characteristic gas velocity [m/s].  As in the thesis's (2.9), Woschni's leading
    constant 3.26 is absorbed into the calibrated factor alpha.

    Parameters
    ----------
    alpha : float
        Scale factor alpha of (2.9) [-].
    bore_m : float
        Characteristic length L = bore B [m].
    p_Pa : float
        Cylinder pressure [Pa].
    T_K : float
        Cylinder temperature [K].
    w_m_s : float
        Characteristic velocity omega [m/s] (``model.characteristic_velocity_m_s``).
    p_unit_Pa : float
        Pressure unit of the correlation [Pa].

    Returns
    -------
    float
        Heat-transfer coefficient [W/(m^2 K)].
    """
    p_rel = p_Pa / p_unit_Pa
    return alpha * bore_m ** -0.2 * p_rel ** 0.8 * T_K ** -0.55 * w_m_s ** 0.8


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
                     atol: float = 1e-14, nozzle: NozzleTable | None = None) -> CanteraResult:
    """Run the Cantera reference engine over the model's window.

    Valve flow: m_dot = C_d A_c p0 Psi(T0, r) / sqrt(R T0), A_c = pi D L(theta), with Psi the
    real-gas isentropic nozzle flux (:func:`build_nozzle_table`) of the upstream gas, r the
    downstream-to-upstream pressure ratio (direction from the pressure ordering, positive into
    the cylinder) and the linear end above ``model.flow.linear_pressure_ratio``.  Wall heat
    flux: Woschni (2.9) (:func:`woschni_heat_transfer_coefficient`).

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
    nozzle : NozzleTable, optional
        Prebuilt table of the same gas (to reuse across runs); default: built here over
        :data:`NOZZLE_T_RANGE_K` (about 0.06 s).  An upstream temperature outside the table
        is evaluated directly by Cantera (:func:`isentropic_flux_function`, slow but exact).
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
    if nozzle is None:
        nozzle = build_nozzle_table(gas_cyl)
    elif (nozzle.gas_name != gas_cyl.name
          or not math.isclose(nozzle.R_J_per_kgK, specific_gas_constant(gas_cyl), rel_tol=1e-12)):
        raise ValueError("nozzle table was built for a different gas")
    gas_cyl.TP = model.initial.T_K, model.initial.p_Pa
    gas_im, gas_em, gas_env = make_gas(), make_gas(), make_gas()
    gas_im.TP = cond.T_im_K, cond.p_im_Pa
    gas_em.TP = cond.T_em_K, cond.p_em_Pa
    gas_env.TP = 300.0, ct.one_atm
    R_gas = specific_gas_constant(gas_cyl)  # fixed composition: one R for every stream
    manifolds = {0: (gas_im.P, gas_im.T), 1: (gas_em.P, gas_em.T)}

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
    alpha, bore, p_unit = model.heat.alpha, geom.bore_m, model.heat.pressure_unit_Pa

    def heat_flux(t: float) -> float:
        th = theta_of(t)
        T, p = cyl_phase.T, cyl_phase.P
        h = woschni_heat_transfer_coefficient(alpha, bore, p, T, w_char, p_unit)
        return h * float(wall_area(th, geom)) * (T - cond.T_wall_K) / area_p

    piston.heat_flux = heat_flux
    cd = model.flow.Cd
    r_lin = model.flow.linear_pressure_ratio
    port_limited = model.flow.port_limited
    T_nodes, unchoked, choked = nozzle.T_nodes_K, nozzle.unchoked_coeffs, nozzle.choked_coeffs
    gas_direct = make_gas()  # scratch phase for states outside the table

    def psi(T0: float, r: float) -> float:
        out = psi_eval(T0, r, r_lin, T_nodes, unchoked, choked)
        if math.isnan(out):
            out = isentropic_flux_function(gas_direct, T0, r, r_lin=r_lin)
        return out

    def valve_rate(valve, t: float) -> float:
        """Real-gas nozzle flow of one valve, positive into the cylinder [kg/s]."""
        th = theta_of(t)
        area = float(valve.flow_area(th) if port_limited else valve.curtain_area(th))
        if area <= 0.0:
            return 0.0
        pm, tm = manifolds[valve.kind]
        pc, tc = cyl_phase.P, cyl_phase.T
        if pm >= pc:
            return cd * area * pm * psi(tm, pc / pm) / math.sqrt(R_gas * tm)
        return -cd * area * pc * psi(tc, pm / pc) / math.sqrt(R_gas * tc)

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
