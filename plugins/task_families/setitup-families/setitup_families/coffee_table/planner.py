"""The coffee-table rule planner: the paper's sketch instantiated by hand, in plain Python.

This is a hand-written rule program, not an LLM. With no activity asked for, the table is tidied
for storage and decoration: the tray at the front in the middle with keys, remote and glasses
on it, straight in front of the centrepiece, decorations in a row in the centre (the
centrepiece on both centrelines), magazines in one stack at the back; four or six of one kind
in two rows mirrored about both centrelines. For an activity
(party, tea or coffee for N, a board game, work on a laptop or tablet, reading) the activity's
objects take the middle or the front, each participant's cup and plate sit in front of them
(participants sit side by side on the sofa side, the front edge), storage goes to the back right
and decorations to the back in the middle, as the training examples do.
"""

from __future__ import annotations

import itertools
import re

from setitup.plugin import (
    Catalog,
    Plan,
    PlanBuilder,
    RuleContext,
    Scene,
    Seat,
    Table,
    dominant_left,
    finish,
    mentions,
    natural_key,
    read_request,
)

from ..grids import two_rows
from .params import Activity, CoffeeParameters, SeatSpec


def _without_table_name(instruction: str) -> str:
    """'coffee table' names the furniture, not a drink."""
    return re.sub(r"coffee[\s_-]*tables?", "table", instruction, flags=re.IGNORECASE)


def infer_main_activities(instruction: str, scene: Scene, catalog: Catalog) -> Activity:
    """'tidy' (the sketch's storage&decoration) unless an activity is asked for; give it the
    request's positive words (``RuleContext.text``) so a negated 'no party' triggers nothing.
    What comes 'with' the activity accompanies it ('read my book with a cup of tea' is
    reading), so the words outside 'with ...' phrases are read first."""
    instruction = _without_table_name(instruction)
    main = re.sub(r"\bwith\b[^,.;:!?]*", " ", instruction, flags=re.IGNORECASE)
    if main.strip() != instruction.strip():
        found = _activity(main)
        if found != "tidy":
            return found
    return _activity(instruction)


def _activity(instruction: str) -> Activity:
    if mentions(instruction, "party", "gathering", "guests over", "friends over", "snacks",
                "movie night", "celebration"):
        return "party"
    if mentions(instruction, "chess", "game", "board game", "cards", "play", "puzzle"):
        return "game"
    if mentions(instruction, "work", "working", "laptop", "ipad", "tablet", "notenotepad",
                "email", "emails", "type"):
        return "work"
    if mentions(instruction, "tea", "coffee", "cake", "drinks", "drink", "romantic", "date",
                "romance", "dessert"):
        return "drinks"
    # reading is said by its verb: a magazine named only to be moved ('the magazines in the
    # middle, still in one stack', 'the fan flips the magazine pages') is no one reading
    if mentions(instruction, "read", "reading"):
        return "read"
    return "tidy"


def infer_the_number_of_participants(ctx: RuleContext, activity: Activity, scene: Scene,
                                     catalog: Catalog) -> int:
    said = ctx.understanding.people_said
    instruction = ctx.text
    if mentions(instruction, "romantic", "date", "romance"):
        said = said or 2
    if said:
        return max(1, min(8, said))
    if activity == "party":
        return 4
    cups = len(catalog.names_of(scene, "cup"))
    if activity == "game":
        return max(2, cups)
    return max(1, cups) if activity == "drinks" else 1


def infer_participants_locations(activity: Activity, n: int, table: Table) -> list[Seat]:
    """A party gathers round the table; otherwise participants sit side by side on the sofa
    side (the front edge), evenly spaced."""
    if activity == "party":
        around = [Seat("front", table.length / 2, table), Seat("back", table.length / 2, table),
                  Seat("left", table.depth / 2, table), Seat("right", table.depth / 2, table)]
        return around[:max(n, 1)] if n <= 4 else around
    return [Seat("front", table.length * (i + 0.5) / n, table) for i in range(n)]


def extract_storage_and_decoration_objects(scene: Scene, catalog: Catalog
                                           ) -> tuple[list[str], list[str]]:
    return (catalog.names_of(scene, "storage", "small_item", "magazine"),
            catalog.names_of(scene, "decoration"))


def categorize_objects_by_usage(scene: Scene, catalog: Catalog
                                ) -> tuple[list[str], list[str], list[str]]:
    return (catalog.names_of(scene, "shared", "game"), catalog.names_of(scene, "cup", "plate",
                                                             "device"),
            catalog.names_of(scene, "other"))


def _storage_parts(storage: list[str], scene: Scene, catalog: Catalog):
    objects = {o.name: o for o in scene.objects}
    trays = [s for s in storage if catalog.role_of(objects[s]) == "storage"]
    small = [s for s in storage if catalog.role_of(objects[s]) == "small_item"]
    mags = [s for s in storage if catalog.role_of(objects[s]) == "magazine"]
    return trays, small, mags


def _stack(mags: list[str], plan: PlanBuilder) -> None:
    for upper, lower in zip(mags[1:], mags, strict=False):
        plan.add("on_top_of", upper, lower)


def _tray_and_items(trays, small, scene: Scene, plan: PlanBuilder, at_front: bool) -> None:
    """The small things in a row centred on the tray (or two rows). On a tray at the front,
    the (first) row at the table's front edge too: every reference layout with the tray at
    the front has the things on it towards the user, within 0.2 of the tray's front rim."""
    if not trays:
        return
    rows = plan.row_on(small, trays[0], {o.name: o.size for o in scene.objects}, centred=True)
    if at_front and rows:
        for item in rows[0]:
            plan.add("near_front_edge", item)


def _place_storage(storage, scene, catalog, plan, tray_at: tuple[str, str], loose: str,
                   magazines_at: tuple[str, str]) -> None:
    """The first tray where ``tray_at`` says, with the small things on it (or at ``loose``
    without a tray); the magazines stacked where ``magazines_at`` says."""
    trays, small, mags = _storage_parts(storage, scene, catalog)
    for t in trays[:1]:
        for region in tray_at:
            plan.add(region, t)
    _tray_and_items(trays, small, scene, plan, at_front="near_front_edge" in tray_at)
    if not trays:
        for s in small:
            plan.add(loose, s)
    for m in mags:
        for region in magazines_at:
            plan.add(region, m)
    _stack(mags, plan)


def locate_storage_objects_as_main_activities(storage, scene, catalog, plan) -> None:
    """Tray at the front in the middle with the small things on it; magazines stacked at the
    back left. The tray on the table's axis: every reference layout with the tray at the front
    has it at x = 1.5, and the central column alone let it stand 0.12 to the side."""
    _place_storage(storage, scene, catalog, plan,
                   ("near_front_edge", "central_column", "on_vertical_centreline"),
                   "near_front_edge", ("near_back_edge", "left_half"))


def _decoration_order(decorations: list[str]) -> list[str]:
    """A row, left to right: one vase or plant flanked by the others (candles), else the
    decorations in name order."""
    order = sorted(decorations, key=natural_key)
    pieces = [d for d in order if d.startswith(("vase", "plant"))]
    if len(pieces) != 1:
        return order
    rest = [d for d in order if d != pieces[0]]
    left, right = rest[0::2], rest[1::2]
    return list(reversed(left)) + pieces + right


def _at_the_centre(obj: str, plan: PlanBuilder) -> None:
    """At the very centre: ``centered_table`` allows 0.15 off it, the authors' layouts put
    the centrepiece within 0.1, so both centrelines pin it too."""
    plan.add("centered_table", obj)
    plan.add("on_vertical_centreline", obj)
    plan.add("on_horizontal_centreline", obj)


def _centrepiece(decorations: list[str]) -> str:
    row = _decoration_order(decorations)
    return row[(len(row) - 1) // 2]


def _decoration_row(decorations: list[str], plan: PlanBuilder, region: str) -> None:
    if not decorations:
        return
    row = _decoration_order(decorations)
    for d in row:
        plan.add(region, d)
    plan.add("central_column", _centrepiece(decorations))
    # The flanked centrepiece on the table's axis wherever the row stands (at the back when a
    # game takes the middle, too): every example with a vase between candles has it at 1.5.
    if len(row) % 2 == 1:
        plan.add("on_vertical_centreline", _centrepiece(decorations))
    if len(row) >= 3:
        plan.add("aligned_in_horizontal_line", *row)
    for a, b in itertools.pairwise(row):
        plan.add("left_of", a, b)
        plan.add("horizontally_aligned", a, b)


def locate_decoration_objects_as_main_activities(decorations, plan) -> None:
    """In a row across the middle of the table, the centrepiece at the centre."""
    _decoration_row(decorations, plan, "central_row")
    if decorations:
        _at_the_centre(_centrepiece(decorations), plan)


def locate_shared_objects(shared, scene, catalog, plan, centre_free: bool = True) -> None:
    """The shared things in the middle: one centred (unless the centre is taken:
    ``centre_free``); several spaced evenly (a grid for four or more of one kind, a row on the
    table's middle line otherwise), mirrored about the middle."""
    objects = {o.name: o for o in scene.objects}
    groups: dict[str, list[str]] = {}
    for s in shared:
        entry = catalog.find(s)
        groups.setdefault(entry.category if entry else s, []).append(s)
    for _kind, items in groups.items():
        for it in items:
            plan.add("central_row", it)
            if len(items) > 1:  # a group stays clear of the side edges too
                plan.add("central_column", it)
        if len(items) == 1:
            if centre_free and (len(groups) == 1
                                or catalog.role_of(objects[items[0]]) == "game"):
                _at_the_centre(items[0], plan)
            else:
                plan.add("central_column", items[0])
        elif len(items) >= 4 and any(len(items) % r == 0 and len(items) // r >= 2
                                     for r in range(2, len(items) // 2 + 1)):
            plan.add("regular_grid", *items)
            if len(items) % 2 == 0 and len(items) <= 6:
                two_rows(items, plan)  # everyone round the table reaches every one
                cols = len(items) // 2
                for row in (items[:cols], items[cols:]):
                    plan.add("vertical_symmetry_on_table", row[0], row[-1])
        elif len(items) >= 3:
            plan.add("aligned_in_horizontal_line", *items)
            plan.add("on_horizontal_centreline", items[len(items) // 2])
        else:
            a, b = items
            plan.add("horizontally_aligned", a, b)
            plan.add("vertical_symmetry_on_table", a, b)
            # The row on the table's middle line, as the authors' party tables have it: the
            # central band alone lets a large bowl stand within a hand of the front edge.
            plan.add("on_horizontal_centreline", a)


def locate_individual_objects(individual, seats, scene, catalog, plan,
                              centrepiece: str | None = None) -> None:
    """Each participant's plate and cup near the front edge in front of them (cup on the
    dominant side of the plate); a work device at the front in the middle, its cup beside."""
    objects = {o.name: o for o in scene.objects}
    devices = [i for i in individual if catalog.role_of(objects[i]) == "device"]
    cups = [i for i in individual if catalog.role_of(objects[i]) == "cup"]
    plates = [i for i in individual if catalog.role_of(objects[i]) == "plate"]
    for d in devices[:1]:
        plan.add("near_front_edge", d)
        plan.add("central_column", d)
        if centrepiece is not None:  # straight in front of the user: under the centrepiece
            plan.add("vertically_aligned", d, centrepiece)
    dominant = "right" if seats[0].handedness == "right" else "left"
    if devices and len(seats) == 1:
        for c in cups:
            plan.beside(c, devices[0], dominant, seats[0])
            plan.add("horizontally_aligned", c, devices[0])
        for p in plates:
            plan.beside(p, devices[0], "left" if dominant == "right" else "right", seats[0])
        return
    alone = len(seats) == 1
    for i, seat in enumerate(seats):
        mine_cups, mine_plates = cups[i::len(seats)], plates[i::len(seats)]
        for o in mine_cups + mine_plates:
            plan.near_own_edge(o, seat)
            plan.column(o, seat, alone)
        for p, c in zip(mine_plates, mine_cups, strict=False):
            plan.beside(c, p, dominant, seat)
            plan.add("horizontally_aligned", p, c)


def locate_storage_objects(storage, scene, catalog, plan) -> None:
    """Out of the activity's way: the tray (things on it) at the back right, magazines stacked
    at the back left."""
    _place_storage(storage, scene, catalog, plan, ("near_back_edge", "right_half"),
                   "back_half", ("near_back_edge", "near_left_edge"))


def locate_decoration_objects(decorations, plan, activity: Activity) -> str | None:
    """In a row in the central column: in the back half when the activity needs the middle
    (party, drinks, games); across the middle when it happens at the front (work, reading),
    the centrepiece then at the centre of the table, returned as the work item's anchor."""
    middle_free = activity in ("work", "read")
    _decoration_row(decorations, plan, "central_row" if middle_free else "back_half")
    if middle_free and decorations:
        _at_the_centre(_centrepiece(decorations), plan)
        return _centrepiece(decorations)
    return None


def locate_remaining_objects(remaining, scene, catalog, plan) -> None:
    """Anything else near the front edge in the middle, out of the shared area (the party
    example's ashtray); objects the catalog does not know are listed as fallbacks."""
    for r in remaining:
        plan.add("near_front_edge", r)
        plan.add("central_column", r)
        if catalog.find(r) is None:
            plan.fallback.append(r)


def coffee_table_layout(instruction: str, scene: Scene, catalog: Catalog) -> Plan:
    ctx = read_request(instruction, scene, catalog, max_people=8)
    scene, catalog = ctx.scene, ctx.catalog
    plan = PlanBuilder("coffee_table", instruction)
    params = _parameters(ctx, scene, catalog)
    seats = [Seat(s.edge, s.offset, scene.table, params.handedness) for s in params.seats]
    ctx.understanding.topics = [params.activity]
    plan.note(f"activity {params.activity}, {params.participants} participant(s)")
    built = _coffee_relations(plan, params, seats, scene, catalog)
    objects = {o.name: o for o in ctx.scene.objects}
    cups = [o for o in sorted(objects, key=natural_key)
            if ctx.catalog.role_of(objects[o]) == "cup"]
    mine = [cups[i::len(seats)][0] if cups[i::len(seats)] else None for i in range(len(seats))]
    return finish(built, ctx, seats[0], seats, params.handedness, anchors=mine)


def _coffee_relations(plan: PlanBuilder, params: CoffeeParameters, seats: list[Seat],
                      scene: Scene, catalog: Catalog) -> PlanBuilder:
    storage, decorations = extract_storage_and_decoration_objects(scene, catalog)
    if params.activity == "tidy":
        locate_storage_objects_as_main_activities(storage, scene, catalog, plan)
        locate_decoration_objects_as_main_activities(decorations, plan)
        trays = _storage_parts(storage, scene, catalog)[0]
        if trays and decorations:
            # straight in front of the centrepiece, as both tidy examples have it
            plan.add("vertically_aligned", trays[0], _centrepiece(decorations))
        # Food, drink and devices are not the point of a tidy table: they go either side of
        # the centrepiece, level with it, leaving the centre to the decorations.
        shared, individual, remaining = categorize_objects_by_usage(scene, catalog)
        for i, o in enumerate(shared + individual):
            plan.add("central_row", o)
            plan.add("left_half" if i % 2 == 0 else "right_half", o)
        locate_remaining_objects(remaining, scene, catalog, plan)
        return plan
    shared, individual, remaining = categorize_objects_by_usage(scene, catalog)
    mags = _storage_parts(storage, scene, catalog)[2]
    if params.activity == "read" and mags:
        plan.add("near_front_edge", mags[0])
        plan.add("central_column", mags[0])
        storage = [s for s in storage if s != mags[0]]
    # Working or reading, the centrepiece holds the centre (the work item lines up under
    # it); a lone shared item (a teapot) then stands in the middle beside it, not on it.
    centre_taken = params.activity in ("work", "read") and bool(decorations)
    locate_shared_objects(shared, scene, catalog, plan, centre_free=not centre_taken)
    centrepiece = locate_decoration_objects(decorations, plan, params.activity)
    locate_individual_objects(individual, seats, scene, catalog, plan, centrepiece)
    if params.activity == "read" and mags and len(seats) == 1:
        # the drink to hand beside what is read, on the reader's dominant side
        objects = {o.name: o for o in scene.objects}
        for c in [i for i in individual if catalog.role_of(objects[i]) == "cup"][:1]:
            plan.beside(c, mags[0], seats[0].handedness, seats[0])
            plan.add("horizontally_aligned", c, mags[0])
    locate_storage_objects(storage, scene, catalog, plan)
    locate_remaining_objects(remaining, scene, catalog, plan)
    return plan


def _parameters(ctx: RuleContext, scene: Scene, catalog: Catalog) -> CoffeeParameters:
    activity = infer_main_activities(ctx.text, scene, catalog)
    n = infer_the_number_of_participants(ctx, activity, scene, catalog)
    seats = infer_participants_locations(activity, n, scene.table)
    return CoffeeParameters(activity=activity, participants=n,
                            seats=[SeatSpec(edge=s.edge, offset=s.offset) for s in seats],
                            handedness="left" if dominant_left(ctx.understanding) else "right")


def parameters(instruction: str, scene: Scene, catalog: Catalog) -> CoffeeParameters:
    ctx = read_request(instruction, scene, catalog, max_people=8)
    return _parameters(ctx, ctx.scene, ctx.catalog)
