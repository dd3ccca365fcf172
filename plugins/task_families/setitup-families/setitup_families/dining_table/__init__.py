"""The dining_table task family: data files beside this module, rules and planner in it."""

from __future__ import annotations

from setitup.plugin import PackagedFamily, Table, hookimpl

from . import params, planner, rules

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
    display_order = 30
    short_name = "Dining"
    colour = "#3ca050"

    parameters_model = params.DiningParameters
    infer_parameters = staticmethod(planner.parameters)
    check_rules = staticmethod(rules.functionality)
    rule_program = staticmethod(planner.dining_table_layout)


@hookimpl
def register_task_families(register) -> None:
    register(DiningTable())
