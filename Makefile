# Two commands set everything up on a fresh machine: `make run` and `make test`.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: run test test-warp browser strace bench bench-docs bench-compare fuzz lint clean

$(STAMP): pyproject.toml constraints.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[test]'
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/snakebot evaluate examples/sidewinder.xml
	$(BIN)/snakebot evolve --config configs/quick.toml --workers 2

# The environment's consistency first (pip check: the project beside gymnasium and
# dm-control), the type checker (pyproject.toml's [tool.mypy]; the links under snakebot/
# let it resolve every snakebot.* import from here), then the tests.
test: $(STAMP) browser strace
	$(BIN)/python -m pip check
	$(BIN)/mypy -p snakebot
	$(BIN)/python -m pytest -m "not warp"

# The batch engine's tests on Warp's CPU device (no accelerator needed): the warp extra
# installed, then the tests marked warp. The first run compiles Warp's kernels (about a
# minute; cached under ~/.cache/warp). .ci/run runs it after `make test`.
test-warp: $(STAMP)
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[test,warp]'
	$(BIN)/python -m pip check
	$(BIN)/python -m pytest -m warp

# The dashboard's browser test needs Debian's chromium and chromium-driver: installed here
# where missing and allowed (root with apt), else that one test is skipped with the reason.
browser:
	@command -v chromium >/dev/null && command -v chromedriver >/dev/null || { \
	  [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null && \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
	  apt-get install -y -qq chromium chromium-driver >/dev/null; } || \
	  echo "make: chromium not installed (needs root and apt); the browser test is skipped"

# The test that a worker opens no file traces one with strace: installed here where missing
# and allowed (root with apt), else that test is skipped with the reason.
strace:
	@command -v strace >/dev/null || { \
	  [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null && \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
	  apt-get install -y -qq strace >/dev/null; } || \
	  echo "make: strace not installed (needs root and apt); the no-file-opened test is skipped"

# Measures and writes bench/results.json (ignored by git); `make bench-docs` then rewrites
# the tracked docs/benchmarks.md from it. ONLY=dispatch,worlds measures some sections only.
bench: $(STAMP)
	$(BIN)/python -m pip install --quiet 'deap>=1.4'
	$(if $(or $(findstring warp,$(ONLY)),$(if $(ONLY),,all)),$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[warp]')
	$(BIN)/python bench/run_all.py $(if $(ONLY),--only $(ONLY))

bench-docs: $(STAMP)
	$(BIN)/python bench/report.py

# This working tree against an earlier revision (BASE=rev, default HEAD), rounds alternating.
bench-compare: $(STAMP)
	$(BIN)/python bench/compare_revisions.py --base $(or $(BASE),HEAD)

# 100,000 hostile requests to a real worker process (CI sends 2,000: tests/worker/test_fuzz.py).
fuzz: $(STAMP)
	$(BIN)/python -m tests.fuzz --cases $(or $(CASES),100000)

lint: $(STAMP)
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache
