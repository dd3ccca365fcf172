"""The study_desk task family: data files beside this module, rules and planner in it."""

from __future__ import annotations

from typing import Any

from setitup import hookimpl
from setitup.family import PackagedFamily, Plan, RuleCheck
from setitup.io import validate
from setitup.models import Scene, Table

from . import planner, rules

SETITUP_PLUGIN_API = 1


class StudyDesk(PackagedFamily):
    name = "study_desk"
    aliases = ("study", "desk")
    description = (
        "Study desk: input devices at the front, output devices at the back, IO devices in the "
        "middle, with their associated objects and references around them."
    )
    table = Table(length=3.0, depth=2.0)
    data_package = __name__

    def parameters(self, instruction: str, scene: Scene) -> dict[str, Any]:
        return planner.parameters(instruction, scene, self.catalog()).model_dump()

    def functionality(self, scene: Scene, parameters: dict[str, Any]) -> list[RuleCheck]:
        params = validate(planner.StudyParameters, parameters, "study-desk case parameters")
        return rules.functionality(scene, params, self.catalog())

    def rule_plan(self, instruction: str, scene: Scene) -> Plan:
        return planner.study_desk_layout(instruction, scene, self.catalog())


@hookimpl
def register_task_families(register) -> None:
    register(StudyDesk())
