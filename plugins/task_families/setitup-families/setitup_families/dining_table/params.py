"""What a dining case is about, and the table manners both the planner and the rules follow.

Neutral ground between the rule planner (``planner.py``) and the functionality rules
(``rules.py``): the rules never import the planner, so a planner mistake cannot move the
metric with it. The etiquette tables state the paper's notion of a functional place setting
(a diner's main dish in front of them, forks and the napkin on the non-dominant side, knives,
spoons, chopsticks and the glass on the dominant side).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

#: The most diners a case may have.
MAX_DINERS = 12
#: Main dish of a setting, by preference.
MAIN_ROLES = ("main_dish", "side_plate", "bowl")
CHILD_MAIN = ("child_dish", "child_bowl")
#: Which hand's side each individual item goes on, from the dish outward.
NON_DOMINANT = ("napkin", "fork", "child_fork")
DOMINANT = ("knife", "chopsticks", "spoon", "child_spoon", "glass", "child_cup")


class SeatSpec(BaseModel):
    edge: Literal["front", "back", "left", "right"]
    offset: float


class DinerSpec(BaseModel):
    handedness: Literal["right", "left"] = "right"
    role: Literal["adult", "child"] = "adult"


class DiningParameters(BaseModel):
    """Seat positions, the diners and the dining style. Rules try every way of putting the
    diners on the seats."""

    style: Literal["western", "chinese", "ramen"] = "western"
    seats: list[SeatSpec] = Field(min_length=1, max_length=MAX_DINERS)
    diners: list[DinerSpec] = Field(min_length=1, max_length=MAX_DINERS)
