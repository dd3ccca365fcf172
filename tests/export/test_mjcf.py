"""MJCF read back by MuJoCo: every body's pose, and a laid table at rest (the goal: the
default dining layout moves no object more than 5 mm in 1 s of simulation)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.export.conftest import assert_poses, expected_poses, export, setitup, yaw_of

mujoco = pytest.importorskip("mujoco")


def _model(xml):
    model = mujoco.MjModel.from_xml_path(str(xml))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def poses(xml) -> dict:
    model, data = _model(xml)
    return {model.body(i).name: (data.xpos[i].copy(), yaw_of(data.xmat[i].reshape(3, 3)))
            for i in range(1, model.nbody)}


def drift(xml, seconds: float = 1.0) -> dict[str, float]:
    """How far (metres) each free body's frame moves in ``seconds`` of simulation."""
    model, data = _model(xml)
    start = data.xpos.copy()
    for _ in range(round(seconds / model.opt.timestep)):
        mujoco.mj_step(model, data)
    moved = np.linalg.norm(data.xpos - start, axis=1)
    return {model.body(i).name: float(moved[i]) for i in range(1, model.nbody)
            if model.body(i).jntnum[0] == 1}


def test_a_layout_of_meshes_in_mjcf_loads_in_mujoco_with_every_pose(mesh_layout, tmp_path):
    xml = export(mesh_layout, "mjcf", tmp_path)
    assert_poses(poses(xml), expected_poses(mesh_layout))
    model, _ = _model(xml)
    free = [model.body(i).name for i in range(model.nbody) if model.body(i).jntnum[0] == 1]
    assert sorted(free) == ["box_1", "coaster_1", "cylinder_1", "l_shape_1"]


def test_meshes_rest_on_the_table_and_on_each_other(mesh_layout, tmp_path):
    """The meshes' transforms put their lowest point on the table top (a mesh sunk in or
    floating above it would fall or be thrown up), the coaster on the box's top."""
    moved = drift(export(mesh_layout, "mjcf", tmp_path))
    assert max(moved.values()) < 0.005, moved


@pytest.mark.slow
def test_the_dining_layout_in_mjcf_is_at_rest(dining, tmp_path):
    xml = tmp_path / "scene.xml"
    done = setitup("export", str(dining / "layout.json"), "--format", "mjcf", "--out",
                   str(tmp_path), "--table-pose", "0.2,0.1,0.75,0.4")
    assert done.returncode == 0 and done.stdout.strip() == f"wrote {xml}", done.stderr
    assert_poses(poses(xml), expected_poses(dining / "layout.json", (0.2, 0.1, 0.75, 0.4)))
    moved = drift(xml)
    assert len(moved) == 12 and max(moved.values()) < 0.005, moved
