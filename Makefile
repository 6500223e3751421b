# bt_disasm: `make demo` runs the default two-robot disassembly; `make test` runs the test suite.
# Both create .venv and install everything on first use.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test test-all install clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	@# -qq: pip reports errors only (a pip config may add a warning per package for an index folder that
	@# does not exist); setuptools' notice that an editable install uses a path finder is information
	$(BIN)/pip install -qq --upgrade pip
	$(BIN)/pip install -qq torch==2.13.0
	PYTHONWARNINGS="ignore:Editable installation" $(BIN)/pip install -qq -e ".[test]"
	@command -v dot >/dev/null || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null && \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq graphviz) >/dev/null 2>&1; } || \
	  echo "note: graphviz not installed; 'bt-disasm show --format svg|png' will ask for it"
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/bt-disasm run trees/disassembly.yaml --seed 0 --report runs/latest.json --rrd runs/latest.rrd

test: $(STAMP)
	$(BIN)/python -m pytest -q

clean:
	rm -rf $(VENV) runs .pytest_cache build *.egg-info
