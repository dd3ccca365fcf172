import numpy as np
import pytest

from setitup import geometry
from setitup.errors import InvalidInputError
from setitup.grounding import physics
from setitup.grounding import report as reports
from setitup.grounding.graph import compile_graph
from setitup.grounding.refine import RefineSettings, refine
from setitup.models import GroundRelation, Scene, Table


def scene(*objects):
    return Scene.model_validate({"objects": [{"name": n, "size": s, "pose": p}
                                             for n, s, p in objects]})


def test_penetration_matches_the_geometry_core():
    rng = np.random.default_rng(0)
    sa, sb = rng.uniform(0.1, 0.5, (200, 2)), rng.uniform(0.1, 0.5, (200, 2))
    pa = np.concatenate([rng.uniform(0, 1, (200, 2)), rng.uniform(-3, 3, (200, 1))], 1)
    pb = np.concatenate([rng.uniform(0, 1, (200, 2)), rng.uniform(-3, 3, (200, 1))], 1)
    expected, _ = geometry.separation(sa, pa, sb, pb)
    got, _, _ = physics.penetration_grad(sa, pa, sb, pb)
    assert np.allclose(got, expected, atol=1e-9)


def test_collision_gradient_pushes_overlapping_boxes_apart():
    sizes = np.array([[0.4, 0.4], [0.4, 0.4]])
    poses = np.array([[[1.0, 1.0, 0.0], [1.1, 1.0, 0.0]]])
    _, grad = physics.energy_grad(sizes, poses, np.array([[0, 1]]), Table())
    assert grad[0, 0, 0] > 0 and grad[0, 1, 0] < 0  # descent moves A left and B right


@pytest.mark.parametrize("power", [1, 2])
def test_the_closed_form_gradient_is_the_energys_derivative(power):
    """Central differences of ``energy`` at crowded, turned, partly overhanging boxes equal
    ``energy_grad``'s gradient (away from the kinks where the axis of least overlap or a
    hinge switches, which the random draw avoids with probability one)."""
    rng = np.random.default_rng(5)
    n, c, margin = 8, 4, 0.01
    sizes = rng.uniform(0.1, 0.6, (n, 2))
    poses = np.concatenate([rng.uniform(-0.1, 1.2, (c, n, 1)), rng.uniform(-0.1, 1.0, (c, n, 1)),
                            rng.uniform(-3, 3, (c, n, 1))], -1)
    ii, jj = np.triu_indices(n, 1)
    pairs = np.stack([ii, jj], -1)
    table = Table()
    energy, grad = physics.energy_grad(sizes, poses, pairs, table, margin, power)
    assert np.allclose(energy, physics.energy(sizes, poses, pairs, table, margin, power))
    assert (energy > 0).all() and np.abs(grad).max() > 0.1
    h = 1e-6
    numeric = np.zeros_like(poses)
    for i in range(n):
        for d in range(3):
            up, down = poses.copy(), poses.copy()
            up[:, i, d] += h
            down[:, i, d] -= h
            rise = (physics.energy(sizes, up, pairs, table, margin, power)
                    - physics.energy(sizes, down, pairs, table, margin, power))
            numeric[:, i, d] = rise / (2 * h)
    assert np.allclose(grad, numeric, atol=1e-5)


def test_the_broad_phase_drops_only_pairs_that_add_nothing():
    """Every pair within the margin of touching is kept: the energy and its gradient equal the
    all-pairs sum (crowded random boxes, most of them near one another)."""
    rng = np.random.default_rng(3)
    n, c, margin = 30, 6, 0.02
    sizes = rng.uniform(0.05, 0.6, (n, 2))
    poses = np.concatenate([rng.uniform(0, 3, (c, n, 1)), rng.uniform(0, 2, (c, n, 1)),
                            rng.uniform(-3, 3, (c, n, 1))], -1)
    ii, jj = np.triu_indices(n, 1)
    pairs = np.stack([ii, jj], -1)
    a, b = pairs[:, 0], pairs[:, 1]
    depth, _ = geometry.separation(sizes[a], poses[:, a], sizes[b], poses[:, b])
    everything = np.maximum(depth + margin, 0.0)
    kept, cand = physics.pair_penetration(sizes, poses, pairs, margin)
    totals = np.bincount(cand, kept, minlength=c)
    assert np.allclose(totals, everything.sum(-1))
    assert 0 < len(kept) < everything.size / 2  # and it does drop the far pairs
    assert (everything > 0).sum() == (kept > 0).sum()


def test_scores_find_every_overlap_the_exact_geometry_finds():
    """The ranking's penetrations (measured on the broad phase's pairs only) count the same
    collisions and sum the same depths as the separating-axis test on every pair."""
    rng = np.random.default_rng(4)
    n, c = 14, 8
    objects = [(f"o{i}", list(rng.uniform(0.1, 0.7, 2)), [1.5, 1.0, 0.0]) for i in range(n)]
    graph = compile_graph(scene(*objects), [], {})
    poses = np.concatenate([rng.uniform(0, 3, (c, n, 1)), rng.uniform(0, 2, (c, n, 1)),
                            rng.uniform(-3, 3, (c, n, 1))], -1)
    a, b = graph.pairs[:, 0], graph.pairs[:, 1]
    exact, _ = geometry.separation(graph.sizes[a], poses[:, a], graph.sizes[b], poses[:, b])
    s = reports.score(graph, poses)
    assert (s.collisions == (exact > reports.COLLISION_TOL).sum(1)).all()
    assert np.allclose(np.maximum(s.penetration, 0), np.maximum(exact, 0), atol=1e-12)
    assert s.collisions.sum() > 0 and (exact <= 0).any()

def test_refinement_separates_two_overlapping_boxes_and_keeps_them_on_the_table(relations):
    s = scene(("a", [0.4, 0.3], [0.15, 1.0, 0.0]), ("b", [0.3, 0.3], [0.3, 1.05, 0.3]))
    graph = compile_graph(s, [], relations)
    before = reports.score(graph, s.poses()[None])
    assert before.collisions[0] == 1 and before.off_table[0] == 1
    after, _ = refine(graph, s.poses()[None], RefineSettings(iterations=60))
    scores = reports.score(graph, after)
    assert scores.collisions[0] == 0 and scores.off_table[0] == 0


def test_refinement_moves_objects_to_satisfy_a_relation(relations):
    s = scene(("fork", [0.05, 0.2], [0.5, 0.5, 0.0]), ("plate", [0.3, 0.3], [1.5, 0.5, 0.0]))
    rel = [GroundRelation.model_validate(["left_of", "fork", "plate"])]
    graph = compile_graph(s, rel, relations)
    assert reports.score(graph, s.poses()[None]).failed[0] == 1
    after, _ = refine(graph, s.poses()[None], RefineSettings(iterations=80, step=0.05))
    assert reports.score(graph, after).failed[0] == 0


def _gap(poses) -> float:
    """Between the fork's right side and the plate's left side (sizes of the two tests)."""
    return float(poses[1, 0] - 0.15 - (poses[0, 0] + 0.025))


@pytest.mark.parametrize("relation, order", [("left_of", ("fork", "plate")),
                                             ("right_of", ("plate", "fork"))])
def test_refinement_sets_a_thing_planned_beside_another_snug_to_it(relations, relation, order):
    """A gap of 0.18 already satisfies left_of (up to 0.2); the relation's preference
    (SNUG_GAP = 0.08) still draws the fork in. Without the preference it stays where it is."""
    s = scene(("fork", [0.05, 0.2], [1.145, 0.5, 0.0]), ("plate", [0.3, 0.3], [1.5, 0.5, 0.0]))
    graph = compile_graph(s, [GroundRelation.model_validate([relation, *order])], relations)
    start = s.poses()[None]
    assert reports.score(graph, start).failed[0] == 0 and _gap(start[0]) == pytest.approx(0.18)
    snug, _ = refine(graph, start, RefineSettings(iterations=60))
    loose, _ = refine(graph, start, RefineSettings(iterations=60, prefer_weight=0.0))
    assert reports.score(graph, snug).failed[0] == 0
    assert 0.0 < _gap(snug[0]) <= 0.08 + 1e-3
    assert _gap(loose[0]) > 0.15


def test_a_preference_gives_way_to_a_relation_that_needs_a_wider_gap(relations):
    """left_of prefers the fork within 0.08 of the plate, but near_left_edge(fork) and the
    plate held at x = 0.5 need a gap of at least 0.1: the relations win, and the fork goes as
    near the plate as the edge lets it."""
    s = scene(("fork", [0.05, 0.2], [0.1, 0.5, 0.0]), ("plate", [0.3, 0.3], [0.5, 0.5, 0.0]))
    rel = [GroundRelation.model_validate(r) for r in (["left_of", "fork", "plate"],
                                                      ["near_left_edge", "fork"])]
    graph = compile_graph(s, rel, relations)
    after, _ = refine(graph, s.poses()[None], RefineSettings(iterations=60),
                      fixed=np.array([False, True]))
    assert reports.score(graph, after).failed[0] == 0
    assert 0.1 <= _gap(after[0]) <= 0.13


def test_refinement_never_moves_fixed_objects(relations):
    s = scene(("fork", [0.05, 0.2], [0.5, 0.5, 0.0]), ("plate", [0.3, 0.3], [1.5, 0.5, 0.0]))
    graph = compile_graph(s, [GroundRelation.model_validate(["left_of", "fork", "plate"])],
                          relations)
    after, _ = refine(graph, s.poses()[None], RefineSettings(iterations=20),
                      fixed=np.array([False, True]))
    assert np.array_equal(after[0, 1], s.poses()[1])


def test_on_top_of_pairs_are_exempt_from_the_collision_factor(relations):
    s = scene(("napkin", [0.1, 0.2], [1.0, 1.0, 0.0]), ("plate", [0.3, 0.3], [1.0, 1.0, 0.0]),
              ("cup", [0.1, 0.1], [2.0, 1.0, 0.0]))
    graph = compile_graph(s, [GroundRelation.model_validate(["on_top_of", "napkin", "plate"])],
                          relations)
    assert sorted(map(tuple, graph.pairs.tolist())) == [(0, 2), (1, 2)]
    report = reports.report(graph, s.poses())
    assert report.ok and not report.collisions


def test_report_lists_collisions_and_off_table_objects(relations):
    s = scene(("a", [0.4, 0.4], [1.0, 1.0, 0.0]), ("b", [0.4, 0.4], [1.2, 1.0, 0.0]),
              ("c", [0.4, 0.4], [2.9, 1.0, 0.0]))
    graph = compile_graph(s, [GroundRelation.model_validate(["near_front_edge", "a"])],
                          relations)
    rep = reports.report(graph, s.poses())
    assert [c.objects for c in rep.collisions] == [("a", "b")]
    assert rep.collisions[0].depth == pytest.approx(0.2)
    assert rep.off_table == ["c"]
    assert rep.relations[0].holds is False and rep.relations[0].violation > 0
    assert not rep.ok


@pytest.mark.parametrize("bad, message", [
    (["no_such_relation", "a"], "unknown relation"),
    (["left_of", "a"], "takes 2 objects"),
    (["left_of", "a", "a"], "appears twice"),
    (["left_of", "a", "zz"], "unknown object"),
])
def test_compiling_a_bad_graph_names_the_bad_relation(relations, bad, message):
    s = scene(("a", [0.1, 0.1], [1.0, 1.0, 0.0]), ("b", [0.1, 0.1], [2.0, 1.0, 0.0]))
    with pytest.raises(InvalidInputError, match=message) as info:
        compile_graph(s, [GroundRelation.model_validate(bad)], relations)
    assert "relations[0]" in str(info.value)


def test_candidates_rank_satisfied_and_feasible_first(relations):
    s = scene(("fork", [0.05, 0.2], [0.5, 0.5, 0.0]), ("plate", [0.3, 0.3], [1.5, 0.5, 0.0]))
    graph = compile_graph(s, [GroundRelation.model_validate(["left_of", "fork", "plate"])],
                          relations)
    far = s.poses()
    good = far.copy()
    good[0, 0] = 1.5 - 0.15 - 0.025 - 0.05
    colliding = far.copy()
    colliding[0, 0] = 1.5
    order = reports.score(graph, np.stack([far, colliding, good])).order()
    assert order[0] == 2


def test_a_stack_may_overlap_all_the_way_down_but_siblings_may_not(relations):
    s = scene(*[(f"m{i}", [0.5, 0.7], [1.0, 1.0, 0.0]) for i in range(1, 4)],
              ("tray", [0.9, 0.6], [2.0, 0.5, 0.0]), ("keys", [0.2, 0.1], [2.0, 0.5, 0.0]),
              ("remote", [0.1, 0.2], [2.0, 0.5, 0.0]))
    rels = [GroundRelation.model_validate(r) for r in
            [["on_top_of", "m2", "m1"], ["on_top_of", "m3", "m2"],
             ["on_top_of", "keys", "tray"], ["on_top_of", "remote", "tray"]]]
    graph = compile_graph(s, rels, relations)
    names = s.names
    pairs = {frozenset((names[a], names[b])) for a, b in graph.pairs}
    assert frozenset(("m1", "m3")) not in pairs  # m3 rests on m1 through m2
    assert frozenset(("keys", "remote")) in pairs  # both on the tray, not on each other


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("overhanging", [False, True])
def test_the_energy_keeps_the_callers_precision(dtype, overhanging):
    """The sampler hands float32 layouts and adds the gradient to its float32 state; a
    float64 gradient (from the shortcut taken when nothing overhangs, say) would turn the
    sampler's state into float64 and its denoisers would refuse it."""
    sizes = np.array([[0.4, 0.4], [0.4, 0.4]], dtype)
    x = -0.1 if overhanging else 1.0
    poses = np.array([[[x, 1.0, 0.1], [1.1, 1.0, 0.0]]], dtype)
    energy, grad = physics.energy_grad(sizes, poses, np.array([[0, 1]]), Table(), 0.005)
    assert grad.dtype == dtype
    assert energy[0] > 0 and np.abs(grad).max() > 0


def test_only_the_coordinates_that_may_move_are_differenced(relations):
    """With some coordinates held (a fixed object, frozen angles), the refinement's gradient
    on the others is the full one bit for bit, and the held ones read 0; the totals agree."""
    from setitup.grounding.refine import _violation_terms

    s = scene(("fork", [0.05, 0.2], [1.1, 0.5, 0.2]), ("plate", [0.3, 0.3], [1.5, 0.6, 0.1]),
              ("knife", [0.04, 0.22], [1.9, 0.4, -0.3]))
    rel = [GroundRelation.model_validate(r) for r in (
        ["left_of", "fork", "plate"], ["right_of", "knife", "plate"],
        ["horizontally_aligned", "fork", "knife"], ["near_front_edge", "plate"])]
    graph = compile_graph(s, rel, relations)
    rng = np.random.default_rng(0)
    poses = s.poses()[None] + rng.normal(0, 0.05, (3, 3, 3))
    full = _violation_terms(graph, poses, {}, True, None, 0.1)
    moving = np.ones((3, 3), bool)
    moving[1] = False  # the plate fixed
    moving[:, 2] = False  # every angle frozen
    held = _violation_terms(graph, poses, {}, True, None, 0.1, moving)
    for a, b in zip(full[:3], held[:3], strict=True):
        assert np.array_equal(a, b)
    assert np.array_equal(held[3][:, moving], full[3][:, moving])
    assert not held[3][:, ~moving].any() and full[3][:, ~moving].any()


def test_perturbed_boxes_half_extents_come_from_the_table_bit_for_bit(relations):
    """The refinement's table of half extents (unperturbed boxes, and the same turned by
    +-FD_STEP) gives every perturbed box of every factor exactly what computing it over the
    whole batch gives, including the boxes a perturbation turns."""
    from setitup.grounding.refine import _Differenced, _HalfSides

    s = scene(("fork", [0.05, 0.2], [1.1, 0.5, 0.2]), ("plate", [0.3, 0.3], [1.5, 0.6, 0.1]),
              ("knife", [0.04, 0.22], [1.9, 0.4, -0.3]), ("cup", [0.08, 0.1], [1.7, 0.3, 0.7]))
    rel = [GroundRelation.model_validate(r) for r in (
        ["left_of", "fork", "plate"], ["right_of", "knife", "plate"],
        ["in_front_of", "cup", "plate"], ["near_front_edge", "plate"])]
    graph = compile_graph(s, rel, relations)
    poses = s.poses()[None] + np.random.default_rng(1).normal(0, 0.3, (3, 4, 3))
    halves = _HalfSides(graph, poses)
    moving = np.ones((4, 3), bool)
    moving[3, 2] = False  # one angle frozen: its boxes are never turned
    for f in graph.factors:
        d = _Differenced.of(graph, f, len(poses), True, 1.0, moving)
        m, k = f.index.shape
        d.batch.reshape(len(poses) * m, -1, k * 3)[...] = poses[:, f.index].reshape(
            len(poses) * m, 1, k * 3)
        d.batch.reshape(-1)[d.bumps] += d.bump_values
        flat = d.batch.reshape(-1, k, 3)
        for got, want in zip(halves.of(d), geometry.half_sides(d.sizes, flat[..., 2]),
                             strict=True):
            assert np.array_equal(got, want)


def _footprint_gap(graph, poses, a: int, b: int) -> float:
    depth, _ = geometry.separation(graph.sizes[a], poses[a], graph.sizes[b], poses[b])
    return max(0.0, -float(depth))


@pytest.mark.parametrize(("at_most", "at_least"), [(0.3, None), (None, 1.5)])
def test_a_measured_distance_is_an_energy_refinement_brings_within_its_bounds(
        relations, at_most, at_least):
    from setitup.grounding.wish_terms import DistanceTerm

    s = scene(("mug", [0.2, 0.2], [0.8, 1.0, 0.0]), ("laptop", [0.6, 0.4], [1.6, 1.0, 0.0]))
    graph = compile_graph(s, [], relations)
    start = _footprint_gap(graph, s.poses(), 0, 1)
    assert not ((at_most or 9) >= start >= (at_least or 0))  # outside the bounds at first
    term = DistanceTerm(0, 1, at_most=at_most, at_least=at_least)
    after, _ = refine(graph, s.poses()[None], RefineSettings(iterations=80, wishes=(term,)))
    gap = _footprint_gap(graph, after[0], 0, 1)
    assert (at_most or 9) + 0.01 >= gap >= (at_least or 0) - 0.01, gap


def test_a_distance_from_a_table_edge_pulls_the_object_to_it(relations):
    from setitup.grounding.wish_terms import DistanceTerm

    s = scene(("dryer", [0.3, 0.15], [1.5, 0.75, 0.0]))
    graph = compile_graph(s, [], relations)
    term = DistanceTerm(0, edge=0, at_most=0.3)  # within 0.3 of the left edge
    after, _ = refine(graph, s.poses()[None], RefineSettings(iterations=80, wishes=(term,)))
    assert float(after[0, 0, 0]) - 0.15 <= 0.31


def test_without_distances_refinement_is_what_it_was(relations):
    s = scene(("fork", [0.05, 0.2], [0.5, 0.5, 0.0]), ("plate", [0.3, 0.3], [1.5, 0.5, 0.0]))
    rel = [GroundRelation.model_validate(["left_of", "fork", "plate"])]
    graph = compile_graph(s, rel, relations)
    plain, _ = refine(graph, s.poses()[None], RefineSettings(iterations=40))
    empty, _ = refine(graph, s.poses()[None], RefineSettings(iterations=40, wishes=()))
    assert np.array_equal(plain, empty)
