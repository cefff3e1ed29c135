"""Content hash of the library code a workflow script uses, for Snakemake's rerun triggers.

Snakemake cannot see edits to an installed library.  Each rule therefore passes
``params: code=code_sha256(script)``: the hash of the script and of every ``camless`` module it
imports, followed transitively through the package's own imports (parsed with :mod:`ast`, never
executed).  Editing one module changes the hash of exactly the rules whose scripts reach it, and
Snakemake reruns those (``rerun-triggers: params``).  Standard library only: runs at parse time.
"""

from __future__ import annotations

import ast
import hashlib
import os
from functools import cache
from pathlib import Path

__all__ = ["code_sha256", "module_closure"]

PACKAGE = "camless"


def _module_file(src_root: Path, dotted: str) -> Path | None:
    base = src_root.joinpath(*dotted.split("."))
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    return None


def _imports(path: Path, dotted: str | None) -> set[str]:
    """Dotted names of ``camless`` modules imported by the file (absolute and relative)."""
    stat = path.stat()
    return set(_parsed_imports(path, dotted, stat.st_mtime_ns, stat.st_size))


@cache
def _parsed_imports(path: Path, dotted: str | None, mtime_ns: int, size: int) -> frozenset[str]:
    """:func:`_imports` of one version of a file: each module is parsed once per process
    (the Snakefile hashes ~30 rules whose closures share most modules)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    is_pkg = path.name == "__init__.py"
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level and dotted:
                parts = dotted.split(".")
                parent = parts if is_pkg else parts[:-1]
                parent = parent[: len(parent) - (node.level - 1)]
                mod = ".".join(parent + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            names.add(mod)
            names.update(f"{mod}.{a.name}" for a in node.names)  # submodule imports
    return frozenset(n for n in names if n == PACKAGE or n.startswith(PACKAGE + "."))


@cache
def _closure(script: Path, src_root: Path) -> tuple[Path, ...]:
    seen: dict[str, Path] = {}
    todo = sorted(_imports(script, None))
    while todo:
        dotted = todo.pop()
        if dotted in seen:
            continue
        parts = dotted.split(".")
        # importing a.b.c executes a/__init__, a/b/__init__ too
        for i in range(1, len(parts)):
            parent = ".".join(parts[:i])
            if parent not in seen:
                todo.append(parent)
        file = _module_file(src_root, dotted)
        if file is None:  # a name imported from a module, not a module itself
            continue
        seen[dotted] = file
        todo.extend(sorted(_imports(file, dotted) - seen.keys()))
    return tuple(sorted(set(seen.values())))


def module_closure(script: str | os.PathLike, src_root: str | os.PathLike) -> list[Path]:
    """Library files (under ``src_root``) that ``script`` imports, directly or transitively."""
    return list(_closure(Path(script).resolve(), Path(src_root).resolve()))


def code_sha256(script: str | os.PathLike, src_root: str | os.PathLike) -> str:
    """sha256 over the script and its library closure (paths relative to ``src_root``)."""
    src_root = Path(src_root).resolve()
    h = hashlib.sha256()
    h.update(Path(script).read_bytes())
    for file in module_closure(script, src_root):
        h.update(b"\0" + file.relative_to(src_root).as_posix().encode() + b"\0")
        h.update(file.read_bytes())
    return h.hexdigest()
