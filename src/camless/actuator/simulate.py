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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from scipy.integrate import solve_ivp

from camless.actuator.linear import linearize
from camless.actuator.nonlinear import VIOLATIONS, NonlinearActuator, state_violation

__all__ = ["SweepResult", "SweepSettings", "linear_initial_state", "sine_sweep",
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
# parameter vector layout: see NonlinearActuator.kernel_parameters


@numba.njit(cache=True, error_model="numpy", inline="always")
def _rhs(x0, x1, x2, x3, x4, u, prm):
    a21, a22, a23, a32, c_q, cdw = prm[0], prm[1], prm[2], prm[3], prm[4], prm[5]
    p_seq, p_req, k = prm[6], prm[7], prm[8]
    a51, a54, a55 = prm[9], prm[10], prm[11]
    gs = math.sqrt(p_seq - x2)
    gr = math.sqrt(p_req + x2)
    if prm[14] == 0.0:
        t = math.tanh(k * x3)
        q = cdw * x3 * (gs * 0.5 * (1.0 + t) + gr * 0.5 * (1.0 - t))
    elif x3 >= 0.0:
        q = cdw * x3 * gs
    else:
        q = cdw * x3 * gr
    return (x1,
            -a21 * x0 - a22 * x1 + a23 * x2,
            c_q * q - a32 * x1,
            x4,
            -a51 * x0 - a54 * x3 - a55 * x4 + a51 * u)


@numba.njit(cache=True, error_model="numpy")
def _violation(x, prm):
    for j in range(5):
        if not math.isfinite(x[j]):
            return 4
    if x[2] >= prm[6]:
        return 1
    if x[2] <= -prm[7]:
        return 2
    if x[0] < -prm[12]:
        return 3
    return 0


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
            k1 = _rhs(x[0], x[1], x[2], x[3], x[4], u0, prm)
            k2 = _rhs(x[0] + 0.5 * h * k1[0], x[1] + 0.5 * h * k1[1], x[2] + 0.5 * h * k1[2],
                      x[3] + 0.5 * h * k1[3], x[4] + 0.5 * h * k1[4], uh, prm)
            k3 = _rhs(x[0] + 0.5 * h * k2[0], x[1] + 0.5 * h * k2[1], x[2] + 0.5 * h * k2[2],
                      x[3] + 0.5 * h * k2[3], x[4] + 0.5 * h * k2[4], uh, prm)
            k4 = _rhs(x[0] + h * k3[0], x[1] + h * k3[1], x[2] + h * k3[2],
                      x[3] + h * k3[3], x[4] + h * k3[4], u1, prm)
            for j in range(5):
                xold[j] = x[j]
                x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
                if x[j] < lo[j]:
                    lo[j] = x[j]
                if x[j] > hi[j]:
                    hi[j] = x[j]
            code = _violation(x, prm)
            if code == 4:
                # a stage left the region (square root of a negative pressure drop): name it
                for c, kk in ((0.5, k1), (0.5, k2), (1.0, k3)):
                    for j in range(5):
                        stage[j] = xold[j] + c * h * kk[j]
                    sc = _violation(stage, prm)
                    if sc != 0:
                        code = sc
                        break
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


# --------------------------------------------------------------------------- public API
def linear_initial_state(model: NonlinearActuator, f_hz, amplitude) -> np.ndarray:
    """State at t = 0 of the linear periodic response to ``A sin(2 pi f t)``, shape (K, F, 5).

    ``x(0) = A Im((j w I - A_1)^-1 B_0)`` with the foundation's linearization.
    """
    lin = linearize(model.params, model.loop)
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    s = 2j * np.pi * f
    X1 = np.linalg.solve(s[:, None, None] * np.eye(5) - lin.A,
                         np.broadcast_to(lin.B, (f.size, 5, 1)))
    amp = np.atleast_1d(np.asarray(amplitude, dtype=float))
    return amp[:, None, None] * X1[None, :, :, 0].imag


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
