"""Thread count of the numba-parallel kernels (the sine sweeps' and the records' ``prange``).

Snakemake sets ``OMP_NUM_THREADS`` and friends to a rule's ``threads`` but not numba's count,
which defaults to every CPU of the machine: on a batch node with a 1-CPU allocation a sweep
would start one thread per core of the node.  A stage script calls :func:`use_threads` with its
rule's ``threads``.  The kernels' results do not depend on the count (each tone is computed by
one thread, in the same order; ``tests/actuator/test_thread_count.py``).
"""

from __future__ import annotations

__all__ = ["use_threads"]


def use_threads(n: int) -> int:
    """Run numba's parallel loops on ``n`` threads (at least 1, at most numba's
    ``NUMBA_NUM_THREADS``); returns the count set."""
    import numba

    count = max(1, min(int(n), numba.config.NUMBA_NUM_THREADS))
    numba.set_num_threads(count)
    return count
