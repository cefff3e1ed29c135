"""The test suite collects: no two test modules share a basename (pytest's default import mode
imports each as a top-level module, so a second ``test_plots.py`` stops the whole run)."""

from collections import defaultdict
from pathlib import Path

TESTS = Path(__file__).resolve().parent


def test_test_module_basenames_are_unique():
    seen = defaultdict(list)
    for path in TESTS.rglob("test_*.py"):
        seen[path.name].append(str(path.relative_to(TESTS)))
    clashes = {name: paths for name, paths in seen.items() if len(paths) > 1}
    assert not clashes, f"rename so that each basename is unique: {clashes}"
