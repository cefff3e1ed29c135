"""The workflow lints clean and the SLURM profile plans the DAG with per-rule resources."""

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))

pytestmark = pytest.mark.workflow


def _run(*args):
    return subprocess.run([SNAKEMAKE, *args], cwd=REPO, capture_output=True, text=True,
                          timeout=300)


def test_lint_is_clean():
    proc = _run("--lint")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "good condition" in proc.stdout + proc.stderr


def test_slurm_profile_dry_run():
    proc = _run("--workflow-profile", "workflow/profiles/slurm", "--executor", "slurm", "-n",
                "--forceall")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "workflow/profiles/slurm" in out
    assert "slurm_partition=main" in out and "Job stats" in out


def test_slurm_resources_name_existing_rules():
    import yaml

    profile = yaml.safe_load((REPO / "workflow/profiles/slurm/config.yaml").read_text())
    rules = set(_run("--list-rules").stdout.split())
    assert set(profile["set-resources"]) <= rules
    for name, res in profile["set-resources"].items():
        assert res["runtime"] > 0 and res["mem_mb"] > 0, name
