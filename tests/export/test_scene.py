"""The export scene and ``setitup export``'s errors: the table pose, what a bad layout, format,
mesh file or missing extra says (one line, exit 2), and that a failed export writes nothing."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from typer.testing import CliRunner

from setitup.errors import InvalidInputError
from setitup.export import TablePose, build, read_layout
from setitup_cli.app import app
from tests.export.conftest import TABLE_POSE_TEXT, expected_poses

runner = CliRunner()


def _run(*args: str):
    result = runner.invoke(app, ["export", *args])
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    return result.exit_code, lines


def test_the_table_pose_is_x_y_z_yaw_in_metres_and_radians():
    pose = TablePose.parse("1,-2,0.75,1.5707963")
    m = pose.matrix()
    assert np.allclose(m @ [1, 0, 0, 1], [1, -1, 0.75, 1], atol=1e-6)  # x turned onto y
    assert TablePose.parse(None) == TablePose()
    for bad in ("1,2,3", "a,b,c,d", "1,2,3,nan"):
        with pytest.raises(InvalidInputError, match="x,y,z,yaw"):
            TablePose.parse(bad)


def test_bodies_stand_at_their_layout_poses_and_weigh_as_the_simulation(mesh_layout):
    doc = read_layout(mesh_layout)
    scene = build(doc, mesh_layout.parent, TablePose.parse(TABLE_POSE_TEXT))
    expected = expected_poses(mesh_layout)
    for body in scene.bodies:
        position, yaw = expected[body.name]
        assert np.allclose(body.position, position, atol=1e-9)
        assert math.remainder(body.yaw - yaw, 2 * math.pi) == pytest.approx(0, abs=1e-9)
    box = next(b for b in scene.objects if b.name == "box_1")
    assert box.mass == pytest.approx(400 * 0.25 * 0.15 * 0.08, rel=1e-6)  # its hull at 400
    assert box.com == pytest.approx([0, 0, 0.04], abs=1e-6)  # the body frame: on its base
    assert scene.table.static and not box.static


def test_a_missing_mesh_file_is_one_line_naming_the_object_and_file(mesh_layout, tmp_path):
    data = json.loads(mesh_layout.read_text())
    data["objects"][1]["mesh"]["file"] = str(tmp_path / "gone.ply")
    layout = tmp_path / "layout.json"
    layout.write_text(json.dumps(data))
    out = tmp_path / "out"
    out.mkdir()
    code, lines = _run(str(layout), "--format", "glb", "--out", str(out))
    assert code == 2 and len(lines) == 1
    assert "cylinder_1" in lines[0] and "gone.ply" in lines[0] and "not found" in lines[0]
    assert list(out.iterdir()) == []  # nothing half-written, no temporary left


def test_an_unreadable_layout_and_an_unknown_format_are_one_line_each(mesh_layout, tmp_path):
    (tmp_path / "broken.json").write_text("{not json")
    code, lines = _run(str(tmp_path / "broken.json"), "--format", "glb", "--out",
                       str(tmp_path))
    assert code == 2 and len(lines) == 1 and "not valid JSON" in lines[0]
    code, lines = _run(str(mesh_layout), "--format", "step", "--out", str(tmp_path))
    assert code == 2 and len(lines) == 1 and "urdf, mjcf, glb, usd" in lines[0]


def test_without_the_sim_extra_mjcf_says_which_extra_to_install(mesh_layout, tmp_path,
                                                               monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco now raises ImportError
    code, lines = _run(str(mesh_layout), "--format", "mjcf", "--out", str(tmp_path / "o"))
    assert code == 2 and len(lines) == 1
    assert "pip install 'setitup[sim]'" in lines[0]
    assert not (tmp_path / "o").exists()


def test_an_export_again_replaces_the_last_one_whole(mesh_layout, tmp_path):
    """A second export into the folder leaves only its own meshes (a removed object's are
    gone), and the files are written where the command says."""
    out = tmp_path / "out"
    code, _ = _run(str(mesh_layout), "--format", "urdf", "--out", str(out))
    assert code == 0
    data = json.loads(mesh_layout.read_text())
    data["objects"] = [o for o in data["objects"] if o["name"] != "coaster_1"]
    smaller = tmp_path / "layout.json"
    smaller.write_text(json.dumps(data))
    result = runner.invoke(app, ["export", str(smaller), "--format", "urdf", "--out",
                                 str(out)])
    assert result.exit_code == 0 and result.stdout.strip() == f"wrote {out / 'scene.urdf'}"
    assert not (out / "meshes" / "coaster_1.obj").exists()
    assert (out / "meshes" / "box_1.hull.obj").is_file()
    assert not (out / "objects" / "coaster_1.urdf").exists()
    assert [p.name for p in out.iterdir() if p.name.startswith(".")] == []
