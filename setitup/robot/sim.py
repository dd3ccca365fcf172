"""A simulated Franka Emika Panda carrying out a move plan in PyBullet (headless by default).

The world: z up, metres; the table frame's origin (front-left corner) at the world origin, its
top at z = 0, 1 table unit = ``scale`` metres (0.32 unless the family says otherwise: the
paper's 33 cm laptop is then about 1 unit wide). The objects are the renderer's meshes
(``setitup.render.meshes``) as convex collision bodies with mass (density x volume, inertia from
trimesh) and friction. The Panda (``pybullet_data``'s ``franka_panda/panda.urdf``, the URDF the
PyBullet Panda demo uses; that demo turns its world Y up, here Z is up) stands behind the
table's back edge, facing the front. Its fingers are geared together (a gear constraint between
the two finger joints, as in the demo) and every motion is inverse kinematics within the joint
limits followed by position control of the joints, stepped in simulation.

A top-down pick-and-place: approach above the object, open, descend, close, lift, carry at a
safe height (turning the hand by the object's change of angle), descend, release, retreat.
While carried the object is also held by a fixed constraint to the hand: friction grasps in
PyBullet slip at this time step, and the point here is the order and the placing, not grasp
physics. Objects narrower than the fingers' 8 cm opening are closed on by the fingers
(``grasp: fingers``); wider ones (plates, trays, laptops) cannot be enclosed by a Panda hand and
are held from above once the fingertips touch them (``grasp: assisted``, as a suction cup
would); the report says which.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from setitup.models import Scene, SceneObject
from setitup.render import meshes
from setitup.render.scene3d import TABLE_THICKNESS, _render_kind, stacked
from setitup.render.topdown import colour

#: The Panda's fingers open to 2 x 4 cm.
FINGER_OPENING = 0.08
ARM_JOINTS = list(range(7))
FINGERS = (9, 10)
HAND_LINK = 11  # panda_grasptarget: between the fingertips
LOWER = [-2.9671, -1.8326, -2.9671, -3.1416, -2.9671, -0.0873, -2.9671]
UPPER = [2.9671, 1.8326, 2.9671, 0.0, 2.9671, 3.8223, 2.9671]
READY = [0.0, -0.6, 0.0, -2.4, 0.0, 1.8, 0.785]
ROUND = ("plate", "cylinder", "bowl")


@dataclass
class SimSettings:
    scale: float = 0.32  # metres per table unit
    #: Robot base (x, y) in metres; None: 0.12 m behind the middle of the table's back edge.
    base: tuple[float, float] | None = None
    time_step: float = 1 / 240
    density: float = 400.0  # kg / m^3, light household objects
    friction: float = 0.9
    carry_clearance: float = 0.12  # metres above the tallest object while carrying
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
        half = [t.length * k / 2, t.depth * k / 2, TABLE_THICKNESS / 2]
        table = p.createMultiBody(
            baseMass=0,
            baseCollisionShapeIndex=p.createCollisionShape(p.GEOM_BOX, halfExtents=half,
                                                           physicsClientId=c),
            baseVisualShapeIndex=p.createVisualShape(p.GEOM_BOX, halfExtents=half,
                                                     rgbaColor=[0.78, 0.64, 0.45, 1],
                                                     physicsClientId=c),
            basePosition=[half[0], half[1], -half[2]], physicsClientId=c)
        p.changeDynamics(table, -1, lateralFriction=self.s.friction, physicsClientId=c)
        self.table = table
        self.bodies: dict[str, int] = {}
        self.heights: dict[str, float] = {}
        self.objects = {o.name: o for o in scene.objects}
        for obj, base in stacked(scene):
            self.bodies[obj.name] = self._body(obj, base * k)
        bx, by = self.s.base or default_base(t, k)
        self.base = (bx, by)
        self.robot = p.loadURDF("franka_panda/panda.urdf", [bx, by, 0.0],
                                p.getQuaternionFromEuler([0, 0, -math.pi / 2]),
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
        self.finger = 0.04
        self.hold: int | None = None
        self.frames: list[np.ndarray] = []
        self.steps = 0
        self.settle(120)

    def close(self) -> None:
        if self.client is not None:
            self.p.disconnect(self.client)
            self.client = None

    # -- bodies -------------------------------------------------------------------------------

    def _body(self, obj: SceneObject, z: float) -> int:
        p, c, k = self.p, self.client, self.s.scale
        h = float(obj.height or 0.1) * k
        v, f = meshes.primitive(_render_kind(obj), obj.size[0] * k, obj.size[1] * k, h)
        vv, idx, normals = meshes.flat_shaded((v, f))
        rgb = [x / 255 for x in colour(obj.category)]
        visual = p.createVisualShape(p.GEOM_MESH, vertices=vv.tolist(), indices=idx.tolist(),
                                     normals=normals.tolist(), rgbaColor=[*rgb, 1],
                                     physicsClientId=c)
        collision = p.createCollisionShape(p.GEOM_MESH, vertices=v.tolist(), physicsClientId=c)
        mass, com, inertia = _mass_properties(v, f, self.s.density)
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
        return body

    def pose(self, name: str) -> tuple[np.ndarray, float, float]:
        """``(x, y, theta)`` in table units, the height of its base (m) and its tilt (deg)."""
        p, k = self.p, self.s.scale
        pos, orn = p.getBasePositionAndOrientation(self.bodies[name], physicsClientId=self.client)
        rot = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        tilt = math.degrees(math.acos(max(-1.0, min(1.0, rot[2, 2]))))
        theta = math.atan2(rot[1, 0], rot[0, 0])
        return np.array([pos[0] / k, pos[1] / k, theta]), pos[2], tilt

    # -- the arm ------------------------------------------------------------------------------

    def reachable(self, xy: np.ndarray) -> np.ndarray:
        """Table-unit points the hand can reach top-down."""
        return reach_of(self.scene.table, self.s.scale, self.base)(xy)

    def _ik(self, pos, yaw: float) -> list[float]:
        p = self.p
        orn = p.getQuaternionFromEuler([math.pi, 0, yaw])
        ranges = [u - lo for lo, u in zip(LOWER, UPPER, strict=True)]
        q = p.calculateInverseKinematics(self.robot, HAND_LINK, list(pos), orn, LOWER, UPPER,
                                         ranges, self.q, maxNumIterations=60,
                                         residualThreshold=1e-4, physicsClientId=self.client)
        return [min(max(v, lo), u) for v, lo, u in zip(q[:7], LOWER, UPPER, strict=True)]

    def hand_position(self) -> np.ndarray:
        state = self.p.getLinkState(self.robot, HAND_LINK, physicsClientId=self.client)
        return np.array(state[4])

    def move_to(self, pos, yaw: float, steps: int = 120) -> float:
        """Drive the hand to ``pos`` (m) pointing down, turned by ``yaw``; returns the
        remaining position error in metres."""
        start = np.array(self.q)
        goal = np.array(self._ik(pos, yaw))
        for i in range(1, steps + 1):
            a = 0.5 - 0.5 * math.cos(math.pi * i / steps)  # smooth start and stop
            self._command(list(start + a * (goal - start)))
            self._step()
        self.q = list(goal)
        for _ in range(3):  # IK is iterative: correct what is left from the reached pose
            err = np.asarray(pos) - self.hand_position()
            if np.linalg.norm(err) < 0.002:
                break
            self.q = [s for s, _ in zip(self._joint_positions(), range(7), strict=False)]
            goal = np.array(self._ik(np.asarray(pos) + err, yaw))
            self._command(list(goal))
            for _ in range(30):
                self._step()
            self.q = list(goal)
        return float(np.linalg.norm(np.asarray(pos) - self.hand_position()))

    def _joint_positions(self) -> list[float]:
        return [s[0] for s in self.p.getJointStates(self.robot, ARM_JOINTS,
                                                     physicsClientId=self.client)]

    def _command(self, q: list[float]) -> None:
        p = self.p
        p.setJointMotorControlArray(self.robot, ARM_JOINTS, p.POSITION_CONTROL,
                                    targetPositions=q, forces=[87] * 4 + [12] * 3,
                                    positionGains=[0.3] * 7, physicsClientId=self.client)
        p.setJointMotorControlArray(self.robot, list(FINGERS), p.POSITION_CONTROL,
                                    targetPositions=[self.finger] * 2, forces=[20, 20],
                                    physicsClientId=self.client)

    def grip(self, width: float, steps: int = 60) -> None:
        self.finger = max(0.0, min(0.04, width / 2))
        self._command(self.q)
        for _ in range(steps):
            self._step()

    def _step(self) -> None:
        self.p.stepSimulation(physicsClientId=self.client)
        self.steps += 1

    def settle(self, steps: int = 60) -> None:
        self._command(self.q)
        for _ in range(steps):
            self._step()

    def attach(self, name: str) -> None:
        p, c = self.p, self.client
        body = self.bodies[name]
        hand = p.getLinkState(self.robot, HAND_LINK, physicsClientId=c)
        obj_pos, obj_orn = p.getBasePositionAndOrientation(body, physicsClientId=c)
        inv_pos, inv_orn = p.invertTransform(hand[4], hand[5])
        rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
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
        target = [lx / 2, ly / 2, 0.0]
        view = p.computeViewMatrix([lx / 2, -0.75 * max(lx, ly), 0.9 * max(lx, ly)], target,
                                   [0, 0, 1], physicsClientId=self.client)
        proj = p.computeProjectionMatrixFOV(60, w / h, 0.05, 10, physicsClientId=self.client)
        _, _, rgba, _, _ = p.getCameraImage(w, h, view, proj, renderer=p.ER_TINY_RENDERER,
                                            lightDirection=[1, -1, 2],
                                            physicsClientId=self.client)
        self.frames.append(np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[..., :3])


#: The hand reaches top-down between these horizontal distances from the base (metres).
REACH = (0.25, 0.80)


def default_base(table, scale: float) -> tuple[float, float]:
    """0.12 m behind the middle of the table's back edge."""
    return (table.length * scale / 2, table.depth * scale + 0.12)


def reach_of(table, scale: float, base: tuple[float, float] | None = None):
    """``(M, 2)`` table-unit points -> ``(M,)`` whether the Panda reaches them top-down."""
    bx, by = base or default_base(table, scale)

    def reachable(xy: np.ndarray) -> np.ndarray:
        d = np.linalg.norm(np.asarray(xy) * scale - np.array([bx, by]), axis=-1)
        return (d > REACH[0]) & (d < REACH[1])

    return reachable


def _mass_properties(v: np.ndarray, f: np.ndarray, density: float):
    """Mass, centre of mass and principal inertia of the convex hull (what Bullet collides)."""
    import trimesh

    hull = trimesh.Trimesh(v, f, process=True).convex_hull
    volume = max(float(hull.volume), 1e-7)
    mass = max(density * volume, 0.02)
    hull.density = mass / volume
    inertia = np.maximum(np.diag(hull.moment_inertia), 1e-7)
    return mass, hull.center_mass, inertia


def grasp_yaw(theta: float, size: tuple[float, float]) -> tuple[float, float, str]:
    """Hand yaw, finger closing width (m) and grasp kind for an object at ``theta`` whose
    footprint is ``size`` (m). The fingers close along the hand's y axis, which points along
    the object's local y axis when the hand's yaw equals the object's theta."""
    lx, ly = size
    if ly <= lx:
        yaw, width = theta, ly
    else:
        yaw, width = theta + math.pi / 2, lx
    kind_of = "fingers" if width < FINGER_OPENING - 0.004 else "assisted"
    return _wrap_half(yaw), width, kind_of


def _wrap_half(a: float) -> float:
    """An angle modulo pi in (-pi/2, pi/2]: a parallel gripper is the same turned by pi."""
    a = math.remainder(a, math.pi)
    return a if a > -math.pi / 2 else a + math.pi


def angle_error(obj: SceneObject, a: float, b: float) -> float:
    """Angle between two orientations of ``obj`` in degrees, modulo its footprint's symmetry:
    none for round objects, a quarter turn for square ones, a half turn otherwise."""
    if _render_kind(obj) in ROUND:
        return 0.0
    period = math.pi / 2 if abs(obj.size[0] - obj.size[1]) < 1e-6 else math.pi
    d = math.remainder(a - b, period)
    return abs(math.degrees(d))
