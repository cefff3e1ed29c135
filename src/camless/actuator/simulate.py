"""Steady-state sine-sweep simulation of the nonlinear actuator (3.31)-(3.33).

Fast path, :func:`sine_sweep`: every (frequency, amplitude) tone is integrated at once by a
numba-compiled fixed-step classical Runge-Kutta (RK4) loop, parallel over tones.  Each tone uses an
integer number ``M`` of steps per input period (``M = ceil(min_rate_hz / f)``), starts from the
*linear* periodic steady state (so only the nonlinear part of the transient has to decay) and is
integrated period by period until two successive periods of the output agree:

    max_i |y_p(t_i) - y_{p-1}(t_i)| <= steady_tol * max_i |y_p(t_i)|.

The harmonics are the one-sided DFT of the last period, ``Y_m = 2/M sum_i y_i e^{-j 2 pi m i/M}``
(convention of (3.10): ``Y_0`` is twice the mean).  The actuator is not stiff in its valid region
(fastest eigenvalue ~6.3e3 1/s, a lightly damped hydraulic mode near 1 kHz), so RK4 at >= 20 kHz
is stable and accurate; each step checks the valid region and a tone that leaves it is stopped and
reported with a code of :data:`~camless.actuator.nonlinear.VIOLATIONS`, never silently continued.
With the non-smooth orifice (3.26) the kink at ``x_s = 0`` lowers RK4's local order at each
crossing: against LSODA at rtol 1e-11, 20 kHz leaves Y1 up to 7e-6 off, 80 kHz ~1e-7; use a
higher ``min_rate_hz`` for it.

Reference path, :func:`sine_tone_reference`: the same period-by-period procedure with
``scipy.integrate.solve_ivp(method="LSODA")`` and the analytic Jacobian at tight tolerance.

Records, :func:`sine_records`: the same kernel on a data-acquisition clock (RK4 sub-steps per
sample), returning the sampled piston position after a transient, for the measurement stand-in
of :mod:`camless.actuator.experiment`.

Kernel API (stable; the closed-loop simulations of chapter 4 call it from their own kernels):
``_rhs(x0, x1, x2, x3, x4, u, prm)`` is a numba function returning the 5-tuple ``dx/dt`` of the
shifted state (3.34) for the reference deviation ``u`` (3.35); ``prm`` is a float64 vector of
length :data:`N_KERNEL_PARAMETERS` indexed by the ``P_*`` constants below, obtained from
``NonlinearActuator.kernel_parameters()`` (analytic plant) or
``PerturbedActuator.kernel_parameters()`` (the stand-in: friction, leakage, parameter error).
``_violation(x, prm)`` returns the valid-region code of a state (see ``VIOLATIONS``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from scipy.integrate import solve_ivp

from camless.actuator.linear import linearize
from camless.actuator.nonlinear import VIOLATIONS, NonlinearActuator, state_violation

__all__ = ["N_KERNEL_PARAMETERS", "SweepResult", "SweepSettings", "ToneRecords",
           "linear_initial_state", "linear_state_per_tone", "sine_records", "sine_sweep",
           "sine_tone_reference"]


@dataclass(frozen=True)
class SweepSettings:
    """Settings of the steady-state sine sweep.

    Attributes
    ----------
    min_rate_hz : float
        Lowest integration (and sampling) rate [Hz]; steps per period ``M = ceil(rate / f)``.
        Default 20 kHz: 20 steps per period of the ~1 kHz hydraulic mode (|h lambda| ~ 0.31).
    n_harmonics : int
        Highest harmonic extracted by the DFT (Fig. 3.1 shows 0..5).
    steady_tol : float
        Relative agreement of successive output periods that defines the periodic steady state.
    min_periods : int
        Smallest number of periods integrated (>= 2, so that two periods can be compared).
    max_time_s : float
        Longest simulated time per tone [s]; a tone not steady by then gets code 5.
    """

    min_rate_hz: float = 20_000.0
    n_harmonics: int = 5
    steady_tol: float = 1e-9
    min_periods: int = 3
    max_time_s: float = 30.0

    def __post_init__(self) -> None:
        if not self.min_rate_hz > 0 or not self.steady_tol > 0 or not self.max_time_s > 0:
            raise ValueError("min_rate_hz, steady_tol and max_time_s must be positive")
        if self.min_periods < 2 or self.n_harmonics < 1:
            raise ValueError("min_periods must be >= 2 and n_harmonics >= 1")

    def steps_per_period(self, f_hz) -> np.ndarray:
        """``M = max(ceil(min_rate_hz / f), 8)`` for each frequency."""
        f = np.asarray(f_hz, dtype=float)
        return np.maximum(np.ceil(self.min_rate_hz / f - 1e-9), 8).astype(np.int64)


@dataclass(frozen=True)
class SweepResult:
    """Steady-state harmonics of a sine sweep.

    Attributes
    ----------
    f_hz : ndarray, shape (F,)
    amplitude : ndarray, shape (K,)
        Input amplitudes [m] of ``u = A sin(2 pi f t)``.
    Y : ndarray of complex, shape (K, F, H + 1)
        Output harmonics m = 0..H [m]; NaN for tones with ``status != 0``.
    status : ndarray of int8, shape (K, F)
        Code of :data:`~camless.actuator.nonlinear.VIOLATIONS` (0 = valid steady state).
    periods : ndarray of int, shape (K, F)
        Periods integrated.
    steady_error : ndarray, shape (K, F)
        Relative difference of the last two periods.
    steps_per_period : ndarray of int, shape (F,)
    state_min, state_max : ndarray, shape (K, F, 5)
        Range of the shifted state over the last period (SI), e.g. the spool/pressure working
        range of Fig. 3.8.
    orifice : str
    """

    f_hz: np.ndarray
    amplitude: np.ndarray
    Y: np.ndarray
    status: np.ndarray
    periods: np.ndarray
    steady_error: np.ndarray
    steps_per_period: np.ndarray
    state_min: np.ndarray
    state_max: np.ndarray
    orifice: str

    @property
    def valid(self) -> np.ndarray:
        return self.status == 0

    def problems(self) -> list[str]:
        """One line per tone that did not reach a valid periodic steady state."""
        out = []
        for k, i in zip(*np.nonzero(self.status), strict=True):
            out.append(f"A = {self.amplitude[k] * 1e3:.4g} mm, f = {self.f_hz[i]:.4g} Hz: "
                       f"{VIOLATIONS[int(self.status[k, i])]} (after {self.periods[k, i]} periods)")
        return out


# --------------------------------------------------------------------------- compiled kernel
# Layout of the packed parameter vector ``prm`` read by :func:`_rhs` and :func:`_violation`,
# filled by :meth:`camless.actuator.nonlinear.NonlinearActuator.kernel_parameters` (the analytic
# plant: every perturbation slot zero) or by
# :meth:`camless.actuator.experiment.PerturbedActuator.kernel_parameters` (the measurement
# stand-in).  These names are a stable API: closed-loop kernels elsewhere index ``prm`` by them.
P_A21 = 0          #: k_p / m_p [1/s^2]
P_A22 = 1          #: b_p / m_p [1/s]
P_A23 = 2          #: A_c / m_p [m^2/kg]
P_A32 = 3          #: beta A_c / V_co [Pa/m]
P_CQ = 4           #: beta / V_co [Pa/m^3]
P_CDW = 5          #: C_d W sqrt(2 / rho) [m^2 sqrt(m^3/kg)]
P_PSEQ = 6         #: p_s - p_ceq [Pa]
P_PREQ = 7         #: p_ceq - p_r [Pa]
P_KTANH = 8        #: tanh sharpness k of (3.30) [1/m]
P_A51 = 9          #: k_vcm k_st / m_s [1/s^2]
P_A54 = 10         #: k_s / m_s [1/s^2]
P_A55 = 11         #: b_s / m_s [1/s]
P_XPEQ = 12        #: x_peq [m] (seat check x_p >= 0)
P_INV_RHO = 13     #: 1 / rho [m^3/kg]
P_SHARP = 14       #: 0.0: smooth orifice (3.30); 1.0: sharp orifice (3.26)
# perturbation terms of the measurement stand-in (all 0.0 for the analytic plant)
P_FC_P = 15        #: piston Coulomb friction F_c / m_p [m/s^2]
P_VS_P = 16        #: piston friction smoothing velocity v_c [m/s] (tanh(v / v_c))
P_BV_P = 17        #: extra piston viscous friction b / m_p [1/s]
P_FC_S = 18        #: spool Coulomb friction F_c / m_s [m/s^2]
P_VS_S = 19        #: spool friction smoothing velocity [m/s]
P_BV_S = 20        #: extra spool viscous friction b / m_s [1/s]
P_LEAK = 21        #: internal leakage conductance C_l across the piston [m^3/(s Pa)]
N_KERNEL_PARAMETERS = 22


@numba.njit(cache=True, error_model="numpy", inline="always")
def _rhs(x0, x1, x2, x3, x4, u, prm):
    """Right-hand side of (3.31)-(3.33) plus the stand-in's losses, compiled.

    ``x0..x4`` is the shifted state (3.34) [m, m/s, Pa, m, m/s], ``u`` the reference deviation
    (3.35) [m], ``prm`` the vector laid out by the ``P_*`` constants of this module.  Returns the
    5-tuple ``dx/dt``.  With every perturbation slot zero the terms are skipped, so the analytic
    plant is computed exactly as without them.  The losses:

    - piston and spool friction ``F = F_c tanh(v / v_c) + b v`` (Coulomb smoothed by tanh over the
      velocity scale ``v_c``, plus viscous), subtracted from the accelerations;
    - internal leakage ``q_l = C_l (p_c - p_r)`` out of the control volume, subtracted from the
      orifice flow in (3.32).
    """
    a21, a22, a23, a32, c_q, cdw = (prm[P_A21], prm[P_A22], prm[P_A23], prm[P_A32], prm[P_CQ],
                                    prm[P_CDW])
    p_seq, p_req, k = prm[P_PSEQ], prm[P_PREQ], prm[P_KTANH]
    a51, a54, a55 = prm[P_A51], prm[P_A54], prm[P_A55]
    gs = math.sqrt(p_seq - x2)
    gr = math.sqrt(p_req + x2)
    if prm[P_SHARP] == 0.0:
        t = math.tanh(k * x3)
        q = cdw * x3 * (gs * 0.5 * (1.0 + t) + gr * 0.5 * (1.0 - t))
    elif x3 >= 0.0:
        q = cdw * x3 * gs
    else:
        q = cdw * x3 * gr
    if prm[P_LEAK] != 0.0:
        q -= prm[P_LEAK] * (p_req + x2)
    dv_p = -a21 * x0 - a22 * x1 + a23 * x2
    if prm[P_FC_P] != 0.0:
        dv_p -= prm[P_FC_P] * math.tanh(x1 / prm[P_VS_P])
    if prm[P_BV_P] != 0.0:
        dv_p -= prm[P_BV_P] * x1
    dv_s = -a51 * x0 - a54 * x3 - a55 * x4 + a51 * u
    if prm[P_FC_S] != 0.0:
        dv_s -= prm[P_FC_S] * math.tanh(x4 / prm[P_VS_S])
    if prm[P_BV_S] != 0.0:
        dv_s -= prm[P_BV_S] * x4
    return (x1,
            dv_p,
            c_q * q - a32 * x1,
            x4,
            dv_s)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _rk4_stages(x, u0, uh, u1, h, prm):
    """The four stages of one classical RK4 step of :func:`_rhs` from state ``x`` (length 5)
    with inputs ``u0``, ``uh``, ``u1`` at the step's start, middle and end.

    The step itself is ``x += h/6 (k1 + 2 k2 + 2 k3 + k4)``; the callers (sine sweep, records,
    the control strand's closed loop) apply it and use the stages to name a violation.
    """
    k1 = _rhs(x[0], x[1], x[2], x[3], x[4], u0, prm)
    k2 = _rhs(x[0] + 0.5 * h * k1[0], x[1] + 0.5 * h * k1[1], x[2] + 0.5 * h * k1[2],
              x[3] + 0.5 * h * k1[3], x[4] + 0.5 * h * k1[4], uh, prm)
    k3 = _rhs(x[0] + 0.5 * h * k2[0], x[1] + 0.5 * h * k2[1], x[2] + 0.5 * h * k2[2],
              x[3] + 0.5 * h * k2[3], x[4] + 0.5 * h * k2[4], uh, prm)
    k4 = _rhs(x[0] + h * k3[0], x[1] + h * k3[1], x[2] + h * k3[2],
              x[3] + h * k3[3], x[4] + h * k3[4], u1, prm)
    return k1, k2, k3, k4


@numba.njit(cache=True, error_model="numpy")
def _violation(x, prm):
    for j in range(5):
        if not math.isfinite(x[j]):
            return 4
    if x[2] >= prm[P_PSEQ]:
        return 1
    if x[2] <= -prm[P_PREQ]:
        return 2
    if x[0] < -prm[P_XPEQ]:
        return 3
    return 0


@numba.njit(cache=True, error_model="numpy")
def _step_violation(x, xold, k1, k2, k3, h, prm, stage):
    """Code of :data:`~camless.actuator.nonlinear.VIOLATIONS` after the RK4 step ``xold -> x``.

    A non-finite state (4) usually means that one of the step's stages left the valid region
    (the square root of a negative pressure drop): the first stage that did is named instead.
    ``stage`` is a work array of length 5.
    """
    code = _violation(x, prm)
    if code == 4:
        for c, kk in ((0.5, k1), (0.5, k2), (1.0, k3)):
            for j in range(5):
                stage[j] = xold[j] + c * h * kk[j]
            sc = _violation(stage, prm)
            if sc != 0:
                return sc
    return code


@numba.njit(cache=True, error_model="numpy")
def _tone(f, amp, x_init, M, prm, tol, min_periods, max_periods, n_harm, Y, srange):
    h = 1.0 / (f * M)
    dphi = 2.0 * math.pi / M
    x = x_init.copy()
    buf = np.empty(M)
    prev = np.empty(M)
    lo = np.empty(5)
    hi = np.empty(5)
    xold = np.empty(5)
    stage = np.empty(5)
    err = np.inf
    status = 5
    p = 0
    for p in range(max_periods):
        for j in range(5):
            lo[j] = x[j]
            hi[j] = x[j]
        for i in range(M):
            buf[i] = x[0]
            u0 = amp * math.sin(dphi * i)
            uh = amp * math.sin(dphi * (i + 0.5))
            u1 = amp * math.sin(dphi * (i + 1))
            k1, k2, k3, k4 = _rk4_stages(x, u0, uh, u1, h, prm)
            for j in range(5):
                xold[j] = x[j]
                x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
                if x[j] < lo[j]:
                    lo[j] = x[j]
                if x[j] > hi[j]:
                    hi[j] = x[j]
            code = _step_violation(x, xold, k1, k2, k3, h, prm, stage)
            if code != 0:
                return code, p + 1, err
        if p >= 1:
            num = 0.0
            den = 0.0
            for i in range(M):
                d = abs(buf[i] - prev[i])
                if d > num:
                    num = d
                if abs(buf[i]) > den:
                    den = abs(buf[i])
            err = num / den if den > 0 else num
            if err <= tol and p + 1 >= min_periods:
                status = 0
                break
        for i in range(M):
            prev[i] = buf[i]
    for m in range(n_harm + 1):
        re = 0.0
        im = 0.0
        for i in range(M):
            re += buf[i] * math.cos(dphi * m * i)
            im -= buf[i] * math.sin(dphi * m * i)
        Y[m] = complex(2.0 * re / M, 2.0 * im / M)
    for j in range(5):
        srange[0, j] = lo[j]
        srange[1, j] = hi[j]
    return status, p + 1, err


@numba.njit(cache=True, parallel=True, error_model="numpy")
def _sweep(freqs, amps, x_init, M, prm, tol, min_periods, max_time, n_harm):
    T = freqs.size
    Y = np.full((T, n_harm + 1), np.nan + 0j)
    status = np.zeros(T, dtype=np.int8)
    periods = np.zeros(T, dtype=np.int64)
    errs = np.zeros(T)
    sr = np.full((T, 2, 5), np.nan)
    for t in numba.prange(T):
        max_periods = max(min_periods, int(math.ceil(max_time * freqs[t])))
        s, p, e = _tone(freqs[t], amps[t], x_init[t], M[t], prm, tol, min_periods, max_periods,
                        n_harm, Y[t], sr[t])
        status[t] = s
        periods[t] = p
        errs[t] = e
    return Y, status, periods, errs, sr


@numba.njit(cache=True, error_model="numpy")
def _record_one(f, amp, x_init, h, substeps, n_settle, y_out, prm):
    """RK4 on the sampling clock: ``substeps`` steps of ``h`` per sample; after ``n_settle``
    samples the shifted piston position is stored at every sample in ``y_out``."""
    x = x_init.copy()
    xold = np.empty(5)
    stage = np.empty(5)
    w = 2.0 * math.pi * f
    n_rec = y_out.size
    step = 0
    for i in range(n_settle + n_rec):
        if i >= n_settle:
            y_out[i - n_settle] = x[0]
        for _ in range(substeps):
            t0 = step * h
            u0 = amp * math.sin(w * t0)
            uh = amp * math.sin(w * (t0 + 0.5 * h))
            u1 = amp * math.sin(w * (t0 + h))
            k1, k2, k3, k4 = _rk4_stages(x, u0, uh, u1, h, prm)
            for j in range(5):
                xold[j] = x[j]
                x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            step += 1
            code = _step_violation(x, xold, k1, k2, k3, h, prm, stage)
            if code != 0:
                for j in range(n_rec):
                    y_out[j] = np.nan
                return code
    return 0


@numba.njit(cache=True, parallel=True, error_model="numpy")
def _records(freqs, amps, x_init, h, substeps, n_settle, offsets, prm):
    T = freqs.size
    y = np.empty(offsets[-1])
    status = np.zeros(T, dtype=np.int8)
    for t in numba.prange(T):
        status[t] = _record_one(freqs[t], amps[t], x_init[t], h, substeps, n_settle[t],
                                y[offsets[t]:offsets[t + 1]], prm)
    return y, status


# --------------------------------------------------------------------------- public API
def linear_initial_state(model: NonlinearActuator, f_hz, amplitude) -> np.ndarray:
    """State at t = 0 of the linear periodic response to ``A sin(2 pi f t)``, shape (K, F, 5).

    ``x(0) = A Im((j w I - A_1)^-1 B_0)`` with the foundation's linearization.
    """
    X1 = _linear_response(model, np.atleast_1d(np.asarray(f_hz, dtype=float)))
    amp = np.atleast_1d(np.asarray(amplitude, dtype=float))
    return amp[:, None, None] * X1[None, :, :].imag


def linear_state_per_tone(model, f: np.ndarray, amp: np.ndarray) -> np.ndarray:
    """Like :func:`linear_initial_state` for paired (f, A) tones, shape (T, 5)."""
    return amp[:, None] * _linear_response(model, f).imag


def _linear_response(model, f: np.ndarray) -> np.ndarray:
    """``(j w I - A_1)^-1 B_0`` of the foundation's linearization at each ``f`` [Hz], (F, 5)."""
    lin = linearize(model.params, model.loop)
    s = 2j * np.pi * f
    X1 = np.linalg.solve(s[:, None, None] * np.eye(5) - lin.A,
                         np.broadcast_to(lin.B, (f.size, 5, 1)))
    return X1[:, :, 0]


def sine_sweep(model: NonlinearActuator, f_hz, amplitude,
               settings: SweepSettings | None = None) -> SweepResult:
    """Periodic steady-state harmonics of ``u = A sin(2 pi f t)`` for all (A, f) pairs.

    Parameters
    ----------
    model : NonlinearActuator
        Either orifice.
    f_hz : array_like, shape (F,)
        Input frequencies [Hz], positive.
    amplitude : array_like, shape (K,)
        Input amplitudes [m], positive.
    settings : SweepSettings, optional

    Returns
    -------
    SweepResult
        Tones that leave the valid region or do not become periodic are flagged in ``status``
        (and listed by :meth:`SweepResult.problems`) with NaN harmonics.
    """
    st = SweepSettings() if settings is None else settings
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    amp = np.atleast_1d(np.asarray(amplitude, dtype=float))
    if np.any(f <= 0) or np.any(amp <= 0) or not np.all(np.isfinite(f)):
        raise ValueError("frequencies and amplitudes must be positive and finite")
    M = st.steps_per_period(f)
    x0 = linear_initial_state(model, f, amp)
    K, F = amp.size, f.size
    ff = np.broadcast_to(f, (K, F)).ravel()
    aa = np.broadcast_to(amp[:, None], (K, F)).ravel()
    MM = np.broadcast_to(M, (K, F)).ravel()
    xx = x0.reshape(K * F, 5)
    # balance the static split of prange: interleave tones by cost (simulated steps)
    cost = MM * np.maximum(st.min_periods, 1.0 * ff)
    order = np.argsort(cost, kind="stable")
    order = np.concatenate([order[0::2], order[1::2]])
    Y, status, periods, errs, sr = _sweep(
        np.ascontiguousarray(ff[order]), np.ascontiguousarray(aa[order]),
        np.ascontiguousarray(xx[order]), np.ascontiguousarray(MM[order]),
        model.kernel_parameters(), float(st.steady_tol), int(st.min_periods),
        float(st.max_time_s), int(st.n_harmonics))
    inv = np.empty_like(order)
    inv[order] = np.arange(order.size)
    Y, status, periods, errs, sr = Y[inv], status[inv], periods[inv], errs[inv], sr[inv]
    Y[status != 0] = np.nan
    return SweepResult(
        f_hz=f, amplitude=amp, Y=Y.reshape(K, F, -1), status=status.reshape(K, F),
        periods=periods.reshape(K, F), steady_error=errs.reshape(K, F), steps_per_period=M,
        state_min=sr[:, 0].reshape(K, F, 5), state_max=sr[:, 1].reshape(K, F, 5),
        orifice=model.orifice)


class _LeftValidRegion(Exception):
    def __init__(self, code: int):
        super().__init__(code)
        self.code = code


def sine_tone_reference(model: NonlinearActuator, f_hz: float, amplitude: float,
                        settings: SweepSettings | None = None, *, rtol: float = 1e-11,
                        atol_scale=(1e-3, 0.1, 1e6, 1e-3, 0.1)):
    """One tone by ``solve_ivp(method="LSODA")`` with the analytic Jacobian (reference path).

    Same procedure as :func:`sine_sweep` (linear initial state, period-by-period steady-state
    test, DFT on the same ``M`` samples per period); ``atol = rtol * atol_scale`` per state.

    Returns
    -------
    Y : ndarray of complex, shape (H + 1,)
        Harmonics [m] (NaN if not valid).
    status : int
        Code of :data:`~camless.actuator.nonlinear.VIOLATIONS`.
    periods : int
    """
    st = SweepSettings() if settings is None else settings
    f = float(f_hz)
    M = int(st.steps_per_period(f))
    T = 1.0 / f
    w = 2 * np.pi * f
    x = linear_initial_state(model, f, amplitude)[0, 0]
    atol = rtol * np.asarray(atol_scale)
    max_periods = max(st.min_periods, math.ceil(st.max_time_s * f))
    prev = None
    y = None
    def rhs(t, z):
        code = int(state_violation(z, model.eq.p_seq, model.eq.p_req, model.loop.x_peq))
        if code:
            raise _LeftValidRegion(code)
        return model.vector_field(z, amplitude * np.sin(w * t))

    for p in range(max_periods):
        t0 = p * T
        t_eval = t0 + T * np.arange(M + 1) / M
        t_eval[-1] = t0 + T
        try:
            sol = solve_ivp(rhs, (t0, t0 + T), x, method="LSODA",
                            jac=lambda t, z: model.jacobian(z), t_eval=t_eval, rtol=rtol,
                            atol=atol)
        except _LeftValidRegion as exc:
            return np.full(st.n_harmonics + 1, np.nan + 0j), exc.code, p + 1
        if not sol.success:
            return np.full(st.n_harmonics + 1, np.nan + 0j), 4, p + 1
        codes = state_violation(sol.y.T, model.eq.p_seq, model.eq.p_req, model.loop.x_peq)
        if np.any(codes):
            return np.full(st.n_harmonics + 1, np.nan + 0j), int(codes[codes != 0][0]), p + 1
        y = sol.y[0, :M]
        x = sol.y[:, -1]
        if prev is not None and p + 1 >= st.min_periods:
            if np.max(np.abs(y - prev)) <= st.steady_tol * np.max(np.abs(y)):
                break
        prev = y
    else:
        return np.full(st.n_harmonics + 1, np.nan + 0j), 5, max_periods
    Y = 2.0 / M * np.fft.fft(y)[: st.n_harmonics + 1]
    return Y, 0, p + 1


@dataclass(frozen=True)
class ToneRecords:
    """Sampled piston response to single tones, as a data-acquisition system records it.

    Attributes
    ----------
    f_hz, amplitude : ndarray, shape (T,)
        Tone frequency [Hz] and amplitude [m] of ``u = A sin(2 pi f t)``.
    sample_rate_hz : float
    t0_s : ndarray, shape (T,)
        Time of each record's first sample since the tone started [s] (after the transient).
    y : list of ndarray
        Shifted piston position ``x_p - x_peq`` [m] at ``t0 + i / sample_rate``; NaN if invalid.
    status : ndarray of int8, shape (T,)
        Code of :data:`~camless.actuator.nonlinear.VIOLATIONS` (0 = stayed in the valid region).
    """

    f_hz: np.ndarray
    amplitude: np.ndarray
    sample_rate_hz: float
    t0_s: np.ndarray
    y: list
    status: np.ndarray

    def u(self, i: int) -> np.ndarray:
        """Sampled input of tone ``i`` at the record's sample times [m]."""
        t = self.t0_s[i] + np.arange(self.y[i].size) / self.sample_rate_hz
        return self.amplitude[i] * np.sin(2 * np.pi * self.f_hz[i] * t)


def sine_records(model, f_hz, amplitude, *, sample_rate_hz: float, substeps: int,
                 settle_s, n_samples, x_init=None) -> ToneRecords:
    """Integrate single tones on the sampling clock and record the piston position.

    Fixed-step RK4 with ``h = 1 / (sample_rate_hz * substeps)`` from ``t = 0``, parallel over
    tones, with the same kernel :func:`_rhs` and valid-region checks as :func:`sine_sweep`.
    Unlike the sweep there is no period-by-period steady-state test here: the record simply
    starts after ``settle_s`` (a whole number of samples) and the steadiness of what was
    recorded is judged from the record itself (camless.identification.harmonics).

    Parameters
    ----------
    model : NonlinearActuator or camless.actuator.experiment.PerturbedActuator
        Anything with ``kernel_parameters()``, ``params`` and ``loop``.
    f_hz, amplitude : array_like, shape (T,)
        One entry per tone [Hz], [m].
    sample_rate_hz : float
    substeps : int
        RK4 steps per sample (>= 1).
    settle_s, n_samples : array_like, shape (T,)
        Transient time discarded [s] and samples recorded, per tone.
    x_init : ndarray, shape (T, 5), optional
        Initial shifted state; default the linear periodic state (:func:`linear_state_per_tone`).
    """
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    amp = np.broadcast_to(np.asarray(amplitude, dtype=float), f.shape).copy()
    if np.any(f <= 0) or np.any(amp <= 0) or not np.all(np.isfinite(f)):
        raise ValueError("frequencies and amplitudes must be positive and finite")
    if not (sample_rate_hz > 0 and int(substeps) >= 1):
        raise ValueError("sample_rate_hz must be positive and substeps >= 1")
    n_settle = np.ceil(np.broadcast_to(np.asarray(settle_s, float), f.shape) * sample_rate_hz
                       - 1e-9).astype(np.int64)
    n = np.broadcast_to(np.asarray(n_samples, dtype=np.int64), f.shape)
    offsets = np.concatenate([[0], np.cumsum(n)]).astype(np.int64)
    if x_init is None:
        x_init = linear_state_per_tone(model, f, amp)
    h = 1.0 / (sample_rate_hz * int(substeps))
    y, status = _records(f, amp, np.ascontiguousarray(x_init, dtype=float), h, int(substeps),
                         n_settle, offsets, model.kernel_parameters())
    return ToneRecords(f_hz=f, amplitude=amp, sample_rate_hz=float(sample_rate_hz),
                       t0_s=n_settle / sample_rate_hz,
                       y=[y[offsets[i]:offsets[i + 1]].copy() for i in range(f.size)],
                       status=status)
