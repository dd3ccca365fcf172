"""The ``relay`` provider: a model that answers through a folder.

``--model relay:DIR`` writes each chat to ``DIR/<id>.prompt.md`` (every message, with its
role, and the answer's JSON schema where one is asked for) and waits for ``DIR/<id>.answer.md``,
written by whoever answers: a person, another program, an assistant model given the prompt
alone. It is how the LLM planners are measured with a model where none is reachable from
this machine. The answer is read as the model's text and parsed like any model's; a relay
that does not answer within ``SETITUP_RELAY_TIMEOUT`` seconds (default 1800) is an error
naming the file. Answers are cacheable: run again, the LLM cache replays them, and
``setitup logs`` keeps every exchange.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from pathlib import Path
from typing import Any

from setitup.plugin import (
    ChatModel,
    Completion,
    LLMError,
    LLMProvider,
    estimate_tokens,
    write_text_atomic,
)

POLL = 0.5


def conversation(messages: list[dict[str, str]], schema: dict[str, Any] | None) -> str:
    """The chat as one readable document: each message under its role."""
    parts = [f"## {m['role']}\n\n{m['content']}" for m in messages]
    if schema is not None:
        parts.append("## answer format\n\nAnswer with one JSON object that follows this JSON "
                     f"schema:\n\n```json\n{json.dumps(schema, indent=2)}\n```")
    return "\n\n".join(parts) + "\n"


class RelayModel(ChatModel):
    """Answers read from a folder, one file per chat."""

    def __init__(self, folder: Path, structured: bool = False):
        self.folder = folder
        self.structured = structured
        self.id = f"relay:{folder.name}"

    def complete(self, messages: list[dict[str, str]], schema: dict[str, Any] | None = None,
                 **params: Any) -> Completion:
        self.folder.mkdir(parents=True, exist_ok=True)
        text = conversation(messages, schema if self.structured else None)
        digest = hashlib.sha256(text.encode()).hexdigest()[:10]
        stem = f"{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}-{digest}"
        prompt, answer = self.folder / f"{stem}.prompt.md", self.folder / f"{stem}.answer.md"
        write_text_atomic(prompt, text)
        limit = float(os.environ.get("SETITUP_RELAY_TIMEOUT", "1800"))
        deadline = time.monotonic() + limit
        while not answer.exists():
            if time.monotonic() > deadline:
                raise LLMError(f"relay {self.folder}: no answer in {limit:g} s ({answer.name})")
            time.sleep(POLL)
        reply = answer.read_text(encoding="utf-8")
        return Completion(text=reply, model=self.id, finish_reason="stop",
                          input_tokens=estimate_tokens(messages),
                          output_tokens=estimate_tokens([{"content": reply}]))


class RelayProvider(LLMProvider):
    name = "relay"
    description = ("answers through a folder: each chat written to DIR/<id>.prompt.md, the "
                   "answer read from DIR/<id>.answer.md (relay:DIR; relay-json:DIR asks for "
                   "the JSON schema)")
    offline = True

    def model(self, spec: str, api_base: str | None = None) -> ChatModel:
        if api_base:
            raise LLMError("the relay provider reads answers from a folder; it takes no "
                           "--api-base")
        structured = spec.startswith("json:")
        return RelayModel(Path(spec.removeprefix("json:")).expanduser(), structured)
