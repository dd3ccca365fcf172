"""``LLMClient``: one connected model behind the cache and the log, counting what it spends."""

from __future__ import annotations

import time
from typing import Any

from setitup.llm.store import Store, cache_key
from setitup.models import LLMUsage
from setitup.providers import ChatModel, Completion, LLMError, split_model_spec


class LLMClient:
    """Ask ``model``; answers come from the cache when ``cache`` is on and the exact same
    request (model, messages, parameters, schema) was answered before."""

    def __init__(self, model: ChatModel, cache: bool = True, store: Store | None = None):
        self.model = model
        self.cache = cache and model.cacheable
        self.store = store or Store()
        self.usage = LLMUsage(model=model.id)

    def chat(self, messages: list[dict[str, str]], schema: dict[str, Any] | None = None,
             purpose: str = "", **params: Any) -> Completion:
        key = cache_key(self.model.id, messages, params, schema)
        t0 = time.perf_counter()
        if self.cache:
            hit = self.store.get(key)
            if hit is not None:
                answer = Completion.model_validate({**hit, "cached": True})
                self._count(answer)
                self.store.log(model=self.model.id, purpose=purpose, key=key,
                               messages=messages, params=params, schema=schema,
                               response=answer.text, error=None, cached=True,
                               seconds=time.perf_counter() - t0)
                return answer
        try:
            answer = self.model.complete(messages, schema, **params)
        except LLMError as exc:
            self.store.log(model=self.model.id, purpose=purpose, key=key, messages=messages,
                           params=params, schema=schema, response=None, error=str(exc),
                           cached=False, seconds=time.perf_counter() - t0)
            raise
        self._count(answer)
        if self.cache:
            self.store.put(key, self.model.id, answer.model_dump(exclude={"cached"}))
        self.store.log(model=self.model.id, purpose=purpose, key=key, messages=messages,
                       params=params, schema=schema, response=answer.text, error=None,
                       cached=False, seconds=time.perf_counter() - t0,
                       input_tokens=answer.input_tokens, output_tokens=answer.output_tokens,
                       cost_usd=answer.cost_usd)
        return answer

    def _count(self, answer: Completion) -> None:
        u = self.usage
        u.calls += 1
        if answer.cached:
            u.cached_calls += 1
            return  # a cached answer costs nothing now
        u.input_tokens += answer.input_tokens
        u.output_tokens += answer.output_tokens
        u.cost_usd += answer.cost_usd


def connect(spec: str, registry=None, cache: bool = True, store: Store | None = None
            ) -> LLMClient:
    """A client for model spec ``spec`` (see ``setitup.providers``)."""
    from setitup.registry import get_registry

    reg = registry or get_registry()
    provider_name, model = split_model_spec(spec, reg.providers)
    if provider_name not in reg.providers:
        raise LLMError(f"model {spec!r} needs the {provider_name!r} LLM provider, which is not "
                       f"loaded (providers: {', '.join(reg.providers) or 'none'}); "
                       "see `setitup providers list`")
    return LLMClient(reg.provider(provider_name).model(model), cache=cache, store=store)
