"""The ``sorted`` and ``sorted_descending`` relations (the SetItUp paper's example of learning a
new relation): objects in a horizontal line, sorted by width, narrowest or widest first.

Made with ``setitup add-relation sorted --arity variable`` and edited from its example row rule.
The exact rule, in the SetItUp authors' 3 x 2 table units (x thresholds scale with length / 3,
y thresholds with depth / 2), for objects ordered by centroid x:

- widths increase with x (``sorted``) or decrease (``sorted_descending``): each object's
  x-extent (the width of its bounding box) is at least (at most) the previous one's (equal
  widths tie, so exact duplicates may stand in any order);
- lined up: the centroids' y span at most ALIGN_TOL = 0.1;
- close: between neighbours' facing sides the gap is 0 to CLOSE_GAP = 0.2 (no overlap).

Every condition but the line's y span is about neighbours, so the denoiser models runs of three
consecutive objects (``window = 3``: the library's ternary MLP) and grounding composes one
factor per run: one model serves any count. The line's span is the one global condition; the
composed sampler keeps it by letting the objects of a row of 6 or more settle without noise over
more levels (``SamplerSettings.chain_quiet``: late noise tilts a long row, no run can tell).
Trained on the paper's regime (1000 rows of 3-5 objects) the chain alone sorts every row of 10
trials up to N = 9 (the paper's: 10, 10, 10, 10, 9, 9 for N = 3..8); the variable-arity
transformer it replaced, with learned slot embeddings, stopped at 5, the count it was trained
on, and a set transformer without them learned the order but not the gaps.
``python -m benchmarks.sorting`` measures the candidates side by side (docs/results/sorting.txt).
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
    """``sorted`` (narrowest on the left) or, with ``descending``, ``sorted_descending``."""

    #: The denoiser learns runs of 3 neighbours (see the module docstring).
    window = 3
    #: Training recipe (TrainSettings fields the caller leaves unset): the gaps need more
    #: steps than the MLP default (1.7x, as they did at the earlier default of 3500).
    training: ClassVar[dict] = {"steps": 12000}

    def __init__(self, descending: bool = False):
        self.descending = descending
        first, then, name = (("widest", "at most as wide", "sorted_descending") if descending
                             else ("narrowest", "at least as wide", "sorted"))
        self.info = info(
            name,
            Arity.variable(3, MAX_OBJECTS),
            f"Obj_1 ... Obj_n stand side by side in a horizontal line, sorted by width: the "
            f"{first} on the left, each next one {then}, close together"
            + (" (largest first; `sorted` is the ascending order)." if descending else
               " (smallest first; `sorted_descending` is the reverse order)."),
            f"Ordered by centroid x: each object's x-extent (bounding-box width) is "
            f"{'at most' if descending else 'at least'} the previous one's; the centroids' y "
            f"span at most ALIGN_TOL = {ALIGN_TOL} (y depth/2); neighbours' facing sides are 0 "
            f"to CLOSE_GAP = {CLOSE_GAP} apart (x length/3), so they do not overlap. Arguments "
            f"are listed left to right ({first} first).",
            {"ALIGN_TOL": ALIGN_TOL, "CLOSE_GAP": CLOSE_GAP},
            argument_names=["obj_1", "...", "obj_n"],
        )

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
        step = width[:, 1:] - width[:, :-1]
        ordering = relu(step if self.descending else -step)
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
        if self.descending:
            sizes = sizes[:, ::-1].copy()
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
