"""Linearization of the inner-loop-stabilized actuator and its first-order GFRF H1.

Thesis section 3.3.1: the shifted, smoothed, stabilized dynamics (3.31)-(3.36) linearized at the
equilibrium give ``A_1``, ``B_0`` and ``C_1`` (printed after (3.38)); the first-order GFRF is
``H_1(jw) = C (jw I - A)^{-1} B``, eq. (3.21)/(3.44).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar

from camless.actuator.equilibrium import Equilibrium, equilibrium
from camless.actuator.params import ActuatorParams, InnerLoop

__all__ = ["STATE_NAMES", "STATE_UNITS", "LinearModel", "frequency_response", "linearize",
           "resonance"]

#: state of (3.34): piston position, piston velocity, cylinder pressure, spool position, velocity
STATE_NAMES = ("x_p", "v_p", "p_c", "x_s", "v_s")
STATE_UNITS = ("m", "m/s", "Pa", "m", "m/s")


@dataclass(frozen=True)
class LinearModel:
    """Continuous-time state-space model ``x' = A x + B u``, ``y = C x + D u``.

    Attributes
    ----------
    A : ndarray, shape (n, n)
    B : ndarray, shape (n, 1)
    C : ndarray, shape (1, n)
    D : ndarray, shape (1, 1)
    state_names, state_units : tuple of str
    input_units, output_units : str
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_names: tuple[str, ...] = STATE_NAMES
    state_units: tuple[str, ...] = STATE_UNITS
    input_units: str = "m"
    output_units: str = "m"

    def scaled(self, state_scale, input_scale: float = 1.0, output_scale: float = 1.0):
        """The same system in scaled coordinates ``x = diag(state_scale) z``.

        ``u = input_scale * v`` and ``y = output_scale * w``; returns the model from v to w.
        Scaling (mm, 0.1 m/s, MPa) keeps the Carleman matrices well conditioned (docs/design.md).
        """
        t = np.asarray(state_scale, dtype=float)
        return LinearModel(
            A=self.A * t[None, :] / t[:, None],
            B=self.B * input_scale / t[:, None],
            C=self.C * t[None, :] / output_scale,
            D=self.D * input_scale / output_scale,
            state_names=self.state_names,
            state_units=tuple(f"{s:g} {u}" for s, u in zip(t, self.state_units, strict=True)),
            input_units=f"{input_scale:g} {self.input_units}",
            output_units=f"{output_scale:g} {self.output_units}",
        )

    @property
    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of A [1/s], sorted by imaginary part."""
        return np.sort_complex(np.linalg.eigvals(self.A))


def linear_coefficients(params: ActuatorParams, loop: InnerLoop,
                        eq: Equilibrium | None = None) -> dict[str, float]:
    """The elements ``a_ij`` of A_1 and B_0 listed after (3.38).

    ``a34`` is the spool-position gain of the smoothed orifice (3.30) at the equilibrium,
    ``beta/V_co * C_d W (sqrt(p_seq/(2 rho)) + sqrt(p_req/(2 rho)))``; the pressure gain of (3.30)
    vanishes there because the flow is proportional to x_s.
    """
    p = params
    eq = equilibrium(p, loop) if eq is None else eq
    k_sv = loop.k_st * p.k_vcm
    return {
        "a21": p.k_p / p.m_p,
        "a22": p.b_p / p.m_p,
        "a23": p.A_c / p.m_p,
        "a32": p.beta * p.A_c / p.V_co,
        "a34": p.beta / p.V_co * p.C_d * p.W
        * (math.sqrt(eq.p_seq / (2 * p.rho)) + math.sqrt(eq.p_req / (2 * p.rho))),
        "a51": k_sv / p.m_s,
        "a54": p.k_s / p.m_s,
        "a55": p.b_s / p.m_s,
    }


def linearize(params: ActuatorParams, loop: InnerLoop) -> LinearModel:
    """A_1, B_0, C_1 of the stabilized actuator (3.31)-(3.36), state (3.34), SI units.

    Notes
    -----
    The thesis prints ``+a_55`` in the last row of A_1; (3.33) has ``-b_s/m_s``, which is what
    is implemented (the printed sign is a typesetting slip: with ``+a_55`` the spool is unstable).
    """
    a = linear_coefficients(params, loop)
    A = np.array([
        [0.0, 1.0, 0.0, 0.0, 0.0],
        [-a["a21"], -a["a22"], a["a23"], 0.0, 0.0],
        [0.0, -a["a32"], 0.0, a["a34"], 0.0],
        [0.0, 0.0, 0.0, 0.0, 1.0],
        [-a["a51"], 0.0, 0.0, -a["a54"], -a["a55"]],
    ])
    B = np.array([[0.0], [0.0], [0.0], [0.0], [a["a51"]]])
    C = np.array([[1.0, 0.0, 0.0, 0.0, 0.0]])
    D = np.zeros((1, 1))
    return LinearModel(A=A, B=B, C=C, D=D)


def frequency_response(model: LinearModel, f_hz) -> np.ndarray:
    """First-order GFRF ``H_1(j 2 pi f) = C (j 2 pi f I - A)^{-1} B + D``, eq. (3.44).

    Parameters
    ----------
    model : LinearModel
    f_hz : array_like
        Frequencies [Hz].

    Returns
    -------
    ndarray of complex, same shape as ``f_hz``
    """
    f = np.asarray(f_hz, dtype=float)
    s = 2j * np.pi * f.ravel()
    n = model.A.shape[0]
    resolvent = s[:, None, None] * np.eye(n)[None] - model.A[None]
    x = np.linalg.solve(resolvent, np.broadcast_to(model.B, (s.size, n, 1)))
    h = (model.C[None] @ x)[:, 0, 0] + model.D[0, 0]
    return h.reshape(f.shape)


def resonance(model: LinearModel, f_lo_hz: float, f_hi_hz: float,
              n_grid: int = 2001) -> tuple[float, float]:
    """Frequency [Hz] and value of the largest ``|H_1|`` in ``[f_lo_hz, f_hi_hz]``.

    A dense grid brackets the peak, then a bounded scalar search refines it to ~1e-9 Hz.
    Returns the grid's edge if the maximum lies on the boundary (no interior resonance).
    """
    grid = np.linspace(f_lo_hz, f_hi_hz, n_grid)
    mag = np.abs(frequency_response(model, grid))
    i = int(np.argmax(mag))
    if i in (0, n_grid - 1):
        return float(grid[i]), float(mag[i])
    res = minimize_scalar(lambda f: -abs(frequency_response(model, f)),
                          bounds=(grid[i - 1], grid[i + 1]), method="bounded",
                          options={"xatol": 1e-10})
    return float(res.x), float(-res.fun)
