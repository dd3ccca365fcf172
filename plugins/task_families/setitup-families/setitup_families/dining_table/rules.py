"""Basic-functionality rules of a dining table (the paper's evaluation), as checks.

General functions of the scene and the case's parameters (seats, diners' handedness and role):
items are given to diners by where they lie (nearest seat first, one each), then every diner
must have their main dish in front of them within reach and unobstructed, every one of their
items within reach and on the right hand side (forks and napkins on the non-dominant side;
knives, spoons, chopsticks and glasses on the dominant side; bowls on their plate), and every
shared dish must be within reach of all diners. The diners are tried on the seats in every
order and the best fit is scored, because an instruction rarely says who sits where.
"""

from __future__ import annotations

from itertools import permutations

from setitup.plugin import (
    Catalog,
    RuleCheck,
    Scene,
    Seat,
    assign,
    best_seating,
    blockers,
    check,
    lateral_gap,
    overlapping,
    reach,
)

from .params import CHILD_MAIN, DOMINANT, MAIN_ROLES, NON_DOMINANT, DiningParameters

REACH_DISH = 0.35  # the main dish's nearest point from the diner's seat
DISH_LATERAL = 0.45  # how far the main dish may sit to the side of the diner
REACH_ITEM = 0.75  # cutlery, napkin, glass
REACH_SHARED = 1.1  # shared dishes, from every diner


def functionality(scene: Scene, params: DiningParameters, catalog: Catalog) -> list[RuleCheck]:
    seatings = []
    for order in permutations(range(len(params.diners)), min(len(params.diners),
                                                              len(params.seats))):
        seats = []
        for seat_spec, d in zip(params.seats, order, strict=False):
            diner = params.diners[d]
            seats.append(Seat(seat_spec.edge, seat_spec.offset, scene.table, diner.handedness,
                              "child" if diner.role == "child" else f"diner_{len(seats) + 1}"))
        seatings.append(seats)
    return best_seating(seatings, lambda seats: _evaluate(scene, seats, catalog))


def _evaluate(scene: Scene, seats: list[Seat], catalog: Catalog) -> list[RuleCheck]:
    objects = {o.name: o for o in scene.objects}
    roles = {o.name: catalog.role_of(o) for o in scene.objects}
    owner: dict[str, int] = {}
    for role in sorted(set(roles.values())):
        if role in ("shared_dish", "other"):
            continue
        items = [objects[n] for n, r in roles.items() if r == role]
        child = role.startswith("child_")
        eligible = [s for s in seats if (s.label == "child") == child] and (
            lambda s, c=child: (s.label == "child") == c)
        owner |= assign(items, seats, eligible or (lambda s: True))
    checks: list[RuleCheck] = []
    for i, seat in enumerate(seats):
        mine = [n for n, k in owner.items() if k == i]
        main_roles = CHILD_MAIN if seat.label == "child" else MAIN_ROLES
        dish = next((n for r in main_roles for n in sorted(mine) if roles[n] == r), None)
        who = f"{seat.label} ({seat.edge} edge)"
        if dish is None:
            checks.append(check("every diner has a dish", False, [], f"{who} has none"))
            continue
        d = objects[dish]
        lateral = abs(seat.local(d.pose.as_tuple()[:2])[0])
        checks.append(check("main dish in front of the diner, within reach",
                            reach(seat, d) <= REACH_DISH and lateral <= DISH_LATERAL, [dish],
                            f"{who}: reach {reach(seat, d):.2f}, off-centre {lateral:.2f}"))
        blocking = blockers(scene, seat, d, lambda o, mine=mine: o.name in mine)
        checks.append(check("nothing between the diner and their dish", not blocking,
                            [dish, *blocking], ", ".join(blocking)))
        for name in sorted(mine):
            if name == dish:
                continue
            obj, role = objects[name], roles[name]
            checks.append(check(f"{role} within the diner's reach",
                                reach(seat, obj) <= REACH_ITEM, [name],
                                f"{who}: {reach(seat, obj):.2f}"))
            if role in main_roles:
                checks.append(check(f"{role} on the diner's plate", overlapping(obj, d),
                                    [name, dish]))
                continue
            side = lateral_gap(seat, obj, d) * seat.dominant_sign()
            if role in NON_DOMINANT:
                checks.append(check(f"{role} on the non-dominant side of the dish", side < 0,
                                    [name, dish], f"{who} is {seat.handedness}-handed"))
            elif role in DOMINANT:
                checks.append(check(f"{role} on the dominant side of the dish", side > 0,
                                    [name, dish], f"{who} is {seat.handedness}-handed"))
    for name, role in roles.items():
        if role == "shared_dish":
            far = [s.label for s in seats if reach(s, objects[name]) > REACH_SHARED]
            checks.append(check("shared dish within reach of every diner", not far, [name],
                                ", ".join(far)))
    return checks
