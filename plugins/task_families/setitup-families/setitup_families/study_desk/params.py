"""What a study-desk case is about (the user's dominant hand, seat and activity): neutral
ground between the rule planner and the functionality rules, so the rules never import the
planner."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel


class SeatSpec(BaseModel):
    edge: Literal["front", "back", "left", "right"] = "front"
    offset: float = 1.5


class StudyParameters(BaseModel):
    handedness: Literal["right", "left"] = "right"
    seat: SeatSpec = SeatSpec()
    activity: str = "laptop"
