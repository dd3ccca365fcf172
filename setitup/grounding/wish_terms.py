"""A request's wishes as refinement energies: what grounding pulls toward beside the relations.

A wish becomes relations for the sampler, and the relations are often weaker than the wish: a
corner read as near two edges holds a wide monitor whose centre is still short of the corner,
"the closest thing to me" has no relation at all. So each wish kind that can say how far a
layout is from its own predicate (``setitup.wishes``) gives a term here, and refinement
descends on it like a relation's violation (by central differences, in the positions of the
objects it names). A term's violation is 0 exactly where its part of the wish's predicate
holds, with ``AIM`` to spare, so a refined layout is not left on the threshold.

The shapes so far:
- ``DistanceTerm``: a footprint gap (to another object or to a table edge) within bounds:
  measured distances, "next to", "away from", "at the edge", "clear of the edges";
- ``CentreTerm``: an object's centre at least so far toward a direction from the table's
  centre: halves, corners, thirds, ends, as the speaker sees the table;
- ``NearerTerm``: an object nearer a target (or a person's place) than every other;
- ``BeyondTerm``: an object further toward a side than every other;
- ``ShiftTerm``: an object moved from where the family put it ("push my glass back a bit");
- ``LevelTerm``: centres at one depth ("their middles all level");
- ``InTheWayTerm``: a thing kept from standing in front of or behind another;
- ``OffsetTerm``: a centre a measured way to one side of the table's or a thing's centre;
- ``EndOfTerm``: a thing at one end of another ("keys at one end of the tray");
- ``HalfwayTerm``: a thing's gaps to two others the same ("exactly halfway between");
- ``MidwayTerm``: a centre halfway, or a fraction of the way, along one of the table's axes
  ("halfway between front and back", "a third of the way back from the front");
- ``TurnTerm``: an object turned to a right angle asked ("lay the knife crossways"), the one
  term whose gradient turns an object (``turns``) rather than moving it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from setitup import geometry

if TYPE_CHECKING:
    from setitup.models import Scene, Table

#: How far inside its predicate's threshold a term aims (table units, about 6 mm on the
#: paper's table): a layout refined to the threshold exactly would hold by rounding only.
AIM = 0.02


class WishTerm(Protocol):
    """An energy of refinement: ``violation`` is 0 where the term holds."""

    def moves(self) -> tuple[int, ...]:
        """The objects (scene indices) whose positions the term's gradient moves."""

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        """``(C,)`` for poses ``x (C, N, 3)`` and footprints ``sizes (N, 2)``."""


@dataclass(frozen=True)
class DistanceTerm:
    """A footprint gap between objects ``a`` and ``b``, or from ``a`` to table edge ``edge``
    (0 left, 1 right, 2 front, 3 back), kept at most ``at_most`` and at least ``at_least``
    (table units): a measured distance ("no more than 30cm from the plate", "within 4 inches
    of the left edge"), "next to", "away from", "clear of the edges"."""

    a: int
    b: int | None = None
    edge: int | None = None
    at_most: float | None = None
    at_least: float | None = None
    point: tuple[float, float] | None = None  # a person's place: the centre's distance
    footprint: bool = False  # from ``point`` to the footprint (the table's centre kept clear)

    def moves(self) -> tuple[int, ...]:
        return (self.a,) if self.b is None else (self.a, self.b)

    def gap(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        if self.point is not None and self.footprint:
            return geometry.point_distance(sizes[self.a], x[:, self.a], self.point)
        if self.point is not None:
            return np.hypot(*(x[:, self.a, :2] - np.asarray(self.point)).T)
        if self.edge is not None:
            return geometry.edge_distances(sizes[self.a], x[:, self.a], table.length,
                                           table.depth)[:, self.edge]
        depth, _ = geometry.separation(sizes[self.a], x[:, self.a], sizes[self.b],
                                       x[:, self.b])
        return np.maximum(0.0, -depth)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        gap = self.gap(x, sizes, table)
        over = np.maximum(0.0, gap - self.at_most) if self.at_most is not None else 0.0
        under = np.maximum(0.0, self.at_least - gap) if self.at_least is not None else 0.0
        return over + under


@dataclass(frozen=True)
class CentreTerm:
    """Object ``a``'s centre at least ``least`` from the table's centre toward ``direction``
    (a unit vector of the table: the speaker's right or forward, or their opposites)."""

    a: int
    direction: tuple[float, float]
    least: float

    def moves(self) -> tuple[int, ...]:
        return (self.a,)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        d = x[:, self.a, :2] - np.array([table.length / 2, table.depth / 2])
        return np.maximum(0.0, self.least - d @ np.asarray(self.direction))


@dataclass(frozen=True)
class NearerTerm:
    """Object ``a`` nearer ``target`` (the footprints' gap) or ``point`` (a person's place:
    the centre's distance) than each of ``others``, by ``AIM``. Only the nearest rival
    counts, so the gradient moves ``a`` in and that rival out, not every object at once."""

    a: int
    others: tuple[int, ...]
    target: int | None = None
    point: tuple[float, float] | None = None
    farther: bool = False  # farther than each instead ('further from me than the glass')

    def moves(self) -> tuple[int, ...]:
        return (self.a, *self.others)

    def _far(self, x: np.ndarray, sizes: np.ndarray, i: int) -> np.ndarray:
        if self.target is not None:
            depth, _ = geometry.separation(sizes[i], x[:, i], sizes[self.target],
                                           x[:, self.target])
            return np.maximum(0.0, -depth)
        return np.hypot(*(x[:, i, :2] - np.asarray(self.point)).T)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        if not self.others:
            return np.zeros(len(x))
        if self.farther:
            rival = np.max([self._far(x, sizes, o) for o in self.others], axis=0)
            return np.maximum(0.0, rival - self._far(x, sizes, self.a) + AIM)
        rival = np.min([self._far(x, sizes, o) for o in self.others], axis=0)
        return np.maximum(0.0, self._far(x, sizes, self.a) - rival + AIM)


@dataclass(frozen=True)
class BeyondTerm:
    """Object ``a``'s centre further toward ``direction`` (a unit vector of the table) than
    each of ``others``', by ``AIM``: 'the furthest back of anything'. Only the furthest
    rival counts, so the gradient moves ``a`` out and that rival in."""

    a: int
    others: tuple[int, ...]
    direction: tuple[float, float]
    least: float = 0.0  # a measure said: at least this much further ('15 cm further back')
    most: float | None = None  # and at most this much ('about 15 cm': half to 1.5 times)

    def moves(self) -> tuple[int, ...]:
        return (self.a, *self.others)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        if not self.others:
            return np.zeros(len(x))
        along = x[:, :, :2] @ np.asarray(self.direction)
        rival = along[:, list(self.others)].max(axis=1)
        out = np.maximum(0.0, rival - along[:, self.a] + self.least + AIM)
        if self.most is not None:  # no further than the measure allows past the nearest
            near = along[:, list(self.others)].min(axis=1)
            out = out + np.maximum(0.0, along[:, self.a] - near - self.most)
        return out


@dataclass(frozen=True)
class ShiftTerm:
    """Object ``a`` moved at least ``least`` from ``start`` toward ``direction`` (a unit
    vector), or, with ``point``, that much nearer ``point`` than ``start`` was."""

    a: int
    start: tuple[float, float]
    least: float
    direction: tuple[float, float] | None = None
    point: tuple[float, float] | None = None
    most: float | None = None  # a measured move's upper bound ('about 30 cm to the right')

    def moves(self) -> tuple[int, ...]:
        return (self.a,)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        start = np.asarray(self.start)
        if self.point is not None:
            p = np.asarray(self.point)
            moved = np.linalg.norm(start - p) - np.hypot(*(x[:, self.a, :2] - p).T)
        else:
            moved = (x[:, self.a, :2] - start) @ np.asarray(self.direction)
        over = 0.0 if self.most is None else np.maximum(0.0, moved - self.most)
        return np.maximum(0.0, self.least - moved) + over


#: How hard ``TurnTerm`` tips a thing lying a quarter turn from the angle asked (below 1, so
#: the term stays >= 0).
TIP = 0.25


@dataclass(frozen=True)
class TurnTerm:
    """Object ``a`` at angle ``angle`` or half a turn from it (radians): how far its angle is
    off, as the sine of the difference, so the pull is toward the nearer of the two (``TIP``
    tips a thing a quarter turn off, where that pull is flat)."""

    a: int
    angle: float

    def moves(self) -> tuple[int, ...]:
        return ()

    def turns(self) -> tuple[int, ...]:
        return (self.a,)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        # |sin| alone is flat at a quarter turn off, where a thing the family laid square
        # starts (a central difference there is zero): the sin(2 off) part tips it there
        # and is 0 wherever |sin| is (0 at the angle and half a turn from it, > 0 between)
        off = x[:, self.a, 2] - self.angle
        return np.abs(np.sin(off)) + TIP / 2 * np.sin(2 * off)


@dataclass(frozen=True)
class PatchTerm:
    """A patch of the table kept clear ("an empty bit in the middle, 50cm across"): every
    footprint of ``objects`` outside one of ``boxes`` ``(x0, y0, x1, y1)`` (the patch where
    it was said and moved some way along its edge or from the centre), by ``AIM``. Its
    violation is, for the box that needs least, the sum of how far each footprint reaches
    in along its shorter way out: the layout may leave any of them clear."""

    objects: tuple[int, ...]
    boxes: tuple[tuple[float, float, float, float], ...]

    def moves(self) -> tuple[int, ...]:
        return self.objects

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        idx = list(self.objects)
        hx, hy = geometry.half_sides(sizes[idx], x[:, idx, 2])
        cx, cy = x[:, idx, 0], x[:, idx, 1]
        best = np.full(len(x), np.inf)
        for x0, y0, x1, y1 in self.boxes:
            into_x = np.minimum(cx + hx - x0, x1 - (cx - hx)) + AIM
            into_y = np.minimum(cy + hy - y0, y1 - (cy - hy)) + AIM
            best = np.minimum(best, np.maximum(0.0, np.minimum(into_x, into_y)).sum(1))
        return best


@dataclass(frozen=True)
class LineTerm:
    """Footprints of ``objects`` off a line across the table ("keep everything off that
    join"): ``axis`` 0, the line x = ``at`` running front to back; 1, y = ``at`` running
    across. Each footprint's violation is how far it reaches across the line on its shorter
    side, by ``AIM``."""

    objects: tuple[int, ...]
    axis: int
    at: float

    def moves(self) -> tuple[int, ...]:
        return self.objects

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        idx = list(self.objects)
        half = geometry.half_sides(sizes[idx], x[:, idx, 2])[self.axis]
        c = x[:, idx, self.axis]
        across = np.minimum(c + half - self.at, self.at - (c - half)) + AIM
        return np.maximum(0.0, across).sum(1)


@dataclass(frozen=True)
class LevelTerm:
    """The centres of ``objects`` at one depth as the speaker sees it ("their middles all
    level"): along ``axis`` (1: y, a speaker at the front or back; 0: x, at an end), each
    centre within ``LEVEL`` of the others' middle, by ``AIM``."""

    objects: tuple[int, ...]
    axis: int

    def moves(self) -> tuple[int, ...]:
        return self.objects

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        from setitup.wishes import LEVEL

        c = x[:, list(self.objects), self.axis]
        mid = 0.5 * (c.max(1) + c.min(1))
        off = np.abs(c - mid[:, None]) - max(0.0, LEVEL / 2 - AIM)
        return np.maximum(0.0, off).sum(1)


@dataclass(frozen=True)
class MidwayTerm:
    """Object ``a``'s centre halfway along table axis ``axis`` (0: x, 1: y), within
    ``MIDWAY`` of the middle by ``AIM`` ("about halfway between front and back")."""

    a: int
    axis: int
    at: float = 0.5  # the fraction of the way, from the axis's low end (``from_high``: high)
    from_high: bool = False

    def moves(self) -> tuple[int, ...]:
        return (self.a,)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        from setitup.wishes import MIDWAY

        extent = (table.length, table.depth)[self.axis]
        aim = (1 - self.at if self.from_high else self.at) * extent
        return np.maximum(0.0, np.abs(x[:, self.a, self.axis] - aim) - (MIDWAY - AIM))


@dataclass(frozen=True)
class InTheWayTerm:
    """Object ``a`` not standing in front of (``sign`` -1) or behind (+1) object ``b`` as
    the speaker sees it (``right``, ``forward``: their table vectors; for left and right of
    it, the two swapped): where it is on that side, its footprint's overlap with ``b``'s
    across that way, by ``AIM`` ("nothing straight in front of the mirror"); the gradient
    moves it aside."""

    a: int
    b: int
    right: tuple[float, float]
    forward: tuple[float, float]
    sign: int

    def moves(self) -> tuple[int, ...]:
        return (self.a,)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        right, forward = np.asarray(self.right), np.asarray(self.forward)
        d = x[:, self.a, :2] - x[:, self.b, :2]
        ha = geometry.half_extents(sizes[self.a], x[:, self.a, 2]) @ np.abs(right)
        hb = geometry.half_extents(sizes[self.b], x[:, self.b, 2]) @ np.abs(right)
        overlap = ha + hb - np.abs(d @ right) + AIM
        return np.where(self.sign * (d @ forward) > 0, np.maximum(0.0, overlap), 0.0)


@dataclass(frozen=True)
class OffsetTerm:
    """Object ``a``'s centre between ``low`` and ``high`` along ``direction`` (a unit vector
    of the table) from the table's centre, or from object ``b``'s centre ("about 25 cm left
    of center"), by ``AIM``."""

    a: int
    direction: tuple[float, float]
    low: float
    high: float
    b: int | None = None

    def moves(self) -> tuple[int, ...]:
        return (self.a,)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        origin = x[:, self.b, :2] if self.b is not None else np.array(
            [table.length / 2, table.depth / 2])
        d = (x[:, self.a, :2] - origin) @ np.asarray(self.direction)
        return np.maximum(0.0, self.low + AIM - d) + np.maximum(0.0, d - (self.high - AIM))


@dataclass(frozen=True)
class EndOfTerm:
    """Object ``a`` at an end of ``holder`` along table axis ``axis``: its outer side within
    ``END_AIM`` of the holder's end, toward ``sign`` (+1: the axis's way, -1: against it;
    0: whichever end it is nearer) ("the keys at one end of the tray")."""

    a: int
    holder: int
    axis: int
    sign: int = 0

    def moves(self) -> tuple[int, ...]:
        return (self.a, self.holder)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        mine = geometry.half_sides(sizes[self.a], x[:, self.a, 2])[self.axis]
        its = geometry.half_sides(sizes[self.holder], x[:, self.holder, 2])[self.axis]
        d = x[:, self.a, self.axis] - x[:, self.holder, self.axis]
        sign = self.sign or np.where(d >= 0, 1.0, -1.0)
        return np.maximum(0.0, its - mine - END_AIM - sign * d)


@dataclass(frozen=True)
class EvenTerm:
    """Object ``a``'s outer side toward ``sign`` along table axis ``axis`` at one line with
    ``b``'s, within ``EVEN`` by ``AIM`` ("its far side level with the far edge of the
    plate")."""

    a: int
    b: int
    axis: int
    sign: int

    def moves(self) -> tuple[int, ...]:
        return (self.a, self.b)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        from setitup.wishes import EVEN

        def reach(i: int) -> np.ndarray:
            half = geometry.half_sides(sizes[i], x[:, i, 2])[self.axis]
            return self.sign * x[:, i, self.axis] + half

        return np.maximum(0.0, np.abs(reach(self.a) - reach(self.b)) - (EVEN - AIM))


@dataclass(frozen=True)
class HalfwayTerm:
    """Object ``a`` between ``b`` and ``c`` (its centre part of the way along the line joining
    theirs, near it, on neither) with its footprint gaps to the two the same, within
    ``EVEN_GAPS`` by ``AIM`` ("exactly halfway between the keyboard and the monitor")."""

    a: int
    b: int
    c: int

    def moves(self) -> tuple[int, ...]:
        return (self.a, self.b, self.c)

    def violation(self, x: np.ndarray, sizes: np.ndarray, table: Table) -> np.ndarray:
        from setitup.wishes import EVEN_GAPS

        def depth(i: int) -> np.ndarray:  # > 0: the footprints overlap
            return geometry.separation(sizes[self.a], x[:, self.a], sizes[i], x[:, i])[0]

        p, q, o = x[:, self.b, :2], x[:, self.c, :2], x[:, self.a, :2]
        d = q - p
        length = np.maximum(np.linalg.norm(d, axis=-1), 1e-9)
        along = np.einsum("nd,nd->n", o - p, d) / length  # how far along the line, from b
        off = np.abs(d[:, 0] * (o - p)[:, 1] - d[:, 1] * (o - p)[:, 0]) / length
        between = np.maximum(0.0, AIM - along) + np.maximum(0.0, along - length + AIM) + \
            np.maximum(0.0, off - 0.5 * length + AIM)
        gaps = np.abs(np.maximum(0.0, -depth(self.b)) - np.maximum(0.0, -depth(self.c)))
        return between + np.maximum(0.0, depth(self.b)) + np.maximum(0.0, depth(self.c)) + \
            np.maximum(0.0, gaps - (EVEN_GAPS - AIM))


#: How far from its holder's end a thing put at that end may keep its outer side, aimed at
#: (table units, under 2 cm).
END_AIM = 0.05


def energy_grad(terms: tuple[WishTerm, ...], x: np.ndarray, sizes: np.ndarray, table: Table,
                weight: float, step: float) -> tuple[np.ndarray, np.ndarray]:
    """``(C,)`` the weighted sum of the terms' violations and ``(C, N, 3)`` its gradient by
    central differences (``step``) in the positions of each term's objects: one violation
    call per term, the poses as they are and each position (or, for a term that ``turns``
    an object, its angle) bumped up and down."""
    energy = np.zeros(len(x))
    grad = np.zeros_like(x)
    c = len(x)
    for term in terms:
        moves = [(obj, axis) for obj in term.moves() for axis in (0, 1)] + [
            (obj, 2) for obj in getattr(term, "turns", tuple)()]
        batch = np.repeat(x[None], 1 + 2 * len(moves), axis=0)
        for k, (obj, axis) in enumerate(moves):
            batch[1 + 2 * k, :, obj, axis] += step
            batch[2 + 2 * k, :, obj, axis] -= step
        out = term.violation(batch.reshape(-1, *x.shape[1:]), sizes, table).reshape(-1, c)
        energy += weight * out[0]
        for k, (obj, axis) in enumerate(moves):
            grad[:, obj, axis] += weight * (out[1 + 2 * k] - out[2 + 2 * k]) / (2 * step)
    return energy, grad


# -- the wishes' terms -------------------------------------------------------------------------

def terms_of(wishes, scene: Scene, stacked: set[tuple[str, str]] = frozenset()
             ) -> tuple[WishTerm, ...]:
    """The terms of the plan's ``wishes`` (``setitup.wishes.WishPredicate``) on ``scene``'s
    objects; ``stacked``: (upper, lower) pairs the plan stacks, which a superlative of
    nearness leaves out (what stands on the target is not "nearer" than the thing asked).
    A negated wish, or one whose objects the scene lacks, gives none."""
    from setitup.wishes import NEAR

    index = {n: i for i, n in enumerate(scene.names)}
    table = scene.table
    near = NEAR * min(table.length, table.depth)
    out: list[WishTerm] = []
    for w in wishes:
        if not all(o in index for o in (*w.objects, *w.targets)):
            continue
        if w.negated and w.kind in ("front", "behind", "left", "right") and w.targets:
            right, forward = _directions(w.frame)  # 'nothing straight in front of it'
            if w.kind in ("left", "right"):  # 'the table to the left of my plate clear'
                right, forward = forward, right
            out += [InTheWayTerm(index[o], index[t], (float(right[0]), float(right[1])),
                                 (float(forward[0]), float(forward[1])),
                                 -1 if w.kind in ("front", "left") else 1)
                    for o in w.objects for t in w.targets if o != t and (o, t) not in stacked
                    and (t, o) not in stacked]
            continue
        if w.negated:
            continue
        objs = [index[o] for o in w.objects]
        kind, detail = w.kind, w.detail
        if kind == "relation" and len(objs) == 2 and {"at_least", "at_most"} & set(detail):
            out.append(DistanceTerm(objs[0], objs[1], at_most=detail.get("at_most"),
                                    at_least=detail.get("at_least")))  # 'away_from(a, b, 0.4)'
        elif kind == "distance":
            out += _distance(w, objs, index, scene)
        elif kind == "between" and detail.get("halfway") and len(w.targets) >= 2:
            b, c = index[w.targets[0]], index[w.targets[1]]  # 'the same gap in front as behind'
            out += [HalfwayTerm(o, b, c) for o in objs if o not in (b, c)]
        elif kind == "turned":
            out += [_turn(o, w.detail.get("axis", "quarter"), scene) for o in objs]
        elif kind == "clear_edges":
            least = float(detail.get("at_least", near))
            out += [DistanceTerm(o, edge=e, at_least=least + AIM) for o in objs for e in range(4)]
        elif kind == "edge":
            e = ("left", "right", "front", "back").index(detail.get("table_edge", "front"))
            from setitup.wishes import FLUSH

            most = FLUSH if detail.get("flush") else near  # 'right back against the edge'
            out += [DistanceTerm(o, edge=e, at_most=max(0.0, most - AIM)) for o in objs]
        elif kind in ("next", "away") and len(w.targets) == len(w.objects):
            for o, t in zip(w.objects, w.targets, strict=True):
                if kind == "next":
                    from setitup.wishes import SNUG

                    bound = SNUG if detail.get("snug") else near
                    out.append(DistanceTerm(index[o], index[t], at_most=max(0.0, bound - AIM)))
                else:
                    least = near if detail.get("asked") == "next" else 2 * near
                    out.append(DistanceTerm(index[o], index[t], at_least=least + AIM))
        elif kind in ("left", "right", "front", "behind") and detail.get("snug") and w.targets:
            from setitup.wishes import SNUG  # 'snug against its front': that side, touching

            targets = w.targets if len(w.targets) == len(w.objects) else w.targets[:1] * len(
                w.objects)
            out += [DistanceTerm(index[o], index[t], at_most=max(0.0, SNUG - AIM))
                    for o, t in zip(w.objects, targets, strict=True) if t in index]
        elif kind in ("half", "corner", "fraction", "end"):
            out += _regions(w, objs, scene)
            if kind == "corner" and detail.get("flush"):  # 'touching both edges'
                from setitup.wishes import EDGES, FLUSH, table_edge

                out += [DistanceTerm(o, edge=EDGES.index(table_edge(side, w.frame)),
                                     at_most=max(0.0, FLUSH - AIM)) for o in objs
                        for side in (detail.get("lr"), detail.get("fb")) if side]
        elif kind == "nearest" and objs:
            out += _nearest(w, objs[0], index, stacked)
        elif kind == "clear_region" and detail.get("region") == "patch":
            from setitup.wishes import patch_boxes

            out.append(PatchTerm(tuple(objs), tuple(patch_boxes(
                detail, scene.table.length, scene.table.depth, steps=5))))
        elif kind == "clear_region" and detail.get("region") == "line":
            axis = 0 if detail.get("axis", "depth") == "depth" else 1
            out.append(LineTerm(tuple(objs), axis, (table.length if axis == 0 else
                                                    table.depth) / 2))
        elif kind == "clear_region" and detail.get("region") in ("end", "corner"):
            out += _kept_clear(w, objs, scene)
        elif kind == "extreme" and objs:
            out += _beyond(w, objs[0], index, stacked)
        elif kind == "beyond" and objs and w.targets:
            out += _compared(w, objs[0], index)
        elif kind == "stay" and detail.get("from"):  # kept where the family puts it
            from setitup.wishes import STAY

            out += [DistanceTerm(index[o], point=tuple(map(float, start)),
                                 at_most=max(0.0, STAY - AIM))
                    for o, start in detail["from"].items() if o in index]
        elif kind in ("instead", "swap") and detail.get("from"):  # in the other's place
            out += _in_place_of(w, index)
        elif kind == "shift" and detail.get("from"):
            out += _shift(w, index, scene)
        elif kind == "end_of" and w.targets:
            from setitup.wishes import end_axis

            holder = index[w.targets[0]]
            size = scene.objects[holder].size
            axis, sign = end_axis(detail.get("side", ""), (float(size[0]), float(size[1])),
                                  *_directions(w.frame))
            out += [EndOfTerm(o, holder, axis, sign) for o in objs]
        elif kind == "even" and w.targets:
            from setitup.wishes import even_direction

            axis, sign = even_direction(detail.get("side", "front"), *_directions(w.frame))
            out += [EvenTerm(o, index[w.targets[0]], axis, sign) for o in objs
                    if o != index[w.targets[0]]]
        elif kind == "offset":
            from setitup.wishes import offset_anchor, offset_band

            sizes = {n: float(np.prod(scene.objects[index[n]].size)) for n in w.objects}
            anchor = index[offset_anchor(list(w.objects), sizes.__getitem__)]
            right, forward = _directions(w.frame)
            v = {"left": -right, "right": right, "front": -forward, "back": forward}[
                detail.get("side", "left")]
            low, high = offset_band(detail)
            out.append(OffsetTerm(anchor, (float(v[0]), float(v[1])), low, high,
                                  index[w.targets[0]] if w.targets else None))
        elif kind == "midway":
            right, forward = _directions(w.frame)
            depth = abs(forward[1]) >= abs(forward[0])
            axis = (1 if depth else 0) if detail.get("axis") == "depth" else (0 if depth else 1)
            way = forward if detail.get("axis") == "depth" else right  # speaker's way, table
            high = (way[axis] < 0) != (detail.get("from") in ("back", "right"))
            out += [MidwayTerm(o, axis, float(detail.get("at", 0.5)), bool(high)) for o in objs]
            if detail.get("table_edge"):
                from setitup.wishes import EDGES

                e = EDGES.index(detail["table_edge"])
                out += [DistanceTerm(o, edge=e, at_most=max(0.0, near - AIM)) for o in objs]
        elif kind == "row" and detail.get("lvl") and len(objs) >= 2:
            _right, forward = _directions(w.frame)
            out.append(LevelTerm(tuple(objs), 1 if abs(forward[1]) >= abs(forward[0]) else 0))
    return tuple(out)


def _turn(o: int, axis: str, scene: Scene) -> TurnTerm:
    """The angle that lays object ``o``'s long side along the axis asked."""
    from setitup.wishes import long_axis

    size = scene.objects[o].size
    along_x = float(size[0]) >= float(size[1])
    return TurnTerm(o, 0.0 if (long_axis(axis, size) == 0) == along_x else float(np.pi / 2))


def _distance(w, objs: list[int], index: dict[str, int], scene: Scene) -> list[WishTerm]:
    """A measured distance ('about' as half to one and a half times it), to an edge in the
    speaker's frame turned into the table's, between the objects, or to the targets."""
    from setitup.wishes import EDGES, table_edge

    about = w.detail.get("about")
    most = w.detail.get("at_most", None if about is None else 1.5 * about)
    least = w.detail.get("at_least", None if about is None else 0.5 * about)
    # aimed a little inside the bound, so a layout refined onto it holds it (10 cm asked,
    # not 9.9)
    most = None if most is None else max(0.0, most - AIM)
    least = None if least is None else least + AIM
    if w.detail.get("person"):  # 'within 50cm of me'
        places = w.people or ([w.frame] if w.frame else [])
        if not places:
            return []
        point = tuple(float(v) for v in places[0].point)
        return [DistanceTerm(o, point=point, at_most=most, at_least=least) for o in objs]
    if w.detail.get("point"):  # 'a foot clear of the very centre', '30 cm from that corner'
        from setitup.wishes import table_point

        point = table_point(w.detail, w.frame, float(scene.table.length),
                            float(scene.table.depth))
        return [DistanceTerm(o, point=point, footprint=True, at_most=most, at_least=least)
                for o in objs]
    edge = w.detail.get("edge")
    if edge:
        side = EDGES.index(table_edge(edge, w.frame))
        return [DistanceTerm(o, edge=side, at_most=most, at_least=least) for o in objs]
    if w.detail.get("apart"):
        return [DistanceTerm(a, b, at_most=most, at_least=least)
                for i, a in enumerate(objs) for b in objs[i + 1:]]
    return [DistanceTerm(a, index[t], at_most=most, at_least=least)
            for a in objs for t in w.targets if index[t] != a]


def _directions(frame) -> tuple[np.ndarray, np.ndarray]:
    """The speaker's right and forward as table vectors (no frame: the table's own)."""
    if frame is None:
        return np.array([1.0, 0.0]), np.array([0.0, 1.0])
    return frame.right, np.asarray(frame.forward, float)


def _regions(w, objs: list[int], scene: Scene) -> list[WishTerm]:
    """Halves, corners, outer fractions and named ends: each a centre beyond the line the
    wish's predicate draws (``wishes._half``, ``_corner``, ``_fraction``, ``_end``)."""
    from setitup.wishes import _SIDE, NEAR  # one table of side words for check and term

    W, D = float(scene.table.length), float(scene.table.depth)
    near = NEAR * min(W, D)
    sizes = [np.asarray(o.size[:2], float) for o in scene.objects]
    right, forward = _directions(w.frame)
    across, along = (D / 2, W / 2) if w.frame is not None and abs(w.frame.forward[0]) > 0.5 \
        else (W / 2, D / 2)
    axes = (right, forward)
    reach = (across, along)

    def toward(side: str | None, least: float) -> list[tuple[np.ndarray, float]]:
        if side not in _SIDE:
            return []
        axis, sign = _SIDE[side]
        return [(sign * axes[axis], least)]

    d, lines = w.detail, []
    if w.kind == "half" and d.get("wholly"):  # its whole footprint beyond the middle line
        side = d.get("half") or "left"
        return [CentreTerm(o, (float(v[0]), float(v[1])), _half_extent(v, sizes[o]) + AIM)
                for o in objs for v, _least in toward(side, 0.0)]
    if w.kind == "half":
        side = d.get("half") or "left"
        lines = toward(side, reach[_SIDE[side][0]] / 3 if d.get("far") else 0.0)
    elif w.kind == "corner":
        lines = toward(d.get("lr"), across / 2) + toward(d.get("fb"), along / 2)
    elif w.kind == "fraction" and d.get("fside") in _SIDE:
        side = d["fside"]
        part = {"third": 3, "quarter": 4, "fifth": 5}[d.get("part", "third")]
        lines = toward(side, reach[_SIDE[side][0]] * (1 - 2 / part))
    elif w.kind == "end" and d.get("side") in ("left", "right") and not d.get("from"):
        # a quarter of the length from the middle, on the side said (``wishes._end``)
        ((v, _least),) = toward(d["side"], 0.0)
        lines = [(v, W / 4 if abs(v[0]) > 0.5 else 0.0)]
    # a line beyond the centre, or for a thing too big for it as far in as it goes: within
    # NEAR of that edge (the predicates' own 'pushed to the edge')
    return [CentreTerm(o, (float(v[0]), float(v[1])), _beyond_line(
        least, _reach(v, W, D) - _half_extent(v, sizes[o]), near)) for o in objs
        for v, least in lines]


def _beyond_line(least: float, fit: float, near: float) -> float:
    """How far past the middle a region's term aims a centre: the line ``least`` by ``AIM``
    where the thing fits past it (``fit``: its centre's room to the edge), or, for a thing
    too big for that, as far in as it goes, within ``near`` of the edge."""
    if least <= 0:
        return least + AIM
    if least + AIM <= fit:
        return least + AIM
    return fit - near + AIM


def _in_place_of(w, index: dict[str, int]) -> list[WishTerm]:
    """Each object pulled to where the family puts the other (``wishes._instead``; a swap's
    two, each to the other's place)."""
    from setitup.wishes import INSTEAD

    start = w.detail["from"]
    if w.kind == "swap":
        pairs = list(zip(w.objects, w.objects[::-1], strict=True)) if len(w.objects) == 2 else []
    else:
        pairs = [(o, w.targets[0]) for o in w.objects] if w.targets else []
    return [DistanceTerm(index[o], point=tuple(map(float, start[other])),
                         at_most=max(0.0, INSTEAD - AIM))
            for o, other in pairs if o in index and other in start]


def _shift(w, index: dict[str, int], scene: Scene) -> list[WishTerm]:
    """Each object moved that way from where the family put it (``wishes._shift``)."""
    from setitup.wishes import least_move, most_move

    W, D = float(scene.table.length), float(scene.table.depth)
    right, forward = _directions(w.frame)
    least = least_move(w.detail, W, D) + AIM
    most = most_move(w.detail)
    most = None if most is None else max(least, most - AIM)
    way = w.detail.get("dir", "forward")
    out: list[WishTerm] = []
    for o, start in w.detail["from"].items():
        if o not in index:
            continue
        if way in ("closer", "centre"):
            p = (W / 2, D / 2) if way == "centre" else (
                tuple(w.frame.point) if w.frame else (W / 2, 0.0))
            out.append(ShiftTerm(index[o], tuple(start), least, point=tuple(map(float, p)),
                                 most=most))
        else:
            v = {"forward": -forward, "away": forward, "left": -right, "right": right}[way]
            out.append(ShiftTerm(index[o], tuple(start), least,
                                 direction=(float(v[0]), float(v[1])), most=most))
    return out


def _reach(v: np.ndarray, W: float, D: float) -> float:
    """Half the table's extent along the axis of ``v``."""
    return abs(v[0]) * W / 2 + abs(v[1]) * D / 2


def _half_extent(v: np.ndarray, size: np.ndarray) -> float:
    """Half an unturned footprint's extent along the axis of ``v``."""
    return abs(v[0]) * size[0] / 2 + abs(v[1]) * size[1] / 2


def _beyond(w, a: int, index: dict[str, int], stacked) -> list[WishTerm]:
    """Nothing else further toward the side than the object asked (``wishes._extreme``)."""
    from setitup.wishes import _SIDE

    names = {i: n for n, i in index.items()}
    axis, sign = _SIDE[w.detail.get("side") or "right"]
    v = sign * _directions(w.frame)[axis]
    others = tuple(i for i, n in names.items() if i != a and (n, names[a]) not in stacked
                   and (names[a], n) not in stacked)
    return [BeyondTerm(a, others, (float(v[0]), float(v[1])))]


def _kept_clear(w, objs: list[int], scene: Scene) -> list[WishTerm]:
    """An end or a corner kept clear: every footprint a third (an end) or a quarter (a
    corner) of the table's extent from that edge (``wishes._clear_region``)."""
    from setitup.wishes import EDGES, table_edge

    side = w.detail.get("half") or w.detail.get("side") or w.detail.get("lr") or \
        w.detail.get("fside")
    side = {"far": "back", "near": "front", "rear": "back"}.get(side or "", side)
    if side not in EDGES:
        return []
    edge = table_edge(side, w.frame)
    extent = scene.table.length if edge in ("left", "right") else scene.table.depth
    part = 3 if w.detail.get("region") == "end" else 4
    return [DistanceTerm(o, edge=EDGES.index(edge), at_least=extent / part + AIM) for o in objs]


def _compared(w, a: int, index: dict[str, int]) -> list[WishTerm]:
    """Further some way than each target (``wishes._beyond``)."""
    from setitup.wishes import _SIDE

    others = tuple(index[t] for t in w.targets if index[t] != a)
    way = w.detail.get("dir")
    if way in ("closer", "farther"):
        place = (w.people or [w.frame])[0]
        if place is None or not others:
            return []
        return [NearerTerm(a, others, point=tuple(place.point), farther=way == "farther")]
    if way not in _SIDE or not others:
        return []
    from setitup.wishes import beyond_by

    axis, sign = _SIDE[way]
    v = sign * _directions(w.frame)[axis]
    least, most = beyond_by(w.detail)
    return [BeyondTerm(a, others, (float(v[0]), float(v[1])), least,
                       None if most is None else max(least + AIM, most - AIM))]


def _nearest(w, a: int, index: dict[str, int], stacked) -> list[WishTerm]:
    """Nothing else nearer the target (or the speaker) than the object asked."""
    names = {i: n for n, i in index.items()}
    if w.targets:
        y = w.targets[0]
        than = w.detail.get("than")  # 'closer to the plate than the knife': that one
        others = tuple(i for i, n in names.items() if n not in (names[a], *w.targets)
                       and (n, y) not in stacked and (y, n) not in stacked
                       and (not than or n in than))
        return [NearerTerm(a, others, target=index[y])]
    places = w.people or ([w.frame] if w.frame else [])
    if not places:
        return []
    others = tuple(i for i in names if i != a)
    return [NearerTerm(a, others, point=tuple(places[0].point))]
