"""Shared fixtures: repository paths."""

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

# numba's cache outside the source tree, as in the workflow (workflow/rules/common.smk)
os.environ.setdefault("NUMBA_CACHE_DIR", str(REPO / ".snakemake" / "numba-cache"))


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO
