"""The litellm provider through litellm's own ``mock_response``: no network, no real model."""

from __future__ import annotations

import importlib.util
import subprocess
import sys

import pytest

#: litellm takes seconds to import: these run in the integration tier, not the edit loop's.
pytestmark = pytest.mark.integration
if importlib.util.find_spec("litellm") is None:  # not imported here: collection stays fast
    pytest.skip("the llm extra (litellm) is not installed", allow_module_level=True)

import setitup_providers.litellm_provider as lp  # noqa: E402  (only once litellm is there)

from setitup.providers import LLMError  # noqa: E402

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


def test_litellms_own_retries_are_off_and_max_tokens_is_sent(key, calls):
    seen, _ = calls
    lp.LiteLLMModel("gpt-4o-mini").complete(MESSAGES, max_tokens=77, mock_response="ok")
    assert seen[0]["num_retries"] == 0 and seen[0]["max_retries"] == 0
    assert seen[0]["max_tokens"] == 77


def test_a_servers_retry_after_is_honoured(key, sleeps, monkeypatch):
    litellm = lp._litellm()
    import httpx

    response = httpx.Response(429, headers={"retry-after": "7"},
                              request=httpx.Request("POST", "http://127.0.0.1:9"))
    exc = litellm.RateLimitError(message="slow down", llm_provider="openai",
                                 model="gpt-4o-mini", response=response)
    state = {"n": 0}
    real = litellm.completion

    def once(**kwargs):
        state["n"] += 1
        if state["n"] == 1:
            raise exc
        return real(**kwargs)

    monkeypatch.setattr(litellm, "completion", once)
    lp.LiteLLMModel("gpt-4o-mini").complete(MESSAGES, mock_response="fine")
    assert sleeps == [7.0]
    assert lp.retry_after(exc) == 7.0


def test_an_empty_choices_list_is_a_one_line_error(key, monkeypatch):
    litellm = lp._litellm()

    class Empty:
        choices = ()

    monkeypatch.setattr(litellm, "completion", lambda **kw: Empty())
    with pytest.raises(LLMError, match="answered with no choices"):
        lp.LiteLLMModel("gpt-4o-mini").complete(MESSAGES)


def test_the_finish_reason_comes_back(key):
    answer = lp.LiteLLMModel("gpt-4o-mini").complete(MESSAGES, mock_response="ok")
    assert answer.finish_reason == "stop" and not answer.truncated


def test_only_an_at_followed_by_a_url_starts_a_base_url():
    assert lp.split_api_base("vertex_ai/claude-3-5-sonnet@20240620") == (
        "vertex_ai/claude-3-5-sonnet@20240620", None)
    assert lp.split_api_base("vertex_ai/claude@20240620@https://u:p@h/v1") == (
        "vertex_ai/claude@20240620", "https://u:p@h/v1")
    assert lp.split_api_base("openai/q@http://127.0.0.1:8000/v1") == (
        "openai/q", "http://127.0.0.1:8000/v1")


def test_a_model_name_with_an_at_stays_whole_and_still_has_its_key_checked(monkeypatch):
    m = lp.LiteLLMModel("vertex_ai/claude-3-5-sonnet@20240620")
    assert m.model == "vertex_ai/claude-3-5-sonnet@20240620" and m.api_base is None
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    with pytest.raises(LLMError, match="needs the environment variable ANTHROPIC_API_KEY"):
        lp.LiteLLMModel("anthropic/claude-3-5-sonnet@20240620")


def test_the_model_id_never_holds_the_base_urls_credentials():
    m = lp.LiteLLMModel("openai/q", api_base="https://me:pw-777@127.0.0.1:9/v1?token=t-9")
    assert "pw-777" not in m.id and "t-9" not in m.id and m.api_base.startswith("https://me")


def test_base_urls_from_the_environment_are_part_of_the_cache_identity(key, monkeypatch):
    monkeypatch.setenv("OPENAI_API_BASE", "http://127.0.0.1:1/v1")
    one = lp.LiteLLMModel("gpt-4o-mini").cache_identity()
    monkeypatch.setenv("OPENAI_API_BASE", "http://127.0.0.1:2/v1")
    assert lp.LiteLLMModel("gpt-4o-mini").cache_identity() != one
    monkeypatch.setenv("OPENAI_API_BASE", "http://u:secret-pw-5@127.0.0.1:2/v1")
    assert "secret-pw-5" not in repr(lp.LiteLLMModel("gpt-4o-mini").cache_identity())


def test_a_priced_model_estimates_the_most_a_call_can_cost(key):
    m = lp.LiteLLMModel("gpt-4o-mini")
    assert m.estimate_cost(MESSAGES, 1000) > m.estimate_cost(MESSAGES, 10) > 0
    assert lp.LiteLLMModel("ollama_chat/llama3.1").estimate_cost(MESSAGES, 1000) >= 0
