"""``PlanBuilder``: what rule planners use to collect relations in a person's frame of view.

``left_of``/``right_of`` are defined in the camera frame (viewer at the front edge); a person at
the back edge sees the table mirrored, so ``beside`` translates "on the diner's left" into the
camera-frame relation for their seat.
"""

from __future__ import annotations

from itertools import pairwise
from typing import Literal

from setitup.family import Plan
from setitup.functionality import Seat
from setitup.models import GroundRelation

#: Room ``PlanBuilder.row_on`` leaves between the things of a row on a tray (table units).
ROW_GAP = 0.05


class PlanBuilder:
    def __init__(self, family: str, instruction: str):
        self.family, self.instruction = family, instruction
        self.relations: list[GroundRelation] = []
        self._seen: set[tuple[str, tuple[str, ...]]] = set()
        self.notes: list[str] = []
        self.fallback: list[str] = []

    def add(self, relation: str, *objects: str) -> None:
        if len(set(objects)) != len(objects):
            return
        g = GroundRelation(relation=relation, objects=list(objects))
        if g.key() not in self._seen:
            self._seen.add(g.key())
            self.relations.append(g)

    def beside(self, a: str, b: str, side: Literal["left", "right"], seat: Seat) -> None:
        """``a`` immediately on ``side`` of ``b`` as seen by the person at ``seat``.

        At a short end the person's left and right run along the table's depth, which no
        relation orders: ``a`` goes to the half of the table on that side, in the central row
        (within reach)."""
        if seat.edge in ("left", "right"):
            towards_back = (side == "left") == (seat.edge == "left")
            self.add("back_half" if towards_back else "front_half", a)
            self.add("central_row", a)
            return
        mirrored = seat.edge == "back"
        camera = side if not mirrored else ("right" if side == "left" else "left")
        self.add(f"{camera}_of", a, b)

    def near_own_edge(self, obj: str, seat: Seat) -> None:
        self.add(f"near_{seat.edge}_edge", obj)

    def column(self, obj: str, seat: Seat, alone_on_side: bool) -> None:
        """The table region in front of a person: the centre column when they sit alone on
        their side or in its middle, else the half of the table their seat is on."""
        if seat.edge not in ("front", "back"):
            self.add("central_row", obj)
            return
        mid = seat.table.length / 2
        off = abs(seat.offset - mid)
        if (alone_on_side and off < seat.table.length / 4) or off < seat.table.length / 12:
            self.add("central_column", obj)
        elif seat.offset < mid:
            self.add("left_half", obj)
        else:
            self.add("right_half", obj)

    def row_on(self, items: list[str], base: str, widths: dict[str, float],
               gap: float = ROW_GAP, centred: bool = False) -> None:
        """``items`` on ``base`` and, where they fit in one row with ``gap`` between
        neighbours and to its rims, side by side and level, left to right in the order given
        (every example with two things on a tray: the keys then the remote, the moisturiser
        then the serum). Things too wide together for one row are only on it. ``centred``:
        the row's ends mirrored about the base's centre, for a family whose examples centre
        what stands on a tray (the coffee table's examples do not)."""
        for item in items:
            self.add("on_top_of", item, base)
        room = widths[base] - gap * (len(items) + 1)
        if len(items) < 2 or sum(widths[i] for i in items) > room:
            return
        for a, b in pairwise(items):
            self.add("left_of", a, b)
            self.add("horizontally_aligned", a, b)
        if centred:
            self.add("vertical_line_symmetry", base, items[0], items[-1])

    def note(self, text: str) -> None:
        self.notes.append(text)

    def placed(self) -> set[str]:
        return {o for g in self.relations for o in g.objects}

    def build(self, planner: str = "offline") -> Plan:
        return Plan(family=self.family, planner=planner, instruction=self.instruction,
                    relations=self.relations, fallback=self.fallback, notes=self.notes)
