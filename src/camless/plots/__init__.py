"""Plot functions: one per thesis figure, arrays or result objects in, matplotlib Figure out.

Physics modules never import this package.  Each submodule covers one strand and uses the
non-interactive Agg backend through :func:`new_figure`.
"""

from camless.plots._style import layout_problems, new_figure, save_figure

__all__ = ["layout_problems", "new_figure", "save_figure"]
