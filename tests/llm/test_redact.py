"""One redaction for everything that leaves the process, and no terminal escapes from a model."""

from __future__ import annotations

from setitup.llm.redact import (
    is_credential_name,
    printable,
    public_params,
    redact,
    redact_data,
    remember_credentials,
)
from setitup.providers import LLMError


def test_url_users_passwords_and_secret_query_values_are_masked():
    text = "cannot reach https://alice:hunter2-pw@llm.example:8443/v1?token=tok-123&x=1"
    out = redact(text)
    assert "hunter2-pw" not in out and "alice" not in out and "tok-123" not in out
    assert "https://***@llm.example:8443/v1?token=***&x=1" in out


def test_credentials_passed_to_a_call_are_masked_wherever_they_appear_later():
    remember_credentials({"api_key": "plain-option-key-42", "temperature": 0,
                          "extra_headers": {"X-Api-Key": "header-key-value-7",
                                            "X-Org": "research-team-9"}})
    out = redact("echo plain-option-key-42 and header-key-value-7 for research-team-9")
    assert out == "echo *** and *** for research-team-9"  # a plain header is no secret


def test_a_short_placeholder_key_does_not_mask_model_names():
    remember_credentials({"api_key": "ollama"})
    assert redact("litellm:ollama_chat/llama3.1") == "litellm:ollama_chat/llama3.1"


def test_secret_environment_values_bearer_tokens_and_key_shapes_are_masked(monkeypatch):
    monkeypatch.setenv("MY_SERVICE_TOKEN", "env-secret-value-99")
    text = ("env-secret-value-99 Authorization: Bearer abcdefghijk123 "
            "key sk-proj-ABCDEFGHIJKLMNOPQRSTUV")
    out = redact(text)
    assert "env-secret-value-99" not in out and "abcdefghijk123" not in out
    assert "ABCDEFGHIJKLMNOP" not in out


def test_parameter_names_that_hold_credentials_and_those_that_do_not():
    for name in ("api_key", "apikey", "access_token", "password", "aws_secret", "Authorization"):
        assert is_credential_name(name), name
    for name in ("max_tokens", "temperature", "top_k", "keyboard", "mock_response"):
        assert not is_credential_name(name), name
    shown = public_params({"api_key": "k-123456", "max_tokens": 5,
                           "extra_headers": {"Authorization": "Bearer zzzzzzzzzz"}})
    assert shown == {"api_key": "***", "max_tokens": 5, "extra_headers": {"Authorization": "***"}}


def test_redact_data_walks_nested_documents():
    doc = {"report": {"model": "litellm:openai/x@http://u:pw-abc@h/v1", "list": ["a", 1]}}
    assert redact_data(doc) == {"report": {"model": "litellm:openai/x@http://***@h/v1",
                                           "list": ["a", 1]}}


def test_an_environment_secret_is_masked_deep_in_a_document(monkeypatch):
    monkeypatch.setenv("EXAMPLE_API_KEY", "plainvalue-without-shape-42")
    doc = {"plan": {"notes": ["said plainvalue-without-shape-42 twice"],
                    "rounds": [{"reply": "plainvalue-without-shape-42"}]}}
    assert redact_data(doc) == {"plan": {"notes": ["said *** twice"],
                                         "rounds": [{"reply": "***"}]}}


def test_terminal_escapes_and_control_characters_are_removed():
    text = "clear\x1b[2Jscreen \x1b]0;title\x07bell\x07 ok\nnext\tcol \x1b[31mred\x1b[0m \x9b"
    assert printable(text) == "clearscreen bell ok\nnext\tcol red "


def test_llm_errors_are_one_redacted_printable_line():
    err = LLMError("cannot reach http://bob:pw-secret-1@host/v1\n\x1b[2J(Connection refused)")
    assert str(err) == "cannot reach http://***@host/v1 (Connection refused)"
