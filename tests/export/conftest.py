"""Layouts to export, and what each body's pose must be: the layout's pose in metres, in the
world frame the table is put in (docs/layout-format.md, Frames)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

trimesh = pytest.importorskip("trimesh")

CLI = "from setitup_cli.app import main; main()"
K = 0.32  # metres per table unit
#: A table pose far from the identity: moved, raised and turned (metres, radians).
TABLE_POSE = (0.4, -1.2, 0.76, 2.3)
TABLE_POSE_TEXT = ",".join(str(v) for v in TABLE_POSE)


def setitup(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", CLI, *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def expected_poses(layout: Path, table_pose=TABLE_POSE) -> dict[str, tuple[np.ndarray, float]]:
    """Each body's world position (metres) and yaw from ``layout.json``: the table's frame at
    ``table_pose``; an object at its pose, standing on the table top or on what it is stacked
    on (the 3D render's stacking)."""
    from setitup.models import Scene
    from setitup.render.scene3d import stacked

    data = json.loads(layout.read_text(encoding="utf-8"))
    bases = {o.name: b for o, b in stacked(Scene.model_validate(data))}
    x0, y0, z0, yaw0 = table_pose
    c, s = math.cos(yaw0), math.sin(yaw0)
    out = {"table": (np.array([x0, y0, z0]), yaw0)}
    for obj in data["objects"]:
        x, y, theta = obj["pose"]
        out[obj["name"]] = (np.array([x0 + K * (c * x - s * y), y0 + K * (s * x + c * y),
                                      z0 + K * bases[obj["name"]]]), yaw0 + theta)
    return out


def assert_poses(found: dict[str, tuple], expected: dict[str, tuple]) -> None:
    """Every body there, each within 1 mm and 0.5 degrees of its layout pose."""
    assert sorted(found) == sorted(expected)
    for name, (position, yaw) in expected.items():
        got_position, got_yaw = found[name]
        error = float(np.linalg.norm(np.asarray(got_position) - position))
        turn = abs(math.degrees(math.remainder(got_yaw - yaw, 2 * math.pi)))
        assert error < 1e-3, f"{name}: {error * 1000:.2f} mm off"
        assert turn < 0.5, f"{name}: {turn:.2f} degrees off"


def yaw_of(rotation: np.ndarray) -> float:
    """The turn about z of a rotation matrix that turns about z only (checked)."""
    rotation = np.asarray(rotation, float)
    assert abs(rotation[2, 2] - 1.0) < 1e-6, "a body is tilted"
    return math.atan2(rotation[1, 0], rotation[0, 0])


@pytest.fixture(scope="session")
def dining(tmp_path_factory) -> Path:
    """``setitup arrange --family dining --export urdf``: the default dining layout's folder
    (``layout.json``, ``export/scene.urdf``)."""
    out = tmp_path_factory.mktemp("dining") / "out"
    done = setitup("arrange", "--family", "dining", "--out", str(out), "--no-render",
                   "--export", "urdf")
    assert done.returncode == 0, done.stderr
    return out


def _l_shape_in_millimetres():
    """An L of two boxes, turned 0.5 rad, off the origin, modelled y up, in millimetres."""
    a = trimesh.creation.box(extents=(0.20, 0.06, 0.05))
    a.apply_translation((0.10, 0.03, 0.025))
    b = trimesh.creation.box(extents=(0.06, 0.14, 0.05))
    b.apply_translation((0.03, 0.13, 0.025))
    shape = trimesh.util.concatenate([a, b])
    shape.apply_transform(trimesh.transformations.rotation_matrix(0.5, (0, 0, 1)))
    shape.apply_translation((0.03, -0.02, 0.01))
    shape.apply_transform(np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]]))
    shape.apply_scale(1000.0)
    return shape


def mesh_layout_document(folder: Path) -> dict:
    """A layout of three objects given as meshes (a box, a cylinder and an L turned and
    modelled y up in millimetres) and a coaster (no mesh) standing on the box, posed by
    hand; the mesh files written into ``folder``."""
    from setitup.document import LayoutDocument
    from setitup.meshes import object_from_mesh

    box = trimesh.creation.box(extents=(0.25, 0.15, 0.08))
    box.apply_translation((0.3, 0.2, 0.5))
    box.export(folder / "box.stl")
    trimesh.creation.cylinder(radius=0.05, height=0.12).export(folder / "cylinder.ply")
    _l_shape_in_millimetres().export(folder / "l_shape.obj")
    objects = [
        object_from_mesh("box_1", folder / "box.stl", pose=[0.9, 0.7, 0.6]),
        object_from_mesh("cylinder_1", folder / "cylinder.ply", resting="up",
                         pose=[1.8, 1.2, 0.0]),
        object_from_mesh("l_shape_1", folder / "l_shape.obj", scale=0.001, up="y",
                         resting="up", pose=[2.3, 0.6, -2.0]),
    ]
    docs = [o.model_dump(mode="json") for o in objects]
    docs.append({"name": "coaster_1", "category": "coaster", "size": [0.1, 0.1],
                 "height": 0.02, "pose": [0.9, 0.7, 0.2]})
    report = {"status": "ok", "relations": [], "satisfied": 0, "total": 0, "failed": [],
              "collisions": [], "off_table": [], "planner": "by hand", "seed": 0,
              "candidates": 1}
    doc = {"family": "dining", "table": {"length": 3.0, "depth": 2.0}, "objects": docs,
           "relations": [], "report": report}
    return LayoutDocument.model_validate(doc).model_dump(mode="json")


@pytest.fixture(scope="session")
def mesh_layout(tmp_path_factory) -> Path:
    """``layout.json`` of ``mesh_layout_document``, its meshes beside it."""
    folder = tmp_path_factory.mktemp("meshes")
    path = folder / "layout.json"
    path.write_text(json.dumps(mesh_layout_document(folder), indent=2), encoding="utf-8")
    return path


def export(layout: Path, fmt: str, out: Path, table_pose: str | None = TABLE_POSE_TEXT) -> Path:
    """``setitup export`` in process (``export_layout``, what the command runs): the scene
    file."""
    from setitup_cli.export import export_layout

    return export_layout(layout, fmt, out, table_pose)
