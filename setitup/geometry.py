"""Batched rotated-box geometry: the one place that knows how boxes sit on a table.

Every function takes numpy arrays whose leading dimensions are batch dimensions (any shape,
broadcast against each other): ``size`` is ``(..., 2)`` (extent along x and y at theta = 0) and
``pose`` is ``(..., 3)`` (centroid x, y and theta). A single box is the batch of one. Classifiers,
metrics, physical factors and renderers all call these, so a fix here fixes them all.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar

import numpy as np

_UNIT_CORNERS = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])  # CCW


def rotation(theta) -> np.ndarray:
    """The ``(..., 2, 2)`` matrices turning counter-clockwise by ``theta`` (a number or an
    array): the one rotation every module uses."""
    theta = np.asarray(theta, float)
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)  # (..., 2, 2)


def corners(size: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """``(..., 4, 2)`` corners, counter-clockwise, starting at the box's own back-left."""
    size, pose = np.asarray(size, float), np.asarray(pose, float)
    local = _UNIT_CORNERS * size[..., None, :]  # (..., 4, 2)
    # ``rotation(theta) @ local`` written out: classifiers call this on batches of a few
    # thousand boxes at every refinement step, where einsum's overhead was most of the cost.
    c, s = np.cos(pose[..., 2])[..., None], np.sin(pose[..., 2])[..., None]
    x = c * local[..., 0] - s * local[..., 1] + pose[..., None, 0]
    y = s * local[..., 0] + c * local[..., 1] + pose[..., None, 1]
    return np.stack([x, y], -1)


def half_sides(size: np.ndarray, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``half_extents`` as two arrays, x and y (what ``bounds`` adds to the centroids)."""
    size, theta = np.asarray(size, float), np.asarray(theta, float)
    c, s = np.cos(theta), np.sin(theta)
    if theta.ndim:  # in place: refinement calls this on thousands of boxes at every step
        np.abs(c, out=c)
        np.abs(s, out=s)
    else:
        c, s = np.abs(c), np.abs(s)
    length, width = size[..., 0], size[..., 1]
    return 0.5 * (c * length + s * width), 0.5 * (s * length + c * width)


def half_extents(size: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """``(..., 2)`` half extents of the axis-aligned box around a rotated box."""
    return np.stack(half_sides(size, theta), -1)


class _KnownHalves:
    def __init__(self, size, pose, compute: Callable[[], tuple[np.ndarray, np.ndarray]]):
        self.size, self.pose, self.compute = size, pose, compute
        self.halves: tuple[np.ndarray, np.ndarray] | None = None


_KNOWN_HALVES: ContextVar[_KnownHalves | None] = ContextVar("known_halves", default=None)


@contextmanager
def known_half_extents(size: np.ndarray, pose: np.ndarray,
                       compute: Callable[[], tuple[np.ndarray, np.ndarray]]) -> Iterator[None]:
    """Within it, ``bounds`` of exactly these two arrays (the same objects) takes its half
    extents from ``compute()`` (called once, on first use) instead of computing them.

    For the refinement's perturbed batches: most of their rows move a box without turning
    it, so their half extents are the unperturbed ones, and ``compute`` can fill them in from
    a few boxes; the cosines and sines of every row were most of what classifiers spent in
    ``bounds``. ``compute`` must return what ``half_sides(size, pose[..., 2])`` would."""
    token = _KNOWN_HALVES.set(_KnownHalves(size, pose, compute))
    try:
        yield
    finally:
        _KNOWN_HALVES.reset(token)


def bounds(size: np.ndarray, pose: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``extents`` as four ``(...)`` arrays ``xmin, ymin, xmax, ymax``: what classifiers read,
    without the stacking and slicing again (they run at every refinement step)."""
    pose = np.asarray(pose, float)
    known = _KNOWN_HALVES.get()
    if known is not None and pose is known.pose and size is known.size:
        if known.halves is None:
            known.halves = known.compute()
        hx, hy = known.halves
    else:
        hx, hy = half_sides(size, pose[..., 2])
    return pose[..., 0] - hx, pose[..., 1] - hy, pose[..., 0] + hx, pose[..., 1] + hy


def extents(size: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """``(..., 4)`` axis-aligned extents ``[xmin, ymin, xmax, ymax]`` of rotated boxes."""
    return np.stack(bounds(size, pose), -1)


def _axes(theta: np.ndarray) -> np.ndarray:
    """``(..., 2, 2)`` the two unit edge normals of a box."""
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([np.stack([c, s], -1), np.stack([-s, c], -1)], -2)


def separation(
    size_a: np.ndarray, pose_a: np.ndarray, size_b: np.ndarray, pose_b: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Separating-axis test on the four edge normals of two boxes.

    Returns ``(depth, axis)``: ``depth`` ``(...)`` is the smallest overlap of the two boxes'
    projections over the four axes — positive: they overlap and moving B by ``depth`` along
    ``axis`` (unit, ``(..., 2)``, pointing from A to B) separates them; zero or negative: they are
    apart (``-depth`` is the widest gap over the axes, a lower bound on their distance).
    """
    size_a, pose_a = np.asarray(size_a, float), np.asarray(pose_a, float)
    size_b, pose_b = np.asarray(size_b, float), np.asarray(pose_b, float)
    shape = np.broadcast_shapes(size_a.shape[:-1], pose_a.shape[:-1], size_b.shape[:-1],
                                pose_b.shape[:-1])
    size_a, size_b = np.broadcast_to(size_a, (*shape, 2)), np.broadcast_to(size_b, (*shape, 2))
    pose_a, pose_b = np.broadcast_to(pose_a, (*shape, 3)), np.broadcast_to(pose_b, (*shape, 3))
    axes = np.concatenate([_axes(pose_a[..., 2]), _axes(pose_b[..., 2])], -2)  # (..., 4, 2)
    delta = pose_b[..., :2] - pose_a[..., :2]  # (..., 2)

    def radius(size: np.ndarray, theta: np.ndarray) -> np.ndarray:
        own = _axes(theta)  # (..., 2, 2)
        proj = np.abs(np.einsum("...ad,...kd->...ak", axes, own))  # (..., 4, 2)
        return 0.5 * (proj * size[..., None, :]).sum(-1)  # (..., 4)

    dist = np.einsum("...ad,...d->...a", axes, delta)  # (..., 4)
    overlap = radius(size_a, pose_a[..., 2]) + radius(size_b, pose_b[..., 2]) - np.abs(dist)
    best = np.argmin(overlap, axis=-1)
    depth = np.take_along_axis(overlap, best[..., None], -1)[..., 0]
    axis = np.take_along_axis(axes, best[..., None, None], -2)[..., 0, :]
    sign = np.sign(np.take_along_axis(dist, best[..., None], -1))
    sign = np.where(sign == 0, 1.0, sign)
    return depth, axis * sign


def overlaps(
    size_a: np.ndarray,
    pose_a: np.ndarray,
    size_b: np.ndarray,
    pose_b: np.ndarray,
    tol: float = 1e-9,
) -> np.ndarray:
    """Exact test: do two rotated rectangles share interior area? Touching is not overlapping."""
    depth, _ = separation(size_a, pose_a, size_b, pose_b)
    return depth > tol


def _clip(poly: np.ndarray, count: np.ndarray, p: np.ndarray, q: np.ndarray):
    """Clip convex polygons ``(B, M, 2)`` (``count`` valid vertices) to the left of edge p->q."""
    batch, m = poly.shape[:2]
    edge = q - p
    valid = np.arange(m)[None, :] < count[:, None]
    side = edge[:, None, 0] * (poly[..., 1] - p[:, None, 1]) - edge[:, None, 1] * (
        poly[..., 0] - p[:, None, 0]
    )
    nxt_idx = (np.arange(m)[None, :] + 1) % np.maximum(count, 1)[:, None]
    nxt = np.take_along_axis(poly, nxt_idx[..., None], 1)
    side_nxt = np.take_along_axis(side, nxt_idx, 1)
    inside, inside_nxt = side >= 0, side_nxt >= 0
    denom = side - side_nxt
    t = np.where(np.abs(denom) > 0, side / np.where(denom == 0, 1, denom), 0.0)
    cross = poly + t[..., None] * (nxt - poly)
    emit = np.stack([inside & valid, (inside != inside_nxt) & valid], -1)  # (B, M, 2)
    pts = np.stack([poly, cross], -2)  # (B, M, 2, 2)
    emit, pts = emit.reshape(batch, 2 * m), pts.reshape(batch, 2 * m, 2)
    order = np.argsort(~emit, axis=1, kind="stable")
    pts = np.take_along_axis(pts, order[..., None], 1)[:, :8]
    new_count = np.minimum(emit.sum(1), 8)
    return pts, new_count


def overlap_area(
    size_a: np.ndarray, pose_a: np.ndarray, size_b: np.ndarray, pose_b: np.ndarray
) -> np.ndarray:
    """Exact area of the intersection of two rotated rectangles (Sutherland-Hodgman, batched)."""
    ca, cb = corners(size_a, pose_a), corners(size_b, pose_b)
    shape = np.broadcast_shapes(ca.shape[:-2], cb.shape[:-2])
    ca = np.broadcast_to(ca, (*shape, 4, 2)).reshape(-1, 4, 2)
    cb = np.broadcast_to(cb, (*shape, 4, 2)).reshape(-1, 4, 2)
    poly = np.concatenate([ca, np.repeat(ca[:, :1], 4, 1)], 1)  # room for 8 vertices
    count = np.full(len(ca), 4)
    for k in range(4):
        poly, count = _clip(poly, count, cb[:, k], cb[:, (k + 1) % 4])
    # Pad with the first vertex so the shoelace sum over all 8 slots closes the polygon.
    pad = np.arange(8)[None, :] >= count[:, None]
    poly = np.where(pad[..., None], poly[:, :1], poly)
    x, y = poly[..., 0], poly[..., 1]
    area = 0.5 * (x * np.roll(y, -1, 1) - np.roll(x, -1, 1) * y).sum(1)
    area = np.where(count >= 3, np.abs(area), 0.0)
    return area.reshape(shape)


def contains(
    size_outer: np.ndarray, pose_outer: np.ndarray, size_inner: np.ndarray,
    pose_inner: np.ndarray, tol: float = 1e-9,
) -> np.ndarray:
    """Does the outer box wholly contain the inner one (all inner corners inside)?"""
    pts = corners(size_inner, pose_inner)  # (..., 4, 2)
    pose_outer = np.asarray(pose_outer, float)
    rel = pts - pose_outer[..., None, :2]
    own = _axes(pose_outer[..., 2])  # (..., 2, 2)
    local = np.abs(np.einsum("...kd,...ad->...ka", rel, own))  # (..., 4, 2)
    half = 0.5 * np.asarray(size_outer, float)[..., None, :]
    return np.all(local <= half + tol, axis=(-1, -2))


def edge_distances(size: np.ndarray, pose: np.ndarray, length: float, depth: float) -> np.ndarray:
    """``(..., 4)`` distances from the box to the table's ``[left, right, front, back]`` edges.

    Negative where the box sticks out over that edge.
    """
    ext = extents(size, pose)
    return np.stack(
        [ext[..., 0], length - ext[..., 2], ext[..., 1], depth - ext[..., 3]], -1
    )


def point_distance(size: np.ndarray, pose: np.ndarray, point) -> np.ndarray:
    """``(...)`` distances from a point of the table to each box's footprint (0 inside it):
    how far a thing stands clear of a spot ('a foot clear of the very centre')."""
    size, pose = np.asarray(size, float), np.asarray(pose, float)
    rel = np.asarray(point, float) - pose[..., :2]
    own = _axes(pose[..., 2])  # (..., 2, 2)
    local = np.abs(np.einsum("...d,...ad->...a", rel, own))
    out = np.maximum(0.0, local - 0.5 * size[..., :2])
    return np.hypot(out[..., 0], out[..., 1])


def inside_table(
    size: np.ndarray, pose: np.ndarray, length: float, depth: float, tol: float = 1e-9
) -> np.ndarray:
    """Does the whole box lie on the table top?"""
    return np.all(edge_distances(size, pose, length, depth) >= -tol, axis=-1)


def pairwise_overlaps(sizes: np.ndarray, poses: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """``(..., N, N)`` boolean matrix of overlapping pairs within each scene (diagonal False)."""
    sizes, poses = np.asarray(sizes, float), np.asarray(poses, float)
    hit = overlaps(sizes[..., :, None, :], poses[..., :, None, :],
                   sizes[..., None, :, :], poses[..., None, :, :], tol)
    n = sizes.shape[-2]
    return hit & ~np.eye(n, dtype=bool)


def wrap_angle(theta: np.ndarray) -> np.ndarray:
    """Angles wrapped to ``[-pi, pi)``."""
    return (np.asarray(theta, float) + np.pi) % (2 * np.pi) - np.pi
