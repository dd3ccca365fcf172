"""The TaskFamily interface: what a task-family plugin ships to teach setitup a kind of scene.

A family holds the program sketch the LLM prompt embeds, the table, an object catalog, the
few-shot training examples, a dev test set with functionality rules, and an offline rule planner.
This base class carries what every family must declare; the task-families issue fills in the
rest of the interface.
"""

from __future__ import annotations

from abc import ABC

from setitup.models import Table


class TaskFamily(ABC):
    """A kind of scene (``dining_table``): set ``name``, ``aliases``, ``description``, ``table``."""

    name: str
    aliases: tuple[str, ...] = ()
    description: str = ""
    table: Table = Table()

    def __repr__(self) -> str:
        return f"<TaskFamily {self.name}>"
