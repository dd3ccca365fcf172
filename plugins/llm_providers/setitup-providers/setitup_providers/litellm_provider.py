"""The ``litellm`` provider: hosted APIs and local servers through litellm.

litellm takes seconds to import, so it is imported on first use, and only after
``LITELLM_LOCAL_MODEL_COST_MAP=True`` is set: offline, its cost-map download otherwise makes the
process abort at exit. Keys come from the environment (litellm's own variable names); a
missing one is named before any request. Transient errors (rate limits, timeouts, an
unreachable or overloaded server) are retried a bounded number of times with exponential
backoff; the rest fail at once with a one-line reason. Models that support it get the
answer's JSON schema as ``response_format``; others get plain text (the planner parses both).

A model spec may end in ``@URL`` to name an OpenAI-compatible server:
``openai/qwen2.5-7b@http://localhost:8000/v1`` (vLLM, llama.cpp, LM Studio ...).
"""

from __future__ import annotations

import os
import re
import time
from typing import Any

from setitup.providers import ChatModel, Completion, LLMError, LLMProvider

#: Seconds one request may take, and transient-error retries after the first try.
TIMEOUT = 120.0
RETRIES = 3
BACKOFF = 2.0  # seconds before the first retry; doubles each time

_SECRET = re.compile(r"(KEY|TOKEN|SECRET|PASSWORD|CREDENTIAL)", re.I)
_sleep = time.sleep  # tests replace it


def _litellm():
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    import litellm

    litellm.suppress_debug_info = True
    return litellm


def _first_line(exc: BaseException) -> str:
    text = str(getattr(exc, "message", None) or exc).strip()
    text = re.sub(r"^(?:litellm\.\w+:\s*)+", "", text)
    return (text.splitlines() or [type(exc).__name__])[0][:240]


class LiteLLMModel(ChatModel):
    def __init__(self, spec: str, timeout: float = TIMEOUT, retries: int = RETRIES):
        model, _, base = spec.partition("@")
        self.model, self.api_base = model.strip(), base.strip() or None
        self.id = f"litellm:{spec}"
        self.timeout, self.retries = timeout, retries
        litellm = _litellm()
        try:
            litellm.get_llm_provider(self.model, api_base=self.api_base)
        except Exception as exc:  # litellm raises its BadRequestError subclasses here
            raise LLMError(f"unknown model {self.model!r}: litellm knows no provider for it "
                           "(write provider/model, e.g. openai/gpt-4o-mini, "
                           "ollama_chat/llama3.1, anthropic/claude-3-5-haiku-latest)") from exc
        if self.api_base is None:
            env = litellm.validate_environment(model=self.model)
            missing = [k for k in env.get("missing_keys", []) if _SECRET.search(k)]
            if missing:
                raise LLMError(f"model {self.model!r} needs the environment variable"
                               f"{'s' if len(missing) > 1 else ''} {', '.join(missing)}, "
                               "which is not set")
        try:
            self.structured = bool(litellm.supports_response_schema(model=self.model))
        except Exception:
            self.structured = False

    def complete(self, messages: list[dict[str, str]], schema: dict[str, Any] | None = None,
                 **params: Any) -> Completion:
        litellm = _litellm()
        kwargs: dict[str, Any] = {"model": self.model, "messages": messages,
                                  "timeout": self.timeout, **params}
        if self.api_base:
            kwargs["api_base"] = self.api_base
        if schema is not None and self.structured:
            kwargs["response_format"] = {"type": "json_schema", "json_schema": {
                "name": "answer", "schema": schema, "strict": False}}
        transient = (litellm.RateLimitError, litellm.Timeout, litellm.APIConnectionError,
                     litellm.ServiceUnavailableError, litellm.InternalServerError,
                     litellm.BadGatewayError)
        delay = BACKOFF
        for attempt in range(self.retries + 1):
            try:
                response = litellm.completion(**kwargs)
                break
            except transient as exc:
                if attempt == self.retries:
                    raise LLMError(self._describe(exc, litellm, attempt + 1)) from None
                _sleep(delay)
                delay *= 2
            except Exception as exc:
                raise LLMError(self._describe(exc, litellm, attempt + 1)) from None
        choice = response.choices[0]
        text = getattr(choice.message, "content", None) or ""
        usage = getattr(response, "usage", None)
        try:
            cost = float(litellm.completion_cost(completion_response=response) or 0.0)
        except Exception:
            cost = 0.0  # no price known for this model (local servers)
        return Completion(text=text, model=str(getattr(response, "model", None) or self.model),
                          input_tokens=int(getattr(usage, "prompt_tokens", 0) or 0),
                          output_tokens=int(getattr(usage, "completion_tokens", 0) or 0),
                          cost_usd=cost)

    def _describe(self, exc: Exception, litellm, tries: int) -> str:
        m, why = self.model, _first_line(exc)
        if isinstance(exc, litellm.AuthenticationError):
            return f"authentication failed for {m!r}: check its API key ({why})"
        if isinstance(exc, litellm.NotFoundError):
            return f"unknown model {m!r}: the provider does not serve it ({why})"
        if isinstance(exc, litellm.ContextWindowExceededError):
            return f"the prompt is longer than the context window of {m!r} ({why})"
        if isinstance(exc, litellm.APIConnectionError):
            where = self.api_base or "the provider's server"
            return f"cannot reach {where} for {m!r} after {tries} tries ({why})"
        if isinstance(exc, litellm.Timeout):
            return f"{m!r} did not answer within {self.timeout:g}s, {tries} tries ({why})"
        if isinstance(exc, litellm.RateLimitError):
            return f"{m!r} is rate-limited; gave up after {tries} tries ({why})"
        return f"{m!r} failed: {type(exc).__name__}: {why}"


class LiteLLMProvider(LLMProvider):
    name = "litellm"
    description = ("any litellm model: hosted APIs (keys from the environment), Ollama "
                   "(ollama_chat/...), vLLM or any OpenAI-compatible server (model@URL)")

    def model(self, spec: str) -> ChatModel:
        try:
            import importlib.util

            found = importlib.util.find_spec("litellm") is not None
        except ValueError:
            found = False
        if not found:
            raise LLMError("the litellm provider needs litellm: pip install 'setitup[llm]'")
        return LiteLLMModel(spec)
