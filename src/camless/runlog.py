"""Logging for pipeline stages: progress and failures go to the rule's ``log:`` file, and
warnings a user must see (withheld tones, a refit spread, an infeasible case) also to the
console (standard error, which Snakemake shows beside the job)."""

from __future__ import annotations

import contextlib
import logging
import os
import sys
from collections.abc import Iterator
from pathlib import Path

__all__ = ["stage_log"]


@contextlib.contextmanager
def stage_log(path: str | os.PathLike, stage: str) -> Iterator[logging.Logger]:
    """Log to ``path`` for the duration of a stage; an exception is logged, then re-raised.

    Records of level WARNING and above (from the stage's logger or any ``camless.*`` module)
    are printed on standard error too, as ``camless <stage> WARNING: <message>``.  The log
    carries no time stamps, so that it too is reproducible.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    logger = logging.getLogger(f"camless.stage.{stage}")
    logger.setLevel(logging.INFO)
    logger.propagate = False
    handler = logging.FileHandler(path, mode="w")
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    console = logging.StreamHandler(sys.stderr)
    console.setLevel(logging.WARNING)
    console.setFormatter(logging.Formatter(f"camless {stage} %(levelname)s: %(message)s"))
    # library modules log under "camless.*"; route them to the same file and console
    lib = logging.getLogger("camless")
    lib.setLevel(logging.INFO)
    for h in (handler, console):
        logger.addHandler(h)
        lib.addHandler(h)
    try:
        logger.info("stage %s started", stage)
        yield logger
        logger.info("stage %s finished", stage)
    except BaseException:
        logger.exception("stage %s failed", stage)
        raise
    finally:
        for h in (handler, console):
            lib.removeHandler(h)
            logger.removeHandler(h)
        handler.close()
