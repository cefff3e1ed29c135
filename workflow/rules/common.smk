# Shared machinery: config validation at parse time, code hashes, target registries.

from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.io import is_flagged

from camless.codehash import code_sha256
from camless.params_digest import digest  # noqa: F401  (rules: science=digest({...}))
from camless.config_checks import cross_checks
from camless.configcheck import ConfigError, load_schema, validate_config

ROOT = Path(workflow.basedir)
RESULTS = "results"

# Final targets and claim-bearing strands, appended to by each strand's rules file.
ALL_TARGETS = []
CLAIM_STRANDS = []

# Schema, then every strand's cross-field checks (camless.config_checks); each message names
# the keys involved and what is allowed.  Nothing runs if any of them fails.
try:
    validate_config(
        config, load_schema(ROOT / "workflow/schemas/config.schema.yaml"), cross_checks(ROOT)
    )
except ConfigError as exc:
    raise WorkflowError(str(exc)) from None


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
