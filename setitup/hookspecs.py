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

#: The plugin API this version of setitup implements. A plugin module declares the API it targets
#: with a module attribute ``SETITUP_PLUGIN_API = 1``; a plugin for another major API is reported
#: and not loaded.
PLUGIN_API = 1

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
