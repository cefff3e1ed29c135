"""Compiled right-hand side shared by the single-zone and two-zone models, and its integrator.

State vector (independent variable: crank angle in CAD)::

    y[0] m_cyl [kg]     y[1] T_cyl [K]                        -- cylinder volume system (2.5)-(2.6)
    y[2] m_1 [kg]       y[3] m_2 [kg]                         -- mixed / unmixed zone masses
    y[4] V_1 [m^3]      y[5] V_2 [m^3]                        -- zone volumes
    y[6] m_t [kg]       cumulative mass transferred, integral of (2.24)
    y[7] W [J]          cumulative piston work  integral of p dV
    y[8] Q [J]          cumulative wall heat    integral of (2.8)
    y[9] H [J]          cumulative enthalpy inflow through the valves

With ``N_SINGLE_ZONE`` (2) states only the cylinder volume system is integrated.

The flat parameter layouts the kernels read -- the scalar vector ``P`` (indices ``I_*``) and the
valve table ``VAL`` (columns ``V_*``) -- are defined here, beside the kernels;
:meth:`camless.engine.params.EngineModel.pack` fills them.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from camless.engine.geometry import _volume, _volume_per_rad, _wall_area
from camless.engine.heat_transfer import wall_heat_rate, woschni_coefficient
from camless.engine.valves import _lift_scalar, curtain_area_m2, flow_area, orifice_flow

# ---- state layout: the single-zone kernel integrates the first N_SINGLE_ZONE states
N_TWO_ZONE = 10
N_SINGLE_ZONE = 2

# ---- scalar parameter vector P (filled by camless.engine.params.EngineModel.pack)
(I_DTDTHETA,    # dt/dtheta = 1/(6 N) [s/CAD]
 I_OMEGA,       # crank speed [rad/s]
 I_A,           # crank radius a [m]
 I_L,           # connecting rod l [m]
 I_VD,          # displacement V_d [m^3]
 I_RC,          # compression ratio r_c [-]
 I_BORE,        # bore B, Woschni's length L of (2.9) [m]
 I_R,           # gas constant R [J/(kg K)]
 I_GAMMA,       # heat-capacity ratio gamma [-]
 I_CD,          # discharge coefficient C_d of (2.10)-(2.11) [-]
 I_ALPHA,       # Woschni factor alpha of (2.9) [-]
 I_WCHAR,       # characteristic velocity omega of (2.9) [m/s]
 I_PUNIT,       # pressure unit of (2.9) [Pa]
 I_TWALL,       # wall temperature [K]
 I_PIM,         # intake manifold pressure [Pa]
 I_TIM,         # intake manifold temperature [K]
 I_PEM,         # exhaust manifold pressure [Pa]
 I_TEM,         # exhaust manifold temperature [K]
 I_ETA,         # mixing parameter eta of (2.24) [-]
 I_M2FLOOR,     # unmixed-zone mass floor [kg]
 I_RLIN,        # pressure ratio where Phi of (2.12) turns linear [-]
 I_EVMIX,       # 1: exhaust back-flow into the mixed zone, 0: into the unmixed zone
 I_PORTCAP,     # 1: flow area min(curtain, port); 0: the curtain of (2.10) at every lift
 ) = range(23)
NP = 23

# ---- valve table VAL, one row per valve
(V_OPEN,        # opening angle [CAD]
 V_CLOSE,       # closing angle [CAD]
 V_LIFT,        # plateau lift [m]
 V_RAMP,        # ramp length [CAD]
 V_DIAM,        # valve diameter [m]
 V_KIND,        # 0 intake, 1 exhaust
 ) = range(6)
NVAL = 6


@njit(cache=True)
def _area(P, VAL, k, lift):
    """Flow area of valve ``k`` at ``lift`` [m^2]: capped by the port unless I_PORTCAP is 0."""
    if P[I_PORTCAP] != 0.0:
        return flow_area(VAL[k, V_DIAM], lift)
    return curtain_area_m2(VAL[k, V_DIAM], lift)


@njit(cache=True)
def valve_flows(theta, m, T, P, VAL, mdot, vel):
    """Per-valve mass flow (2.10) [kg/s] and velocity (2.11) [m/s] at one crank angle.

    Fills ``mdot`` and ``vel`` (length = number of valves) and returns the cylinder pressure.
    """
    th = theta * math.pi / 180.0
    V = _volume(th, P[I_A], P[I_L], P[I_VD], P[I_RC])
    R = P[I_R]
    p = m * R * T / V
    for k in range(VAL.shape[0]):
        lift = _lift_scalar(theta, VAL[k, V_OPEN], VAL[k, V_CLOSE], VAL[k, V_LIFT],
                            VAL[k, V_RAMP])
        if lift <= 0.0:
            mdot[k] = 0.0
            vel[k] = 0.0
            continue
        area = _area(P, VAL, k, lift)
        if VAL[k, V_KIND] == 0.0:
            pm, tm = P[I_PIM], P[I_TIM]
        else:
            pm, tm = P[I_PEM], P[I_TEM]
        mdot[k], vel[k] = orifice_flow(P[I_CD], area, pm, tm, p, T, R, P[I_GAMMA], P[I_RLIN])
    return p


@njit(cache=True)
def rhs(theta, y, P, VAL, dy):
    """d y / d theta of the cylinder volume system (2.1)-(2.12) and, for 10 states, the two-zone
    model (2.13)-(2.24) written without 1/m_1 (see :mod:`camless.engine.twozone`)."""
    R = P[I_R]
    g = P[I_GAMMA]
    cp = g * R / (g - 1.0)
    s = P[I_DTDTHETA]
    th = theta * math.pi / 180.0
    a, l, vd, rc = P[I_A], P[I_L], P[I_VD], P[I_RC]
    V = _volume(th, a, l, vd, rc)
    dVdt = _volume_per_rad(th, a, l, vd) * P[I_OMEGA]
    area_w = _wall_area(th, a, l, P[I_BORE], vd, rc)
    m = y[0]
    T = y[1]
    p = m * R * T / V
    h = woschni_coefficient(P[I_ALPHA], P[I_BORE], p, T, P[I_WCHAR], P[I_PUNIT])  # (2.9)
    hA = h * area_w
    Tw = P[I_TWALL]
    Q = wall_heat_rate(h, area_w, T, Tw)                 # (2.8)
    min_iv = 0.0
    min_ev = 0.0
    h_iv = 0.0
    h_ev = 0.0
    mout = 0.0
    jet = 0.0
    infl = 0.0
    for k in range(VAL.shape[0]):
        lift = _lift_scalar(theta, VAL[k, V_OPEN], VAL[k, V_CLOSE], VAL[k, V_LIFT],
                            VAL[k, V_RAMP])
        if lift <= 0.0:
            continue
        area = _area(P, VAL, k, lift)
        intake = VAL[k, V_KIND] == 0.0
        if intake:
            pm, tm = P[I_PIM], P[I_TIM]
        else:
            pm, tm = P[I_PEM], P[I_TEM]
        md, v = orifice_flow(P[I_CD], area, pm, tm, p, T, R, g, P[I_RLIN])
        if md > 0.0:
            infl += md * (g * tm - T)
            if intake:
                min_iv += md
                h_iv += md * cp * tm
                jet += md * v * v
            else:
                min_ev += md
                h_ev += md * cp * tm
        else:
            mout += md
    dm = min_iv + min_ev + mout                          # (2.5)
    dT = ((g - 1.0) / (m * R) * (-p * dVdt + Q)          # (2.6)
          + (infl + mout * (g - 1.0) * T) / m)
    dy[0] = dm * s
    dy[1] = dT * s
    if y.size == N_SINGLE_ZONE:
        return
    dp = (dm * R * T + m * R * dT - p * dVdt) / V        # (2.7)
    m1 = y[2]
    m2 = y[3]
    V1 = y[4]
    V2 = y[5]
    m2p = max(m2, 0.0)
    fl = m2p / (m2p + P[I_M2FLOOR])                      # floor as the unmixed zone empties
    rho2 = m2p / max(V2, 1e-12 * V)                      # p / (R T_2)
    # (2.24): m_t = eta (g-1)/g sum(mdot_v v^2) / (2 R T_2); enthalpy m_t c_p T_2 = eta jet/2
    mt = P[I_ETA] * (g - 1.0) / (2.0 * g * p) * jet * rho2 * fl
    ht = 0.5 * P[I_ETA] * jet * fl
    f1 = m1 / m
    f2 = m2 / m
    Q1 = -hA * (p * V1 / (R * m) - f1 * Tw)              # (2.17) with (2.22)
    Q2 = -hA * (p * V2 / (R * m) - f2 * Tw)              # (2.21) with (2.23)
    hout1 = mout * cp * p * V1 / (R * m)                 # outflow by mass fraction, (2.14)
    hout2 = mout * cp * p * V2 / (R * m)
    if P[I_EVMIX] != 0.0:
        dm1 = min_iv + min_ev + mt + mout * f1
        H1 = h_iv + h_ev + ht + hout1
        dm2 = -mt + mout * f2
        H2 = -ht + hout2
    else:
        dm1 = min_iv + mt + mout * f1
        H1 = h_iv + ht + hout1
        dm2 = min_ev - mt + mout * f2
        H2 = h_ev - ht + hout2
    # zone energy (2.15)/(2.19) with p V_i = m_i R T_i (2.16)/(2.20):
    #   d(p V_i)/(g-1) = -p dV_i + Q_i + H_i
    dy[2] = dm1 * s
    dy[3] = dm2 * s
    dy[4] = ((g - 1.0) * (Q1 + H1) - V1 * dp) / (g * p) * s
    dy[5] = ((g - 1.0) * (Q2 + H2) - V2 * dp) / (g * p) * s
    dy[6] = mt * s
    dy[7] = p * dVdt * s
    dy[8] = Q * s
    dy[9] = (h_iv + h_ev + mout * cp * T) * s


# Dormand-Prince 5(4) tableau
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.array([
    [0, 0, 0, 0, 0, 0],
    [1 / 5, 0, 0, 0, 0, 0],
    [3 / 40, 9 / 40, 0, 0, 0, 0],
    [44 / 45, -56 / 15, 32 / 9, 0, 0, 0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0],
    [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
])
_E = np.array([71 / 57600, 0.0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])

STATUS_OK = 0
STATUS_STEP_UNDERFLOW = 1
STATUS_MAX_STEPS = 2
STATUS_UNPHYSICAL = 3


@njit(cache=True)
def dopri5(y0, theta_out, breaks, P, VAL, rtol, atol, h_init, h_max, max_steps):
    """Adaptive Dormand-Prince 5(4) from ``theta_out[0]`` through every ``theta_out``.

    Steps never cross a point of ``breaks`` (valve events) or of ``theta_out`` (which are hit
    exactly), so the integration is piecewise between valve events.

    Returns
    -------
    Y : (len(theta_out), n) array
    status : int
        0 ok, 1 step-size underflow, 2 too many steps, 3 unphysical state (m or T <= 0).
    theta_fail : float
        Crank angle where the integration stopped (nan when ok).
    n_steps, n_rhs : int
    """
    n = y0.size
    nout = theta_out.size
    Y = np.full((nout, n), np.nan)
    Y[0, :] = y0
    k = np.zeros((7, n))
    y = y0.copy()
    ynew = np.empty(n)
    ytmp = np.empty(n)
    t = theta_out[0]
    rhs(t, y, P, VAL, k[0])
    nrhs = 1
    h = h_init
    iout = 1
    ib = 0
    nb = breaks.size
    while ib < nb and breaks[ib] <= t:
        ib += 1
    nsteps = 0
    status = STATUS_OK
    tfail = np.nan
    span = abs(theta_out[nout - 1] - t) + 1.0
    while iout < nout:
        target = theta_out[iout]
        stop = target
        if ib < nb and breaks[ib] < target:
            stop = breaks[ib]
        hh = min(h, h_max)
        last = False
        if t + hh >= stop - 1e-12 * span:
            hh = stop - t
            last = True
        for j in range(1, 7):
            for i in range(n):
                acc = y[i]
                for q in range(j):
                    acc += hh * _A[j, q] * k[q, i]
                ytmp[i] = acc
            rhs(t + _C[j] * hh, ytmp, P, VAL, k[j])
            if j == 6:
                for i in range(n):
                    ynew[i] = ytmp[i]
        nrhs += 6
        # k[6] is f(t+h, ynew) (FSAL)
        err = 0.0
        for i in range(n):
            e = 0.0
            for q in range(7):
                e += _E[q] * k[q, i]
            e *= hh
            sc = atol[i] + rtol * max(abs(y[i]), abs(ynew[i]))
            r = abs(e) / sc
            if not r <= err:          # also catches nan
                err = r if r == r else np.inf
        nsteps += 1
        if err <= 1.0:
            if ynew[0] <= 0.0 or ynew[1] <= 0.0:
                status = STATUS_UNPHYSICAL
                tfail = t
                break
            t = stop if last else t + hh
            for i in range(n):
                y[i] = ynew[i]
                k[0, i] = k[6, i]
            fac = 5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err ** -0.2))
            if not last:
                h = hh * fac
            else:
                h = max(h, hh * fac) if fac > 1.0 else min(h, hh * fac)
                if ib < nb and stop == breaks[ib]:
                    ib += 1
                    rhs(t, y, P, VAL, k[0])
                    nrhs += 1
                if stop == target:
                    for i in range(n):
                        Y[iout, i] = y[i]
                    iout += 1
        else:
            fac = 0.2 if err == np.inf else max(0.2, 0.9 * err ** -0.2)
            h = hh * fac
        if h < 1e-10:
            status = STATUS_STEP_UNDERFLOW
            tfail = t
            break
        if nsteps >= max_steps:
            status = STATUS_MAX_STEPS
            tfail = t
            break
    return Y, status, tfail, nsteps, nrhs
