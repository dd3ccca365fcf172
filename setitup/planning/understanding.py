"""What a request says, read with rules: people, handedness, seating, negations, explicit
placements. The front end every offline rule planner shares.

It is a keyword program and claims no more: it reads the classes of phrasing people use (who is
left-handed and who is not, mixed counts of adults and children, where people sit, "no X",
"put A on B") and records what it took, and what it saw but could not use, in an
``Understanding`` that plans, layouts and the CLI report. Negated words never trigger anything:
``positive`` is the request with negated phrases and placement clauses blanked, which is what the
families' style and activity keywords are matched against.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any, Literal

from pydantic import BaseModel, Field, PrivateAttr

from setitup.models import GroundRelation, Scene
from setitup.planning import corrections, evens, grammar, measures, room
from setitup.planning.accounting import ClauseReading
from setitup.planning.instruction import natural_key, normalise
from setitup.planning.structured import flatten
from setitup.request import Person
from setitup.vocabulary import active


def _num() -> str:
    """A number, in digits or words (the active vocabulary's ``numbers``)."""
    return active().number_pattern


def _adults() -> str:
    """A count noun for grown-ups ('guests', 'of us')."""
    return r"(?:" + active().alternation("adults") + r")"


def _children() -> str:
    """A count noun for children ('kids', 'little ones')."""
    return r"(?:" + active().alternation("children") + r")"


def _one_person() -> set[str]:
    """Kin and company words, singular: each names one person beside the speaker."""
    return active().words("one_person")


def _two_people() -> set[str]:
    return active().words("two_people")


def _one_child() -> set[str]:
    return active().words("one_child")


def _negators() -> str:
    return active().negator_pattern


LEFT_WORDS = (r"(?:left-handed|left-hander|lefty|leftie|lefties|southpaws?|"
              r"(?:uses?|eats?|writes?|eating|writing|with) (?:with )?(?:my|his|her|their|the) "
              r"left(?: hand)?|dominant hand is (?:the )?left|left hand)")
_SCOPE_END = r"(?:[,.;:!?]|\s-+\s|\bbut\b|\bjust\b|\bonly\b|\binstead\b|\brather\b|\bso\b|" \
             r"\bbecause\b|\bthen\b|" \
             r"\band (?=(?:we|i|you|he|she|they|it|put|place|please|set|make|keep)\b))"
Seating = Literal["across", "side_by_side", "ends", "head", "split", "by_kind", "staggered"]


class Placement(BaseModel):
    """An explicit wish ("put the keys on the tray") and the relations it became."""

    text: str
    relations: list[GroundRelation] = Field(default_factory=list)
    objects: list[str] = Field(default_factory=list, description="the objects it places")


class Understanding(BaseModel):
    """What the planner took from a request, and what it could not use (``warnings``)."""

    people_said: int | None = None
    persons: list[Person] = Field(default_factory=list)
    seating: Seating | None = None
    neighbour_side: Literal["right", "left"] | None = Field(
        default=None, description="where the second person sits, seen by the speaker")
    adjacent: bool = False
    split: list[int] | None = Field(default=None, description="'three on one side and two "
                                    "on the other': how many sit on each long side")
    room: dict[str, str] = Field(default_factory=dict, description="what the room has "
                                 "at each side of the table, as the speaker sees it "
                                 "('back': 'wall')")
    blocked: list[str] = Field(default_factory=list, description="sides nobody sits at "
                               "(a wall, a screen people face, 'nobody can sit there')")
    topics: list[str] = Field(default_factory=list, description="style / activity keywords")
    negated: list[str] = Field(default_factory=list, description="negated phrases")
    unwanted: list[str] = Field(default_factory=list, description="objects not wanted")
    placements: list[Placement] = Field(default_factory=list)
    clauses: list[ClauseReading] = Field(default_factory=list, description="each clause of "
                                         "the request and what became of it")
    roles: dict[str, str] = Field(default_factory=dict, description="objects the catalog "
                                  "lacks and the role each was given")
    speaker_index: int | None = None
    notes: list[str] = Field(default_factory=list)
    warnings: list[str] = Field(default_factory=list)
    positive: str = Field(default="", exclude=True)
    # What the reader found, for the family planners to build on.
    _count: Any = PrivateAttr(default=None)
    _hand: Any = PrivateAttr(default=None)
    _speaker: bool = PrivateAttr(default=False)
    _seat_said: str | None = PrivateAttr(default=None)  # the edge the speaker sits at
    _other_seat: str | None = PrivateAttr(default=None)  # the edge someone else sits at
    #: where along the long sides the places go: every place toward that end ('both places
    #: down at the left end'), or the other place moved along that way ('the other place on
    #: the far side but moved along to the right'): ``("all" | "other", "left" | "right")``
    _along: tuple[str, str] | None = PrivateAttr(default=None)
    _wishes: list = PrivateAttr(default_factory=list)
    _replaced: list = PrivateAttr(default_factory=list)  # wishes a correction took back
    _room_spans: list = PrivateAttr(default_factory=list)  # where the room was described
    _by_example: dict = PrivateAttr(default_factory=dict)  # clauses read by example
    _clauses: list = PrivateAttr(default_factory=list)
    _groups: list = PrivateAttr(default_factory=list)
    _text: str = PrivateAttr(default="")
    _loose: Any = PrivateAttr(default=None)
    _read_wishes: list = PrivateAttr(default_factory=list)  # the prose's, for accounting
    _given: Any = PrivateAttr(default=None)  # the caller's request (planning.asked)
    _given_persons: Any = PrivateAttr(default=None)  # its people, the speaker first
    _names: list = PrivateAttr(default_factory=list)  # the people the request names

    @property
    def children(self) -> int:
        return sum(p.kind == "child" for p in self.persons)


# -- text ---------------------------------------------------------------------------------------

def number(token: str) -> int | None:
    token = token.strip()
    if token.isdigit():
        return int(token)
    return active().numbers.get(token)


def negated_spans(t: str) -> list[tuple[int, int]]:
    """Character spans of ``t`` a negator governs: from the negator to the end of its phrase."""
    spans = []
    limit = re.compile(r"\s+(?:more|less|further|farther|closer|nearer|over|under)\s+than\s+"
                       r"(?:about |around |roughly )?(?:" + measures.measure_pattern() + r")")
    for m in re.finditer(r"\b" + _negators() + r"\b", t):
        if limit.match(t, m.end()):  # 'no more than a foot from the front': a limit said
            continue
        end = re.compile(_SCOPE_END).search(t, m.end())
        spans.append((m.start(), end.start() if end else len(t)))
    return spans


def _blank(t: str, spans: Iterable[tuple[int, int]]) -> str:
    chars = list(t)
    for a, b in spans:
        for i in range(a, b):
            if chars[i] not in ",.;:!?":
                chars[i] = " "
    return "".join(chars)


def clauses(t: str) -> list[tuple[int, str]]:
    """``(start, text)`` of the request's clauses (split at . ; ! ? and ', but')."""
    out, start = [], 0
    for m in re.finditer(r"[.;!?]|,\s*but\b|\bbut\b", t):
        out.append((start, t[start:m.start()]))
        start = m.end()
    out.append((start, t[start:]))
    return [(s, c) for s, c in out if c.strip()]


# -- people ---------------------------------------------------------------------------------------

FIRST_PERSON = r"\b(?:i|i'm|im|i'd|i'll|i've|me|my|myself|mine|we|we're|we'll|us|our)\b"


#: What may stand between a negator and a thing it takes away ('no glasses', "don't need
#: the candles", 'without any napkins', "I don't think we'll need the vase"), not a verb of
#: something else done ("I'd rather not stretch out for my coffee", "don't move the lamp").
_UNWANTING = (r"\s*(?:\S+\s+)?(?:(?:(?:need|needs|needed|needing|want|wants|wanted|wanting|use|"
              r"using|put|putting|place|placing|set|setting|lay|laying|bring|bringing|have|"
              r"having|include|including|add|adding|bother|bothering|with|for|any|the|a|an|than|"
              r"my|our|your|some|of|those|these|that|this|think|we|we'll|i|i'll|you|they|"
              r"really|even|going|to|gonna|wanna|will|be|out|both|all|two|three|four|more|"
              r"extra|spare|other|else|again|too|so|many|much|another|one|ones|got|get|leave|"
              r"tonight|today|here|there|on|the table|at all|is|are|do|does|there's|or|and|nor|"
              r"plus)\b|[,&])\s*)*")
#: After 'both of them': a place, so the two are things ('both of them still on the tray').
_THINGS_PLACED = (r"\s+(?:(?:still|both|all|can|should|must|go|goes|stay|stays|sit|sits|stand|"
                  r"put|placed|set|moved|standing|staying|kept|need to|have to) )*(?:on|onto|in|"
                  r"into|inside|next to|beside|behind|together|off|under|within)\b")


@dataclass
class Count:
    adults: int | None = None
    children: int | None = None
    total: int | None = None
    speaker_included: bool | None = None


#: A unit after 'a couple' makes it a measure ('a couple inches between them'), not two people.
_UNIT_AFTER = (r"(?:more |extra )?(?:inch(?:es)?|cm|centimet(?:re|er)s|mm|feet|foot|metres|"
               r"meters|fingers|hands|hand's)\b")


def count_people(t: str) -> Count:
    """Mixed and compound counts: '3 adults and 2 kids', 'me and my four colleagues', 'a family
    of five', 'a couple with their baby', 'for two', 'we are ten'."""
    c = Count()
    kids = [(number(m.group(1)), m) for m in
            re.finditer(r"\b" + _num() + r"\s+(?:little |young |small )?" + _children() + r"\b", t)]
    adults = [(number(m.group(1)), m) for m in
              re.finditer(r"\b" + _num() + r"\s+(?:hungry |other |more |good |close |old )?"
                          + _adults() + r"\b", t)]
    # "two of us are left-handed" counts left-handers, not people; 'stack both of them',
    # 'both of them still on the tray' count things placed
    adults = [(n, m) for n, m in adults
              if not re.match(r"\s*(?:are|is|being)\s+(?:left|right)", t[m.end():])
              and not (re.search(r"\bof them\b", m.group(0)) and (re.search(
                  r"\b(?:stack|pile|put|move|place|set|lay|keep|shove|pop|arrange|take|"
                  r"turn|push|leave|stick)\s+$", t[:m.start()])
                  or re.match(_THINGS_PLACED, t[m.end():])))]
    if kids:
        c.children = sum(n for n, _ in kids if n)
    m = re.search(r"\b(?:family|party|group|table) of " + _num() + r"\b", t) or re.search(
        r"\b" + _num() + r" (?:for|at|to|joining us for|coming for|coming to) (?:dinner|lunch|"
        r"breakfast|brunch|supper|tea|the table|a meal|a meeting|tonight)\b", t)
    if m:
        c.total = number(m.group(1))
    # 'two places please', 'lay three settings': a place laid is a person's
    m = re.search(r"(?<!\bin )(?<!\bat )\b" + _num() + r" (?:place settings|places|settings|"
                  r"covers)\b", t)
    if m and c.total is None:
        c.total = number(m.group(1))
    m = re.search(r"\b(?:we are|we're|there are|there will be|we'll be|we will be)\s+" + _num()
                  + r"\b(?!\s*(?:minutes|hours|days|weeks|months|years))", t)
    if m and c.total is None:
        c.total = number(m.group(1))
        c.speaker_included = True
    m = re.search(r"\b(?:for|seat|seats|serve|serving|host|hosting|feed|feeding|set for|"
                  r"setting for)\s+(?:a |the |my |our )?" + _num() + r"\b(?!\s*(?:(?:more )?(?:"
                  r"seconds|minutes|hours|days|nights|weeks|months|years|mins|hrs)\b|"
                  r"courses|laptops|notepads|books|of (?:them|us) (?:is|are)|" + _children()
                  + r"))", t)
    if m and c.total is None:
        follow = t[m.end():m.end() + 40]
        if not re.match(r"\s+(?:hungry |other |more )?" + _adults(), follow):
            c.total = number(m.group(1))
    if adults:
        c.adults = sum(n for n, m in adults if n and "of us" not in m.group(0)
                       and "of them" not in m.group(0)) or None
        if c.total is None:
            us = [n for n, m in adults if ("of us" in m.group(0) or "of them" in m.group(0))
                  and n != 1]  # 'one of us at each end': one of them, not how many
            if us and not c.adults:
                c.total = us[0]
    # "me and my four colleagues", "me and three friends", "my two kids and me"
    m = re.search(r"\b(?:me|myself|i)\s+and\s+(?:my |our )?" + _num() + r"\s+(?:\w+ )?"
                  r"(\w+)", t) or re.search(r"\b(?:my |our )?" + _num() + r"\s+(\w+)\s+and\s+"
                                              r"(?:me|myself|i)\b", t)
    if m:
        n = number(m.group(1))
        if n:
            is_kid = re.fullmatch(_children(), m.group(2)) is not None
            if is_kid:
                c.children = max(c.children or 0, n)
            c.total = max(c.total or 0, n + 1 + (c.adults or 0 if is_kid else 0))
            c.speaker_included = True
    m = re.search(r"\bwith (?:my|our) " + _num() + r"\s+(?:\w+ )?" + _adults() + r"\b", t)
    if m and number(m.group(1)) and c.total in (None, number(m.group(1))):
        c.total = number(m.group(1)) + 1  # "with my three friends": them and the speaker
        c.speaker_included = True
    if c.total is None and (c.adults is not None or c.children):
        c.total = (c.adults or 0) + (c.children or 0)
    listed = _enumerated(t)
    if c.total is None or (listed and c.adults is None and listed > c.total):
        c.total = listed or c.total  # 'me, my wife and our two kids': the list counts all
    if c.total is None and re.search(r"\b(?:a couple(?! of)(?! " + _UNIT_AFTER + r")|the two "
                                     r"of us|the pair of us)\b", t):
        c.total = 2
    if c.total is None and re.search(r"\b(?:just me|for me|for myself|by myself|alone|solo|"
                                     r"for one|just for myself|table for one)\b", t):
        c.total = 1
    if c.total is not None and c.children is None:
        single_kid = re.search(r"\b(?:a|our|their|my|the|his|her|with) (?:little |young |"
                               r"small |baby )?(?:" + "|".join(_one_child()) + r")\b", t) or (
            any((_age(w) or 99) <= CHILD_AGE for w in re.findall(r"\w+-year-old", t)))
        plural_kid = re.search(r"\b(?:our|their|my|the|with) (?:little |young )?(?:kids|"
                               r"children|babies|little ones|sons|daughters)\b", t)
        if plural_kid:
            c.children = 2
        elif single_kid:
            c.children = 1
        if re.search(r"\bcouple (?:with|and) (?:their|a|an|her|his)\b", t) and c.children:
            c.total = max(c.total, 2 + c.children)
    return c


_ITEM = (r"(?:me|myself|us|(?:my|our|the|a|an|his|her|their)\s+(?:(?!and\b)[\w\-]+\s+)?"
         r"(?!and\b)[\w\-]+)")


def _enumerated(t: str) -> int | None:
    """'my parents, my sister and me', 'me and my wife': a list of people named by kin words
    (at least two items, at least two people)."""
    sep = r"(?:,\s*|,?\s+and\s+|\s+(?=(?:my|our)\s))"  # 'me my wife and our kids' (spoken)
    m = re.search(r"(?:\b(?:for|with|its|it's|it is|we are|we're|just)\s+|^\s*)(" + _ITEM
                  + r"(?:" + sep + _ITEM + r")+)", t)
    if not m:
        return None
    n = 0
    for item in re.split(sep, m.group(1)):
        words = item.split()
        if re.search(r"\b(?:couple|pair) of\b", item):
            continue  # 'a couple of books' is a quantity, not a couple
        k = next((number(w) for w in words if number(w)), None)
        if words and words[0] in ("me", "myself"):
            n += 1
            continue
        for w in words:
            head = _singular(w)
            if _age(w) is not None:  # 'my six-year-old': one person, of that age
                n += 1
                break
            if w in _two_people():
                n += 2 * (k or 1)
            elif w in _one_person() or head in _one_person() or head in _one_child():
                n += k or (2 if w != head and w not in _one_person() else 1)
            else:
                continue
            break
    return n if n >= 2 else None


#: The oldest age a request's 'N-year-old' is a child at (a child's place and dishes).
CHILD_AGE = 12


def _age(word: str) -> int | None:
    """The age in 'six-year-old' (normalise writes ages so), or None."""
    m = re.fullmatch(r"(\w+)-year-olds?", word)
    return number(m.group(1)) if m else None


def people_named(instruction: str, scene: Scene, catalog=None) -> list[str]:
    """Names of people in a request, lower-cased: capitalised words that are not a known
    word (of the vocabulary, an object, the catalog), not 'I', and either inside a sentence
    or starting one as its subject ("Ana's the only lefty", "Sam is left-handed")."""
    v = active()
    known = set(v.fillers) | set(v.spatial) | {w for ws in v.people.values() for w in ws}
    known |= {w for ws in v.room.values() for w in ws} | set(v.negators)
    for o in scene.objects:
        known |= set(o.name.replace("_", " ").split())
        known |= set(o.category.replace("_", " ").split())
    if catalog is not None:
        for e in catalog.entries:
            known |= {w for term in (e.category, *e.aliases)
                      for w in term.replace("_", " ").split()}
    out = []
    for m in re.finditer(r"(?<![\w'])([A-Z][a-z]{1,14})(?:'s)?\b", instruction):
        word = m.group(1).lower()
        before = instruction[:m.start()].rstrip()
        starts = not before or before[-1] in ".!?;\n"
        if word in known or word in out or (starts and not re.match(
                r"(?:'s|\s+(?:is|was|sits|will|and|has|eats|writes|uses|needs|wants)\b)",
                instruction[m.end(1):])):
            continue
        out.append(word)
    return out


def speaker_present(t: str) -> bool:
    return re.search(FIRST_PERSON, t) is not None


# -- handedness -------------------------------------------------------------------------------

@dataclass
class Handedness:
    speaker: bool | None = None  # True: the speaker is left-handed; False: said not to be
    others: int = 0  # other people said to be left-handed
    child: bool = False
    all: bool = False
    count: int | None = None  # "two of us are left-handed"
    denied: bool = False  # "nobody is left-handed", "everyone is right-handed"
    #: the speaker's hand for one activity ("I write with my left hand but eat with my
    #: right"): activity ('eat', 'write', 'mouse', 'groom') -> 'left' / 'right'
    by_activity: dict = field(default_factory=dict)


RIGHT_WORDS = (r"(?:right-handed|right-hander|righty|rightie|(?:uses?|eats?|writes?|eating|"
               r"writing|with|do) (?:with )?(?:my|his|her|their|the) right(?: hand)?|"
               r"dominant hand is (?:the )?right|right hand)")


def _activity_hands(parts: list[tuple[int, str]]) -> dict:
    """The speaker's hand per activity, where a clause ties the two together."""
    out: dict = {}
    for _start, clause in parts:
        for words, hand in ((LEFT_WORDS, "left"), (RIGHT_WORDS, "right")):
            for m in re.finditer(words, clause):
                if re.search(r"\b(?:not|n't|never)\b[^,]*$", clause[:m.start()]):
                    continue
                if _subject(clause[:m.start()], clause[m.end():]) not in ("speaker", None):
                    continue
                near = clause[max(0, m.start() - 40):m.end() + 40]
                for activity, pattern in active().activity_patterns.items():
                    if re.search(r"\b(?:" + pattern + r")\b", near):
                        out.setdefault(activity, hand)
    return out


_OTHER = r"\b(?:my|our|the|his|her) (\w+)|\b(he|she|he's|she's|him|her|they|they're)\b"


def read_handedness(t: str, spans: list[tuple[int, int]]) -> Handedness:
    h = Handedness()
    h.by_activity = _activity_hands(clauses(t))
    if len(set(h.by_activity.values())) < 2:
        h.by_activity = {}  # one hand for everything: the general reading below holds
    if re.search(r"\b(?:everyone|everybody|all of us|we're all|we are all|both of us are|"
                 r"we're both|we are both) (?:is |are )?right-handed\b", t):
        h.denied = True
    parts = clauses(t)
    for i, (_start, clause) in enumerate(parts[:-1]):
        # "I'm right-handed but my partner isn't": the other person is left-handed
        if re.search(r"\bright-handed\b", clause) and re.match(
                r"\s*(?:my|our|the|his|her)\s+(?:\w+\s+)?\w+\s+(?:isn't|is not|doesn't|"
                r"does not|ain't)\b", parts[i + 1][1]):
            h.others += 1
    for i, (start, clause) in enumerate(parts):
        for m in re.finditer(LEFT_WORDS, clause):
            at = start + m.start()
            negated = any(a <= at < b for a, b in spans) or re.search(
                r"\b(?:not|n't|never|no)\b[^,]*$", clause[:m.start()]) is not None
            before, after = clause[:m.start()], clause[m.end():]
            who = _subject(before, after)
            if negated:
                if who == "speaker":
                    h.speaker = False
                elif who in ("all", "nobody", None):
                    h.denied = True
                # "I'm not a lefty, but my husband is": the next clause names who is
                if i + 1 < len(parts):
                    nxt = parts[i + 1][1]
                    if re.match(r"\s*(?:my|our|the|his|her|he|she)\b[^,]*\b(?:is|does)\b",
                                nxt) and _subject(nxt, "") not in ("speaker", None):
                        h.others += 1
                        if _subject(nxt, "") == "child":
                            h.child = True
                continue
            count = re.search(_num() + r"\s+of\s+(?:us|them)\s+(?:are|is)\s*(?:a\s+)?$",
                              before) or re.search(r"\b" + _num() + r"\s+(?:left-handed|lefties)",
                                                   clause)
            if who == "all":
                h.all = True
            elif count and number(count.group(1)):
                h.count = number(count.group(1))
            elif who == "speaker" or (who is None and re.fullmatch(
                    r"\s*(?:i'm |a |an )?(?:" + LEFT_WORDS + r")\s*(?:here|too|btw)?\s*,?\s*",
                    clause)):  # 'Lefty.' said alone is the speaker's
                h.speaker = True
            elif who == "child":
                h.child = True
                h.others += 1
            else:
                h.others += 1
    _injuries(h, parts)  # an arm in a cast overrides the usual hand ('normally a leftie')
    return h


#: An arm or hand that cannot be used: 'my right arm is in a cast', 'he broke his right
#: wrist', 'a bad right shoulder'. The person works with the other hand.
INJURY_WORDS = (r"cast|casts|brace|splint|sling|broke|broken|break|fractured?|sprained?|"
                r"injured|injury|hurt|hurts|bad|sore|painful|stroke|surgery|operation|"
                r"bandaged|can't use|cannot use|can not use")
INJURY = r"\b(?:" + INJURY_WORDS + r")\b"
_LIMB = r"\b(?P<side>left|right) (?:arm|hand|wrist|shoulder|elbow|thumb|fingers?)\b"


def _injuries(h: Handedness, parts: list[tuple[int, str]]) -> None:
    """The hand left to a person whose other arm is hurt, as a handedness statement."""
    for _start, clause in parts:
        limb = re.search(_LIMB, clause)
        if not limb or not re.search(INJURY, clause):
            continue
        who = _subject(clause[:limb.start()], clause[limb.end():])
        working_left = limb.group("side") == "right"
        if who in ("speaker", None) and re.search(FIRST_PERSON, clause):
            h.speaker = working_left
        elif working_left:
            h.others += 1
            h.child = h.child or who == "child"


def said_hands(hand: Handedness | None) -> bool:
    """Did the request say anything of anyone's hand?"""
    return hand is not None and bool(hand.speaker is not None or hand.others or hand.all
                                     or hand.count or hand.denied or hand.by_activity)


def _subject(before: str, after: str) -> str | None:
    """Who a handedness phrase is about: 'speaker', 'child', 'other', 'all', or None."""
    tail = before[-60:]
    if re.search(r"\b(?:both|all|everyone|everybody|we're both|we are both|all of us|"
                 r"we're all|every (?:single )?one of us|each (?:one )?of us|each and every one)"
                 r"\b", tail):
        return "all"
    if re.search(r"\b(?:nobody|no one|no-one|none of us|neither of us)\b", tail):
        return "nobody"
    last_other = None
    for m in re.finditer(r"\b(?:my|our|the|his|her|a) (?:little |young |other )?(\w+)|\b(he|she|"
                         r"he's|she's|they|they're|his|her|him)\b|" + FIRST_PERSON, tail):
        last_other = m
    if last_other is not None:
        word = last_other.group(1) or last_other.group(2) or last_other.group(0).strip()
        word = word.strip()
        if word in _one_child() or re.fullmatch(_children(), word or ""):
            return "child"
        if re.fullmatch(FIRST_PERSON.replace(r"\b", ""), word) or word in ("hand", "left"):
            return "speaker"
        if word in ("of", "us"):
            return None
        if word in _one_person() or word in ("he", "she", "he's", "she's", "him", "his", "her",
                                          "they", "they're", "guest", "diner", "person", "one",
                                          "other"):
            return "other"
    if re.search(r"^\s*(?:here|myself)\b", after) or re.search(r"^\s*,?\s*(?:i|i'm|i'd)\b",
                                                                after):
        return "speaker"
    if re.search(r"\b(?:being|as a|as an)\s*$", tail):
        return "speaker" if re.search(r"^\s*,?\s*(?:i|i'm|i'd|my)\b", after) else None
    if not tail.strip() and re.search(r"^\s*(?:here|,)", after):
        return "speaker"
    return None


# -- seating --------------------------------------------------------------------------------

#: Where people sit, by the seating each phrase asks for (``read_seating`` tries them in
#: this order; the accounting consumes their words).
SEATING_PHRASES: dict[str, str] = {
    "side": r"\b(?:to|on|at) my (?:right|left)\b",
    "adjacent": r"\bright (?:next to|beside) (?:me|us|him|her|them|my|our|the (?:baby|kid|child|"
                r"toddler|little one))\b|\bnext to me\b|\bbeside me\b|"
                r"\b(?:help|helping|feed|feeding|tend|tending|look after|looking after|"
                r"keep an eye on|assist|assisting)\s+(?:him|her|them|the (?:baby|kid|"
                r"child|toddler|little one)|my (?:baby|kid|child|son|daughter|"
                r"toddler)|our (?:baby|kid|child|son|daughter|toddler))\b",
    "ends": r"\b(?:at|on) (?:each|either|both|opposite|the two) ends?\b|\bone at each end\b|"
            r"\bat the ends\b",
    "head": r"\bhead of the table\b|\bat the head\b",
    "by_kind": r"\b(?:the )?(?:kids|children|twins|little ones|toddlers|babies|boys|girls)"
               r"(?: together)? (?:on|at|along) (?:one|the same|their own|a) side\b",
    "split": r"\b\w+ (?:of us |of them |people )?(?:on|at|along) (?:one|each|this|the one|one "
             r"long) side,? (?:and|with) \w+ (?:on|at|along) the other(?: side| one)?\b",
    # across, but not straight opposite: 'staggered', 'diagonally across', 'don't set us
    # straight opposite each other'
    "staggered": r"\bstagger(?:ed)?\b|\bdiagonal(?:ly)?(?: (?:across|opposite)(?: from)?)?\b|"
                 r"\boff-?set from each other\b|\b(?:don't|do not|not|never|rather than|"
                 r"instead of)\s+(?:\w+\s+){0,3}?(?:straight |directly |right |exactly |"
                 r"dead )?(?:opposite|across from|facing) (?:each other|one another)\b",
    "side_by_side": r"\bside by side\b|\bnext to each other\b|\bbeside each other\b|"
                    r"\bsame side\b(?! (?:of|as)\b)|\bshoulder to shoulder\b|"
                    r"\bon one side\b(?! of\b)|"
                    r"\bbeside one another\b",
    "across": r"\b(?:(?:straight|directly|right) )?acc?ross from\b|\bfacing each other\b|"
              r"\bface to face\b|\bopposite\b|"
              r"\bface each other\b|\bon (?:each|either|both) sides?\b|"
              r"(?<!way )\bacross the table\b",
}


def read_seating(t: str, wishes: Iterable[str] = ()) -> tuple[Seating | None, str | None,
                                                                bool]:
    """(seating, the second person's side seen by the speaker, adjacent). 'On my right'
    inside a wish's words (``wishes``: 'the magazines at the front on my right') places a
    thing, not a person."""
    side = None
    for m in re.finditer(SEATING_PHRASES["side"], t):
        said = re.search(r"[^.,;!?]*$", t[:m.start()]).group(0)
        if any(w.endswith(m.group(0).strip()) and w.split()[0] in said for w in wishes):
            continue  # the place a wish gives a thing named before it in the clause
        if not re.search(active().room_pattern, said):  # 'the window is on my left': the room
            side = m.group(0).split()[-1]
            break
    adjacent = re.search(SEATING_PHRASES["adjacent"], t) is not None
    for w in wishes:  # 'watch and lipstick on it, next to each other': things, not people
        if re.search(SEATING_PHRASES["side_by_side"], w) and not re.search(
                r"\b(?:plates?|bowls?|settings?|places?|seats?|chairs?|us|we|our)\b", w):
            t = t.replace(w, " ")
    for seating in ("by_kind", "split", "ends", "head", "side_by_side", "staggered", "across"):
        if re.search(SEATING_PHRASES[seating], t) or (seating == "side_by_side" and side):
            return seating, side, adjacent  # type: ignore[return-value]
    return None, side, adjacent


# -- objects named in text ----------------------------------------------------------------------

def _singular(word: str) -> str:
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "sses", "xes")):
        return word[:-2]
    if word.endswith("s") and not word.endswith("ss") and len(word) > 3:
        return word[:-1]
    return word


#: Filler kinds whose words never tell one object from another ('the', 'please', 'my').
_PLAIN_FILLERS = {"courtesy", "hesitation", "function", "pronouns", "setting_up", "time"}
_VESSELS = {"plate", "bowl", "cup", "pot", "dish", "basket", "box", "jar", "bottle", "mug",
            "glass", "board", "tin", "pan"}
_SIZE_WORDS = {"mini", "small", "medium", "large", "big", "jumbo", "little", "tall", "short",
               "tiny", "huge", "round", "square", "long", "wide", "narrow", "xl", "xs"}


#: A size said, and the size words an object's name may carry for it.
_SIZE_SAID = {"big": {"big", "large"}, "large": {"large", "big"}, "little": {"small", "little",
              "mini"}, "small": {"small", "little"}, "tiny": {"mini", "tiny", "small"},
              "mini": {"mini", "tiny"}}


#: Size superlatives before a name: True for the biggest of them, False for the smallest.
_SUPERLATIVE = {"biggest": True, "largest": True, "tallest": True, "widest": True,
                "smallest": False, "tiniest": False, "littlest": False, "shortest": False,
                "narrowest": False}


def _role_words(role: str) -> list[str]:
    """A catalog role said as a collective noun ('skincare'; 'shared dish' for shared_dish);
    roles that name no kind of thing ('other', 'main_dish') say nothing."""
    phrase = role.replace("_", " ")
    return [] if role in ("other",) or phrase.startswith(("main", "child")) else [phrase]


#: Form words that say how many or what kind, not a container ('the magazine pile').
_NOT_CONTAINERS = {"ones", "one", "things", "thing", "pieces", "piece", "items", "item", "lot",
                   "stuff", "bits", "gear", "kit", "tools", "supplies", "products", "essentials",
                   "collection", "can", *grammar.GROUP_NOUNS}
#: Words ending like a tool noun that are not one ('the hair over there').
_NOT_TOOLS = {"over", "under", "after", "either", "other", "rather", "together", "further",
              "farther", "closer", "nearer", "later", "corner", "border"}


def _furniture() -> set[str]:
    """Words for the furniture itself: a loose match of 'the desk' is the table the user sits
    at, not the desk lamp ('on the chair arms, not the desk')."""
    return {"table", "desk", "tables", "desks", *active().filler.get("furniture", ())}


class ObjectIndex:
    """Finds the scene objects a phrase names: by name, category or a category alias,
    singular or plural ('the plates', 'my glasses', 'the remote'); a multi-word category is
    also named by its head noun ('the pot' for a tea pot) where no alias claims that word.
    ``loose=True`` also matches any single word of a category ('no coffee' for the coffee
    cups), for negations."""

    def __init__(self, scene: Scene, catalog=None, loose: bool = False):
        self.scene = scene
        self.terms: dict[str, set[str]] = {}
        heads: dict[str, set[str]] = {}
        contents: set[str] = set()  # what a vessel holds, naming it ('the wine', 'the cake')
        for o in scene.objects:
            words = {o.name, o.category}
            entry = catalog.find(o.name) if catalog is not None else None
            if entry is not None:
                words |= {entry.category, *entry.aliases}
            for w in words:
                phrase = w.replace("_", " ").strip()
                self.terms.setdefault(phrase, set()).add(o.name)
                parts = [p for p in phrase.split() if not p.isdigit()]
                if len(parts) > 1:
                    # the head noun: the last word ('tea pot'), or the first where the rest
                    # are size words ('perfume small')
                    named = [p for p in parts if p not in _furniture()] if loose else (
                        parts[:1] if set(parts[1:]) <= _SIZE_WORDS else parts[-1:])
                    if not loose and parts[-1] in _VESSELS:  # 'the cake': the cake plate
                        named = [*named, parts[0]]
                        contents.add(parts[0])
                    for part in named:
                        heads.setdefault(part, set()).add(o.name)
            if entry is not None and catalog is not None and not loose:
                # the role as a collective word ('the skincare', 'the makeup')
                for w in _role_words(entry.role):
                    heads.setdefault(w, set()).add(o.name)
                    contents.add(w)
        for word, names in heads.items():
            self.terms.setdefault(word, names)
        self.modifiers: set[str] = set()
        if not loose:
            for word, names in self._modifiers(scene, catalog).items():
                if word not in self.terms:
                    self.terms[word] = names
                    self.modifiers.add(word)
        self.heads = heads
        self.contents = contents
        alternatives = {re.escape(p) for p in self.terms}
        alternatives |= {a + "s" for a in list(alternatives)} | {a + "es" for a in alternatives}
        alternatives |= {re.escape(p[:-1]) + "ies" for p in self.terms if p.endswith("y")}
        alternatives |= {re.escape(re.sub(r"fe?$", "", p)) + "ves" for p in self.terms
                         if re.search(r"[^f]fe?$", p)}  # 'knives', 'shelves'
        self.pattern = re.compile(r"\b(" + "|".join(sorted(alternatives, key=len, reverse=True))
                                  + r")\b") if self.terms else None

    def _names_another(self, phrase: str, after: str) -> bool:
        """Does a word that tells a thing by what it holds or is for ('wine' for the wine
        glass, 'hair' for the hair things), said before a container or a tool noun the scene
        lacks ('the wine bottle', 'my hair straightener'), name another thing?"""
        if phrase not in self.modifiers and phrase not in self.contents:
            return False
        forms = active().forms
        containers = {*forms, *(f[:-1] for f in forms if f.endswith("s"))} - _NOT_CONTAINERS
        tool = re.fullmatch(r"[a-z]{3,}(?:er|or)s?", after) is not None and after not in \
            self.terms and after not in _NOT_TOOLS
        return after in containers or tool

    @staticmethod
    def _modifiers(scene: Scene, catalog) -> dict[str, set[str]]:
        """The word that tells one object from others of its kind ('the *maths* one' for
        maths_binder, 'the *tv* one' for tv_remote, 'the *mildest*' for mild_sauce), where
        only that object has it, with its -er and -est forms."""
        v = active()
        plain = {w for kind, words in v.filler.items() if kind in _PLAIN_FILLERS for w in words}
        # a word for the furniture itself never tells one object from another ('the left
        # end of my vanity' is the dressing table, not the vanity mirror)
        stop = plain | set(v.spatial) | _VESSELS | set(v.filler.get("furniture", ())) | {
            "of", "and", "with", "table", "desk", "tables", "desks", "dining", "study"}
        seen: dict[str, set[str]] = {}
        for o in scene.objects:
            entry = catalog.find(o.name) if catalog is not None else None
            for w in {o.name, o.category, *(entry.aliases if entry else ())}:
                parts = [p for p in w.replace("_", " ").split() if not p.isdigit()]
                for word in parts[:-1]:
                    if len(word) >= 2 and word not in stop:
                        seen.setdefault(word, set()).add(o.name)
        out: dict[str, set[str]] = {}
        for word, names in seen.items():
            if len(names) != 1:
                continue
            forms = {word, word + "er", word + "est"}
            if re.search(r"[^aeiou][aeiou][^aeiouwy]$", word):
                forms |= {word + word[-1] + "er", word + word[-1] + "est"}  # hot: hottest
            if word.endswith("y"):
                forms |= {word[:-1] + "ier", word[:-1] + "iest"}
            for form in forms:
                out.setdefault(form, set(names))
        return out

    def find(self, text: str) -> list[tuple[int, int, list[str]]]:
        """``(start, end, objects)`` of each object mention in ``text``."""
        if self.pattern is None:
            return []
        out = []
        for m in self.pattern.finditer(text):
            phrase = m.group(1)
            if re.match(r"\s+(?:table|desk)\b", text[m.end():]):
                continue  # 'the coffee table' is the furniture
            follow = re.match(r"\s+([a-z]+)", text[m.end():])
            if phrase in self.modifiers and follow and (
                    follow.group(1) in self.terms or _singular(follow.group(1)) in self.terms):
                continue  # 'a medium bowl': the word describes the next noun
            if follow and self._names_another(phrase, follow.group(1)):
                continue  # 'the wine bottle', 'my hair straightener'
            names = (self.terms.get(phrase) or self.terms.get(_singular(phrase))
                     or self.terms.get(phrase[:-2]) or self.terms.get(phrase[:-3] + "fe")
                     or self.terms.get(phrase[:-3] + "f"))
            if names and phrase in self.terms and _singular(phrase) in self.terms:
                # 'screens': what is named so only in the plural, and every 'screen'
                names = set(names) | self.terms[_singular(phrase)]
            one = _singular(phrase) if phrase not in self.terms else phrase
            end = m.end()
            every = re.search(r"\b(?:every|each|all (?:the |my |of the )?)\s*$", text[:m.start()])
            if every and names and phrase in self.terms and _singular(phrase) == phrase:
                phrase = phrase + "s"  # 'every perfume (bottle)': all of them, as the plural
                if follow and follow.group(1) in (*active().forms, *(
                        f[:-1] for f in active().forms if f.endswith("s"))):
                    end = m.end() + follow.end()  # the form noun, singular, after 'every'
            if follow and (follow.group(1) in active().forms or follow.group(1) in
                           grammar.GROUP_NOUNS) and names:
                # 'the perfume bottles', 'the magazine stack', 'the perfume line': the form
                # noun or group word makes the word before it plural
                end, phrase = m.end() + follow.end(), phrase + "s"
            elif follow and names and end == m.end() and follow.group(1) in {
                    f[:-2] if f.endswith("xes") else f[:-1] for f in active().forms
                    if f.endswith("s") and f not in ("things", "ones", "bits", "items", "cans")}:
                end = m.end() + follow.end()  # 'the big perfume bottle': one, the form noun
                # part of its name
            if one != phrase and names:  # a plural names every thing of that head noun
                names = set(names) | self.heads.get(one, set())
                if len(names) == 1 and " " in one:  # '3 hot sauces': the sauces, not one
                    names |= self.heads.get(one.split()[-1], set())
            start = m.start()
            size = re.search(r"\b([a-z]+)\s+$", text[:start]) if names else None
            most = re.search(r"\b(most|least)\s+(small|little|tiny|big|large|tall|short|wide|"
                             r"narrow)\s+$", text[:start]) if names else None
            size_word, size_start = (size.group(1), size.start(1)) if size else (None, start)
            if most:  # 'the most small bottle': the smallest ('least big': the smallest too)
                small = most.group(2) in ("small", "little", "tiny", "short", "narrow")
                size_word = "smallest" if small == (most.group(1) == "most") else "biggest"
                size_start = most.start(1)
            if size_word:  # 'the small perfume': of the things of that noun, the one that size
                said = _SIZE_SAID.get(size_word, {size_word})
                kin = set(names) | self.heads.get(one, set())
                among = re.match(r"\s+(?:from|of|among|out of)\s+(?:(?:my|the|our|your|all|"
                                 r"all the|all my)\s+)?([a-z]+)\b", text[end:])
                group = self.terms.get(among.group(1), set()) if among else set()
                if group & kin:  # 'the smallest bottle from my skincare': of the skincare
                    kin = group & kin
                    names = sorted(set(names) & group) or sorted(kin)
                    end += among.end()
                sized = [n for n in kin if said & set(re.split(r"[_\W]+", n))]
                if size_word in _SIZE_WORDS and len(sized) == 1:
                    names, start = sized, size_start
                elif size_word in _SUPERLATIVE and len(kin) > 1:
                    # 'the biggest bottle': of the things that word names, the biggest
                    areas = {o.name: float(o.size[0] * o.size[1]) for o in self.scene.objects}
                    pick = max if _SUPERLATIVE[size_word] else min
                    names, start = [pick(sorted(kin), key=lambda n: areas.get(n, 0.0))
                                    ], size_start
            if names and not (out and start < out[-1][1]):  # 'bottles' of 'perfume bottles'
                out.append((start, end, sorted(names, key=natural_key)))
        return out


#: Words of place a typo is corrected to ('on the rigth', 'in teh midle').
_PLACE_WORDS = ("left", "right", "middle", "front", "back", "centre", "center", "corner",
                "behind", "between", "beside", "next", "edge", "end")


#: Short words whose letters a quick typist swaps ('teh', 'adn'): set right anywhere.
_SHORT_WORDS = ("the", "and", "next", "with", "from", "this", "that", "your")


def _spatial_typos(t: str, index: ObjectIndex) -> str:
    """``t`` with a word one typo away from a word of place corrected, where the word is
    no word the vocabulary or the objects know ('rigth', 'lfet', 'midle', 'conrer'): after a
    determiner any one slip, elsewhere two neighbouring letters swapped ('put it rigth next
    to teh keyboard'). The text keeps its length, so every span still points at its words."""
    from setitup.planning.instruction import _one_edit

    v = active()
    known = set(v.fillers) | set(v.spatial) | set(index.terms) | {
        w for ws in v.people.values() for w in ws} | set(v.negators) | set(v.real_words)

    def fix(m: re.Match) -> str:
        word = m.group(1)
        if word in known or len(word) < 4 or re.fullmatch(LEFT_WORDS + "|" + RIGHT_WORDS
                                                          + r"|lefty|righty|rightie|lefties",
                                                          word):
            return m.group(0)
        fixed = next((p for p in _PLACE_WORDS if _one_edit(p, word)), word)
        return m.group(0)[:len(m.group(0)) - len(word)] + fixed

    # only after a determiner, where a word of place stands ('on the rigth'; not 'tend to')
    t = re.sub(r"\b(?:the|my|your|our|this|that) ([a-z]+)", fix, t)

    def swapped(m: re.Match) -> str:  # two neighbouring letters swapped, anywhere
        word = m.group(0)
        if word in known or len(word) < 3:
            return word
        turns = {word[:i] + word[i + 1] + word[i] + word[i + 2:] for i in range(len(word) - 1)}
        return next((w for w in (*_PLACE_WORDS, *_SHORT_WORDS) if w in turns), word)

    t = re.sub(r"\b[a-z]+\b", swapped, t)
    names = [w for w in index.terms if " " not in w and len(w) >= 5]

    def dropped(m: re.Match) -> str:  # a letter left out of an object's name ('monitr')
        word = m.group(0)
        if word in known or len(word) < 4:
            return word
        close = [w for w in names if len(w) == len(word) + 1 and any(
            w[:i] + w[i + 1:] == word for i in range(1, len(w)))]
        return close[0] if len(close) == 1 else word

    t = re.sub(r"\b[a-z]+\b", dropped, t)
    return _changed_letters(t, index, known)


def _one_letter(a: str, b: str) -> bool:
    """Same length, the first letter alike, one other letter changed ('knite', 'nezt')."""
    return len(a) == len(b) and a[0] == b[0] and sum(x != y for x, y in zip(a, b,
                                                                             strict=True)) == 1


def _changed_letters(t: str, index: ObjectIndex, known: set[str]) -> str:
    """A word no vocabulary or object knows with one letter changed from a thing's name
    after a determiner ('the knite', 'the magazimes'; five letters or more), or from a word
    of place before 'to' or 'of' ('nezt to the palette'; four or more). The first letter
    is taken as typed right, as typists seldom miss it; the length is kept."""
    names = sorted({w for term in index.terms for w in (term, term + "s")
                    if " " not in term and len(term) >= 5})

    def thing(m: re.Match) -> str:
        word = m.group(2)
        if word in known or word in index.terms or len(word) < 5:
            return m.group(0)
        fixed = next((n for n in names if _one_letter(n, word)), word)
        return m.group(1) + fixed

    t = re.sub(r"\b((?:the|my|your|our|this|that|a|an) )([a-z]+)\b", thing, t)

    def place(m: re.Match) -> str:
        word = m.group(1)
        if word in known or word in index.terms or len(word) < 4:
            return m.group(0)
        fixed = next((p for p in _PLACE_WORDS if _one_letter(p, word)), word)
        return fixed + m.group(2)

    return re.sub(r"\b([a-z]+)( (?:to|of)\b)", place, t)


# -- the whole request ------------------------------------------------------------------------

def understand(instruction: str, scene: Scene, catalog=None, max_people: int = 12
               ) -> Understanding:
    """Read ``instruction`` about ``scene``; families add their topics, roles and the
    wishes' relations (``context.finish``, which also accounts for every clause)."""
    said = flatten(instruction)
    t = grammar.plan_view(normalise(said))
    index = ObjectIndex(scene, catalog)
    t = _spatial_typos(t, index)
    spans = negated_spans(t)
    u = Understanding()
    if said != instruction:
        u.notes.append(f"read the structured request as: {said!r}")
    everything = [o.name for o in scene.objects]
    groups = grammar.object_groups(t, index, everything)
    parts = grammar.split_clauses(t, groups)
    sizes = {o.name: float(o.size[0]) for o in scene.objects}
    wishes = grammar.read_wishes(t, parts, groups, spans, sizes, everything)
    areas = {o.name: float(o.size[0] * o.size[1]) for o in scene.objects}
    wishes = [grammar.under(w, areas) for w in wishes]  # 'A under B': B on A where it fits
    for w in wishes:  # 'keys and remote in one pile': the biggest at the bottom, as such a
        if w.kind == "stack" and not w.targets and re.search(  # pile stands
                r"\b(?:one|a single|the one|the same|a) (?:pile|stack|heap)\b", w.text):
            w.objects = sorted(w.objects, key=lambda n: -areas.get(n, 0.0))
    wishes = grammar.away_into(wishes, parts)  # 'tuck it away in the corner': the corner
    gaps = measures.read_room_between(t, parts, groups, {
        o.name: (float(o.size[0]), float(o.size[1])) for o in scene.objects})
    for clause in parts:  # quantities: 'no more than 30cm from it'
        wishes += [w for w in measures.read_measures(t, clause, groups, [
            w for w in wishes if w.span[1] <= clause.end and w.kind != "distance"], everything)
            if not any(r.span[0] <= w.span[0] < r.span[1] for r in gaps)]
    wishes += gaps
    grammar.excepted(t, [w for w in wishes if w.kind == "distance"], groups, everything)
    measures.sides_said_elsewhere(wishes)
    moved = [w for w in wishes if w.kind == "shift" and w.detail.get("metres")]
    wishes = [w for w in wishes if not (w.kind == "shift" and not w.detail.get("metres") and any(
        m.objects == w.objects and m.detail.get("dir") == w.detail.get("dir") for m in moved))]
    # ('move the lamp left by 10 cm': one move, by the measure said)
    # '30 cm back from the middle of my plate': a measure from that middle, not the table's
    # middle kept clear
    offsets = [w for w in wishes if w.kind == "offset"]
    wishes = [w for w in wishes if not (w.kind == "clear_centre" and w.detail.get(
        "whole_table") and any(o.span[0] <= w.span[0] < o.span[1] for o in offsets))]
    measured = {frozenset((*w.objects, *w.targets)): w for w in wishes
                if w.kind == "distance" and w.detail.get("said") != "more room"}
    for w in wishes:  # 'too close ... give it a hand of space': the measure said is how much
        said = measured.get(frozenset((*w.objects, *w.targets)))  # more room
        if w.kind == "distance" and w.detail.get("said") == "more room" and said is not None:
            w.detail = {k: v for k, v in said.detail.items()}
    wishes += evens.read_evens(t, groups, wishes)  # 'its far side level with the plate's'
    grammar.moved_to_where(t, wishes)  # 'pull it forward so it's within a foot of the front'
    wishes += grammar.kept_piles(groups, wishes)  # 'keep the pile within 2 feet of me'
    patches = measures.read_patch(t, everything, groups)
    wishes += measures.read_touching(t, groups, wishes)
    wishes += measures.read_room_round(t, groups, everything, wishes)
    wishes = [w for w in wishes if not any(p.span[0] <= w.span[0] < p.span[1]
                                            for p in patches)] + patches
    for w in wishes:  # 'shift the vase back by about 20 cm ... leave everything else where
        if w.kind == "stay" and w.detail.pop("rest", None):  # it is', 'keep the creams out
            gone = {o for v in wishes if v.kind != "stay" and not v.negated  # of a strip ...
                    for o in v.objects}  # the other things can stay': all but what moves
            w.objects = [o for o in w.objects if o not in gone] or w.objects
    seated = [m.span() for m in re.finditer(SPEAKER_SEAT, t)]
    wishes = [w for w in wishes if not any(a <= w.span[0] and w.span[1] <= b + 1
                                           for a, b in seated)]  # where the speaker sits
    wishes.sort(key=lambda w: w.span[0])
    wishes, replaced = corrections.replace_wishes(t, wishes)
    u._replaced = [old for old, _new in replaced]
    u.notes += [f"{new.text!r} replaces {old.text!r} (a correction)" for old, new in replaced]
    for a, b in spans:
        phrase = t[a:b].strip()
        if phrase and phrase not in u.negated:
            u.negated.append(phrase)
    # An object under a negator is not wanted, unless the negator is about where it goes
    # ("not on the tray" places it, "no glasses" takes them away).
    placed = {n for w in wishes if w.negated or w.kind in ("not_on", "away", "apart")
              for n in (*w.objects, *w.targets)}
    later = [(w.span[0], n) for w in wishes if not w.negated for n in w.objects]
    unwanted: list[str] = []
    loose = ObjectIndex(scene, catalog, loose=True)
    for a, b in spans:
        segment = t[a:b]
        if re.search(LEFT_WORDS + r"|right-handed", segment):
            continue
        if any(a <= w.span[0] < b or w.span[0] <= a < w.span[1] for w in wishes):
            continue
        found = loose.find(segment)
        if any(grammar._target_of(t, a + s) for s, _e, _n in found):
            continue  # 'instead of one on each side of the vase': where, not whether
        found = [f for f in found if re.fullmatch(_UNWANTING, re.sub(  # ('no forks or
            r"\x00+", " ", "".join("\x00" if any(s <= i < e for s, e, _n in found) else ch
                                   for i, ch in enumerate(segment[:f[0]]))))]  # knives')
        for _s, _e, names in found:  # (not what a later wish places: 'don't bother
            # putting a napkin at each place, just stack both of them at the end')
            unwanted += [n for n in names if n not in unwanted and n not in placed
                         and not any(at >= b and n == o for at, o in later)]
    u.unwanted = sorted(unwanted, key=natural_key)
    wishes = [w for w in wishes if not set(w.objects) <= set(u.unwanted) or w.kind == "aside"]
    hands = [m.span() for m in re.finditer(LEFT_WORDS + "|" + RIGHT_WORDS, t)]
    u.positive = _blank(t, [*spans, *(w.span for w in wishes), *hands])
    u.placements = [Placement(text=w.text, objects=list(w.objects)) for w in wishes]
    u._wishes, u._clauses, u._groups, u._text = wishes, parts, groups, t
    u._read_wishes = list(wishes)
    u._loose = loose
    # people
    count, by = corrections.latest(t, count_people, lambda c: c.total is not None)
    if by:
        u.notes.append(f"{by!r} stands for how many people (a correction)")
    hand, by = corrections.latest(t, lambda x: read_handedness(x, negated_spans(x)), said_hands)
    if by:
        u.notes.append(f"{by!r} stands for who is left-handed (a correction)")
    wish_words = [w.text for w in wishes]
    (seating, side, adjacent), by = corrections.latest(
        t, lambda x: read_seating(x, wish_words),
        lambda got: got[0] is not None or got[1] is not None)
    if by:
        u.notes.append(f"{by!r} stands for how people sit (a correction)")
    u.room, u.blocked, u._room_spans = room.read_room(t, index.terms)
    u.seating, u.neighbour_side, u.adjacent = seating, side, adjacent
    if seating == "split":
        m = re.search(SEATING_PHRASES["split"], t)
        halves = re.split(r"\b(?:and|with)\b", m.group(0)) if m else []
        u.split = [n for n in (number(h.split()[0]) for h in halves[:2] if h.split()) if n]
        if not u.split or len(u.split) != 2:
            u.seating, u.split = None, None
        elif count.total is None:
            count.total = sum(u.split)
    if side and count.total is None:
        count.total = 2
    total = count.total
    if total is not None and total > max_people:
        u.warnings.append(f"{total} people asked for; this family seats at most {max_people}, "
                          f"so {max_people} were planned")
        total = max_people
    u.people_said = total
    u._count, u._hand, u._speaker = count, hand, speaker_present(t)
    other = [m for m in re.finditer(OTHER_SEAT, t)
             if not any(a <= m.start() < b for a, b in (x.span() for x in
                                                        re.finditer(SPEAKER_SEAT, t)))]
    if other:
        m = other[-1]
        u._other_seat = _SEAT_EDGE[m.group("lr") or m.group("fb") or m.group("lr2")]
    elif re.search(SEATED_AT_CORNER, t):  # 'round the corner from each other': at an end
        u._other_seat = "right"
    said = list(re.finditer(SPEAKER_SEAT, t))
    if said:
        u._seat_said = _SEAT_EDGE[said[-1].group("lr") or said[-1].group("fb")]
        u._speaker = True
    along = re.search(PLACES_ALONG, t)
    if along:
        u._along = ("other" if along.group("other") else "all",
                    along.group("lr") or along.group("lr2"))
        if u._along[0] == "other" and u.seating in (None, "across"):
            u.seating = "staggered"  # moved along, the other place is not straight opposite
    return u


#: The parts of a ``PLACES_ALONG`` saying, each in a clause of its own ('put the other place
#: on the far side', 'but moved along to the right').
_ALONG_PARTS = (r"\b(?:the other|the second|his|her|their|your) (?:place|setting|seat)\b(?: (?:on|"
                r"at) the (?:far|other|opposite) side\b)?",
                r"\b(?:(?:moved|shifted|slid|pushed)\s+)?(?:further |farther )?along(?:\s+to"
                r"(?:wards?)?)?\s+the\s+(?:left|right)\b")


#: Where along the long sides the places go: 'set both places down at the left end', 'the
#: other place on the far side but moved along to the right' (``Understanding._along``).
PLACES_ALONG = (r"\b(?:(?:set|lay|put|move|have|seat)\s+)?(?:both|the two|our|the|all the|all "
                r"our)\s+(?:places|settings|place settings|seats)\s+(?:(?:down|up|over)\s+)?"
                r"(?:at|to|towards?|by|near)\s+the\s+(?P<lr>left|right)(?:[ -]hand)?\s+end\b|"
                r"\b(?P<other>the other|the second|his|her|their|your)\s+(?:place|setting|seat)"
                r"\b[^.;!?]*?\b(?:moved|shifted|slid|pushed|further|farther|over)\s+(?:along\s+)?"
                r"(?:to(?:wards?)?\s+)?(?:the\s+)?(?P<lr2>left|right)\b")


#: Where the speaker says they sit: 'I'll sit at the left end', 'set my place at the far
#: side of the table'. A left or right *side* is not an edge (it may be a part of the front),
#: so only an end or edge is read for left and right.
SPEAKER_SEAT = (r"\b(?:(?:i|i'll|i will|i'm going to|i am going to|i'd like to|i want to|i'm|"
                r"i am|i'd|let me|gonna|going to)\s+(?:(?:always|usually|normally|often|tend to|"
                r"mostly|generally|be)\s+)?(?:sit|sitting|be sitting|be seated|seated|be sat|sat|"
                r"take a seat|have a seat|work|working)|(?:set|setting|put|lay|laying|make|place|"
                r"have|do|doing|move|moving|shift|bring)\s+(?:up\s+)?my\s+(?:place|setting|"
                r"place setting|seat|spot|cover)(?:\s+up)?|my\s+(?:place|seat|spot|setting)\s+"
                r"(?:is|goes|should be|will be))\s+(?:(?:down|over|up|right)\s+)?(?:at|on|by|along|"
                r"near|towards?|from|to|over to)\s+(?:the\s+)?"
                r"(?:(?P<lr>left|right)(?:[- ]hand)?\s+(?:end|edge)|(?P<fb>far|back|front|near|"
                r"opposite|other)(?:\s+(?:side|end|edge)|(?=\s+of\s+the\s+(?:\w+\s+)?(?:table|"
                r"desk)\b)))(?:\s+of\s+the\s+(?:\w+\s+)?(?:table|desk|"
                r"sofa|couch|settee|bench|stool))?")
_SEAT_EDGE = {"left": "left", "right": "right", "far": "back", "back": "back",
              "front": "front", "near": "front", "other": "back", "opposite": "back"}
#: Two people seated round a corner of the table from each other: one at an end.
SEATED_AT_CORNER = (r"\b(?:(?:we'd|we would|we) (?:like to |want to |'d like to )?sit )?(?:round|"
                    r"around|at) (?:the|a) corner from (?:each other|one another)\b|"
                    r"\bcatty-?corner(?:ed)?\b|\bon adjacent sides\b")
#: The speaker's seat said in passing where someone else's is said: 'me on the long side as
#: usual, him at the right-hand end'.
_SPEAKER_AS_USUAL = (r"\bme (?:on|at|along) (?:the|my) (?:long|near|front|usual) (?:side|edge|"
                     r"place|spot)(?: as (?:usual|always|normal))?")
#: Where someone else sits: 'he always sits at the right-hand end of the table', 'she is
#: sitting at the left end of it', 'my son sits on the floor on the far side', 'my husband
#: uses the right end of the dressing table' (``Understanding._other_seat``).
OTHER_SEAT = (r"\b(?P<who>he|she|they|(?:my|our|the) (?!place|seat|setting)[a-z]+(?:-in-law)?|"
              r"nan|nana|nanna|gran|granny|grandma|grandpa|grandad|granddad|mum|mom|dad|mam|"
              r"papa)(?:'s|'ll)?\s+(?:(?:always|usually|normally|often|mostly|generally|tends? to|"
              r"will|would|likes to|is going to|going to|gonna|is gonna|will be|is)\s+)?"
              r"(?:sits?|is sitting|'s sitting|are sitting|is sat|'s sat|sitting|be sitting|be sat|"
              r"sit|uses?|works?|is|'s)\s+(?:(?:on the floor|in the mornings|there|(?:in|on) "
              r"(?:the|a|an|her|his|their) (?:\w+ )?(?:armchair|chair|stool|floor|pouffe|beanbag|"
              r"sofa|couch|bench))\s+)?(?:(?:down|"
              r"over|up|right)\s+)?(?:(?:at|on|by|along|near|from)\s+)?(?:the\s+)?(?:(?P<lr>left|"
              r"right)(?:[- ]hand)?\s+(?:end|edge|side)|(?P<fb>far|back|other|opposite)\s+(?:side|"
              r"end|edge))(?:\s+of\s+(?:the\s+(?:\w+\s+)?(?:table|desk|sofa|couch)|it))?"
              r"|\b(?:him|her)\s+(?:at|on)\s+the\s+(?P<lr2>left|right)(?:[- ]hand)?\s+end"
              r"(?:\s+of\s+the\s+(?:\w+\s+)?(?:table|desk))?")


#: Words a reading of people uses beyond the count nouns: the speaker, ages, twins.
_PEOPLE_EXTRA = (r"family of|[a-z0-9]+-year-olds?|twins?|triplets?|alone|"
                 r"solo|on my own|by myself|couple|pair|party of|people|person|seats?|places|"
                 r"settings|place settings|covers|"
                 r"\bwe are|we're|there are|there will be|of us|of them|host|hosting|serve|"
                 r"serving|feed|feeding|coming|joining|visiting|over|help|helps|helping|tend|"
                 r"tends|tending|look after|looking after|keep an eye on|assist|care for|"
                 r"caring for|sits with|minding")
_HAND_EXTRA = (r"right-handed|right-hander|righty|rightie|right hand|left hand|hands?|handed|"
               r"lefty|dominant|ambidextrous|either hand|both hands|uses?|using|writes?|"
               r"writing|eats?|eating|other hand|arm|arms|wrist|shoulder|elbow|thumb|"
               r"fingers?|" + INJURY_WORDS)

#: Words a description of the room uses around its things and sides.
_ROOM_WORDS = (r"against|along|alongside|behind|beside|by|next to|near|pushed|shoved|up|runs?|"
               r"hangs?|hung|stands?|sits?|sit|nobody|no one|can|can't|cannot|watch|watching|"
               r"see|facing|face|faces|side|end|edge|far|back|front|left|right|right-hand|"
               r"left-hand|rear|near|that|this|there|opposite|across|glares?|shines?|comes?|"
               r"in|through|brush|walk|walks|past|opens?|heads up|seated|on|at")
_SEATING_EXTRA = r"\b(?:each other|one another|sit|sits|sitting|seated|seat|seats|face|faces)\b"

Reading = tuple[str, list[tuple[int, int]]]


def _spans(pattern: str, text: str) -> list[tuple[int, int]]:
    return [m.span() for m in re.finditer(pattern, text)]


#: A thing said to stay as the family sets it: 'hers stays where it is', 'my glass no change',
#: 'the rest left as they are'. It asks for nothing: the family's place is kept where no
#: wish moves the thing.
STAYS = (r"\b(?:(?:stays?|remains?|staying|is left|are left|left|kept|keep|keeps|leave|leaving|"
         r"can stay|should stay|stay put|stays put)\s+(?:just\s+|exactly\s+)?(?:where|as|how)\s+"
         r"(?:it|they|she|he)\s*(?:is|are|was|were|'s|'re|sits?|stands?|lies?)?(?:\s+now)?|stays?"
         r" put|no change|unchanged|untouched|as (?:it|they) (?:is|are))\b|\b(?:hers|his|mine|"
         r"theirs|yours)\b(?=[^.;!?]*\b(?:stay|stays|remain|remains|left|kept|no change|unchanged|"
         r"untouched)\b)|\b(?:exactly |just )?where (?:it|they) (?:is|are|sits?|stands?)(?: "
         r"now)?\b|\b(?:in|at) (?:its|their) (?:usual |own |same |old )?(?:corner|spot|place|end|"
         r"home)\b|\b(?:the )?same (?:spot|place|position|corner) as (?:now|before|usual|always|"
         r"it is)\b")
#: A clause that says what happens if a wish is not met ('I keep reaching over the cutlery
#: otherwise', 'or else the cat gets it', 'or I'll spill it'): a reason, which asks for
#: nothing of its own, so it is never read by example as a wish.
#: The custom a place is said by: 'where it would in a proper restaurant', 'the way they do
#: it at weddings', 'like in a hotel' (the place itself is said beside it).
CUSTOM = (r"\b(?:(?:just )?(?:where|how) (?:it|they|one|you) (?:would|should|'d|does|do|goes|go)"
          r"(?: go| be| sit| lie)?|(?:the way|like|as) (?:they|you|people) (?:do|have|lay|set) "
          r"(?:it|them)?|(?:just )?like|as)\s+(?:in|at) (?:a |the )?(?:proper |real |fancy |posh |"
          r"nice |good |french |five[- ]star )?(?:restaurants?|hotels?|weddings?|cafes?|bistros?|"
          r"banquets?)\b")
CONSEQUENCE = (r"^(?:otherwise|or else|else)\b|\b(?:otherwise|or else)$|^or (?:i|we|she|he|they|"
               r"it|you|the \w+)(?:'ll|'d| will| would| might| could| may| can| keep| always)\b")


def clause_readers(u: Understanding) -> list[tuple[str, Any]]:
    """What each rule reader takes from one clause, for the accounting: each reader gives
    its reading and the character spans of the clause's words it used, or None."""
    def people(c: str) -> Reading | None:
        words = (r"\b(?:" + "|".join(sorted(_one_person() | _two_people() | _one_child()))
                 + r")s?\b|\b" + _children() + r"\b|\b" + _adults()
                 + r"\b|\b[a-z0-9]+-year-olds?\b")
        used = r"\b" + _num() + r"\b|" + words + r"|\b(?:" + _PEOPLE_EXTRA + r")\b"
        n = count_people(" " + c + " ")
        if n.total is not None or n.children:
            reading = f"{n.total} people" + (f", {n.children} child(ren)" if n.children
                                             else "")
            return reading, _spans(used, c)
        found = re.search(words, c)
        if found and "of them" in found.group(0) and re.match(_THINGS_PLACED, c[found.end():]):
            return None  # 'both of them still on the tray': things, not people
        return (f"person {found.group(0)!r}", _spans(used, c)) if found else None

    def handedness(c: str) -> Reading | None:
        pattern = LEFT_WORDS + "|" + RIGHT_WORDS + r"|\b(?:" + _HAND_EXTRA + r")\b"
        m = re.search(LEFT_WORDS + "|" + RIGHT_WORDS + r"|handed|lefty|dominant|"
                      r"ambidextrous|either hand|both hands|other hand", c) or (
            re.search(_LIMB, c) if re.search(INJURY, c) else None)
        if not m:
            return None
        activities = r"\b(?:" + "|".join(active().activity_patterns.values()) + r")\b"
        counted = r"\b" + _num() + r"\b(?=(?:\s+\S+){0,3}\s+(?:" + LEFT_WORDS + r"))"
        return m.group(0), (_spans(pattern, c) + _spans(activities, c) + _spans(counted, c)
                            + _spans(r"\b(?:my|his|her|their) " + _LIMB, c)
                            + _spans(r"\b(?:not|but not|unlike|except) (?:me|him|her|them|us"
                                     r"|you)\b", c))

    def seating(c: str) -> Reading | None:
        got = read_seating(" " + c + " ", [w.text for w in u._wishes])
        reading = ", ".join(str(v) for v in got[:2] if v) or ("adjacent" if got[2] else None)
        if not reading:
            return None
        return reading, [sp for p in (*SEATING_PHRASES.values(), _SEATING_EXTRA)
                         for sp in _spans(p, c)]

    def unwanted(c: str) -> Reading | None:
        if not re.search(r"\b" + _negators() + r"\b", c):
            return None
        found = [(s, e, [n for n in names if n in u.unwanted]) for s, e, names in u._loose.find(c)]
        names = [n for _s, _e, ns in found for n in ns]
        if not names:
            return None
        return ("not wanted: " + ", ".join(dict.fromkeys(names)),
                [(s, e) for s, e, ns in found if ns] + _spans(r"\b" + _negators() + r"\b", c))

    def room_said(c: str) -> Reading | None:  # 'the table is against the wall at the back'
        here = [u._text[a:b].strip(" ,") for a, b in u._room_spans]
        if not c.strip() or not any(c in h or h in c for h in here):
            return None
        features = ", ".join(f"{kind} at the {side}" for side, kind in u.room.items())
        nobody = f"; nobody sits at the {', '.join(u.blocked)}" if u.blocked else ""
        words = active().room_pattern + r"|\b(?:" + _ROOM_WORDS + r")\b"
        return f"{features or 'the room'}{nobody}", _spans(words, c)

    def correction(c: str) -> Reading | None:
        marks = _spans(r"\b" + active().correction_pattern + r"\b", c)
        if re.fullmatch(r"\s*(?:hmm+,?\s*|um+,?\s*|oh,?\s*)?no(?:,?\s*no)*\s*", c):
            marks.append((0, len(c)))
        if not marks or not (u._replaced or any("(a correction)" in n for n in u.notes)):
            return None
        return "what follows replaces what came before", marks

    def echo(c: str) -> Reading | None:  # "I'm the lefty, she isn't": the same words again
        if u._hand is None or not said_hands(u._hand):
            return None
        m = re.fullmatch(r"\s*(?:and |but )?(?:(?:he|she|they|[a-z]+)(?:'s| is| isn't| is not| "
                         r"does| doesn't| does not| isn't either| too| either)(?: not| either| "
                         r"too)?|i'm not|i am not|i'm not either|me neither|not me|me too|"
                         r"i don't|i do|so am i|neither am i)\s*", c)
        return ("the same of someone else", [(0, len(c))]) if m else None

    def by_example(c: str) -> Reading | None:  # planning.meanings: like a labelled clause
        r = u._by_example.get(c.strip())
        if r is None:
            return None
        said = f"as {r.means!r}" if r.means else "no wish of its own"
        return f"{said} (like {r.like!r}, {r.similarity:.2f})", [(0, len(c))]

    def reason(c: str) -> Reading | None:  # '... I keep knocking it over otherwise'
        kind = grammar.reason_kind(c.strip(" ,"))
        if kind is not None:  # 'I keep catching it with my sleeve', 'the bulb gets hot'
            return f"{kind}: asks for nothing", [(0, len(c))]
        custom = _spans(CUSTOM, c)
        if custom:  # 'where it would in a proper restaurant': how it is done, said as a why
            return "a custom: the place said with it", custom
        return ("a consequence: asks for nothing", [(0, len(c))]) if re.search(
            CONSEQUENCE, c.strip()) else None

    def exception(c: str) -> Reading | None:  # 'apart from the keyboard and mouse, ...'
        m = re.match(r"\s*" + grammar.EXCEPT, c)
        excepted = [w for w in u._wishes if w.detail.get("excepted")]
        return (f"except {', '.join(excepted[0].detail['excepted'])}", [(0, len(c))]) \
            if m and excepted else None

    def along(c: str) -> Reading | None:  # 'set both places down at the left end'
        found = _spans(PLACES_ALONG, c) + [sp for part in _ALONG_PARTS for sp in _spans(part, c)]
        if not found or u._along is None:
            return None
        words = _spans(r"\b(?:put|set|lay|but|so|and)\b", c)
        return f"places along: {u._along[0]} toward the {u._along[1]}", found + words

    def seat(c: str) -> Reading | None:  # 'I'll sit at the left end'
        found = _spans(SPEAKER_SEAT, c)
        if found and u._seat_said:
            return f"you sit at the {u._seat_said}", found
        found = _spans(OTHER_SEAT, c) + (_spans(
            r"\b(?:in front of|at|by) (?:his|her|their) (?:chair|seat|stool)\b|"
            + SEATED_AT_CORNER + "|" + _SPEAKER_AS_USUAL, c) if u._other_seat else [])
        return (f"someone else sits at the {u._other_seat}", found) if found and \
            u._other_seat else None

    def stays(c: str) -> Reading | None:  # 'hers stays where it is', 'my glass no change'
        found = _spans(STAYS, c)
        return ("stays where the family puts it: asks for nothing", found) if found else None

    return [("people", people), ("handedness", handedness), ("seating", seating),
            ("seat", seat), ("seating", along),
            ("negation", unwanted), ("correction", correction), ("handedness", echo),
            ("room", room_said), ("reason", reason), ("exception", exception),
            ("stays", stays),
            ("by example", by_example)]


def make_persons(u: Understanding, total: int, children: int) -> list[Person]:
    """The people of a request: the speaker first (when they speak of themselves), children
    last; left-handedness given to the person it was said of. People the caller gave
    (``planning.asked``) stand as given, up to ``total``."""
    if u._given_persons is not None:
        return _as_given(u, total)
    hand: Handedness = u._hand or Handedness()
    speaker = u._speaker or total == 1  # a table for one is the asker's
    total = max(1, total)
    children = max(0, min(children, total))
    persons = []
    for i in range(total):
        kind = "child" if i >= total - children else "adult"
        persons.append(Person(name="you" if (i == 0 and speaker) else
                              (f"child {i - (total - children) + 1}" if kind == "child"
                               else f"guest {i + 1}"),
                              kind=kind, speaker=i == 0 and speaker))
    u.speaker_index = 0 if speaker else None
    if speaker and "eat" in hand.by_activity:  # the hand the speaker eats with
        hand = Handedness(**{**hand.__dict__, "speaker": hand.by_activity["eat"] == "left"})
    if hand.all:
        for p in persons:
            p.handedness = "left"
    else:
        if hand.speaker:
            persons[0].handedness = "left"
        others = [p for p in persons if not p.speaker]
        kids = [p for p in others if p.kind == "child"]
        grown = [p for p in others if p.kind == "adult"]
        k = hand.others
        if hand.child and kids:
            kids[0].handedness = "left"
            k -= 1
        # Someone other than the speaker, not named: the last seat, as the authors' own
        # example does ("one left-handed diner" sits across from the first).
        for p in reversed(grown + kids):
            if k <= 0:
                break
            if p.handedness != "left":
                p.handedness = "left"
                k -= 1
        if k > 0 and not others and hand.speaker is None:
            persons[0].handedness = "left"  # 'left-handed breakfast for one': no one else
        if hand.count:
            have = sum(p.handedness == "left" for p in persons)
            order = [p for p in reversed(persons) if not p.speaker] + [
                p for p in persons if p.speaker]
            for p in order:
                if have >= hand.count:
                    break
                if p.handedness != "left":
                    p.handedness = "left"
                    have += 1
        if not speaker and hand.speaker is None and hand.others and not others:
            persons[0].handedness = "left"
    if hand.denied and not (hand.speaker or hand.others or hand.count or hand.all):
        for p in persons:
            p.handedness = "right"
    if speaker and u._seat_said:  # 'I'll sit at the left end' (planning.asked.seat_as_asked)
        persons[0].seat = u._seat_said
    if u._other_seat:  # 'he always sits at the right-hand end': the first other unseated
        other = next((p for p in persons if not p.speaker and p.seat is None), None)
        if other is not None and (speaker or len(persons) > 1):
            other.seat = u._other_seat
    u.persons = persons
    return persons


def _as_given(u: Understanding, total: int) -> list[Person]:
    persons = [p.model_copy() for p in u._given_persons[:max(1, total)]]
    if len(u._given_persons) > len(persons):
        u.warnings.append(f"{len(u._given_persons)} people given; this family seats at most "
                          f"{len(persons)}, so {len(persons)} were planned")
    u.persons = persons
    u.speaker_index = 0 if persons[0].speaker else None
    return persons


def dominant_left(u: Understanding, activity: str | None = None) -> bool:
    """For a one-user family: is the user left-handed (at ``activity``, where the request
    gives the hand per activity: 'write', 'eat', 'mouse', 'groom')?"""
    hand: Handedness = u._hand or Handedness()
    if activity in hand.by_activity:
        return hand.by_activity[activity] == "left"
    if hand.denied and not hand.speaker:
        return False
    if hand.speaker is False:
        return False
    return bool(hand.speaker or hand.all or hand.others or hand.count)
