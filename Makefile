# The two commands a student or CI needs: `make lab` and `make test`. Everything else is set up on the way.
# No activation needed: every command runs from .venv/bin.

PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
export VTK_DEFAULT_OPENGL_WINDOW ?= vtkEGLRenderWindow
export PYVISTA_OFF_SCREEN ?= true
# Tests run each notebook file on one worker (-n 2 --dist loadfile): plain -n scatters a notebook's cells.
PYTEST_ARGS ?= -n 2 --dist loadfile

.PHONY: lab test benchmark venv install install-test check-system clean help

help:
	@echo "make lab        create .venv if needed, install coursekit, open JupyterLab on notebooks/"
	@echo "make test       the same set-up with test extras, then the whole suite (unit, notebooks, browser)"
	@echo "make benchmark  speed figures, each beside a peer measured in the same run"

$(BIN)/python:
	@$(PYTHON) scripts/check_python.py
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

# Re-install whenever pyproject.toml changes (a stamp per extra).
$(VENV)/.installed-lab: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	@touch $@

$(VENV)/.installed-test: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[test]"
	@touch $@ $(VENV)/.installed-lab

venv: $(BIN)/python
install: $(VENV)/.installed-lab
install-test: $(VENV)/.installed-test

# Off-screen rendering needs EGL (or OSMesa); without either VTK segfaults. Installs them if it can,
# otherwise stops here with the exact command to run.
check-system: | $(BIN)/python
	@$(BIN)/python scripts/check_system.py

# Jupyter refuses to run as root unless told; containers and CI machines often are root.
LAB_ARGS ?= $(if $(filter 0,$(shell id -u)),--allow-root)

lab: $(VENV)/.installed-lab check-system
	$(BIN)/jupyter lab --notebook-dir=notebooks $(LAB_ARGS)

test: $(VENV)/.installed-test check-system
	$(BIN)/python -m pytest $(PYTEST_ARGS)

benchmark: $(VENV)/.installed-test check-system
	$(BIN)/python benchmarks/run.py
	$(BIN)/python benchmarks/grading.py

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis test-artifacts
