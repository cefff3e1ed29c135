"""Which stages of the workflow are local rules: on a cluster they run on the submitting host.

The figure, claims and table stages take about a second on one CPU; as batch jobs each would pay
a job's start and two parses of the Snakefile (the job and its step).  By name, so a new
strand's stages follow without an edit: ``workflow/rules/common.smk`` applies it, and the SLURM
profile's test (``tests/workflow/test_profiles.py``) holds every other stage to a group job.
Standard library only: it runs at Snakefile parse time.
"""

from __future__ import annotations

__all__ = ["is_local_rule"]

_PREFIXES = ("plot_", "claims", "report_table_")
_NAMES = ("all", "coverage")
_SUFFIX = "_table"


def is_local_rule(rule: str) -> bool:
    """Whether ``rule`` is a local rule: ``all``, ``coverage``, every ``plot_*``, ``claims*`` and
    ``report_table_*`` rule and the ``*_table`` summaries."""
    return rule in _NAMES or rule.startswith(_PREFIXES) or rule.endswith(_SUFFIX)
