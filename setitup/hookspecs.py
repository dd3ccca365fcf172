"""The extension points of setitup: one ``register_*`` hook per kind of plugin.

A plugin module implements any of these with ``@setitup.hookimpl`` and is found through the
entry-point group of its kind (``setitup.relations``, ``setitup.task_families``,
``setitup.llm_providers``, ``setitup.planners``). Each hook receives a ``register`` callback
instead of returning values, as in Simon Willison's ``llm``: a plugin can register several
things, and the registry knows which plugin registered what.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pluggy

PROJECT = "setitup"

#: The plugin API this version of setitup implements (the compatibility policy is in
#: docs/plugins.md). API 1 is: these four hooks and their ``register`` callback, the names
#: exported by ``setitup.plugin`` with their documented signatures, the contract checks in
#: ``setitup.testing``, the data files of ``PackagedFamily`` and the weights format
#: ``setitup-denoiser/1``. Adding a hook, an optional method or a helper keeps the number;
#: removing or changing any of those makes it 2.
PLUGIN_API = 1


def supported_apis(declared: object) -> range | None:
    """The APIs a plugin module's ``SETITUP_PLUGIN_API`` declares: an int (exactly that API)
    or an inclusive ``(lowest, highest)`` pair; None when it is neither."""
    if isinstance(declared, bool):
        return None
    if isinstance(declared, int):
        return range(declared, declared + 1)
    if (isinstance(declared, tuple | list) and len(declared) == 2
            and all(isinstance(v, int) and not isinstance(v, bool) for v in declared)
            and declared[0] <= declared[1]):
        return range(declared[0], declared[1] + 1)
    return None


hookspec = pluggy.HookspecMarker(PROJECT)
hookimpl = pluggy.HookimplMarker(PROJECT)


@hookspec
def register_relations(register: Callable[[Any], None]) -> None:
    """Register relation types: call ``register(relation)`` with ``setitup.relation.Relation``
    instances (classifier, synthetic generator and, where trained, a denoiser)."""


@hookspec
def register_task_families(register: Callable[[Any], None]) -> None:
    """Register task families: call ``register(family)`` with ``setitup.family.TaskFamily``
    instances (sketch, table, catalog, examples, dev set, rule planner)."""


@hookspec
def register_llm_providers(register: Callable[[Any], None]) -> None:
    """Register LLM providers: call ``register(provider)`` with ``setitup.providers.LLMProvider``
    instances."""


@hookspec
def register_planners(register: Callable[[Any], None]) -> None:
    """Register planners: call ``register(planner)`` with ``setitup.planner.Planner``
    instances (from a request to relations to ground, or straight to poses)."""
