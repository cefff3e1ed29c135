"""The smoke workflow on a temporary copy of the repository.

Runs the DAG with the CI profile (config/smoke.yaml: reduced sizes, 2 cores), builds the report,
checks that a forced rerun gives byte-identical artifacts, that editing one library module
reruns exactly the rules whose scripts import it, and that changing one setting reruns exactly
the stages that read it, with a short reason.  Each step is announced on the terminal (these
tests take minutes).
"""

import csv
import hashlib
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from _smoke import announce

from camless.artifacts import read_artifact
from camless.claims import COLUMNS

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
IGNORE = shutil.ignore_patterns(".venv", ".git", "results", ".snakemake", "__pycache__",
                                ".pytest_cache", ".ruff_cache", "*.egg-info", ".benchmarks")

pytestmark = pytest.mark.workflow


def _say(request, message):
    announce(request, message)


def _run(workdir, *args, timeout=600):
    proc = subprocess.run([SNAKEMAKE, *args], cwd=workdir, capture_output=True, text=True,
                          timeout=timeout)
    if proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc.stdout + proc.stderr


def _planned_jobs(workdir, out=None):
    """Rule names in the job-stats table of a dry run (empty if nothing to do)."""
    if out is None:
        out = _run(workdir, "-n", "--workflow-profile", "workflow/profiles/ci")
    if "Nothing to be done" in out:
        return set()
    table = out.split("Job stats:")[1].split("total")[0]
    return {m.group(1) for m in re.finditer(r"^(\w+)\s+\d+\s*$", table, re.M)} - {"all"}


def _digests(results):
    return {p.relative_to(results).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(results.rglob("*"))
            if p.is_file() and p.suffix in {".h5", ".csv", ".png"}}


@pytest.fixture(scope="module")
def smoke(smoke_run):
    """The session's complete smoke run (tests/workflow/conftest.py)."""
    return smoke_run


def test_smoke_outputs_and_report(smoke, request):
    results = smoke / "results"
    for rel in ("actuator/linearization.h5", "actuator/h1.h5", "actuator/fig_3_5a_h1.png",
                "claims.csv", "claims.html", "claims.h5", "coverage.html", "coverage.csv"):
        assert (results / rel).is_file(), rel
    h1 = read_artifact(results / "actuator/h1.h5", stage="actuator_h1", require=["f", "H1"])
    assert h1["f"].size == 199  # config/smoke.yaml size, not the full grid
    assert h1.units["f"] == "Hz"
    with open(results / "claims.csv", newline="") as fh:
        claims = list(csv.DictReader(fh))
    assert tuple(claims[0]) == COLUMNS
    row = next(r for r in claims if r["claim"] == "h1_resonance_frequency")
    assert (row["verdict"], row["kind"]) == ("reproduced", "by construction")
    for log in ("actuator/linearization.log", "actuator/h1.log"):
        assert "finished" in (results / "logs" / log).read_text()
    assert (results / "benchmarks/actuator/h1.tsv").is_file()
    _say(request, "building the report")
    _run(smoke, "--workflow-profile", "workflow/profiles/ci", "--report",
         "results/report.html")
    html = (results / "report.html").read_text()
    assert "fig_3_5a_h1.png" in html and "claims.html" in html and "coverage.html" in html
    # CSV results appear as HTML table pages (the report cannot show a CSV in place)
    assert "volterra_errors_table.html" in html and "sensitivity_table.html" in html
    assert "Reproduces" in html  # figure captions name the thesis figure


def test_coverage_lists_every_thesis_figure_with_its_status(smoke):
    from camless.coverage import FIGURE_STATUSES, NOT_BUILT, load_thesis_figures

    with open(smoke / "results/coverage.csv", newline="") as fh:
        rows = {r["item"]: r for r in csv.DictReader(fh) if r["type"] == "figure"}
    thesis = load_thesis_figures(smoke / "data/coverage/thesis_figures.csv")
    assert list(rows) == [f"Fig. {f.figure}" for f in thesis]
    assert all(r["status"] in FIGURE_STATUSES for r in rows.values())
    produced = {p.name.split("_")[1] + "." + p.name.split("_")[2]
                for p in (smoke / "results").glob("*/fig_[0-9]*_*.png")}
    for fig, row in rows.items():
        assert (row["status"] != NOT_BUILT) == (fig[len("Fig. "):] in produced
                                                or row["status"] == "not reproduced"), row


def test_rerun_is_byte_identical(smoke, request):
    _say(request, "forced rerun of every stage, for byte-identical artifacts")
    before = _digests(smoke / "results")
    _run(smoke, "--workflow-profile", "workflow/profiles/ci", "--forceall")
    assert _digests(smoke / "results") == before


@pytest.mark.parametrize(("module", "expected"), [
    # the coverage page reads every figure and the claims table
    ("camless/plots/actuator.py", {"plot_actuator_h1", "coverage"}),
    # every strand's claims stage writes its artifact with camless.claims.claims_data
    ("camless/claims.py", "claims*"),
    ("camless/actuator/claims.py", {"claims_actuator", "claims", "coverage"}),
])
def test_editing_a_module_reruns_exactly_its_users(smoke, module, expected, request):
    _say(request, f"dry run after editing {module}")
    assert _planned_jobs(smoke) == set(), "the smoke run should be complete"
    planned = _planned_after_edit(smoke, module)
    if expected == "claims*":
        assert "claims" in planned and {"claims_actuator", "claims_engine"} <= planned
        # the engine sensitivity table judges the mixed-zone onset by thesis_claims.csv; the
        # coverage page reads the claims table and every figure
        judged = {"engine_sensitivity_table", "plot_engine_sensitivity",
                  "report_table_engine_sensitivity", "coverage"}
        assert all(r == "claims" or r.startswith("claims_") or r in judged
                   for r in planned), planned
    else:
        assert planned == expected
    assert _planned_jobs(smoke) == set()


@pytest.mark.parametrize(("module", "must", "untouched"), [
    ("camless/actuator/equilibrium.py", {"actuator_linearization", "actuator_h1"}, ("engine",)),
    ("camless/engine/twozone.py", set(), ("actuator", "volterra")),
])
def test_editing_one_strand_leaves_the_other_alone(smoke, module, must, untouched, request):
    if not (smoke / "src" / module).is_file():
        pytest.skip(f"{module} not in this tree")
    _say(request, f"dry run after editing {module}")
    planned = _planned_after_edit(smoke, module)
    assert planned and must <= planned
    assert not {r for r in planned if any(word in r for word in untouched)}, planned


def test_a_changed_setting_reruns_exactly_its_stages_with_a_short_reason(smoke, request):
    """Settings reach the rules as params digests (camless.params_digest): one changed value
    reruns exactly the stages that read it, and the reason line stays short."""
    config = smoke / "config/smoke.yaml"
    original = config.read_text()
    assert original.count("n_frequencies: 199") == 1  # actuator.h1.n_frequencies
    _say(request, "dry run after changing actuator.h1.n_frequencies")
    try:
        config.write_text(original.replace("n_frequencies: 199", "n_frequencies: 201"))
        out = _run(smoke, "-n", "--workflow-profile", "workflow/profiles/ci")
    finally:
        config.write_text(original)
    assert _planned_jobs(smoke, out) == {"actuator_h1", "plot_actuator_h1", "claims_actuator",
                                         "claims", "coverage"}
    reasons = [ln for ln in out.splitlines() if "Params have changed" in ln]
    assert reasons, out
    assert all(len(ln) < 300 for ln in reasons), max(reasons, key=len)
    assert "<science sha256:" in reasons[0]


def _planned_after_edit(work, module):
    path = work / "src" / module
    original = path.read_text()
    try:
        path.write_text(original + "\n# an edit that changes the module's content\n")
        return _planned_jobs(work)
    finally:
        path.write_text(original)
