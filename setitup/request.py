"""The request model: what a request asks, said exactly.

Prose is one way to ask; this model is the other, and the one the planner reads either way.
The offline reader fills it from the words (``setitup plan --json`` shows it under
``request``); a robot stack, a task generator or a person whose request was misread sends
one instead of, or beside, the prose (``--request FILE``, ``request`` on ``setitup.arrange``
and on ``POST /plan`` and ``/arrange``). Beside prose, every field the caller sets overrides
what was read (``planning.asked.lay_over``), and each part records where it came from (``source``).

- ``people``: who sits at the table: a name, adult or child, the hand they use (per activity
  where it differs), the speaker, the table edge they sit at, the person they sit beside.
- how they sit: ``seating``, ``split``, ``neighbour_side``, ``adjacent``, the sides nobody sits
  at (``blocked``) and what the room has there (``room``).
- ``wishes``: each placement asked for, as a ``kind`` (``WISH_KINDS``) on ``objects``,
  relative to ``targets`` (objects) or ``people`` (names, or the words 'speaker', 'other',
  'child', 'all'), with its ``parameters``. Regions kept clear are wishes too
  (``clear_centre``, ``clear_region``).
- ``relations``: ground relations of the library asked for by name, with a measured value
  where the relation takes one (``RelationInfo.parameter``).
- ``unwanted``: objects not wanted (moved out of everyone's way); ``occasion``: the words the
  family's rules read for style and activity ('formal', 'homework'); ``roles``: the role an
  object the catalog lacks plays.

``check`` validates a request against a scene and the registry; every problem is one line
naming the field. This module loads neither torch nor a plugin.
"""

from __future__ import annotations

import difflib
import re
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from setitup.errors import InvalidInputError

__all__ = ["PERSON_WORDS", "REQUEST_VERSION", "WISH_KINDS", "ExplicitRelation", "Person",
           "Request", "Wish", "WishKind", "check", "parse_relation"]

REQUEST_VERSION = 1
Side = Literal["front", "back", "left", "right"]
Hand = Literal["left", "right"]
Source = Literal["prose", "request", "option"]
#: Words a wish may use for people besides their names.
PERSON_WORDS = ("speaker", "other", "child", "all")


class WishKind(BaseModel):
    """What one kind of wish asks, and the parameters it takes (name -> allowed values, a
    ``(low, high)`` range for a number, or ``bool`` / ``str`` / ``list``)."""

    model_config = ConfigDict(frozen=True)

    description: str
    targets: int = Field(default=0, description="the targets it needs (0: none; people "
                         "may stand in for them where ``people`` is true)")
    people: bool = False
    parameters: dict[str, Any] = Field(default_factory=dict)


_SIDES = ("left", "right", "front", "back", "rear")
_LR = ("left", "right")
#: Parameters any wish may carry: the words it was read from, whether it is about the
#: whole table, and the wish it says again from the other side (then judged only).
_COMMON = {"said": str, "whole_table": bool, "mine": (bool, str), "converse_of": str}
_DISTANCE = {"at_most": (0.0, 20.0), "at_least": (0.0, 20.0), "about": (0.0, 20.0),
             "metres": (0.0, 10.0), "edge": ("front", "back", "near", "far", "left", "right"),
             "apart": bool, "person": bool, "point": ("centre", "corner"),
             "fb": ("front", "back", "far", "near"), "lr": ("left", "right")}
WISH_KINDS: dict[str, WishKind] = {k: WishKind(**v) for k, v in {
    "on": {"description": "the objects on top of the target", "targets": 1, "people": True},
    "not_on": {"description": "the objects not on top of the target", "targets": 1},
    "away": {"description": "the objects away from the target (or from the people named)",
             "targets": 1, "people": True},
    "left": {"description": "the objects left of the target, as the speaker sees it "
             "(``first``: the first thing on that side of it)",
             "targets": 1, "people": True, "parameters": {"first": str}},
    "right": {"description": "the objects right of the target, as the speaker sees it "
              "(``first``: the first thing on that side of it)",
              "targets": 1, "people": True, "parameters": {"first": str}},
    "next": {"description": "the objects next to the target (or at a person's place)",
             "targets": 1, "people": True, "parameters": {"side": _LR, "level": ("no",)}},
    "front": {"description": "the objects in front of the target (nearer the speaker), or "
              "in front of a person (``lined``: on their line, however far ahead)",
              "targets": 1, "people": True, "parameters": {"lined": ("yes",)}},
    "behind": {"description": "the objects behind the target (further from the speaker)",
               "targets": 1, "people": True},
    "nearest": {"description": "the object nearer the target (or the person) than anything "
                "else on the table", "targets": 1, "people": True},
    "beyond": {"description": "the object further some way than each target: a side of the "
               "table, 'out' (the way its other place points), or farther from / closer to "
               "the speaker; by the measure said where one is ('about 15 cm further back "
               "than the keyboard': half to one and a half times it)", "targets": 1,
               "parameters": {"dir": (*_SIDES[:4], "out", "closer", "farther"),
                              **{k: _DISTANCE[k] for k in ("at_most", "at_least", "about",
                                                           "metres")}}},
    "piles": {"description": "the objects in as many piles as said (each a stack), side by "
              "side, as even as the objects allow", "parameters": {"count": (2, 6)}},
    "across": {"description": "two objects directly across the table from each other: "
               "overlapping side to side, one in the speaker's half, the other in the far half"},
    "extreme": {"description": "the object further toward the side than anything else on "
                "the table (its centre beyond every other's), as the speaker sees it",
                "parameters": {"side": _SIDES[:4]}},
    "turned": {"description": "the objects turned so their long side runs along the table's "
               "width or its depth (quarter: a quarter turn from how they lie unturned)",
               "parameters": {"axis": ("width", "depth", "quarter")}},
    "shift": {"description": "the objects moved from where the family would put them: "
              "forward (toward the speaker's edge), closer (to the speaker), away, left, "
              "right, or toward the centre, by a clear margin, or by the measure said "
              "(table units of 0.32 m; ``about``: half to one and a half times it)",
              "parameters": {"dir": ("forward", "closer", "away", "left", "right", "centre"),
                             **{k: _DISTANCE[k] for k in ("at_most", "at_least", "about",
                                                          "metres")}}},
    "stay": {"description": "the objects kept where the family puts them ('the rest stays "
             "where it is'): judged against, and pulled to, where grounding the family's own "
             "relations alone puts them", "parameters": {"family": list}},
    "instead": {"description": "the objects stand where the family puts the target ('the lamp "
                "goes where the mug is now'; the target goes elsewhere): judged against, and "
                "pulled to, where grounding the family's own relations alone puts it",
                "targets": 1, "parameters": {"family": list}},
    "flank": {"description": "two objects one on each side of the target, level with it "
              "(the first on the speaker's left)", "targets": 1},
    "one_side": {"description": "the objects all on one side of the target, either side (as "
                 "the speaker sees it; laid out on the speaker's hand's side)", "targets": 1},
    "clock": {"description": "the objects at an hour of the clock around the target "
              "(12 is away from the speaker)", "targets": 1,
              "parameters": {"hour": (1, 12)}},
    "between": {"description": "the objects between two targets (or two people); "
                "``halfway``: their gaps to the two the same", "targets": 2, "people": True,
                "parameters": {"halfway": ("yes",)}},
    "reach": {"description": "the objects within reach of the people named (the speaker "
              "when none)", "people": True},
    "their_side": {"description": "the objects on a person's own left or right of the dish "
                   "at their place", "people": True, "parameters": {"lr": _LR}},
    "centre": {"description": "the first object at the table's centre, the rest round it; "
               "with ``only``, the middle across (or front to back) alone",
               "parameters": {"only": ("across", "depth")}},
    "centreline": {"description": "the objects on the table's centre line"},
    "corner": {"description": "the objects in a corner, as the speaker sees it ('apiece': "
               "one of a group given a corner each)",
               "parameters": {"fb": ("back", "front", "far", "near", "top", "bottom"),
                              "lr": _LR, "apiece": ("yes",)}},
    "end": {"description": "the objects at a short end of the table (with ``from``: the end "
            "opposite the target's)",
            "parameters": {"side": ("left", "right", "far", "near", "other"),
                           "from": ("opposite",)}},
    "aside": {"description": "the objects out of everyone's way", "people": True},
    "end_of": {"description": "the objects at an end of the target (on it where it holds "
               "things), the left or right one as the speaker sees it", "targets": 1,
               "parameters": {"side": ("left", "right", "far", "near", "other")}},
    "even": {"description": "the objects' outer side one way (left, right, front or back, as "
             "the speaker sees it) at one line with the target's side that way: their edges "
             "even, level or flush", "targets": 1,
             "parameters": {"side": ("left", "right", "front", "back")}},
    "midway": {"description": "the objects' centres halfway (or ``at`` that fraction of the "
               "way ``from`` an edge) along one way of the table, as the speaker sees it "
               "(depth: between front and back; length: between the ends), by the edge named "
               "along it", "parameters": {
                   "axis": ("depth", "length"), "at": (0.0, 1.0),
                   "from": ("front", "back", "left", "right"),
                   "edge": ("front", "back", "near", "far", "left", "right")}},
    "half": {"description": "the objects in one half of the table, as the speaker sees it",
             "parameters": {"half": _SIDES, "far": (bool, str), "kept": bool,
                            "kept_beside": bool, "wholly": ("yes",)}},
    "half_other": {"description": "the objects in the half opposite the one named",
                   "parameters": {"half": _SIDES}},
    "my_side": {"description": "the objects on the speaker's side of the table"},
    "edge": {"description": "the objects by one edge of the table (near: the speaker's)",
             "parameters": {"edge": ("front", "back", "near", "far", "left", "right"),
                            "table_edge": ("front", "back", "left", "right"),
                            "flush": ("yes",)}},
    "fraction": {"description": "the objects in a third, quarter or fifth of the table by "
                 "one edge (or the middle one)",
                 "parameters": {"fside": ("left", "right", "back", "front", "far", "near",
                                          "rear", "top", "bottom"),
                                "mid": ("middle", "centre", "center", "central"),
                                "part": ("third", "quarter", "fifth"), "kept": bool}},
    "sequence": {"description": "the objects in the order given, left to right (or front to "
                 "back; or, axis 'out', going out from the target, nearest first)",
                 "parameters": {"reverse": bool, "axis": ("width", "depth", "lateral", "out"),
                                         "first": str, "start": str}},
    "clear_region": {"description": "nothing in one half of the table (the objects in the "
                     "other), or in an end's outer third or a corner, or in a patch of a size "
                     "said (width by depth, table units, at the centre, by an edge or in a "
                     "corner; ``whole``: a strip or band running the table's whole length or "
                     "depth; judged)",
                     "parameters": {"half": _SIDES, "side": _SIDES, "lr": _LR,
                                    "fside": (*_SIDES, "far", "near"),
                                    "region": ("half", "end", "corner", "fraction", "patch",
                                               "line"), "axis": ("depth", "width"),
                                    "at": ("centre", *_SIDES, "front_left", "front_right",
                                           "back_left", "back_right"), "width": (0.0, 10.0),
                                    "depth": (0.0, 10.0), "whole": ("length", "depth"),
                                    "fixed": bool}},
    "offset": {"description": "the objects' centre (of several, the largest's) a measured "
               "distance to one side of the table's centre, or of the target's centre when "
               "one is given, as the speaker sees it (table units of 0.32 m)", "targets": 0,
               "parameters": {"side": ("left", "right", "front", "back"),
                              **{k: _DISTANCE[k] for k in ("at_most", "at_least", "about",
                                                           "metres")}}},
    "distance": {"description": "a measured distance: at most / at least / about a length "
                 "(table units of 0.32 m; ``metres`` says it in metres) from the target, "
                 "from an edge, apart, or from the person named (``person``: the centre's "
                 "distance from their seat; ``apart``: every two of them; ``sides_said``: "
                 "the side each is on said by another wish, the gap judged only)", "targets": 0,
                 "people": True, "parameters": {**_DISTANCE, "sides_said": bool}},
    "stack": {"description": "the objects stacked, the first at the bottom"},
    "sorted": {"description": "the objects in a row by size, smallest first"},
    "sorted_descending": {"description": "the objects in a row by size, largest first"},
    "row": {"description": "the objects side by side in a row"},
    "together": {"description": "the objects together"},
    "apart": {"description": "the objects apart from one another"},
    "swap": {"description": "two kinds of object exchange places: each takes every place "
             "the family gives the other (of several, those of the same number swap); two "
             "things, each also within 0.08 of where grounding the family's own relations "
             "alone puts the other",
             "parameters": {"relations": list, "family": list}},
    "clear_centre": {"description": "the objects out of the middle of the table"},
    "clear_edges": {"description": "the objects clear of the table's edges"},
    "sets": {"description": "each set of objects together, the sets apart",
             "parameters": {"sets": list, "untied": list}},
    "unsupported_negation": {"description": "the opposite of a kind the library has no "
                             "relation for (checked on the layout only)", "targets": 0,
                             "people": True, "parameters": {"asked": str, "side": _LR,
                                                            "lr": _LR, "hour": (1, 12)}},
    "relation": {"description": "a relation of the library by name (``relations``)",
                 "targets": 0, "parameters": {"relation": str, "value": (0.0, 10.0)}},
}.items()}


class Person(BaseModel):
    """One person at the table."""

    model_config = ConfigDict(extra="forbid")

    name: str = Field(min_length=1, max_length=60, description="how wishes and ``beside`` "
                      "name them ('you' for the speaker when unnamed, 'guest 2', 'Sam')")
    kind: Literal["adult", "child"] = "adult"
    handedness: Hand = "right"
    hands: dict[str, Hand] = Field(default_factory=dict, description="the hand for one "
                                   "activity where it differs ('write': 'left')")
    speaker: bool = Field(default=False, description="the person making the request")
    seat: Side | None = Field(default=None, description="the table edge they sit at: front "
                              "(where the speaker sits unless asked), back, left or right")
    beside: str | None = Field(default=None, max_length=60,
                               description="the name of the person they sit next to")
    source: Source | None = Field(default=None, description="where it came from")


class Wish(BaseModel):
    """One placement asked for."""

    model_config = ConfigDict(extra="forbid")

    kind: str = Field(description="one of WISH_KINDS (setitup schema request lists them)")
    objects: list[str] = Field(default_factory=list, max_length=200)
    targets: list[str] = Field(default_factory=list, max_length=20)
    people: list[str] = Field(default_factory=list, max_length=20, description="names of "
                              "people, or 'speaker', 'other', 'child', 'all'")
    parameters: dict[str, Any] = Field(default_factory=dict)
    negated: bool = Field(default=False, description="the opposite of the kind is asked")
    text: str = Field(default="", max_length=1000, description="the words it was read from")
    source: Source | None = None

    @model_validator(mode="after")
    def _known_kind(self) -> Wish:
        spec = WISH_KINDS.get(self.kind)
        if spec is None:
            raise ValueError(f"no wish kind {self.kind!r} (kinds: {', '.join(WISH_KINDS)})")
        if not self.objects:
            raise ValueError(f"a {self.kind!r} wish needs at least one object")
        allowed = {**_COMMON, **spec.parameters}
        for name, value in self.parameters.items():
            if name not in allowed:
                raise ValueError(f"parameter {name!r} is not one of a {self.kind!r} wish's "
                                 f"({', '.join(spec.parameters) or 'none'})")
            problem = _bad_value(allowed[name], value)
            if problem:
                raise ValueError(f"parameter {name!r}: {problem}")
        if not self.text:
            self.text = describe(self)
        return self


def wish_kinds_schema(schema: dict[str, Any]) -> dict[str, Any]:
    """The request's JSON Schema with each wish kind, what it asks and its parameters
    written into ``Wish.kind`` (the model checks them; the schema tells a caller)."""
    def shown(spec: Any) -> Any:
        if spec in (bool, str, list):
            return spec.__name__
        if isinstance(spec, tuple) and all(isinstance(v, type) for v in spec):
            return " or ".join(v.__name__ for v in spec)
        if isinstance(spec, tuple) and len(spec) == 2 and all(
                isinstance(v, int | float) for v in spec):
            return {"minimum": spec[0], "maximum": spec[1]}
        return list(spec)

    relations = schema.get("properties", {}).get("relations")
    if relations is not None:  # also as text, 'NAME(a, b[, value])', or [name, a, b]
        relations["items"] = {"anyOf": [
            relations["items"], {"type": "string", "pattern": r"^\s*[A-Za-z_]\w*\s*\(.*\)\s*$"},
            {"type": "array", "items": {"type": "string"}, "minItems": 2}]}
    wish = schema.get("$defs", {}).get("Wish")
    if wish is not None:
        wish["properties"]["kind"]["enum"] = list(WISH_KINDS)
        wish["properties"]["parameters"]["x-common"] = {p: shown(v) for p, v in _COMMON.items()}
        wish["properties"]["kind"]["x-kinds"] = {
            name: {"description": k.description, "targets": k.targets, "people": k.people,
                   "parameters": {p: shown(v) for p, v in k.parameters.items()}}
            for name, k in WISH_KINDS.items()}
    return schema


def _bad_value(spec: Any, value: Any) -> str | None:
    """Why ``value`` does not fit ``spec`` (None: it does)."""
    if spec is bool:
        return None if isinstance(value, bool) else f"expected true or false, got {value!r}"
    if spec in (str, list):
        return None if isinstance(value, spec) else f"expected a {spec.__name__}, got {value!r}"
    if isinstance(spec, tuple) and len(spec) == 2 and all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in spec):
        if isinstance(value, bool) or not isinstance(value, int | float):
            return f"expected a number, got {value!r}"
        low, high = spec
        return None if low <= value <= high else f"{value} is out of range {low}..{high}"
    if isinstance(spec, tuple) and all(isinstance(v, type) for v in spec):
        return None if isinstance(value, spec) else f"got {value!r}"
    return None if value in spec else f"{value!r} is not one of {', '.join(map(str, spec))}"


def describe(wish: Wish) -> str:
    """A wish in plain words, for a wish given without the words it came from."""
    said = " ".join(f"{k}={v}" for k, v in wish.parameters.items() if k != "said")
    whom = ", ".join([*wish.targets, *wish.people])
    return (("not " if wish.negated else "") + f"{', '.join(wish.objects)}: {wish.kind}"
            + (f" {whom}" if whom else "") + (f" ({said})" if said else ""))


class ExplicitRelation(BaseModel):
    """A relation of the library asked for by name: ``NAME(a, b[, value])``; ``value`` in
    metres, for a relation that takes one (``RelationInfo.parameter``)."""

    model_config = ConfigDict(extra="forbid")

    relation: str = Field(min_length=1, max_length=100)
    objects: list[str] = Field(min_length=1, max_length=32)
    value: float | None = Field(default=None, ge=0, le=10)
    source: Source | None = None

    @model_validator(mode="before")
    @classmethod
    def _from_text(cls, data: Any) -> Any:
        if isinstance(data, str):
            return parse_relation(data)
        if isinstance(data, list | tuple) and data and all(isinstance(x, str) for x in data):
            return {"relation": data[0], "objects": list(data[1:])}
        return data

    def __str__(self) -> str:
        value = [] if self.value is None else [f"{self.value:g}"]
        return f"{self.relation}({', '.join([*self.objects, *value])})"


def parse_relation(text: str) -> dict[str, Any]:
    """``"left_of(fork_1, plate_1)"`` or ``"away_from(cup, laptop, 0.4)"`` as the fields of an
    ``ExplicitRelation``; raises ``ValueError`` saying what is wrong with the text."""
    m = re.fullmatch(r"\s*([A-Za-z_][\w]*)\s*\((.*)\)\s*", text)
    if not m:
        raise ValueError(f"{text!r} is not NAME(object, ...[, value]), e.g. "
                         "'left_of(fork_1, plate_1)'")
    args = [a.strip() for a in m.group(2).split(",")]
    if not args or any(not a for a in args):
        raise ValueError(f"{text!r}: an empty argument")
    value = None
    try:
        value = float(args[-1])
        args = args[:-1]
    except ValueError:
        pass
    if not args:
        raise ValueError(f"{text!r}: no objects")
    out: dict[str, Any] = {"relation": m.group(1), "objects": args}
    if value is not None:
        out["value"] = value
    return out


class Request(BaseModel):
    """What a request asks, exactly. A field left out is the family's to decide (or, beside
    prose, what the prose says)."""

    model_config = ConfigDict(extra="forbid")

    version: Literal[1] = REQUEST_VERSION
    people: list[Person] | None = Field(default=None, max_length=24, description="everyone "
                                        "at the table (left out: the family counts them)")
    seating: Literal["across", "side_by_side", "ends", "head", "split", "by_kind",
                     "staggered"] | None = \
        Field(default=None, description="how people sit: facing each other, side by side, one "
              "at each end, one at the head, split over the long sides, children apart")
    split: list[int] | None = Field(default=None, min_length=2, max_length=2,
                                    description="with seating 'split': how many on each long "
                                    "side")
    neighbour_side: Hand | None = Field(default=None, description="where the second person "
                                        "sits, seen by the speaker")
    adjacent: bool | None = Field(default=None, description="the speaker and the next person "
                                  "right next to each other")
    blocked: list[Side] | None = Field(default=None, description="sides nobody sits at")
    room: dict[Side, str] | None = Field(default=None, description="what the room has at a "
                                         "side of the table ('back': 'wall')")
    wishes: list[Wish] = Field(default_factory=list, max_length=100)
    relations: list[ExplicitRelation] = Field(default_factory=list, max_length=100)
    unwanted: list[str] | None = Field(default=None, max_length=200,
                                       description="objects not wanted: out of everyone's way")
    occasion: list[str] | None = Field(default=None, max_length=50, description="words the "
                                       "family's rules read for style and activity")
    roles: dict[str, str] = Field(default_factory=dict, description="objects the catalog "
                                  "lacks -> the catalog role each plays")

    @field_validator("occasion")
    @classmethod
    def _words(cls, v: list[str] | None) -> list[str] | None:
        if v is not None and any(len(w) > 60 for w in v):
            raise ValueError("an occasion word is longer than 60 characters")
        return v

    @model_validator(mode="after")
    def _people_agree(self) -> Request:
        names = [p.name for p in self.people or []]
        twice = sorted({n for n in names if names.count(n) > 1})
        if twice:
            raise ValueError(f"people: {', '.join(twice)} named twice")
        if sum(p.speaker for p in self.people or []) > 1:
            raise ValueError("people: more than one speaker")
        for p in self.people or []:
            if p.beside is not None and p.beside not in names:
                raise ValueError(f"people: {p.name} sits beside {p.beside!r}, who is not "
                                 f"among the people ({', '.join(names)})")
            if p.beside == p.name:
                raise ValueError(f"people: {p.name} cannot sit beside themselves")
        if self.seating == "split" and not self.split:
            raise ValueError("seating 'split' needs split: [on one side, on the other]")
        return self

    def is_empty(self) -> bool:
        """Says nothing: no field set but the version."""
        return not (self.model_fields_set - {"version"})


def check(request: Request, scene_names: list[str], relations: dict[str, Any] | None = None,
          source: str = "request") -> None:
    """Raise ``InvalidInputError`` naming the field where ``request`` speaks of an object
    not in the scene, a person not among its people, or a relation the registry
    (``relations``: name -> Relation) lacks, takes other arguments, or no value."""
    names = set(scene_names)
    shown = ", ".join(sorted(names))
    people = [p.name for p in request.people or []]

    def objects(where: str, listed: list[str]) -> None:
        for i, name in enumerate(listed):
            if name not in names:
                raise InvalidInputError(f"{source}: {where}[{i}]: no object {name!r} in the "
                                        f"scene (objects: {shown})")

    for i, wish in enumerate(request.wishes):
        objects(f"wishes[{i}].objects", wish.objects)
        objects(f"wishes[{i}].targets", wish.targets)
        for j, who in enumerate(wish.people):
            if who not in PERSON_WORDS and who not in people:
                raise InvalidInputError(
                    f"{source}: wishes[{i}].people[{j}]: no person {who!r} (people: "
                    f"{', '.join([*people, *PERSON_WORDS])})")
        spec = WISH_KINDS[wish.kind]
        if spec.targets and len(wish.targets) < spec.targets and not (
                spec.people and wish.people):
            raise InvalidInputError(f"{source}: wishes[{i}]: a {wish.kind!r} wish needs "
                                    f"{spec.targets} target(s)" + (" or people" if spec.people
                                                                   else ""))
    objects("unwanted", request.unwanted or [])
    objects("roles", list(request.roles))
    for i, rel in enumerate(request.relations):
        where = f"--relation {rel}" if rel.source == "option" else f"{source}: relations[{i}] {rel}"
        if relations is not None:
            check_relation(rel, relations, where)
        for name in rel.objects:
            if name not in names:
                raise InvalidInputError(f"{where}: no object {name!r} in the scene (objects: "
                                        f"{shown})")


def check_relation(rel: ExplicitRelation, relations: dict[str, Any], where: str) -> None:
    """The registry's word on one explicit relation: its name, arity and value."""
    relation = relations.get(rel.relation)
    if relation is None:
        close = difflib.get_close_matches(rel.relation, list(relations), n=3, cutoff=0.6)
        raise InvalidInputError(f"{where}: no relation {rel.relation!r}"
                                + (f" (did you mean {', '.join(close)}?)" if close else
                                   " (setitup relations list shows them)"))
    info = relation.info
    if not info.arity.accepts(len(rel.objects)):
        raise InvalidInputError(f"{where}: {rel.relation} is {info.arity}: it takes "
                                f"{_count(info.arity)} object(s), got {len(rel.objects)}")
    if len(set(rel.objects)) != len(rel.objects):
        raise InvalidInputError(f"{where}: an object appears twice")
    parameter = getattr(info, "parameter", None)
    if rel.value is not None and parameter is None:
        raise InvalidInputError(f"{where}: {rel.relation} takes no value")
    if rel.value is not None and not parameter.minimum <= rel.value <= parameter.maximum:
        raise InvalidInputError(f"{where}: value {rel.value:g} is out of range "
                                f"{parameter.minimum:g}..{parameter.maximum:g} "
                                f"({parameter.description})")


def _count(arity) -> str:
    if arity.is_fixed:
        return str(arity.min)
    return f"{arity.min} to {arity.max}" if arity.max else f"{arity.min} or more"


def sourced(request: Request, source: Source) -> Request:
    """``request`` with every person, wish and relation marked as coming from ``source``
    (a saved plan's marks give way: the caller is where they come from now)."""
    def mark(items):
        return [x.model_copy(update={"source": source}) for x in items]

    return request.model_copy(update={
        "people": None if request.people is None else mark(request.people),
        "wishes": mark(request.wishes), "relations": mark(request.relations)})
