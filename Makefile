# make reproduce: set up .venv from pinned requirements, then run every figure.
# make test: the same set-up, then the tests (unit, physics, and the workflow on config/ci.yaml).
# make test-slurm: config/ci.yaml on a one-node SLURM cluster on localhost against a local run (root).
# make docs: the docs site in site/ (mkdocs), its results page made from results/.
PYTHON ?= python3
VENV := .venv
BIN := $(abspath $(VENV))/bin
STAMP := $(VENV)/.installed
CORES ?= 2
export PATH := $(BIN):$(PATH)

.PHONY: reproduce test test-slurm docs lint format bench clean

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps -e .
	touch $@

reproduce: $(STAMP)
	snakemake --cores $(CORES)

test: $(STAMP)
	pytest -q

test-slurm: $(STAMP)
	tests/slurm/run.sh

# The docs site in site/: the config reference from the schema, the results page from results/
# (a placeholder before the first run), the measurements page from reference/ and results/'s
# benchmark tables, then mkdocs, warning-free.
docs: $(STAMP)
	cp config/README.md docs/config.md
	if [ -f results/summary.parquet ]; then yielding report results --out docs/results.md; \
	else printf '# Results of the run\n\nNo run yet: `make reproduce`, then `make docs`.\n' > docs/results.md; fi
	yielding measurements --results results --out docs/measurements.md
	NO_MKDOCS_2_WARNING=1 mkdocs build --strict --quiet

lint: $(STAMP)
	ruff check .
	ruff format --check .
	snakefmt --check Snakefile workflow/rules
	snakemake --lint --cores 1

format: $(STAMP)
	ruff format .
	ruff check --fix .
	snakefmt Snakefile workflow/rules

bench: $(STAMP)
	python benchmarks/bench_pt.py

clean:
	rm -rf results .snakemake site docs/config.md docs/results.md docs/measurements.md docs/measurements docs/results_figures
