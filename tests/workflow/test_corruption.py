"""Corruption is detected, not read: bytes flipped inside a dataset of an upstream artifact.

On a copy of the complete smoke run: a downstream stage that reads the damaged file fails with
the file, the dataset and the rebuild command in its log; ``camless verify`` names it and prints
the ``--forcerun`` line; running that line restores every artifact byte for byte.
"""

import shlex
import subprocess
import sys

import h5py
import pytest
from _smoke import CI, SNAKEMAKE, digests, run_snakemake

pytestmark = pytest.mark.workflow


def test_flipped_bytes_are_caught_named_and_rebuilt(copy_of_smoke, smoke_digests):
    target = copy_of_smoke / "results/actuator/h1.h5"
    with h5py.File(target) as h5:
        offset = h5["H1"].id.get_offset()
    raw = bytearray(target.read_bytes())
    raw[offset + 8] ^= 0xFF
    target.write_bytes(bytes(raw))

    proc = subprocess.run([SNAKEMAKE, *CI, "--forcerun", "plot_actuator_h1"],
                          cwd=copy_of_smoke, capture_output=True, text=True, timeout=600)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "results/actuator/h1.h5: dataset 'H1' is corrupt" in out, out
    assert "snakemake --forcerun results/actuator/h1.h5" in out

    verify = subprocess.run([sys.executable, "-m", "camless.verify", "results",
                             "--snakemake-args", " ".join(CI)], cwd=copy_of_smoke,
                            capture_output=True, text=True, timeout=300)
    assert verify.returncode == 1
    assert "DAMAGED results/actuator/h1.h5: dataset 'H1' is corrupt" in verify.stdout
    line = verify.stdout.strip().splitlines()[-1]
    assert line == f"snakemake {' '.join(CI)} --forcerun results/actuator/h1.h5", line

    run_snakemake(copy_of_smoke, *shlex.split(line)[1:])
    assert digests(copy_of_smoke / "results") == smoke_digests
