"""A user's sweep in the documented CSV format goes through the same rules (snakemake on a
temporary copy of the repository, like tests/workflow/test_smoke_workflow.py), and a bad record
stops the harmonics stage with an error naming file and tone, writing nothing."""

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from camless.artifacts import read_artifact

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
IGNORE = shutil.ignore_patterns(".venv", ".git", "results", ".snakemake", "__pycache__",
                                ".pytest_cache", ".ruff_cache", "*.egg-info", ".benchmarks")
TARGETS = ["results/identification/claims.h5", "results/identification/fig_3_12_spectra.png",
           "results/identification/fig_3_10_wiener_gfrfs.png"]

pytestmark = [pytest.mark.workflow, pytest.mark.slow]


def _snakemake(work, config, *targets):
    (work / "user.yaml").write_text(yaml.safe_dump(config))
    return subprocess.run([SNAKEMAKE, "--cores", "2", "--configfile", "config.yaml",
                           "user.yaml", "--", *targets], cwd=work,
                          capture_output=True, text=True, timeout=900)


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    w = tmp_path_factory.mktemp("user") / "repo"
    shutil.copytree(REPO, w, ignore=IGNORE)
    return w


def _config(path):
    return {"identification": {"records": {"source": "user", "user_path": path}}}


def test_user_csv_sweep_runs_through_the_same_rules(work):
    proc = _snakemake(work, _config("data/identification/example_records.csv"), *TARGETS)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    res = work / "results/identification"
    assert not (res / "records.h5").exists()          # no synthetic experiment
    hs = read_artifact(res / "harmonics.h5", stage="identification_harmonics")
    assert hs.attrs["records"] == "data/identification/example_records.csv"
    assert np.unique(hs["f"]).size == 12 and hs["f"].size == 24
    ident = read_artifact(res / "identified.h5", stage="identification_fit")
    assert ident["wiener/numerator"][0] == 1.0
    for t in TARGETS:
        assert (work / t).is_file(), t


def test_bad_user_record_stops_and_writes_nothing(work):
    lines = (work / "data/identification/example_records.csv").read_text().splitlines()
    i = next(k for k, line in enumerate(lines) if line.startswith("A1.00mm_f0030.00Hz"))
    fields = lines[i + 3].split(",")
    fields[5] = "nan"
    lines[i + 3] = ",".join(fields)
    (work / "data/identification/bad.csv").write_text("\n".join(lines) + "\n")
    shutil.rmtree(work / "results/identification", ignore_errors=True)
    proc = _snakemake(work, _config("data/identification/bad.csv"),
                      "results/identification/harmonics.h5")
    assert proc.returncode != 0
    assert not (work / "results/identification/harmonics.h5").exists()
    log = (work / "results/logs/identification/harmonics.log").read_text()
    assert "data/identification/bad.csv" in log and "A1.00mm_f0030.00Hz" in log
    assert "NaN or inf" in log
