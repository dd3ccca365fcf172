"""A simulated Franka Emika Panda carrying out a move plan in PyBullet (headless by default).

The world: z up, metres; the table frame's origin (front-left corner) at the world origin, its
top at z = 0, 1 table unit = ``scale`` metres (0.32 unless the family says otherwise: the
paper's 33 cm laptop is then about 1 unit wide). Objects look like the renderer's meshes
(``setitup.render.meshes``) and collide as their footprints extruded to their heights (a
cylinder for round things; an object given by a mesh file looks like its mesh and collides as
its convex hull), with mass (density x volume, inertia from trimesh) and friction.
The Panda (``pybullet_data``'s ``franka_panda/panda.urdf``, the URDF of the PyBullet Panda
demo, which turns its world Y up; here Z is up) stands on a rail 10 cm off one long edge of
the table (the back, or the front where tall things stand at the back: ``rail_side_for``),
and slides along it (``rail_of``): folded between moves, or holding an object up at carry
height where no one place on the rail reaches both its pick and its place. A small side table
past the table's right end (``SimSettings.staging``: 40 x 45 cm, or as long as the longest
object needs, ``staging_for``) takes buffer moves a crowded table has no room for. Its
fingers are geared together (a gear constraint between the two finger joints, as in the
demo). Every motion is a straight line of the hand whose joint path
is first solved kinematically, inverse kinematics from waypoint to waypoint within the joint
limits (``_track``), then driven by position control, stepped in simulation, no faster than
``HAND_SPEED``.

There is no general motion planner. What stands in for one: before each move a few rail
stops and grasps are rehearsed kinematically on the arm itself (``arm_check``: every link
against every other object, at the bottom of each descent), and the clearest is taken; every
move starts from the same folded posture (``READY``, the whole arm behind the table edge);
the hand rises where it is before it crosses the table; a carry clears whatever stands along
its corridor. The grasps themselves (``setitup.robot.grasps``) keep the hand's footprint off
tall neighbours.

A top-down pick-and-place: approach above the object, open, descend, close, lift, carry
(turning the hand by the object's change of angle, the way round that keeps the wrist in
range), descend, release, retreat. While carried the object is also held by a fixed
constraint to the hand: friction grasps in PyBullet slip at this time step, and the point
here is the order and the placing, not grasp physics. Objects the fingers can close on with
room to let go (a side under 6.8 cm, at least 1 cm tall) are pinched (``grasp: fingers``);
wider or flatter ones (plates, trays, laptops, napkins, cutlery lying flat), and a pinchable
one wedged where the hand only fits turned along its neighbours, are held once the closed
fingertips touch their top (``grasp: assisted``, as a suction cup would); the report says
which.
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from setitup.models import Scene, SceneObject
from setitup.render import meshes
from setitup.render.scene3d import (
    TABLE_THICKNESS,
    _render_kind,
    family_primitives,
    object_mesh,
    stacked,
)
from setitup.render.topdown import colour
from setitup.robot import SCALE

ARM_JOINTS = list(range(7))
FINGERS = (9, 10)
HAND_LINK = 11  # panda_grasptarget: between the fingertips
LOWER = [-2.9671, -1.8326, -2.9671, -3.1416, -2.9671, -0.0873, -2.9671]
UPPER = [2.9671, 1.8326, 2.9671, 0.0, 2.9671, 3.8223, 2.9671]
#: The folded posture every move starts from: the hand 10 cm in front of the base and 70 cm
#: up, pointing down, the whole arm behind the table edge (a posture reaching over the table
#: stands in whatever tall thing is scrambled near the rail).
READY = [0.0, -0.941, 0.0, -1.743, 0.0, 0.802, 0.785]
ROUND = ("plate", "cylinder", "bowl")
#: How far off the table's edge the robot's rail runs (metres): near enough that the Panda
#: puts a 48 cm mirror down at the far edge from above.
RAIL_OFFSET = 0.10
#: How far below the table top the floor is (metres).
FLOOR_DEPTH = 0.75
#: The staging side table (metres) and its gap to the table's right end.
STAGING_SIZE = (0.4, 0.45)
STAGING_GAP = 0.04


@dataclass
class SimSettings:
    scale: float = SCALE  # metres per table unit
    #: The robot's rail runs this far off the table's edge (metres).
    rail_offset: float = RAIL_OFFSET
    #: Which long edge the rail runs along: "back" (facing the front) or "front" (facing the
    #: back; a dressing table's mirror stands at the back, and an arm reaching over it from
    #: behind sweeps through it). ``rail_side_for`` picks one for a layout.
    rail_side: str = "back"
    time_step: float = 1 / 240
    density: float = 400.0  # kg / m^3, light household objects
    friction: float = 0.9
    carry_clearance: float = 0.04  # metres between a carried object and the tallest other
    #: A side table for buffer moves, ``(width, depth)`` in metres, level with the table, past
    #: its right end at the back (the rail runs on past it); None: buffers on the table only.
    staging: tuple[float, float] | None = STAGING_SIZE
    frames: bool = True
    frame_size: tuple[int, int] = (480, 360)
    gui: bool = False


class Simulation:
    """One PyBullet world: the table, the objects at their current poses, the Panda."""

    def __init__(self, scene: Scene, settings: SimSettings | None = None):
        import pybullet as p
        import pybullet_data

        self.p = p
        self.s = settings or SimSettings()
        self.scene = scene
        self.client = p.connect(p.GUI if self.s.gui else p.DIRECT)
        c = self.client
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=c)
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setTimeStep(self.s.time_step, physicsClientId=c)
        k = self.s.scale
        t = scene.table
        self.table_size = (t.length * k, t.depth * k)
        self.table = self._surface((0.0, 0.0, t.length, t.depth), [0.78, 0.64, 0.45, 1])
        # A floor a table's height down: what falls off lies there instead of falling on
        # for ever (and the arm is not sent a kilometre down after it).
        floor = p.createMultiBody(baseMass=0, baseCollisionShapeIndex=p.createCollisionShape(
            p.GEOM_PLANE, physicsClientId=c), basePosition=[0, 0, -FLOOR_DEPTH],
            physicsClientId=c)
        p.changeDynamics(floor, -1, lateralFriction=self.s.friction, physicsClientId=c)
        self.staging = staging_of(t, k, self.s.staging, self.s.rail_side)
        for rect in self.staging:
            self._surface(rect, [0.62, 0.55, 0.48, 1])
        self.bodies: dict[str, int] = {}
        self.heights: dict[str, float] = {}
        self.com: dict[str, np.ndarray] = {}
        self.objects = {o.name: o for o in scene.objects}
        for obj, base in stacked(scene):
            self.bodies[obj.name] = self._body(obj, base * k)
        self.rail = rail_of(t, k, self.s.rail_offset, self.s.staging, self.s.rail_side)
        self.facing = -math.pi / 2 if self.s.rail_side == "back" else math.pi / 2
        bx, by = float(np.mean(self.rail[0])), self.rail[1]
        self.base = (bx, by)
        self.base_moves = 0
        self.robot = p.loadURDF("franka_panda/panda.urdf", [bx, by, 0.0],
                                p.getQuaternionFromEuler([0, 0, self.facing]),
                                useFixedBase=True, physicsClientId=c)
        gear = p.createConstraint(self.robot, FINGERS[0], self.robot, FINGERS[1],
                                  jointType=p.JOINT_GEAR, jointAxis=[1, 0, 0],
                                  parentFramePosition=[0, 0, 0], childFramePosition=[0, 0, 0],
                                  physicsClientId=c)
        p.changeConstraint(gear, gearRatio=-1, erp=0.1, maxForce=50, physicsClientId=c)
        for j, q in zip(ARM_JOINTS, READY, strict=True):
            p.resetJointState(self.robot, j, q, physicsClientId=c)
        for j in FINGERS:
            p.resetJointState(self.robot, j, 0.04, physicsClientId=c)
            p.changeDynamics(self.robot, j, lateralFriction=1.5, physicsClientId=c)
        self.q = list(READY)
        self.yaw = 0.0
        self.finger = 0.04
        self.hold: int | None = None
        self.frames: list[np.ndarray] = []
        self.steps = 0
        p.resetJointState(self.robot, ARM_JOINTS[-1], 0.0, physicsClientId=c)
        orn = p.getLinkState(self.robot, HAND_LINK, computeForwardKinematics=True,
                             physicsClientId=c)[5]
        #: The hand's yaw with the wrist (joint 7) in the middle of its range, facing the table.
        self.neutral_yaw = p.getEulerFromQuaternion(orn)[2]
        p.resetJointState(self.robot, ARM_JOINTS[-1], READY[-1], physicsClientId=c)
        orn = p.getLinkState(self.robot, HAND_LINK, computeForwardKinematics=True,
                             physicsClientId=c)[5]
        self.yaw = p.getEulerFromQuaternion(orn)[2]
        self.settle(120)

    def _surface(self, rect: tuple[float, float, float, float], rgba: list[float]) -> int:
        """A static slab with its top at z = 0 over ``rect`` (table units): the table, or the
        staging side table beside it."""
        p, c, k = self.p, self.client, self.s.scale
        x0, y0, x1, y1 = rect
        half = [(x1 - x0) * k / 2, (y1 - y0) * k / 2, TABLE_THICKNESS / 2]
        body = p.createMultiBody(
            baseMass=0,
            baseCollisionShapeIndex=p.createCollisionShape(p.GEOM_BOX, halfExtents=half,
                                                           physicsClientId=c),
            baseVisualShapeIndex=p.createVisualShape(p.GEOM_BOX, halfExtents=half,
                                                     rgbaColor=rgba, physicsClientId=c),
            basePosition=[(x0 + x1) * k / 2, (y0 + y1) * k / 2, -half[2]], physicsClientId=c)
        p.changeDynamics(body, -1, lateralFriction=self.s.friction, physicsClientId=c)
        return body

    def close(self) -> None:
        if self.client is not None:
            self.p.disconnect(self.client)
            self.client = None

    # -- bodies -------------------------------------------------------------------------------

    def _body(self, obj: SceneObject, z: float) -> int:
        p, c, k = self.p, self.client, self.s.scale
        h = float(obj.height or 0.1) * k
        if obj.mesh is not None:  # the mesh itself, over the footprint it was planned as
            v, f = object_mesh(obj, k / SCALE)
        else:
            v, f = meshes.primitive(_render_kind(obj), obj.size[0] * k, obj.size[1] * k, h,
                                    family_primitives())
        vv, idx, normals = meshes.flat_shaded((v, f))
        rgb = [x / 255 for x in colour(obj.category)]
        visual = p.createVisualShape(p.GEOM_MESH, vertices=vv.tolist(), indices=idx.tolist(),
                                     normals=normals.tolist(), rgbaColor=[*rgb, 1],
                                     physicsClientId=c)
        # The body collides as its footprint extruded to its height (a cylinder for round
        # things): the render shapes' hulls (a mirror's panel over a narrow stand, a lamp's
        # shade) make top-heavy bodies that fall over before anyone touches them.
        # An object given by a mesh file collides as its mesh's convex hull (Bullet hulls
        # the vertices it is given), its mass and inertia that hull's.
        sx, sy = obj.size[0] * k, obj.size[1] * k
        if obj.mesh is not None:
            solid = (v, f)
        elif _render_kind(obj) in ROUND:
            solid = meshes.frustum(0.5, 0.5, h)
            solid = (solid[0] * [sx, sy, 1.0], solid[1])
        else:
            solid = meshes.box(sx, sy, h)
        mass, com, inertia, hull = _mass_properties(*solid, self.s.density)
        points = hull if obj.mesh is not None else solid[0]
        collision = p.createCollisionShape(p.GEOM_MESH, vertices=points.tolist(),
                                           physicsClientId=c)
        x, y, theta = obj.pose.as_tuple()
        body = p.createMultiBody(baseMass=mass, baseCollisionShapeIndex=collision,
                                 baseVisualShapeIndex=visual,
                                 basePosition=[x * k, y * k, z + 0.001],
                                 baseOrientation=p.getQuaternionFromEuler([0, 0, theta]),
                                 baseInertialFramePosition=list(com), physicsClientId=c)
        p.changeDynamics(body, -1, lateralFriction=self.s.friction, spinningFriction=0.002,
                         rollingFriction=0.0005, localInertiaDiagonal=list(inertia),
                         physicsClientId=c)
        self.heights[obj.name] = h
        self.com[obj.name] = np.asarray(com, float)
        return body

    def on_a_surface(self, name: str) -> bool:
        """Whether ``name`` is still on the table or the staging table (not on the floor)."""
        _, z, _ = self.pose(name)
        return z > -0.05

    def pose(self, name: str) -> tuple[np.ndarray, float, float]:
        """``(x, y, theta)`` in table units, the height of its base (m) and its tilt (deg)."""
        p, k = self.p, self.s.scale
        com, orn = p.getBasePositionAndOrientation(self.bodies[name], physicsClientId=self.client)
        rot = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        # PyBullet reports the centre of mass; the body's own frame is the footprint's centre
        # at its base.
        pos = np.asarray(com) - rot @ self.com[name]
        tilt = math.degrees(math.acos(max(-1.0, min(1.0, rot[2, 2]))))
        theta = math.atan2(rot[1, 0], rot[0, 0])
        return np.array([pos[0] / k, pos[1] / k, theta]), pos[2], tilt

    # -- the arm ------------------------------------------------------------------------------

    def reachable(self, xy: np.ndarray) -> np.ndarray:
        """Table-unit points the hand can reach top-down from some place on the rail."""
        return reach_of(self.scene.table, self.s.scale, self.s.rail_offset,
                        self.s.staging, self.s.rail_side)(xy)

    def rail_stops(self, points: list[np.ndarray], count: int = 5) -> list[tuple[float, float]]:
        """Up to ``count`` places on the rail, ``(x, reach margin)`` best first, spread over
        those from which the hand reaches all ``points`` (metres) top-down (margin >= 0: how far
        inside the reach annulus the worst point lies); just the best one where none does."""
        xs = np.linspace(*self.rail[0], 81)
        d = np.linalg.norm(np.array(points)[None, :, :2]
                           - np.stack([xs, np.full_like(xs, self.rail[1])], -1)[:, None], axis=-1)
        margin = np.minimum(d - REACH[0], REACH[1] - d).min(1)
        best = int(margin.argmax())
        inside = np.flatnonzero(margin >= 0)
        if count <= 1 or len(inside) < 2:
            return [(float(xs[best]), float(margin[best]))]
        picks = {best, *inside[np.linspace(0, len(inside) - 1, count - 1).round().astype(int)]}
        return sorted(((float(xs[i]), float(margin[i])) for i in picks), key=lambda t: -t[1])

    def slide_to(self, x: float, holding: bool = False) -> None:
        """Move the base along the rail to ``x`` (metres): with the arm folded between moves
        (``fold`` first), or ``holding`` an object up at carry height, gliding there at
        0.5 m/s with the arm's posture kept, the object following in the hand (where no
        place on the rail reaches both the pick and the place)."""
        if abs(x - self.base[0]) <= 0.005:
            return
        p, c = self.p, self.client
        if holding:
            start = self.base[0]
            n = max(1, int(abs(x - start) / SLIDE_STEP))
            orn = p.getQuaternionFromEuler([0, 0, self.facing])
            for i in range(1, n + 1):
                bx = start + (x - start) * i / n
                p.resetBasePositionAndOrientation(self.robot, [bx, self.rail[1], 0.0], orn,
                                                  physicsClientId=c)
                self.base = (bx, self.rail[1])
                self._command(self.q)
                self._step()
            self.base_moves += 1
            self.settle(30)
            return
        self.base = (x, self.rail[1])
        p.resetBasePositionAndOrientation(self.robot, [x, self.rail[1], 0.0],
                                          p.getQuaternionFromEuler([0, 0, self.facing]),
                                          physicsClientId=c)
        for j, q in zip(ARM_JOINTS, READY, strict=True):
            p.resetJointState(self.robot, j, q, physicsClientId=c)
        self.q = list(READY)
        orn = p.getLinkState(self.robot, HAND_LINK, computeForwardKinematics=True,
                             physicsClientId=c)[5]
        self.yaw = p.getEulerFromQuaternion(orn)[2]
        self.base_moves += 1
        self.settle(30)

    def arm_check(self, base_x: float, path: list[tuple], opening: float,
                  start: list[float] | None = None
                  ) -> tuple[float, float, set[str], list[float]]:
        """Rehearse a motion kinematically: with the base at ``base_x``, the arm folded
        (``READY``, or at the joint positions ``start``: a carry along the rail goes on from
        where the pick ended) and the fingers open to ``opening``, the hand follows straight lines
        through ``path``'s ``(xyz, yaw, ignore)`` keyframes (metres, radians; ``ignore`` the
        names not to count there, None: nothing counted), solved as ``move_to`` solves them.
        Returns ``(worst miss, summed cut, what was cut, the joints at the end)``, the
        first two in metres: the miss is the
        position error at a keyframe plus 5 cm per radian of yaw not reached (the arm pinned
        at a joint limit), the cut how far inside ``LINK_MARGIN`` of an object any link of the
        arm or hand comes at a counted keyframe.

        Nothing is driven or stepped, and the robot is put back as it was. A keyframe at the
        bottom of a descent stands for the descent: what the hand hits on the way down it
        still touches at the bottom."""
        p, c = self.p, self.client
        miss = cut = 0.0
        hit: set[str] = set()
        with self._kinematic():
            p.resetBasePositionAndOrientation(self.robot, [base_x, self.rail[1], 0.0],
                                              p.getQuaternionFromEuler([0, 0, self.facing]),
                                              physicsClientId=c)
            q = list(start or READY)
            self._set_arm(q)
            for j in FINGERS:
                p.resetJointState(self.robot, j, opening / 2, physicsClientId=c)
            here = self.hand_position()
            here_yaw = self.wrist_yaw(base_x)
            for pos, yaw, ignore in path:
                goal = np.asarray(pos, float)
                q = self._track(q, here, here_yaw, goal, yaw, CHECK_WAYPOINTS)[-1]
                miss = max(miss, float(np.linalg.norm(goal - self.hand_position()))
                           + 0.05 * abs(math.remainder(self._hand_yaw() - yaw, 2 * math.pi)))
                here, here_yaw = goal, yaw
                if ignore is None:
                    continue
                for name, body in self.bodies.items():
                    if name in ignore:
                        continue
                    for pt in p.getClosestPoints(self.robot, body, LINK_MARGIN,
                                                 physicsClientId=c):
                        cut += LINK_MARGIN - pt[8]
                        hit.add(name)
        return miss, cut, hit, q

    def fold(self, steps: int = 120) -> None:
        """Drive the arm back to ``READY`` in joint space (from up high, where the hand has
        risen to carry height): every move starts from the same posture, the one
        ``arm_check`` rehearses from, instead of from wherever the last one ended."""
        start = self._joint_positions()
        if max(abs(a - b) for a, b in zip(start, READY, strict=True)) < 0.02:
            return
        waypoints = max(4, steps // 8)
        for i in range(1, waypoints + 1):
            a = 0.5 - 0.5 * math.cos(math.pi * i / waypoints)
            self.q = [s0 + a * (r - s0) for s0, r in zip(start, READY, strict=True)]
            self._command(self.q)
            for _ in range(max(1, steps // waypoints)):
                self._step()
        self.q = list(READY)

    def _ik(self, pos, yaw: float, seed: list[float] | None = None) -> list[float]:
        p = self.p
        orn = p.getQuaternionFromEuler([math.pi, 0, yaw])
        ranges = [u - lo for lo, u in zip(LOWER, UPPER, strict=True)]
        q = p.calculateInverseKinematics(self.robot, HAND_LINK, list(pos), orn, LOWER, UPPER,
                                         ranges, seed or self.q, maxNumIterations=60,
                                         residualThreshold=1e-4, physicsClientId=self.client)
        return [min(max(v, lo), u) for v, lo, u in zip(q[:7], LOWER, UPPER, strict=True)]

    def hand_position(self) -> np.ndarray:
        state = self.p.getLinkState(self.robot, HAND_LINK, computeForwardKinematics=True,
                                    physicsClientId=self.client)
        return np.array(state[4])

    def move_to(self, pos, yaw: float, steps: int = 120) -> float:
        """Drive the hand to ``pos`` (m) pointing down, turned by ``yaw``, along a straight
        line; returns the remaining error in metres.

        The joint path is worked out first, kinematically (``_track``: inverse kinematics
        from waypoint to waypoint, each from the last one's solution), then driven with
        position control. Solving inverse kinematics from where the lagging joints happen to
        be instead lets the hand sag 25 cm off the line on a long reach, into a mirror; and
        interpolating joint angles swings the hand through what stands below it."""
        start = self.hand_position()
        start_yaw = self.wrist_yaw()
        goal = np.asarray(pos, float)
        # No faster than HAND_SPEED, or the lagging joints cut the corner 10 cm below the
        # line on a long reach (through a glass on the table).
        steps = max(steps, int(np.linalg.norm(goal - start) / HAND_SPEED / self.s.time_step))
        waypoints = max(4, steps // 8)
        with self._kinematic():
            path = self._track(self._joint_positions(), start, start_yaw, goal, yaw, waypoints)
        for q in path:
            self.q = q
            self._command(q)
            for _ in range(max(1, steps // waypoints)):
                self._step()
        self.yaw = yaw  # unwrapped: the caller chose a yaw the wrist can turn to
        for _ in range(8):  # let the joints catch up
            if max(abs(a - b) for a, b in zip(self._joint_positions(), self.q,
                                              strict=True)) < 0.002:
                break
            for _ in range(15):
                self._step()
        return float(np.linalg.norm(goal - self.hand_position()))

    def _track(self, q: list[float], start: np.ndarray, start_yaw: float, goal: np.ndarray,
               yaw: float, waypoints: int) -> list[float]:
        """Joint positions along the straight line from ``start`` to ``goal`` (the yaw turning
        evenly, starting and stopping smoothly), each waypoint solved from the last one's
        solution. Sets the arm's joints as it goes: call it inside ``_kinematic``."""
        path = []
        for i in range(1, waypoints + 1):
            a = 0.5 - 0.5 * math.cos(math.pi * i / waypoints)
            for _ in range(2):
                q = self._ik(start + a * (goal - start), start_yaw + a * (yaw - start_yaw), q)
                self._set_arm(q)
            path.append(q)
        for _ in range(2):  # IK's residual at the goal
            q = self._ik(goal, yaw, q)
            self._set_arm(q)
        path.append(q)
        return path

    def _set_arm(self, q: list[float]) -> None:
        for j, v in zip(ARM_JOINTS, q, strict=True):
            self.p.resetJointState(self.robot, j, v, physicsClientId=self.client)

    @contextmanager
    def _kinematic(self):
        """Set the robot's joints and base freely inside, for planning; it is put back as it
        was (positions and velocities) on the way out. Nothing may be stepped inside."""
        p, c = self.p, self.client
        saved_base = p.getBasePositionAndOrientation(self.robot, physicsClientId=c)
        joints = ARM_JOINTS + list(FINGERS)
        saved = [s[:2] for s in p.getJointStates(self.robot, joints, physicsClientId=c)]
        try:
            yield
        finally:
            p.resetBasePositionAndOrientation(self.robot, *saved_base, physicsClientId=c)
            for j, (v, w) in zip(joints, saved, strict=True):
                p.resetJointState(self.robot, j, v, w, physicsClientId=c)

    def neutral(self, xy, base_x: float | None = None) -> float:
        """The hand's yaw over ``xy`` (metres) with the wrist (joint 7) in the middle of its
        range, the base at ``base_x`` (where it is): the arm turns (joint 1) to face the
        point, and the hand turns with it."""
        bx = self.base[0] if base_x is None else base_x
        facing = math.atan2(xy[1] - self.base[1], xy[0] - bx) - self.facing
        facing = math.atan2(math.sin(facing), math.cos(facing))
        return self.neutral_yaw + facing

    def wrist_yaw(self, base_x: float | None = None) -> float:
        """The hand's present yaw, unwrapped so that its distance from ``neutral`` is about
        what the wrist has turned (hand yaw grows as joint 7 decreases).

        The yaw itself is the hand's measured one: the estimate from joint 7 alone is off by up
        to half a radian low over the table, where the other joints share the turn, and a
        motion that started from the estimate would twist the hand while its fingers are still
        round the object just released. The estimate only says which turn the yaw is on."""
        estimate = (self.neutral(self.hand_position()[:2], base_x)
                    - self._joint_positions()[6])
        return estimate + math.remainder(self._hand_yaw() - estimate, 2 * math.pi)

    def _hand_yaw(self) -> float:
        """The hand's measured yaw in (-pi, pi]: pointing down (roll pi), the heading of its x
        axis."""
        orn = self.p.getLinkState(self.robot, HAND_LINK, computeForwardKinematics=True,
                                  physicsClientId=self.client)[5]
        rot = np.array(self.p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return math.atan2(rot[1, 0], rot[0, 0])

    def _joint_positions(self) -> list[float]:
        return [s[0] for s in self.p.getJointStates(self.robot, ARM_JOINTS,
                                                     physicsClientId=self.client)]

    def _command(self, q: list[float]) -> None:
        p = self.p
        p.setJointMotorControlArray(self.robot, ARM_JOINTS, p.POSITION_CONTROL,
                                    targetPositions=q, forces=[87] * 4 + [12] * 3,
                                    positionGains=[0.3] * 7, physicsClientId=self.client)
        p.setJointMotorControlArray(self.robot, list(FINGERS), p.POSITION_CONTROL,
                                    targetPositions=[self.finger] * 2,
                                    forces=[FINGER_FORCE, FINGER_FORCE],
                                    physicsClientId=self.client)

    def grip(self, width: float, steps: int = 60) -> None:
        """Open or close the fingers to ``width`` (m) in ``steps``; an opening goes on until
        the fingers are there (up to four times as long): half open, they still press on what
        was just let go of, and the retreat lifts it off its place."""
        opening = width / 2 > self.finger
        self.finger = max(0.0, min(0.04, width / 2))
        self._command(self.q)
        for i in range(4 * steps if opening else steps):
            self._step()
            if opening and i >= steps - 1 and all(
                    abs(s[0] - self.finger) < 5e-4
                    for s in self.p.getJointStates(self.robot, list(FINGERS),
                                                   physicsClientId=self.client)):
                break

    def _step(self) -> None:
        self.p.stepSimulation(physicsClientId=self.client)
        self.steps += 1

    def settle(self, steps: int = 60) -> None:
        self._command(self.q)
        for _ in range(steps):
            self._step()

    def grasp_frame(self, name: str) -> tuple:
        """The object's pose relative to the hand, now (taken before the fingers close)."""
        p, c = self.p, self.client
        hand = p.getLinkState(self.robot, HAND_LINK, physicsClientId=c)
        obj_pos, obj_orn = p.getBasePositionAndOrientation(self.bodies[name], physicsClientId=c)
        inv_pos, inv_orn = p.invertTransform(hand[4], hand[5])
        return p.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)

    def attach(self, name: str, frame: tuple | None = None) -> None:
        """Hold ``name`` in the hand at ``frame`` (its pose relative to the hand when the grasp
        was aimed; a nudge while the fingers closed is undone) or where it is now."""
        p, c = self.p, self.client
        body = self.bodies[name]
        rel_pos, rel_orn = frame or self.grasp_frame(name)
        self.hold = p.createConstraint(self.robot, HAND_LINK, body, -1, p.JOINT_FIXED,
                                       [0, 0, 0], rel_pos, [0, 0, 0], rel_orn,
                                       physicsClientId=c)
        p.changeConstraint(self.hold, maxForce=200, physicsClientId=c)

    def release(self) -> None:
        if self.hold is not None:
            self.p.removeConstraint(self.hold, physicsClientId=self.client)
            self.hold = None

    # -- pictures -------------------------------------------------------------------------------

    def frame(self) -> None:
        if not self.s.frames:
            return
        p = self.p
        w, h = self.s.frame_size
        lx, ly = self.table_size
        if self.staging:  # the side table in the picture too
            lx = max(lx, max(r[2] for r in self.staging) * self.s.scale)
        target = [lx / 2, ly / 2, 0.0]
        view = p.computeViewMatrix([lx / 2, -0.75 * max(lx, ly), 0.9 * max(lx, ly)], target,
                                   [0, 0, 1], physicsClientId=self.client)
        proj = p.computeProjectionMatrixFOV(60, w / h, 0.05, 10, physicsClientId=self.client)
        _, _, rgba, _, _ = p.getCameraImage(w, h, view, proj, renderer=p.ER_TINY_RENDERER,
                                            lightDirection=[1, -1, 2],
                                            physicsClientId=self.client)
        self.frames.append(np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[..., :3])


#: The hand's top speed along a straight line (m/s).
HAND_SPEED = 0.4
#: The finger motors (N): the real hand's continuous grasp force. Weaker than the gear
#: constraint between them (50 N), they stay clamped on what they squeezed when told to open.
FINGER_FORCE = 70
#: How far the base glides per simulation step when it slides holding something (metres).
SLIDE_STEP = 0.002
#: How near (metres) the arm may come to an object it is not handling (``arm_check``), and
#: the waypoints it rehearses a straight line with.
LINK_MARGIN = 0.004
CHECK_WAYPOINTS = 6
#: The hand reaches top-down between these horizontal distances from the base (metres): nearer
#: the arm folds into itself, farther it cannot point down.
REACH = (0.30, 0.78)


def staging_of(table, scale: float, size: tuple[float, float] | None = STAGING_SIZE,
               side: str = "back") -> tuple[tuple[float, float, float, float], ...]:
    """The staging side table as ``(x0, y0, x1, y1)`` in table units (none for ``size``
    None): past the table's right end, flush with the rail's edge, where the rail runs on."""
    if size is None:
        return ()
    x0 = table.length + STAGING_GAP / scale
    y0 = table.depth - size[1] / scale if side == "back" else 0.0
    return ((x0, y0, x0 + size[0] / scale, y0 + size[1] / scale),)


#: Objects this tall (metres) near an edge keep the rail off that edge (``rail_side_for``).
TALL = 0.15


def rail_side_for(layouts: list[Scene], scale: float = SCALE, band: float = 0.4) -> str:
    """The long edge for the rail: the back, unless tall things (a mirror, a lamp) stand
    within ``band`` table units of it in any of ``layouts`` and fewer do at the front. A
    top-down arm reaching over a tall object from behind sweeps through it; there is no
    collision-aware motion planning here to go round it."""
    def tall_near(side: str) -> float:
        total = 0.0
        for scene in layouts:
            d = scene.table.depth
            for o in scene.objects:
                if o.pose is None or (o.height or 0.1) * scale < TALL:
                    continue
                y = o.pose.y
                near = (d - y) < band + o.size[1] / 2 if side == "back" else (
                    y < band + o.size[1] / 2)
                total += (o.height or 0.1) * scale if near else 0.0
        return total

    back, front = tall_near("back"), tall_near("front")
    return "front" if front < back else "back"


def staging_for(layout: Scene, scale: float = SCALE) -> tuple[float, float]:
    """The side table for ``layout``: ``STAGING_SIZE``, made longer where the layout's longest
    object (a 48 cm keyboard) would not fit on it with room for the hand."""
    longest = max((max(o.size) * scale for o in layout.objects), default=0.0)
    return max(STAGING_SIZE[0], longest + 0.06), STAGING_SIZE[1]


def reach_for(layout: Scene, scale: float = SCALE):
    """``reach_of`` for the rail the simulation would use for ``layout`` (its side chosen by
    ``rail_side_for``, the default staging area): where a scramble may put its objects."""
    return reach_of(layout.table, scale, RAIL_OFFSET, STAGING_SIZE,
                    rail_side_for([layout], scale))


def rail_of(table, scale: float, offset: float = RAIL_OFFSET,
            staging: tuple[float, float] | None = None, side: str = "back"
            ) -> tuple[tuple[float, float], float]:
    """The rail the Panda's base slides on: its x range and its y (metres), behind the
    table's back edge (and on behind the staging side table). One fixed Panda does not reach
    a whole table (a 0.96 m x 0.64 m dining table has place settings both right in front of
    its base and 0.8 m away); like real tabletop setups on a linear axis, it moves between
    picks, never while holding."""
    length = table.length * scale
    end = length + 0.1 if staging is None else length + STAGING_GAP + staging[0] / 2
    y = table.depth * scale + offset if side == "back" else -offset
    return (-0.1, end), y


def reach_of(table, scale: float, offset: float = RAIL_OFFSET,
             staging: tuple[float, float] | None = None, side: str = "back"):
    """``(M, 2)`` table-unit points -> ``(M,)`` whether the Panda reaches them top-down from
    some place on its rail."""
    (x0, x1), y = rail_of(table, scale, offset, staging, side)
    xs = np.linspace(x0, x1, 81)

    def reachable(xy: np.ndarray) -> np.ndarray:
        pts = np.asarray(xy, float).reshape(-1, 2) * scale
        d = np.hypot(pts[:, None, 0] - xs[None], pts[:, None, 1] - y)
        return ((d > REACH[0]) & (d < REACH[1])).any(1)

    return reachable


def _mass_properties(v: np.ndarray, f: np.ndarray, density: float):
    """Mass, centre of mass and principal inertia of the convex hull (what Bullet collides),
    and the hull's vertices (what it is given to collide: a scanned mesh's hundred thousand
    vertices hulled once here, not by Bullet)."""
    import trimesh

    hull = trimesh.Trimesh(v, f, process=True).convex_hull
    volume = max(float(hull.volume), 1e-7)
    mass = max(density * volume, 0.02)
    hull.density = mass / volume
    inertia = np.maximum(np.diag(hull.moment_inertia), 1e-7)
    return mass, hull.center_mass, inertia, np.asarray(hull.vertices)


def angle_error(obj: SceneObject, a: float, b: float) -> float:
    """Angle between two orientations of ``obj`` in degrees, modulo its footprint's symmetry:
    none for round objects, a quarter turn for square ones, a half turn otherwise."""
    if _render_kind(obj) in ROUND:
        return 0.0
    period = math.pi / 2 if abs(obj.size[0] - obj.size[1]) < 1e-6 else math.pi
    d = math.remainder(a - b, period)
    return abs(math.degrees(d))
