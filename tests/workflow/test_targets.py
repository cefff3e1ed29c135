"""Every artifact is a target of the default run, so a missing one is always rebuilt.

Holds every strand, present and future, to it: the dry run of the whole DAG lists each job's
outputs, and each must be an input of ``rule all`` (``default_targets()`` in
workflow/rules/common.smk collects them).  Then on a complete smoke run: deleting an
intermediate makes a plain ``snakemake -n`` plan its rebuild.
"""

import re
import shutil

import pytest
from _smoke import CI, REPO, run_snakemake

pytestmark = pytest.mark.workflow


def _targets(workdir, *profile):
    """Inputs of ``rule all`` (the default targets), from a forced dry run."""
    out = run_snakemake(workdir, "-n", "--forceall", *profile)
    block = out.split("rule all:", 1)[1]
    return set(re.search(r"^    input: (.*)$", block, re.M).group(1).split(", "))


def _outputs(workdir, *profile):
    """``{output file: (rule, plan)}`` of every job in the DAG (``snakemake --summary``)."""
    out = run_snakemake(workdir, "--summary", *profile)
    rows = [ln.split("\t") for ln in out.splitlines() if ln.startswith("results/")]
    return {row[0]: (row[2], row[-1]) for row in rows}


@pytest.mark.parametrize("profile", [(), CI], ids=["full", "smoke"])
def test_every_artifact_is_a_target_of_the_default_run(profile):
    targets = _targets(REPO, *profile)
    outputs = _outputs(REPO, *profile)
    assert len(outputs) > 20
    missing = sorted(f"{f} (rule {rule})" for f, (rule, _) in outputs.items() if f not in targets)
    assert not missing, ("not a target of the default run, so never rebuilt once deleted "
                         f"(append it to ALL_TARGETS): {missing}")


def test_deleting_an_intermediate_plans_its_rebuild(copy_of_smoke):
    results = copy_of_smoke / "results"
    assert "Nothing to be done" in run_snakemake(copy_of_smoke, "-n", *CI)
    deleted = ["engine/calibration.h5", "engine/sensitivity/lift_1.h5",
               "volterra/volterra_gfrf.h5", "volterra/sweep/tanh_A1.25mm.h5"]
    deleted = [rel for rel in deleted if (results / rel).is_file()]
    assert deleted
    for rel in deleted:
        (results / rel).unlink()
    plan = _outputs(copy_of_smoke, *CI)
    for rel in deleted:
        assert plan[f"results/{rel}"][1] == "update pending", (rel, plan[f"results/{rel}"])
    shutil.rmtree(copy_of_smoke)
