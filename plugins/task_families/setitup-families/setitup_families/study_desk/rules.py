"""Basic-functionality rules of a study desk, as checks on a posed scene.

The work devices (the keyboard if there is one, else laptops, else notepads) must be in front
of the user, within reach and unobstructed; monitors at the back, behind the input devices and
visible; the mouse and the pen on the dominant-hand side of what they work with; the drink on
the dominant side; books, lamp and everything else out of the work area (the strip between the
user and the work devices); the lamp at the back.
"""

from __future__ import annotations

import numpy as np

from setitup.plugin import (
    Catalog,
    RuleCheck,
    Scene,
    SceneObject,
    Seat,
    blockers,
    check,
    geometry,
    lateral_gap,
    reach,
)

from .params import StudyParameters

REACH_WORK = 0.65
WORK_LATERAL = 0.75
REACH_POINTER = 1.1
REACH_PEN = 1.1


def _category(catalog: Catalog, obj: SceneObject) -> str:
    found = catalog.find(obj.name) or catalog.find(obj.category)
    return found.category if found else obj.category


def _ext(obj: SceneObject) -> np.ndarray:
    return geometry.extents(np.array(obj.size), np.array(obj.pose.as_tuple()))


def functionality(scene: Scene, params: StudyParameters, catalog: Catalog) -> list[RuleCheck]:
    seat = Seat(params.seat.edge, params.seat.offset, scene.table, params.handedness)
    objs = scene.objects
    role = {o.name: catalog.role_of(o) for o in objs}
    cat = {o.name: _category(catalog, o) for o in objs}
    keyboards = [o for o in objs if role[o.name] == "input_device"]
    laptops = [o for o in objs if cat[o.name] == "laptop"]
    pads = [o for o in objs if role[o.name] == "io_device" and cat[o.name] != "laptop"]
    monitors = [o for o in objs if role[o.name] == "output_device"]
    work = keyboards or (laptops + pads)
    checks: list[RuleCheck] = []
    sign = seat.dominant_sign()
    for w in work:
        lateral = abs(seat.local(w.pose.as_tuple()[:2])[0])
        checks.append(check("work device within reach", reach(seat, w) <= REACH_WORK,
                            [w.name], f"{reach(seat, w):.2f}"))
        checks.append(check("work device in front of the user", lateral <= WORK_LATERAL,
                            [w.name], f"off-centre {lateral:.2f}"))
        blocking = blockers(scene, seat, w)
        checks.append(check("nothing between the user and the work device", not blocking,
                            [w.name, *blocking], ", ".join(blocking)))
    screens_ok = {o.name for o in keyboards + laptops + pads}
    for m in monitors:
        fwd = seat.local(m.pose.as_tuple()[:2])[1]
        behind = all(fwd > seat.local(k.pose.as_tuple()[:2])[1] for k in keyboards + laptops)
        checks.append(check("monitor at the back, behind the input devices",
                            fwd > scene.table.depth / 2 and behind, [m.name]))
        blocking = blockers(scene, seat, m, lambda o: o.name in screens_ok)
        checks.append(check("monitor visible from the seat", not blocking,
                            [m.name, *blocking], ", ".join(blocking)))
    for mouse in (o for o in objs if role[o.name] == "pointer"):
        host = (keyboards or laptops or [None])[0]
        if host is None:
            continue
        checks.append(check("mouse on the dominant-hand side",
                            lateral_gap(seat, mouse, host) * sign > 0, [mouse.name, host.name]))
        checks.append(check("mouse within reach", reach(seat, mouse) <= REACH_POINTER,
                            [mouse.name], f"{reach(seat, mouse):.2f}"))
    for pen in (o for o in objs if role[o.name] == "pen"):
        if not pads:
            continue
        host = max(pads, key=lambda p: seat.local(p.pose.as_tuple()[:2])[0] * sign)
        checks.append(check("pen on the dominant-hand side of the notepad",
                            lateral_gap(seat, pen, host) * sign > 0, [pen.name, host.name]))
        checks.append(check("pen within reach", reach(seat, pen) <= REACH_PEN, [pen.name]))
    zone = None
    if work:
        ext = np.array([_ext(w) for w in work])
        zone = np.array([ext[:, 0].min(), 0.0, ext[:, 2].max(), ext[:, 3].max()])
    for o in objs:
        r = role[o.name]
        if r == "drink":
            host = work[0] if work else None
            if host is not None:
                checks.append(check("drink on the dominant-hand side",
                                    lateral_gap(seat, o, host) * sign > 0, [o.name]))
        if r == "light":
            checks.append(check("lamp at the back of the desk",
                                seat.local(o.pose.as_tuple()[:2])[1] > scene.table.depth / 2,
                                [o.name]))
        if r in ("drink", "light", "reference", "other") and zone is not None:
            e = _ext(o)
            inside = e[0] < zone[2] and e[2] > zone[0] and e[1] < zone[3] and e[3] > zone[1]
            checks.append(check(f"{cat[o.name]} out of the work area", not inside, [o.name]))
    return checks
