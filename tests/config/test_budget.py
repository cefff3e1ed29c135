"""Sizes bounded by one job's memory and time, the estimate in the message (parse time)."""

import copy
from pathlib import Path

import pytest
import yaml

from camless.config import ConfigError, load_schema, validate_config
from camless.config.budget import JOB_MEMORY_BYTES, JOB_SECONDS, format_bytes, over_budget
from camless.config.registry import cross_checks

REPO = Path(__file__).resolve().parents[2]
SCHEMA = load_schema(REPO / "workflow/schemas/config.schema.yaml")
CONFIG = yaml.safe_load((REPO / "config.yaml").read_text())


@pytest.mark.parametrize(("path", "value", "needles"), [
    (("engine", "output_step_cad"), 1e-7,
     ["'engine.output_step_cad'", "TiB of memory", "7.2e+09 output points"]),
    (("volterra", "spectra", "n_frequencies"), 100000,
     ["'volterra.spectra.n_frequencies'", "volterra_sweep job would run for about 8.33 h"]),
    (("volterra", "gfrf", "n_grid"), 2001,
     ["'volterra.gfrf.n_grid'", "8.95 GiB of memory", "2001^2 grid points"]),
])
def test_a_size_beyond_one_job_is_rejected_with_the_estimate(path, value, needles):
    cfg = copy.deepcopy(CONFIG)
    node = cfg
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    with pytest.raises(ConfigError) as info:
        validate_config(cfg, SCHEMA, cross_checks(REPO))
    msg = str(info.value)
    for needle in needles:
        assert needle in msg, msg
    assert "allowed: at most" in msg


def test_the_shipped_sizes_fit_with_room():
    """The full config's largest jobs stay well inside the budget (the smoke one's too)."""
    validate_config(CONFIG, SCHEMA, cross_checks(REPO))
    cfg = copy.deepcopy(CONFIG)
    cfg["engine"]["output_step_cad"] = 0.01     # 100x finer than shipped
    cfg["volterra"]["gfrf"]["n_grid"] = 801       # 4x finer than shipped
    validate_config(cfg, SCHEMA, cross_checks(REPO))


def test_over_budget_formats_and_thresholds():
    assert list(over_budget(["a.b"], stage="s", how="h", memory_bytes=JOB_MEMORY_BYTES,
                            seconds=JOB_SECONDS)) == []
    (msg,) = over_budget(["a.b", "a.c"], stage="s", how="3 x 4", memory_bytes=3 * 2**30)
    assert msg.startswith("keys 'a.b', 'a.c': the s job would need about 3 GiB of memory (3 x 4)")
    assert format_bytes(1536) == "1.5 KiB"
