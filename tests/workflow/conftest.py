"""The smoke workflow run once per session on a temporary copy of the repository.

Several test modules need a complete smoke run (outputs, reruns, kills, deleted artifacts); they
share this one (``smoke_run``) and must leave it complete, or work on a copy of it
(``copy_of_smoke``).
"""

import shutil

import pytest
from _smoke import CI, IGNORE, REPO, digests, run_snakemake


@pytest.fixture(scope="session")
def smoke_run(tmp_path_factory):
    """A copy of the repository on which the smoke workflow (CI profile) has run to the end."""
    work = tmp_path_factory.mktemp("smoke") / "repo"
    shutil.copytree(REPO, work, ignore=IGNORE)
    print(f"\n[smoke] running the smoke workflow in {work} ...", flush=True)
    run_snakemake(work, *CI)
    return work


@pytest.fixture(scope="session")
def smoke_digests(smoke_run):
    """Digests of the uninterrupted smoke run's outputs."""
    return digests(smoke_run / "results")


@pytest.fixture
def copy_of_smoke(smoke_run, tmp_path):
    """A private copy of the complete smoke run (results and .snakemake metadata included)."""
    work = tmp_path / "repo"
    shutil.copytree(smoke_run, work, symlinks=True)
    return work
