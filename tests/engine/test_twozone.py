"""Two-zone model (2.13)-(2.28): invariants, robustness, and the thesis's Sigma form."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from camless.engine._kernels import N_TWO_ZONE, rhs
from camless.engine.solver import EngineSolverError, SolverOptions
from camless.engine.twozone import sigma_form_derivatives, simulate_two_zone


@pytest.fixture(scope="module")
def nominal(model, options):
    return simulate_two_zone(model, 8.0, options=options)


def test_zone_masses_and_volumes_add_up(nominal):
    r = nominal
    np.testing.assert_allclose(r.m1_kg + r.m2_kg, r.m_cyl_kg, rtol=1e-9, atol=0)
    np.testing.assert_allclose(r.V1_m3 + r.V2_m3, r.V_cyl_m3, rtol=1e-9, atol=0)


def test_zone_ideal_gas_consistent(nominal, model):
    """Zone temperatures from p V_i = m_i R T_i reproduce the mass-weighted mean temperature."""
    r = nominal
    ok = np.isfinite(r.T1_K) & np.isfinite(r.T2_K)
    mean = (r.m1_kg * r.T1_K + r.m2_kg * r.T2_K)[ok] / r.m_cyl_kg[ok]
    np.testing.assert_allclose(mean, r.T_cyl_K[ok], rtol=1e-9)


def test_energy_balance_closes(nominal, model):
    """U(theta) - U0 = H_in + Q - W at every output angle (first law, cumulative)."""
    r = nominal
    cv = model.gas.cv_J_per_kgK
    U = r.m_cyl_kg * cv * r.T_cyl_K
    lhs = U - U[0]
    rhs_ = r.enthalpy_in_J + r.heat_J - r.work_J
    np.testing.assert_allclose(lhs, rhs_, atol=1e-7 * U[0])
    # the balance is not trivially zero: every term matters
    for term in (r.enthalpy_in_J, r.heat_J, r.work_J):
        assert np.max(np.abs(term)) > 1e-2 * U[0]


def test_mixed_zone_empty_until_ivo_then_backflow(nominal, model):
    r = nominal
    before = r.theta_cad <= model.ivo_cad
    assert np.all(r.m1_kg[before] == 0.0) and np.all(r.V1_m3[before] == 0.0)
    # early back-flow out of the cylinder through the intake valves right after IVO
    iv = [k for k, v in enumerate(model.valves) if v.kind == 0]
    just_after = (r.theta_cad > model.ivo_cad) & (r.theta_cad < model.ivo_cad + 3)
    assert np.all(r.mdot_kg_s[iv][:, just_after] < 0)
    # ... which leaves from the unmixed zone only
    assert np.all(r.m1_kg[just_after] == 0.0)
    assert np.all(np.diff(r.m2_kg[just_after]) < 0)
    # the mixed zone forms afterwards, with fresh-charge temperature
    after = r.theta_cad >= model.ivo_cad + 10
    assert np.all(r.m1_kg[after] > 0)
    assert np.nanmax(r.T1_K[(r.theta_cad > 60) & (r.theta_cad < model.ivc_cad)]) < 400.0


def test_eta_zero_leaves_zones_unmixed(model, options):
    r = simulate_two_zone(model, 0.0, options=options)
    assert np.all(r.mt_kg == 0.0)
    assert r.mixing_degree == 0.0
    # the unmixed zone only loses mass (back-flow), never gains fresh charge
    assert np.all(np.diff(r.m2_kg) <= 0.0)


def test_mixing_degree_exactly_proportional_to_eta(model, options):
    """Structural: the intake flows and T_2 of (2.24) do not depend on eta, so the mixing
    degree is eta times one constant (up to the unmixed-zone floor and the solver tolerance)."""
    from camless.engine.claims import PROPORTIONALITY_TOLERANCE, eta_proportional_claim

    etas = np.array([0.0, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0])
    mix = np.array([simulate_two_zone(model, e, options=options, flows=False).mixing_degree
                    for e in etas])
    assert np.all(np.diff(mix) > 0)
    claim = eta_proportional_claim(etas, mix)
    assert claim.holds and claim.value < 0.1 * PROPORTIONALITY_TOLERANCE
    assert 0.003 < mix[1] < 0.02
    # a huge eta empties the unmixed zone: there the floor bends the line, and the claim sees it
    big = simulate_two_zone(model, 2000.0, options=options, flows=False).mixing_degree
    assert not eta_proportional_claim(np.append(etas, 2000.0), np.append(mix, big)).holds


def test_eta_does_not_change_unmixed_temperature(model, options):
    """Fig. 2.6: the mixing degree does not affect the unmixed-zone temperature."""
    t_lo = simulate_two_zone(model, 2.0, options=options, flows=False).T2_K
    t_hi = simulate_two_zone(model, 16.0, options=options, flows=False).T2_K
    ok = np.isfinite(t_lo) & np.isfinite(t_hi)
    np.testing.assert_allclose(t_lo[ok], t_hi[ok], rtol=1e-6)


def test_unmixed_zone_empties_robustly(model, options):
    r = simulate_two_zone(model, 2000.0, options=options, flows=False)
    floor = model.unmixed_mass_floor_rel * model.initial_mass_kg
    m2_ivc = r.at("m2_kg", model.ivc_cad)
    # empties to within the integration tolerance, never meaningfully negative
    assert abs(m2_ivc) < 1e-3 * r.at("m2_kg", model.ivo_cad)
    assert np.all(r.m2_kg > -1e-3 * floor)
    assert np.all(r.V2_m3 > -1e-9 * r.V_cyl_m3)
    np.testing.assert_allclose(r.m1_kg + r.m2_kg, r.m_cyl_kg, rtol=1e-9)
    np.testing.assert_allclose(r.V1_m3 + r.V2_m3, r.V_cyl_m3, rtol=1e-9)
    assert r.mixing_degree < 1.0


def test_singularity_free_form_matches_thesis_sigma_form(model, nominal):
    """Where Sigma (2.26) is regular, our dV_i equal its solution and dT_i = d(pV_i/m_iR)."""
    r = nominal
    P, VAL = model.pack(8.0)
    R = model.gas.R_J_per_kgK
    checked = 0
    for th in (45.0, 60.0, 90.0, 130.0, 175.0):
        i = int(np.argmin(np.abs(r.theta_cad - th)))
        y = np.array([r.m_cyl_kg[i], r.T_cyl_K[i], r.m1_kg[i], r.m2_kg[i], r.V1_m3[i],
                      r.V2_m3[i], 0.0, 0.0, 0.0, 0.0])
        X = sigma_form_derivatives(model, 8.0, r.theta_cad[i], y)
        dy = np.zeros(N_TWO_ZONE)
        rhs(float(r.theta_cad[i]), y, P, VAL, dy)
        V = r.V_cyl_m3[i]
        p = y[0] * R * y[1] / V
        dVcyl = dy[4] + dy[5]
        dp = (dy[0] * R * y[1] + y[0] * R * dy[1] - p * dVcyl) / V
        dT1 = (dp * y[4] + p * dy[4] - dy[2] * R * p * y[4] / (y[2] * R)) / (y[2] * R)
        dT2 = (dp * y[5] + p * dy[5] - dy[3] * R * p * y[5] / (y[3] * R)) / (y[3] * R)
        scale_v = np.max(np.abs([dy[4], dy[5]]))
        np.testing.assert_allclose(X[2:], [dy[4], dy[5]], rtol=1e-6, atol=1e-7 * scale_v)
        np.testing.assert_allclose(X[:2], [dT1, dT2], rtol=1e-6, atol=1e-6)
        checked += 1
    assert checked == 5


def test_tolerance_convergence(model):
    coarse = simulate_two_zone(model, 8.0, options=SolverOptions(rtol=1e-8, atol_rel=1e-10),
                               flows=False).mixing_degree
    fine = simulate_two_zone(model, 8.0, options=SolverOptions(rtol=1e-11, atol_rel=1e-13),
                             flows=False).mixing_degree
    assert coarse == pytest.approx(fine, rel=1e-6)


def test_independent_integrator_agrees(model):
    """scipy LSODA on the same right-hand side, piecewise between valve events."""
    ours = simulate_two_zone(model, 8.0, options=SolverOptions(rtol=1e-11, atol_rel=1e-13),
                             flows=False)
    P, VAL = model.pack(8.0)
    y = np.zeros(N_TWO_ZONE)
    y[0], y[1], y[3], y[5] = model.initial_mass_kg, model.initial.T_K, model.initial_mass_kg, \
        model.initial_volume_m3
    edges = np.concatenate([[model.initial.theta_cad],
                            model.breakpoints_cad()[model.breakpoints_cad() <= model.ivc_cad]])
    if edges[-1] != model.ivc_cad:
        edges = np.append(edges, model.ivc_cad)
    states = {}

    def f(t, yy):
        out = np.zeros(N_TWO_ZONE)
        rhs(t, yy, P, VAL, out)
        return out

    scale = np.array([1e-4, 1e3, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1, 1, 1])
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        sol = solve_ivp(f, (a, b), y, method="LSODA", rtol=1e-10, atol=1e-12 * scale)
        assert sol.success
        y = sol.y[:, -1]
        states[b] = y.copy()
    mix = states[model.ivc_cad][6] / states[model.ivo_cad][3]
    assert mix == pytest.approx(ours.mixing_degree, rel=1e-5)


def test_two_zone_failure_names_case(model):
    with pytest.raises(EngineSolverError) as err:
        simulate_two_zone(model, 8.0, options=SolverOptions(max_steps=200), case="retard")
    assert "'retard'" in str(err.value) and "CAD" in str(err.value)
    assert model.initial.theta_cad < err.value.theta_cad < model.theta_end_cad


@pytest.mark.parametrize("seed", range(8))
def test_invariants_hold_for_random_valve_plans(model, options, seed):
    """Seeded random timings, lifts, ramps and eta: no failure, invariants to 1e-9."""
    from dataclasses import replace

    rng = np.random.default_rng(seed)
    valves = []
    for v in model.valves:
        shift = rng.uniform(-20, 20)
        length = rng.uniform(100, 170)
        ramp = rng.uniform(10, 0.5 * length)
        valves.append(replace(v, open_cad=v.open_cad + shift,
                              close_cad=v.open_cad + shift + length, ramp_cad=ramp,
                              max_lift_m=rng.uniform(3e-3, 12e-3)))
    m = model.with_(valves=tuple(valves))
    r = simulate_two_zone(m, float(rng.uniform(0, 50)), options=options, flows=False)
    np.testing.assert_allclose(r.m1_kg + r.m2_kg, r.m_cyl_kg, rtol=1e-9)
    np.testing.assert_allclose(r.V1_m3 + r.V2_m3, r.V_cyl_m3, rtol=1e-9)
    cv = m.gas.cv_J_per_kgK
    U = r.m_cyl_kg * cv * r.T_cyl_K
    np.testing.assert_allclose(U - U[0], r.enthalpy_in_J + r.heat_J - r.work_J, atol=1e-7 * U[0])
    # the unmixed zone may empty completely (mixing degree 1) but never goes negative
    assert np.isfinite(r.mixing_degree) and r.mixing_degree >= 0.0
    assert np.all(r.m2_kg > -1e-9 * r.m_cyl_kg[0])


def test_port_limit_matters_only_above_quarter_lift(model, options):
    """The flow area min(curtain, port): identical to the curtain of (2.10) at 6 mm (L/D <= 0.2),
    under 1e-5 apart at 8 mm (only the exhaust valves, L/D 0.267, touch the port, and the
    blowdown they limit hardly moves the intake), and a large change at 12 mm (L/D 0.35-0.4),
    where the curtain would overstate the flow area by up to 60 %."""
    from dataclasses import replace

    from camless.engine.studies import with_lift_profile

    def both(lift_m):
        capped = with_lift_profile(model, lift_m)
        curtain = capped.with_(flow=replace(capped.flow, port_limited=False))
        return [simulate_two_zone(m, 8.0, options=options, flows=False).mixing_degree
                for m in (capped, curtain)]

    a, b = both(6e-3)
    assert a == b
    a, b = both(8e-3)
    assert abs(a / b - 1) < 1e-5
    a, b = both(12e-3)
    assert abs(a / b - 1) > 0.05
