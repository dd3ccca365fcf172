"""The LLMProvider interface: how the LLM planners reach a language model.

Providers are plugins (``setitup.llm_providers``) so that hosted APIs, local servers and
offline replays of hand-written answers all slot in the same way. A *model spec* names a
provider and a model: ``script:answers.json`` is the ``script`` provider with model
``answers.json``; a spec whose prefix before ``:`` is no registered provider
(``gpt-4o-mini``, ``ollama_chat/llama3:8b``) goes to the default provider, ``litellm``.

A provider's answer is untrusted text: the planner parses it as data, validates it and never
executes it.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

from pydantic import BaseModel, Field

from setitup.errors import SetItUpError

#: The provider a model spec without a registered ``provider:`` prefix goes to.
DEFAULT_PROVIDER = "litellm"


def estimate_tokens(messages: list[dict[str, str]]) -> int:
    """A chat's input tokens, over-estimated (about three characters a token, plus each
    message's framing): what the ceilings count before a call is made."""
    return sum(len(m.get("content") or "") for m in messages) // 3 + 8 * len(messages)


class LLMError(SetItUpError):
    """A language model could not answer: no key, unknown model, unreachable server, context
    too long, or the provider gave up after its retries. The message is one line, with every
    credential redacted (``setitup.llm.redact``): it reaches stderr, logs and batch records."""

    def __init__(self, message: str):
        from setitup.llm.redact import printable, redact

        super().__init__(printable(redact(" ".join(str(message).split()))))


class Completion(BaseModel):
    """One answer of a model, with what it cost."""

    text: str
    model: str = Field(description="the model id that answered")
    input_tokens: int = 0
    output_tokens: int = 0
    cost_usd: float = 0.0
    cached: bool = False
    finish_reason: str | None = Field(default=None, description="why the model stopped: stop, "
                                      "length (cut off at max_tokens), ...")

    @property
    def truncated(self) -> bool:
        return self.finish_reason == "length"


class ChatModel(ABC):
    """A connected model: ``id`` names it in the cache and the logs (never a secret)."""

    id: str
    #: False for models whose answers must not be cached (a script replays answers in order).
    cacheable: bool = True
    #: True when the model answers in a JSON schema it is given (structured output): the
    #: planners then send the schema and describe its fields, and ask for no text format.
    structured: bool = False

    @abstractmethod
    def complete(self, messages: list[dict[str, str]], schema: dict[str, Any] | None = None,
                 **params: Any) -> Completion:
        """The reply to a chat ``messages`` list (``role``/``content`` dicts). ``schema`` is a
        JSON schema the answer should follow, where the model supports structured output.
        ``params`` always holds ``max_tokens``; set ``Completion.finish_reason``."""

    def cache_identity(self) -> dict[str, Any]:
        """What besides ``id`` decides the answers (a server's URL from the environment,
        say); part of the cache key. Never a credential."""
        return {}

    def estimate_cost(self, messages: list[dict[str, str]], max_tokens: int) -> float:
        """The most a call could cost in dollars (0 where the price is unknown: a local
        server); ``--max-cost`` reserves it before the call."""
        return 0.0


class LLMProvider(ABC):
    """Set ``name`` and ``description``; implement ``model``."""

    name: str
    description: str = ""
    #: True when the provider needs no network and no key (usable in tests and CI).
    offline: bool = False

    @abstractmethod
    def model(self, spec: str, api_base: str | None = None) -> ChatModel:
        """Connect to model ``spec`` (the part of the model spec after ``name:``), at server
        ``api_base`` when given (``--api-base``; passed only when set); raise ``LLMError``
        with a one-line reason when it cannot be used (a missing key, say)."""

    def __repr__(self) -> str:
        return f"<LLMProvider {self.name}>"


def split_model_spec(spec: str, providers: dict[str, LLMProvider]) -> tuple[str, str]:
    """``(provider name, model)`` for a model spec; see the module docstring."""
    spec = spec.strip()
    if not spec:
        raise LLMError("the model spec is empty (e.g. --model gpt-4o-mini, "
                       "--model ollama_chat/llama3, --model script:answers.json)")
    prefix, sep, rest = spec.partition(":")
    if sep and prefix in providers:
        if not rest.strip():
            raise LLMError(f"model spec {spec!r} names provider {prefix!r} but no model")
        return prefix, rest.strip()
    return DEFAULT_PROVIDER, spec
