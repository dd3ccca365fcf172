"""Measuring layouts against their graph: relation checks, collisions, off-table objects.

``score`` is batched over candidate layouts (it ranks the sampler's candidates); ``report``
turns one layout into the pydantic ``LayoutReport`` users see.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from setitup import geometry
from setitup.grounding.graph import CompiledGraph
from setitup.models import Collision, LayoutReport, RelationCheck
from setitup.relation import SATISFIED_EPS

#: Penetration below this (metres) is touching, not colliding.
COLLISION_TOL = 1e-6
OFF_TABLE_TOL = 1e-6


def violations(graph: CompiledGraph, poses: np.ndarray) -> np.ndarray:
    """``(C, R)`` the violation of every ground relation in each of ``C`` candidate layouts."""
    c = len(poses)
    out = np.zeros((c, len(graph.relations)))
    for f in graph.factors:
        n, k = f.index.shape
        sizes = np.broadcast_to(graph.sizes[f.index], (c, n, k, 2)).reshape(c * n, k, 2)
        p = poses[:, f.index].reshape(c * n, k, 3)
        mask = np.broadcast_to(f.mask, (c, n, k)).reshape(c * n, k)
        v = f.relation.violation(sizes, p, graph.scene.table,
                                 None if f.relation.info.arity.is_fixed else mask)
        out[:, f.rows] = np.asarray(v, float).reshape(c, n)
    return out


def penetrations(graph: CompiledGraph, poses: np.ndarray) -> np.ndarray:
    """``(C, P)`` penetration depth of every pair that must not overlap (<= 0: apart)."""
    if len(graph.pairs) == 0:
        return np.zeros((len(poses), 0))
    a, b = graph.pairs[:, 0], graph.pairs[:, 1]
    depth, _ = geometry.separation(graph.sizes[a], poses[:, a], graph.sizes[b], poses[:, b])
    return depth


def overhangs(graph: CompiledGraph, poses: np.ndarray) -> np.ndarray:
    """``(C, N)`` how far each object sticks out over the table's edge (0: on the table)."""
    t = graph.scene.table
    dist = geometry.edge_distances(graph.sizes, poses, t.length, t.depth)
    return np.maximum(-dist, 0.0).max(-1)


@dataclass
class Scores:
    violation: np.ndarray  # (C, R)
    penetration: np.ndarray  # (C, P)
    overhang: np.ndarray  # (C, N)

    @property
    def failed(self) -> np.ndarray:
        return (self.violation > SATISFIED_EPS).sum(1)

    @property
    def collisions(self) -> np.ndarray:
        return (self.penetration > COLLISION_TOL).sum(1)

    @property
    def off_table(self) -> np.ndarray:
        return (self.overhang > OFF_TABLE_TOL).sum(1)

    def order(self) -> np.ndarray:
        """Candidates best first: fully satisfied and feasible, then fewest failures, then the
        smallest total violation, penetration and overhang."""
        failures = self.failed + self.collisions + self.off_table
        total = (self.violation.sum(1) + np.maximum(self.penetration, 0).sum(1)
                 + self.overhang.sum(1))
        return np.lexsort((total, failures, failures > 0))


def score(graph: CompiledGraph, poses: np.ndarray) -> Scores:
    return Scores(violations(graph, poses), penetrations(graph, poses), overhangs(graph, poses))


def report(graph: CompiledGraph, poses: np.ndarray) -> LayoutReport:
    """The report of one layout ``poses (N, 3)``."""
    s = score(graph, poses[None])
    names = graph.scene.names
    checks = [RelationCheck(relation=g, holds=bool(v <= SATISFIED_EPS), violation=float(v))
              for g, v in zip(graph.relations, s.violation[0], strict=True)]
    collisions = [Collision(objects=(names[a], names[b]), depth=float(d))
                  for (a, b), d in zip(graph.pairs, s.penetration[0], strict=True)
                  if d > COLLISION_TOL]
    off = [names[i] for i in np.flatnonzero(s.overhang[0] > OFF_TABLE_TOL)]
    return LayoutReport(relations=checks, collisions=collisions, off_table=off)
