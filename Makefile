# Set-up and main jobs. Each target creates .venv when it is missing.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
OUT    ?= demo-output

# The documentation site: MathJax from npm (pinned), the whole build bounded
DOCS_OUT        := docs/_build/html
DOCS_TIMEOUT    ?= 1200
MATHJAX_VERSION := 3.2.2
MATHJAX         := docs/_static/vendor/mathjax/tex-svg-full.js

.PHONY: demo test test-browser lab docs bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.core: $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e .
	touch $@

$(VENV)/.full: $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e ".[test,notebooks,cluster]"
	touch $@ $(VENV)/.core

$(VENV)/.docs: $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e ".[docs,notebooks]"
	touch $@ $(VENV)/.core

demo: $(VENV)/.core
	MPLBACKEND=Agg $(BIN)/python -m switchsurf demo --out $(OUT)

test: $(VENV)/.full
	MPLBACKEND=Agg $(BIN)/python -m pytest tests --ignore=tests/browser
	MPLBACKEND=Agg $(BIN)/python -m pytest --nbval-lax --nbval-current-env notebooks/
	$(BIN)/python -m pytest tests/browser

# In headless Chromium: the widget notebooks in Voilà and JupyterLab, and the built site
# (skipped, with a how-to, when there is no browser; the site tests when make docs has not run)
test-browser: $(VENV)/.full
	$(BIN)/python -m pytest tests/browser

lab: $(VENV)/.full
	$(BIN)/jupyter lab notebooks/

# The site, into docs/_build/html: every notebook executed, warnings are errors
docs: $(VENV)/.docs $(MATHJAX)
	rm -rf $(DOCS_OUT) docs/_build/doctrees docs/_build/jupyter_execute
	env -u MPLBACKEND timeout -k 30 $(DOCS_TIMEOUT) \
		$(BIN)/python -m sphinx -W --keep-going -b html docs $(DOCS_OUT)

# MathJax for the site's equations, served from _static so the site needs no network
$(MATHJAX):
	@command -v npm >/dev/null || { echo "make docs needs npm (Node.js) once, to fetch MathJax $(MATHJAX_VERSION)"; exit 1; }
	rm -rf docs/_build/mathjax && mkdir -p docs/_build/mathjax $(dir $@)
	npm pack --silent --pack-destination docs/_build/mathjax mathjax@$(MATHJAX_VERSION) >/dev/null
	tar -xzf docs/_build/mathjax/mathjax-$(MATHJAX_VERSION).tgz -C docs/_build/mathjax package/LICENSE package/es5/tex-svg-full.js
	cp docs/_build/mathjax/package/LICENSE $(dir $@)LICENSE
	cp docs/_build/mathjax/package/es5/tex-svg-full.js $@
	rm -rf docs/_build/mathjax

bench: $(VENV)/.core
	$(BIN)/python benchmarks/run_all.py

clean:
	rm -rf $(VENV) $(OUT) build *.egg-info docs/_build docs/_static/vendor docs/reference/generated docs/course/*.ipynb
