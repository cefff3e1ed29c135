"""Engine strand speed: one 720 CAD two-zone cycle (-200 .. 520 CAD), beside scipy LSODA.

Ours: the compiled Dormand-Prince integrator of ``camless.engine`` with output on the 1 CAD grid
(target <= 8 ms, 10x faster than real time at 1500 rpm).  Baseline: scipy ``solve_ivp`` with
LSODA on the same compiled right-hand side, piecewise between the same valve events.  Both run
at equal accuracy: for each, the loosest tolerance of a ladder whose mixing degree
m_t(IVC)/m_2(IVO) is within 1e-4 relative of a tight reference (ours at rtol 1e-12).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import yaml
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import best_time, report  # noqa: E402

from camless.engine._kernels import N_TWO_ZONE, rhs  # noqa: E402
from camless.engine.params import model_from_config  # noqa: E402
from camless.engine.solver import SolverOptions  # noqa: E402
from camless.engine.twozone import simulate_two_zone  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
ACCURACY = 1e-4
LADDER = [1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 1e-9, 1e-10]


def _model():
    cfg = yaml.safe_load((REPO / "config.yaml").read_text())["engine"]
    return model_from_config(cfg, REPO), float(cfg["twozone"]["eta"])


def ours(model, eta, rtol):
    return simulate_two_zone(model, eta, options=SolverOptions(rtol=rtol, atol_rel=rtol * 1e-2),
                             flows=False).mixing_degree


def lsoda(model, eta, rtol):
    P, VAL = model.pack(eta)
    y = np.zeros(N_TWO_ZONE)
    m0 = model.initial_mass_kg
    y[0], y[1], y[3], y[5] = m0, model.initial.T_K, m0, model.initial_volume_m3
    e0 = m0 * model.gas.cv_J_per_kgK * model.initial.T_K
    vd = model.geometry.displacement_m3
    atol = rtol * 1e-2 * np.array([m0, model.initial.T_K, m0, m0, vd, vd, m0, e0, e0, e0])
    edges = np.unique(np.concatenate([[model.initial.theta_cad], model.breakpoints_cad(),
                                      [model.ivo_cad, model.ivc_cad, model.theta_end_cad]]))
    out = np.zeros(N_TWO_ZONE)

    def f(t, yy):
        rhs(t, yy, P, VAL, out)
        return out.copy()

    at = {}
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        sol = solve_ivp(f, (a, b), y, method="LSODA", rtol=rtol, atol=atol)
        if not sol.success:
            raise RuntimeError(f"LSODA failed on [{a}, {b}] CAD: {sol.message}")
        y = sol.y[:, -1]
        at[b] = y
    return at[model.ivc_cad][6] / at[model.ivo_cad][3]


def _loosest(fn, model, eta, ref):
    for rtol in LADDER:
        err = abs(fn(model, eta, rtol) / ref - 1.0)
        if err <= ACCURACY:
            return rtol, err
    raise RuntimeError(f"{fn.__name__}: no tolerance reaches {ACCURACY:g}")


def main() -> None:
    model, eta = _model()
    ref = simulate_two_zone(model, eta, options=SolverOptions(rtol=1e-12, atol_rel=1e-14),
                            flows=False).mixing_degree
    r_ours, e_ours = _loosest(ours, model, eta, ref)
    r_ls, e_ls = _loosest(lsoda, model, eta, ref)
    print(f"mixing degree (eta = {eta:g}) reference {ref:.8f}; camless rtol {r_ours:g} "
          f"(error {e_ours:.1e}), LSODA rtol {r_ls:g} (error {e_ls:.1e}); target {ACCURACY:g}")
    # the default pipeline tolerance, for reference
    t_default = best_time(lambda: simulate_two_zone(model, eta, flows=False), repeat=10)
    print(f"(camless at the pipeline tolerance rtol 1e-8: {t_default * 1e3:.2f} ms per cycle)")
    t_ours = best_time(lambda: ours(model, eta, r_ours), repeat=20)
    t_ls = best_time(lambda: lsoda(model, eta, r_ls), repeat=3)
    report("two-zone cycle, 720 CAD, equal accuracy (target <= 8 ms)", t_ours, "LSODA", t_ls,
           target="OK" if t_ours <= 8e-3 else "OVER 8 ms")


if __name__ == "__main__":
    main()
