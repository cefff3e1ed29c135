"""Engine parameters: Table 2.1 plus the config choices the thesis leaves open, and their packing.

:class:`EngineModel` bundles everything one simulation needs; :func:`model_from_config` builds it
from the ``engine:`` config section; :meth:`EngineModel.pack` flattens it for the compiled kernels.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from camless.config import ConfigError
from camless.engine._kernels import (
    I_A,
    I_ALPHA,
    I_BORE,
    I_CD,
    I_DTDTHETA,
    I_ETA,
    I_EVMIX,
    I_GAMMA,
    I_L,
    I_M2FLOOR,
    I_OMEGA,
    I_PEM,
    I_PIM,
    I_PORTCAP,
    I_PUNIT,
    I_R,
    I_RC,
    I_RLIN,
    I_TEM,
    I_TIM,
    I_TWALL,
    I_VD,
    I_WCHAR,
    NP,
    NVAL,
    V_CLOSE,
    V_DIAM,
    V_KIND,
    V_LIFT,
    V_OPEN,
    V_RAMP,
)
from camless.engine.gas import IdealGas
from camless.engine.geometry import EngineGeometry, cylinder_volume
from camless.engine.heat_transfer import WoschniParams
from camless.engine.table import VALVE_NAMES, TableError, load_table_2_1
from camless.engine.valves import EXHAUST, INTAKE, ValveProfile

__all__ = [
    "ConfigError",
    "EngineModel",
    "FlowParams",
    "InitialState",
    "OperatingConditions",
    "model_from_config",
    "VALVE_NAMES",
]


@dataclass(frozen=True)
class OperatingConditions:
    """Operating point (Table 2.1, section 2.3.1).

    Attributes
    ----------
    speed_rpm : float
        Engine speed [rev/min].
    p_im_Pa, T_im_K : float
        Intake manifold pressure [Pa] and temperature [K].
    p_em_Pa, T_em_K : float
        Exhaust manifold pressure [Pa] and temperature [K].
    T_wall_K : float
        Cylinder wall temperature [K].
    """

    speed_rpm: float
    p_im_Pa: float
    T_im_K: float
    p_em_Pa: float
    T_em_K: float
    T_wall_K: float


@dataclass(frozen=True)
class FlowParams:
    """Valve-flow parameters of (2.10)-(2.12).

    Attributes
    ----------
    Cd : float
        Discharge coefficient, the same for all valves (thesis: 0.85 after calibration).
    linear_pressure_ratio : float
        Pressure ratio above which Phi is continued linearly to 0 at r_p = 1.
    port_limited : bool
        Flow area min(curtain pi D L, port pi D^2/4) (:func:`camless.engine.valves.flow_area`,
        the default); ``False`` keeps the curtain of (2.10) at every lift -- the counterfactual
        the lift-profile sensitivity reports beside each verdict.
    """

    Cd: float = 0.85
    linear_pressure_ratio: float = 0.9999
    port_limited: bool = True


@dataclass(frozen=True)
class InitialState:
    """Cylinder state at the start of the simulation (the thesis: "-200 CAD", values not given).

    Attributes
    ----------
    theta_cad : float
        Start angle [CAD].
    p_Pa : float
        Cylinder pressure [Pa].
    T_K : float
        Cylinder temperature [K].
    """

    theta_cad: float = -200.0
    p_Pa: float = 2.0e5
    T_K: float = 1100.0


@dataclass(frozen=True)
class EngineModel:
    """Everything one cylinder / two-zone simulation needs.

    Attributes
    ----------
    geometry : EngineGeometry
    conditions : OperatingConditions
    valves : tuple of ValveProfile
        Any number of intake and exhaust valves (the thesis engine has 2 + 2).
    gas : IdealGas
    heat : WoschniParams
    flow : FlowParams
    initial : InitialState
    theta_end_cad : float
        End of the simulated window [CAD].
    unmixed_mass_floor_rel : float
        Mass scale of the unmixed-zone floor, relative to the initial cylinder mass: the transfer
        (2.24) is multiplied by m2/(m2 + floor) so that the zone empties smoothly.
    ev_inflow_to_mixed : bool
        Route exhaust back-flow into the mixed zone (as printed in (2.15)) instead of the
        unmixed residual zone (default: unmixed).
    """

    geometry: EngineGeometry
    conditions: OperatingConditions
    valves: tuple[ValveProfile, ...]
    gas: IdealGas = field(default_factory=IdealGas)
    heat: WoschniParams = field(default_factory=WoschniParams)
    flow: FlowParams = field(default_factory=FlowParams)
    initial: InitialState = field(default_factory=InitialState)
    theta_end_cad: float = 520.0
    unmixed_mass_floor_rel: float = 1e-6
    ev_inflow_to_mixed: bool = False

    # -- derived quantities -------------------------------------------------------------
    @property
    def mean_piston_speed_m_s(self) -> float:
        """Mean piston speed 2 S N/60 [m/s]."""
        return 2.0 * self.geometry.stroke_m * self.conditions.speed_rpm / 60.0

    @property
    def characteristic_velocity_m_s(self) -> float:
        """Woschni characteristic velocity omega of (2.9) [m/s]."""
        return self.heat.velocity_coefficient * self.mean_piston_speed_m_s

    @property
    def ivo_cad(self) -> float:
        """First intake-valve opening [CAD]."""
        return min(v.open_cad for v in self.valves if v.kind == INTAKE)

    @property
    def ivc_cad(self) -> float:
        """Last intake-valve closing [CAD]."""
        return max(v.close_cad for v in self.valves if v.kind == INTAKE)

    @property
    def evo_cad(self) -> float:
        """First exhaust-valve opening [CAD]."""
        return min(v.open_cad for v in self.valves if v.kind == EXHAUST)

    @property
    def evc_cad(self) -> float:
        """Last exhaust-valve closing [CAD]."""
        return max(v.close_cad for v in self.valves if v.kind == EXHAUST)

    def with_(self, **changes: Any) -> EngineModel:
        """Copy with top-level fields replaced; ``Cd=`` and ``alpha=`` are accepted too."""
        cd = changes.pop("Cd", None)
        alpha = changes.pop("alpha", None)
        model = replace(self, **changes)
        if cd is not None:
            model = replace(model, flow=replace(model.flow, Cd=float(cd)))
        if alpha is not None:
            model = replace(model, heat=replace(model.heat, alpha=float(alpha)))
        return model

    def breakpoints_cad(self) -> np.ndarray:
        """Valve events and ramp ends inside the window, where the lift's 2nd derivative jumps,
        and the angles where the flow area switches between curtain and port (a kink)."""
        pts = []
        for v in self.valves:
            pts += [v.open_cad, v.open_cad + v.ramp_cad, v.close_cad - v.ramp_cad, v.close_cad]
            if self.flow.port_limited:
                pts += list(v.port_limited_cad())
        pts = np.unique(np.asarray(pts, dtype=float))
        return pts[(pts > self.initial.theta_cad) & (pts < self.theta_end_cad)]

    def pack(self, eta: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """Flat float arrays for the compiled kernels: (scalar params P, valve table VAL)."""
        g, c = self.geometry, self.conditions
        P = np.zeros(NP)
        P[I_DTDTHETA] = 1.0 / (6.0 * c.speed_rpm)
        P[I_OMEGA] = c.speed_rpm * 2.0 * math.pi / 60.0
        P[I_A] = g.crank_radius_m
        P[I_L] = g.conrod_m
        P[I_VD] = g.displacement_m3
        P[I_RC] = g.compression_ratio
        P[I_BORE] = g.bore_m
        P[I_R] = self.gas.R_J_per_kgK
        P[I_GAMMA] = self.gas.gamma
        P[I_CD] = self.flow.Cd
        P[I_ALPHA] = self.heat.alpha
        P[I_WCHAR] = self.characteristic_velocity_m_s
        P[I_PUNIT] = self.heat.pressure_unit_Pa
        P[I_TWALL] = c.T_wall_K
        P[I_PIM] = c.p_im_Pa
        P[I_TIM] = c.T_im_K
        P[I_PEM] = c.p_em_Pa
        P[I_TEM] = c.T_em_K
        P[I_ETA] = eta
        P[I_M2FLOOR] = self.unmixed_mass_floor_rel * self.initial_mass_kg
        P[I_RLIN] = self.flow.linear_pressure_ratio
        P[I_EVMIX] = 1.0 if self.ev_inflow_to_mixed else 0.0
        P[I_PORTCAP] = 1.0 if self.flow.port_limited else 0.0
        VAL = np.zeros((len(self.valves), NVAL))
        for k, v in enumerate(self.valves):
            VAL[k, V_OPEN], VAL[k, V_CLOSE] = v.open_cad, v.close_cad
            VAL[k, V_LIFT], VAL[k, V_RAMP] = v.max_lift_m, v.ramp_cad
            VAL[k, V_DIAM], VAL[k, V_KIND] = v.diameter_m, float(v.kind)
        return P, VAL

    @property
    def initial_volume_m3(self) -> float:
        """Cylinder volume at the initial angle [m^3]."""
        return float(cylinder_volume(self.initial.theta_cad, self.geometry))

    @property
    def initial_mass_kg(self) -> float:
        """Initial cylinder mass p V/(R T) [kg]."""
        return (self.initial.p_Pa * self.initial_volume_m3
                / (self.gas.R_J_per_kgK * self.initial.T_K))




# ----------------------------------------------------------------------------- config
def model_from_config(eng: Mapping[str, Any], root: str | os.PathLike = ".") -> EngineModel:
    """Build an :class:`EngineModel` from the ``engine:`` config section.

    Geometry comes from Table 2.1 (``engine.table``); speed, manifold conditions, gas,
    heat-transfer, flow, initial-state and valve settings from the section itself (see the
    comments in ``config.yaml`` for each value's source or reason).  The parameter dataclasses
    validate themselves; :func:`camless.engine.checks.check_engine_config` performs the
    cross-field checks of the whole section.
    """
    try:
        table = load_table_2_1(Path(root) / eng["table"])
    except TableError as exc:
        raise ConfigError(f"key 'engine.table': {exc}") from exc
    geom = EngineGeometry(table["B"], table["l"], table["V_d"], table["r_c"])
    man = eng["manifold"]
    cond = OperatingConditions(
        speed_rpm=float(eng["speed_rpm"]), p_im_Pa=float(man["p_im_Pa"]),
        T_im_K=float(man["T_im_K"]), p_em_Pa=float(man["p_em_Pa"]), T_em_K=float(man["T_em_K"]),
        T_wall_K=float(man["T_wall_K"]))
    valves = []
    for name in VALVE_NAMES:
        v = eng["valves"][name]
        try:
            valves.append(ValveProfile(
                name=name, kind=INTAKE if name.startswith("intake") else EXHAUST,
                open_cad=float(v["open_cad"]), close_cad=float(v["close_cad"]),
                max_lift_m=float(v["max_lift_mm"]) * 1e-3, ramp_cad=float(v["ramp_cad"]),
                diameter_m=float(v["diameter_mm"]) * 1e-3))
        except ValueError as exc:
            raise ConfigError(f"key 'engine.valves.{name}': {exc}") from exc
    gas = IdealGas(float(eng["gas"]["R_J_per_kgK"]), float(eng["gas"]["gamma"]))
    w = eng["woschni"]
    heat = WoschniParams(alpha=float(w["alpha"]),
                         velocity_coefficient=float(w["velocity_coefficient"]),
                         pressure_unit_Pa=float(w["pressure_unit_Pa"]))
    flow = FlowParams(Cd=float(eng["flow"]["Cd"]),
                      linear_pressure_ratio=float(eng["flow"]["linear_pressure_ratio"]))
    ini = eng["initial"]
    init = InitialState(theta_cad=float(ini["theta_cad"]), p_Pa=float(ini["p_Pa"]),
                        T_K=float(ini["T_K"]))
    tz = eng["twozone"]
    return EngineModel(
        geometry=geom, conditions=cond, valves=tuple(valves), gas=gas, heat=heat, flow=flow,
        initial=init, theta_end_cad=float(eng["theta_end_cad"]),
        unmixed_mass_floor_rel=float(tz["unmixed_mass_floor_rel"]),
        ev_inflow_to_mixed=str(tz["ev_inflow_zone"]) == "mixed",
    )
