# Shared machinery: config validation at parse time, code hashes, target registries.

from pathlib import Path

from snakemake.exceptions import WorkflowError

from camless.actuator.checks import check_actuator_config
from camless.codehash import code_sha256
from camless.configcheck import ConfigError, load_schema, validate_config

ROOT = Path(workflow.basedir)
RESULTS = "results"

# Final targets and claim-bearing strands, appended to by each strand's rules file.
ALL_TARGETS = []
CLAIM_STRANDS = []

# Cross-field checks, one per strand; each yields messages that name the keys involved.
CONFIG_CHECKS = [
    lambda cfg: check_actuator_config(cfg, ROOT),
]

try:
    validate_config(
        config, load_schema(ROOT / "workflow/schemas/config.schema.yaml"), CONFIG_CHECKS
    )
except ConfigError as exc:
    raise WorkflowError(str(exc)) from None


def code_hash(script):
    """Hash of a workflow script and the camless modules it imports (camless.codehash)."""
    return code_sha256(ROOT / "workflow/scripts" / script, ROOT / "src")


def log_path(strand, name):
    return f"{RESULTS}/logs/{strand}/{name}.log"


def bench_path(strand, name):
    return f"{RESULTS}/benchmarks/{strand}/{name}.tsv"
