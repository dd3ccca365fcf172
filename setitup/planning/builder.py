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

    def row_on(self, items: list[str], base: str, sizes: dict[str, tuple[float, float]],
               gap: float = ROW_GAP, centred: bool = False) -> list[list[str]]:
        """``items`` on ``base``, side by side and level, left to right in the order given
        (every example with two things on a tray: the keys then the remote, the moisturiser
        then the serum), with ``gap`` between neighbours and to the rims. Too wide for one
        row, the widest go to a second row (the dev layout's glasses behind keys and remote);
        too big for two, they are only on it. ``centred``: each row mirrored about the base's
        centre (a lone thing in line with it), for families whose layouts centre what stands
        on a tray. ``sizes``: (extent along x, along y) by name. Returns the rows, the
        widest things' last ([] when the things are only on the base); which row stands in
        front is the caller's to say."""
        for item in items:
            self.add("on_top_of", item, base)
        if len(items) < 2:
            return [items] if items else []
        rows = _rows(items, sizes, sizes[base], gap)
        for row in rows:
            for a, b in pairwise(row):
                self.add("left_of", a, b)
                self.add("horizontally_aligned", a, b)
            if centred and len(row) > 1:
                self.add("vertical_line_symmetry", base, row[0], row[-1])
            elif centred and len(rows) > 1:
                self.add("vertically_aligned", row[0], base)
        return rows

    def note(self, text: str) -> None:
        self.notes.append(text)

    def placed(self) -> set[str]:
        return {o for g in self.relations for o in g.objects}

    def build(self, planner: str = "offline") -> Plan:
        return Plan(family=self.family, planner=planner, instruction=self.instruction,
                    relations=self.relations, fallback=self.fallback, notes=self.notes)


def _rows(items: list[str], sizes: dict[str, tuple[float, float]], base: tuple[float, float],
          gap: float) -> list[list[str]]:
    """One row if it fits on ``base``, else the widest things moved to a second row until
    the first fits; [] when two rows do not fit either."""
    def fits(row: list[str]) -> bool:
        return sum(sizes[i][0] for i in row) + gap * (len(row) + 1) <= base[0]

    if fits(items):
        return [items]
    back: list[str] = []
    for widest in sorted(items, key=lambda i: -sizes[i][0]):
        back.append(widest)
        front = [i for i in items if i not in back]
        if not front:
            return []
        if fits(front):
            back = [i for i in items if i in back]
            depth = max(sizes[i][1] for i in front) + max(sizes[i][1] for i in back)
            return [front, back] if fits(back) and depth + 3 * gap <= base[1] else []
    return []

