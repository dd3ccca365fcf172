"""The frame every offline rule program shares: read the request, give unknown objects a
role, take unwanted objects out, and at the end lay the user's wishes over the family's
defaults and clear the contradictions (the rule planner's self-check).

A family's rule program calls ``read_request`` first, runs its sketch functions on
``context.scene`` (the objects the user wants) with ``context.catalog`` (extended with the
unknown objects), and hands its ``PlanBuilder`` to ``finish`` with the user's seat.
"""

from __future__ import annotations

from dataclasses import dataclass

from setitup.family import Catalog
from setitup.functionality import Seat
from setitup.models import GroundRelation, Plan, Scene
from setitup.planning.builder import PlanBuilder
from setitup.planning.objects import resolve_unknown
from setitup.planning.placements import override, placed_objects, relations_for, without
from setitup.planning.relax import resolve_contradictions
from setitup.planning.understanding import Understanding, understand


def _make_room(relations: list[GroundRelation], explicit: list[GroundRelation], scene: Scene,
               u: Understanding) -> list[GroundRelation]:
    """An object the user puts on B takes B's place for what the family had put there when
    both do not fit (the spoon on the napkin moves the fork off it, beside the napkin on the
    side the napkin lies)."""
    sizes = {o.name: o.size[0] * o.size[1] for o in scene.objects}
    out = list(relations)
    for wish in explicit:
        if wish.relation != "on_top_of":
            continue
        a, b = wish.objects
        for g in [g for g in out if g.relation == "on_top_of" and g.objects[1] == b
                  and g.objects[0] != a]:
            x = g.objects[0]
            if sizes.get(a, 0) + sizes.get(x, 0) <= sizes.get(b, 0):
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

    @property
    def text(self) -> str:
        """The request with negated phrases and placement clauses blanked (for keywords)."""
        return self.understanding.positive


def read_request(instruction: str, scene: Scene, catalog: Catalog, max_people: int = 12
                 ) -> RuleContext:
    u = understand(instruction, scene, catalog, max_people)
    extended, roles, said, unsure = resolve_unknown(scene, catalog, instruction)
    u.roles = roles
    u.notes += said
    u.warnings += unsure
    wanted = [o for o in scene.objects if o.name not in set(u.unwanted)]
    if len(wanted) == len(scene.objects) or not wanted:
        kept = scene
    else:
        kept = scene.model_copy(update={"objects": wanted})
    return RuleContext(u, extended, kept, scene)


def finish(builder: PlanBuilder, ctx: RuleContext, seat: Seat, seats: list[Seat],
           dominant: str, planner: str = "offline") -> Plan:
    """The family's relations with the user's placements laid over them, unwanted objects
    out of the way, contradictions resolved (lowest priority first); the plan records the
    understanding, the warnings and what was dropped."""
    from setitup.registry import get_registry

    u = ctx.understanding
    explicit, moved = [], set()
    raw = u._raw_placements
    for item, placement in zip(raw, u.placements, strict=True):
        rels = relations_for(item, seat, seats, dominant)
        placement.relations = rels
        explicit += rels
        moved |= set(placed_objects(item))
        if not rels:
            u.warnings.append(f"did not turn {placement.text!r} into relations")
    relations = override(without(builder.relations, set(u.unwanted)), moved)
    relations = _make_room(relations, explicit, ctx.full_scene, u)
    for name in u.unwanted:
        relations += relations_for({"kind": "away", "a": [name], "b": []}, seat, seats,
                                   dominant)
    if u.unwanted:
        u.notes.append(f"not wanted, moved out of the way: {', '.join(u.unwanted)}")
    seen, merged = set(), []
    for g in relations + explicit:
        if g.key() not in seen:
            seen.add(g.key())
            merged.append(g)
    library = get_registry().relations
    merged = [g for g in merged if g.relation in library]
    kept, dropped = resolve_contradictions(merged, ctx.full_scene, library, explicit)
    for d in dropped:
        u.notes.append(f"dropped {d['relation'][0]}({', '.join(d['relation'][1:])}) "
                       f"({d['level']}): {d['why']}")
    warnings = list(u.warnings) + [f"{o}: placed by the family's fallback rule (no rule "
                                   "knows it)" for o in builder.fallback
                                   if not any(w.startswith(f"{o}:") for w in u.warnings)]
    plan = builder.build(planner)
    return plan.model_copy(update={"relations": kept, "explicit": explicit,
                                   "relaxed": dropped, "warnings": warnings,
                                   "understanding": {**u.model_dump(),
                                                     "seats": [_seat(s) for s in seats]},
                                   "notes": [*plan.notes, *u.notes]})


def _seat(seat: Seat) -> dict:
    """A seat as the understanding shows it (the viewer draws these)."""
    return {"label": seat.label, "edge": seat.edge, "offset": round(float(seat.offset), 4),
            "point": [round(float(v), 4) for v in seat.point],
            "forward": [float(v) for v in seat.forward], "handedness": seat.handedness}
