"""Run every benchmark (benchmarks/bench_*.py) side by side with its baseline; print ratios.

Each ``bench_<name>.py`` exposes ``main()``, which times the fast path and the named baseline in
one run and prints both times and the ratio.  Usage: ``python benchmarks/run.py [name ...]``.
"""

from __future__ import annotations

import importlib.util
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _load(path: Path):
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def main(argv: list[str]) -> int:
    files = sorted(HERE.glob("bench_*.py"))
    if argv:
        files = [f for f in files if f.stem.removeprefix("bench_") in argv]
    failed = []
    for path in files:
        print(f"=== {path.stem} ===", flush=True)
        t0 = time.perf_counter()
        try:
            _load(path).main()
        except Exception as exc:  # keep going: report every benchmark
            failed.append(path.stem)
            print(f"FAILED: {type(exc).__name__}: {exc}", flush=True)
        print(f"--- {path.stem}: {time.perf_counter() - t0:.1f} s\n", flush=True)
    if failed:
        print("failed benchmarks:", ", ".join(failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
