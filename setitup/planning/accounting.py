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

#: Words that carry no wish of their own: courtesy, time, the act of setting up, meals.
_FILLER_WORDS = """
cheers ta thanku ty tks appreciated appreciate um uh uhm er erm hmm yeah yep yes right well
like actually basically maybe perhaps kinda sorta alright cool great awesome
dressing vanity dresser counter workspace workstation station tidy tidying clean cleaning
declutter space room clutter organise organize neat neatly mess messy help create more less
ensure sure items item objects other minimal compact take takes mostly usually often could
a an the and or but so then please pls plz thanks thank thx you ok okay hi hey hello just now
today tonight tomorrow this that these those evening morning afternoon night noon weekend time
it it's its is are was be been being am i i'm i'd i'll i've we we're we'd we'll us our my me
mine your can could would will shall should might may must let let's lets need needs want wants
wanted like likes love would've do does did done doing get got set setting setup sets up
arrange arranging arranged prepare preparing ready make making lay laying put place some any
for to of on in at with from by as here there everything all table desk coffee dining study
tables desks meal meals dinner dinners lunch lunches breakfast brunch supper food eat eating
quick simple normal usual regular proper nice lovely little bit very really quite also too
again going gonna wanna gotta go there's have has having had one thing things stuff kind sort
good great fine usual typical standard basic tidy neat
"""
FILLER = frozenset(_FILLER_WORDS.split())
_PLACE_WORD = (r"\b(?:put|keep|leave|move|lay|stand|stack|pile|position|store|hide|push|"
               r"line|sort|group|spread|between|beside|next to|near|left of|right of|"
               r"in front of|behind|on top of|middle|centre|center|corner|edge|edges|end|"
               r"away|apart|together|within reach|handy|row|order)\b")
Status = Literal["understood", "not needed", "not understood"]


class ClauseReading(BaseModel):
    """One clause of a request and what became of it."""

    text: str
    status: Status
    readings: list[str] = Field(default_factory=list)


def account(t: str, clauses, groups, wishes, readers, keywords: list[str],
            catalog_terms: dict[str, str], scene_categories: set[str],
            unwanted: set[str] = frozenset()) -> tuple[list[ClauseReading], list[str]]:
    """The reading of each clause and the warnings for what was not read.

    ``readers`` are ``(name, function)``: each function takes a clause's text and returns
    what it read there (a short string) or None."""
    out, warnings = [], []
    for c in clauses:
        text = t[c.start:c.end].strip(" ,")
        readings: list[str] = []
        for name, reader in readers:
            got = reader(text)
            if got:
                readings.append(f"{name}: {got}")
        mine = [w for w in wishes if w.span[0] < c.end and c.start < w.span[1]]
        readings += [f"placement: {w.text!r} ({w.kind})" for w in mine]
        words = set(re.findall(r"[a-z][a-z'\-]*", text))
        hits = [k for k in dict.fromkeys(keywords) if (" " not in k and k in words)
                or (" " in k and re.search(r"\b" + re.escape(k) + r"\b", text))]
        if hits:
            readings.append("keywords: " + ", ".join(hits))
        named = [g for g in groups if c.start <= g.start < c.end]
        placed = {n for w in mine for n in (*w.objects, *w.targets)}
        laid = [n for g in named for n in g.objects if n not in placed and n not in unwanted]
        if laid:
            readings.append("objects laid out: " + ", ".join(dict.fromkeys(laid)))
        for term, category in catalog_terms.items():
            if term not in FILLER and category not in scene_categories and re.search(
                    r"\b" + re.escape(term) + r"(?:s|es)?\b", text) and not any(
                    term in g.text for g in named):
                warnings.append(f"{term!r} is mentioned in {text!r}, but no {term} is among "
                                "the objects given")
                readings.append(f"mentioned, not given: {term}")
        if readings and not mine and re.search(_PLACE_WORD, text) and not any(
                r.startswith(("seating", "not wanted", "handedness")) for r in readings):
            warnings.append(f"did not turn the placement in {text!r} into relations")
            out.append(ClauseReading(text=text, status="not understood", readings=readings))
            continue
        if readings:
            out.append(ClauseReading(text=text, status="understood", readings=readings))
        elif words <= FILLER:
            out.append(ClauseReading(text=text, status="not needed"))
        else:
            warnings.append(f"did not understand {text!r}")
            out.append(ClauseReading(text=text, status="not understood"))
    return out, warnings
