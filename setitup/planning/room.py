"""The room around the table, where a request describes it: "the table's pushed against
the wall on the far side", "the tv is on the wall behind the far side", "the window is on
my left", "the door is by the left end", "nobody can sit on that side".

Each statement gives a side of the table (as the speaker sees it: front, back, left,
right) and what is there (the vocabulary's ``room`` kinds). A wall or a screen on a side
means nobody sits there (at a screen, people sit facing it); a family's planner reads
``blocked``. Every feature is also the side that a later "that side" or "that end" means
(``grammar``), which is why a window or a door, with no seat to move, is still read.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from setitup.vocabulary import active

_SIDE = {"back": "back", "far": "back", "behind": "back", "rear": "back", "front": "front",
         "near": "front", "left": "left", "right": "right"}
_SIDE_WORDS = (r"\b(?P<side>back|far|behind|rear|front|near|left|right(?! (?:behind|in|on|at|"
               r"by|next|beside|up|there|here|now|under|against|along)\b))\b")
#: Statements that nobody sits at a side.
_NOBODY = (r"\b(?:nobody|no one|no-one|none of us|we can't|we cannot|can't|cannot)\s+"
           r"(?:can |could |will |should )?(?:sit|sits|be seated|have a seat)\s+(?:on|at|along|by)"
           r"\s+(?:the |that |this )?(?:(?P<side>back|far|front|near|left|right|other) )?"
           r"(?:side|end|edge)\b")


def read_room(t: str, things: Iterable[str] = ()) -> tuple[dict[str, str], list[str],
                                                          list[tuple[int, int]]]:
    """``({side: room kind}, the sides nobody sits at, the spans of the words read)``. A
    room word that names one of the ``things`` on the table ('the screen' where a monitor
    is given) is that thing, not the room."""
    v = active()
    named = set(things)
    kinds = {w: kind for kind, words in v.room.items() for w in words}
    features: dict[str, str] = {}
    blocked: list[str] = []
    spans: list[tuple[int, int]] = []
    last_side = None
    for clause in re.finditer(r"[^.;!?,]+", t):
        text = clause.group(0)
        nobody = re.search(_NOBODY, text)
        if nobody:
            side = nobody.group("side")
            side = _SIDE.get(side) if side and side != "other" else last_side
            if side:
                blocked.append(side)
                spans.append((clause.start(), clause.end()))
            continue
        found = re.search(v.room_pattern, text)
        where = [m for m in re.finditer(_SIDE_WORDS, text)] if found else []
        if not found or not where or found.group(0) in named:
            continue
        nearest = min(where, key=lambda m: abs(m.start() - found.start()))
        side = _SIDE[nearest.group("side")]
        kind = kinds.get(found.group(0), "other")
        features[side] = kind
        last_side = side
        if kind in ("wall", "screen"):
            blocked.append(side)
        spans.append((clause.start(), clause.end()))
    return features, list(dict.fromkeys(blocked)), spans
