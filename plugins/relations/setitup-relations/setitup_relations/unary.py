"""Unary relations: where one object sits on the table."""

from __future__ import annotations

import numpy as np

from setitup.plugin import (
    Arity,
    Frame,
    GeneratedRelation,
    Table,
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
    CENTER_TOL,
    NEAR_EDGE,
)

UNARY = Arity.fixed(1)


def _place(rng: np.random.Generator, sizes: np.ndarray, frame: Frame,
           x_range=None, y_range=None) -> tuple[np.ndarray, np.ndarray]:
    """Pose one object per example with its centroid drawn in the given ranges.

    ``x_range(hx)``/``y_range(hy)`` map half extents to (low, high) centroid bounds; the
    default is anywhere on the table.
    """
    m = len(sizes)
    theta = sample_thetas(rng, (m, 1))
    half = geometry.half_extents(sizes, theta)
    hx, hy = half[..., 0], half[..., 1]
    xl, xh = x_range(hx) if x_range else (hx, frame.length - hx)
    yl, yh = y_range(hy) if y_range else (hy, frame.depth - hy)
    x = uniform_between(rng, np.maximum(xl, hx), np.minimum(xh, frame.length - hx))
    y = uniform_between(rng, np.maximum(yl, hy), np.minimum(yh, frame.depth - hy))
    return sizes, np.stack([x, y, theta], -1)


class NearEdge(GeneratedRelation):
    """near_front_edge / near_back_edge / near_left_edge / near_right_edge."""

    def __init__(self, edge: str, description: str):
        self.edge = edge
        self.info = info(
            f"near_{edge}_edge",
            UNARY,
            description,
            f"The distance from the object's (rotated) bounding box to the table's {edge} edge "
            f"is at most NEAR_EDGE = {NEAR_EDGE} (scaled by length/3 for left/right, by depth/2 "
            "for front/back). A box overhanging the edge counts as near it; staying on the table "
            "is the physical factors' job.",
            {"NEAR_EDGE": NEAR_EDGE},
            kind="functional",
            argument_names=["obj"],
        )

    def _distance(self, b: dict[str, np.ndarray], f: Frame) -> tuple[np.ndarray, float]:
        return {
            "front": (b["ymin"], f.sy),
            "back": (f.depth - b["ymax"], f.sy),
            "left": (b["xmin"], f.sx),
            "right": (f.length - b["xmax"], f.sx),
        }[self.edge]

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        dist, scale = self._distance(boxes(sizes, poses), f)
        return relu(dist[:, 0] - NEAR_EDGE * scale)

    def propose(self, rng, sizes, frame):
        t_x, t_y = NEAR_EDGE * frame.sx, NEAR_EDGE * frame.sy
        if self.edge == "front":
            return _place(rng, sizes, frame, y_range=lambda hy: (hy, hy + t_y))
        if self.edge == "back":
            return _place(rng, sizes, frame,
                          y_range=lambda hy: (frame.depth - hy - t_y, frame.depth - hy))
        if self.edge == "left":
            return _place(rng, sizes, frame, x_range=lambda hx: (hx, hx + t_x))
        return _place(rng, sizes, frame,
                      x_range=lambda hx: (frame.length - hx - t_x, frame.length - hx))


class Half(GeneratedRelation):
    """front_half / back_half / left_half / right_half: the whole box in that half."""

    def __init__(self, half: str, description: str):
        self.half = half
        line = "horizontal centreline y = depth/2" if half in ("front", "back") else (
            "vertical centreline x = length/2")
        side = {"front": "top (largest y)", "back": "bottom (smallest y)",
                "left": "right side (largest x)", "right": "left side (smallest x)"}[half]
        toward = {"front": "below", "back": "above", "left": "left of",
                  "right": "right of"}[half]
        self.info = info(
            f"{half}_half",
            UNARY,
            description,
            f"The {side} of the object's (rotated) bounding box lies on or {toward} the table's "
            f"{line}: the whole box is in the {half} half.",
            argument_names=["obj"],
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        b = boxes(sizes, poses)
        mid_x, mid_y = table.length / 2, table.depth / 2
        v = {
            "front": b["ymax"] - mid_y,
            "back": mid_y - b["ymin"],
            "left": b["xmax"] - mid_x,
            "right": mid_x - b["xmin"],
        }[self.half]
        return relu(v[:, 0])

    def propose(self, rng, sizes, frame):
        mid_x, mid_y = frame.length / 2, frame.depth / 2
        ranges = {
            "front": {"y_range": lambda hy: (hy, mid_y - hy)},
            "back": {"y_range": lambda hy: (mid_y + hy, frame.depth - hy)},
            "left": {"x_range": lambda hx: (hx, mid_x - hx)},
            "right": {"x_range": lambda hx: (mid_x + hx, frame.length - hx)},
        }[self.half]
        return _place(rng, sizes, frame, **ranges)


class CentralBand(GeneratedRelation):
    """central_column / central_row: the centroid in the middle half of the length / depth."""

    def __init__(self, axis: str, description: str):
        self.axis = axis
        name = "central_column" if axis == "x" else "central_row"
        extent = "length (x)" if axis == "x" else "depth (y)"
        self.info = info(
            name,
            UNARY,
            description,
            f"The centroid's {axis} lies in the middle half of the table's {extent}: "
            f"between 1/4 and 3/4 of it.",
            argument_names=["obj"],
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        full = table.length if self.axis == "x" else table.depth
        c = poses[:, 0, 0] if self.axis == "x" else poses[:, 0, 1]
        return relu(full / 4 - c) + relu(c - 3 * full / 4)

    def propose(self, rng, sizes, frame):
        if self.axis == "x":
            band = lambda hx: (np.full_like(hx, frame.length / 4),  # noqa: E731
                               np.full_like(hx, 3 * frame.length / 4))
            return _place(rng, sizes, frame, x_range=band)
        band = lambda hy: (np.full_like(hy, frame.depth / 4),  # noqa: E731
                           np.full_like(hy, 3 * frame.depth / 4))
        return _place(rng, sizes, frame, y_range=band)


class CenteredTable(GeneratedRelation):
    def __init__(self, description: str):
        self.info = info(
            "centered_table",
            UNARY,
            description,
            f"The distance from the object's centroid to the table's centre is at most "
            f"CENTER_TOL = {CENTER_TOL} (x scaled by length/3, y by depth/2).",
            {"CENTER_TOL": CENTER_TOL},
            argument_names=["obj"],
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        d = scaled_distance(poses[:, 0, 0] - f.length / 2, poses[:, 0, 1] - f.depth / 2, f)
        return relu(d - CENTER_TOL)

    def propose(self, rng, sizes, frame):
        m = len(sizes)
        r = 0.98 * CENTER_TOL * np.sqrt(rng.uniform(size=(m, 1)))
        phi = rng.uniform(0, 2 * np.pi, size=(m, 1))
        x = frame.length / 2 + r * np.cos(phi) * frame.sx
        y = frame.depth / 2 + r * np.sin(phi) * frame.sy
        return sizes, np.stack([x, y, sample_thetas(rng, (m, 1))], -1)


def relations() -> list[GeneratedRelation]:
    return [
        NearEdge("front", "Obj_A is positioned near the table's front edge, which appears at the "
                 "bottom in the top-down camera view and closest to the camera in the front view."),
        NearEdge("back", "Obj_A is near the back edge of the table (i.e. the edge opposite the "
                 "front edge)."),
        NearEdge("left", "Obj_A is near the left edge of the table, which is on the left in both "
                 "top-down and front views."),
        NearEdge("right", "Obj_A is near the right edge of the table, which is on the right in "
                 "both top-down and front views."),
        Half("front", "Obj_A entirely resides within the front half of the table, occupying the "
             "front portion as divided horizontally along the table's center axis."),
        Half("back", "Obj_A entirely resides within the back half of the table, occupying the "
             "back portion as divided horizontally along the table's center axis."),
        Half("left", "Obj_A entirely resides within the left half of the table, occupying the "
             "left portion as divided vertically along the table's center axis."),
        Half("right", "Obj_A entirely resides within the right half of the table, occupying the "
             "right portion as divided vertically along the table's center axis."),
        CentralBand("x", "The centroid of Obj_A is positioned within the central column of the "
                    "table, which runs vertically through the table's midpoint, spanning half the "
                    "table's length."),
        CentralBand("y", "The centroid of Obj_A is positioned within the central row of the "
                    "table, which runs horizontally through the table's midpoint, spanning half "
                    "the table's depth."),
        CenteredTable("The centroid of Obj_A coincides with the center of the table."),
    ]
