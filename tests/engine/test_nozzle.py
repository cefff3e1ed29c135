"""The real-gas isentropic nozzle of the Cantera reference (camless.engine.nozzle): its table
against direct Cantera evaluation, its constant-gamma limit (2.12) and its physics."""

import numpy as np
import pytest

from camless.engine.cantera_reference import constant_property_gas, variable_property_gas
from camless.engine.nozzle import (
    build_nozzle_table,
    choked_pressure_ratio,
    isentropic_flux_function,
    isentropic_mass_flux,
)
from camless.engine.valves import critical_pressure_ratio, flow_function


@pytest.fixture(scope="module")
def air():
    return variable_property_gas()


@pytest.fixture(scope="module")
def air_table(air):
    return build_nozzle_table(air)


@pytest.fixture(scope="module")
def constant_gas(model):
    return constant_property_gas(model.gas.R_J_per_kgK, model.gas.gamma)


@pytest.fixture(scope="module")
def constant_table(constant_gas):
    return build_nozzle_table(constant_gas)


def _random_points(table, n, seed):
    """(T0, r) over the table: uniform r in [0, 1) (about half choked) plus points near r = 1
    (1 - r down to 1e-5; closer, the direct evaluation itself loses digits to h0 - h_t)."""
    rng = np.random.default_rng(seed)
    T0 = rng.uniform(*table.T_range_K, n)
    r = rng.uniform(0.0, 1.0, n)
    r[: n // 5] = 1.0 - 10.0 ** rng.uniform(-5.0, -1.0, n // 5)
    return T0, r


def test_constant_property_nozzle_is_the_constant_gamma_orifice(model, constant_gas,
                                                               constant_table):
    """Direct Cantera nozzle and its table reduce to (2.12) with the model's gamma."""
    gamma, r_lin = model.gas.gamma, model.flow.linear_pressure_ratio
    assert choked_pressure_ratio(constant_gas, 700.0) == pytest.approx(
        critical_pressure_ratio(gamma), rel=1e-12)
    for T0, r in ((300.0, 0.2), (800.0, 0.6), (1500.0, 0.95), (500.0, 0.999)):
        assert isentropic_flux_function(constant_gas, T0, r) == pytest.approx(
            flow_function(r, gamma, 1.0), rel=1e-9)
    T0, r = _random_points(constant_table, 2000, seed=1)
    r[:100] = np.linspace(r_lin, 1.0, 100)  # the linear end
    for a, b in zip(T0, r, strict=True):
        exact = flow_function(b, gamma, r_lin)
        assert abs(constant_table.psi(a, b, r_lin) - exact) <= 1e-6 * max(exact, 1e-3)


def test_nozzle_table_matches_direct_cantera(air, air_table):
    T0, r = _random_points(air_table, 400, seed=2)
    T0[:40] = np.linspace(995.0, 1250.0, 40)  # where the throat crosses the NASA mid temperature
    assert np.mean(r <= 0.53) > 0.3  # plenty of choked points
    err = [abs(air_table.psi(a, b) - isentropic_flux_function(air, a, b))
           / isentropic_flux_function(air, a, b) for a, b in zip(T0, r, strict=True)]
    assert max(err) < 1e-6


def test_nozzle_table_regularization_matches_the_model_rule(air, air_table):
    r_lin = 0.995
    for T0 in (300.0, 800.0, 1100.0):
        at_lin = isentropic_flux_function(air, T0, r_lin)
        for r in (0.996, 0.999, 1.0):
            assert air_table.psi(T0, r, r_lin) == pytest.approx(
                at_lin * (1.0 - r) / (1.0 - r_lin), rel=1e-6, abs=1e-12)
            assert isentropic_flux_function(air, T0, r, r_lin=r_lin) == pytest.approx(
                at_lin * (1.0 - r) / (1.0 - r_lin), rel=1e-12, abs=1e-15)


def test_choked_flux_of_variable_air_vs_constant_gamma(air, air_table):
    """Choked Psi* of NASA air sits between the constant-gamma values at the stagnation and the
    throat gamma: at 300 K that brackets 1.40 (gamma 1.399..1.402), at 800 K gamma falls to
    1.35-1.37 and Psi* is about 1 % below the gamma = 1.4 value, with r* above 0.5283."""
    psi_14 = flow_function(0.0, 1.4, 1.0)

    def gamma_at(T):
        air.TP = T, 1e5
        return air.cp_mass / air.cv_mass

    psi = {}
    for T0 in (300.0, 800.0):
        r_star = choked_pressure_ratio(air, T0)
        psi[T0] = isentropic_flux_function(air, T0, 0.0)
        assert air_table.psi(T0, 0.1) == pytest.approx(psi[T0], rel=1e-8)
        # Psi* is the maximum over the throat pressure
        for dr in (-1e-3, 1e-3):
            assert isentropic_flux_function(air, T0, r_star + dr, r_star=0.0) < psi[T0]
        g0 = gamma_at(T0)
        gt = gamma_at(T0 * 2.0 / (g0 + 1.0))  # throat temperature at the choke
        lo, hi = sorted((flow_function(0.0, g0, 1.0), flow_function(0.0, gt, 1.0)))
        assert lo < psi[T0] < hi
    assert abs(psi[300.0] / psi_14 - 1.0) < 5e-4
    assert 0.985 < psi[800.0] / psi_14 < 0.995
    assert choked_pressure_ratio(air, 800.0) > critical_pressure_ratio(1.4)
    assert psi[800.0] < psi[300.0]


@pytest.mark.parametrize("T0", [300.0, 800.0, 1600.0])
def test_mass_flux_is_monotone_in_pressure_ratio(air, air_table, T0):
    """G non-decreasing as p_d / p0 decreases: direct (unregularized) and table (regularized)."""
    r = np.linspace(0.0, 1.0, 401)
    p0 = 3e5
    direct = np.array([isentropic_mass_flux(air, T0, p0, x * p0) for x in r])
    table = np.array([air_table.psi(T0, x, 0.995) for x in r])
    assert np.all(np.diff(direct) <= 1e-12 * direct.max())
    assert np.all(np.diff(table) <= 1e-12 * table.max())
    assert direct[-1] == 0.0 and table[-1] == 0.0
    # ideal gas: G scales with p0 at fixed r
    assert isentropic_mass_flux(air, T0, 2 * p0, 0.7 * 2 * p0) == pytest.approx(
        2 * isentropic_mass_flux(air, T0, p0, 0.7 * p0), rel=1e-10)


def test_nozzle_table_range_check(air):
    narrow = build_nozzle_table(air, (400.0, 900.0), dT_K=50.0, n_x=11)
    with pytest.raises(ValueError, match="outside the nozzle table"):
        narrow.psi(300.0, 0.5)
