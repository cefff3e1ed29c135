"""The smoke workflow end to end on a temporary copy of the repository.

Runs the DAG with the CI profile (config/smoke.yaml: reduced sizes, 2 cores), builds the report,
checks that a forced rerun gives byte-identical artifacts, and that editing one library module
reruns exactly the rules whose scripts import it.
"""

import csv
import hashlib
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from camless.artifacts import read_artifact
from camless.claims import COLUMNS

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
IGNORE = shutil.ignore_patterns(".venv", ".git", "results", ".snakemake", "__pycache__",
                                ".pytest_cache", ".ruff_cache", "*.egg-info", ".benchmarks")

pytestmark = pytest.mark.workflow


def _run(workdir, *args, timeout=600):
    proc = subprocess.run([SNAKEMAKE, *args], cwd=workdir, capture_output=True, text=True,
                          timeout=timeout)
    if proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc.stdout + proc.stderr


def _planned_jobs(workdir):
    """Rule names in the job-stats table of a dry run (empty if nothing to do)."""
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


def test_smoke_outputs_and_report(smoke):
    results = smoke / "results"
    for rel in ("actuator/linearization.h5", "actuator/h1.h5", "actuator/fig_3_5a_h1.png",
                "claims.csv", "claims.html", "claims.h5"):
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
    _run(smoke, "--workflow-profile", "workflow/profiles/ci", "--report",
         "results/report.html")
    html = (results / "report.html").read_text()
    assert "fig_3_5a_h1.png" in html and "claims.csv" in html and "claims.html" in html
    assert "Reproduces" in html  # figure captions name the thesis figure


def test_rerun_is_byte_identical(smoke):
    before = _digests(smoke / "results")
    _run(smoke, "--workflow-profile", "workflow/profiles/ci", "--forceall")
    assert _digests(smoke / "results") == before


@pytest.mark.parametrize(("module", "expected"), [
    ("camless/plots/actuator.py", {"plot_actuator_h1"}),
    # every strand's claims stage writes its artifact with camless.claims.claims_data
    ("camless/claims.py", "claims*"),
    ("camless/actuator/claims.py", {"claims_actuator", "claims"}),
])
def test_editing_a_module_reruns_exactly_its_users(smoke, module, expected):
    assert _planned_jobs(smoke) == set(), "the smoke run should be complete"
    planned = _planned_after_edit(smoke, module)
    if expected == "claims*":
        assert "claims" in planned and {"claims_actuator", "claims_engine"} <= planned
        # the engine sensitivity table judges the mixed-zone onset by thesis_claims.csv
        judged = {"engine_sensitivity_table", "plot_engine_sensitivity"}
        assert all(r == "claims" or r.startswith("claims_") or r in judged
                   for r in planned), planned
    else:
        assert planned == expected
    assert _planned_jobs(smoke) == set()


@pytest.mark.parametrize(("module", "must", "untouched"), [
    ("camless/actuator/equilibrium.py", {"actuator_linearization", "actuator_h1"}, ("engine",)),
    ("camless/engine/twozone.py", set(), ("actuator", "volterra")),
])
def test_editing_one_strand_leaves_the_other_alone(smoke, module, must, untouched):
    if not (smoke / "src" / module).is_file():
        pytest.skip(f"{module} not in this tree")
    planned = _planned_after_edit(smoke, module)
    assert planned and must <= planned
    assert not {r for r in planned if any(word in r for word in untouched)}, planned


def _planned_after_edit(work, module):
    path = work / "src" / module
    original = path.read_text()
    try:
        path.write_text(original + "\n# an edit that changes the module's content\n")
        return _planned_jobs(work)
    finally:
        path.write_text(original)
