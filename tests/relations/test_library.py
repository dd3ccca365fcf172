"""The built-in relation library (plugins/relations/setitup-relations)."""

import numpy as np
import pytest

from setitup import geometry
from setitup.models import Table

PAPER_NAMES = {
    "near_front_edge", "near_back_edge", "near_left_edge", "near_right_edge",
    "front_half", "back_half", "left_half", "right_half", "central_column", "central_row",
    "centered_table", "horizontally_aligned", "vertically_aligned", "left_of", "right_of",
    "on_top_of", "centered", "vertical_symmetry_on_table", "horizontal_symmetry_on_table",
    "vertical_line_symmetry", "horizontal_line_symmetry", "aligned_in_horizontal_line",
    "aligned_in_vertical_line", "regular_grid",
}


def shift(index, dx=0.0, dy=0.0):
    def apply(sizes, poses):
        poses = poses.copy()
        poses[:, index, 0] += dx
        poses[:, index, 1] += dy
        return poses
    return apply


def set_coord(index, axis, value):
    def apply(sizes, poses):
        poses = poses.copy()
        poses[:, index, axis] = value
        return poses
    return apply


def off_the_bottom(sizes, poses):
    poses = poses.copy()
    poses[:, 0, 0] += sizes[:, 1].max(1) + sizes[:, 0].max(1)
    return poses


# A perturbation per relation that must break it (the relation is sharp there).
BREAKERS = {
    "near_front_edge": shift(0, dy=1.0), "near_back_edge": shift(0, dy=-1.0),
    "near_left_edge": shift(0, dx=1.5), "near_right_edge": shift(0, dx=-1.5),
    "front_half": shift(0, dy=1.0), "back_half": shift(0, dy=-1.0),
    "left_half": shift(0, dx=1.5), "right_half": shift(0, dx=-1.5),
    "central_column": set_coord(0, 0, 0.1), "central_row": set_coord(0, 1, 0.1),
    "centered_table": shift(0, dx=0.5),
    "horizontally_aligned": shift(1, dy=0.5), "vertically_aligned": shift(1, dx=0.5),
    "left_of": shift(0, dx=-1.0), "right_of": shift(0, dx=1.0),
    "on_top_of": off_the_bottom, "centered": shift(0, dx=0.5),
    "vertical_symmetry_on_table": shift(1, dy=0.5),
    "horizontal_symmetry_on_table": shift(1, dx=0.5),
    "vertical_line_symmetry": shift(2, dy=0.5), "horizontal_line_symmetry": shift(2, dx=0.5),
    "aligned_in_horizontal_line": shift(0, dy=0.5), "aligned_in_vertical_line": shift(0, dx=0.5),
    "regular_grid": shift(0, dx=0.5, dy=0.5),
}


ASKED_NAMES = {"between", "away_from", "not_on_top_of", "in_front_of", "behind",
               "clear_of_edges", "clear_of_centre",
               "on_vertical_centreline", "on_horizontal_centreline"}


def test_the_24_paper_relations_and_the_asked_ones_are_registered(registry, relations):
    builtin = {n for n in relations
               if registry.owner("relation", n).distribution == "setitup-relations"}
    assert builtin == PAPER_NAMES | ASKED_NAMES
    for rel in relations.values():
        assert rel.info.description and rel.info.rule


@pytest.fixture(scope="module")
def samples(relations):
    return {name: rel.generate(2000, seed=7) for name, rel in relations.items()}


@pytest.mark.parametrize("name", sorted(PAPER_NAMES))
def test_generated_examples_pass_their_own_classifier(relations, samples, name):
    batch = samples[name]
    violation = relations[name].violation(batch.sizes, batch.poses, batch.table, batch.mask)
    assert (violation <= 1e-9).mean() >= 0.999
    holds = relations[name].classify(batch.sizes, batch.poses, batch.table, batch.mask)
    assert holds.mean() >= 0.999
    # generate filters by the rule, so also check that the proposals themselves meet it: the
    # built-in generators construct their examples, they do not rely on the filter
    assert batch.stats is not None and batch.stats.rule_share >= 0.999, batch.stats


@pytest.mark.parametrize("name", sorted(PAPER_NAMES))
def test_generated_examples_are_on_the_table_and_collision_free(relations, samples, name):
    batch, rel = samples[name], relations[name]
    for k in np.unique(batch.counts):
        rows = batch.counts == k
        s, p = batch.sizes[rows, :k], batch.poses[rows, :k]
        assert geometry.inside_table(s, p, 3.0, 2.0).all()
        hits = geometry.pairwise_overlaps(s, p)
        for a, b in rel.overlapping:
            hits[:, a, b] = hits[:, b, a] = False
        assert not hits.any()


@pytest.mark.parametrize("name", sorted(PAPER_NAMES))
def test_perturbed_examples_violate_the_relation(relations, samples, name):
    batch = samples[name]
    broken = BREAKERS[name](batch.sizes, batch.poses)
    violation = relations[name].violation(batch.sizes, broken, batch.table, batch.mask)
    assert (violation > 0).mean() >= 0.99


@pytest.mark.slow
def test_generation_is_deterministic_for_a_seed(relations):
    for rel in relations.values():
        a, b = rel.generate(20, seed=3), rel.generate(20, seed=3)
        assert np.array_equal(a.poses, b.poses) and np.array_equal(a.sizes, b.sizes)
        assert not np.array_equal(a.poses, rel.generate(20, seed=4).poses)


def test_variable_arity_generators_vary_object_counts(relations):
    for name in ("aligned_in_horizontal_line", "aligned_in_vertical_line", "regular_grid"):
        counts = relations[name].generate(300, seed=1).counts
        assert counts.min() <= 4 and counts.max() >= 15
    line = relations["aligned_in_horizontal_line"].generate(20, seed=2, num_objects=32)
    assert relations["aligned_in_horizontal_line"].classify(
        line.sizes, line.poses, line.table, line.mask).mean() >= 0.95


def test_left_of_iff_right_of_reversed(relations):
    rng = np.random.default_rng(0)
    sizes = rng.uniform(0.05, 0.6, (5000, 2, 2))
    poses = np.concatenate([rng.uniform(0, 2, (5000, 2, 2)), np.zeros((5000, 2, 1))], -1)
    table = Table()
    left = relations["left_of"].classify(sizes, poses, table)
    right_rev = relations["right_of"].classify(sizes[:, ::-1], poses[:, ::-1], table)
    assert left.any() and np.array_equal(left, right_rev)


@pytest.mark.parametrize("name, axis", [("left_of", 0), ("in_front_of", 1)])
def test_beside_relations_accept_a_wide_gap_but_prefer_a_snug_one(relations, name, axis):
    """Gaps 0.05, 0.15 and 0.3 between A and B (A before B along ``axis``): the first two
    hold, the third does not; the preference is 0 only for the snug one, and grows with the
    gap beyond SNUG_GAP = 0.08."""
    sizes = np.full((3, 2, 2), 0.2)
    poses = np.zeros((3, 2, 3))
    poses[:, :, :2] = 1.0
    poses[:, 1, axis] = 1.0 + 0.2 + np.array([0.05, 0.15, 0.3])
    relation, table = relations[name], Table()
    assert relation.classify(sizes, poses, table).tolist() == [True, True, False]
    assert relation.preference(sizes, poses, table) == pytest.approx([0.0, 0.07, 0.22])
    assert relations["horizontally_aligned"].preference(sizes, poses, table) is None


@pytest.mark.parametrize("name", ["horizontally_aligned", "vertically_aligned", "centered",
                                  "vertical_symmetry_on_table", "horizontal_symmetry_on_table"])
def test_symmetric_binary_relations_ignore_argument_order(relations, samples, name):
    rel, batch = relations[name], samples[name]
    rng = np.random.default_rng(1)
    poses = batch.poses + rng.normal(0, 0.08, batch.poses.shape)
    forward = rel.violation(batch.sizes, poses, batch.table)
    backward = rel.violation(batch.sizes[:, ::-1], poses[:, ::-1], batch.table)
    assert np.allclose(forward, backward)


@pytest.mark.parametrize("name", ["vertical_line_symmetry", "horizontal_line_symmetry"])
def test_line_symmetry_ignores_the_order_of_the_mirrored_pair(relations, samples, name):
    rel, batch = relations[name], samples[name]
    swapped = [0, 2, 1]
    assert np.allclose(rel.violation(batch.sizes, batch.poses, batch.table),
                       rel.violation(batch.sizes[:, swapped], batch.poses[:, swapped],
                                     batch.table))


def test_halves_are_mutually_exclusive(relations):
    rng = np.random.default_rng(2)
    sizes = rng.uniform(0.02, 1.0, (20000, 1, 2))
    poses = np.concatenate([rng.uniform(0, 3, (20000, 1, 1)), rng.uniform(0, 2, (20000, 1, 1)),
                            rng.uniform(-3, 3, (20000, 1, 1))], -1)
    table = Table()
    front, back = (relations[n].classify(sizes, poses, table) for n in ("front_half",
                                                                         "back_half"))
    left, right = (relations[n].classify(sizes, poses, table) for n in ("left_half",
                                                                         "right_half"))
    assert front.any() and back.any() and left.any() and right.any()
    assert not (front & back).any() and not (left & right).any()


def test_on_top_of_implies_containment(relations, samples):
    batch = samples["on_top_of"]
    assert geometry.contains(batch.sizes[:, 1], batch.poses[:, 1], batch.sizes[:, 0],
                             batch.poses[:, 0], tol=1e-7).all()
    area = batch.sizes[..., 0] * batch.sizes[..., 1]
    assert (area[:, 1] >= area[:, 0]).all()


def _on_top(relations, top, bottom, pose_top, pose_bottom=(1.5, 1.0, 0.0)):
    sizes = np.array([[top, bottom]], dtype=float)
    poses = np.array([[pose_top, pose_bottom]], dtype=float)
    return bool(relations["on_top_of"].classify(sizes, poses, Table())[0])


def test_on_top_of_a_thing_longer_than_its_holder_rests_across_its_middle(relations):
    knife, plate, napkin = (0.09, 0.44), (0.36, 0.36), (0.15, 0.48)
    assert _on_top(relations, knife, plate, (1.6, 1.0, 0.0))  # across the middle, off to one side
    assert not _on_top(relations, knife, plate, (1.6, 1.1, 0.0))  # overhanging one rim more
    assert not _on_top(relations, knife, plate, (1.8, 1.0, 0.0))  # off the plate sideways
    # a knife that fits its napkin lengthwise is not on it lying crosswise
    assert _on_top(relations, knife, napkin, (1.5, 1.0, 0.0))
    assert not _on_top(relations, knife, napkin, (1.5, 1.0, np.pi / 2))


def test_thresholds_scale_with_the_table(relations):
    rel = relations["near_front_edge"]
    sizes, poses = np.array([[[0.2, 0.2]]]), np.array([[[1.0, 0.35, 0.0]]])  # 0.25 from the edge
    assert not rel.classify(sizes, poses, Table(length=3.0, depth=2.0))[0]
    assert rel.classify(sizes, poses, Table(length=6.0, depth=4.0))[0]  # threshold 0.4 there


def test_regular_grid_needs_a_full_grid(relations):
    rel = relations["regular_grid"]
    sizes = np.full((1, 4, 2), 0.2)
    grid = np.array([[[0.5, 0.5, 0], [1.0, 0.5, 0], [0.5, 1.0, 0], [1.0, 1.0, 0]]])
    assert rel.classify(sizes, grid, Table())[0]
    uneven = grid.copy()
    uneven[0, 3, :2] = [1.6, 1.0]
    assert not rel.classify(sizes, uneven, Table())[0]
    line = np.array([[[0.5, 0.5, 0], [1.0, 0.5, 0], [1.5, 0.5, 0], [2.0, 0.5, 0]]])
    assert not rel.classify(sizes, line, Table())[0]


def _grid_violation_one_row_at_a_time(centres, theta, table):
    """The regular_grid rule as first written, one layout at a time: the oracle for the
    batched classifier refinement calls thousands of times per iteration."""
    from setitup_relations.base import ALIGN_TOL, ANGLE_TOL, SPACING_TOL

    from setitup.plugin import Frame

    def cluster(values, tol):
        order = np.argsort(values, kind="stable")
        labels = np.empty(len(values), dtype=int)
        labels[order] = np.concatenate([[0], np.cumsum(np.diff(values[order]) > tol)])
        return labels

    f = Frame.of(table)
    n = len(centres)
    rows = cluster(centres[:, 1], ALIGN_TOL * f.sy)
    cols = cluster(centres[:, 0], ALIGN_TOL * f.sx)
    n_rows, n_cols = rows.max() + 1, cols.max() + 1
    v = 0.0
    cells = len(set(zip(rows, cols, strict=True)))
    if n_rows < 2 or n_cols < 2 or n_rows * n_cols != n or cells != n:
        v += 1.0 + abs(n_rows * n_cols - n) / n
    for labels, coord, tol, pitch_tol in ((rows, centres[:, 1], ALIGN_TOL * f.sy,
                                           SPACING_TOL * f.sy),
                                          (cols, centres[:, 0], ALIGN_TOL * f.sx,
                                           SPACING_TOL * f.sx)):
        means = []
        for lab in range(labels.max() + 1):
            members = coord[labels == lab]
            v += max(0.0, float(np.ptp(members)) - tol)
            means.append(float(members.mean()))
        if len(means) >= 3:
            v += max(0.0, float(np.ptp(np.diff(means))) - pitch_tol)
    spread = np.ptp(geometry.wrap_angle(theta - theta[0]))
    return v + max(0.0, float(spread) - ANGLE_TOL)


def test_the_batched_grid_rule_equals_the_rule_one_layout_at_a_time(relations):
    """Generated grids (held, then jittered by up to twice the tolerances) and uniform
    layouts, padded to different counts: every violation equals the per-layout rule."""
    grid = relations["regular_grid"]
    rng = np.random.default_rng(4)
    batch = grid.generate(300, seed=3)
    poses = batch.poses.copy()
    poses[100:200, :, :2] += rng.normal(0, 0.03, poses[100:200, :, :2].shape)
    poses[200:, :, :2] = rng.uniform(0, 2, poses[200:, :, :2].shape)
    poses[150:, :, 2] += rng.normal(0, 0.05, poses[150:, :, 2].shape)
    got = grid.violation(batch.sizes, poses, batch.table, batch.mask)
    expected = [_grid_violation_one_row_at_a_time(p[m, :2], p[m, 2], batch.table)
                for p, m in zip(poses, batch.mask, strict=True)]
    assert np.allclose(got, expected, atol=1e-12)
    assert (got[:100] == 0).mean() > 0.95 and (got[200:] > 0).all()  # both kinds are there
    # two rows and two columns whose four objects fill only three cells: not a full grid
    doubled = np.array([[[0.5, 0.5, 0], [0.5, 0.5, 0], [1.5, 1.5, 0], [1.5, 0.5, 0]]], float)
    sizes = np.full((1, 4, 2), 0.1)
    assert grid.violation(sizes, doubled, batch.table)[0] == pytest.approx(
        _grid_violation_one_row_at_a_time(doubled[0, :, :2], doubled[0, :, 2], batch.table))
    assert grid.violation(sizes, doubled, batch.table)[0] >= 1.0
