# Two commands on a fresh machine (see README):
#   make run   - install everything into .venv and run the main job
#   make test  - install everything into .venv and run the test suite (what CI runs)
#   make test-fast - the suite without the slow, sim and integration tiers (the edit loop)
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
PLUGINS := plugins/relations/setitup-relations plugins/task_families/setitup-families \
           plugins/llm_providers/setitup-providers plugins/planners/setitup-planners \
           plugins/relations/setitup-sorted plugins/task_families/setitup-dressing
STAMP := $(VENV)/.setitup-installed

.PHONY: install run test test-fast lint clean

$(STAMP): pyproject.toml constraints.txt $(addsuffix /pyproject.toml,$(PLUGINS))
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[torch,render,plot,e2e,llm,test,ray]' \
		$(addprefix -e ,$(PLUGINS))
	touch $(STAMP)

install: $(STAMP)

run: install
	$(BIN)/setitup arrange --family dining --out setitup-out/dining

test: install
	$(BIN)/ruff check .
	$(BIN)/python -m pytest

# The edit loop: everything but the slow, simulation and end-to-end tests (under a minute).
test-fast: install
	$(BIN)/python -m pytest -n 2 -m "not slow and not sim and not integration"

clean:
	rm -rf $(VENV)
