"""Cylinder volume system (2.5)-(2.9) against closed forms."""

from dataclasses import replace

import numpy as np
import pytest

from camless.engine.geometry import cylinder_volume
from camless.engine.single_zone import simulate_single_zone
from camless.engine.solver import EngineSolverError, SolverOptions


def _closed(model, alpha=0.0):
    """All valves moved beyond the window: a closed cylinder."""
    valves = tuple(replace(v, open_cad=v.open_cad + 1000.0, close_cad=v.close_cad + 1000.0)
                   for v in model.valves)
    return model.with_(valves=valves, alpha=alpha)


def test_closed_adiabatic_cylinder_is_isentropic(model):
    m = _closed(model)
    r = simulate_single_zone(m, options=SolverOptions(rtol=1e-10, atol_rel=1e-12))
    g = m.gas.gamma
    np.testing.assert_allclose(r.m_kg, r.m_kg[0], rtol=1e-14)
    np.testing.assert_allclose(r.p_Pa * r.V_m3**g, r.p_Pa[0] * r.V_m3[0] ** g, rtol=1e-8)
    np.testing.assert_allclose(r.T_K * r.V_m3 ** (g - 1), r.T_K[0] * r.V_m3[0] ** (g - 1),
                               rtol=1e-8)


def test_closed_cylinder_loses_heat_to_cooler_wall(model):
    m = _closed(model, alpha=2.0)
    r = simulate_single_zone(m)
    g = m.gas.gamma
    # entropy-like invariant T V^(g-1) falls when heat leaves the gas (T > T_wall throughout)
    inv = r.T_K * r.V_m3 ** (g - 1)
    assert np.all(r.T_K > m.conditions.T_wall_K)
    assert np.all(np.diff(inv) < 0)


def test_open_cycle_reaches_manifold_conditions(model, options):
    r = simulate_single_zone(model, options=options)
    i_ivc = int(np.flatnonzero(r.theta_cad == model.ivc_cad)[0])
    # near BDC with the intake open the cylinder pressure is close to p_im (Sec. 2.2.2)
    assert r.p_Pa[i_ivc] == pytest.approx(model.conditions.p_im_Pa, rel=0.02)
    # blow-down: the exhaust valves carry mass out after EVO
    ev = [k for k, v in enumerate(model.valves) if v.kind == 1]
    assert r.mdot_kg_s[ev].sum(axis=0).min() < 0
    # the initial mass equals p V / (R T)
    v0 = cylinder_volume(model.initial.theta_cad, model.geometry)
    assert r.m_kg[0] == pytest.approx(model.initial.p_Pa * v0
                                      / (model.gas.R_J_per_kgK * model.initial.T_K))


def test_mass_balance_with_valve_flows(model, options):
    """m(theta) - m0 equals the integral of the valve flows (trapezoid on a fine grid)."""
    grid = np.arange(model.initial.theta_cad, model.ivc_cad + 1e-9, 0.05)
    r = simulate_single_zone(model, grid, options=options)
    dt = (grid[1] - grid[0]) / (6.0 * model.conditions.speed_rpm)
    flow = r.mdot_kg_s.sum(axis=0)
    integral = np.concatenate([[0.0], np.cumsum(0.5 * (flow[1:] + flow[:-1]) * dt)])
    np.testing.assert_allclose(r.m_kg - r.m_kg[0], integral, atol=2e-4 * r.m_kg[0])


def test_solver_failure_names_case_and_angle(model):
    with pytest.raises(EngineSolverError, match=r"'my_case'.*theta = -?\d+\.\d+ CAD"):
        simulate_single_zone(model, options=SolverOptions(max_steps=50), case="my_case")
