"""Tidiness preferences learnt from people's layouts: the family's own example layouts.

Why: hand rules tuned on the dev cases kept 92 % of the authors' relations there and 86 % on
cases they were not tuned to. The examples are layouts people made; what holds between
neighbouring objects in them (the napkin left of the plate, the lipstick level with the
palette) is how such a table is kept tidy, whatever rule was written. For a request:

1. the examples most like it (the share of its objects' categories they hold, ``similarity``);
2. the relations that hold in each between neighbours, read by the authors' rules
   (``evaluation.authors.extract``: our own reading of their classifier, independent of the
   relation plugins);
3. mapped onto the request's objects category by category, in name order;
4. kept where every chosen example agrees, and asked for as preferences: the plan records
   them with source ``tidiness``, the lowest rank, so any family default or wish wins where
   they cannot all hold (``planning.relax``), and one that fails grounding is dropped first.

An example can be held out (``exclude``), so a layout is never judged by preferences taken
from itself (``benchmarks.faithful --tidiness``). They are off unless asked for
(``holding_out``): measured, they did not beat the family's rules (``HELD_OUT``).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar

from setitup.models import Example, GroundRelation, Plan, Scene, natural_key

#: The relations taken: those between two neighbours that say how a group is kept. Regions
#: and edges are the family's functional rules' to decide; symmetries about the table and
#: lines are where a whole layout went, not how two things belong together.
TAKEN = ("left_of", "right_of", "horizontally_aligned", "vertically_aligned", "on_top_of",
         "centered")
#: Two objects are neighbours when their boxes are this close (table units): the authors'
#: own "immediately beside" gap (``evaluation.authors.Rules.close_gap``).
NEIGHBOURS = 0.3
#: Examples taken: the most similar ones, at least this similar.
TOP, MIN_SIMILARITY = 2, 0.6
#: None: no preferences (the default); else the examples held out of them (their indices):
#: what an evaluation sets so a layout is not judged by what it taught (``holding_out``).
#: Off by default because, measured, they change little: ``benchmarks.faithful --tidiness``
#: kept 92.4 % of the authors' relations on the dev cases against 92.7 % without (seeds 0
#: and 1), and 95.1 % against 94.8 % on the examples, each held out of its own
#: (docs/results/tidiness.txt).
HELD_OUT: ContextVar[frozenset[int] | None] = ContextVar("setitup_tidiness_held_out",
                                                          default=None)


@contextmanager
def holding_out(indices: Iterable[int] | None) -> Iterator[None]:
    """Within: the offline planner adds preferences from every example but ``indices``
    (``()``: from all of them; None: none)."""
    token = HELD_OUT.set(None if indices is None else frozenset(indices))
    try:
        yield
    finally:
        HELD_OUT.reset(token)


def similarity(scene: Scene, example: Scene) -> float:
    """The share of the request's objects whose category the example holds as often."""
    want, have = Counter(o.category for o in scene.objects), Counter(
        o.category for o in example.objects)
    return sum(min(n, have[c]) for c, n in want.items()) / max(1, len(scene.objects))


def mapping(example: Scene, scene: Scene) -> dict[str, str]:
    """Example object -> request object, category by category in name order."""
    out: dict[str, str] = {}
    for category in {o.category for o in example.objects}:
        ours = sorted((o.name for o in scene.objects if o.category == category), key=natural_key)
        theirs = sorted((o.name for o in example.objects if o.category == category),
                        key=natural_key)
        out.update(zip(theirs, ours, strict=False))
    return out


def _neighbours(scene: Scene, a: str, b: str) -> bool:
    from setitup.geometry import separation

    index = scene.index()
    sizes, poses = scene.sizes(), scene.poses()
    depth, _axis = separation(sizes[index[a]], poses[index[a]], sizes[index[b]],
                              poses[index[b]])
    return float(depth) > -NEIGHBOURS


def preferences(examples: Iterable[Example], scene: Scene, exclude: Iterable[int] = ()
                ) -> list[GroundRelation]:
    """The relations the examples most like ``scene`` agree on, on ``scene``'s objects."""
    from setitup.evaluation.authors import extract

    held_out = set(exclude)
    pool = [ex for i, ex in enumerate(examples, 1) if (ex.index or i) not in held_out]
    ranked = sorted(pool, key=lambda ex: -similarity(scene, ex.scene))
    chosen = [ex for ex in ranked[:TOP] if similarity(scene, ex.scene) >= MIN_SIMILARITY]
    votes: Counter[tuple[str, tuple[str, ...]]] = Counter()
    for ex in chosen:
        names = mapping(ex.scene, scene)
        found = set()
        for relation, objects in extract(ex.scene):
            if relation not in TAKEN or not all(o in names for o in objects):
                continue
            if not _neighbours(ex.scene, *objects):
                continue
            found.add((relation, tuple(names[o] for o in objects)))
        votes.update(found)
    return [GroundRelation(relation=r, objects=list(objs))
            for (r, objs), n in sorted(votes.items()) if chosen and n == len(chosen)]


def with_preferences(plan: Plan, examples: list[Example], scene: Scene, library,
                     exclude: Iterable[int] = ()) -> Plan:
    """``plan`` with the examples' preferences added under everything it asks: none on an
    object the user placed or does not want, none the library lacks or the plan already
    has; contradictions resolved, lowest rank first."""
    from setitup.planning.relax import resolve_contradictions

    placed = {o for g in plan.explicit for o in g.objects}
    unwanted = set((plan.understanding or {}).get("unwanted") or [])
    have = {g.key() for g in plan.relations}
    prefs = [g for g in preferences(examples, scene, exclude)
             if g.relation in library and g.key() not in have
             and not set(g.objects) & (placed | unwanted)]
    if not prefs:
        return plan
    sources = {**plan.sources, **{str(g): "tidiness" for g in prefs}}
    kept, dropped = resolve_contradictions([*plan.relations, *prefs], scene, library,
                                           plan.explicit, sources=sources)
    kept_prefs = [g for g in prefs if g in kept]
    return plan.model_copy(update={
        "relations": kept, "sources": {**plan.sources,
                                       **{str(g): "tidiness" for g in kept_prefs}},
        "relaxed": [*plan.relaxed, *dropped],
        "notes": [*plan.notes, f"tidiness: {len(kept_prefs)} preference(s) from the "
                               "family's most similar example layouts"]})
