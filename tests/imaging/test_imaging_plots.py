"""The imaging figures build from the default run without layout problems."""

import numpy as np

from camless.plots import layout_problems
from camless.plots.imaging import plot_intensities, plot_segmentation, plot_temperatures


def test_figures(engine, default_run):
    fs, truth, seg, routes, zi, thermo = default_run
    idx = [10, 20, 30, 40]
    fig = plot_segmentation(fs.crank_angle_cad[idx], fs.frames[idx], seg.labels[idx])
    assert layout_problems(fig) == []
    fig = plot_intensities(fs.crank_angle_cad, {"dense": zi.dense, "sparse": zi.sparse,
                                                "mixed": zi.mixed, "piston": zi.piston},
                           engine.angles, np.linspace(1, 0.94, 5))
    assert layout_problems(fig) == []
    T1 = engine.table.curves("T1_K", np.array([routes["temperature"].eta, 8.0]))
    fig = plot_temperatures(fs.crank_angle_cad, thermo.T1_K, thermo.T2_K, engine.angles, T1[0],
                            engine.table.T2_K[0], routes["temperature"].eta, T1[1], 8.0,
                            {k: (v.eta, v.lo, v.hi) for k, v in routes.items()}, 8.0)
    assert layout_problems(fig) == []
