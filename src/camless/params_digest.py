"""Rule params that Snakemake records, and prints in a dry run's reasons, as a short digest.

Snakemake stores ``repr(value)`` of every param beside each output and, when a stored value
differs from today's, prints both in full ("Params have changed since last execution: before:
... now: ...").  A settings dictionary of a few kB makes that line unreadable.  :class:`Digest`
is the same dictionary (scripts read it as before) whose ``repr`` is a sha256 digest of its
canonical JSON: any changed value changes the digest, so exactly the stages whose settings
changed rerun, and the reason reads ``before: <science sha256:1a2b...> now: <science
sha256:9f8e...>``.  (A string param cannot carry its own ``repr``: Snakemake formats string
params with the job's wildcards, which returns a plain ``str``; the ``code=`` hash therefore
prints as its 64 hex digits, which is short enough.)  Standard library only (used at Snakefile
parse time).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from typing import Any

__all__ = ["Digest", "canonical_json", "digest"]


def canonical_json(value: Any) -> str:
    """Sorted-key, separator-free JSON (non-JSON values by ``repr``): the digest's input."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=repr)


class Digest(dict):
    """A dict whose ``repr`` is ``<label sha256:first 16 hex digits>`` of its content."""

    label: str = "params"

    def __init__(self, mapping: Mapping[str, Any] = (), label: str = "params"):
        super().__init__(mapping)
        self.label = label

    def sha256(self) -> str:
        return hashlib.sha256(canonical_json(dict(self)).encode()).hexdigest()

    def __repr__(self) -> str:
        return f"<{self.label} sha256:{self.sha256()[:16]}>"

    def __reduce__(self):  # pickled into the job's script, which gets a plain dict
        return (dict, (dict(self),))


def digest(mapping: Mapping[str, Any], label: str = "science") -> Digest:
    """``mapping`` as a :class:`Digest` labelled ``label`` (the param's name)."""
    return Digest(mapping, label)

