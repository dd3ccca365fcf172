"""The ``sorted`` relation (the SetItUp paper's example of learning a new relation): objects in
a horizontal line, sorted by width.

Made with ``setitup add-relation sorted --arity variable`` and edited from its example row rule.
The exact rule, in the SetItUp authors' 3 x 2 table units (x thresholds scale with length / 3,
y thresholds with depth / 2), for objects ordered by centroid x:

- widths increase with x: each object's x-extent (the width of its bounding box) is at least
  the previous one's (equal widths tie, so exact duplicates may stand in any order);
- lined up: the centroids' y span at most ALIGN_TOL = 0.1;
- close: between neighbours' facing sides the gap is 0 to CLOSE_GAP = 0.2 (no overlap).

The denoiser is the library's default variable-arity transformer (arguments listed narrowest
first, so slot i is the i-th from the left), trained for 6000 steps rather than the default
1500: the gaps need the precision (``training`` below). The shipped weights are trained on the
generator's own spread of 3 to 16 objects. A model trained on 3-5 objects only does not carry to
6 or more (its slot embeddings past 5 are untrained), and a set model without slot embeddings
learned the order but not the gaps; ``python -m benchmarks.sorting`` measures all of it
(docs/results/sorting.txt).
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from setitup.plugin import (
    Arity,
    Frame,
    GeneratedRelation,
    as_batch,
    boxes,
    info,
    relu,
)

ALIGN_TOL = 0.1  # largest spread of the centroids' y (the library's alignment threshold)
CLOSE_GAP = 0.2  # largest gap between neighbours' facing sides (the library's left_of gap)
MIN_STEP = 0.02  # generated rows: neighbouring widths differ by at least this much
MAX_OBJECTS = 32


def row_order(b: dict[str, np.ndarray], mask: np.ndarray) -> np.ndarray:
    """Indices of each scene's objects left to right, padding last."""
    return np.argsort(np.where(mask, b["cx"], np.inf), axis=1, kind="stable")


class Sorted(GeneratedRelation):
    info = info(
        "sorted",
        Arity.variable(3, MAX_OBJECTS),
        "Obj_1 ... Obj_n stand side by side in a horizontal line, sorted by width: the "
        "narrowest on the left, each next one at least as wide, close together.",
        f"Ordered by centroid x: each object's x-extent (bounding-box width) is at least the "
        f"previous one's; the centroids' y span at most ALIGN_TOL = {ALIGN_TOL} (y depth/2); "
        f"neighbours' facing sides are 0 to CLOSE_GAP = {CLOSE_GAP} apart (x length/3), so "
        "they do not overlap. Arguments are listed left to right (narrowest first).",
        {"ALIGN_TOL": ALIGN_TOL, "CLOSE_GAP": CLOSE_GAP},
        argument_names=["obj_1", "...", "obj_n"],
    )

    #: Training recipe (TrainSettings fields the caller leaves unset). Measured on 1000 samples
    #: of 3-5 objects: 9, 9 and 4 of 10 denoiser samples held for N = 3, 4, 5 after 1500 steps;
    #: 10, 10 and 10 after 6000.
    training: ClassVar[dict] = {"steps": 6000}

    def violation(self, sizes, poses, table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        mask = np.ones(sizes.shape[:2], bool) if mask is None else np.asarray(mask, bool)
        f = Frame.of(table)
        b = boxes(sizes, poses)
        order = row_order(b, mask)
        xmin = np.take_along_axis(b["xmin"], order, 1)
        xmax = np.take_along_axis(b["xmax"], order, 1)
        width = xmax - xmin
        pair = np.take_along_axis(mask, order, 1)[:, 1:]  # both neighbours real
        gap = xmin[:, 1:] - xmax[:, :-1]
        spacing = relu(-gap) + relu(gap - CLOSE_GAP * f.sx)
        ordering = relu(width[:, :-1] - width[:, 1:])
        v = np.where(pair, spacing + ordering, 0.0).sum(1)
        low = np.where(mask, b["cy"], np.inf).min(1)
        high = np.where(mask, b["cy"], -np.inf).max(1)
        return v + relu(high - low - ALIGN_TOL * f.sy)

    def propose(self, rng, sizes, frame: Frame):
        """``sizes (m, k, 2)`` -> ``(sizes, poses (m, k, 3))``: widths spread apart by at least
        MIN_STEP, sorted, laid left to right with gaps inside CLOSE_GAP, centroids on one line
        within ALIGN_TOL."""
        m, k = sizes.shape[:2]
        sizes = sizes.copy()
        order = np.argsort(sizes[..., 0], axis=1, kind="stable")
        sizes = np.take_along_axis(sizes, order[..., None], 1)
        # Distinct widths: a sorted row of look-alikes teaches the denoiser nothing.
        steps = np.maximum(np.diff(sizes[..., 0], axis=1), MIN_STEP * frame.sx)
        sizes[:, 1:, 0] = sizes[:, :1, 0] + np.cumsum(steps, 1)
        # Gaps well inside [0, CLOSE_GAP]: samples a little off still hold.
        gaps = rng.uniform(0.25, 0.75, (m, k - 1)) * CLOSE_GAP * frame.sx
        width = sizes[..., 0].sum(1) + gaps.sum(1)
        shrink = np.minimum(1.0, 0.95 * frame.length / width)  # long rows: smaller objects
        sizes, gaps = sizes * shrink[:, None, None], gaps * shrink[:, None]
        width = sizes[..., 0].sum(1) + gaps.sum(1)
        start = rng.uniform(size=m) * (frame.length - width)
        left = start[:, None] + np.concatenate(
            [np.zeros((m, 1)), np.cumsum(sizes[:, :-1, 0] + gaps, 1)], 1)
        x = left + sizes[..., 0] / 2
        reach = sizes[..., 1].max(1) / 2
        centre = reach + rng.uniform(size=m) * (frame.depth - 2 * reach)
        y = centre[:, None] + rng.uniform(-0.45, 0.45, (m, k)) * ALIGN_TOL * frame.sy
        return sizes, np.stack([x, y, np.zeros((m, k))], -1)

    def candidate_sets(self, sizes: np.ndarray, poses: np.ndarray, table) -> list[tuple]:
        """Maximal sorted runs: from each object, extend right by the nearest neighbour that
        keeps the whole run sorted, lined up and close."""
        n = len(sizes)
        found: list[tuple[int, ...]] = []
        cx = poses[:, 0]
        for start in range(n):
            run = [start]
            while True:
                right = [j for j in np.argsort(cx) if cx[j] > cx[run[-1]] and j not in run]
                grown = None
                for j in right[:3]:
                    trial = [*run, int(j)]
                    if self.classify(sizes[trial][None], poses[trial][None], table)[0]:
                        grown = trial
                        break
                if grown is None:
                    break
                run = grown
            if len(run) >= 3:
                found.append(tuple(run))
        return found
