"""Fig. 3.5(a) builds from arrays, marks the resonance and fits its canvas."""

import numpy as np

from camless.plots import layout_problems
from camless.plots.actuator import plot_h1


def test_h1_figure_marks_the_peak_and_fits():
    f = np.linspace(1.0, 100.0, 200)
    h1 = 1.0 / (1.0 - (f / 25.0) ** 2 + 0.5j * f / 25.0)
    fig = plot_h1(f, h1, f_res_hz=25.0)
    mag = fig.axes[0]
    assert any("25.00 Hz" in t.get_text() for t in mag.get_legend().get_texts())
    assert layout_problems(fig) == []
