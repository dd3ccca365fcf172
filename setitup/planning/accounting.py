"""Accounting: every clause of a request ends understood, not needed, or *not understood*.

A clause is understood when some reader took something from it: a count of people, who is
left-handed, where people sit, an object not wanted, a placement (``planning.grammar``), a
keyword a family's rules reacted to (recorded by ``instruction.mentions``), or the objects it
names, which the family lays out. A clause of nothing but courtesy and filler ("please",
"thanks", "tonight") is not needed. Anything else is not understood and becomes a warning
that quotes it, as does a clause with a placement word that compiled to no placement, and an
object named in the request that is not among the objects given. Nothing is dropped in
silence: the plan's understanding lists each clause with its reading.
"""

from __future__ import annotations

import re
from typing import Literal

from pydantic import BaseModel, Field

from setitup.vocabulary import active

_PLACE_WORD = (r"\b(?:put|keep|leave|move|lay|stand|stack|pile|position|store|hide|push|"
               r"line|sort|group|spread|between|beside|next to|near|left of|right of|"
               r"in front of|behind|on top of|middle|centre|center|corner|edge|edges|end|"
               r"away|apart|together|within reach|handy|row|order)\b")
#: A place word that sets up the table itself ('lay the table', 'lay a place for one'):
#: no object is placed by it.
_SETTING_UP = (r"\b(?:lay|set|put|make|get|leave|keep)\s+(?:up\s+)?(?:a|the|my|our|your|this)?"
               r"\s*(?:\w+\s+)?(?:table|desk|place|places|setting|settings)\b")
Status = Literal["understood", "partly understood", "not needed", "not understood"]
#: 'right' as an intensifier ('right in front of me', 'right next to'), not a side.
_INTENSIFIER = r"\bright(?= (?:in|on|at|by|next|beside|behind|there|here|now|away|up|under)\b)"


class ClauseReading(BaseModel):
    """One clause of a request and what became of it."""

    text: str
    status: Status
    readings: list[str] = Field(default_factory=list)
    unused: list[str] = Field(default_factory=list, description="the clause's words no "
                              "reading used and no filler list holds, run by run")


def noun_phrase(text: str, start: int, end: int) -> tuple[int, int]:
    """The span of the noun phrase around an object mention at ``start:end`` of ``text``:
    the words before it that describe the object ('the *chili oil and soy* sauce', 'a
    *small* plant', 'my *3 nail* varnishes': content words and numbers, up to the nearest
    filler word, never a word of place or size, nor a verb's -ing or -ed form: 'needing
    knives'), and an 'of' complement after it ('a cup
    *of coffee*')."""
    v = active()
    stop = v.fillers | set(v.spatial)
    words = list(re.finditer(r"[a-z0-9][a-z0-9'\-]*", text[:start]))
    first = start
    for i, m in enumerate(reversed(words[-4:])):
        word = m.group(0)
        if word == "and" and i > 0:
            first = m.start()
            continue
        if word in stop or word.endswith(("ing", "ed")) or text[m.end():first].strip(" "):
            break  # a filler, a place word, or punctuation ends the phrase
        first = m.start()
    if text[first:start].startswith("and "):
        first += 4
    tail = re.match(r"\s+of\s+([a-z][a-z'\-]*)(?:\s+([a-z][a-z'\-]*))?", text[end:])
    generic = re.match(r"\s+(?:tools|things|bits|stuff|items|ones|products|gear|kit|"
                       r"supplies|accessories|bits and bobs|essentials|set)\b", text[end:])
    if generic:  # 'the other hair *tools*': the group's own noun
        end += generic.end()
    last = end
    if tail and tail.group(1) not in stop:
        last = end + tail.end(1)
        if tail.group(2) and tail.group(2) not in stop:
            last = end + tail.end(2)
    return first, last


def unused_words(text: str, used: list[tuple[int, int]]) -> list[str]:
    """The runs of ``text``'s words outside ``used`` that hold a content word (one the
    vocabulary's fillers do not list), each with the filler words around it trimmed at its
    end ('on the left', not 'on the left please'). A filler mistyped ('the coffee tabel')
    is still a filler (``Vocabulary.slip_of_filler``)."""
    vocabulary = active()
    fillers = vocabulary.fillers
    loose = {m.start() for m in re.finditer(_INTENSIFIER, text)}
    phrases = vocabulary.filler_phrases
    if phrases:  # 'at the same time', 'along with': fillers of several words
        used = [*used, *(m.span() for m in re.finditer(phrases, text))]
    runs: list[list[tuple[str, bool]]] = [[]]
    for m in re.finditer(r"[a-z0-9][a-z0-9'\-]*", text):
        if any(a <= m.start() < b or a < m.end() <= b for a, b in used):
            runs.append([])
            continue
        word = m.group(0)
        runs[-1].append((word, word not in fillers and m.start() not in loose
                         and not vocabulary.slip_of_filler(word)))
    out = []
    for run in runs:
        while run and not run[-1][1]:
            run.pop()
        if any(content for _w, content in run):
            out.append(" ".join(w for w, _c in run))
    return out


#: Count words before a mention: how many things it names.
_COUNTS = {"both": 2, "two": 2, "pair of": 2, "couple of": 2, "three": 3, "four": 4,
           "five": 5, "six": 6, "2": 2, "3": 3, "4": 4, "5": 5, "6": 6}
_COUNTED = re.compile(r"\b(?P<count>" + "|".join(sorted(_COUNTS, key=len, reverse=True))
                      + r")(?: of)?(?: (?:the|my|our|your|his|her|their|these|those))?\s+$")


def _counted_short(t: str, named) -> list[tuple]:
    """Mentions a count word before them says are more things than they found: 'both
    screens' where one screen is given keeps half of what was said, so it is said."""
    out = []
    for g in named:
        m = _COUNTED.search(t[max(0, g.start - 24):g.start])
        count = _COUNTS[m.group("count")] if m else 0
        if count > len(g.objects):
            out.append((g, f"{m.group('count')} {g.text}".replace("  ", " "), count))
    return out


def account(t: str, clauses, groups, wishes, readers, keywords: list[str],
            catalog_terms: dict[str, str], scene_categories: set[str],
            unwanted: set[str] = frozenset(), negated=(), replaced=()
            ) -> tuple[list[ClauseReading], list[str]]:
    """The reading of each clause and the warnings for what was not read.

    ``readers`` are ``(name, function)``: each function takes a clause's text and returns
    what it read there (a short string) and the spans of the clause's words it used, or
    None. A negator (``negated``: the spans of the request each negator governs) is used
    when something read inside its scope."""
    fillers = active().fillers
    out, warnings = [], []
    for c in clauses:
        raw = t[c.start:c.end]
        text = raw.strip(" ,")
        shift = c.start + (len(raw) - len(raw.lstrip(" ,")))  # text's start in ``t``
        readings: list[str] = []
        used: list[tuple[int, int]] = []
        for name, reader in readers:
            got = reader(text)
            if got:
                readings.append(f"{name}: {got[0]}")
                used += got[1]
        mine = [w for w in wishes if w.span[0] < c.end and c.start < w.span[1]]
        readings += [f"placement: {w.text!r} ({w.kind})" for w in mine]
        taken_back = [w for w in replaced if w.span[0] < c.end and c.start < w.span[1]]
        readings += [f"replaced by a later correction: {w.text!r}" for w in taken_back]
        used += [(w.span[0] - shift, w.span[1] - shift) for w in (*mine, *taken_back)]
        words = set(re.findall(r"[a-z][a-z'\-]*", text))
        hits = [k for k in dict.fromkeys(keywords) if (" " not in k and k in words)
                or (" " in k and re.search(r"\b" + re.escape(k) + r"\b", text))]
        if hits:
            readings.append("keywords: " + ", ".join(hits))
            used += [m.span() for k in hits
                     for m in re.finditer(r"\b" + re.escape(k) + r"\b", text)]
        named = [g for g in groups if c.start <= g.start < c.end]
        used += [noun_phrase(text, g.start - shift, g.end - shift) for g in named]
        for g, said, count in _counted_short(t, named):  # 'both screens': one screen given
            warnings.append(f"{said!r} names {count} things, but only "
                            f"{', '.join(g.objects)} among the objects given answer to it")
            readings.append(f"counted, not given: {said}")
        placed = {n for w in mine for n in (*w.objects, *w.targets)}
        laid = [n for g in named for n in g.objects if n not in placed and n not in unwanted]
        if laid:
            readings.append("objects laid out: " + ", ".join(dict.fromkeys(laid)))
        for term, category in catalog_terms.items():
            found = re.search(r"\b" + re.escape(term) + r"(?:s|es)?\b", text)
            if term not in fillers and category not in scene_categories and found and not any(
                    term in g.text for g in named):
                warnings.append(f"{term!r} is mentioned in {text!r}, but no {term} is among "
                                "the objects given")
                readings.append(f"mentioned, not given: {term}")
                used.append(found.span())
        for a, b in negated:  # a negator is used when what it governs was read
            a, b = a - shift, b - shift
            if -1 <= a < len(text) and any(a < x < b or a < y <= b for x, y in used):
                head = re.match(r"\s*\S+(?:\s+not)?", text[max(a, 0):])
                used.append((max(a, 0), max(a, 0) + head.end()))
        if readings and not mine and not taken_back and re.search(
                _PLACE_WORD, re.sub(_SETTING_UP, " ", text)) and not any(
                r.startswith(("seat", "not wanted", "handedness", "reason", "exception",
                              "stays"))
                for r in readings
            ) and not (
                any(r.startswith("room") for r in readings) and not laid):
            warnings.append(f"did not turn the placement in {text!r} into relations")
            out.append(ClauseReading(text=text, status="not understood", readings=readings))
            continue
        left = unused_words(text, used)
        if readings and all(r.startswith("by example: no wish") for r in readings):
            out.append(ClauseReading(text=text, status="not needed", readings=readings))
        elif readings and left:
            quoted = ", ".join(repr(w) for w in left)
            warnings.append(f"used only part of {text!r}: not {quoted}")
            out.append(ClauseReading(text=text, status="partly understood", readings=readings,
                                     unused=left))
        elif readings:
            out.append(ClauseReading(text=text, status="understood", readings=readings))
        elif words <= fillers or not left:  # fillers, of one word or several ('either way')
            out.append(ClauseReading(text=text, status="not needed"))
        else:
            warnings.append(f"did not understand {text!r}")
            out.append(ClauseReading(text=text, status="not understood"))
    return out, warnings
