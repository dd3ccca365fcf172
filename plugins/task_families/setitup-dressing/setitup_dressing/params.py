"""What a dressing-table case is about: the user's dominant hand (neutral ground between the
rule planner and the functionality rules, so the rules never import the planner)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel


class DressingParameters(BaseModel):
    handedness: Literal["right", "left"] = "right"
