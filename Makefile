# camless: the two commands are `make reproduce` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.camless-installed
CORES  ?= 2
# the profile whose config the report is built with (ci: the smoke workflow's results)
REPORT_PROFILE ?= default
REPORT ?= results/report.html
# snakefmt --check fails `make lint` only with SNAKEFMT_STRICT=1: snakefmt 2.1 moves a rule's
# docstring below its directives (and then cannot parse its own output), so the rule files
# cannot take its formatting pass yet; it is reported, not enforced
SNAKEFMT_STRICT ?= 0

.PHONY: install reproduce report report-check test test-all smoke bench lint clean verify test-slurm

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

## Full reproduction: every stage of config.yaml on $(CORES) cores, then the report.
reproduce: $(STAMP)
	$(BIN)/snakemake --workflow-profile workflow/profiles/default --cores $(CORES)
	$(BIN)/snakemake --report results/report.html
	@echo "report: results/report.html   claims: results/claims.csv"

report: $(STAMP)
	$(BIN)/snakemake --workflow-profile workflow/profiles/$(REPORT_PROFILE) --report $(REPORT)

## The report as a reader meets it: headless Chromium opens every section, figure and table
## view of $(REPORT) and fails on a missing image, an empty view or a JavaScript error.
## Needs Debian's chromium (apt-get install chromium) and a built report (make report).
report-check: $(STAMP)
	$(BIN)/python -m camless.report_check $(REPORT)

## Test suite (fast tests + the smoke workflow on a temporary copy of the repo).
test: $(STAMP)
	$(BIN)/python -m pytest -m "not slow"
	@echo "make test: the report in a browser is not checked here (it needs chromium and a built report): run make report-check"

## Everything, slow tests included.
test-all: $(STAMP)
	$(BIN)/python -m pytest

## The smoke workflow in place (reduced sizes, 2 cores).
smoke: $(STAMP)
	$(BIN)/snakemake --workflow-profile workflow/profiles/ci

bench: $(STAMP)
	$(BIN)/python benchmarks/run.py

lint: $(STAMP)
	$(BIN)/ruff check src workflow tests benchmarks
	$(BIN)/snakemake --lint
	@$(BIN)/snakefmt --check Snakefile workflow/rules || { \
	  if [ "$(SNAKEFMT_STRICT)" = 1 ]; then exit 1; fi; \
	  echo "make lint: snakefmt would reformat the rule files above; reported, not enforced: snakefmt 2.1 misplaces rule docstrings (SNAKEFMT_STRICT=1 makes it fail)"; }

## Check every artifact under results/ (HDF5 checksums, whole PNGs); prints the --forcerun line
## that rebuilds the damaged ones and the rm line for files no rule writes any more.
## VERIFY_PROFILE=ci for the smoke workflow's results.
VERIFY_PROFILE ?= default
verify: $(STAMP)
	@mkdir -p .snakemake
	$(BIN)/snakemake --workflow-profile workflow/profiles/$(VERIFY_PROFILE) --summary \
	  > .snakemake/verify-summary.tsv
	$(BIN)/python -m camless.verify results --summary .snakemake/verify-summary.tsv \
	  --also-output $(REPORT) --snakemake-args "--workflow-profile workflow/profiles/$(VERIFY_PROFILE)"

## The smoke workflow through a one-node SLURM on this machine (root; Debian's munge, slurmctld,
## slurmd), byte-identical to a local run; prints both times (tools/test-slurm.sh).
test-slurm: $(STAMP)
	tools/test-slurm.sh

clean:
	rm -rf results .snakemake
