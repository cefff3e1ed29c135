"""Fig. 3.5(a) of the actuator strand builds from arrays, every line labelled, nothing clipped."""

import numpy as np

from camless.plots import layout_problems
from camless.plots.actuator import plot_h1


def test_h1_figure_labels_every_line_and_fits():
    f = np.linspace(1.0, 100.0, 50)
    h1 = 1.0 / (1 - (f / 25.0) ** 2 + 0.7j * f / 25.0)
    fig = plot_h1(f, h1, 25.0)
    for ax in fig.axes:
        assert all(not line.get_label().startswith("_") for line in ax.lines)
    assert layout_problems(fig) == []
