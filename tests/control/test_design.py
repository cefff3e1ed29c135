"""Pole-placement designs: closed-loop eigenvalues, zero steady-state error on a linear plant,
and a bad design stops with a clear error and writes no artifact."""

import runpy
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from camless.control import cases
from camless.control.design import (
    DesignError,
    analyse,
    closed_loop_eigenvalues,
    controller_data,
    controller_from_artifact,
    pole_placement_design,
)
from camless.control.internal_model import InternalModel


def test_eigenvalues_are_the_placed_and_observer_poles(designs, dmodel):
    c = designs["high_order"]
    dt = c.dt_s
    Phi, Gam = dmodel.discrete(dt)
    ev = closed_loop_eigenvalues(c, c.omega_grid[0], Phi, Gam, dmodel.C)
    want = np.exp(np.concatenate([c.parameters["state_feedback_poles_continuous"],
                                  c.parameters["observer_poles_continuous"]]) * dt)
    np.testing.assert_allclose(np.sort_complex(ev), np.sort_complex(want), atol=1e-7)
    assert np.max(np.abs(ev)) < 1


def _linear_loop(ctrl, Phi, Gam, C, r):
    """Discrete linear plant in the loop (exact ZOH), returns the error sequence [mm]."""
    Ac, Bc, Cc, _ = ctrl.matrices(ctrl.omega_grid[0])
    x = np.zeros(Phi.shape[0])
    xc = np.zeros(Ac.shape[0])
    e = np.empty(r.size)
    for k in range(r.size):
        e[k] = r[k] - C[0] @ x
        u = Cc[0] @ xc
        xc = Ac @ xc + Bc[:, 0] * e[k]
        x = Phi @ x + Gam[:, 0] * u
    return e


def test_zero_steady_state_error_on_the_linear_plant(designs, dmodel):
    """Low-order IM (0, +-j w1) against r = offset + cos(w1 t) on the linear plant: e -> 0."""
    c = designs["low_order"]
    Phi, Gam = dmodel.discrete(c.dt_s)
    t = np.arange(30000) * c.dt_s
    r = 0.3 + np.cos(2 * np.pi * 10 * t + 0.4)  # mm, with an offset the integrator must take
    e = _linear_loop(c, Phi, Gam, dmodel.C, r)
    assert np.max(np.abs(e[:2000])) > 0.05                      # a real transient ...
    assert np.max(np.abs(e[-2000:])) < 1e-9                     # ... that vanishes
    # not at a frequency the internal model lacks
    e2 = _linear_loop(c, Phi, Gam, dmodel.C, np.cos(2 * np.pi * 20 * t))
    assert np.max(np.abs(e2[-2000:])) > 1e-2


def test_every_stored_design_is_stable_on_the_linearized_plant(designs, actuator, settings):
    Pp = cases.plant_linear(actuator, 1.0 / settings["sample_rate_Hz"])
    f = np.linspace(0.5, 4990.0, 2000)
    for name in ("low_order", "high_order", "tv_low_order", "tv_high_order"):
        res = analyse(designs[name], *Pp, f)
        assert np.all(res["spectral_radius"] < 1), name
        assert np.all(res["peak_f1"] < 3), name


def test_unstable_pole_placement_is_refused(dmodel):
    with pytest.raises(DesignError, match="did not reach|unstable|max"):
        pole_placement_design(dmodel, InternalModel.low_order(), 2 * np.pi * 10, 1e-4,
                              -5.0, 200.0, "bad")


def test_controller_round_trip(designs, tmp_path):
    from camless.artifacts import read_artifact, write_artifact

    c = designs["tv_high_order"]
    write_artifact(tmp_path / "c.h5", stage="test", params={}, data=controller_data(c))
    back = controller_from_artifact(read_artifact(tmp_path / "c.h5"))
    w = c.omega_grid[1] * 1.01
    for a, b in zip(c.matrices(w), back.matrices(w), strict=True):
        np.testing.assert_array_equal(a, b)


def _run_design_script(repo, tmp_path, control):
    outs = [tmp_path / f"design_{n}.h5" for n in cases.DESIGNS]
    science = {"inner_loop": {"k_st_A_per_m": 100.0, "x_peq_mm": 2.0}, "k_tanh_per_m": 1000.0,
               "control": control}
    fake = SimpleNamespace(input=SimpleNamespace(table=str(repo / "data/actuator/table_3_1.csv")),
                           output=[str(p) for p in outs], log=[str(tmp_path / "d.log")],
                           rule="control_designs", params=SimpleNamespace(science=science,
                                                                          code="test"))
    runpy.run_path(str(repo / "workflow/scripts/control_designs.py"),
                   init_globals={"snakemake": fake})
    return outs


@pytest.mark.slow
def test_design_stage_writes_every_artifact(repo, tmp_path, settings):
    outs = _run_design_script(repo, tmp_path, dict(settings, analysis={
        "f_max_Hz": 4990.0, "n_frequencies": 500, "bode_f_max_Hz": 50.0,
        "bode_n_frequencies": 200}))
    assert all(p.exists() for p in outs)


@pytest.mark.parametrize("bad", ["unstable", "infeasible"])
def test_design_stage_stops_and_writes_nothing(repo, tmp_path, settings, bad):
    ctl = yaml.safe_load(yaml.safe_dump(settings))
    if bad == "unstable":
        ctl["stabilizer"]["im_decay_per_s"] = -5.0
        match = "did not reach"
    else:
        ctl["scheduling"]["sigma_per_s"] = 5000.0  # beyond what the LMIs can certify
        match = "LMI|decay"
    with pytest.raises(DesignError, match=match):
        _run_design_script(repo, tmp_path, ctl)
    assert not any(Path(p).exists() for p in tmp_path.glob("design_*.h5"))


def test_identified_model_realization_recovers_a_known_transfer_function(dmodel):
    """c1 G(s) from poles/zeros/gain (the identified model's form) against the analytic model."""
    from scipy.signal import ss2zpk

    from camless.control.design_model import identified_design_model

    z, p, k = ss2zpk(dmodel.A, dmodel.B, dmodel.C, np.zeros((1, 1)))
    idm = identified_design_model(z, p, k, "test")
    f = np.array([0.1, 5.0, 25.0, 100.0, 900.0])
    np.testing.assert_allclose(idm.frequency_response(f), dmodel.frequency_response(f),
                               rtol=1e-8)
    with pytest.raises(ValueError, match="left half-plane"):
        identified_design_model([], [1.0, -2.0], 1.0, "unstable")
