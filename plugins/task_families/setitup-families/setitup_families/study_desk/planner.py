"""The study-desk rule planner: the paper's sketch instantiated by hand, in plain Python.

This is a hand-written rule program, not an LLM. Following the training examples: input devices
(keyboard) at the front in the middle with the mouse on the dominant-hand side, output devices
(monitor) at the back, IO devices (laptop, notepad) in the middle within reach (behind the
keyboard and in front of the monitor when those are there), books in a neat row at the back on
the non-dominant side, the lamp at the back and the drink in the middle row at the dominant
edge.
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
    mentions,
    read_request,
)

from .params import StudyParameters


def infer_the_handedness(ctx: RuleContext, activity: str | None = None
                         ) -> Literal["right", "left"]:
    """The user's dominant hand: left when they say so of themselves ('I'm a lefty', 'I write
    with my left hand'), not for a denial ('I'm not left-handed', 'nobody here is'); the
    hand for writing at a notepad, for the mouse otherwise, where the request says both."""
    task = None if activity is None else ("write" if activity == "notepad" else "mouse")
    return "left" if dominant_left(ctx.understanding, task) else "right"


def infer_the_activity(ctx: RuleContext, scene: Scene, catalog: Catalog) -> str:
    """What the user works on, from the request's positive words (a negated 'no laptop', or
    an object named only to be placed, triggers nothing)."""
    text = ctx.text
    has_paper = bool(catalog.names_of(scene, "io_device") and any(
        (catalog.find(n).category if catalog.find(n) else "") == "paper"
        for n in catalog.names_of(scene, "io_device")))
    if mentions(text, "laptop", "laptops") and mentions(text, "work", "working", "use",
                                                        "using", "on my laptop"):
        return "laptop"
    if mentions(text, "notepad", "notepads", "notebook", "paper", "write", "writing",
                "homework", "notes"):
        return "notepad"
    if mentions(text, "laptop", "laptops"):
        return "laptop"
    if mentions(text, "computer", "pc", "desktop", "monitor", "gaming"):
        return "computer"
    if mentions(text, "read", "reading"):
        return "reading"
    if mentions(text, "study", "studying") and has_paper:
        return "notepad"
    if mentions(text, "study", "studying"):
        return "reading"
    devices = catalog.names_of(scene, "io_device", "input_device", "output_device")
    return "laptop" if devices else "reading"


def extract_main_devices(scene: Scene, catalog: Catalog) -> list[str]:
    return catalog.names_of(scene, "io_device", "input_device", "output_device")


def categorize_main_devices_based_on_functions(devices: list[str], scene: Scene,
                                               catalog: Catalog
                                               ) -> tuple[list[str], list[str], list[str]]:
    objects = {o.name: o for o in scene.objects}
    role = {n: catalog.role_of(objects[n]) for n in devices}
    return ([n for n in devices if role[n] == "input_device"],
            [n for n in devices if role[n] == "output_device"],
            [n for n in devices if role[n] == "io_device"])


def associating_objects(devices: list[str], scene: Scene, catalog: Catalog) -> dict[str, list]:
    """Mice go with the keyboard (else the first laptop), pens with the notepads."""
    out: dict[str, list[str]] = {d: [] for d in devices}
    if not devices:
        return out
    pointers, pens = catalog.names_of(scene, "pointer"), catalog.names_of(scene, "pen")
    cats = {d: (catalog.find(d).category if catalog.find(d) else d) for d in devices}
    for p in pointers:
        host = next((d for d in devices if cats[d] == "keyboard"),
                    next((d for d in devices if cats[d] == "laptop"), None))
        if host:
            out[host].append(p)
    for p in pens:
        host = next((d for d in reversed(devices) if cats[d] == "paper"), None)
        if host:
            out[host].append(p)
    return out


def _dominant(seat: Seat) -> str:
    return "right" if seat.handedness == "right" else "left"


def _weak(seat: Seat) -> str:
    return "left" if seat.handedness == "right" else "right"


def in_front_of_the_user(device: str, seat: Seat, plan) -> None:
    """A lone main device right in front of the user: on the table's centreline when they sit
    in the middle of their edge, where every reference layout has it, the training examples'
    included (the centre column alone let a lone notepad stand 0.6 to the side)."""
    if seat.mid_edge:
        plan.add("on_vertical_centreline", device)


def _hand_for(seat: Seat, hands: dict[str, str] | None, activity: str) -> str:
    """The hand the user does ``activity`` with ('I use the mouse with my left hand but
    write with my right'), else their dominant hand."""
    return (hands or {}).get(activity) or _dominant(seat)


def locate_input_devices_and_their_associates(inputs, associated, seat, plan,
                                              hands: dict[str, str] | None = None) -> None:
    """Keyboard at the front, in the middle; its mouse beside it on the mouse hand's side."""
    for kb in inputs:
        plan.add("front_half", kb)
        plan.add("central_column", kb)
        if len(inputs) == 1:
            in_front_of_the_user(kb, seat, plan)
        for p in associated.get(kb, []):
            plan.beside(p, kb, _hand_for(seat, hands, "mouse"), seat)
            plan.add("horizontally_aligned", p, kb)


def locate_output_devices_and_their_associates(outputs, associated, seat, plan) -> None:
    """Monitors at the back edge in the middle, side by side when there are several."""
    for m in outputs:
        plan.add("near_back_edge", m)
        if len(outputs) == 1:
            plan.add("central_column", m)
            in_front_of_the_user(m, seat, plan)
    for a, b in itertools.pairwise(outputs):
        plan.add("left_of", a, b)
        plan.add("horizontally_aligned", a, b)


def locate_IO_devices_and_their_associates(ios, associated, inputs, outputs, seat, plan,
                                           pens: set[str], hands: dict[str, str] | None = None
                                           ) -> None:
    """One IO device: in the middle (in front of the user when nothing else is, between the
    keyboard and the monitor otherwise). Two: side by side, mirrored about the middle."""
    for io in ios:
        if outputs or inputs:
            plan.add("central_row", io)
            for m in outputs:
                plan.add("vertically_aligned", m, io)
            for kb in inputs:
                plan.add("vertically_aligned", kb, io)
        else:
            plan.add("near_front_edge", io)
        if len(ios) == 1:
            plan.add("central_column", io)
            in_front_of_the_user(io, seat, plan)
    if len(ios) == 2:
        a, b = ios
        plan.add("left_half", a)
        plan.add("right_half", b)
        plan.add("horizontally_aligned", a, b)
        plan.add("vertical_symmetry_on_table", a, b)
    elif len(ios) >= 3:
        plan.add("aligned_in_horizontal_line", *ios)
    for io in ios:
        for p in associated.get(io, []):
            if p in pens:
                plan.beside(p, io, _hand_for(seat, hands, "write"), seat)
            else:
                plan.add(f"{_hand_for(seat, hands, 'mouse')}_half", p)
                plan.add("central_row", p)


def locate_the_remaining_objects_based_on_commonsense(scene, catalog, seat, plan) -> None:
    """Books in a row at the back on the non-dominant side (evenly spaced, as the examples
    have them, cost study case 5 a functionality rule at two of five seeds: not asked); the
    lamp at the back on the dominant side, the drink in the middle row at the dominant edge
    (both examples with a drink); anything else at the back on the non-dominant side (listed
    as fallback)."""
    books = catalog.names_of(scene, "reference")
    weak, strong = _weak(seat), _dominant(seat)
    for b in books:
        plan.add("back_half", b)
        plan.add(f"{weak}_half", b)
    if books:
        plan.add(f"near_{weak}_edge", books[0] if weak == "left" else books[-1])
    if len(books) >= 3:
        plan.add("aligned_in_horizontal_line", *books)
    for a, b in itertools.pairwise(books):
        plan.add("left_of", a, b)
    for lamp in catalog.names_of(scene, "light"):
        plan.add("back_half", lamp)
        plan.add(f"{strong}_half", lamp)
    for mug in catalog.names_of(scene, "drink"):
        plan.add(f"{strong}_half", mug)
        plan.add("central_row", mug)
        plan.add(f"near_{strong}_edge", mug)
    placed = plan.placed()
    for o in scene.objects:
        if o.name not in placed:
            plan.add("back_half", o.name)
            plan.add(f"{weak}_half", o.name)
            unknown = catalog.role_of(o) == "other" and catalog.find(o.name) is None
            if unknown or catalog.role_of(o) in ("pointer", "pen"):
                plan.fallback.append(o.name)


def study_desk_layout(instruction: str, scene: Scene, catalog: Catalog) -> Plan:
    ctx = read_request(instruction, scene, catalog, max_people=1)
    scene, catalog = ctx.scene, ctx.catalog
    plan = PlanBuilder("study_desk", instruction)
    params = _parameters(ctx, scene, catalog)
    seat = Seat(params.seat.edge, params.seat.offset, scene.table, params.handedness)
    ctx.understanding.topics = [params.activity]
    plan.note(f"{params.activity}; {params.handedness}-handed user at the front edge")
    devices = extract_main_devices(scene, catalog)
    inputs, outputs, ios = categorize_main_devices_based_on_functions(devices, scene, catalog)
    associated = associating_objects(devices, scene, catalog)
    hands = {task: "left" if dominant_left(ctx.understanding, task) else "right"
             for task in ("mouse", "write")}
    locate_input_devices_and_their_associates(inputs, associated, seat, plan, hands)
    locate_output_devices_and_their_associates(outputs, associated, seat, plan)
    locate_IO_devices_and_their_associates(ios, associated, inputs, outputs, seat, plan,
                                           set(catalog.names_of(scene, "pen")), hands)
    locate_the_remaining_objects_based_on_commonsense(scene, catalog, seat, plan)
    return finish(plan, ctx, seat, [seat], _dominant(seat))


def _parameters(ctx: RuleContext, scene: Scene, catalog: Catalog) -> StudyParameters:
    activity = infer_the_activity(ctx, scene, catalog)
    return StudyParameters(handedness=infer_the_handedness(ctx, activity), activity=activity)


def parameters(instruction: str, scene: Scene, catalog: Catalog) -> StudyParameters:
    ctx = read_request(instruction, scene, catalog, max_people=1)
    return _parameters(ctx, ctx.scene, ctx.catalog)
