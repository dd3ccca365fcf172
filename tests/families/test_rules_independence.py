"""The functionality rules judge layouts independently of the planners: no rules module
imports a planner module (a planner mistake must not move the metric with it)."""

from __future__ import annotations

import ast
from importlib import resources

import pytest

FAMILIES = ("study_desk", "coffee_table", "dining_table")


def imported_modules(source: str) -> set[str]:
    out = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            base = "." * node.level + (node.module or "")
            out.add(base)
            out |= {f"{base}.{a.name}" for a in node.names}
        elif isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
    return out


@pytest.mark.parametrize("family", FAMILIES)
def test_no_rules_module_imports_a_planner_module(family):
    source = resources.files(f"setitup_families.{family}").joinpath("rules.py").read_text()
    modules = imported_modules(source)
    planners = {m for m in modules if "planner" in m.split(".")[-1] or m.endswith("planning")
                or ".planning." in m or m.startswith("setitup.planning")}
    assert not planners, f"{family}/rules.py imports {sorted(planners)}"


def test_the_check_catches_a_planner_import():
    assert "planner" in {m.split(".")[-1] for m in imported_modules(
        "from .planner import DOMINANT\n")}
