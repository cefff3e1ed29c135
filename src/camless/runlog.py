"""Logging for pipeline stages: progress and failures go to the rule's ``log:`` file."""

from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Iterator
from pathlib import Path

__all__ = ["stage_log"]


@contextlib.contextmanager
def stage_log(path: str | os.PathLike, stage: str) -> Iterator[logging.Logger]:
    """Log to ``path`` for the duration of a stage; an exception is logged, then re-raised.

    The log carries no time stamps, so that it too is reproducible.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    logger = logging.getLogger(f"camless.stage.{stage}")
    logger.setLevel(logging.INFO)
    logger.propagate = False
    handler = logging.FileHandler(path, mode="w")
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    logger.addHandler(handler)
    # library modules log under "camless.*"; route them to the same file
    lib = logging.getLogger("camless")
    lib.setLevel(logging.INFO)
    lib.addHandler(handler)
    try:
        logger.info("stage %s started", stage)
        yield logger
        logger.info("stage %s finished", stage)
    except BaseException:
        logger.exception("stage %s failed", stage)
        raise
    finally:
        lib.removeHandler(handler)
        logger.removeHandler(handler)
        handler.close()
