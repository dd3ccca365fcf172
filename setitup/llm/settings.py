"""``LLMSettings``: how the language-model calls of one plan, evaluation or batch may be made.

One model travels from the CLI (``--api-base``, ``--llm-option``, ``--max-cost``) or the
Python API through the planners to the client, and on to worker processes as plain data. The
ceilings are why it exists: every call asks for at most ``max_tokens`` of answer, one plan
spends at most ``token_budget`` tokens, and one run (``run``: a plan, or every plan of an
evaluation or a batch, across worker processes) at most ``max_cost_usd`` dollars.
"""

from __future__ import annotations

import uuid
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, field_validator

#: The answer length every call asks for (the paper's answers are a few hundred tokens).
MAX_TOKENS = 4096
#: The one retry of a truncated answer asks for this many times more, up to ``MAX_TOKENS_CAP``.
TRUNCATED_GROWTH = 4
MAX_TOKENS_CAP = 16384
#: Input plus output tokens one plan may spend (induction, binding and every reflection).
TOKEN_BUDGET = 400_000


class LLMSettings(BaseModel):
    model_config = ConfigDict(extra="forbid")

    api_base: str | None = Field(default=None, description="an OpenAI-compatible server's URL "
                                 "(vLLM, llama.cpp, LM Studio, a proxy); --api-base")
    options: dict[str, Any] = Field(default_factory=dict, description="extra parameters for "
                                    "every call (--llm-option KEY=VALUE): temperature, "
                                    "api_key, extra_headers, ...")
    max_tokens: int = Field(default=MAX_TOKENS, ge=16, le=1_000_000)
    token_budget: int = Field(default=TOKEN_BUDGET, ge=1)
    max_cost_usd: float | None = Field(default=None, ge=0, description="--max-cost USD")
    run: str = Field(default_factory=lambda: uuid.uuid4().hex,
                     description="the ledger entry the cost ceiling counts against")

    @field_validator("options")
    @classmethod
    def _no_reserved(cls, value: dict[str, Any]) -> dict[str, Any]:
        reserved = {"model", "messages", "stream", "n"} & set(value)
        if reserved:
            raise ValueError(f"--llm-option cannot set {', '.join(sorted(reserved))}")
        return value

    def for_request(self, api_base: str | None) -> LLMSettings:
        """These settings with a request's own ``api_base`` laid over the caller's (a batch
        line's or an HTTP body's), where it names one."""
        return self.model_copy(update={"api_base": api_base}) if api_base else self


def parse_option(text: str) -> tuple[str, Any]:
    """``KEY=VALUE`` from the command line; the value is read as JSON where it parses
    (``temperature=0``, ``extra_headers={"X-Org": "a"}``), else kept as a string."""
    import json

    from setitup.errors import InvalidInputError

    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not key or not key.replace("_", "").replace("-", "").isalnum():
        raise InvalidInputError(f"--llm-option {text.split('=')[0]!r}...: write KEY=VALUE, "
                                "e.g. --llm-option temperature=0")
    try:
        value = json.loads(raw)
    except ValueError:
        value = raw
    return key, value


def settings_from_cli(api_base: str | None, options: list[str] | None,
                      max_cost: float | None) -> LLMSettings:
    """The settings the CLI's ``--api-base``, ``--llm-option`` and ``--max-cost`` give."""
    from setitup.io import validate

    parsed = dict(parse_option(o) for o in options or [])
    fields: dict[str, Any] = {"api_base": api_base, "max_cost_usd": max_cost}
    if "max_tokens" in parsed:  # the ceiling, not an extra parameter
        fields["max_tokens"] = parsed.pop("max_tokens")
    return validate(LLMSettings, {**fields, "options": parsed}, "LLM settings")
