"""Relation extraction: every ground relation that holds in a posed scene.

This is how hand-placed training examples are translated into the relation language the planner
speaks. Fixed-arity relations are checked on every ordered tuple of distinct objects (unordered
where the relation is symmetric), batched per relation type; variable-arity relations report
only their maximal sets, found by each relation's own ``candidate_sets`` search.
"""

from __future__ import annotations

from collections.abc import Iterable
from itertools import combinations, permutations

import numpy as np

from setitup.models import GroundRelation, Scene
from setitup.relation import SATISFIED_EPS, Relation


def _fixed_tuples(relation: Relation, n: int) -> np.ndarray:
    k = relation.info.arity.min
    symmetric = relation.info.symmetric
    if k == 2 and symmetric:
        tuples = list(combinations(range(n), 2))
    elif k == 3 and symmetric:  # axis object first, then an unordered pair
        tuples = [(a, i, j) for a in range(n) for i, j in combinations(range(n), 2)
                  if a not in (i, j)]
    else:
        tuples = list(permutations(range(n), k))
    return np.array(tuples, dtype=int).reshape(-1, k)


def _holding_sets(relation: Relation, sizes: np.ndarray, poses: np.ndarray, scene: Scene):
    arity = relation.info.arity
    if arity.is_fixed:
        idx = _fixed_tuples(relation, len(sizes))
        if len(idx) == 0:
            return []
        holds = relation.classify(sizes[idx], poses[idx], scene.table)
        return [tuple(int(i) for i in row) for row in idx[holds]]
    candidates = sorted(
        {tuple(c) for c in relation.candidate_sets(sizes, poses, scene.table)
         if arity.accepts(len(c)) and len(set(c)) == len(c)},
        key=lambda c: (-len(c), c),
    )
    holding = []
    for length in sorted({len(c) for c in candidates}, reverse=True):
        group = [c for c in candidates if len(c) == length]
        idx = np.array(group, dtype=int)
        holds = relation.classify(sizes[idx], poses[idx], scene.table)
        holding.extend(c for c, ok in zip(group, holds, strict=True) if ok)
    maximal: list[tuple[int, ...]] = []
    for c in holding:  # longest first, so a set is dropped if a kept one contains it
        if not any(set(c) <= set(kept) for kept in maximal):
            maximal.append(c)
    return maximal


def active_relations(scene: Scene, relations: Iterable[Relation] | None = None,
                     also: Iterable[str] = ()) -> list[GroundRelation]:
    """Every ground relation that holds in ``scene``, sorted by relation order then objects.

    ``relations`` defaults to every relation the loaded plugins register, in registry order;
    those that are not ``extracted`` (they hold by accident in most layouts) are skipped,
    but for the names in ``also``.
    """
    also = set(also)
    if relations is None:
        from setitup.registry import get_registry

        relations = get_registry().relations.values()
    sizes, poses = scene.sizes(), scene.poses()
    names = scene.names
    found = []
    for order, relation in enumerate(relations):
        if not relation.extracted and relation.name not in also:
            continue
        for idx in _holding_sets(relation, sizes, poses, scene):
            found.append((order, idx, GroundRelation(relation=relation.name,
                                                     objects=[names[i] for i in idx])))
    found.sort(key=lambda item: (item[0], item[1]))
    return [g for _, _, g in found]


def check_relations(scene: Scene, ground: Iterable[GroundRelation],
                    relations: dict[str, Relation]) -> list[tuple[GroundRelation, bool, float]]:
    """For each ground relation: does it hold in the posed scene, and its violation."""
    index = scene.index()
    sizes, poses = scene.sizes(), scene.poses()
    out = []
    for g in ground:
        rel = relations[g.relation]
        idx = np.array([[index[o] for o in g.objects]])
        v = float(rel.violation(sizes[idx], poses[idx], scene.table)[0])
        out.append((g, v <= SATISFIED_EPS, v))
    return out
