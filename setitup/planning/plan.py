"""``plan``: run a planner for a family, then check its relations against the registry."""

from __future__ import annotations

from setitup.errors import InvalidInputError, UnknownNameError
from setitup.family import Plan, TaskFamily
from setitup.grounding.graph import compile_graph
from setitup.models import Scene

#: Planner names ``plan`` accepts. ``offline`` is the family's hand-written rule program (no
#: LLM); the LLM planners register further names here when they land.
PLANNERS = ("offline",)
ALIASES = {"rules": "offline"}


def plan(family: TaskFamily, instruction: str, scene: Scene, planner: str = "offline",
         catalog: dict | None = None) -> Plan:
    """Propose ground relations for ``scene``; every relation is checked against the loaded
    relation types (name, arity, objects) so a bad plan fails here, not in the sampler."""
    planner = ALIASES.get(planner, planner)
    if planner not in PLANNERS:
        raise UnknownNameError("planner", planner, list(PLANNERS))
    if not instruction.strip():
        raise InvalidInputError("the instruction is empty")
    result = family.rule_plan(instruction, scene)
    if catalog is None:
        from setitup.registry import get_registry

        catalog = get_registry().relations
    compile_graph(scene, result.relations, catalog)
    return result
