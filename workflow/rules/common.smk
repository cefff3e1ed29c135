# Shared machinery: config validation at parse time, code hashes, target registries.

import os
import time
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.io import is_flagged

from camless.codehash import code_sha256
from camless.config import ConfigError, load_schema, validate_config
from camless.config.registry import cross_checks
from camless.localrules import is_local_rule
from camless.params_digest import digest  # noqa: F401  (rules: science=digest({...}))

ROOT = Path(workflow.basedir)
RESULTS = "results"

# numba's cache of the compiled kernels goes under the working directory's .snakemake/, not into
# src/camless/*/__pycache__ (a shared source tree on a cluster); NUMBA_CACHE_DIR chooses another
# folder.  Jobs inherit it (local subprocesses, and sbatch's default --export=ALL).
os.environ.setdefault("NUMBA_CACHE_DIR", str(Path(".snakemake/numba-cache").resolve()))

# Final targets and claim-bearing strands, appended to by each strand's rules file.
ALL_TARGETS = []
CLAIM_STRANDS = []

# Schema, then every strand's cross-field checks (camless.config.registry); each message names
# the keys involved and what is allowed.  Nothing runs if any of them fails.
try:
    validate_config(
        config, load_schema(ROOT / "workflow/schemas/config.schema.yaml"), cross_checks(ROOT)
    )
except ConfigError as exc:
    raise WorkflowError(str(exc)) from None


def default_targets():
    """Every artifact of the workflow, the targets of ``rule all``.

    ``ALL_TARGETS`` (what each strand appends), every wildcard-free output of every rule, and
    every wildcard-free input under ``results/`` (sweep points that a consumer lists with
    ``expand``).  So deleting any artifact, or a kill that leaves one missing, makes the next
    plain ``snakemake`` rebuild it (tests/workflow/test_targets.py holds every strand to it).
    """
    targets = list(ALL_TARGETS)
    # the linter takes the keyword, a space, any text and a colon for a rule: hence "r"
    for r in workflow.rules:
        if r.name == "all":
            continue
        files = [f for f in r.output if not is_flagged(f, "temp")]
        files += [f for f in r.input if str(f).startswith(f"{RESULTS}/")]
        targets += [str(f) for f in files if isinstance(f, str) and "{" not in str(f)]
    return list(dict.fromkeys(targets))


def run_small_stages_locally():
    """Make the figure, claims and table stages local rules (:func:`camless.localrules.
    is_local_rule`); locally nothing changes, on a cluster they run on the submitting host
    inside the main Snakemake process, capped by the SLURM profile's ``local-cores``."""
    workflow.localrules(*(r.name for r in workflow.rules if is_local_rule(r.name)))


_RUN_STARTED = time.time()


def remove_orphaned_scripts():
    """Delete ``.snakemake/scripts/tmp*.py`` left by a killed run (Snakemake deletes its own
    after each job).  Runs at the start and end of every run (``onstart``/``onsuccess``/
    ``onerror``), so only scripts older than this run's start are touched."""
    for path in Path(".snakemake/scripts").glob("tmp*.py"):
        try:
            if path.stat().st_mtime < _RUN_STARTED:
                path.unlink()
        except FileNotFoundError:
            pass


def code_hash(script):
    """Hash of a workflow script and the camless modules it imports (camless.codehash)."""
    return code_sha256(ROOT / "workflow/scripts" / script, ROOT / "src")


def pick(mapping, *keys):
    """The sub-mapping of ``keys``: a rule's params should hold only what its script reads."""
    return {key: mapping[key] for key in keys}


def log_path(strand, name):
    return f"{RESULTS}/logs/{strand}/{name}.log"


def bench_path(strand, name):
    return f"{RESULTS}/benchmarks/{strand}/{name}.tsv"


def report_caption(target):
    """The caption (a path relative to the repository) that the producer of ``target``
    gives it in ``report(..., caption=...)``; the coverage page reads it."""
    for producer in workflow.rules:
        for out in producer.output:
            if is_flagged(out, "report") and out.match(str(target)):
                caption = out.flags["report"].caption
                if caption is None:
                    break
                path = Path(caption.get_path_or_uri(secret_free=True))
                return path.relative_to(ROOT).as_posix()
    raise WorkflowError(f"{target}: no rule gives this figure a report() caption")
