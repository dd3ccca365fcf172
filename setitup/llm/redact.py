"""What leaves the process: secrets redacted, a model's terminal escapes removed.

``redact`` is the one redaction function. Every text that leaves the process through the
LLM path goes through it: the exchange log and the cache rows, error messages (``LLMError``
redacts its own), stderr, ``layout.json``, batch records. It removes

- the values of credentials this process was given: an ``api_key=`` or a header value passed
  to a client (``remember_secret``), and the values of secret-looking environment variables;
- the user and password of a URL (``https://user:pw@host`` -> ``https://***@host``);
- secret-looking query parameters of a URL (``?token=...``, ``?api-key=...``, ``?sig=...``);
- ``Authorization`` headers, ``Bearer`` tokens and common key shapes (``sk-...``).

``printable`` removes what a terminal would interpret (ANSI escapes, other control
characters) from text a model wrote, before it is printed.
"""

from __future__ import annotations

import os
import re
from typing import Any

MASK = "***"

#: Parameter and variable names that hold a credential. ``max_tokens`` is not one: a name is a
#: credential when its last word is one of these (``api_key``, ``access_token``, ``password``).
_CREDENTIAL_NAME = re.compile(
    r"(?:^|[_\-.])(?:api[_\-]?key|key|token|secret|password|passwd|pwd|authorization|auth|"
    r"credentials?|signature|sig|cookie)$", re.I)
_SECRET_ENV = re.compile(r"(KEY|TOKEN|SECRET|PASSWORD|CREDENTIAL|AUTH)", re.I)
_URL_USERINFO = re.compile(r"(?P<scheme>[A-Za-z][A-Za-z0-9+.\-]{0,20}://)[^/\s@]{1,512}@")
_QUERY_SECRET = re.compile(
    r"(?P<name>[?&;](?:[A-Za-z0-9_\-.]{0,40}(?:key|token|secret|password|sig|signature|auth)"
    r"[A-Za-z0-9_\-.]{0,20}))=(?P<value>[^&#\s\"'<>]{1,4096})", re.I)
_BEARER = re.compile(r"\b(?P<kind>Bearer)\s+[A-Za-z0-9._~+/=\-]{8,4096}", re.I)
_AUTH_HEADER = re.compile(r"(?P<name>\b(?:Proxy-)?Authorization\b[\"']?\s*[:=]\s*[\"']?)"
                          r"[^\"'\n,}]{1,4096}", re.I)
_KEY_SHAPES = re.compile(r"\b(?:sk|gsk|xai)-[A-Za-z0-9_\-]{16,4096}")
#: ANSI escape sequences (CSI, OSC, single-character) and the other control characters but
#: newline and tab.
_ESCAPES = re.compile(r"\x1b\[[0-9;:?<=>!]{0,64}[ -/]{0,8}[@-~]|\x1b\][^\x07\x1b]{0,4096}"
                      r"(?:\x07|\x1b\\)?|\x1b[@-_]?|[\x00-\x08\x0b-\x1f\x7f-\x9f]")

_remembered: set[str] = set()
#: Shorter values are not remembered: a placeholder key such as Ollama's ``ollama`` would
#: otherwise mask every model name that contains it.
MIN_SECRET_LENGTH = 8


def is_credential_name(name: str) -> bool:
    """Does a parameter or header called ``name`` hold a credential?"""
    return bool(_CREDENTIAL_NAME.search(name.strip()))


def remember_secret(value: Any) -> None:
    """Redact ``value`` (and every string inside it) from now on in this process."""
    if isinstance(value, str):
        if len(value.strip()) >= MIN_SECRET_LENGTH:
            _remembered.add(value.strip())
    elif isinstance(value, dict):
        for item in value.values():
            remember_secret(item)
    elif isinstance(value, (list, tuple, set)):
        for item in value:
            remember_secret(item)


def remember_credentials(params: dict[str, Any]) -> None:
    """Remember the credential values among a call's parameters: credential-named ones, the
    values of credential-named headers (``Authorization``, ``X-Api-Key``), and the secrets of
    URLs. Other headers (``X-Org``) are shown as they are outside the log."""
    for name, value in params.items():
        if is_credential_name(name):
            remember_secret(value)
        elif name.lower() in ("headers", "extra_headers") and isinstance(value, dict):
            remember_secret([v for h, v in value.items() if is_credential_name(str(h))])
        elif isinstance(value, str):
            remember_secret(url_secrets(value))


def url_secrets(text: str) -> list[str]:
    """The user-info and secret query values in the URLs of ``text``."""
    found = [m.group(0)[len(m.group("scheme")):-1] for m in _URL_USERINFO.finditer(text)]
    found += [m.group("value") for m in _QUERY_SECRET.finditer(text)]
    return found


def _known_values() -> list[str]:
    values = set(_remembered)
    for name, value in os.environ.items():
        if len(value) >= 8 and _SECRET_ENV.search(name):
            values.add(value)
    return sorted(values, key=len, reverse=True)  # longest first: no half-masked secret


def redact(text: str, known: list[str] | None = None) -> str:
    """``text`` with every credential we can recognise replaced by ``***`` (``known``: the
    secret values, where the caller has gathered them already)."""
    if not text:
        return text
    for value in _known_values() if known is None else known:
        if value in text:
            text = text.replace(value, MASK)
    text = _URL_USERINFO.sub(lambda m: f"{m.group('scheme')}{MASK}@", text)
    text = _QUERY_SECRET.sub(lambda m: f"{m.group('name')}={MASK}", text)
    text = _BEARER.sub(lambda m: f"{m.group('kind')} {MASK}", text)
    text = _AUTH_HEADER.sub(lambda m: f"{m.group('name')}{MASK}", text)
    return _KEY_SHAPES.sub(MASK, text)


def redact_data(data: Any, known: list[str] | None = None) -> Any:
    """``data`` (JSON-like) with every string in it redacted. The secret values are gathered
    once for the whole of it: a layout document has thousands of strings, and reading the
    environment for each was 2 % of a warm request."""
    known = _known_values() if known is None else known
    if isinstance(data, str):
        return redact(data, known)
    if isinstance(data, dict):
        return {k: redact_data(v, known) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [redact_data(v, known) for v in data]
    return data


def printable(text: str) -> str:
    """``text`` without terminal escapes or control characters (newlines and tabs kept)."""
    return _ESCAPES.sub("", text) if text else text


def public_params(params: dict[str, Any]) -> dict[str, Any]:
    """A call's parameters as the log may show them: credentials (and credential-named
    headers) masked, the rest redacted."""
    out: dict[str, Any] = {}
    for name, value in params.items():
        if is_credential_name(name):
            out[name] = MASK
        elif name.lower() in ("headers", "extra_headers") and isinstance(value, dict):
            out[name] = {h: MASK if is_credential_name(str(h)) else redact_data(v)
                         for h, v in value.items()}
        else:
            out[name] = redact_data(value)
    return out
