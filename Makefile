# drillcore: reproduce every figure and number of the thesis from its equations.
# `make figures` and `make test` bootstrap the virtual environment themselves.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
# One BLAS thread: the models are small dense problems, and OpenBLAS threading on a shared
# 2-core machine makes them 20-70x slower (benchmarks/bench_modal.py shows it). Results do not depend on it.
export OPENBLAS_NUM_THREADS := 1
export OMP_NUM_THREADS := 1
export MKL_NUM_THREADS := 1

# two test workers (pytest-xdist): the tests of one file together, your-drill's chapter runs in one group;
# the notebook validation two notebooks at a time (their kernels on IPC sockets: tools/kernels.py)
JOBS   ?= 2
NBVAL  := --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg -n $(JOBS) --dist loadfile
# The notebook validation recomputes every notebook with its kernels rounding downward (tools/rounding.py) and
# compares the text with the committed outputs (computed rounding to nearest): a number printed beyond the
# precision it is determined fails here as it would on another CPU. Its figures and records go to build/nbval/.
NBVAL_DIR := $(CURDIR)/build/nbval

.PHONY: help venv figures notebooks report test unit nbval bench lab docs maps clean

help:           ## list the targets
	@grep -E '^[a-z]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/:.*## /\t/' | expand -t 12

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev,docs]'
	$(PY) tools/warm.py  # numba's kernels compiled into their cache once, not by the first notebooks
	touch $@

venv: $(STAMP)  ## create .venv and install drillcore with its notebook/test tools

figures: $(STAMP)  ## the thesis run: every notebook headless at the thesis's parameters (staged, swapped in when all succeed); figures/ (+ gallery), build/results/, REPRODUCTION.md. DRILL=drills/<name>.toml: every chapter at that drill into build/runs/<name>/ (+ REPORT.md, gallery)
ifdef DRILL
	$(PY) tools/nb.py run --drill $(DRILL)
else
	$(PY) tools/nb.py run
	$(PY) tools/catalogue.py
	$(PY) tools/gallery.py
	$(PY) tools/report.py
endif

report: $(STAMP)  ## regenerate REPRODUCTION.md from build/results (needs `make figures` first)
	$(PY) tools/report.py

notebooks: $(STAMP)  ## rebuild notebooks from notebooks/src and re-execute them in place (committed outputs)
	$(PY) tools/nb.py refresh

test: figures  ## lint, unit tests, checks on the figures and results, the docs site in a browser, nbval (rounding downward) on the committed notebooks
	$(VENV)/bin/ruff check
	$(VENV)/bin/ruff format --check
	$(VENV)/bin/lint-imports  # the layers of docs/architecture.md (pyproject.toml [tool.importlinter])
	$(PY) tools/nb.py check
	$(PY) tools/docs.py
	DRILLCORE_REQUIRE_RESULTS=1 $(PY) -m pytest tests -n $(JOBS) --dist loadgroup
	$(MAKE) --no-print-directory nbval

nbval: $(STAMP)  ## the committed notebooks re-executed rounding downward, their text compared (nbval; needs `make figures`)
	rm -rf $(NBVAL_DIR) && mkdir -p $(NBVAL_DIR)/figures $(NBVAL_DIR)/results
	cp build/results/*.json $(NBVAL_DIR)/results/  # chapter 7 reads the other chapters' records
	DRILLCORE_FIGURES=$(NBVAL_DIR)/figures DRILLCORE_RESULTS=$(NBVAL_DIR)/results \
	    $(PY) tools/rounding.py downward -- $(PY) -m pytest $(NBVAL) notebooks
	DRILLCORE_RESULTS=$(NBVAL_DIR)/results $(PY) tools/report.py --check  # the records of that run give the same REPRODUCTION.md

unit: $(STAMP)  ## unit tests of drillcore only (fast; tests needing `make figures` are skipped)
	$(PY) -m pytest tests -m "not notebook"

bench: $(STAMP)  ## benchmarks (timings live here, never in tests)
	@for b in benchmarks/bench_*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

maps: $(STAMP)  ## full-resolution regime maps (drillcore.regimes) cached in build/maps/*.zarr; resumes if interrupted; ch09 uses them. DRILL=drills/<name>.toml: at that drill, in build/maps/<name>/
	$(PY) tools/maps.py $(if $(DRILL),--drill $(DRILL))

docs: $(STAMP)  ## the documentation site build/docs/html/ from the committed notebooks, nothing re-executed (after `make figures`, for the gallery's images)
	$(PY) tools/docs.py

LAB_PORT ?= 8888
lab: $(STAMP)  ## JupyterLab on notebooks/ (one BLAS thread; text twins open as notebooks via jupytext); prints the URL
	@echo "JupyterLab on notebooks/ at http://127.0.0.1:$(LAB_PORT)/lab (the token is in the URL printed below; Ctrl-C stops it)"
	$(VENV)/bin/jupyter lab --no-browser --ip 127.0.0.1 --port $(LAB_PORT) --notebook-dir notebooks \
	    $$( [ "$$(id -u)" = 0 ] && echo --allow-root )

clean:  ## remove generated output (build/, figures/); keeps .venv
	rm -rf build figures .pytest_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
