"""The registry of every strand's cross-field configuration checks: ``STRAND_CHECKS``.

The Snakefile (``workflow/rules/common.smk``) and the tests both take the list from here, so
they cannot drift apart.  Imported at parse time: each strand's ``checks`` module uses only the
standard library.  A new strand adds ``check_<strand>_config(config, root) -> Iterator[str]``
(in ``src/camless/<strand>/checks.py``) to ``STRAND_CHECKS`` below.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

from camless.actuator.checks import check_actuator_config
from camless.control.checks import check_control_config
from camless.engine.checks import check_engine_config
from camless.identification.checks import check_identification_config
from camless.imaging.checks import check_imaging_config
from camless.volterra.checks import check_volterra_config

__all__ = ["STRAND_CHECKS", "cross_checks"]

#: ``check(config, root) -> Iterator[str]`` of every strand, in config order
STRAND_CHECKS = (check_actuator_config, check_engine_config, check_volterra_config,
                 check_identification_config, check_imaging_config,
                 check_control_config)


def cross_checks(root: str | Path) -> list[Callable[[Mapping[str, Any]], Iterable[str]]]:
    """The strand checks bound to the repository root (paths in config are relative to it)."""
    return [functools.partial(check, root=root) for check in STRAND_CHECKS]
