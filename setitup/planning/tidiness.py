"""Tidiness preferences learnt from people's layouts: the family's examples and dev cases.

Why: hand rules tuned on the dev cases kept 92 % of the authors' relations there and 86 % on
cases they were not tuned to. The examples are layouts people made; what holds between
neighbouring objects in them (the napkin left of the plate, the lipstick level with the
palette) is how such a table is kept tidy, whatever rule was written. The family ships two
kinds of such layouts, its few-shot examples and its dev cases' reference layouts
(``people_layouts``). For a request:

1. the layouts most like it (the share of its objects' categories they hold, ``similarity``),
   those laid out as the plan lays this request first (``agreement``: the share of the plan's
   relations that hold in them; two places side by side are not learnt from two across);
2. the relations that hold in each between neighbours, read by the authors' rules
   (``evaluation.authors.extract``: our own reading of their classifier, independent of the
   relation plugins);
3. mapped onto the request's objects: a name both have to itself, the rest category by
   category in name order;
4. kept where every chosen layout that holds all its objects agrees (a layout without
   chopsticks has no say on them), and asked for as preferences: the plan records
   them with source ``tidiness``, the lowest rank, so any family default or wish wins where
   they cannot all hold (``planning.relax``), and one that fails grounding is dropped first.

A layout can be held out (``exclude``), so a case is never judged by preferences taken from
its own reference (``benchmarks.faithful --tidiness``). ``instead`` asks them in place of the
family's own aesthetic relations on the objects the chosen layouts hold (``spoken_for``), with
the line and table symmetries too: whether what is learnt from the layouts can stand for the
hand rules on cases it did not see. Where no layout holds a thing (the party's drinks), the
rules keep it. They are off
unless asked for (``holding_out``): measured, they did not beat the family's rules
(``HELD_OUT``).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar

from setitup.models import GroundRelation, Plan, Scene, natural_key

#: The relations taken: those between two neighbours that say how a group is kept. Regions
#: and edges are the family's functional rules' to decide; symmetries about the table and
#: lines are where a whole layout went, not how two things belong together.
TAKEN = ("left_of", "right_of", "horizontally_aligned", "vertically_aligned", "on_top_of",
         "centered")
#: Taken besides, where the preferences stand instead of the family's own aesthetic rules
#: (``instead``): the line symmetries and, between any two objects, the table's symmetries,
#: which those rules would otherwise have asked.
INSTEAD_TAKEN = ("vertical_line_symmetry", "horizontal_line_symmetry",
                 "vertical_symmetry_on_table", "horizontal_symmetry_on_table")
#: Two objects are neighbours when their boxes are this close (table units): the authors'
#: own "immediately beside" gap (``evaluation.authors.Rules.close_gap``).
NEIGHBOURS = 0.3
#: Examples taken: the most similar ones, at least this similar.
TOP, MIN_SIMILARITY = 2, 0.6
#: None: no preferences (the default); else the layouts held out of them (their keys):
#: what an evaluation sets so a layout is not judged by what it taught (``holding_out``).
#: Off by default because, measured, they do not beat the family's rules, neither under
#: them nor instead of their aesthetic relations, on the cases held out of them
#: (``benchmarks.faithful --tidiness under|instead``; docs/results/tidiness.txt).
HELD_OUT: ContextVar[frozenset[str] | None] = ContextVar("setitup_tidiness_held_out",
                                                          default=None)
#: True: the preferences stand instead of the family's own aesthetic relations (the test of
#: whether they are learnt: docs/results/tidiness.txt), not under them.
INSTEAD: ContextVar[bool] = ContextVar("setitup_tidiness_instead", default=False)


@contextmanager
def holding_out(keys: Iterable[str] | None, instead: bool = False) -> Iterator[None]:
    """Within: the offline planner adds preferences from every layout but ``keys``
    (``people_layouts``' "example 3", "dev 2"; ``()``: from all of them; None: none), under
    the family's rules, or ``instead`` of their aesthetic relations."""
    tokens = HELD_OUT.set(None if keys is None else frozenset(keys)), INSTEAD.set(instead)
    try:
        yield
    finally:
        HELD_OUT.reset(tokens[0])
        INSTEAD.reset(tokens[1])


def similarity(scene: Scene, example: Scene) -> float:
    """The share of the request's objects whose category the example holds as often."""
    want, have = Counter(o.category for o in scene.objects), Counter(
        o.category for o in example.objects)
    return sum(min(n, have[c]) for c, n in want.items()) / max(1, len(scene.objects))


def mapping(example: Scene, scene: Scene) -> dict[str, str]:
    """Example object -> request object: a name both have maps to itself (the large perfume
    is the large perfume), the rest category by category in name order."""
    out: dict[str, str] = {}
    for category in {o.category for o in example.objects}:
        ours = sorted((o.name for o in scene.objects if o.category == category), key=natural_key)
        theirs = sorted((o.name for o in example.objects if o.category == category),
                        key=natural_key)
        same = [n for n in theirs if n in ours]
        out.update({n: n for n in same})
        out.update(zip([n for n in theirs if n not in same], [n for n in ours if n not in same],
                       strict=False))
    return out


def _neighbours(scene: Scene, a: str, b: str) -> bool:
    from setitup.geometry import separation

    index = scene.index()
    sizes, poses = scene.sizes(), scene.poses()
    depth, _axis = separation(sizes[index[a]], poses[index[a]], sizes[index[b]],
                              poses[index[b]])
    return float(depth) > -NEIGHBOURS


def people_layouts(family) -> list[tuple[str, Scene]]:
    """Every layout people made that the family ships: its examples ("example N") and its
    posed dev cases ("dev N"), by the key ``holding_out`` names them with."""
    out = [(f"example {ex.index or i}", ex.scene) for i, ex in enumerate(family.examples(), 1)]
    return out + [(f"dev {case.index}", case.scene) for case in family.dev_cases()
                  if case.scene.is_posed]


def agreement(layout: Scene, scene: Scene, anchors: frozenset) -> float:
    """The share of the plan's relations (``anchors``: their keys) on objects the layout
    holds that hold in it, its objects mapped onto the request's: how far it was laid out
    as the plan lays this one (two places side by side, or across). 1 with none to judge."""
    from setitup.evaluation.authors import _key, extract

    names = mapping(layout, scene)
    mapped = set(names.values())
    judged = {k for k in anchors if set(k[1]) <= mapped}
    if not judged:
        return 1.0
    shown = {_key(r, tuple(names[o] for o in objs)) for r, objs in extract(layout)
             if all(o in names for o in objs)}
    return len(judged & shown) / len(judged)


def _chosen(layouts: Iterable[tuple[str, Scene]], scene: Scene,
            exclude: Iterable[str] = (), anchors: frozenset = frozenset()) -> list[Scene]:
    """The layouts most like ``scene`` (``TOP``, at least ``MIN_SIMILARITY``), but those held
    out; with ``anchors`` (the plan's relations), those laid out most as the plan lays it
    first among the similar (``agreement``)."""
    held_out = set(exclude)
    pool = [layout for key, layout in layouts if key not in held_out
            and similarity(scene, layout) >= MIN_SIMILARITY]
    ranked = sorted(pool, key=lambda layout: (-round(agreement(layout, scene, anchors), 1)
                                               if anchors else 0.0, -similarity(scene, layout)))
    return ranked[:TOP]


def spoken_for(layouts: Iterable[tuple[str, Scene]], scene: Scene,
               exclude: Iterable[str] = ()) -> set[str]:
    """``scene``'s objects some chosen layout holds a counterpart of: the ones what is learnt
    can speak for (``instead`` leaves the family's aesthetic rules on the others)."""
    return {ours for layout in _chosen(layouts, scene, exclude)
            for ours in mapping(layout, scene).values()}


def preferences(layouts: Iterable[tuple[str, Scene]], scene: Scene, exclude: Iterable[str] = (),
                instead: bool = False, anchors: Iterable[GroundRelation] = ()
                ) -> list[GroundRelation]:
    """The relations the layouts most like ``scene`` agree on, on ``scene``'s objects
    (``layouts``: ``(key, posed scene)``; ``exclude``: keys held out; ``instead``: with
    ``INSTEAD_TAKEN`` too). A relation is kept where every chosen layout that holds all its
    objects shows it: a layout without chopsticks has no say on where they go."""
    from setitup.evaluation.authors import _key, extract

    keys = frozenset(_key(g.relation, tuple(g.objects)) for g in anchors)
    votes: Counter[tuple[str, tuple[str, ...]]] = Counter()
    covers: list[set[str]] = []
    for layout in _chosen(layouts, scene, exclude, keys):
        names = mapping(layout, scene)
        covers.append(set(names.values()))
        found = set()
        for relation, objects in extract(layout):
            taken = relation in TAKEN or (instead and relation in INSTEAD_TAKEN)
            if not taken or not all(o in names for o in objects):
                continue
            if relation in TAKEN and not _neighbours(layout, *objects):
                continue
            found.add((relation, tuple(names[o] for o in objects)))
        votes.update(found)
    return [GroundRelation(relation=r, objects=list(objs)) for (r, objs), n in sorted(votes.items())
            if n == sum(1 for cover in covers if set(objs) <= cover)]


def with_preferences(plan: Plan, layouts: list[tuple[str, Scene]], scene: Scene, library,
                     exclude: Iterable[str] = (), instead: bool = False) -> Plan:
    """``plan`` with the layouts' preferences added under everything it asks: none on an
    object the user does not want, none the library lacks or the plan already has;
    contradictions resolved, lowest rank first, so a wish wins over any preference it
    contradicts. A thing the user placed still belongs with its kind (the perfumes asked in
    order of size stand level with each other). ``instead``: the family's own
    aesthetic relations on the objects the layouts speak for (``spoken_for``) are taken out
    first; where no layout of people holds a thing, nothing learnt stands for the rules."""
    from setitup.planning.relax import level, resolve_contradictions

    if instead:
        asked = {str(g) for g in plan.explicit}
        spoken = spoken_for(layouts, scene, exclude)
        plan = plan.model_copy(update={"relations": [
            g for g in plan.relations if str(g) in asked or g.relation not in library
            or level(g, library, asked) > 0 or not set(g.objects) <= spoken]})

    unwanted = set((plan.understanding or {}).get("unwanted") or [])
    have = {g.key() for g in plan.relations}
    prefs = [g for g in preferences(layouts, scene, exclude, instead, plan.relations)
             if g.relation in library and g.key() not in have
             and not set(g.objects) & unwanted]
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
