# robochaos: the front door. `make figures` is the main job; `make test` the tests.
# PY picks the interpreter (`make test PY=python3.12`): any Python >= 3.11 for which the pins in
# requirements.txt install; the venv is rebuilt when PY changes.
PY      ?= python3.11
VENV    ?= .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed-$(subst /,_,$(PY))
# the tests run on every core, up to 4 (pytest-xdist; `make test TEST_JOBS=0` runs them in this process)
TEST_JOBS ?= $(shell $(PY) -c "import os; print(min(4, os.cpu_count() or 1))")
# the lint needs only ruff, mypy and numpy (for its types): a venv of its own, so `make lint` runs
# in seconds on a fresh clone
LVENV   ?= .venv-lint
LSTAMP  := $(LVENV)/.installed-$(subst /,_,$(PY))
LINT_PACKAGES := ruff|mypy|mypy_extensions|typing_extensions|pathspec|librt|ast_serialize|numpy

.PHONY: help venv derive lint test test-all figures audit docs bench clean

help:  ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/'

$(STAMP): requirements.txt pyproject.toml
	rm -f $(VENV)/.installed*
	$(PY) -m venv --clear $(VENV)
	$(BIN)/pip install -q --upgrade pip==25.3
	$(BIN)/pip install -q -r requirements.txt
	$(BIN)/pip install -q --no-deps --no-build-isolation -e .
	touch $@

venv: $(STAMP)  ## create .venv with the pinned requirements and robochaos installed

derive: $(STAMP)  ## regenerate generated/ from derive/ and templates/ (sympy)
	$(BIN)/python -m robochaos.derive

$(LSTAMP): requirements.txt
	rm -rf $(LVENV)
	$(PY) -m venv $(LVENV)
	$(LVENV)/bin/pip install -q $$(grep -E '^($(LINT_PACKAGES))==' requirements.txt)
	touch $@

lint: $(LSTAMP)  ## ruff (the lint rules and the format check) and mypy (runtime/, robochaos/), as pyproject.toml sets them; part of `make test`
	$(LVENV)/bin/ruff check .
	$(LVENV)/bin/ruff format --check .
	$(LVENV)/bin/mypy

test: lint $(STAMP)  ## lint, then the fast test set (what CI runs)
	$(BIN)/python -m pytest -q -n $(TEST_JOBS) --dist loadfile

test-all: lint $(STAMP)  ## lint, then every test, the slow numerical checks included
	$(BIN)/python -m pytest -q -n $(TEST_JOBS) --dist loadfile -m ''

figures: $(STAMP)  ## the main job: the paper's figures, tables and report into out/
	$(BIN)/robochaos figures --out out

audit: $(STAMP)  ## the appendix audit: out/audit.md and out/audit.json (also part of `make figures`)
	$(BIN)/robochaos audit --out out

docs: $(STAMP)  ## the documentation site (Sphinx, warnings as errors) into out/docs; its examples run as it builds
	$(BIN)/python -m sphinx -W --keep-going -q -b html docs out/docs

bench: $(STAMP)  ## speed against scipy and JiTCODE baselines and the naive ways, run in one process
	$(BIN)/python benchmarks/bench_lyapunov.py
	$(BIN)/python benchmarks/bench_maps.py
	$(BIN)/python benchmarks/bench_orbits.py
	$(BIN)/python benchmarks/bench_attractors.py
	$(BIN)/python benchmarks/bench_continuation.py
	$(BIN)/python benchmarks/bench_curves.py
	$(BIN)/python benchmarks/bench_arms.py

clean:  ## remove out/ and the kernel and derivation caches (ROBOCHAOS_CACHE, default ~/.cache/robochaos)
	rm -rf out $(LVENV) "$${ROBOCHAOS_CACHE:-$${XDG_CACHE_HOME:-$$HOME/.cache}/robochaos}"
