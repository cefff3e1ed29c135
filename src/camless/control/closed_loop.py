"""Sampled-data closed loop: the controller at ``dt`` (10 kHz, zero-order hold) on the continuous
nonlinear actuator (3.31)-(3.33).

Fast path, :func:`simulate`: one numba-compiled loop.  Per control sample ``k``: measure
``y = x_p - x_peq`` (optionally with sensor noise and ADC quantization, the "experiment"), form
``e = r - y``, compute ``u`` from the controller states (:mod:`camless.control.design`), update the
internal model with the rotation blocks at ``k omega_1(t_k)`` (exact ZOH, (4.33)) and the observer,
then integrate the plant over ``[t_k, t_k + dt]`` with ``u`` held, by ``n_sub`` classical RK4
steps of the plant's own compiled right-hand side
:func:`camless.actuator.simulate._rhs` with ``prm = model.kernel_parameters()`` -- not a copy of
the plant equations, so that a perturbed model's parameters reach the same code.  Each step checks
the valid region (:data:`camless.actuator.nonlinear.VIOLATIONS`); a run that leaves it stops with
the code, never silently continued.

Reference path, :func:`simulate_reference`: the same controller in Python, the plant by
``solve_ivp`` (DOP853, tight tolerances) on each hold interval, so that the ZOH is exact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from scipy.integrate import solve_ivp

from camless.actuator.simulate import _rhs, _rk4_stages, _violation
from camless.control.design import Controller
from camless.control.exosystem import Reference

__all__ = ["ClosedLoopResult", "Sensor", "simulate", "simulate_reference"]


@dataclass(frozen=True)
class Sensor:
    """Measurement of ``y`` at each control sample: additive Gaussian noise and uniform ADC
    quantization (``bits`` over ``[low_m, high_m]`` of the deviation ``y``), clipped to the range.

    ``noise_std_m = 0`` and ``bits = 0`` give the ideal sensor of the simulation plant.
    """

    noise_std_m: float = 0.0
    bits: int = 0
    low_m: float = -1.0
    high_m: float = 1.0
    seed: int = 0

    @property
    def step_m(self) -> float:
        return 0.0 if self.bits == 0 else (self.high_m - self.low_m) / (2**self.bits - 1)


@dataclass(frozen=True)
class ClosedLoopResult:
    """Samples of one closed-loop run at the control rate.

    Attributes
    ----------
    t : ndarray, shape (K,)
        Sample times [s].
    r, y, e, u : ndarray, shape (K,)
        Reference deviation ``r - x_peq``, plant output ``x_p - x_peq`` (true, not measured),
        tracking error ``r - y`` (true) and control input ``u`` [m].
    y_measured : ndarray, shape (K,)
        What the controller saw [m].
    frequency_hz : ndarray, shape (K,)
        ``omega_1(t_k) / (2 pi)``.
    status : int
        :data:`camless.actuator.nonlinear.VIOLATIONS` code (0: the run stayed valid).
    n_valid : int
        Samples computed before a violation (all of them if ``status == 0``).
    state_min, state_max : ndarray, shape (5,)
        Range of the plant state (SI).
    """

    t: np.ndarray
    r: np.ndarray
    y: np.ndarray
    e: np.ndarray
    u: np.ndarray
    y_measured: np.ndarray
    frequency_hz: np.ndarray
    status: int
    n_valid: int
    state_min: np.ndarray
    state_max: np.ndarray


@numba.njit(cache=True, error_model="numpy")
def _loop(prm, x_init, dt, n_sub, r, omega, noise, q_step, q_low, q_high,
          Phi, Gam, Cp, Lo, rot_k, has_int, dc_gain, wgrid, Kx, Kim,
          y_out, ym_out, u_out, srange):
    n = Phi.shape[0]
    m = Kim.shape[1]
    x = x_init.copy()
    xh = np.zeros(n)
    xh_new = np.zeros(n)
    xim = np.zeros(m)
    kx = np.empty(n)
    kim = np.empty(m)
    G = wgrid.size
    h = dt / n_sub
    xold = np.empty(5)
    for j in range(5):
        srange[0, j] = x[j]
        srange[1, j] = x[j]
    for k in range(r.size):
        # ---- measurement and tracking error (controller works in mm)
        y = x[0]
        ym = y + noise[k]
        if q_step > 0.0:
            ym = min(max(ym, q_low), q_high)
            ym = q_low + q_step * math.floor((ym - q_low) / q_step + 0.5)
        y_out[k] = y
        ym_out[k] = ym
        e = (r[k] - ym) * 1e3
        w = omega[k]
        # ---- scheduled gains (linear interpolation, clamped)
        if G == 1:
            for j in range(n):
                kx[j] = Kx[0, j]
            for j in range(m):
                kim[j] = Kim[0, j]
        else:
            ww = min(max(w, wgrid[0]), wgrid[G - 1])
            i = 0
            while i < G - 2 and wgrid[i + 1] < ww:
                i += 1
            t = (ww - wgrid[i]) / (wgrid[i + 1] - wgrid[i])
            for j in range(n):
                kx[j] = (1.0 - t) * Kx[i, j] + t * Kx[i + 1, j]
            for j in range(m):
                kim[j] = (1.0 - t) * Kim[i, j] + t * Kim[i + 1, j]
        u = 0.0
        for j in range(n):
            u -= kx[j] * xh[j]
        for j in range(m):
            u -= kim[j] * xim[j]
        u_out[k] = u * 1e-3
        # ---- internal model: integrator + rotation blocks at k w (exact ZOH), (4.26)/(4.33)
        j0 = 0
        if has_int:
            xim[0] += dc_gain * dt * e
            j0 = 1
        for b in range(rot_k.size):
            wk = rot_k[b] * w
            c = math.cos(wk * dt)
            s = math.sin(wk * dt)
            a0 = xim[j0]
            a1 = xim[j0 + 1]
            xim[j0] = c * a0 + s * a1 + (1.0 - c) * e
            xim[j0 + 1] = -s * a0 + c * a1 + s * e
            j0 += 2
        # ---- observer driven by -e (unity feedback)
        yh = 0.0
        for j in range(n):
            yh += Cp[j] * xh[j]
        for i2 in range(n):
            acc = Gam[i2] * u + Lo[i2] * (-e - yh)
            for j in range(n):
                acc += Phi[i2, j] * xh[j]
            xh_new[i2] = acc
        for j in range(n):
            xh[j] = xh_new[j]
        # ---- plant over the hold interval: n_sub RK4 steps of the actuator's own rhs
        uu = u * 1e-3
        for _ in range(n_sub):
            k1, k2, k3, k4 = _rk4_stages(x, uu, uu, uu, h, prm)
            for j in range(5):
                xold[j] = x[j]
                x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
                if x[j] < srange[0, j]:
                    srange[0, j] = x[j]
                if x[j] > srange[1, j]:
                    srange[1, j] = x[j]
            code = _violation(x, prm)
            if code != 0:
                return code, k + 1
    return 0, r.size


def _controller_arrays(ctrl: Controller):
    im = ctrl.internal_model
    return (np.ascontiguousarray(ctrl.Phi), np.ascontiguousarray(ctrl.Gamma[:, 0]),
            np.ascontiguousarray(ctrl.C[0]), np.ascontiguousarray(ctrl.L),
            np.array(im.rotations, dtype=np.float64), bool(im.has_integrator),
            float(im.dc_gain_per_s),
            np.ascontiguousarray(ctrl.omega_grid, dtype=np.float64),
            np.ascontiguousarray(ctrl.K_x), np.ascontiguousarray(ctrl.K_im))


def _sensor_arrays(sensor: Sensor | None, K: int):
    if sensor is None:
        return np.zeros(K), 0.0, 0.0, 0.0
    rng = np.random.default_rng(sensor.seed)
    noise = rng.normal(0.0, sensor.noise_std_m, K) if sensor.noise_std_m > 0 else np.zeros(K)
    return noise, sensor.step_m, sensor.low_m, sensor.high_m


def simulate(model, ctrl: Controller, reference: Reference, *, n_sub: int,
             sensor: Sensor | None = None, duration_s: float | None = None,
             x_init=None) -> ClosedLoopResult:
    """Run the sampled-data closed loop on a nonlinear actuator model.

    Parameters
    ----------
    model
        Any object with ``kernel_parameters()`` and ``loop.x_peq`` (a
        :class:`camless.actuator.nonlinear.NonlinearActuator` or a perturbed model sharing
        :func:`camless.actuator.simulate._rhs`).
    ctrl : Controller
    reference : Reference
        Absolute reference (4.28); the loop tracks ``r - x_peq``.
    n_sub : int
        RK4 steps per control sample (plant rate = n_sub / dt).
    sensor : Sensor, optional
        Measurement chain of the "experiment" (default: ideal).
    duration_s : float, optional
        Overrides ``reference.duration_s``.
    x_init : array_like, shape (5,), optional
        Initial plant state (shifted, SI); default the equilibrium (zeros), e.g. a perturbed
        plant's rest state.
    """
    if n_sub < 1:
        raise ValueError(f"n_sub must be >= 1, got {n_sub}")
    T = reference.duration_s if duration_s is None else duration_s
    K = int(round(T / ctrl.dt_s))
    t = np.arange(K) * ctrl.dt_s
    r = reference.deviation(t, model.loop.x_peq)
    omega = reference.omega(t)
    noise, q_step, q_low, q_high = _sensor_arrays(sensor, K)
    y = np.full(K, np.nan)
    ym = np.full(K, np.nan)
    u = np.full(K, np.nan)
    sr = np.zeros((2, 5))
    x0 = np.zeros(5) if x_init is None else np.asarray(x_init, dtype=float).copy()
    status, n_valid = _loop(model.kernel_parameters(), x0, float(ctrl.dt_s), int(n_sub),
                            r, omega, noise, q_step, q_low, q_high, *_controller_arrays(ctrl),
                            y, ym, u, sr)
    return ClosedLoopResult(t=t, r=r, y=y, e=r - y, u=u, y_measured=ym,
                            frequency_hz=omega / (2 * np.pi), status=int(status),
                            n_valid=int(n_valid), state_min=sr[0], state_max=sr[1])


def simulate_reference(model, ctrl: Controller, reference: Reference, duration_s: float, *,
                       rtol: float = 1e-11) -> ClosedLoopResult:
    """Reference integrator: the controller in Python (frozen realization per sample) and the plant
    by ``solve_ivp(DOP853)`` over each hold interval with ``u`` constant (exact ZOH).

    The plant's right-hand side is the same compiled ``_rhs`` (called from Python).
    """
    prm = model.kernel_parameters()
    K = int(round(duration_s / ctrl.dt_s))
    t = np.arange(K) * ctrl.dt_s
    r = reference.deviation(t, model.loop.x_peq)
    omega = reference.omega(t)
    x = np.zeros(5)
    atol = rtol * np.array([1e-3, 0.1, 1e6, 1e-3, 0.1])
    nim = ctrl.internal_model.n_states
    xc = np.zeros(nim + ctrl.Phi.shape[0])
    y = np.empty(K)
    u = np.empty(K)
    for k in range(K):
        y[k] = x[0]
        e = (r[k] - x[0]) * 1e3
        Ac, Bc, Cc, _ = ctrl.matrices(omega[k])
        uk = float(Cc[0] @ xc)
        u[k] = uk * 1e-3
        xc = Ac @ xc + Bc[:, 0] * e
        sol = solve_ivp(lambda _t, z, uu=uk * 1e-3: np.array(_rhs(*z, uu, prm)),
                        (t[k], t[k] + ctrl.dt_s), x, method="DOP853", rtol=rtol, atol=atol)
        x = sol.y[:, -1]
    return ClosedLoopResult(t=t, r=r, y=y, e=r - y, u=u, y_measured=y.copy(),
                            frequency_hz=omega / (2 * np.pi), status=0, n_valid=K,
                            state_min=np.full(5, np.nan), state_max=np.full(5, np.nan))
