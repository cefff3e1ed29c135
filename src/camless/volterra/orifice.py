"""The orifice flow over the actuator's working range, thesis Fig. 3.8 (data, no plotting).

The flow of the smooth orifice (3.30) and of the original (3.26) on a grid of spool position and
absolute cylinder pressure, and the working range the steady-state sine sweep covers at each
input amplitude: the range grows with the amplitude, where the flow grows ever more slowly
("spool valve efficiency decreases as the working range increases", sec. 3.3.2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator

__all__ = ["OrificeMap", "WorkingRanges", "orifice_map", "working_ranges"]


@dataclass(frozen=True)
class OrificeMap:
    """Flow of (3.30) and (3.26) on a grid.

    Attributes
    ----------
    x_s : ndarray, shape (X,)
        Spool positions [m].
    p_c : ndarray, shape (P,)
        Absolute cylinder pressures [Pa], strictly between p_r and p_s.
    q_tanh, q_sharp : ndarray, shape (X, P)
        Flow [m^3/s].
    p_ceq : float
        Equilibrium pressure [Pa].
    """

    x_s: np.ndarray
    p_c: np.ndarray
    q_tanh: np.ndarray
    q_sharp: np.ndarray
    p_ceq: float


def orifice_map(model: NonlinearActuator, x_s_max_m: float = 1.5e-3, n_x: int = 241,
                n_p: int = 201) -> OrificeMap:
    """Orifice flow (3.30) (the model's k) and (3.26) for ``|x_s| <= x_s_max_m`` and
    ``p_r < p_c < p_s`` (``n_p`` points including the excluded ends)."""
    xs = np.linspace(-x_s_max_m, x_s_max_m, n_x)
    pc = np.linspace(model.params.p_r, model.params.p_s, n_p)[1:-1]
    X, P = np.meshgrid(xs, pc - model.eq.p_ceq, indexing="ij")
    return OrificeMap(x_s=xs, p_c=pc, q_tanh=model.with_orifice("tanh").flow(X, P),
                      q_sharp=model.with_orifice("sharp").flow(X, P), p_ceq=model.eq.p_ceq)


@dataclass(frozen=True)
class WorkingRanges:
    """Spool and pressure range the simulated steady states cover, per amplitude.

    Attributes
    ----------
    amplitude : ndarray, shape (K',)
        Amplitudes with at least one valid tone [m].
    ranges : ndarray, shape (K', 4)
        ``(x_s min, x_s max, p_c min, p_c max)`` over the valid tones [m, m, Pa, Pa], pressures
        absolute.
    """

    amplitude: np.ndarray
    ranges: np.ndarray


def working_ranges(amplitude, valid, state_min, state_max, p_ceq: float) -> WorkingRanges:
    """Working ranges from the sweeps' per-tone state extremes.

    Parameters
    ----------
    amplitude : ndarray, shape (K,)
    valid : ndarray of bool, shape (K, F)
    state_min, state_max : ndarray, shape (K, F, 5)
        Extremes of the shifted state (3.34) over the last period (SI).
    p_ceq : float
        Equilibrium pressure [Pa], added to the pressure deviations.
    """
    amp = np.asarray(amplitude, dtype=float)
    valid = np.asarray(valid, bool)
    lo, hi = np.asarray(state_min), np.asarray(state_max)
    keep = valid.any(axis=1)
    rows = [(lo[k, valid[k], 3].min(), hi[k, valid[k], 3].max(),
             p_ceq + lo[k, valid[k], 2].min(), p_ceq + hi[k, valid[k], 2].max())
            for k in np.flatnonzero(keep)]
    return WorkingRanges(amplitude=amp[keep], ranges=np.array(rows).reshape(-1, 4))
