"""Configuration validation: JSON schema plus cross-field checks, with messages naming keys.

Used by the Snakefile at parse time, so it imports only the standard library, PyYAML and
jsonschema.  Every problem is collected and reported at once, each line naming the dotted key
(``actuator.inner_loop.k_st_A_per_m``) and what is allowed there.

Non-finite numbers (``.nan``, ``.inf`` in YAML) are rejected everywhere before the schema runs:
JSON-schema comparisons are false for NaN, so ``minimum``/``maximum`` alone would let them pass.
"""

from __future__ import annotations

import copy
import math
import os
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

import yaml
from jsonschema import Draft202012Validator

__all__ = ["ConfigError", "describe_allowed", "load_schema", "non_finite_numbers",
           "schema_leaves", "validate_config"]

CrossCheck = Callable[[Mapping[str, Any]], Iterable[str]]


class ConfigError(ValueError):
    """The configuration is invalid; the message lists every problem, one per line."""


def load_schema(path: str | os.PathLike) -> dict:
    """Load a YAML JSON-schema, inlining ``{"$ref": "<file>.yaml"}`` references to sibling files.

    Each strand keeps its section of the schema in its own file
    (``workflow/schemas/<strand>.schema.yaml``); the top-level schema refers to them by name.
    """
    path = Path(path)

    def resolve(node: Any, base: Path, seen: tuple[Path, ...]) -> Any:
        if isinstance(node, dict):
            ref = node.get("$ref")
            if isinstance(ref, str) and not ref.startswith("#"):
                target = (base / ref).resolve()
                if target in seen:
                    raise ConfigError(f"schema {path}: circular $ref to {target}")
                if not target.is_file():
                    raise ConfigError(f"schema {path}: $ref target {ref!r} not found in {base}")
                sub = yaml.safe_load(target.read_text())
                sub.pop("$schema", None)
                return resolve(sub, target.parent, (*seen, target))
            return {k: resolve(v, base, seen) for k, v in node.items()}
        if isinstance(node, list):
            return [resolve(v, base, seen) for v in node]
        return node

    return resolve(yaml.safe_load(path.read_text()), path.parent, (path.resolve(),))


def describe_allowed(schema: Mapping[str, Any]) -> str:
    """Human-readable summary of what a schema node allows (type, range, choices)."""
    parts: list[str] = []
    if "enum" in schema:
        parts.append("one of " + ", ".join(repr(v) for v in schema["enum"]))
    typ = schema.get("type")
    if typ is not None:
        parts.append(" or ".join(typ) if isinstance(typ, list) else str(typ))
    bounds = []
    if "exclusiveMinimum" in schema:
        bounds.append(f"> {schema['exclusiveMinimum']}")
    if "minimum" in schema:
        bounds.append(f">= {schema['minimum']}")
    if "exclusiveMaximum" in schema:
        bounds.append(f"< {schema['exclusiveMaximum']}")
    if "maximum" in schema:
        bounds.append(f"<= {schema['maximum']}")
    if bounds:
        parts.append(" and ".join(bounds))
    if "minItems" in schema or "maxItems" in schema:
        lo, hi = schema.get("minItems", 0), schema.get("maxItems", "any")
        parts.append(f"with {lo} to {hi} items")
    if "items" in schema and isinstance(schema["items"], Mapping):
        inner = describe_allowed(schema["items"])
        if inner:
            parts.append(f"each item {inner}")
    if "pattern" in schema:
        parts.append(f"matching /{schema['pattern']}/")
    if "properties" in schema:
        parts.append("keys: " + ", ".join(schema["properties"]))
    return ", ".join(parts) if parts else "see the schema"


def _key(path: Iterable[Any]) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "<root>"


def _message(err) -> str:
    key = _key(err.absolute_path)
    v = err.validator
    if v == "required":
        missing = [r for r in err.validator_value if r not in (err.instance or {})]
        sub = err.schema.get("properties", {})
        lines = []
        for name in missing:
            full = f"{key}.{name}" if key != "<root>" else name
            allowed = describe_allowed(sub.get(name, {}))
            lines.append(f"missing key '{full}' (allowed: {allowed})")
        return "\n".join(lines)
    if v == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed))
        lines = []
        for name in extra:
            full = f"{key}.{name}" if key != "<root>" else name
            lines.append(f"unknown key '{full}' (allowed keys here: {', '.join(allowed)})")
        return "\n".join(lines)
    return (f"key '{key}': {err.instance!r} is not allowed ({err.message}); "
            f"allowed: {describe_allowed(err.schema)}")


def _subschema(schema: Mapping[str, Any], key: Any) -> Mapping[str, Any]:
    """The schema of ``key`` inside an object (str key) or array (int key) schema node."""
    if isinstance(key, int):
        items = schema.get("items", {})
        prefix = schema.get("prefixItems", [])
        return prefix[key] if key < len(prefix) else (items if isinstance(items, Mapping) else {})
    props = schema.get("properties", {})
    if key in props:
        return props[key]
    extra = schema.get("additionalProperties", {})
    return extra if isinstance(extra, Mapping) else {}


def non_finite_numbers(config: Any, schema: Mapping[str, Any] | None = None,
                       path: tuple = ()) -> list[str]:
    """One message per NaN or infinite number anywhere in ``config``, naming its dotted key."""
    schema = schema or {}
    problems: list[str] = []
    if isinstance(config, float) and not math.isfinite(config):
        problems.append(f"key '{_key(path)}': {config!r} is not a finite number; allowed: "
                        f"{describe_allowed(schema)}")
    elif isinstance(config, Mapping):
        for k, v in config.items():
            problems += non_finite_numbers(v, _subschema(schema, k), (*path, k))
    elif isinstance(config, (list, tuple)):
        for i, v in enumerate(config):
            problems += non_finite_numbers(v, _subschema(schema, i), (*path, i))
    return problems


def schema_leaves(config: Any, schema: Mapping[str, Any],
                  path: tuple = ()) -> list[tuple[tuple, Any, Mapping[str, Any]]]:
    """``(key path, value, schema)`` of every scalar and every array of scalars in ``config``.

    Walks the config and its schema together (``properties``, ``additionalProperties``,
    ``items``), so that a test can try bad values at every key the schema governs.
    """
    if isinstance(config, Mapping):
        out = []
        for k, v in config.items():
            out += schema_leaves(v, _subschema(schema, k), (*path, k))
        return out
    if isinstance(config, list) and any(isinstance(v, (Mapping, list)) for v in config):
        out = []
        for i, v in enumerate(config):
            out += schema_leaves(v, _subschema(schema, i), (*path, i))
        return out
    return [(path, config, schema)]


def validate_config(config: Mapping[str, Any], schema: Mapping[str, Any],
                    checks: Iterable[CrossCheck] = ()) -> None:
    """Validate ``config`` against ``schema`` then run cross-field ``checks``.

    Parameters
    ----------
    config : mapping
        The merged Snakemake configuration.
    schema : mapping
        JSON schema (draft 2020-12), e.g. from :func:`load_schema`.
    checks : iterable of callables
        Each takes the config and yields messages (naming keys) for cross-field problems.
        Checks run only when the schema passes and every number is finite, so they can rely
        on types, ranges and required keys.

    Raises
    ------
    ConfigError
        Listing every problem found, one per line.
    """
    validator = Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(copy.deepcopy(dict(config))),
                    key=lambda e: (_key(e.absolute_path), e.validator))
    problems = non_finite_numbers(config, schema)
    problems += [m for e in errors for m in _message(e).splitlines()]
    if not problems:
        for check in checks:
            problems.extend(check(config))
    if problems:
        raise ConfigError("invalid configuration:\n  - " + "\n  - ".join(problems))
