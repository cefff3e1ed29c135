# camless: the two commands are `make reproduce` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.camless-installed
CORES  ?= 2

.PHONY: install reproduce report test test-all smoke bench lint clean verify test-slurm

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
	$(BIN)/snakemake --report results/report.html

## Test suite (fast tests + the smoke workflow on a temporary copy of the repo).
test: $(STAMP)
	$(BIN)/python -m pytest -m "not slow"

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

## Check every artifact under results/ (HDF5 checksums, whole PNGs); prints the --forcerun line.
verify: $(STAMP)
	$(BIN)/python -m camless.verify results

## The smoke workflow through a one-node SLURM on this machine (root; Debian's munge, slurmctld,
## slurmd), byte-identical to a local run; prints both times (tools/test-slurm.sh).
test-slurm: $(STAMP)
	tools/test-slurm.sh

clean:
	rm -rf results .snakemake
