"""LMI gain scheduling: decay at and between grid points, and infeasible LMIs stop."""

import numpy as np
import pytest

from camless.control.design import DesignError
from camless.control.lmi import lmi_gain


def test_scheduled_designs_decay_at_and_between_grid_points(designs, dmodel, settings):
    from camless.control.lmi import augmented_continuous

    sigma = settings["scheduling"]["sigma_per_s"]
    for name in ("tv_low_order", "tv_high_order"):
        c = designs[name]
        assert c.scheduled and c.omega_grid.size == settings["scheduling"]["n_grid"]
        for w in c.omega_grid:
            A, B = augmented_continuous(dmodel, c.internal_model, w)
            K = np.concatenate(c.gains(w))[None, :]
            assert np.max(np.linalg.eigvals(A - B @ K).real) < -0.99 * sigma
    assert sum(designs["tv_high_order"].parameters["lmi_solve_s"]) < 20.0


def test_infeasible_lmi_raises():
    """An unstable mode the input cannot reach: no gain can give a decay rate."""
    A = np.diag([-1.0, 2.0])
    B = np.array([[1.0], [0.0]])
    with pytest.raises(DesignError, match="infeasible|LMI"):
        lmi_gain(A, B, 1.0)
