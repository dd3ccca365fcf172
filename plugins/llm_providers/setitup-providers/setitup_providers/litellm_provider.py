"""The ``litellm`` provider: hosted APIs and local servers through litellm.

litellm takes seconds to import, so it is imported on first use, and only after
``LITELLM_LOCAL_MODEL_COST_MAP=True`` is set: offline, its cost-map download otherwise makes the
process abort at exit. Keys come from the environment (litellm's own variable names); a
missing one is named before any request. Transient errors (rate limits, timeouts, an
unreachable or overloaded server) are retried a bounded number of times with exponential
backoff; the rest fail at once with a one-line reason. Models that support it get the
answer's JSON schema as ``response_format``; others get plain text (the planner parses both).

An OpenAI-compatible server (vLLM, llama.cpp, LM Studio, a proxy) is named with
``--api-base URL``, or by ending the model spec in ``@URL``
(``openai/qwen2.5-7b@http://localhost:8000/v1``): only an ``@`` followed by ``scheme://``
starts a URL, so model names with an ``@`` of their own
(``vertex_ai/claude-3-5-sonnet@20240620``) stay whole. litellm's own retries are turned off
(ours are the only ones, and they honour a server's ``Retry-After``).
"""

from __future__ import annotations

import os
import re
import time
from typing import Any

from setitup.plugin import ChatModel, Completion, LLMError, LLMProvider, estimate_tokens, redact

#: Seconds one request may take, and transient-error retries after the first try.
TIMEOUT = 120.0
RETRIES = 3
BACKOFF = 2.0  # seconds before the first retry; doubles each time
#: The longest a server's ``Retry-After`` is waited for before a retry.
MAX_RETRY_AFTER = 120.0
#: Environment variables litellm reads a server's URL from: part of the cache key.
_BASE_URL_ENV = re.compile(r"(_API_BASE|_BASE_URL|_API_URL|_ENDPOINT)$")
_URL_AT = re.compile(r"@(?=[A-Za-z][A-Za-z0-9+.\-]{0,20}://)")

_SECRET = re.compile(r"(KEY|TOKEN|SECRET|PASSWORD|CREDENTIAL)", re.I)
_sleep = time.sleep  # tests replace it


def _litellm():
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    import litellm

    litellm.suppress_debug_info = True
    return litellm


def split_api_base(spec: str) -> tuple[str, str | None]:
    """``(model, URL)`` of ``model@URL``; a spec with no ``@scheme://`` has no URL."""
    m = _URL_AT.search(spec)
    if m is None:
        return spec.strip(), None
    return spec[:m.start()].strip(), spec[m.end():].strip() or None


def retry_after(exc: BaseException) -> float | None:
    """Seconds a server asked us to wait (``Retry-After``: seconds or an HTTP date)."""
    from email.utils import parsedate_to_datetime

    headers = getattr(getattr(exc, "response", None), "headers", None) or {}
    extra = getattr(exc, "litellm_response_headers", None) or {}
    value = None
    for source in (extra, headers):
        try:
            value = source.get("retry-after") or source.get("Retry-After")
        except AttributeError:
            continue
        if value:
            break
    if not value:
        return None
    try:
        return max(0.0, float(value))
    except (TypeError, ValueError):
        pass
    try:
        return max(0.0, parsedate_to_datetime(str(value)).timestamp() - time.time())
    except (TypeError, ValueError, IndexError, OverflowError):
        return None


def _first_line(exc: BaseException) -> str:
    text = str(getattr(exc, "message", None) or exc).strip()
    text = re.sub(r"^(?:litellm\.\w+:\s*)+", "", text)
    return (text.splitlines() or [type(exc).__name__])[0][:240]


class LiteLLMModel(ChatModel):
    def __init__(self, spec: str, timeout: float = TIMEOUT, retries: int = RETRIES,
                 api_base: str | None = None):
        self.model, at_base = split_api_base(spec)
        self.api_base = api_base or at_base
        if not self.model:
            raise LLMError(f"model spec {spec!r} names no model before its URL")
        self.id = redact(f"litellm:{self.model}" + (f"@{self.api_base}" if self.api_base
                                                     else ""))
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

    def cache_identity(self) -> dict[str, Any]:
        env = {k: redact(v) for k, v in sorted(os.environ.items()) if _BASE_URL_ENV.search(k)}
        return {"api_base": redact(self.api_base or ""), "environment": env}

    def estimate_cost(self, messages: list[dict[str, str]], max_tokens: int) -> float:
        litellm = _litellm()
        prompt = estimate_tokens(messages)
        try:
            cost_in, cost_out = litellm.cost_per_token(model=self.model, prompt_tokens=prompt,
                                                       completion_tokens=max_tokens)
        except Exception:
            return 0.0  # no price known (a local server)
        return float(cost_in) + float(cost_out)

    def complete(self, messages: list[dict[str, str]], schema: dict[str, Any] | None = None,
                 **params: Any) -> Completion:
        litellm = _litellm()
        # num_retries / max_retries: litellm's and the OpenAI client's own retries, off
        kwargs: dict[str, Any] = {"model": self.model, "messages": messages,
                                  "timeout": self.timeout, "num_retries": 0, "max_retries": 0,
                                  **params}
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
                asked = retry_after(exc)
                _sleep(delay if asked is None else min(MAX_RETRY_AFTER, max(delay, asked)))
                delay *= 2
            except Exception as exc:
                raise LLMError(self._describe(exc, litellm, attempt + 1)) from None
        choices = getattr(response, "choices", None) or []
        if not choices:
            raise LLMError(f"{self.model!r} answered with no choices (an empty answer list)")
        choice = choices[0]
        message = getattr(choice, "message", None)
        text = getattr(message, "content", None) or ""
        if not isinstance(text, str):
            raise LLMError(f"{self.model!r} answered with {type(text).__name__} content, "
                           "not text")
        usage = getattr(response, "usage", None)
        try:
            cost = float(litellm.completion_cost(completion_response=response) or 0.0)
        except Exception:
            cost = 0.0  # no price known for this model (local servers)
        return Completion(text=text, model=str(getattr(response, "model", None) or self.model),
                          input_tokens=int(getattr(usage, "prompt_tokens", 0) or 0),
                          output_tokens=int(getattr(usage, "completion_tokens", 0) or 0),
                          cost_usd=cost, finish_reason=getattr(choice, "finish_reason", None))

    def _describe(self, exc: Exception, litellm, tries: int) -> str:
        m, why = self.model, _first_line(exc)
        if isinstance(exc, litellm.AuthenticationError):
            return f"authentication failed for {m!r}: check its API key ({why})"
        if isinstance(exc, litellm.NotFoundError):
            return f"unknown model {m!r}: the provider does not serve it ({why})"
        if isinstance(exc, litellm.ContextWindowExceededError):
            return f"the prompt is longer than the context window of {m!r} ({why})"
        # a refused connection comes as an APIConnectionError, or from the OpenAI client as
        # an InternalServerError saying "Connection error"
        if isinstance(exc, litellm.APIConnectionError) or "connection error" in why.lower():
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

    def model(self, spec: str, api_base: str | None = None) -> ChatModel:
        try:
            import importlib.util

            found = importlib.util.find_spec("litellm") is not None
        except ValueError:
            found = False
        if not found:
            raise LLMError("the litellm provider needs litellm: pip install 'setitup[llm]'")
        return LiteLLMModel(spec, api_base=api_base)
