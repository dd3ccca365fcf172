"""Self-corrections and late changes: a later statement about the same thing replaces the
earlier one ("the lamp on the right - no wait, on the left", "dinner for two ... actually
make it three", "I got that backwards, I'm the lefty").

A *correction* is a marker from the vocabulary's ``corrections`` list ("no wait",
"actually", "scratch that", "I changed my mind"), or a clause that is only "no". What
comes after it replaces what came before about the same thing: a wish replaces earlier
wishes on any of its objects, and a count of people, a statement of who is left-handed, or
of how people sit replaces the earlier one. Statements about other things stand. The
understanding's notes say which one stood.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import TypeVar

from setitup.planning.grammar import Wish
from setitup.vocabulary import active

T = TypeVar("T")


def markers(t: str) -> list[int]:
    """Where each correction in ``t`` ends (a clause of only 'no' counts as one)."""
    found = [m.end() for m in re.finditer(r"\b" + active().correction_pattern + r"\b", t)]
    found += [m.end() for m in re.finditer(r"(?:^|[.;!?,]|\s-+\s)\s*(?:hmm+,?\s*|um+,?\s*)?"
                                           r"no(?:,?\s*no)*\s*(?=[.;!?,]|\s-+\s)", t)]
    return sorted(found)


def replace_wishes(t: str, wishes: list[Wish]) -> tuple[list[Wish], list[tuple[Wish, Wish]]]:
    """The wishes that stand, and ``(replaced, by)`` for each wish a later one on the same
    objects replaced after a correction."""
    marks = markers(t)
    gone: dict[int, Wish] = {}
    for later in wishes:
        mark = max((m for m in marks if m <= later.span[0]), default=None)
        if mark is None:
            continue
        for i, earlier in enumerate(wishes):
            if earlier is later or i in gone or earlier.span[1] > mark:
                continue
            if set(earlier.objects) & set(later.objects):
                gone[i] = later
    kept = [w for i, w in enumerate(wishes) if i not in gone]
    return kept, [(wishes[i], by) for i, by in gone.items()]


def latest(t: str, read: Callable[[str], T], said: Callable[[T], bool]) -> tuple[T, str | None]:
    """``read(t)``, or what ``read`` gives for the text after the last correction where
    both that text and the text before it say something (``said``), and the words that
    replaced the earlier reading."""
    for mark in reversed(markers(t)):
        later = read(" " + t[mark:])
        if said(later) and said(read(t[:mark] + " ")):  # a correction corrects something
            return later, t[mark:].strip(" ,.;:!?-")
    return read(t), None
