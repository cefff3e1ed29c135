"""The workflow lints clean and the SLURM profile plans the DAG with per-rule resources."""

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))

pytestmark = pytest.mark.workflow


def _run(*args, env=None):
    return subprocess.run([SNAKEMAKE, *args], cwd=REPO, capture_output=True, text=True,
                          timeout=300, env=env)


def _rule_names():
    """Rule names of ``snakemake --list-rules`` (each line: name, then its docstring)."""
    return {ln.split()[0] for ln in _run("--list-rules").stdout.splitlines() if ln.strip()}


def test_lint_is_clean():
    proc = _run("--lint")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "good condition" in proc.stdout + proc.stderr


def test_slurm_profile_dry_run():
    """Account and partition come from the environment, keeping every profile resource."""
    import os

    env = dict(os.environ, CAMLESS_SLURM_PARTITION="short", CAMLESS_SLURM_ACCOUNT="proj42")
    proc = _run("--workflow-profile", "workflow/profiles/slurm", "--executor", "slurm", "-n",
                "--forceall", env=env)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "workflow/profiles/slurm" in out and "Job stats" in out
    assert "slurm_account=proj42, slurm_partition=short, runtime=10" in out
    env.pop("CAMLESS_SLURM_PARTITION")
    out = _run("--workflow-profile", "workflow/profiles/slurm", "-n", env=env).stdout
    assert "slurm_partition=main" not in out


def test_slurm_profile_survives_clusters_without_accounting():
    """sacct fails without accounting: the profile polls squeue; small stages stay local."""
    import yaml

    profile = yaml.safe_load((REPO / "workflow/profiles/slurm/config.yaml").read_text())
    assert profile["slurm-status-command"] == "squeue"
    assert profile["slurm-init-seconds-before-status-checks"] * 3 <= 300  # SLURM's MinJobAge
    assert "--default-resources" not in (REPO / "README.md").read_text().split(
        "## Running on SLURM")[1].split("```")[1], "README must not replace default-resources"
    assert profile["local-cores"] == 1  # plot_* and claims* run on the submitting host
    # chains of short stages in group jobs no wider than a small node
    assert set(profile["groups"]) <= _rule_names()
    assert profile["resources"]["cpus_per_task"] <= 2
    assert profile["set-resource-scopes"]["cpus_per_task"] == "local"


def test_slurm_resources_name_existing_rules():
    import yaml

    profile = yaml.safe_load((REPO / "workflow/profiles/slurm/config.yaml").read_text())
    rules = _rule_names()
    assert set(profile["set-resources"]) <= rules
    for name, res in profile["set-resources"].items():
        assert res["runtime"] > 0 and res["mem_mb"] > 0, name
