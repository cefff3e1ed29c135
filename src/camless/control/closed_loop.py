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

The robust repetitive controller (4.27), a
:class:`camless.control.repetitive.RepetitiveController`, runs in its own kernel
:func:`_rc_loop` (chosen by :func:`simulate` from the controller's type) that uses the RC's
structure instead of its ``L + m + n_M``-state realization: a ring buffer of the delay-line
signal ``w = e + Q z^-L w``, the ``2m + 1`` binomial taps of ``Q`` (applied twice: in the delay
loop and on the way to ``M``) and ``M_c`` of :meth:`~RepetitiveController.m_causal_tf` as a
direct-form difference equation.  The loop is the one whose eigenvalues
:func:`camless.control.design.closed_loop_eigenvalues` computes: the RC acts on the inner-loop
plant directly, ``u = C(z) e``, no stabilizer (the inner loop is stable).  The plant's hold
interval, the sensor model and the valid-region checks are shared with :func:`_loop`.

Reference path, :func:`simulate_reference`: the same controller in Python, the plant by
``solve_ivp`` (DOP853, tight tolerances) on each hold interval, so that the ZOH is exact.  For
the RC the controller is its dense state-space realization
:meth:`~camless.control.repetitive.RepetitiveController.matrices` (``x_c' = A x_c + B e``,
``u = C x_c + D e``): an independent second computation of the fast kernel's delay line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from scipy.integrate import solve_ivp

from camless.actuator.nonlinear import VIOLATIONS
from camless.actuator.simulate import _rhs, _rk4_stages, _step_violation
from camless.control.design import Controller
from camless.control.exosystem import Reference
from camless.control.repetitive import RepetitiveController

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

    def checked(self, what: str) -> ClosedLoopResult:
        """This result if the run stayed in the valid region; otherwise ``RuntimeError`` naming
        ``what``, when it left and the violated condition."""
        if self.status != 0:
            dt = self.t[1] - self.t[0] if self.t.size > 1 else 0.0
            raise RuntimeError(f"{what} left the valid region at t = {self.n_valid * dt:.4f} s: "
                               f"{VIOLATIONS[self.status]}")
        return self


@numba.njit(cache=True, error_model="numpy")
def _ring_sum(buf, newest, lag, taps, acc):
    """``acc + sum_j taps[j] w_{k - lag - j}`` of a ring buffer ``buf`` whose entry ``newest``
    holds ``w_k`` (``lag + taps.size - 1 < buf.size``), summed in the order of ``j``."""
    S = buf.size
    i = newest - lag
    if i < 0:
        i += S
    for j in range(taps.size):
        acc += taps[j] * buf[i]
        i -= 1
        if i < 0:
            i += S
    return acc


@numba.njit(cache=True, error_model="numpy")
def _measure(y, noise_k, q_step, q_low, q_high):
    """Sensor: ``y`` plus noise, then clipped to ``[q_low, q_high]`` and quantized (``q_step``
    0: ideal)."""
    ym = y + noise_k
    if q_step > 0.0:
        ym = min(max(ym, q_low), q_high)
        ym = q_low + q_step * math.floor((ym - q_low) / q_step + 0.5)
    return ym


@numba.njit(cache=True, error_model="numpy")
def _sample_error(x, k, r, noise, q_step, q_low, q_high, y_out, ym_out):
    """Control sample ``k``: store the true output ``x[0]`` and the measured one
    (:func:`_measure`), return the tracking error ``r_k - y_measured`` in mm (the controllers'
    unit)."""
    y = x[0]
    ym = _measure(y, noise[k], q_step, q_low, q_high)
    y_out[k] = y
    ym_out[k] = ym
    return (r[k] - ym) * 1e3


@numba.njit(cache=True, error_model="numpy")
def _hold(x, uu, h, n_sub, prm, srange, xold, stage):
    """The plant over one hold interval with ``u = uu`` [m]: ``n_sub`` RK4 steps of the
    actuator's own ``_rhs``, the state range in ``srange`` updated, the valid region checked after
    every step (:func:`camless.actuator.simulate._step_violation`).  Returns the code (0: valid)."""
    for _ in range(n_sub):
        k1, k2, k3, k4 = _rk4_stages(x, uu, uu, uu, h, prm)
        for j in range(5):
            xold[j] = x[j]
            x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            if x[j] < srange[0, j]:
                srange[0, j] = x[j]
            if x[j] > srange[1, j]:
                srange[1, j] = x[j]
        code = _step_violation(x, xold, k1, k2, k3, h, prm, stage)
        if code != 0:
            return code
    return 0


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
    stage = np.empty(5)
    srange[0, :] = x
    srange[1, :] = x
    for k in range(r.size):
        # ---- measurement and tracking error (controller works in mm)
        e = _sample_error(x, k, r, noise, q_step, q_low, q_high, y_out, ym_out)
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
        code = _hold(x, u * 1e-3, h, n_sub, prm, srange, xold, stage)
        if code != 0:
            return code, k + 1
    return 0, r.size


@numba.njit(cache=True, error_model="numpy")
def _rc_loop(prm, x_init, dt, n_sub, r, noise, q_step, q_low, q_high,
             L, q_taps, lag_r, gain, m_num, m_den, y_out, ym_out, u_out, srange):
    """Sampled-data loop of the robust RC (4.27), ``u = C(z) e`` on the plant.

    ``w_k = e_k + sum_j q_j w_{k-(L-m)-j}`` (``Q z^-L`` with the causal binomial taps ``q_j``,
    j = 0..2m), kept in a ring buffer of ``L + m + 1`` values; ``v_k = sum_j q_j
    w_{k-lag_r-j}`` (``Q_c z^-(L - delta)``, ``lag_r = L - delta``); ``u_k = K_r M_c v_k`` with
    ``M_c = sum m_num_i z^-i / sum m_den_i z^-i`` in transposed direct form II.  All in mm.
    """
    mq = (q_taps.size - 1) // 2  # m
    S = L + mq + 1
    buf = np.zeros(S)
    nb = m_num.size
    s_m = np.zeros(nb)  # DF-II-T state of M_c (last entry stays 0)
    x = x_init.copy()
    h = dt / n_sub
    xold = np.empty(5)
    stage = np.empty(5)
    srange[0, :] = x
    srange[1, :] = x
    p = 0  # ring position of w_k
    for k in range(r.size):
        e = _sample_error(x, k, r, noise, q_step, q_low, q_high, y_out, ym_out)
        # ---- delay loop: w_k = e_k + Q z^-L w (lags L-m .. L+m, all in the past)
        buf[p] = _ring_sum(buf, p, L - mq, q_taps, e)
        # ---- v_k = Q_c z^-(L - delta) w (lag_r >= 0: may use w_k itself)
        v = _ring_sum(buf, p, lag_r, q_taps, 0.0)
        # ---- M_c (transposed direct form II, m_den[0] = 1)
        out = m_num[0] * v + s_m[0]
        for j in range(nb - 1):
            s_m[j] = m_num[j + 1] * v - m_den[j + 1] * out + s_m[j + 1]
        u = gain * out
        u_out[k] = u * 1e-3
        p += 1
        if p == S:
            p = 0
        # ---- plant over the hold interval
        code = _hold(x, u * 1e-3, h, n_sub, prm, srange, xold, stage)
        if code != 0:
            return code, k + 1
    return 0, r.size


def _rc_arrays(rc: RepetitiveController):
    """Kernel arguments of :func:`_rc_loop`: ``L``, binomial taps, ``L - delta``, ``K_r`` and
    ``M_c``'s coefficients in powers of ``z^-1``, normalized to ``den[0] = 1``."""
    L, m, d = rc.period_samples, rc.q_order, rc.delta
    if L - m < 1 or d < m or d > L:
        raise ValueError(f"RC kernel needs m < L and m <= delta <= L, got L = {L}, m = {m}, "
                         f"delta = {d}")
    num, den = rc.m_causal_tf()
    n = max(num.size, den.size)
    num = np.concatenate([np.zeros(n - num.size), num])  # equal degree: z^-i coefficients
    den = np.concatenate([np.zeros(n - den.size), den])
    if den[0] == 0.0:
        raise ValueError("RC kernel: M_c is not proper")
    return (int(L), np.ascontiguousarray(rc.q_taps()), int(L - d), float(rc.gain),
            np.ascontiguousarray(num / den[0]), np.ascontiguousarray(den / den[0]))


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


def simulate(model, ctrl: Controller | RepetitiveController, reference: Reference, *, n_sub: int,
             sensor: Sensor | None = None, duration_s: float | None = None,
             x_init=None) -> ClosedLoopResult:
    """Run the sampled-data closed loop on a nonlinear actuator model.

    Parameters
    ----------
    model
        Any object with ``kernel_parameters()`` and ``loop.x_peq`` (a
        :class:`camless.actuator.nonlinear.NonlinearActuator` or a perturbed model sharing
        :func:`camless.actuator.simulate._rhs`).
    ctrl : Controller or RepetitiveController
        An internal-model design (kernel :func:`_loop`) or the robust RC (4.27) (kernel
        :func:`_rc_loop`, ``u = C(z) e`` on the plant, as in
        :func:`camless.control.design.closed_loop_eigenvalues`).
    reference : Reference
        Absolute reference (4.28); the loop tracks ``r - x_peq``.  The RC ignores ``omega_1``:
        its period ``L`` is fixed at design.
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
    if isinstance(ctrl, RepetitiveController):
        status, n_valid = _rc_loop(model.kernel_parameters(), x0, float(ctrl.dt_s), int(n_sub),
                                   r, noise, q_step, q_low, q_high, *_rc_arrays(ctrl),
                                   y, ym, u, sr)
    else:
        status, n_valid = _loop(model.kernel_parameters(), x0, float(ctrl.dt_s), int(n_sub),
                                r, omega, noise, q_step, q_low, q_high,
                                *_controller_arrays(ctrl), y, ym, u, sr)
    return ClosedLoopResult(t=t, r=r, y=y, e=r - y, u=u, y_measured=ym,
                            frequency_hz=omega / (2 * np.pi), status=int(status),
                            n_valid=int(n_valid), state_min=sr[0], state_max=sr[1])


def simulate_reference(model, ctrl: Controller | RepetitiveController, reference: Reference,
                       duration_s: float, *, rtol: float = 1e-11) -> ClosedLoopResult:
    """Reference integrator: the controller in Python as its realization ``(A_c, B_c, C_c, D_c)``
    (``x_c' = A_c x_c + B_c e``, ``u = C_c x_c + D_c e``; frozen per sample for an internal-model
    design, the dense ``L + m + n_M``-state :meth:`RepetitiveController.matrices` for the RC) and
    the plant by ``solve_ivp(DOP853)`` over each hold interval with ``u`` constant (exact ZOH).

    The plant's right-hand side is the same compiled ``_rhs`` (called from Python).
    """
    prm = model.kernel_parameters()
    K = int(round(duration_s / ctrl.dt_s))
    t = np.arange(K) * ctrl.dt_s
    r = reference.deviation(t, model.loop.x_peq)
    omega = reference.omega(t)
    x = np.zeros(5)
    atol = rtol * np.array([1e-3, 0.1, 1e6, 1e-3, 0.1])
    fixed = None
    if isinstance(ctrl, RepetitiveController):
        from scipy.sparse import csr_array

        Ac, Bc, Cc, Dc = ctrl.matrices()
        fixed = csr_array(Ac), Bc, Cc, Dc  # the same realization, stored sparse (speed only)
    xc = np.zeros(ctrl.matrices(omega[0])[0].shape[0] if fixed is None else fixed[0].shape[0])
    y = np.empty(K)
    u = np.empty(K)
    for k in range(K):
        y[k] = x[0]
        e = (r[k] - x[0]) * 1e3
        Ac, Bc, Cc, Dc = fixed if fixed is not None else ctrl.matrices(omega[k])
        uk = float(Cc[0] @ xc + Dc[0, 0] * e)
        u[k] = uk * 1e-3
        xc = Ac @ xc + Bc[:, 0] * e
        if uk == 0.0 and not x.any():
            continue  # at rest with no input (the RC before its delay line fills): stays there
        sol = solve_ivp(lambda _t, z, uu=uk * 1e-3: np.array(_rhs(*z, uu, prm)),
                        (t[k], t[k] + ctrl.dt_s), x, method="DOP853", rtol=rtol, atol=atol)
        x = sol.y[:, -1]
    return ClosedLoopResult(t=t, r=r, y=y, e=r - y, u=u, y_measured=y.copy(),
                            frequency_hz=omega / (2 * np.pi), status=0, n_valid=K,
                            state_min=np.full(5, np.nan), state_max=np.full(5, np.nan))
