"""``execute``: order the moves from the current poses to a layout and carry them out with the
simulated Panda; a report per move and frames a person can watch."""

from __future__ import annotations

import io
import math
import time
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, Field

from setitup.models import GroundRelation, Scene
from setitup.robot.ordering import MovePlan, plan_moves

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
    final: list[FinalPose]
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


def supports_from_relations(relations: list[GroundRelation], catalog) -> dict[str, str]:
    """What rests on what in a layout: every ground relation whose type stacks its arguments
    (``on_top_of(a, b)``: a rests on b)."""
    out = {}
    for g in relations:
        rel = catalog.get(g.relation)
        if rel is not None and rel.stacks is not None:
            upper, lower = rel.stacks
            out[g.objects[upper]] = g.objects[lower]
    return out


def execute(layout: Scene, current: Scene, relations: list[GroundRelation] | None = None,
            out: str | Path | None = None, seed: int = 0, scale: float = 0.32,
            gui: bool = False, frames: bool = True, registry=None) -> ExecutionReport:
    """Move the objects from ``current`` to ``layout`` with the simulated Panda.

    ``relations`` are the layout's ground relations (stacks come from them; without them
    overlapping footprints say what rests on what). ``out`` gets ``execution.json``, the frames
    (``frames/000.png`` ...) and ``episode.gif``. Raises ``OrderingError`` when no order exists.
    """
    from setitup.registry import get_registry
    from setitup.robot.sim import (
        SimSettings,
        Simulation,
        angle_error,
        grasp_yaw,
        rail_side_for,
    )

    t0 = time.perf_counter()
    reg = registry or get_registry()
    supports = supports_from_relations(relations, reg.relations) if relations else None
    current = _aligned(layout, current)
    side = rail_side_for([layout, current], scale)
    sim = Simulation(current, SimSettings(scale=scale, gui=gui, frames=frames, rail_side=side))
    try:
        plan = plan_moves(current, layout, supports, seed=seed, reachable=sim.reachable,
                          clearance=HAND_CLEARANCE / scale, staging=sim.staging)
        sim.frame()
        objects = {o.name: o for o in layout.objects}
        results: list[MoveResult] = []
        queue = list(plan.moves)
        placed: set[str] = set()  # at their targets: a push on them is a failure
        replans = 0
        while queue:
            move = queue.pop(0)
            result = _carry(sim, move, objects[move.object], len(results) + 1, grasp_yaw,
                            angle_error, placed)
            results.append(result)
            sim.frame()
            if move.kind == "direct":
                placed.add(move.object)
            pushed = [n for n in result.disturbed if n not in placed]
            if pushed and queue and replans < MAX_REPLANS:
                # Something still to be moved was pushed: order the rest again from where
                # everything stands now (the old plan's footprints are out of date).
                replans += 1
                queue = plan_moves(_actual(sim, current), layout, supports, seed=seed + replans,
                                   reachable=sim.reachable, clearance=HAND_CLEARANCE / scale,
                                   in_place=placed, staging=sim.staging).moves
        final = []
        for o in layout.objects:
            pose, _, tilt = sim.pose(o.name)
            target = np.array(o.pose.as_tuple())
            final.append(FinalPose(
                object=o.name,
                position_error_m=float(np.linalg.norm(pose[:2] - target[:2]) * scale),
                angle_error_deg=angle_error(o, pose[2], target[2]), tipped=tilt > TIPPED_DEG))
        simulated = sim.steps * sim.s.time_step
        pictures = list(sim.frames)
        rail, rail_moves = sim.rail, sim.base_moves
    finally:
        sim.close()
    success = all(m.success for m in results) and all(
        f.position_error_m <= POSITION_TOL_M and f.angle_error_deg <= ANGLE_TOL_DEG
        and not f.tipped for f in final)
    report = ExecutionReport(
        success=success, scale_m_per_unit=scale, robot_rail_m=rail, rail_moves=rail_moves,
        rail_side=side, staging_area=list(sim.staging),
        tolerance={"position_m": POSITION_TOL_M, "angle_deg": ANGLE_TOL_DEG,
                   "disturbed_m": DISTURB_M, "tipped_deg": TIPPED_DEG},
        plan=plan, moves=results, replans=replans, final=final, simulated_seconds=simulated,
        wall_seconds=time.perf_counter() - t0)
    if out is not None:
        report = _write(Path(out), report, pictures)
    return report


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


def _carry(sim, move, obj, index: int, grasp_yaw, angle_error,
           placed: set[str] = frozenset()) -> MoveResult:
    """One top-down pick-and-place, measured."""
    k = sim.s.scale
    others = {n: sim.pose(n) for n in sim.bodies if n != move.object}
    pose, z0, _ = sim.pose(move.object)
    h = sim.heights[move.object]
    size = (obj.size[0] * k, obj.size[1] * k)
    yaw, width, grasp = grasp_yaw(pose[2], size, h)
    goal = np.array(move.goal)
    turn = math.remainder(goal[2] - pose[2], 2 * math.pi)
    # The fingers open only a little wider than the object: fully open they sweep 2 cm
    # beyond it on either side and push its neighbours. An assisted hold touches the top
    # with the fingers closed.
    opening = min(0.08, width + FINGER_SLACK) if grasp == "fingers" else 0.0
    xy = pose[:2] * k
    note = []
    gxy = goal[:2] * k
    if not sim.go_to_reach([xy, gxy]):
        note.append("pick and place are not both within reach from one place on the rail")
    # The hand is the same turned by half a turn, the object is not, and it may turn either
    # way round: take the grasp and the way that keep the wrist (joint 7) nearest the middle of
    # its range at both ends.
    n_pick, n_place = sim.neutral(xy), sim.neutral(gxy)
    yaw, turn = min(((yaw + j * math.pi, turn + w * 2 * math.pi)
                     for j in range(-3, 4) for w in (-1, 0, 1)),
                    key=lambda c: max(abs(c[0] - n_pick), abs(c[0] + c[1] - n_place)))
    if max(abs(yaw - n_pick), abs(yaw + turn - n_place)) > WRIST_RANGE:
        note.append("the wrist cannot turn the object all the way")
    # The fingertips reach FINGERTIP below the grasp point: pinch at mid-height (no lower than
    # the tips clear the table), or rest the closed tips on top of the object.
    grip_z = z0 + (max(0.5 * h, h - 0.03, FINGERTIP + 0.002) if grasp == "fingers"
                   else h + FINGERTIP - 0.001)
    # Carried high enough that the object's bottom clears everything else standing.
    tallest = max([sim.pose(n)[1] + sim.heights[n] for n in sim.bodies if n != move.object]
                  + [0.0])
    carry_z = tallest + (grip_z - z0) + sim.s.carry_clearance
    # Up first, where the hand is: from the folded start or the last place, a straight line
    # to above the pick can pass through something tall standing in between (a mirror).
    here = sim.hand_position()
    if here[2] < carry_z - 0.005:
        sim.move_to([here[0], here[1], carry_z], sim.wrist_yaw(), 60)
    # Pick: above, open, down, close, hold, up.
    sim.move_to([*xy, carry_z], yaw, 150)
    sim.grip(opening)
    err = sim.move_to([*xy, grip_z], yaw, 120)
    if err > 0.01:
        note.append(f"pick out of reach by {100 * err:.1f} cm")
    frame = sim.grasp_frame(move.object)
    sim.grip(0.0, 60)
    sim.attach(move.object, frame)
    sim.move_to([*xy, carry_z], yaw, 120)
    # Place: carry over the goal turning by the change of angle, down, release, up.
    place_yaw = yaw + turn
    base_z = _support_top(sim, move.onto)
    sim.move_to([*gxy, carry_z], place_yaw, 200)
    err = sim.move_to([*gxy, base_z + (grip_z - z0) + 0.003], place_yaw, 150)
    if err > 0.01:
        note.append(f"place out of reach by {100 * err:.1f} cm")
    sim.release()
    sim.grip(opening, 40)
    sim.move_to([*gxy, carry_z], place_yaw, 100)
    sim.settle(60)
    placed, _, tilt = sim.pose(move.object)
    pos_err = float(np.linalg.norm(placed[:2] - goal[:2]) * k)
    ang_err = angle_error(obj, placed[2], goal[2])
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
          and not [n for n in disturbed if n in placed])
    return MoveResult(index=index, object=move.object, kind=move.kind, grasp=grasp, success=ok,
                      position_error_m=pos_err, angle_error_deg=ang_err, disturbed=disturbed,
                      note="; ".join(note))


#: How far the Panda's fingertips reach below its grasp point (panda_grasptarget), metres.
FINGERTIP = 0.011
#: How far the wrist (joint 7, limits +-2.97 rad) is asked to turn from its middle.
WRIST_RANGE = 2.9
#: How much wider than the object the fingers open (metres, both sides together).
FINGER_SLACK = 0.012
#: Room the hand needs around a target beyond its footprint (metres): what stands closer is
#: moved first (the ordering's clearance).
HAND_CLEARANCE = 0.012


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
            _write_bytes(folder / name, buf.getvalue())
            names.append(name)
        buf = io.BytesIO()
        images = [Image.fromarray(img) for img in pictures]
        images[0].save(buf, format="GIF", save_all=True, append_images=images[1:],
                       duration=700, loop=0)
        _write_bytes(folder / "episode.gif", buf.getvalue())
    report = report.model_copy(update={"frames": names,
                                       "animation": "episode.gif" if pictures else None})
    write_text_atomic(folder / "execution.json", report.model_dump_json(indent=2) + "\n")
    return report


def _write_bytes(path: Path, data: bytes) -> None:
    import os
    import tempfile

    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
