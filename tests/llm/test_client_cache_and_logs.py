"""The owned response cache and the exchange log."""

from __future__ import annotations

import json
from typing import Any

import pytest

from setitup.llm.client import LLMBudgetError, LLMClient
from setitup.llm.settings import LLMSettings
from setitup.llm.store import Store, StoreError, cache_key, canonical, key_params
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
    assert secret not in dumped and "my key is ***" in rows[0]["messages"]
    params = json.loads(rows[0]["params"])
    assert params["temperature"] == 0 and params["api_key"] == "***"


def test_a_failed_exchange_is_logged_and_not_cached():
    client = LLMClient(Counting(fail=True))
    with pytest.raises(LLMError):
        client.chat(MESSAGES)
    row = Store().logs()[0]
    assert row["error"] == "server down" and row["response"] is None
    assert Store().get(row["key"]) is None


class Scripted(ChatModel):
    """Answers in turn from ``answers``: ``(text, finish_reason)``; a price per call."""

    id = "test:scripted"

    def __init__(self, answers, price: float = 0.0, sleep: float = 0.0):
        self.answers, self.price, self.sleep = list(answers), price, sleep
        self.seen: list[dict] = []

    def complete(self, messages, schema=None, **params: Any) -> Completion:
        import time

        time.sleep(self.sleep)
        self.seen.append(params)
        text, reason = self.answers.pop(0)
        return Completion(text=text, model=self.id, input_tokens=10, output_tokens=5,
                          cost_usd=self.price, finish_reason=reason)

    def estimate_cost(self, messages, max_tokens):
        return self.price


def test_every_parameter_is_in_the_cache_key_but_no_credential_value():
    base = cache_key("m", MESSAGES, {"max_tokens": 5}, None)
    assert base != cache_key("m", MESSAGES, {"max_tokens": 5000}, None)
    with_key = cache_key("m", MESSAGES, {"max_tokens": 5, "api_key": "k-1"}, None)
    assert with_key != base  # that a key is given is part of the request
    assert with_key == cache_key("m", MESSAGES, {"max_tokens": 5, "api_key": "k-2"}, None)
    assert "k-1" not in canonical(key_params({"api_key": "k-1",
                                              "extra_headers": {"Authorization": "k-1"}}))


def test_every_call_asks_for_at_most_max_tokens():
    model = Scripted([("a", "stop")])
    LLMClient(model, settings=LLMSettings(max_tokens=321)).chat(MESSAGES)
    assert model.seen[0]["max_tokens"] == 321


def test_a_truncated_answer_is_asked_again_with_a_higher_cap_and_never_cached():
    model = Scripted([("cut", "length"), ("whole", "stop")])
    client = LLMClient(model, settings=LLMSettings(max_tokens=100))
    assert client.chat(MESSAGES).text == "whole"
    assert [p["max_tokens"] for p in model.seen] == [100, 400]
    model = Scripted([("cut", "length"), ("still cut", "length"), ("fresh", "stop")])
    client = LLMClient(model, settings=LLMSettings(max_tokens=200))
    first = client.chat([{"role": "user", "content": "other"}])
    assert first.truncated and first.text == "still cut"
    assert client.chat([{"role": "user", "content": "other"}]).text == "fresh"  # not cached


def test_the_plans_token_budget_stops_the_next_call_with_a_clear_message():
    model = Scripted([("a", "stop")] * 5)
    # each call may take its input (about 9 tokens here) plus 100; each spends 15
    client = LLMClient(model, settings=LLMSettings(max_tokens=100, token_budget=130),
                       cache=False)
    client.chat(MESSAGES)
    client.chat(MESSAGES)
    with pytest.raises(LLMBudgetError, match=r"token budget \(130 tokens\) would be passed"):
        client.chat(MESSAGES)
    assert len(model.seen) == 2


def test_max_cost_is_shared_by_clients_of_one_run_and_stops_before_the_call():
    settings = LLMSettings(max_cost_usd=0.25, run="eval-1")
    first, second = Scripted([("a", "stop")] * 3, 0.1), Scripted([("b", "stop")] * 3, 0.1)
    LLMClient(first, cache=False, settings=settings).chat(MESSAGES)
    LLMClient(second, cache=False, settings=settings).chat(MESSAGES)
    with pytest.raises(LLMBudgetError, match=r"--max-cost \$0.25 would be passed.*\$0.2000"):
        LLMClient(second, cache=False, settings=settings).chat(MESSAGES)
    assert len(second.seen) == 1 and Store().spent("eval-1") == pytest.approx(0.2)
    other = LLMSettings(max_cost_usd=0.25, run="eval-2")
    LLMClient(first, cache=False, settings=other).chat(MESSAGES)  # another run, its own


def test_a_cached_answer_is_free_now_and_says_what_it_cost_when_made():
    LLMClient(Scripted([("a", "stop")], price=0.03)).chat(MESSAGES, purpose="x")
    client = LLMClient(Scripted([], price=0.03))
    assert client.chat(MESSAGES, purpose="x").cached
    assert client.usage.cost_usd == 0 and client.usage.cached_cost_usd == pytest.approx(0.03)
    row = Store().logs(1)[0]
    assert row["cached"] == 1 and row["cost_when_made"] == pytest.approx(0.03)


def test_the_stores_use_wal_and_close_their_connections(monkeypatch):
    import sqlite3

    from setitup.llm import store as stores

    opened: list[sqlite3.Connection] = []
    real = sqlite3.connect

    def connect(*args, **kwargs):
        opened.append(real(*args, **kwargs))
        return opened[-1]

    monkeypatch.setattr(stores.sqlite3, "connect", connect)
    client = LLMClient(Counting())
    client.chat(MESSAGES)
    client.chat(MESSAGES)
    Store().logs()
    assert len(opened) >= 4
    for db in opened:
        with pytest.raises(sqlite3.ProgrammingError):  # closed
            db.execute("SELECT 1")
    store = Store()
    for path in (store.cache_path, store.log_path):
        db = real(path)
        assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        db.close()


def test_a_locked_store_is_a_one_line_error(monkeypatch):
    import sqlite3

    from setitup.llm import store as stores

    LLMClient(Counting()).chat(MESSAGES)
    monkeypatch.setattr(stores, "BUSY_TIMEOUT", 0.05)
    holder = sqlite3.connect(Store().log_path, isolation_level=None)
    holder.execute("BEGIN EXCLUSIVE")
    try:
        with pytest.raises(StoreError, match="cannot be used: database is locked") as err:
            LLMClient(Counting()).chat([{"role": "user", "content": "new"}])
        assert "\n" not in str(err.value)
    finally:
        holder.execute("ROLLBACK")
        holder.close()


def test_an_unusable_cache_location_is_a_one_line_error(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    store = Store(cache_path=blocker / "cache.sqlite3", log_path=tmp_path / "log.sqlite3")
    with pytest.raises(StoreError, match="cannot be used"):
        LLMClient(Counting(), store=store).chat(MESSAGES)


def test_a_plain_header_is_part_of_the_key_and_a_credential_header_is_not():
    one = cache_key("m", MESSAGES, {"extra_headers": {"X-Org": "a", "Authorization": "k1"}},
                    None)
    assert one == cache_key("m", MESSAGES,
                            {"extra_headers": {"X-Org": "a", "Authorization": "k2"}}, None)
    assert one != cache_key("m", MESSAGES,
                            {"extra_headers": {"X-Org": "b", "Authorization": "k1"}}, None)
