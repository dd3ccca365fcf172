"""The frame every offline rule program shares: read the request, give unknown objects a
role, take unwanted objects out, and at the end lay the user's wishes over the family's
defaults and clear the contradictions (the rule planner's self-check).

A family's rule program calls ``read_request`` first, runs its sketch functions on
``context.scene`` (the objects the user wants) with ``context.catalog`` (extended with the
unknown objects), and hands its ``PlanBuilder`` to ``finish`` with the user's seat.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from setitup.family import Catalog
from setitup.functionality import Seat
from setitup.models import GroundRelation, Plan, Scene
from setitup.planning import meanings, predicates
from setitup.planning.accounting import account
from setitup.planning.asked import ASKED, lay_over, written
from setitup.planning.builder import PlanBuilder
from setitup.planning.grammar import Wish
from setitup.planning.instruction import KEYWORDS_SEEN
from setitup.planning.interplay import (
    MIRROR,
    depth_kept,
    end_depth_said,
    ends_kept_beside,
    first_beside,
    gap_moves_the_follower,
    in_the_way,
    offset_unaligns,
    wide_gaps,
)
from setitup.planning.objects import resolve_unknown
from setitup.planning.placements import (
    ARRANGES_GROUP,
    along_depth,
    among,
    end_away_from,
    ends_beside,
    override,
    placed_objects,
    relations_for,
    side_of,
    swap_pairs,
    swapped,
    without,
)
from setitup.planning.relax import resolve_contradictions
from setitup.planning.understanding import (
    Understanding,
    clause_readers,
    negated_spans,
    people_named,
    understand,
)
from setitup.vocabulary import Vocabulary, using
from setitup.wishes import MEASURED_FROM_THE_FAMILY


def _order_free_groups(u: Understanding) -> None:
    """A group kept together or in a row with no order said ('all three close together in
    a line') takes the order other wishes give its things ('the small one on one side of
    it, the medium on the other'): its own left-to-right chain, the order it was named in,
    gives way."""
    ordered = {o for w, p in zip(u._wishes, u.placements, strict=True)
               if w.kind not in ("together", "row") for g in p.relations
               if g.relation in ("left_of", "right_of", "between") for o in g.objects}
    for w, p in zip(u._wishes, u.placements, strict=True):
        if w.kind in ("together", "row") and len(set(w.objects) & ordered) >= 2:
            p.relations = [g for g in p.relations if g.relation not in ("left_of", "right_of")]


def _level_rows(u: Understanding, scene: Scene) -> None:
    """Centres said level ('every piece on one line, their middles all level') are not the
    bases the library's alignments line up: for things of unlike depth those relations would
    pull the centres apart, so only pairs of like depth keep theirs (the wish's own check and
    term put the centres level), and a row of the same things keeps no base line of its own."""
    depth = {o.name: float(o.size[1]) for o in scene.objects}
    level = [set(w.objects) for w in u._wishes if w.kind == "row" and w.detail.get("lvl")]
    if not level:
        return
    for w, p in zip(u._wishes, u.placements, strict=True):
        if w.kind != "row" or not any(set(w.objects) <= s for s in level):
            continue
        p.relations = [g for g in p.relations if not (
            g.relation in ("horizontally_aligned", "aligned_in_horizontal_line") and
            max(depth.get(o, 0.0) for o in g.objects) - min(depth.get(o, 0.0)
                                                            for o in g.objects) > 0.1)]


#: The table edges a thing asked into the middle leaves: what follows it leaves them too.
_LEAVES = {"centered_table": ("front", "back", "left", "right"),
           "central_row": ("front", "back"), "on_horizontal_centreline": ("front", "back"),
           "central_column": ("left", "right"), "on_vertical_centreline": ("left", "right")}


#: The share of a thing's top that what stands on it may cover (their footprints' areas
#: together): more than this does not pack without overhanging it.
_ROOM_ON = 0.8


def _make_room(relations: list[GroundRelation], explicit: list[GroundRelation], scene: Scene,
               u: Understanding) -> list[GroundRelation]:
    """An object the user puts on B takes B's place for what the family had put there when
    both do not fit (the spoon on the napkin moves the fork off it, beside the napkin on the
    side the napkin lies)."""
    sizes = {o.name: o.size[0] * o.size[1] for o in scene.objects}
    out = list(relations)
    onto = [g for g in explicit if g.relation == "on_top_of"]
    for b in dict.fromkeys(g.objects[1] for g in onto):
        wished = {g.objects[0] for g in onto if g.objects[1] == b}
        # what the user puts on B, a pile of them counted once (its bottom's footprint)
        piled = {g.objects[0] for g in onto + out if g.relation == "on_top_of"
                 and set(g.objects) <= wished}
        used = sum(sizes.get(a, 0) for a in wished - piled)
        a = min(wished - piled or wished)
        for g in [g for g in out if g.relation == "on_top_of" and g.objects[1] == b
                  and g.objects[0] not in wished]:
            x = g.objects[0]
            if used + sizes.get(x, 0) <= _ROOM_ON * sizes.get(b, 0):
                used += sizes.get(x, 0)
                continue
            side = next((r.relation for r in out if r.relation in ("left_of", "right_of")
                         and r.objects[0] == b), "left_of")
            out[out.index(g)] = GroundRelation(relation=side, objects=[x, b])
            u.notes.append(f"{x} moved off {b} to make room for {a}")
    return out


@dataclass
class RuleContext:
    understanding: Understanding
    catalog: Catalog
    scene: Scene  # the objects wanted
    full_scene: Scene  # every object, unwanted ones included
    keywords: list[str]  # what the family's keyword rules matched (``mentions``)
    vocabulary: Vocabulary | None = None  # the family's words (``Catalog.vocabulary``)

    @property
    def text(self) -> str:
        """The request with negated phrases and placement clauses blanked (for keywords)."""
        return self.understanding.positive


def read_request(instruction: str, scene: Scene, catalog: Catalog, max_people: int = 12
                 ) -> RuleContext:
    """Read the prose; lay the caller's request model over the reading where one was given
    (``planning.asked``: it may stand alone, with no prose); give unknown objects a role."""
    keywords: list[str] = []
    KEYWORDS_SEEN.set(keywords)
    names = people_named(instruction, scene, catalog)
    vocabulary = _with_names(catalog.vocabulary, names)
    with using(vocabulary):
        u = understand(instruction, scene, catalog, max_people)
        taken = _by_example(u, vocabulary)
        if any(r.means for r in taken):  # read again with the meanings in their place
            text = u._text
            for r in taken:
                if r.means:
                    text = text.replace(r.clause, r.means, 1)
            u = understand(text, scene, catalog, max_people)
        u._by_example = {r.means or r.clause: r for r in taken}
        u._names = names
        u.notes += [f"read {r.clause!r} by example as {r.means or 'no wish of its own'!r} "
                    f"(like {r.like!r}, similarity {r.similarity:.2f})" for r in taken]
    given = ASKED.get()
    if given is not None:
        lay_over(u, given, scene)
    extended, roles, said, unsure = resolve_unknown(scene, catalog, instruction)
    if given is not None and given.roles:
        extended, roles, said, unsure = _given_roles(given.roles, extended, roles, said,
                                                     unsure, catalog)
    u.roles = roles
    u.notes += said
    u.warnings += unsure
    wanted = [o for o in scene.objects if o.name not in set(u.unwanted)]
    if len(wanted) == len(scene.objects) or not wanted:
        kept = scene
    else:
        kept = scene.model_copy(update={"objects": wanted})
    return RuleContext(u, extended, kept, scene, keywords, vocabulary)


def _given_roles(given: dict[str, str], extended: Catalog, roles: dict[str, str],
                 said: list[str], unsure: list[str], catalog: Catalog):
    """The roles the caller gave objects the catalog lacks, in place of the guessed ones."""
    from setitup.errors import InvalidInputError

    by_role = {e.role: e for e in catalog.entries}
    entries = list(extended.entries)
    for name, role in given.items():
        if role not in by_role:
            raise InvalidInputError(f"request: roles.{name}: no role {role!r} in this family "
                                    f"(roles: {', '.join(sorted(by_role))})")
        entries = [e for e in entries if e.category != name]
        entries.append(by_role[role].model_copy(update={"category": name, "aliases": []}))
        roles[name] = role
        unsure = [w for w in unsure if not w.startswith(f"{name}:")]
        said = [w for w in said if not w.startswith(f"{name} ")]
        said.append(f"{name}: placed as {role} (the request says so)")
    return Catalog(entries=entries), roles, said, unsure


def _by_example(u: Understanding, vocabulary: Vocabulary | None) -> list:
    """The clauses no rule reads, read by example where one is close (planning.meanings)."""
    readings, _warnings = account(u._text, u._clauses, u._groups, u._read_wishes,
                                  clause_readers(u), [], {}, set(), set(u.unwanted),
                                  negated_spans(u._text), u._replaced)
    unread = [c.text for c in readings if c.status == "not understood" and not c.readings]
    return meanings.read(unread, meanings.meanings_of(vocabulary)) if unread else []


def _with_names(vocabulary: Vocabulary | None, names: list[str]) -> Vocabulary | None:
    """The family's vocabulary with the people the request names ('Tom, Ana, Priya and me',
    "Sam's a leftie") as words for one person each, for this request only."""
    if not names:
        return vocabulary
    said = Vocabulary(people={"one_person": names})
    return vocabulary.merged(said) if vocabulary is not None else said


def _places(u: Understanding, seats: list[Seat], anchors: list[str | None] | None
            ) -> dict[str, list[tuple[Seat, str | None]]]:
    """The seats (and the object at each place) the person words of a wish name."""
    anchors = list(anchors or [])
    at = [(s, anchors[i] if i < len(anchors) else None) for i, s in enumerate(seats)]
    speaker = u.speaker_index or 0
    kinds = [p.kind for p in u.persons] if len(u.persons) == len(seats) else ["adult"] * len(at)
    others = [p for i, p in enumerate(at) if i != speaker]
    named = {p.name: at[i:i + 1] for i, p in enumerate(u.persons) if i < len(at)}
    return {**named, "speaker": at[speaker:speaker + 1], "all": at,
            "other": [p for p, k in zip(others, [k for i, k in enumerate(kinds)
                                                  if i != speaker], strict=True)
                      if k == "adult"] or others,
            "child": [p for p, k in zip(at, kinds, strict=True) if k == "child"] or others}


def _left_hand_side(ctx: RuleContext, seat: Seat) -> set[str]:
    """The hand-side objects (the catalog's ``hands``) of a left-handed speaker, which the
    family already laid for the left hand; none for a right-handed one."""
    if seat.handedness != "left":
        return set()
    return set(ctx.catalog.names_of(ctx.scene, *[r for roles in ctx.catalog.hands.values()
                                                 for r in roles]))


#: Kinds no relation says, kept as a check on the layout (moved from the family's place;
#: further some way than another thing).
_JUDGED = {"shift", "beyond", "turned", "distance", "offset", "even", "stay", "instead"}


def _judged(wish) -> bool:
    """Is a wish no relation says judged on the layout by its own check? A negation the
    library has no relation for, a wish said again from the other side, or a kind of
    ``_JUDGED``, of objects, with a predicate:
    ``wishes.judge`` ranks grounding's candidates by it."""
    from setitup.wishes import predicates

    negation = wish.kind == "unsupported_negation"
    kind = wish.detail.get("asked") if negation else wish.kind
    again = bool(wish.detail.get("converse_of"))  # a wish said again from the other side
    again = again or (kind == "clear_region" and wish.detail.get("region") in ("end", "corner",
                                                                                "patch", "line"))
    return bool(wish.objects) and (negation or again or kind in _JUDGED) and kind in \
        predicates()


#: A row in an order, and what it is read the other way round (names reversed).
_ROWS = {"sorted": "sorted_descending", "sorted_descending": "sorted",
         "aligned_in_horizontal_line": "aligned_in_horizontal_line",
         "aligned_in_vertical_line": "aligned_in_vertical_line"}


def _swap(builder: PlanBuilder, wish: Wish, mirrored: set[str] = frozenset()
          ) -> list[GroundRelation]:
    """'Swap the knife and spoon': the family's relations of each pair exchange their names
    (the plan's own, so no default keeps either where it was); the wish's relations are
    those, recorded on the wish for its check. A pair with a hand-side object of a
    left-handed speaker (``mirrored``: 'I'm a leftie, so switch my fork and knife round') is
    already the other way round: the family laid it for the left hand."""
    pairs = swap_pairs(wish.objects)
    row = next((g for g in builder.relations if g.relation in _ROWS and len(g.objects) >= 3
                and set(g.objects) == set(wish.objects)), None) if not pairs else None
    if row is not None:  # 'could the perfumes go the other way round': the family's row of
        # them reversed, the first taking the last's place (by the mirror) and so on
        order = list(row.objects)
        pairs = [(order[i], order[-1 - i]) for i in range(len(order) // 2)]
    if not pairs:
        return []
    names = {o for pair in pairs for o in pair}
    if not any(set(pair) & mirrored for pair in pairs):
        builder.relations = swapped(builder.relations, pairs)
    if row is not None:
        builder.relations = [g.model_copy(update={"relation": _ROWS[g.relation]})
                             if g.relation in _ROWS and set(g.objects) == set(row.objects)
                             else g for g in builder.relations]
    rels = [g for g in builder.relations if set(g.objects) & names]
    wish.detail["relations"] = [[g.relation, *g.objects] for g in rels]
    return rels


#: The family's ties that keep things of a group in a line: a huddle of three or more, each
#: touching the others, cannot stand in one.
_LINE_TIES = {"left_of", "right_of", "in_front_of", "behind", "horizontally_aligned",
              "vertically_aligned", "aligned_in_horizontal_line", "aligned_in_vertical_line"}


def _huddled(relations: list[GroundRelation], wishes: list[Wish]) -> list[GroundRelation]:
    """'The moisturiser, cleanser and serum huddled, each one touching the other two': the
    ties that line those things up among themselves, or each level with one other thing (the
    mirror), give way (three in a line cannot each touch the other two); the rest of their
    places stay."""
    from setitup.planning.measures import TOUCHING

    groups = [set(w.objects) for w in wishes if w.kind == "distance" and w.detail.get("apart")
              and not w.negated and len(w.objects) >= 3
              and float(w.detail.get("at_most") or 1.0) <= TOUCHING]
    level = {"horizontally_aligned", "vertically_aligned"}
    return [g for g in relations if not (g.relation in _LINE_TIES and len(g.objects) >= 2 and any(
        set(g.objects) <= s or (g.relation in level and set(g.objects) & s) for s in groups))]


def _family_taken_away(u: Understanding, own: list[GroundRelation],
                       kept: list[GroundRelation], explicit: list[GroundRelation]) -> None:
    """On each wish measured from where the family puts things, the family's own relations
    (``own``, as the family gave them before any wish) that the plan no longer holds as the
    family's (``detail['family']``, as ``[relation, *objects]``; a swap's exchanged
    relations are the wish's). With the plan's other relations of the family, they are what
    grounding places things by alone, so that 'where the mug is now' is where the family's
    layout for these objects has it, not where the relations the wishes left would put it."""
    asked = {g.key() for g in explicit}
    keys, gone = {g.key() for g in kept if g.key() not in asked}, set(u.unwanted)
    taken = [[g.relation, *g.objects] for g in own
             if g.key() not in keys and not set(g.objects) & gone]
    for w in u._wishes:
        if w.kind in MEASURED_FROM_THE_FAMILY and not w.negated:
            w.detail["family"] = taken


#: Wishes that put a group in a line in the order it was named (no order was said).
_LINES = ("row", "together")
#: Wishes that say which of two things goes left of the other.
_SIDEWAYS = ("left", "right", "next", "clock")


def _order_said(wishes: list[Wish], placements: list) -> list[GroundRelation]:
    """Where one wish lines things up ('side by side') and another says which goes where
    ('with the monitor to the right of the laptop'), the order said wins over the order
    they were named in: the line's left_of / right_of on that pair go. The plan's explicit
    relations as they stand then, or [] where nothing changed."""
    lateral = ("left_of", "right_of")
    said = {frozenset(g.objects) for w, p in zip(wishes, placements, strict=True)
            if w.kind in _SIDEWAYS for g in p.relations if g.relation in lateral}
    changed = False
    for w, p in zip(wishes, placements, strict=True):
        if w.kind not in _LINES:
            continue
        kept = [g for g in p.relations
                if g.relation not in lateral or frozenset(g.objects) not in said]
        changed |= len(kept) != len(p.relations)
        p.relations = kept
    return [g for p in placements for g in p.relations] if changed else []


#: Each relation of the table's frame and the one it becomes when the table is seen from
#: the far side (a half turn): sides and edges swap, order along the length reverses.
_HALF_TURN = {"front_half": "back_half", "back_half": "front_half", "left_half": "right_half",
              "right_half": "left_half", "near_front_edge": "near_back_edge",
              "near_back_edge": "near_front_edge", "near_left_edge": "near_right_edge",
              "near_right_edge": "near_left_edge", "left_of": "right_of", "right_of": "left_of",
              "in_front_of": "behind", "behind": "in_front_of", "sorted": "sorted_descending",
              "sorted_descending": "sorted"}


def _seat_across(u: Understanding, builder: PlanBuilder, seat: Seat, seats: list[Seat]
                 ) -> tuple[Seat, list[Seat]]:
    """'I'll work from the back side of the desk today': where a family seats its one user
    at the front edge and the request seats them at the far one, the family's layout is
    seen from there: each of its relations turned half a turn (``_HALF_TURN``), the user
    at the middle of the far edge, so what they work at is in front of them there."""
    if u._seat_said != "back" or len(seats) != 1 or seat.edge != "front":
        return seat, seats
    builder.relations = [g.model_copy(update={"relation": _HALF_TURN.get(g.relation,
                                                                          g.relation)})
                         for g in builder.relations]
    builder.notes.append("the user sits at the far edge: the family's layout is turned to "
                         "face them")
    turned = replace(seat, edge="back", offset=seat.table.length - seat.offset)
    return turned, [turned]


def _seat_at_an_end(u: Understanding, seat: Seat, seats: list[Seat]
                    ) -> tuple[Seat, list[Seat]]:
    """'I'll be sat at the right-hand end of the desk', 'I always sit at the left end of the
    sofa': where a family seats its one user at the middle of the front edge (a desk, a sofa,
    a dressing table), the user sits at the front edge by that end (its outer sixth), and
    what is placed by them ('in front of me', 'down that end') goes there. The family's own
    places stay where it puts them. 'That end' is that end of the table."""
    side = u._seat_said
    if side not in ("left", "right") or len(seats) != 1 or not seat.mid_edge:
        for wish in u._wishes:  # 'that end' with no end named before nor sat at: an end
            wish.detail.pop("that", None)
        return seat, seats
    length = seat.table.length
    moved = replace(seat, offset=length / 6 if side == "left" else 5 * length / 6)
    for wish in u._wishes:
        if wish.kind == "end" and wish.detail.pop("that", None):
            # that end, where the user sits: as near them as the rest of the wishes say
            wish.detail.update({"side": side, "depth": "free"})
    return moved, [moved]


#: The regions a group may be sent to whole.
_GROUP_REGIONS = {"end", "half", "corner", "fraction", "edge", "offset", "midway"}


#: The regions a wish may keep a thing in without moving it from where the family puts it.
_KEPT_REGIONS = {"half", "fraction"}


def _kept(wish, text: str) -> bool:
    """'keep the mouse on the right side': the thing kept where it is, in that region; the
    family's other relations of it stay (what contradicts the wish gives way to it). Said
    so in the words, or by a request's ``kept`` (the reading written as a request keeps it)."""
    if wish.kind not in _KEPT_REGIONS or wish.negated:
        return False
    if wish.detail.get("kept"):
        return True
    if wish.span[0] < 0 or not re.search(
            r"\b(?:keep|leave)\s+(?:(?:the|my|our|your|that|this|those|these)\s+)?$",
            text[:wish.span[0]]):
        return False
    wish.detail["kept"] = True  # for the request the reading is written as
    return True


def _seated_elsewhere(u: Understanding, seats: list[Seat]) -> None:
    """'My flatmate sits at the left end of the desk ... the laptop in front of her': where a
    family seats no one at that side, what is put by someone else who sits at an end goes in
    the front corner at that end, and by someone on the far side, at the middle of the far
    edge (``Understanding._other_seat``). Where the family seats them, it is their seat."""
    side = u._other_seat
    if side not in ("left", "right", "back") or any(s.edge == side for s in seats):
        return  # (seated by the family there: it lays their things at their seat)
    for wish in u._wishes:
        if "other" not in wish.people or wish.targets or wish.kind not in (
                "front", "next", "reach", "front_of_person"):
            continue
        wish.people = []
        if side == "back":
            wish.kind, wish.detail = "half", {**wish.detail, "half": "back", "far": "at",
                                              "centred": "yes"}
        else:
            wish.kind, wish.detail = "corner", {**wish.detail, "fb": "near", "lr": side}


def finish(builder: PlanBuilder, ctx: RuleContext, seat: Seat, seats: list[Seat],
           dominant: str, planner: str = "offline", anchors: list[str | None] | None = None
           ) -> Plan:
    """The family's relations with the user's wishes laid over them, unwanted objects out
    of the way, contradictions resolved (lowest priority first); every clause accounted for
    (``planning.accounting``); the plan records the understanding, the warnings and what was
    dropped. ``anchors`` names the object at each seat's place (in the order of ``seats``),
    so a wish relative to a person ('between us') has something to point at."""
    from setitup.registry import get_registry

    u = ctx.understanding
    explicit, moved = [], set()
    seat, seats = _seat_across(u, builder, seat, seats)
    family = {g.key() for g in builder.relations}
    own = list(builder.relations)  # the family's, before any wish changes them
    seat, seats = _seat_at_an_end(u, seat, seats)
    end_depth_said(u)
    gap_moves_the_follower(u, builder.relations)
    _seated_elsewhere(u, seats)
    places = _places(u, seats, anchors)
    centred = {o for w in u._wishes if w.kind in ("centre", "centreline") for o in w.objects}
    seated = next((side for side, kind in u.room.items() if kind == "seat"), None)
    owners = _owners(builder.relations, [a for a in anchors or [] if a])
    mine = (anchors or [None])[min(u.speaker_index or 0, len(anchors or [None]) - 1)]
    for wish, placement in zip(u._wishes, u.placements, strict=True):
        _handed_person(wish, u, places, owners)
        if mine is not None and len(seats) > 1 and wish.detail.pop("theirs", None):
            dish = next((o for who in wish.people for _s, o in places.get(who, []) if o), None)
            wish.objects = [n for n in wish.objects if dish is not None and  # 'hers stays
                            owners.get(n) == dish] or wish.objects  # where it is': her things
        elif mine is not None and len(seats) > 1:
            _owners_said(wish, u._text, owners, places)
        if wish.continues is not None:  # whose the wish it goes on with said they are
            gone = set(wish.inherited) - set(wish.continues.objects)
            wish.objects = [o for o in wish.objects if o not in gone] or wish.objects
        if wish.detail.get("mine") and seated and seated != "front":
            # 'on my side' where the request put the speaker on a sofa along another side
            wish.kind = "end" if seated in ("left", "right") else "half"
            wish.detail.update({"side": seated, "half": seated})
        if wish.kind == "sets":  # the family's own per-person sets stay as it made them
            wish.detail["untied"] = [st for st in wish.detail["sets"] if not any(
                len(set(g.objects) & set(st)) >= 2 for g in builder.relations)]
        if wish.detail.get("whole_table"):  # what a wish puts in the middle stays there
            wish.objects = [o for o in wish.objects if o not in u.unwanted
                            and not (wish.kind == "clear_centre" and o in centred)]
        if wish.kind in ("row", "together") and len(wish.objects) > 2 and not wish.detail.get(
                "lvl"):
            riding = {g.objects[0] for g in builder.relations if g.relation == "on_top_of"
                      and set(g.objects) <= set(wish.objects)}
            if len(wish.objects) - len(riding) >= 2:  # 'every piece on one line': a fork on
                # its napkin rides on it, one place in the row
                wish.objects = [o for o in wish.objects if o not in riding]
        if wish.kind == "flipside" and wish.targets:  # the side the family does not use
            now = next((g.relation for g in builder.relations if g.relation in (
                "left_of", "right_of") and g.objects == [wish.objects[0], wish.targets[0]]), None)
            side = {"left_of": "right", "right_of": "left"}.get(now or "", "right")
            wish.kind = side if seat.edge != "back" else MIRROR[side]
        if wish.kind == "beyond" and wish.detail.get("dir") == "out" and wish.targets:
            beside = [g for g in explicit if g.relation in ("left_of", "right_of")
                      and g.objects[1] == wish.targets[0] and g.objects[0] not in wish.objects]
            side = side_of(wish.targets[0], builder.relations)  # 'further out than the
            # glass': the way the family's row runs out from the plate
            if side is None and beside:  # 'the brush right by the palette, the lipstick on
                # the outside of it': out past what a wish put beside it, that way
                side = {"left_of": "left", "right_of": "right"}[beside[0].relation]
                wish.targets = [*wish.targets, *(g.objects[0] for g in beside)]
            if side is not None:
                wish.detail["dir"] = side if seat.edge != "back" else MIRROR[side]
            if side is not None and not beside and any(
                    g.relation in ("left_of", "right_of") and wish.targets[0] in g.objects
                    for g in builder.relations):  # out along the family's row: its new end,
                wish.kind = wish.detail["dir"]  # right beside the one it passes
        if wish.kind == "end" and wish.detail.get("from") and wish.targets:
            side = end_away_from(wish.targets[0], builder.relations, seat)
            if side is not None:
                wish.detail["side"] = side
        if wish.kind in _GROUP_REGIONS and len(wish.objects) >= 2 and not wish.negated and any(
                len(g.objects) >= 2 and set(g.objects) <= set(wish.objects)
                for g in builder.relations):
            # 'my whole place setting down the left end': sent there whole, the family's
            # ties among them (the fork left of the plate) kept
            wish.detail["whole"] = True
        if wish.kind == "swap":  # each takes the other's place in the family's relations
            rels = _swap(builder, wish, _left_hand_side(ctx, seat))
            family = {g.key() for g in builder.relations}
        else:
            rels = relations_for(wish, seat, seats, dominant, places)
        placement.relations = rels
        explicit += rels
        # A wish the family's plan already holds word for word ("so I can put my keys on
        # the tray" where the family puts them there) moves nothing: the family's other
        # relations of those objects (the keys beside the remote) stay.
        if (not rels or not {g.key() for g in rels} <= family) and not _kept(wish, u._text):
            moved |= in_the_way(wish, builder.relations, seat) or set(placed_objects(wish))
        if wish.kind == "instead":  # the other leaves the place it takes
            moved |= set(wish.targets)
        if not rels and wish.kind == "sets":
            continue  # the family already lays out each set
        if not rels and wish.detail.get("where_said"):
            u.notes.append(f"{placement.text!r} is the way to the place said after it (that "
                           f"place is judged)")
        elif not rels and _judged(wish):
            # no relation says 'not in front of' or 'a bit further back': the wish's own
            # check judges grounding's candidates (``wishes.judge``), its term pulls them
            # (``grounding.wish_terms``), and what holds its object gives way to it
            why = ("the library has no relation for its negation"
                   if wish.kind == "unsupported_negation" else "no relation says it")
            u.notes.append(f"{placement.text!r} is kept as a check the layout is judged by "
                           f"({why})")
        elif not rels:
            why = ("the library has no relation for its negation"
                   if wish.kind == "unsupported_negation" else "no relation expresses it here")
            u.warnings.append(f"did not turn {placement.text!r} into relations ({why})")
    _order_free_groups(u)  # 'all three close together' where another wish orders them
    _level_rows(u, ctx.full_scene)  # 'their middles all level': centres, not bases
    kept_beside = ends_kept_beside(u, seat)  # rewrites the ends' placements
    offset_unaligns(u)
    explicit = [g for g in explicit if any(g in p.relations for p in u.placements)]
    explicit += [g for w, p in zip(u._wishes, u.placements, strict=True) if w.detail.get(
        "kept_beside") for g in p.relations if g not in explicit]
    halves = ends_beside(explicit)  # an end's edge for a thing with another beside it there
    halves.update(kept_beside)
    for placement in u.placements:
        placement.relations = [halves.get(g.key(), g) for g in placement.relations]
    explicit = [halves.get(g.key(), g) for g in explicit]
    explicit = _order_said(u._wishes, u.placements) or explicit
    explicit = _huddled(explicit, u._wishes)
    tied = [{o for g in p.relations for o in g.objects} for w, p in
            zip(u._wishes, u.placements, strict=True) if placed_objects(w)]
    wholes = [set(w.objects) for w in u._wishes if w.detail.get("whole")]
    left = {e for g in explicit if set(g.objects) & moved for e in _LEAVES.get(g.relation, ())}
    relations = override(without(builder.relations, set(u.unwanted)), moved, tied, wholes,
                         left)
    _stays_by_a_moved_thing(u, builder.relations, moved)
    relations = wide_gaps(relations, u)
    relations += depth_kept(builder.relations, relations, u)
    relations = first_beside(relations, u, seat)
    level = [set(w.objects) for w in u._wishes if w.kind == "row" and (
        w.detail.get("lvl") or w.detail.get("own"))]
    relations = among(relations, [set(w.objects) for w in u._wishes
                                  if w.kind in ARRANGES_GROUP and len(w.objects) > 1
                                  and not any(set(w.objects) <= s for s in level)])
    # (things said level, or kept in their own line, keep the family's order across: the
    # wish says only their depth, or that the line stays)
    relations = along_depth(relations, u._wishes, seat)
    relations = _huddled(relations, u._wishes)
    relations = _make_room(relations, explicit, ctx.full_scene, u)
    if u.unwanted:  # together, so that many share the clearest places
        relations += relations_for(Wish("aside", list(u.unwanted), "", (0, 0)), seat, seats,
                                   dominant)
        u.notes.append(f"not wanted, moved out of the way: {', '.join(u.unwanted)}")
    seen, merged = set(), []
    for g in relations + explicit:
        if g.key() not in seen:
            seen.add(g.key())
            merged.append(g)
    library = get_registry().relations
    missing = sorted({g.relation for g in merged if g.relation not in library})
    if missing:
        u.warnings.append("relations asked for but not installed: " + ", ".join(missing))
    merged = [g for g in merged if g.relation in library]
    kept, dropped = resolve_contradictions(merged, ctx.full_scene, library, explicit)
    asked = {g.key() for g in explicit}
    for d in dropped:
        text = f"{d['relation'][0]}({', '.join(d['relation'][1:])})"
        if GroundRelation(relation=d["relation"][0], objects=d["relation"][1:]).key() in asked:
            u.warnings.append(f"your wish {text} cannot hold with the rest and was dropped: "
                              f"{d['why']}")
        u.notes.append(f"dropped {text} ({d['level']}): {d['why']}")
    _family_taken_away(u, own, kept, explicit)
    _account(u, ctx)
    wishes = [p for w in u._wishes for p in predicates.of_wish_apiece(w, seat, places)]
    wishes += predicates.of_unwanted(u, seats)
    wishes += predicates.of_people(u, seat, seats, ctx.scene, ctx.catalog,
                                   list(anchors or []))
    warnings = list(u.warnings) + [f"{o}: placed by the family's fallback rule (no rule "
                                   "knows it)" for o in builder.fallback
                                   if not any(w.startswith(f"{o}:") for w in u.warnings)]
    plan = builder.build(planner)
    request = written(u, seats, ctx.keywords)
    return plan.model_copy(update={"relations": kept, "explicit": explicit,
                                   "relaxed": dropped, "warnings": warnings,
                                   "wishes": wishes, "request": request,
                                   "understanding": {**u.model_dump(),
                                                     "seats": [_seat(s) for s in seats]},
                                   "notes": [*plan.notes, *u.notes]})


#: Relations that place their first object beside, on or by their second (the reference).
_BESIDE_REFERENCE = {"left_of", "right_of", "on_top_of", "centered"}


def _stays_by_a_moved_thing(u: Understanding, defaults: list[GroundRelation],
                            moved: set[str]) -> None:
    """'Could the vase go to the right end? The candles can stay put': a thing said to stay
    that the family places by a thing a wish moves cannot stay where the family put it by
    that thing; it is judged where the family's other relations put it, and the warning
    says so (not a silent 'held')."""
    for w in u._wishes:
        if w.kind != "stay" or w.negated:
            continue
        by = sorted({g.objects[1] for g in defaults if g.relation in _BESIDE_REFERENCE
                     and len(g.objects) == 2 and g.objects[0] in w.objects
                     and g.objects[1] in moved and g.objects[1] not in w.objects})
        if by:
            u.warnings.append(f"{w.text!r}: the family places {', '.join(w.objects)} by "
                              f"{', '.join(by)}, which a wish moves; judged where the family's "
                              "other relations put them")


def _owners(relations: list[GroundRelation], anchors: list[str]) -> dict[str, str]:
    """Each object's place: the anchor (the dish at a seat) the family's relations tie it to
    most closely (a breadth-first walk from every anchor at once, never through another)."""
    graph: dict[str, set[str]] = {}
    for g in relations:
        for a in g.objects:
            graph.setdefault(a, set()).update(o for o in g.objects if o != a)
    owner = {a: a for a in anchors}
    frontier = list(anchors)
    while frontier:
        step = []
        for node in frontier:
            for nxt in sorted(graph.get(node, ())):
                if nxt not in owner:
                    owner[nxt] = owner[node]
                    step.append(nxt)
        frontier = step
    return owner


#: Whose a thing is, said before it: 'my', 'my guest's', 'his', 'the kid's'.
_OWNER = r"\b(?:(?P<my>my)|(?:my|our|the) (?P<who>[a-z]+)'s|(?P<pron>his|her|their))"
_WHOSE = _OWNER + r"\s+$"
_CHILD_WORDS = r"kid|child|son|daughter|baby|toddler|boy|girl|grandson|granddaughter"


def _owners_said(wish: Wish, text: str, owners: dict[str, str],
                 places: dict[str, list[tuple[Seat, str | None]]]) -> None:
    """'put *my* spoon behind *my* plate', '*my guest's* plate on the right' at a table for
    two or more: of the things the words name, those of the person said (the ones the
    family ties to that person's dish)."""
    start, end = wish.span

    def dish(m: re.Match | None) -> str | None:
        if m is None:
            return None
        if m.group("pron") and wish.people:  # 'his': the person the wish is about
            who = wish.people[0]
        else:
            who = "speaker" if m.group("my") else (
                "child" if re.fullmatch(_CHILD_WORDS, m.group("who") or "") else "other")
        return next((o for _s, o in places.get(who, []) if o), None)

    def theirs(names: list[str], anchor: str | None) -> list[str]:
        own = [n for n in names if anchor is not None and owners.get(n) == anchor]
        return own if own and len(own) < len(names) else names

    said = re.search(_WHOSE, text[max(0, start - 24):start]) or re.match(
        r"(?:all (?:of )?|every (?:single )?(?:piece|item|bit|thing|part) of )?" + _OWNER,
        wish.text)  # ('*my* fork', 'all *her* bits', 'every piece of *his* setting')
    wish.objects = theirs(list(wish.objects), dish(said))
    inner = [m for m in re.finditer(_OWNER + r"\s+", text[start:end]) if m.start() > 0]
    if wish.detail.pop("each_theirs", None):  # 'between my plate and hers': both stay
        inner = []
    if wish.targets and inner:  # 'her napkin on her plate': the last said before the target
        m = inner[-1]
        anchor = dish(m)
        own = {owners[n] for n in wish.objects if n in owners}
        if m.group("pron") and not wish.people and len(own) == 1:  # the same person's as
            anchor = own.pop()  # the thing's own (when the thing is one person's)
        wish.targets = theirs(list(wish.targets), anchor)


def _handed_person(wish: Wish, u: Understanding, places: dict, owners: dict[str, str]
                   ) -> None:
    """'Dad's a leftie so his things go on the other side': the person of that hand (the
    reading names them by the hand), and of the things the words name, theirs."""
    said = next((w for w in wish.people if w in ("left_handed", "right_handed")), None)
    if said is None:
        return
    hand = said.split("_")[0]
    speaker = u.speaker_index or 0
    named = [p.name for i, p in enumerate(u.persons) if p.handedness == hand and i != speaker]
    named += [p.name for p in u.persons if p.handedness == hand]
    wish.people = [named[0]] if named else ["other"]
    dish = next((o for _s, o in places.get(wish.people[0], []) if o), None)
    own = [n for n in wish.objects if owners.get(n) == dish]
    if dish is not None and own:
        wish.objects = own


def _account(u: Understanding, ctx: RuleContext) -> None:
    """Every clause read by something, or a warning quoting it."""
    terms: dict[str, str] = {}
    for e in ctx.catalog.entries:
        for term in (e.category, *e.aliases):
            terms.setdefault(term.replace("_", " "), e.category)
    present = set()
    for o in ctx.full_scene.objects:
        entry = ctx.catalog.find(o.name)
        present |= {o.category, entry.category if entry else o.category}
    with using(ctx.vocabulary):
        readings, warnings = account(u._text, u._clauses, u._groups, u._read_wishes,
                                     clause_readers(u), ctx.keywords, terms, present,
                                     set(u.unwanted), negated_spans(u._text), u._replaced)
    u.clauses = readings
    u.warnings += [w for w in warnings if w not in u.warnings]


def _seat(seat: Seat) -> dict:
    """A seat as the understanding shows it (the viewer draws these)."""
    return {"label": seat.label, "edge": seat.edge, "offset": round(float(seat.offset), 4),
            "point": [round(float(v), 4) for v in seat.point],
            "forward": [float(v) for v in seat.forward], "handedness": seat.handedness}
