"""Numba's compile cost: one two-zone cycle in a fresh process, cold cache beside warm cache.

The compiled kernels (``@njit(cache=True)``) write their cache to ``NUMBA_CACHE_DIR``; the
workflow sets it to the working directory's ``.snakemake/numba-cache`` (not the shared source
tree).  A cold run (empty cache: the first job on a new machine or after a library edit) pays the
compilation; every later job loads the cache.  Both are timed here in fresh interpreters on the
same empty directory: first cold, then warm, with the ratio.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

_JOB = f"""
import time
t0 = time.perf_counter()
import yaml
from camless.engine.params import model_from_config
from camless.engine.twozone import simulate_two_zone
cfg = yaml.safe_load(open({str(REPO / "config.yaml")!r}))["engine"]
model = model_from_config(cfg, {str(REPO)!r})
simulate_two_zone(model, float(cfg["twozone"]["eta"]), flows=False)
print(time.perf_counter() - t0)
"""


def _job(cache_dir: str) -> float:
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    out = subprocess.run([sys.executable, "-c", _JOB], env=env, check=True, capture_output=True,
                         text=True)
    return float(out.stdout.split()[-1])


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="numba-cache-") as cache:
        cold = _job(cache)
        warm = min(_job(cache) for _ in range(2))
        files = sum(1 for _ in Path(cache).rglob("*.nbi"))
    print("one two-zone cycle in a fresh interpreter (imports + compile or cache load + run):")
    print(f"  cold cache (compiles): {cold:7.2f} s")
    print(f"  warm cache (loads)   : {warm:7.2f} s   ({files} cached kernels)")
    print(f"  ratio                : {cold / warm:7.1f}x  -> {cold - warm:.1f} s of compilation "
          f"paid once per machine and library version")


if __name__ == "__main__":
    main()
