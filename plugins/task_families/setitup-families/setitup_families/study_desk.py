"""The study_desk task family."""

from __future__ import annotations

from setitup import hookimpl
from setitup.family import TaskFamily
from setitup.models import Table

SETITUP_PLUGIN_API = 1


class StudyDesk(TaskFamily):
    name = "study_desk"
    aliases = ("study",)
    description = (
        "Study desk: laptop, monitor, keyboard, notepad, books and their companions placed "
        "for work; input devices near the user, output devices at the back."
    )
    table = Table(length=3.0, depth=2.0)


@hookimpl
def register_task_families(register) -> None:
    register(StudyDesk())
