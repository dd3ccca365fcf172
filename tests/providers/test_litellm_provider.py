"""The litellm provider through litellm's own ``mock_response``: no network, no real model."""

from __future__ import annotations

import subprocess
import sys

import pytest

pytest.importorskip("litellm", reason="the llm extra (litellm) is not installed")

import setitup_providers.litellm_provider as lp

from setitup.providers import LLMError

MESSAGES = [{"role": "user", "content": "propose relations"}]


@pytest.fixture
def key(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-fake-for-tests-000000")


@pytest.fixture
def sleeps(monkeypatch):
    waited: list[float] = []
    monkeypatch.setattr(lp, "_sleep", waited.append)
    return waited


@pytest.fixture
def calls(monkeypatch):
    """Every ``litellm.completion`` call's keyword arguments; ``fail_first`` raises a rate limit
    on the first ``n`` calls."""
    litellm = lp._litellm()
    real = litellm.completion
    seen: list[dict] = []
    state = {"fail_first": 0}

    def wrapped(**kwargs):
        seen.append(kwargs)
        if len(seen) <= state["fail_first"]:
            return real(**{**kwargs, "mock_response": "litellm.RateLimitError"})
        return real(**kwargs)

    monkeypatch.setattr(litellm, "completion", wrapped)
    return seen, state


def test_a_mocked_answer_comes_back_with_tokens_and_cost(key):
    m = lp.LiteLLMModel("gpt-4o-mini")
    answer = m.complete(MESSAGES, mock_response='[["near_front_edge", "plate_1"]]')
    assert answer.text == '[["near_front_edge", "plate_1"]]'
    assert answer.input_tokens > 0 and answer.output_tokens > 0 and answer.cost_usd > 0


def test_structured_output_is_asked_for_where_the_model_supports_it(key, calls):
    seen, _ = calls
    lp.LiteLLMModel("gpt-4o-mini").complete(MESSAGES, schema={"type": "object"},
                                             mock_response="{}")
    assert seen[0]["response_format"]["json_schema"]["schema"] == {"type": "object"}
    assert seen[0]["timeout"] == lp.TIMEOUT


def test_a_missing_key_names_the_variable(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    with pytest.raises(LLMError, match="needs the environment variable OPENAI_API_KEY"):
        lp.LiteLLMModel("gpt-4o-mini")


def test_an_unknown_model_is_a_one_line_error():
    with pytest.raises(LLMError, match="unknown model 'no-such-model'") as err:
        lp.LiteLLMModel("no-such-model")
    assert "\n" not in str(err.value)


def test_local_servers_need_no_key(monkeypatch, calls):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    lp.LiteLLMModel("ollama_chat/llama3.1")
    seen, _ = calls
    m = lp.LiteLLMModel("openai/qwen2.5@http://127.0.0.1:9/v1")
    m.complete(MESSAGES, mock_response="ok")
    assert seen[0]["api_base"] == "http://127.0.0.1:9/v1" and seen[0]["model"] == "openai/qwen2.5"


def test_a_transient_error_is_retried_with_backoff(key, calls, sleeps):
    seen, state = calls
    state["fail_first"] = 2
    answer = lp.LiteLLMModel("gpt-4o-mini").complete(MESSAGES, mock_response="fine")
    assert answer.text == "fine" and len(seen) == 3
    assert sleeps == [lp.BACKOFF, 2 * lp.BACKOFF]


def test_retries_are_bounded(key, sleeps):
    with pytest.raises(LLMError, match=r"rate-limited; gave up after 4 tries"):
        lp.LiteLLMModel("gpt-4o-mini").complete(MESSAGES, mock_response="litellm.RateLimitError")
    assert len(sleeps) == lp.RETRIES


@pytest.mark.parametrize(("mock", "match"), [
    ("litellm.ContextWindowExceededError", "longer than the context window of 'gpt-4o-mini'"),
    ("litellm.InternalServerError", "failed|gave up|cannot"),
])
def test_errors_become_one_line_messages(key, sleeps, mock, match):
    with pytest.raises(LLMError, match=match) as err:
        lp.LiteLLMModel("gpt-4o-mini").complete(MESSAGES, mock_response=mock)
    assert "\n" not in str(err.value)


def test_an_authentication_error_is_not_retried(key, sleeps):
    litellm = lp._litellm()
    exc = litellm.AuthenticationError(message="bad key", llm_provider="openai",
                                      model="gpt-4o-mini")
    with pytest.raises(LLMError, match="authentication failed for 'gpt-4o-mini'"):
        lp.LiteLLMModel("gpt-4o-mini").complete(MESSAGES, mock_response=exc)
    assert sleeps == []


def test_loading_the_plugins_does_not_import_litellm():
    code = ("import sys; from setitup.registry import load_registry; r = load_registry(); "
            "assert 'litellm' in r.providers; print('litellm' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "False"
