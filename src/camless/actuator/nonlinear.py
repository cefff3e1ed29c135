"""Nonlinear physical model of the inner-loop-stabilized actuator, thesis (3.23)-(3.36).

The state is the deviation from the equilibrium of section 3.3.1 ("Variable shift"),
``x = [x_p - x_peq, v_p, p_c - p_ceq, x_s, v_s]`` (3.34), the input the reference deviation
``u = r - x_peq`` (3.35) and the output the piston deviation ``y = x_p - x_peq`` (3.36).  With
``i = k_st (r - x_p)`` the physical dynamics (3.23)-(3.25) become (3.31)-(3.33) exactly; the only
approximation is the orifice:

- ``orifice="tanh"``: the smooth orifice (3.30), whose Taylor series defines the Volterra model;
- ``orifice="sharp"``: the original, non-smooth orifice (3.26), for simulation only.

All quantities are SI.  The valid region is ``p_r < p_c < p_s`` (both orifice pressure drops
positive, so the square roots exist) and ``x_p >= 0`` (piston not below its seat);
:meth:`NonlinearActuator.check_state` raises :class:`ValidRegionError` outside it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from camless.actuator.equilibrium import Equilibrium, OperatingPointError, equilibrium
from camless.actuator.linear import linear_coefficients
from camless.actuator.params import ActuatorParams, InnerLoop, load_table_3_1

__all__ = [
    "ORIFICES",
    "VIOLATIONS",
    "NonlinearActuator",
    "ValidRegionError",
    "state_violation",
]

#: orifice models: smooth (3.30) and original non-smooth (3.26)
ORIFICES = ("tanh", "sharp")

#: codes returned by :func:`state_violation` and by the simulators, with their meaning
VIOLATIONS = {
    0: "valid",
    1: "cylinder pressure reached the supply pressure p_s",
    2: "cylinder pressure reached the return pressure p_r",
    3: "piston below its seat (x_p < 0)",
    4: "state not finite",
    5: "periodic steady state not reached within the time limit",
}


class ValidRegionError(OperatingPointError):
    """A state (or a trajectory) left the actuator's valid region."""


@dataclass(frozen=True)
class NonlinearActuator:
    """The stabilized actuator (3.31)-(3.33) with orifice (3.30) or (3.26).

    Parameters
    ----------
    params : ActuatorParams
        Table 3.1.
    loop : InnerLoop
        Inner-loop gain ``k_st`` [A/m] and equilibrium ``x_peq`` [m].
    k_tanh : float
        Sharpness ``k`` of the tanh switch in (3.30) [1/m]; used only by ``orifice="tanh"``
        but always required, so that the same object describes the Volterra model.
    orifice : {"tanh", "sharp"}
        Orifice model, see module docstring.

    Raises
    ------
    OperatingPointError
        If ``x_peq`` puts ``p_ceq`` outside ``(p_r, p_s)`` (from :func:`equilibrium`).
    ValueError
        If ``k_tanh`` is not positive and finite or ``orifice`` is unknown.
    """

    params: ActuatorParams
    loop: InnerLoop
    k_tanh: float
    orifice: str = "tanh"
    eq: Equilibrium = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not (math.isfinite(self.k_tanh) and self.k_tanh > 0):
            raise ValueError(f"tanh sharpness k must be positive and finite, "
                             f"got {self.k_tanh!r} 1/m")
        if self.orifice not in ORIFICES:
            raise ValueError(f"orifice must be one of {ORIFICES}, got {self.orifice!r}")
        object.__setattr__(self, "eq", equilibrium(self.params, self.loop))

    @classmethod
    def from_table(cls, table, k_st_A_per_m: float, x_peq_mm: float, k_tanh_per_m: float,
                   orifice: str = "tanh") -> NonlinearActuator:
        """Build from a Table 3.1 CSV and config-style values (k_st [A/m], x_peq [mm], k [1/m])."""
        return cls(load_table_3_1(table), InnerLoop(k_st=float(k_st_A_per_m),
                                                    x_peq=float(x_peq_mm) * 1e-3),
                   float(k_tanh_per_m), orifice)

    def with_orifice(self, orifice: str) -> NonlinearActuator:
        """The same actuator with another orifice model."""
        return NonlinearActuator(self.params, self.loop, self.k_tanh, orifice)

    # ------------------------------------------------------------------ coefficients
    @property
    def coefficients(self) -> dict[str, float]:
        """``a_ij`` of (3.37)'s A_1 and B_0 (foundation :func:`linear_coefficients`) plus
        ``c_q = beta / V_co`` [Pa/m^3] and ``cdw = C_d W sqrt(2/rho)`` [m^2 sqrt(m^3/kg)]."""
        a = dict(linear_coefficients(self.params, self.loop, self.eq))
        p = self.params
        a["c_q"] = p.beta / p.V_co
        a["cdw"] = p.C_d * p.W * math.sqrt(2.0 / p.rho)
        return a

    def kernel_parameters(self) -> np.ndarray:
        """Packed float64 vector for the compiled simulator, shape (N_KERNEL_PARAMETERS,).

        Laid out by the ``P_*`` index constants of :mod:`camless.actuator.simulate`; the
        perturbation slots (friction, leakage) are zero: this is the analytic plant.
        """
        from camless.actuator import simulate as sim  # the layout lives beside the kernel

        a = self.coefficients
        prm = np.zeros(sim.N_KERNEL_PARAMETERS)
        prm[sim.P_A21], prm[sim.P_A22], prm[sim.P_A23] = a["a21"], a["a22"], a["a23"]
        prm[sim.P_A32], prm[sim.P_CQ], prm[sim.P_CDW] = a["a32"], a["c_q"], a["cdw"]
        prm[sim.P_PSEQ], prm[sim.P_PREQ] = self.eq.p_seq, self.eq.p_req
        prm[sim.P_KTANH] = self.k_tanh
        prm[sim.P_A51], prm[sim.P_A54], prm[sim.P_A55] = a["a51"], a["a54"], a["a55"]
        prm[sim.P_XPEQ] = self.loop.x_peq
        prm[sim.P_INV_RHO] = 1.0 / self.params.rho
        prm[sim.P_SHARP] = 0.0 if self.orifice == "tanh" else 1.0
        return prm

    # ------------------------------------------------------------------ orifice
    def flow(self, x_s, p_c_bar) -> np.ndarray:
        """Orifice flow rate ``q_c`` [m^3/s], (3.30) or (3.26) in shifted pressure.

        Parameters
        ----------
        x_s : array_like
            Spool position [m].
        p_c_bar : array_like
            Cylinder pressure deviation ``p_c - p_ceq`` [Pa]; must satisfy
            ``-p_req < p_c_bar < p_seq`` (else the result is NaN).
        """
        return self.flow_and_gradient(x_s, p_c_bar)[0]

    def flow_and_gradient(self, x_s, p_c_bar):
        """``q_c`` and its partial derivatives ``dq/dx_s`` [m^2/s], ``dq/dp_c`` [m^3/(s Pa)].

        For the sharp orifice (3.26) the derivative at ``x_s = 0`` is the one-sided value of
        the ``x_s >= 0`` branch (both branches have the same ``dq/dp = 0`` there).
        """
        xs = np.asarray(x_s, dtype=float)
        pb = np.asarray(p_c_bar, dtype=float)
        a = self.coefficients
        cdw = a["cdw"]
        with np.errstate(invalid="ignore"):
            gs = np.sqrt(self.eq.p_seq - pb)
            gr = np.sqrt(self.eq.p_req + pb)
        if self.orifice == "tanh":
            t = np.tanh(self.k_tanh * xs)
            wp, wm = 0.5 * (1 + t), 0.5 * (1 - t)
            g = gs * wp + gr * wm
            q = cdw * xs * g
            dq_dx = cdw * (g + xs * (gs - gr) * 0.5 * self.k_tanh * (1 - t * t))
            dq_dp = cdw * xs * (-0.5 * wp / gs + 0.5 * wm / gr)
        else:
            pos = xs >= 0
            g = np.where(pos, gs, gr)
            q = cdw * xs * g
            dq_dx = cdw * g
            dq_dp = cdw * xs * np.where(pos, -0.5 / gs, 0.5 / gr)
        return q, dq_dx, dq_dp

    # ------------------------------------------------------------------ dynamics
    def vector_field(self, x, u) -> np.ndarray:
        """Right-hand side of (3.31)-(3.33), ``dx/dt = f(x, u)``.

        Parameters
        ----------
        x : array_like, shape (..., 5)
            Shifted state (3.34) [m, m/s, Pa, m, m/s].
        u : array_like, shape (...)
            Reference deviation (3.35) [m].

        Returns
        -------
        ndarray, shape (..., 5)
        """
        x = np.asarray(x, dtype=float)
        u = np.asarray(u, dtype=float)
        a = self.coefficients
        q = self.flow(x[..., 3], x[..., 2])
        return np.stack([
            x[..., 1],
            -a["a21"] * x[..., 0] - a["a22"] * x[..., 1] + a["a23"] * x[..., 2],
            a["c_q"] * q - a["a32"] * x[..., 1],
            x[..., 4],
            -a["a51"] * x[..., 0] - a["a54"] * x[..., 3] - a["a55"] * x[..., 4] + a["a51"] * u,
        ], axis=-1)

    def jacobian(self, x) -> np.ndarray:
        """Analytic Jacobian ``df/dx`` of :meth:`vector_field`, shape (..., 5, 5)."""
        x = np.asarray(x, dtype=float)
        a = self.coefficients
        _, dq_dx, dq_dp = self.flow_and_gradient(x[..., 3], x[..., 2])
        J = np.zeros(x.shape[:-1] + (5, 5))
        J[..., 0, 1] = 1.0
        J[..., 1, 0] = -a["a21"]
        J[..., 1, 1] = -a["a22"]
        J[..., 1, 2] = a["a23"]
        J[..., 2, 1] = -a["a32"]
        J[..., 2, 2] = a["c_q"] * dq_dp
        J[..., 2, 3] = a["c_q"] * dq_dx
        J[..., 3, 4] = 1.0
        J[..., 4, 0] = -a["a51"]
        J[..., 4, 3] = -a["a54"]
        J[..., 4, 4] = -a["a55"]
        return J

    def input_vector(self) -> np.ndarray:
        """``df/du`` (the column B_0 of (3.37)), shape (5,) [1/s^2]."""
        return np.array([0.0, 0.0, 0.0, 0.0, self.coefficients["a51"]])

    # ------------------------------------------------------------------ validity
    def check_state(self, x) -> None:
        """Raise :class:`ValidRegionError` if any state in ``x`` (shape (..., 5)) is invalid."""
        codes = state_violation(x, self.eq.p_seq, self.eq.p_req, self.loop.x_peq)
        bad = np.flatnonzero(np.ravel(codes))
        if bad.size:
            code = int(np.ravel(codes)[bad[0]])
            raise ValidRegionError(
                f"{bad.size} state(s) outside the actuator's valid region; first: "
                f"{VIOLATIONS[code]} (p_s = {self.params.p_s / 1e6:.4g} MPa, "
                f"p_r = {self.params.p_r / 1e6:.4g} MPa, x_peq = {self.loop.x_peq * 1e3:.4g} mm)")


def state_violation(x, p_seq: float, p_req: float, x_peq: float) -> np.ndarray:
    """Violation code (see :data:`VIOLATIONS`) of each shifted state ``x`` (shape (..., 5)).

    ``p_c_bar >= p_seq`` means p_c reached p_s (code 1), ``p_c_bar <= -p_req`` that it reached
    p_r (code 2), ``x_p_bar < -x_peq`` that the piston is below its seat (code 3).
    """
    x = np.asarray(x, dtype=float)
    codes = np.zeros(x.shape[:-1], dtype=np.int8)
    codes[x[..., 0] < -x_peq] = 3
    codes[x[..., 2] <= -p_req] = 2
    codes[x[..., 2] >= p_seq] = 1
    codes[~np.all(np.isfinite(x), axis=-1)] = 4
    return codes
