"""Fixtures of the control tests: the actuator at the foundation's operating point, the analytic
design model and the shipped `control:` settings (shorter runs where a test needs them)."""

import copy

import pytest
import yaml

from camless.actuator.linear import linearize
from camless.actuator.nonlinear import NonlinearActuator
from camless.actuator.params import InnerLoop, load_table_3_1
from camless.control import cases
from camless.control.design_model import analytic_design_model


@pytest.fixture(scope="session")
def actuator(repo):
    params = load_table_3_1(repo / "data/actuator/table_3_1.csv")
    return NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), k_tanh=1000.0)


@pytest.fixture(scope="session")
def dmodel(actuator):
    return analytic_design_model(linearize(actuator.params, actuator.loop))


@pytest.fixture(scope="session")
def settings(repo):
    cfg = yaml.safe_load((repo / "config.yaml").read_text())["control"]
    cfg = copy.deepcopy(cfg)
    cfg["scheduling"]["n_between"] = 2
    cfg["design_model"] = "analytic"  # no identification run in the unit tests
    return cfg


@pytest.fixture(scope="session")
def designs(dmodel, settings):
    """Every design of camless.control.cases.DESIGNS on the analytic model."""
    return {name: cases.design(name, dmodel, settings)[0] for name in cases.DESIGNS}
