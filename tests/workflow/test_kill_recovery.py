"""A kill -9 of the whole run is survived by the README's one recovery command.

A forced smoke run is killed (SIGKILL to its process group: Snakemake and every job) at several
points; then the documented command, ``snakemake --unlock && snakemake`` with the run's options,
must finish the run with every artifact byte-identical to an uninterrupted run, and leave no
orphaned ``.snakemake/scripts/tmp*.py`` nor half-written temporaries.  One kill point runs in
``make test``; the others are marked slow.
"""

import os
import re
import signal
import subprocess
import time

import pytest
from _smoke import CI, SNAKEMAKE, digests, run_snakemake

pytestmark = pytest.mark.workflow

#: README "Recovery after a kill": the one command (here with the smoke run's options)
RECOVERY = (("--unlock", *CI), CI)


def _kill_forced_run(work, finished_jobs, extra_delay_s=0.0):
    """Start ``snakemake --forceall`` and SIGKILL its process group once ``finished_jobs``
    jobs have finished (0: while the first jobs run).  Returns the number finished."""
    proc = subprocess.Popen([SNAKEMAKE, *CI, "--forceall"], cwd=work, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            start_new_session=True)
    done, started, lines = 0, 0, []
    deadline = time.monotonic() + 600
    try:
        for line in proc.stdout:
            lines.append(line)
            started += bool(re.match(r"(local)?rule \w+:|Job \d+: ", line))
            done += bool(re.search(r"\d+ of \d+ steps \(", line))
            if (done >= finished_jobs and started > done) or time.monotonic() > deadline:
                break
        time.sleep(extra_delay_s)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert "steps (100%) done" not in "".join(lines), "the run finished before the kill"
    return done


def _assert_recovered(work, expected):
    for args in RECOVERY:
        run_snakemake(work, *args)
    assert digests(work / "results") == expected
    assert not list((work / ".snakemake/scripts").glob("tmp*.py")), "orphaned job scripts"
    assert not [p for p in (work / "results").rglob(".*") if p.is_file()], "stale temporaries"
    assert "Nothing to be done" in run_snakemake(work, "-n", *CI)


@pytest.mark.parametrize("finished", [
    3,
    pytest.param(0, marks=pytest.mark.slow),
    pytest.param(12, marks=pytest.mark.slow),
    pytest.param(25, marks=pytest.mark.slow),
], ids=lambda n: f"after_{n}_jobs")
def test_kill_then_recovery_is_byte_identical(copy_of_smoke, smoke_digests, finished):
    _kill_forced_run(copy_of_smoke, finished, extra_delay_s=0.3)
    # a plain rerun stops on the killed run's lock: why the recovery command starts with --unlock
    proc = subprocess.run([SNAKEMAKE, *CI], cwd=copy_of_smoke, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode != 0 and "--unlock" in proc.stdout + proc.stderr
    _assert_recovered(copy_of_smoke, smoke_digests)
