"""The Volterra figures build from arrays (data in, Figure out)."""

import numpy as np
import pytest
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
        plots.fig_3_6_spectra(f, Y[1, :, :5], valid[1], Y[1], valid[1], 1.25e-3, Y[0], "alt"),
        plots.fig_3_7_fundamental(f, amps, Y, valid, Y, valid),
    ]
    xs = np.linspace(-1e-3, 1e-3, 21)
    pc = np.linspace(0.2e6, 3.4e6, 15)
    X, P = np.meshgrid(xs, pc - actuator.eq.p_ceq, indexing="ij")
    figs.append(plots.fig_3_8_orifice(xs, pc, actuator.flow(X, P),
                                      actuator.with_orifice("sharp").flow(X, P),
                                      actuator.eq.p_ceq,
                                      [("A", -2e-4, 3e-4, 2.2e6, 2.9e6)]))
    for fig in figs:
        assert isinstance(fig, Figure) and fig.axes
    for fig in figs[:-1]:
        assert layout_problems(fig) == []


@pytest.mark.xfail(strict=True, reason="Fig. 3.8's title is clipped at the right edge "
                   "(issue #7 item 3); remove this mark with the fix")
def test_fig_3_8_fits_the_canvas(actuator):
    xs = np.linspace(-1e-3, 1e-3, 21)
    pc = np.linspace(0.2e6, 3.4e6, 15)
    X, P = np.meshgrid(xs, pc - actuator.eq.p_ceq, indexing="ij")
    fig = plots.fig_3_8_orifice(xs, pc, actuator.flow(X, P),
                                actuator.with_orifice("sharp").flow(X, P), actuator.eq.p_ceq,
                                [("A", -2e-4, 3e-4, 2.2e6, 2.9e6)])
    assert layout_problems(fig) == []
