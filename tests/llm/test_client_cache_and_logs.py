"""The owned response cache and the exchange log."""

from __future__ import annotations

from typing import Any

import pytest

from setitup.llm.client import LLMClient
from setitup.llm.store import Store, cache_key
from setitup.providers import ChatModel, Completion, LLMError


class Counting(ChatModel):
    id = "test:counting"

    def __init__(self, fail: bool = False):
        self.calls, self.fail = 0, fail

    def complete(self, messages, schema=None, **params: Any) -> Completion:
        self.calls += 1
        if self.fail:
            raise LLMError("server down")
        return Completion(text=f"answer {self.calls}", model=self.id, input_tokens=10,
                          output_tokens=5, cost_usd=0.01)


MESSAGES = [{"role": "user", "content": "hello"}]


def test_a_repeated_request_is_answered_from_the_cache_for_free():
    model = Counting()
    first = LLMClient(model).chat(MESSAGES, purpose="a")
    client = LLMClient(model)
    again = client.chat(MESSAGES, purpose="a")
    assert model.calls == 1 and again.text == first.text and again.cached
    assert client.usage.cached_calls == 1 and client.usage.cost_usd == 0.0


def test_a_different_message_parameter_or_schema_misses_the_cache():
    model = Counting()
    client = LLMClient(model)
    client.chat(MESSAGES)
    client.chat([{"role": "user", "content": "hello!"}])
    client.chat(MESSAGES, temperature=0.5)
    client.chat(MESSAGES, schema={"type": "object"})
    assert model.calls == 4
    assert client.usage.input_tokens == 40 and client.usage.cost_usd == pytest.approx(0.04)


def test_no_cache_asks_again():
    model = Counting()
    LLMClient(model).chat(MESSAGES)
    LLMClient(model, cache=False).chat(MESSAGES)
    assert model.calls == 2


def test_the_key_is_canonical_json_independent_of_dict_order():
    a = cache_key("m", MESSAGES, {"temperature": 0, "top_p": 1}, {"a": 1, "b": 2})
    b = cache_key("m", MESSAGES, {"top_p": 1, "temperature": 0}, {"b": 2, "a": 1})
    assert a == b and len(a) == 64
    assert a != cache_key("m2", MESSAGES, {"temperature": 0, "top_p": 1}, {"a": 1, "b": 2})


def test_every_exchange_is_logged_and_the_log_never_holds_a_key(monkeypatch):
    secret = "sk-test-0123456789abcdef"
    monkeypatch.setenv("OPENAI_API_KEY", secret)
    client = LLMClient(Counting())
    client.chat([{"role": "user", "content": f"my key is {secret}"}], purpose="binding",
                api_key=secret, temperature=0)
    client.chat([{"role": "user", "content": f"my key is {secret}"}], purpose="binding",
                api_key=secret, temperature=0)
    rows = Store().logs()
    assert [r["cached"] for r in rows] == [1, 0]
    assert rows[1]["purpose"] == "binding" and rows[1]["input_tokens"] == 10
    dumped = repr(rows) + Store().cache_path.read_bytes().decode("latin-1")
    assert secret not in dumped and "<OPENAI_API_KEY>" in rows[0]["messages"]
    assert "temperature" in rows[0]["params"] and "api_key" not in rows[0]["params"]


def test_a_failed_exchange_is_logged_and_not_cached():
    client = LLMClient(Counting(fail=True))
    with pytest.raises(LLMError):
        client.chat(MESSAGES)
    row = Store().logs()[0]
    assert row["error"] == "server down" and row["response"] is None
    assert Store().get(row["key"]) is None
