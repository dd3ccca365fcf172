"""The simulated Panda: one short pick-and-place, and the pieces around it."""

import math

import numpy as np
import pytest

from setitup.models import Scene
from setitup.robot import SCALE
from setitup.robot.scramble import scramble
from setitup.robot.sim import angle_error, reach_of

pytestmark = pytest.mark.sim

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
    reach = reach_of(layout.table, SCALE)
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


def test_a_long_reach_keeps_the_hand_on_its_straight_line():
    from setitup.robot.sim import SimSettings, Simulation

    sim = Simulation(box_scene([2.6, 1.6, 0.0]), SimSettings(frames=False))
    try:
        start, goal = sim.hand_position(), np.array([0.75, 0.2, 0.08])
        worst = []
        step = sim._step

        def watched():
            step()
            h = sim.hand_position()
            t = np.clip(np.dot(h - start, goal - start) / np.dot(goal - start, goal - start),
                        0, 1)
            worst.append(float(np.linalg.norm(h - (start + t * (goal - start)))))

        sim._step = watched
        err = sim.move_to(goal, sim.neutral(goal[:2]), 150)
    finally:
        sim.close()
    assert np.linalg.norm(goal - start) > 0.6
    assert err < 0.005 and max(worst) < 0.02, (err, max(worst))


def test_the_arm_check_names_what_the_hand_would_touch_and_a_turn_avoids_it():
    from setitup.robot.sim import SimSettings, Simulation

    scene = Scene.model_validate({"objects": [
        {"name": "bottle", "size": [0.12, 0.12], "height": 0.3, "pose": [1.5, 1.0, 0.0]},
        {"name": "mirror", "size": [1.0, 0.06], "height": 1.5, "pose": [1.5, 0.8, 0.0]}]})
    sim = Simulation(scene, SimSettings(frames=False))  # the rail at the back: beyond the bottle
    try:
        x, y = 1.5 * SCALE, 1.0 * SCALE
        grip = 0.3 * SCALE - 0.02

        def check(yaw):
            return sim.arm_check(sim.base[0], [([x, y, 0.6], yaw, None),
                                               ([x, y, grip], yaw, {"bottle"})], 0.05)

        across = 0.0  # the hand's long side (its y axis) towards the mirror
        miss, cut, hit, _ = check(across)
        assert miss < 0.005 and cut > 0.005 and hit == {"mirror"}
        miss, cut, hit, _ = check(across - math.pi / 2)  # along it
        assert miss < 0.005 and cut == 0 and not hit
        before = sim.hand_position()
    finally:
        sim.close()
    assert before[2] > 0.6  # the rehearsal put the arm back where it was


def test_the_hands_yaw_is_measured_not_guessed_from_the_wrist():
    from setitup.robot.sim import HAND_LINK, SimSettings, Simulation

    # Low over the table the other joints share a turn with the wrist: a yaw read off joint 7
    # alone is half a radian out there, and the next move, starting from it, twists the hand
    # while its fingers are still round what it just let go of.
    sim = Simulation(box_scene([2.6, 1.6, 0.0]), SimSettings(frames=False))
    try:
        for xy, yaw in (((0.68, 0.1), 1.57), ((0.68, 0.1), 2.4), ((0.3, 0.25), -0.6)):
            sim.move_to([*xy, 0.02], yaw, 120)
            orn = sim.p.getLinkState(sim.robot, HAND_LINK, computeForwardKinematics=True,
                                     physicsClientId=sim.client)[5]
            rot = np.array(sim.p.getMatrixFromQuaternion(orn)).reshape(3, 3)
            measured = math.atan2(rot[1, 0], rot[0, 0])
            assert abs(math.remainder(sim.wrist_yaw() - measured, 2 * math.pi)) < 1e-6
            assert abs(math.remainder(measured - yaw, 2 * math.pi)) < 0.1  # and reached
    finally:
        sim.close()


def test_what_one_rail_stop_cannot_reach_is_carried_along_the_rail():
    from setitup.robot.execute import execute

    def mirror(pose):
        return Scene.model_validate({"table": {"length": 3.0, "depth": 1.5}, "objects": [
            {"name": "mirror", "size": [1.0, 0.25], "height": 1.5, "pose": pose},
            {"name": "bottle", "size": [0.15, 0.15], "height": 0.3, "pose": [1.7, 0.9, 0.0]}]})

    # Carried over a tall bottle, the mirror rides too high to be put down at the far edge
    # from where it can be picked up at the other end.
    report = execute(mirror([0.5, 1.35, 0.0]), mirror([2.8, 0.75, math.pi / 2]), frames=False)
    (move,) = report.moves
    assert report.rail_side == "front"
    assert "carried along the rail" in move.note, move
    assert move.position_error_m < 0.02 and not move.disturbed, move
    assert report.success, report.summary()
