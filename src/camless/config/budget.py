"""Size budgets: every size setting bounded by what one job can hold in memory and do in time.

A strand's cross-field check (``check_<strand>_config``) estimates, from the size keys of its
section, the memory and the run time of its largest job, and yields :func:`over_budget`'s
message when an estimate exceeds the budget of one job.  The message names the keys, the
estimate and how it was made, so a user sees ``54 GiB`` at parse time instead of a killed job.
Standard library only (parse time).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

__all__ = ["JOB_MEMORY_BYTES", "JOB_SECONDS", "format_bytes", "format_seconds", "over_budget"]

#: memory one job may use: the SLURM profile's largest request is 2 GB, a laptop has a few
JOB_MEMORY_BYTES = 2 * 2**30
#: run time one job may take on one core: the SLURM profile's limits are 5-15 min
JOB_SECONDS = 600.0


def format_bytes(n: float) -> str:
    for unit, size in (("TiB", 2**40), ("GiB", 2**30), ("MiB", 2**20), ("KiB", 2**10)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n:.0f} B"


def format_seconds(s: float) -> str:
    if s >= 86400:
        return f"{s / 86400:.3g} days"
    if s >= 3600:
        return f"{s / 3600:.3g} h"
    if s >= 60:
        return f"{s / 60:.3g} min"
    return f"{s:.3g} s"


def over_budget(keys: Iterable[str], *, stage: str, how: str, memory_bytes: float = 0.0,
                seconds: float = 0.0) -> Iterator[str]:
    """Messages for an estimate above :data:`JOB_MEMORY_BYTES` or :data:`JOB_SECONDS`.

    Parameters
    ----------
    keys : iterable of str
        The dotted size keys the estimate depends on.
    stage : str
        The rule whose job the estimate is for.
    how : str
        The estimate's formula in words, e.g. ``"720 CAD / 1e-07 CAD x 40 arrays x 8 B"``.
    memory_bytes, seconds : float
        The estimate.
    """
    names = ", ".join(f"'{k}'" for k in keys)
    label = "key" if "," not in names else "keys"
    if memory_bytes > JOB_MEMORY_BYTES:
        yield (f"{label} {names}: the {stage} job would need about {format_bytes(memory_bytes)} "
               f"of memory ({how}); allowed: at most {format_bytes(JOB_MEMORY_BYTES)} per job")
    if seconds > JOB_SECONDS:
        yield (f"{label} {names}: the {stage} job would run for about {format_seconds(seconds)} "
               f"({how}); allowed: at most {format_seconds(JOB_SECONDS)} per job")
