"""The coffee_table task family: data files beside this module, rules and planner in it."""

from __future__ import annotations

from typing import Any

from setitup import hookimpl
from setitup.family import PackagedFamily, Plan, RuleCheck
from setitup.io import validate
from setitup.models import Scene, Table

from . import planner, rules

SETITUP_PLUGIN_API = 1


class CoffeeTable(PackagedFamily):
    name = "coffee_table"
    aliases = ("coffee",)
    description = (
        "Coffee table: tidy storage and decoration by default, or a functional layout for an "
        "activity (party, tea or coffee, board games, work, reading) and its participants."
    )
    table = Table(length=3.0, depth=2.0)
    data_package = __name__

    def parameters(self, instruction: str, scene: Scene) -> dict[str, Any]:
        return planner.parameters(instruction, scene, self.catalog()).model_dump()

    def functionality(self, scene: Scene, parameters: dict[str, Any]) -> list[RuleCheck]:
        params = validate(planner.CoffeeParameters, parameters, "coffee-table case parameters")
        return rules.functionality(scene, params, self.catalog())

    def rule_plan(self, instruction: str, scene: Scene) -> Plan:
        return planner.coffee_table_layout(instruction, scene, self.catalog())


@hookimpl
def register_task_families(register) -> None:
    register(CoffeeTable())
