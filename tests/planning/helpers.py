"""What the planning tests that write their own requests share: a plan on the family's default
objects (or the names given), a plan's relations as text, its wishes of a kind, and one diner's
things."""

from __future__ import annotations

from setitup import api
from setitup.registry import get_registry


def plan(family: str, text: str, names: list[str] | None = None):
    """The offline plan of ``text`` on ``names``, else the family's default request's objects."""
    if names is None:
        _, names = get_registry().family(family).default_request()
    return api.plan(family, text, names)


def texts(relations) -> set[str]:
    """Relations as their text ('left_of(fork_1, serving_plate_1)')."""
    return {str(g) for g in relations}


#: One diner's default things (the dining family's one-setting request).
ONE = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1"]


def wishes(p, kind: str) -> list:
    """The plan's wishes of one kind."""
    return [w for w in p.wishes if w.kind == kind]
