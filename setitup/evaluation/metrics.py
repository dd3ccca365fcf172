"""The paper's automatic metrics on one layout.

- physical feasibility: the share of objects that collide with nothing and lie on the table;
  pairs a ground relation stacks (``on_top_of``, ``centered``, chained stacks) are intended
  overlaps and excepted (the paper's 2D collision check);
- basic functionality: the share of the case's functionality rules the layout passes;
- relation satisfaction: the share of the planner's own relations that hold.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from setitup.family import TaskFamily
from setitup.grounding import report as reports
from setitup.grounding.graph import compile_graph
from setitup.models import GroundRelation, Scene
from setitup.relation import Relation


def feasibility(scene: Scene, relations: list[GroundRelation],
                library: dict[str, Relation]) -> float:
    graph = compile_graph(scene, relations, library)
    s = reports.score(graph, scene.poses()[None])
    bad = s.overhang[0] > reports.OFF_TABLE_TOL
    hits = graph.pairs[s.penetration[0] > reports.COLLISION_TOL]
    bad[hits.reshape(-1)] = True
    return float(1.0 - bad.mean()) if len(bad) else 1.0


def relation_satisfaction(scene: Scene, relations: list[GroundRelation],
                          library: dict[str, Relation]) -> float:
    if not relations:
        return 1.0
    graph = compile_graph(scene, relations, library)
    v = reports.violations(graph, scene.poses()[None])[0]
    return float(np.mean(v <= 1e-9))


def functionality(family: TaskFamily, scene: Scene, parameters: dict[str, Any]) -> float:
    return family.score(scene, parameters)


def intended_overlaps(reference: Scene, library: dict[str, Relation]) -> list[GroundRelation]:
    """The overlapping relations (``on_top_of``, ``centered``, ...) that hold in a reference
    layout: the stacks a method without relations is still allowed."""
    from setitup.extract import active_relations

    kinds = [r for r in library.values() if r.overlapping or r.stacks is not None]
    return active_relations(reference, kinds)
