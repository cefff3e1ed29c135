"""The workflow lints clean and the SLURM profile plans the DAG with per-rule resources."""

import subprocess
import sys
from pathlib import Path

import pytest

from camless.localrules import is_local_rule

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
    assert profile["local-cores"] <= 2  # plots, claims and tables run on the submitting host
    # chains of short stages in group jobs no wider than a small node
    assert set(profile["groups"]) <= _rule_names()
    assert profile["resources"]["cpus_per_task"] <= 2
    assert profile["set-resource-scopes"]["cpus_per_task"] == "local"


def test_slurm_profile_batches_every_stage(tmp_path):
    """No stage is a batch job of its own: each is a local rule or in a group, sweeps are
    bundled, and the groups plan without a cycle also when the engine takes eta from imaging
    (engine_study then waits for the imaging chain, which waits for the engine chain)."""
    import yaml

    profile = yaml.safe_load((REPO / "workflow/profiles/slurm/config.yaml").read_text())
    rules = _rule_names()
    ungrouped = {r for r in rules if not is_local_rule(r)} - set(profile["groups"])
    assert not ungrouped, f"stages that would each be a batch job: {sorted(ungrouped)}"
    assert not {r for r in profile["groups"] if is_local_rule(r)}, "a local rule in a group"
    assert set(profile["group-components"]) <= set(profile["groups"].values())
    for group in ("engine_sweep", "volterra_sweeps"):  # the scalable sweeps stay spread out
        assert 1 < profile["group-components"][group] <= 8
    # 1-CPU jobs (a 2-CPU job at the head of SLURM's queue holds every later one back), and
    # the numba stages' threads follow the allocation
    cap = profile["resources"]["cpus_per_task"]
    assert cap == 1 and profile["default-resources"]["cpus_per_task"] == 1
    assert all(res.get("cpus_per_task", 1) <= cap for res in profile["set-resources"].values())
    assert set(profile["set-threads"]) <= rules
    assert all(n <= cap for n in profile["set-threads"].values())
    eta = tmp_path / "eta_imaging.yaml"
    eta.write_text("engine:\n  twozone:\n    eta_source: imaging\n")
    for extra in ([], [str(eta)]):
        proc = _run("--workflow-profile", "workflow/profiles/slurm", "--executor", "slurm", "-n",
                    "--forceall", "--configfile", "config.yaml", "config/smoke.yaml", *extra)
        out = proc.stdout + proc.stderr
        assert proc.returncode == 0, out[-3000:]
        n_group_jobs = out.count("] Group job ")
        assert n_group_jobs == len(set(profile["groups"].values())), out[-3000:]


def test_slurm_resources_name_existing_rules():
    import yaml

    profile = yaml.safe_load((REPO / "workflow/profiles/slurm/config.yaml").read_text())
    rules = _rule_names()
    assert set(profile["set-resources"]) <= rules
    for name, res in profile["set-resources"].items():
        assert res["runtime"] > 0 and res["mem_mb"] > 0, name
