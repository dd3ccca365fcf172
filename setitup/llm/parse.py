"""Reading a model's answer as data, never as code, in time linear in its length.

Models wrap the paper's relation list in prose and code fences, quote with ``'``, leave
trailing commas, write tuples, or list ``left_of(fork_1, plate_1)`` calls. All three readers
here (relation lists, relation calls, poses) work on one token stream: ``_tokens`` cuts the
answer into brackets, punctuation, strings, numbers and names with a single regular expression
whose alternatives never backtrack, and each reader is one pass over the tokens. So no answer
(and no instruction injected into one) can run anything, and no answer can make parsing slow:
the worst it can do is propose relations, which the plan checker then validates.

Only the last ``MAX_ANSWER_CHARS`` characters of an answer are read (a chain of thought puts
its drafts first); ``max_tokens`` on every call keeps real answers far below that.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable

from setitup.errors import InvalidInputError
from setitup.llm.redact import printable

#: Deeper nesting than this is no relation list.
MAX_DEPTH = 8
#: Characters of an answer the readers look at (the end of it).
MAX_ANSWER_CHARS = 64_000

# Every alternative is a run of one character class or a fixed token: a failed match at one
# position costs at most the length of the token it tried, and tokens do not overlap. What
# matches none of them but whitespace comes out one character at a time ("other").
_TOKEN = re.compile(
    r"[\[\]\(\),:=]"
    r'|"[^"\n]*"|\'[^\'\n]*\''
    r"|[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
    r"|[A-Za-z_][A-Za-z0-9_\-]*"
    r"|\S")
_NAME_START = frozenset("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_")
_DIGITS = frozenset("0123456789")
PUNCT, STRING, NUMBER, NAME, OTHER = range(5)
_OPEN = {"[": "]", "(": ")"}


def _tail(text: str) -> str:
    return text[-MAX_ANSWER_CHARS:] if len(text) > MAX_ANSWER_CHARS else text


def _kind(token: str) -> int:
    c = token[0]
    if c in "[](),:=":
        return PUNCT
    if c in "\"'":
        return STRING if len(token) > 1 else OTHER
    if c in _NAME_START:
        return NAME
    if c in _DIGITS or (c in "+-." and len(token) > 1):
        return NUMBER
    return OTHER


def _tokens(text: str) -> list[tuple[int, str]]:
    """``(kind, text)`` pairs, whitespace left out (strings without their quotes). One C-level
    ``findall`` cuts the text; the kind is read off the first character."""
    out = []
    for token in _TOKEN.findall(_tail(text)):
        kind = _kind(token)
        out.append((kind, token[1:-1] if kind == STRING else token))
    return out


class _Open:
    """A bracket being read: its closing character, items so far, and whether it is still
    well-formed (``expect_item``: the next token must be an item or the closer)."""

    __slots__ = ("broken", "close", "expect_item", "items")

    def __init__(self, close: str):
        self.close, self.items, self.broken, self.expect_item = close, [], False, True


def _is_relation_list(value: list) -> bool:
    return len(value) > 0 and all(
        isinstance(item, list) and len(item) >= 2 and all(isinstance(v, str) for v in item)
        for item in value)


def relation_lists(text: str) -> list[list[list[str]]]:
    """Every ``[[relation, object, ...], ...]`` list in ``text``, in order of appearance.

    One pass with a stack of open brackets. A token that cannot continue a list breaks every
    bracket still open (none of them can be a result) but reading goes on, so a well-formed
    list later, or nested inside the broken one, is still found."""
    found: list[list[list[str]]] = []
    stack: list[_Open] = []
    broken_below = 0  # every bracket below this depth is broken (one integer, not a loop)
    excess = 0  # brackets open past MAX_DEPTH: counted, not kept

    def add(value: object) -> None:
        top = stack[-1]
        if not top.expect_item:
            top.broken = True
        top.items.append(value)
        top.expect_item = False

    for kind, value in _tokens(text):
        if not stack:
            if value == "[" and kind == PUNCT:
                stack.append(_Open("]"))
            continue
        if excess:
            if kind == PUNCT and value in _OPEN:
                excess += 1
            elif kind == PUNCT and value in ")]":
                excess -= 1
            continue
        if kind == PUNCT and value in _OPEN:
            if len(stack) >= MAX_DEPTH:
                excess, broken_below = 1, len(stack)
            else:
                stack.append(_Open(_OPEN[value]))
        elif kind == PUNCT and value in ")]":
            broken = stack[-1].broken or len(stack) - 1 < broken_below
            frame = stack.pop()
            broken_below = min(broken_below, len(stack))
            if value != frame.close:
                broken, broken_below = True, len(stack)
            if not broken and frame.close == "]" and _is_relation_list(frame.items):
                found.append([[str(v).strip() for v in item] for item in frame.items])
                if stack:
                    add(None)  # a found list is not also part of an enclosing one
            elif stack:
                add(None if broken else frame.items)
                stack[-1].broken |= broken
        elif kind == PUNCT and value == ",":
            top = stack[-1]
            if top.expect_item:
                top.broken = True
            top.expect_item = True
        elif kind in (STRING, NAME):
            add(value)
        elif kind == NUMBER:
            add(float(value))
        else:
            broken_below = len(stack)
    return found


def relation_calls(text: str, relation_names: Iterable[str]) -> list[list[str]]:
    """``left_of(fork_1, plate_1)`` calls of known relation names, in order."""
    known = set(relation_names)
    out: list[list[str]] = []
    call: list[str] | None = None  # the call being read: name, then arguments
    expect_arg = True
    previous: tuple[int, str] = (OTHER, "")
    for kind, value in _tokens(text):
        if call is not None:
            if kind in (NAME, STRING, NUMBER) and expect_arg:
                call.append(value.strip())
                expect_arg = False
            elif kind == PUNCT and value == "," and not expect_arg:
                expect_arg = True
            elif kind == PUNCT and value == ")":
                args = [a for a in call[1:] if a]
                if args:
                    out.append([call[0], *args])
                call = None
            else:
                call = None
        elif kind == PUNCT and value == "(" and previous[0] == NAME \
                and previous[1] in known:
            call, expect_arg = [previous[1]], True
        previous = (kind, value)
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
    snippet = printable(" ".join(text[:2000].split()))[:120]
    raise InvalidInputError(f"the model's answer holds no relation list like "
                            f"[[\"left_of\", \"fork_1\", \"plate_1\"], ...] (it began: "
                            f"{snippet!r})")


def parse_poses(text: str) -> dict[str, tuple[float, float, float]]:
    """``name: [x, y, theta]`` entries (a Python dict, JSON or plain lines); the last entry of
    a name wins. Entries whose numbers are not finite are skipped (the model is asked again
    for what is missing)."""
    poses: dict[str, tuple[float, float, float]] = {}
    # states: 0 nothing, 1 a name, 2 name + ':' or '=', 3 inside the brackets
    state, name, close, numbers, expect_number = 0, "", "", [], True
    for kind, value in _tokens(text):
        if state == 3:
            if kind == NUMBER and expect_number and len(numbers) < 3:
                numbers.append(float(value))
                expect_number = False
                continue
            if kind == PUNCT and value == "," and not expect_number:
                expect_number = True
                continue
            if kind == PUNCT and value == close and not expect_number \
                    and len(numbers) in (2, 3):
                x, y, theta = (*numbers, 0.0)[:3]
                if all(math.isfinite(v) for v in (x, y, theta)):
                    poses[name] = (x, y, theta)
            state = 0
            if kind not in (NAME, STRING):
                continue
        if state == 2 and kind == PUNCT and value in _OPEN:
            state, close, numbers, expect_number = 3, _OPEN[value], [], True
        elif state == 1 and kind == PUNCT and value in ":=":
            state = 2
        elif kind in (NAME, STRING) and re.fullmatch(r"[A-Za-z][A-Za-z0-9_\-]*", value):
            state, name = 1, value
        else:
            state = 0
    return poses
