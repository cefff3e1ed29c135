"""Single-zone cylinder volume system, thesis eqs. (2.1)-(2.12)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camless.engine._kernels import N_SINGLE_ZONE, valve_flows
from camless.engine.geometry import cylinder_volume
from camless.engine.params import EngineModel
from camless.engine.solver import SolverOptions, integrate, output_grid

__all__ = ["SingleZoneResult", "simulate_single_zone", "valve_flow_traces"]


@dataclass(frozen=True)
class SingleZoneResult:
    """Cylinder traces on a crank-angle grid.

    Attributes
    ----------
    theta_cad : ndarray
        Crank angle [CAD].
    m_kg, T_K, p_Pa, V_m3 : ndarray
        Cylinder mass, temperature, pressure (ideal gas) and volume.
    mdot_kg_s : ndarray, shape (n_valves, n_theta)
        Mass flow through each valve, positive into the cylinder (2.10).
    n_steps, n_rhs : int
        Accepted steps and right-hand-side evaluations.
    """

    theta_cad: np.ndarray
    m_kg: np.ndarray
    T_K: np.ndarray
    p_Pa: np.ndarray
    V_m3: np.ndarray
    mdot_kg_s: np.ndarray
    n_steps: int
    n_rhs: int


def valve_flow_traces(model: EngineModel, theta_cad, m_kg, T_K) -> tuple[np.ndarray, np.ndarray]:
    """Per-valve mass flow (2.10) and velocity (2.11) along a trajectory.

    Returns
    -------
    mdot : ndarray, shape (n_valves, n_theta) [kg/s]
    vel : ndarray, shape (n_valves, n_theta) [m/s]
    """
    P, VAL = model.pack()
    nv = VAL.shape[0]
    mdot = np.zeros((nv, len(theta_cad)))
    vel = np.zeros_like(mdot)
    md = np.zeros(nv)
    vv = np.zeros(nv)
    for j, (th, m, T) in enumerate(zip(theta_cad, m_kg, T_K, strict=True)):
        valve_flows(float(th), float(m), float(T), P, VAL, md, vv)
        mdot[:, j] = md
        vel[:, j] = vv
    return mdot, vel


def simulate_single_zone(model: EngineModel, theta_out: np.ndarray | None = None,
                         options: SolverOptions | None = None,
                         case: str = "single_zone") -> SingleZoneResult:
    """Simulate the cylinder volume system (2.5)-(2.7) with valve flow (2.10)-(2.12) and Woschni
    heat transfer (2.8)-(2.9) from ``model.initial`` to ``model.theta_end_cad``.

    Parameters
    ----------
    model : EngineModel
    theta_out : ndarray, optional
        Output crank angles [CAD], starting at the initial angle (default: 1 CAD grid).
    options : SolverOptions, optional
    case : str
        Name used in error messages.
    """
    options = options or SolverOptions()
    theta = output_grid(model) if theta_out is None else np.asarray(theta_out, dtype=float)
    if abs(theta[0] - model.initial.theta_cad) > 1e-12:
        raise ValueError("theta_out must start at the initial crank angle")
    y0 = np.zeros(N_SINGLE_ZONE)
    y0[0], y0[1] = model.initial_mass_kg, model.initial.T_K
    Y, nsteps, nrhs = integrate(model, y0, theta, 0.0, options, case)
    V = cylinder_volume(theta, model.geometry)
    m, T = Y[:, 0], Y[:, 1]
    mdot, _ = valve_flow_traces(model, theta, m, T)
    return SingleZoneResult(theta, m, T, m * model.gas.R_J_per_kgK * T / V, V, mdot, nsteps, nrhs)
