# `make demo` and `make test` both create .venv on first use.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
# the demo needs only the package (JAX, SUMO wheels); tests add the dev tools and Ray
BASE := $(VENV)/.installed-base
STAMP := $(VENV)/.installed

.PHONY: demo test sysdeps lint bench figures networks clean

$(BASE): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade --quiet pip
	$(BIN)/python -m pip install --quiet -e .
	touch $(BASE)

$(STAMP): $(BASE)
	$(BIN)/python -m pip install --quiet -e '.[dev,ray]'
	touch $(STAMP)

demo: $(BASE)
	$(BIN)/lexsumo run scenarios/jaywalker_infeasible.toml --method time-scale --out out/demo
	$(BIN)/lexsumo report out/demo -o out/demo/report.html

# system packages the suite needs: Debian's chromium (report browser test), xvfb (sumo-gui test)
sysdeps:
	@if [ ! -x /usr/bin/chromium ] || ! command -v Xvfb >/dev/null; then \
	  if command -v apt-get >/dev/null && [ "$$(id -u)" = 0 ]; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium xvfb; \
	  else echo "make test needs chromium and xvfb: apt-get install chromium xvfb" >&2; exit 1; fi; \
	fi

test: $(STAMP) sysdeps
	$(BIN)/ruff check .
	$(BIN)/python -m pytest -q

lint: $(STAMP)
	$(BIN)/ruff check .

bench: $(STAMP)
	$(BIN)/lexsumo bench solvers --json out/bench_solvers.json
	$(BIN)/lexsumo bench planner --json out/bench_planner.json
	$(BIN)/lexsumo bench sim --json out/bench_sim.json
	$(BIN)/lexsumo bench batch --json out/bench_batch.json
	$(BIN)/lexsumo bench batch --ray --json out/bench_batch_ray.json
	$(BIN)/lexsumo bench quality --json out/bench_quality.json
	$(BIN)/lexsumo bench cities --json out/bench_cities.json

figures: $(BASE)
	$(BIN)/lexsumo figures --out out/figures

networks: $(STAMP)
	$(BIN)/python -m lexsumo.sumo.netbuild

clean:
	rm -rf out build *.egg-info
