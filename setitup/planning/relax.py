"""Which relations give way first when a plan cannot be met, and the plan's self-check.

Priorities follow what a person notices: an alignment or a symmetry missed makes a table less
tidy; a region missed puts a thing in an odd place; a functional relation missed (a fork on the
wrong side, a cup off its tray, a plate away from its diner's edge) makes it wrong. Each
relation type says which it is (``RelationInfo.kind``), so a plugin's relation gives way like a
built-in one. Relations the user asked for explicitly give way last of all.
"""

from __future__ import annotations

from collections.abc import Iterable

from setitup.models import GroundRelation, Scene

LEVELS = ("aesthetic", "region", "functional", "explicit")


def level(g: GroundRelation, library, explicit: set[str] = frozenset()) -> int:
    """0 aesthetic, 1 region, 2 functional (the relation type's ``kind``; a name the library
    lacks counts as a region), 3 asked for by the user."""
    if str(g) in explicit:
        return 3
    relation = library.get(g.relation)
    return LEVELS.index(relation.info.kind) if relation is not None else 1


def resolve_contradictions(relations: list[GroundRelation], scene: Scene, library,
                           explicit: Iterable[GroundRelation] = (), max_rounds: int = 20
                           ) -> tuple[list[GroundRelation], list[dict]]:
    """Drop the lowest-priority relation of each contradiction the static checker finds,
    until none is left. Returns the kept relations and what was dropped, and why."""
    from setitup.planning.checks import contradictions

    keep = list(relations)
    asked = {str(g) for g in explicit}
    dropped: list[dict] = []
    for _ in range(max_rounds):
        problems = contradictions(keep, scene, library)
        if not problems:
            break
        problem = problems[0]
        involved = [g for g in keep if str(g) in set(problem.relations)]
        if not involved:
            break
        victim = min(involved, key=lambda g: (level(g, library, asked), -involved.index(g)))
        keep.remove(victim)
        dropped.append({"relation": victim.model_dump(),
                        "level": LEVELS[level(victim, library, asked)], "why": problem.message})
    return keep, dropped


def relax_failed(relations: list[GroundRelation], failed: list[GroundRelation],
                 colliding: set[str], library, explicit: Iterable[GroundRelation] = (),
                 max_level: int = 1, areas: dict[str, float] | None = None
                 ) -> tuple[list[GroundRelation], list[dict]]:
    """After a grounding that left ``failed`` relations unmet (or objects colliding): drop the
    failed relations of the lowest priority level present, up to ``max_level`` (by default
    aesthetic and region relations only: a fork is never moved off its side to make a layout
    pass), or, when nothing droppable failed, the aesthetic relations of colliding objects,
    and failing those the region relations of the smallest colliding object (``areas``: its
    footprint), which is then free to move out of the way: objects collide where the
    regions asked of them leave no room for both squarely (the grounding turns nothing to
    make room: ``grounding.report.ASKEW``)."""
    asked = {str(g) for g in explicit}
    pool = [g for g in failed if level(g, library, asked) <= max_level]
    why = "unmet after grounding"
    if not pool and colliding:
        pool = [g for g in relations
                if level(g, library, asked) == 0 and set(g.objects) & colliding]
        pool = [g for g in pool if str(g) not in {str(f) for f in failed}] or pool
        why = f"its objects collided after grounding ({', '.join(sorted(colliding))})"
        if not pool and areas is not None and max_level >= 1:
            smallest = min(colliding, key=lambda o: (areas.get(o, 0.0), o))
            pool = [g for g in relations if level(g, library, asked) == 1
                    and g.objects == [smallest]]
            why = (f"{smallest} collided with {', '.join(sorted(colliding - {smallest}))} "
                   "where its regions left no room for both squarely")
    if not pool:
        return relations, []
    lowest = min(level(g, library, asked) for g in pool)
    victims = {str(g) for g in pool if level(g, library, asked) == lowest}
    kept = [g for g in relations if str(g) not in victims]
    return kept, [{"relation": g.model_dump(), "level": LEVELS[lowest], "why": why}
                  for g in relations if str(g) in victims]
