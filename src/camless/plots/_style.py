"""Shared figure construction and deterministic PNG saving."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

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


def layout_problems(fig: Figure, *, tol_px: float = 1.0) -> list[str]:
    """What a reader would trip over in a rendered figure; empty if nothing.

    Draws the figure on an Agg canvas and reports (a) a blank canvas (a single colour), and
    (b) every drawn part whose tight bounding box leaves the canvas by more than ``tol_px``
    pixels, i.e. text that would be clipped in the saved PNG: the figure's tight bounding box
    (matplotlib's ``get_tightbbox``, drawn artists only) must lie inside the canvas, and each
    offending axes title, axis (tick and axis labels), legend or figure text is named.  Tests
    of every plot function assert that the list is empty.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    problems = []
    rgba = np.asarray(canvas.buffer_rgba())
    if rgba.size == 0 or np.all(rgba == rgba.reshape(-1, rgba.shape[-1])[0]):
        problems.append("blank canvas: every pixel has the same colour")
    width, height = canvas.get_width_height()

    def outside(bb) -> bool:
        return bool(bb is not None and np.all(np.isfinite([bb.x0, bb.y0, bb.x1, bb.y1]))
                    and (bb.x0 < -tol_px or bb.y0 < -tol_px or bb.x1 > width + tol_px
                         or bb.y1 > height + tol_px))

    parts = []
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        label = ax.get_title() or ax.get_label() or f"axes {fig.axes.index(ax)}"
        for name, artist in (("title", ax.title), ("left title", ax._left_title),
                             ("right title", ax._right_title)):
            if artist.get_text().strip():
                parts.append((f"{name} {artist.get_text()[:50]!r}", artist))
        for name, axis in (("x axis", ax.xaxis), ("y axis", ax.yaxis)):
            if axis.get_visible() and ax.axison:
                parts.append((f"{name} of {label[:40]!r}", axis))
        if ax.get_legend() is not None:
            parts.append((f"legend of {label[:40]!r}", ax.get_legend()))
        parts.extend((f"text {t.get_text()[:50]!r}", t) for t in ax.texts if t.get_visible())
    parts.extend((f"figure text {t.get_text()[:50]!r}", t) for t in fig.texts
                 if t.get_visible() and t.get_text().strip())
    for legend in fig.legends:
        parts.append(("figure legend", legend))
    for name, artist in parts:
        try:
            bb = artist.get_tightbbox(renderer) if hasattr(artist, "get_tightbbox") \
                else artist.get_window_extent(renderer)
        except (RuntimeError, ValueError, TypeError):
            continue
        if outside(bb):
            problems.append(f"{name} extends outside the canvas ({bb.x0:.0f}..{bb.x1:.0f} x "
                            f"{bb.y0:.0f}..{bb.y1:.0f} px; canvas {width} x {height} px)")
    tight = fig.get_tightbbox(renderer)
    if tight is not None and not problems:
        bb = tight.transformed(fig.dpi_scale_trans)
        if outside(bb):
            problems.append(f"the figure's tight bounding box ({bb.x0:.0f}..{bb.x1:.0f} x "
                            f"{bb.y0:.0f}..{bb.y1:.0f} px) leaves the {width} x {height} px "
                            "canvas")
    return problems
