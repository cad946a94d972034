# One command each: `make lab` opens the notebooks, `make test` runs every test.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
BENCH_STAMP := $(VENV)/.bench-installed
E2E_STAMP := $(VENV)/.e2e-installed
SITE_STAMP := $(VENV)/.site-installed
# actionlint (WebAssembly, from npm) for tests/test_workflows.py; installed only where npm exists.
ACTIONLINT := tools/actionlint/node_modules/actionlint/main.wasm

# Students work on copies in $(LAB_DIR) (ignored by git); the committed lessons are never opened.
LAB_DIR ?= my-lessons

.PHONY: test lab fresh notebooks notebooks-check exercises grade bench e2e site site-check clean

# (Re)build the environment when it is missing or older than pyproject.toml.
$(STAMP): pyproject.toml
	@echo "Setting up $(VENV), first time only: about 1.7 GB once installed, a minute or more on a fast network"
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --progress-bar off -e '.[test]'
	touch $(STAMP)
	@echo "$(VENV) is ready"

$(BENCH_STAMP): $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[test,bench]'
	touch $(BENCH_STAMP)

$(E2E_STAMP): $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[test,e2e]'
	touch $(E2E_STAMP)

$(SITE_STAMP): $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[test,site]'
	touch $(SITE_STAMP)

$(ACTIONLINT): tools/actionlint/package-lock.json
	cd tools/actionlint && npm ci --no-audit --no-fund --loglevel=error
	touch $(ACTIONLINT)

test: $(STAMP) $(if $(shell command -v npm),$(ACTIONLINT))
	$(BIN)/python -m pytest

# Copies new lessons into $(LAB_DIR), keeps the copies already there, and opens them.
# Token authentication stays on: open the URL with ?token=... that JupyterLab prints.
lab: $(STAMP)
	$(BIN)/python scripts/student_copies.py sync --target $(LAB_DIR)
	$(BIN)/jupyter lab --ip=127.0.0.1 --notebook-dir=$(LAB_DIR) $(if $(filter 0,$(shell id -u)),--allow-root) $(LAB_ARGS)

# A fresh copy of one lesson: make fresh LESSON=03 (the old copy goes to $(LAB_DIR)/old/).
fresh:
	$(PYTHON) scripts/student_copies.py fresh $(LESSON) --target $(LAB_DIR)

# Re-executes every lesson in place; on an unchanged checkout no file changes (see the script).
notebooks: $(STAMP)
	$(BIN)/python scripts/execute_notebooks.py notebooks/*.ipynb

# Re-executes copies of all lessons and fails if one is not byte-identical to its file.
notebooks-check: $(STAMP)
	$(BIN)/python scripts/execute_notebooks.py --check notebooks/*.ipynb

# Student versions of the exercises (committed) and the autograders (build/) from exercises/instructor.
exercises: $(STAMP)
	$(BIN)/python scripts/build_exercises.py

# Grade handed-in exercise notebooks: make grade SUBMISSIONS=folder (one subfolder per student).
grade: $(STAMP)
	@test -n "$(SUBMISSIONS)" || { echo "usage: make grade SUBMISSIONS=folder"; exit 2; }
	$(BIN)/python scripts/build_exercises.py
	$(BIN)/python scripts/grade_exercises.py $(SUBMISSIONS)

# The widgets and the movie in a real JupyterLab, in headless Chromium (needs /usr/bin/chromium:
# `apt-get install chromium` on Debian/Ubuntu).
e2e: $(E2E_STAMP)
	$(BIN)/python -m pytest e2e -o addopts="-p no:cacheprovider" -v

# The self-study website from the committed lessons, into build/site (open build/site/index.html).
site: $(SITE_STAMP)
	$(BIN)/python scripts/build_site.py

# Build the site with the network cut off and check every page in headless Chromium.
site-check: $(SITE_STAMP)
	$(BIN)/python -m pytest site/test_site.py -o addopts="-p no:cacheprovider" -v

bench: $(BENCH_STAMP)
	$(BIN)/python benchmarks/bench.py

clean:
	rm -rf $(VENV) build *.egg-info tools/actionlint/node_modules
