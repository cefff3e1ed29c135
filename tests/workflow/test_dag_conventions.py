"""The parsed DAG's conventions, for every strand (rules made in loops included):

- a figure reproducing a thesis figure is named ``fig_<chapter>_<number>[panel]_<slug>.png`` and
  its caption ``workflow/report/fig_<chapter>_<number>[panel].rst`` starts with
  ``Reproduces **thesis Fig. X.Y**`` for the same figure, and states a verdict;
- every thesis figure of chapters 2-4 gets a coverage status;
- every rule has a docstring (``snakemake --list-rules`` explains the DAG), a log, a benchmark,
  a code hash and a script.
"""

import re
from pathlib import Path

import pytest
from snakemake.io import is_flagged

from camless.coverage import (
    FIGURE_NAME,
    FIGURE_STATUSES,
    NO_VERDICT,
    figure_coverage,
    load_thesis_figures,
    parse_caption,
    parse_figure_name,
)

REPO = Path(__file__).resolve().parents[2]
CAPTIONS = sorted((REPO / "workflow/report").glob("fig_*.rst"))
# Captions written before the verdict convention; issue #7 item 3 adds their
# **Matches the thesis:** / **Differs from the thesis:** paragraphs.  Delete each entry with it.
PENDING_VERDICT: set[str] = set()


def _report_pngs(workflow):
    """(output pattern, caption path) of every report-flagged PNG output of every rule."""
    out = []
    for rule in workflow.rules:
        for f in rule.output:
            if is_flagged(f, "report") and str(f).endswith(".png"):
                cap = f.flags["report"].caption
                out.append((str(f), rule.name,
                            Path(cap.get_path_or_uri(secret_free=True)) if cap else None))
    return out


def test_every_rule_has_a_docstring(parsed_workflow):
    missing = [r.name for r in parsed_workflow.rules if not r.docstring]
    assert not missing, f"rules without a docstring (first line of the body): {missing}"


def test_figure_outputs_follow_the_naming_and_caption_convention(parsed_workflow):
    problems = []
    pngs = _report_pngs(parsed_workflow)
    assert len(pngs) >= 5
    for pattern, rule, caption in pngs:
        name = Path(pattern).name
        if caption is None:
            problems.append(f"rule {rule}: {name} has no report() caption")
            continue
        text = caption.read_text()
        reproduces = text.lstrip().startswith("Reproduces")
        if not reproduces and not FIGURE_NAME.match(name):
            continue  # a figure of our own (no thesis figure), named otherwise
        try:
            fig = parse_figure_name(pattern)
            cap = parse_caption(text, caption.name)
        except ValueError as exc:
            problems.append(f"rule {rule}: {exc}")
            continue
        stem = f"fig_{fig.figure.replace('.', '_')}{fig.panel}"
        if caption.stem != stem:
            problems.append(f"rule {rule}: {name}'s caption is {caption.name}, not {stem}.rst")
        if cap.figure != fig.figure:
            problems.append(f"rule {rule}: {name} is Fig. {fig.figure}, its caption "
                            f"{caption.name} says Fig. {cap.figure}")
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("caption", CAPTIONS, ids=[c.name for c in CAPTIONS])
def test_every_figure_caption_states_a_verdict(caption):
    if caption.name in PENDING_VERDICT:
        pytest.xfail(f"{caption.name}: verdict paragraph to come (issue #7 item 3)")
    cap = parse_caption(caption.read_text(), caption.name)
    assert cap.matches or cap.differs, (
        f"{caption.name}: add a paragraph starting '**Matches the thesis:**' and, where the "
        "figure differs, one starting '**Differs from the thesis:**'")
    assert re.fullmatch(r"fig_\d+_\d+[a-z]?", caption.stem), caption.name


def test_every_thesis_figure_of_chapters_2_to_4_has_a_status(parsed_workflow):
    g = parsed_workflow.globals
    figures, captions = g["COVERAGE_FIGURES"], g["COVERAGE_CAPTIONS"]
    values = g["COVERAGE_VALUES"]
    produced = [(parse_figure_name(f), parse_caption((REPO / c).read_text(), c, values))
                for f, c in zip(figures, captions, strict=True)]
    thesis = load_thesis_figures(REPO / "data/coverage/thesis_figures.csv")
    rows = figure_coverage(thesis, produced)
    assert [r["figure"] for r in rows] == [f.figure for f in thesis]
    assert all(r["status"] in FIGURE_STATUSES for r in rows)
    # a thesis figure the workflow produces is never "not yet built"
    built = {parse_figure_name(f).figure for f in figures}
    assert {r["figure"] for r in rows if r["files"]} == built
    silent = {r["figure"] for r in rows if r["status"] == NO_VERDICT}
    pending = {parse_caption((REPO / "workflow/report" / c).read_text(), c).figure
               for c in PENDING_VERDICT}
    assert silent <= pending, f"figures whose captions state no verdict: {silent - pending}"


def test_workflow_scripts_do_not_shadow_importable_modules():
    """The script directive puts workflow/scripts on sys.path: a script named like a package
    (``coverage.py``) breaks every library that imports that package (numba imports coverage)."""
    import importlib.util

    clashes = []
    for script in sorted((REPO / "workflow/scripts").glob("*.py")):
        spec = importlib.util.find_spec(script.stem)
        if spec is not None and spec.origin and Path(spec.origin).parent != script.parent:
            clashes.append(f"{script.name} shadows {spec.origin}")
    assert not clashes, clashes


def test_every_parsed_rule_logs_benchmarks_hashes_its_code_and_runs_a_script(parsed_workflow):
    """The source-level convention test sees `rule name:` blocks only; this one also holds the
    rules made in loops (plots per figure, report tables per CSV)."""
    problems = []
    for r in parsed_workflow.rules:
        if r.name == "all":
            continue
        if not r.log:
            problems.append(f"{r.name}: no log")
        if r.benchmark is None:
            problems.append(f"{r.name}: no benchmark")
        if "code" not in r.params.keys():
            problems.append(f"{r.name}: no params.code")
        if not r.script:
            problems.append(f"{r.name}: no script")
    assert not problems, problems
