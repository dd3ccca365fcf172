"""The dining_table task family: data files beside this module, rules and planner in it."""

from __future__ import annotations

from typing import Any

from setitup import hookimpl
from setitup.family import PackagedFamily, Plan, RuleCheck
from setitup.io import validate
from setitup.models import Scene, Table

from . import planner, rules

SETITUP_PLUGIN_API = 1


class DiningTable(PackagedFamily):
    name = "dining_table"
    aliases = ("dining",)
    description = (
        "Dining table: place settings per diner by dining style (Western, Chinese, ramen) and "
        "seating, with shared dishes reachable by all diners."
    )
    table = Table(length=3.0, depth=2.0)
    data_package = __name__

    def parameters(self, instruction: str, scene: Scene) -> dict[str, Any]:
        return planner.parameters(instruction, scene, self.catalog()).model_dump()

    def functionality(self, scene: Scene, parameters: dict[str, Any]) -> list[RuleCheck]:
        params = validate(planner.DiningParameters, parameters, "dining case parameters")
        return rules.functionality(scene, params, self.catalog())

    def rule_plan(self, instruction: str, scene: Scene) -> Plan:
        return planner.dining_table_layout(instruction, scene, self.catalog())


@hookimpl
def register_task_families(register) -> None:
    register(DiningTable())
