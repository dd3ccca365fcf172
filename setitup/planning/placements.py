"""Explicit placements and unwanted objects: what the user said about particular objects
overrides the family's defaults.

"put A on/next to/left of/right of/in front of/behind B", "A in the middle", "in the corner",
"within reach", "out of the way", "on the left", "stack the As" become the library's relations
on the objects named, in the speaker's frame of view. The library has no "in front of"
relation: it is A vertically aligned with B and near the speaker's edge (B's own place at that
edge gives way); "behind" is the mirror image where nobody sits across the table, else only the
alignment.
An object placed explicitly loses the family's default relations that place it (those where it
is the placed argument, and alignments and symmetries it is part of), keeps those where others
are placed relative to it, and contradictions left between defaults and wishes are resolved in
favour of the wishes (``relax.resolve_contradictions``).
"""

from __future__ import annotations

from itertools import pairwise

from setitup.functionality import Seat
from setitup.models import GroundRelation

#: Relations whose first argument is the object they place (the second is the reference).
_REFERENCED = {"left_of", "right_of", "on_top_of", "centered"}
_OPPOSITE = {"front": "back", "back": "front", "left": "right", "right": "left"}


def _rel(name: str, *objs: str) -> GroundRelation:
    return GroundRelation(relation=name, objects=list(objs))


def _beside(a: str, b: str, side: str, seat: Seat) -> GroundRelation:
    camera = side if seat.edge != "back" else _OPPOSITE[side]
    return _rel(f"{camera}_of", a, b)


def _column(obj: str, seat: Seat) -> GroundRelation:
    if seat.edge in ("left", "right"):
        return _rel("central_row", obj)
    third = seat.table.length / 3
    if seat.offset < third:
        return _rel("left_half", obj)
    if seat.offset > 2 * third:
        return _rel("right_half", obj)
    return _rel("central_column", obj)


def _pairs(a: list[str], b: list[str]) -> list[tuple[str, str]]:
    if len(a) == len(b):
        return list(zip(a, b, strict=True))
    if len(b) == 1:
        return [(x, b[0]) for x in a]
    return [(a[0], b[0])] if a and b else []


def away_edge(seats: list[Seat]) -> str:
    """An edge nobody sits at: the back if free, else a short end."""
    taken = {s.edge for s in seats}
    return next(e for e in ("back", "right", "left", "front") if e not in taken) \
        if len(taken) < 4 else "right"


def relations_for(item: dict, seat: Seat, seats: list[Seat], dominant: str
                  ) -> list[GroundRelation]:
    """The relations one parsed placement becomes (``item`` from ``understanding``)."""
    kind, a, b = item["kind"], list(item["a"]), list(item["b"])
    out: list[GroundRelation] = []
    across = any(s.edge == _OPPOSITE[seat.edge] for s in seats)
    for x, y in _pairs(a, b) if b else []:
        if x == y:
            continue
        if kind == "on":
            out.append(_rel("on_top_of", x, y))
        elif kind in ("left", "right"):
            out.append(_beside(x, y, kind, seat))
        elif kind == "next":
            out += [_beside(x, y, dominant, seat), _rel("horizontally_aligned", x, y)]
        elif kind == "front":
            out += [_rel("vertically_aligned", x, y), _rel(f"near_{seat.edge}_edge", x)]
        elif kind == "behind":
            out.append(_rel("vertically_aligned", x, y))
            if not across:
                out.append(_rel(f"near_{_OPPOSITE[seat.edge]}_edge", x))
    if kind == "centre":
        out += [_rel("centered_table", x) for x in a]
    elif kind == "corner":
        fb, lr = item.get("corner") or (None, None)
        front_back = {"far": "back", "near": "front"}.get(fb or "", fb) or "back"
        side = lr or "right"
        out += [r for x in a for r in (_rel(f"near_{front_back}_edge", x),
                                       _rel(f"near_{side}_edge", x))]
    elif kind == "reach":
        out += [r for x in a for r in (_rel(f"near_{seat.edge}_edge", x), _column(x, seat))]
    elif kind == "away":
        edge = away_edge(seats)
        side = "right_half" if edge in ("back", "front") else "central_row"
        out += [r for x in a for r in (_rel(f"near_{edge}_edge", x), _rel(side, x))]
    elif kind == "half":  # "on the left", "at the back": the speaker's side of the table
        side = item.get("half") or "left"
        if seat.edge == "back":
            side = _OPPOSITE[side]
        out += [_rel(f"{side}_half", x) for x in a]
    elif kind == "stack":
        out += [_rel("on_top_of", upper, lower) for lower, upper in pairwise(a)]
    return out


def placed_objects(item: dict) -> list[str]:
    """The objects a placement moves (for a stack, all but the bottom one)."""
    return list(item["a"][1:]) if item["kind"] == "stack" else list(item["a"])


def override(defaults: list[GroundRelation], moved: set[str]) -> list[GroundRelation]:
    """The family's relations without those that place a ``moved`` object: every relation
    naming it, except those where it is only the reference others are placed against."""
    out = []
    for g in defaults:
        reference_only = (g.relation in _REFERENCED and len(g.objects) == 2
                          and g.objects[0] not in moved)
        if not set(g.objects) & moved or reference_only:
            out.append(g)
    return out


def without(defaults: list[GroundRelation], gone: set[str]) -> list[GroundRelation]:
    return [g for g in defaults if not set(g.objects) & gone]
