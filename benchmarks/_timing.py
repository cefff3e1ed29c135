"""Timing helpers shared by the benchmarks (best of repeats, side-by-side report)."""

from __future__ import annotations

import time
from collections.abc import Callable


def best_time(fn: Callable[[], object], repeat: int = 5, number: int = 1) -> float:
    """Best wall time [s] of ``number`` calls, over ``repeat`` repeats (after one warm-up)."""
    fn()
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def report(what: str, ours: float, baseline_name: str, baseline: float,
           target: str = "") -> None:
    """Print both timings and the speed-up ratio baseline/ours."""
    print(f"{what}:")
    print(f"  camless   : {ours * 1e3:10.3f} ms")
    print(f"  {baseline_name:<10}: {baseline * 1e3:10.3f} ms")
    print(f"  ratio     : {baseline / ours:10.1f}x faster" + (f"   (target: {target})"
                                                              if target else ""))
