"""Every stored design is stable on the "experiment" plant too: the identification strand's
perturbed stand-in (friction, leakage, parameter errors) with its sensor chain."""

import numpy as np
import pytest
import yaml

from camless.actuator.linear import linearize
from camless.control import cases
from camless.control.closed_loop import simulate
from camless.control.design import analyse
from camless.control.design_model import analytic_design_model

experiment = pytest.importorskip("camless.actuator.experiment")


@pytest.fixture(scope="module")
def section(repo):
    cfg = yaml.safe_load((repo / "config.yaml").read_text())
    if "identification" not in cfg:
        pytest.skip("no identification.experiment section in config.yaml")
    return cfg["identification"]["experiment"], cfg["identification"]["seed"]


def test_designs_stable_on_the_perturbed_linearization(designs, actuator, section, settings):
    from camless.control.experiment_plant import experiment_plant

    plant, _, _ = experiment_plant(actuator, *section)
    lin = analytic_design_model(linearize(plant.params, plant.loop))
    Phi, Gam = lin.discrete(1.0 / settings["sample_rate_Hz"])
    f = np.linspace(0.5, 4990.0, 2000)
    for name in ("low_order", "high_order", "tv_low_order", "tv_high_order"):
        res = analyse(designs[name], Phi, Gam, lin.C, f)
        assert np.all(res["spectral_radius"] < 1), name


@pytest.mark.parametrize("case", ["stationary", "nonstationary"])
def test_designs_track_on_the_nonlinear_experiment_plant(designs, actuator, section, settings,
                                                         case):
    from camless.control.experiment_plant import experiment_plant

    plant, sensor, x0 = experiment_plant(actuator, *section)
    ref = cases.reference(settings, case)
    names = cases.STATIONARY if case == "stationary" else cases.TIME_VARYING
    for name in names:
        r = simulate(plant, designs[name], ref, n_sub=settings["plant_substeps"][plant.orifice],
                     sensor=sensor, x_init=x0, duration_s=3.0)
        assert r.status == 0, name
        late = r.t >= 2.0
        # bounded, decaying loop: the error stays a small fraction of the 1 mm swing
        assert np.max(np.abs(r.e[late])) < 0.25 * ref.amplitude_m, name
