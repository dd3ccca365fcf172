"""Text helpers every rule planner shares: the one normalisation of a request, whole-word
keyword matching, and the natural order of object names.

The request itself is read by ``planning.understanding`` (people, handedness, seating,
negation, placements), on ``normalise``'s text; families match their style and activity
keywords with ``mentions`` against the request's positive words (``RuleContext.text``).
"""

from __future__ import annotations

import re
from contextvars import ContextVar

from setitup.models import natural_key

__all__ = ["KEYWORDS_SEEN", "mentions", "natural_key", "normalise"]

#: The keywords ``mentions`` matched while a request is read (``planning.accounting`` uses
#: them to tell which clauses a family's style or activity rules read); None: not recording.
KEYWORDS_SEEN: ContextVar[list[str] | None] = ContextVar("keywords_seen", default=None)


def normalise(text: str) -> str:
    """Lower case, straight apostrophes, one spelling of the handedness words and of "I'm",
    punctuation but for ``,.;:!?`` dropped, single spaces, a space at each end (so ``\b``
    needs no special case at the edges)."""
    t = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    t = re.sub(r"left[\s-]*handed", "left-handed", t)
    t = re.sub(r"right[\s-]*handed", "right-handed", t)
    t = re.sub(r"\bi am\b", "i'm", t)
    # contractions typed without their apostrophe ('dont', 'im', 'doesnt')
    t = re.sub(r"\b(don|doesn|didn|won|can|isn|aren|wasn|shouldn|wouldn|couldn|mustn|"
               r"haven|hasn)t\b", r"\1't", t)
    t = re.sub(r"\bim\b", "i'm", t)
    t = re.sub(r"\b(he|she|that|what|there|who)s\b(?! (?:of|it)\b)", r"\1's", t)
    t = re.sub(r"\b(they|you)re\b", r"\1're", t)  # not 'were': a word of its own
    t = re.sub(r"\bteh\b", "the", t)
    # text-speak for short words: 'lamp in the corner n the mug rite in front of it',
    # 'parallel w the edge', 'evry edge'
    t = re.sub(r"(?<=[a-z]) n (?=[a-z])", " and ", t)
    t = re.sub(r"\brite\b", "right", t)
    t = re.sub(r"\b(sh|c|w)ud\b", lambda m: {"sh": "should", "c": "could", "w": "would"}[
        m.group(1)], t)  # 'shud', 'cud', 'wud'
    t = re.sub(r"\bpls\b|\bplz\b", "please", t)
    t = re.sub(r"\bw (?=(?:the|a|an|my|your|our|its|their|it)\b)", "with ", t)
    t = re.sub(r"\bevry\b", "every", t)
    t = re.sub(r"\bfrm\b", "from", t)
    t = re.sub(r"(?:\b(?<!')|(?<= )')em\b", "them", t)  # 'keep em in one pile', "keep 'em"
    # an age as one word: 'my six year old', 'a 4-year-old', 'the twelve years old'
    t = re.sub(r"\b(\w+)[ -]years?[ -]olds?\b", lambda m: m.group(1) + "-year-old", t)
    t = re.sub(r"\b(\d+)\s?(?:yo|yrs? old|y/o)\b", r"\1-year-old", t)
    # 'then' typed for 'than' after a comparative ('no more then 4 inches')
    t = re.sub(r"\b(more|less|further|farther|closer|nearer|rather|bigger|smaller|other) then\b",
               r"\1 than", t)
    t = re.sub(r"\bive\b", "i've", t)
    # the article a learner leaves out before the furniture ('the left side of desk', 'put
    # it on table'): one way of saying it for the grammar
    t = re.sub(r"\b(of|on|at|to|from|off|onto|across) (table|desk)\b", r"\1 the \2", t)
    # 'the table's right end', 'the desk's front edge': one way of saying a part of it
    # ('the desk's front right corner': two ways of it, one corner)
    t = re.sub(r"\bthe (table|desk)'s (left|right|front|back|far|near)((?:[ -]hand)?(?:[ -](?:left|"
               r"right)(?:[ -]hand)?)?) (end|edge|side|corner|half)\b", r"the \2\3 \4 of the \1", t)
    # the middle of an edge or an end ('in the middle of the back edge'): at that edge, in the
    # middle along it
    t = re.sub(r"\b(in|at|on|to|into) the (?:very )?(?:middle|centre|center) of the (front|back|"
               r"near|far|left|right)((?:[ -]hand)?) (edge|end|side)(?: of the (?:table|desk))?",
               lambda m: f"{'to' if m.group(1) in ('to', 'into') else 'at'} the {m.group(2)}"
               f"{m.group(3)} {m.group(4)}, in the middle "
               + ("left to right" if m.group(2) in ("front", "back", "near", "far")
                  else "front to back"), t)
    # two sides of the table a way runs between, one phrase ('halfway between the front and
    # the back': not two clauses)
    t = re.sub(r"\bbetween the (front|back|left|right|near|far)((?:[ -]hand)?(?: edge| end| side)?)"
               r" and the (?=(?:front|back|left|right|near|far)\b)", r"between the \1\2 and ", t)
    # a side of a thing said as its own ('on the mirror's right', 'to the lamp's left-hand
    # side'): that side of it
    t = re.sub(r"\b(on|to|at|by) (the|my|your|our|his|her) ([a-z]+(?: [a-z]+)?)'s (left|right)"
               r"((?:[ -]hand)?)(?: side)?\b(?! (?:end|edge|corner|half)\b)",
               lambda m: m.group(0) if m.group(3) in ("table", "desk") or _person(m.group(3))
               else f"{m.group(1)} the {m.group(4)}{m.group(5)} side of {m.group(2)} "
               f"{m.group(3)}", t)
    # a gap between named sides of two things ('between the back of the keyboard and the front
    # of the laptop', 'between the tray's back edge and the front of the vase'): between the
    # two (their footprints' gap; the side each is on is said by the wishes that place them)
    side = r"(?:back|front|rear|left|right|near|far|top|bottom)(?:[ -]hand)?(?: side| edge| end|" \
           r" face)?"
    thing = r"(?:(?:the|my|our|your|his|her|their) )?[a-z]+(?: [a-z]+)?"
    t = re.sub(r"\bbetween (?:(?:the )?" + side + r" of (" + thing + r")|(" + thing + r")'s " +
               side + r") and (?:(?:the )?" + side + r" of (" + thing + r")|(" + thing + r")'s " +
               side + r")\b",
               lambda m: m.group(0) if re.search(r"\b(?:table|desk)$", (m.group(1) or m.group(2)))
               or re.search(r"\b(?:table|desk)$", (m.group(3) or m.group(4)))
               else f"between {m.group(1) or m.group(2)} and {m.group(3) or m.group(4)}", t)
    # a middle a thing is lined up with ('lined up with the plate's middle'): the thing
    t = re.sub(r"\b((?:lined up|level|in line|aligned|centred|centered) (?:with|on)) (the|my) "
               r"([a-z]+)'s (?:middle|centre|center)\b", r"\1 \2 \3", t)
    t = re.sub(r"\b(?:(?:at|on) )?(?:the )?same level as\b", "level with", t)
    # a place laid as the mirror image of the usual one: laid for the left hand (the families
    # lay the usual one for the right)
    t = re.sub(r"\b(?:as|like|in) (?:the|a) mirror(?:ed)?[ -]image of (?:the usual(?: one| way| "
               r"setting| layout| place| set-?up)?|the normal(?: one| way| setting| layout)?|how "
               r"(?:we|i|you|it's|it is|they|one) (?:normally|usually|always)(?: do| set| lay| "
               r"have)?(?: it| them)?|the standard(?: one| way)?|what's usual|the regular(?: "
               r"one)?)", "left-handed", t)
    # a thing's rim or outer edge ('within 10 cm of the plate's rim', 'the rim of the plate'):
    # a gap is measured from it, the thing's own outline
    t = re.sub(r"\b(the|my|our|your|his|her|their) ([a-z]+)'s (?:outer )?(?:rim|edge|border|lip)\b",
               lambda m: m.group(0) if m.group(2) in ("table", "desk", "side", "end", "corner",
                                                      "half", "front", "back") or _person(
                   m.group(2)) else f"{m.group(1)} {m.group(2)}", t)
    t = re.sub(r"\bthe (?:outer )?(?:rim|lip) of (?=(?:the|my|our|your|his|her|their) )", "", t)
    # a rough measure with its number said after it ('a ruler's length apart (30cm)'): the
    # number
    t = re.sub(r"\b(?:a|one|an) [a-z]+(?:'s)? ?(?:length|width|long|wide)?((?: apart| away| off)?)"
               r"\s*\((\d+(?:\.\d+)?\s*(?:cm|mm|m|in|inches|inch|ft|feet|foot|centimetres|"
               r"centimeters))\s*\)", r"\2\1", t)
    # a thing's place said as its own ('the lamp in the mug's spot'): where that thing is (a
    # person's place is their seat)
    t = re.sub(r"\b(in|into|to|at) (the|my|our|your|his|her) ([a-z]+(?: [a-z]+)?)'s (?:usual |"
               r"old |current )?(place|spot|position)\b",
               lambda m: m.group(0) if m.group(3) in ("table", "desk") or _person(m.group(3))
               else f"{m.group(1)} the {m.group(4)} of {m.group(2)} {m.group(3)}", t)
    # a face of a thing said as its own ('snug against its front', 'hard up against the
    # mirror's front'): against that face of it
    t = re.sub(r"\bagainst (its|their) (front|back)((?: side| face| edge)?)\b",
               lambda m: f"against the {m.group(2)}{m.group(3)} of "
               f"{'it' if m.group(1) == 'its' else 'them'}", t)
    t = re.sub(r"\bagainst (the|my|your|our|his|her) ([a-z]+(?: [a-z]+)?)'s (front|back)"
               r"((?: side| face| edge)?)\b(?! (?:end|corner|half)\b)",
               lambda m: m.group(0) if m.group(2) in ("table", "desk") else
               f"against the {m.group(3)}{m.group(4)} of {m.group(1)} {m.group(2)}", t)
    # nothing past a thing toward a side ('nothing should be further out to the right than
    # the mouse'): that thing the furthest that way
    t = re.sub(r"\bnothing (?:else )?(?:(?:should|must|can|may|will|shall|is|'s|to|ought to) )?"
               r"(?:be |go |stick out |sit |stand |poke out |end up )?(?:any )?(?:further|farther)"
               r"(?: out)? (?:to the |towards? the )?(left|right|back|front|forward)(?: side)?"
               r"(?: out)? than (the |my |your |our )([a-z]+(?: [a-z]+)?)\b",
               lambda m: f"{m.group(2)}{m.group(3)} further to the "
               f"{'forward' if m.group(1) == 'front' else m.group(1)} than anything else", t)
    # the table kept clear on one side of a thing ('keep the table to the left of my plate
    # completely clear', 'the desk in front of the lamp kept empty'): not anything there
    t = re.sub(r"\b(?:(?:keep|leave) )?(?:the |that )(?:table|desk|space|area|"
               r"spot|stretch|bit|part|surface|room)(?: of the (?:table|desk))? (?P<rel>to the "
               r"(?:left|right)(?:[ -]hand side)? of|(?:left|right) of|in front of|behind|in back "
               r"of) (?P<x>(?:the|my|our|your|his|her) [a-z]+(?: (?!(?:completely|totally|"
               r"entirely|fully|all|kept|left|be|should|nice|clear|empty|free|bare)\b)[a-z]+)?) "
               r"(?:should )?(?:be )?"
               r"(?:kept |left )?(?:completely |totally |entirely |fully |all |nice and )?(?:clear|"
               r"empty|free|bare)\b(?: of (?:things|stuff|anything|everything|clutter|objects)\b)?",
               r"not anything \g<rel> \g<x>", t)
    # nothing in a place by a thing ('nothing at all on the table straight in front of it',
    # 'nothing should go behind the lamp'): not anything there, a negation the grammar reads
    t = re.sub(r"\bnothing (?:at all |else |whatsoever )?(?:(?:on|of) the (?:table|desk) )?"
               r"(?=(?:(?:should|must|can|may|will) (?:be |go |sit |stand )?|is |goes |sits |"
               r"stands )?(?:(?:straight|directly|right|just) )?(?:in front of|behind|in back of|"
               r"on top of|under|next to|beside|to the (?:left|right) of)\b)", "not anything ", t)
    # a side of the thing against an edge unnamed ('its right end flush with the edge', 'with
    # its back pressed to the edge'): the thing against that edge
    t = re.sub(r"\b(?:with )?its (left|right|front|back)(?:[ -]hand)?(?: end| side| edge)? "
               r"(?:is |sits |right |up |just )*(flush (?:with|against|to)|touching|touches|"
               r"against|pressed (?:up )?(?:to|against)) the (?:table's |desk's )?edge\b",
               r"it \2 the \1 edge", t)
    # and with the edge named ('such that its front side is touching the front edge')
    t = re.sub(r"\bits (?:left|right|front|back)(?:[ -]hand)?(?: end| side| edge)? (?:is |sits "
               r"|right |up |just )*(flush (?:with|against|to)|touching|touches|against|pressed "
               r"(?:up )?(?:to|against)) (the (?:very )?(?:left|right|front|back|near|far)"
               r"(?:[ -]hand)? edge)\b", r"it \1 \2", t)
    # and before a place on it ('the big bottle in middle', 'medium on other side', 'at
    # left end'), not in a fixed phrase ('in front of', 'from left to right', 'end to end')
    t = re.sub(r"(?<![\w'])(?:(?P<from>left|right|front|back|side|end|top|bottom) )?(?P<p>in|at|"
               r"on|to|into|onto|by|near|towards?) (?=(?:middle|centre|center|other side|other end|"
               r"left|right|back|front|rear|far (?:left|right|end|side|edge|corner|back)|near "
               r"(?:side|end|edge)|end|corner|edge|side)\b)"
               r"(?!(?:left|right|front|back|side|end) to\b|(?:left|right)"
               r"(?:[ -]hand)? (?:hand|handed)\b|back (?:in|on|at|to|up|down|out|away)\b|"
               r"(?:left|right|back|front|side|end|edge|corner)(?:'s|s)\b)",
               lambda m: m.group(0) if (m.group("from") and m.group("p") in ("to", "by")) or (
                   m.group("p") == "in" and re.match(r"(?:front|back) of\b", t[m.end():])) or (
                   m.group("p") == "near" and re.search(r"\b(?:its|their|his|her|my|our|your|"
                                                       r"[a-z]+'s) $", t[:m.start()]))
               else m.group(0) + "the ", t)  # ('its near end': a side of it)
    # 'its' typed for 'it's' where no noun of its follows ('so its within 50cm', 'its family
    # style'); 'its own', 'its left' stay possessive
    t = re.sub(r"\bits (?=(?:within|on|in|at|next|near|beside|behind|too|not|so|really|just|"
               r"always|never|a|an|the|gonna|going|ok|okay|fine|better|easier|no|all|got|been|"
               r"family|nice|hard|hot|way)\b)(?!near (?:side|end|edge|corner|face)s?\b)",
               "it's ", t)
    # "'s" for 'has' before a verb of having to ('the cleanser's gotta live over there', 'the
    # lamp's got to go'): not a thing's own
    t = re.sub(r"(?<=[a-z])'s (?=(?:gotta|got to|got a|been|had)\b)", " has ", t)
    t = re.sub(r"[^a-z0-9\-' ,.;:!?]+", " ", t)
    return " " + re.sub(r"\s+", " ", t).strip() + " "


def _person(words: str) -> bool:
    """Is the last of ``words`` a word for a person ('my guest's right' is theirs, not a
    side of a thing)?"""
    from setitup.vocabulary import active

    said = words.split()[-1]
    people = active().people
    return any(said in ws or said.rstrip("s") in ws for ws in people.values())


def mentions(text: str, *words: str) -> bool:
    """Does ``text`` hold any of ``words`` as whole words?"""
    t = normalise(text)
    found = [w for w in words if re.search(r"\b" + re.escape(w) + r"(?:s|es)?\b", t)]
    if not found:  # a typo of a long keyword ('writting', 'homwork') still counts
        typed = set(re.findall(r"[a-z'\-]+", t))
        found = [x for w in words if len(w) >= 6 and " " not in w
                 for x in typed if len(x) >= 6 and _one_edit(w, x)][:1]
    seen = KEYWORDS_SEEN.get()
    if seen is not None and found:
        seen += found
    return bool(found)


def _one_edit(a: str, b: str) -> bool:
    """Are ``a`` and ``b`` one insertion, deletion, substitution or swap apart?"""
    if a == b or abs(len(a) - len(b)) > 1:
        return False
    if len(a) == len(b):
        diff = [i for i in range(len(a)) if a[i] != b[i]]
        return len(diff) == 1 or (len(diff) == 2 and diff[1] == diff[0] + 1
                                  and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]])
    short, long_ = sorted((a, b), key=len)
    return any(long_[:i] + long_[i + 1:] == short for i in range(len(long_)))
