"""Fixtures of the identification tests (systems in ident_systems.py)."""

import pytest


@pytest.fixture(params=["wiener", "hammerstein"])
def structure(request):
    return request.param
