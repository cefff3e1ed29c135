"""Control strand speed: the 15 s nonstationary closed loop and the LMI solves.

1. The 15 s nonstationary run (5 -> 20 Hz, high-order time-varying internal model, sharp-orifice
   plant at 40 kHz RK4 under a 10 kHz ZOH controller; target <= 0.3 s, >= 50x real time) beside
   the same loop in python-control (``input_output_response`` of the discrete controller
   interconnected with the plant as a discrete-time nonlinear I/O system whose update is the
   same RK4 of ``camless.actuator.simulate._rhs``) and in scipy ``solve_ivp`` (LSODA per hold
   interval, the controller's ZOH exact).  Both baselines are timed on 1.5 s and scaled to 15 s.
2. Every LMI of the scheduled designs (target <= 20 s together).
3. The 5 s stationary run of the robust RC (4.27) on the sharp-orifice plant (ring-buffer kernel
   ``camless.control.closed_loop._rc_loop``) beside the dense-realization reference
   ``simulate_reference`` (the ``L + m + n_M``-state ``matrices()`` per sample and DOP853 per
   hold interval), timed on 0.3 s and scaled to 5 s.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import best_time, report  # noqa: E402

from camless.actuator.linear import linearize  # noqa: E402
from camless.actuator.nonlinear import NonlinearActuator  # noqa: E402
from camless.actuator.params import InnerLoop, load_table_3_1  # noqa: E402
from camless.actuator.simulate import _rhs  # noqa: E402
from camless.control import cases  # noqa: E402
from camless.control.closed_loop import simulate, simulate_reference  # noqa: E402
from camless.control.design_model import analytic_design_model  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
SHORT_S = 1.5
RC_SHORT_S = 0.3


def _setup():
    params = load_table_3_1(REPO / "data/actuator/table_3_1.csv")
    model = NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), k_tanh=1000.0,
                              orifice="sharp")
    cfg = yaml.safe_load((REPO / "config.yaml").read_text())["control"]
    dm = analytic_design_model(linearize(model.params, model.loop))
    return model, cfg, dm


def _rk4(x, u, h, n, prm):
    for _ in range(n):
        k1 = np.array(_rhs(*x, u, prm))
        k2 = np.array(_rhs(*(x + 0.5 * h * k1), u, prm))
        k3 = np.array(_rhs(*(x + 0.5 * h * k2), u, prm))
        k4 = np.array(_rhs(*(x + h * k3), u, prm))
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


def python_control_run(model, ctrl, ref, n_sub, T):
    """The same sampled-data loop in python-control (time-varying IM frozen per sample)."""
    import control as ct

    dt = ctrl.dt_s
    prm = model.kernel_parameters()
    m = ctrl.internal_model.n_states + ctrl.Phi.shape[0]

    def ctrl_update(t, xc, e, params):
        Ac, Bc, _, _ = ctrl.matrices(ref.omega(t))
        return Ac @ xc + Bc[:, 0] * e[0] * 1e3

    def ctrl_out(t, xc, e, params):
        _, _, Cc, _ = ctrl.matrices(ref.omega(t))
        return np.array([Cc[0] @ xc * 1e-3])

    def plant_update(t, x, u, params):
        return _rk4(x, float(u[0]), dt / n_sub, n_sub, prm)

    C = ct.nlsys(ctrl_update, ctrl_out, inputs=["e"], outputs=["u"], states=m, dt=dt,
                 name="C")
    P = ct.nlsys(plant_update, lambda t, x, u, p: x[:1], inputs=["u"], outputs=["y"], states=5,
                 dt=dt, name="P")
    loop = ct.interconnect([C, P], connections=[["C.e", "-P.y"], ["P.u", "C.u"]],
                           inplist=["C.e"], inputs=["r"], outlist=["P.y"], outputs=["y"])
    t = np.arange(int(round(T / dt))) * dt
    return ct.input_output_response(loop, t, ref.deviation(t, model.loop.x_peq))


def solve_ivp_run(model, ctrl, ref, T):
    from scipy.integrate import solve_ivp

    prm = model.kernel_parameters()
    dt = ctrl.dt_s
    x = np.zeros(5)
    xc = np.zeros(ctrl.internal_model.n_states + ctrl.Phi.shape[0])
    for k in range(int(round(T / dt))):
        t = k * dt
        e = (ref.deviation(t, model.loop.x_peq) - x[0]) * 1e3
        Ac, Bc, Cc, _ = ctrl.matrices(ref.omega(t))
        u = float(Cc[0] @ xc) * 1e-3
        xc = Ac @ xc + Bc[:, 0] * e
        x = solve_ivp(lambda _t, z, u=u: np.array(_rhs(*z, u, prm)), (t, t + dt), x,
                      method="LSODA", rtol=1e-8,
                      atol=1e-8 * np.array([1e-3, 0.1, 1e6, 1e-3, 0.1])).y[:, -1]
    return x


def rc_benchmark(model, cfg, dm) -> None:
    """Item 3: the RC's ring-buffer kernel beside its dense-realization reference."""
    n_sub = cfg["plant_substeps"]["sharp"]
    rc, _ = cases.design("repetitive", dm, cfg)
    ref = cases.reference(cfg, "stationary")
    ours = best_time(lambda: simulate(model, rc, ref, n_sub=n_sub), repeat=3)
    t0 = time.perf_counter()
    simulate_reference(model, rc, ref, RC_SHORT_S)
    t_ref = (time.perf_counter() - t0) * ref.duration_s / RC_SHORT_S
    report(f"{ref.duration_s:g} s stationary robust RC closed loop (L = {rc.period_samples}, "
           f"{rc.matrices()[0].shape[0]} realization states), {n_sub * 10} kHz RK4", ours,
           f"dense realization + DOP853 (scaled from {RC_SHORT_S} s)", t_ref)


def main() -> None:
    model, cfg, dm = _setup()
    t0 = time.perf_counter()
    lmi_times = []
    ctrls = {}
    for name in cases.TIME_VARYING:
        ctrls[name], _ = cases.design(name, dm, cfg)
        lmi_times.append(float(np.sum(ctrls[name].parameters["lmi_solve_s"])))
    print(f"LMI solves (Clarabel), {cfg['scheduling']['n_grid']} speeds x 2 designs: "
          f"{sum(lmi_times):.2f} s solver time ({time.perf_counter() - t0:.2f} s with checks; "
          f"target <= 20 s: {'OK' if sum(lmi_times) <= 20 else 'OVER'})")
    ctrl = ctrls["tv_high_order"]
    ref = cases.reference(cfg, "nonstationary")
    n_sub = cfg["plant_substeps"]["sharp"]
    ours = best_time(lambda: simulate(model, ctrl, ref, n_sub=n_sub), repeat=3)
    scale = ref.duration_s / SHORT_S
    t0 = time.perf_counter()
    python_control_run(model, ctrl, ref, n_sub, SHORT_S)
    t_pc = (time.perf_counter() - t0) * scale
    t0 = time.perf_counter()
    solve_ivp_run(model, ctrl, ref, SHORT_S)
    t_ivp = (time.perf_counter() - t0) * scale
    ok = "OK" if ours <= 0.3 else "OVER 0.3 s"
    report(f"15 s nonstationary closed loop, {n_sub * 10} kHz RK4 (target <= 0.3 s: {ok})",
           ours, "python-control (scaled from 1.5 s)", t_pc)
    report("same loop", ours, "solve_ivp LSODA (scaled from 1.5 s)", t_ivp)
    rc_benchmark(model, cfg, dm)

if __name__ == "__main__":
    main()
