"""USD read back by usd-core: a prim per body under /World, its world transform, z up, metres,
UsdPhysics rigid bodies with their mass."""

from __future__ import annotations

import numpy as np
import pytest

from tests.export.conftest import assert_poses, expected_poses, export

pxr = pytest.importorskip("pxr")
from pxr import Usd, UsdGeom, UsdPhysics  # noqa: E402


def poses(usda) -> dict:
    stage = Usd.Stage.Open(str(usda))
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    found = {}
    for prim in stage.GetDefaultPrim().GetChildren():
        name = prim.GetCustomDataByKey("setitup:name")
        if name is None:
            continue
        matrix = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
        m = np.array(matrix).T  # USD's matrices act on row vectors
        assert abs(m[2, 2] - 1.0) < 1e-6
        found[name] = (m[:3, 3], float(np.arctan2(m[1, 0], m[0, 0])))
    return found


def test_a_layout_of_meshes_in_usd_loads_with_every_pose(mesh_layout, tmp_path):
    usda = export(mesh_layout, "usd", tmp_path)
    assert_poses(poses(usda), expected_poses(mesh_layout))
    stage = Usd.Stage.Open(str(usda))
    box = stage.GetPrimAtPath("/World/box_1")
    assert box.HasAPI(UsdPhysics.RigidBodyAPI)
    assert UsdPhysics.MassAPI(box).GetMassAttr().Get() > 0.1  # 25 x 15 x 8 cm at 400 kg/m3
    table = stage.GetPrimAtPath("/World/table")
    assert not table.HasAPI(UsdPhysics.RigidBodyAPI)
    hull = stage.GetPrimAtPath("/World/l_shape_1/collision")
    assert UsdPhysics.MeshCollisionAPI(hull).GetApproximationAttr().Get() == "convexHull"


def test_a_name_usd_cannot_take_is_made_one_and_kept(mesh_layout, tmp_path):
    import json

    data = json.loads(mesh_layout.read_text())
    data["objects"][3]["name"] = "coaster-1"
    (tmp_path / "layout.json").write_text(json.dumps(data))
    usda = export(tmp_path / "layout.json", "usd", tmp_path / "out")
    stage = Usd.Stage.Open(str(usda))
    assert stage.GetPrimAtPath("/World/coaster_1").GetCustomDataByKey(
        "setitup:name") == "coaster-1"
    assert "coaster-1" in poses(usda)


@pytest.mark.slow
def test_the_dining_layout_in_usd_loads_with_every_pose(dining, tmp_path):
    usda = export(dining / "layout.json", "usd", tmp_path)
    assert_poses(poses(usda), expected_poses(dining / "layout.json"))
