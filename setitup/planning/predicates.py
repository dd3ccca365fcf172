"""What each reading asked, as predicates the layout is checked against (``setitup.wishes``).

The relations a wish compiles to are one thing; what the person said is another, and this
module writes down the second from the reading alone: the grammar's wish (its kind, objects,
targets, the people it names), the objects not wanted, where people sit, and whose hand is
which. The seats give the frame ("on the left" is the speaker's left); nothing here looks at
the relations.
"""

from __future__ import annotations

from setitup.family import Catalog
from setitup.functionality import Seat
from setitup.models import Scene
from setitup.planning.grammar import Wish
from setitup.planning.understanding import Understanding, dominant_left, said_hands
from setitup.wishes import PersonPlace, WishPredicate

_OPPOSITE = {"front": "back", "back": "front", "left": "right", "right": "left"}


def place(seat: Seat) -> PersonPlace:
    return PersonPlace(label=seat.label, point=tuple(float(v) for v in seat.point),
                       forward=tuple(float(v) for v in seat.forward),
                       handedness=seat.handedness)


def _table_edge(wish: Wish, seat: Seat) -> str:
    """The table edge 'by the (near / far / left) edge' names, seen from ``seat``."""
    edge = wish.detail.get("edge")
    if edge in (None, "near"):
        return seat.edge
    if edge == "far":
        return _OPPOSITE[seat.edge]
    if edge in ("left", "right"):
        turn = {"front": {"left": "left", "right": "right"},
                "back": {"left": "right", "right": "left"},
                "left": {"left": "back", "right": "front"},
                "right": {"left": "front", "right": "back"}}[seat.edge]
        return turn[edge]
    return {"front": seat.edge, "back": _OPPOSITE[seat.edge]}.get(edge, edge)


def of_wish(wish: Wish, seat: Seat, places: dict[str, list[tuple[Seat, str | None]]]
            ) -> WishPredicate | None:
    """The predicate of one grammar wish, in the speaker's frame (``seat``)."""
    kind, detail, negated = wish.kind, dict(wish.detail), False
    if kind == "relation":
        return of_relation(wish, seat)
    if kind == "shift" and detail.get("where_said"):
        return None  # 'pull it forward so it's within a foot of the front': the place judges
    if kind == "unsupported_negation":  # no relation says it; the predicate still can
        kind, negated = detail.get("asked", kind), True
    people = [s for who in wish.people for s, _obj in places.get(who, [])]
    anchors = [obj for who in wish.people for _s, obj in places.get(who, [])
               if obj is not None and obj not in wish.objects]
    targets = list(wish.targets)
    if kind in ("next", "front") and people and not targets:
        kind = "reach" if kind == "next" else "front_of_person"
    elif kind == "away" and people and not targets:
        kind = "aside"
    elif kind in ("on", "not_on", "left", "right", "behind") and not targets:
        targets = anchors[:1]
    frame = seat
    if kind == "half_other":  # 'away from the back', 'not on the left': the other half
        side = {"rear": "back"}.get(detail.get("half", ""), detail.get("half", "left"))
        kind, detail["half"] = "half", {"left": "right", "right": "left", "front": "back",
                                        "back": "front"}[side]
    if kind == "their_side":  # their left or right of the dish at their place
        if not people or not anchors:
            return None
        kind, frame, targets = detail.get("lr", "right"), people[0], anchors[:1]
        people = []
    if kind == "edge" or (kind == "midway" and detail.get("edge")):
        detail["table_edge"] = _table_edge(wish, people[0] if kind == "edge" and people
                                           else seat)  # 'her edge': from her seat
    if kind == "aside" and not people:
        people = [s for s, _o in places.get("all", [])] or [seat]
    if kind == "sets":
        detail = {"sets": wish.detail.get("sets", [])}
    detail = {k: v for k, v in detail.items() if isinstance(v, str | int | float | list)}
    return WishPredicate(text=wish.text, kind=kind, objects=list(wish.objects),
                         targets=targets, people=[place(s) for s in people],
                         frame=place(frame), negated=negated, detail=detail)


def of_wish_apiece(wish: Wish, seat: Seat, places: dict[str, list[tuple[Seat, str | None]]]
                   ) -> list[WishPredicate]:
    """``of_wish``, but one thing apiece against each person's own dish ('each glass behind
    its own plate') is judged pair by pair, each as that dish's person sees it (as
    ``placements`` lays it)."""
    seat_of = {obj: s for lst in places.values() for s, obj in lst if obj is not None}
    if wish.kind in ("front", "behind", "left", "right", "next") and len(wish.objects) == len(
            wish.targets) > 1 and all(t in seat_of for t in wish.targets):
        out = []
        for x, y in zip(wish.objects, wish.targets, strict=True):
            one = Wish(wish.kind, [x], wish.text, wish.span, targets=[y],
                       detail=dict(wish.detail), negated=wish.negated)
            p = of_wish(one, seat_of[y], places)
            out += [p] if p is not None else []
        return out
    p = of_wish(wish, seat, places)
    return [p] if p is not None else []


def of_relation(wish: Wish, seat: Seat | None) -> WishPredicate:
    """A relation asked by name holds by its own rule; its value, where it takes one, bounds
    the gap between the footprints (table units in ``at_least`` / ``at_most``)."""
    from setitup.registry import get_registry
    from setitup.robot import SCALE

    detail = {"relation": wish.detail["relation"]}
    value = wish.detail.get("value")
    relation = get_registry().relations.get(detail["relation"])
    parameter = relation.info.parameter if relation is not None else None
    if value is not None and parameter is not None:
        detail.update({"value": value, parameter.bound: round(value / SCALE, 4)})
    return WishPredicate(text=wish.text, kind="relation", objects=list(wish.objects),
                         frame=None if seat is None else place(seat), detail=detail)


def of_people(u: Understanding, seat: Seat, seats: list[Seat], scene: Scene,
              catalog: Catalog, anchors: list[str | None]) -> list[WishPredicate]:
    """Predicates of what was said about people: where they sit, whose hand is which."""
    out = []
    if u.seating in ("across", "side_by_side", "ends", "split", "by_kind", "staggered") and len(
            seats) >= 2:
        kinds = [p.kind for p in u.persons] if len(u.persons) == len(seats) else []
        out.append(WishPredicate(text=f"seating: {u.seating.replace('_', ' ')}",
                                 kind="seating", people=[place(s) for s in seats],
                                 detail={"seating": u.seating, "split": u.split or [],
                                         "kinds": kinds}))
    if u.blocked and seats:
        out.append(WishPredicate(text="nobody at the " + ", ".join(u.blocked),
                                 kind="seating", people=[place(s) for s in seats],
                                 frame=place(seat), detail={"seating": "blocked",
                                                            "sides": list(u.blocked)}))
    if u.neighbour_side and len(seats) >= 2:
        other = next(s for s in seats if s is not seat)
        out.append(WishPredicate(text=f"the other person on my {u.neighbour_side}",
                                 kind="beside_person", frame=place(seat),
                                 people=[place(other)], detail={"side": u.neighbour_side}))
    out += _hands(u, seat, seats, scene, catalog, anchors)
    out += _given_places(u, seats)
    return out


def _given_places(u: Understanding, seats: list[Seat]) -> list[WishPredicate]:
    """The seat and the neighbour the caller gave a person (``Person.seat``, ``beside``)."""
    if len(u.persons) != len(seats):
        return []
    names = [p.name for p in u.persons]
    out = []
    for i, p in enumerate(u.persons):
        said = p.speaker and p.seat is not None and p.seat == u._seat_said  # in the prose
        if p.source != "request" and not said:
            continue
        if p.seat is not None:
            out.append(WishPredicate(text=f"{p.name} at the {p.seat}", kind="seat",
                                     people=[place(seats[i])], detail={"edge": p.seat}))
        if p.beside in names:
            j = names.index(p.beside)
            out.append(WishPredicate(text=f"{p.name} beside {p.beside}", kind="seat_beside",
                                     people=[place(seats[i]), place(seats[j])],
                                     detail={"all": [place(s).model_dump() for s in seats]}))
    return out


def _hands(u: Understanding, seat: Seat, seats: list[Seat], scene: Scene, catalog: Catalog,
           anchors: list[str | None]) -> list[WishPredicate]:
    """Where the request spoke of hands: each person's hand-side objects (the catalog's
    ``hands``) on the side of the hand it gave them."""
    if not said_hands(u._hand) or not catalog.hands:
        return []
    by_activity = u._hand.by_activity
    placed = _placed_sideways(u)
    out = []
    for activity, roles in catalog.hands.items():
        objs = [o for o in catalog.names_of(scene, *roles) if o not in placed]
        if not objs:
            continue
        if len(seats) == 1:
            hand = by_activity.get(activity) or ("left" if dominant_left(u, activity)
                                                 else "right")
            out.append(WishPredicate(
                text=f"{hand}-handed ({activity})", kind="handedness", objects=objs,
                frame=place(seat), detail={"hand": hand}))
            continue
        persons = u.persons if len(u.persons) == len(seats) else []
        for i, s in enumerate(seats):
            anchor = anchors[i] if i < len(anchors) else None
            if anchor is None or not persons:
                continue
            hand = persons[i].handedness
            if persons[i].speaker and activity in by_activity:
                hand = by_activity[activity]
            out.append(WishPredicate(
                text=f"{s.label}: {hand}-handed ({activity})", kind="handedness",
                objects=objs, targets=[anchor], frame=place(s),
                detail={"hand": hand, "anchors": [a for a in anchors if a]}))
    return out


#: Wish kinds that say which side of the table or of another object a thing goes: the
#: user's own word on that object, which a hand's default side does not overrule.
SIDEWAYS = {"half", "corner", "end", "left", "right", "clock", "next", "between", "centre",
            "centreline", "on", "row", "sequence", "sorted", "sorted_descending"}


def _placed_sideways(u: Understanding) -> set[str]:
    """The objects a wish places to a side ('the hair dryer in my right hand' from a lefty):
    the hand's side is a default for the rest, not for these."""
    return {o for w in u._wishes if not w.negated and w.kind in SIDEWAYS
            and w.detail.get("half", "left") in ("left", "right") for o in w.objects}


def of_unwanted(u: Understanding, seats: list[Seat]) -> list[WishPredicate]:
    """An object not wanted is out of everyone's way."""
    if not u.unwanted:
        return []
    said = "; ".join(u.negated) or "not wanted"
    return [WishPredicate(text=f"{said} ({name})", kind="unwanted", objects=[name],
                          people=[place(s) for s in seats]) for name in u.unwanted]
