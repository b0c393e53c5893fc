# Two commands:  `make demo` (offline demo episode) and `make test` (lint, types, tests).
# Both create .venv and install the project into it on first use.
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

test: $(BIN)/clue
	$(BIN)/ruff check src tests
	$(BIN)/mypy
	$(BIN)/pytest -q

.PHONY: install demo test
