"""The study_desk task family: data files beside this module, rules and planner in it."""

from __future__ import annotations

from setitup.plugin import PackagedFamily, Table, hookimpl

from . import params, planner, rules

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
    display_order = 10
    short_name = "Study"
    colour = "#c83c3c"

    parameters_model = params.StudyParameters
    infer_parameters = staticmethod(planner.parameters)
    check_rules = staticmethod(rules.functionality)
    rule_program = staticmethod(planner.study_desk_layout)


@hookimpl
def register_task_families(register) -> None:
    register(StudyDesk())
