"""The words the rule readers know, as data: fillers, numbers, people, negators, the
activities a hand is named for.

The core list is ``setitup/data/vocabulary.json``. A family adds its own words by shipping a
``vocabulary.json`` of the same shape beside its ``catalog.json`` (a dressing table's
"vanity", a desk's "workstation"); lists are merged, never replaced, so a family can teach
the reader words but cannot make it forget the core ones. Adding a word is editing data,
not the parser.

The readers are many small functions deep inside ``planning.understanding`` and
``planning.accounting``; the vocabulary of the request being read reaches them through
``active()`` (set by ``using``), as ``instruction.KEYWORDS_SEEN`` does for the keywords, so
a third-party family's words reach every reader without each signature carrying them.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from functools import cache, cached_property
from importlib import resources
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

__all__ = ["Vocabulary", "active", "core", "using"]


class Vocabulary(BaseModel):
    """Word lists by kind; each a plain list of lower-case words or phrases."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    about: str = ""
    filler: dict[str, list[str]] = Field(
        default_factory=dict, description="words that carry no wish, by kind (courtesy, "
        "time, meals, ...): a clause of nothing else is 'not needed', and they never make "
        "a clause 'partly understood'")
    numbers: dict[str, int] = Field(default_factory=dict, description="number words")
    people: dict[str, list[str]] = Field(
        default_factory=dict, description="adults, children (count nouns, singular and "
        "plural), one_person / two_people / one_child (kin and company words, singular)")
    negators: list[str] = Field(default_factory=list)
    corrections: list[str] = Field(
        default_factory=list, description="words that take back what was said before "
        "('no wait', 'actually', 'scratch that'): a later statement about the same thing "
        "replaces the earlier one")
    measures: dict[str, Any] = Field(
        default_factory=dict, description="units (metres each), rough measures ('a hand's "
        "width': metres), and the words that make a measure a limit (at_most, at_least) "
        "or a rough size (about)")
    room: dict[str, list[str]] = Field(
        default_factory=dict, description="things of the room around the table, by kind "
        "(a wall or a screen on one side says where nobody sits; 'the window is on my left' "
        "is about the room, not a person)")
    meanings: list[dict[str, str]] = Field(
        default_factory=list, description="labelled example clauses, {text, means}: what "
        "a clause no rule reads means when it is like one of them (planning.meanings)")
    spatial: list[str] = Field(
        default_factory=list, description="words of place, side, order and size: never "
        "taken as part of an object's name ('the left candle' keeps its 'left' for a reader)")
    hand_activities: dict[str, list[str]] = Field(
        default_factory=dict, description="activity -> words naming it, for a hand given "
        "per activity ('I write with my left hand')")
    real_words: list[str] = Field(
        default_factory=list, description="real words a letter away from a word of place "
        "('light', 'night', 'pack', 'lift'): never corrected to it as a typo")
    forms: list[str] = Field(
        default_factory=list, description="plural nouns of the form a thing comes in "
        "('bottles', 'jars', 'tubes'): after an object's word they make it plural ('the "
        "perfume bottles' are all the perfumes) and belong to the mention")

    def merged(self, other: Vocabulary | None) -> Vocabulary:
        """This vocabulary with ``other``'s words added (lists merged, order kept)."""
        if other is None:
            return self

        def lists(a: dict[str, list[str]], b: dict[str, list[str]]) -> dict[str, list[str]]:
            return {k: list(dict.fromkeys([*a.get(k, []), *b.get(k, [])]))
                    for k in dict.fromkeys([*a, *b])}

        return Vocabulary(
            about=self.about, filler=lists(self.filler, other.filler),
            numbers={**self.numbers, **other.numbers},
            people=lists(self.people, other.people),
            negators=list(dict.fromkeys([*self.negators, *other.negators])),
            spatial=list(dict.fromkeys([*self.spatial, *other.spatial])),
            corrections=list(dict.fromkeys([*self.corrections, *other.corrections])),
            measures=_merge_measures(self.measures, other.measures),
            room=lists(self.room, other.room),
            meanings=[*self.meanings, *[m for m in other.meanings if m not in self.meanings]],
            hand_activities=lists(self.hand_activities, other.hand_activities),
            forms=list(dict.fromkeys([*self.forms, *other.forms])),
            real_words=list(dict.fromkeys([*self.real_words, *other.real_words])))

    # -- what the readers use -------------------------------------------------------------

    def words(self, kind: str) -> set[str]:
        return set(self.people.get(kind, []))

    def alternation(self, kind: str) -> str:
        """A regex alternation of the ``people`` words of ``kind``, longest first."""
        return _alternation(tuple(self.people.get(kind, [])))

    @cached_property
    def number_pattern(self) -> str:
        return r"(\d+|" + _alternation(tuple(self.numbers)) + r")"

    @cached_property
    def filler_phrases(self) -> str:
        """A regex of the fillers of several words ('' when there are none)."""
        words = tuple(w for ws in self.filler.values() for w in ws if " " in w)
        return r"\b(?:" + _alternation(words) + r")\b" if words else ""

    @cached_property
    def room_pattern(self) -> str:
        return r"\b(?:" + _alternation(tuple(w for ws in self.room.values() for w in ws)) + r")\b"

    @cached_property
    def correction_pattern(self) -> str:
        return r"(?:" + _alternation(tuple(self.corrections)) + r")"

    @cached_property
    def fillers(self) -> frozenset[str]:
        """Words that never make a clause 'partly understood': the filler lists and the
        corrections' words (what a correction did is in the notes), but never a negator."""
        words = [w for ws in self.filler.values() for w in ws]
        words += [w for c in self.corrections for w in c.split()]
        return frozenset(words) - {n for n in self.negators if " " not in n}

    @cached_property
    def _content(self) -> frozenset[str]:
        """The words of every list that carries meaning (numbers, people, negators, room,
        place): never a slip of a filler ('three' is not 'there', 'diner' not 'dinner')."""
        words = [*self.numbers, *self.negators, *self.spatial, *self.forms]
        words += [w for ws in (*self.people.values(), *self.room.values(),
                               *self.hand_activities.values()) for w in ws]
        return frozenset(x for w in words for x in w.split())

    @cached_property
    def _filler_slips(self) -> frozenset[str]:
        """Every filler of six letters or more with one letter left out (what a slip of
        the keyboard makes of it: 'siting')."""
        return frozenset(w[:i] + w[i + 1:] for w in self.fillers if len(w) >= 6
                         for i in range(len(w)))

    def slip_of_filler(self, word: str) -> bool:
        """Is ``word`` a filler with two neighbouring letters swapped ('tabel'), one letter
        left out ('siting') or one added ('pleasee')? Only words of four letters or more, a
        letter left out or added only of fillers of six or more ('spoon' is not 'soon'), and
        never a letter changed for another ('fork' is not 'work')."""
        if len(word) < 4 or word in self.fillers or word in self._content:
            return False
        swaps = {word[:i] + word[i + 1] + word[i] + word[i + 2:] for i in range(len(word) - 1)}
        extra = {word[:i] + word[i + 1:] for i in range(len(word))}
        return bool((swaps | {w for w in extra if len(w) >= 6}) & self.fillers) or (
            word in self._filler_slips)

    @cached_property
    def negator_pattern(self) -> str:
        return r"(?:" + _alternation(tuple(self.negators)) + r")"

    @cached_property
    def activity_patterns(self) -> dict[str, str]:
        return {k: _alternation(tuple(v)) for k, v in self.hand_activities.items()}


def _merge_measures(a: dict[str, Any], b: dict[str, Any]) -> dict[str, Any]:
    out = dict(a)
    for key, value in b.items():
        if isinstance(value, dict):
            out[key] = {**a.get(key, {}), **value}
        else:
            out[key] = list(dict.fromkeys([*a.get(key, []), *value]))
    return out


@cache
def _alternation(words: tuple[str, ...]) -> str:
    return "|".join(re.escape(w) for w in sorted(set(words), key=len, reverse=True))


@cache
def core() -> Vocabulary:
    """The core vocabulary (``setitup/data/vocabulary.json``)."""
    text = resources.files("setitup").joinpath("data", "vocabulary.json").read_text(
        encoding="utf-8")
    return Vocabulary.model_validate(json.loads(text))


_ACTIVE: ContextVar[Vocabulary | None] = ContextVar("vocabulary", default=None)


def active() -> Vocabulary:
    """The vocabulary of the request being read (the core one outside ``using``)."""
    return _ACTIVE.get() or core()


@contextmanager
def using(vocabulary: Vocabulary | None) -> Iterator[Vocabulary]:
    """Read with the core vocabulary plus ``vocabulary`` (a family's) inside the block."""
    merged = core().merged(vocabulary)
    token = _ACTIVE.set(merged)
    try:
        yield merged
    finally:
        _ACTIVE.reset(token)
