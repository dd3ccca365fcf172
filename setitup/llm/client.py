"""``LLMClient``: one connected model behind the cache, the log and the ceilings.

Each call, in order: the cache (a hit costs nothing now, and says what it cost when made);
the ceilings (the plan's token budget and the run's ``--max-cost``: a call that could pass
one is not made, and the error says so); the model, asked for at most ``max_tokens``; a
truncated answer (``finish_reason`` ``length``) is asked for once more with a higher cap and
is never cached; then the log.
"""

from __future__ import annotations

import time
from typing import Any

from setitup.llm.redact import remember_credentials, remember_secret, url_secrets
from setitup.llm.settings import MAX_TOKENS_CAP, TRUNCATED_GROWTH, LLMSettings
from setitup.llm.store import Store, cache_key
from setitup.models import LLMUsage
from setitup.providers import ChatModel, Completion, LLMError, estimate_tokens, split_model_spec


class LLMBudgetError(LLMError):
    """The next call could pass the plan's token budget or the run's cost ceiling."""


class LLMClient:
    """Ask ``model``; answers come from the cache when ``cache`` is on and the exact same
    request (model, messages, every parameter, schema) was answered before."""

    def __init__(self, model: ChatModel, cache: bool = True, store: Store | None = None,
                 settings: LLMSettings | None = None):
        self.model = model
        self.cache = cache and model.cacheable
        self.store = store or Store()
        self.settings = settings or LLMSettings()
        self.usage = LLMUsage(model=model.id)

    def chat(self, messages: list[dict[str, str]], schema: dict[str, Any] | None = None,
             purpose: str = "", **params: Any) -> Completion:
        params = {**self.settings.options, **params}
        params.setdefault("max_tokens", self.settings.max_tokens)
        remember_credentials(params)
        key = cache_key(self.model.id, messages,
                        {**params, "_model": self._identity()}, schema)
        if self.cache:
            hit = self.store.get(key)
            if hit is not None:
                return self._replay(hit, key, messages, params, schema, purpose)
        answer = self._ask(messages, schema, purpose, key, params)
        if answer.truncated and params["max_tokens"] < MAX_TOKENS_CAP:
            grown = min(MAX_TOKENS_CAP, params["max_tokens"] * TRUNCATED_GROWTH)
            answer = self._ask(messages, schema, f"{purpose} (cut off, again)", key,
                               {**params, "max_tokens": grown})
        if self.cache and not answer.truncated:
            self.store.put(key, self.model.id, answer.model_dump(exclude={"cached"}))
        return answer

    def _identity(self) -> dict[str, Any]:
        """What besides its id decides the model's answers (models that do not derive from
        ``ChatModel`` have nothing more)."""
        return getattr(self.model, "cache_identity", dict)()

    def _replay(self, hit: dict[str, Any], key: str, messages, params, schema, purpose: str
                ) -> Completion:
        t0 = time.perf_counter()
        answer = Completion.model_validate({**hit, "cached": True})
        self._count(answer)
        self._record(purpose, key, messages, params, schema, t0, answer)
        return answer

    def _ask(self, messages, schema, purpose: str, key: str, params: dict[str, Any]
             ) -> Completion:
        """One call to the model within the ceilings, logged."""
        estimate = self._check_budgets(messages, params["max_tokens"])
        t0 = time.perf_counter()
        try:
            answer = estimated(self.model.complete(messages, schema, **params), messages)
        except LLMError as exc:
            self._settle(estimate, 0.0)
            self._record(purpose, key, messages, params, schema, t0, error=str(exc))
            raise
        self._settle(estimate, answer.cost_usd)
        self._count(answer)
        self._record(purpose, key, messages, params, schema, t0, answer)
        return answer

    def _record(self, purpose: str, key: str, messages, params, schema, started: float,
                answer: Completion | None = None, error: str | None = None) -> None:
        """One row of the exchange log: an answer (asked or cached) or an error."""
        cached = answer is not None and answer.cached
        spent = answer.cost_usd if answer is not None and not cached else 0.0
        self.store.log(model=self.model.id, purpose=purpose, key=key, messages=messages,
                       params=params, schema=schema,
                       response=answer.text if answer is not None else None, error=error,
                       cached=cached, seconds=time.perf_counter() - started,
                       input_tokens=answer.input_tokens if answer else 0,
                       output_tokens=answer.output_tokens if answer else 0, cost_usd=spent,
                       finish_reason=answer.finish_reason if answer else None,
                       cost_when_made=answer.cost_usd if cached else None)

    def _check_budgets(self, messages: list[dict[str, str]], max_tokens: int) -> float:
        """Refuse a call that could pass a ceiling; the dollars set aside for it."""
        s, u = self.settings, self.usage
        worst = estimate_tokens(messages) + max_tokens
        used = u.input_tokens + u.output_tokens
        if used + worst > s.token_budget:
            raise LLMBudgetError(
                f"the plan's token budget ({s.token_budget} tokens) would be passed by the "
                f"next call to {self.model.id}: {used} used, the call may take up to {worst}")
        if s.max_cost_usd is None:
            return 0.0
        estimate = getattr(self.model, "estimate_cost", lambda *_: 0.0)(messages, max_tokens)
        committed = self.store.reserve(s.run, estimate, s.max_cost_usd)
        if committed is not None:
            raise LLMBudgetError(
                f"--max-cost ${s.max_cost_usd:g} would be passed by the next call to "
                f"{self.model.id}: ${committed:.4f} spent or committed, the call may cost up "
                f"to ${estimate:.4f}; stopped")
        return estimate

    def _settle(self, estimate: float, cost: float) -> None:
        if self.settings.max_cost_usd is not None:
            self.store.settle(self.settings.run, estimate, cost)

    def _count(self, answer: Completion) -> None:
        u = self.usage
        u.calls += 1
        if answer.cached:
            u.cached_calls += 1
            u.cached_cost_usd += answer.cost_usd  # what it cost when it was made
            return  # a cached answer costs nothing now
        u.input_tokens += answer.input_tokens
        u.output_tokens += answer.output_tokens
        u.cost_usd += answer.cost_usd


def estimated(answer: Completion, messages: list[dict[str, str]]) -> Completion:
    """``answer`` with its tokens estimated where the provider counted none (a script, a
    relay): the usage then says what the calls would cost a model that counts."""
    if answer.input_tokens or answer.output_tokens:
        return answer
    return answer.model_copy(update={
        "input_tokens": estimate_tokens(messages),
        "output_tokens": estimate_tokens([{"content": answer.text}])})


def current_session():
    from setitup.llm.session import current

    return current()


def connect(spec: str, registry=None, cache: bool = True, store: Store | None = None,
            settings: LLMSettings | None = None) -> LLMClient:
    """A client for model spec ``spec`` (see ``setitup.providers``)."""
    from setitup.registry import get_registry

    settings = settings or LLMSettings()
    remember_secret(url_secrets(spec))
    if settings.api_base:
        remember_secret(url_secrets(settings.api_base))
    reg = registry or get_registry()
    provider_name, model = split_model_spec(spec, reg.providers)
    if provider_name not in reg.providers:
        raise LLMError(f"model {spec!r} needs the {provider_name!r} LLM provider, which is not "
                       f"loaded (providers: {', '.join(reg.providers) or 'none'}); "
                       "see `setitup providers list`")
    provider = reg.provider(provider_name)
    session, key = current_session(), (spec, settings.api_base)
    chat_model = session.models.get(key) if session is not None else None
    if chat_model is None:  # a command's session connects each model once (llm.session)
        chat_model = (provider.model(model, api_base=settings.api_base) if settings.api_base
                      else provider.model(model))
        if session is not None:
            session.models[key] = chat_model
    return LLMClient(chat_model, cache=cache, store=store, settings=settings)
