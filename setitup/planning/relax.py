"""Which relations give way first when a plan cannot be met, and the plan's self-check.

Every relation has a source and a rank. The source says who wanted it: a tidiness
preference (from people's layouts), a family default (its rule program), or the user (a
wish read from the request, or a relation asked for by name). Within a source the kind says
what a person notices: an alignment or a symmetry missed makes a table less tidy; a region
missed puts a thing in an odd place; a functional relation missed (a fork on the wrong side,
a cup off its tray) makes it wrong. Each relation type says which kind it is
(``RelationInfo.kind``), so a plugin's relation gives way like a built-in one. The rank is
source first, kind second: any family default gives way before the user's wish, and a
default that keeps a wish from holding is dropped, never the wish.
"""

from __future__ import annotations

from collections.abc import Iterable

from setitup.models import GroundRelation, Scene

LEVELS = ("aesthetic", "region", "functional", "explicit")
#: Where a relation came from, lowest rank first.
SOURCES = ("tidiness", "default", "wish", "explicit")
_KINDS = LEVELS[:3]


def level(g: GroundRelation, library, explicit: set[str] = frozenset()) -> int:
    """0 aesthetic, 1 region, 2 functional (the relation type's ``kind``; a name the library
    lacks counts as a region), 3 asked for by the user."""
    if str(g) in explicit:
        return 3
    return _kind(g, library)


def _kind(g: GroundRelation, library) -> int:
    relation = library.get(g.relation)
    return _KINDS.index(relation.info.kind) if relation is not None else 1


def source(g: GroundRelation, explicit: set[str] = frozenset(),
           sources: dict[str, str] | None = None) -> str:
    """Who wanted ``g``: the plan's record (``Plan.sources``), else the user where it is
    among the ``explicit`` relations, else the family."""
    said = (sources or {}).get(str(g))
    if said in SOURCES:
        return said
    return "wish" if str(g) in explicit else "default"


def rank(g: GroundRelation, library, explicit: set[str] = frozenset(),
         sources: dict[str, str] | None = None) -> int:
    """0 (a tidiness alignment) to 6 (the user's): three kinds within tidiness and within the
    defaults; a wish and a relation asked for by name share rank 6 whatever their kind (of
    two wishes that contradict, the one said later gives way, not the one of a lesser kind)."""
    said = SOURCES.index(source(g, explicit, sources))
    return 6 if said >= 2 else said * 3 + _kind(g, library)


def resolve_contradictions(relations: list[GroundRelation], scene: Scene, library,
                           explicit: Iterable[GroundRelation] = (), max_rounds: int = 20,
                           sources: dict[str, str] | None = None
                           ) -> tuple[list[GroundRelation], list[dict]]:
    """Drop the lowest-ranked relation of each contradiction the static checker finds,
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
        victim = _victim(keep, involved, problem.relations, scene, library, asked, sources)
        keep.remove(victim)
        dropped.append(_dropped(victim, library, asked, sources, problem.message))
    return keep, dropped


#: How many of a contradiction's relations are tried on their own before the lowest rank
#: goes (each try re-runs the static check).
MAX_PROBES = 8


def _victim(keep: list[GroundRelation], involved: list[GroundRelation], problem: list[str],
            scene: Scene, library, asked: set[str], sources: dict[str, str] | None
            ) -> GroundRelation:
    """What gives way in one contradiction: lowest rank first, but only a relation whose
    going ends the contradiction (the checker names every relation on the objects it found
    stuck: of a cup asked off the tray and kept on it by a default, the default goes, not
    the tray's alignments that the contradiction merely includes); failing any, the lowest
    ranked."""
    from setitup.planning.checks import contradictions

    order = sorted(involved, key=lambda g: (rank(g, library, asked, sources),
                                            -involved.index(g)))
    for g in order[:MAX_PROBES]:
        if rank(g, library, asked, sources) >= 6:  # the user's: never given way to probe
            break
        rest = [r for r in keep if r is not g]
        left = set(problem) - {str(g)}
        if not any(set(p.relations) <= left for p in contradictions(rest, scene, library)):
            return g
    return order[0]


def _stands_on(g: GroundRelation, wished: set[str], library) -> bool:
    """Does ``g`` stack one object on one of ``wished`` (``Relation.stacks``: upper, lower)?"""
    relation = library.get(g.relation)
    stacks = getattr(relation, "stacks", None)
    return stacks is not None and g.objects[stacks[1]] in wished and \
        g.objects[stacks[0]] not in wished


def relax_failed(relations: list[GroundRelation], failed: list[GroundRelation],
                 colliding: set[str], library, explicit: Iterable[GroundRelation] = (),
                 max_level: int = 1, areas: dict[str, float] | None = None,
                 sources: dict[str, str] | None = None,
                 near: dict[str, set[str]] | None = None, unmet: set[str] = frozenset(),
                 held: set[str] = frozenset()) -> tuple[list[GroundRelation], list[dict]]:
    """After a grounding that left ``failed`` relations unmet (or objects colliding, or
    wishes not held: ``unmet`` names the objects of a wish checked and not held, and those
    a wish names that collide or overhang; they count where no wish's relation failed),
    what gives way, lowest rank first (``rank``):

    1. where a wish failed, every failed default and preference on the wish's objects: they
       kept it from holding (the perfume kept right of the mirror the user sent to the left
       end), whatever their kind; where only the wish's own check failed (``unmet``), the
       lowest-ranked defaults on those objects alone, which held them where it did not
       hold (the tray kept central that was asked clear of the edges); failing those, the
       defaults that tie other objects to the wish's (the serum kept left of the mirror);
       failing those, the region and tidiness relations of the objects the layout put
       against the wish's (``near``: the objects each touches), which held them where the
       wish needed room (the monitor kept central where the keyboard was asked to the back);
       failing those, the defaults on the wish's objects alone that held (the monitor kept
       at the back edge where the lamp was asked behind it);
    2. else the failed defaults on a wish's own objects alone, where the wish held (a wish
       of relations, or one judged by its own check, ``held``): they could not hold with it
       (the monitor kept at the back edge, the lamp asked and put behind it; the jewellery
       box kept at the left edge that nothing is to be within 15 cm of);
       failing those, the failed defaults of objects the layout put against a wish's
       objects (``near``),
       whatever their kind: they stand in the wish's way (the candle kept right of the vase
       where the magazines were asked);
    3. else the failed preferences, and the failed defaults up to ``max_level`` (by default
       aesthetic and region relations only: a fork is never moved off its side to make a
       layout pass);
    4. else, with objects colliding, the aesthetic relations of colliding objects, and
       failing those the region relations of the smallest colliding object (``areas``: its
       footprint), which is then free to move out of the way: objects collide where the
       regions asked of them leave no room for both squarely (the grounding turns nothing
       to make room: ``grounding.report.ASKEW``).

    The user's wishes never give way here."""
    explicit = list(explicit)
    asked = {str(g) for g in explicit}

    def given(g: GroundRelation) -> bool:
        return str(g) not in asked

    # a wish's own failed relations say which of its objects are stuck; failing any, the
    # objects of the wishes checked and not held (every relation holding, the wish not)
    wished = {o for g in failed if not given(g) for o in g.objects}
    checked = not wished  # only the wish's own check failed: every relation held
    wished = wished or set(unmet)
    pool = [g for g in failed if given(g) and set(g.objects) & wished]
    why = f"it kept your wish on {', '.join(sorted(wished))} from holding"
    if pool:  # all of them: each stands in the wish's way
        return ([g for g in relations if g not in pool],
                [_dropped(g, library, asked, sources, why) for g in pool])
    own = [g for g in relations if given(g) and set(g.objects) <= wished] if checked else []
    if own:  # what holds the wish's objects where they stand, lowest rank first
        lowest = min(rank(g, library, asked, sources) for g in own)
        victims = [g for g in own if rank(g, library, asked, sources) == lowest]
        why = f"it held {', '.join(sorted(wished))} where your wish on them did not hold"
        return ([g for g in relations if g not in victims],
                [_dropped(g, library, asked, sources, why) for g in victims])
    ties = [g for g in relations if given(g) and len(g.objects) > 1
            and set(g.objects) & wished and not set(g.objects) <= wished]
    # what stands on a wish's object goes where it goes and is never in its way: its tie is
    # given up last (the keys stay on the tray the user moved)
    carried = [g for g in ties if _stands_on(g, wished, library)]
    ties = [g for g in ties if g not in carried]
    if ties:  # what ties other things to the wish's objects: the tie goes, not the wish;
        # lowest rank first, so the keys stay on the tray an alignment kept from moving
        lowest = min(rank(g, library, asked, sources) for g in ties)
        ties = [g for g in ties if rank(g, library, asked, sources) == lowest]
        why = f"it tied {', '.join(sorted(wished))} where your wish did not hold"
        return ([g for g in relations if g not in ties],
                [_dropped(g, library, asked, sources, why) for g in ties])
    against = {o for w in wished for o in (near or {}).get(w, ())} - wished
    if against:  # lowest rank first: their tidiness, then regions, then the rest
        pool = [g for g in relations if given(g) and set(g.objects) <= against]
        why = (f"it held {', '.join(sorted({o for g in pool for o in g.objects}))} where "
               f"your wish on {', '.join(sorted(wished))} needed room")
    if not pool and carried:  # what stands on a wish's object, last of what ties it
        pool = carried
        why = f"it tied {', '.join(sorted(wished))} where your wish did not hold"
    if not pool and wished and not checked:  # the wish's own objects' places, held
        pool = [g for g in relations if given(g) and set(g.objects) <= wished]
        why = f"it held {', '.join(sorted(wished))} where your wish on them did not hold"
    wanted = {o for g in explicit for o in g.objects} | set(held)
    if not pool:  # a failed default on a wish's own objects, the wish held: it gives way
        pool = [g for g in failed if given(g) and set(g.objects) <= wanted]
        why = (f"it could not hold with your wish on "
               f"{', '.join(sorted({o for g in pool for o in g.objects} & wanted))}")
    if not pool:  # a failed default tying a wish's own object to another thing (a candle
        # kept beside the vase, the wish keeping it from the magazines, held): the tie goes
        pool = [g for g in failed if given(g) and len(g.objects) > 1 and set(g.objects) &
                {o for e in explicit for o in e.objects[:1]}]
        why = (f"it tied {', '.join(sorted({o for g in pool for o in g.objects} & wanted))} "
               f"where your wish on them held")
    if not pool:  # a failed default of things the layout put against a wish's: in its way
        blocking = {o for g in failed if given(g) for o in g.objects
                    if (near or {}).get(o, set()) & wanted} - wanted
        pool = [g for g in failed if given(g) and set(g.objects) & blocking]
        why = (f"it held {', '.join(sorted(blocking))} in the way of your wish on "
               f"{', '.join(sorted({w for o in blocking for w in (near or {})[o] & wanted}))}")
    if not pool:
        pool = [g for g in failed if given(g) and (
            level(g, library, asked) <= max_level or source(g, asked, sources) == "tidiness")]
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
            others = sorted(colliding - {smallest})
            why = (f"{smallest} collided with {', '.join(others)} where its regions left no "
                   "room for both squarely" if others else
                   f"{smallest} was pushed off the table where its regions left it no room")
    if not pool:
        return relations, []
    lowest = min(rank(g, library, asked, sources) for g in pool)
    victims = {str(g) for g in pool if rank(g, library, asked, sources) == lowest}
    kept = [g for g in relations if str(g) not in victims]
    return kept, [_dropped(g, library, asked, sources, why)
                  for g in relations if str(g) in victims]


def for_a_wish(relaxed: list[dict]) -> bool:
    """Did anything give way so that a wish could hold? (``relax_failed``'s reasons for
    those all name 'your wish'.)"""
    return any("your wish" in r.get("why", "") for r in relaxed)


def _dropped(g: GroundRelation, library, asked: set[str], sources: dict[str, str] | None,
             why: str) -> dict:
    """What the report says of a relation that gave way (``document.Relaxed``)."""
    return {"relation": g.model_dump(), "level": LEVELS[level(g, library, asked)],
            "source": source(g, asked, sources), "rank": rank(g, library, asked, sources),
            "why": why}
