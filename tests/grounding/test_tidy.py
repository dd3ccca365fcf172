"""Tidy layouts: square orientations, aimed margins inside relations, margins in the report."""

import numpy as np

from setitup.grounding import report as reports
from setitup.grounding.graph import compile_graph
from setitup.grounding.refine import RefineSettings, refine, square_up
from setitup.hinges import relu, tightened
from setitup.models import GroundRelation, Scene


def scene(*objects):
    return Scene.model_validate({"objects": [{"name": n, "size": s, "pose": p}
                                             for n, s, p in objects]})


def g(*args):
    return GroundRelation.model_validate(list(args))


def test_tightening_moves_every_hinge_threshold():
    x = np.array([[-0.05, -0.01], [-0.2, 0.0]])
    assert np.array_equal(relu(x), np.zeros_like(x))
    with tightened(0.02):
        assert np.allclose(relu(x), [[0.0, 0.01], [0.0, 0.02]])
    with tightened(np.array([0.0, 0.3])):  # one slack per batch row
        assert np.allclose(relu(x), [[0.0, 0.0], [0.1, 0.3]])
    assert np.array_equal(relu(x), np.zeros_like(x))  # and back to the judged thresholds
    assert x[0, 1] == -0.01  # the hinge works on a copy, never on its input
    assert relu(0.5) == 0.5 and relu(np.array([2, -1])).tolist() == [2.0, 0.0]


def test_the_margin_is_how_far_inside_the_relation_a_layout_is(relations):
    rel = relations["on_top_of"]
    sizes = np.array([[[0.05, 0.3], [0.2, 0.3]]] * 3)
    poses = np.array([[[1.0, 0.5, 0], [1.0753, 0.5, 0]],  # 0.0003 over the napkin's side
                      [[1.0, 0.5, 0], [1.0, 0.5, 0]],     # centred: the y sides flush
                      [[1.0, 0.5, 0], [1.2, 0.5, 0]]])    # off it
    m = rel.margin(sizes, poses, scene().table)
    assert abs(m[0] - 0.0197) < 2e-4 and abs(m[1] - 0.02) < 2e-4
    assert m[2] < 0 and np.isclose(m[2], -rel.violation(sizes, poses, scene().table)[2])
    assert relations["regular_grid"].margin(sizes, poses, scene().table) is None


def test_the_report_carries_each_relations_margin(relations):
    s = scene(("fork", [0.05, 0.2], [1.0, 0.5, 0.0]), ("plate", [0.3, 0.3], [1.25, 0.5, 0.0]))
    graph = compile_graph(s, [g("left_of", "fork", "plate")], relations)
    (check,) = reports.report(graph, s.poses()).relations
    assert check.holds and abs(check.margin - 0.075) < 1e-3  # the gap: 1.1 - 1.025


def test_refinement_aims_a_stack_inside_instead_of_at_its_tolerance(relations):
    """A fork 0.015 over its napkin's edge passes setitup's tolerance; aimed refinement moves
    it wholly inside with room to spare, unaimed refinement has nothing to do."""
    s = scene(("fork", [0.05, 0.3], [1.0, 0.5, 0.0]), ("napkin", [0.15, 0.4], [1.065, 0.5, 0.0]))
    graph = compile_graph(s, [g("on_top_of", "fork", "napkin")], relations)
    start = s.poses()[None]
    (before,) = reports.margins(graph, start[0])
    assert 0 < before < 0.02  # satisfied, but sticking out
    aimed, _ = refine(graph, start, RefineSettings(iterations=40))
    plain, _ = refine(graph, start, RefineSettings(iterations=40, aim=False))
    assert reports.margins(graph, aimed[0])[0] >= 0.03 - 1e-3  # contained, 0.01 inset
    assert reports.margins(graph, plain[0])[0] < 0.02


def test_ranking_prefers_the_candidate_with_room_to_spare(relations):
    s = scene(("fork", [0.05, 0.2], [1.0, 0.5, 0.0]), ("plate", [0.3, 0.3], [1.25, 0.5, 0.0]))
    graph = compile_graph(s, [g("left_of", "fork", "plate")], relations)
    tight = s.poses().copy()
    tight[0, 0] = 1.1 - 0.025 - 0.002  # a 0.002 gap: holds, below the 0.01 aim
    roomy = s.poses()
    order = reports.score(graph, np.stack([tight, roomy]), aimed=True).order()
    assert order[0] == 1
    assert reports.score(graph, np.stack([tight, roomy])).order()[0] == 0  # unaimed: ties


def test_refinement_ends_square_and_round_things_at_zero(relations):
    s = scene(("tray", [0.5, 0.3], [0.8, 1.0, 0.45]), ("book", [0.3, 0.4], [2.0, 1.0, -1.2]),
              ("plate", [0.3, 0.3], [1.5, 0.5, 1.1]), ("cup", [0.1, 0.1], [1.5, 1.5, 3.1]))
    graph = compile_graph(s, [], relations)
    out, _ = refine(graph, s.poses()[None], RefineSettings(iterations=20))
    theta = out[0, :, 2]
    quarter = np.pi / 2
    assert np.allclose(theta[:2], np.round(theta[:2] / quarter) * quarter, atol=1e-9)
    assert np.allclose(theta[2:], 0.0)
    off, _ = refine(graph, s.poses()[None], RefineSettings(iterations=20, square_iterations=0))
    assert not np.allclose(off[0, 0, 2] % quarter, 0.0, atol=1e-3)  # no squaring: stays turned


def test_squaring_skips_fixed_objects_and_those_a_relation_orients(relations, monkeypatch):
    s = scene(("tray", [0.5, 0.3], [0.8, 1.0, 0.45]), ("book", [0.3, 0.4], [2.0, 1.0, 0.3]),
              ("pen", [0.02, 0.15], [2.0, 0.3, 0.3]))
    rel = relations["near_front_edge"]
    monkeypatch.setattr(rel, "orients", True, raising=False)
    graph = compile_graph(s, [g("near_front_edge", "pen")], relations)
    out, _ = refine(graph, s.poses()[None], RefineSettings(iterations=10),
                    fixed=np.array([True, False, False]))
    assert out[0, 0, 2] == 0.45  # fixed
    assert out[0, 1, 2] == 0.0  # squared
    assert out[0, 2, 2] != 0.0  # set by a relation that orients its objects


def test_a_diagonal_object_takes_the_right_angle_that_fits(relations):
    """A long box turned 50 degrees between two walls of boxes: the nearest right angle (90)
    would collide, the other neighbour (0) fits, and that is the one chosen."""
    s = scene(("stick", [0.6, 0.1], [1.5, 1.0, np.deg2rad(50)]),
              ("a", [0.6, 0.4], [1.5, 1.35, 0.0]), ("b", [0.6, 0.4], [1.5, 0.65, 0.0]))
    graph = compile_graph(s, [], relations)
    out = square_up(graph, s.poses()[None], graph.squarable())
    assert out[0, 0, 2] == 0.0
    assert reports.score(graph, out).collisions[0] == 0


def test_a_stack_of_equal_magazines_ends_exactly_aligned(relations):
    """Within on_top_of's 0.02 tolerance but not contained; the paper's rule is complete
    containment, which equal boxes meet only exactly aligned, chain and all."""
    from setitup.evaluation import authors
    from setitup.grounding.pipeline import contain_stacks

    s = scene(("m1", [0.3, 0.4], [1.0, 1.0, 0.0]), ("m2", [0.3, 0.4], [1.012, 0.995, 0.0]),
              ("m3", [0.3, 0.4], [1.02, 1.01, 0.0]), ("keys", [0.1, 0.05], [2.0, 1.0, 0.0]))
    rels = [g("on_top_of", "m2", "m1"), g("on_top_of", "m3", "m2")]
    graph = compile_graph(s, rels, relations)
    start = s.poses()[None]
    assert reports.score(graph, start).failed[0] == 0
    assert authors.judge(s, rels) == [False, False]
    out = contain_stacks(graph, start, [])
    assert np.array_equal(out[0, 1, :2], out[0, 0, :2])
    assert np.array_equal(out[0, 2, :2], out[0, 0, :2])
    assert authors.judge(s.with_poses(out[0]), rels) == [True, True]
    assert np.array_equal(contain_stacks(graph, start, [1])[0, 1], start[0, 1])  # fixed m2 stays


def test_each_candidate_is_squared_only_where_that_costs_it_no_relation(relations):
    """A stick turned 0.3 rad reaches within the front edge's 0.2; squared, the first
    candidate's would stand 0.26 from it and keeps its angle, the second's (lower) is squared,
    and a third already square is left as it is."""
    from setitup.grounding.pipeline import tidy_angles

    s = scene(("stick", [0.6, 0.1], [1.5, 0.31, 0.3]), ("box", [0.3, 0.3], [0.5, 1.5, 0.0]))
    graph = compile_graph(s, [g("near_front_edge", "stick")], relations)
    start = np.repeat(s.poses()[None], 3, 0)
    start[1:, 0, 1] = 0.22
    start[2, 0, 2] = 0.0
    assert reports.score(graph, start).failed.tolist() == [0, 0, 0]
    out = tidy_angles(graph, start, [])
    assert out[0, 0, 2] == 0.3
    assert out[1, 0, 2] == 0.0
    assert np.array_equal(out[2], start[2])
    assert reports.score(graph, out).failed.tolist() == [0, 0, 0]


def test_a_candidate_turned_askew_loses_to_any_square_one(relations):
    """Nothing is turned off the table's axes to make room: a clean candidate with a box
    turned 8 degrees ranks below a square candidate with a collision (what then cannot hold
    is the planner's to relax), and 1 degree is not askew."""
    s = scene(("board", [1.2, 1.2], [1.5, 1.0, 0.0]), ("bowl", [0.48, 0.48], [2.4, 1.0, 0.0]))
    graph = compile_graph(s, [], relations)
    clean_askew = np.array([[1.5, 1.0, np.radians(-8)], [2.4, 1.0, 0.0]])
    square_colliding = np.array([[1.5, 1.0, 0.0], [2.0, 1.0, 0.0]])
    nearly = np.array([[1.5, 1.0, np.radians(1)], [2.4, 1.0, 0.0]])
    scores = reports.score(graph, np.stack([clean_askew, square_colliding, nearly]), aimed=True)
    assert scores.askew.tolist() == [1, 0, 0] and scores.failures.tolist() == [0, 1, 0]
    assert scores.order().tolist() == [2, 1, 0]


def test_objects_colliding_where_their_regions_leave_no_room_free_the_smaller(relations):
    from setitup.planning.relax import relax_failed

    plan = [g("centered_table", "board"), g("central_row", "bowl"), g("central_column", "bowl"),
            g("central_row", "board")]
    kept, dropped = relax_failed(plan, failed=[], colliding={"board", "bowl"},
                                 library=relations, areas={"board": 1.44, "bowl": 0.23})
    assert [d["relation"] for d in dropped] == [["central_row", "bowl"],
                                                ["central_column", "bowl"]]
    assert kept == [g("centered_table", "board"), g("central_row", "board")]
    explicit = [g("central_row", "bowl"), g("central_column", "bowl")]  # the user's: kept
    assert relax_failed(plan, [], {"board", "bowl"}, relations, explicit,
                        areas={"board": 1.44, "bowl": 0.23})[1] == []
