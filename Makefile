# Entry points. `make` builds .venv from environment.txt when it is missing or older, then writes every
# figure and recording under build/; `make test` runs every test and every notebook (nbval).
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

# Keep tool state out of $HOME and out of the source tree.
export MPLBACKEND          := Agg
export MPLCONFIGDIR        := $(CURDIR)/build/cache/matplotlib
export IPYTHONDIR          := $(CURDIR)/build/cache/ipython
export JUPYTER_RUNTIME_DIR := $(CURDIR)/build/cache/jupyter/runtime
export JUPYTER_DATA_DIR    := $(CURDIR)/build/cache/jupyter/data
export RERUN_NOTEBOOK_ASSET := serve-local
export PYTHONHASHSEED      := 0
export PYTHONPYCACHEPREFIX := $(CURDIR)/build/cache/pycache
export NUMBA_CACHE_DIR     := $(CURDIR)/build/cache/numba

NBVAL := --nbval --nbval-current-env --nbval-sanitize-with notebooks/nbval_sanitize.cfg

.PHONY: all figures recordings test lab bench book notebooks clean print
all: figures recordings

$(STAMP): environment.txt pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r environment.txt
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps -e .
	@touch $@

# After exporting, the preflight prints the figures that fail the print checks, worst first
# (tests/print/test_preflight.py fails on any of them).
figures: $(STAMP)
	$(BIN)/python -m article_kit figures
	$(BIN)/python -m article_kit preflight

# The print edition: the executed notebooks typeset with Typst (build/print/article_kit.pdf and one
# PDF per article); it places the exported figure PDFs, so it exports them first.
print: figures
	$(BIN)/python -m article_kit print

recordings: $(STAMP)
	$(BIN)/python -m article_kit recordings

test: $(STAMP)
	$(BIN)/python -m pytest tests
	$(BIN)/python -m pytest $(NBVAL) notebooks

lab: $(STAMP)
	$(BIN)/jupyter lab notebooks

bench: $(STAMP)
	@set -e; for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b; done

book: $(STAMP)
	$(BIN)/jupyter nbconvert --to html --output-dir build/book notebooks/*.ipynb

# Re-execute every notebook in place (after changing code), so they are saved executed with outputs.
notebooks: $(STAMP)
	cd notebooks && for nb in *.ipynb; do ../$(BIN)/jupyter nbconvert --to notebook --execute --inplace $$nb || exit 1; done
	$(BIN)/python -m article_kit.nbtools notebooks/*.ipynb

clean:
	rm -rf build
