"""Reading a model's answer as data, never as code.

Models wrap the paper's relation list in prose and code fences, quote with ``'``, leave
trailing commas, write tuples, or list ``left_of(fork_1, plate_1)`` calls. A small
recursive-descent reader accepts exactly nested lists/tuples of strings, bare names and numbers
and nothing else, so no answer (and no instruction injected into one) can run anything: the
worst it can do is propose relations, which the plan checker then validates.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from setitup.errors import InvalidInputError

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_\-]*")
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
#: Deeper nesting than this is no relation list (and would otherwise recurse without bound).
MAX_DEPTH = 8


class _Reader:
    def __init__(self, text: str, start: int):
        self.text, self.pos = text, start

    def peek(self) -> str:
        self.skip()
        return self.text[self.pos] if self.pos < len(self.text) else ""

    def skip(self) -> None:
        while self.pos < len(self.text) and self.text[self.pos] in " \t\r\n":
            self.pos += 1

    def value(self, depth: int = 0):
        if depth > MAX_DEPTH:
            raise ValueError("nested too deeply")
        c = self.peek()
        if c in "[(":
            return self.sequence("]" if c == "[" else ")", depth)
        if c in "'\"":
            return self.string(c)
        m = _NUMBER.match(self.text, self.pos)
        if m:
            self.pos = m.end()
            return float(m.group())
        m = _NAME.match(self.text, self.pos)
        if m:
            self.pos = m.end()
            return m.group()
        raise ValueError(f"unexpected {c!r}")

    def sequence(self, close: str, depth: int) -> list:
        self.pos += 1
        items: list = []
        while True:
            c = self.peek()
            if c == close:
                self.pos += 1
                return items
            if not c:
                raise ValueError("unclosed list")
            items.append(self.value(depth + 1))
            c = self.peek()
            if c == ",":
                self.pos += 1
            elif c != close:
                raise ValueError(f"expected ',' or {close!r}, got {c!r}")

    def string(self, quote: str) -> str:
        end = self.text.find(quote, self.pos + 1)
        if end < 0 or "\n" in self.text[self.pos + 1:end]:
            raise ValueError("unclosed string")
        s = self.text[self.pos + 1:end]
        self.pos = end + 1
        return s


def _is_relation_list(value) -> bool:
    return (isinstance(value, list) and len(value) > 0 and all(
        isinstance(item, list) and len(item) >= 2 and all(isinstance(v, str) for v in item)
        for item in value))


def relation_lists(text: str) -> list[list[list[str]]]:
    """Every ``[[relation, object, ...], ...]`` list in ``text``, in order of appearance."""
    found, pos = [], 0
    while True:
        start = text.find("[", pos)
        if start < 0:
            return found
        reader = _Reader(text, start)
        try:
            value = reader.value()
        except (ValueError, RecursionError):
            pos = start + 1
            continue
        if _is_relation_list(value):
            found.append([[str(v).strip() for v in item] for item in value])
            pos = reader.pos
        else:
            pos = start + 1


_CALL = re.compile(r"\b([a-z][a-z0-9_]*)\s*\(\s*([A-Za-z0-9_\-'\" ,]+?)\s*\)")


def relation_calls(text: str, relation_names: Iterable[str]) -> list[list[str]]:
    """``left_of(fork_1, plate_1)`` calls of known relation names, in order."""
    known = set(relation_names)
    out = []
    for m in _CALL.finditer(text):
        if m.group(1) in known:
            args = [a.strip().strip("'\"") for a in m.group(2).split(",") if a.strip()]
            if args:
                out.append([m.group(1), *args])
    return out


def parse_relations(text: str, relation_names: Iterable[str] = ()) -> list[list[str]]:
    """The answer's relation list: the last list of relation lists in the text (a chain of
    thought may show drafts first), else its calls of known relations. Raises
    ``InvalidInputError`` when the answer holds neither."""
    lists = relation_lists(text)
    if lists:
        return lists[-1]
    calls = relation_calls(text, relation_names)
    if calls:
        return calls
    snippet = " ".join(text.split())[:120]
    raise InvalidInputError(f"the model's answer holds no relation list like "
                            f"[[\"left_of\", \"fork_1\", \"plate_1\"], ...] (it began: "
                            f"{snippet!r})")


_POSE = re.compile(r"[\"']?([A-Za-z][A-Za-z0-9_\-]*)[\"']?\s*[:=]\s*[\[(]\s*"
                   r"([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*(?:,\s*([-+0-9.eE]+)\s*)?[\])]")


def parse_poses(text: str) -> dict[str, tuple[float, float, float]]:
    """``name: [x, y, theta]`` entries (a Python dict, JSON or plain lines); the last entry of
    a name wins. Entries whose numbers do not parse are skipped."""
    poses: dict[str, tuple[float, float, float]] = {}
    for m in _POSE.finditer(text):
        try:
            x, y = float(m.group(2)), float(m.group(3))
            theta = float(m.group(4)) if m.group(4) else 0.0
        except ValueError:
            continue
        poses[m.group(1)] = (x, y, theta)
    return poses
