# chassis energy book: one command to build the book, one to test everything.
#   make book       create .venv from the pinned versions if needed, build _build/html
#   make test       lint, unit tests, nbval over every notebook, book build (-W), browser check,
#                   explorers in JupyterLab (lab-check)
#   make notebooks  re-execute every notebook in place with papermill
#   make lab        start JupyterLab on the repository with the project's kernel
#   make bench      run the benchmark scripts in benchmarks/
#   make lock       re-resolve the dependencies and rewrite requirements/lock.txt
# See environment.md for how the environment is made, pinned, checked and updated.

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := help

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
PIP_VERSION := 26.3
LOCK := requirements/lock.txt
STAMP := $(VENV)/.installed
# Hidden files and folders are left out: .ipynb_checkpoints and make notebooks' .papermill-*.
NOTEBOOKS := $(shell find notebooks -name '*.ipynb' -not -path '*/.*' | sort)
# Keep the kernel and Jupyter quiet and local (the kernel keeps its inline figure backend).
export PYDEVD_DISABLE_FILE_VALIDATION := 1
export JUPYTER_PLATFORM_DIRS := 1
# Python writes the bytecode of what it imports, once (the lock is installed without it:
# the test run's processes compile only the modules they use; environment.md, step 3).
unexport PYTHONDONTWRITEBYTECODE

.PHONY: help venv book test test-checks lint unit-and-nbval book-strict browser lab-check numba-cache \
        scorecards-committed notebooks lab durations bench lock clean

help:
	@sed -n '2,9p' Makefile

$(STAMP): $(LOCK) pyproject.toml
	@$(PYTHON) -c 'import sys; assert sys.version_info[:2] == (3, 11), \
	    f"Python 3.11 is required, {sys.version.split()[0]} found (set PYTHON=...)"'
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check pip==$(PIP_VERSION)
	$(BIN)/python -m pip install --quiet --no-deps --no-compile --requirement $(LOCK)
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation --editable .
	$(BIN)/python -m pip check
	touch $@

venv: $(STAMP)

# The book from the committed notebooks (never re-executed here); every page rebuilt,
# any warning or broken reference fails the build.
book: $(STAMP)
	$(BIN)/jupyter-book build . --builder html --all -W -n --keep-going

# After the lint, three lines of work at once: the book and then its browser check, the
# explorers in JupyterLab, and pytest on every core. The browser and JupyterLab checks
# mostly wait on pages and kernels, so beside pytest they cost little (make -j3; each
# target's output is printed in one piece when it ends). Then the scorecard files.
test: lint
	$(MAKE) --no-print-directory -j3 --output-sync=target test-checks
	$(MAKE) --no-print-directory scorecards-committed

test-checks: browser lab-check unit-and-nbval

# Every numba kernel compiled once, by one process, before the many processes of pytest and
# the JupyterLab check start (on a fresh clone each of them would compile what it meets
# first: the two slowest kernels three or four times over). Beside the book build.
unit-and-nbval lab-check: numba-cache
numba-cache: $(STAMP)
	$(BIN)/python tools/compile_kernels.py

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

# One pytest worker more than there are cores: the tests that wait (on a browser, a kernel,
# a subprocess, a dask cluster) leave a core idle otherwise.
PYTEST_WORKERS ?= $(shell echo $$(( $$(nproc) + 1 )))
# pytest collects tests/ and notebooks/ (pyproject.toml); nbval re-executes every
# notebook and compares its outputs with the committed ones. The tests run on every core
# (pytest-xdist), each notebook on one worker, longest first (conftest.py).
# No progress bars in re-executed notebooks: whether one appears depends on the
# machine's speed, and the stored outputs must not (chassis_lib.progress).
unit-and-nbval notebooks durations: export CHASSIS_PROGRESS = 0
unit-and-nbval: $(STAMP)
	$(BIN)/python -m pytest -n $(PYTEST_WORKERS) --dist loadgroup

# Record how long each notebook and test module takes (the order conftest.py runs them in).
durations: $(STAMP)
	$(BIN)/python -m pytest -n $(PYTEST_WORKERS) --dist loadgroup --record-durations

# nbval re-ran the notebooks, which rewrote their scorecard files: they must be unchanged.
scorecards-committed:
	@if git rev-parse --git-dir >/dev/null 2>&1; then \
	  git diff --exit-code --stat -- 'notebooks/*.scorecard.json' \
	    || { echo "scorecard files differ from the committed ones: run make notebooks"; exit 1; }; \
	fi

# Full-page screenshots cost a third of the check's time beside pytest: only when asked,
# e.g. make browser SCREENSHOTS=_build/screenshots
browser: book
	$(BIN)/python tools/browser_check.py _build/html --fail-on-overflow \
	    $(if $(SCREENSHOTS),--screenshots $(SCREENSHOTS))

# Every explorer (notebooks/*/explorer*.ipynb) in a live JupyterLab: run it, move each
# control, check the figure follows, time the moves; works on a temporary copy.
lab-check: $(STAMP)
	$(BIN)/python tools/lab_check.py notebooks --screenshots _build/lab-screenshots

# Each notebook is executed into a copy in a hidden folder of its own beside it
# (.papermill-<notebook>/, so that two runs in one folder do not meet) and
# renamed over the committed one only once papermill has finished: a rename within one
# file system is atomic, so an interrupted or failed run (Ctrl-C, a cell that raises)
# leaves the notebook exactly as it was, never with its outputs cleared.
notebooks: $(STAMP)
	@for nb in $(NOTEBOOKS); do \
	  dir="$$(dirname "$$nb")"; work="$$dir/.papermill-$$(basename "$$nb" .ipynb)"; \
	  echo "papermill $$nb"; \
	  trap 'rm -rf "$$work"' EXIT; \
	  trap 'rm -rf "$$work"; exit 130' INT TERM; \
	  rm -rf "$$work"; mkdir "$$work"; \
	  $(BIN)/papermill --kernel python3 --cwd "$$dir" "$$nb" "$$work/$$(basename "$$nb")"; \
	  mv -f "$$work/$$(basename "$$nb")" "$$nb"; \
	  rm -rf "$$work"; \
	done

# JupyterLab on the repository root, local only (tools/jupyter_lab_config.py); the
# explorers are notebooks/*/explorer.ipynb. Stop it with Ctrl-C.
lab: $(STAMP)
	$(BIN)/jupyter lab --config tools/jupyter_lab_config.py --notebook-dir .

bench: $(STAMP)
	@for script in benchmarks/bench_*.py; do $(BIN)/python "$$script"; done

# The lock leaves out jsonschema's optional IRI-format checker (rfc3987-syntax, pulled in
# by jupyter-events' extra, and its lark): it builds ~50 parsers whenever jsonschema is
# imported, 1.7 s in every papermill, nbval, Jupyter and jupyter-book process. Nothing here
# validates IRIs; without it jsonschema skips that format (environment.md, "How it is pinned").
lock:
	rm -rf .lock-venv
	$(PYTHON) -m venv .lock-venv
	.lock-venv/bin/python -m pip install --quiet pip==$(PIP_VERSION)
	.lock-venv/bin/python -m pip install --quiet setuptools wheel --editable ".[book,test,bench]"
	.lock-venv/bin/python -m pip uninstall --quiet --yes rfc3987-syntax lark
	{ echo "# Exact versions of every package in .venv (Python 3.11). Made by 'make lock'; see environment.md."; \
	  echo "# pip itself is pinned in the Makefile (PIP_VERSION)."; \
	  .lock-venv/bin/python -m pip freeze --all --exclude-editable | grep -v '^pip=='; } > $(LOCK)
	rm -rf .lock-venv

clean:
	rm -rf _build .pytest_cache .hypothesis .ruff_cache
