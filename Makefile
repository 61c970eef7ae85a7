# Set-up and main jobs. Each target creates .venv when it is missing.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
OUT    ?= demo-output

.PHONY: demo test test-browser lab bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.core: $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e .
	touch $@

$(VENV)/.full: $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e ".[test,notebooks]"
	touch $@ $(VENV)/.core

demo: $(VENV)/.core
	MPLBACKEND=Agg $(BIN)/python -m switchsurf demo --out $(OUT)

test: $(VENV)/.full
	MPLBACKEND=Agg $(BIN)/python -m pytest tests --ignore=tests/browser
	MPLBACKEND=Agg $(BIN)/python -m pytest --nbval-lax --nbval-current-env notebooks/
	$(BIN)/python -m pytest tests/browser

# Widget notebooks in headless Chromium (skipped, with a how-to, when there is no browser)
test-browser: $(VENV)/.full
	$(BIN)/python -m pytest tests/browser

lab: $(VENV)/.full
	$(BIN)/jupyter lab notebooks/

bench: $(VENV)/.core
	$(BIN)/python benchmarks/run_all.py

clean:
	rm -rf $(VENV) $(OUT) build *.egg-info
