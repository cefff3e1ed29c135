"""Shared fixtures: the thesis engine built from the shipped ``engine:`` section of config.yaml."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from camless.engine.params import model_from_config
from camless.engine.solver import SolverOptions

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config.yaml").read_text())


def engine_config() -> dict:
    """A deep copy of the shipped ``engine:`` section."""
    return copy.deepcopy(CONFIG["engine"])


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def model():
    return model_from_config(engine_config(), ROOT)


@pytest.fixture(scope="session")
def options() -> SolverOptions:
    s = CONFIG["engine"]["solver"]
    return SolverOptions.from_config(s)


@pytest.fixture
def config() -> dict:
    """A deep copy of the whole shipped config (mutable per test)."""
    return copy.deepcopy(CONFIG)
