"""Binary relations between two objects A (first argument) and B (second)."""

from __future__ import annotations

import numpy as np

from setitup.plugin import (
    Arity,
    Frame,
    GeneratedRelation,
    Table,
    angle_gap,
    as_batch,
    boxes,
    geometry,
    info,
    relu,
    sample_thetas,
    scaled_distance,
    uniform_between,
)

from .base import (
    ALIGN_TOL,
    ANGLE_TOL,
    CENTER_TOL,
    CLOSE_GAP,
    SNUG_GAP,
    STACK_TOL,
    SYMMETRY_TOL,
    Y_OVERLAP,
)

BINARY = Arity.fixed(2)
AB = ["obj_a", "obj_b"]


def _anywhere(rng, sizes, frame, theta=None):
    """Poses for ``(m, 2)`` sizes of a single object anywhere on the table."""
    m = len(sizes)
    theta = sample_thetas(rng, (m,)) if theta is None else theta
    half = geometry.half_extents(sizes, theta)
    x = uniform_between(rng, half[:, 0], frame.length - half[:, 0])
    y = uniform_between(rng, half[:, 1], frame.depth - half[:, 1])
    return np.stack([x, y, theta], -1)


def _jitter(rng, shape, bound):
    return rng.uniform(-0.9, 0.9, size=shape) * bound


class Aligned(GeneratedRelation):
    """horizontally_aligned (bottoms) / vertically_aligned (centroid x)."""

    def __init__(self, direction: str, description: str):
        self.direction = direction
        if direction == "horizontal":
            name, what = "horizontally_aligned", "bottoms (smallest y of the bounding boxes)"
        else:
            name, what = "vertically_aligned", "centroid x coordinates"
        self.info = info(
            name,
            BINARY,
            description,
            f"The objects' {what} differ by at most ALIGN_TOL = {ALIGN_TOL} and their "
            f"orientations, up to a half turn, by at most ANGLE_TOL = {ANGLE_TOL} rad."
            + (" (The paper's table says 'centroid y' here; vertical alignment means equal x.)"
               if direction == "vertical" else ""),
            {"ALIGN_TOL": ALIGN_TOL, "ANGLE_TOL": ANGLE_TOL},
            symmetric=True,
            kind="aesthetic",
            argument_names=AB,
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        if self.direction == "horizontal":
            bottom = boxes(sizes, poses)["ymin"]
            off = relu(np.abs(bottom[:, 0] - bottom[:, 1]) - ALIGN_TOL * f.sy)
        else:  # centroids: no extents (and no trigonometry) needed
            off = relu(np.abs(poses[:, 0, 0] - poses[:, 1, 0]) - ALIGN_TOL * f.sx)
        # Up to a half turn: a box turned by pi has the same footprint (a plate at pi and its
        # fork at 0 are aligned; squaring may set the round plate to 0).
        theta = poses[..., 2]
        gap = 0.5 * angle_gap(2 * theta[:, 0], 2 * theta[:, 1])
        return off + relu(gap - ANGLE_TOL)

    def propose(self, rng, sizes, frame):
        m = len(sizes)
        pa = _anywhere(rng, sizes[:, 0], frame)
        theta_b = pa[:, 2] + _jitter(rng, m, ANGLE_TOL)
        half_a = geometry.half_extents(sizes[:, 0], pa[:, 2])
        half_b = geometry.half_extents(sizes[:, 1], theta_b)
        if self.direction == "horizontal":
            bottom = pa[:, 1] - half_a[:, 1] + _jitter(rng, m, ALIGN_TOL * frame.sy)
            y = bottom + half_b[:, 1]
            x = uniform_between(rng, half_b[:, 0], frame.length - half_b[:, 0])
        else:
            x = pa[:, 0] + _jitter(rng, m, ALIGN_TOL * frame.sx)
            y = uniform_between(rng, half_b[:, 1], frame.depth - half_b[:, 1])
        pb = np.stack([x, y, theta_b], -1)
        return sizes, np.stack([pa, pb], 1)


def _facing_gap(sizes, poses, table: Table, axis: int, first: int):
    """The gap between the facing sides of object ``first`` and the one after it along
    ``axis``, the boxes, and the table's scale along ``axis``."""
    sizes, poses = as_batch(sizes, poses)
    f = Frame.of(table)
    b = boxes(sizes, poses)
    lo, hi = ("xmin", "xmax") if axis == 0 else ("ymin", "ymax")
    return b[lo][:, 1 - first] - b[hi][:, first], b, f.sx if axis == 0 else f.sy


def adjacent_violation(sizes, poses, table: Table, axis: int, first: int) -> np.ndarray:
    """Object ``first`` (0 or 1) immediately before the other along ``axis`` (0: x, left to
    right; 1: y, front to back): the gap between their facing sides in [0, CLOSE_GAP] (scaled
    along the axis) and their extents across it overlapping by at least Y_OVERLAP of the
    smaller. ``left_of``/``right_of`` along x, ``in_front_of``/``behind`` along y."""
    gap, b, scale = _facing_gap(sizes, poses, table, axis, first)
    cross_lo, cross_hi = ("ymin", "ymax") if axis == 0 else ("xmin", "xmax")
    overlap = np.minimum(b[cross_hi][:, 0], b[cross_hi][:, 1]) - np.maximum(
        b[cross_lo][:, 0], b[cross_lo][:, 1])
    smaller = np.minimum(b[cross_hi][:, 0] - b[cross_lo][:, 0],
                         b[cross_hi][:, 1] - b[cross_lo][:, 1])
    return relu(-gap) + relu(gap - CLOSE_GAP * scale) + relu(Y_OVERLAP * smaller - overlap)


def adjacent_excess(sizes, poses, table: Table, axis: int, first: int) -> np.ndarray:
    """How much wider than SNUG_GAP (scaled along ``axis``) the gap between two adjacent
    objects is: the preference of ``left_of`` and its kin."""
    gap, _, scale = _facing_gap(sizes, poses, table, axis, first)
    return np.maximum(gap - SNUG_GAP * scale, 0.0)


def adjacent_proposal(rng, sizes, frame, axis: int, sign: float):
    """B anywhere, A immediately beside it along ``axis`` on the ``sign`` side (-1: towards
    the origin), overlapping it across."""
    m = len(sizes)
    pb = _anywhere(rng, sizes[:, 1], frame)
    theta_a = sample_thetas(rng, (m,))
    half_a = geometry.half_extents(sizes[:, 0], theta_a)
    half_b = geometry.half_extents(sizes[:, 1], pb[:, 2])
    across = 1 - axis
    # Tidy layouts favour small gaps: draw the gap's share of CLOSE_GAP from a Beta(1, 2).
    scale = frame.sx if axis == 0 else frame.sy
    gap = (0.005 + 0.94 * rng.beta(1.0, 2.0, size=m)) * CLOSE_GAP * scale
    along = pb[:, axis] + sign * (half_b[:, axis] + gap + half_a[:, axis])
    small = np.minimum(half_a[:, across], half_b[:, across])
    # Centre offset that keeps the overlap across >= Y_OVERLAP of the smaller extent.
    reach = np.maximum(half_a[:, across] + half_b[:, across] - 2 * Y_OVERLAP * small, 0.0)
    side = pb[:, across] + rng.uniform(-0.95, 0.95, size=m) * reach
    x, y = (along, side) if axis == 0 else (side, along)
    return sizes, np.stack([np.stack([x, y, theta_a], -1), pb], 1)


class Beside(GeneratedRelation):
    """left_of(A, B): A immediately left of B; right_of(A, B): A immediately right of B."""

    def __init__(self, side: str, description: str):
        self.side = side
        facing = ("A's right side and B's left side" if side == "left"
                  else "A's left side and B's right side")
        self.info = info(
            f"{side}_of",
            BINARY,
            description,
            f"In the canonical camera frame (viewer at the front edge): the gap between {facing} "
            f"(bounding boxes) is between 0 and CLOSE_GAP = {CLOSE_GAP} (x length/3), and their "
            f"y extents overlap by at least Y_OVERLAP = {Y_OVERLAP} of the smaller y extent. "
            f"{side}_of(A, B) holds exactly when {'right' if side == 'left' else 'left'}_of(B, A) "
            "does; mirroring for a person at the back is the planner's job. Grounding prefers "
            f"(does not require) a gap within SNUG_GAP = {SNUG_GAP}, as people leave one.",
            {"CLOSE_GAP": CLOSE_GAP, "Y_OVERLAP": Y_OVERLAP, "SNUG_GAP": SNUG_GAP},
            kind="functional", selective=True,
            argument_names=AB,
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        return adjacent_violation(sizes, poses, table, axis=0,
                                  first=0 if self.side == "left" else 1)

    def preference(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        return adjacent_excess(sizes, poses, table, axis=0,
                               first=0 if self.side == "left" else 1)

    def propose(self, rng, sizes, frame):
        return adjacent_proposal(rng, sizes, frame, axis=0,
                                 sign=-1.0 if self.side == "left" else 1.0)


class OnTopOf(GeneratedRelation):
    overlapping = ((0, 1),)
    stacks = (0, 1)
    # Judged with an overhang tolerance (people's stacks are not exact), aimed at full
    # containment with a small inset: the paper's rule, and what survives a robot's error.
    aim = STACK_TOL + 0.01

    def __init__(self, description: str):
        self.info = info(
            "on_top_of",
            BINARY,
            description,
            "A's rotated box lies inside B's rotated box (every corner of A inside B, up to an "
            f"overhang of STACK_TOL = {STACK_TOL}) and B's area is at least A's. Along an axis "
            "of B where A is longer than B, when A does not fit B as both lie unturned (a long "
            "thing on a short holder), A rests across B's middle: its centre within STACK_TOL "
            "of B's along that axis.",
            {"STACK_TOL": STACK_TOL},
            kind="functional", selective=True,
            argument_names=AB,
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        pts = geometry.corners(sizes[:, 0], poses[:, 0])  # (B, 4, 2)
        rel = pts - poses[:, 1, None, :2]
        c, s = np.cos(poses[:, 1, 2]), np.sin(poses[:, 1, 2])
        local_x = rel[..., 0] * c[:, None] + rel[..., 1] * s[:, None]
        local_y = -rel[..., 0] * s[:, None] + rel[..., 1] * c[:, None]
        half = 0.5 * sizes[:, 1]
        # A thing that does not fit its holder as both lie unturned (a knife on a plate, a
        # magazine deeper than the tray) cannot lie inside it without a turn grounding does
        # not make: along the holder's axis where it is longer it rests across the middle,
        # overhanging both rims alike, its centre held to within STACK_TOL of the holder's.
        # A thing that fits unturned (a knife on a napkin) must lie inside.
        a, b = sizes[:, 0], sizes[:, 1]
        fits = np.all(a <= b + 2 * STACK_TOL, axis=1)
        across = np.where(fits, 0.0, 1.0)
        slack_x = across * relu(0.5 * (local_x.max(1) - local_x.min(1)) - half[:, 0])
        slack_y = across * relu(0.5 * (local_y.max(1) - local_y.min(1)) - half[:, 1])
        outside = np.maximum(
            relu(np.abs(local_x) - (half[:, 0] + slack_x)[:, None] - STACK_TOL),
            relu(np.abs(local_y) - (half[:, 1] + slack_y)[:, None] - STACK_TOL))
        area = sizes[..., 0] * sizes[..., 1]
        # The area test is about sizes, not poses: no threshold to tighten.
        return outside.max(1) + np.maximum(area[:, 0] - area[:, 1], 0.0)

    def propose(self, rng, sizes, frame):
        m = len(sizes)
        sizes = sizes.copy()
        # The top object must fit inside the bottom one: shrink it where it does not.
        fit = np.minimum(1.0, np.min(0.92 * sizes[:, 1] / sizes[:, 0], axis=1))
        sizes[:, 0] *= fit[:, None]
        pb = _anywhere(rng, sizes[:, 1], frame)
        room = 0.5 * (sizes[:, 1] - sizes[:, 0])
        # Stacked things sit mostly centred (a bowl on a plate, keys on a tray); keeping the
        # examples off the rim also keeps the learned density inside the containment test.
        local = rng.uniform(-0.6, 0.6, size=(m, 2)) * room
        c, s = np.cos(pb[:, 2]), np.sin(pb[:, 2])
        x = pb[:, 0] + c * local[:, 0] - s * local[:, 1]
        y = pb[:, 1] + s * local[:, 0] + c * local[:, 1]
        pa = np.stack([x, y, pb[:, 2]], -1)
        return sizes, np.stack([pa, pb], 1)


class Centered(GeneratedRelation):
    overlapping = ((0, 1),)

    def __init__(self, description: str):
        self.info = info(
            "centered",
            BINARY,
            description,
            f"The centroids of A and B are at most CENTER_TOL = {CENTER_TOL} apart (x scaled by "
            "length/3, y by depth/2). (The paper's table says only 'centroid y'; centred means "
            "both coordinates.) Centred objects overlap, so one usually sits on the other.",
            {"CENTER_TOL": CENTER_TOL},
            symmetric=True,
            selective=True,
            argument_names=AB,
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        d = scaled_distance(poses[:, 0, 0] - poses[:, 1, 0], poses[:, 0, 1] - poses[:, 1, 1], f)
        return relu(d - CENTER_TOL)

    def propose(self, rng, sizes, frame):
        m = len(sizes)
        pb = _anywhere(rng, sizes[:, 1], frame)
        r = 0.95 * CENTER_TOL * np.sqrt(rng.uniform(size=m))
        phi = rng.uniform(0, 2 * np.pi, size=m)
        x = pb[:, 0] + r * np.cos(phi) * frame.sx
        y = pb[:, 1] + r * np.sin(phi) * frame.sy
        theta = np.where(rng.uniform(size=m) < 0.7, pb[:, 2], sample_thetas(rng, (m,)))
        pa = np.stack([x, y, theta], -1)
        return sizes, np.stack([pa, pb], 1)


class TableSymmetry(GeneratedRelation):
    """vertical_symmetry_on_table (mirror in x = length/2) / horizontal_ (in y = depth/2)."""

    def __init__(self, axis: str, description: str):
        self.axis = axis
        name = f"{axis}_symmetry_on_table"
        line = "vertical centreline x = length/2" if axis == "vertical" else (
            "horizontal centreline y = depth/2")
        self.info = info(
            name,
            BINARY,
            description,
            f"A's centroid mirrored in the table's {line} lands within SYMMETRY_TOL = "
            f"{SYMMETRY_TOL} of B's centroid along each axis (x scaled by length/3, y by "
            "depth/2).",
            {"SYMMETRY_TOL": SYMMETRY_TOL},
            symmetric=True,
            kind="aesthetic",
            argument_names=AB,
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        xa, ya, xb, yb = poses[:, 0, 0], poses[:, 0, 1], poses[:, 1, 0], poses[:, 1, 1]
        if self.axis == "vertical":
            dx, dy = f.length - xa - xb, ya - yb
        else:
            dx, dy = xa - xb, f.depth - ya - yb
        return relu(np.abs(dx) - SYMMETRY_TOL * f.sx) + relu(np.abs(dy) - SYMMETRY_TOL * f.sy)

    def propose(self, rng, sizes, frame):
        m = len(sizes)
        sizes = sizes.copy()
        same = rng.uniform(size=m) < 0.7  # mirrored pairs are usually two of the same thing
        sizes[same, 1] = sizes[same, 0]
        pa = _anywhere(rng, sizes[:, 0], frame)
        jx = _jitter(rng, m, SYMMETRY_TOL * frame.sx)
        jy = _jitter(rng, m, SYMMETRY_TOL * frame.sy)
        if self.axis == "vertical":
            pb = np.stack([frame.length - pa[:, 0] + jx, pa[:, 1] + jy, -pa[:, 2]], -1)
        else:
            pb = np.stack([pa[:, 0] + jx, frame.depth - pa[:, 1] + jy, -pa[:, 2]], -1)
        return sizes, np.stack([pa, pb], 1)


def relations() -> list[GeneratedRelation]:
    return [
        Aligned("horizontal", "Obj_A and Obj_B are aligned horizontally at their bases."),
        Aligned("vertical", "Obj_A and Obj_B are aligned vertically at their centroids."),
        Beside("left", "Obj_A is immediately to the left side of Obj_B viewed from the "
               "canonical camera frame."),
        Beside("right", "Obj_A is immediately to the right side of Obj_B viewed from the "
               "canonical camera frame."),
        OnTopOf("Obj_A is placed on top of Obj_B."),
        Centered("Center of Obj_A coincides with center of Obj_B."),
        TableSymmetry("vertical", "Obj_A and Obj_B are placed on a table mirroring each other "
                      "across the vertical axis."),
        TableSymmetry("horizontal", "Obj_A and Obj_B are placed on a table mirroring each other "
                      "across the horizontal axis."),
    ]
