"""The dining-table rule planner: the paper's sketch instantiated by hand, in plain Python.

This is a hand-written rule program, not an LLM. Each function carries the sketch's name and
does what the sketch's comment asks, following the patterns of the five training examples:
each diner's main dish near their own edge, forks (and the napkin under them) on the diner's
non-dominant side, knives, spoons, chopsticks and the glass on the dominant side, shared dishes
in the middle, seasonings in a neat row along the right edge. Left and right are the diner's:
a diner at the back edge sees the table mirrored.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

from setitup.plugin import (
    Catalog,
    Person,
    Plan,
    PlanBuilder,
    RuleContext,
    Scene,
    SceneObject,
    Seat,
    Table,
    finish,
    make_persons,
    mentions,
    natural_key,
    read_request,
    seat_as_asked,
)

from ..grids import two_rows
from .params import (
    CHILD_MAIN,
    DOMINANT,
    MAIN_ROLES,
    MAX_DINERS,
    NON_DOMINANT,
    DinerSpec,
    DiningParameters,
    SeatSpec,
)

# Seating: up to three diners a long side while eight or fewer come (the short ends take the
# seventh and eighth); more crowd the long sides (ten: four a side and one at each end).


@dataclass
class Setting:
    """One diner's place: their seat and the items that are theirs."""

    seat: Seat
    child: bool = False
    items: dict[str, list[str]] = field(default_factory=dict)  # role -> object names
    #: The glass stands behind the row instead of extending it (crowded sides, diners right
    #: next to each other).
    compact: bool = False


# --- sketch functions -------------------------------------------------------------------------

def infer_the_number_of_diners(ctx: RuleContext, scene: Scene, catalog: Catalog) -> int:
    """The count the request gives (compound counts, kin words, 'a family of five'); otherwise
    the number of place settings the object list can make."""
    said = ctx.understanding.people_said
    if said:
        return max(1, min(MAX_DINERS, said))
    roles = [catalog.role_of(o) for o in scene.objects]
    adults = max([roles.count(r) for r in ("main_dish", "side_plate", "fork", "chopsticks")]
                 + [0])
    children = max(roles.count("child_dish"), roles.count("child_bowl"))
    return max(1, min(MAX_DINERS, adults + children))


def infer_the_number_of_children(ctx: RuleContext, scene: Scene, catalog: Catalog,
                                 diners: int) -> int:
    """The children the request counts ('3 adults and 2 kids', 'a couple with their baby'),
    else as many as the object list has child settings for."""
    roles = [catalog.role_of(o) for o in scene.objects]
    child_items = max(roles.count("child_dish"), roles.count("child_bowl"),
                      roles.count("child_cup"), roles.count("child_spoon"))
    count = ctx.understanding._count
    said = count.children if count is not None else None
    if said and not child_items and roles.count("main_dish") >= diners:
        return 0  # 'my son' with a grown-up's setting for everyone: laid as a grown-up's
    n = said if said is not None else child_items
    if said is not None and said >= diners and not count.adults and not ctx.understanding._speaker:
        return diners  # "lunch for five kids": children only
    return min(max(n, 0), max(diners - 1, 0) if diners > 1 else 0)


def infer_the_dining_style(instruction: str, scene: Scene, catalog: Catalog) -> str:
    roles = {catalog.role_of(o) for o in scene.objects}
    if mentions(instruction, "ramen", "noodle", "noodles", "udon", "pho") or (
            "main_dish" in roles and any(catalog.find(o.name) and catalog.find(o.name).category
                                         == "ramen_bowl" for o in scene.objects)):
        return "ramen"
    if mentions(instruction, "chinese", "asian", "chopsticks", "rice") or (
            "chopsticks" in roles and "fork" not in roles):
        return "chinese"
    # Western is the default; naming it is still a reading, so the clause counts as understood.
    mentions(instruction, "western", "european", "american", "continental")
    return "western"


def _long_side_capacity(n: int) -> int:
    """Diners a long side seats: three up to six diners, four for seven or eight (a 3 m side
    seats four; the short ends only once both long sides are full)."""
    return 3 if n <= 6 else 4 if n <= 8 else math.ceil((n - 2) / 2)


def infer_the_diners_seating_positions(ctx: RuleContext, persons: list[Person], table: Table
                                       ) -> list[Seat]:
    """A seat for each person, in the persons' order (the speaker first). Facing each other
    across the table by default (front, then back, evenly spaced; the short ends once the long
    sides are full); side by side on the front edge when asked ('side by side', 'to my right',
    a parent tending a child); the short ends for 'one at each end' and for the head of the
    table; 'right next to me' puts the speaker and the next person close together."""
    u = ctx.understanding
    n = len(persons)
    cap = _long_side_capacity(n)
    children = sum(p.kind == "child" for p in persons)
    together = u.seating == "side_by_side" or u.neighbour_side is not None or (
        children > 0 and u.seating not in ("across", "by_kind")) or "back" in u.blocked
    places: list[tuple[str, float]] = []
    if u.seating == "ends":
        places = [("left", table.depth / 2), ("right", table.depth / 2)][:n]
    elif u.seating == "head":
        places = [("left", table.depth / 2)]
    rest = n - len(places)
    front = min(rest, cap) if together else min(math.ceil(rest / 2), cap)
    if u.seating == "split" and u.split and sum(u.split) == rest:  # 'three on one side ...'
        front = min(max(u.split), cap)
    if u.seating == "by_kind" and 0 < children < rest:  # 'the kids on one side, us across'
        front = min(rest - children, cap)
    back = min(rest - front, cap)
    seats = [Seat(edge, offset, table) for edge, offset in places]
    seats += [Seat("front", table.length * (i + 0.5) / front, table) for i in range(front)]
    seats += [Seat("back", table.length * (i + 0.5) / back, table) for i in range(back)]
    seats += [Seat(("right", "left")[i % 2], table.depth / 2, table)
              for i in range(rest - front - back)]
    along = u._along
    if u.seating == "staggered" and front == back == 1 and not places:
        # across, not straight opposite: the other place a good way along (on the right
        # unless said)
        right = along is None or along[1] == "right"
        seats = [Seat("front", table.length * (0.3 if right else 0.7), table),
                 Seat("back", table.length * (0.7 if right else 0.3), table)]
    elif along is not None and along[0] == "all" and not places:
        # 'both places down at the left end': every long-side place in that half
        end = 0.0 if along[1] == "left" else table.length / 2
        seats = [Seat(s.edge, end + (s.offset / 2 if s.edge in ("front", "back") else 0.0)
                      if s.edge in ("front", "back") else s.offset, table) for s in seats]
    if front >= 2 and not places:
        if u.neighbour_side == "left":  # the other person sits at the speaker's left
            seats[0], seats[1] = seats[1], seats[0]
        elif u.adjacent and u.neighbour_side is None:
            mid, gap = table.length / 2, 0.9
            seats[0] = Seat("front", mid - gap / 2, table)
            seats[1] = Seat("front", mid + gap / 2, table)
    # A child sits at the first seat (front left), next to the adult who tends to them, as the
    # authors' own parent-and-child layout has it.
    fill = sorted(range(n), key=lambda i: persons[i].kind != "child") if together else range(n)
    given = dict(zip(fill, seats, strict=True))
    return [Seat(given[i].edge, given[i].offset, table, person.handedness,
                 "you" if person.speaker else f"diner_{i + 1}")
            for i, person in enumerate(persons)]


def categorize_objects_based_on_ownership(scene: Scene, catalog: Catalog, settings: list[Setting]
                                          ) -> tuple[list[str], list[str]]:
    """Shared dishes for the table, individual items dealt to the diners in name order (baby
    items to the child), everything else 'others'. A diner gets at most one dish of each kind:
    a surplus plate or bowl joins the shared dishes rather than being stacked on somebody's
    own. Returns (shared dishes, others)."""
    shared, others = [], []
    by_role: dict[str, list[SceneObject]] = {}
    for obj in sorted(scene.objects, key=lambda o: natural_key(o.name)):
        role = catalog.role_of(obj)
        if role == "shared_dish":
            shared.append(obj.name)
        elif role in ("other",):
            others.append(obj.name)
        else:
            by_role.setdefault(role, []).append(obj)
    adults = [s for s in settings if not s.child] or settings
    kids = [s for s in settings if s.child] or settings
    for role, objs in by_role.items():
        owners = kids if role.startswith("child_") else adults
        for i, obj in enumerate(objs):
            if role in MAIN_ROLES + CHILD_MAIN and i >= len(owners):
                shared.append(obj.name)
                continue
            owners[i % len(owners)].items.setdefault(role, []).append(obj.name)
    return shared, others


def locate_shared_dishes(shared: list[str], plan: PlanBuilder, one_diner: bool) -> None:
    """In the middle of the table: a row of two or three, a grid of four or more (the
    training examples put two shared plates side by side in the central row); in the front
    half of the middle for a diner eating alone."""
    for dish in shared:
        plan.add("central_row", dish)
        plan.add("central_column", dish)
        if one_diner:  # nobody across the table: the dishes come forward, within reach
            plan.add("front_half", dish)
    if len(shared) >= 4 and _full_grid(len(shared)):
        plan.add("regular_grid", *shared)  # listed row by row from the front left
        if len(shared) % 2 == 0 and len(shared) <= 6:
            two_rows(shared, plan)  # every diner reaches every dish
    elif len(shared) >= 3:
        plan.add("aligned_in_horizontal_line", *shared)
    for a, b in itertools.pairwise(shared):
        if len(shared) < 4:
            plan.add("left_of", a, b)
            plan.add("horizontally_aligned", a, b)
    # Mirrored pairs about the table's centreline keep the shared dishes in the middle, where
    # every diner reaches them (a grid alone may slide within the central column).
    if len(shared) == 2 or (len(shared) >= 4 and len(shared) % 2 == 0):
        for a, b in zip(shared[::2], shared[1::2], strict=False):
            plan.add("vertical_symmetry_on_table", a, b)


def _full_grid(n: int) -> bool:
    return any(n % r == 0 and n // r >= 2 for r in range(2, n // 2 + 1))


#: A setting whose row takes more than this share of its diner's part of the edge stands
#: its glasses behind the row, so that neighbouring settings do not run into each other.
ROW_SHARE = 0.8
#: The gap grounding leaves between the things of a row (the library's snug gap for
#: left_of and its kin, 0.08 table units): a row is its things' widths and these gaps.
ROW_GAP = 0.08


def mark_crowded_settings(settings: list[Setting], scene: Scene) -> None:
    """Settings too wide for their diner's share of the edge become compact (two glasses
    each at a table for six leave no room between the settings otherwise)."""
    widths = {o.name: float(o.size[0]) for o in scene.objects}
    per_side: dict[str, int] = {}
    for s in settings:
        per_side[s.seat.edge] = per_side.get(s.seat.edge, 0) + 1
    for s in settings:
        if s.seat.edge not in ("front", "back"):
            continue
        main_roles = CHILD_MAIN if s.child else MAIN_ROLES
        dish = next((s.items[r][0] for r in main_roles if s.items.get(r)), None)
        row = [o for r in NON_DOMINANT + DOMINANT for o in s.items.get(r, [])]
        if s.items.get("napkin"):  # the fork lies on the napkin
            row = [o for o in row if o not in s.items.get("fork", [])]
        width = sum(widths.get(o, 0.0) for o in [dish, *row] if o) + ROW_GAP * len(row)
        if width > ROW_SHARE * s.seat.table.length / per_side[s.seat.edge]:
            s.compact = True


def order_the_adjacent_pair(settings: list[Setting], scene: Scene) -> None:
    """'Right next to me': of the two ways the pair can sit, the one with fewer items
    between their dishes, so they sit closest (a child with only a spoon on its right sits
    on the right of an adult whose fork is on the left)."""
    pair = [s for s in settings[:2] if s.seat.edge == "front"]
    if len(pair) != 2:
        return
    widths = {o.name: float(o.size[0]) for o in scene.objects}

    def facing(s: Setting, side: str) -> float:
        weak = "left" if s.seat.handedness == "right" else "right"
        roles = NON_DOMINANT if side == weak else DOMINANT
        items = [o for r in roles for o in s.items.get(r, [])
                 if not (s.compact and r in ("glass", "child_cup"))
                 and not (r == "fork" and s.items.get("napkin"))]
        return sum(widths.get(o, 0.0) for o in items)

    left, right = sorted(pair, key=lambda s: s.seat.offset)
    if facing(right, "right") + facing(left, "left") < facing(left, "right") + facing(
            right, "left"):
        a, b = left.seat, right.seat
        left.seat = Seat(a.edge, b.offset, a.table, a.handedness, a.label)
        right.seat = Seat(b.edge, a.offset, b.table, b.handedness, b.label)


#: Bottoms level stand for near edges level (a back seat's near edge is the tops, which no
#: relation names) only between objects whose depths differ by less than the alignment
#: tolerance of the authors' rule (0.1 of half the table's depth): aligning a fork's bottom
#: with a plate 0.08 shallower leaves their tops within it, a napkin 0.12 deeper not.
LEVEL_SHARE = 0.1


def level_with_dish(item: str, dish: str, seat: Seat, depths: dict[str, float]) -> bool:
    """Is ``item`` lined up with the dish by bottoms? A front seat's near edge is the bottoms;
    a back seat's is the tops, as good as the bottoms where the depths agree (``LEVEL_SHARE``)."""
    tol = LEVEL_SHARE * seat.table.depth / 2
    return seat.edge == "front" or (
        seat.edge == "back" and abs(depths[item] - depths[dish]) < tol)


def locate_individual_cutleries(settings: list[Setting], plan: PlanBuilder,
                                depths: dict[str, float]) -> None:
    """Per diner: the main dish near their edge, in front of them; the non-dominant side gets
    the napkin with the fork on it, the dominant side knife, chopsticks, spoon, then the glass,
    each next to the previous one. ``depths``: each object's extent along the table's depth."""
    per_side: dict[str, int] = {}
    for s in settings:
        per_side[s.seat.edge] = per_side.get(s.seat.edge, 0) + 1
    for s in settings:
        seat = s.seat
        main_roles = CHILD_MAIN if s.child else MAIN_ROLES
        dish = next((s.items[r][0] for r in main_roles if s.items.get(r)), None)
        if dish is None:
            loose = [o for names in s.items.values() for o in names]
            for o in loose:
                plan.near_own_edge(o, seat)
                plan.column(o, seat, per_side[seat.edge] == 1)
            continue
        plan.near_own_edge(dish, seat)
        plan.column(dish, seat, per_side[seat.edge] == 1)
        # A bowl goes on the diner's plate (rice bowl on the small plate, baby bowl on the
        # baby plate); every other item is lined up beside the dish.
        for role in main_roles:
            for extra in s.items.get(role, []):
                if extra != dish:
                    plan.add("on_top_of", extra, dish)
        weak = "left" if seat.handedness == "right" else "right"
        strong = "right" if weak == "left" else "left"
        first: list[str] = []
        for side, roles in ((weak, NON_DOMINANT), (strong, DOMINANT)):
            chain = [o for r in roles for o in s.items.get(r, [])]
            napkin, fork = _first(s.items, "napkin"), _first(s.items, "fork", "child_fork")
            if side == weak and napkin and fork:
                # The fork lies on the napkin; the napkin takes the fork's place in the row.
                plan.add("on_top_of", fork, napkin)
                if level_with_dish(fork, dish, seat, depths):
                    plan.add("horizontally_aligned", fork, dish)
                chain.remove(fork)
            crowded = (per_side[seat.edge] >= 4 or s.compact) and seat.edge in ("front", "back")
            glasses = [o for o in chain if catalog_role(s, o) in ("glass", "child_cup")]
            if crowded and len(chain) > len(glasses):
                # Four or more to a side: the glass stands behind the outermost item of the
                # row instead of extending it, so neighbouring settings fit.
                chain = [o for o in chain if o not in glasses]
                far_half = "front_half" if seat.edge == "front" else "back_half"
                behind = chain[-1]
                for i, g in enumerate(glasses):  # a second glass beside the first
                    if i == 0:
                        plan.add("vertically_aligned", g, behind)
                        # farther from the diner: behind it for a front seat, in the camera's
                        # frame in front of it for a back seat
                        plan.add("behind" if seat.edge == "front" else "in_front_of", g, behind)
                    else:
                        plan.beside(g, behind, side, seat)
                        plan.add("horizontally_aligned", g, behind)
                    plan.add(far_half, g)
                    behind = g
            prev = dish
            first += chain[:1]
            for item in chain:
                plan.beside(item, prev, side, seat)
                # The whole setting stays in the diner's part of the table (within reach);
                # on a crowded side (four or more) the neighbours' settings do that.
                if per_side[seat.edge] < 4:
                    plan.column(item, seat, per_side[seat.edge] == 1)
                # Bottoms level with the dish: the diner's near edge for a front seat; for a
                # back seat (near edge: the tops) where the depths agree (``level_with_dish``).
                if catalog_role(s, item) not in ("glass", "child_cup"):
                    if seat.edge != "front":  # the near edge keeps them within reach
                        plan.near_own_edge(item, seat)
                    if level_with_dish(item, dish, seat, depths):
                        plan.add("horizontally_aligned", item, dish)
                else:  # a glass stands a little behind the row, still near the edge
                    plan.near_own_edge(item, seat)
                prev = item
        if len(first) == 2 and seat.edge in ("front", "back") and per_side[seat.edge] < 4:
            # The setting mirrored about its dish, as people lay one: the first items either
            # side equally far (so a neighbour's knife never lies nearer than one's own fork).
            plan.add("vertical_line_symmetry", dish, *first)
            if seat.mid_edge:
                # the dish between two items mirrored about the table's centreline is on it
                plan.add("vertical_symmetry_on_table", *first)
        elif seat.mid_edge:
            # Nothing mirrored either side (chopsticks and spoon both on the right): the dish
            # on the centreline all the same, right in front of the diner, where every
            # reference layout has it (the centre column alone let it drift 0.45 aside).
            plan.add("on_vertical_centreline", dish)
        placed = plan.placed()
        for names in s.items.values():
            for o in names:
                if o not in placed:
                    plan.beside(o, dish, strong, seat)


def catalog_role(setting: Setting, name: str) -> str:
    return next(r for r, names in setting.items.items() if name in names)


def _first(items: dict[str, list[str]], *roles: str) -> str | None:
    for r in roles:
        if items.get(r):
            return items[r][0]
    return None


def locate_the_remaining_objects(others: list[str], plan: PlanBuilder, fallback: set[str]
                                 ) -> None:
    """Seasonings and other items in a neat column along the right edge, mid-depth (as the
    training examples do); objects the catalog does not know are listed as fallbacks."""
    for o in others:
        plan.add("near_right_edge", o)
        plan.add("central_row", o)
    if len(others) >= 3:
        plan.add("aligned_in_vertical_line", *others)
    elif len(others) == 2:
        plan.add("vertically_aligned", *others)
    for o in others:
        if o in fallback:
            plan.fallback.append(o)


def add_inter_group_relationships(settings: list[Setting], plan: PlanBuilder,
                                  adjacent: bool = False) -> None:
    """Facing diners' dishes mirror each other across the table; diners side by side have
    their dishes level and mirrored about the middle."""
    dishes = []
    for s in settings:
        roles = CHILD_MAIN if s.child else MAIN_ROLES
        dish = next((s.items[r][0] for r in roles if s.items.get(r)), None)
        dishes.append((s, dish))
    front = [(s, d) for s, d in dishes if s.seat.edge == "front" and d]
    back = [(s, d) for s, d in dishes if s.seat.edge == "back" and d]
    centre = [(s, d) for s, d in dishes if d and s.seat.mid_edge]
    for (sf, df), (sb, db) in zip(front, back, strict=False):
        if abs(sf.seat.offset - sb.seat.offset) < 1e-6:
            plan.add("horizontal_symmetry_on_table", df, db)
            plan.add("vertically_aligned", df, db)
    # A diner in the middle of an edge: their dish on the axis of a pair mirrored about the
    # table's centreline, so on the centreline itself. Their own first items either side
    # when they have both, else a mirrored pair of shared dishes.
    pinned = {g.objects[0] for g in plan.relations if g.relation == "vertical_line_symmetry"}
    pairs = [g.objects for g in plan.relations if g.relation == "vertical_symmetry_on_table"
             and not set(g.objects) & {d for _, d in dishes}]
    # (Not a line symmetry: that puts the axis object in the pair's row, and a shared pair
    # stands elsewhere; the centre column keeps the dish mid-table.)
    for _, dish in centre:
        if dish not in pinned and pairs:
            plan.add("central_column", dish)
    for row in (front, back):
        # neighbours' settings never interleave: the outermost item of a setting lies
        # between its own dish and the next setting's nearest item
        ordered = sorted(row, key=lambda sd: sd[0].seat.offset)
        for (sa, da), (sb, db) in itertools.pairwise(ordered):
            if adjacent and (sa.seat.label, sb.seat.label) == _pair_labels(settings):
                continue  # 'right next to me': seat_next_to_each_other joins them
            outer_a, outer_b = _outermost(plan, da, "right_of"), _outermost(plan, db, "left_of")
            if outer_a != da and outer_b != db:
                plan.add("between", outer_a, da, outer_b)
            plan.add("away_from", da, db)  # and their dishes a place apart
    for row in (front, back):
        names = [d for _, d in row]
        for a, b in itertools.pairwise(names):
            plan.add("horizontally_aligned", a, b)
        if len(names) == 2:
            plan.add("vertical_symmetry_on_table", names[0], names[1])
        if len(names) >= 3:
            plan.add("aligned_in_horizontal_line", *names)


def _pair_labels(settings: list[Setting]) -> tuple[str, str] | None:
    pair = sorted((s for s in settings[:2] if s.seat.edge == "front"),
                  key=lambda s: s.seat.offset)
    return (pair[0].seat.label, pair[1].seat.label) if len(pair) == 2 else None


def _outermost(plan: PlanBuilder, start: str, relation: str) -> str:
    """Follow ``relation`` chains (``right_of(x, start)``, ``right_of(y, x)``...) outwards."""
    current, seen = start, {start}
    while True:
        nxt = next((g.objects[0] for g in plan.relations if g.relation == relation
                    and g.objects[1] == current and g.objects[0] not in seen), None)
        if nxt is None:
            return current
        seen.add(nxt)
        current = nxt


def seat_next_to_each_other(settings: list[Setting], plan: PlanBuilder) -> None:
    """'Right next to me': the first two diners on the front edge sit with their settings
    touching (the one's outermost item immediately beside the other's)."""
    pair = [s for s in settings[:2] if s.seat.edge == "front"]
    if len(pair) != 2:
        return
    left, right = sorted(pair, key=lambda s: s.seat.offset)
    dish = [next((s.items[r][0] for r in MAIN_ROLES + CHILD_MAIN if s.items.get(r)), None)
            for s in (left, right)]
    if None in dish:
        return
    a = _outermost(plan, dish[0], "right_of")
    b = _outermost(plan, dish[1], "left_of")
    plan.add("left_of", a, b)


def _people(ctx: RuleContext, scene: Scene, catalog: Catalog) -> list[Seat]:
    n = infer_the_number_of_diners(ctx, scene, catalog)
    children = infer_the_number_of_children(ctx, scene, catalog, n)
    persons = make_persons(ctx.understanding, n, children)
    seats = infer_the_diners_seating_positions(ctx, persons, scene.table)
    return seat_as_asked(ctx.understanding, seats)


def dining_table_layout(instruction: str, scene: Scene, catalog: Catalog) -> Plan:
    """The sketch's top-level function."""
    ctx = read_request(instruction, scene, catalog, MAX_DINERS)
    scene, catalog = ctx.scene, ctx.catalog
    plan = PlanBuilder("dining_table", instruction)
    seats = _people(ctx, scene, catalog)
    persons = ctx.understanding.persons
    settings = [Setting(seat, child=p.kind == "child") for seat, p in zip(seats, persons,
                                                                           strict=True)]
    if ctx.understanding.adjacent:
        for s in settings[:2]:
            s.compact = True
    children = sum(s.child for s in settings)
    style = infer_the_dining_style(ctx.text, scene, catalog)
    ctx.understanding.topics = [style]
    shared, others = categorize_objects_based_on_ownership(scene, catalog, settings)
    mark_crowded_settings(settings, scene)
    if ctx.understanding.adjacent:
        order_the_adjacent_pair(settings, scene)
        seats = [s.seat for s in settings]
    plan.note(f"{len(seats)} diner(s), {children} child(ren), {style} style; seats: "
              + ", ".join(f"{s.label} at the {s.edge} edge x={s.offset:.2f} ({s.handedness}-"
                          f"handed{', child' if st.child else ''})"
                          for s, st in zip(seats, settings, strict=True)))
    unknown = {o.name for o in scene.objects if catalog.find(o.name) is None}
    locate_shared_dishes(shared, plan, len(seats) == 1)
    locate_individual_cutleries(settings, plan, {o.name: float(o.size[1]) for o in scene.objects})
    locate_the_remaining_objects(others, plan, unknown)
    add_inter_group_relationships(settings, plan, ctx.understanding.adjacent)
    if ctx.understanding.adjacent:
        seat_next_to_each_other(settings, plan)
    me = seats[ctx.understanding.speaker_index or 0]
    dishes = [next((s.items[r][0] for r in MAIN_ROLES + CHILD_MAIN if s.items.get(r)), None)
              for s in settings]
    return finish(plan, ctx, me, seats, "left" if me.handedness == "left" else "right",
                  anchors=dishes)


def parameters(instruction: str, scene: Scene, catalog: Catalog) -> DiningParameters:
    """The case parameters the planner reads off an instruction (used to score any request)."""
    ctx = read_request(instruction, scene, catalog, MAX_DINERS)
    seats = _people(ctx, ctx.scene, ctx.catalog)
    persons = ctx.understanding.persons
    rank = {"front": 0, "back": 1, "left": 2, "right": 3}
    return DiningParameters(  # the rules try every diner on every seat: seats in table order
        style=infer_the_dining_style(ctx.text, ctx.scene, ctx.catalog),
        seats=[SeatSpec(edge=s.edge, offset=s.offset)
               for s in sorted(seats, key=lambda s: (rank[s.edge], s.offset))],
        diners=[DinerSpec(handedness=s.handedness, role=p.kind)
                for s, p in zip(seats, persons, strict=True)])
