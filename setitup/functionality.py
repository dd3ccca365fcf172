"""Building blocks for functionality rules: where a person sits and what they can use.

Rules are written from the user's point of view, so they hold for a diner at the back edge
exactly as for one at the front: ``Seat.local`` turns table coordinates into (lateral, forward)
coordinates of the person (lateral > 0 is their right hand side). Reach and obstruction use the
objects' real rotated boxes.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from itertools import permutations
from typing import Literal

import numpy as np

from setitup import geometry
from setitup.family import RuleCheck
from setitup.models import Scene, SceneObject, Table

Edge = Literal["front", "back", "left", "right"]


@dataclass(frozen=True)
class Seat:
    """A person at ``edge`` of the table, at ``offset`` along it (table units from the edge's
    left end as seen from the front: x for front/back, y for left/right)."""

    edge: Edge
    offset: float
    table: Table
    handedness: Literal["right", "left"] = "right"
    label: str = "user"

    @property
    def point(self) -> np.ndarray:
        t = self.table
        return {"front": np.array([self.offset, 0.0]), "back": np.array([self.offset, t.depth]),
                "left": np.array([0.0, self.offset]),
                "right": np.array([t.length, self.offset])}[self.edge]

    @property
    def mid_edge(self) -> bool:
        """At the middle of the front or back edge: what is right in front of this person is
        on the table's vertical centreline."""
        return self.edge in ("front", "back") and abs(self.offset - self.table.length / 2) < 1e-6

    @property
    def forward(self) -> np.ndarray:
        return {"front": np.array([0.0, 1.0]), "back": np.array([0.0, -1.0]),
                "left": np.array([1.0, 0.0]), "right": np.array([-1.0, 0.0])}[self.edge]

    @property
    def right(self) -> np.ndarray:
        f = self.forward
        return np.array([f[1], -f[0]])

    def local(self, xy: np.ndarray) -> np.ndarray:
        """``(..., 2)`` table points as (lateral, forward) from this seat."""
        d = np.asarray(xy, float) - self.point
        return np.stack([d @ self.right, d @ self.forward], -1)

    def dominant_sign(self) -> float:
        """+1 where the dominant hand is on the person's right."""
        return 1.0 if self.handedness == "right" else -1.0


def centre(obj: SceneObject) -> np.ndarray:
    return np.array(obj.pose.as_tuple()[:2])


def reach(seat: Seat, obj: SceneObject) -> float:
    """Distance from the seat to the nearest point of the object's bounding box."""
    ext = geometry.extents(np.array(obj.size), np.array(obj.pose.as_tuple()))
    p = seat.point
    nearest = np.clip(p, ext[:2], ext[2:])
    return float(np.linalg.norm(nearest - p))


def lateral_gap(seat: Seat, a: SceneObject, b: SceneObject) -> float:
    """How far ``a``'s centroid lies to the person's right of ``b``'s (negative: to the left)."""
    return float(seat.local(centre(a))[0] - seat.local(centre(b))[0])


def box_distance(a: SceneObject, b: SceneObject) -> float:
    """Gap between two objects' bounding boxes (0 when they touch or overlap)."""
    ea = geometry.extents(np.array(a.size), np.array(a.pose.as_tuple()))
    eb = geometry.extents(np.array(b.size), np.array(b.pose.as_tuple()))
    dx = max(eb[0] - ea[2], ea[0] - eb[2], 0.0)
    dy = max(eb[1] - ea[3], ea[1] - eb[3], 0.0)
    return float(np.hypot(dx, dy))


def overlapping(a: SceneObject, b: SceneObject) -> bool:
    return bool(geometry.overlaps(np.array(a.size), np.array(a.pose.as_tuple()),
                                  np.array(b.size), np.array(b.pose.as_tuple())))


def blockers(scene: Scene, seat: Seat, target: SceneObject,
             allowed: Callable[[SceneObject], bool] = lambda o: False) -> list[str]:
    """Objects lying across the straight path from the seat to ``target``'s centroid.

    Objects stacked with the target (overlapping it) and those ``allowed`` do not count.
    """
    start, end = seat.point, centre(target)
    samples = start[None] + np.linspace(0.0, 1.0, 40)[:, None] * (end - start)[None]
    found = []
    for obj in scene.objects:
        if obj.name == target.name or allowed(obj) or overlapping(obj, target):
            continue
        ext = geometry.extents(np.array(obj.size), np.array(obj.pose.as_tuple()))
        inside = ((samples >= ext[:2]) & (samples <= ext[2:])).all(1)
        if inside.any():
            found.append(obj.name)
    return found


def assign(items: Sequence[SceneObject], seats: Sequence[Seat],
           eligible: Callable[[Seat], bool] = lambda s: True) -> dict[str, int]:
    """Give items of one kind to the eligible seats, nearest first (one each while they last).

    Returns ``{item name: seat index}``; leftovers go to their nearest eligible seat.
    """
    idx = [i for i, s in enumerate(seats) if eligible(s)]
    if not idx or not items:
        return {}
    cost = np.array([[reach(seats[i], it) for i in idx] for it in items])
    out: dict[str, int] = {}
    if len(items) <= 7 and len(idx) <= 7:
        best, best_cost = None, np.inf
        k = min(len(items), len(idx))
        for chosen in permutations(range(len(items)), k):
            c = sum(cost[item, j] for j, item in enumerate(chosen))
            if c < best_cost:
                best, best_cost = chosen, c
        for j, item in enumerate(best or ()):
            out[items[item].name] = idx[j]
    for n, it in enumerate(items):
        if it.name not in out:
            out[it.name] = idx[int(np.argmin(cost[n]))]
    return out


def check(rule: str, passed: bool, objects: Sequence[str] = (), detail: str = "") -> RuleCheck:
    return RuleCheck(rule=rule, objects=list(objects), passed=bool(passed), detail=detail)


def best_seating(seat_options: Sequence[Sequence[Seat]],
                 evaluate: Callable[[Sequence[Seat]], list[RuleCheck]]) -> list[RuleCheck]:
    """Rules for the seating (of several the instruction allows) that the layout fits best."""
    best: list[RuleCheck] | None = None
    for seats in seat_options:
        checks = evaluate(seats)
        if best is None or sum(c.passed for c in checks) > sum(c.passed for c in best):
            best = checks
    return best or []
