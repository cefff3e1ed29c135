"""The coverage page's parsing and statuses (camless.coverage)."""

import pytest

from camless.coverage import (
    DIFFERENCE,
    HOLDS_NOT_COUNTED,
    NO_VERDICT,
    NOT_BUILT,
    NOT_REPRODUCED,
    REPRODUCED,
    CoverageError,
    ThesisFigure,
    attach_claims,
    caption_references,
    claim_coverage,
    config_value,
    figure_coverage,
    load_thesis_figures,
    parse_caption,
    parse_figure_name,
    write_csv,
    write_html,
)

CAPTION = """Reproduces **thesis Fig. 2.12**: intake valve timing,
eta = {{ snakemake.config["engine"]["twozone"]["eta"] }}.

**Matches the thesis:** a 10 CAD retard promotes
mixing.

**Differs from the thesis:** the lift profile is ours.
"""


def test_figure_names_give_the_thesis_figure():
    f = parse_figure_name("results/engine/fig_2_12_intake_timing.png")
    assert (f.figure, f.panel, f.slug) == ("2.12", "", "intake_timing")
    assert parse_figure_name("results/actuator/fig_3_5a_h1.png").panel == "a"


@pytest.mark.parametrize("name", ["fig_2_12.png", "fig_2-12_x.png", "figure_2_12_x.png",
                                  "fig_2_12_x.svg", "fig_2_12_X.png"])
def test_a_misnamed_figure_is_an_error(name):
    with pytest.raises(CoverageError, match="fig_<chapter>_<number>"):
        parse_figure_name(f"results/x/{name}")


def test_caption_verdicts_are_read_and_config_values_shown():
    exprs = caption_references(CAPTION)
    assert exprs == ['snakemake.config["engine"]["twozone"]["eta"]']
    config = {"engine": {"twozone": {"eta": 8.0}}}
    assert config_value(config, exprs[0]) == 8.0
    c = parse_caption(CAPTION, "fig_2_12.rst", {exprs[0]: 8.0})
    assert c.figure == "2.12"
    assert c.matches == "a 10 CAD retard promotes mixing."
    assert c.differs == "the lift profile is ours."


def test_a_caption_must_name_its_thesis_figure_first():
    with pytest.raises(CoverageError, match="fig_x.rst: a figure caption must start"):
        parse_caption("Shows Fig. 2.12.\n", "fig_x.rst")


def test_two_matches_paragraphs_are_an_error():
    text = ("Reproduces **thesis Fig. 3.6**\n\n**Matches the thesis:** a\n\n"
            "**Matches the thesis:** b")
    with pytest.raises(CoverageError, match="at most one"):
        parse_caption(text, "c.rst")


THESIS = [ThesisFigure("2.4", 2, "Geometry", "", "a schematic"),
          ThesisFigure("2.12", 2, "Intake timing", "engine", ""),
          ThesisFigure("3.5", 3, "GFRFs", "volterra", ""),
          ThesisFigure("3.10", 3, "Wiener GFRFs", "identification", ""),
          ThesisFigure("3.12", 3, "Experimental spectrum", "identification", "")]


def _produced(name, text):
    return parse_figure_name(name), parse_caption(text, name.replace(".png", ".rst"))


def test_every_thesis_figure_gets_a_status():
    produced = [
        _produced("fig_2_12_a.png", CAPTION),
        _produced("fig_3_5a_h1.png", "Reproduces **thesis Fig. 3.5(a)**\n\n"
                                     "**Matches the thesis:** peak at 25 Hz."),
        _produced("fig_3_5_gfrfs.png", "Reproduces **thesis Fig. 3.5**\n\n"
                                       "**Matches the thesis:** H2 ridges."),
        _produced("fig_3_12_spectrum.png", "Reproduces **thesis Fig. 3.12**: no verdict."),
    ]
    rows = {r["figure"]: r for r in figure_coverage(THESIS, produced)}
    assert [r for r in rows] == ["2.4", "2.12", "3.5", "3.10", "3.12"]
    assert rows["2.4"]["status"] == NOT_REPRODUCED and rows["2.4"]["detail"] == "a schematic"
    assert rows["2.12"]["status"] == DIFFERENCE
    assert rows["2.12"]["detail"] == "the lift profile is ours."
    assert rows["3.5"]["status"] == REPRODUCED
    assert rows["3.5"]["detail"] == "H2 ridges. (a) peak at 25 Hz."
    assert rows["3.5"]["files"] == "fig_3_5_gfrfs.png fig_3_5a_h1.png"
    assert rows["3.10"]["status"] == NOT_BUILT and "identification" in rows["3.10"]["detail"]
    assert rows["3.12"]["status"] == NO_VERDICT


def test_a_name_and_caption_that_disagree_are_an_error():
    produced = [(parse_figure_name("fig_3_5_x.png"),
                 parse_caption("Reproduces **thesis Fig. 3.6**", "fig_3_5.rst"))]
    with pytest.raises(CoverageError, match="named for Fig. 3.5 but its caption"):
        figure_coverage(THESIS, produced)


@pytest.mark.parametrize("name", ["fig_5_1_x.png", "fig_2_4_geometry.png"])
def test_a_figure_the_list_does_not_expect_is_an_error(name):
    fig = name.split("_")[1] + "." + name.split("_")[2]
    with pytest.raises(CoverageError, match=f"Fig. {fig}"):
        figure_coverage(THESIS, [_produced(name, f"Reproduces **thesis Fig. {fig}**")])


def test_claims_count_only_independent_and_recovery():
    claims = [
        {"claim": "a", "thesis_ref": "Fig. 3.5", "kind": "independent", "verdict": "reproduced"},
        {"claim": "b", "thesis_ref": "sec. 3.3", "kind": "by construction",
         "verdict": "reproduced"},
        {"claim": "c", "thesis_ref": "Fig. 2.6", "kind": "recovery",
         "verdict": "not reproduced", "our_statement": "ours is 3 K off"},
        {"claim": "d", "thesis_ref": "Fig. 1.8", "kind": "structural", "verdict": "reproduced"},
    ]
    rows = claim_coverage(claims)
    assert [r["claim"] for r in rows] == ["a", "b", "c"]  # chapter 1 is not covered
    assert [r["status"] for r in rows] == [REPRODUCED, HOLDS_NOT_COUNTED, NOT_REPRODUCED]
    assert rows[0]["figure"] == "3.5" and rows[2]["detail"] == "ours is 3 K off"
    figs = {r["figure"]: r for r in attach_claims(figure_coverage(THESIS, []), rows)}
    assert figs["3.5"]["claims"] == "1: 1 reproduced" and figs["2.12"]["claims"] == ""


def test_the_list_of_figures_is_checked(tmp_path):
    bad = tmp_path / "f.csv"
    header = "figure,chapter,caption,strand,not_computed\n"
    bad.write_text(header + "2.4,2,Geometry,engine,a schematic\n")
    with pytest.raises(CoverageError, match=r"2\.4.*either the strand"):
        load_thesis_figures(bad)
    bad.write_text(header + "2.4,3,Geometry,,a schematic\n")
    with pytest.raises(CoverageError, match="chapter '3' is not the figure's"):
        load_thesis_figures(bad)


def test_the_committed_list_covers_chapters_2_to_4_without_gaps(repo):
    figures = load_thesis_figures(repo / "data/coverage/thesis_figures.csv")
    last = {2: 14, 3: 12, 4: 9}  # the thesis's List of Figures
    assert [f.figure for f in figures] == [f"{c}.{n}" for c in (2, 3, 4)
                                           for n in range(1, last[c] + 1)]


def test_pages_are_written(tmp_path):
    figs = figure_coverage(THESIS, [])
    claims = claim_coverage([{"claim": "a", "thesis_ref": "Fig. 3.5", "kind": "independent",
                              "verdict": "reproduced"}])
    html = write_html(figs, claims, tmp_path / "c.html").read_text()
    assert "1 not reproduced, 4 not yet built" in html and "1 reproduced (kinds" in html
    lines = write_csv(figs, claims, tmp_path / "c.csv").read_text().splitlines()
    assert lines[0] == "item,type,status,thesis_ref,kind,detail"
    assert len(lines) == 1 + len(THESIS) + 1


def test_the_counted_kinds_are_the_claims_tables():
    from camless import claims, coverage

    assert coverage.COUNTED_KINDS == claims.COUNTED_KINDS
