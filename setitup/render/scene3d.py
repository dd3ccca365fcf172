"""A 3D picture of a layout: PyBullet's TinyRenderer (CPU, headless) over mesh primitives.

An object given by a mesh file is drawn as that mesh (``setitup.meshes``); any other
becomes a mesh from its render primitive and height (plates are flat discs, bowls
open rings on a base, glasses cylinders, cutlery thin bars, a laptop a base with an open lid, a
monitor a screen on a stand, a lamp a base, pole and shade), stretched to its footprint and
turned by theta. The camera looks at the table from the front, about 45 degrees down, like the
paper's robot camera. PyBullet is imported here only; the meshes come from ``meshes``.
"""

from __future__ import annotations

import io
import math

import numpy as np

from setitup import geometry
from setitup.models import Scene, SceneObject
from setitup.render import meshes
from setitup.render.topdown import colour
from setitup.robot import SCALE

TABLE_THICKNESS = 0.05


def family_primitives() -> dict[str, meshes.RenderPrimitive]:
    """The render primitives the loaded families bring (``Registry.render_primitives``)."""
    from setitup.registry import get_registry

    return get_registry().render_primitives


def _render_kind(obj: SceneObject) -> str:
    if obj.category == "laptop":
        return "laptop"
    if obj.category in ("monitor", "screen"):
        return "screen"
    return obj.render or "box"


class Renderer:
    """One PyBullet connection for many pictures, with each mesh built and uploaded once.

    Why: connecting, building meshes and uploading them cost more than drawing; evaluation
    galleries and robot-episode frames draw many pictures of the same objects.
    """

    def __init__(self) -> None:
        import pybullet as p

        self.p = p
        self.client = p.connect(p.DIRECT)
        self.shapes: dict[tuple, int] = {}
        self.bodies: list[int] = []

    def close(self) -> None:
        if self.client is not None:
            self.p.disconnect(self.client)
            self.client = None

    def _shape(self, kind: str, sx: float, sy: float, h: float, rgba: tuple) -> int:
        key = (kind, round(sx, 5), round(sy, 5), round(h, 5), rgba)
        if key not in self.shapes:
            p = self.p
            if kind == "table":
                shape = p.createVisualShape(p.GEOM_BOX, halfExtents=[sx / 2, sy / 2, h / 2],
                                            rgbaColor=list(rgba), physicsClientId=self.client)
            else:
                mesh = meshes.primitive(kind, sx, sy, h, family_primitives())
                v, idx, n = meshes.flat_shaded(mesh)
                shape = p.createVisualShape(p.GEOM_MESH, vertices=v.tolist(),
                                            indices=idx.tolist(), normals=n.tolist(),
                                            rgbaColor=list(rgba), physicsClientId=self.client)
            self.shapes[key] = shape
        return self.shapes[key]

    def _mesh_shape(self, obj: SceneObject, rgba: tuple) -> int:
        """An object given by a mesh file drawn as that mesh, not as a primitive: its
        vertices in the object's frame (``setitup.meshes.placed_mesh``), metres to table
        units."""
        m = obj.mesh
        key = ("mesh", m.file, m.scale, m.up, m.resting, str(m.transform), rgba)
        if key not in self.shapes:
            p = self.p
            v, idx, n = meshes.flat_shaded(object_mesh(obj, 1.0 / SCALE))
            self.shapes[key] = p.createVisualShape(p.GEOM_MESH, vertices=v.tolist(),
                                                   indices=idx.tolist(), normals=n.tolist(),
                                                   rgbaColor=list(rgba),
                                                   physicsClientId=self.client)
        return self.shapes[key]

    def _body(self, shape: int, position, yaw: float = 0.0) -> None:
        p = self.p
        self.bodies.append(p.createMultiBody(
            baseVisualShapeIndex=shape, basePosition=list(position),
            baseOrientation=p.getQuaternionFromEuler([0, 0, yaw]),
            physicsClientId=self.client))

    def render(self, scene: Scene, width: int = 800, height: int = 600) -> np.ndarray:
        """``(height, width, 3)`` uint8 RGB of the posed scene; unposed objects are left out."""
        p = self.p
        for body in self.bodies:
            p.removeBody(body, physicsClientId=self.client)
        self.bodies = []
        t = scene.table
        self._body(self._shape("table", t.length, t.depth, TABLE_THICKNESS,
                               (0.78, 0.64, 0.45, 1.0)),
                   [t.length / 2, t.depth / 2, -TABLE_THICKNESS / 2])
        for obj, base in stacked(scene):
            rgb = tuple(c / 255 for c in colour(obj.category))
            x, y, theta = obj.pose.as_tuple()
            if obj.mesh is not None:
                shape = self._mesh_shape(obj, (*rgb, 1.0))
            else:
                shape = self._shape(_render_kind(obj), obj.size[0], obj.size[1],
                                    float(obj.height or 0.1), (*rgb, 1.0))
            self._body(shape, [x, y, base], theta)
        target = [t.length / 2, t.depth / 2, 0.0]
        dist = 0.95 * max(t.length, t.depth)
        eye = [t.length / 2, t.depth / 2 - dist * math.cos(math.radians(45)),
               dist * math.sin(math.radians(45))]
        view = p.computeViewMatrix(eye, target, [0, 0, 1], physicsClientId=self.client)
        proj = p.computeProjectionMatrixFOV(60, width / height, 0.05, 20,
                                            physicsClientId=self.client)
        _, _, rgba, _, _ = p.getCameraImage(width, height, view, proj,
                                            renderer=p.ER_TINY_RENDERER,
                                            lightDirection=[1, -1, 2],
                                            physicsClientId=self.client)
        return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[..., :3]


def object_mesh(obj: SceneObject, per_metre: float) -> meshes.Mesh:
    """The mesh of an object given by a mesh file, in its object frame, in units of
    ``1 / per_metre`` metres (``1 / SCALE``: table units; the simulation's ``scale / SCALE``:
    its metres, the mesh kept over its planned footprint)."""
    from setitup.meshes import placed_mesh

    v, f = placed_mesh(obj.mesh, obj.name)
    return v * per_metre, f


def stacked(scene: Scene) -> list[tuple[SceneObject, float]]:
    """Posed objects, largest first, each with the height it stands at: something whose centre
    lies on a larger object's footprint sits on that object's top. The footprint itself, turned
    as it is, not its bounding box: a mirror standing at 45 degrees has a bounding box half the
    table wide, and a bottle beside it would be put on top of it, 48 cm up."""
    out: list[tuple[SceneObject, float]] = []
    tops: list[tuple[SceneObject, float]] = []
    for obj in sorted((o for o in scene.objects if o.pose is not None),
                      key=lambda o: -o.size[0] * o.size[1]):
        x, y, _ = obj.pose.as_tuple()
        base = max([top for other, top in tops if _on_footprint(other, x, y)] + [0.0])
        tops.append((obj, base + float(obj.height or 0.1)))
        out.append((obj, base))
    return out


def _on_footprint(obj: SceneObject, x: float, y: float) -> bool:
    ox, oy, theta = obj.pose.as_tuple()
    u, v = geometry.rotation(theta).T @ np.array([x - ox, y - oy])  # into the box's frame
    return abs(u) <= obj.size[0] / 2 and abs(v) <= obj.size[1] / 2


_shared: Renderer | None = None


def render_3d(scene: Scene, width: int = 800, height: int = 600) -> bytes:
    """PNG bytes of the posed scene (one connection shared by every call in the process)."""
    from PIL import Image

    global _shared
    if _shared is None or _shared.client is None:
        _shared = Renderer()
    img = Image.fromarray(_shared.render(scene, width, height))
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    return buf.getvalue()
