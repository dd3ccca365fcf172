"""Explicit placements and unwanted objects: what the user said about particular objects
overrides the family's defaults.

"put A on/next to/left of/right of/in front of/behind B", "A in the middle", "in the corner",
"within reach", "out of the way", "on the left", "stack the As" become the library's relations
on the objects named, in the speaker's frame of view. The library has no "in front of"
relation in the speaker's frame: it is the camera-frame ``in_front_of``, ``behind``, ``left_of``
or ``right_of`` that points at the speaker's edge, and "behind" the one pointing away.
An object placed explicitly loses the family's default relations that place it (those where it
is the placed argument, and alignments and symmetries it is part of), keeps those where others
are placed relative to it, and contradictions left between defaults and wishes are resolved in
favour of the wishes (``relax.resolve_contradictions``).
"""

from __future__ import annotations

import re
from dataclasses import replace
from itertools import pairwise

import numpy as np

from setitup.functionality import Seat
from setitup.models import GroundRelation
from setitup.planning.grammar import Wish

#: Relations whose first argument is the object they place (the second is the reference).
_REFERENCED = {"left_of", "right_of", "on_top_of", "centered"}
_OPPOSITE = {"front": "back", "back": "front", "left": "right", "right": "left"}


def _rel(name: str, *objs: str) -> GroundRelation:
    return GroundRelation(relation=name, objects=list(objs))


def _beside(a: str, b: str, side: str, seat: Seat) -> GroundRelation:
    camera = side if seat.edge != "back" else _OPPOSITE[side]
    return _rel(f"{camera}_of", a, b)


def _toward(a: str, b: str, seat: Seat, nearer: bool) -> GroundRelation:
    """A immediately in front of B (``nearer`` the person at ``seat``) or behind it, as the
    library's camera-frame relation: the camera sits at the front edge."""
    toward = {"front": "in_front_of", "back": "behind", "left": "left_of", "right": "right_of"}
    away = {"front": "behind", "back": "in_front_of", "left": "right_of", "right": "left_of"}
    return _rel((toward if nearer else away)[seat.edge], a, b)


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


def _midpoint(a: Seat, b: Seat) -> Seat:
    """A seat halfway between two (the place 'between us' points at)."""
    if a.edge == b.edge:
        return Seat(a.edge, (a.offset + b.offset) / 2, a.table, a.handedness, "between")
    return Seat("front", a.table.length / 2, a.table, a.handedness, "between")


def _at_seat(x: str, place: Seat) -> list[GroundRelation]:
    """In front of a person, within their reach: their edge, their part of the table."""
    return [_rel(f"near_{place.edge}_edge", x), _column(x, place)]


def _sides(lr: str, seat: Seat) -> str:
    """The table's side a person at ``seat`` calls ``lr`` (camera frame: x to the right)."""
    return _OPPOSITE[lr] if seat.edge == "back" else lr


#: Kinds relative to another object (or a person's place, through the dish there).
_TO_OBJECT = ("on", "not_on", "away", "left", "right", "next", "front", "behind", "clock",
              "nearest", "flank", "one_side")


def relations_for(wish: Wish, seat: Seat, seats: list[Seat], dominant: str,
                  places: dict[str, list[tuple[Seat, str | None]]] | None = None
                  ) -> list[GroundRelation]:
    """The relations one wish becomes, in the speaker's frame (``seat``). ``places`` maps
    the person words of the wish ('speaker', 'other', 'child', 'all') to their seats and the
    object at each place (their dish), where the family has one."""
    kind, a, b = wish.kind, list(wish.objects), list(wish.targets)
    if wish.detail.get("converse_of"):  # said again from the other side: its check only
        return []
    people = [p for who in wish.people for p in (places or {}).get(who, [])]
    anchors = [obj for _s, obj in people if obj is not None and obj not in a]
    if kind in _TO_OBJECT:
        if not b and anchors and kind not in ("next", "front", "nearest"):
            b = anchors[:1]
        if b:
            # one apiece against each person's own dish ('each glass behind its own plate'):
            # each pair as that dish's person sees it
            seat_of = {obj: s for lst in (places or {}).values() for s, obj in lst
                       if obj is not None} if len(a) == len(b) > 1 else {}
            return _to_objects(kind, a, b, seat, dominant, wish.detail.get("side"),
                               wish.detail.get("hour"), wish.detail.get("level") != "no",
                               seat_of)
        if people and kind == "front" and wish.detail.get("lined"):  # 'lined up with my
            return [_column(x, people[0][0]) for x in a]  # chair': on their line only
        if people and kind in ("next", "front", "nearest"):
            return [r for x in a for r in _at_seat(x, people[0][0])]
        if people and kind == "away":
            return _aside(a, [s for s, _o in people])
        return []
    if kind == "sequence" and wish.detail.get("axis") == "out" and b:
        # 'spoon closest, then fork, knife on the outside': a row going out from the plate
        return _to_objects(dominant, a, b[:1], seat, dominant)
    if kind == "between":
        ends = (b + anchors)[:2]
        if len(ends) == 2:
            return [_rel("between", x, *ends) for x in a if x not in ends]
        if len(people) >= 2:
            return [r for x in a for r in _at_seat(x, _midpoint(people[0][0], people[1][0]))]
        return []
    if kind == "reach" or (kind == "distance" and wish.detail.get("person")
                           and wish.detail.get("at_least") is None):
        # 'within reach', 'within about 50cm of me': at that person's seat
        return [r for x in a for r in _at_seat(x, people[0][0] if people else seat)]
    if kind == "their_side":  # beside the dish at that person's place, as they see it
        if not people or people[0][1] is None:
            return []
        theirs, dish = people[0]
        return [_beside(x, dish, wish.detail.get("lr", "right"), theirs) for x in a
                if x != dish]
    if kind == "end_of":  # 'keys at one end of the tray': on it (a holder) or beside it, the
        # end itself judged and pulled (``wish_terms.EndOfTerm``)
        if not b:
            return []
        if re.search(_HOLDS, b[0]) or re.search(r"\b(?:on|onto) (?:one|the|either|each|its|"
                                                r"that)\b", wish.text):  # 'on one end of it'
            return [_rel("on_top_of", x, b[0]) for x in a if x != b[0]]
        side = wish.detail.get("side")
        return [_beside(x, b[0], side if side in ("left", "right") else "right", seat)
                for x in a if x != b[0]]
    if kind in ("stay", "instead"):  # 'the rest stays where it is', 'the lamp goes where the
        # mug is now': the family's place (of the other), judged and pulled from where the
        return []  # family's own relations put it (``arrangement``)
    if kind == "edge" and people:  # 'her edge of the table': seen from her seat
        return _regions(wish, a, people[0][0], seats)
    return _regions(wish, a, seat, seats)


def _to_objects(kind: str, a: list[str], b: list[str], seat: Seat, dominant: str,
                side: str | None = None, hour: int | None = None, level: bool = True,
                seat_of: dict[str, Seat] | None = None) -> list[GroundRelation]:
    out: list[GroundRelation] = []
    if kind == "one_side":  # either side will do: the speaker's hand's, unless one is said
        kind = side if side in ("left", "right") else dominant
        if len(a) == 1:
            return [_beside(a[0], b[0], kind, seat)]
    if kind == "flank":  # one on each side, level with it: the first said on the left
        if len(a) < 2 or not b:
            return []
        return [r for x, side in ((a[0], "left"), (a[1], "right"))
                for r in (_beside(x, b[0], side, seat), _rel("horizontally_aligned", x, b[0]))]
    if kind in ("left", "right") and len(a) > 1 and len(b) == 1:
        # several beside one thing stand in a row going outward from it ('the perfumes on
        # the left of the mirror'): each right beside it could not be
        chain = [b[0], *a]
        return [_beside(outer, inner, kind, seat) for inner, outer in pairwise(chain)]
    pairs = [(x, y) for x in a for y in b] if kind in ("away", "not_on") else _pairs(a, b)
    if kind in ("front", "behind") and len(a) == 1 and len(b) == 2:
        # 'behind the small one and the medium one': behind each of the two, between them
        # across (not in line with either)
        return [_toward(a[0], y, seat, nearer=kind == "front") for y in b]
    speaker = seat
    for x, y in pairs:
        if x == y:
            continue
        seat = (seat_of or {}).get(y, speaker)
        if kind == "on":
            out.append(_rel("on_top_of", x, y))
        elif kind == "not_on":
            out.append(_rel("not_on_top_of", x, y))
        elif kind == "away":
            out.append(_rel("away_from", x, y))
        elif kind in ("left", "right"):
            out.append(_beside(x, y, kind, seat))
        elif kind in ("next", "nearest"):  # the nearest: right beside it (level, unless a
            # comparison in depth says otherwise: 'by the vase, nearer to me than it')
            out += [_beside(x, y, side or dominant, seat)] + (
                [_rel("horizontally_aligned", x, y)] if level else [])
        elif kind in ("front", "behind"):
            out.append(_toward(x, y, seat, nearer=kind == "front"))
            # several before one thing stand side by side there ('the skincare in front of
            # the mirror'), the middle one of an odd number on its column: each is right
            # before it, so a column of them could not be
            several = len(a) > 1 and len(b) == 1  # (an even number has no middle one)
            if seat.edge in ("front", "back") and (not several or (
                    len(a) % 2 == 1 and x == a[len(a) // 2])):
                out.append(_rel("vertically_aligned", x, y))
        elif kind == "clock":  # the hour's stronger component: beside it, or before or behind
            angle = np.radians(30.0 * (hour or 0))
            lateral, ahead = np.sin(angle), np.cos(angle)
            if abs(lateral) >= abs(ahead):
                out.append(_beside(x, y, "right" if lateral > 0 else "left", seat))
            else:
                out.append(_toward(x, y, seat, nearer=ahead < 0))
    if kind in ("front", "behind") and len(a) > 1 and len(b) == 1:
        out += [_rel("horizontally_aligned", x, z) for x, z in pairwise(a)]
    return out


def _regions(wish: Wish, a: list[str], seat: Seat, seats: list[Seat]) -> list[GroundRelation]:
    """Wishes on the objects alone: a region of the table, a row, a stack, clearances."""
    kind = wish.kind
    if kind == "centre" and wish.detail.get("only"):  # 'in the middle at the back'
        lines = ("central_column",) if wish.detail["only"] == "across" else ("central_row",)
        if seat.edge in ("left", "right"):
            lines = {"central_column": ("central_row",), "central_row": ("central_column",)}[
                lines[0]]
        return [_rel(line, x) for x in a for line in lines]
    if kind == "centre":  # one object at the centre; a group in the middle region round it
        return [_rel("centered_table", a[0])] + [r for x in a[1:] for r in (
            _rel("central_column", x), _rel("central_row", x))] if a else []
    if kind == "centreline":
        return [_rel("on_vertical_centreline", x) for x in a]
    if kind == "corner":
        fb, lr = wish.detail.get("fb"), wish.detail.get("lr")
        front_back = {"far": "back", "near": "front", "top": "back",
                      "bottom": "front"}.get(fb or "", fb) or "back"
        side = _sides(lr, seat) if lr else "right"
        return [r for x in a for r in (_rel(f"near_{front_back}_edge", x),
                                       _rel(f"near_{side}_edge", x))]
    if kind == "end" and wish.detail.get("whole"):  # a setting sent whole: in that half,
        # its own ties keep its shape, the wish's check and term take it to the end
        ends = _ends(wish, seat, seats, 1)
        return [_rel(f"{ends[0]}_half", x) for x in a]
    if kind == "end":
        ends = _ends(wish, seat, seats, len(a))
        row = [] if wish.detail.get("depth") == "free" else ["central_row"]
        return [r for i, x in enumerate(a) for r in (
            _rel(f"near_{ends[i % len(ends)]}_edge", x), *(_rel(line, x) for line in row))]
    if kind == "aside":
        return _aside(a, seats)
    if kind == "across" and len(a) >= 2:  # 'directly across the table from one another'
        line = "vertically_aligned" if seat.edge in ("front", "back") else "horizontally_aligned"
        return [_rel(f"{seat.edge}_half", a[0]), _rel(f"{_OPPOSITE[seat.edge]}_half", a[1]),
                _rel(line, a[0], a[1])]
    if kind == "extreme":  # 'the furthest back of anything': by that edge (the rest judged)
        side = wish.detail.get("side") or "right"
        side = _sides(side, seat) if side in ("left", "right") else (
            _OPPOSITE[side] if seat.edge == "back" else side)
        return [r for x in a for r in (_rel(f"{side}_half", x), _rel(f"near_{side}_edge", x))]
    if kind in ("half", "half_other"):  # "on the left", "at the back": the speaker's side
        side = {"rear": "back"}.get(wish.detail.get("half") or "left",
                                    wish.detail.get("half") or "left")
        if kind == "half_other":
            side = _OPPOSITE[side]
        if seat.edge == "back":
            side = _OPPOSITE[side]
        if wish.detail.get("far") and kind == "half":  # 'the far right': by that edge
            middle = [_column(x, replace(seat, offset=seat.table.length / 2)) for x in a
                      ] if wish.detail.get("centred") else []  # 'front and centre'
            return [r for x in a for r in (_rel(f"{side}_half", x),
                                           _rel(f"near_{side}_edge", x))] + middle
        return [_rel(f"{side}_half", x) for x in a]
    if kind == "sequence" and wish.detail.get("axis") == "out":  # going out from a thing
        return []  # (its relations are ``_to_objects``', see ``relations_for``)
    if kind == "sequence":  # in the order said, left to right (or front to back)
        order = a[::-1] if wish.detail.get("reverse") else a
        if wish.detail.get("axis") == "depth":
            return [r for x, y in pairwise(order) for r in (
                _toward(x, y, seat, nearer=True), _rel(
                    "vertically_aligned" if seat.edge in ("front", "back")
                    else "horizontally_aligned", x, y))]
        return _row(order, "together", seat)
    if kind == "clear_region" and wish.detail.get("region") in ("end", "corner", "patch", "line"):
        return []  # an end or a corner kept clear: judged and pulled (``wish_terms``) only
    if kind == "clear_region":  # 'don't put anything there': everything in the other half
        side = wish.detail.get("half") or wish.detail.get("side") or wish.detail.get(
            "lr") or wish.detail.get("fside")
        side = {"far": "back", "near": "front", "rear": "back"}.get(side or "", side)
        if side not in _OPPOSITE:
            return []
        other = _OPPOSITE[_sides(side, seat) if side in ("left", "right") else (
            _OPPOSITE[side] if seat.edge == "back" else side)]
        return [_rel(f"{other}_half", x) for x in a]
    if kind == "distance":  # the nearest qualitative relation; the number is checked
        return _distance(wish, a, list(wish.targets), seat)
    if kind == "midway":  # 'halfway between front and back': the middle of that way (the
        # measure judged and pulled), by the edge named along it
        depth = wish.detail.get("axis") == "depth"
        row = "central_row" if depth == (seat.edge in ("front", "back")) else "central_column"
        at, start = float(wish.detail.get("at", 0.5)), wish.detail.get("from", "front")
        if at != 0.5:  # 'a third of the way back from the front': that end's half
            side = start if at < 0.5 else _OPPOSITE[start]
            side = _sides(side, seat) if side in ("left", "right") else (
                _OPPOSITE[side] if seat.edge == "back" else side)
            row = f"{side}_half"
        out = [_rel(row, x) for x in a]
        edge = wish.detail.get("edge")
        if edge:
            edge = {"near": seat.edge, "far": _OPPOSITE[seat.edge]}.get(edge, edge)
            edge = _sides(edge, seat) if edge in ("left", "right") else (
                _OPPOSITE[edge] if seat.edge == "back" else edge)
            out += [_rel(f"near_{edge}_edge", x) for x in a]
        return out
    if kind == "fraction":  # 'the back quarter', 'the left third': by that edge
        side = {"far": "back", "near": "front", "rear": "back", "top": "back",
                "bottom": "front"}.get(wish.detail.get("fside", ""), wish.detail.get("fside"))
        if side is None:
            return [_rel("central_column", x) for x in a]
        if side in ("left", "right"):
            side = _sides(side, seat)
        elif seat.edge == "back":
            side = _OPPOSITE[side]
        half = side if side in ("left", "right", "front", "back") else "back"
        return [r for x in a for r in (_rel(f"{half}_half", x), _rel(f"near_{side}_edge", x))]
    if kind == "edge":
        edge = wish.detail.get("edge")
        edge = {"near": seat.edge, "far": _OPPOSITE[seat.edge], None: seat.edge}.get(edge, edge)
        if edge in ("left", "right"):
            edge = _sides(edge, seat)
        return [_rel(f"near_{edge}_edge", x) for x in a]
    if kind == "stack":
        return [_rel("on_top_of", upper, lower) for lower, upper in pairwise(a)]
    if kind == "piles":  # 'two piles of two': each a stack, side by side (``pile_split``)
        piles = pile_split(a, int(wish.detail.get("count", 2)))
        return [r for pile in piles for lower, upper in pairwise(pile)
                for r in [_rel("on_top_of", upper, lower)]] + _row([p[0] for p in piles],
                                                                  "together", seat)
    if kind == "relation":  # asked by name: itself (the request model's ``relations``)
        return [_rel(wish.detail["relation"], *a)]
    if kind == "row" and wish.detail.get("lvl"):  # 'level with each other': the same depth,
        # in no order said
        return [_rel("horizontally_aligned", x, y) for x, y in pairwise(a)]
    if kind in ("sorted", "sorted_descending", "row", "together") and len(a) >= 2:
        return _row(a, kind, seat)
    if kind == "apart":
        return [_rel("away_from", x, y) for i, x in enumerate(a) for y in a[i + 1:]]
    if kind == "clear_centre":
        return [_rel("clear_of_centre", x) for x in a]
    if kind == "clear_edges":
        return [_rel("clear_of_edges", x) for x in a]
    if kind == "sets":  # each set together, the sets apart (those the family left untied)
        sets = wish.detail.get("untied", [])
        out = [r for st in sets for x in st[1:] for r in (
            _beside(x, st[0], "right" if seat.handedness == "right" else "left", seat),
            _rel("horizontally_aligned", x, st[0]))]
        return out + [_rel("away_from", p[0], q[0]) for i, p in enumerate(sets)
                      for q in sets[i + 1:]]
    return []


def pile_split(objects: list[str], count: int) -> list[list[str]]:
    """``objects`` in ``count`` piles as even as they go, in the order given."""
    size, extra = divmod(len(objects), max(1, count))
    out, at = [], 0
    for i in range(max(1, count)):
        n = size + (1 if i < extra else 0)
        out.append(objects[at:at + n])
        at += n
    return [p for p in out if p]


#: A distance kept between things (table units, half the paper table's length) past which
#: the family's places of them give way: 'at least three feet apart' cannot keep candles on
#: the table's middle row.
_FAR_APART = 1.5

#: Things others stand on: what is put at an end of one stands on it.
_HOLDS = r"tray|plate|bowl|basket|board|mat|coaster|napkin|placemat|pad"


#: Room from an edge (table units, about 19 cm) below which no half of the table is asked:
#: the wish's check and term keep it.
_SMALL_ROOM = 0.6
#: The farthest from an edge (table units, about 11 cm) 'near that edge' is asked for.
_NEAR_EDGE = 0.35
#: The widest gap (table units, about 6 cm) 'beside' is asked for: a gap said wider than
#: this ('leave a gap of about 15 cm between them') is judged and pulled, not asked beside.
BESIDE_GAP = 0.2


def _distance(wish: Wish, a: list[str], b: list[str], seat: Seat) -> list[GroundRelation]:
    """A measured distance as the library's nearest relation: near an edge or in the other
    half (from an edge), next to or away from another object, apart from one another."""
    most, least = wish.detail.get("at_most"), wish.detail.get("at_least")
    edge = wish.detail.get("edge")
    if edge:
        edge = {"near": seat.edge, "far": _OPPOSITE[seat.edge]}.get(edge, edge)
        if edge in ("left", "right"):
            edge = _sides(edge, seat)
        if least is not None and most is None:  # (a hand's width in from the back edge is no
            # move to the front half: the wish's check and term keep that room)
            return [_rel(f"{_OPPOSITE[edge]}_half", x) for x in a] if least >= _SMALL_ROOM else []
        bound = most if most is not None else 1.5 * float(wish.detail.get("about") or 0.0)
        if bound > _NEAR_EDGE:  # 'about 4 inches from the back edge': that half, the rest
            return [_rel(f"{edge}_half", x) for x in a]  # judged and pulled
        return [_rel(f"near_{edge}_edge", x) for x in a]
    if wish.detail.get("apart") and most is not None and least is None and len(a) >= 2:
        return _row(a, "together", seat)  # 'no more than 10 cm apart', 'nearly touching'
    if wish.detail.get("apart"):
        return [_rel("away_from", x, y) for i, x in enumerate(a) for y in a[i + 1:]]
    pairs = [(x, y) for x in a for y in b if x != y]
    if wish.detail.get("sides_said"):  # 'one on its left, one on its right, no more than a
        return []  # hand from it': the sides are the wishes apiece; the measure is judged
    if least is not None and most is None:
        return [_rel("away_from", x, y) for x, y in pairs]
    if most is None and 0.5 * float(wish.detail.get("about") or 0.0) > BESIDE_GAP:
        # 'a gap of about 15 cm between the spoon and the glass': wider than beside, in line
        return [_rel("horizontally_aligned", x, y) for x, y in pairs]
    return [r for x, y in pairs for r in (_beside(x, y, "right", seat),
                                           _rel("horizontally_aligned", x, y))]


def _ends(wish: Wish, seat: Seat, seats: list[Seat], n: int) -> list[str]:
    """The short ends ('left'/'right' edges) 'at one end', 'at the far end', 'at either end'
    name, in the speaker's frame."""
    side = wish.detail.get("side")
    mid = seat.table.length / 2
    if side in ("left", "right"):
        return [_sides(side, seat)]
    if side == "far":
        return ["right" if seat.offset <= mid else "left"]
    if side == "near":
        return ["left" if seat.offset <= mid else "right"]
    if n > 1 and re.search(r"\b(?:either|each|both|opposite)\b", wish.text):
        return ["left", "right"]
    edge = away_edge(seats)
    return [edge if edge in ("left", "right") else "right"]


#: Places out of the way, each as its regions and the point it stands for (fractions of the
#: table's length and depth): edge middles first, then the corners.
_ASIDE_PLACES = (
    (("near_back_edge", "right_half"), (0.75, 0.92)),
    (("near_right_edge", "central_row"), (0.95, 0.5)),
    (("near_left_edge", "central_row"), (0.05, 0.5)),
    (("near_front_edge", "right_half"), (0.75, 0.08)),
    (("near_back_edge", "near_right_edge"), (0.93, 0.92)),
    (("near_back_edge", "near_left_edge"), (0.07, 0.92)),
    (("near_front_edge", "near_right_edge"), (0.93, 0.08)),
    (("near_front_edge", "near_left_edge"), (0.07, 0.08)),
)


def _out_of_way(xy: np.ndarray, seats: list[Seat]) -> float:
    """How far ``xy`` is out of everyone's way, 1 at the edge of the way (``wishes``'
    'aside': beside a person by a fifth of the table's length, or ahead of them by nearly
    half its depth)."""
    t = seats[0].table
    return min(max(abs(lat) / (0.2 * t.length), fwd / (0.45 * t.depth))
               for lat, fwd in (s.local(xy) for s in seats))


def _aside(objs: list[str], seats: list[Seat]) -> list[GroundRelation]:
    """Out of everyone's way: the first of ``_ASIDE_PLACES`` clear of every seat by a
    margin (else the clearest), at an edge nobody sits at where it is clear. Many objects
    share the two clearest places."""
    if not seats:
        return []
    t = seats[0].table
    free = away_edge(seats)
    scored = [(min(_out_of_way(np.array([fx * t.length, fy * t.depth]), seats), 1.5),
               f"near_{free}_edge" in regions, -i, regions)
              for i, (regions, (fx, fy)) in enumerate(_ASIDE_PLACES)]
    scored.sort(reverse=True)
    places = [scored[0][3]]
    if len(objs) > 2 and scored[1][0] >= 1.2:
        places.append(scored[1][3])
    return [_rel(r, x) for i, x in enumerate(objs) for r in places[i % len(places)]]


def _row(objs: list[str], kind: str, seat: Seat) -> list[GroundRelation]:
    """A row in the speaker's left-to-right order (a sorted one already in size order)."""
    if kind in ("sorted", "sorted_descending") and len(objs) >= 3:
        name = kind if seat.edge != "back" else (
            "sorted_descending" if kind == "sorted" else "sorted")
        return [_rel(name, *objs)]
    order = objs if seat.edge != "back" else objs[::-1]
    if kind == "row" and len(order) >= 3:
        return [_rel("aligned_in_horizontal_line", *order)]
    return ([_rel("horizontally_aligned", x, y) for x, y in pairwise(order)]
            + [_rel("left_of", x, y) for x, y in pairwise(order)])


#: Wishes that only rule places out, turn a thing where it stands, or order a group among
#: itself: the family's placement
#: of each object stays (a default they contradict gives way in
#: ``relax.resolve_contradictions``; for a row, the defaults relating its objects to others
#: are replaced, see ``among``).
_KEEPS_DEFAULTS = {"not_on", "away", "apart", "clear_centre", "clear_edges", "swap", "shift",
                   "beyond", "turned", "stay"}
ARRANGES_GROUP = {"sorted", "sorted_descending", "row", "together", "sequence", "piles"}
_KEEPS_DEFAULTS |= ARRANGES_GROUP


#: Relations through a user's row that its order cannot contradict: every such row runs left
#: to right (``_row``), so bases level with the family's neighbours (the perfumes' with the
#: mirror's, in a back row) hold whatever order the user asks for.
ORDER_FREE = {"horizontally_aligned"}


def among(defaults: list[GroundRelation], groups: list[set[str]]) -> list[GroundRelation]:
    """The defaults without those relating an object of one ``groups`` entry to other
    objects (a row the user orders, or keeps together, replaces the family's rows through
    it: which one stands next to what is the user's order now); the regions the family
    gives each object stay, and so do the alignments (``ORDER_FREE``)."""
    return [g for g in defaults if len(g.objects) < 2 or g.relation in ORDER_FREE
            or not any(set(g.objects) & grp for grp in groups)]


#: The family's bands across the table's depth, by the edge each holds an object to (None:
#: the middle).
_DEPTH_BANDS = {"near_front_edge": "front", "front_half": "front", "near_back_edge": "back",
                "back_half": "back", "central_row": None, "on_horizontal_centreline": None}


def along_depth(defaults: list[GroundRelation], wishes: list[Wish], seat: Seat
                ) -> list[GroundRelation]:
    """The defaults without the depth bands a front-to-back order cannot keep ('from the
    smallest at the front to the biggest at the back', of perfumes the family keeps by the
    back edge): only the object at the order's end by that edge keeps its band."""
    out = list(defaults)
    near = "back" if seat.edge == "back" else "front"  # the speaker's edge
    for wish in wishes:
        if wish.kind != "sequence" or wish.detail.get("axis") != "depth" or len(
                wish.objects) < 2:
            continue
        order = wish.objects[::-1] if wish.detail.get("reverse") else list(wish.objects)
        ends = {near: order[0], _OPPOSITE[near]: order[-1]}
        out = [g for g in out if g.relation not in _DEPTH_BANDS or len(g.objects) != 1
               or g.objects[0] not in order
               or ends.get(_DEPTH_BANDS[g.relation]) == g.objects[0]]
    return out


#: Relations that put a thing to one side of the table (camera frame), by that side.
_SIDE_OF = {"left_half": "left", "near_left_edge": "left", "right_half": "right",
            "near_right_edge": "right"}


def side_of(name: str, relations: list[GroundRelation], depth: int = 4) -> str | None:
    """The side of the table (camera frame: 'left' / 'right') the family's relations put
    ``name`` on: its own side region, else the side of what it stands beside (the mouse
    right of the keyboard on the centre column: right); None where they say no side."""
    for g in relations:
        if len(g.objects) == 1 and g.objects[0] == name and g.relation in _SIDE_OF:
            return _SIDE_OF[g.relation]
    for g in relations:
        if g.relation in ("left_of", "right_of") and g.objects[0] == name:
            side = side_of(g.objects[1], relations, depth - 1) if depth else None
            return side or ("left" if g.relation == "left_of" else "right")
    return None


def end_away_from(name: str, relations: list[GroundRelation], seat: Seat) -> str | None:
    """The end ('left' / 'right', as the speaker at ``seat`` says it) away from the side
    of the table the family's relations put ``name`` on; None where they say no side."""
    side = side_of(name, relations)
    return None if side is None else _OPPOSITE[_sides(side, seat)]


def ends_beside(relations: list[GroundRelation]) -> dict[tuple, GroundRelation]:
    """An end's edge for a thing the same wishes put beside another on that end's side
    ('the palette at the left end, snug against the jewellery box on its right'): the thing
    between cannot leave it the edge, so it goes to that half instead. Keyed by the edge
    relation's key, the half that replaces it."""
    outward = {("right_of", 0): "left", ("left_of", 1): "left", ("left_of", 0): "right",
               ("right_of", 1): "right"}
    sides: dict[str, set[str]] = {}
    for g in relations:
        if g.relation in ("left_of", "right_of") and len(g.objects) == 2:
            for i in (0, 1):  # the side of objects[i] the other one stands on
                sides.setdefault(g.objects[i], set()).add(outward[(g.relation, i)])
    out = {}
    for g in relations:
        side = g.relation.removeprefix("near_").removesuffix("_edge")
        if g.relation.startswith("near_") and side in ("left", "right") and side in sides.get(
                g.objects[0], ()):
            out[g.key()] = _rel(f"{side}_half", g.objects[0])
    return out


def swap_pairs(objects: list[str]) -> list[tuple[str, str]]:
    """The pairs 'swap the knife and spoon' exchanges: of two kinds of thing, the ones of
    the same number (knife_1 with spoon_1: each diner's own); [] unless there are two kinds
    of as many things each."""
    kinds: dict[str, list[str]] = {}
    for name in objects:
        kinds.setdefault(re.sub(r"_\d+$", "", name), []).append(name)
    if len(kinds) != 2:
        return []
    a, b = (sorted(v, key=lambda n: (len(n), n)) for v in kinds.values())
    return list(zip(a, b, strict=True)) if len(a) == len(b) else []


def swapped(relations: list[GroundRelation], pairs: list[tuple[str, str]]
            ) -> list[GroundRelation]:
    """``relations`` with each pair's names exchanged: each thing takes the other's place
    in every relation the family gave it; what stands on one of them stays on it."""
    other = {x: y for a, b in pairs for x, y in ((a, b), (b, a))}

    def names(g: GroundRelation) -> list[str]:
        if g.relation == "on_top_of":  # what stands on a thing goes with it (the keys on
            return [other.get(g.objects[0], g.objects[0]), *g.objects[1:]]  # the tray)
        return [other.get(o, o) for o in g.objects]

    return [g.model_copy(update={"objects": names(g)}) for g in relations]


def placed_objects(wish: Wish) -> list[str]:
    """The objects a wish moves (for a stack, all but the bottom one; none for a wish on
    the whole table, which adds to what places them)."""
    if wish.kind == "stack":
        return list(wish.objects[1:])
    if wish.kind == "sets":
        return [x for st in wish.detail.get("untied", []) for x in st[1:]]
    if wish.detail.get("whole_table") or wish.kind in _KEEPS_DEFAULTS:
        return []
    if wish.kind == "distance" and wish.detail.get("at_least") is not None and not any(
            wish.detail.get(k) for k in ("at_most", "edge", "person", "about")) and float(
                wish.detail["at_least"]) < _FAR_APART:
        return []  # 'at least 10 cm between them', like 'away': the rest of its place stays
        # (kept this far apart, half the table's length, they leave the family's places)
    if wish.kind == "relation" and wish.detail.get("asked") == "inline":
        return list(wish.objects[:1])  # 'on the same line as them': the line is theirs
    return list(wish.objects)


def override(defaults: list[GroundRelation], moved: set[str],
             tied: list[set[str]] = (), wholes: list[set[str]] = (),
             left_edges: set[str] = frozenset()) -> list[GroundRelation]:
    """The family's relations without those that place a ``moved`` object: every relation
    naming it, except those where it is only the reference others are placed against, and
    not where the others are what a wish places it by (the cake put between the cups no
    longer has a cup beside it: ``tied`` are the objects of each wish's relations), and not
    where the other object stands on something that stays (it stays there with it); a pile
    a wish moves whole keeps its stacking, and a group a wish sends somewhere whole
    (``wholes``: a place setting down one end) keeps the family's ties among its things;
    what follows a moved thing leaves the edges ``left_edges`` it was asked away from."""
    # What stands on something that stays keeps standing there: it does not follow a moved
    # object it was only placed beside (the keys stay on the tray when the remote goes).
    held = {g.objects[0] for g in defaults if g.relation == "on_top_of"
            and len(g.objects) == 2 and not set(g.objects) & moved}
    out = []
    for g in defaults:
        names = set(g.objects)
        reference_only = (g.relation in _REFERENCED and len(g.objects) == 2
                          and g.objects[0] not in moved and g.objects[0] not in held
                          and not any(names <= t for t in tied))
        # a pile moved as one stays a pile (the magazines asked to the front, all of them)
        one_pile = g.relation == "on_top_of" and any(names <= t for t in tied)
        whole = len(names) >= 2 and any(names <= w for w in wholes)
        if not names & moved or one_pile or whole:
            out.append(g)
        elif reference_only:
            out.append(_retarget(g, defaults, moved))
        elif g.relation in ("left_of", "right_of") and len(g.objects) == 2 and \
                g.objects[0] not in moved | held and g.objects[1] in moved:
            # the glass right of the spoon, the spoon sent past the glass: the glass keeps
            # its place in the row, beside what the spoon stood beside
            again = _retarget(g, defaults, moved)
            if again.objects[1] not in moved:
                out.append(again)
    # What still follows a moved object goes where it goes: its own regions, which kept it
    # by the object's old place (the guest's napkin on the centre column when the guest's
    # plate is sent to the right), give way; its edge stays (a setting stays at its diner's).
    followers: set[str] = set()
    while True:  # and what follows a follower (the spoon beside the knife beside the plate)
        more = {g.objects[0] for g in out if g.relation in _REFERENCED and len(g.objects) == 2
                and g.objects[1] in moved | followers} - followers - moved
        if not more:
            break
        followers |= more
    away = _FOLLOWS_AWAY | {f"near_{e}_edge" for e in left_edges}  # (and the edges a moved
    # thing was asked away from: the serving plate sent to the middle takes its glass along)
    out = [g for g in out if not (set(g.objects) <= followers and g.relation in away)]
    return list({g.key(): g for g in out}.values())


#: The regions a follower of a moved object loses (its edges it keeps).
_FOLLOWS_AWAY = {"central_column", "central_row", "left_half", "right_half", "front_half",
                 "back_half", "on_vertical_centreline", "on_horizontal_centreline",
                 "centered_table", "vertical_symmetry_on_table", "horizontal_symmetry_on_table"}


def _retarget(g: GroundRelation, defaults: list[GroundRelation], moved: set[str]
              ) -> GroundRelation:
    """A default placing Y beside a moved X, where X itself stood on that same side of a Z
    that stays (the spoon right of the knife, the knife right of the plate), places Y beside
    Z instead: a row keeps its order without the thing taken out of it (the spoon stays right
    of the plate when the knife goes to the left). Otherwise Y follows X."""
    if g.relation not in ("left_of", "right_of"):
        return g
    placed, reference = g.objects
    seen = {reference}
    while reference in moved:
        before = next((d.objects[1] for d in defaults if d.relation == g.relation
                       and len(d.objects) == 2 and d.objects[0] == reference
                       and d.objects[1] != placed and d.objects[1] not in seen), None)
        if before is None:
            return g
        reference = before
        seen.add(reference)
    return GroundRelation(relation=g.relation, objects=[placed, reference])


def without(defaults: list[GroundRelation], gone: set[str]) -> list[GroundRelation]:
    return [g for g in defaults if not set(g.objects) & gone]
