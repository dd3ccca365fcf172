"""Keyword matching for the rule planners' style and activity words.

The request itself is read by ``planning.understanding`` (people, handedness, seating,
negation, placements); families match their style and activity keywords with ``mentions``
against the request's positive words (``RuleContext.text``).
"""

from __future__ import annotations

import re


def normalise(text: str) -> str:
    return " " + re.sub(r"[^a-z0-9\-' ]+", " ", text.lower()) + " "


def mentions(text: str, *words: str) -> bool:
    t = normalise(text)
    return any(re.search(r"\b" + re.escape(w) + r"\b", t) for w in words)
