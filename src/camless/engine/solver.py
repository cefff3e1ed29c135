"""Integration front-end: output grid, tolerances, and solver-failure reporting."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from camless.engine._kernels import (
    STATUS_MAX_STEPS,
    STATUS_STEP_UNDERFLOW,
    STATUS_UNPHYSICAL,
    dopri5,
)
from camless.engine.params import EngineModel

__all__ = ["EngineSolverError", "SolverOptions", "integrate", "output_grid"]


class EngineSolverError(RuntimeError):
    """The integration failed; the message names the case and the crank angle."""

    def __init__(self, case: str, theta_cad: float, reason: str):
        self.case = case
        self.theta_cad = theta_cad
        super().__init__(f"engine case {case!r}: {reason} at theta = {theta_cad:.3f} CAD")


@dataclass(frozen=True)
class SolverOptions:
    """Tolerances of the Dormand-Prince integrator.

    Attributes
    ----------
    rtol : float
        Relative tolerance.
    atol_rel : float
        Absolute tolerance of each state as a fraction of its natural scale (initial mass,
        initial temperature, displacement, initial internal energy).
    h_max_cad : float
        Largest step [CAD].
    max_steps : int
        Step budget before the run is declared failed.
    """

    rtol: float = 1e-8
    atol_rel: float = 1e-10
    h_max_cad: float = 5.0
    max_steps: int = 2_000_000

    @classmethod
    def from_config(cls, solver: Mapping[str, Any]) -> SolverOptions:
        """From the ``engine.solver`` config section (``rtol``, ``atol_rel``, ``h_max_cad``)."""
        return cls(rtol=float(solver["rtol"]), atol_rel=float(solver["atol_rel"]),
                   h_max_cad=float(solver["h_max_cad"]))


_REASONS = {
    STATUS_STEP_UNDERFLOW: "step size underflow",
    STATUS_MAX_STEPS: "step budget exhausted",
    STATUS_UNPHYSICAL: "non-positive cylinder mass or temperature",
}


def output_grid(model: EngineModel, step_cad: float = 1.0) -> np.ndarray:
    """Uniform crank-angle grid over the window, plus every valve event [CAD]."""
    th0, th1 = model.initial.theta_cad, model.theta_end_cad
    n = int(round((th1 - th0) / step_cad))
    grid = th0 + step_cad * np.arange(n + 1)
    grid = grid[grid <= th1 + 1e-9]
    events = [v.open_cad for v in model.valves] + [v.close_cad for v in model.valves]
    grid = np.union1d(grid, [e for e in events if th0 < e < th1] + [th1])
    return grid


def integrate(model: EngineModel, y0: np.ndarray, theta_out: np.ndarray, eta: float,
              options: SolverOptions, case: str) -> tuple[np.ndarray, int, int]:
    """Integrate the compiled right-hand side; raise :class:`EngineSolverError` on failure.

    Returns
    -------
    Y : ndarray, shape (len(theta_out), len(y0))
    n_steps, n_rhs : int
    """
    P, VAL = model.pack(eta)
    m0 = model.initial_mass_kg
    scales = np.array([m0, model.initial.T_K, m0, m0, model.geometry.displacement_m3,
                       model.geometry.displacement_m3, m0,
                       m0 * model.gas.cv_J_per_kgK * model.initial.T_K,
                       m0 * model.gas.cv_J_per_kgK * model.initial.T_K,
                       m0 * model.gas.cv_J_per_kgK * model.initial.T_K])[: y0.size]
    atol = options.atol_rel * scales
    theta_out = np.ascontiguousarray(theta_out, dtype=float)
    Y, status, tfail, nsteps, nrhs = dopri5(
        np.ascontiguousarray(y0, dtype=float), theta_out, model.breakpoints_cad(), P, VAL,
        options.rtol, atol, 0.05, options.h_max_cad, options.max_steps)
    if status != 0:
        raise EngineSolverError(case, float(tfail), _REASONS.get(int(status), "failure"))
    return Y, int(nsteps), int(nrhs)
