"""The study_desk task family: data files beside this module, rules and planner in it."""

from __future__ import annotations

from typing import ClassVar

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
    #: The paper's table "Holistic evaluation of different methods across task families":
    #: feasibility and functionality, mean and std in percent.
    published: ClassVar[dict[str, dict[str, tuple[float, float]]]] = {
        "End-to-End Diffusion Model": {"feasibility": (37.7, 32.1), "functionality": (49.8, 21.5)},
        "Direct LLM": {"feasibility": (63.1, 27.3), "functionality": (59.7, 11.7)},
        "LLM-Diffusion (ablation)": {"feasibility": (69.4, 19.2), "functionality": (69.8, 11.6)},
        "SetItUp": {"feasibility": (95.0, 10.0), "functionality": (94.1, 6.04)},
    }

    parameters_model = params.StudyParameters
    infer_parameters = staticmethod(planner.parameters)
    check_rules = staticmethod(rules.functionality)
    rule_program = staticmethod(planner.study_desk_layout)


@hookimpl
def register_task_families(register) -> None:
    register(StudyDesk())
