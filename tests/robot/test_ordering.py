"""Move ordering on hand-made cases: every move must be free when it is made."""

import numpy as np
import pytest

from setitup import geometry
from setitup.models import Scene
from setitup.robot.ordering import OrderingError, plan_moves, supports_of


def scene(objects, table=(3.0, 2.0)):
    return Scene.model_validate({"table": {"length": table[0], "depth": table[1]},
                                 "objects": [{"name": n, "size": s, "pose": p}
                                             for n, s, p in objects]})


def replay(current, target, plan):
    """Carry the plan out on footprints: no object may be put where another stands (except its
    support), and at the end everything is at its target."""
    pose = {o.name: np.array(o.pose.as_tuple()) for o in current.objects}
    size = {o.name: np.array(o.size) for o in current.objects}
    for m in plan.moves:
        assert np.allclose(pose[m.object], m.start)
        for other, p in pose.items():
            if other in (m.object, m.onto):
                continue
            depth, _ = geometry.separation(size[m.object][None], np.array(m.goal)[None],
                                           size[other][None], p[None])
            # something resting on the mover at the goal is the only allowed overlap
            assert depth[0] <= 1e-6, f"{m.object} put onto {other} at move {m}"
        pose[m.object] = np.array(m.goal)
    for o in target.objects:
        assert np.allclose(pose[o.name], o.pose.as_tuple()), o.name


def test_a_chain_of_blockers_is_undone_from_its_free_end_without_buffers():
    sz = [0.4, 0.4]
    target = scene([("a", sz, [0.5, 1.0, 0]), ("b", sz, [1.0, 1.0, 0]), ("c", sz, [1.5, 1.0, 0])])
    current = scene([("a", sz, [0.3, 0.3, 0]), ("b", sz, [0.5, 1.0, 0]), ("c", sz, [1.0, 1.0, 0])])
    plan = plan_moves(current, target)
    assert [m.object for m in plan.moves] == ["c", "b", "a"]
    assert plan.buffer_moves == 0 and plan.cycles == 0 and plan.min_buffer_moves == 0
    replay(current, target, plan)


def test_a_two_object_swap_needs_exactly_one_buffer_move():
    sz = [0.4, 0.4]
    target = scene([("a", sz, [1.0, 1.0, 0]), ("b", sz, [2.0, 1.0, 0])])
    current = scene([("a", sz, [2.0, 1.0, 0]), ("b", sz, [1.0, 1.0, 0])])
    plan = plan_moves(current, target)
    assert plan.cycles == 1 and plan.buffer_moves == 1 and plan.min_buffer_moves == 1
    assert [m.kind for m in plan.moves] == ["buffer", "direct", "direct"]
    replay(current, target, plan)


def test_a_three_cycle_needs_one_buffer_move():
    sz = [0.4, 0.4]
    spots = [[0.6, 1.0, 0], [1.5, 1.0, 0], [2.4, 1.0, 0]]
    target = scene([("a", sz, spots[1]), ("b", sz, spots[2]), ("c", sz, spots[0])])
    current = scene([("a", sz, spots[0]), ("b", sz, spots[1]), ("c", sz, spots[2])])
    plan = plan_moves(current, target)
    assert plan.cycles == 1 and plan.buffer_moves == 1 and len(plan.moves) == 4
    replay(current, target, plan)


def test_two_separate_swaps_need_two_buffer_moves_and_say_so():
    sz = [0.3, 0.3]
    target = scene([("a", sz, [0.5, 0.5, 0]), ("b", sz, [1.0, 0.5, 0]),
                    ("c", sz, [2.0, 1.5, 0]), ("d", sz, [2.5, 1.5, 0])])
    current = scene([("a", sz, [1.0, 0.5, 0]), ("b", sz, [0.5, 0.5, 0]),
                     ("c", sz, [2.5, 1.5, 0]), ("d", sz, [2.0, 1.5, 0])])
    plan = plan_moves(current, target)
    assert plan.cycles == 2 and plan.buffer_moves == 2 == plan.min_buffer_moves
    replay(current, target, plan)


def test_a_stack_is_unstacked_and_rebuilt_with_the_support_first():
    plate, cup = [0.5, 0.5], [0.15, 0.15]
    current = scene([("plate", plate, [0.6, 0.6, 0]), ("cup", cup, [0.6, 0.6, 0])])
    target = scene([("plate", plate, [2.2, 1.2, 0]), ("cup", cup, [2.2, 1.2, 0])])
    assert supports_of(current) == {"cup": "plate"}
    plan = plan_moves(current, target, supports={"cup": "plate"})
    kinds = [(m.object, m.kind, m.onto) for m in plan.moves]
    # the cup must come off before the plate moves, and goes back on after it
    assert kinds == [("cup", "buffer", None), ("plate", "direct", None),
                     ("cup", "direct", "plate")]
    assert plan.moves[0].support_before == "plate"
    assert plan.cycles == 1 and plan.buffer_moves == 1
    replay(current, target, plan)


def test_a_support_is_placed_before_what_rests_on_it():
    plate, cup = [0.5, 0.5], [0.15, 0.15]
    current = scene([("plate", plate, [0.6, 0.6, 0]), ("cup", cup, [2.5, 1.5, 0])])
    target = scene([("plate", plate, [1.5, 1.0, 0]), ("cup", cup, [1.5, 1.0, 0])])
    plan = plan_moves(current, target, supports={"cup": "plate"})
    assert [m.object for m in plan.moves] == ["plate", "cup"] and plan.buffer_moves == 0
    assert plan.moves[1].onto == "plate"


def test_objects_already_in_place_are_left_alone():
    sz = [0.3, 0.3]
    target = scene([("a", sz, [0.5, 0.5, 0]), ("b", sz, [2.0, 1.0, 0])])
    current = scene([("a", sz, [0.5, 0.5, 0]), ("b", sz, [1.0, 1.5, 0])])
    plan = plan_moves(current, target)
    assert [m.object for m in plan.moves] == ["b"] and plan.in_place == ["a"]


def full_table_swap():
    """Three tall boxes side by side fill a 1.5 x 1 table; a and b swap, c stays."""
    sz = [0.45, 0.9]
    spot = {"l": [0.25, 0.5, 0], "m": [0.75, 0.5, 0], "r": [1.25, 0.5, 0]}
    target = scene([("a", sz, spot["l"]), ("b", sz, spot["m"]), ("c", sz, spot["r"])],
                   table=(1.5, 1.0))
    current = scene([("a", sz, spot["m"]), ("b", sz, spot["l"]), ("c", sz, spot["r"])],
                    table=(1.5, 1.0))
    return current, target


def test_a_full_table_with_no_buffer_spot_is_a_clear_error_not_a_hang():
    current, target = full_table_swap()
    with pytest.raises(OrderingError, match="no free spot on the table for a buffer move"):
        plan_moves(current, target)


def test_a_full_table_uses_the_staging_area_for_its_buffer_move():
    current, target = full_table_swap()
    side = (1.6, 0.0, 2.4, 1.0)  # a side table past the right end
    plan = plan_moves(current, target, staging=(side,))
    assert plan.buffer_moves == 1 == plan.cycles
    (buf,) = [m for m in plan.moves if m.kind == "buffer"]
    assert side[0] < buf.goal[0] < side[2] and side[1] < buf.goal[1] < side[3]
    replay(current, target, plan)


def test_the_table_is_preferred_to_the_staging_area_where_it_has_room():
    sz = [0.4, 0.4]
    target = scene([("a", sz, [1.0, 1.0, 0]), ("b", sz, [2.0, 1.0, 0])])
    current = scene([("a", sz, [2.0, 1.0, 0]), ("b", sz, [1.0, 1.0, 0])])
    plan = plan_moves(current, target, staging=((3.2, 0.0, 4.0, 2.0),))
    (buf,) = [m for m in plan.moves if m.kind == "buffer"]
    assert buf.goal[0] < 3.0
    replay(current, target, plan)


def test_buffer_spots_keep_clear_of_every_current_and_target_footprint():
    sz = [0.4, 0.4]
    target = scene([("a", sz, [1.0, 1.0, 0]), ("b", sz, [2.0, 1.0, 0]), ("c", sz, [1.5, 0.4, 0])])
    current = scene([("a", sz, [2.0, 1.0, 0]), ("b", sz, [1.0, 1.0, 0]), ("c", sz, [1.5, 1.6, 0])])
    plan = plan_moves(current, target)
    buf = next(m for m in plan.moves if m.kind == "buffer")
    size = np.array(sz)
    for o in [*current.objects, *target.objects]:
        if o.name == buf.object and o in target.objects:
            continue
        depth, _ = geometry.separation(size[None], np.array(buf.goal)[None], size[None],
                                       np.array(o.pose.as_tuple())[None])
        assert depth[0] < 0, (o.name, buf.goal)
    replay(current, target, plan)


def test_a_stack_of_three_is_built_bottom_up_without_buffers():
    """The top magazine's target overlaps both below it: neither is in its way."""
    sz = [0.5, 0.7]
    spot = [1.0, 1.0, 0.0]
    target = scene([("m1", sz, spot), ("m2", sz, spot), ("m3", sz, spot)])
    current = scene([("m1", sz, [0.4, 0.5, 0]), ("m2", sz, [1.5, 0.5, 0]),
                     ("m3", sz, [2.4, 1.2, 0])])
    plan = plan_moves(current, target, supports={"m2": "m1", "m3": "m2"})
    assert [m.object for m in plan.moves] == ["m1", "m2", "m3"]
    assert plan.buffer_moves == 0 and [m.onto for m in plan.moves] == [None, "m1", "m2"]


def test_an_order_is_feasible_only_where_each_move_is_free_when_made():
    from setitup.robot.ordering import feasible

    sz = [0.4, 0.4]
    target = scene([("a", sz, [0.5, 1.0, 0]), ("b", sz, [1.0, 1.0, 0]), ("c", sz, [1.5, 1.0, 0])])
    current = scene([("a", sz, [0.3, 0.3, 0]), ("b", sz, [0.5, 1.0, 0]), ("c", sz, [1.0, 1.0, 0])])
    moves = plan_moves(current, target).moves  # c, b, a
    assert feasible(moves, current, target)
    # a first would put it where b still stands; b before c where c stands.
    assert not feasible([moves[2], moves[0], moves[1]], current, target)
    assert not feasible([moves[1], moves[0], moves[2]], current, target)
    # A later move that is free already may come first.
    free = scene([("a", sz, [0.5, 1.0, 0]), ("b", sz, [1.0, 1.0, 0]), ("c", sz, [2.5, 1.0, 0])])
    start = scene([("a", sz, [0.3, 0.3, 0]), ("b", sz, [0.5, 1.0, 0]), ("c", sz, [2.5, 0.3, 0])])
    moves = plan_moves(start, free).moves
    c = next(m for m in moves if m.object == "c")
    assert feasible([c, *[m for m in moves if m is not c]], start, free)


def test_a_buffer_on_the_staging_area_leaves_room_for_the_next_one():
    # A side table two boxes long: the first buffer goes to one end of it, not to the spot
    # nearest where it came from (the middle), which would leave room for nothing more.
    current, target = full_table_swap()
    side = (1.6, -0.5, 2.3, 1.5)
    plan = plan_moves(current, target, staging=(side,))
    (buf,) = [m for m in plan.moves if m.kind == "buffer"]
    assert side[0] < buf.goal[0] < side[2]
    low, high = buf.goal[1] - 0.45, buf.goal[1] + 0.45  # upright: 0.45 x 0.9 fits no other way
    assert low - side[1] < 0.1 or side[3] - high < 0.1, buf.goal
    replay(current, target, plan)


def test_a_spot_to_clear_the_way_is_off_the_table_even_where_it_has_room():
    from setitup.robot.ordering import buffer_spot

    sz = [0.4, 0.4]
    target = scene([("a", sz, [1.0, 1.0, 0]), ("b", sz, [2.0, 1.0, 0])])
    current = scene([("a", sz, [0.5, 0.5, 0]), ("b", sz, [2.5, 1.5, 0])])
    side = (3.2, 0.0, 4.0, 2.0)
    x, y, _ = buffer_spot(current, target, "b", staging=(side,))
    assert side[0] < x < side[2] and side[1] < y < side[3]
    with pytest.raises(OrderingError):
        buffer_spot(current, target, "b")  # no staging area: nowhere to clear it to


def test_tall_objects_go_last_where_the_order_allows():
    sz = [0.4, 0.4]
    target = scene([("mirror", sz, [1.0, 1.0, 0]), ("b", sz, [2.0, 1.0, 0])])
    current = scene([("mirror", sz, [0.5, 0.5, 0]), ("b", sz, [2.5, 1.5, 0])])
    assert [m.object for m in plan_moves(current, target).moves] == ["mirror", "b"]
    plan = plan_moves(current, target, late={"mirror"})
    assert [m.object for m in plan.moves] == ["b", "mirror"]
