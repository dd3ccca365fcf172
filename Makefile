# Two commands on a fresh machine (see README):
#   make run   - install everything into .venv and run the main job
#   make test  - install everything into .venv and run the test suite (what CI runs), on two
#                workers, one torch thread each (tests/conftest.py)
#   make test-fast - the suite without the slow, sim and integration tiers (the edit loop)
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
PLUGINS := plugins/relations/setitup-relations plugins/task_families/setitup-families \
           plugins/llm_providers/setitup-providers plugins/planners/setitup-planners \
           plugins/relations/setitup-sorted plugins/task_families/setitup-dressing
STAMP := $(VENV)/.setitup-installed

.PHONY: install run test test-fast browser lint clean

$(STAMP): pyproject.toml constraints.txt $(addsuffix /pyproject.toml,$(PLUGINS))
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[torch,render,plot,e2e,llm,serve,test,ray,sim]' \
		$(addprefix -e ,$(PLUGINS))
	touch $(STAMP)

install: $(STAMP)

run: install
	$(BIN)/setitup arrange --family dining --out setitup-out/dining

# The viewer's browser tests drive Debian's Chromium; install it where this machine can (root
# with apt), else those tests skip and say why.
browser:
	@command -v chromium >/dev/null || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null && \
		(apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium \
		>/dev/null) || echo "no Chromium: the viewer's browser tests will skip"; }

test: install browser
	$(BIN)/ruff check .
	$(BIN)/python -m pytest -n 2 --dist loadfile

# The edit loop: everything but the slow, simulation and end-to-end tests (under a minute).
test-fast: install
	$(BIN)/python -m pytest -n 2 -m "not slow and not sim and not integration"

clean:
	rm -rf $(VENV)
