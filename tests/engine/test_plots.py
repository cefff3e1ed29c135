"""The engine figures build from small arrays, in the thesis's line styles (content is checked
by the stage tests)."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from camless.plots import layout_problems
from camless.plots.engine import (
    CASE_STYLES,
    plot_calibration,
    plot_eta_sweep,
    plot_sensitivity,
    plot_valve_study,
)

TH = np.linspace(-200, 520, 50)


def test_figures_build():
    sig = {"p_Pa": np.full(50, 1e5), "T_K": np.full(50, 400.0), "m_kg": np.full(50, 3e-4)}
    fig = plot_calibration(TH, np.zeros((4, 50)), ["intake_1", "intake_2", "exhaust_1",
                                                   "exhaust_2"], sig, sig, sig,
                           {"ref": "r", "fitted": "f", "initial": "i"}, (-200.0, 200.0))
    assert isinstance(fig, Figure) and len(fig.axes) == 4
    assert layout_problems(fig) == []
    T = np.vstack([np.full(50, 300.0), np.linspace(280.0, 320.0, 50)])
    fig = plot_eta_sweep(TH, np.array([0.0, 8.0]), np.array([0.0, 0.05]), T, T, (20.0, 190.0))
    assert isinstance(fig, Figure) and layout_problems(fig) == []


def _study(cases, panels):
    arr = np.ones((len(cases), 50))
    return plot_valve_study(TH, cases, ["intake_1", "exhaust_1"],
                            np.zeros((len(cases), 2, 50)), arr, arr, arr * 300, arr * 600,
                            np.linspace(0.05, 0.1, len(cases)), "t", (20.0, 200.0),
                            lift_panels=panels)


def test_valve_study_styles_follow_the_thesis_captions():
    """Figs. 2.12/2.13: nominal solid green, advance dashed blue, retard dash-dot red."""
    fig = _study(["advance", "nominal", "retard"], "by_kind")
    assert len(fig.axes) == 6 and layout_problems(fig) == []
    want = {"advance": ("tab:blue", "--"), "nominal": ("tab:green", "-"),
            "retard": ("tab:red", "-.")}
    from matplotlib.colors import to_hex
    for ax in fig.axes[2:]:
        lines = ax.get_lines()
        assert len(lines) == 3
        for line in lines:
            case = line.get_label().split(" ")[0]
            color, ls = want[case]
            assert to_hex(line.get_color()) == to_hex(color) and line.get_linestyle() == ls
    # every line of panel (a) is named in its legend
    for ax in fig.axes[:2]:
        texts = {t.get_text() for t in ax.get_legend().get_texts()}
        assert texts == {ln.get_label() for ln in ax.get_lines()} and len(texts) == 3


def test_valve_study_by_case_is_fig_2_14a():
    """Fig. 2.14: (a) synchronous left, asynchronous right; (b) solid blue / dash-dot red."""
    fig = _study(["synchronous", "asynchronous"], "by_case")
    assert layout_problems(fig) == []
    assert fig.axes[0].get_title() == "(a) synchronous valve timing"
    assert fig.axes[1].get_title() == "(a) asynchronous valve timing"
    assert {ln.get_linestyle() for ln in fig.axes[1].get_lines()} == {"-."}
    assert CASE_STYLES["synchronous"] == ("tab:blue", "-")
    assert CASE_STYLES["asynchronous"] == ("tab:red", "-.")
    with pytest.raises(ValueError, match="two cases"):
        _study(["a", "b", "c"], "by_case")


def test_sensitivity_map_labels_every_cell():
    holds = np.array([[[1.0, 0.0], [np.nan, 1.0]]])
    values = np.array([[[1.5, 0.9], [np.nan, 1.2]]])
    changed = np.array([[[False, True], [False, False]]])
    fig = plot_sensitivity(np.array([6.0, 8.0]), np.array([20.0, 30.0]), ["c_one"], holds,
                           values, ["ratio"], ["1"], changed=changed,
                           value_change=np.array([[[0.01, 0.2], [np.nan, 0.0]]]),
                           expected=["> 1"])
    assert layout_problems(fig) == []
    ax = fig.axes[0]
    texts = [t.get_text() for t in ax.texts]
    assert texts == ["1.5\nholds", "0.9\nfails\nflipped", "n/a", "1.2\nholds"]
    assert ax.get_xlabel() == "ramp length [CAD]" and ax.get_ylabel() == "maximum lift [mm]"
    assert "holds if > 1" in ax.get_title()
    legend = fig.axes[1].get_legend()
    assert [t.get_text() for t in legend.get_texts()][:2] == ["holds", "fails"]
    note = fig.axes[1].texts[0].get_text()
    assert "1 verdict(s) flipped" in note and "20.0 %" in note


def test_sensitivity_map_of_the_shipped_grid_fits():
    """Five claims with long names on a 4 x 4 grid: no clipped text."""
    rng = np.random.default_rng(0)
    names = ["intake_retard_promotes_mixing", "exhaust_retard_promotes_mixing",
             "exhaust_retard_lowers_residual_mass", "exhaust_retard_lowers_residual_temperature",
             "asynchronous_intake_mixes_better"]
    holds = (rng.uniform(size=(5, 4, 4)) > 0.3).astype(float)
    values = rng.uniform(-60, 5, size=(5, 4, 4))
    fig = plot_sensitivity(np.linspace(6, 12, 4), np.linspace(15, 60, 4), names, holds, values,
                           ["m_2(IVC) asynchronous / synchronous"] * 5, ["1", "1", "1", "K", "1"],
                           changed=holds == 0, value_change=rng.uniform(size=(5, 4, 4)),
                           expected=["> 1", "> 1", "< 1", "< 0", "< 1"])
    assert layout_problems(fig) == []
