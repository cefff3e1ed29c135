"""Configuration: schema loading and validation, and the registry of strand checks.

The one home of configuration code.  Both modules run at Snakefile parse time, so they import
only the standard library, PyYAML, jsonschema and stdlib-only camless modules:

- :mod:`camless.config.schema` -- :func:`load_schema` (YAML JSON-schema with ``$ref`` to sibling
  files), :func:`validate_config` (schema, then cross-field checks; every problem at once, each
  naming its dotted key), :class:`ConfigError`;
- :mod:`camless.config.registry` -- ``STRAND_CHECKS``, every strand's cross-field check
  ``check_<strand>_config(config, root)``, and :func:`~camless.config.registry.cross_checks`.
  A new strand appends its check there.

This package imports only :mod:`camless.config.schema`; import the registry explicitly
(``from camless.config.registry import STRAND_CHECKS``) so that a strand's library can use
:class:`ConfigError` without importing every other strand's checks.
"""

from camless.config.schema import (
    ConfigError,
    describe_allowed,
    load_schema,
    non_finite_numbers,
    schema_leaves,
    validate_config,
)

__all__ = ["ConfigError", "describe_allowed", "load_schema", "non_finite_numbers",
           "schema_leaves", "validate_config"]
