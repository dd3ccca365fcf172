"""Choosing a grasp: which way round the hand goes and where it holds, from footprints only."""

import math

import pytest

from setitup.robot import grasps
from setitup.robot.grasps import Obstacle


def best(size, theta=0.0, height=0.1, obstacles=(), goal_theta=None, neutral=0.0):
    options = grasps.holds(size, height, theta, theta if goal_theta is None else goal_theta,
                           (0.0, 0.0), (0.0, 0.0), 0.0, 0.0, list(obstacles), list(obstacles))
    return grasps.ranked(options, neutral, neutral)[0]


def hand_axis(yaw):
    """The direction of the hand's long side (its y axis, along which the fingers close)."""
    return (-math.sin(yaw), math.cos(yaw))


def test_an_object_is_pinched_where_it_can_be_and_held_from_above_where_not():
    assert grasps.kind_of((0.03, 0.05), 0.1) == "fingers"
    assert grasps.kind_of((0.12, 0.10), 0.1) == "assisted"  # wider than the 8 cm opening
    assert grasps.kind_of((0.03, 0.15), 0.005) == "assisted"  # too flat to pinch
    # 7 cm fits between the fingers but would stay wedged there on release.
    assert grasps.kind_of((0.07, 0.07), 0.1) == "assisted"


def test_the_fingers_close_across_either_side_they_can_pinch():
    options = grasps.holds((0.03, 0.05), 0.1, 0.3, 0.3, (0, 0), (0, 0), 0, 0, [], [])
    pinch_yaws = {round(abs(math.remainder(g.yaw - 0.3, math.pi)), 3)
                  for g in options if g.kind == "fingers"}
    assert pinch_yaws == {0.0, round(math.pi / 2, 3)}
    for g in options:
        if g.kind == "fingers":
            across = 0.05 if abs(math.remainder(g.yaw - 0.3, math.pi)) < 1e-6 else 0.03
            assert g.opening == pytest.approx(across + grasps.FINGER_SLACK)


@pytest.mark.parametrize("wall_along", ["x", "y"])
def test_the_hand_turns_its_long_side_along_a_tall_neighbour(wall_along):
    # A bottle 4 cm across, a mirror 2.5 cm beside it: the 21 cm hand fits only along it.
    if wall_along == "x":
        wall = Obstacle(size=(0.4, 0.02), pose=(0.0, 0.055, 0.0), top=0.5)
    else:
        wall = Obstacle(size=(0.02, 0.4), pose=(0.055, 0.0, 0.0), top=0.5)
    g = best((0.04, 0.04), obstacles=[wall])
    assert g.collision == 0.0
    ax, ay = hand_axis(g.yaw)
    along = abs(ax) if wall_along == "x" else abs(ay)
    assert along == pytest.approx(1.0, abs=1e-6), g


def test_a_low_neighbour_does_not_turn_the_hand():
    # The same wall, lower than the palm's underside: nothing to avoid, the wrist decides.
    low = Obstacle(size=(0.4, 0.02), pose=(0.0, 0.05, 0.0), top=0.02)
    assert best((0.04, 0.04), obstacles=[low]).collision == 0.0
    assert best((0.04, 0.04), obstacles=[low]).key == best((0.04, 0.04)).key


def test_a_pinchable_object_wedged_at_an_angle_is_held_from_above():
    # A mouse turned 45 degrees between two tall walls 9 cm apart: across either of its sides
    # the hand cuts into a wall, turned along the walls with the fingers closed it does not.
    walls = [Obstacle(size=(0.5, 0.02), pose=(0.0, y, 0.0), top=0.3) for y in (-0.055, 0.055)]
    g = best((0.05, 0.06), theta=math.pi / 4, height=0.03, obstacles=walls)
    assert g.kind == "assisted" and g.collision == 0.0
    assert abs(hand_axis(g.yaw)[0]) == pytest.approx(1.0, abs=1e-6)
    # Without the walls the same mouse is pinched.
    assert best((0.05, 0.06), theta=math.pi / 4, height=0.03).kind == "fingers"


def test_the_wrist_is_kept_near_the_middle_of_its_range():
    g = best((0.03, 0.06), theta=3.0, neutral=0.0)
    assert g.wrist <= math.pi / 2 + 1e-9
    # A quarter turn of the object is split so that neither end strays far from the middle.
    g = best((0.03, 0.06), theta=0.0, goal_theta=3.0, neutral=0.0)
    assert max(abs(g.yaw), abs(g.yaw + g.turn)) == pytest.approx(g.wrist)
    assert g.wrist < 2.0  # not the whole 3 radians at one end
