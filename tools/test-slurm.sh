#!/usr/bin/env bash
# make test-slurm: the smoke workflow through a real one-node SLURM cluster, against a local run.
#
#  1. brings up munged, slurmctld and slurmd on this machine (tools/slurm-cluster.sh; accounting
#     off), unless SLURM_CONF already points at a cluster;
#  2. copies the repository twice; runs the smoke workflow locally in the first (then a timed
#     warm --forceall run), and through the SLURM executor with the repo's profile
#     (workflow/profiles/slurm + config/smoke.yaml) in the second, a warm --forceall run timed;
#  3. checks that every artifact, table and figure is byte-identical between the two, that the
#     sbatch calls carry the profile's per-rule time and memory, and prints both times;
#  4. stops only the daemons it started (trap on exit).
# Exit status non-zero on any difference.  The ratio SLURM/local of the forced runs is printed
# beside its target (3x); it fails the run only when CAMLESS_SLURM_MAX_RATIO is set (a speed
# target on a shared machine is a measurement, not a test).  CAMLESS_TEST_SLURM_DIR keeps the
# copies (default: a temp dir).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
snakemake="$repo/.venv/bin/snakemake"
python="$repo/.venv/bin/python"
work=${CAMLESS_TEST_SLURM_DIR:-$(mktemp -d /tmp/camless-test-slurm.XXXXXX)}
mkdir -p "$work"
started_cluster=""
cleanup() {
    if [[ -n $started_cluster ]]; then
        "$repo/tools/slurm-cluster.sh" stop "$work/cluster" || true
    fi
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT

if [[ -z ${SLURM_CONF:-} ]]; then
    "$repo/tools/slurm-cluster.sh" start "$work/cluster"
    started_cluster=1
    # shellcheck disable=SC1091
    . "$work/cluster/env"
fi
sinfo

copy() {  # the tracked tree plus uncommitted edits, without results or metadata
    rm -rf "$1" && mkdir -p "$1"
    (cd "$repo" && tar -c --exclude=.venv --exclude=.git --exclude=results --exclude=.snakemake \
        --exclude=__pycache__ --exclude='*.egg-info' --exclude=.pytest_cache \
        --exclude=.ruff_cache --exclude=./profiles . ) | tar -x -C "$1"
    ln -s workflow/profiles "$1/profiles"
}

timed() {  # timed LOG CMD...: run CMD with output to LOG, print its wall time in seconds
    local log=$1 t0 rc=0; shift
    t0=$EPOCHREALTIME
    "$@" >"$log" 2>&1 || rc=$?
    awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f\n", b - a }'
    return $rc
}

copy "$work/local"
copy "$work/slurm"
smoke=(--configfile config.yaml config/smoke.yaml)
echo "== local smoke run (CI profile, 2 cores) in $work/local"
(cd "$work/local" && "$snakemake" --workflow-profile workflow/profiles/ci >"$work/local-cold.log" 2>&1) \
    || { echo "local smoke run failed; log: $work/local-cold.log" >&2; exit 1; }
t_local=$(cd "$work/local" && timed "$work/local.log" "$snakemake" \
    --workflow-profile workflow/profiles/ci --forceall)
echo "   warm forced run: ${t_local} s"
echo "== the same through SLURM (workflow/profiles/slurm) in $work/slurm"
# the numba cache and the results of the local run: a warm start, as on a second run
cp -r "$work/local/.snakemake/numba-cache" "$work/slurm/.snakemake-numba" 2>/dev/null || true
mkdir -p "$work/slurm/.snakemake"
[[ -d "$work/slurm/.snakemake-numba" ]] && mv "$work/slurm/.snakemake-numba" "$work/slurm/.snakemake/numba-cache"
t_slurm=$(cd "$work/slurm" && timed "$work/slurm.log" "$snakemake" \
    --workflow-profile workflow/profiles/slurm "${smoke[@]}" --forceall --verbose) || {
    echo "SLURM run failed; log: $work/slurm.log" >&2; tail -40 "$work/slurm.log" >&2; exit 1; }
echo "   warm forced run: ${t_slurm} s"
"$python" - "$work" "$t_local" "$t_slurm" "${CAMLESS_SLURM_MAX_RATIO:-0}" <<'PY'
import hashlib, re, sys
from pathlib import Path
work, t_local, t_slurm, max_ratio = Path(sys.argv[1]), *map(float, sys.argv[2:5])
def digests(results):
    return {p.relative_to(results).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(results.rglob("*")) if p.is_file() and not p.name.startswith(".")
            and p.suffix in {".h5", ".csv", ".png", ".html"}
            and p.relative_to(results).parts[0] not in {"benchmarks", "logs"}}  # wall times
local, slurm = digests(work / "local/results"), digests(work / "slurm/results")
problems = []
if not local:
    problems.append("no outputs found to compare")
problems += [f"only in the local run: {k}" for k in sorted(local.keys() - slurm.keys())]
problems += [f"only in the SLURM run: {k}" for k in sorted(slurm.keys() - local.keys())]
problems += [f"differs: {k}" for k in sorted(local.keys() & slurm.keys()) if local[k] != slurm[k]]
log = (work / "slurm.log").read_text()
calls = re.findall(r"sbatch call: (.*)", log)
if not calls:
    problems.append("no sbatch call in the SLURM log")
import yaml
profile = yaml.safe_load((work / "slurm/workflow/profiles/slurm/config.yaml").read_text())
for call in calls:
    if not re.search(r" -t \d+", call) or "--mem" not in call:
        problems.append(f"sbatch call without a time limit or memory: {call[:200]}")
    rule = re.search(r"--comment rule_(\w+?)(?:_wildcards\S*)? ", call)
    res = profile["set-resources"].get(rule.group(1) if rule else "", {})
    for flag, key in ((" -t ", "runtime"), (" --mem ", "mem_mb")):
        if key in res and f"{flag}{res[key]} " not in call:
            problems.append(f"rule {rule.group(1)}: sbatch call lacks the profile's "
                            f"{flag.strip()} {res[key]}: {call[:300]}")
submitted_small = [c for c in calls if re.search(r"--comment rule_(plot_|claims)", c)]
if submitted_small:
    problems.append(f"{len(submitted_small)} plot/claims stages were submitted; they are local rules")
if " -p main" in log:
    problems.append("an sbatch call asks for partition 'main'")
ratio = t_slurm / max(t_local, 1.0)
print(f"test-slurm: {len(local)} outputs compared, {len(calls)} sbatch calls; forced run: "
      f"local {t_local:.0f} s, SLURM {t_slurm:.0f} s ({ratio:.1f}x local)")
print(f"test-slurm: target <= 3x local: {'met' if ratio <= 3 else 'MISSED'}")
if max_ratio > 0 and ratio > max_ratio:
    problems.append(f"SLURM took {ratio:.1f}x the local time (limit {max_ratio:g}x)")
for p in problems:
    print("FAIL", p)
print("test-slurm: " + ("FAILED" if problems else "OK: every artifact byte-identical"))
sys.exit(1 if problems else 0)
PY
