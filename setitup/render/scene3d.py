"""A 3D picture of a layout: PyBullet's TinyRenderer (CPU, headless) over trimesh primitives.

Each object becomes a mesh from its render primitive and height (plates are flat discs, bowls
open rings on a base, glasses cylinders, cutlery thin bars, a laptop a base with an open lid, a
monitor a screen on a stand, a lamp a base, pole and shade), stretched to its footprint and
turned by theta. The camera looks at the table from the front, about 45 degrees down, like the
paper's robot camera. PyBullet and trimesh are imported here only.
"""

from __future__ import annotations

import io
import math
import tempfile
from pathlib import Path

import numpy as np

from setitup import geometry
from setitup.models import Scene, SceneObject
from setitup.render.topdown import colour

TABLE_THICKNESS = 0.05


def _mesh(kind: str, sx: float, sy: float, h: float):
    import trimesh
    from trimesh import creation

    def disc(height: float, z: float = 0.0):
        m = creation.cylinder(radius=0.5, height=height, sections=32)
        m.apply_translation([0, 0, z + height / 2])
        return m

    if kind in ("plate", "cylinder"):
        parts = [disc(h)]
    elif kind == "bowl":
        ring = creation.annulus(r_min=0.42, r_max=0.5, height=h, sections=32)
        ring.apply_translation([0, 0, h / 2])
        parts = [ring, disc(0.15 * h)]
    elif kind == "laptop":
        base = creation.box(extents=[1, 1, 0.1 * h + 0.01])
        base.apply_translation([0, 0, 0.05 * h])
        lid = creation.box(extents=[1, 0.04, 0.8])
        lid.apply_transform(trimesh.transformations.rotation_matrix(-0.25, [1, 0, 0]))
        lid.apply_translation([0, 0.5, 0.4])
        parts = [base, lid]
    elif kind == "screen":
        stand = creation.box(extents=[0.2, 0.5, 0.4 * h])
        stand.apply_translation([0, 0, 0.2 * h])
        panel = creation.box(extents=[1, 0.15, 0.6 * h])
        panel.apply_translation([0, 0, 0.7 * h])
        parts = [stand, panel]
    elif kind == "lamp":
        base, pole = disc(0.1 * h), creation.cylinder(radius=0.06, height=0.7 * h)
        pole.apply_translation([0, 0, 0.45 * h])
        shade = creation.cone(radius=0.5, height=0.3 * h)
        shade.apply_translation([0, 0, 0.7 * h])
        parts = [base, pole, shade]
    elif kind == "plant":
        pot = disc(0.4 * h)
        leaves = creation.icosphere(subdivisions=2, radius=0.5)
        leaves.apply_scale([1, 1, 0.6 * h])
        leaves.apply_translation([0, 0, 0.7 * h])
        parts = [pot, leaves]
    else:  # box, flat, cutlery
        box = creation.box(extents=[1, 1, h])
        box.apply_translation([0, 0, h / 2])
        parts = [box]
    mesh = trimesh.util.concatenate(parts)
    mesh.apply_scale([sx, sy, 1.0])
    return mesh


def _render_kind(obj: SceneObject) -> str:
    if obj.category == "laptop":
        return "laptop"
    if obj.category in ("monitor", "screen"):
        return "screen"
    return obj.render or "box"


def render_3d(scene: Scene, width: int = 800, height: int = 600) -> bytes:
    """PNG bytes of the posed scene; objects without a pose are left out."""
    import pybullet as p
    from PIL import Image

    client = p.connect(p.DIRECT)
    try:
        with tempfile.TemporaryDirectory(prefix="setitup-render-") as tmp:
            t = scene.table
            table = p.createVisualShape(p.GEOM_BOX, halfExtents=[t.length / 2, t.depth / 2,
                                                                 TABLE_THICKNESS / 2],
                                        rgbaColor=[0.78, 0.64, 0.45, 1], physicsClientId=client)
            p.createMultiBody(baseVisualShapeIndex=table,
                              basePosition=[t.length / 2, t.depth / 2, -TABLE_THICKNESS / 2],
                              physicsClientId=client)
            stack: list[tuple[np.ndarray, float]] = []  # (extents, top) of placed objects
            for i, obj in enumerate(sorted((o for o in scene.objects if o.pose is not None),
                                           key=lambda o: -o.size[0] * o.size[1])):
                h = float(obj.height or 0.1)
                x, y, theta = obj.pose.as_tuple()
                # Something whose centre lies on a larger object sits on that object's top.
                base = max([top for e, top in stack
                            if e[0] <= x <= e[2] and e[1] <= y <= e[3]] + [0.0])
                path = Path(tmp) / f"{i}.obj"
                _mesh(_render_kind(obj), obj.size[0], obj.size[1], h).export(path)
                rgb = [c / 255 for c in colour(obj.category)]
                shape = p.createVisualShape(p.GEOM_MESH, fileName=str(path),
                                            rgbaColor=[*rgb, 1], physicsClientId=client)
                p.createMultiBody(baseVisualShapeIndex=shape, basePosition=[x, y, base],
                                  baseOrientation=p.getQuaternionFromEuler([0, 0, theta]),
                                  physicsClientId=client)
                ext = geometry.extents(np.array(obj.size), np.array(obj.pose.as_tuple()))
                stack.append((ext, base + h))
            target = [t.length / 2, t.depth / 2, 0.0]
            dist = 0.95 * max(t.length, t.depth)
            eye = [t.length / 2, t.depth / 2 - dist * math.cos(math.radians(45)),
                   dist * math.sin(math.radians(45))]
            view = p.computeViewMatrix(eye, target, [0, 0, 1], physicsClientId=client)
            proj = p.computeProjectionMatrixFOV(60, width / height, 0.05, 20,
                                                physicsClientId=client)
            _, _, rgba, _, _ = p.getCameraImage(width, height, view, proj,
                                                renderer=p.ER_TINY_RENDERER,
                                                lightDirection=[1, -1, 2],
                                                physicsClientId=client)
    finally:
        p.disconnect(client)
    img = Image.fromarray(np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[..., :3])
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    return buf.getvalue()
