# Two commands:  `make demo` (offline demo episode) and `make test` (lint, types, layers,
# tests).
# Both create .venv and install the project into it on first use; `make test` also
# installs Debian's chromium (for the tests that open the HTML reports) if it is missing.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
export MUJOCO_GL ?= egl
export HF_HUB_OFFLINE := 1

$(BIN)/clue: pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[dev]'
	touch $(BIN)/clue

install: $(BIN)/clue

demo: $(BIN)/clue
	$(BIN)/clue demo --out demo

# Headless Chromium for tests/test_viz.py: installed with apt where it is missing (as
# root, or through sudo); where neither works those tests are skipped, unless
# CLUE_REQUIRE_BROWSER=1 (as in CI) makes them fail.
browser:
	@command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1 || \
	{ SUDO=$$([ "$$(id -u)" = 0 ] || echo sudo); command -v apt-get >/dev/null 2>&1 && \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq \
	  chromium >/dev/null; } || echo "chromium could not be installed: browser tests skip"

test: $(BIN)/clue browser
	$(BIN)/ruff check src tests
	$(BIN)/mypy
	$(BIN)/lint-imports
	$(BIN)/pytest -q

.PHONY: install demo test browser
