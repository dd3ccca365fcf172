"""Layout patterns the family planners share."""

from __future__ import annotations

import itertools

from setitup.plugin import PlanBuilder


def two_rows(items: list[str], plan: PlanBuilder) -> None:
    """An even number of items (listed row by row from the front left) in two rows:
    neighbours in a row close together, the rows mirrored about the table's horizontal
    centreline, so everyone on either side reaches every item."""
    cols = len(items) // 2
    for row in (items[:cols], items[cols:]):
        for a, b in itertools.pairwise(row):
            plan.add("left_of", a, b)
    for a, b in zip(items[:cols], items[cols:], strict=True):
        plan.add("horizontal_symmetry_on_table", a, b)
