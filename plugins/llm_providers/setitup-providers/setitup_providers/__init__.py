"""Built-in LLM providers, registered through ``setitup.llm_providers`` like any third party's.

- ``litellm``: any litellm model string: hosted APIs (keys from the environment), local servers
  (``ollama_chat/...``, vLLM, any OpenAI-compatible base URL). The default provider: a model
  spec without a ``provider:`` prefix goes here. litellm is imported only when it is used.
- ``script``: answers from a JSON file (a list of strings), in order; for tests, demos and bug
  reports that drive the whole pipeline without a network (``script:answers.json``).
- ``relay``: answers through a folder, one file per chat (``relay:DIR``): whoever answers the
  prompt (a person, an assistant model) writes the answer beside it.
"""

from __future__ import annotations

from setitup.plugin import hookimpl

from .litellm_provider import LiteLLMProvider
from .relay import RelayProvider
from .script import ScriptProvider

SETITUP_PLUGIN_API = 1


@hookimpl
def register_llm_providers(register) -> None:
    register(LiteLLMProvider())
    register(ScriptProvider())
    register(RelayProvider())
