"""Built-in LLM providers.

The LLM planner (program induction, binding, self-reflection) and its providers — litellm for
hosted APIs and local servers, a replay provider for recorded answers, and an offline one — come
with the LLM-planner issue. Until then this distribution registers no provider; it exists so the
entry point, the listing and the tests are in place.
"""

from __future__ import annotations

from setitup import hookimpl

SETITUP_PLUGIN_API = 1


@hookimpl
def register_llm_providers(register) -> None:
    """No built-in provider yet (see the module docstring)."""
