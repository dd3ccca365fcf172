"""The coffee_table task family."""

from __future__ import annotations

from setitup import hookimpl
from setitup.family import TaskFamily
from setitup.models import Table

SETITUP_PLUGIN_API = 1


class CoffeeTable(TaskFamily):
    name = "coffee_table"
    aliases = ("coffee",)
    description = (
        "Coffee table: tidy storage and decoration, or set up for an activity (party, tea or "
        "coffee, chess, work) with shared objects in reach of every participant."
    )
    table = Table(length=3.0, depth=2.0)


@hookimpl
def register_task_families(register) -> None:
    register(CoffeeTable())
