"""GLB read back by trimesh: a node per body named after it, its world pose under the root
that turns the world's z up into glTF's y up."""

from __future__ import annotations

import numpy as np
import pytest

from tests.export.conftest import (
    TABLE_POSE,
    assert_poses,
    expected_poses,
    export,
    trimesh,
    yaw_of,
)

#: glTF's frame of the world (y up): x stays, the world's z is glTF's y, its y glTF's -z.
Y_UP = np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]])


def poses(glb) -> dict:
    scene = trimesh.load(str(glb))
    assert isinstance(scene, trimesh.Scene)
    found = {}
    for node in scene.graph.nodes_geometry:
        world = np.linalg.inv(Y_UP) @ scene.graph.get(node)[0]
        found[node] = (world[:3, 3], yaw_of(world[:3, :3]))
    return found


def test_a_layout_of_meshes_in_glb_loads_in_trimesh_with_every_pose(mesh_layout, tmp_path):
    glb = export(mesh_layout, "glb", tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene.glb"]  # self-contained
    assert_poses(poses(glb), expected_poses(mesh_layout))


def test_each_mesh_stands_on_the_table_over_its_footprint(mesh_layout, tmp_path):
    """The mesh, not only its node: lowest point on the table top, the middle of its extent
    along the object's own axes at the layout's pose."""
    import json

    scene = trimesh.load(str(export(mesh_layout, "glb", tmp_path)))
    layout = json.loads(mesh_layout.read_text())
    top = TABLE_POSE[2]
    for obj in layout["objects"][:3]:
        geometry = scene.geometry[scene.graph.get(obj["name"])[1]]
        world = np.linalg.inv(Y_UP) @ scene.graph.get(obj["name"])[0]
        points = trimesh.transform_points(geometry.vertices, world)
        assert points[:, 2].min() == pytest.approx(top, abs=1e-4), obj["name"]
        assert np.ptp(points[:, 2]) == pytest.approx(obj["height"] * 0.32, abs=1e-4)
        local = points - world[:3, 3]
        u, v = local[:, :2] @ world[:2, 0], local[:, :2] @ world[:2, 1]
        assert (u.max() + u.min()) / 2 == pytest.approx(0, abs=1e-4)
        assert (v.max() + v.min()) / 2 == pytest.approx(0, abs=1e-4)
        assert np.ptp(u) == pytest.approx(obj["size"][0] * 0.32, abs=1e-3), obj["name"]
        assert np.ptp(v) == pytest.approx(obj["size"][1] * 0.32, abs=1e-3), obj["name"]


@pytest.mark.slow
def test_the_dining_layout_in_glb_loads_with_every_pose(dining, tmp_path):
    glb = export(dining / "layout.json", "glb", tmp_path)
    assert_poses(poses(glb), expected_poses(dining / "layout.json"))
