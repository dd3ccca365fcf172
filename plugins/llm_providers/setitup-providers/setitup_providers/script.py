"""The ``script`` provider: a model that answers from a file.

The file is JSON: a list of strings, the model's answers in the order the planner asks
(``setitup plan --planner setitup --model script:answers.json``). The ``setitup`` planner asks
for the rule template first (unless one is already stored for these inputs), then the binding,
then one answer per self-reflection round. Running out of answers or a malformed file is an
error naming the file. Answers are not cached (replaying them is the point).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

from pydantic import TypeAdapter, ValidationError

from setitup.plugin import ChatModel, Completion, LLMError, LLMProvider

_ANSWERS = TypeAdapter(list[str])


class ScriptModel(ChatModel):
    cacheable = False

    def __init__(self, path: Path):
        try:
            raw = path.read_bytes()
        except OSError as exc:
            raise LLMError(f"script {path}: cannot read it ({exc.strerror or exc})") from None
        try:
            self.answers = _ANSWERS.validate_python(json.loads(raw))
        except (ValueError, ValidationError) as exc:
            where = ""
            if isinstance(exc, ValidationError) and exc.errors():
                loc = exc.errors()[0]["loc"]
                where = f" (entry {loc[0]} is not a string)" if loc else ""
            raise LLMError(f"script {path}: not a JSON list of answer strings{where}") from None
        self.path = path
        self.position = 0
        self.id = f"script:{path.name}#{hashlib.sha256(raw).hexdigest()[:12]}"

    def complete(self, messages: list[dict[str, str]], schema: dict[str, Any] | None = None,
                 **params: Any) -> Completion:
        if self.position >= len(self.answers):
            raise LLMError(f"script {self.path} ran out of answers: the planner asked for "
                           f"answer {self.position + 1}, the file has {len(self.answers)}")
        text = self.answers[self.position]
        self.position += 1
        return Completion(text=text, model=self.id, finish_reason="stop")


class ScriptProvider(LLMProvider):
    name = "script"
    description = "answers from a JSON file (a list of strings), in order: tests and demos"
    offline = True

    def model(self, spec: str, api_base: str | None = None) -> ChatModel:
        if api_base:
            raise LLMError("the script provider reads answers from a file; it takes no "
                           "--api-base")
        return ScriptModel(Path(spec).expanduser())
