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
from typing import Literal

from pydantic import BaseModel, Field

from setitup.family import Catalog, Plan
from setitup.functionality import Seat
from setitup.models import Scene, SceneObject, Table
from setitup.planning.builder import PlanBuilder, natural_key
from setitup.planning.instruction import (
    count_people,
    left_handed_count,
    mentions,
    normalise,
    side_by_side,
)

MAX_DINERS = 6
#: Main dish of a setting, by preference.
MAIN_ROLES = ("main_dish", "side_plate", "bowl")
CHILD_MAIN = ("child_dish", "child_bowl")
#: Which hand's side each individual item goes on, from the dish outward.
NON_DOMINANT = ("napkin", "fork", "child_fork")
DOMINANT = ("knife", "chopsticks", "spoon", "child_spoon", "glass", "child_cup")


class SeatSpec(BaseModel):
    edge: Literal["front", "back", "left", "right"]
    offset: float


class DinerSpec(BaseModel):
    handedness: Literal["right", "left"] = "right"
    role: Literal["adult", "child"] = "adult"


class DiningParameters(BaseModel):
    """What a dining case is about: seat positions, the diners and the dining style. Rules
    try every way of putting the diners on the seats."""

    style: Literal["western", "chinese", "ramen"] = "western"
    seats: list[SeatSpec] = Field(min_length=1, max_length=MAX_DINERS)
    diners: list[DinerSpec] = Field(min_length=1, max_length=MAX_DINERS)


@dataclass
class Setting:
    """One diner's place: their seat and the items that are theirs."""

    seat: Seat
    child: bool = False
    items: dict[str, list[str]] = field(default_factory=dict)  # role -> object names


# --- sketch functions -------------------------------------------------------------------------

def infer_the_number_of_diners(instruction: str, scene: Scene, catalog: Catalog) -> int:
    """Digits or number words ('for two', '3 guests'), 'a parent and a child'; otherwise the
    number of place settings the object list can make."""
    said = count_people(instruction)
    if said:
        return max(1, min(MAX_DINERS, said))
    roles = [catalog.role_of(o) for o in scene.objects]
    adults = max([roles.count(r) for r in ("main_dish", "side_plate", "fork", "chopsticks")]
                 + [0])
    children = max(roles.count("child_dish"), roles.count("child_bowl"))
    return max(1, min(MAX_DINERS, adults + children))


def infer_the_number_of_children(instruction: str, scene: Scene, catalog: Catalog,
                                 diners: int) -> int:
    roles = [catalog.role_of(o) for o in scene.objects]
    child_items = max(roles.count("child_dish"), roles.count("child_bowl"),
                      roles.count("child_cup"), roles.count("child_spoon"))
    said = 1 if mentions(instruction, "child", "kid", "baby", "toddler", "son", "daughter",
                         "little one") else 0
    return min(max(child_items, said), max(diners - 1, 0) if diners > 1 else diners)


def infer_the_dining_style(instruction: str, scene: Scene, catalog: Catalog) -> str:
    roles = {catalog.role_of(o) for o in scene.objects}
    if mentions(instruction, "ramen", "noodle", "noodles", "udon", "pho") or (
            "main_dish" in roles and any(catalog.find(o.name) and catalog.find(o.name).category
                                         == "ramen_bowl" for o in scene.objects)):
        return "ramen"
    if mentions(instruction, "chinese", "asian", "chopsticks", "rice") or (
            "chopsticks" in roles and "fork" not in roles):
        return "chinese"
    return "western"


def infer_the_diners_seating_positions(instruction: str, number_of_diners: int,
                                       table: Table, children: int = 0) -> list[Seat]:
    """One diner: the front edge, centred. Several: facing each other across the table (front
    then back), evenly spaced along each edge; 'side by side' (and a parent with a child) puts
    up to three on the front edge before using the back."""
    together = side_by_side(instruction) or children > 0
    n = number_of_diners
    front = min(n, 3) if together else math.ceil(n / 2)
    back = n - front
    seats = []
    for edge, k in (("front", front), ("back", back)):
        for i in range(k):
            offset = table.length * (i + 0.5) / k
            seats.append(Seat(edge, offset, table, label=f"diner_{len(seats) + 1}"))
    return seats


def assign_handedness(instruction: str, seats: list[Seat]) -> list[Seat]:
    """'I am left-handed' makes the first diner left-handed; 'one of us is left-handed' the
    last one; 'both'/'all' everyone."""
    k = min(left_handed_count(instruction), len(seats))
    if not k:
        return seats
    text = normalise(instruction)
    me = any(p in text for p in (" i am left-handed", " i'm left-handed", " im left-handed",
                                 " i am left handed", " i'm left handed", " my left hand"))
    chosen = list(range(k)) if me else list(range(len(seats) - k, len(seats)))
    return [Seat(s.edge, s.offset, s.table, "left" if i in chosen else "right", s.label)
            for i, s in enumerate(seats)]


def categorize_objects_based_on_ownership(scene: Scene, catalog: Catalog, settings: list[Setting]
                                          ) -> tuple[list[str], list[str]]:
    """Shared dishes for the table, individual items dealt to the diners in name order (baby
    items to the child), everything else 'others'. Returns (shared dishes, others)."""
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
            # Two rows: neighbours in a row close together, the rows mirrored about the
            # middle of the table, so every diner reaches every dish.
            cols = len(shared) // 2
            for a, b in itertools.pairwise(shared[:cols]):
                plan.add("left_of", a, b)
            for a, b in itertools.pairwise(shared[cols:]):
                plan.add("left_of", a, b)
            for a, b in zip(shared[:cols], shared[cols:], strict=True):
                plan.add("horizontal_symmetry_on_table", a, b)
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


def locate_individual_cutleries(settings: list[Setting], plan: PlanBuilder) -> None:
    """Per diner: the main dish near their edge, in front of them; the non-dominant side gets
    the napkin with the fork on it, the dominant side knife, chopsticks, spoon, then the glass,
    each next to the previous one."""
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
                if seat.edge == "front":
                    plan.add("horizontally_aligned", fork, dish)
                chain.remove(fork)
            prev = dish
            first += chain[:1]
            for item in chain:
                plan.beside(item, prev, side, seat)
                # The whole setting stays in the diner's part of the table (within reach).
                plan.column(item, seat, per_side[seat.edge] == 1)
                # Bottoms level with the dish: the diner's near edge for a front seat (a back
                # seat's near edge is the tops, which no relation names).
                if catalog_role(s, item) not in ("glass", "child_cup"):
                    if seat.edge == "front":
                        plan.add("horizontally_aligned", item, dish)
                    else:  # tops are not nameable; the near edge keeps them within reach
                        plan.near_own_edge(item, seat)
                else:  # a glass stands a little behind the row, still near the edge
                    plan.near_own_edge(item, seat)
                prev = item
        if len(first) == 2 and abs(seat.offset - seat.table.length / 2) < 1e-6:
            # The dish between two items mirrored about the table's centreline sits on it.
            plan.add("vertical_symmetry_on_table", *first)
            plan.add("vertical_line_symmetry", dish, *first)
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


def add_inter_group_relationships(settings: list[Setting], plan: PlanBuilder) -> None:
    """Facing diners' dishes mirror each other across the table; diners side by side have
    their dishes level and mirrored about the middle."""
    dishes = []
    for s in settings:
        roles = CHILD_MAIN if s.child else MAIN_ROLES
        dish = next((s.items[r][0] for r in roles if s.items.get(r)), None)
        dishes.append((s, dish))
    front = [(s, d) for s, d in dishes if s.seat.edge == "front" and d]
    back = [(s, d) for s, d in dishes if s.seat.edge == "back" and d]
    centre = [(s, d) for s, d in dishes if d and s.seat.edge in ("front", "back")
              and abs(s.seat.offset - s.seat.table.length / 2) < 1e-6]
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
    for _, dish in centre:
        if dish not in pinned and pairs:
            plan.add("vertical_line_symmetry", dish, *pairs[0])
    for row in (front, back):
        names = [d for _, d in row]
        for a, b in itertools.pairwise(names):
            plan.add("horizontally_aligned", a, b)
        if len(names) == 2:
            plan.add("vertical_symmetry_on_table", names[0], names[1])
        if len(names) >= 3:
            plan.add("aligned_in_horizontal_line", *names)


def dining_table_layout(instruction: str, scene: Scene, catalog: Catalog) -> Plan:
    """The sketch's top-level function."""
    plan = PlanBuilder("dining_table", instruction)
    n = infer_the_number_of_diners(instruction, scene, catalog)
    children = infer_the_number_of_children(instruction, scene, catalog, n)
    seats = infer_the_diners_seating_positions(instruction, n, scene.table, children)
    seats = assign_handedness(instruction, seats)
    # The child sits at the first seat (front left), next to the adult who tends to them.
    settings = [Setting(seat, child=i < children) for i, seat in enumerate(seats)]
    style = infer_the_dining_style(instruction, scene, catalog)
    plan.note(f"{n} diner(s), {children} child(ren), {style} style; seats: " + ", ".join(
        f"{s.label} at the {s.edge} edge x={s.offset:.2f} ({s.handedness}-handed"
        f"{', child' if st.child else ''})" for s, st in zip(seats, settings, strict=True)))
    shared, others = categorize_objects_based_on_ownership(scene, catalog, settings)
    unknown = {o.name for o in scene.objects if catalog.find(o.name) is None}
    locate_shared_dishes(shared, plan, n == 1)
    locate_individual_cutleries(settings, plan)
    locate_the_remaining_objects(others, plan, unknown)
    add_inter_group_relationships(settings, plan)
    return plan.build()


def parameters(instruction: str, scene: Scene, catalog: Catalog) -> DiningParameters:
    """The case parameters the planner reads off an instruction (used to score any request)."""
    n = infer_the_number_of_diners(instruction, scene, catalog)
    children = infer_the_number_of_children(instruction, scene, catalog, n)
    seats = assign_handedness(instruction, infer_the_diners_seating_positions(
        instruction, n, scene.table, children))
    return DiningParameters(
        style=infer_the_dining_style(instruction, scene, catalog),
        seats=[SeatSpec(edge=s.edge, offset=s.offset) for s in seats],
        diners=[DinerSpec(handedness=s.handedness, role="child" if i < children else "adult")
                for i, s in enumerate(seats)])
