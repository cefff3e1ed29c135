"""camless.plots.layout_problems: the check every figure test uses."""

from camless.plots import layout_problems, new_figure


def test_a_tidy_figure_has_no_problems():
    fig, ax = new_figure()
    ax.plot([0, 1], [0, 1], label="line")
    ax.set(title="title", xlabel="x [s]", ylabel="y [m]")
    ax.legend()
    assert layout_problems(fig) == []


def test_clipped_title_text_and_blank_canvas_are_found():
    fig, ax = new_figure()
    ax.plot([0, 1])
    ax.set_title("a title far too long for its canvas " * 10)
    ax.text(1.6, 0.5, "a note beyond the right edge", transform=ax.transAxes)
    problems = layout_problems(fig)
    assert any(p.startswith("title 'a title far") for p in problems), problems
    assert any(p.startswith("text 'a note beyond") for p in problems), problems
    fig, ax = new_figure()
    ax.axis("off")
    assert layout_problems(fig) == ["blank canvas: every pixel has the same colour"]


def test_clipped_figure_text_is_found():
    fig, _ = new_figure(1, 2)
    fig.suptitle("S" * 300)
    assert any("figure text" in p for p in layout_problems(fig))
