"""The smoke workflow run once per session on a temporary copy of the repository.

Several test modules need a complete smoke run (outputs, reruns, kills, deleted artifacts); they
share this one (``smoke_run``) and must leave it complete, or work on a copy of it
(``copy_of_smoke``).
"""

import shutil

import pytest
from _smoke import CI, IGNORE, REPO, announce, digests, run_snakemake


@pytest.fixture(scope="session")
def smoke_run(tmp_path_factory, request):
    """A copy of the repository on which the smoke workflow (CI profile) has run to the end."""
    work = tmp_path_factory.mktemp("smoke") / "repo"
    shutil.copytree(REPO, work, ignore=IGNORE)
    announce(request, f"running the smoke workflow in {work} (minutes on 2 cores) ...")
    run_snakemake(work, *CI)
    announce(request, "smoke workflow complete")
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


@pytest.fixture(scope="session")
def parsed_workflow():
    """The Snakemake workflow object (config.yaml + config/smoke.yaml), parsed once (about 2 s;
    no DAG, no job runs), for tests of the rules' declarations."""
    from snakemake.api import SnakemakeApi
    from snakemake.settings.types import (
        ConfigSettings,
        DeploymentSettings,
        OutputSettings,
        Quietness,
        ResourceSettings,
        StorageSettings,
        WorkflowSettings,
    )

    with SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as api:
        workflow_api = api.workflow(
            resource_settings=ResourceSettings(cores=1),
            config_settings=ConfigSettings(
                configfiles=[REPO / "config.yaml", REPO / "config/smoke.yaml"]),
            storage_settings=StorageSettings(),
            workflow_settings=WorkflowSettings(),
            deployment_settings=DeploymentSettings(),
            snakefile=REPO / "Snakefile",
            workdir=REPO,
        )
        yield workflow_api._workflow  # parsed on first access
