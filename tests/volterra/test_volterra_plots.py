"""The Volterra figures build from arrays (data in, Figure out)."""

import numpy as np
from matplotlib.figure import Figure

from camless.plots import layout_problems
from camless.plots import volterra as plots


def test_every_figure_builds_from_arrays(actuator):
    rng = np.random.default_rng(0)
    f = np.arange(1.0, 11.0)
    Y = rng.normal(size=(3, 10, 6)) + 1j * rng.normal(size=(3, 10, 6))
    valid = np.ones((3, 10), bool)
    valid[2, 4] = False
    amps = np.array([0.5, 1.25, 1.75]) * 1e-3
    g = np.linspace(-10, 10, 11)
    h = rng.normal(size=(11, 11)) + 1j
    figs = [
        plots.fig_3_1_output_dft(f, Y[1], valid[1], 1.25e-3),
        plots.fig_3_5_gfrfs(f, Y[0, :, 1], g, g, h, h, 25.0),
        plots.fig_3_6_spectra(f, Y[1, :, :5], valid[2], Y[1], valid[1], 1.25e-3,
                              error_estimate=np.abs(Y[0, :, :5]) * 0.1,
                              meets_target=np.abs(Y[0, :, :5]) > 0.5, order=np.full(10, 6),
                              Y_sim_alt=Y[0], alt_label="alt", target=0.05),
        plots.fig_3_7_fundamental(f, amps, Y, valid, Y, valid, np.abs(Y) * 0.05,
                                  np.abs(Y) > 0.3),
        plots.fig_order_errors(np.arange(1, 7), np.arange(5), rng.uniform(size=(6, 5)),
                               rng.uniform(size=(6, 5)), np.full((6, 5), 3), 1.25e-3, 0.05),
    ]
    xs = np.linspace(-1e-3, 1e-3, 21)
    pc = np.linspace(0.2e6, 3.4e6, 15)
    X, P = np.meshgrid(xs, pc - actuator.eq.p_ceq, indexing="ij")
    figs.append(plots.fig_3_8_orifice(xs, pc, actuator.flow(X, P),
                                      actuator.with_orifice("sharp").flow(X, P),
                                      actuator.eq.p_ceq,
                                      [("A = 1.25 mm (valid tones)", -2e-4, 3e-4, 2.2e6, 2.9e6)]))
    figs[1] = plots.fig_3_5_gfrfs(f, Y[0, :, 1], g, g, h, h, 25.0,
                                  antidiagonal=(f, np.linspace(0, 1, f.size)))
    for fig in figs:
        assert isinstance(fig, Figure) and fig.axes
        assert layout_problems(fig) == []  # not blank, no text outside the canvas


def test_withheld_tones_are_shaded_and_labelled():
    f = np.arange(1.0, 21.0)
    Y = np.ones((20, 5), complex)
    valid = np.ones(20, bool)
    valid[5:9] = False
    fig = plots.fig_3_6_spectra(f, Y, valid, Y, np.ones(20, bool), 1.25e-3,
                                error_estimate=np.full((20, 5), 0.01),
                                meets_target=np.ones((20, 5), bool), order=np.full(20, 4))
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "withheld: series cannot be summed" in labels
    assert "estimated truncation error" in labels
    assert layout_problems(fig) == []
