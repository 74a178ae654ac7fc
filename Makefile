# Two commands do all the set-up on a fresh machine: `make figures` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp

.PHONY: test test-cluster lint udunits figures baselines bench clean

$(STAMP): pyproject.toml constraints.txt solver/wingstore/_pk.c solver/wingstore/_newton.h
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info < (3, 11) and "Python >= 3.11 is required")'
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -c constraints.txt -e ".[test,pipeline]"
	touch $(STAMP)

lint: $(STAMP)
	$(BIN)/ruff check .

# cfchecks (tests/test_pipeline.py) needs the UDUNITS-2 C library (tests/cf/README.md).
udunits:
	@ldconfig -p 2>/dev/null | grep -q libudunits2 || { [ "$$(id -u)" = 0 ] \
	  && timeout 300 apt-get update -qq >/dev/null \
	  && DEBIAN_FRONTEND=noninteractive timeout 600 apt-get install -y -qq \
	     --no-install-recommends libudunits2-0 >/dev/null; } \
	  || echo "make: libudunits2 is missing (apt-get install libudunits2-0 as root): the cfchecks test will fail"

# One BLAS thread: numpy and scipy each ship OpenBLAS, and on small matrices they slow each
# other down when threaded.  One pytest worker per core (pytest-xdist); the modules that
# share a pipeline run, or start their own subprocesses on every core, keep to one worker
# each (their xdist_group marks).
test: lint udunits
	OPENBLAS_NUM_THREADS=1 $(BIN)/python -m pytest -n auto --dist loadgroup

# config/ci.yaml through the Slurm executor (profiles/slurm) on a single-node Slurm cluster
# started on this machine, compared with the baselines (docs/cluster.md).  Needs root:
# installs slurm-wlm and munge from Debian's packages if missing.
test-cluster: $(STAMP)
	bash tests/cluster/run_cluster_test.sh

# The whole pipeline (config/config.yaml): studies -> results/, figures -> reports/figures/.
figures: $(STAMP)
	OPENBLAS_NUM_THREADS=1 PATH="$(CURDIR)/$(BIN):$$PATH" workflow/run --cores all --quiet all

# Regenerate tests/baselines/ (CI regression data and figures) after a reviewed change.
baselines: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/python -m tests.make_baselines

# One BLAS thread: numpy's and scipy's OpenBLAS copies slow each other down on small matrices.
bench: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/python bench/bench_core.py
	OPENBLAS_NUM_THREADS=1 $(BIN)/python bench/bench_flutter.py
	$(BIN)/python bench/bench_pipeline.py

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache .hypothesis
