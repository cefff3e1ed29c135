"""Shared figure construction, a layout check, and deterministic PNG saving."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.text import Text  # noqa: E402

__all__ = ["layout_problems", "new_figure", "save_figure"]

_RC = {
    "figure.dpi": 110,
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.titlesize": 10,
    "legend.fontsize": 8,
}


def new_figure(nrows: int = 1, ncols: int = 1, *, width_in: float = 6.4,
               height_in: float = 4.0, **subplot_kw):
    """A Figure with a grid of axes in the house style (no pyplot state is kept)."""
    with plt.rc_context(_RC):
        fig = Figure(figsize=(width_in, height_in), layout="constrained")
        axes = fig.subplots(nrows, ncols, **subplot_kw)
    return fig, axes


def save_figure(fig: Figure, path: str | os.PathLike) -> Path:
    """Save as PNG atomically, with no time stamp or software tag in the metadata."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp, format="png", metadata={"Software": None})
    os.replace(tmp, path)
    return path


def _describe(text: Text) -> str:
    label = text.get_text().strip().replace("\n", " ")
    return repr(label if len(label) <= 60 else label[:57] + "...")


def _overhang(bbox, canvas, tol: float) -> str:
    """Which sides of ``bbox`` stick out of ``canvas`` by more than ``tol`` px, and by how much."""
    sides = {"left": canvas.x0 - bbox.x0, "right": bbox.x1 - canvas.x1,
             "bottom": canvas.y0 - bbox.y0, "top": bbox.y1 - canvas.y1}
    return ", ".join(f"{side} by {px:.0f} px" for side, px in sides.items() if px > tol)


def _axes_name(fig: Figure, ax) -> str:
    title = ax.get_title() or ax.get_title("left") or ax.get_label() or ""
    name = f"axes {fig.axes.index(ax)}"
    return f"{name} ({title!r})" if title and not title.startswith("<") else name


def layout_problems(fig: Figure, *, tolerance_px: float = 1.0) -> list[str]:
    """What a reader would see is wrong with a figure's layout; ``[]`` when nothing is.

    The figure is drawn with the Agg renderer (as :func:`save_figure` does), then checked for

    - a blank canvas (every pixel the background colour);
    - an axes with nothing drawn in it (no line, collection, image, patch, text or table);
    - text that does not fit: every visible, non-empty text artist (titles, axis labels,
      legends, annotations, figure texts) and every axis's drawn tick labels must lie inside
      the canvas, and so must the figure's tight bounding box (matplotlib
      ``Figure.get_tightbbox``), within ``tolerance_px`` pixels.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    tolerance_px : float
        Overhang, in pixels, that still counts as inside (anti-aliasing).

    Returns
    -------
    list of str
        One line per problem, naming the artist (its text) and by how much it overhangs.
    """
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    problems: list[str] = []

    rgba = np.asarray(canvas.buffer_rgba())
    if rgba.size == 0 or bool((rgba == rgba[0, 0]).all()):
        problems.append("blank canvas: every pixel has the background colour")

    box = fig.bbox
    tick_labels = set()
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        content = (ax.lines, ax.collections, ax.images, ax.patches, ax.texts, ax.tables)
        if not any(len(group) for group in content) and ax.get_legend() is None:
            problems.append(f"{_axes_name(fig, ax)}: nothing drawn in it")
        for axis_name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            for tick in (*axis.get_major_ticks(), *axis.get_minor_ticks()):
                tick_labels.update((tick.label1, tick.label2))
            if not axis.get_visible():
                continue
            extent = axis.get_tightbbox(renderer)
            if extent is None:
                continue
            where = _overhang(extent, box, tolerance_px)
            if where:
                problems.append(f"{_axes_name(fig, ax)}: {axis_name} axis (tick labels or "
                                f"label {_describe(axis.label)}) outside the canvas: {where}")

    for text in fig.findobj(Text):
        if text in tick_labels or not text.get_visible() or not text.get_text().strip():
            continue
        if text.axes is not None and text in (text.axes.xaxis.label, text.axes.yaxis.label):
            continue  # reported with its axis above
        where = _overhang(text.get_window_extent(renderer), box, tolerance_px)
        if where:
            problems.append(f"text {_describe(text)} outside the canvas: {where}")

    if not problems:
        tight = fig.get_tightbbox(renderer)
        if tight is not None:
            where = _overhang(tight.transformed(fig.dpi_scale_trans), box, tolerance_px)
            if where:
                problems.append(f"the figure's tight bounding box exceeds the canvas: {where}")
    return problems
