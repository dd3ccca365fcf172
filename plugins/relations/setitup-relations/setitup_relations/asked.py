"""Relations for what people ask that the paper's library cannot say: an object between two
others, away from one, not on one, in front of or behind one, areas of the table kept clear,
the table's centrelines.

Relation extraction does not report these (``extracted = False``): in a tidy layout most pairs
are "away from" each other, most objects "not on" most others and many "between" two, so they
would drown the paper's relations in the examples the planners read. The planners ask for them
when a request does.

Negation: a denoiser for "not R" cannot be trained from R's generator (its complement is most
of the table, whatever R is), so the library offers no general ``not``. The one negation people
ask for, an object not resting on another, is a trained relation of its own
(``not_on_top_of``: their footprints apart), and a planner that reads "not on" also leaves
``on_top_of`` out.
"""

from __future__ import annotations

import numpy as np

from setitup.plugin import (
    Arity,
    Frame,
    GeneratedRelation,
    RelationParameter,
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

from .base import ALIGN_TOL, CLOSE_GAP, SNUG_GAP, Y_OVERLAP
from .binary import _anywhere, adjacent_excess, adjacent_proposal, adjacent_violation
from .unary import _place

BETWEEN_TOL = 0.1  # between: largest distance of A's centroid from the segment B-C, across it
AWAY = 0.6  # away_from: least centroid distance (reference units: x / (length/3), y / (depth/2))
CLEARANCE = 0.15  # clear_of_edges: least gap between the bounding box and every edge
MIDDLE = 1 / 3  # clear_of_centre: the middle region is the central third of length and depth
CENTRELINE_TOL = ALIGN_TOL / 2  # on_*_centreline: largest centroid offset from the axis
#: Broad relations (most of the table satisfies them) train on examples this far inside their
#: rule (``GeneratedRelation.generation_margin``): the denoiser's leak lands in the margin.
#: ``not_on_top_of`` leaks onto the other object, farthest for big pairs: trained 0.4 inside
#: its rule it met it in 91.4% of single-relation samples (benchmarks.asked), 0.55 in 96.5%,
#: 0.7 in 99.6% on the same shapes (99.2% in benchmarks.asked). The rule is unchanged.
BROAD_MARGIN = {"away_from": 0.6, "not_on_top_of": 0.7, "clear_of_centre": 0.15}


class Extra(GeneratedRelation):
    """The relations of this module: never reported by extraction (see the module docstring)."""

    extracted = False


def _overlap(b: dict[str, np.ndarray], i: int, xlo, xhi, ylo, yhi) -> np.ndarray:
    """How far object ``i``'s bounding box reaches into the rectangle (0 when apart): the
    smaller of the two overlaps, the least move that separates them."""
    ox = np.minimum(b["xmax"][:, i], xhi) - np.maximum(b["xmin"][:, i], xlo)
    oy = np.minimum(b["ymax"][:, i], yhi) - np.maximum(b["ymin"][:, i], ylo)
    return relu(np.minimum(ox, oy))


class Between(Extra):
    """between(A, B, C): A on the segment from B to C."""

    margins = True
    info = info(
        "between",
        Arity.fixed(3),
        "Obj_A stands between Obj_B and Obj_C, on the line from one to the other.",
        f"In reference units (x / (length/3), y / (depth/2)): A's centroid projects onto the "
        f"segment between B's and C's centroids (not beyond either end), and lies within "
        f"BETWEEN_TOL = {BETWEEN_TOL} of that segment's line.",
        {"BETWEEN_TOL": BETWEEN_TOL},
        symmetric=False,
        argument_names=["obj_a", "obj_b", "obj_c"],
    )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        p = poses[..., :2] / np.array([f.sx, f.sy])
        d = p[:, 2] - p[:, 1]
        r = p[:, 0] - p[:, 1]
        length = np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)
        along = (r * d).sum(1) / length  # distance from B towards C
        across = np.abs(r[:, 0] * d[:, 1] - r[:, 1] * d[:, 0]) / length
        return relu(-along) + relu(along - length) + relu(across - BETWEEN_TOL)

    def propose(self, rng, sizes, frame):
        m = len(sizes)
        b = _anywhere(rng, sizes[:, 1], frame)
        c = _anywhere(rng, sizes[:, 2], frame)
        t = rng.uniform(0.15, 0.85, m)
        scale = np.array([frame.sx, frame.sy])
        d = (c[:, :2] - b[:, :2]) / scale
        normal = np.stack([-d[:, 1], d[:, 0]], -1) / np.maximum(
            np.hypot(d[:, 0], d[:, 1]), 1e-9)[:, None]
        off = rng.uniform(-0.8, 0.8, m)[:, None] * BETWEEN_TOL * normal
        a_xy = b[:, :2] + (t[:, None] * d + off) * scale
        a = np.concatenate([a_xy, sample_thetas(rng, (m, 1))], -1)
        return sizes, np.stack([a, b, c], 1)


class AwayFrom(Extra):
    """away_from(A, B): the two centroids at least AWAY apart."""

    margins = True
    generation_margin = BROAD_MARGIN["away_from"]
    info = info(
        "away_from",
        Arity.fixed(2),
        "Obj_A is placed away from Obj_B, not near it.",
        f"The centroids are at least AWAY = {AWAY} apart in reference units (x / (length/3), "
        "y / (depth/2)), so the distance scales with the table.",
        {"AWAY": AWAY},
        symmetric=True,
        argument_names=["obj_a", "obj_b"],
        parameter=RelationParameter(bound="at_least", maximum=3.0, description=(
            "the least gap between the two footprints, in metres")),
    )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        d = scaled_distance(poses[:, 0, 0] - poses[:, 1, 0], poses[:, 0, 1] - poses[:, 1, 1], f)
        return relu(AWAY - d)

    def propose(self, rng, sizes, frame):
        # Both objects anywhere; the rule (with ``generation_margin``) keeps the pairs far
        # enough apart. A proposal built at the threshold (B on a ring just past AWAY around
        # A) trained to 54 % single-relation success, anywhere-then-filtered with no margin to
        # 69 % (72 % at 4x the steps): the learned density leaks into the excluded disc.
        return sizes, np.stack([_anywhere(rng, sizes[:, 0], frame),
                                _anywhere(rng, sizes[:, 1], frame)], 1)


class InFront(Extra):
    """in_front_of(A, B): A immediately in front of B (nearer the front edge, where the viewer
    sits); behind(A, B): A immediately behind B. The paper's ``left_of`` turned a quarter: the
    library could say "beside" but not "a glass behind the knife", so a glass "behind" the row
    could end up at the table's edge in front of it."""

    margins = True

    def __init__(self, side: str, description: str):
        self.side = side
        facing = ("A's back side and B's front side" if side == "front"
                  else "A's front side and B's back side")
        self.info = info(
            "in_front_of" if side == "front" else "behind",
            Arity.fixed(2),
            description,
            f"In the canonical camera frame (viewer at the front edge, y = 0): the gap between "
            f"{facing} (bounding boxes) is between 0 and CLOSE_GAP = {CLOSE_GAP} (y depth/2), and "
            f"their x extents overlap by at least X_OVERLAP = {Y_OVERLAP} of the smaller x extent. "
            f"{'in_front_of' if side == 'front' else 'behind'}(A, B) holds exactly when "
            f"{'behind' if side == 'front' else 'in_front_of'}(B, A) does; mirroring for a person "
            "at the back is the planner's job. Grounding prefers (does not require) a gap within "
            f"SNUG_GAP = {SNUG_GAP}, as people leave one.",
            {"CLOSE_GAP": CLOSE_GAP, "X_OVERLAP": Y_OVERLAP, "SNUG_GAP": SNUG_GAP},
            kind="functional", selective=True,
            argument_names=["obj_a", "obj_b"],
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        return adjacent_violation(sizes, poses, table, axis=1,
                                  first=0 if self.side == "front" else 1)

    def preference(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        return adjacent_excess(sizes, poses, table, axis=1,
                               first=0 if self.side == "front" else 1)

    def propose(self, rng, sizes, frame):
        return adjacent_proposal(rng, sizes, frame, axis=1,
                                 sign=-1.0 if self.side == "front" else 1.0)


class NotOnTopOf(Extra):
    """not_on_top_of(A, B): A does not rest on B (their footprints apart)."""

    margins = True
    generation_margin = BROAD_MARGIN["not_on_top_of"]
    info = info(
        "not_on_top_of",
        Arity.fixed(2),
        "Obj_A is not placed on top of Obj_B: it stands on the table beside it.",
        "The bounding boxes do not overlap: the smaller of their x and y overlaps is at most 0. "
        "(The negation of on_top_of that people ask for; no general 'not' relation exists.)",
        argument_names=["obj_a", "obj_b"],
    )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        b = boxes(sizes, poses)
        return _overlap(b, 0, b["xmin"][:, 1], b["xmax"][:, 1], b["ymin"][:, 1], b["ymax"][:, 1])

    def propose(self, rng, sizes, frame):
        # Any two objects on the table; ``generate`` drops the overlapping ones.
        return sizes, np.stack([_anywhere(rng, sizes[:, 0], frame),
                                _anywhere(rng, sizes[:, 1], frame)], 1)


class ClearOfEdges(Extra):
    """clear_of_edges(A): the whole box at least CLEARANCE from every edge."""

    margins = True
    info = info(
        "clear_of_edges",
        Arity.fixed(1),
        "Obj is kept clear of the table's edges: a band along every edge stays empty of it.",
        f"The gap between the object's (rotated) bounding box and each edge is at least "
        f"CLEARANCE = {CLEARANCE} (length/3 for left and right, depth/2 for front and back).",
        {"CLEARANCE": CLEARANCE},
        argument_names=["obj"],
        # 'nothing near the edges' means no edge, whatever band near_*_edge allows
        contrary=[f"near_{edge}_edge" for edge in ("front", "back", "left", "right")],
    )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        b = boxes(sizes, poses)
        cx, cy = CLEARANCE * f.sx, CLEARANCE * f.sy
        return (relu(cx - b["xmin"][:, 0]) + relu(b["xmax"][:, 0] - (f.length - cx))
                + relu(cy - b["ymin"][:, 0]) + relu(b["ymax"][:, 0] - (f.depth - cy)))

    def propose(self, rng, sizes, frame):
        cx, cy = CLEARANCE * frame.sx, CLEARANCE * frame.sy
        return _place(rng, sizes, frame, x_range=lambda hx: (cx + hx, frame.length - cx - hx),
                      y_range=lambda hy: (cy + hy, frame.depth - cy - hy))


class ClearOfCentre(Extra):
    """clear_of_centre(A): the box outside the table's middle region."""

    margins = True
    generation_margin = BROAD_MARGIN["clear_of_centre"]
    info = info(
        "clear_of_centre",
        Arity.fixed(1),
        "Obj is kept out of the middle of the table: the central region stays empty of it.",
        "The object's (rotated) bounding box does not overlap the middle region, the central "
        "third of the length by the central third of the depth.",
        argument_names=["obj"],
    )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        b = boxes(sizes, poses)
        L, D = table.length, table.depth
        return _overlap(b, 0, L * MIDDLE, L * (1 - MIDDLE), D * MIDDLE, D * (1 - MIDDLE))

    def propose(self, rng, sizes, frame):
        m = len(sizes)
        theta = sample_thetas(rng, (m, 1))
        half = geometry.half_extents(sizes, theta)
        hx, hy = half[..., 0], half[..., 1]
        L, D = frame.length, frame.depth
        x = uniform_between(rng, hx, L - hx)
        y = uniform_between(rng, hy, D - hy)
        # Push each proposal out of the middle along one axis: a band at the front or back
        # (any x), or at the left or right end (any y).
        side = rng.integers(0, 4, (m, 1))
        front = uniform_between(rng, hy, D * MIDDLE - hy)
        back = uniform_between(rng, D * (1 - MIDDLE) + hy, D - hy)
        left = uniform_between(rng, hx, L * MIDDLE - hx)
        right = uniform_between(rng, L * (1 - MIDDLE) + hx, L - hx)
        y = np.where(side == 0, front, np.where(side == 1, back, y))
        x = np.where(side == 2, left, np.where(side == 3, right, x))
        return sizes, np.stack([x, y, theta], -1)


class OnCentreline(Extra):
    """on_vertical_centreline(A) (x on the table's middle) / on_horizontal_centreline(A)."""

    margins = True

    def __init__(self, axis: str, description: str):
        self.axis = axis
        coord, line, scale = (("x", "x = length/2", "length/3") if axis == "vertical"
                              else ("y", "y = depth/2", "depth/2"))
        self.info = info(
            f"on_{axis}_centreline",
            Arity.fixed(1),
            description,
            f"The centroid's {coord} is within CENTRELINE_TOL = {CENTRELINE_TOL} ({scale}) of "
            f"the table's {axis} centreline {line}.",
            {"CENTRELINE_TOL": CENTRELINE_TOL},
            argument_names=["obj"],
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        if self.axis == "vertical":
            return relu(np.abs(poses[:, 0, 0] - f.length / 2) - CENTRELINE_TOL * f.sx)
        return relu(np.abs(poses[:, 0, 1] - f.depth / 2) - CENTRELINE_TOL * f.sy)

    def propose(self, rng, sizes, frame):
        m = len(sizes)
        poses = _anywhere(rng, sizes[:, 0], frame)
        jitter = rng.uniform(-0.8, 0.8, m) * CENTRELINE_TOL
        if self.axis == "vertical":
            poses[:, 0] = frame.length / 2 + jitter * frame.sx
        else:
            poses[:, 1] = frame.depth / 2 + jitter * frame.sy
        return sizes, poses[:, None]


def relations() -> list[GeneratedRelation]:
    return [
        Between(),
        AwayFrom(),
        NotOnTopOf(),
        InFront("front", "Obj_A is immediately in front of Obj_B (nearer the front edge) viewed "
                         "from the canonical camera frame."),
        InFront("behind", "Obj_A is immediately behind Obj_B (farther from the front edge) "
                          "viewed from the canonical camera frame."),
        ClearOfEdges(),
        ClearOfCentre(),
        OnCentreline("vertical", "Obj is centred on the table's vertical centreline, midway "
                                 "between the left and right ends."),
        OnCentreline("horizontal", "Obj is centred on the table's horizontal centreline, "
                                   "midway between the front and back edges."),
    ]
