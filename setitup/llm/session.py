"""A command's session with its language models: what one ``eval``, ``batch`` or ``serve``
worker shares across the requests it plans.

Without it each request connects anew and, for a model whose answers are not cached (a
``script``, a relay, ``--no-cache``), induces the family's rule template again: ten requests,
ten inductions of some 33,000 characters each. In a session each model spec is connected
once (so a script's answers run on in order across the command: the template first, then
each request's binding) and each rule template is induced once per family, model and
relation library, then reused. ``executors.prepare_worker`` begins one in every worker
process; the in-process executor, for the command it runs. A single ``plan`` or ``arrange``
has none and behaves as it always has.

A process pool's workers each have their own session: a model that is cached induces once
in all (the template store's lock); one that is not induces once per worker.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any


@dataclass
class Session:
    models: dict[tuple, Any] = field(default_factory=dict)  # (spec, api_base) -> ChatModel
    templates: dict[str, Any] = field(default_factory=dict)  # template key -> Template


_CURRENT: dict[str, Session | None] = {"session": None}


def current() -> Session | None:
    return _CURRENT["session"]


def begin() -> Session:
    """This process's session, begun where none is (a worker's, for its life)."""
    if _CURRENT["session"] is None:
        _CURRENT["session"] = Session()
    return _CURRENT["session"]


@contextmanager
def command_session() -> Iterator[Session]:
    """A session for the block (the in-process executor's command); one already begun is
    kept and reused."""
    if _CURRENT["session"] is not None:
        yield _CURRENT["session"]
        return
    _CURRENT["session"] = Session()
    try:
        yield _CURRENT["session"]
    finally:
        _CURRENT["session"] = None
