"""The coffee_table task family: data files beside this module, rules and planner in it."""

from __future__ import annotations

from setitup.plugin import PackagedFamily, Table, hookimpl

from . import params, planner, rules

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
    display_order = 20
    short_name = "Coffee"
    colour = "#3c78c8"

    parameters_model = params.CoffeeParameters
    infer_parameters = staticmethod(planner.parameters)
    check_rules = staticmethod(rules.functionality)
    rule_program = staticmethod(planner.coffee_table_layout)


@hookimpl
def register_task_families(register) -> None:
    register(CoffeeTable())
