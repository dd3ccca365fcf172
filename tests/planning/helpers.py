"""What the planning tests that write their own requests share: a plan on the family's default
objects (or the names given), and a plan's relations as text."""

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
