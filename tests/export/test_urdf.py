"""URDF read back by PyBullet: ``scene.urdf`` (the table the base link, objects on fixed
joints) and each ``objects/NAME.urdf`` at its ``objects.json`` pose, as free bodies."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.export.conftest import TABLE_POSE, assert_poses, expected_poses, export, yaw_of

p = pytest.importorskip("pybullet")


def _rotation(orientation) -> np.ndarray:
    return np.array(p.getMatrixFromQuaternion(orientation)).reshape(3, 3)


def scene_poses(urdf) -> dict:
    """Each link's world frame, read by PyBullet from ``scene.urdf``; the table's from its
    slab's visual frame (its link is the world)."""
    client = p.connect(p.DIRECT)
    try:
        robot = p.loadURDF(str(urdf), useFixedBase=True, physicsClientId=client)
        found = {}
        for j in range(p.getNumJoints(robot, physicsClientId=client)):
            name = p.getJointInfo(robot, j, physicsClientId=client)[12].decode()
            state = p.getLinkState(robot, j, computeForwardKinematics=True,
                                   physicsClientId=client)
            found[name] = (np.array(state[4]), yaw_of(_rotation(state[5])))
        (slab,) = [v for v in p.getVisualShapeData(robot, physicsClientId=client)
                   if v[1] == -1]
        base = p.getBodyInfo(robot, physicsClientId=client)[0].decode()
        found[base] = (np.array(slab[5]), yaw_of(_rotation(slab[6])))
        return found
    finally:
        p.disconnect(client)


def free_poses(folder) -> dict:
    """Each ``objects/NAME.urdf`` loaded alone at its ``objects.json`` pose: its link frame
    (PyBullet's base position is the centre of mass)."""
    manifest = json.loads((folder / "objects.json").read_text())
    client = p.connect(p.DIRECT)
    try:
        found = {}
        for item in manifest["objects"]:
            body = p.loadURDF(str(folder / item["urdf"]), item["position"],
                              item["orientation_xyzw"], physicsClientId=client)
            com, orn = p.getBasePositionAndOrientation(body, physicsClientId=client)
            local = p.getDynamicsInfo(body, -1, physicsClientId=client)[3]
            rotation = _rotation(orn)
            found[item["name"]] = (np.array(com) - rotation @ np.array(local),
                                   yaw_of(rotation))
            assert p.getDynamicsInfo(body, -1, physicsClientId=client)[0] == pytest.approx(
                item["mass"])
        return found
    finally:
        p.disconnect(client)


def test_a_layout_of_meshes_in_urdf_loads_in_pybullet_with_every_pose(mesh_layout, tmp_path):
    urdf = export(mesh_layout, "urdf", tmp_path)
    expected = expected_poses(mesh_layout)
    assert_poses(scene_poses(urdf), expected)
    assert_poses(free_poses(tmp_path), {k: v for k, v in expected.items() if k != "table"})


def test_an_objects_own_urdf_is_a_free_body_that_lands_on_the_table(mesh_layout, tmp_path):
    """Dropped from 30 cm above its place, the box falls and lands where the layout has it
    (on a table top at z = 0)."""
    export(mesh_layout, "urdf", tmp_path, "0,0,0,0")
    manifest = json.loads((tmp_path / "objects.json").read_text())
    client = p.connect(p.DIRECT)
    try:
        p.setGravity(0, 0, -9.81, physicsClientId=client)
        top = p.createCollisionShape(p.GEOM_BOX, halfExtents=[2, 2, 0.025],
                                     physicsClientId=client)
        p.createMultiBody(0, top, basePosition=[0, 0, -0.025], physicsClientId=client)
        body = p.loadURDF(str(tmp_path / manifest["objects"][0]["urdf"]),
                          np.add(manifest["objects"][0]["position"], [0, 0, 0.3]),
                          manifest["objects"][0]["orientation_xyzw"], physicsClientId=client)
        start = p.getBasePositionAndOrientation(body, physicsClientId=client)[0]
        for _ in range(480):
            p.stepSimulation(physicsClientId=client)
        end = p.getBasePositionAndOrientation(body, physicsClientId=client)[0]
        assert start[2] - end[2] == pytest.approx(0.3, abs=0.005)
    finally:
        p.disconnect(client)


@pytest.mark.slow
def test_the_dining_layout_arranged_with_export_urdf_loads_with_every_pose(dining, tmp_path):
    assert_poses(scene_poses(dining / "export" / "scene.urdf"),
                 expected_poses(dining / "layout.json", (0.0, 0.0, 0.0, 0.0)))
    urdf = export(dining / "layout.json", "urdf", tmp_path)
    assert_poses(scene_poses(urdf), expected_poses(dining / "layout.json", TABLE_POSE))
