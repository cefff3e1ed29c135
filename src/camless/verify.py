"""``camless verify``: check every artifact under ``results/`` and say how to rebuild the damaged.

Every HDF5 artifact is read through :func:`camless.artifacts.verify_artifact` (provenance and
each dataset's sha256); every PNG must start with the PNG signature and end with its ``IEND``
chunk (a truncated figure fails); CSV and HTML outputs must be non-empty UTF-8 text.  Prints one
line per damaged file and, if any, the one ``snakemake --forcerun ...`` line that rebuilds them
and everything downstream.  Exit status 1 if anything is damaged, 0 otherwise.

Usage: ``python -m camless.verify [RESULTS_DIR] [--snakemake-args "..."]`` (``make verify``).
"""

from __future__ import annotations

import argparse
import shlex
import sys
from collections.abc import Iterable
from pathlib import Path

from camless.artifacts import ArtifactError, verify_artifact

__all__ = ["checked_files", "damaged_files", "forcerun_line", "main"]

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_PNG_END = b"IEND\xaeB`\x82"


def _check_png(path: Path) -> None:
    raw = path.read_bytes()
    if not raw.startswith(_PNG_SIGNATURE):
        raise ArtifactError(f"{path}: not a PNG file")
    if not raw.endswith(_PNG_END):
        raise ArtifactError(f"{path}: truncated PNG (no IEND chunk at the end)")


def _check_text(path: Path) -> None:
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise ArtifactError(f"{path}: not UTF-8 text ({exc})") from exc
    if not text.strip():
        raise ArtifactError(f"{path}: empty")


_CHECKS = {".h5": verify_artifact, ".png": _check_png, ".csv": _check_text, ".html": _check_text}


def checked_files(results: str | Path) -> list[Path]:
    """The outputs under ``results`` that :func:`damaged_files` checks (hidden temporaries,
    logs and benchmarks are skipped)."""
    results = Path(results)
    return [path for path in sorted(results.rglob("*"))
            if path.is_file() and path.suffix in _CHECKS and not path.name.startswith(".")
            and path.relative_to(results).parts[0] not in {"logs", "benchmarks"}]


def damaged_files(results: str | Path) -> list[tuple[Path, str]]:
    """``(path, problem)`` for every damaged output of :func:`checked_files`."""
    problems: list[tuple[Path, str]] = []
    for path in checked_files(results):
        check = _CHECKS[path.suffix]
        try:
            check(path)
        except (ArtifactError, OSError) as exc:
            problems.append((path, str(exc).split("; rebuild it with")[0]))
    return problems


def forcerun_line(paths: Iterable[str | Path], extra: str = "") -> str:
    """``snakemake [extra] --forcerun <paths>``: reruns the jobs that make them and all
    downstream."""
    args = " ".join(shlex.quote(str(p)) for p in paths)
    return f"snakemake {extra + ' ' if extra else ''}--forcerun {args}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="camless verify", description=__doc__.split("\n")[0])
    parser.add_argument("results", nargs="?", default="results",
                        help="folder of the pipeline's outputs (default: results)")
    parser.add_argument("--snakemake-args", default="",
                        help="options of your run to repeat in the printed line, e.g. "
                             "'--workflow-profile workflow/profiles/ci'")
    args = parser.parse_args(argv)
    results = Path(args.results)
    if not results.is_dir():
        print(f"camless verify: {results} does not exist (nothing has been run yet)",
              file=sys.stderr)
        return 1
    checked = len(checked_files(results))
    problems = damaged_files(results)
    for path, problem in problems:
        print(f"DAMAGED {problem}" if str(path) in problem else f"DAMAGED {path}: {problem}")
    if not problems:
        print(f"camless verify: all {checked} outputs under {results} are whole "
              f"(every HDF5 dataset matches its sha256)")
        return 0
    print(f"camless verify: {len(problems)} of {checked} outputs damaged; rebuild them and "
          f"everything downstream with:")
    print(forcerun_line((p for p, _ in problems), args.snakemake_args))
    return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
