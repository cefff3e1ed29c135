"""Helpers of the workflow tests: run snakemake, digest the outputs (see conftest.py)."""

import hashlib
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
IGNORE = shutil.ignore_patterns(".venv", ".git", "results", ".snakemake", "__pycache__",
                                ".pytest_cache", ".ruff_cache", "*.egg-info", ".benchmarks")
CI = ("--workflow-profile", "workflow/profiles/ci")


def run_snakemake(workdir, *args, timeout=900):
    """Run snakemake in ``workdir``; fail with its output if it fails."""
    proc = subprocess.run([SNAKEMAKE, *args], cwd=workdir, capture_output=True, text=True,
                          timeout=timeout)
    if proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc.stdout + proc.stderr


def digests(results):
    """sha256 of every artifact, table and figure under ``results``.

    Logs and ``results/benchmarks/`` (wall times: Snakemake's benchmark files, and timing
    tables such as imaging's peer timings with their report view) are left out: they are the
    outputs that are not meant to repeat byte for byte.
    """
    results = Path(results)
    return {p.relative_to(results).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(results.rglob("*"))
            if p.is_file() and p.suffix in {".h5", ".csv", ".png", ".html"}
            and not p.name.startswith(".")
            and p.relative_to(results).parts[0] not in {"benchmarks", "logs"}}


def announce(request, message):
    """Print ``[smoke] message`` on the terminal now, past pytest's output capture (the smoke
    tests take minutes: say what they are doing)."""
    plugins = request.config.pluginmanager
    reporter, capture = plugins.getplugin("terminalreporter"), plugins.getplugin("capturemanager")
    if reporter is None:
        return
    if capture is None:
        reporter.write_line(f"[smoke] {message}")
        return
    with capture.global_and_fixture_disabled():
        reporter.write_line(f"[smoke] {message}")
