"""``setitup scramble`` then ``setitup execute``: the files, the report and the exit code."""

import json

import pytest
from typer.testing import CliRunner

from setitup_cli.app import app

pytestmark = pytest.mark.sim

pytest.importorskip("pybullet")
runner = CliRunner()


def test_scramble_then_execute_writes_a_report_per_move(tmp_path):
    layout = tmp_path / "layout.json"
    layout.write_text(json.dumps({
        "table": {"length": 3.0, "depth": 2.0},
        "objects": [{"name": "box", "size": [0.2, 0.12], "height": 0.1, "pose": [1.6, 0.9, 0]},
                    {"name": "cup", "size": [0.15, 0.15], "height": 0.15, "render": "cylinder",
                     "pose": [1.2, 0.9, 0]}],
        "relations": [["left_of", "cup", "box"]]}))
    current = tmp_path / "current.json"
    result = runner.invoke(app, ["scramble", "--layout", str(layout), "--seed", "1",
                                 "--out", str(current)])
    assert result.exit_code == 0, result.output
    present = json.loads(current.read_text())
    assert [o["name"] for o in present["objects"]] == ["box", "cup"]
    out = tmp_path / "run"
    result = runner.invoke(app, ["execute", "--layout", str(layout), "--from", str(current),
                                 "--out", str(out), "--json", "--no-frames"])
    report = json.loads(result.stdout)
    assert report["format"] == "setitup-execution/1"
    assert {m["object"] for m in report["moves"]} == {"box", "cup"}
    assert all({"success", "position_error_m", "angle_error_deg", "disturbed"} <= set(m)
               for m in report["moves"])
    assert result.exit_code == (0 if report["success"] else 1)
    assert report["success"], [m for m in report["moves"] if not m["success"]]
    assert json.loads((out / "execution.json").read_text())["success"] is True


def test_execute_names_what_the_present_scene_lacks(tmp_path):
    layout = tmp_path / "layout.json"
    layout.write_text(json.dumps({"objects": [
        {"name": "box", "size": [0.2, 0.12], "pose": [1.6, 0.9, 0]},
        {"name": "cup", "size": [0.15, 0.15], "pose": [1.2, 0.9, 0]}]}))
    current = tmp_path / "current.json"
    current.write_text(json.dumps({"objects": [
        {"name": "box", "size": [0.2, 0.12], "pose": [0.6, 0.9, 0]}]}))
    result = runner.invoke(app, ["execute", "--layout", str(layout), "--from", str(current)])
    assert result.exit_code == 2
    assert "lacks cup" in result.output
