"""Basic-functionality rules of a coffee table, as checks on a posed scene.

Tidying: the tray within easy reach with the small things on it, magazines in one stack,
decorations in the middle. Activities: shared things in the middle of the table (reachable
from all sides), each participant's cup and plate within their reach, a work device or the
magazine being read in front of the user, unobstructed, with nothing else in the work area.
"""

from __future__ import annotations

import itertools

import numpy as np

from setitup.plugin import (
    Catalog,
    RuleCheck,
    Scene,
    SceneObject,
    Seat,
    assign,
    blockers,
    check,
    geometry,
    overlapping,
    reach,
)

from .params import CoffeeParameters

REACH_TRAY = 0.5
REACH_PERSONAL = 0.6
REACH_SHARED = 1.2  # a shared game or pot, from every seated participant
EDGE_CLEARANCE = 0.3  # party food keeps this far from every edge
REACH_WORK = 0.5
WORK_LATERAL = 0.5
ON_TRAY_TOL = 0.02  # an overhang this small still counts as on the tray (on_top_of's STACK_TOL)


def _ext(o: SceneObject) -> np.ndarray:
    return geometry.extents(np.array(o.size), np.array(o.pose.as_tuple()))


def functionality(scene: Scene, params: CoffeeParameters, catalog: Catalog
                  ) -> list[RuleCheck]:
    seats = [Seat(s.edge, s.offset, scene.table, params.handedness) for s in params.seats]
    objs = scene.objects
    role = {o.name: catalog.role_of(o) for o in objs}
    by = lambda *rs: [o for o in objs if role[o.name] in rs]  # noqa: E731
    checks: list[RuleCheck] = []
    trays, small, mags = by("storage"), by("small_item"), by("magazine")
    user = seats[0]
    if params.activity == "tidy":
        for t in trays[:1]:
            checks.append(check("tray within easy reach", reach(user, t) <= REACH_TRAY,
                                [t.name], f"{reach(user, t):.2f}"))
        for s in small:
            on_tray = any(geometry.contains(np.array(t.size), np.array(t.pose.as_tuple()),
                                            np.array(s.size), np.array(s.pose.as_tuple()),
                                            ON_TRAY_TOL)
                          for t in trays)
            checks.append(check("small item on the tray" if trays else "small item in reach",
                                on_tray if trays else reach(user, s) <= REACH_TRAY, [s.name]))
        for d in by("decoration"):
            y = d.pose.y
            checks.append(check("decoration in the middle band of the table",
                                scene.table.depth / 4 <= y <= 3 * scene.table.depth / 4,
                                [d.name]))
    if len(mags) > 1:
        stacked = all(overlapping(a, b) for a, b in itertools.pairwise(mags))
        checks.append(check("magazines in one stack (minimal space)", stacked,
                            [m.name for m in mags]))
    if params.activity == "party":
        t = scene.table
        for s in by("shared"):
            e = _ext(s)
            clear = min(e[0], e[1], t.length - e[2], t.depth - e[3])
            checks.append(check("shared food and drink in the middle, reachable from all sides",
                                clear >= EDGE_CLEARANCE, [s.name], f"clearance {clear:.2f}"))
    if params.activity in ("drinks", "game"):
        for s in by("shared", "game"):
            far = [str(i) for i, seat in enumerate(seats) if reach(seat, s) > REACH_SHARED]
            checks.append(check("shared item within reach of every participant", not far,
                                [s.name], ", ".join(far)))
    if params.activity in ("drinks", "game", "party"):
        for kind in ("cup", "plate"):
            items = by(kind)
            owner = assign(items, seats)
            for it in items:
                seat = seats[owner[it.name]]
                checks.append(check(f"each participant's {kind} within their reach",
                                    reach(seat, it) <= REACH_PERSONAL, [it.name],
                                    f"{reach(seat, it):.2f}"))
    work = by("device") if params.activity == "work" else (
        mags[:1] if params.activity == "read" else [])
    if params.activity == "read" and mags:
        work = [min(mags, key=lambda m: reach(user, m))]
    for w in work:
        lateral = abs(user.local(w.pose.as_tuple()[:2])[0])
        checks.append(check("work item in front of the user, within reach",
                            reach(user, w) <= REACH_WORK and lateral <= WORK_LATERAL,
                            [w.name], f"reach {reach(user, w):.2f}"))
        blocking = blockers(scene, user, w)
        checks.append(check("nothing between the user and the work item", not blocking,
                            [w.name, *blocking], ", ".join(blocking)))
        zone = _ext(w)
        zone[1] = 0.0
        for o in by("decoration", "magazine", "storage", "other"):
            if o.name == w.name or overlapping(o, w):
                continue
            e = _ext(o)
            inside = e[0] < zone[2] and e[2] > zone[0] and e[1] < zone[3] and e[3] > zone[1]
            checks.append(check("nothing else in the work area", not inside, [o.name]))
        for c in by("cup"):
            checks.append(check("cup within the user's reach", reach(user, c) <= REACH_PERSONAL,
                                [c.name], f"{reach(user, c):.2f}"))
    return checks
