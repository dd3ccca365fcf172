"""A short deterministic polish of sampled layouts on the relations' own violations.

Relations only promise a numpy ``violation``; its gradient is taken here by batched central
differences over the arguments of each ground relation (one violation call per relation type
per iteration), so third-party relations get refined without writing any torch. The physical
penalties contribute their closed-form gradients. Each candidate keeps its best iterate, so
refining never makes a layout worse by its own objective.

The same routine from random starting poses is the "standard non-linear optimisation" peer of
the benchmark.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from setitup import geometry
from setitup.grounding import physics, wish_terms
from setitup.grounding import report as reports
from setitup.grounding.graph import CompiledGraph
from setitup.grounding.wish_terms import WishTerm
from setitup.hinges import tightened
from setitup.relation import Relation

FD_STEP = 1e-4

#: Squaring that turns some object of a candidate by more than this (radians) refits its
#: positions; smaller turns are kept as they are when they cost nothing.
SQUARE_REFIT = 0.05


@dataclass
class RefineSettings:
    iterations: int = 100
    step: float = 0.04  # metres (radians for theta) at the first iteration, decaying linearly
    final_step: float = 0.002
    physics_weight: float = 1.0
    physics_margin: float = 0.003
    # Tidiness: objects within ``square_within`` rad of a quarter turn are pulled onto it.
    square_weight: float = 0.1
    square_within: float = 0.3
    #: After the descent, every squarable object (``CompiledGraph.squarable``) is set to a
    #: right angle (the nearest, or the other neighbour where that scores better) and this
    #: many more iterations, from ``square_step`` down, fit the positions to the frozen
    #: angles. 0: no squaring here. (Squaring midway and freezing the angles for the rest was
    #: tried first: it lost 5 of 95 layouts of the tidy benchmark, candidates that turn an
    #: object to slide it past another.)
    square_iterations: int = 30
    square_step: float = 0.01
    #: Aim inside each relation by its ``aim`` (thresholds tightened), not at its edge; the
    #: returned iterate is still chosen by the untightened objective first.
    aim: bool = True
    #: Weight of the aimed shortfall in choosing the best iterate (below real violations).
    aim_weight: float = 0.1
    #: Weight of the relations' preferences (``Relation.preference``: how people make a
    #: relation inside its tolerance) in the descent and in choosing the best iterate. Small,
    #: so a preference only moves what no violation holds in place. 0: off.
    prefer_weight: float = 0.1
    #: The request's wishes as energies (``wish_terms``: measured distances, corners, "the
    #: closest thing to me"), weighed like a relation's violation. Empty: no such term (the
    #: layout is as without this field).
    wishes: tuple[WishTerm, ...] = ()
    wish_weight: float = 1.0


def _perturbations(free: np.ndarray) -> np.ndarray:
    """``(2 F + 2, k, 3)`` for the ``F`` coordinates ``free (k, 3)`` marks: slot a,
    coordinate d (in that order), sign +/-, then the unperturbed poses twice (judged
    tightened, then untightened: one call does both)."""
    pairs = np.argwhere(free)
    delta = np.zeros((2 * len(pairs) + 2, *free.shape))
    for j, (a, d) in enumerate(pairs):
        delta[2 * j, a, d], delta[2 * j + 1, a, d] = FD_STEP, -FD_STEP
    return delta


@dataclass
class _Differenced:
    """What one factor's central differences need that does not change while refining
    ``candidates`` layouts: the perturbations, the sizes and mask of every perturbed row and
    the slack of each (built once per descent; rebuilding them every iteration was a third
    of the refinement's time).

    Only coordinates that may move are differenced: a fixed object's, and the angles that
    squaring froze (all of them in its descent), would get a gradient that is then zeroed."""

    delta: np.ndarray  # (P, k, 3)
    sizes: np.ndarray  # (C m P, k, 2)
    mask: np.ndarray | None  # (C m P, k), variable-arity relations only
    slack: float | np.ndarray  # scalar, or (C m P,) with the last perturbation untightened
    scatter: np.ndarray  # (C m F,) where each gradient entry lands in the flat (C N 3)
    scale: np.ndarray  # (m, F) weight / (2 step) on the real arguments, 0 on padding
    bumps: np.ndarray  # flat positions in ``batch`` of the perturbed coordinates
    bump_values: np.ndarray  # and their perturbations (+- FD_STEP)
    halves_at: np.ndarray  # (C m P, k): each perturbed box's place in ``_HalfSides``' table
    prefers: bool  # the relation has a preference (``Relation.preference``)
    batch: np.ndarray  # (C, m, P, k, 3) the perturbed poses, rewritten every iteration

    @classmethod
    def of(cls, graph: CompiledGraph, f, candidates: int, aim: bool, weight: float,
           moving: np.ndarray | None = None) -> _Differenced:
        """``moving (N, 3)``: which coordinates of which objects may move (None: all)."""
        m, k = f.index.shape
        free = (np.ones((k, 3), bool) if moving is None
                else (moving[f.index] & f.mask[..., None]).any(0))
        delta = _perturbations(free)
        p = len(delta)
        slots_of, coords_of = np.nonzero(free)
        sizes = np.broadcast_to(graph.sizes[f.index][None, :, None], (candidates, m, p, k, 2))
        mask = None
        if not f.relation.info.arity.is_fixed:
            mask = np.broadcast_to(f.mask[None, :, None], (candidates, m, p, k)).reshape(-1, k)
        slack: float | np.ndarray = 0.0  # relations without margins never see an array
        if aim and f.relation.margins:
            slack = np.full(p, reports.aim_of(f.relation))
            slack[-1] = 0.0
            slack = np.broadcast_to(slack, (candidates, m, p)).reshape(-1)
        # Each argument's object among the (C N) objects of the candidates: (C, m, k).
        objects = np.arange(candidates)[:, None, None] * graph.num_objects + f.index[None]
        scatter = (objects[..., slots_of] * 3 + coords_of).reshape(-1)
        prefers = type(f.relation).preference is not Relation.preference
        scale = (weight / (2 * FD_STEP)) * f.mask[:, slots_of]
        # Copying the poses into every perturbed row and then adding the few perturbations
        # is twice as fast as numpy broadcasting ``poses + delta`` over five axes.
        at = np.nonzero(delta)  # (row, slot, coordinate) of each perturbation
        offset = (at[0] * k + at[1]) * 3 + at[2]
        blocks = np.arange(candidates * m)[:, None] * (p * k * 3)
        bumps = (blocks + offset[None]).reshape(-1)
        bump_values = np.tile(delta[at], candidates * m)
        # Where each perturbed box's half extents are in the (3, C, N) table of the
        # unperturbed boxes, turned by +FD_STEP and by -FD_STEP (``_HalfSides``).
        turned = np.zeros(delta.shape[:2], int)  # (P, k): 0 unturned, 1 turned +, 2 turned -
        turned[delta[..., 2] > 0], turned[delta[..., 2] < 0] = 1, 2
        halves_at = turned * (candidates * graph.num_objects) + objects[:, :, None]
        return cls(delta, sizes.reshape(-1, k, 2), mask, slack, scatter, scale, bumps,
                   bump_values, halves_at.reshape(-1, k), prefers,
                   np.empty((candidates, m, p, k, 3)))


class _HalfSides:
    """``geometry.half_sides`` of every box of the perturbed batches, read from a table of
    the ``(C, N)`` unperturbed boxes and the same turned by +-FD_STEP (computed on first
    use): a row that moves a box keeps its half extents, so three small computations
    replace one over every row of every factor, where the cosines and sines were most of
    what classifiers spent in ``geometry.bounds``. The turned angles are computed as the
    batch computes them (``theta + FD_STEP``, ``theta + -FD_STEP``): the same numbers."""

    def __init__(self, graph: CompiledGraph, poses: np.ndarray):
        self.sizes, self.theta = graph.sizes, poses[..., 2]
        self.table: tuple[np.ndarray, np.ndarray] | None = None

    def of(self, d: _Differenced) -> tuple[np.ndarray, np.ndarray]:
        if self.table is None:
            rows = [geometry.half_sides(self.sizes, self.theta + turn)
                    for turn in (0.0, FD_STEP, -FD_STEP)]
            self.table = (np.stack([hx for hx, _ in rows]).reshape(-1),
                          np.stack([hy for _, hy in rows]).reshape(-1))
        return self.table[0][d.halves_at], self.table[1][d.halves_at]


def _violation_terms(graph: CompiledGraph, poses: np.ndarray, weights: dict[str, float],
                     aim: bool = False, prepared: dict | None = None, prefer: float = 0.0,
                     moving: np.ndarray | None = None
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Total weighted violation ``(C,)``, the same with thresholds tightened by each
    relation's aim (``aim``; else equal), the relations' preferences ``(C,)`` (where
    ``prefer`` > 0), and the central-difference gradient ``(C, N, 3)`` of the aimed
    violation plus ``prefer`` times the preferences, over the coordinates ``moving (N, 3)``
    marks (None: all; the others read 0). ``prepared`` keeps each factor's ``_Differenced``
    between calls with the same ``moving``.

    Every ground relation is perturbed, satisfied or not: one at the edge of its threshold is
    satisfied at the poses but not a step away, and its (small) gradient is what keeps it
    inside. Perturbing only the violated ones was tried: about 10% faster refinement, but that
    benchmark run fully satisfied fewer graphs (83% of the reference layouts against 93%), so
    the exact version stays.
    """
    c, n = poses.shape[:2]
    total, aimed, preferred = np.zeros(c), np.zeros(c), np.zeros(c)
    grad = np.zeros(c * n * 3)
    table = graph.scene.table
    prepared = {} if prepared is None else prepared
    halves = _HalfSides(graph, poses)
    for fi, f in enumerate(graph.factors):
        w = float(weights.get(f.name, 1.0))
        key = (fi, c, aim, w)
        if key not in prepared:
            prepared[key] = _Differenced.of(graph, f, c, aim, w, moving)
        d = prepared[key]
        m, k = f.index.shape
        p = len(d.delta)
        d.batch.reshape(c * m, p, k * 3)[...] = poses[:, f.index].reshape(c * m, 1, k * 3)
        d.batch.reshape(-1)[d.bumps] += d.bump_values
        flat = d.batch.reshape(-1, k, 3)
        with geometry.known_half_extents(d.sizes, flat, lambda d=d: halves.of(d)):
            with tightened(d.slack):
                v = f.relation.violation(d.sizes, flat, table, d.mask)
            u = (f.relation.preference(d.sizes, flat, table, d.mask)
                 if prefer > 0 and d.prefers else None)
        v = np.asarray(v, float).reshape(c, m, p)
        aimed += w * v[..., -2].sum(1)
        total += w * v[..., -1].sum(1)
        if u is not None:  # a relation may still answer None: no preference here
            u = np.asarray(u, float).reshape(c, m, p)
            preferred += w * u[..., -1].sum(1)
            v = v + prefer * u  # followed by the gradient, below every violation
        g = (v[..., 0:-2:2] - v[..., 1:-2:2]) * d.scale  # (C, m, F)
        # One bincount scatter-adds into (C N 3) (np.add.at is several times slower).
        grad += np.bincount(d.scatter, g.reshape(-1), minlength=c * n * 3)
    return total, aimed, preferred, grad.reshape(c, n, 3)


def _physics_terms(graph: CompiledGraph, poses: np.ndarray, settings: RefineSettings
                   ) -> tuple[np.ndarray, np.ndarray]:
    e, g = physics.energy_grad(graph.sizes, poses, graph.pairs.reshape(-1, 2),
                               graph.scene.table, settings.physics_margin, power=1)
    return settings.physics_weight * e, settings.physics_weight * g


def square_up(graph: CompiledGraph, poses: np.ndarray, square: np.ndarray) -> np.ndarray:
    """Set every ``square (N,)`` object to a right angle: the nearest (0 for round or square
    footprints), or, where an object is turned more than a sixteenth of a turn off it, whichever
    of its two neighbouring right angles scores better (failures, then total violation)."""
    x = poses.copy()
    target = graph.square_angles(x[..., 2])
    off = x[..., 2] - target
    x[..., square, 2] = target[..., square]
    quarter = np.pi / 2
    oblong = ~graph.round_footprints()
    torn = (np.abs(off) > quarter / 4) & (square & oblong)[None]
    if torn.any():
        s = reports.score(graph, x)
        bad, total = s.failures, s.violation.sum(1)
        for i in np.flatnonzero(torn.any(0)):
            trial = x.copy()
            rows = torn[:, i]
            trial[rows, i, 2] += np.sign(off[rows, i]) * quarter
            t = reports.score(graph, trial)
            bad_t, total_t = t.failures, t.violation.sum(1)
            keep = rows & ((bad_t < bad) | ((bad_t == bad) & (total_t < total)))
            x[keep] = trial[keep]
            bad, total = np.where(keep, bad_t, bad), np.where(keep, total_t, total)
    return x


def refine(graph: CompiledGraph, poses: np.ndarray, settings: RefineSettings | None = None,
           fixed: np.ndarray | None = None, weights: dict[str, float] | None = None,
           deadline: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Polish ``poses (C, N, 3)``; returns the best iterate per candidate and its objective.

    ``fixed (N,)`` marks objects that must not move. Past ``deadline`` (a
    ``time.perf_counter()`` value) no further iteration starts. With ``square_iterations``,
    the best iterate is then squared (``square_up``) and its positions fitted to the squared
    angles; a candidate keeps the squared result unless squaring cost it a relation, a
    collision or an overhang (``tidy_angles`` then tries its objects one at a time).
    """
    settings = settings or RefineSettings()
    weights = weights or {}
    x = np.array(poses, dtype=float)
    movable = np.ones(x.shape[1], bool) if fixed is None else ~np.asarray(fixed, bool)
    square = graph.squarable(np.flatnonzero(~movable))
    steps = np.linspace(settings.step, settings.final_step, max(settings.iterations, 1))
    best, best_obj = _descend(graph, x, steps, settings, movable, np.zeros_like(square),
                              weights, deadline)
    if not settings.square_iterations or not square.any() or (
            deadline is not None and time.perf_counter() > deadline):
        return best, best_obj
    squared = square_up(graph, best, square)
    before, after = reports.score(graph, best), reports.score(graph, squared)
    bad_before = before.failures
    # Only candidates that squaring turned visibly, or that it cost something, are fitted
    # again: most are within hundredths of a radian of square after the descent's pull.
    turned = np.abs(squared[..., 2] - best[..., 2]).max(1) > SQUARE_REFIT
    redo = turned | (after.failures > bad_before)
    squared_obj = best_obj.copy()
    if redo.any():
        fine = np.linspace(settings.square_step, settings.final_step,
                           settings.square_iterations)
        squared[redo], squared_obj[redo] = _descend(graph, squared[redo], fine, settings,
                                                    movable, square, weights, deadline)
        after = reports.score(graph, squared)
    keep = after.failures <= bad_before
    return (np.where(keep[:, None, None], squared, best),
            np.where(keep, squared_obj, best_obj))


def _descend(graph: CompiledGraph, x: np.ndarray, steps: np.ndarray, settings: RefineSettings,
             movable: np.ndarray, frozen: np.ndarray, weights: dict[str, float],
             deadline: float | None) -> tuple[np.ndarray, np.ndarray]:
    """Per-object normalised descent over ``steps``; ``frozen (N,)`` objects keep their angle.
    Returns each candidate's best iterate and its objective."""
    best, best_obj = x.copy(), np.full(len(x), np.inf)
    prepared: dict = {}
    moving = np.stack([movable, movable, movable & ~frozen], -1)
    for it in range(len(steps) + 1):
        v, va, vp, gv = _violation_terms(graph, x, weights, settings.aim, prepared,
                                         settings.prefer_weight, moving)
        e, ge = _physics_terms(graph, x, settings)
        if settings.wishes:  # the wishes' own measures: energies, not relations
            ew, gw = wish_terms.energy_grad(settings.wishes, x, graph.sizes, graph.scene.table,
                                            settings.wish_weight, FD_STEP)
            e, ge = e + ew, ge + gw
        off = x[..., 2] - np.round(x[..., 2] / (np.pi / 2)) * (np.pi / 2)
        near = (np.abs(off) < settings.square_within) & ~frozen
        obj = (v + e + settings.aim_weight * (va - v) + settings.prefer_weight * vp
               + settings.square_weight * (np.abs(off) * near).sum(1))
        ge[..., 2] += settings.square_weight * np.sign(off) * near
        better = obj < best_obj
        best[better], best_obj[better] = x[better], obj[better]
        if it == len(steps) or (deadline is not None and time.perf_counter() > deadline):
            break
        g = (gv + ge) * movable[None, :, None]
        g[..., frozen, 2] = 0.0
        # Normalised per object: hinge violations have piecewise-constant gradients, so a
        # fixed-length step per object converges where a raw gradient step would oscillate.
        norm = np.linalg.norm(g, axis=-1, keepdims=True)
        x = x - steps[it] * g / np.maximum(norm, 1e-12) * (norm > 1e-12)
    return best, best_obj
