"""Text helpers every rule planner shares: the one normalisation of a request, whole-word
keyword matching, and the natural order of object names.

The request itself is read by ``planning.understanding`` (people, handedness, seating,
negation, placements), on ``normalise``'s text; families match their style and activity
keywords with ``mentions`` against the request's positive words (``RuleContext.text``).
"""

from __future__ import annotations

import re


def normalise(text: str) -> str:
    """Lower case, straight apostrophes, one spelling of the handedness words and of "I'm",
    punctuation but for ``,.;:!?`` dropped, single spaces, a space at each end (so ``\b``
    needs no special case at the edges)."""
    t = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    t = re.sub(r"left[\s-]+handed", "left-handed", t)
    t = re.sub(r"right[\s-]+handed", "right-handed", t)
    t = re.sub(r"\bi am\b", "i'm", t)
    t = re.sub(r"[^a-z0-9\-' ,.;:!?]+", " ", t)
    return " " + re.sub(r"\s+", " ", t).strip() + " "


def mentions(text: str, *words: str) -> bool:
    """Does ``text`` hold any of ``words`` as whole words?"""
    t = normalise(text)
    return any(re.search(r"\b" + re.escape(w) + r"\b", t) for w in words)


def natural_key(name: str) -> tuple:
    """Sort key putting ``fork_2`` before ``fork_10``."""
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name))
