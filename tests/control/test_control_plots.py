"""Every control plot renders without clipped text or a blank canvas."""

import numpy as np

from camless.plots import control as plots
from camless.plots import layout_problems


def _side(n, T, F):
    rng = np.random.default_rng(0)
    return {"e": 1e-5 * rng.standard_normal(n), "u": 1e-3 * rng.standard_normal(n),
            "dft_u": np.abs(rng.standard_normal(F)) * 1e-4,
            "dft_e": np.abs(rng.standard_normal(F)) * 1e-6,
            "stft_u": np.abs(rng.standard_normal((T, F))) * 1e-4,
            "stft_e": np.abs(rng.standard_normal((T, F))) * 1e-6}


def test_every_figure_renders_cleanly():
    t = np.linspace(0, 5, 2000)
    r = 1e-3 * np.cos(2 * np.pi * 10 * t)
    f = np.linspace(0, 100, 101)
    lo, hi = _side(t.size, 3, f.size), _side(t.size, 3, f.size)
    figs = [
        plots.fig_4_2_stft_illustration(t, r, np.exp(-0.5 * ((t - 2.5) / 0.1) ** 2), 2.5),
        plots.fig_4_3_bode(f[1:], 1 / (1j * f[1:]), 2 / (1j * f[1:])),
        plots.fig_4_4_stationary(t, r, lo, hi, f, np.abs(f) * 1e-5, (4.5, 5.0), "title"),
        plots.fig_4_6_nonstationary(t, r, lo, hi, f, np.abs(f) * 1e-5, [(1, 1.5), (4.5, 5)],
                                    "title"),
        plots.fig_4_7_stft([1.0, 2.0, 3.0], f, lo, hi, [6.0, 7.0, 8.0]),
        plots.designs_figure(["a", "b"], [np.array([0.99 + 0.01j]), None], f[1:],
                             [np.ones(100), 0.5 * np.ones(100)]),
        plots.error_spectrum_figure(np.arange(5), np.ones(5), np.ones(5), np.ones(5) * 1e-3,
                                    np.ones(5) * 1e-3, np.ones(5), np.ones(5), "sharp"),
        plots.order_sweep_figure(np.arange(1, 5), [0, 50, 80, 90], [0, 30, 40, 45], 87, 79),
    ]
    for fig in figs:
        assert layout_problems(fig) == []
