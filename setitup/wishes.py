"""Every wish checked on the final layout by its own meaning.

A reader turns "the perfumes together on the left" into relations for the sampler; if it
compiled the wish wrongly (kept one half of it, read a corner as one side), every relation
may hold while the wish does not, and nothing would say so. So each wish also carries a
``WishPredicate``: what the person asked, in geometric terms of its own (this object in that
region *as the speaker sees it*, this order left to right, these objects near each other),
independent of the relations it became. After grounding, ``check_wishes`` evaluates each one
on the poses; a wish not held makes the layout best-effort.

The thresholds are plain fractions of the table (``NEAR``: an eighth of its shorter side),
the same for every family, stated here so a reader of the report knows what "near" meant.
"""

from __future__ import annotations

from collections.abc import Callable
from itertools import combinations, pairwise
from typing import TYPE_CHECKING, Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from setitup import geometry
from setitup.robot import SCALE

if TYPE_CHECKING:
    from setitup.models import Scene

__all__ = ["EDGES", "NEAR", "PersonPlace", "WishPredicate", "WishResult", "check_wishes",
           "judge", "predicates", "table_edge"]

#: "Near" and "next to": a gap of at most this fraction of the table's shorter side.
NEAR = 0.125
#: A relation's violation at or below this holds (``setitup.relation.SATISFIED_EPS``, not
#: imported: the relation interface depends on the models, which depend on this module).
SATISFIED = 1e-9
#: Within a person's reach: at most this fraction of the table's longer side from the seat.
REACH = 0.3
#: Moved 'a bit' from where the family puts it: at least this fraction of the table's shorter
#: side (5 cm on the paper's desk) that way.
MOVED = 0.075


class PersonPlace(BaseModel):
    """Where a person sits: the point of their edge and the direction they face."""

    model_config = ConfigDict(extra="forbid")

    label: str
    point: tuple[float, float]
    forward: tuple[float, float]
    handedness: str = "right"

    @property
    def right(self) -> np.ndarray:
        return np.array([self.forward[1], -self.forward[0]])

    def local(self, xy: np.ndarray) -> np.ndarray:
        """(lateral, forward) of ``xy`` from this person; lateral > 0 is their right."""
        d = np.asarray(xy, float) - np.asarray(self.point)
        return np.array([d @ self.right, d @ np.asarray(self.forward)])


class WishPredicate(BaseModel):
    """One wish as asked: ``kind`` on ``objects`` (relative to ``targets`` or ``people``),
    seen by ``frame`` (the speaker, or the person whose left and right the words use)."""

    model_config = ConfigDict(extra="forbid")

    text: str = Field(description="the words of the request it comes from")
    kind: str
    objects: list[str] = Field(default_factory=list)
    targets: list[str] = Field(default_factory=list)
    people: list[PersonPlace] = Field(default_factory=list, description="the places of "
                                      "the people it names ('in front of me', 'between us')")
    frame: PersonPlace | None = Field(default=None, description="whose left, right, front "
                                      "and back the words mean")
    negated: bool = Field(default=False, description="held when the kind's own predicate "
                          "does not hold (a negation the library has no relation for)")
    detail: dict[str, Any] = Field(default_factory=dict)


class WishResult(BaseModel):
    """A wish and whether the layout holds it, with the measure that decided."""

    text: str
    kind: str
    held: bool
    measure: str


Check = Callable[[WishPredicate, "_Layout"], tuple[bool, str]]


class _Layout:
    """The poses and sizes of a grounded scene, with the table's measures."""

    def __init__(self, scene: Scene, library: dict | None = None,
                 poses: np.ndarray | None = None):
        """``poses (N, 3)``: the scene's objects at these poses instead of their own."""
        self.library = library  # name -> Relation, for the relations asked by name
        self.table = scene.table
        self.W, self.D = float(scene.table.length), float(scene.table.depth)
        self.near = NEAR * min(self.W, self.D)
        if poses is None:
            self.objects = {o.name: o for o in scene.objects if o.pose is not None}
            self._poses = {o.name: np.array(o.pose.as_tuple(), float)
                           for o in self.objects.values()}
        else:
            self.objects = {o.name: o for o in scene.objects}
            self._poses = {o.name: np.asarray(p, float)
                           for o, p in zip(scene.objects, poses, strict=True)}

    def xy(self, name: str) -> np.ndarray:
        return self._poses[name][:2].copy()

    def pose(self, name: str) -> np.ndarray:
        return self._poses[name].copy()

    def size(self, name: str) -> np.ndarray:
        return np.array(self.objects[name].size[:2], float)

    def gap(self, a: str, b: str) -> float:
        """The distance between two footprints (0 when they touch or overlap)."""
        depth, _ = geometry.separation(self.size(a), self.pose(a), self.size(b), self.pose(b))
        return max(0.0, -float(depth))

    def inside(self, a: str, b: str) -> bool:
        """Is ``a``'s centre on ``b``'s footprint?"""
        rel = self.xy(a) - self.xy(b)
        theta = self.pose(b)[2]
        c, s = np.cos(theta), np.sin(theta)
        local = np.array([rel @ np.array([c, s]), rel @ np.array([-s, c])])
        return bool(np.all(np.abs(local) <= self.size(b) / 2 + 1e-9))

    def edge_gaps(self, name: str) -> np.ndarray:
        """Footprint distances to the [left, right, front, back] edges."""
        return geometry.edge_distances(self.size(name), self.pose(name), self.W, self.D)

    def seen(self, name: str, frame: PersonPlace | None) -> np.ndarray:
        """(lateral, depth) of an object's centre from the table's centre as ``frame`` sees
        it: lateral > 0 is their right, depth > 0 away from them."""
        centre = np.array([self.W / 2, self.D / 2])
        if frame is None:
            return self.xy(name) - centre
        d = self.xy(name) - centre
        return np.array([d @ frame.right, d @ np.asarray(frame.forward)])

    def axes(self, frame: PersonPlace | None) -> tuple[np.ndarray, np.ndarray]:
        """``frame``'s right and forward as table vectors (none: the table's own)."""
        if frame is None:
            return np.array([1.0, 0.0]), np.array([0.0, 1.0])
        return frame.right, np.asarray(frame.forward, float)

    def gap_toward(self, name: str, direction: np.ndarray) -> float:
        """How far an object's footprint stops short of the table edge that ``direction``
        (a unit vector along a table axis) points to."""
        pts = geometry.corners(self.size(name), self.pose(name)) - [self.W / 2, self.D / 2]
        half = abs(direction[0]) * self.W / 2 + abs(direction[1]) * self.D / 2
        return float(half - np.max(pts @ direction))

    def overlap_along(self, a: str, b: str, direction: np.ndarray) -> float:
        """How far two footprints' extents along ``direction`` overlap (< 0: the gap)."""
        pa = geometry.corners(self.size(a), self.pose(a)) @ direction
        pb = geometry.corners(self.size(b), self.pose(b)) @ direction
        return float(min(pa.max(), pb.max()) - max(pa.min(), pb.min()))

    def reach_of(self, frame: PersonPlace | None) -> tuple[float, float]:
        """Half the table's extent across and along ``frame``'s view."""
        if frame is not None and abs(frame.forward[0]) > 0.5:
            return self.D / 2, self.W / 2
        return self.W / 2, self.D / 2


def _fmt(v: float) -> str:
    return f"{v:.2f}"


def _all(objs: list[str], test: Callable[[str], tuple[bool, str]]) -> tuple[bool, str]:
    got = [(o, *test(o)) for o in objs]
    return all(ok for _o, ok, _m in got), "; ".join(f"{o} {m}" for o, _ok, m in got)


# -- regions, as the speaker sees the table ---------------------------------------------------

_SIDE = {"left": (0, -1), "right": (0, 1), "front": (1, -1), "near": (1, -1),
         "back": (1, 1), "far": (1, 1), "rear": (1, 1), "top": (1, 1), "bottom": (1, -1)}


def _half(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    side = w.detail.get("half") or "left"
    axis, sign = _SIDE[side]
    extent = s.reach_of(w.frame)[axis]
    # 'the far right': the outer third; 'well back', 'way over on the left': the outer sixth
    beyond = (2 * extent / 3 if w.detail.get("degree") else extent / 3) if w.detail.get(
        "far") else 0.0

    toward = sign * s.axes(w.frame)[axis]

    def one(o: str) -> tuple[bool, str]:
        v = sign * s.seen(o, w.frame)[axis]
        if w.detail.get("wholly"):  # 'none of it past the middle': its whole footprint
            over = extent - s.gap_toward(o, -toward)  # how far it reaches over the line
            return over <= WHOLLY, f"{_fmt(over)} over the middle toward the other side"
        ok = v > beyond or (beyond > 0 and s.gap_toward(o, toward) <= s.near)
        if w.detail.get("centred"):  # 'front and centre': in the middle third across, too
            across = s.seen(o, w.frame)[1 - axis]
            ok = ok and abs(across) <= s.reach_of(w.frame)[1 - axis] / 3
        return ok, f"{'lateral' if axis == 0 else 'depth'} {_fmt(v)} toward {side}"

    return _all(w.objects, one)


def _corner(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """In the corner: the centre in the outer quarter of the width and of the depth as the
    speaker sees them (half the way from the middle to each edge), or, for a thing too big
    for that, as far in as it goes (within ``NEAR`` of that edge: a wide monitor pushed into
    the back left corner)."""
    fb, lr = w.detail.get("fb"), w.detail.get("lr")
    across, along = s.reach_of(w.frame)
    right, forward = s.axes(w.frame)

    def into(o: str, side: str | None, axis_value: float, least: float) -> bool:
        if side is None:
            return abs(axis_value) >= least
        axis, sign = _SIDE[side]
        v = sign * (right, forward)[axis]
        reach = (across, along)[axis]
        too_big = reach - s.gap_toward(o, v) - sign * axis_value > reach - least - TOO_BIG
        # (its half extent that way: a centre that far out would put it over the edge)
        return sign * axis_value >= least or (too_big and s.gap_toward(o, v) <= s.near)

    def one(o: str) -> tuple[bool, str]:
        lat, dep = s.seen(o, w.frame)
        ok = into(o, lr, lat, across / 2) and into(o, fb, dep, along / 2)
        if w.detail.get("flush"):  # 'pushed fully into the corner, touching both edges'
            gaps = [s.gap_toward(o, _SIDE[side][1] * (right, forward)[_SIDE[side][0]])
                    for side in (lr, fb) if side is not None]
            ok = ok and all(g <= FLUSH for g in gaps)
        return ok, f"lateral {_fmt(lat)}, depth {_fmt(dep)}"

    if w.detail.get("whole") and len(w.objects) >= 2 and not w.detail.get("flush"):
        # a group sent to the corner whole ('the two piles still in the back left'): its
        # middle in the corner's outer quarter, each of it in that quarter of the table
        seen = np.array([s.seen(o, w.frame) for o in w.objects])
        lat, dep = seen.mean(axis=0)
        signs = [(0, _SIDE[side][1]) if side in ("left", "right") else (1, _SIDE[side][1])
                 for side in (lr, fb) if side is not None]
        reach = (across, along)
        ok = all(sign * (lat, dep)[axis] >= reach[axis] / 2 for axis, sign in signs) and all(
            sign * v[axis] > 0 for v in seen for axis, sign in signs)
        return ok, f"the group's middle lateral {_fmt(lat)}, depth {_fmt(dep)}"
    return _all(w.objects, one)


def _fraction(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'the back quarter', 'the left third', 'the middle third' of the table."""
    part = {"third": 3, "quarter": 4, "fifth": 5}[w.detail.get("part", "third")]
    side = w.detail.get("fside")
    if side is None:  # the middle part, across the speaker's view
        def middle(o: str) -> tuple[bool, str]:
            lat = s.seen(o, w.frame)[0]
            return abs(lat) <= s.reach_of(w.frame)[0] / part, f"lateral {_fmt(lat)}"
        return _all(w.objects, middle)
    axis, sign = _SIDE[side]
    extent = s.reach_of(w.frame)[axis]
    toward = sign * s.axes(w.frame)[axis]

    def one(o: str) -> tuple[bool, str]:  # or, too big for it, pushed to that edge
        v = sign * s.seen(o, w.frame)[axis]
        ok = v >= extent * (1 - 2 / part) or (part > 2 and s.gap_toward(o, toward) <= s.near)
        return ok, f"{_fmt(v)} toward {side} (the outer 1/{part} starts at " \
                   f"{_fmt(extent * (1 - 2 / part))})"

    return _all(w.objects, one)


def patch_box(detail: dict, length: float, depth: float, dx: float = 0.0, dy: float = 0.0
              ) -> tuple[float, float, float, float]:
    """The box a ``patch`` kept clear covers (table units): ``width`` by ``depth`` at its
    ``at`` (centre: the table's centre; front, back: the middle of that edge; left, right:
    the middle of that end), moved by ``dx``, ``dy``."""
    w, d = float(detail.get("width", 0.0)), float(detail.get("depth", 0.0))
    at = detail.get("at", "centre")
    if "_" in at:  # a corner: 'the front right corner, roughly a foot square'
        fb, lr = at.split("_")
        cx = (w / 2 if lr == "left" else length - w / 2) + dx
        cy = (d / 2 if fb == "front" else depth - d / 2) + dy
        return (cx - w / 2, cy - d / 2, cx + w / 2, cy + d / 2)
    if detail.get("whole") == "length":  # a strip along the front or back: the whole edge
        w = length
    elif detail.get("whole") == "depth":  # along an end: front to back
        d = depth
    cx = {"left": w / 2, "right": length - w / 2}.get(at, length / 2) + dx
    cy = {"front": d / 2, "back": depth - d / 2}.get(at, depth / 2) + dy
    return (cx - w / 2, cy - d / 2, cx + w / 2, cy + d / 2)


def patch_boxes(detail: dict, length: float, depth: float, steps: int = 9
                ) -> list[tuple[float, float, float, float]]:
    """The boxes a patch kept clear may take (``patch_box``): where it was said, moved up to
    a sixth of the table each way along its edge (or each way from the centre), in
    ``steps`` steps, those within the table."""
    at = detail.get("at", "centre")  # (a corner's box stays in its corner, and a part of
    # the table itself, a hole or a window, where it is)
    fixed = bool(detail.get("fixed"))
    whole = detail.get("whole")  # (a strip down the middle, front to back, stays in the middle)
    free_x = length / 6 if at in ("centre", "front", "back") and not fixed and \
        whole != "depth" else 0.0
    free_y = depth / 6 if at in ("centre", "left", "right") and not fixed and \
        whole != "length" else 0.0
    boxes = [patch_box(detail, length, depth, float(dx), float(dy))
             for dx in np.linspace(-free_x, free_x, steps)
             for dy in np.linspace(-free_y, free_y, steps)]
    inside = [b for b in boxes if b[0] >= -1e-9 and b[2] <= length + 1e-9 and b[1] >= -1e-9
              and b[3] <= depth + 1e-9]
    return list(dict.fromkeys(inside or boxes[len(boxes) // 2:len(boxes) // 2 + 1]))


def _patch(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'An empty bit in the middle, at least 50cm across and 30cm deep', 'a strip along the
    front edge about 60 cm long and 20 cm deep': one of the boxes that size where it was
    said (``patch_boxes``) that no footprint enters."""
    at, said = w.detail.get("at", "centre"), w.detail.get("said", "")
    boxes = [geometry.corners(s.size(o), s.pose(o)) for o in w.objects if o in s.objects]

    def empty(box) -> bool:
        x0, y0, x1, y1 = box
        return not any(pts[:, 0].max() > x0 and pts[:, 0].min() < x1 and pts[:, 1].max() > y0
                       and pts[:, 1].min() < y1 for pts in boxes)

    for box in patch_boxes(w.detail, s.W, s.D):
        if empty(box):
            return True, (f"{_fmt(box[2] - box[0])} x {_fmt(box[3] - box[1])} clear at the "
                          f"{at} ({said})")
    return False, f"no clear {_fmt(float(w.detail.get('width', 0)))} x " \
                  f"{_fmt(float(w.detail.get('depth', 0)))} at the {at} ({said})"


#: How far from each edge a thing pushed fully into a corner may stand (table units).
FLUSH = 0.05
#: How close to overhanging the edge a thing's centre on a corner's line would put it for
#: it to count as too big for the corner (table units; grounding aims this far past lines).
TOO_BIG = 0.02
#: How much two gaps said to be the same may differ ('halfway between', table units).
EVEN_GAPS = 0.04
#: How far a footprint said to be wholly on one side of the middle may reach over it.
WHOLLY = 0.02

#: How far short of a thing's end what is put at that end may keep its outer side (table
#: units, about 3 cm at the default scale).
END = 0.1

#: The least slack either way an offset said 'about' is judged with (table units, about
#: 3 cm at the default scale).
OFFSET = 0.1

#: How far off the middle of its way a centre said to be halfway may stand (table units,
#: about 3 cm at the default scale).
MIDWAY = 0.1

#: The footprint gap a thing said to be snug against another leaves at most (table units,
#: about 2.5 cm at the default scale).
SNUG = 0.08

#: How far apart the centres of things said to be level may stand front to back (table
#: units, about 1.5 cm at the default scale).
LEVEL = 0.05

#: How far a thing's side said even with another's may stand off that line (table units,
#: about 1.3 cm at the default scale).
EVEN = 0.04

#: How far a footprint may overhang a line kept clear (table units, under a centimetre).
LINE_OVERHANG = 0.02


def _off_line(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'keep everything off that join' (a line down the table's middle, front to back, or
    across it): no footprint reaches across the line by more than ``LINE_OVERHANG``."""
    axis = 0 if w.detail.get("axis", "depth") == "depth" else 1
    at = (s.W if axis == 0 else s.D) / 2

    def one(o: str) -> tuple[bool, str]:
        pts = geometry.corners(s.size(o), s.pose(o))[:, axis]
        across = min(float(pts.max()) - at, at - float(pts.min()))
        return across <= LINE_OVERHANG, f"{_fmt(max(across, 0.0))} across the line"

    return _all(w.objects, one)


def _clear_region(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'don't put anything there' (the left end, the back half, a corner): no footprint in
    that region (an end: its outer third; a corner: the outer half of its side); a patch of
    a size said (``_patch``)."""
    region = w.detail.get("region")
    if region == "patch":
        return _patch(w, s)
    if region == "line":
        return _off_line(w, s)
    side = w.detail.get("half") or w.detail.get("side") or w.detail.get("lr") or \
        w.detail.get("fside")
    side = {"far": "back", "near": "front", "rear": "back"}.get(side or "", side)
    if side not in _SIDE:
        return False, f"no side to keep clear in {region!r}"
    axis, sign = _SIDE[side]
    extent = s.reach_of(w.frame)[axis]
    start = {"half": 0.0, "end": extent / 3, "corner": extent / 2}.get(region, extent / 2)
    if region == "fraction":  # the outer third or quarter
        start = extent * {"third": 1 / 3, "fifth": 3 / 5}.get(w.detail.get("part", ""), 1 / 2)

    def one(o: str) -> tuple[bool, str]:
        pts = geometry.corners(s.size(o), s.pose(o)) - [s.W / 2, s.D / 2]
        if w.frame is not None:
            pts = pts @ np.stack([w.frame.right, np.asarray(w.frame.forward)], 1)
        reach = float(np.max(sign * pts[:, axis]))
        return reach <= start, f"reaches {_fmt(reach)} toward {side} (kept clear from " \
                               f"{_fmt(start)})"

    return _all(w.objects, one)


def _centre(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """At the centre: within the middle sixth each way; said with a side ('in the middle at
    the back', ``only``), the middle across (or front to back) as the speaker sees it."""
    o = w.objects[0]
    only = w.detail.get("only")
    if only:
        axis = 0 if only == "across" else 1
        d = abs(float(s.seen(o, w.frame)[axis]))
        return d <= s.reach_of(w.frame)[axis] / 3, f"{o} {_fmt(d)} off the middle {only}"
    d = np.abs(s.xy(o) - [s.W / 2, s.D / 2])
    return bool(d[0] <= s.W / 6 and d[1] <= s.D / 6), f"{o} off centre by {_fmt(d[0])}, " \
                                                       f"{_fmt(d[1])}"


def _centreline(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    def one(o: str) -> tuple[bool, str]:  # the long axis: a runner down the table
        d = abs(s.xy(o)[1] - s.D / 2) if s.W >= s.D else abs(s.xy(o)[0] - s.W / 2)
        return d <= s.D / 8 if s.W >= s.D else d <= s.W / 8, f"{_fmt(d)} off the long axis"

    return _all(w.objects, one)


def _end(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """At a short end (a quarter of the length from the middle): the one named, or with
    ``from`` the one opposite where the target stands."""
    side = w.detail.get("side")
    away = w.detail.get("from") and w.targets and w.targets[0] in s.objects

    def one(o: str) -> tuple[bool, str]:  # or, too big for that, pushed to its end's edge
        dx = s.xy(o)[0] - s.W / 2
        ok = abs(dx) >= s.W / 4 or s.gap_toward(o, np.array([np.sign(dx) or 1.0, 0.0])) <= s.near
        if away:
            other = s.xy(w.targets[0])[0] - s.W / 2
            return ok and dx * other < 0, (f"{_fmt(dx)} from the middle, {w.targets[0]} at "
                                           f"{_fmt(other)}")
        if side in ("left", "right") and ok:
            lat = s.seen(o, w.frame)[0]
            ok = lat * _SIDE[side][1] > 0
        return ok, f"{_fmt(abs(dx))} from the middle of the length"

    return _all(w.objects, one)


def _edge(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    edge = w.detail.get("table_edge", "front")
    index = {"left": 0, "right": 1, "front": 2, "back": 3}[edge]

    most = FLUSH if w.detail.get("flush") else s.near  # 'right back against the far edge'

    def one(o: str) -> tuple[bool, str]:
        gap = float(s.edge_gaps(o)[index])
        return gap <= most, f"{_fmt(gap)} from the {edge} edge"

    return _all(w.objects, one)


def even_direction(side: str, right, forward) -> tuple[int, int]:
    """The table axis (0: x, 1: y) and way (+1, -1) a side said as the speaker sees it
    points: right along their right, back along their forward, left and front against."""
    v = np.asarray(right if side in ("left", "right") else forward, float)
    axis = int(abs(v[1]) > abs(v[0]))
    return axis, int(np.sign(v[axis])) * (1 if side in ("right", "back") else -1)


def _even(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """A side at one line with the target's same side ('its far side level with the far
    edge of the plate'): the two footprints' outer extents that way within ``EVEN``."""
    target = w.targets[0] if w.targets else None
    if target not in s.objects:
        return False, "nothing to be even with"
    axis, sign = even_direction(w.detail.get("side", "front"), *s.axes(w.frame))
    v = np.zeros(2)
    v[axis] = sign

    def reach(o: str) -> float:
        return float(np.max(geometry.corners(s.size(o), s.pose(o)) @ v))

    def one(o: str) -> tuple[bool, str]:
        off = abs(reach(o) - reach(target))
        return off <= EVEN, f"{_fmt(off)} off {target}'s {w.detail.get('side')} side"

    return _all(w.objects, one)


def end_axis(side: str, extent, right, forward) -> tuple[int, int]:
    """The table axis an end of a thing lies along and which way (+1, -1; 0: either end):
    the speaker's left or right end across it, the near or far one front to back, else an
    end of its longer side (``extent``: its size along x and y)."""
    if side in ("left", "right"):
        axis = int(abs(right[1]) > abs(right[0]))
        return axis, int(np.sign(right[axis])) * (1 if side == "right" else -1)
    if side in ("near", "far"):
        axis = int(abs(forward[1]) >= abs(forward[0]))
        return axis, int(np.sign(forward[axis])) * (1 if side == "far" else -1)
    return (0 if extent[0] >= extent[1] else 1), 0


def _end_of(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """At an end of a thing ('keys at one end of the tray, the remote at the other'): along
    the thing's longer side, its outer side within ``END`` of that end, on the side said (the
    speaker's left or right; either end otherwise), and on it or beside it."""
    holder = w.targets[0] if w.targets else None
    if holder not in s.objects:
        return False, "nothing to be at the end of"
    half = geometry.half_extents(s.size(holder), s.pose(holder)[2])
    right = w.frame.right if w.frame is not None else np.array([1.0, 0.0])
    forward = np.asarray(w.frame.forward, float) if w.frame is not None else np.array([0., 1.])
    axis, side = end_axis(w.detail.get("side", ""), half, right, forward)

    def one(o: str) -> tuple[bool, str]:
        d = float(s.xy(o)[axis] - s.xy(holder)[axis])
        mine = geometry.half_extents(s.size(o), s.pose(o)[2])[axis]
        short = half[axis] - mine - abs(d)  # how far its outer side stops short of the end
        ok = short <= END and (side == 0 or d * side > 0) and s.gap(o, holder) <= s.near
        return ok, f"{_fmt(max(0.0, short))} short of {holder}'s end"

    return _all(w.objects, one)


def offset_anchor(objects: list[str], area) -> str:
    """The thing an offset is measured on: the one named, or of a group sent together (a
    whole place setting) the largest (``area``: name -> footprint area)."""
    return max(objects, key=lambda o: (area(o), o == objects[0]))


def offset_band(detail: dict) -> tuple[float, float]:
    """The offsets (table units) a measure said as about / at least / at most allows: about
    within a quarter of it (at least ``OFFSET``) either way, at least or at most that."""
    if "at_least" in detail:
        return float(detail["at_least"]), float("inf")
    if "at_most" in detail:
        return 0.0, float(detail["at_most"])
    said = float(detail.get("about") or 0)
    slack = max(OFFSET, said / 4)
    return max(0.0, said - slack), said + slack


def _offset(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'about 25 centimeters left of center': the centre (of a group, the largest thing's)
    that far to that side of the table's centre (or of the target's), as the speaker sees
    it, within ``offset_band``."""
    o = offset_anchor(list(w.objects), lambda n: float(np.prod(s.size(n))))
    axis, sign = {"left": (0, -1), "right": (0, 1), "front": (1, -1), "back": (1, 1)}[
        w.detail.get("side", "left")]
    ref = w.targets[0] if w.targets else None
    if ref is not None and ref not in s.objects:
        return False, f"no {ref} to measure from"
    d = sign * float(s.seen(o, w.frame)[axis] - (s.seen(ref, w.frame)[axis] if ref else 0.0))
    low, high = offset_band(w.detail)
    return low <= d <= high, f"{o} {_fmt(d)} {w.detail.get('side')} of " \
                             f"{ref or 'the centre'} (asked {_fmt(low)}..{_fmt(high)})"


def _midway(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """Halfway along a way ('halfway between front and back', 'halfway along the left
    edge'), or that fraction of it from an edge ('a third of the way back from the front'):
    the centre within ``MIDWAY`` of that point, as the speaker sees the table; by the edge
    said along it (``table_edge``), near that edge too."""
    axis = 1 if w.detail.get("axis") == "depth" else 0
    edge = w.detail.get("table_edge")
    half = s.reach_of(w.frame)[axis]
    at = float(w.detail.get("at", 0.5))  # 'a third of the way from the front'
    aim = (-half + 2 * half * at) * (-1 if w.detail.get("from") in ("back", "right") else 1)
    way = "halfway" if at == 0.5 else f"{at:.2f} of the way from the {w.detail.get('from')}"

    def one(o: str) -> tuple[bool, str]:
        off = abs(float(s.seen(o, w.frame)[axis]) - aim)
        ok, said = off <= MIDWAY, f"{_fmt(off)} off {way}"
        if edge:
            gap = float(s.edge_gaps(o)[EDGES.index(edge)])
            ok, said = ok and gap <= s.near, f"{said}, {_fmt(gap)} from the {edge} edge"
        return ok, said

    return _all(w.objects, one)


def long_axis(axis: str, size) -> int:
    """The table axis (0 its width, 1 its depth) a ``turned`` wish asks the long side of a
    thing of ``size`` (its footprint unturned) along: 'quarter' is the one it does not lie
    along unturned."""
    if axis == "quarter":
        return 1 if float(size[0]) >= float(size[1]) else 0
    return 1 if axis == "depth" else 0


def lies_along(size, theta: float) -> int:
    """The table axis the long side of a thing of ``size`` turned ``theta`` lies along."""
    along_x = abs(np.cos(theta)) >= abs(np.sin(theta))
    return (0 if along_x else 1) if float(size[0]) >= float(size[1]) else (1 if along_x else 0)


#: How far a turned thing's long side may be off the axis asked (radians, 10 degrees).
TURN_TOLERANCE = np.radians(10)


def _turned(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """The long side along the axis asked, within ``TURN_TOLERANCE``."""
    def one(o: str) -> tuple[bool, str]:
        size, theta = s.size(o), float(s.pose(o)[2])
        want = long_axis(w.detail.get("axis", "quarter"), size)
        target = 0.0 if (want == 0) == (float(size[0]) >= float(size[1])) else np.pi / 2
        off = abs((theta - target + np.pi / 2) % np.pi - np.pi / 2)
        names = ("width", "depth")
        return off <= TURN_TOLERANCE, (f"long side along the {names[lies_along(size, theta)]} "
                                       f"(asked the {names[want]}; {np.degrees(theta):.0f} deg)")

    return _all(w.objects, one)


def _clear_edges(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """Every edge at least ``at_least`` away ('a foot in from every edge'), else the near
    distance."""
    least = float(w.detail.get("at_least", s.near))
    said = f" (asked {w.detail['said']})" if w.detail.get("said") else ""

    def one(o: str) -> tuple[bool, str]:
        gap = float(s.edge_gaps(o).min())
        return gap >= least, f"{_fmt(gap)} from the nearest edge{said}"

    return _all(w.objects, one)


def _clear_centre(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    def one(o: str) -> tuple[bool, str]:
        d = np.abs(s.xy(o) - [s.W / 2, s.D / 2])
        return bool(d[0] > s.W / 6 or d[1] > s.D / 6), f"off centre by {_fmt(d[0])}, " \
                                                        f"{_fmt(d[1])}"

    return _all(w.objects, one)


# -- relative to other objects ----------------------------------------------------------------

def _pairs(w: WishPredicate) -> list[tuple[str, str]]:
    a, b = w.objects, w.targets
    if len(a) > 1 and set(a) == set(b):  # 'not in a pile': each against the others
        return [(x, y) for x in a for y in b if x != y]
    if len(a) == len(b):
        return list(zip(a, b, strict=True))
    return [(x, y) for x in a for y in b[:1] or []] if len(b) == 1 else \
        [(x, y) for x in a for y in b]


def _relative(test: Callable[[str, str, WishPredicate, _Layout], tuple[bool, str]],
              any_target: bool = False) -> Check:
    """A test of each object against its target; with ``any_target`` an object beside a
    group ('next to the hair tools') needs to be beside one of them, not all."""
    def check(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
        pairs = [(x, y) for x, y in _pairs(w) if x != y]
        if not pairs:
            return False, "nothing to place it against"
        got = [(x, y, *test(x, y, w, s)) for x, y in pairs]
        if any_target:
            by_object = {x: any(ok for a, _y, ok, _m in got if a == x) for x, *_ in got}
            return all(by_object.values()), "; ".join(f"{x}-{y} {m}" for x, y, _ok, m in got)
        return all(ok for *_xy, ok, _m in got), "; ".join(f"{x}-{y} {m}" for x, y, _ok, m
                                                           in got)
    return check


def _on(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    return s.inside(x, y), "on" if s.inside(x, y) else "not on"


def _not_on(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    return not s.inside(x, y), "on" if s.inside(x, y) else "not on"


def _clear_of(x: str, y: str, axis: int, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'out past the right-hand end of the monitor' (``detail['clear']``): the footprints no
    longer overlap along that axis as the speaker sees them."""
    if not w.detail.get("clear"):
        return True, ""
    overlap = s.overlap_along(x, y, s.axes(w.frame)[axis])
    return overlap <= 1e-3, f", footprints overlapping by {_fmt(overlap)}"


def _lateral(sign: int) -> Callable[[str, str, WishPredicate, _Layout], tuple[bool, str]]:
    """Left (``sign`` -1) or right of it as the speaker sees it; said as what to avoid
    ('keep the table to the left of my plate clear'), the thing standing in that stretch:
    to that side *and* level with it, overlapping front to back (on it is neither)."""
    def test(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
        d = sign * (s.seen(x, w.frame)[0] - s.seen(y, w.frame)[0])
        side = 'right' if sign > 0 else 'left'
        if w.negated:
            if s.inside(x, y) or s.inside(y, x):
                return False, f"{_fmt(d)} to the {side}, one on the other"
            overlap = s.overlap_along(x, y, s.axes(w.frame)[1])
            return d > 0 and overlap > 0, f"{_fmt(d)} to the {side}, overlapping front to " \
                                          f"back by {_fmt(overlap)}"
        clear, said = _clear_of(x, y, 0, w, s)
        return d > 0 and clear, f"{_fmt(d)} to the {side}{said}"
    return test


def _inline(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'level with it' (said to avoid: 'out in front of the palette, not level with it'):
    the centres' depths as the speaker sees them within half the target's depth, or
    ``NEAR``."""
    forward = s.axes(w.frame)[1]
    level = max(float(np.max(np.abs(geometry.corners(s.size(y), s.pose(y)) - s.xy(y)) @ np.abs(
        forward))), s.near)
    off = abs(float((s.xy(x) - s.xy(y)) @ forward))
    return off <= level, f"{_fmt(off)} off level"


def _depth(sign: int) -> Callable[[str, str, WishPredicate, _Layout], tuple[bool, str]]:
    """In front of (``sign`` -1) or behind: nearer the speaker (further away). Said as what
    to avoid ('I don't want the lamp in front of the monitor, it throws a shadow'), it is
    the thing standing in the way: nearer *and* across from it, the two overlapping side to
    side as the speaker sees them; beside it and nearer is not in front of it, and on it
    ('the vase on the tray rather than behind it') is neither."""
    def test(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
        d = sign * (s.seen(x, w.frame)[1] - s.seen(y, w.frame)[1])
        said = f"{_fmt(d)} {'further back' if sign > 0 else 'nearer'}"
        if not w.negated:
            clear, more = _clear_of(x, y, 1, w, s)
            return d > 0 and clear, said + more
        if s.inside(x, y) or s.inside(y, x):  # on it is neither before nor behind it
            return False, f"{said}, one on the other"
        right = s.axes(w.frame)[0]
        overlap = s.overlap_along(x, y, right)
        return d > 0 and overlap > 0, f"{said}, overlapping side to side by {_fmt(overlap)}"
    return test


def _snug(test: Callable[[str, str, WishPredicate, _Layout], tuple[bool, str]]
          ) -> Callable[[str, str, WishPredicate, _Layout], tuple[bool, str]]:
    """A side said snug ('snug against its front', 'hard up against its left'): that side,
    and a footprint gap within ``SNUG``."""
    def test_snug(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
        ok, said = test(x, y, w, s)
        if not w.detail.get("snug") or w.negated:
            return ok, said
        gap = s.gap(x, y)
        return ok and gap <= SNUG, f"{said}, gap {_fmt(gap)}"
    return test_snug


def _clock(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'at 10 o'clock from the plate': the direction from the plate, 12 away from the
    person, 3 to their right, within an hour (30 degrees) of the hour said."""
    lat = s.seen(x, w.frame)[0] - s.seen(y, w.frame)[0]
    ahead = s.seen(x, w.frame)[1] - s.seen(y, w.frame)[1]
    angle = float(np.degrees(np.arctan2(lat, ahead))) % 360
    want = 30.0 * (w.detail.get("hour", 12) % 12)
    off = abs((angle - want + 180) % 360 - 180)
    return off <= 30.0, f"at {angle / 30 or 12:.1f} o'clock ({off:.0f} deg off)"


def _next(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """Beside it: a footprint gap within ``NEAR``, or within ``SNUG`` where it was said to
    be snug against it ('hard up against', 'butted up to', 'cosied up next to')."""
    gap = s.gap(x, y)
    return gap <= (SNUG if w.detail.get("snug") else s.near), f"gap {_fmt(gap)}"


def _beside(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """At its side: level with it (their extents overlap front to back, as the speaker sees
    the table), apart side to side, and close (``NEAR``). 'On the plate, not beside it'
    and 'behind the keyboard rather than beside it' deny this, not the nearness."""
    right, forward = s.axes(w.frame)
    level, across = s.overlap_along(x, y, forward), s.overlap_along(x, y, right)
    ok = level > 0 and across <= 0 and s.gap(x, y) <= s.near
    return ok, f"level by {_fmt(level)}, side to side {_fmt(across)}, gap {_fmt(s.gap(x, y))}"


def _away(x: str, y: str, w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """Away from it: a gap of twice ``NEAR``; said as 'not next to it' ('instead of down by
    the keyboard'), only no longer next to it: a gap beyond ``NEAR``."""
    gap = s.gap(x, y)
    least = s.near if w.detail.get("asked") == "next" else 2 * s.near
    return gap > least if least == s.near else gap >= least, f"gap {_fmt(gap)}"


def _between(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """Between two things (or people): its centre part of the way along the line joining
    theirs and near it, and on neither of them ('the remote in the gap between the tray and
    the vase' is off the tray); said halfway, its gaps to the two the same (``EVEN_GAPS``)."""
    ends = [s.xy(t) for t in w.targets[:2]] + [np.asarray(p.point) for p in w.people]
    if len(ends) < 2:
        return False, "fewer than two things to stand between"
    p, q = ends[0], ends[1]

    halfway = w.detail.get("halfway") and len(w.targets) >= 2 and all(
        x in s.objects for x in w.targets[:2])

    def one(o: str) -> tuple[bool, str]:  # in the gap: on neither of them
        d = q - p
        t = float((s.xy(o) - p) @ d / max(d @ d, 1e-9))
        off = float(np.linalg.norm(s.xy(o) - (p + t * d)))
        on = [e for e in w.targets[:2] if s.inside(o, e)]
        ok = not on and 0.0 < t < 1.0 and off <= max(0.5 * float(np.linalg.norm(d)), s.near)
        said = f"at {_fmt(t)} of the way, {_fmt(off)} off the line" + (
            f", on {on[0]}" if on else "")
        if halfway:  # 'exactly halfway between', 'the same gap in front as behind'
            gaps = [s.gap(o, x) for x in w.targets[:2]]
            ok = ok and abs(gaps[0] - gaps[1]) <= EVEN_GAPS
            said += f", gaps {_fmt(gaps[0])} and {_fmt(gaps[1])}"
        return ok, said

    return _all([o for o in w.objects if o not in w.targets], one)


# -- relative to people -----------------------------------------------------------------------

def _to_person(w: WishPredicate, s: _Layout, limit: float) -> tuple[bool, str]:
    places = w.people or ([w.frame] if w.frame else [])
    if not places:
        return False, "no person's place known"

    def one(o: str) -> tuple[bool, str]:
        d = min(float(np.linalg.norm(s.xy(o) - np.asarray(p.point))) for p in places)
        return d <= limit, f"{_fmt(d)} from {places[0].label}"

    return _all(w.objects, one)


def _reach(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    return _to_person(w, s, REACH * max(s.W, s.D) + 0.25 * min(s.W, s.D))


def _front_of_person(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    places = w.people or ([w.frame] if w.frame else [])
    if not places:
        return False, "no person's place known"
    p = places[0]

    lined = w.detail.get("lined")  # 'lined up with my chair': on their line, however far

    def one(o: str) -> tuple[bool, str]:
        lat, fwd = p.local(s.xy(o))
        ok = abs(lat) <= (s.near if lined else 0.25 * s.W) and 0 <= fwd <= (
            max(s.W, s.D) if lined else 0.5 * max(s.W, s.D))
        return ok, f"{_fmt(lat)} aside, {_fmt(fwd)} ahead of {p.label}"

    return _all(w.objects, one)


def _aside(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    places = w.people or ([w.frame] if w.frame else [])
    if not places:
        return False, "no person's place known"

    def one(o: str) -> tuple[bool, str]:  # not in front of anyone: out of their way
        worst = min(places, key=lambda p: abs(p.local(s.xy(o))[0]))
        lat, fwd = worst.local(s.xy(o))
        ok = abs(lat) > 0.2 * s.W or fwd > 0.45 * s.D
        return ok, f"{_fmt(lat)} aside, {_fmt(fwd)} ahead of {worst.label}"

    return _all(w.objects, one)


# -- groups -----------------------------------------------------------------------------------

def _stack(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    pairs = list(pairwise(w.objects))
    ok = all(s.inside(up, low) for low, up in pairs)
    return ok, "stacked" if ok else "not all on one another"


def _order(descending: bool) -> Check:
    def check(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
        objs = w.objects  # the reader lists them in size order, smallest first unless told
        lats = [s.seen(o, w.frame)[0] for o in objs]
        ok = all(b > a for a, b in pairwise(lats))
        return ok, "left to right: " + ", ".join(o for _l, o in sorted(zip(lats, objs,
                                                                            strict=True)))
    return check


def _in_sequence(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """The objects in the order said: left to right (or right to left), or front to back;
    going out from the target (axis 'out'): each centre further from it than the one
    before."""
    if w.detail.get("axis") == "out":
        if not w.targets:
            return False, "nothing to go out from"
        far = [float(np.linalg.norm(s.xy(o) - s.xy(w.targets[0]))) for o in w.objects]
        return all(b > a for a, b in pairwise(far)), f"from {w.targets[0]}: " + ", ".join(
            f"{o} {_fmt(d)}" for o, d in zip(w.objects, far, strict=True))
    axis = 1 if w.detail.get("axis") == "depth" else 0
    order = w.objects[::-1] if w.detail.get("reverse") else w.objects
    at = [s.seen(o, w.frame)[axis] for o in order]
    ok = all(b > a for a, b in pairwise(at))
    way = "front to back" if axis else "left to right"
    return ok, f"{way}: " + ", ".join(o for _v, o in sorted(zip(at, order, strict=True)))


def _row(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    deps = [s.seen(o, w.frame)[1] for o in w.objects]
    lats = [s.seen(o, w.frame)[0] for o in w.objects]
    if w.detail.get("lvl"):  # 'level with each other', 'their middles all level': the
        # centres at one depth, in whatever order across
        spread = max(deps) - min(deps)
        return spread <= LEVEL, f"centres' depths spread {_fmt(spread)}"
    spread = min(max(deps) - min(deps), max(lats) - min(lats))
    return spread <= s.near, f"spread across the row {_fmt(spread)}"


def _together(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    objs = list(w.objects)
    joined, rest = {objs[0]}, set(objs[1:])
    while rest:  # grow the group by any object near one already in it
        near = {o for o in rest if any(s.gap(o, j) <= s.near for j in joined)}
        if not near:
            break
        joined |= near
        rest -= near
    return not rest, "all near one another" if not rest else \
        "apart from the rest: " + ", ".join(sorted(rest))


def _apart(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    gaps = [s.gap(a, b) for a, b in combinations(w.objects, 2)]
    least = min(gaps) if gaps else 0.0
    return least >= s.near, f"smallest gap {_fmt(least)}"


#: The table's edges in the order ``geometry.edge_distances`` gives them.
EDGES = ("left", "right", "front", "back")


def table_edge(said: str, frame: PersonPlace | None) -> str:
    """The table edge a person at ``frame`` means by 'the left / near / far edge'."""
    side = {"near": "front", "far": "back"}.get(said, said)
    if frame is not None and frame.forward[1] < -0.5:  # seen from the back edge
        side = {"left": "right", "right": "left", "front": "back", "back": "front"}[side]
    return side


def _distance(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """A measured gap: to a table edge, to another object, among the objects, from a person's
    place (the centre) or from the table's centre (the footprint); at most, at least, or
    about (half to one and a half times) the distance said."""
    most, least = w.detail.get("at_most"), w.detail.get("at_least")
    about = w.detail.get("about")
    said = w.detail.get("said", "")

    def judge(gap: float) -> bool:
        if about is not None:
            return 0.5 * about <= gap <= 1.5 * about
        return (most is None or gap <= most) and (least is None or gap >= least)

    def metres(gap: float) -> str:
        return f"{_fmt(gap)} ({gap * SCALE * 100:.0f} cm; asked {said})"

    if w.detail.get("person"):  # 'within 50cm of me': the centre from the person's place
        places = w.people or ([w.frame] if w.frame else [])
        if not places:
            return False, "no person's place known"

        def from_person(o: str) -> tuple[bool, str]:
            d = min(float(np.linalg.norm(s.xy(o) - np.asarray(p.point))) for p in places)
            return judge(d), f"{metres(d)} from {places[0].label}"

        return _all(w.objects, from_person)
    if w.detail.get("point"):  # 'a foot clear of the very centre', '30 cm from that corner':
        point = table_point(w.detail, w.frame, s.W, s.D)  # the footprint from that point

        def from_point(o: str) -> tuple[bool, str]:
            d = float(geometry.point_distance(s.size(o), s.pose(o), point))
            return judge(d), f"{metres(d)} from the table's {w.detail['point']}"

        return _all(w.objects, from_point)
    edge = w.detail.get("edge")
    if edge:
        side = table_edge(edge, w.frame)

        def one(o: str) -> tuple[bool, str]:
            gap = float(s.edge_gaps(o)[EDGES.index(side)])
            return judge(gap), f"{metres(gap)} from the {side} edge"

        return _all(w.objects, one)
    if w.detail.get("apart"):  # every two of them ('each touching the other two')
        gaps = [s.gap(a, b) for a, b in combinations(w.objects, 2)]
        if not gaps:
            return False, "nothing to measure between"
        return all(judge(g) for g in gaps), (f"gaps {metres(min(gaps))} to {metres(max(gaps))}"
                                             if len(gaps) > 1 else f"gap {metres(gaps[0])}")
    pairs = [(x, y) for x in w.objects for y in w.targets if x != y]
    if not pairs:
        return False, "nothing to measure from"
    got = [(x, y, s.gap(x, y)) for x, y in pairs]
    return all(judge(g) for *_xy, g in got), "; ".join(f"{x}-{y} gap {metres(g)}"
                                                        for x, y, g in got)


def table_point(detail: dict, frame: PersonPlace | None, length: float, depth: float
                ) -> tuple[float, float]:
    """The point of the table a distance is measured from (``detail['point']``): its centre,
    or a corner (``fb``, ``lr``) as the speaker sees it."""
    if detail.get("point") != "corner":
        return length / 2, depth / 2
    fb = {"far": "back", "near": "front"}.get(detail.get("fb", "back"), detail.get("fb", "back"))
    sides = {table_edge(fb, frame), table_edge(detail.get("lr", "right"), frame)}
    return (0.0 if "left" in sides else length), (0.0 if "front" in sides else depth)


def _sets(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    sets = w.detail.get("sets", [])
    bad = [st for st in sets if not _together(w.model_copy(update={"objects": st}), s)[0]]
    return not bad, f"{len(sets) - len(bad)} of {len(sets)} sets together"


def _unwanted(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    return _aside(w, s)


def _handedness(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """A person's hand-side objects on the side of their hand, relative to the object at
    their place (``targets[0]``) or to their seat."""
    p = w.frame
    if p is None or not w.objects:
        return False, "no person's place known"
    sign = 1.0 if w.detail.get("hand", "right") == "right" else -1.0
    ref = s.xy(w.targets[0]) if w.targets else np.asarray(p.point)
    lat_ref = p.local(ref)[0]
    objs = list(w.objects)
    anchors = [a for a in w.detail.get("anchors", []) if a in s.objects]
    if w.targets and anchors:  # this person's own: nearest to the object at their place
        objs = [o for o in objs if min(anchors, key=lambda a: s.gap(o, a)) == w.targets[0]]
        if not objs:
            return True, "no hand-side object at this place"

    def one(o: str) -> tuple[bool, str]:
        d = sign * (p.local(s.xy(o))[0] - lat_ref)
        return d > 0, f"{_fmt(d)} toward the {w.detail.get('hand', 'right')} hand"

    return _all(objs, one)


def _seating(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """Where people sit, from their places: facing each other, on one side, at the ends."""
    places = w.people
    if w.detail.get("seating") == "blocked":  # nobody at a side (a wall, a screen faced)
        frame = w.frame or places[0]
        facing = {"front": (0.0, 1.0), "back": (0.0, -1.0), "left": (1.0, 0.0),
                  "right": (-1.0, 0.0)}  # the way a person at each side of ``frame`` faces
        rot = np.array([[frame.right[0], frame.forward[0]], [frame.right[1], frame.forward[1]]])
        there = [p for p in places for side in w.detail.get("sides", [])
                 if float(np.asarray(p.forward) @ (rot @ np.asarray(facing[side]))) > 0.5]
        return not there, ("nobody there" if not there else
                           "seated there: " + ", ".join(p.label for p in there))
    if len(places) < 2:
        return False, "fewer than two places"
    fw = [np.asarray(p.forward) for p in places]
    how = w.detail.get("seating")
    if how == "across":
        ok = any(float(a @ b) < -0.5 for a, b in combinations(fw, 2))
    elif how == "side_by_side":
        ok = all(float(a @ b) > 0.5 for a, b in combinations(fw, 2))
    elif how == "staggered":  # across, each place a quarter of the length along from the other
        ok = any(float(np.asarray(a.forward) @ np.asarray(b.forward)) < -0.5 and abs(float(
            (np.asarray(a.point) - np.asarray(b.point)) @ np.asarray(a.right))) >= s.W / 4
            for a, b in combinations(places, 2))
    elif how == "ends":
        ok = all(abs(f[0]) > 0.5 for f in fw)
    elif how == "by_kind":  # the children on one side, the grown-ups across from them
        kinds = w.detail.get("kinds", [])
        ways = {k: {(round(p.forward[0]), round(p.forward[1])) for p, pk in
                    zip(places, kinds, strict=False) if pk == k} for k in ("adult", "child")}
        ok = len(ways["adult"]) == 1 and len(ways["child"]) == 1 and all(
            a[1] == -c[1] != 0 for a in ways["adult"] for c in ways["child"])
    elif how == "split":  # so many on one long side, so many on the other
        sides = sorted([sum(f[1] > 0.5 for f in fw), sum(f[1] < -0.5 for f in fw)])
        ok = sides == sorted(w.detail.get("split", []))
    else:
        return True, f"{how}: not checked on places"
    return ok, ", ".join(f"{p.label} faces ({p.forward[0]:+.0f},{p.forward[1]:+.0f})"
                         for p in places)


def _beside_person(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """The second person on the speaker's right or left ('my wife sits to my right')."""
    if w.frame is None or not w.people:
        return False, "no places known"
    lat = w.frame.local(np.asarray(w.people[0].point))[0]
    want = 1 if w.detail.get("side") == "right" else -1
    return lat * want > 0, f"{w.people[0].label} at {_fmt(lat)} to the speaker's right"


def _edge_of(p: PersonPlace, s: _Layout) -> str:
    """The table edge a place is on (the way its person faces tells)."""
    return {(0, 1): "front", (0, -1): "back", (1, 0): "left", (-1, 0): "right"}[
        (round(p.forward[0]), round(p.forward[1]))]


def _seat(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """A person at the table edge the request gave them."""
    edge = _edge_of(w.people[0], s)
    return edge == w.detail.get("edge"), f"{w.people[0].label} sits at the {edge}"


def _seat_beside(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """Two people side by side on one edge, nobody between them."""
    a, b = w.people[:2]
    if _edge_of(a, s) != _edge_of(b, s):
        return False, f"{a.label} at the {_edge_of(a, s)}, {b.label} at the {_edge_of(b, s)}"
    axis = 0 if _edge_of(a, s) in ("front", "back") else 1
    low, high = sorted((a.point[axis], b.point[axis]))
    between = [PersonPlace(**p) for p in w.detail.get("all", [])]
    between = [p.label for p in between if _edge_of(p, s) == _edge_of(a, s)
               and low + 1e-6 < p.point[axis] < high - 1e-6]
    return not between, ("next to each other" if not between
                         else "between them: " + ", ".join(between))


def _relation(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """A relation asked by name: its own rule on the layout, and its value's bound on the
    gap between the footprints."""
    relation = (s.library or {}).get(w.detail.get("relation", ""))
    if relation is None:
        return False, f"no relation {w.detail.get('relation')!r} installed"
    sizes = np.array([s.size(o) for o in w.objects])[None]
    poses = np.array([s.pose(o) for o in w.objects])[None]
    violation = float(np.asarray(relation.violation(sizes, poses, s.table))[0])
    held, said = violation <= SATISFIED, [f"violation {violation:.3f}"]
    if len(w.objects) == 2 and ("at_least" in w.detail or "at_most" in w.detail):
        gap = s.gap(*w.objects)
        said.append(f"gap {gap * SCALE:.2f} m")
        held = held and gap >= w.detail.get("at_least", 0.0) - 1e-6 and gap <= w.detail.get(
            "at_most", np.inf) + 1e-6
    return held, ", ".join(said)


def _nearest(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'The spoon closest to the plate', 'the remote the closest thing to me': nothing else
    on the table is nearer the target (the footprints' gap; what stands on the target, or it
    on, does not count) or the person (the distance from their place)."""
    if not w.objects:
        return False, "nothing to place"
    x = w.objects[0]
    rest = [o for o in s.objects if o not in (x, *w.targets)]
    if w.detail.get("than"):  # 'closer to the plate than the knife': than that one
        rest = [o for o in rest if o in w.detail["than"]]
    if w.targets:
        y = w.targets[0]
        rest = [o for o in rest if not s.inside(o, y) and not s.inside(y, o)]

        def far(o: str) -> float:
            return s.gap(o, y)
        what = y
    else:
        places = w.people or ([w.frame] if w.frame else [])
        if not places:
            return False, "no person's place known"
        p = places[0]

        def far(o: str) -> float:
            return float(np.hypot(*p.local(s.xy(o))))
        what = p.label
    if not rest:
        return True, f"{x} the only thing by {what}"
    other = min(rest, key=far)
    ok = far(x) <= far(other) + 1e-6
    return ok, f"{x} {_fmt(far(x))} from {what}; nearest other {other} {_fmt(far(other))}"


def _extreme(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'The glass the furthest back of anything', 'the remote the rightmost thing', 'nothing
    further left than the mug': its centre beyond every other thing's toward that side, as
    the speaker sees the table (what stands on it, or it on, does not count)."""
    if not w.objects:
        return False, "nothing to place"
    x, side = w.objects[0], w.detail.get("side") or "right"
    axis, sign = _SIDE[side]
    rest = [o for o in s.objects if o != x and not s.inside(o, x) and not s.inside(x, o)]

    def toward(o: str) -> float:
        return float(sign * s.seen(o, w.frame)[axis])

    if not rest:
        return True, f"{x} the only thing on the table"
    rival = max(rest, key=toward)
    ok = toward(x) > toward(rival) + 1e-6
    return ok, (f"{x} {_fmt(toward(x))} toward {side}; furthest other {rival} "
                f"{_fmt(toward(rival))}")


def _beyond(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'Further back than the lamp', 'nearer to me than the plate', 'further out than my
    fork' (out: the way its other place points): its centre further that way than each
    target's, as the speaker sees the table, or, for 'closer'/'farther', its centre nearer
    or farther from the speaker's place."""
    if not w.objects or not w.targets:
        return False, "nothing to compare with"
    way = w.detail.get("dir") or "out"
    if way in ("closer", "farther"):
        place = w.people[0] if w.people else w.frame
        if place is None:
            return False, "no person's place known"
        sign = 1.0 if way == "farther" else -1.0

        def along(o: str) -> float:
            return float(sign * np.hypot(*place.local(s.xy(o))))
    elif way in _SIDE:
        axis, sign = _SIDE[way]

        def along(o: str) -> float:
            return float(sign * s.seen(o, w.frame)[axis])
    else:
        return False, f"no direction for {way!r}"
    x = w.objects[0]
    rest = [y for y in w.targets if y != x]
    least, most = beyond_by(w.detail)  # ('about 15 cm further back than the keyboard')
    ok = bool(rest) and all(least + 1e-6 < along(x) - along(y) and (
        most is None or along(x) - along(y) <= most) for y in rest)
    return ok, f"{x} {_fmt(along(x))} {way}; " + ", ".join(f"{y} {_fmt(along(y))}"
                                                          for y in rest)


def beyond_by(detail: dict) -> tuple[float, float | None]:
    """How much further a ``beyond`` wish's object is than each target (least, most or
    None): the measure said, as a measured move takes it ('about 15 cm further back than
    the keyboard': half to one and a half times it; 'at least 30 cm further back'), else
    any amount further."""
    if not any(detail.get(k) is not None for k in ("about", "at_least", "at_most")):
        return 0.0, None
    return least_move(detail, 0.0, 0.0), most_move(detail)


def _piles(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'Two piles of two': the objects stand in as many piles as said (a pile: those on one
    another, each on the one below), the piles as even as the objects allow."""
    piles: list[set[str]] = []
    for o in w.objects:
        joined = [p for p in piles if any(s.inside(o, q) or s.inside(q, o) for q in p)]
        merged = {o}.union(*joined)
        piles = [p for p in piles if p not in joined] + [merged]
    count = int(w.detail.get("count", 2))
    sizes = sorted(len(p) for p in piles)
    even = len(piles) == count and sizes[-1] - sizes[0] <= 1
    return even, "piles " + " | ".join(", ".join(sorted(p)) for p in piles)


def _across(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'Our glasses directly across the table from one another': their footprints overlap
    side to side as the speaker sees the table, one in the near half, the other in the far."""
    if len(w.objects) < 2:
        return False, "needs two things"
    a, b = w.objects[:2]
    right, _forward = s.axes(w.frame)
    overlap = s.overlap_along(a, b, right)
    depths = sorted(float(s.seen(o, w.frame)[1]) for o in (a, b))
    ok = overlap > 0 and depths[0] < 0 < depths[1]
    return ok, f"{a}-{b} overlap side to side {_fmt(overlap)}, depths {_fmt(depths[0])}, " \
               f"{_fmt(depths[1])}"


def _flank(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'The candles either side of the vase': one thing on each side of the target as the
    speaker sees it (centres on either side of its centre), each level with it (the centres'
    depths within half the target's depth, or ``NEAR``) and close to it (a gap of at most
    twice ``NEAR``)."""
    if len(w.objects) < 2 or not w.targets:
        return False, "not two things and a target"
    y = w.targets[0]
    right, forward = s.axes(w.frame)
    lat = {o: float((s.xy(o) - s.xy(y)) @ right) for o in w.objects[:2]}
    level = max(float(np.max(np.abs(geometry.corners(s.size(y), s.pose(y)) - s.xy(y)) @ np.abs(
        forward))), s.near)
    off = {o: abs(float((s.xy(o) - s.xy(y)) @ forward)) for o in lat}
    gaps = {o: s.gap(o, y) for o in lat}
    sides = min(lat.values()) < 0 < max(lat.values())
    ok = sides and all(off[o] <= level for o in lat) and all(g <= 2 * s.near
                                                              for g in gaps.values())
    return ok, "; ".join(f"{o} {_fmt(lat[o])} aside, {_fmt(off[o])} off level, gap "
                         f"{_fmt(gaps[o])}" for o in lat)


def _one_side(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'The knife, fork and spoon all on one side of the plate, either side's fine': every
    object's centre on the same side of the target's centre as the speaker sees it, left or
    right."""
    if not w.objects or not w.targets:
        return False, "nothing to place it against"
    y = w.targets[0]
    lat = {o: s.seen(o, w.frame)[0] - s.seen(y, w.frame)[0] for o in w.objects if o != y}
    ok = bool(lat) and (all(d > 0 for d in lat.values()) or all(d < 0 for d in lat.values()))
    return ok, "; ".join(f"{o} {_fmt(abs(d))} to the {'right' if d > 0 else 'left'}"
                         for o, d in lat.items())


def least_move(detail: dict, width: float, depth: float) -> float:
    """How far a ``shift`` must move a thing: the measure said ('about 30 cm to the right':
    half of it; 'at least a foot'), else ``MOVED`` of the table's smaller side, three times
    that where a degree word sharpens it ('much closer', 'a good bit further right')."""
    if detail.get("about") is not None:
        return 0.5 * float(detail["about"])
    if detail.get("at_least") is not None:
        return float(detail["at_least"])
    if detail.get("at_most") is not None:
        return 0.0
    return MOVED * min(width, depth) * (3.0 if detail.get("degree") else 1.0)


def most_move(detail: dict) -> float | None:
    """How far a measured ``shift`` may move a thing at most ('about 30 cm': one and a half
    times it; 'no more than 10 cm'), None when no measure bounds it."""
    if detail.get("about") is not None:
        return 1.5 * float(detail["about"])
    return None if detail.get("at_most") is None else float(detail["at_most"])


def _shift(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'Push my glass back a bit', 'bring the mug closer to me', 'nudge it toward the
    middle': each object at least ``least_move`` that way from where the family put it
    (``detail['from']``, measured by grounding the request without the move): along the
    speaker's forward (``away``; ``forward`` toward them) or right, or nearer the speaker's
    place (``closer``) or the table's centre (``centre``)."""
    start, way = w.detail.get("from") or {}, w.detail.get("dir", "forward")
    right, forward = s.axes(w.frame)
    least, most = least_move(w.detail, s.W, s.D), most_move(w.detail)

    def one(o: str) -> tuple[bool, str]:
        if o not in start:
            return False, "where the family puts it was not measured"
        a, x = np.asarray(start[o], float), s.xy(o)
        if way in ("closer", "centre"):
            p = np.array([s.W / 2, s.D / 2]) if way == "centre" else (
                np.asarray(w.frame.point) if w.frame else np.array([s.W / 2, 0.0]))
            moved = float(np.linalg.norm(a - p) - np.linalg.norm(x - p))
        else:
            v = {"forward": -forward, "away": forward, "left": -right, "right": right}[way]
            moved = float((x - a) @ v)
        return moved >= least and (most is None or moved <= most), \
            f"{_fmt(moved)} {way} of where the family puts it"

    return _all(w.objects, one)


#: How far a thing said to stay where it is may stand from there (table units, ~3 cm).
STAY = 0.1


def _stay(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'The rest stays stacked in its corner', 'leave everything else exactly where it is':
    each object within ``STAY`` of where the family puts it (``detail['from']``, measured
    by grounding the request before the wishes that move things round it are pulled)."""
    start = w.detail.get("from") or {}

    def one(o: str) -> tuple[bool, str]:
        if o not in start:
            return False, "where the family puts it was not measured"
        d = float(np.linalg.norm(s.xy(o) - np.asarray(start[o], float)))
        return d <= STAY, f"{_fmt(d)} from where the family puts it"

    return _all(w.objects, one)


#: The wish kinds judged against where the family puts things ('the rest stays where it
#: is', 'the lamp goes where the mug is now', 'swap the lamp and the mug'): measured by
#: grounding the family's own relations alone first (``arrangement``), each wish carrying
#: those its plan no longer holds (``detail['family']``).
MEASURED_FROM_THE_FAMILY = ("stay", "instead", "swap")

#: How near (table units) a thing stands to where the family puts another for it to stand
#: in its place ('the lamp goes where the mug is now'): about 2.5 cm, a quarter of a small thing.
INSTEAD = 0.08


def _in_place_of(o: str, other: str, start: dict, s: _Layout) -> tuple[bool, str]:
    if other not in start:
        return False, f"where the family puts {other} was not measured"
    d = float(np.linalg.norm(s.xy(o) - np.asarray(start[other], float)))
    return d <= INSTEAD, f"{_fmt(d)} from where the family puts {other}"


def _instead(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """'The lamp goes where the mug is now', 'the tray in the vase's place': the object
    within ``INSTEAD`` of where the family puts the target (``detail['from']``, measured by
    grounding the family's own relations alone)."""
    start = w.detail.get("from") or {}
    if not w.targets:
        return False, "nothing to stand in place of"
    return _all(w.objects, lambda o: _in_place_of(o, w.targets[0], start, s))


def _swap(w: WishPredicate, s: _Layout) -> tuple[bool, str]:
    """Two things swapped: each stands where the family puts the other. Measured
    (``detail['from']``, two things), each within ``INSTEAD`` of the other's place; else by
    the rule of every relation the family gave the other (``detail['relations']``, names
    exchanged)."""
    start = w.detail.get("from") or {}
    if len(w.objects) == 2 and all(o in start for o in w.objects):
        a, b = w.objects
        return _all([a, b], lambda o: _in_place_of(o, b if o == a else a, start, s))
    library = s.library or {}
    missed = []
    for name, *objs in w.detail.get("relations", []):
        relation = library.get(name)
        if relation is None or any(o not in s.objects for o in objs):
            missed.append(f"{name}({', '.join(objs)})")
            continue
        sizes = np.array([s.size(o) for o in objs])[None]
        poses = np.array([s.pose(o) for o in objs])[None]
        if float(np.asarray(relation.violation(sizes, poses, s.table))[0]) > SATISFIED:
            missed.append(f"{name}({', '.join(objs)})")
    if not w.detail.get("relations"):
        return False, "nothing to swap"
    return not missed, "in each other's places" if not missed else "not held: " + ", ".join(
        missed)


def predicates() -> dict[str, Check]:
    """Each wish kind's predicate."""
    return {
        "half": _half, "corner": _corner, "fraction": _fraction, "centre": _centre,
        "clear_region": _clear_region,
        "centreline": _centreline,
        "end": _end, "edge": _edge, "clear_edges": _clear_edges, "turned": _turned,
        "midway": _midway, "end_of": _end_of, "offset": _offset, "even": _even,
        "clear_centre": _clear_centre, "not_on": _relative(_not_on),
        # a thing on a group ('on top of the magazines') lies on one of them, the top one
        "on": _relative(_on, any_target=True),
        "left": _relative(_snug(_lateral(-1))), "right": _relative(_snug(_lateral(1))),
        "front": _relative(_snug(_depth(-1))), "behind": _relative(_snug(_depth(1))),
        "clock": _relative(_clock), "next": _relative(_next, any_target=True),
        "away": _relative(_away), "beside": _relative(_beside), "between": _between,
        "reach": _reach, "front_of_person": _front_of_person, "aside": _aside,
        "distance": _distance, "stack": _stack, "sorted": _order(False),
        "sorted_descending": _order(True),
        "row": _row, "sequence": _in_sequence, "together": _together, "apart": _apart,
        "sets": _sets,
        "unwanted": _unwanted, "handedness": _handedness, "seating": _seating,
        "beside_person": _beside_person, "seat": _seat, "seat_beside": _seat_beside,
        "relation": _relation, "swap": _swap, "nearest": _nearest, "extreme": _extreme,
        "beyond": _beyond, "piles": _piles,
        "across": _across, "flank": _flank, "one_side": _one_side,
        "inline": _relative(_inline),
        "shift": _shift, "stay": _stay, "instead": _instead,
    }


def check_wishes(wishes: list[WishPredicate], scene: Scene, library: dict | None = None
                 ) -> list[WishResult]:
    """Each wish evaluated on the grounded ``scene`` (objects it names that the scene
    lacks are reported, not guessed); ``library`` (name -> Relation) judges the relations
    asked by name."""
    return _checked(wishes, _Layout(scene, library))


def _checked(wishes: list[WishPredicate], layout: _Layout) -> list[WishResult]:
    table = predicates()
    out = []
    for w in wishes:
        missing = [o for o in (*w.objects, *w.targets) if o not in layout.objects]
        if missing:
            out.append(WishResult(text=w.text, kind=w.kind, held=False,
                                  measure="not in the layout: " + ", ".join(missing)))
            continue
        check = table.get(w.kind)
        if check is None or (not w.objects and w.kind not in _OF_PEOPLE):
            out.append(WishResult(text=w.text, kind=w.kind, held=False,
                                  measure=f"no predicate for {w.kind!r}"))
            continue
        held, measure = check(w, layout)
        if w.negated:
            held, measure = not held, "not asked: " + measure
        out.append(WishResult(text=w.text, kind=w.kind, held=held, measure=measure))
    return out


#: Kinds said of people's places alone (no object): the poses of the objects cannot change them.
_OF_PEOPLE = ("seating", "beside_person", "seat", "seat_beside")


def judge(wishes: list[WishPredicate], scene: Scene, library: dict | None = None
          ) -> Callable[[np.ndarray], np.ndarray] | None:
    """The wishes as a judge of grounding's candidates: ``(C, N, 3)`` poses of ``scene``'s
    objects -> ``(C,)`` how many wishes each does not hold. Grounding ranks its candidates
    by it after the relations (``grounding.report.Scores.order``): among layouts that hold
    every relation, one that holds the wish wins, and a wish no candidate holds draws the
    next batch as a failed relation does. Only wishes the poses can change are judged (of
    objects the scene has, with a predicate); None: no such wish."""
    names = set(scene.names)
    judged = [w for w in wishes if w.objects and w.kind in predicates()
              and all(o in names for o in (*w.objects, *w.targets))
              and (w.kind != "shift" or w.detail.get("from"))]  # a move: from where measured
    if not judged:
        return None

    def unmet(poses: np.ndarray) -> np.ndarray:
        return np.array([sum(not r.held for r in _checked(judged, _Layout(scene, library, p)))
                         for p in poses], int)

    return unmet
