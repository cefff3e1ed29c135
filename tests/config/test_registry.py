"""The strand-check registry holds every strand's check, and parsing stays standard-library only."""

import importlib
import subprocess
import sys
from pathlib import Path

from camless.config.registry import STRAND_CHECKS

SRC = Path(__file__).resolve().parents[2] / "src/camless"


def test_every_strand_check_is_registered():
    """A ``check_<strand>_config`` in ``src/camless/<strand>/checks.py`` is in STRAND_CHECKS."""
    found = []
    for path in sorted(SRC.glob("*/checks.py")):
        module = importlib.import_module(f"camless.{path.parent.name}.checks")
        found += [getattr(module, n) for n in dir(module)
                  if n.startswith("check_") and n.endswith("_config")]
    assert found
    missing = [f"{f.__module__}.{f.__name__}" for f in found if f not in STRAND_CHECKS]
    assert not missing, f"add to STRAND_CHECKS in src/camless/config/registry.py: {missing}"


def test_config_validation_imports_no_numerical_stack():
    """The Snakefile imports the registry at parse time: no numpy, scipy, numba, h5py."""
    code = ("import sys, camless.config, camless.config.registry; "
            "print(sorted(m for m in ('numpy', 'scipy', 'numba', 'h5py', 'cantera', 'matplotlib')"
            " if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout
