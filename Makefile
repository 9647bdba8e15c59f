# The README's two commands: `make demo` and `make test`.  Both set up what
# they need first: .venv/ with SWI-Prolog >= 9.1.12 (the one on PATH, or one
# built from Debian's source package into .venv/swipl), janus-swi compiled
# against it, and the Python packages.  A second run skips what is in place.

SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := help

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
SWIPL_PREFIX := $(CURDIR)/$(VENV)/swipl
SWIPL_PATH := $(VENV)/swipl-path
INSTALLED := $(VENV)/.installed
PYTEST_ARGS ?=

.PHONY: help setup demo test bench soak clean

help:
	@echo "make demo    set up, then show the engine at work"
	@echo "make test    set up, then run the test suite (pytest + plunit)"
	@echo "make bench   run the benchmarks in bench/ (JSON on stdout)"
	@echo "make soak    an hour of random faults on memories (JSON on stdout; SOAK_SECONDS=...)"
	@echo "make clean   remove .venv/ and build output"

setup: $(INSTALLED)

$(BIN)/python:
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info < (3, 11))' \
	  || { echo "make: Python 3.11 or newer is needed (PYTHON=$(PYTHON))" >&2; exit 1; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip

$(SWIPL_PATH): scripts/bootstrap-swipl.sh | $(BIN)/python
	scripts/bootstrap-swipl.sh $(SWIPL_PREFIX) | tail -n 1 > $@.tmp
	mv $@.tmp $@

# janus-swi must be compiled against the SWI-Prolog it will run on: from the
# source tree we built when there is one, else from PyPI against swipl on PATH.
$(INSTALLED): pyproject.toml Makefile $(SWIPL_PATH)
	swipl_bin=$$(dirname "$$(cat $(SWIPL_PATH))"); \
	swipy=$$(ls -d $(VENV)/swipl-build/swi-prolog*/packages/swipy 2>/dev/null | head -n 1 || true); \
	if [ -n "$$swipy" ]; then \
	  PATH="$$swipl_bin:$$PATH" $(BIN)/pip install -q --no-cache-dir "$$swipy"; \
	else \
	  PATH="$$swipl_bin:$$PATH" $(BIN)/pip install -q --no-cache-dir --no-binary janus-swi "janus-swi>=1.5"; \
	fi
	$(BIN)/pip install -q -e '.[test,experiments]'
	@# libswipl finds its home through `swipl` on PATH, which may be another
	@# (older) SWI-Prolog: pin the venv's Python to ours, and put our swipl
	@# first in .venv/bin.
	swipl=$$(cat $(SWIPL_PATH)); \
	home=$$("$$swipl" --dump-runtime-variables | sed -n 's/^PLBASE="\(.*\)";$$/\1/p'); \
	site=$$($(BIN)/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])'); \
	echo "import os; os.environ['SWI_HOME_DIR'] = '$$home'" > "$$site/pyengine_swipl_home.pth"; \
	if [ "$$swipl" != "$(BIN)/swipl" ]; then ln -sf "$$swipl" $(BIN)/swipl; fi
	$(BIN)/python -c 'import janus_swi, pyengine.kb; print("setup: janus on SWI-Prolog", janus_swi.query_once("current_prolog_flag(version, V)")["V"])'
	touch $@

demo: $(INSTALLED)
	$(BIN)/python -m pyengine.demo

test: $(INSTALLED)
	rc=0; $(BIN)/python -m pytest $(PYTEST_ARGS) || rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "make test: pytest collected no tests" >&2; fi; \
	exit $$rc

bench: $(INSTALLED)
	$(BIN)/pip install -q -e '.[bench]'
	@for b in bench/*.py; do echo "# $$b" >&2; $(BIN)/python "$$b"; done

SOAK_SECONDS ?= 3600
soak: $(INSTALLED)
	$(BIN)/python scripts/soak.py --seconds $(SOAK_SECONDS)

clean:
	rm -rf $(VENV) build *.egg-info out
