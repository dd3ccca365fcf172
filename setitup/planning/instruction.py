"""Reading instructions with simple rules: counts, handedness, seating, styles, activities.

Deliberately plain keyword and number parsing: it is the offline rule planner's front end and
makes no claim to understand language. Every function takes lower-cased text.
"""

from __future__ import annotations

import re

NUMBER_WORDS = {
    "one": 1, "single": 1, "alone": 1, "myself": 1, "solo": 1, "two": 2, "couple": 2, "pair": 2,
    "both": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
    "twice": 2, "double": 2,
}
_NUMBER = r"(\d+|" + "|".join(NUMBER_WORDS) + r")"
PEOPLE = r"(people|persons|diners|guests|of us|adults|kids|children|players|friends|participants|" \
         r"seats|places|settings|us)"


def normalise(text: str) -> str:
    return " " + re.sub(r"[^a-z0-9\-' ]+", " ", text.lower()) + " "


def number(token: str) -> int | None:
    token = token.strip()
    if token.isdigit():
        return int(token)
    return NUMBER_WORDS.get(token)


def count_people(text: str) -> int | None:
    """How many people an instruction speaks of, if it says: 'for two', '3 guests', 'a couple'."""
    t = normalise(text)
    m = re.search(r"\b(?:for|with|seat|seats|serve|serving|host|hosting)\s+(?:a\s+|the\s+|"
                  r"my\s+)?" + _NUMBER + r"\b(?!\s*(?:minutes|hours|laptops|notepads|courses))",
                  t)
    if m:
        return number(m.group(1))
    m = re.search(r"\b" + _NUMBER + r"\s+(?:hungry\s+|little\s+|young\s+)?" + PEOPLE + r"\b", t)
    if m:
        return number(m.group(1))
    if re.search(r"\b(a couple|the two of us|me and my|my partner and|parent and a child|"
                 r"parent and child|mother and|father and|mom and|dad and)\b", t):
        return 2
    if re.search(r"\b(just me|for me|for myself|for one|by myself|alone)\b", t):
        return 1
    return None


def left_handed_count(text: str) -> int:
    """How many left-handed people: 'left-handed' once is one, 'both left-handed' is all."""
    t = normalise(text).replace("left handed", "left-handed").replace("lefty", "left-handed")
    if "left-handed" not in t:
        return 0
    if re.search(r"\b(both|all|everyone|everybody)\b[^.]*left-handed|left-handed\s+"
                 r"(?:people|diners|guests|users)", t):
        return 99
    m = re.search(_NUMBER + r"\s+(?:of\s+(?:us|them)\s+)?(?:is|are|being)?\s*left-handed", t)
    if m and number(m.group(1)):
        return int(number(m.group(1)))
    return 1


def mentions(text: str, *words: str) -> bool:
    t = normalise(text)
    return any(re.search(r"\b" + re.escape(w) + r"\b", t) for w in words)


def side_by_side(text: str) -> bool:
    return mentions(text, "side by side", "same side", "next to each other", "beside each other",
                    "next to me", "beside me", "on one side", "shoulder to shoulder")
