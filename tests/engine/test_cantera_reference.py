"""The Cantera reference engine: independent of our equations, and the calibration against it."""

import numpy as np
import pytest

from camless.engine.calibration import calibrate_cd_alpha
from camless.engine.cantera_reference import (
    constant_property_gas,
    simulate_cantera,
    variable_property_gas,
    woschni_heat_transfer_coefficient,
)
from camless.engine.heat_transfer import woschni_coefficient
from camless.engine.nozzle import build_nozzle_table
from camless.engine.single_zone import simulate_single_zone
from camless.engine.solver import SolverOptions

TIGHT = SolverOptions(rtol=1e-10, atol_rel=1e-12)


@pytest.fixture(scope="module")
def constant_ref(model):
    return simulate_cantera(model, "constant")


@pytest.fixture(scope="module")
def variable_ref(model):
    return simulate_cantera(model, "variable")


@pytest.fixture(scope="module")
def air():
    return variable_property_gas()


def test_constant_property_gas_has_requested_R_and_gamma():
    g = constant_property_gas(287.0, 1.35)
    g.TP = 900.0, 1e5
    assert g.cp_mass / g.cv_mass == pytest.approx(1.35, rel=1e-12)
    assert g.P / (g.density * g.T) == pytest.approx(287.0, rel=1e-12)


def test_variable_property_gas_really_varies():
    g = variable_property_gas()
    gammas = []
    for T in (300.0, 1100.0):
        g.TP = T, 1e5
        gammas.append(g.cp_mass / g.cv_mass)
    assert gammas[0] == pytest.approx(1.40, abs=0.005)
    assert gammas[0] - gammas[1] > 0.05


def test_constant_properties_agree_with_single_zone(model, constant_ref):
    ours = simulate_single_zone(model, constant_ref.theta_cad, options=TIGHT)
    ref = constant_ref
    np.testing.assert_allclose(ours.V_m3, ref.V_m3, rtol=1e-6)
    for a, b in ((ours.p_Pa, ref.p_Pa), (ours.T_K, ref.T_K), (ours.m_kg, ref.m_kg)):
        assert np.max(np.abs(a - b)) / np.max(np.abs(b)) < 1e-4


def test_variable_properties_differ_from_single_zone(model, variable_ref):
    ours = simulate_single_zone(model, variable_ref.theta_cad, options=TIGHT)
    ref = variable_ref
    dT = np.max(np.abs(ours.T_K - ref.T_K)) / np.max(ref.T_K)
    dp = np.max(np.abs(ours.p_Pa - ref.p_Pa)) / np.max(ref.p_Pa)
    assert dT > 0.01 and dp > 0.01
    # ... but they describe the same engine
    assert dT < 0.15 and dp < 0.15
    assert ref.gamma.min() < 1.34 and ref.gamma.max() > 1.39


def test_calibration_recovers_constant_property_reference(model, constant_ref):
    ref = constant_ref
    cal = calibrate_cd_alpha(model.with_(Cd=0.6, alpha=1.0), ref.theta_cad, ref.p_Pa, ref.T_K,
                             ref.m_kg, window_cad=(-200.0, 200.0), options=TIGHT)
    assert cal.Cd == pytest.approx(model.flow.Cd, rel=1e-3)
    assert cal.alpha == pytest.approx(model.heat.alpha, rel=1e-3)


def test_calibration_against_variable_properties_lands_near_thesis_values(model, variable_ref):
    """Reference run with the thesis's C_d = 0.85, alpha = 2.00; our constant-gamma model fitted
    to it from (0.6, 1.0) lands near them, and the fit improves every signal."""
    ref = variable_ref
    cal = calibrate_cd_alpha(model, ref.theta_cad, ref.p_Pa, ref.T_K, ref.m_kg,
                             window_cad=(-200.0, 200.0), initial_guess=(0.6, 1.0))
    assert cal.Cd == pytest.approx(0.85, abs=0.03)
    assert cal.alpha == pytest.approx(2.0, abs=0.3)
    for k in ("p", "T", "m"):
        assert cal.rms_rel[k] < cal.rms_rel_initial[k]
        assert cal.rms_rel[k] < 0.01


# -- independent Woschni (2.9) ---------------------------------------------------------------------


def test_reference_woschni_agrees_with_model_correlation(model):
    g = model.heat
    for p, T in ((5e4, 320.0), (1.2e6, 1100.0), (2e5, 700.0)):
        ours = woschni_coefficient(g.alpha, model.geometry.bore_m, p, T,
                                   model.characteristic_velocity_m_s, g.pressure_unit_Pa)
        ref = woschni_heat_transfer_coefficient(g.alpha, model.geometry.bore_m, p, T,
                                                model.characteristic_velocity_m_s,
                                                g.pressure_unit_Pa)
        assert ref == pytest.approx(ours, rel=1e-13)


# -- real-gas isentropic nozzle -------------------------------------------------------------------


def test_variable_property_gas_is_continuous_at_the_nasa_mid_temperature(air):
    vals = []
    for T in (1000.0 - 1e-7, 1000.0 + 1e-7):
        air.TP = T, 1e5
        vals.append((air.enthalpy_mass, air.entropy_mass))
    assert abs(vals[1][0] - vals[0][0]) < 1e-3  # air.yaml as shipped: 0.14 J/kg
    assert abs(vals[1][1] - vals[0][1]) < 1e-6  # air.yaml as shipped: 4e-4 J/(kg K)


@pytest.fixture(scope="module")
def constant_table(model):
    return build_nozzle_table(constant_property_gas(model.gas.R_J_per_kgK, model.gas.gamma))


def test_reference_rejects_a_nozzle_table_of_another_gas(model, constant_table):
    with pytest.raises(ValueError, match="different gas"):
        simulate_cantera(model, "variable", nozzle=constant_table)
