"""The identification figures build from arrays with nothing clipped (data in, Figure out)."""

import numpy as np
from ident_systems import true_model

from camless.plots import identification as plots
from camless.plots import layout_problems


def test_every_figure_builds_without_layout_problems():
    f = np.linspace(1, 100, 20)
    g = np.linspace(-100, 100, 21)
    F1, F2 = np.meshgrid(g, g, indexing="ij")
    figs = []
    for s in ("wiener", "hammerstein"):
        m = true_model(s)
        figs.append(plots.fig_3_10_11_gfrfs(f, m.gfrf(f), g, g, m.gfrf(F1, F2) * 1e-3,
                                            m.gfrf(F1, F2, np.full_like(F1, 25.0)) * 1e-6, 25.0,
                                            s.capitalize()))
    ff = np.tile(f, 2)
    aa = np.repeat([0.5e-3, 1.25e-3], f.size)
    rng = np.random.default_rng(0)
    Y = {k: rng.normal(size=(ff.size, 5)) + 1j for k in ("measured", "wiener", "hammerstein",
                                                         "analytic")}
    Y["analytic"][3] = np.nan
    keep = np.ones(ff.size, bool)
    keep[5:8] = False                               # tones without a record leave a gap
    Y = {k: v[keep] for k, v in Y.items()}
    err = {k: np.full(5, 0.1) for k in ("wiener", "hammerstein", "analytic")}
    figs.append(plots.fig_3_12_spectra(ff[keep], np.array([0.5e-3, 1.25e-3]), aa[keep], Y, err))
    figs.append(plots.fig_validation_curve(np.arange(1, 7), np.logspace(0, -2, 6),
                                           np.logspace(0, -1.8, 6), 3))
    for fig in figs:
        assert layout_problems(fig) == []
