"""The order of pick-and-place moves that takes a table from its current poses to a layout.

No simulator here: footprints only. Object B *blocks* object A when B's current footprint
overlaps A's target footprint (A cannot be put down there while B stands there); a support is
placed before what rests on it (``on_top_of``); what rests on an object is lifted off before
that object moves. These are the edges of the dependency graph. Where the graph has a cycle
(two objects swapping places, a stack to be rebuilt elsewhere) some object has to go to a
*buffer* first: a free spot away from every current and target footprint, on the table or,
where it has none, in a staging area beside it (a side table) when the caller has one.

In the spirit of TRLB (Gao, Feng and Yu, "Fast High-Quality Tabletop Rearrangement in Bounded
Workspace", ICRA 2022): moves are taken greedily while some object can go straight to its
target; when none can, the object that blocks the most others goes to a buffer, sampled lazily
(only when needed) near its current spot. Then the fewest buffer moves any order needs is
searched exactly over the objects on cycles (small cycles are the rule on a table), and the plan
with the fewest is returned, so ``buffer_moves`` never exceeds what the cycles need.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from itertools import combinations
from typing import Literal

import numpy as np
from pydantic import BaseModel, Field

from setitup import geometry
from setitup.errors import SetItUpError
from setitup.models import Scene, Table

#: Poses closer than this to their target need no move (table units, radians).
AT_TARGET = (1e-3, 1e-2)
#: Clearance kept around a buffer spot (table units; about 1 cm at 0.32 m per unit).
BUFFER_CLEARANCE = 0.03
#: Random spots tried per buffer move.
BUFFER_TRIES = 2000
#: Objects on cycles beyond which the exact minimum is not searched (the greedy plan stands).
EXACT_LIMIT = 12


class OrderingError(SetItUpError):
    """No order exists: e.g. no free spot on the table for a buffer move."""


class Move(BaseModel):
    """One pick-and-place: ``object`` from ``start`` to ``goal`` (x, y, theta, table units)."""

    object: str
    kind: Literal["direct", "buffer"] = Field(
        description="direct: to its target; buffer: to a free spot, to clear the way")
    start: tuple[float, float, float]
    goal: tuple[float, float, float]
    onto: str | None = Field(default=None, description="the object it is put on (None: table)")
    support_before: str | None = Field(default=None, description="what it stood on before")


class MovePlan(BaseModel):
    moves: list[Move]
    buffer_moves: int
    cycles: int = Field(description="cycles of the dependency graph (strongly connected groups "
                                    "of two or more objects); each needs a buffer move")
    min_buffer_moves: int | None = Field(
        description="fewest buffer moves any order needs (exact search over the objects on "
                    "cycles); None where there were too many to search")
    edges: list[tuple[str, str, str]] = Field(
        default_factory=list, description="dependency graph: (before, after, why)")
    in_place: list[str] = Field(default_factory=list, description="already at their targets")

    def lines(self) -> list[str]:
        out = []
        for i, m in enumerate(self.moves, 1):
            onto = f" onto {m.onto}" if m.onto else ""
            out.append(f"{i:>3}. {m.kind:<6} {m.object:<20} ({m.start[0]:.3f}, {m.start[1]:.3f},"
                       f" {m.start[2]:+.2f}) -> ({m.goal[0]:.3f}, {m.goal[1]:.3f}, "
                       f"{m.goal[2]:+.2f}){onto}")
        return out


def supports_of(scene: Scene) -> dict[str, str]:
    """What rests on what in a posed scene: an object whose footprint overlaps a larger one's
    rests on the smallest such larger object (the renderer's rule for stacks)."""
    posed = [o for o in scene.objects if o.pose is not None]
    sizes = np.array([o.size for o in posed], float).reshape(-1, 2)
    poses = np.array([o.pose.as_tuple() for o in posed], float).reshape(-1, 3)
    area = sizes.prod(-1)
    out = {}
    for i, o in enumerate(posed):
        depth, _ = geometry.separation(sizes[i][None], poses[i][None], sizes, poses)
        below = [j for j in range(len(posed)) if j != i and depth[j] > 1e-6 and area[j] > area[i]]
        if below:
            out[o.name] = posed[min(below, key=lambda j: area[j])].name
    return out


@dataclass
class _State:
    names: list[str]
    sizes: np.ndarray
    pose: np.ndarray  # (N, 3) current
    target: np.ndarray  # (N, 3)
    support_now: dict[int, int]
    support_goal: dict[int, int]
    todo: set[int]
    buffered: set[int] = field(default_factory=set)
    moves: list[Move] = field(default_factory=list)


class _Planner:
    def __init__(self, current: Scene, target: Scene, supports: dict[str, str] | None,
                 seed: int, reachable: Callable[[np.ndarray], np.ndarray] | None,
                 clearance: float = 0.0, in_place: set[str] | frozenset = frozenset(),
                 staging: tuple[tuple[float, float, float, float], ...] = (),
                 late: set[str] | frozenset = frozenset()):
        self.clearance = clearance
        self.staging = tuple(tuple(float(v) for v in r) for r in staging)
        self.off_table = False  # buffer spots on the staging areas only (``buffer_spot``)
        self.in_place = set(in_place)
        self.table: Table = target.table
        names = target.names
        missing = [n for n in names if n not in current.index()]
        if missing:
            raise OrderingError(f"the current scene lacks {', '.join(missing)}")
        cur = {o.name: o for o in current.objects}
        unposed = [n for n in names if cur[n].pose is None]
        if unposed:
            raise OrderingError(f"no current pose for {', '.join(unposed)}")
        self.names = names
        self.index = {n: i for i, n in enumerate(names)}
        self.late = {self.index[n] for n in late if n in self.index}
        self.sizes = np.array([o.size for o in target.objects], float)
        self.start = np.array([cur[n].pose.as_tuple() for n in names], float)
        self.target = np.array([o.pose.as_tuple() for o in target.objects], float)
        goal = supports_of(target) if supports is None else supports
        self.support_goal = {self.index[a]: self.index[b] for a, b in goal.items()
                             if a in self.index and b in self.index}
        self.support_now = {self.index[a]: self.index[b]
                            for a, b in supports_of(current).items()
                            if a in self.index and b in self.index}
        self.seed = seed
        self.reachable = reachable
        self.needs = self._needs_move()

    def _needs_move(self) -> set[int]:
        d = np.abs(self.start - self.target)
        turn = np.abs(geometry.wrap_angle(d[:, 2]))
        needs = {i for i in range(len(self.names)) if self.names[i] not in self.in_place and (
            d[i, 0] > AT_TARGET[0] or d[i, 1] > AT_TARGET[0] or turn[i] > AT_TARGET[1]
            or self.support_now.get(i) != self.support_goal.get(i))}
        # Whatever stands on a moving object moves too (it is lifted off first).
        grew = True
        while grew:
            grew = False
            for a, b in self.support_now.items():
                if b in needs and a not in needs:
                    needs.add(a)
                    grew = True
        return needs

    # -- footprints -------------------------------------------------------------------------

    def _hits(self, size: np.ndarray, pose: np.ndarray, sizes: np.ndarray, poses: np.ndarray,
              clearance: float = 0.0) -> np.ndarray:
        if not len(poses):
            return np.zeros(0, bool)
        depth, _ = geometry.separation(np.broadcast_to(size, sizes.shape),
                                       np.broadcast_to(pose, poses.shape), sizes, poses)
        return depth > 1e-6 - clearance

    def _blockers(self, s: _State, i: int) -> list[int]:
        """Objects whose current footprint is in the way of ``i``'s target."""
        # Everything ``i`` will rest on, all the way down (a magazine on a magazine on a
        # magazine overlaps both below it), is where it belongs, not in the way.
        below, j = set(), s.support_goal.get(i)
        while j is not None and j not in below and j != i:
            below.add(j)
            j = s.support_goal.get(j)
        others = [j for j in range(len(self.names)) if j != i and j not in below]
        # A target support's own load at its target is fine; what else stands there is not.
        hit = self._hits(self.sizes[i], s.target[i], self.sizes[others], s.pose[others],
                         self.clearance)
        # What already stands at its own target next to this one is not in the way: the
        # layout keeps them apart by design, and moving it would undo it.
        return [j for j, h in zip(others, hit, strict=True)
                if h and (j in s.todo or self._hits(self.sizes[i], s.target[i],
                                                    self.sizes[[j]], s.pose[[j]])[0])]

    def _free(self, s: _State, i: int) -> bool:
        if any(b == i and a in s.todo for a, b in s.support_now.items()):
            return False  # something still rests on it
        sup = s.support_goal.get(i)
        if sup is not None and sup in s.todo:
            return False  # its support is not in place yet
        return not self._blockers(s, i)

    # -- the dependency graph ---------------------------------------------------------------

    def edges(self) -> list[tuple[int, int, str]]:
        s = self._state()
        out = []
        for i in sorted(self.needs):
            for j in self._blockers(s, i):
                if j in self.needs:
                    out.append((j, i, "blocks its target"))
            sup = self.support_goal.get(i)
            if sup is not None and sup in self.needs:
                out.append((sup, i, "is its support"))
        for a, b in self.support_now.items():
            if a in self.needs and b in self.needs:
                out.append((a, b, "rests on it"))
        return out

    def _state(self) -> _State:
        return _State(self.names, self.sizes, self.start.copy(), self.target,
                      dict(self.support_now), self.support_goal, set(self.needs))

    # -- planning -----------------------------------------------------------------------------

    def run(self, allowed: set[int] | None) -> tuple[_State, bool]:
        """Greedy plan; buffer moves only for objects in ``allowed`` (None: any). Returns the
        state and whether it finished."""
        s = self._state()
        rng = np.random.default_rng(self.seed)
        while s.todo:
            ready = [i for i in sorted(s.todo) if self._free(s, i)]
            if ready:
                # Among the free moves: the late ones last, then supports first (what others
                # will rest on).
                i = min(ready, key=lambda k: (k in self.late,
                                              -sum(v == k for v in s.support_goal.values()), k))
                self._move(s, i, s.target[i], "direct")
                s.todo.discard(i)
                continue
            choices = self._buffer_choices(s, allowed)
            if not choices or len(s.moves) > 3 * len(self.names):
                return s, False
            # The most blocking object first; if no spot fits it, the next one.
            for n, pick in enumerate(choices):
                try:
                    spot = self._buffer_spot(s, pick, rng)
                    break
                except OrderingError:
                    if n == len(choices) - 1:
                        raise
            self._move(s, pick, spot, "buffer")
            s.buffered.add(pick)
        return s, True

    def _buffer_choices(self, s: _State, allowed: set[int] | None) -> list[int]:
        free = [i for i in sorted(s.todo)
                if not any(b == i and a in s.todo for a, b in s.support_now.items())
                and (allowed is None or i in allowed)]
        liftable = [i for i in free if i not in s.buffered]
        if allowed is None and not liftable:
            liftable = free  # a second buffer move for one object, rather than no order
        if not liftable:
            return []
        blocking = {i: 0 for i in liftable}
        for k in s.todo:
            for j in self._blockers(s, k):
                if j in blocking:
                    blocking[j] += 1
        for a, b in s.support_now.items():  # lifting an object off a support frees the support
            if a in blocking and b in s.todo:
                blocking[a] += 1
        return sorted((i for i in liftable if blocking[i] > 0), key=lambda i: (-blocking[i], i))

    def _buffer_spot(self, s: _State, i: int, rng: np.random.Generator) -> np.ndarray:
        t = self.table
        # Regions: the table, then each staging area (off the table, e.g. a side table).
        regions = [(0.0, 0.0, t.length, t.depth), *self.staging]
        tries = BUFFER_TRIES * len(regions)
        # Its own angle, or square to the table either way round (a crowded table often has
        # room for a long object one way only).
        thetas = np.array([s.pose[i, 2], 0.0, np.pi / 2])[rng.integers(0, 3, tries)]
        thetas[: tries // 3] = s.pose[i, 2]
        half = geometry.half_extents(np.broadcast_to(self.sizes[i], (tries, 2)), thetas)
        region = np.repeat(np.arange(len(regions)), BUFFER_TRIES)
        box = np.array(regions, float)[region]
        lo = box[:, :2] + half + BUFFER_CLEARANCE
        hi = box[:, 2:] - half - BUFFER_CLEARANCE
        fits = np.all(hi >= lo, -1)
        if self.off_table:
            fits &= region > 0
        if not fits.any():
            raise OrderingError(f"{self.names[i]} is too large for any buffer spot on a "
                                f"{t.length} x {t.depth} table"
                                + (" or its staging area" if self.staging else ""))
        xy = lo + rng.uniform(size=(tries, 2)) * np.maximum(hi - lo, 0)
        poses = np.concatenate([xy, thetas[:, None]], -1)
        ok = fits.copy()
        # Clear of the hand's room too, or the buffered object would block a target itself.
        gap = max(BUFFER_CLEARANCE, self.clearance + 0.01)
        if self.reachable is not None:
            ok &= self.reachable(poses[:, :2])
        others = [j for j in range(len(self.names)) if j != i]
        unfinished = [j for j in sorted(s.todo) if j != i]

        def clear(group: list[int], pose_of: np.ndarray) -> np.ndarray:
            """``(tries, len(group))``: the spot keeps ``gap`` from each footprint."""
            out = np.ones((tries, len(group)), bool)
            for n, j in enumerate(group):
                depth, _ = geometry.separation(
                    np.broadcast_to(self.sizes[i], (tries, 2)), poses,
                    np.broadcast_to(self.sizes[j], (tries, 2)),
                    np.broadcast_to(pose_of[j], (tries, 3)))
                out[:, n] = depth <= -gap
            return out

        # Off every object (itself included: staying put frees nothing) and its own target.
        ok &= clear([*others, i], s.pose).all(1) & clear([i], s.target).all(1)
        on_targets = (~clear(unfinished, s.target)).sum(1)
        on_table = region == 0
        if (ok & (on_targets == 0)).any():
            ok &= on_targets == 0  # a spot in nobody's way, the table's first
            if (ok & on_table).any():
                ok &= on_table
        elif ok.any():
            # A crowded table with no staging room may have no spot off every target: lazily
            # (as TRLB does), use the one on the fewest; what waits there is moved on before
            # that target is used.
            ok &= on_targets == on_targets[ok].min()
        if not ok.any():
            size = " x ".join(f"{v:.2f}" for v in self.sizes[i])
            where = "on the table or its staging area" if self.staging else "on the table"
            raise OrderingError(
                f"no free spot {where} for a buffer move of {self.names[i]} ({size}): "
                f"{tries} random spots all touch an object or a target footprint "
                f"(clearance {gap:.3f}); clear some space or move objects off the table")
        near = np.linalg.norm(xy - s.pose[i, :2], axis=-1)
        near[~ok] = np.inf
        if self.off_table or not (ok & on_table).any():
            # Off the table, on a side table that may have to take more: the spot that
            # leaves the widest free strip there, not the nearest (a tray put down in the
            # middle of it leaves room for no magazine).
            room = self._room_left(poses, half, box, region, s, i, gap)
            room[~ok] = -np.inf
            near[room < room.max() - 1e-9] = np.inf
        return poses[int(near.argmin())]

    def _room_left(self, poses: np.ndarray, half: np.ndarray, box: np.ndarray,
                   region: np.ndarray, s: _State, i: int, gap: float) -> np.ndarray:
        """``(tries,)``: for each spot off the table, how much room it leaves in its region:
        of the strips between the spot and the region's edges (each the region's full width
        or depth, with nothing else standing in it), the best by how many of the objects
        still to move would fit in it (with ``gap`` around), then by its area. 0 for spots
        on the table. A laptop laid across a side table leaves no strip a keyboard fits in;
        laid along its far edge, it does."""
        lo, hi = poses[:, :2] - half, poses[:, :2] + half
        others = [j for j in range(len(self.names)) if j != i]
        o_half = geometry.half_extents(self.sizes[others], s.pose[others, 2])
        o_lo, o_hi = s.pose[others, :2] - o_half, s.pose[others, :2] + o_half
        strips = np.stack([  # (tries, 4 sides, [x0, y0, x1, y1])
            np.stack([box[:, 0], box[:, 1], lo[:, 0], box[:, 3]], -1),
            np.stack([hi[:, 0], box[:, 1], box[:, 2], box[:, 3]], -1),
            np.stack([box[:, 0], box[:, 1], box[:, 2], lo[:, 1]], -1),
            np.stack([box[:, 0], hi[:, 1], box[:, 2], box[:, 3]], -1)], 1)
        w = np.maximum(strips[..., 2] - strips[..., 0], 0)
        h = np.maximum(strips[..., 3] - strips[..., 1], 0)
        area = w * h
        if len(others):
            blocked = ((o_lo[None, None, :, 0] < strips[..., 2, None])
                       & (o_hi[None, None, :, 0] > strips[..., 0, None])
                       & (o_lo[None, None, :, 1] < strips[..., 3, None])
                       & (o_hi[None, None, :, 1] > strips[..., 1, None])).any(-1)
            area = np.where(blocked, 0.0, area)
            w, h = np.where(blocked, 0.0, w), np.where(blocked, 0.0, h)
        waiting = [j for j in sorted(s.todo) if j != i]
        if waiting:
            need = self.sizes[waiting] + 2 * gap  # (M, 2)
            fit = (((need[:, 0] <= w[..., None]) & (need[:, 1] <= h[..., None]))
                   | ((need[:, 1] <= w[..., None]) & (need[:, 0] <= h[..., None])))
            area = area + 1e3 * fit.sum(-1)
        return np.where(region > 0, area.max(1), 0.0)

    def _move(self, s: _State, i: int, goal: np.ndarray, kind: str) -> None:
        onto = s.support_goal.get(i) if kind == "direct" else None
        before = s.support_now.get(i)
        s.moves.append(Move(object=self.names[i], kind=kind,  # type: ignore[arg-type]
                            start=tuple(float(v) for v in s.pose[i]),
                            goal=tuple(float(v) for v in goal),
                            onto=self.names[onto] if onto is not None else None,
                            support_before=self.names[before] if before is not None else None))
        s.pose[i] = goal
        s.support_now.pop(i, None)
        if onto is not None:
            s.support_now[i] = onto


def buffer_spot(current: Scene, target: Scene, name: str,
                supports: dict[str, str] | None = None, seed: int = 0,
                reachable: Callable[[np.ndarray], np.ndarray] | None = None,
                clearance: float = 0.0, in_place: set[str] | frozenset = frozenset(),
                staging: tuple[tuple[float, float, float, float], ...] = ()
                ) -> tuple[float, float, float]:
    """A spot on a staging area for ``name``, chosen as ``plan_moves`` chooses buffer spots
    (off every footprint, leaving the most room): for an executor that must clear the arm's
    way on the table (a mirror still at its scrambled spot, beside the next target), beyond
    what the footprints alone require. Raises ``OrderingError`` where there is none."""
    if not staging:
        raise OrderingError("no staging area to clear the way to")
    planner = _Planner(current, target, supports, seed, reachable, clearance, in_place,
                       staging)
    planner.off_table = True
    state = planner._state()
    spot = planner._buffer_spot(state, planner.index[name], np.random.default_rng(seed))
    return tuple(float(v) for v in spot)

def strongly_connected(nodes: list[int], edges: list[tuple[int, int]]) -> list[list[int]]:
    """Tarjan's strongly connected components."""
    succ: dict[int, list[int]] = {n: [] for n in nodes}
    for a, b in edges:
        succ[a].append(b)
    index: dict[int, int] = {}
    low: dict[int, int] = {}
    stack: list[int] = []
    on: set[int] = set()
    out: list[list[int]] = []

    def visit(v: int) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in succ[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            out.append(comp)

    for n in nodes:
        if n not in index:
            visit(n)
    return out


def feasible(moves: list[Move], current: Scene, target: Scene,
             supports: dict[str, str] | None = None, clearance: float = 0.0,
             in_place: set[str] | frozenset = frozenset()) -> bool:
    """Whether ``moves``, in this order, can be made from ``current``: each object put
    straight to its target only where nothing stands there any more, on a support already in
    place, with nothing left resting on it; each buffer spot off every other footprint. The
    executor asks before it brings a later move forward (one whose arm path is clear)."""
    planner = _Planner(current, target, supports, 0, None, clearance, in_place)
    s = planner._state()
    for m in moves:
        i = planner.index.get(m.object)
        if i is None:
            return False
        goal = np.array(m.goal, float)
        if m.kind == "direct":
            if not planner._free(s, i):
                return False
            planner._move(s, i, goal, "direct")
            s.todo.discard(i)
            continue
        if any(b == i and a in s.todo for a, b in s.support_now.items()):
            return False
        others = [j for j in range(len(planner.names)) if j != i]
        if planner._hits(planner.sizes[i], goal, planner.sizes[others], s.pose[others]).any():
            return False
        planner._move(s, i, goal, "buffer")
    return True


def plan_moves(current: Scene, target: Scene, supports: dict[str, str] | None = None,
               seed: int = 0, reachable: Callable[[np.ndarray], np.ndarray] | None = None,
               clearance: float = 0.0, in_place: set[str] | frozenset = frozenset(),
               staging: tuple[tuple[float, float, float, float], ...] = (),
               late: set[str] | frozenset = frozenset()) -> MovePlan:
    """Moves that take ``current`` (present poses) to ``target`` (the layout).

    ``supports`` maps an object to what it must rest on in the target (from the layout's
    ``on_top_of`` relations; None: inferred from overlapping footprints); ``reachable`` limits
    buffer spots (``(M, 2)`` xy in table units -> ``(M,)`` bool), e.g. to a robot's reach;
    ``clearance`` (table units) is the room a hand needs around a target: an object closer
    than that to it blocks it; ``in_place`` names objects to leave where they are (already
    placed by an earlier plan, within the executor's tolerance); ``staging`` lists areas off
    the table, ``(x0, y0, x1, y1)`` in table units (a side table), where a buffer move may go
    when the table has no spot in nobody's way; ``late`` names objects put off while any
    other can go straight to its target (tall ones: once placed, the arm has to work round
    them).
    Raises ``OrderingError`` when no order exists (no free buffer spot).
    """
    planner = _Planner(current, target, supports, seed, reachable, clearance, in_place,
                       staging, late)
    edges = planner.edges()
    comps = [c for c in strongly_connected(sorted(planner.needs), [(a, b) for a, b, _ in edges])
             if len(c) > 1]
    state, done = planner.run(None)
    if not done:
        raise OrderingError("no order found: every remaining object is blocked and none can "
                            "be lifted to a buffer")
    best = state
    on_cycles = sorted(i for c in comps for i in c)
    minimum: int | None = len(state.buffered)
    if len(on_cycles) <= EXACT_LIMIT:
        # The fewest buffer moves: try every smaller set of objects allowed to use a buffer.
        for k in range(len(comps), len(state.buffered)):
            found = None
            for subset in combinations(on_cycles, k):
                try:
                    trial, ok = planner.run(set(subset))
                except OrderingError:
                    continue
                if ok and len(trial.buffered) <= k:
                    found = trial
                    break
            if found is not None:
                best, minimum = found, len(found.buffered)
                break
    else:
        minimum = None
    names = planner.names
    return MovePlan(moves=best.moves, buffer_moves=len(best.buffered), cycles=len(comps),
                    min_buffer_moves=minimum,
                    edges=[(names[a], names[b], why) for a, b, why in edges],
                    in_place=[n for i, n in enumerate(names) if i not in planner.needs])
