"""The request model (``setitup.request``) and the reading, both ways.

``written`` writes down what the offline reader took from the prose, once the family has
planned it (who sits where, each wish, the words of the occasion), as a ``Request``. ``lay_over``
does the reverse: a request given by the caller replaces, field by field, what was read (or
stands alone where there is no prose), so the family's rule program plans it with no change
of its own. ``asking`` hands the given request to the family's ``read_request`` for one
planning call, as ``using`` hands it the family's words.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import replace
from typing import Any

from setitup.functionality import Seat
from setitup.models import Scene
from setitup.planning import grammar
from setitup.planning.understanding import (
    LEFT_WORDS,
    Count,
    Handedness,
    Placement,
    Understanding,
    dominant_left,
    said_hands,
)
from setitup.request import WISH_KINDS, ExplicitRelation, Person, Request, Wish

#: The request the caller gave for the planning call in progress (None: prose only).
ASKED: ContextVar[Request | None] = ContextVar("setitup_request", default=None)
#: Where a wish that was not read from the prose sits in the text: nowhere.
NOWHERE = (-1, -1)
_SEATING_FIELDS = ("seating", "split", "neighbour_side", "adjacent", "blocked", "room")


@contextmanager
def asking(request: Request | None) -> Iterator[None]:
    """Plan with ``request`` laid over the prose (``planning.plan`` wraps the planner)."""
    token = ASKED.set(request)
    try:
        yield
    finally:
        ASKED.reset(token)


def wish_of(w: grammar.Wish, source: str = "prose") -> Wish:
    """A reader's wish as the request model's (the parameters a kind takes; the rest is
    where the reader keeps its own bookkeeping)."""
    spec = WISH_KINDS.get(w.kind)
    allowed = {"said", "whole_table", "mine", *(spec.parameters if spec else ())}
    parameters = {k: v for k, v in w.detail.items() if k in allowed and _plain(v)}
    return Wish(kind=w.kind, objects=list(w.objects), targets=list(w.targets),
                people=list(w.people), parameters=parameters, negated=w.negated,
                text=w.text, source=source)


def _plain(v: Any) -> bool:
    if isinstance(v, list):
        return all(_plain(x) for x in v)
    return isinstance(v, str | int | float | bool)


def grammar_wish(w: Wish) -> grammar.Wish:
    """A request's wish as the reader's, for the family's planner (no span in the text)."""
    return grammar.Wish(w.kind, list(w.objects), w.text, NOWHERE, targets=list(w.targets),
                        people=list(w.people), detail=dict(w.parameters), negated=w.negated)


def relation_wish(r: ExplicitRelation) -> grammar.Wish:
    """An explicit relation as a wish of kind ``relation`` (it compiles to itself)."""
    detail: dict[str, Any] = {"relation": r.relation}
    if r.value is not None:
        detail["value"] = r.value
    return grammar.Wish("relation", list(r.objects), str(r), NOWHERE, detail=detail)


def written(u: Understanding, seats: list[Seat], occasion: list[str]) -> Request:
    """What the reading (with the family's people and seats) asks, as a ``Request``."""
    given = u._given or Request()
    persons = []
    names = {} if u._given_persons is not None else _names(u)
    for i, p in enumerate(u.persons):
        if i in names:
            p = p.model_copy(update={"name": names[i]})
        hands = dict(u._hand.by_activity) if (p.speaker and u._hand is not None) else {}
        seat = seats[i].edge if i < len(seats) and len(seats) == len(u.persons) else p.seat
        if p.source == "request" and p.seat is not None:
            seat = p.seat  # as asked, held or not (its predicate says which)
        persons.append(p.model_copy(update={"hands": p.hands or hands, "seat": seat,
                                            "source": p.source or "prose"}))
    if not persons and u._given_persons:  # a family for one user, given
        persons = list(u._given_persons)
    elif not persons and said_hands(u._hand):  # a family for one user: the user's hand
        persons = [Person(name="you", speaker=True, source="prose",
                          handedness="left" if dominant_left(u) else "right",
                          hands=dict(u._hand.by_activity))]
    # (a reading the request model has no kind for stays the reader's own: its relations
    # are in the plan, its words are accounted for, but it is not one of the request's)
    wishes = [w for w in u._wishes if w.kind != "relation" and w.kind in WISH_KINDS]
    return Request(
        people=persons or None, seating=u.seating, split=u.split,
        neighbour_side=u.neighbour_side, adjacent=u.adjacent or None,
        blocked=list(u.blocked) or None, room=dict(u.room) or None,
        wishes=[_given_or_read(w) for w in wishes],
        relations=[r if r.source else r.model_copy(update={"source": "request"})
                   for r in given.relations],
        unwanted=list(u.unwanted) or None,
        occasion=list(dict.fromkeys(occasion)) or None,
        roles=dict(u.roles))


def _names(u: Understanding) -> dict[int, str]:
    """The names the request gives people ('Sam is left-handed', 'Tom, Ana and me'), each
    to the person it speaks of: a left-handed guest for a name said with a left hand, else
    the next guest in order."""
    out: dict[int, str] = {}
    free = [i for i, p in enumerate(u.persons) if not p.speaker]
    for name in u._names:
        said_left = re.search(rf"\b{re.escape(name)}\b[^.;,!?]*?{LEFT_WORDS}|{LEFT_WORDS}"
                              rf"[^.;,!?]*?\b{re.escape(name)}\b", u._text)
        lefts = [i for i in free if u.persons[i].handedness == "left"]
        pick = lefts[0] if said_left and lefts else (free[0] if free else None)
        if pick is None:
            break
        out[pick] = name.capitalize()
        free.remove(pick)
    return out


def _given_or_read(w: grammar.Wish) -> Wish:
    return wish_of(w, "request" if w.span == NOWHERE else "prose")


def lay_over(u: Understanding, given: Request, scene: Scene) -> None:
    """``u`` with every fact ``given`` sets in place of what was read: its people (counted,
    their hands), how they sit, its wishes beside the prose's (a prose wish on an object the
    given one places gives way), its relations, the unwanted objects, the occasion."""
    u._given = given
    said = given.model_fields_set
    if given.people is not None:
        _people(u, given.people)
    for name in _SEATING_FIELDS:
        if name in said:
            value = getattr(given, name)
            default = {"adjacent": False, "blocked": [], "room": {}}.get(name)
            setattr(u, name, default if value is None else value)
    if "unwanted" in said:
        u.unwanted = list(given.unwanted or [])
    if "occasion" in said:
        u.positive = " ".join(given.occasion or [])
    placed = {o for w in given.wishes for o in w.objects}
    kept = []
    for w in u._wishes:
        if set(w.objects) & placed:
            u.notes.append(f"the request's wish on {', '.join(sorted(set(w.objects) & placed))} "
                           f"replaces {w.text!r}")
        else:
            kept.append(w)
    wishes = kept + [grammar_wish(w) for w in given.wishes]
    wishes += [relation_wish(r) for r in given.relations]
    wishes = [w for w in wishes if not set(w.objects) <= set(u.unwanted) or w.kind == "aside"]
    u._wishes = wishes
    u.placements = [Placement(text=w.text, objects=list(w.objects)) for w in wishes]


def _people(u: Understanding, people: list[Person]) -> None:
    """The given people in place of the count and hands read: the speaker first."""
    order = sorted(people, key=lambda p: not p.speaker)
    u._given_persons = [p.model_copy(update={"source": p.source or "request"}) for p in order]
    children = sum(p.kind == "child" for p in order)
    u.people_said = len(order)
    u._count = Count(adults=len(order) - children, children=children, total=len(order),
                     speaker_included=any(p.speaker for p in order))
    u._speaker = any(p.speaker for p in order)
    lead = order[0] if (order[0].speaker or len(order) == 1) else None  # the user
    lefts = [p for p in order if p.handedness == "left" and p is not lead]
    u._hand = Handedness(speaker=None if lead is None else lead.handedness == "left",
                         others=len(lefts), denied=not lefts and (
                             lead is None or lead.handedness == "right"),
                         by_activity=dict(lead.hands) if lead is not None else {})


def seat_as_asked(u: Understanding, seats: list[Seat]) -> list[Seat]:
    """The family's seats (one per person, in the persons' order) with each person who was
    given a ``seat`` (a table edge) on that edge and each one given ``beside`` next to that
    person, by swapping seats; a person whose edge has no seat gets one in its middle. What
    cannot be met is a warning (the wish's predicate then says it is not held)."""
    persons = u.persons
    if len(persons) != len(seats):
        return seats
    out = [replace(s, label=p.name) if p.source == "request" and not p.speaker else s
           for s, p in zip(seats, persons, strict=True)]  # the names the caller gave

    def swap(i: int, j: int) -> None:  # the places change hands; each keeps their own hand
        out[i], out[j] = (replace(out[j], handedness=out[i].handedness, label=out[i].label),
                          replace(out[i], handedness=out[j].handedness, label=out[j].label))

    for i, p in enumerate(persons):
        if p.seat is None or out[i].edge == p.seat:
            continue
        free = [j for j, s in enumerate(out) if s.edge == p.seat and (
            persons[j].seat != p.seat)]
        if free:
            swap(i, free[0])
        elif not _join_edge(out, i, p.seat):
            u.warnings.append(f"{p.name} could not be seated at the {p.seat}: that edge has "
                              "no room for one more")
    names = [p.name for p in persons]
    for i, p in enumerate(persons):
        if p.beside is None or p.beside not in names:
            continue
        j = names.index(p.beside)
        if neighbours(out, i, j):
            continue
        options = [k for k in range(len(out)) if k not in (i, j) and neighbours(out, k, j)
                   and persons[k].seat in (None, out[i].edge) and persons[k].beside is None]
        if options:
            swap(i, options[0])
            continue
        place = _beside_place(out, i, j)
        if place is None:
            u.warnings.append(f"{p.name} could not be seated beside {p.beside}")
        else:
            out[i] = replace(out[i], edge=out[j].edge, offset=place)
    return out


#: How far apart two people sit side by side, and the least room from a corner (table units).
BESIDE = (0.75, 0.9, 0.6)
ROOM = 0.3


#: The least room a person takes along an edge (table units).
ELBOW_ROOM = 0.6


def _join_edge(seats: list[Seat], i: int, edge: str) -> bool:
    """Move person ``i`` to ``edge``, spacing everyone there evenly along it (in the order
    they sit, the newcomer last); False where the edge has no room for one more."""
    table = seats[i].table
    length = table.length if edge in ("front", "back") else table.depth
    there = [*sorted((k for k, s in enumerate(seats) if s.edge == edge and k != i),
                     key=lambda k: seats[k].offset), i]
    if length / len(there) < ELBOW_ROOM:
        return False
    for n, k in enumerate(there):
        seats[k] = replace(seats[k], edge=edge, offset=length * (n + 0.5) / len(there))
    return True


def _beside_place(seats: list[Seat], i: int, j: int) -> float | None:
    """An offset on seat ``j``'s edge next to it, free of the other seats there, for
    person ``i`` to move to (None: the edge has no room)."""
    target, table = seats[j], seats[j].table
    length = table.length if target.edge in ("front", "back") else table.depth
    others = [s.offset for k, s in enumerate(seats) if k not in (i, j) and s.edge == target.edge]
    for gap in BESIDE:
        for offset in (target.offset + gap, target.offset - gap):
            if ROOM <= offset <= length - ROOM and all(abs(offset - o) >= min(BESIDE)
                                                       for o in others):
                return offset
    return None


def neighbours(seats: list[Seat], i: int, j: int) -> bool:
    """Seats ``i`` and ``j`` on one edge with no seat between them."""
    a, b = seats[i], seats[j]
    if a.edge != b.edge:
        return False
    low, high = sorted((a.offset, b.offset))
    return not any(k not in (i, j) and s.edge == a.edge and low < s.offset < high
                   for k, s in enumerate(seats))
