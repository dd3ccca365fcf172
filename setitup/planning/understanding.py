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
from setitup.planning import grammar
from setitup.planning.accounting import ClauseReading
from setitup.planning.instruction import natural_key, normalise

NUMBER_WORDS = {
    "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
    "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "a couple of": 2, "a pair of": 2,
    "both": 2, "single": 1,
}
_NUM = r"(\d+|" + "|".join(sorted(NUMBER_WORDS, key=len, reverse=True)) + r")"
ADULT_WORDS = r"(?:adults?|people|ppl|folks|pax|persons?|guests?|diners?|friends?|" \
              r"colleagues?|coworkers?|" \
              r"co-workers?|players?|participants?|grown-?ups?|men|women|visitors?|sisters?|" \
              r"brothers?|cousins?|neighbou?rs?|relatives?|parents?|grandparents?|of us|of them)"
CHILD_WORDS = r"(?:kids?|children|child|babies|baby|toddlers?|infants?|little ones?|sons?|" \
              r"daughters?|boys?|girls?)"
#: Kin and company words, singular: each names one person beside the speaker.
ONE_PERSON = {"parent", "partner", "wife", "husband", "girlfriend", "boyfriend", "friend", "mother",
              "father", "mom", "mum", "dad", "sister", "brother", "colleague", "boss", "guest",
              "fiance", "fiancee", "spouse", "roommate", "flatmate", "neighbour", "neighbor",
              "cousin", "aunt", "uncle", "grandma", "grandpa", "grandmother", "grandfather",
              "buddy", "pal", "mate", "bestie", "bff", "hubby", "wifey", "missus", "housemate",
              "grandson", "granddaughter", "nephew", "niece"}
TWO_PEOPLE = {"parents", "grandparents", "couple"}
CHILD_ONE = {"kid", "child", "baby", "toddler", "infant", "son", "daughter", "boy", "girl"}
LEFT_WORDS = (r"(?:left-handed|left-hander|lefty|leftie|lefties|southpaws?|"
              r"(?:uses?|eats?|writes?|eating|writing|with) (?:with )?(?:my|his|her|their|the) "
              r"left(?: hand)?|dominant hand is (?:the )?left|left hand)")
_NEGATORS = r"(?:no|not|without|never|nobody|none|nothing|don't|do not|doesn't|does not|" \
            r"isn't|is not|aren't|are not|won't|will not|can't|cannot|no one|no-one|" \
            r"neither|nor|skip|except)"
_SCOPE_END = r"(?:[,.;:!?]|\bbut\b|\bjust\b|\bonly\b|\binstead\b|\brather\b|" \
             r"\band (?=(?:we|i|you|he|she|they|it|put|place|please|set|make|keep)\b))"
Seating = Literal["across", "side_by_side", "ends", "head"]


class Person(BaseModel):
    """One person a request speaks of."""

    label: str
    kind: Literal["adult", "child"] = "adult"
    handedness: Literal["right", "left"] = "right"
    speaker: bool = False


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
    _wishes: list = PrivateAttr(default_factory=list)
    _clauses: list = PrivateAttr(default_factory=list)
    _groups: list = PrivateAttr(default_factory=list)
    _text: str = PrivateAttr(default="")
    _loose: Any = PrivateAttr(default=None)

    @property
    def children(self) -> int:
        return sum(p.kind == "child" for p in self.persons)


# -- text ---------------------------------------------------------------------------------------

def number(token: str) -> int | None:
    token = token.strip()
    if token.isdigit():
        return int(token)
    return NUMBER_WORDS.get(token)


def negated_spans(t: str) -> list[tuple[int, int]]:
    """Character spans of ``t`` a negator governs: from the negator to the end of its phrase."""
    spans = []
    for m in re.finditer(r"\b" + _NEGATORS + r"\b", t):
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


@dataclass
class Count:
    adults: int | None = None
    children: int | None = None
    total: int | None = None
    speaker_included: bool | None = None


def count_people(t: str) -> Count:
    """Mixed and compound counts: '3 adults and 2 kids', 'me and my four colleagues', 'a family
    of five', 'a couple with their baby', 'for two', 'we are ten'."""
    c = Count()
    kids = [(number(m.group(1)), m) for m in
            re.finditer(r"\b" + _NUM + r"\s+(?:little |young |small )?" + CHILD_WORDS + r"\b", t)]
    adults = [(number(m.group(1)), m) for m in
              re.finditer(r"\b" + _NUM + r"\s+(?:hungry |other |more |good |close |old )?"
                          + ADULT_WORDS + r"\b", t)]
    # "two of us are left-handed" counts left-handers, not people
    adults = [(n, m) for n, m in adults
              if not re.match(r"\s*(?:are|is|being)\s+(?:left|right)", t[m.end():])]
    if kids:
        c.children = sum(n for n, _ in kids if n)
    m = re.search(r"\bfamily of " + _NUM + r"\b", t)
    if m:
        c.total = number(m.group(1))
    m = re.search(r"\b(?:we are|we're|there are|there will be|we'll be|we will be)\s+" + _NUM
                  + r"\b(?!\s*(?:minutes|hours|years))", t)
    if m and c.total is None:
        c.total = number(m.group(1))
        c.speaker_included = True
    m = re.search(r"\b(?:for|seat|seats|serve|serving|host|hosting|feed|feeding|set for|"
                  r"setting for)\s+(?:a |the |my |our )?" + _NUM + r"\b(?!\s*(?:minutes|hours|"
                  r"courses|laptops|notepads|books|of (?:them|us) (?:is|are)|" + CHILD_WORDS
                  + r"))", t)
    if m and c.total is None:
        follow = t[m.end():m.end() + 40]
        if not re.match(r"\s+(?:hungry |other |more )?" + ADULT_WORDS, follow):
            c.total = number(m.group(1))
    if adults:
        c.adults = sum(n for n, m in adults if n and "of us" not in m.group(0)
                       and "of them" not in m.group(0)) or None
        if c.total is None:
            us = [n for n, m in adults if "of us" in m.group(0) or "of them" in m.group(0)]
            if us and not c.adults:
                c.total = us[0]
    # "me and my four colleagues", "me and three friends", "my two kids and me"
    m = re.search(r"\b(?:me|myself|i)\s+and\s+(?:my |our )?" + _NUM + r"\s+(?:\w+ )?"
                  r"(\w+)", t) or re.search(r"\b(?:my |our )?" + _NUM + r"\s+(\w+)\s+and\s+"
                                              r"(?:me|myself|i)\b", t)
    if m:
        n = number(m.group(1))
        if n:
            is_kid = re.fullmatch(CHILD_WORDS, m.group(2)) is not None
            if is_kid:
                c.children = max(c.children or 0, n)
            c.total = max(c.total or 0, n + 1 + (c.adults or 0 if is_kid else 0))
            c.speaker_included = True
    m = re.search(r"\bwith (?:my|our) " + _NUM + r"\s+(?:\w+ )?" + ADULT_WORDS + r"\b", t)
    if m and number(m.group(1)) and c.total in (None, number(m.group(1))):
        c.total = number(m.group(1)) + 1  # "with my three friends": them and the speaker
        c.speaker_included = True
    if c.total is None and (c.adults is not None or c.children):
        c.total = (c.adults or 0) + (c.children or 0)
    listed = _enumerated(t)
    if c.total is None or (listed and c.adults is None and listed > c.total):
        c.total = listed or c.total  # 'me, my wife and our two kids': the list counts all
    if c.total is None and re.search(r"\b(?:a couple(?! of)|the two of us|the pair of us)\b", t):
        c.total = 2
    if c.total is None and re.search(r"\b(?:just me|for me|for myself|by myself|alone|solo|"
                                     r"for one|just for myself|table for one)\b", t):
        c.total = 1
    if c.total is not None and c.children is None:
        single_kid = re.search(r"\b(?:a|our|their|my|the|his|her|with) (?:little |young |"
                               r"small |baby )?(?:" + "|".join(CHILD_ONE) + r")\b", t)
        plural_kid = re.search(r"\b(?:our|their|my|the|with) (?:little |young )?(?:kids|"
                               r"children|babies|little ones|sons|daughters)\b", t)
        if plural_kid:
            c.children = 2
        elif single_kid:
            c.children = 1
        if re.search(r"\bcouple (?:with|and) (?:their|a|an|her|his)\b", t) and c.children:
            c.total = max(c.total, 2 + c.children)
    return c


_ITEM = r"(?:me|myself|us|(?:my|our|the|a|an|his|her|their)\s+(?:(?!and\b)\w+\s+)?(?!and\b)\w+)"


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
            if w in TWO_PEOPLE:
                n += 2 * (k or 1)
            elif w in ONE_PERSON or head in ONE_PERSON or head in CHILD_ONE:
                n += k or (2 if w != head and w not in ONE_PERSON else 1)
            else:
                continue
            break
    return n if n >= 2 else None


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


#: Activity words a handedness phrase may be tied to, by the activity they name.
HAND_ACTIVITIES = {
    "eat": r"eat|eats|eating|dinner|lunch|meal|meals|food|cutlery|fork|knife|chopsticks|dine",
    "write": r"write|writes|writing|draw|drawing|notes|pen|pencil|handwriting|sign",
    "mouse": r"mouse|computer|type|typing|gaming|game|games|laptop|keyboard|click",
    "groom": r"makeup|make-up|brush|hair|comb|lipstick|shave|shaving",
}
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
                for activity, pattern in HAND_ACTIVITIES.items():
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
            count = re.search(_NUM + r"\s+of\s+(?:us|them)\s+(?:are|is)\s*(?:a\s+)?$",
                              before) or re.search(r"\b" + _NUM + r"\s+(?:left-handed|lefties)",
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
    return h


def _subject(before: str, after: str) -> str | None:
    """Who a handedness phrase is about: 'speaker', 'child', 'other', 'all', or None."""
    tail = before[-60:]
    if re.search(r"\b(?:both|all|everyone|everybody|we're both|we are both|all of us|"
                 r"we're all)\b", tail):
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
        if word in CHILD_ONE or re.fullmatch(CHILD_WORDS, word or ""):
            return "child"
        if re.fullmatch(FIRST_PERSON.replace(r"\b", ""), word) or word in ("hand", "left"):
            return "speaker"
        if word in ("of", "us"):
            return None
        if word in ONE_PERSON or word in ("he", "she", "he's", "she's", "him", "his", "her",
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

def read_seating(t: str) -> tuple[Seating | None, str | None, bool]:
    """(seating, the second person's side seen by the speaker, adjacent)."""
    side = None
    m = re.search(r"\b(?:to|on|at) my (right|left)\b", t)
    if m:
        side = m.group(1)
    adjacent = re.search(r"\bright (?:next to|beside)\b|\bnext to me\b|\bbeside me\b|"
                         r"\b(?:help|helping|feed|feeding|tend|tending|look after|looking after|"
                         r"keep an eye on|assist|assisting)\s+(?:him|her|them|the (?:baby|kid|"
                         r"child|toddler|little one)|my (?:baby|kid|child|son|daughter|"
                         r"toddler)|our (?:baby|kid|child|son|daughter|toddler))\b", t) \
        is not None
    if re.search(r"\b(?:at|on) (?:each|either|both|opposite|the two) ends?\b|\bone at each end\b|"
                 r"\bat the ends\b", t):
        return "ends", side, adjacent
    if re.search(r"\bhead of the table\b|\bat the head\b", t):
        return "head", side, adjacent
    if re.search(r"\bside by side\b|\bnext to each other\b|\bbeside each other\b|\bsame side\b|"
                 r"\bshoulder to shoulder\b|\bon one side\b|\bbeside one another\b", t) or side:
        return "side_by_side", side, adjacent
    if re.search(r"\bacross from\b|\bfacing each other\b|\bface to face\b|\bopposite\b|"
                 r"\bface each other\b|\bon (?:each|either|both) sides?\b|\bacross the table\b",
                 t):
        return "across", side, adjacent
    if adjacent:
        return None, side, True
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


_VESSELS = {"plate", "bowl", "cup", "pot", "dish", "basket", "box", "jar", "bottle", "mug",
            "glass", "board", "tin", "pan"}
_SIZE_WORDS = {"mini", "small", "medium", "large", "big", "jumbo", "little", "tall", "short",
               "tiny", "huge", "round", "square", "long", "wide", "narrow", "xl", "xs"}


def _role_words(role: str) -> list[str]:
    """A catalog role said as a collective noun ('skincare'; 'shared dish' for shared_dish);
    roles that name no kind of thing ('other', 'main_dish') say nothing."""
    phrase = role.replace("_", " ")
    return [] if role in ("other",) or phrase.startswith(("main", "child")) else [phrase]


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
                    named = parts if loose else (
                        parts[:1] if set(parts[1:]) <= _SIZE_WORDS else parts[-1:])
                    if not loose and parts[-1] in _VESSELS:  # 'the cake': the cake plate
                        named = [*named, parts[0]]
                    for part in named:
                        heads.setdefault(part, set()).add(o.name)
            if entry is not None and catalog is not None and not loose:
                # the role as a collective word ('the skincare', 'the makeup')
                for w in _role_words(entry.role):
                    heads.setdefault(w, set()).add(o.name)
        for word, names in heads.items():
            self.terms.setdefault(word, names)
        self.heads = heads
        alternatives = {re.escape(p) for p in self.terms}
        alternatives |= {a + "s" for a in list(alternatives)} | {a + "es" for a in alternatives}
        alternatives |= {re.escape(p[:-1]) + "ies" for p in self.terms if p.endswith("y")}
        self.pattern = re.compile(r"\b(" + "|".join(sorted(alternatives, key=len, reverse=True))
                                  + r")\b") if self.terms else None

    def find(self, text: str) -> list[tuple[int, int, list[str]]]:
        """``(start, end, objects)`` of each object mention in ``text``."""
        if self.pattern is None:
            return []
        out = []
        for m in self.pattern.finditer(text):
            phrase = m.group(1)
            if re.match(r"\s+(?:table|desk)\b", text[m.end():]):
                continue  # 'the coffee table' is the furniture
            names = (self.terms.get(phrase) or self.terms.get(_singular(phrase))
                     or self.terms.get(phrase[:-2]))
            one = _singular(phrase) if phrase not in self.terms else phrase
            if one != phrase and names:  # a plural names every thing of that head noun
                names = set(names) | self.heads.get(one, set())
            if names:
                out.append((m.start(), m.end(), sorted(names, key=natural_key)))
        return out


# -- the whole request ------------------------------------------------------------------------

def understand(instruction: str, scene: Scene, catalog=None, max_people: int = 12
               ) -> Understanding:
    """Read ``instruction`` about ``scene``; families add their topics, roles and the
    wishes' relations (``context.finish``, which also accounts for every clause)."""
    t = normalise(instruction)
    spans = negated_spans(t)
    u = Understanding()
    index = ObjectIndex(scene, catalog)
    everything = [o.name for o in scene.objects]
    groups = grammar.object_groups(t, index, everything)
    parts = grammar.split_clauses(t, groups)
    sizes = {o.name: float(o.size[0]) for o in scene.objects}
    wishes = grammar.read_wishes(t, parts, groups, spans, sizes, everything)
    for a, b in spans:
        phrase = t[a:b].strip()
        if phrase and phrase not in u.negated:
            u.negated.append(phrase)
    # An object under a negator is not wanted, unless the negator is about where it goes
    # ("not on the tray" places it, "no glasses" takes them away).
    placed = {n for w in wishes if w.negated or w.kind in ("not_on", "away", "apart")
              for n in (*w.objects, *w.targets)}
    unwanted: list[str] = []
    loose = ObjectIndex(scene, catalog, loose=True)
    for a, b in spans:
        segment = t[a:b]
        if re.search(LEFT_WORDS + r"|right-handed", segment):
            continue
        if any(a <= w.span[0] < b or w.span[0] <= a < w.span[1] for w in wishes):
            continue
        for _s, _e, names in loose.find(segment):
            unwanted += [n for n in names if n not in unwanted and n not in placed]
    u.unwanted = sorted(unwanted, key=natural_key)
    wishes = [w for w in wishes if not set(w.objects) <= set(u.unwanted) or w.kind == "aside"]
    hands = [m.span() for m in re.finditer(LEFT_WORDS + "|" + RIGHT_WORDS, t)]
    u.positive = _blank(t, [*spans, *(w.span for w in wishes), *hands])
    u.placements = [Placement(text=w.text, objects=list(w.objects)) for w in wishes]
    u._wishes, u._clauses, u._groups, u._text = wishes, parts, groups, t
    u._loose = loose
    # people
    count = count_people(t)
    hand = read_handedness(t, spans)
    seating, side, adjacent = read_seating(t)
    u.seating, u.neighbour_side, u.adjacent = seating, side, adjacent
    if side and count.total is None:
        count.total = 2
    total = count.total
    if total is not None and total > max_people:
        u.warnings.append(f"{total} people asked for; this family seats at most {max_people}, "
                          f"so {max_people} were planned")
        total = max_people
    u.people_said = total
    u._count, u._hand, u._speaker = count, hand, speaker_present(t)
    return u


def clause_readers(u: Understanding) -> list[tuple[str, Any]]:
    """What each rule reader takes from one clause, for the accounting."""
    def people(c: str) -> str | None:
        n = count_people(" " + c + " ")
        if n.total is not None or n.children:
            return f"{n.total} people" + (f", {n.children} child(ren)" if n.children else "")
        found = re.search(r"\b(?:" + "|".join(sorted(ONE_PERSON | TWO_PEOPLE | CHILD_ONE))
                          + r")s?\b|" + CHILD_WORDS + r"|\b" + ADULT_WORDS, c)
        return f"person {found.group(0)!r}" if found else None

    def handedness(c: str) -> str | None:
        m = re.search(LEFT_WORDS + r"|right-handed|righty|right hand|handed|lefty|dominant|"
                      r"ambidextrous|either hand|both hands", c)
        return m.group(0) if m else None

    def seating(c: str) -> str | None:
        got = read_seating(" " + c + " ")
        return ", ".join(str(v) for v in got[:2] if v) or ("adjacent" if got[2] else None)

    def unwanted(c: str) -> str | None:
        if not re.search(r"\b" + _NEGATORS + r"\b", c):
            return None
        names = [n for _s, _e, found in u._loose.find(c) for n in found if n in u.unwanted]
        return ("not wanted: " + ", ".join(dict.fromkeys(names))) if names else "negated"

    return [("people", people), ("handedness", handedness), ("seating", seating),
            ("negation", unwanted)]


def make_persons(u: Understanding, total: int, children: int) -> list[Person]:
    """The people of a request: the speaker first (when they speak of themselves), children
    last; left-handedness given to the person it was said of."""
    hand: Handedness = u._hand or Handedness()
    speaker = u._speaker or total == 1  # a table for one is the asker's
    total = max(1, total)
    children = max(0, min(children, total))
    persons = []
    for i in range(total):
        kind = "child" if i >= total - children else "adult"
        persons.append(Person(label="you" if (i == 0 and speaker) else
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
    u.persons = persons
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
