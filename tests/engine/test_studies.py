"""Valve-timing studies, sensitivity and claims computed from simulation results."""

import numpy as np
import pytest

from camless.engine.claims import (
    asynchronous_intake_claim,
    eta_monotone_claim,
    eta_proportional_claim,
    exhaust_retard_claims,
    intake_retard_claim,
    mixed_zone_onset_claim,
)
from camless.engine.studies import (
    apply_case,
    run_case,
    sensitivity_grid,
    studies_from_config,
    summarize,
    with_lift_profile,
)


@pytest.fixture(scope="module")
def studies(model):
    from pathlib import Path

    import yaml
    cfg = yaml.safe_load((Path(__file__).resolve().parents[2] / "config.yaml").read_text())
    return studies_from_config(cfg["engine"]["studies"])


def test_cases_from_config(studies, model):
    names = {s: [c.name for c in cs] for s, cs in studies.items()}
    assert names["intake_timing"] == ["advance", "nominal", "retard"]
    retard = next(c for c in studies["intake_timing"] if c.name == "retard")
    m = apply_case(model, retard)
    for v0, v1 in zip(model.valves, m.valves, strict=True):
        d = 10.0 if v0.kind == 0 else 0.0
        assert v1.open_cad == v0.open_cad + d and v1.close_cad == v0.close_cad + d
    asy = next(c for c in studies["intake_sync"] if c.name == "asynchronous")
    m = apply_case(model, asy)
    by = {v.name: v for v in m.valves}
    assert by["intake_2"].open_cad == 52.0 and by["intake_2"].close_cad == 180.0
    assert by["intake_1"].open_cad == 32.0


def test_with_lift_profile(model):
    m = with_lift_profile(model, 10e-3, 20.0)
    assert all(v.max_lift_m == 10e-3 and v.ramp_cad == 20.0 for v in m.valves)
    with pytest.raises(ValueError):
        with_lift_profile(model, None, 100.0)


def test_thesis_conclusions_hold_for_nominal_profile(model, options, studies, config):
    eta = config["engine"]["twozone"]["eta"]
    s = {c.label: summarize(run_case(model, c, eta, options, flows=False))
         for cs in studies.values() for c in cs}
    assert intake_retard_claim(s["intake_timing/nominal"].mixing_degree,
                               s["intake_timing/retard"].mixing_degree).holds
    ex = exhaust_retard_claims(s["exhaust_timing/nominal"].mixing_degree,
                               s["exhaust_timing/retard"].mixing_degree,
                               s["exhaust_timing/nominal"].m2_ivo_kg,
                               s["exhaust_timing/retard"].m2_ivo_kg,
                               s["exhaust_timing/nominal"].T2_ivo_K,
                               s["exhaust_timing/retard"].T2_ivo_K)
    assert all(c.holds for c in ex)
    assert asynchronous_intake_claim(s["intake_sync/synchronous"].m2_ivc_kg,
                                     s["intake_sync/asynchronous"].m2_ivc_kg).holds
    # intake shifts leave the state at IVO of the residual... only the IVO angle changes
    assert s["intake_timing/retard"].ivo_cad == 42.0


def test_sensitivity_grid_skips_infeasible_profiles(model, options, studies):
    cases = studies["intake_sync"]
    grid = sensitivity_grid(model, cases, 8.0, [6e-3, 10e-3], [20.0, 70.0], options)
    assert grid.labels == ["intake_sync/synchronous", "intake_sync/asynchronous"]
    np.testing.assert_array_equal(grid.feasible, [[True, False], [True, False]])
    assert grid.status[0][0] == "ok" and grid.status[1][1].startswith("infeasible: ")
    for k, v in grid.values.items():
        assert v.shape == (2, 2, 2)
        assert np.isfinite(v[:, 0]).all() and np.isnan(v[:, 1]).all(), k
    # each cell is the two-zone run of that profile and case
    direct = summarize(run_case(with_lift_profile(model, 10e-3, 20.0), cases[1], 8.0, options,
                                flows=False))
    assert grid.values["m2_ivc_kg"][1, 0, 1] == direct.m2_ivc_kg
    assert grid.values["mixing_degree"][1, 0, 1] == direct.mixing_degree


def test_sensitivity_grid_reports_solver_failures(model, studies):
    from camless.engine.solver import SolverOptions

    grid = sensitivity_grid(model, studies["intake_sync"][:1], 8.0, [8e-3], [30.0],
                            SolverOptions(max_steps=100))
    assert grid.feasible[0, 0] and np.isnan(grid.values["mixing_degree"]).all()
    assert "intake_sync/synchronous" in grid.status[0][0] and "CAD" in grid.status[0][0]


def test_calibrated_engine_from_config(tmp_path, root, config):
    from camless.artifacts import ArtifactError, Data, write_artifact
    from camless.engine.calibration import calibrated_engine_from_config

    eng = config["engine"]
    path = tmp_path / "calibration.h5"
    write_artifact(path, stage="engine_calibration", params={"x": 1},
                   data={"Cd": Data(0.81, "1"), "alpha": Data(2.3, "1")})
    e = calibrated_engine_from_config(eng, path, root)
    assert (e.model.flow.Cd, e.model.heat.alpha) == (0.81, 2.3) == (e.Cd, e.alpha)
    assert e.options.rtol == eng["solver"]["rtol"] and len(e.calibration_sha256) == 64
    write_artifact(tmp_path / "other.h5", stage="engine_eta_sweep", params={},
                   data={"Cd": Data(0.81, "1")})
    with pytest.raises(ArtifactError, match="other.h5"):
        calibrated_engine_from_config(eng, tmp_path / "other.h5", root)


def test_claim_functions_can_fail():
    assert not intake_retard_claim(0.05, 0.04).holds
    assert intake_retard_claim(0.05, 0.06).value == pytest.approx(1.2)
    ex = exhaust_retard_claims(0.05, 0.06, 30e-6, 31e-6, 700.0, 690.0)
    assert [c.holds for c in ex] == [True, False, True]
    assert not asynchronous_intake_claim(28e-6, 29e-6).holds
    assert not eta_monotone_claim([0, 1, 2], [0.0, 0.01, 0.005]).holds
    assert eta_monotone_claim(np.array([1.0, 2.0]), np.array([0.01, 0.02])).value == \
        pytest.approx(0.01)
    # proportionality: exact lines hold, a 1e-3 bend or mixing at eta = 0 does not
    etas = np.array([0.0, 2.0, 8.0, 32.0])
    line = eta_proportional_claim(etas, 0.0069 * etas)
    assert line.holds and line.value < 1e-14
    bent = eta_proportional_claim(etas, 0.0069 * etas * (1 + 1e-3 * etas / 32))
    assert not bent.holds and 1e-4 < bent.value < 1e-3
    assert not eta_proportional_claim(etas, 0.0069 * etas + np.array([1e-3, 0, 0, 0])).holds
    with pytest.raises(ValueError):
        eta_proportional_claim([0.0, 8.0], [0.0, 0.05])


def test_mixed_zone_onset_claim_reads_the_first_angle_over_the_threshold():
    theta = np.arange(30.0, 60.0)
    m_cyl = np.full(theta.size, 3e-4)
    m1 = np.where(theta >= 44.0, 3e-4 * (theta - 43.0) / 100, 0.0)
    c = mixed_zone_onset_claim(theta, m1, m_cyl, 32.0)
    assert c.value == 44.0 and c.holds
    assert mixed_zone_onset_claim(theta, m1, m_cyl, 32.0, fraction=0.05).value == 48.0
    empty = mixed_zone_onset_claim(theta, 0 * m1, m_cyl, 32.0)
    assert np.isnan(empty.value) and not empty.holds
