import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from setitup import geometry

boxes = st.tuples(
    st.floats(0.05, 1.0), st.floats(0.05, 1.0),  # size
    st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(-np.pi, np.pi),  # pose
)


def raster_area(a, b, resolution=400):
    """Brute force: the share of grid points inside both boxes."""
    lo, hi = -2.2, 2.2
    xs = np.linspace(lo, hi, resolution)
    gx, gy = np.meshgrid(xs, xs)
    pts = np.stack([gx.ravel(), gy.ravel()], -1)

    def inside(box):
        w, h, x, y, t = box
        rel = pts - [x, y]
        c, s = np.cos(t), np.sin(t)
        u, v = rel[:, 0] * c + rel[:, 1] * s, -rel[:, 0] * s + rel[:, 1] * c
        return (np.abs(u) <= w / 2) & (np.abs(v) <= h / 2)

    cell = ((hi - lo) / (resolution - 1)) ** 2
    return (inside(a) & inside(b)).sum() * cell


@settings(max_examples=60, deadline=None)
@given(boxes, boxes)
def test_sat_and_overlap_area_agree_with_raster(a, b):
    size_a, pose_a = np.array(a[:2]), np.array(a[2:])
    size_b, pose_b = np.array(b[:2]), np.array(b[2:])
    area = float(geometry.overlap_area(size_a, pose_a, size_b, pose_b))
    depth, _ = geometry.separation(size_a, pose_a, size_b, pose_b)
    hit = bool(geometry.overlaps(size_a, pose_a, size_b, pose_b))
    brute = raster_area(a, b)
    assert abs(area - brute) < 0.01 + 0.02 * brute
    if brute > 0.01:
        assert hit
    if not hit:
        assert area < 1e-9
    if depth > 0.03:
        assert area > 0


def test_separation_axis_pushes_boxes_apart():
    size = np.array([1.0, 1.0])
    depth, axis = geometry.separation(size, [0, 0, 0.3], size, [0.6, 0.2, -0.4])
    assert depth > 0
    moved = np.array([0.6, 0.2, -0.4])
    moved[:2] += axis * (depth + 1e-6)
    assert not geometry.overlaps(size, [0, 0, 0.3], size, moved)


def test_batched_and_single_results_agree():
    rng = np.random.default_rng(0)
    sizes = rng.uniform(0.1, 0.8, (50, 2, 2))
    poses = np.concatenate([rng.uniform(0, 1.5, (50, 2, 2)), rng.uniform(-3, 3, (50, 2, 1))], -1)
    batched = geometry.overlap_area(sizes[:, 0], poses[:, 0], sizes[:, 1], poses[:, 1])
    hits = geometry.overlaps(sizes[:, 0], poses[:, 0], sizes[:, 1], poses[:, 1])
    for i in range(50):
        one = geometry.overlap_area(sizes[i, 0], poses[i, 0], sizes[i, 1], poses[i, 1])
        assert np.isclose(one, batched[i])
        assert geometry.overlaps(sizes[i, 0], poses[i, 0], sizes[i, 1], poses[i, 1]) == hits[i]
        assert np.array_equal(geometry.extents(sizes[i], poses[i]),
                              geometry.extents(sizes, poses)[i])
    matrix = geometry.pairwise_overlaps(sizes[0], poses[0])
    assert matrix[0, 1] == hits[0] and not matrix[0, 0]


def test_known_half_extents_serve_exactly_those_arrays_once():
    """Inside ``known_half_extents``, ``bounds`` of the very arrays it names reads the given
    half extents (computed once, however often it is asked); any other array, or the same
    ones outside it, are computed as ever."""
    sizes = np.array([[[0.2, 0.4], [0.3, 0.1]]])
    poses = np.array([[[1.0, 1.0, 0.3], [2.0, 1.0, -1.0]]])
    given = (np.full((1, 2), 0.05), np.full((1, 2), 0.07))
    calls = []

    def compute():
        calls.append(1)
        return given

    expected = geometry.bounds(sizes, poses)
    with geometry.known_half_extents(sizes, poses, compute):
        for _ in range(2):
            xmin, ymin, xmax, ymax = geometry.bounds(sizes, poses)
            assert np.array_equal(xmin, poses[..., 0] - 0.05)
            assert np.array_equal(xmax, poses[..., 0] + 0.05)
            assert np.array_equal(ymin, poses[..., 1] - 0.07)
            assert np.array_equal(ymax, poses[..., 1] + 0.07)
        other = geometry.bounds(sizes, poses.copy())
    assert len(calls) == 1
    for a, b in zip(other, expected, strict=True):
        assert np.array_equal(a, b)
    for a, b in zip(geometry.bounds(sizes, poses), expected, strict=True):
        assert np.array_equal(a, b)


def test_extents_of_rotated_box():
    ext = geometry.extents([1.0, 2.0], [0.0, 0.0, np.pi / 2])
    assert np.allclose(ext, [-1.0, -0.5, 1.0, 0.5])


def test_touching_boxes_do_not_overlap():
    assert not geometry.overlaps([1, 1], [0, 0, 0], [1, 1], [1, 0, 0])
    assert geometry.overlap_area([1, 1], [0, 0, 0], [1, 1], [1, 0, 0]) == 0.0


def test_containment_and_table_edges():
    assert geometry.contains([2, 2], [0, 0, 0], [1, 1], [0.4, 0, 0])
    assert not geometry.contains([2, 2], [0, 0, 0], [1, 1], [0.6, 0, 0])
    assert not geometry.contains([2, 2], [0, 0, 0], [1.5, 1.5], [0, 0, np.pi / 4])
    d = geometry.edge_distances([0.2, 0.4], [0.2, 1.9, 0.0], 3.0, 2.0)
    assert np.allclose(d, [0.1, 2.7, 1.7, -0.1])
    assert not geometry.inside_table([0.2, 0.4], [0.2, 1.9, 0.0], 3.0, 2.0)
