"""``camless verify``: check every artifact under ``results/`` and say how to rebuild the damaged.

Every HDF5 artifact is read through :func:`camless.artifacts.verify_artifact` (provenance and
each dataset's sha256); every PNG must start with the PNG signature and end with its ``IEND``
chunk (a truncated figure fails); CSV and HTML outputs must be non-empty UTF-8 text.  Prints one
line per damaged file and, if any, the one ``snakemake --forcerun ...`` line that rebuilds them
and everything downstream.  Exit status 1 if anything is damaged, 0 otherwise.

With ``--summary FILE`` (the table ``snakemake --summary`` prints; ``make verify`` passes it), a
file under ``results/`` that no rule of the workflow writes (left by an older camless, or by a
config with a larger sweep) is reported as orphaned with the ``rm`` line that removes it, and
never put on the ``--forcerun`` line, which could not rebuild it.  Orphans alone do not fail.

Usage: ``python -m camless.verify [RESULTS_DIR] [--summary FILE] [--snakemake-args "..."]``
(``make verify``).
"""

from __future__ import annotations

import argparse
import shlex
import sys
from collections.abc import Iterable
from pathlib import Path

from camless.artifacts import ArtifactError, verify_artifact

__all__ = ["checked_files", "damaged_files", "forcerun_line", "main", "orphaned_files",
           "workflow_outputs"]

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


def workflow_outputs(summary: str | Path) -> set[str]:
    """The output paths of a ``snakemake --summary`` table (tab-separated, header
    ``output_file``), as written there (relative to the working directory)."""
    summary = Path(summary)
    lines = summary.read_text(encoding="utf-8").splitlines()
    header = next((i for i, line in enumerate(lines) if line.startswith("output_file\t")), None)
    if header is None:
        raise ArtifactError(f"{summary}: not a `snakemake --summary` table (no 'output_file' "
                            f"header line)")
    return {line.split("\t")[0] for line in lines[header + 1:] if line.strip()}


def orphaned_files(results: str | Path, outputs: set[str]) -> list[Path]:
    """Files of :func:`checked_files` that are not in ``outputs`` (paths as in a
    ``snakemake --summary`` run from the parent of ``results``)."""
    results = Path(results)
    return [path for path in checked_files(results)
            if (Path(results.name) / path.relative_to(results)).as_posix() not in outputs
            and path.as_posix() not in outputs]


def forcerun_line(paths: Iterable[str | Path], extra: str = "") -> str:
    """``snakemake [extra] --forcerun <paths>``: reruns the jobs that make them and all
    downstream."""
    args = " ".join(shlex.quote(str(p)) for p in paths)
    return f"snakemake {extra + ' ' if extra else ''}--forcerun {args}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="camless verify", description=__doc__.split("\n")[0])
    parser.add_argument("results", nargs="?", default="results",
                        help="folder of the pipeline's outputs (default: results)")
    parser.add_argument("--summary", default=None,
                        help="a `snakemake --summary` table: files under RESULTS_DIR that are "
                             "not in it are reported as orphaned")
    parser.add_argument("--also-output", action="append", default=[], metavar="PATH",
                        help="a file that is an output though no rule writes it (the report "
                             "of `snakemake --report`); repeatable")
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
    try:
        outputs = workflow_outputs(args.summary) if args.summary else None
    except (ArtifactError, OSError) as exc:
        print(f"camless verify: {exc}", file=sys.stderr)
        return 2
    if outputs is not None:
        outputs |= {Path(p).as_posix() for p in args.also_output}
    orphans = orphaned_files(results, outputs) if outputs is not None else []
    problems = damaged_files(results)
    for path, problem in problems:
        print(f"DAMAGED {problem}" if str(path) in problem else f"DAMAGED {path}: {problem}")
    for path in orphans:
        print(f"ORPHANED {path}: no rule of this workflow writes it (left by an older camless, "
              f"or by another config)")
    rebuild = [path for path, _ in problems if path not in orphans]
    if orphans:
        print(f"camless verify: {len(orphans)} orphaned file(s) under {results}; nothing "
              f"rebuilds them, remove them with:")
        print("rm " + " ".join(shlex.quote(str(p)) for p in orphans))
    if not rebuild:
        print(f"camless verify: all {checked - len(orphans)} outputs under {results} are whole "
              f"(every HDF5 dataset matches its sha256)")
        return 0
    print(f"camless verify: {len(rebuild)} of {checked - len(orphans)} outputs damaged; rebuild "
          f"them and everything downstream with:")
    print(forcerun_line(rebuild, args.snakemake_args))
    return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
