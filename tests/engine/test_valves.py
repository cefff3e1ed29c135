"""Lift profiles and compressible orifice flow (2.10)-(2.12)."""

import math

import numpy as np
import pytest

from camless.engine.valves import (
    EXHAUST,
    INTAKE,
    ValveProfile,
    critical_pressure_ratio,
    flow_area,
    flow_function,
    orifice_flow,
    port_limited_lift_cad,
)

VALVE = ValveProfile("intake_1", INTAKE, 32.0, 180.0, 8e-3, 30.0, 34e-3)


def test_lift_shape():
    th = np.array([0.0, 32.0, 47.0, 62.0, 100.0, 150.0, 165.0, 180.0, 200.0])
    lift = VALVE.lift(th)
    np.testing.assert_allclose(lift, [0, 0, 4e-3, 8e-3, 8e-3, 8e-3, 4e-3, 0, 0], atol=1e-15)
    assert VALVE.curtain_area(100.0) == pytest.approx(math.pi * 34e-3 * 8e-3)


@pytest.mark.parametrize("point", [32.0, 62.0, 150.0, 180.0])
def test_lift_is_c1(point):
    """Value and slope continuous at every ramp end (one-sided differences agree)."""
    h = 1e-5
    left = (VALVE.lift(point) - VALVE.lift(point - h)) / h
    right = (VALVE.lift(point + h) - VALVE.lift(point)) / h
    assert abs(VALVE.lift(point + h) - VALVE.lift(point - h)) < 1e-9
    assert abs(left - right) < 1e-6 * 8e-3 / 30.0 * 1e3


def test_ramps_longer_than_opening_rejected():
    with pytest.raises(ValueError, match="ramps"):
        ValveProfile("x", INTAKE, 0.0, 50.0, 8e-3, 30.0, 34e-3)


@pytest.mark.parametrize("gamma", [1.3, 1.35, 1.4])
def test_flow_function_continuous_at_critical_ratio(gamma):
    rc = critical_pressure_ratio(gamma)
    choked = flow_function(rc - 1e-12, gamma, 1.0)
    unchoked = flow_function(rc + 1e-12, gamma, 1.0)
    assert unchoked == pytest.approx(choked, rel=1e-9)
    assert choked == pytest.approx(
        math.sqrt(gamma * (2 / (gamma + 1)) ** ((gamma + 1) / (gamma - 1))))


def test_flow_function_monotone_and_zero_at_one():
    r = np.linspace(0.01, 1.0, 400)
    phi = np.array([flow_function(x, 1.35, 0.995) for x in r])
    assert phi[-1] == 0.0
    assert np.all(np.diff(phi) <= 1e-15)
    # the linear end joins continuously
    assert flow_function(0.995 + 1e-12, 1.35, 0.995) == pytest.approx(
        flow_function(0.995 - 1e-12, 1.35, 0.995), rel=1e-8)


def test_orifice_flow_matches_isentropic_nozzle():
    """(2.10) against rho* u* A from the isentropic relations, computed independently."""
    R, g, cd, area = 287.0, 1.4, 0.85, 5e-4
    p0, T0 = 1.0e5, 300.0
    for r in (0.95, 0.8, 0.6):
        p_star = r * p0
        T_star = T0 * r ** ((g - 1) / g)
        u = math.sqrt(2 * g / (g - 1) * R * (T0 - T_star))
        expected = cd * area * p_star / (R * T_star) * u
        mdot, v = orifice_flow(cd, area, p0, T0, p_star, 500.0, R, g, 1.0)
        assert mdot == pytest.approx(expected, rel=1e-12)
        assert v > 0


@pytest.mark.parametrize("gamma", [1.3, 1.4])
@pytest.mark.parametrize("r", [0.5, 0.3, 0.05])
def test_choked_orifice_flow_is_sonic_throat_flux(gamma, r):
    """Below the critical ratio the flux is that of a sonic throat, whatever p_down is:
    T* = 2 T0/(gamma+1), p* = p0 (2/(gamma+1))^(gamma/(gamma-1)), u* = sqrt(gamma R T*)."""
    R, cd, area = 287.0, 0.85, 5e-4
    p0, T0 = 2.0e5, 900.0
    assert r < critical_pressure_ratio(gamma)
    T_star = 2 * T0 / (gamma + 1)
    p_star = p0 * (2 / (gamma + 1)) ** (gamma / (gamma - 1))
    expected = cd * area * p_star / (R * T_star) * math.sqrt(gamma * R * T_star)
    mdot, _ = orifice_flow(cd, area, p0, T0, r * p0, 500.0, R, gamma, 0.9999)
    assert mdot == pytest.approx(expected, rel=1e-12)


def test_orifice_flow_reversal():
    R, g = 287.0, 1.35
    m_in, _ = orifice_flow(0.85, 1e-4, 1.0e5, 400.0, 0.7e5, 400.0, R, g, 0.995)
    m_out, _ = orifice_flow(0.85, 1e-4, 0.7e5, 400.0, 1.0e5, 400.0, R, g, 0.995)
    assert m_in > 0 > m_out
    assert m_out == pytest.approx(-m_in, rel=1e-14)
    assert orifice_flow(0.85, 0.0, 1.0e5, 400.0, 0.7e5, 400.0, R, g, 0.995) == (0.0, 0.0)


@pytest.mark.parametrize("diameter_mm", [30.0, 34.0])
@pytest.mark.parametrize(("l_over_d", "limit"), [(0.1, "curtain"), (0.25, "both"),
                                                 (0.4, "port")])
def test_flow_area_is_smaller_of_curtain_and_port(diameter_mm, l_over_d, limit):
    """Curtain pi D L of (2.10) below L/D = 1/4, port pi D^2/4 above, equal at the switch."""
    D = diameter_mm * 1e-3
    L = l_over_d * D
    curtain, port = math.pi * D * L, math.pi * D**2 / 4
    area = flow_area(D, L)
    if limit == "curtain":
        assert area == pytest.approx(curtain, rel=1e-15) and curtain < 0.5 * port
    elif limit == "port":
        assert area == pytest.approx(port, rel=1e-15) and curtain == pytest.approx(1.6 * port)
    else:
        assert area == pytest.approx(curtain, rel=1e-15) == pytest.approx(port, rel=1e-15)


def test_flow_area_continuous_at_the_switch():
    """No jump at L = D/4: the one-sided values differ by the curtain slope pi D times dL,
    and the slope drops from pi D to 0 there (a kink, so it is a solver breakpoint)."""
    D = 30e-3
    for eps in (1e-6, 1e-9, 1e-12):
        below, above = flow_area(D, D / 4 - eps), flow_area(D, D / 4 + eps)
        assert abs(above - below) <= math.pi * D * eps * (1 + 1e-6)
    h = 1e-7
    slope_below = (flow_area(D, D / 4) - flow_area(D, D / 4 - h)) / h
    slope_above = (flow_area(D, D / 4 + h) - flow_area(D, D / 4)) / h
    assert slope_below == pytest.approx(math.pi * D, rel=1e-6) and slope_above == 0.0


def test_profile_flow_area_and_switch_angles():
    ex = ValveProfile("exhaust_1", EXHAUST, -168.0, -20.0, 12e-3, 30.0, 30e-3)
    th = np.linspace(-170.0, -18.0, 2001)
    np.testing.assert_array_equal(ex.flow_area(th),
                                  np.minimum(ex.curtain_area(th), ex.port_area_m2))
    a, b = ex.port_limited_cad()
    assert -168.0 < a < -138.0 and -50.0 < b < -20.0
    np.testing.assert_allclose(ex.lift(np.array([a, b])), 7.5e-3, rtol=1e-12)
    # 8 mm intake valves of 34 mm (L/D 0.235) never reach the port limit
    assert VALVE.port_limited_cad() == ()
    assert port_limited_lift_cad(0.0, 100.0, 8.5e-3, 20.0, 34e-3) == ()
    np.testing.assert_array_equal(VALVE.flow_area(th + 200.0), VALVE.curtain_area(th + 200.0))


def test_kernel_uses_port_area_at_high_lift(model):
    """The exhaust valves at the 8 mm plateau (L/D 0.267) flow through the port area."""
    from camless.engine._kernels import valve_flows

    P, VAL = model.pack()
    theta = -90.0  # exhaust plateau, intake closed
    m, T = 2.0e-4, 900.0
    mdot = np.zeros(len(model.valves))
    vel = np.zeros_like(mdot)
    p = valve_flows(theta, m, T, P, VAL, mdot, vel)
    g = model.gas
    for k, v in enumerate(model.valves):
        if v.kind == INTAKE:
            assert mdot[k] == 0.0
            continue
        assert v.lift(theta) / v.diameter_m > 0.25
        expected, _ = orifice_flow(model.flow.Cd, v.port_area_m2, model.conditions.p_em_Pa,
                                   model.conditions.T_em_K, p, T, g.R_J_per_kgK, g.gamma,
                                   model.flow.linear_pressure_ratio)
        assert mdot[k] == pytest.approx(expected, rel=1e-14)
    # the solver breaks its steps at the curtain/port switches of the exhaust valves
    switches = [x for v in model.valves for x in v.port_limited_cad()]
    assert len(switches) == 4 and set(switches) <= set(model.breakpoints_cad())
