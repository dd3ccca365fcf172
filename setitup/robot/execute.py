"""``execute``: order the moves from the current poses to a layout and carry them out with the
simulated Panda; a report per move and frames a person can watch."""

from __future__ import annotations

import io
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, Field

from setitup import geometry
from setitup.io import write_bytes_atomic
from setitup.models import GroundRelation, Scene
from setitup.robot import SCALE, grasps
from setitup.robot.ordering import MovePlan, OrderingError, plan_moves
from setitup.robot.sim import LINK_MARGIN

FORMAT = "setitup-execution/1"
#: A placed object counts as at its goal within these (the issue's goal: 2 cm, 10 degrees).
POSITION_TOL_M = 0.02
ANGLE_TOL_DEG = 10.0
#: Another object moved more than this, or tipped more than this, was disturbed.
DISTURB_M = 0.01
TIPPED_DEG = 20.0
#: Re-orderings allowed per episode after pushes.
MAX_REPLANS = 5


class MoveResult(BaseModel):
    index: int
    object: str
    kind: Literal["direct", "buffer"]
    grasp: Literal["fingers", "assisted"]
    success: bool
    position_error_m: float = Field(description="placed centre to the move's goal")
    angle_error_deg: float = Field(description="modulo the footprint's symmetry")
    disturbed: list[str] = Field(default_factory=list,
                                 description="other objects moved > 1 cm or tipped")
    note: str = ""


class FinalPose(BaseModel):
    object: str
    position_error_m: float
    angle_error_deg: float
    tipped: bool


class ExecutionReport(BaseModel):
    format: str = FORMAT
    success: bool = Field(description="every object within tolerance of its target, nothing "
                                      "tipped, every move succeeded")
    scale_m_per_unit: float
    robot_rail_m: tuple[tuple[float, float], float] = Field(
        description="the rail the robot's base slides on beside the table: x range, y")
    rail_side: str = Field(default="back", description="the long edge the rail runs along "
                           "(back, or front where tall things stand at the back)")
    staging_area: list[tuple[float, float, float, float]] = Field(
        default_factory=list, description="the side table buffer moves may use, "
        "(x0, y0, x1, y1) in table units")
    rail_moves: int = Field(description="times the robot slid along its rail between moves")
    tolerance: dict[str, float]
    plan: MovePlan
    moves: list[MoveResult]
    replans: int = Field(default=0, description="times the remaining moves were ordered again "
                                                "because a move pushed an object still to move")
    reorders: int = Field(default=0, description="times a later move was made first because "
                          "the arm could not reach the next one cleanly")
    extra_buffer_moves: int = Field(default=0, description="buffer moves beyond the plan's: "
                                    "an object moved to the side table out of the arm's way "
                                    "where nothing else could go first")
    final: list[FinalPose]
    notes: list[str] = Field(default_factory=list, description="what went wrong in the "
                             "episode beyond single moves")
    simulated_seconds: float
    wall_seconds: float
    frames: list[str] = Field(default_factory=list)
    animation: str | None = None

    def summary(self) -> str:
        ok = sum(m.success for m in self.moves)
        worst = max((f.position_error_m for f in self.final), default=0.0)
        worst_a = max((f.angle_error_deg for f in self.final), default=0.0)
        return (f"{'success' if self.success else 'FAILED'}: {ok}/{len(self.moves)} moves ok "
                f"({self.plan.buffer_moves} buffer, dependency-graph cycles "
                f"{self.plan.cycles}); worst final error {100 * worst:.1f} cm, {worst_a:.1f} deg;"
                f" {self.simulated_seconds:.0f} s simulated in {self.wall_seconds:.1f} s")


def supports_from_relations(relations: list[GroundRelation], library) -> dict[str, str]:
    """What rests on what in a layout: every ground relation whose type stacks its arguments
    (``on_top_of(a, b)``: a rests on b)."""
    out = {}
    for g in relations:
        rel = library.get(g.relation)
        if rel is not None and rel.stacks is not None:
            upper, lower = rel.stacks
            out[g.objects[upper]] = g.objects[lower]
    return out


def execute(layout: Scene, current: Scene, relations: list[GroundRelation] | None = None,
            out: str | Path | None = None, seed: int = 0, scale: float = SCALE,
            gui: bool = False, frames: bool = True, registry=None) -> ExecutionReport:
    """Move the objects from ``current`` to ``layout`` with the simulated Panda.

    ``relations`` are the layout's ground relations (stacks come from them; without them
    overlapping footprints say what rests on what). ``out`` gets ``execution.json``, the frames
    (``frames/000.png`` ...) and ``episode.gif``. Raises ``OrderingError`` when no order exists.
    """
    from setitup.registry import get_registry
    from setitup.robot.sim import SimSettings, Simulation, rail_side_for, staging_for

    t0 = time.perf_counter()
    reg = registry or get_registry()
    supports = supports_from_relations(relations, reg.relations) if relations else None
    current = _aligned(layout, current)
    side = rail_side_for([layout, current], scale)
    sim = Simulation(current, SimSettings(scale=scale, gui=gui, frames=frames, rail_side=side,
                                          staging=staging_for(layout, scale)))
    try:
        episode = _Episode(sim, layout, current, supports, scale, seed)
        episode.run()
        final = episode.final_poses()
        simulated = sim.steps * sim.s.time_step
        pictures = list(sim.frames)
        rail, rail_moves = sim.rail, sim.base_moves
    finally:
        sim.close()
    results = episode.results
    success = all(m.success for m in results) and all(
        f.position_error_m <= POSITION_TOL_M and f.angle_error_deg <= ANGLE_TOL_DEG
        and not f.tipped for f in final)
    report = ExecutionReport(
        success=success, scale_m_per_unit=scale, robot_rail_m=rail, rail_moves=rail_moves,
        rail_side=side, staging_area=list(sim.staging),
        tolerance={"position_m": POSITION_TOL_M, "angle_deg": ANGLE_TOL_DEG,
                   "disturbed_m": DISTURB_M, "tipped_deg": TIPPED_DEG},
        plan=episode.plan, moves=results, replans=episode.replans, reorders=episode.reorders,
        extra_buffer_moves=episode.cleared, final=final, notes=episode.notes,
        simulated_seconds=simulated, wall_seconds=time.perf_counter() - t0)
    if out is not None:
        report = _write(Path(out), report, pictures)
    return report


class _Episode:
    """One run of the moves in the simulation: the plan, then each move in turn, with the
    three ways the arm's situation changes the plan (a later move made first, something
    moved out of the way first, the rest ordered again after a push)."""

    def __init__(self, sim, layout: Scene, current: Scene, supports, scale: float, seed: int):
        from setitup.robot.sim import TALL

        self.sim, self.layout, self.current, self.supports = sim, layout, current, supports
        self.scale, self.seed = scale, seed
        # Tall things last where the order allows: once a mirror stands at its place, the arm
        # has to work round it.
        self.late = {o.name for o in layout.objects if (o.height or 0.1) * scale >= TALL}
        self.plan = self._order(current, seed)
        self.objects = {o.name: o for o in layout.objects}
        self.queue = list(self.plan.moves)
        self.placed: set[str] = set()  # at their targets: a push on them is a failure
        self.results: list[MoveResult] = []
        self.notes: list[str] = []
        self.replans = self.reorders = self.cleared = 0

    def _order(self, present: Scene, seed: int, in_place: set[str] = frozenset()) -> MovePlan:
        return plan_moves(present, self.layout, self.supports, seed=seed,
                          reachable=self.sim.reachable, clearance=HAND_CLEARANCE / self.scale,
                          in_place=in_place, staging=self.sim.staging, late=self.late)

    def run(self) -> None:
        from setitup.robot.sim import angle_error

        self.sim.frame()
        while self.queue:
            if not self.sim.on_a_surface(self.queue[0].object):
                move = self.queue.pop(0)  # knocked off the table: out of the arm's reach
                self.results.append(_fallen(self.sim, move, self.objects[move.object],
                                            len(self.results) + 1, angle_error))
                continue
            ap = self._approach_next()
            move = self.queue.pop(0)
            result = _carry(self.sim, move, self.objects[move.object], len(self.results) + 1,
                            angle_error, self.placed, ap)
            self.results.append(result)
            self.sim.frame()
            if move.kind == "direct":
                self.placed.add(move.object)
            self._replan_after_push(result)

    def _approach_next(self):
        """The approach to the next move; where the arm is blocked, a later move that can go
        first is brought forward, else what stands in the way goes to the side table first."""
        ap = _approach(self.sim, self.queue[0], self.objects[self.queue[0].object])
        if not ap.blocked or len(self.queue) < 2:
            return ap
        ahead = _bring_forward(self.sim, self.queue, ap, self.objects, self.current,
                               self.layout, self.supports, self.placed, self.scale)
        if ahead is not None:
            j, ap = ahead
            self.queue.insert(0, self.queue.pop(j))
            self.reorders += 1
            return ap
        # Nothing else can go first: move what stands in the way (still to be moved itself)
        # to the side table, one buffer move more than the plan.
        clear = _clear_the_way(self.sim, self.queue, ap, self.current, self.layout,
                               self.supports, self.placed, self.scale, self.seed)
        if clear is None:
            return ap
        self.notes.append(f"before move {len(self.results) + 1}: {clear.object} to the side "
                          f"table, out of the arm's way to {self.queue[0].object}")
        self.queue.insert(0, clear)
        self.cleared += 1
        return _approach(self.sim, clear, self.objects[clear.object])

    def _replan_after_push(self, result: MoveResult) -> None:
        """Something still to be moved was pushed: order the rest again from where everything
        stands now (the old plan's footprints are out of date)."""
        pushed = [n for n in result.disturbed if n not in self.placed]
        if not (pushed and self.queue and self.replans < MAX_REPLANS):
            return
        self.replans += 1
        try:
            self.queue = self._order(_actual(self.sim, self.current), self.seed + self.replans,
                                     in_place=self.placed).moves
        except OrderingError as exc:  # carry on with the old order, and say so
            self.notes.append(f"after move {len(self.results)}: no new order ({exc}); the old "
                              f"one went on")

    def final_poses(self) -> list[FinalPose]:
        from setitup.robot.sim import angle_error

        final = []
        for o in self.layout.objects:
            pose, _, tilt = self.sim.pose(o.name)
            target = np.array(o.pose.as_tuple())
            final.append(FinalPose(
                object=o.name,
                position_error_m=float(np.linalg.norm(pose[:2] - target[:2]) * self.scale),
                angle_error_deg=angle_error(o, pose[2], target[2]), tipped=tilt > TIPPED_DEG))
        return final


def _aligned(layout: Scene, current: Scene) -> Scene:
    """``current`` in the layout's object order, with the layout's object details (size,
    render kind, height), so both describe the same bodies."""
    from setitup.errors import InvalidInputError

    cur = {o.name: o for o in current.objects}
    missing = [o.name for o in layout.objects if o.name not in cur]
    if missing:
        raise InvalidInputError(f"the current scene lacks {', '.join(missing)}")
    unposed = [o.name for o in layout.objects if cur[o.name].pose is None]
    if unposed:
        raise InvalidInputError(f"the current scene has no pose for {', '.join(unposed)}")
    extra = [n for n in cur if n not in {o.name for o in layout.objects}]
    if extra:
        raise InvalidInputError(f"the current scene has objects the layout lacks: "
                                f"{', '.join(extra)}")
    objects = [o.model_copy(update={"pose": cur[o.name].pose}) for o in layout.objects]
    return layout.model_copy(update={"objects": objects})


def _actual(sim, scene: Scene) -> Scene:
    """``scene`` with the simulated objects' present poses."""
    return scene.with_poses(np.stack([sim.pose(o.name)[0] for o in scene.objects]))


@dataclass
class _Approach:
    """How a move will be made: the rail stop, the grasp, and what the rehearsal found."""

    base_x: float
    grasp: grasps.Grasp
    miss: float
    cut: float
    hit: set[str]
    z0: float  # the object's base now (m)
    base_z: float  # what it will stand on (m)
    tallest: float  # the highest top along the carry (m)
    reach: bool  # pick and place within reach from one rail stop
    #: Where the base slides to, holding the object, before the place (None: it stays).
    place_x: float | None = None

    @property
    def clean(self) -> bool:
        return self.cut == 0 and self.miss <= 0.005

    @property
    def blocked(self) -> bool:
        return self.cut > BLOCKED_CUT or self.miss > BLOCKED_MISS


def _approach(sim, move, obj) -> _Approach:
    """Where on the rail to stand, which way round and where along the object to hold it.

    The hand is far larger than a perfume bottle, and lowered with its long side towards a
    mirror it knocks the mirror over; an elbow reaching past a monitor can too. The hand is
    the same turned by half a turn, the object is not, and it may turn either way round. The
    grasps that keep the hand's footprint clear come first (``grasps.ranked``); the best few
    at each of a few rail stops are then rehearsed on the arm itself (``arm_check``)."""
    k = sim.s.scale
    pose, z0, _ = sim.pose(move.object)
    h = sim.heights[move.object]
    size = (obj.size[0] * k, obj.size[1] * k)
    goal = np.array(move.goal)
    xy, gxy = pose[:2] * k, goal[:2] * k
    base_z = _support_top(sim, move.onto)
    standing = []
    for n in sim.bodies:
        if n != move.object:
            q, z, _ = sim.pose(n)
            standing.append(grasps.Obstacle(
                size=(sim.objects[n].size[0] * k, sim.objects[n].size[1] * k),
                pose=(float(q[0] * k), float(q[1] * k), float(q[2])), top=z + sim.heights[n]))
    # Carried high enough that the object's bottom clears whatever stands along the way.
    tallest = _tallest_between(standing, xy, gxy, float(np.hypot(*size)))
    stops = sim.rail_stops([xy, gxy], RAIL_STOPS)
    reach = stops[0][1] >= 0

    def rehearse(pick_x: float, place_x: float, g: grasps.Grasp):
        o = np.asarray(g.offset)
        at_pick = xy + geometry.rotation(pose[2]) @ o
        at_place = gxy + geometry.rotation(goal[2]) @ o
        carry = tallest + g.grip + sim.s.carry_clearance
        place_yaw = g.yaw + g.turn
        pick = [([*at_pick, carry], g.yaw, None), ([*at_pick, z0 + g.grip], g.yaw, {move.object}),
                ([*at_pick, carry], g.yaw, None)]
        place = [([*at_place, carry], place_yaw, None),
                 ([*at_place, base_z + g.grip + 0.003], place_yaw, {move.object, move.onto})]
        if place_x == pick_x:
            miss, cut, hit, _ = sim.arm_check(pick_x, pick + place, g.opening)
        else:  # lift, slide along the rail holding it, place
            miss, cut, hit, q = sim.arm_check(pick_x, pick, g.opening)
            m2, c2, h2, _ = sim.arm_check(place_x, place, g.opening, start=q)
            miss, cut, hit = max(miss, m2), cut + c2, hit | h2
        key = 1e3 * max(0.0, miss - 0.005) + 100 * cut + g.key
        return key, _Approach(pick_x, g, miss, cut, hit, z0, base_z, tallest, reach,
                              None if place_x == pick_x else place_x)

    best = None
    holds = grasps.holds(size, h, pose[2], goal[2], xy, gxy, z0, base_z, standing, standing)
    for base_x, _ in stops:
        options = grasps.ranked(holds, sim.neutral(xy, base_x), sim.neutral(gxy, base_x))
        for g in _diverse(options, GRASPS_TRIED):
            trial = rehearse(base_x, base_x, g)
            if best is None or trial[0] < best[0]:
                best = trial
            if trial[1].clean:
                break  # the rest at this stop rank lower and fare no better
        if best[1].clean:
            break  # stops come best reach first; a clean rehearsal there will do
    if best[1].miss > BLOCKED_MISS:
        # No one place on the rail reaches both well (a mirror carried from the side table to
        # the far edge, up at carry height): pick from one, slide holding it, place from
        # another.
        for pick_x, _ in sim.rail_stops([xy], SPLIT_STOPS):
            for place_x, _ in sim.rail_stops([gxy], SPLIT_STOPS):
                if abs(place_x - pick_x) < 0.01:
                    continue
                options = grasps.ranked(holds, sim.neutral(xy, pick_x),
                                        sim.neutral(gxy, place_x))
                for g in _diverse(options, SPLIT_GRASPS):
                    trial = rehearse(pick_x, place_x, g)
                    if trial[0] + SLIDE_PENALTY < best[0]:
                        best = trial
    return best[1]


def _bring_forward(sim, queue: list, first: _Approach, objects, current: Scene,
                   layout: Scene, supports, placed: set[str], scale: float):
    """A later move to make before ``queue[0]``, whose arm path is blocked (``first``): one
    of what blocks it if that can move now, else the next clear one, as long as the order
    stays feasible (``ordering.feasible``); ``(index, approach)`` or None."""
    from setitup.robot.ordering import feasible

    here = _actual(sim, current)
    later = list(range(1, len(queue)))
    later.sort(key=lambda j: (queue[j].object not in first.hit, j))
    tried = 0
    for j in later:
        if tried == LOOKAHEAD:
            break
        order = [queue[j], *queue[:j], *queue[j + 1:]]
        if not feasible(order, here, layout, supports, HAND_CLEARANCE / scale, placed):
            continue
        tried += 1
        ap = _approach(sim, queue[j], objects[queue[j].object])
        if not ap.blocked:
            return j, ap
    return None


def _clear_the_way(sim, queue: list, first: _Approach, current: Scene, layout: Scene,
                   supports, placed: set[str], scale: float, seed: int):
    """A buffer move to the side table for the first object in ``first``'s way that is still
    to be moved, or None (nothing such, or no room)."""
    from setitup.robot.ordering import Move, buffer_spot

    pending = {m.object for m in queue[1:]}
    for name in sorted(first.hit):
        if name not in pending or name in placed or name == queue[0].object:
            continue
        here = _actual(sim, current)
        try:
            spot = buffer_spot(here, layout, name, supports, seed, sim.reachable,
                               HAND_CLEARANCE / scale, placed, sim.staging)
        except OrderingError:
            continue
        now = sim.pose(name)[0]
        return Move(object=name, kind="buffer", start=tuple(float(v) for v in now), goal=spot)
    return None


def _fallen(sim, move, obj, index: int, angle_error) -> MoveResult:
    """The move of an object that is no longer on the table, not made."""
    k = sim.s.scale
    at, _, _ = sim.pose(move.object)
    goal = np.array(move.goal)
    return MoveResult(index=index, object=move.object, kind=move.kind,
                      grasp=grasps.kind_of((obj.size[0] * k, obj.size[1] * k),
                                           sim.heights[move.object]),
                      success=False,
                      position_error_m=float(np.linalg.norm(at[:2] - goal[:2]) * k),
                      angle_error_deg=angle_error(obj, at[2], goal[2]),
                      note="knocked off the table earlier: not picked up")


def _carry(sim, move, obj, index: int, angle_error, placed: set[str] = frozenset(),
           ap: _Approach | None = None) -> MoveResult:
    """One top-down pick-and-place, measured: what the approach could not avoid, the pick,
    the carry and place, then where the object and its neighbours ended up."""
    others = {n: sim.pose(n) for n in sim.bodies if n != move.object}
    ap = ap or _approach(sim, move, obj)
    note = _approach_notes(ap)
    held, carry_z = _pick(sim, move, ap, note)
    _place(sim, move, ap, held, carry_z, note)
    return _measured(sim, move, obj, index, angle_error, placed, others, ap, note)


def _approach_notes(ap: _Approach) -> list[str]:
    note = []
    if not ap.reach:
        note.append("pick and place are not both within reach from one place on the rail")
    if ap.place_x is not None:
        note.append(f"carried along the rail from {ap.base_x:.2f} m to {ap.place_x:.2f} m")
    if ap.grasp.wrist > grasps.WRIST_RANGE:
        note.append("the wrist cannot turn the object all the way")
    if ap.cut > 0:
        note.append(f"no grasp keeps the arm {100 * LINK_MARGIN:.1f} cm clear of "
                    f"{', '.join(sorted(ap.hit))} (it comes {100 * ap.cut:.1f} cm nearer, "
                    "summed)")
    return note


def _pick(sim, move, ap: _Approach, note: list[str]) -> tuple[np.ndarray, float]:
    """Up, folded, along the rail, above the object, open, down, close, hold, up. Returns
    where the object sits relative to the hand (metres) and the carrying height."""
    k, g = sim.s.scale, ap.grasp
    pose, z0, _ = sim.pose(move.object)
    carry_z = ap.tallest + g.grip + sim.s.carry_clearance
    hand_xy = pose[:2] * k + geometry.rotation(pose[2]) @ np.asarray(g.offset)
    # Up first, where the hand is: from the folded start or the last place, a straight line
    # to above the pick can pass through something tall standing in between (a mirror).
    here = sim.hand_position()
    if here[2] < carry_z - 0.005:
        sim.move_to([here[0], here[1], carry_z], sim.wrist_yaw(), 60)
    # Then folded, the posture the grasp was rehearsed from, and along the rail.
    sim.fold()
    sim.slide_to(ap.base_x)
    sim.move_to([*hand_xy, carry_z], g.yaw, 150)
    sim.grip(g.opening)
    err = sim.move_to([*hand_xy, z0 + g.grip], g.yaw, 120)
    if err > 0.01:
        note.append(f"pick out of reach by {100 * err:.1f} cm")
    frame = sim.grasp_frame(move.object)
    # The object keeps its place relative to the hand (as it was when the grasp was aimed).
    held = pose[:2] * k - sim.hand_position()[:2]
    # Closed onto the object's sides, not to nothing: the hold is the constraint below, and
    # fingers squeezing with all their force sink into a 6 g lipstick, tip it over in the
    # hand and do not let go of it.
    sim.grip(max(0.0, g.opening - grasps.FINGER_SLACK - SQUEEZE), 60)
    sim.attach(move.object, frame)
    sim.move_to([*hand_xy, carry_z], g.yaw, 120)
    return held, carry_z


def _place(sim, move, ap: _Approach, held: np.ndarray, carry_z: float,
           note: list[str]) -> None:
    """Along the rail if the place needs it, over the goal turning by the change of angle,
    down, release, a little up to check the fingers let go, up."""
    g = ap.grasp
    if ap.place_x is not None:
        sim.slide_to(ap.place_x, holding=True)
    # Where the hand must be for the object to land on its goal: it turns with the hand.
    place_xy = np.array(move.goal)[:2] * sim.s.scale - geometry.rotation(g.turn) @ held
    place_yaw, place_z = g.yaw + g.turn, ap.base_z + g.grip + 0.003
    sim.move_to([*place_xy, carry_z], place_yaw, 200)
    err = sim.move_to([*place_xy, place_z], place_yaw, 150)
    if err > 0.01:
        note.append(f"place out of reach by {100 * err:.1f} cm")
    sim.release()
    sim.grip(g.opening, 40)
    # Up a little, and look: fingers that still press on the object lift it off its place.
    let_go_z = sim.pose(move.object)[1]
    sim.move_to([*place_xy, place_z + LET_GO_CHECK], place_yaw, 40)
    if sim.pose(move.object)[1] > let_go_z + 0.005:
        sim.move_to([*place_xy, place_z], place_yaw, 40)
        sim.grip(grasps.FINGER_OPENING, 60)
        note.append("it rose with the fingers; let go again with them wide open")
    sim.move_to([*place_xy, carry_z], place_yaw, 100)
    sim.settle(60)


def _measured(sim, move, obj, index: int, angle_error, placed: set[str], others: dict,
              ap: _Approach, note: list[str]) -> MoveResult:
    """The move's result: the object's errors at rest, and what else it pushed or tipped."""
    k, goal = sim.s.scale, np.array(move.goal)
    at, z_at, tilt = sim.pose(move.object)
    pos_err = float(np.linalg.norm(at[:2] - goal[:2]) * k)
    ang_err = angle_error(obj, at[2], goal[2])
    resting = abs(z_at - ap.base_z) < 0.01
    if not resting:
        note.append(f"not resting where it was put ({100 * (z_at - ap.base_z):+.1f} cm)")
    disturbed = []
    for n, (before, _, tilt_before) in others.items():
        after, _, tilt_after = sim.pose(n)
        if (np.linalg.norm(after[:2] - before[:2]) * k > DISTURB_M
                or tilt_after - tilt_before > TIPPED_DEG):
            disturbed.append(n)
    if tilt > TIPPED_DEG:
        note.append(f"tipped over ({tilt:.0f} deg)")
    # A push on something still to be moved is reported (and the rest is ordered again); a push
    # on something already placed undoes work, so the move failed.
    ok = (pos_err <= POSITION_TOL_M and ang_err <= ANGLE_TOL_DEG and tilt <= TIPPED_DEG
          and resting and not [n for n in disturbed if n in placed])
    return MoveResult(index=index, object=move.object, kind=move.kind, grasp=ap.grasp.kind,
                      success=ok, position_error_m=pos_err, angle_error_deg=ang_err,
                      disturbed=disturbed, note="; ".join(note))


#: Rail stops, and grasps at each, tried on the arm before a move (``Simulation.arm_check``).
RAIL_STOPS = 5
#: Where no stop reaches both: stops tried for the pick and for the place, grasps for each
#: pair, and what a slide holding the object costs in the ranking (0.5 cm of cut).
SPLIT_STOPS = 3
SPLIT_GRASPS = 3
SLIDE_PENALTY = 0.5
#: A move whose best rehearsal comes this much nearer than LINK_MARGIN to something (summed),
#: or misses by this much, waits for a later one where the order allows (up to LOOKAHEAD
#: later moves rehearsed).
BLOCKED_CUT = 0.01
BLOCKED_MISS = 0.015
LOOKAHEAD = 4
#: How far inside the object's width the fingers close (m, both together; see ``_carry``).
SQUEEZE = 0.0
#: How far the hand rises after letting go before it checks the object stayed down (m).
LET_GO_CHECK = 0.015
#: Room (m) kept on each side of a carry's corridor (``_tallest_between``).
CARRY_SIDE = 0.03
GRASPS_TRIED = 6
#: Room the hand needs around a target beyond its footprint (metres): what stands closer is
#: moved first (the ordering's clearance).
HAND_CLEARANCE = 0.012


def _tallest_between(standing: list, a: np.ndarray, b: np.ndarray, width: float) -> float:
    """The highest top (m) among ``standing`` obstacles in the corridor a carry from ``a`` to
    ``b`` (m) sweeps: as wide as the object's diagonal ``width`` or the hand, whichever is
    wider, and ``CARRY_SIDE`` more on each side. Only those count: clearing the tallest
    thing anywhere on the table (a mirror) lifts everything else out of the arm's reach."""
    if not standing:
        return 0.0
    width = max(width, float(np.hypot(*grasps.PALM))) + 2 * CARRY_SIDE
    d = np.asarray(b, float) - np.asarray(a, float)
    corridor = np.array([float(np.hypot(*d)) + width, width])
    centre = [*(0.5 * (np.asarray(a) + np.asarray(b))), math.atan2(d[1], d[0])]
    sizes = np.array([o.size for o in standing], float)
    poses = np.array([o.pose for o in standing], float)
    depth, _ = geometry.separation(corridor, np.array(centre), sizes, poses)
    tops = [o.top for o, hit in zip(standing, depth > 0, strict=True) if hit]
    return max(tops, default=0.0)


def _diverse(options: list, count: int) -> list:
    """The best ``count`` grasps, no more than two of one kind turned one way: the seven
    offsets along one side of an object are all blocked, or all clear, together."""
    out, seen = [], {}
    for g in options:
        way = (g.kind, round(math.remainder(g.yaw, math.pi), 2))
        if seen.get(way, 0) < 2:
            seen[way] = seen.get(way, 0) + 1
            out.append(g)
            if len(out) == count:
                break
    return out


def _support_top(sim, onto: str | None) -> float:
    if onto is None:
        return 0.0
    _, z, _ = sim.pose(onto)
    return z + sim.heights[onto]


def _write(folder: Path, report: ExecutionReport, pictures: list[np.ndarray]) -> ExecutionReport:
    """Frames, the animation and ``execution.json``, each written to a temporary name and
    renamed (nothing half-written is left behind)."""
    from PIL import Image

    from setitup.io import write_text_atomic

    folder.mkdir(parents=True, exist_ok=True)
    names = []
    if pictures:
        (folder / "frames").mkdir(exist_ok=True)
        for i, img in enumerate(pictures):
            name = f"frames/{i:03d}.png"
            buf = io.BytesIO()
            Image.fromarray(img).save(buf, format="PNG")
            write_bytes_atomic(folder / name, buf.getvalue())
            names.append(name)
        buf = io.BytesIO()
        images = [Image.fromarray(img) for img in pictures]
        images[0].save(buf, format="GIF", save_all=True, append_images=images[1:],
                       duration=700, loop=0)
        write_bytes_atomic(folder / "episode.gif", buf.getvalue())
    report = report.model_copy(update={"frames": names,
                                       "animation": "episode.gif" if pictures else None})
    write_text_atomic(folder / "execution.json", report.model_dump_json(indent=2) + "\n")
    return report
