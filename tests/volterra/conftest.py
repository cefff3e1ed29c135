"""Fixtures of the Volterra tests: the actuator at the foundation's operating point."""

import pytest

from camless.actuator.nonlinear import NonlinearActuator
from camless.actuator.params import InnerLoop, load_table_3_1
from camless.volterra.taylor import polynomial_system


@pytest.fixture(scope="session")
def actuator(repo):
    params = load_table_3_1(repo / "data/actuator/table_3_1.csv")
    return NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), k_tanh=1000.0)


@pytest.fixture(scope="session")
def poly4(actuator):
    return polynomial_system(actuator, order=4)


@pytest.fixture(scope="session")
def poly6(actuator):
    """Order 6: order-4 spectra with the tail check (orders 5 and 6)."""
    return polynomial_system(actuator, order=6)
