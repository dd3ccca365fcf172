"""The SetItUp authors' relation classifier, as we read it: a second opinion on setitup's own.

Written from the paper's rule table and from reading the authors' public code
(eeching/diffusion-ccsp, ``envs/data_utils.py``, ``compute_tidy_atomic_constraints``); it is
our own code and shares nothing with the relation plugins, so it can judge them. Where the two
disagree on the authors' reference layouts, ``explain`` says which difference of rule causes it.

Their rules, in setitup's names (their frame is centred on the table, y to the back):

- Boxes are axis-aligned: an object turned within 0.2 rad of a quarter turn has its extents
  swapped, any other angle keeps its unturned extents.
- ``central_column`` |x| < 0.75; ``central_row`` |y| < 0.5; ``left_half`` right side < 0 (and
  the other halves alike); ``centered_table`` centroid within 0.1 of the centre.
- ``near_*_edge``: the box side within 0.3 of that edge, either way. Their code tests the
  edges in the order back, front, left, right and keeps only the first that holds (an
  ``elif`` chain), so an object in a corner is near one edge only.
- ``on_top_of(a, b)``: a's box wholly inside b's, no tolerance.
- ``horizontally_aligned``: bottoms within 0.1 and ``|rot_a - rot_b| % (pi/2)`` < 0.1;
  ``vertically_aligned``: centroid x within 0.1 (no angle test).
- ``left_of(a, b)``: 0 < b.left - a.right < 0.3 and the y extents overlap by more than 0.6 of
  the smaller one (``right_of`` mirrored).
- ``centered``: centroids within 0.1.
- ``vertical_symmetry_on_table``: |x_a + x_b| < 0.1 and |y_a - y_b| < 0.1 (horizontal alike).
- ``vertical_line_symmetry(axis, a, b)``: the three centroids' y pairwise within 0.1, the
  axis the middle one in x, its distances to the two within 0.1 of each other (horizontal
  alike with the axes swapped).
- Lines are not in that function; from the paper's table: pairwise bottoms (centroid x for a
  vertical line) within 0.1, angles within 0.1 and equal spacing, read as centroid pitches
  within 0.1 of each other (the same test their three-object symmetry makes). Grids are not
  judged (``judge`` answers None).

Thresholds are the authors' on their 3 x 2 table and scale like setitup's (x by length/3, y by
depth/2) on other tables.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from itertools import combinations, pairwise, permutations

from setitup.models import GroundRelation, Scene

QUARTER = math.pi / 2


@dataclass(frozen=True)
class Rules:
    """The thresholds and choices of a reading; ``AUTHORS`` is theirs. ``explain`` swaps single
    fields for setitup's values to find which one a disagreement comes from."""

    align: float = 0.1
    center_column: float = 0.75
    center_row: float = 0.5
    near_edge: float = 0.3
    one_edge: bool = True  # the elif chain: an object is near one edge at most
    centered: float = 0.1
    close_gap: float = 0.3
    touching_counts: bool = False  # left_of: is a gap of exactly 0 "immediately left"?
    y_overlap: float = 0.6
    stack_tol: float = 0.0
    symmetry: float = 0.1
    axis_in_line: bool = True  # line symmetry: the axis object in line with the pair
    angle_test: bool = False  # setitup tests orientations in alignments; the authors' code
    #                           tests them only for bottoms (as a modulo of a quarter turn)
    strict: bool = True  # the authors compare with <, setitup's violations allow equality


AUTHORS = Rules()

#: The fields where setitup's rules differ from the authors' and setitup's value of each.
SETITUP = {
    "near_edge": ("setitup NEAR_EDGE = 0.2, the authors 0.3", 0.2),
    "one_edge": ("setitup: every edge in reach; the authors' elif chain: the first of back, "
                 "front, left, right only", False),
    "centered": ("setitup CENTER_TOL = 0.15, the authors 0.1", 0.15),
    "close_gap": ("setitup CLOSE_GAP = 0.2, the authors 0.3", 0.2),
    "touching_counts": ("setitup counts touching sides (gap 0) as beside; the authors' "
                        "0 < gap excludes them", True),
    "stack_tol": ("setitup STACK_TOL = 0.02 overhang; the authors none", 0.02),
    "angle_test": ("setitup also compares orientations (ANGLE_TOL)", True),
    "strict": ("exactly on the threshold: setitup's rules include it (<=), the authors' "
               "exclude it (<)", False),
}


@dataclass(frozen=True)
class Box:
    cx: float
    cy: float
    w: float
    h: float
    rot: float

    @property
    def left(self) -> float:
        return self.cx - self.w / 2

    @property
    def right(self) -> float:
        return self.cx + self.w / 2

    @property
    def bottom(self) -> float:
        return self.cy - self.h / 2

    @property
    def top(self) -> float:
        return self.cy + self.h / 2


def boxes(scene: Scene) -> list[Box]:
    """The objects as the authors' code sees them: centred frame, extents swapped only near a
    quarter turn."""
    t = scene.table
    out = []
    for o in scene.objects:
        x, y, theta = o.pose.as_tuple()
        rot = math.atan2(math.sin(theta), math.cos(theta))
        w, h = o.size
        if abs(abs(rot) - QUARTER) < 0.2:
            w, h = h, w
        out.append(Box(x - t.length / 2, y - t.depth / 2, w, h, rot))
    return out


@dataclass(frozen=True)
class _Frame:
    half_x: float
    half_y: float
    sx: float
    sy: float


def _frame(scene: Scene) -> _Frame:
    t = scene.table
    return _Frame(t.length / 2, t.depth / 2, t.length / 3, t.depth / 2)


def _lt(u: float, v: float, r: Rules) -> bool:
    """``u < v`` as the reading compares (with equality, to float noise, unless strict)."""
    return u < v if r.strict else u <= v + 1e-9


def _edges(b: Box, f: _Frame, r: Rules) -> list[str]:
    near = []
    for edge, d, s in (("back", b.top - f.half_y, f.sy), ("front", b.bottom + f.half_y, f.sy),
                       ("left", b.left + f.half_x, f.sx), ("right", b.right - f.half_x, f.sx)):
        if _lt(abs(d), r.near_edge * s, r):
            near.append(edge)
            if r.one_edge:
                break
    return near


def _y_overlap(a: Box, b: Box, r: Rules) -> bool:
    overlap = min(a.top, b.top) - max(a.bottom, b.bottom)
    return _lt(r.y_overlap * min(a.h, b.h), overlap, r)


def _gap_ok(gap: float, f: _Frame, r: Rules) -> bool:
    low = gap >= -1e-9 if r.touching_counts else gap > 0
    return low and _lt(gap, r.close_gap * f.sx, r)


def _angles_close(a: Box, b: Box, r: Rules) -> bool:
    d = abs(math.atan2(math.sin(a.rot - b.rot), math.cos(a.rot - b.rot)))
    return d < r.align


def _inside(a: Box, b: Box, r: Rules) -> bool:
    t = r.stack_tol
    return (b.left - t <= a.left and a.right <= b.right + t
            and b.bottom - t <= a.bottom and a.top <= b.top + t)


def _line_symmetry(axis: str, m: Box, a: Box, b: Box, f: _Frame, r: Rules) -> bool:
    if axis == "vertical":
        along, across, s_al, s_ac = (m.cx, a.cx, b.cx), (m.cy, a.cy, b.cy), f.sx, f.sy
    else:
        along, across, s_al, s_ac = (m.cy, a.cy, b.cy), (m.cx, a.cx, b.cx), f.sy, f.sx
    if r.axis_in_line:
        if any(not _lt(abs(u - v), r.align * s_ac, r) for u, v in combinations(across, 2)):
            return False
        if not (min(along[1:]) <= along[0] <= max(along[1:])):
            return False
    elif not _lt(abs(across[1] - across[2]), r.symmetry * s_ac, r):
        return False
    return _lt(abs(abs(along[0] - along[1]) - abs(along[2] - along[0])), r.symmetry * s_al, r)


def _line(direction: str, bs: list[Box], f: _Frame, r: Rules) -> bool:
    if direction == "horizontal":
        key, level, s_level, s_pitch = (lambda b: b.cx), (lambda b: b.bottom), f.sy, f.sx
    else:
        key, level, s_level, s_pitch = (lambda b: b.cy), (lambda b: b.cx), f.sx, f.sy
    if any(not _lt(abs(level(u) - level(v)), r.align * s_level, r)
           for u, v in combinations(bs, 2)):
        return False
    if any(not _angles_close(u, v, r) for u, v in combinations(bs, 2)):
        return False
    pos = sorted(key(b) for b in bs)
    pitches = [v - u for u, v in pairwise(pos)]
    return _lt(max(pitches) - min(pitches), r.symmetry * s_pitch, r)


def holds(relation: str, bs: list[Box], f: _Frame, r: Rules = AUTHORS) -> bool | None:
    """Does ``relation`` hold on these boxes by the reading ``r``? None: no rule for it."""
    if relation in ("central_column", "central_row", "left_half", "right_half", "front_half",
                    "back_half", "centered_table") or relation.startswith("near_"):
        (b,) = bs
        return {
            "central_column": lambda: _lt(abs(b.cx), r.center_column * f.sx, r),
            "central_row": lambda: _lt(abs(b.cy), r.center_row * f.sy, r),
            "left_half": lambda: _lt(b.right, 0, r),
            "right_half": lambda: _lt(0, b.left, r),
            "front_half": lambda: _lt(b.top, 0, r),
            "back_half": lambda: _lt(0, b.bottom, r),
            "centered_table": lambda: _lt(math.hypot(b.cx / f.sx, b.cy / f.sy), r.centered, r),
            "near_back_edge": lambda: "back" in _edges(b, f, r),
            "near_front_edge": lambda: "front" in _edges(b, f, r),
            "near_left_edge": lambda: "left" in _edges(b, f, r),
            "near_right_edge": lambda: "right" in _edges(b, f, r),
        }[relation]()
    if relation in ("aligned_in_horizontal_line", "aligned_in_vertical_line"):
        return _line(relation.split("_")[2], bs, f, r)
    if relation == "regular_grid" or relation not in EXTRACTED:
        return None
    if relation.endswith("_line_symmetry"):
        return _line_symmetry(relation.split("_")[0], *bs, f, r)
    a, b = bs
    if relation == "on_top_of":
        return _inside(a, b, r)
    if relation == "horizontally_aligned":
        angle = (_angles_close(a, b, r) if r.angle_test
                 else abs(a.rot - b.rot) % QUARTER < r.align)
        return _lt(abs(a.bottom - b.bottom), r.align * f.sy, r) and angle
    if relation == "vertically_aligned":
        return (_lt(abs(a.cx - b.cx), r.align * f.sx, r)
                and (not r.angle_test or _angles_close(a, b, r)))
    if relation == "left_of":
        return _gap_ok(b.left - a.right, f, r) and _y_overlap(a, b, r)
    if relation == "right_of":
        return _gap_ok(a.left - b.right, f, r) and _y_overlap(a, b, r)
    if relation == "centered":
        return _lt(math.hypot((a.cx - b.cx) / f.sx, (a.cy - b.cy) / f.sy), r.centered, r)
    if relation == "vertical_symmetry_on_table":
        return (_lt(abs(a.cx + b.cx), r.symmetry * f.sx, r)
                and _lt(abs(a.cy - b.cy), r.symmetry * f.sy, r))
    if relation == "horizontal_symmetry_on_table":
        return (_lt(abs(a.cy + b.cy), r.symmetry * f.sy, r)
                and _lt(abs(a.cx - b.cx), r.symmetry * f.sx, r))
    return None


#: Relations the reading extracts from a scene (every tuple checked), with their arity.
EXTRACTED = {
    **{n: 1 for n in ("near_front_edge", "near_back_edge", "near_left_edge", "near_right_edge",
                      "front_half", "back_half", "left_half", "right_half", "central_column",
                      "central_row", "centered_table")},
    **{n: 2 for n in ("horizontally_aligned", "vertically_aligned", "left_of", "right_of",
                      "on_top_of", "centered", "vertical_symmetry_on_table",
                      "horizontal_symmetry_on_table")},
    "vertical_line_symmetry": 3,
    "horizontal_line_symmetry": 3,
}
SYMMETRIC = {"horizontally_aligned", "vertically_aligned", "centered",
             "vertical_symmetry_on_table", "horizontal_symmetry_on_table"}


def _key(relation: str, objects: tuple[str, ...]) -> tuple[str, tuple[str, ...]]:
    """One key per ground relation up to the relation's own symmetry."""
    if relation in SYMMETRIC:
        return relation, tuple(sorted(objects))
    if relation.endswith("_line_symmetry"):
        return relation, (objects[0], *sorted(objects[1:]))
    return relation, tuple(objects)


def extract(scene: Scene, rules: Rules = AUTHORS) -> set[tuple[str, tuple[str, ...]]]:
    """Every ground relation of ``EXTRACTED`` that holds in ``scene`` by the reading."""
    bs, f, names = boxes(scene), _frame(scene), scene.names
    found = set()
    for relation, k in EXTRACTED.items():
        for idx in permutations(range(len(bs)), k):
            if holds(relation, [bs[i] for i in idx], f, rules):
                found.add(_key(relation, tuple(names[i] for i in idx)))
    return found


def judge(scene: Scene, relations: list[GroundRelation], rules: Rules = AUTHORS
          ) -> list[bool | None]:
    """For each ground relation: does the reading accept it in ``scene`` (None: no rule)?"""
    bs, f, index = boxes(scene), _frame(scene), scene.index()
    return [holds(g.relation, [bs[index[o]] for o in g.objects], f, rules) for g in relations]


def explain(scene: Scene, relation: str, objects: tuple[str, ...]) -> str | None:
    """Why setitup and the reading disagree on this ground relation: the first single rule
    difference (``SETITUP``) whose setitup value makes the reading agree with setitup, or
    None where no single one does."""
    g = [GroundRelation(relation=relation, objects=list(objects))]
    authors = judge(scene, g)[0]
    for field, (why, value) in SETITUP.items():
        if judge(scene, g, replace(AUTHORS, **{field: value}))[0] != authors:
            return why
    return None


def not_square(scene: Scene, tolerance: float = 0.01) -> list[str]:
    """Objects not square: off a multiple of a quarter turn by more than ``tolerance`` rad,
    or, where the footprint is round or square (sides within 2%), off 0 (a plate turned a
    quarter looks the same, but a tidy layout writes 0)."""
    off = []
    for o in scene.objects:
        theta = o.pose.theta
        w, h = o.size
        step = 2 * math.pi if abs(w - h) <= 0.02 * max(w, h) else QUARTER
        if abs(theta - round(theta / step) * step) > tolerance:
            off.append(o.name)
    return off
