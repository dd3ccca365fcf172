"""Layout patterns the family planners share."""

from __future__ import annotations

import itertools

from setitup.plugin import PlanBuilder


def two_rows(items: list[str], plan: PlanBuilder) -> None:
    """An even number of items (listed row by row from the front left) in two rows:
    neighbours in a row close together, each item immediately in front of the one behind it,
    the rows mirrored about the table's horizontal centreline, so everyone on either side
    reaches every item. (Mirrored rows alone left them free to spread apart within the
    central band: a 2 x 2 grid of shared dishes 0.6 deep, whose far row a diner could not
    reach, where people, and the authors' layouts, put the rows side by side.)"""
    cols = len(items) // 2
    for row in (items[:cols], items[cols:]):
        for a, b in itertools.pairwise(row):
            plan.add("left_of", a, b)
    for a, b in zip(items[:cols], items[cols:], strict=True):
        plan.add("in_front_of", a, b)
        plan.add("horizontal_symmetry_on_table", a, b)
