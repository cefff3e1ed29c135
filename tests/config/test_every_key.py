"""No bad value gets past the parser: every key of the schema, tried with bad values.

Iterates over the schema itself (every leaf of config.yaml with the schema node that governs it,
for every strand registered in workflow/schemas/config.schema.yaml), so a strand added later is
covered without editing this file.  Each bad value must make the validation that the Snakefile
runs at parse time (schema, non-finite numbers, then the registered strand checks) fail with the
dotted key in the message; one case runs snakemake itself and checks that no job starts.
"""

import copy
import math
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from camless.config import ConfigError, load_schema, schema_leaves, validate_config
from camless.config.registry import cross_checks

REPO = Path(__file__).resolve().parents[2]
SCHEMA = load_schema(REPO / "workflow/schemas/config.schema.yaml")
CONFIG = yaml.safe_load((REPO / "config.yaml").read_text())
LEAVES = schema_leaves(CONFIG, SCHEMA)


def _dotted(path):
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _types(schema):
    typ = schema.get("type", [])
    return set([typ] if isinstance(typ, str) else typ)


def _out_of_range(schema):
    """Values just outside the schema's bounds (empty when it has none)."""
    bad = []
    step = 1 if "integer" in _types(schema) else None
    if "minimum" in schema:
        lo = schema["minimum"]
        bad.append(lo - (step or max(1.0, abs(lo) * 0.5)))
    if "exclusiveMinimum" in schema:
        bad.append(schema["exclusiveMinimum"])
    if "maximum" in schema:
        hi = schema["maximum"]
        bad.append(hi + (step or max(1.0, abs(hi))))
    if "exclusiveMaximum" in schema:
        bad.append(schema["exclusiveMaximum"])
    if "enum" in schema:
        bad.append("not-one-of-the-choices")
    if "pattern" in schema:
        bad.append("\n")
    return bad


def _bad_values(value, schema):
    """``(label, bad value)`` for one leaf: NaN, +-inf, a wrong type, out of range."""
    types = _types(schema)
    cases = []
    if types & {"number", "integer"}:
        cases += [("nan", math.nan), ("inf", math.inf), ("-inf", -math.inf),
                  ("wrong type", "a string")]
        if "integer" in types:
            cases.append(("not an integer", 2.5))
    elif "string" in types:
        cases.append(("wrong type", 3.5))
    elif "boolean" in types:
        cases.append(("wrong type", "yes"))
    elif "array" in types:
        item = schema.get("items", {})
        cases.append(("wrong type", "a string"))
        if value and _types(item) & {"number", "integer"}:
            cases += [("nan item", [math.nan, *value[1:]]), ("inf item", [math.inf, *value[1:]])]
        if value:
            cases += [(f"item {v!r}", [v, *value[1:]]) for v in _out_of_range(item)]
        if "maxItems" in schema:
            cases.append(("too many items", list(value) + [value[-1] if value else 0]
                          * (schema["maxItems"] + 1 - len(value))))
        if schema.get("minItems", 0) > 0:
            cases.append(("too few items", list(value)[: schema["minItems"] - 1]))
    cases += [(f"out of range {v!r}", v) for v in _out_of_range(schema)
              if not types & {"array"}]
    return cases


CASES = [(path, label, bad) for path, value, schema in LEAVES
         for label, bad in _bad_values(value, schema)]


def _set(cfg, path, value):
    node = cfg
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


def test_the_walk_covers_every_strand_and_key():
    strands = set(SCHEMA["properties"])
    assert {path[0] for path, _, _ in LEAVES} == strands
    assert len(LEAVES) > 50
    untyped = [_dotted(p) for p, _, s in LEAVES if not _types(s) and "enum" not in s]
    assert not untyped, f"schema nodes without a type: {untyped}"


@pytest.mark.parametrize(("path", "value", "schema"), LEAVES,
                         ids=[_dotted(p) for p, _, _ in LEAVES])
def test_every_number_is_bounded_both_ways(path, value, schema):
    node = schema.get("items", schema) if "array" in _types(schema) else schema
    if _types(node) & {"number", "integer"}:
        assert {"minimum", "exclusiveMinimum"} & set(node), f"{_dotted(path)}: no lower bound"
        assert {"maximum", "exclusiveMaximum"} & set(node), f"{_dotted(path)}: no upper bound"
    if "array" in _types(schema):
        assert "maxItems" in schema, f"{_dotted(path)}: arrays need maxItems (a size bound)"


@pytest.mark.parametrize(("path", "label", "bad"), CASES,
                         ids=[f"{_dotted(p)}={label}" for p, label, _ in CASES])
def test_bad_value_is_rejected_naming_the_key(path, label, bad):
    cfg = copy.deepcopy(CONFIG)
    _set(cfg, path, bad)
    with pytest.raises(ConfigError) as info:
        validate_config(cfg, SCHEMA, cross_checks(REPO))
    key = _dotted([p for p in path if not isinstance(p, int)])
    assert key in str(info.value), str(info.value)


@pytest.mark.workflow
def test_nan_stops_snakemake_before_any_job(tmp_path):
    path, _, _ = next(leaf for leaf in LEAVES if "number" in _types(leaf[2]))
    override = tmp_path / "nan.yaml"
    node = value = {}
    for key in path[:-1]:
        node[key] = {}
        node = node[key]
    node[path[-1]] = float("nan")
    override.write_text(yaml.safe_dump(value))
    snakemake = Path(sys.executable).with_name("snakemake")
    proc = subprocess.run([str(snakemake), "-n", "--cores", "1", "--configfile", str(override)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert f"key '{_dotted(path)}': nan is not a finite number" in out, out
    assert "Job stats" not in out


@pytest.mark.workflow
def test_a_missing_configfile_is_named(tmp_path):
    """Snakemake reads --configfile before the Snakefile, so the workflow cannot catch this;
    README documents what the user sees: a traceback ending in a FileNotFoundError naming it."""
    missing = tmp_path / "no-such-config.yaml"
    snakemake = Path(sys.executable).with_name("snakemake")
    proc = subprocess.run([str(snakemake), "-n", "--cores", "1", "--configfile", str(missing)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0
    out = proc.stdout + proc.stderr
    assert f"FileNotFoundError: [Errno 2] No such file or directory: '{missing}'" in out, out
