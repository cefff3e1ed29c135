"""camless.plots.layout_problems on tick labels and view limits (its other cases are in
test_style.py), and every public figure function of camless.plots is held to it by a test that
renders it."""

import ast
import importlib
import pkgutil
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

import camless.plots
from camless.plots import layout_problems, new_figure

TESTS = Path(__file__).resolve().parents[1]


def _plotted():
    fig, ax = new_figure()
    ax.plot(np.arange(5.0), np.arange(5.0) ** 2, label="a line")
    ax.set(title="a title", xlabel="x [s]", ylabel="y [m]")
    ax.legend()
    return fig, ax


def test_tick_labels_outside_the_canvas_are_reported():
    fig = Figure(figsize=(3, 2))  # no layout engine: the axes fill the canvas
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.plot([0, 1e6], [0, 1])
    problems = layout_problems(fig)
    assert any("x axis" in p for p in problems) and any("y axis" in p for p in problems)


def test_ticks_beyond_the_view_limits_are_not_counted():
    fig, ax = _plotted()
    ax.set_xlim(1.2, 2.8)  # the locator's out-of-view ticks are never drawn
    assert layout_problems(fig) == []


def test_the_figure_can_still_be_saved_after_the_check(tmp_path):
    fig, _ = _plotted()
    layout_problems(fig)
    camless.plots.save_figure(fig, tmp_path / "f.png")
    assert (tmp_path / "f.png").stat().st_size > 1000


def _public_figure_functions():
    """(module, name) of every public function of every camless.plots.<strand> module."""
    out = []
    for info in pkgutil.iter_modules(camless.plots.__path__):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"camless.plots.{info.name}")
        for name in getattr(module, "__all__", []):
            if callable(getattr(module, name)):
                out.append((info.name, name))
    return out


def _called_in_layout_tests():
    """Names called in test modules that also call layout_problems."""
    called = set()
    for path in TESTS.rglob("test_*.py"):
        if path == Path(__file__).resolve():
            continue
        tree = ast.parse(path.read_text())
        names = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                f = node.func
                names.add(f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None))
        if "layout_problems" in names:
            called |= names
    return called


FIGURE_FUNCTIONS = _public_figure_functions()


def test_there_are_figure_functions():
    assert len(FIGURE_FUNCTIONS) >= 5


@pytest.mark.parametrize(("module", "name"), FIGURE_FUNCTIONS,
                         ids=[f"{m}.{n}" for m, n in FIGURE_FUNCTIONS])
def test_every_figure_function_is_rendered_by_a_layout_test(module, name):
    assert name in _called_in_layout_tests(), (
        f"camless.plots.{module}.{name}: no test renders it and asserts "
        "layout_problems(fig) == [] (put one next to the strand's plot tests)")
