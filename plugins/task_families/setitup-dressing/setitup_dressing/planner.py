"""The dressing-table rule planner: the paper's user-written sketch (appendix, "How Can New
Users Generate the Sketch?") instantiated in plain Python, no LLM.

Following the five examples: the mirror at the back in the middle; makeup in front of it within
reach, the main piece (a palette) centred and the small items beside it on the dominant side;
skincare in a cluster at the back on the non-dominant side, in the order listed (on a tray,
centred on it, when there is one);
perfumes at the back on the dominant side, ``sorted`` by width; hair tools at the front on the
dominant side; jewellery at the front on the non-dominant side with the accessories beside it.
"""

from __future__ import annotations

import itertools
from typing import Literal

from setitup.plugin import (
    Catalog,
    Plan,
    PlanBuilder,
    RuleContext,
    Scene,
    Seat,
    dominant_left,
    finish,
    natural_key,
    read_request,
)

from .params import DressingParameters

CLUSTERS = ("skincare", "makeup", "jewellery", "accessory", "hair", "fragrance")
# A role's objects are taken in the order the scene lists them (``scene_order``): where nothing
# else decides (the skincare bottles, the makeup beside its main piece), things stand left to
# right (or outward from the main piece) in the order a person gave them, as in every example
# and dev layout with two or more skincare or makeup items (alphabetical order put the
# cleanser left of a moisturiser listed before it).


def infer_containers_count(scene: Scene, catalog: Catalog) -> list[str]:
    """The trays: each one can hold one cluster of small items."""
    return catalog.names_of(scene, "container", scene_order=True)


def infer_the_handedness(ctx: RuleContext) -> Literal["right", "left"]:
    return "left" if dominant_left(ctx.understanding, "groom") else "right"


def classify_into_clusters(scene: Scene, catalog: Catalog) -> dict[str, list[str]]:
    return {role: catalog.names_of(scene, role, scene_order=True) for role in CLUSTERS}


def arrange_the_mirror(mirrors: list[str], plan: PlanBuilder) -> None:
    """At the back, the first on the table's centreline (the middle, not merely the central
    half: a mirror a third of the way along is not "in the middle")."""
    for i, m in enumerate(mirrors):
        plan.add("near_back_edge", m)
        plan.add("on_vertical_centreline" if i == 0 else "central_column", m)


def join_the_back_row(mirrors: list[str], row: list[str], side: str, plan: PlanBuilder,
                      tray: str | None = None) -> None:
    """The authors' dressing tables (all five examples) have one row along the back: the
    skincare (or its tray) on one side of the mirror, the fragrances on the other, the bottles'
    bases level with the mirror's and the nearest of each side (``row`` runs left to right)
    immediately beside it."""
    if not mirrors:
        return
    mirror = mirrors[0]
    beside = tray
    if beside is None and row:
        beside = row[-1] if side == "left" else row[0]
    if beside is not None:
        plan.add(f"{side}_of", beside, mirror)
    for item in row:
        plan.add("horizontally_aligned", mirror, item)


def arrange_skincare_items(items: list[str], trays: list[str], sizes: dict, weak: str,
                           plan: PlanBuilder) -> list[str]:
    """At the back on the non-dominant side; on the first tray while they fit on it.
    Returns the items standing loose (in the back row), left to right."""
    tray = trays[0] if trays else None
    if tray:
        plan.add("back_half", tray)
        plan.add(f"{weak}_half", tray)
    room = 0.7 * sizes[tray][0] * sizes[tray][1] if tray else 0.0
    loose, on_tray = [], []
    for item in items:
        area = sizes[item][0] * sizes[item][1]
        if tray and area <= room:
            on_tray.append(item)
            room -= area
        else:
            loose.append(item)
    if tray:
        # Centred on the tray, as the examples' and dev layouts' skincare on a tray is.
        plan.row_on(on_tray, tray, sizes, centred=True)
    for item in loose:
        plan.add("back_half", item)
        plan.add(f"{weak}_half", item)
    for a, b in itertools.pairwise(loose):
        plan.add("left_of", a, b)
        plan.add("horizontally_aligned", a, b)
    return loose


def arrange_makeup_items(items: list[str], mirrors: list[str], sizes: dict, strong: str,
                         seat: Seat, plan: PlanBuilder) -> None:
    """The largest piece in front of the mirror; the rest beside it, on the dominant side;
    all of it in the middle of the table (central row and column), as every example with
    makeup has it."""
    if not items:
        return
    main = max(items, key=lambda n: sizes[n][0] * sizes[n][1])
    plan.add("front_half", main)
    plan.add("central_column", main)
    plan.add("central_row", main)
    for m in mirrors[:1]:
        plan.add("vertically_aligned", m, main)
    previous = main
    for item in [i for i in items if i != main]:
        plan.add("front_half", item)
        plan.add("central_row", item)
        plan.add("central_column", item)
        plan.beside(item, previous, strong, seat)
        previous = item


def arrange_fragrance_items(items: list[str], sizes: dict, strong: str,
                            plan: PlanBuilder) -> list[str]:
    """At the back on the dominant side, sorted by width (narrowest on the left). Returns
    them left to right."""
    ordered = sorted(items, key=lambda n: (sizes[n][0], natural_key(n)))
    for item in ordered:
        plan.add("near_back_edge", item)
        plan.add(f"{strong}_half", item)
    if len(ordered) >= 3:
        plan.add("sorted", *ordered)
    elif len(ordered) == 2:
        plan.add("left_of", *ordered)
        plan.add("horizontally_aligned", *ordered)
    return ordered


def arrange_hair_items(items: list[str], sizes: dict, strong: str, seat: Seat,
                       plan: PlanBuilder) -> None:
    """At the front edge on the dominant side (every example with hair tools), level with
    each other, at the dominant end of the front row: the slimmest by the dominant side's
    edge and each next one beside it towards the middle (the examples' hairbrush by the
    edge, the hair dryer inside it)."""
    weak = "left" if strong == "right" else "right"
    ordered = sorted(items, key=lambda n: (sizes[n][0], natural_key(n)))
    for item in ordered:
        plan.add("front_half", item)
        plan.add(f"{strong}_half", item)
        plan.add("near_front_edge", item)
    if ordered:
        plan.add(f"near_{strong}_edge", ordered[0])
    for a, b in itertools.pairwise(ordered):
        plan.beside(b, a, weak, seat)
        plan.add("horizontally_aligned", a, b)


def arrange_jewelry_items(items: list[str], weak: str, plan: PlanBuilder) -> None:
    for item in items:
        plan.add("front_half", item)
        plan.add(f"{weak}_half", item)
    if items:
        plan.add(f"near_{weak}_edge", items[0])


def arrange_accessory_items(items: list[str], jewels: list[str], strong: str, weak: str,
                            seat: Seat, plan: PlanBuilder) -> None:
    """Beside the jewellery, towards the middle (the paper's example of a between-cluster
    rule: jewellery and accessories are placed adjacent to each other)."""
    previous = jewels[-1] if jewels else None
    for item in items:
        plan.add("front_half", item)
        if previous:
            plan.beside(item, previous, strong, seat)
        else:
            plan.add(f"{weak}_half", item)
        previous = item


def dressing_table_layout(instruction: str, scene: Scene, catalog: Catalog) -> Plan:
    ctx = read_request(instruction, scene, catalog, max_people=1)
    scene, catalog = ctx.scene, ctx.catalog
    params = _parameters(ctx)
    seat = Seat("front", scene.table.length / 2, scene.table, params.handedness)
    strong = params.handedness
    weak = "left" if strong == "right" else "right"
    sizes = {o.name: o.size for o in scene.objects}
    plan = PlanBuilder("dressing_table", instruction)
    plan.note(f"{params.handedness}-handed user at the front edge, facing the mirror")
    trays = infer_containers_count(scene, catalog)
    clusters = classify_into_clusters(scene, catalog)
    mirrors = catalog.names_of(scene, "mirror", scene_order=True)
    arrange_the_mirror(mirrors, plan)
    loose = arrange_skincare_items(clusters["skincare"], trays, sizes, weak, plan)
    arrange_makeup_items(clusters["makeup"], mirrors, sizes, strong, seat, plan)
    fragrances = arrange_fragrance_items(clusters["fragrance"], sizes, strong, plan)
    join_the_back_row(mirrors, loose, weak, plan,
                      tray=trays[0] if trays and clusters["skincare"] else None)
    join_the_back_row(mirrors, fragrances, strong, plan)
    arrange_hair_items(clusters["hair"], sizes, strong, seat, plan)
    arrange_jewelry_items(clusters["jewellery"], weak, plan)
    arrange_accessory_items(clusters["accessory"], clusters["jewellery"], strong, weak, seat,
                            plan)
    for o in scene.objects:  # what no rule places: at the back, out of the way
        if o.name not in plan.placed():
            plan.add("back_half", o.name)
            plan.add(f"{weak}_half", o.name)
            if catalog.role_of(o) == "other" and catalog.find(o.name) is None:
                plan.fallback.append(o.name)
    return finish(plan, ctx, seat, [seat], strong)


def _parameters(ctx: RuleContext) -> DressingParameters:
    return DressingParameters(handedness=infer_the_handedness(ctx))


def parameters(instruction: str, scene: Scene, catalog: Catalog) -> DressingParameters:
    return _parameters(read_request(instruction, scene, catalog, max_people=1))
