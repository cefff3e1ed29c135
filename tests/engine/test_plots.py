"""The engine figures build from small arrays (content is checked by the stage tests)."""

import numpy as np
from matplotlib.figure import Figure

from camless.plots import layout_problems
from camless.plots.engine import (
    plot_calibration,
    plot_eta_sweep,
    plot_sensitivity,
    plot_valve_study,
)


def test_figures_build():
    th = np.linspace(-200, 520, 50)
    sig = {"p_Pa": np.full(50, 1e5), "T_K": np.full(50, 400.0), "m_kg": np.full(50, 3e-4)}
    fig = plot_calibration(th, np.zeros((4, 50)), ["intake_1", "intake_2", "exhaust_1",
                                                   "exhaust_2"], sig, sig, sig,
                           {"ref": "r", "fitted": "f", "initial": "i"}, (-200.0, 200.0))
    assert isinstance(fig, Figure) and len(fig.axes) == 4
    assert layout_problems(fig) == []
    T = np.vstack([np.full(50, 300.0), np.full(50, np.nan)])
    fig = plot_eta_sweep(th, np.array([0.0, 8.0]), np.array([0.0, 0.05]), T, T, (20.0, 190.0))
    assert isinstance(fig, Figure) and layout_problems(fig) == []
    arr = np.ones((2, 50))
    fig = plot_valve_study(th, ["a", "b"], ["intake_1", "exhaust_1"], np.zeros((2, 2, 50)),
                           arr, arr, arr * 300, arr * 600, np.array([0.05, 0.1]), "t",
                           (20.0, 200.0))
    assert len(fig.axes) == 6
    assert layout_problems(fig) == []
    holds = np.array([[[1.0, 0.0], [np.nan, 1.0]]])
    fig = plot_sensitivity(np.array([6.0, 8.0]), np.array([20.0, 30.0]), ["c"], holds)
    assert isinstance(fig, Figure) and layout_problems(fig) == []
