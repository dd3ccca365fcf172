"""Structure inside an instruction, read as sentences: lines, bullets, numbered items,
``key: value`` lines (also ``key - value`` and ``key -> value``) and JSON-like specs.

People paste specs ("people: 3 / left-handed: Sam / lamp: back left") as often as they
write prose. The sentence reader cuts clauses at punctuation, so structure would run
together once newlines become spaces; ``flatten`` turns each item into a sentence of its
own first, and a ``key: value`` item into the phrase the value means for that key (a count
of people, who is left-handed, where an object goes). The words come out as a person would
say them, and everything after is read by the same readers as prose.
"""

from __future__ import annotations

import json
import re

from setitup.vocabulary import active

#: Keys that count people ('guests: 3'), name the left-handed ('left-handed: Sam'), or say
#: how people sit or what the occasion is (read as the value alone).
_COUNT_KEYS = r"people|persons?|guests?|diners?|adults?|kids?|children|pax|covers?|" \
              r"number of (?:people|guests|diners)|how many|party size|seats?"
_HAND_KEYS = r"left[\s-]?handed|lefty|lefties|left[\s-]?handers?|handedness|hand|dominant hand"
_VALUE_KEYS = r"seating|style|occasion|meal|activity|mood|theme|notes?|extra|other|when|type"
_PREPOSITION = r"(?:on|in|at|to|by|next|near|beside|left of|right of|behind|between|away|" \
               r"off|under|inside|within|close|far|not|no|against|along|opposite|across|" \
               r"in front|on top|from|with)\b"
_BULLET = r"^\s*(?:[-*\u2022\u2023\u25e6>]+|\(?\d{1,2}[.)]|\(?[a-z][.)])\s+"


def _pairs_from_json(text: str) -> str:
    """``{"tray": "left end", "remote": "on the tray"}`` as ``tray: left end`` lines (the
    text is data, parsed as JSON or as quoted pairs; never evaluated)."""
    def lines(match: re.Match) -> str:
        block = match.group(0)
        try:
            data = json.loads(block)
        except ValueError:
            data = dict(re.findall(r"[\"']?([\w \-]+?)[\"']?\s*:\s*[\"']?([^,\"'{}]+)[\"']?",
                                   block[1:-1]))
        if not isinstance(data, dict):
            return block
        return "\n" + "\n".join(f"{k}: {_flat_value(v)}" for k, v in data.items()) + "\n"

    return re.sub(r"\{[^{}]*\}", lines, text)


def _flat_value(v) -> str:
    if isinstance(v, list):
        return ", ".join(str(x) for x in v)
    if isinstance(v, dict):
        return ", ".join(f"{k} {x}" for k, x in v.items())
    return str(v)


def _region(value: str) -> str:
    """A bare region ('back left', 'left end', 'middle') as the phrase a sentence uses."""
    v = value.strip().lower()
    words = v.split()
    spatial = set(active().spatial) | {"centre", "center", "middle", "end", "corner"}
    if not words or re.match(_PREPOSITION, v):
        return value
    places = {"left", "right", "back", "front", "rear", "far", "near", "middle", "centre",
              "center", "end", "corner", "side", "top", "bottom", "quarter", "third", "half"}
    if not set(re.findall(r"[a-z']+", v)) <= spatial | {"the", "of", "table", "desk", "far",
                                                         "near", "very"} or not places & set(words):
        return value
    sides = [w for w in words if w in ("left", "right")]
    depth = [w for w in words if w in ("back", "front", "rear", "far", "near")]
    if "corner" in words or (sides and depth):
        rest = " ".join(w for w in words if w != "corner")
        return f"in the {rest} corner"
    if "end" in words:
        return f"at the {v}"
    if any(w in words for w in ("middle", "centre", "center")):
        return "in the middle"
    if sides:
        return f"on the {v}"
    return f"at the {v}"


def _item(key: str, value: str) -> str:
    """One ``key: value`` item as a sentence."""
    k, v = key.strip(), value.strip()
    low = v.lower()
    if re.fullmatch(_COUNT_KEYS, k, re.I) and re.fullmatch(r"\d+|[a-z]+", low):
        return f"for {v} people"
    if re.fullmatch(_HAND_KEYS, k, re.I):
        if low in ("yes", "y", "true", "me", "i am", "i'm", "left", "mine"):
            return "i'm left-handed"
        if low in ("no", "n", "false", "none", "nobody", "no one", "right"):
            return "nobody is left-handed"
        return f"{v} is left-handed"
    if re.fullmatch(_VALUE_KEYS, k, re.I):
        return v
    if low in ("anywhere", "wherever", "any", "whatever", "-", "n/a", "anything"):
        return k
    parts = [p for p in re.split(r"\s*,\s*", v) if p]
    return f"{k} " + ", ".join(_region(p) for p in parts)


def flatten(instruction: str) -> str:
    """The instruction with its structure read as sentences (prose passes unchanged)."""
    text = _pairs_from_json(instruction)
    lines = [x for x in re.split(r"\s*\n\s*", text.strip()) if x]
    if len(lines) == 1 and not re.search(r"\s(?:-+>|=>)\s", text):
        return instruction  # one line of prose: its colons are a sentence's own
    out = []
    separator = r"(?::|\s-+>|\s=>|\s-\s|\s\u2013\s)" if len(lines) > 1 else r"(?:\s-+>|\s=>)"
    for line in lines:
        line = re.sub(_BULLET, "", line).strip()
        if not line:
            continue
        m = re.match(r"^([\w' \-]{1,40}?)\s*" + separator + r"\s*(.+)$", line)
        if m and len(m.group(1).split()) <= 4 and not re.search(r"[.!?]", m.group(1)):
            line = _item(m.group(1), m.group(2))
        elif line.endswith(":"):  # a heading ('Dressing table:')
            line = line[:-1]
        out.append(line if re.search(r"[.!?;]$", line) else line + ".")
    return " ".join(out)
