"""Foundation speed: Snakefile parsing and the H1 evaluation.

1. ``snakemake -n`` on the full config (target <= 3 s) beside ``snakemake --version`` (the
   interpreter plus Snakemake's own start-up, the floor any Snakefile pays).
2. H1 on the full 9901-point grid: camless's batched resolvent solve beside python-control's
   ``StateSpace.frequency_response`` of the same linearization.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import control
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import best_time, report  # noqa: E402

from camless.actuator.linear import frequency_response, linearize  # noqa: E402
from camless.actuator.params import InnerLoop, load_table_3_1  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))


def _cmd(*args):
    return lambda: subprocess.run([SNAKEMAKE, *args], cwd=REPO, check=True,
                                  capture_output=True)


def main() -> None:
    dry = best_time(_cmd("-n", "--forceall", "--cores", "2"), repeat=3)
    floor = best_time(_cmd("--version"), repeat=3)
    print("snakemake -n --forceall (full config), target <= 3 s:")
    print(f"  snakemake -n       : {dry:6.2f} s   {'OK' if dry <= 3 else 'OVER TARGET'}")
    print(f"  snakemake --version: {floor:6.2f} s   (start-up floor)")
    print(f"  ratio              : {dry / floor:6.2f}x the floor "
          f"({dry - floor:.2f} s spent on this workflow)")

    params = load_table_3_1(REPO / "data/actuator/table_3_1.csv")
    model = linearize(params, InnerLoop(k_st=100.0, x_peq=2e-3))
    f = np.linspace(1.0, 100.0, 9901)
    sys_ct = control.ss(model.A, model.B, model.C, model.D)
    ours = best_time(lambda: frequency_response(model, f))
    theirs = best_time(lambda: sys_ct.frequency_response(2 * np.pi * f))
    report("H1 on 9901 frequencies", ours, "control", theirs)


if __name__ == "__main__":
    main()
