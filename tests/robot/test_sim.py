"""The simulated Panda: one short pick-and-place, and the pieces around it."""

import math

import numpy as np
import pytest

from setitup.models import Scene
from setitup.robot.scramble import scramble
from setitup.robot.sim import angle_error, grasp_yaw, reach_of

pytest.importorskip("pybullet")


def box_scene(pose, size=(0.2, 0.12), height=0.1):
    return Scene.model_validate({"objects": [{"name": "box", "size": list(size),
                                              "height": height, "pose": list(pose)}]})


def test_one_box_is_picked_and_placed_within_tolerance(tmp_path):
    from setitup.robot.execute import execute

    current, target = box_scene([1.2, 1.1, 0.4]), box_scene([1.8, 0.9, 0.0])
    report = execute(target, current, out=tmp_path, frames=True)
    (move,) = report.moves
    assert move.grasp == "fingers" and move.kind == "direct"
    assert move.position_error_m < 0.02 and move.angle_error_deg < 10, move
    assert report.success, report.summary()
    assert (tmp_path / "execution.json").exists() and (tmp_path / "episode.gif").exists()
    assert len(report.frames) == 2  # before and after the move


def test_the_fingers_close_across_the_narrow_side():
    yaw, width, kind = grasp_yaw(0.3, (0.06, 0.03))
    assert math.isclose(yaw, 0.3) and width == 0.03 and kind == "fingers"
    yaw, width, kind = grasp_yaw(0.0, (0.03, 0.06))
    assert math.isclose(abs(yaw), math.pi / 2) and width == 0.03
    assert grasp_yaw(0.0, (0.12, 0.10))[2] == "assisted"  # wider than the 8 cm opening
    assert grasp_yaw(0.0, (0.03, 0.15), height=0.005)[2] == "assisted"  # too flat to pinch


def test_angle_errors_respect_the_footprints_symmetry():
    rect = box_scene([0, 0, 0]).objects[0]
    assert angle_error(rect, 0.0, math.pi) == pytest.approx(0.0, abs=1e-9)
    assert angle_error(rect, 0.0, math.pi / 2) == pytest.approx(90.0)
    square = box_scene([0, 0, 0], size=(0.2, 0.2)).objects[0]
    assert angle_error(square, 0.0, math.pi / 2) == pytest.approx(0.0, abs=1e-9)


def test_scrambles_are_collision_free_reachable_and_seeded():
    from setitup import geometry

    layout = Scene.model_validate({"objects": [
        {"name": f"o{i}", "size": [0.2 + 0.05 * (i % 3), 0.15], "pose": [0.5 + 0.3 * i, 1, 0]}
        for i in range(6)]})
    reach = reach_of(layout.table, 0.32)
    a, b = scramble(layout, 3, reach), scramble(layout, 3, reach)
    assert np.array_equal(a.poses(), b.poses())
    assert not np.array_equal(a.poses(), scramble(layout, 4, reach).poses())
    assert not geometry.pairwise_overlaps(a.sizes(), a.poses()).any()
    assert reach(a.poses()[:, :2]).all()


def test_the_rail_runs_along_the_front_where_tall_things_stand_at_the_back():
    from setitup.robot.sim import rail_side_for

    def layout(y):
        return Scene.model_validate({"objects": [
            {"name": "mirror", "size": [0.6, 0.1], "height": 1.5, "pose": [1.5, y, 0]},
            {"name": "comb", "size": [0.2, 0.05], "height": 0.05, "pose": [1.0, 0.3, 0]}]})

    assert rail_side_for([layout(1.9)]) == "front"
    assert rail_side_for([layout(0.1)]) == "back"
    assert rail_side_for([layout(1.0)]) == "back"  # tall, but near neither edge


def test_from_the_front_rail_one_box_is_picked_and_placed_within_tolerance():
    from setitup.robot.execute import execute

    tall = {"name": "mirror", "size": [0.6, 0.1], "height": 1.5, "pose": [0.5, 1.9, 0.0]}
    current = Scene.model_validate({"objects": [
        {"name": "box", "size": [0.2, 0.12], "height": 0.1, "pose": [1.2, 1.1, 0.4]}, tall]})
    target = Scene.model_validate({"objects": [
        {"name": "box", "size": [0.2, 0.12], "height": 0.1, "pose": [1.8, 1.4, 0.0]}, tall]})
    report = execute(target, current, frames=False)
    assert report.rail_side == "front" and report.robot_rail_m[1] < 0
    (move,) = report.moves
    assert move.position_error_m < 0.02 and move.angle_error_deg < 10, move
    assert report.success, report.summary()
