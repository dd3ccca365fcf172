"""How one wish bends what another wish, or the family, asks of the same things.

Each pass here runs between reading a request and laying the family's relations under it
(``context.finish``): an end's middle gives way to a depth said of the same thing, a thing
kept beside its own turns an end into that end's half, an offset to a side unaligns what
'in front of' aligned, a sideways offset keeps the family's depth, 'the first thing to the
right of' takes the place of what the family stood there, and 'nothing in front of it'
moves only what stands on its line. They change wishes and relations; none reads text.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from setitup.models import GroundRelation

if TYPE_CHECKING:
    from setitup.functionality import Seat
    from setitup.planning.understanding import Understanding

__all__ = ["MIRROR", "depth_kept", "end_depth_said", "ends_kept_beside", "first_beside",
           "gap_moves_the_follower", "in_the_way", "offset_unaligns", "wide_gaps"]

#: The side across from a side, as the speaker sees it.
MIRROR = {"left": "right", "right": "left"}


#: A wish's detail that says how far back a thing stands: a half, an edge, a corner, a third
#: front or back, or halfway between front and back.
_DEPTHS = {"half": ("half", ("front", "back", "rear")), "edge": ("edge", ("front", "back", "near",
                                                                       "far")),
           "corner": ("fb", ("front", "back", "far", "near", "top", "bottom")),
           "fraction": ("fside", ("front", "back", "far", "near", "rear", "top", "bottom")),
           "midway": ("axis", ("depth",))}


#: The family's relations that keep a thing on the line through another front to back (a
#: speaker at the front or back), or on the table's middle line with it.
_ON_ITS_LINE = {"vertically_aligned", "in_front_of", "behind"}
_MIDDLE_LINE = {"central_column", "on_vertical_centreline"}


def in_the_way(wish, relations, seat: Seat) -> set[str]:
    """'not anything straight in front of the mirror': of everything the wish names, the
    things the family stands in front of (behind) it, on its line or on the middle line with
    it, give way; the rest keep their places. Empty for any other wish."""
    asked = wish.detail.get("asked")
    if wish.kind != "unsupported_negation" or asked not in ("front", "behind", "left",
                                                             "right") or len(
            wish.objects) < 3 or seat.edge not in ("front", "back"):
        return set()
    targets = set(wish.targets)
    if asked in ("left", "right"):  # 'the table to the left of my plate clear': what the
        # family stands beside it on that side (as the speaker sees it), and what stands there
        side = asked if seat.edge == "front" else MIRROR[asked]
        beside = {o for g in relations if g.relation in ("left_of", "right_of") and len(
            g.objects) == 2 for o, t in (g.objects, g.objects[::-1]) if t in targets and
            o in wish.objects and (g.relation == f"{side}_of") == (o == g.objects[0])}
        return beside | {g.objects[0] for g in relations if g.relation == "on_top_of"
                         and g.objects[1] in beside and g.objects[0] in wish.objects}
    central = any(g.relation in _MIDDLE_LINE and g.objects[0] in targets for g in relations)
    return {o for g in relations for o in g.objects if o in wish.objects and (
        (g.relation in _ON_ITS_LINE and targets & set(g.objects))
        or (central and g.relation in _MIDDLE_LINE))}


def ends_kept_beside(u: Understanding, seat: Seat) -> dict[tuple, GroundRelation]:
    """'both glasses at the same end of the table, but each still by its own plate': a thing
    sent to an end that a wish keeps beside something else (each beside its own, or 'still'
    beside it) cannot have the end's edge nor its middle front to back; the wish is that end's
    half, and the thing stands on that side of what it stays beside. The end's placements are
    rewritten here; the lateral relations to replace are returned (by key)."""
    out: dict[tuple, GroundRelation] = {}
    ends = [(w, p) for w, p in zip(u._wishes, u.placements, strict=True)
            if w.kind == "end" and not w.negated]
    for w, p in zip(u._wishes, u.placements, strict=True):
        kept = w.kind == "next" and not w.negated and (
            len(w.objects) == len(w.targets) > 1 or re.search(r"\bstill\b", u._text[
                max(0, w.span[0] - 12):w.span[1]]))
        for end, placed in ends if kept else ():
            edges = {g.objects[0]: g.relation.removeprefix("near_").removesuffix("_edge")
                     for g in placed.relations
                     if g.relation in ("near_left_edge", "near_right_edge")}
            if not set(w.objects) <= set(edges) or len(set(edges.values())) != 1:
                continue
            side = next(iter(edges.values()))
            placed.relations = [GroundRelation(relation=f"{side}_half", objects=[o])
                                for o in end.objects]
            end.kind = "half"
            end.detail = {"half": side if seat.edge != "back" else MIRROR[side],
                          "kept_beside": True}
            out.update({g.key(): GroundRelation(relation=f"{side}_of", objects=list(g.objects))
                        for g in p.relations if g.relation in ("left_of", "right_of")})
    return out


#: The family's relations that say how far back a thing stands.
_DEPTHS_KEPT = ("near_front_edge", "near_back_edge", "front_half", "back_half")


def offset_unaligns(u: Understanding) -> None:
    """'keep it in front of the monitor, none of it left of the monitor's middle': an offset
    to a side of a thing's centre leaves the two unaligned front to back, so a wish's
    alignment of them (what 'in front of' adds) gives way; the offset is judged and pulled."""
    apart = {frozenset((o, t)) for w in u._wishes if w.kind == "offset" and not w.negated
             and w.detail.get("side") in ("left", "right") for o in w.objects
             for t in w.targets}
    for p in u.placements if apart else ():
        p.relations = [g for g in p.relations if not (
            g.relation == "vertically_aligned" and frozenset(g.objects) in apart)]


def depth_kept(defaults: list[GroundRelation], kept: list[GroundRelation],
                u: Understanding) -> list[GroundRelation]:
    """'move my whole place setting over, about 25 cm left of center': an offset to a side
    says nothing of depth, so the things it moves keep the family's depth (the setting at
    its diner's edge)."""
    sideways = {o for w in u._wishes if w.kind == "offset" and not w.negated
                and w.detail.get("side") in ("left", "right") for o in w.objects}
    return [g for g in defaults if g.relation in _DEPTHS_KEPT and g.objects[0] in sideways
            and g not in kept]


def first_beside(relations: list[GroundRelation], u: Understanding, seat: Seat
                  ) -> list[GroundRelation]:
    """'the glass should be the first thing to the right of my plate': what the family
    stands on that side of the plate stands on that side of the glass instead, so nothing
    comes between them."""
    out = list(relations)
    for w in u._wishes:
        if w.kind not in ("left", "right") or not w.detail.get("first") or w.negated or len(
                w.targets) != 1 or len(w.objects) != 1:
            continue
        side = w.kind if seat.edge != "back" else MIRROR[w.kind]
        x, y = w.objects[0], w.targets[0]
        out = [GroundRelation(relation=g.relation, objects=[g.objects[0], x])
               if g.relation == f"{side}_of" and g.objects[1] == y and g.objects[0] != x
               else g for g in out]
    return out


def gap_moves_the_follower(u: Understanding, defaults: list[GroundRelation]) -> None:
    """'a gap of about 20 cm between the plate and the napkin': of the two, the one the family
    places against the other (the napkin left of the plate) is the one that moves; the other
    keeps its place."""
    from setitup.planning.placements import BESIDE_GAP

    placed = {(g.objects[0], g.objects[1]) for g in defaults if len(g.objects) == 2
              and g.relation in ("left_of", "right_of", "in_front_of", "behind", "on_top_of")}
    for w in u._wishes:
        if w.kind == "distance" and len(w.objects) == 1 and len(w.targets) == 1 and (
                w.targets[0], w.objects[0]) in placed and (w.objects[0], w.targets[0]) not in \
                placed and not w.detail.get("apart") and _least_gap(w) > BESIDE_GAP:
            w.objects, w.targets = list(w.targets), list(w.objects)


def _least_gap(w) -> float:
    """The least gap a distance wish asks (its 'at least', or half its 'about')."""
    return float(w.detail.get("at_least") or 0.5 * float(w.detail.get("about") or 0.0))


def wide_gaps(relations: list[GroundRelation], u: Understanding) -> list[GroundRelation]:
    """'leave a gap of about 20 cm between the plate and the napkin': the family's 'beside'
    between the two (a gap within a few centimetres) gives way; the side it kept stays
    where the things start from, the measure is judged and pulled."""
    from setitup.planning.placements import BESIDE_GAP

    apart = set()
    for w in u._wishes:
        if w.kind == "distance" and not w.negated and w.targets and not w.detail.get(
                "edge") and _least_gap(w) > BESIDE_GAP:
            apart |= {frozenset((o, t)) for o in w.objects for t in w.targets}
    return [g for g in relations if not (g.relation in ("left_of", "right_of") and len(
        g.objects) == 2 and frozenset(g.objects) in apart)]


def end_depth_said(u: Understanding) -> None:
    """'at the right-hand end ..., still at the back': an end's middle front to back is only
    what the end says when nothing else does; another wish on the thing that says how far
    back it stands frees the end's depth (``detail['depth']``)."""
    for wish in u._wishes:
        if wish.kind != "end" or wish.negated:
            continue
        for other in u._wishes:
            key, said = _DEPTHS.get(other.kind, ("", ()))
            if other is not wish and not other.negated and set(wish.objects) <= set(
                    other.objects) and other.detail.get(key) in said:
                wish.detail["depth"] = "free"
