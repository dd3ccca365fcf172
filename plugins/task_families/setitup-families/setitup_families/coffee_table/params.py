"""What a coffee-table case is about (the activity, the participants, their seats and the
user's dominant hand): neutral ground between the rule planner and the functionality rules,
so the rules never import the planner."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

Activity = Literal["tidy", "party", "drinks", "game", "work", "read"]


class SeatSpec(BaseModel):
    edge: Literal["front", "back", "left", "right"]
    offset: float


class CoffeeParameters(BaseModel):
    activity: Activity = "tidy"
    participants: int = Field(default=1, ge=1, le=8)
    seats: list[SeatSpec] = Field(min_length=1)
    handedness: Literal["right", "left"] = "right"
