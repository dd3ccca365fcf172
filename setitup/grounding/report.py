"""Measuring layouts against their graph: relation checks, collisions, off-table objects.

``score`` is batched over candidate layouts (it ranks the sampler's candidates); ``report``
turns one layout into the pydantic ``LayoutReport`` users see.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from setitup import geometry
from setitup.grounding import physics
from setitup.grounding.graph import CompiledGraph
from setitup.hinges import tightened
from setitup.models import Collision, LayoutReport, RelationCheck
from setitup.relation import SATISFIED_EPS

#: How far inside its thresholds a relation is aimed when the relation does not say
#: (``Relation.aim``): table units, about 3 mm on the paper's table at 0.32 m per unit.
DEFAULT_AIM = 0.01


#: An object within this of its right angle (radians) counts as square.
SQUARE_TOL = 0.01
#: An object further than this from every quarter turn (2 degrees) is askew: a person sees
#: it turned. Where no relation asks for an angle, a candidate with one loses to any
#: candidate with none (``Scores.order``): nothing is turned to make room.
ASKEW = float(np.radians(2.0))


def aim_of(relation) -> float:
    return DEFAULT_AIM if relation.aim is None else float(relation.aim)

#: Penetration below this (metres) is touching, not colliding.
COLLISION_TOL = 1e-6
OFF_TABLE_TOL = 1e-6


def _factor_rows(graph: CompiledGraph, f, poses: np.ndarray):
    c = len(poses)
    n, k = f.index.shape
    sizes = np.broadcast_to(graph.sizes[f.index], (c, n, k, 2)).reshape(c * n, k, 2)
    p = poses[:, f.index].reshape(c * n, k, 3)
    mask = np.broadcast_to(f.mask, (c, n, k)).reshape(c * n, k)
    return sizes, p, None if f.relation.info.arity.is_fixed else mask


def violations(graph: CompiledGraph, poses: np.ndarray, aimed: bool = False) -> np.ndarray:
    """``(C, R)`` the violation of every ground relation in each of ``C`` candidate layouts;
    ``aimed``: with each relation's thresholds tightened by its aim (``aim_of``), so a zero
    means satisfied with that margin to spare (relations without margins: as judged)."""
    c = len(poses)
    out = np.zeros((c, len(graph.relations)))
    for f in graph.factors:
        sizes, p, mask = _factor_rows(graph, f, poses)
        with tightened(aim_of(f.relation) if aimed and f.relation.margins else 0.0):
            v = f.relation.violation(sizes, p, graph.scene.table, mask)
        out[:, f.rows] = np.asarray(v, float).reshape(c, -1)
    return out


def margins(graph: CompiledGraph, poses: np.ndarray) -> list[float | None]:
    """The margin (``Relation.margin``) of every ground relation in one layout ``(N, 3)``."""
    out: list[float | None] = [None] * len(graph.relations)
    for f in graph.factors:
        sizes, p, mask = _factor_rows(graph, f, poses[None])
        m = f.relation.margin(sizes, p, graph.scene.table, mask)
        if m is not None:
            for row, value in zip(f.rows, np.asarray(m, float), strict=True):
                out[row] = float(value)
    return out


def penetrations(graph: CompiledGraph, poses: np.ndarray) -> np.ndarray:
    """``(C, P)`` penetration depth of every pair that must not overlap (<= 0: apart).

    Only the pairs the physics' broad phase (``physics.near_pairs``) keeps are measured; the
    rest cannot overlap and read 0. Everything that reads these counts or sums the positive
    depths, and most pairs of a layout are far apart: ranking scores candidates a few dozen
    times a request."""
    out = np.zeros((len(poses), len(graph.pairs)))
    if len(graph.pairs) == 0:
        return out
    cand, pair = physics.near_pairs(graph.sizes, poses, graph.pairs, 0.0)
    a, b = graph.pairs[pair, 0], graph.pairs[pair, 1]
    out[cand, pair], _ = geometry.separation(graph.sizes[a], poses[cand, a], graph.sizes[b],
                                             poses[cand, b])
    return out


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
    aimed: np.ndarray | None = None  # (C, R) violations with thresholds tightened by the aim
    unsquare: np.ndarray | None = None  # (C,) squarable objects off their right angle
    askew: np.ndarray | None = None  # (C,) squarable objects turned visibly (``ASKEW``)
    unmet: np.ndarray | None = None  # (C,) the request's wishes not held (``wishes.judge``)

    @property
    def thin(self) -> np.ndarray:
        """``(C,)`` relations met with less than their aimed margin (0 if not measured)."""
        if self.aimed is None:
            return np.zeros(len(self.violation), int)
        return (self.aimed > SATISFIED_EPS).sum(1)

    @property
    def failed(self) -> np.ndarray:
        return (self.violation > SATISFIED_EPS).sum(1)

    @property
    def collisions(self) -> np.ndarray:
        return (self.penetration > COLLISION_TOL).sum(1)

    @property
    def off_table(self) -> np.ndarray:
        return (self.overhang > OFF_TABLE_TOL).sum(1)

    @property
    def failures(self) -> np.ndarray:
        """``(C,)`` failed relations, collisions and overhangs: 0 is a clean candidate."""
        return self.failed + self.collisions + self.off_table

    @property
    def total(self) -> np.ndarray:
        """``(C,)`` how far off a candidate is: summed violation, penetration and overhang."""
        return (self.violation.sum(1) + np.maximum(self.penetration, 0).sum(1)
                + self.overhang.sum(1))

    def order(self) -> np.ndarray:
        """Candidates best first: none turned askew (a candidate that turns an object off
        the table's axes to make room loses to any that does not; what cannot then hold is
        the planner's to relax), then fully satisfied and feasible, then fewest failures,
        then the fewest objects left unsquared, then the fewest relations met with less than
        their aimed margin, then the smallest total violation, penetration and overhang
        (then the smallest shortfall of the margins). A wish not held (``unmet``) counts
        as a failure, and among candidates of equal count the one holding more wishes wins:
        a wish gives way to nothing a failed default would not."""
        unmet = np.zeros(len(self.total), int) if self.unmet is None else self.unmet
        failures, total = self.failures + unmet, self.total
        short = np.zeros(len(total)) if self.aimed is None else self.aimed.sum(1)
        unsquare = np.zeros(len(total)) if self.unsquare is None else self.unsquare
        askew = np.zeros(len(total)) if self.askew is None else self.askew
        return np.lexsort((short, total, self.thin, unsquare, unmet, failures, failures > 0,
                           askew > 0))


def score(graph: CompiledGraph, poses: np.ndarray, aimed: bool = False) -> Scores:
    """The candidates' scores; ``aimed`` also measures the aimed margins (ranking uses them,
    and squareness; quick checks of feasibility do not need them)."""
    if not aimed:
        return Scores(violations(graph, poses), penetrations(graph, poses),
                      overhangs(graph, poses))
    off = np.abs(poses[..., 2] - graph.square_angles(poses[..., 2])) > SQUARE_TOL
    return Scores(violations(graph, poses), penetrations(graph, poses), overhangs(graph, poses),
                  violations(graph, poses, aimed=True), (off & graph.squarable()).sum(1),
                  (askew(poses[..., 2]) & graph.squarable()).sum(1))


def askew(theta: np.ndarray) -> np.ndarray:
    """``theta (...)`` further than ``ASKEW`` from every quarter turn."""
    quarter = np.pi / 2
    return np.abs(theta - np.round(theta / quarter) * quarter) > ASKEW


def report(graph: CompiledGraph, poses: np.ndarray) -> LayoutReport:
    """The report of one layout ``poses (N, 3)``."""
    s = score(graph, poses[None])
    names = graph.scene.names
    checks = [RelationCheck(relation=g, holds=bool(v <= SATISFIED_EPS), violation=float(v),
                            margin=m)
              for g, v, m in zip(graph.relations, s.violation[0], margins(graph, poses),
                                 strict=True)]
    collisions = [Collision(objects=(names[a], names[b]), depth=float(d))
                  for (a, b), d in zip(graph.pairs, s.penetration[0], strict=True)
                  if d > COLLISION_TOL]
    off = [names[i] for i in np.flatnonzero(s.overhang[0] > OFF_TABLE_TOL)]
    return LayoutReport(relations=checks, collisions=collisions, off_table=off)
