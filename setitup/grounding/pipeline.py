"""``ground``: a scene and its ground relations in, the best of K sampled layouts out."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field, replace

import numpy as np

from setitup.diffusion.schedule import Schedule
from setitup.errors import InvalidInputError
from setitup.grounding import report as reports
from setitup.grounding.graph import CompiledGraph, compile_graph
from setitup.grounding.refine import RefineSettings, refine
from setitup.grounding.sampler import ComposedSampler, SamplerSettings, SampleStats
from setitup.models import GroundRelation, Layout, Scene
from setitup.relation import Relation


@dataclass
class GroundingSettings:
    sampler: SamplerSettings = field(default_factory=SamplerSettings)
    refine: RefineSettings = field(default_factory=RefineSettings)  # iterations=0: off
    #: Further batches of candidates (new seeds) drawn only while no candidate satisfies every
    #: relation with nothing colliding: a hard graph costs more time, an easy one none.
    retries: int = 1
    #: When no candidate of a batch is clean, its best ``polish_candidates`` are refined again
    #: with ``polish`` (finer steps, stronger physics, no squareness pull): near-misses of a few
    #: millimetres are common on crowded tables, and this is cheaper than another batch.
    polish_candidates: int = 8
    polish: RefineSettings = field(default_factory=lambda: RefineSettings(
        iterations=150, step=0.02, final_step=0.0005, physics_weight=3.0, square_weight=0.0,
        square_iterations=30, square_step=0.005))
    #: Seconds the whole search may take (``None``: no hard limit). Past it no new work starts
    #: (sampling stops at its level with the denoised estimate, refinement at its iteration)
    #: and the best candidate so far is returned, its report's ``stopped_early`` saying what
    #: was cut.
    time_budget: float | None = None
    #: Candidates of a retry batch (and of a caller's later round, e.g. a relaxed plan), as
    #: a share of ``sampler.candidates``: what bounds the cost of a plan that cannot be met,
    #: by work rather than by the clock, so a seed still gives the same layout on any machine.
    retry_share: float = 0.5
    #: An optional anytime rule by the clock: the work after the first batch (polish, retry
    #: batches, relaxed plans) gets at most this share of the first batch's time, cut where it
    #: runs over (results then depend on the machine's speed). ``None``: off. On the dev cases
    #: (3 families x 5 cases x 2 seeds) 0.5 and 0.75 lost 2 of 30 layouts that a second batch
    #: still finds (``docs/results/speed.txt``).
    extra_share: float | None = None
    #: A first batch of this share of the candidates (at the sampler's full steps), a full
    #: batch following only where it has no clean candidate: the default dining request in
    #: about 0.65x the time. Off by default (``None``: the first batch is a full one), because
    #: the best of fewer candidates is less tidy: on the dev cases the authors' relations kept
    #: fell from 87.1% to 84.3% and study functionality from 97.6 to 95.5 with 0.5. (Half the
    #: sampler steps at every candidate was tried too: as fast, but its layouts spread further
    #: inside the planned regions, and the foreign set's "in the middle" and "each kid's
    #: pencil by their notebook" held at 3 of 6 seeds against 5 and 6 of 6.)
    first_share: float | None = None
    #: The request's wishes as a judge of candidates (``setitup.wishes.judge``: poses
    #: ``(C, N, 3)`` -> ``(C,)`` wishes not held). A candidate that holds every relation and
    #: not a wish is not clean: it ranks after one that holds both, and where no candidate
    #: holds both, the batch is polished and the next drawn as for a failed relation. None:
    #: relations alone. Not compared: requests drawn together differ in it only by identity.
    judge: Callable[[np.ndarray], np.ndarray] | None = field(default=None, compare=False)

    @classmethod
    def create(cls, seed: int = 0, candidates: int = 16, refine_iterations: int | None = None,
               retries: int | None = None, time_budget: float | None = None,
               device: str = "cpu") -> GroundingSettings:
        s = cls(SamplerSettings(seed=seed, candidates=candidates, device=device))
        if refine_iterations is not None:
            s.refine.iterations = refine_iterations
        if retries is not None:
            s.retries = retries
        if time_budget is not None:
            if time_budget <= 0:
                raise InvalidInputError(f"time budget must be positive, got {time_budget}")
            s.time_budget = time_budget
        return s

    def later_rounds_deadline(self, started: float, batch_seconds: float) -> float | None:
        """When a caller's later rounds (a relaxed plan) must stop, for a call that started
        at ``started`` and whose first batch took ``batch_seconds``: they share the hard
        budget and the extra share of one batch's time (a best-effort answer costs at most
        1 + ``extra_share`` of a clean one). None: no limit."""
        limits = [started + self.time_budget] if self.time_budget else []
        if self.extra_share is not None:
            limits.append(started + batch_seconds * (1 + self.extra_share))
        return min(limits) if limits else None


@dataclass
class Batch:
    """One batch of a request's candidates after sampling, refinement, squaring and stacks
    contained: what ``ground`` draws in each round, and what ``first_batches`` hands it."""

    poses: np.ndarray  # (K, N, 3)
    started: float  # time.perf_counter() when its sampling began
    sampled: float  # ... and when it ended
    stats: SampleStats
    notes: list[str] = field(default_factory=list)


@dataclass
class GroundingResult:
    layout: Layout
    candidates: np.ndarray  # (K, N, 3) every candidate after refinement, best first
    stats: SampleStats
    seconds: dict[str, float]


#: Batch ``attempt`` of a request draws with the seed ``seed + SEED_STRIDE * attempt`` (a
#: prime: the retry seeds of requests with nearby seeds do not meet), in ``ground``'s retries
#: and in a caller's later rounds alike (``attempt_seed``).
SEED_STRIDE = 7919


def attempt_seed(seed: int, attempt: int) -> int:
    return seed + SEED_STRIDE * attempt


def batch_fits(candidates: int, deadline: float | None, batch_seconds: float) -> bool:
    """Whether a batch of at least ``MIN_CANDIDATES`` can still start before ``deadline``
    (a ``time.perf_counter()`` value; None: no limit), when ``candidates`` took
    ``batch_seconds``: what a caller's later round asks before it grounds again."""
    if deadline is None:
        return True
    remaining = deadline - time.perf_counter()
    return affordable_candidates(candidates, remaining, batch_seconds) >= MIN_CANDIDATES


def affordable_candidates(candidates: int, remaining: float, batch_seconds: float) -> int:
    """How many candidates a new batch can afford in ``remaining`` seconds, when a batch of
    ``candidates`` took ``batch_seconds`` (sampling cost grows about linearly with K)."""
    if batch_seconds <= 0:
        return candidates
    return max(0, min(candidates, int(0.9 * candidates * remaining / batch_seconds)))


def _pins(scene: Scene, fixed: Iterable[str]) -> tuple[dict[int, np.ndarray], np.ndarray]:
    """The fixed objects' poses by index, and the ``(N,)`` mask of the objects refinement
    must not move."""
    pinned = {i: np.array(scene.objects[i].pose.as_tuple())
              for i in scene.fixed_indices(fixed)}
    mask = np.zeros(len(scene.objects), bool)
    mask[list(pinned)] = True
    return pinned, mask


#: A batch smaller than this is not worth starting on the remaining time.
MIN_CANDIDATES = 2


@dataclass
class GroundingStep:
    """Where one ``ground`` call stands in its caller's work; the defaults are a call of its
    own. ``deadline`` (a ``time.perf_counter()`` value) is the caller's hard stop, on top of
    ``settings.time_budget``; ``batch_seconds`` is what a full batch took before (a caller's
    earlier round), so that a batch started near the deadline is drawn smaller instead of
    cut; ``later`` (a caller's later round) draws every batch at the retry size; ``first`` is
    the first batch, already drawn (``first_batches``, with other requests)."""

    deadline: float | None = None
    batch_seconds: float | None = None
    later: bool = False
    first: Batch | None = None


def ground(scene: Scene, relations: list[GroundRelation], library: dict[str, Relation],
           fixed: Iterable[str] = (), settings: GroundingSettings | None = None,
           graph: CompiledGraph | None = None, step: GroundingStep | None = None
           ) -> GroundingResult:
    """Sample poses for every object of ``scene`` that satisfy ``relations`` and physics.

    ``library`` maps relation names to relation types (the registry's ``relations``);
    ``fixed`` names objects whose given poses are kept exactly; ``graph`` is the plan's
    already compiled factor graph of ``scene`` and ``relations`` (compiled here if absent).
    ``step``: where the call stands in a caller's work (``GroundingStep``; default: alone).
    """
    settings = settings or GroundingSettings()
    step = step or GroundingStep()
    deadline, batch_seconds, first = step.deadline, step.batch_seconds, step.first
    first_round = not step.later
    fixed = list(dict.fromkeys(fixed))
    if graph is None or not graph.compiled_from(scene, relations):
        graph = compile_graph(scene, relations, library)
    pinned, mask = _pins(scene, fixed)
    t0 = time.perf_counter() if first is None else first.started
    hard = [d for d in (deadline, t0 + settings.time_budget if settings.time_budget else None)
            if d is not None]
    stop = min(hard) if hard else None
    notes: list[str] = []
    batches, sample_s, refine_s = [], 0.0, 0.0
    full = settings.sampler.candidates
    retry_k = max(MIN_CANDIDATES, min(full, math.ceil(full * settings.retry_share)))
    # The candidates of each batch, drawn while none is clean.
    draws = [full if first_round else retry_k] + [retry_k] * max(0, settings.retries)
    if first_round and settings.first_share is not None and settings.first_share < 1:
        small = max(MIN_CANDIDATES, math.ceil(full * settings.first_share))
        draws = [small, full, *draws[1:]]
    for attempt, k in enumerate(draws):
        t1 = time.perf_counter()
        if batch_seconds is not None and stop is not None:
            fits = affordable_candidates(full, stop - t1, batch_seconds)
            if fits < MIN_CANDIDATES and (attempt > 0 or batches):
                notes.append(f"retry batch {attempt} not started (time budget)")
                break
            k = max(min(k, fits), MIN_CANDIDATES)  # the first batch always runs
        if attempt == 0 and first is not None:
            drawn, t1 = first, first.started
        else:
            drawn = _sample_batches(graph, [settings], pinned, mask, k, attempt, stop)[0]
        poses, t2, stats = drawn.poses, drawn.sampled, drawn.stats
        notes += drawn.notes
        sample_s += t2 - t1
        if batch_seconds is None:
            # The first batch sets the pace: everything after it shares ``extra_share`` of it.
            batch_seconds = (time.perf_counter() - t1) * settings.sampler.candidates / k
            if settings.extra_share is not None:
                extra = time.perf_counter() + settings.extra_share * batch_seconds
                stop = extra if stop is None else min(stop, extra)
        poses = _polish_unclean(graph, poses, settings, pinned, mask, stop, notes, attempt)
        batches.append(poses)
        refine_s += time.perf_counter() - t2
        if _any_clean(graph, poses, settings.judge):
            break
        if stop is not None and time.perf_counter() > stop and attempt + 1 < len(draws):
            notes.append(f"retry batch {attempt + 1} not started (time budget)")
            break
    poses = np.concatenate(batches)
    # A diverged candidate (non-finite numbers) ranks last instead of breaking the report.
    poses = np.where(np.isfinite(poses), poses, 0.0)
    scores = reports.score(graph, poses, aimed=True)
    scores.unmet = None if settings.judge is None else settings.judge(poses)
    poses = poses[scores.order()]
    best = poses[0]
    report = reports.report(graph, best).model_copy(update={"stopped_early": notes})
    layout = Layout(scene=scene.with_poses(best), relations=list(relations), report=report,
                    fixed=fixed)
    seconds = {"sample": sample_s, "refine": refine_s, "total": time.perf_counter() - t0,
               "batches": float(len(batches)), "batch": float(batch_seconds or 0.0)}
    return GroundingResult(layout, poses, stats, seconds)


def first_batches(graph: CompiledGraph, settings: list[GroundingSettings],
                  fixed: Iterable[str] = (), deadline: float | None = None) -> list[Batch]:
    """The first batches of several requests of one graph whose ``settings`` differ only in
    their seeds, drawn together: each is bit for bit what ``ground`` draws for that request
    alone with one torch thread (every step is per candidate, and each request's rows are
    matrices of their own: ``setitup.diffusion.stacked``), to float rounding with more, for
    less time than one after another (sampling
    and refinement share their calls: two default dining requests in about 0.8x the time).
    Hand each to ``ground(..., step=GroundingStep(first=batch))``."""
    alike = [replace(s, sampler=replace(s.sampler, seed=0)) for s in settings]
    if any(a != alike[0] for a in alike[1:]):
        raise ValueError("first_batches: the requests' settings differ beyond their seeds")
    pinned, mask = _pins(graph.scene, fixed)
    budgets = [time.perf_counter() + s.time_budget for s in settings if s.time_budget]
    stops = [d for d in (deadline, min(budgets, default=None)) if d is not None]
    return _sample_batches(graph, settings, pinned, mask, settings[0].sampler.candidates, 0,
                           min(stops) if stops else None)


def _sample_batches(graph: CompiledGraph, settings: list[GroundingSettings], pinned,
                    mask: np.ndarray, k: int, attempt: int, stop: float | None) -> list[Batch]:
    """Batch ``attempt`` of ``k`` candidates for each of ``settings`` (one request's, or
    several alike but for the seed): composed sampling, then refinement, squaring and stacks
    contained."""
    started = time.perf_counter()
    seeds = [attempt_seed(s.sampler.seed, attempt) for s in settings]
    lead = settings[0]
    sampler_settings = replace(lead.sampler, candidates=k, seed=seeds[0])
    sampler = ComposedSampler(graph, graph_schedule(graph), sampler_settings, pinned, seeds)
    drawn = sampler.sample(stop).reshape(len(seeds), k, graph.num_objects, 3)
    poses = np.concatenate([_pin(_restart_diverged(graph, p, seed), pinned)
                            for p, seed in zip(drawn, seeds, strict=True)])
    notes = []
    if sampler.stats.levels_skipped:
        notes.append(f"batch {attempt}: sampling stopped {sampler.stats.levels_skipped} "
                     f"levels early (time budget)")
    sampled = time.perf_counter()
    if lead.refine.iterations > 0:
        poses, _ = refine(graph, poses, lead.refine, mask, lead.sampler.weights, stop)
        poses = _pin(poses, pinned)
    return [Batch(contain_stacks(graph, tidy_angles(graph, p, list(pinned)), list(pinned)),
                  started, sampled, sampler.stats, list(notes))
            for p in poses.reshape(len(seeds), k, *poses.shape[1:])]


def _polish_unclean(graph: CompiledGraph, poses: np.ndarray, settings: GroundingSettings,
                    pinned, mask: np.ndarray, stop: float | None, notes: list[str],
                    attempt: int) -> np.ndarray:
    """Where no candidate of a batch is clean, the best few are refined again longer and
    join the batch (near misses become hits more cheaply than a new batch)."""
    if _any_clean(graph, poses, settings.judge) or settings.polish_candidates <= 0:
        return poses
    if stop is not None and time.perf_counter() > stop:
        notes.append(f"batch {attempt}: polish not started (time budget)")
        return poses
    scores = reports.score(graph, poses, aimed=True)
    scores.unmet = None if settings.judge is None else settings.judge(poses)
    top = poses[scores.order()[:settings.polish_candidates]]
    top = swap_misordered(graph, top, list(pinned))
    polished, _ = refine(graph, top, settings.polish, mask, settings.sampler.weights, stop)
    polished = tidy_angles(graph, _pin(polished, pinned), list(pinned))
    return np.concatenate([poses, contain_stacks(graph, polished, list(pinned))])


#: Two objects count as alike (``swap_misordered`` may exchange them) when each extent of
#: one is within this share of the other's.
ALIKE = 0.25
#: At most this many pairs are tried per call (one batched score each).
MAX_SWAPS = 16


def alike_pairs(graph: CompiledGraph, fixed: list[int]) -> list[tuple[int, int]]:
    """Pairs of movable objects named together by some ground relation whose footprints are
    alike (``ALIKE``): the pairs a sampled layout may have put in each other's place."""
    sizes = np.sort(graph.sizes, axis=1)
    pairs: set[tuple[int, int]] = set()
    for f in graph.factors:
        for row, real in zip(f.index, f.mask, strict=True):
            objs = sorted({int(i) for i in row[real]} - set(fixed))
            for a_i, a in enumerate(objs):
                for b in objs[a_i + 1:]:
                    if np.all(np.abs(sizes[a] - sizes[b]) <= ALIKE * np.maximum(sizes[a],
                                                                               sizes[b])):
                        pairs.add((a, b))
    return sorted(pairs)


def swap_misordered(graph: CompiledGraph, poses: np.ndarray, fixed: list[int]) -> np.ndarray:
    """Exchange the places of two alike objects (``alike_pairs``) where that lowers a failing
    candidate's total violation, penetration and overhang.

    The sampler commits early to which object goes where, and a knife and a spoon of nearly
    one size sampled in each other's place (the spoon inside the knife) cannot pass through
    each other under refinement: every candidate of a batch can fail that way together. Each
    object keeps its own angle, so an exchange leaves small misfits of size (a few mm of
    alignment, a gap); judged by the count of failures it would look worse than one large
    failure, so the total decides, and the refinement that follows (the polish) fits them.
    """
    pairs = alike_pairs(graph, fixed)[:MAX_SWAPS]
    if not pairs:
        return poses
    poses = poses.copy()

    current = reports.score(graph, poses)
    total, failing = current.total, current.failures > 0  # a clean candidate is kept
    for a, b in pairs:
        trial = poses.copy()
        trial[:, a, :2], trial[:, b, :2] = poses[:, b, :2], poses[:, a, :2]
        total_t = reports.score(graph, trial).total
        keep = failing & (total_t < total - 1e-9)
        poses[keep] = trial[keep]
        total = np.where(keep, total_t, total)
    return poses


def _restart_diverged(graph: CompiledGraph, poses: np.ndarray, seed: int) -> np.ndarray:
    """Candidates whose chain diverged (non-finite poses: crowded graphs' plain-sum variants
    do) restart from a uniform random layout, so refinement still makes something of them."""
    bad = ~np.isfinite(poses).all((-1, -2))
    if bad.any():
        t = graph.scene.table
        rng = np.random.default_rng(seed)
        n = graph.num_objects
        fresh = np.stack([rng.uniform(0, t.length, (bad.sum(), n)),
                          rng.uniform(0, t.depth, (bad.sum(), n)),
                          np.zeros((bad.sum(), n))], -1)
        poses = poses.copy()
        poses[bad] = fresh
    return poses


def _any_clean(graph: CompiledGraph, poses: np.ndarray,
               judge: Callable[[np.ndarray], np.ndarray] | None = None) -> bool:
    """Does some candidate satisfy every relation (and, with ``judge``, every wish) with no
    collision and nothing off the table?"""
    clean = reports.score(graph, poses).failures == 0
    if judge is not None and clean.any():
        clean[clean] = judge(poses[clean]) == 0
    return bool(clean.any())


def tidy_angles(graph: CompiledGraph, poses: np.ndarray, fixed: list[int]) -> np.ndarray:
    """Square up what refinement left unsquared (refinement off, or cut by the time budget
    before its squaring step) one object at a time, per candidate, keeping each snap only
    where it adds no failed relation, collision or overhang."""
    poses = poses.copy()
    target = graph.square_angles(poses[..., 2])
    near = (poses[..., 2] != target) & graph.squarable(fixed)[None]
    bad = reports.score(graph, poses).failures
    for i in np.flatnonzero(near.any(0)):
        rows = np.flatnonzero(near[:, i])
        trial = poses[rows]
        trial[:, i, 2] = target[rows, i]
        _keep_no_worse(graph, poses, bad, rows, trial)
    return poses


def _keep_no_worse(graph: CompiledGraph, poses: np.ndarray, bad: np.ndarray, rows: np.ndarray,
                   trial: np.ndarray) -> None:
    """Where ``trial`` (candidates ``rows`` of ``poses``, changed) has no more failures than
    ``bad`` counts, it replaces them (``poses`` and ``bad`` updated in place). Only the
    changed candidates are scored: a candidate's score is its own, and scoring the whole
    batch for each object tried was most of the time of the steps that use this."""
    bad_trial = reports.score(graph, trial).failures
    keep = bad_trial <= bad[rows]
    poses[rows[keep]] = trial[keep]
    bad[rows[keep]] = bad_trial[keep]


def contain_stacks(graph: CompiledGraph, poses: np.ndarray, fixed: list[int]) -> np.ndarray:
    """Move each stacked object (``Relation.stacks``) the least that puts its box wholly inside
    the one it rests on, where it fits and the two are square to each other: the paper's rule
    is complete containment, and a stack of two equal magazines is contained only when exactly
    aligned, which descent on a tolerance never reaches. Lower objects go first (so a chain
    of stacks settles), and a candidate keeps the move only where it adds no failed relation,
    collision or overhang."""
    stacks = [(int(row[f.relation.stacks[0]]), int(row[f.relation.stacks[1]]))
              for f in graph.factors if f.relation.stacks is not None for row in f.index]
    if not stacks:
        return poses
    below = {u: lo for u, lo in stacks}

    def depth(i: int) -> int:
        d = 0
        while i in below and d < len(stacks):
            i, d = below[i], d + 1
        return d

    poses = poses.copy()
    bad = reports.score(graph, poses).failures
    quarter = np.pi / 2
    for upper, lower in sorted(stacks, key=lambda s: depth(s[1])):
        if upper in fixed:
            continue
        rel_angle = poses[:, upper, 2] - poses[:, lower, 2]
        turns = np.round(rel_angle / quarter)
        square = np.abs(rel_angle - turns * quarter) < 1e-6
        swap = (turns.astype(int) % 2) == 1
        hu = 0.5 * np.where(swap[:, None], graph.sizes[upper, ::-1], graph.sizes[upper])
        hl = 0.5 * graph.sizes[lower]
        room = hl[None] - hu
        c, s = np.cos(poses[:, lower, 2]), np.sin(poses[:, lower, 2])
        d = poses[:, upper, :2] - poses[:, lower, :2]
        local = np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], -1)
        inside = np.clip(local, -np.maximum(room, 0), np.maximum(room, 0))
        movable = square & (room >= 0).all(1) & (np.abs(inside - local) > 0).any(1)
        if not movable.any():
            continue
        rows = np.flatnonzero(movable)
        gx = poses[:, lower, 0] + c * inside[:, 0] - s * inside[:, 1]
        gy = poses[:, lower, 1] + s * inside[:, 0] + c * inside[:, 1]
        trial = poses[rows]
        trial[:, upper, 0], trial[:, upper, 1] = gx[rows], gy[rows]
        _keep_no_worse(graph, poses, bad, rows, trial)
    return poses


def _pin(poses: np.ndarray, pinned: dict[int, np.ndarray]) -> np.ndarray:
    """``poses (C, N, 3)`` with the fixed objects at their poses (a copy: the caller's
    array is left as it was)."""
    if not pinned:
        return poses
    out = poses.copy()
    for i, p in pinned.items():
        out[:, i] = p
    return out


def graph_schedule(graph: CompiledGraph) -> Schedule:
    """The training schedule shared by the graph's denoisers (their metadata must agree)."""
    steps = {int(f.relation.denoiser_metadata().schedule['steps']) for f in graph.factors}
    if len(steps) > 1:
        raise ValueError(f"the graph's denoisers were trained on different schedules: {steps}")
    return Schedule.cosine(steps.pop() if steps else 1500)
