"""Hinges: the one way a relation's violation counts how far past a threshold a scene is, and
the one switch that tightens every threshold at once (``tightened``), which grounding uses to
aim inside relations and ``Relation.margin`` to measure how far inside a scene is."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

import numpy as np

_SLACK: ContextVar[float | np.ndarray] = ContextVar("setitup_slack", default=0.0)


def relu(x: np.ndarray) -> np.ndarray:
    """A hinge: how far ``x`` (a quantity that must be <= 0) is past its threshold.

    Inside ``tightened(s)`` every hinge counts from ``-s`` instead of 0, i.e. each threshold
    built with it is tightened by ``s``: that is how grounding aims a layout *inside* its
    relations and how ``Relation.margin`` measures how far inside it is. A violation written
    as a sum of these hinges gets both for free (``Relation.margins``).
    """
    slack = _SLACK.get()
    if isinstance(slack, np.ndarray):  # one slack per batch row
        x = np.asarray(x)
        if x.ndim > 1:
            slack = slack.reshape((-1,) + (1,) * (x.ndim - 1))
    elif not slack:  # untightened: nothing to add (refinement and scoring call this a lot)
        return np.maximum(x, 0.0)
    out = np.add(x, slack)
    if isinstance(out, np.ndarray) and out.dtype.kind == "f":
        # In place on the sum: refinement evaluates thousands of hinges a request, and this
        # saves one temporary each.
        return np.maximum(out, 0.0, out=out)
    return np.maximum(out, 0.0)


@contextmanager
def tightened(slack: float | np.ndarray) -> Iterator[None]:
    """Evaluate violations with every ``relu`` threshold tightened by ``slack`` (table units;
    radians for angles), a scalar or one value per batch row."""
    token = _SLACK.set(slack)
    try:
        yield
    finally:
        _SLACK.reset(token)
