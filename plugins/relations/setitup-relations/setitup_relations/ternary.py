"""Ternary relations: two objects mirrored about a line through an axis object."""

from __future__ import annotations

import numpy as np

from setitup.plugin import (
    Arity,
    Frame,
    GeneratedRelation,
    Table,
    as_batch,
    geometry,
    info,
    relu,
    sample_thetas,
    uniform_between,
)

from .base import ALIGN_TOL, SYMMETRY_TOL


class LineSymmetry(GeneratedRelation):
    """vertical_line_symmetry(axis, A, B): A and B mirrored in the vertical line x = axis.x,
    all three in one row; horizontal_line_symmetry(axis, A, B): mirrored in the horizontal line
    y = axis.y, all three in one column.

    The row (column) is the SetItUp authors' reading: their classifier calls three objects
    symmetric only when their centroids share y (x) within the alignment threshold and the
    middle one is equidistant from the other two; mirroring the pair alone would let a plate
    sit well below its fork and knife."""

    def __init__(self, axis: str, description: str):
        self.axis = axis
        coord = "x = axis.x" if axis == "vertical" else "y = axis.y"
        line = f"{axis} line through the axis object's centroid ({coord})"
        self.info = info(
            f"{axis}_line_symmetry",
            Arity.fixed(3),
            description,
            f"A's centroid mirrored in the {line} lands within SYMMETRY_TOL = {SYMMETRY_TOL} of "
            "B's centroid along each axis, and the axis object is in line with the pair: its "
            f"centroid {'y' if axis == 'vertical' else 'x'} is within ALIGN_TOL = {ALIGN_TOL} "
            f"of both A's and B's (x scaled by length/3, y by depth/2).",
            {"SYMMETRY_TOL": SYMMETRY_TOL, "ALIGN_TOL": ALIGN_TOL},
            symmetric=True,
            kind="aesthetic",
            argument_names=["axis_obj", "obj_a", "obj_b"],
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        ax, ay = poses[:, 0, 0], poses[:, 0, 1]
        xa, ya, xb, yb = poses[:, 1, 0], poses[:, 1, 1], poses[:, 2, 0], poses[:, 2, 1]
        if self.axis == "vertical":
            dx, dy = 2 * ax - xa - xb, ya - yb
            off = np.abs(ay - ya), np.abs(ay - yb)
            line = ALIGN_TOL * f.sy
        else:
            dx, dy = xa - xb, 2 * ay - ya - yb
            off = np.abs(ax - xa), np.abs(ax - xb)
            line = ALIGN_TOL * f.sx
        mirror = relu(np.abs(dx) - SYMMETRY_TOL * f.sx) + relu(np.abs(dy) - SYMMETRY_TOL * f.sy)
        return mirror + relu(off[0] - line) + relu(off[1] - line)

    def propose(self, rng, sizes, frame):
        m = len(sizes)
        sizes = sizes.copy()
        same = rng.uniform(size=m) < 0.7
        sizes[same, 2] = sizes[same, 1]
        theta = sample_thetas(rng, (m, 3))
        theta[:, 2] = -theta[:, 1]
        half = geometry.half_extents(sizes, theta)  # (m, 3, 2)
        ax = uniform_between(rng, half[:, 0, 0], frame.length - half[:, 0, 0])
        ay = uniform_between(rng, half[:, 0, 1], frame.depth - half[:, 0, 1])
        # The pair flanks the axis object in one row (column): A's and B's other coordinate
        # each within half the alignment threshold of the axis object's, so within it of each
        # other too; the mirror error is drawn within the symmetry threshold.
        def along(scale):
            return rng.uniform(-0.45, 0.45, size=(m, 2)) * ALIGN_TOL * scale

        jitter = rng.uniform(-0.9, 0.9, size=m)
        if self.axis == "vertical":
            xa = uniform_between(rng, half[:, 1, 0], frame.length - half[:, 1, 0])
            off = along(frame.sy)
            ya, yb = ay + off[:, 0], ay + off[:, 1]
            xb = 2 * ax - xa + jitter * SYMMETRY_TOL * frame.sx
        else:
            ya = uniform_between(rng, half[:, 1, 1], frame.depth - half[:, 1, 1])
            off = along(frame.sx)
            xa, xb = ax + off[:, 0], ax + off[:, 1]
            yb = 2 * ay - ya + jitter * SYMMETRY_TOL * frame.sy
        poses = np.stack(
            [np.stack([ax, ay], -1), np.stack([xa, ya], -1), np.stack([xb, yb], -1)], 1
        )
        return sizes, np.concatenate([poses, theta[..., None]], -1)


def relations() -> list[GeneratedRelation]:
    return [
        LineSymmetry("vertical", "Obj_A and Obj_B are symmetrical to each other with respect to "
                     "a vertical axis of the Axis_obj, meaning they are mirror images along that "
                     "axis."),
        LineSymmetry("horizontal", "Obj_A and Obj_B are symmetrical to each other with respect "
                     "to the horizontal axis of the Axis_obj, meaning they are mirror images "
                     "along that axis."),
    ]
