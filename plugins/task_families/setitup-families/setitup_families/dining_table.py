"""The dining_table task family."""

from __future__ import annotations

from setitup import hookimpl
from setitup.family import TaskFamily
from setitup.models import Table

SETITUP_PLUGIN_API = 1


class DiningTable(TaskFamily):
    name = "dining_table"
    aliases = ("dining",)
    description = (
        "Dining table: place settings per diner by dining style (Western, Chinese, ramen) and "
        "seating, with shared dishes reachable by all diners."
    )
    table = Table(length=3.0, depth=2.0)


@hookimpl
def register_task_families(register) -> None:
    register(DiningTable())
