"""Quantities in a request: "no more than 30cm from it", "at least 2 feet away", "about a
hand's width from the laptop", "within 4 inches of the left edge", "leave the first 400mm
from the front edge empty", "a metre and a half apart".

A measure is a number and a unit, or a rough measure ("a hand's width", "an arm's
length"), both from the vocabulary's ``measures`` (in metres; the table is in table units,
``setitup.robot.SCALE`` metres each). The words before or after it make it a limit ("no
more than", "at least") or a rough size ("about"); a bare "30cm from" is about that far,
and "a metre apart" or "30cm away" at least that far. What it
measures is the gap between a group of objects and what follows "from"/"of" (an object, or
a table edge), or between the group's own objects ("apart").

The wish it makes (kind ``distance``) compiles to the nearest qualitative relation the
library has (close by, away from, near an edge, the other half): the library has no
relation with a numeric argument. The number itself is checked on the layout by the wish's
predicate (``setitup.wishes``), so a layout that misses it is best-effort, not ok.
"""

from __future__ import annotations

import re

from setitup.planning.grammar import (
    COMPARED,
    MOVE_VERBS,
    Clause,
    Group,
    Wish,
    compared_direction,
    kind_of,
)
from setitup.robot import SCALE
from setitup.vocabulary import active

#: A table edge: 'the left edge', 'the far side', 'the front of the desk', 'my edge' (where
#: I sit: the near one), 'that edge' (the one said last before it, ``edge_said``).
_EDGE = (r"(?:(?:the |my |our )?(?P<edge>left|right|front|back|near|far)(?:[ -]hand)? "
         r"(?:edge|side)|(?:the )?(?P<of>left|right|front|back|far)(?:[ -]hand)? (?:end |edge "
         r"|side )?of (?:the|this|my|our) (?:\w+ )?(?:table|desk)|(?:the |my |our )?(?:table|desk)"
         r"'s (?P<poss>left|right|front|back|far)(?:[ -]hand)?(?: edge| side| end)?|(?P<mine>my|"
         r"our) (?:own )?"
         r"(?:edge|side|end)(?: of (?:the|this) (?:\w+ )?(?:table|desk))?|(?:the )?(?P<mine2>edge|"
         r"side) (?:nearest|closest(?: to)?|next to) (?:me|us)|(?:the |that |this )?"
         r"(?P<end>left|right)(?:[ -]hand)? end\b(?! of (?!(?:the|this|my|our) (?:\w+ )?(?:table|"
         r"desk)))|(?P<that>that|this|the same) (?:edge|side|end))")
#: An edge said before one 'that edge' points back to: 'the far right end ... that edge'.
_EDGE_BEFORE = (r"\b(?P<e>left|right|front|back|near|far)(?:[ -]hand)? (?:edge|side|end)\b")
#: Every edge at once: 'from every edge', 'in from all four edges of the desk', 'any side'.
EVERY_EDGE = (r"(?:every|each|any|all(?: (?:four|4|of the|the))?|the) (?:edges?|sides?|borders?)"
              r"(?: of the (?:\w+ )?(?:table|desk))?(?! (?:nearest|closest|next to|by|on) )")
#: A way a measure moves a thing: 'about 30cm to the right', '10 cm further left', 'a foot
#: back', '5 cm closer to me' (not 'to the right of' a thing: that is a place by it).
_MOVED_WAY = (r"\s*(?:further |farther |more |over )?(?:(?:to|toward|towards) (?:the |my |your )?)?"
              r"(?P<lr>left|right)(?:wards?)?\b(?!(?:[ -]hand)?(?: side| half| edge| end| corner)?"
              r" of\b)|\s*(?P<fb>forwards?|backwards?|back|closer(?: to (?:me|us))?|nearer(?: to "
              r"(?:me|us))?|away(?! from)|towards? (?:me|us))\b(?! of\b)")
#: A way said before the measure: 'back by about 20 cm', 'left a good 10 cm'.
_WAY_AHEAD = (r"\b(?:(?P<lr>left|right)(?:wards?)?|(?P<fb>forwards?|backwards?|back|closer|"
              r"nearer|away))\s+(?:by\s+)?(?:(?:about|around|roughly|some|just|a good|"
              r"approximately)\s+)?$")
#: The way each word of ``_MOVED_WAY`` names, as a ``shift`` says it.
_WAYS = {"forward": "forward", "forwards": "forward", "back": "away", "backward": "away",
         "backwards": "away", "away": "away", "closer": "closer", "nearer": "closer",
         "toward": "closer", "towards": "closer"}
#: Verbs that move a thing by a measure said after them: the verbs of moving a thing a way
#: (``grammar.MOVE_VERBS``) and those of bringing or setting it ('pull it 10 cm back', 'set it
#: a foot to the left'), which a bare way after them does not make a move.
_MOVE_VERB = r"\b(?:" + "|".join((*MOVE_VERBS, "pull", "pulled", "bring", "brought", "edge",
                                  "drag", "dragged", "take", "set", "put")) + r")\b"
#: The table's centre as a point things are kept from: 'the centre of the table', 'that very
#: center', 'the middle point of the desk'.
_CENTRE_POINT = (r"(?:the |that |this )?(?:very |exact |dead )?(?:centre|center|middle)(?: point| "
                 r"spot)?(?: of the (?:\w+ )?(?:table|desk))?\b")
#: A corner of the table as a point things are kept from: 'the back right corner', 'that
#: corner' (the one said last before it).
_CORNER_POINT = (r"(?:the |that |this )(?:(?P<fb>front|back|far|near)[ -]?(?P<lr>left|right)"
                 r"(?:[ -]hand)? )?corner(?: of the (?:\w+ )?(?:table|desk))?\b")


def _corner_said(m: re.Match, before: str) -> tuple[str, str] | None:
    """The (front/back, left/right) of a ``_CORNER_POINT`` match, or for 'that corner' of
    the last corner named in ``before``."""
    if m.group("fb"):
        return m.group("fb"), m.group("lr")
    said = re.findall(r"\b(front|back|far|near)[ -]?(left|right)(?:[ -]hand)? corner\b",
                      before)
    return said[-1] if said else None


#: No other thing within a measure of one: 'nothing closer than about 10 cm', 'nothing within
#: 5 centimetres of it', 'no one thing nearer than a hand to the plate'.
_NOTHING_WITHIN = (r"\b(?:nothing|no(?:thing)? (?:else|other things?|objects?|clutter))\s+"
                   r"(?:(?:any|at all|else)\s+)?(?:(?:can|could|should|will|would|may|must|is to|"
                   r"are to)\s+)?(?:(?:sit|sits|go|goes|be|stand|stands|lie|lies|stay|stays|is|"
                   r"are|placed|put|kept|left)\s+)?(?:(?:closer|nearer)\s+than|within)"
                   r"(?:\s+(?:about|around|roughly|some|approximately))?\s*$")
_NUMBER = r"\d+(?:\.\d+)?|a|an|one|two|three|four|five|six|seven|eight|nine|ten|half a|" \
          r"one and a half|a couple of|a couple|a few"


def edge_said(match: re.Match, before: str = "") -> str | None:
    """The edge an ``_EDGE`` match names ('near' for the speaker's own), or for 'that edge'
    the last one named in ``before`` (None when none was)."""
    if match.group("edge") or match.group("of") or match.group("poss") or match.group("end"):
        return match.group("edge") or match.group("of") or match.group("poss") or \
            match.group("end")
    if match.group("mine") or match.group("mine2"):
        return "near"
    said = list(re.finditer(_EDGE_BEFORE, before))
    return said[-1].group("e") if said else None


def _alt(words) -> str:
    return "|".join(re.escape(w) for w in sorted(words, key=len, reverse=True))


def measure_pattern() -> str:
    """A measure: a number and a unit ('30cm', 'two feet') or a rough one ('a hand')."""
    m = active().measures
    unit = _alt(m.get("units", {}))
    rough = _alt(m.get("rough", {}))
    # a body measure may be said as its width: 'a palm's width', 'two finger widths'
    width = r"(?:'s? (?:width|breadth)s?| (?:width|breadth)s?)?"
    # 'a good foot', 'a full metre': at least that much
    good = r"(?P<good>(?:good|full|solid|clear|whole) )?"
    return (r"\b(?P<rough>" + rough + r")\b|\b(?P<num>" + _NUMBER + r")\s*" + good
            + r"-?\s*(?P<unit>" + unit + r")" + width + r"\b(?!')")


def metres(match: re.Match) -> float | None:
    """The metres a measure match says."""
    m = active().measures
    half = re.match(r"\s+and a half\b", match.string[match.end():match.end() + 12])
    if match.group("rough"):  # 'a foot', 'a hand' (and 'a foot and a half': one and a half)
        rough = float(m["rough"][match.group("rough")])
        return rough * 1.5 if half and re.match(r"(?:a|an|one) ", match.group("rough")) \
            else rough
    num = match.group("num")
    value = {"a": 1.0, "an": 1.0, "one": 1.0, "half a": 0.5, "one and a half": 1.5,
             "a couple of": 2.0, "a couple": 2.0, "a few": 3.0}.get(num)
    if value is None:
        value = float(num) if re.fullmatch(r"[\d.]+", num) else float(
            active().numbers.get(num, 0) or 0)
    if match.group("unit") == "in" and not re.fullmatch(r"[\d.]+", num):
        return None  # 'one in front of it': not an inch
    unit = float(m["units"][match.group("unit")])
    if half:
        value += 0.5
    return value * unit if value else None


_AFTER = {"at_least": r"\s*(?:(?:and a half|away|apart)\s+)?(?:at least|or more|minimum)\b",
          "at_most": r"\s*(?:(?:away|apart)\s+)?(?:at most|or less|max(?:imum)?|tops)\b",
          "about": r"\s*(?:or so|or thereabouts|-?ish)\b"}


def _limit(before: str, after: str) -> tuple[str, int, int]:
    """'at_most', 'at_least' or 'about', and how many characters of ``before`` and
    ``after`` said it."""
    m = active().measures
    roughly = re.search(r"\b(?:" + _alt(m.get("about", [])) + r")\s*$", before)
    if roughly:  # 'within about 50cm', 'at least roughly a foot': the limit before the hedge
        kind, lead, _ = _limit(before[:roughly.start()], "")
        if kind != "about" and lead:
            return kind, len(before) - roughly.start() + lead, 0
    for kind in ("at_most", "at_least", "about"):  # 'no more than' before 'more than'
        said = re.search(r"\b(?:" + _alt(m.get(kind, [])) + r")\s*$", before)
        if said:
            return kind, len(before) - said.start(), 0
        late = re.match(_AFTER[kind], after) if kind in _AFTER else None
        if late:
            return kind, 0, late.end()
    if re.search(r"\b(?:apart|away|far)\b", before[-20:] + after[:12]):
        return "at_least", 0, 0  # 'a metre apart', 'keep it 30cm away'
    return "about", 0, 0  # 'the mug 30cm from the laptop


def _than(t: str, end: int, clause: Clause, groups: list[Group], subject: list[Group],
          objects: list[str], detail: dict, everything: list[str]) -> Wish | None:
    """'The mouse about 15 cm further back than the keyboard', 'one candle at least 30 cm
    further back than the other', 'roughly 10 cm closer to me than the right-hand one': a
    comparison by a measure, its object beyond the other that far (``beyond``, with the
    measure's limit); None where no comparison follows the measure."""
    said = re.match(r"\s+(?:" + COMPARED + r")\s+", t[end:clause.end])
    if said is None or not objects:
        return None
    at = end + said.end()
    other = re.match(r"(?:the )?other(?: one)?\b", t[at:clause.end])
    one = re.match(r"(?:the )?(?:left|right|front|back|near|far)(?:[ -]hand(?:ed)?)? one\b",
                   t[at:clause.end])
    kin = [n for n in everything if objects and n not in objects
           and kind_of(n) == kind_of(objects[0])]
    ref = next((g for g in groups if g.start >= at and g.start - at <= 12), None)
    if (other or one) and len(objects) == 2:  # 'one candle ... further back than the other',
        # 'the left-hand candle ... closer than the right-hand one': one of the two
        objects, targets, stop = objects[:1], objects[1:], at + (other or one).end()
    elif one and len(objects) == 1 and len(kin) == 1:  # 'the left-hand candle ... than the
        targets, stop = kin, at + one.end()  # right-hand one': the other of the two
    elif ref is not None and re.fullmatch(r"(?:(?:the|my|our|that|this|her|his) )?",
                                          t[at:ref.start]):
        targets, stop = [n for n in ref.objects if n not in objects], ref.end
        if not targets:
            return None
    else:
        return None
    way = compared_direction(said.groupdict())
    way = {"closer": "front", "farther": "back"}.get(way, way)  # ('closer to me': nearer my
    # edge, by the measure)
    if way is None:
        return None
    first = subject[0].start if subject else clause.start
    return Wish("beyond", list(objects), t[first:stop].strip(), (first, stop),
                targets=targets, detail={**detail, "dir": way})


#: Wishes that put a thing on a side of another: a gap measured between the two is then
#: judged only, the side said by them.
_SIDE_KINDS = ("left", "right", "front", "behind", "next", "beyond")


def sides_said_elsewhere(wishes: list[Wish]) -> None:
    """'The glass behind my plate, about 5 cm between the back of the plate and the front of
    the glass': a gap between two things another wish already puts on a side of each other
    asks no side of its own (``sides_said``: judged and pulled, not a beside relation)."""
    for w in wishes:
        if w.kind != "distance" or not w.targets or w.detail.get("edge") or w.negated:
            continue
        pairs = {frozenset((x, y)) for x in w.objects for y in w.targets if x != y}
        if pairs and all(any(v.kind in _SIDE_KINDS and not v.negated and pair <= {
                *v.objects, *v.targets} for v in wishes if v is not w) for pair in pairs):
            w.detail["sides_said"] = True


def read_measures(t: str, clause: Clause, groups: list[Group], earlier: list[Wish],
                  everything: list[str] = ()) -> list[Wish]:
    """The distance wishes of one clause (``everything``: the scene's objects, what 'nothing
    within 5 cm of it' keeps away)."""
    text = t[clause.start:clause.end]
    out = []
    for m in re.finditer(measure_pattern(), text):
        value = metres(m)
        if not value:
            continue
        start, end = clause.start + m.start(), clause.start + m.end()
        before, after = t[clause.start:start], t[end:clause.end]
        limit, lead, trail = _limit(before[-40:], after)
        said_before = out[-1].detail if out and re.fullmatch(
            r"\s*,?\s*(?:and|&|or|but also|plus)?\s*", t[out[-1].span[1]:start]) else {}
        if limit == "about" and not lead and not trail and not re.search(
                r"\b(?:" + _alt(active().measures.get("about", [])) + r")\s*$", before):
            # 'at least a foot from the keyboard and a foot from the mouse': the same limit
            limit = next((k for k in ("at_least", "at_most") if k in said_before), limit)
        if m.group("good") and limit == "about":
            limit = "at_least"  # 'a good foot away'
        start, end = start - lead, end + trail
        after = t[end:clause.end]
        if limit == "about" and re.match(
                r"\s*of\s+(?:free |clear |empty |open )?(?:space|room|clearance|gap|air)\b", after):
            limit = "at_least"  # 'give it a hand or so of clear space': room left, at least
        tail = re.match(r"\s*(?:away|apart|off)\b", after)
        if tail and not re.match(r"\s*(?:away|apart|off)\s+(?:from|of)\b", after):
            end += tail.end()
            after = t[end:clause.end]
        units = value / SCALE
        detail = {"said": m.group(0), limit: round(units, 4), "metres": round(value, 4)}
        inside = [g for g in groups if clause.start <= g.start < clause.end]
        subject = [g for g in inside if g.end <= start]
        refs = [g for g in inside if g.start >= end]
        edge = re.search(r"^[\w\s']*?\b(?:from|of|off|to|by)\s+" + _EDGE, after)
        every = re.match(r"(?:\s+(?:in|inside|inwards?|away|back|clear))?\s+(?:from|of|off)\s+"
                         + EVERY_EDGE, after)
        room = re.search(_NOTHING_WITHIN, before)
        # '3 fingers of space all round'
        around = re.match(r"\s+of\s+(?:free\s+|clear\s+|empty\s+|bare\s+|open\s+)?(?:space|room|"
                          r"clearance|gap|table|desk|surface|air)\s+(?:all\s+)?(?:the\s+way\s+)?"
                          r"(?:round|around)\b", after)
        zone = re.search(_EDGE, before) if re.search(r"\b(?:empty|clear|free)\b", after) else None
        strip = re.match(r"\s+(?:wide |deep )?(?:strip|band|margin|border|zone|stretch|area)\s+"
                         r"(?:along|by|at|next to|beside|on|in from)\s+" + _EDGE, after)
        if strip and re.search(r"\b(?:empty|clear|free|bare)\b", after):  # 'a 20 cm strip
            zone = strip  # along the front edge totally clear': that edge's strip
        last = next((w for w in reversed(earlier) if not w.detail.get("whole_table")), None)
        objects = (subject[0].objects if subject else last.detail.get("apiece", last.objects)
                   if last else [])  # ('one on its left, one on its right, no more than a
        # hand from it': each of the two, at the sides said)
        if not subject and last is not None and last.detail.get("apiece"):
            detail["sides_said"] = True
        if not objects and re.match(r"\s*(?:(?:so|and|then|that) )?(?:it's|it is|they're|they "
                                    r"are)\b", text):  # '... so it's within 50cm of me'
            named = [g for g in groups if g.end <= clause.start and g.objects != everything]
            objects = list(named[-1].objects) if named else []
            start = clause.start + len(text) - len(text.lstrip())
        elif not objects and not zone:  # 'could it be pushed back - a good 15 cm in from the
            # front edge': what the sentence spoke of before
            sentence = _sentence_start(t, clause.start)
            named = [g for g in groups if sentence <= g.start and g.end <= clause.start
                     and (g.objects != everything or not _ALL_WORD.fullmatch(g.text))]
            objects = list(named[-1].objects) if named else []
        than = _than(t, end, clause, groups, subject, objects, detail, list(everything))
        if than is not None:  # 'the mouse about 15 cm further back than the keyboard'
            out.append(than)
            continue
        stop = end
        way = re.match(_MOVED_WAY, after)
        ahead = re.search(_WAY_AHEAD, t[clause.start:start]) if not way else None
        if (way or ahead) and objects and re.search(_MOVE_VERB, t[_sentence_start(
                t, clause.start):start]):
            # 'slide my whole setting about 30cm to the right', 'shift the vase back by about
            # 20 cm': moved that far that way
            first = subject[0].start if subject else start
            stop = end + way.end() if way else end
            way = way or ahead
            said = way.group("lr") or way.group("fb")
            out.append(Wish("shift", list(objects), t[first:stop].strip(), (first, stop),
                            detail={**detail, "dir": said if said in ("left", "right") else
                                    _WAYS.get(said.split()[0], "forward")}))
            continue
        offset = _offset(t, end, clause, refs, objects, detail)
        if offset is not None:  # 'about 25 centimeters left of center', '4 inches left of
            out.append(offset)  # the screen's centre'
            continue
        if room and every and not subject:  # 'nothing within 10 cm of any edge': everything
            objects, start = list(everything), clause.start + room.start()  # clear of them
        if every and objects:  # 'at least a foot in from every edge': clear of all four
            first = subject[0].start if subject else start
            stop = end + every.end()
            stop += _limit_after(t[stop:clause.end])
            out.append(Wish("clear_edges", list(objects), t[first:stop].strip(), (first, stop),
                            detail={"said": m.group(0), "at_least": round(units, 4),
                                    "metres": round(value, 4)}))
            continue
        if room and edge and not subject:  # 'nothing within 15 cm of that left end': the
            # strip along it kept clear
            detail.update({"edge": edge_said(edge, t[:start]), "at_least": round(units, 4)})
            detail.pop("at_most", None)
            detail.pop("about", None)
            stop = end + edge.end()
            first = clause.start + room.start()
            out.append(Wish("distance", list(everything), t[first:stop].strip(), (first, stop),
                            detail={**detail, "whole_table": True}))
            continue
        if room or around:  # 'nothing within 5 centimetres of it': room round one thing
            wish = _room_round(t, clause, groups, earlier, everything,
                               clause.start + room.start() if room else start,
                               end + (around.end() if around else 0), {
                                   "said": m.group(0), "at_least": round(units, 4),
                                   "metres": round(value, 4)})
            if wish is not None:
                out.append(wish)
                continue
        if last is not None and last.kind == "clear_edges" and not refs and not subject and \
                re.match(r"\s+in\b", after):  # '... from all four edges. 10 cm in, minimum'
            stop = end + re.match(r"\s+in\b", after).end()
            stop += _limit_after(t[stop:clause.end + 12])
            out.append(Wish("clear_edges", list(last.objects), t[start:stop].strip(),
                            (start, stop), detail={"said": m.group(0), "at_least": round(
                                units, 4), "metres": round(value, 4)}))
            continue
        if zone or (edge and not objects):  # 'leave the first 40cm ... empty'
            which = edge_said(zone or edge, t[:start])
            kept = list(everything) or sorted({n for g in groups for n in g.objects}) or objects
            detail.update({"edge": which, "at_least": round(units, 4)})
            detail.pop("at_most", None)
            detail.pop("about", None)
            out.append(Wish("distance", kept, text.strip(), (clause.start, clause.end),
                            detail={**detail, "whole_table": True}))
            continue
        gap = re.match(r"\s*(?:(?:of )?(?:space|room|gap|clearance|distance) )?between\s+"
                       r"(?P<each>(?:each|every one|all) of\s+)?", after)
        to_edge = re.match(r"\s*and\s+" + _EDGE, t[refs[0].end:clause.end]) if gap and refs \
            else None
        hedged = limit == "about" and (lead or trail)  # 'about' said, not only assumed
        if to_edge:  # 'about 4 inches between the mirror and the back edge': from that edge
            if limit == "about" and not hedged and re.search(
                    r"\b(?:leave|keep|give|have|want|need)\b", before):
                detail["at_least"] = detail.pop("about")
            detail["edge"] = edge_said(to_edge, t[:refs[0].end])
            stop = refs[0].end + to_edge.end()
            out.append(Wish("distance", list(refs[0].objects), t[start:stop].strip(),
                            (start, stop), detail=detail))
            continue
        if gap and refs:  # 'leave a hand's width between the fork and the plate': a gap
            if limit == "about" and not hedged and re.search(
                    r"\b(?:leave|keep|give|have|want|need)\b", before):
                detail["at_least"] = detail.pop("about")  # a gap left is at least that
            pair = [n for g in refs[:2] for n in g.objects]
            if len(pair) < 2 and re.match(r"(?:them|they|the two)\b", t[refs[0].start:]):
                # 'minimum 10 cm space between them': the two things spoken of just before
                named: list[str] = []
                for g in reversed([g for g in groups if g.end <= refs[0].start]):
                    if g.objects != everything and len(g.objects) == 1 \
                            and g.objects[0] not in named:
                        named.append(g.objects[0])
                pair = named[:2] if len(named) >= 2 else pair
            if gap.group("each") or (len(refs[0].objects) > 2):  # 'between each of the'
                objects, targets = list(refs[0].objects), []
                detail["apart"] = True
            elif len(pair) >= 2:
                objects, targets = pair[:1], pair[1:2]
            else:
                continue
            first, stop = start, (refs[1] if len(refs) > 1 and len(refs[0].objects) < 2
                                  else refs[0]).end
            asked = re.search(r"\b(?:(?:can|could|would|will) (?:u|you|we) (?:please )?|please )?"
                              r"(?:leave|keep|give|put|make|have|want|need)\s+(?:a|an|some|the)?"
                              r"\s*(?:(?:little|small|bit of a|decent|clear|proper) )?(?:gap|"
                              r"space|room|distance)\s+(?:of\s+)?(?:like\s+)?$", t[:start])
            if asked:  # 'can u leave a gap of like 15cm between ...': the asking too
                first = asked.start()
            out.append(Wish("distance", objects, t[first:stop].strip(), (first, stop),
                            targets=targets, detail=detail))
            continue
        person = re.match(r"\s*(?:(?:away|clear|well clear|back)\s+)?(?:from|of|to)\s+(?P<who>me|"
                          r"us|my (?:chair|seat|place|spot|stool)|where (?:i|we)(?: sit| am "
                          r"sitting|'m sitting| are sitting|'re sitting| sit down| am| usually "
                          r"sit|'m sat| am sat))\b", after)
        if person and objects:  # 'within about 50cm of me': the centre's distance from my seat
            stop = end + person.end()
            first = subject[0].start if subject else start
            out.append(Wish("distance", list(objects), t[first:stop].strip(), (first, stop),
                            people=["speaker"], detail={**detail, "person": True}))
            continue
        centre = re.match(r"\s*(?:(?:away|clear|back)\s+)?(?:from|of|off)\s+" + _CENTRE_POINT,
                          after)
        if centre and objects and "at_most" not in detail:  # 'a foot or more clear of the
            stop = end + centre.end()  # very centre': each footprint that far from the point
            first = subject[0].start if subject else start
            out.append(Wish("distance", list(objects), t[first:stop].strip(), (first, stop),
                            detail={**detail, "point": "centre"}))
            continue
        corner = re.match(r"\s*(?:(?:away|clear|back)\s+)?(?:from|of|off)\s+" + _CORNER_POINT,
                          after)
        said = _corner_said(corner, t[:end]) if corner else None
        if said and objects and "at_most" not in detail:  # 'at least 30 cm from that
            stop = end + corner.end()  # corner': each footprint that far from its point
            first = subject[0].start if subject else start
            out.append(Wish("distance", list(objects), t[first:stop].strip(), (first, stop),
                            detail={**detail, "point": "corner", "fb": said[0],
                                    "lr": said[1]}))
            continue
        if edge and edge_said(edge, t[:end]):
            detail["edge"] = edge_said(edge, t[:end])
            stop = _limit_late(t, end + edge.end(), detail)
            targets: list[str] = []
        elif (re.match(r"\s*(?:(?:away|clear|wide)\s+)?(?:from|of|off)\b", after) and refs) or (
                refs and re.search(r"\b(?:closer|nearer)\s+than\s*$", before) and re.match(
                    r"\s*to\b(?!\s+the\s+(?:left|right|front|back)\b)", after)):
            # ('no closer than a hand's width to the lipstick')
            # ('30 cm clear of the mouse')
            targets = [n for n in refs[0].objects if n not in objects]
            if not targets and len(objects) > len(refs[0].objects):  # 'my whole setting
                targets = list(refs[0].objects)  # within 4 inches of the plate': the rest
                objects = [n for n in objects if n not in targets]  # of it, from the plate
            stop = refs[0].end
        elif re.search(r"\bapart\b", t[max(clause.start, start - 30):end + 8]):
            targets = []
            detail["apart"] = True
        elif last is not None and last.targets and set(last.objects) & set(objects or
                                                                          last.objects):
            targets = list(last.targets)  # 'far from it, at least 2 feet away'
        else:
            continue
        if not objects:
            continue
        first = subject[0].start if subject else start
        out.append(Wish("distance", list(objects), t[first:stop].strip(), (first, stop),
                        targets=targets, detail=detail))
    return out


#: A side of a centre a measure says an offset to: 'left of center', 'to the right of the
#: middle of the desk', 'left of the screen's centre', 'behind the centre line'.
_OFFSET = (r"\s*(?:over )?(?:to the )?(?P<side>left|right|behind|in front|forward|back)(?:[ -]hand "
           r"side)?\s+(?:of|from)\s+(?:the |my |our )?(?:(?P<mid>cent(?:re|er)|middle|mid ?point|"
           r"cent(?:re|er) ?line|middle line)(?: of the (?:\w+ )?(?:table|desk))?\b)?")
#: What follows a thing that makes a measure from its centre, not from its side.
_ITS_CENTRE = r"(?:'s|s') (?:cent(?:re|er)|middle|mid ?point|cent(?:re|er) ?line)\b"


#: A group word for everything on the table (not a group that happens to be all of it, like
#: 'my whole place setting' with nothing else laid).
_ALL_WORD = re.compile(r"(?:everything|anything|all|it all|the lot|nothing|the rest)(?: else)?")


def _offset(t: str, end: int, clause: Clause, refs: list[Group], objects: list[str],
            detail: dict) -> Wish | None:
    """'about 25 centimeters left of center': the objects' centre that far to that side of
    the table's centre, as the speaker sees it; '4 inches left of the screen's centre': of
    that thing's centre. (Said of a thing's side, '10 cm left of the plate', it is a gap,
    not an offset: None here.)"""
    m = re.match(_OFFSET, t[end:clause.end])
    if m is None or not objects:
        return None
    stop = end + m.end()
    targets: list[str] = []
    # the thing measured from: 'of the big mirror's middle', 'the middle of my plate'
    ref = next((g for g in refs if g.start >= stop and re.fullmatch(
        r"\s*(?:of\s+)?(?:(?:the|my|our|your|his|her)\s+)?(?:[a-z]+\s+)?", t[stop:g.start])),
        None)
    its = re.match(_ITS_CENTRE, t[ref.end:clause.end]) if ref is not None and not m.group(
        "mid") else None
    if m.group("mid") and ref is not None and re.match(r"\s*of\b", t[stop:ref.start]):
        its = re.match(r"", t[ref.end:])  # 'the middle of my plate'
    if its is not None:
        targets, stop = [n for n in ref.objects if n not in objects][:1], ref.end + its.end()
        if not targets:
            return None
    elif not m.group("mid"):
        return None
    side = {"in front": "front", "forward": "front", "behind": "back"}.get(m.group("side"),
                                                                            m.group("side"))
    first = _sentence_start(t, clause.start) if not objects else clause.start
    said = {k: v for k, v in detail.items() if k in ("at_most", "at_least", "about", "said",
                                                     "metres")}
    return Wish("offset", list(objects), t[clause.start:stop].strip(), (first, stop),
                targets=targets, detail={**said, "side": side})


def _sentence_start(t: str, at: int) -> int:
    """Where the sentence holding ``at`` starts (after the last '.', '!' or '?' before it)."""
    return max(t.rfind(c, 0, at) for c in ".!?") + 1


def _limit_late(t: str, stop: int, detail: dict) -> int:
    """Where a wish ends when its limit comes after what it is from ('a good 15 cm in from
    the front edge, at least'): the limit moved into ``detail``."""
    late = re.match(r"\s*,?\s*(?:(?P<least>at least|at the least|minimum|or more)|(?P<most>at "
                    r"most|at the most|maximum|max|tops|or less))\b", t[stop:])
    if not late:
        return stop
    value = next(detail.pop(k) for k in ("about", "at_least", "at_most") if k in detail)
    detail.pop("about", None)
    detail["at_least" if late.group("least") else "at_most"] = value
    return stop + late.end()


def _limit_after(rest: str) -> int:
    """How much of ``rest`` a limit said after a measure takes (', minimum', 'at least')."""
    said = re.match(r"\s*,?\s*(?:at (?:the very )?(?:least|most)|or (?:more|less)|minimum|min|"
                    r"max(?:imum)?|tops)\b", rest)
    return said.end() if said else 0


def _room_round(t: str, clause: Clause, groups: list[Group], earlier: list[Wish],
                everything: list[str], first: int, end: int, detail: dict) -> Wish | None:
    """'(room round the plate -) nothing closer than about 10 cm on any side', 'nothing
    within 5 centimetres of it': every other thing at least that far from one. The one is
    named after the measure ('of it', 'to the plate'), else the last thing named before it
    in the sentence, else the last wish's."""
    after = t[end:clause.end]
    of = re.match(r"\s*(?:of|to|from|round|around)\s+(?:(?:the|my|our|your|that|this)\s+)?",
                  after)
    if of is None and re.search(r"\b(?:round|around)\s*$", t[first:end]):
        # '15 cm of bare table all round the glass'
        of = re.match(r"\s*(?:(?:the|my|our|your|that|this)\s+)?", after)
    bare = re.match(r"\s*(?:(?:of|to|from|round|around)\s+)?", after)  # a determiner kept
    named = next((g for g in groups if of and g.start in (end + of.end(), end + bare.end())),
                 None)
    sentence = max(t.rfind(c, 0, first) for c in ".!?") + 1
    before = [g for g in groups if sentence <= g.start and g.end <= first]
    objects = (named.objects if named else before[-1].objects if before
               else earlier[-1].objects if earlier else [])
    if not objects:
        return None
    stop = named.end if named else end
    tail = re.match(r"\s*,?\s*(?:(?:on|from) (?:any|every|each|all|either) sides?|all (?:the way )?"
                    r"(?:round|around)(?: (?:it|them))?|(?:round|around) (?:it|them))\b",
                    t[stop:clause.end])
    stop += tail.end() if tail else 0
    start = min(first, before[-1].start if before and not named else first)
    others = [n for n in everything if n not in objects]
    return Wish("distance", list(objects), t[start:stop].strip(), (start, stop),
                targets=others, detail={**detail, "round": True})


#: Room left between two things: 'leave room between the keyboard and the laptop', 'keep a
#: gap between A and B'; its size said there or in the clause right after it ('- at least as
#: deep as the keyboard itself', 'at least 10cm').
_ROOM = (r"\b(?:leave|keep|give|make|have|want|need)\s+(?:some |a |a bit of |a little |enough |"
         r"a clear |a decent |plenty of )?(?:room|space|gap|clearance|clear space)\s+between\s+")
#: A size said by another thing's: 'at least as deep as the keyboard itself'.
_AS_BIG = (r"(?P<lim>(?:at least|no less than|about|roughly|at most|no more than) )?as "
           r"(?P<dim>deep|wide|long|big|broad|far)(?: again)? as\s+")


def read_room_between(t: str, clauses: list[Clause], groups: list[Group],
                      dims: dict[str, tuple[float, float]]) -> list[Wish]:
    """Gaps left between two things, sized by a measure, by another thing's size, or, said
    with no size, at least ``NEAR`` (what 'room' takes to be of use)."""
    from setitup.wishes import NEAR

    out = []
    for i, clause in enumerate(clauses):
        room = re.search(_ROOM, t[clause.start:clause.end])
        if not room:
            continue
        at = clause.start + room.end()
        refs = [g for g in groups if at <= g.start < clause.end]
        pair = [n for g in refs[:2] for n in g.objects][:2]
        if len(pair) < 2:
            continue
        stop = (refs[1] if len(refs[0].objects) < 2 and len(refs) > 1 else refs[0]).end
        detail: dict = {"said": "room", "at_least": NEAR}
        span_end = stop
        spans = [(stop, clause.end)] + ([(clauses[i + 1].start, clauses[i + 1].end)]
                                         if i + 1 < len(clauses) else [])
        for base, last in spans:  # its size: in this clause, after the two, or the next one
            big = re.search(_AS_BIG, t[base:last])
            if big:
                named = [g for g in groups if base + big.end() <= g.start < base + big.end() + 12]
                if named:
                    w, d = dims.get(named[0].objects[0], (0.0, 0.0))
                    size = {"deep": d, "wide": w, "long": max(w, d), "big": max(w, d),
                            "broad": w, "far": max(w, d)}[big.group("dim")]
                    limit = {"at most": "at_most", "no more than": "at_most", "about": "about",
                             "roughly": "about"}.get((big.group("lim") or "").strip(),
                                                     "at_least")
                    detail = {"said": big.group(0).strip() + " " + named[0].text,
                              limit: round(size, 4)}
                    tail = re.match(r"\s*(?:itself|themselves|is)\b", t[named[0].end:])
                    span_end = named[0].end + (tail.end() if tail else 0)
                    break
        out.append(Wish("distance", pair[:1], t[clause.start + room.start():span_end].strip(),
                        (clause.start + room.start(), span_end), targets=pair[1:],
                        detail=detail))
    return out


#: A part of the table itself, sized, that things are kept off: 'a round glass window in
#: the middle, about 30 cm across', 'a cable grommet, a hole about 8 cm across'.
_FEATURES = (r"hole|holes|window|grommet|cut-?out|inlay|inset|opening|stain|burn|scorch mark|"
             r"ring mark|dent|socket|hatch|panel")
#: A later sentence keeping things off such a part: 'make sure nothing sits over that
#: window', 'please don't put anything over the centre of the desk'.
_NOTHING_OVER = (r"\s*[,.;!?]?\s*[^.!?]{0,60}?\b(?:nothing|not anything|(?:don't|do not|never)"
                 r"\s+(?:put|place|set|stand|leave|have)\s+anything)\s+(?:[\w']+\s+){0,2}?(?:over|"
                 r"on top of|on|across|covering|covers|in)\s+(?:it|that|this|the)\b[^.!?]*")
#: A patch of the table asked to be kept clear: 'an empty bit', 'a strip ... clear', 'a clear
#: space'; its size said in the same sentence ('at least 50cm across and 30cm deep', 'about
#: 60 cm long and 20 cm deep', 'about 40 cm square').
_PATCH = (r"\b(?:(?P<verb>keep|leave|clear|give me|make|need|want|have)\s+(?:\w+\s+){0,2}?)?(?:an? "
          r"|some |the )?(?P<clear>(?:empty|clear|free|bare|open)\s+)?(?:(?:round|square|little|"
          r"small|glass|cable|wooden|brass)\s+){0,2}(?:bit|patch|space|area|"
          r"spot|strip|square|rectangle|zone|stretch|section|band|lane|runner|" + _FEATURES
          + r")\b(?:\s+of\s+"
          r"(?:the\s+)?(?:\w+\s+)?"
          r"(?:table|desk))?")
_PATCH_AT = (r"\b(?:(?:in|at|into) the (?:very |dead |exact )?(?P<c>centre|center|middle)|"
             r"along (?:the |my )?"
             r"(?P<e>front|back|near|far)(?: edge| side)?(?! of (?!the (?:\w+ )?(?:table|desk)))|"
             r"at the (?P<e2>front|back)\b|in front of (?P<me>me|us)|(?:(?:at|on) the|along "
             r"(?:the |my )?)(?P<lr>left|right)(?:[ -]hand)? (?:end|edge|side))")
_DIMENSION = r"\s*(?P<dim>across|wide|long|deep|square|by|x)\b"


#: A corner of the table said with a size, kept clear: 'there's a crack in the front right
#: corner of the desk, roughly a foot square. leave it clear'.
_CORNER_PATCH = (r"\b(?:in|at|on|by) the (?P<fb>front|back)[ -]?(?P<lr>left|right)(?:[ -]hand)? "
                 r"corner(?: of the (?:\w+ )?(?:table|desk))?(?=[^.!?]*\b(?:square|across|wide|"
                 r"deep|by)\b)")
_CORNER_PATCH_RE = re.compile(_CORNER_PATCH)

#: What keeps things off a patch said just before: '(,) and keep everything off it', '. Please
#: keep both our settings completely off it'.
_OFF_IT = (r"\s*[,.;!?]?\s*(?:and\s+)?(?:please\s+)?(?:(?:keep|leave|get)\s+(?:[\w']+\s+){0,4}?"
           r"(?:completely\s+|well\s+|totally\s+)?off(?: of)?\s+it\b|(?:keep|leave)\s+(?:it|that|"
           r"that (?:corner|bit|spot|area))\s+(?:completely\s+)?(?:clear|free|empty|bare)\b)")


def read_patch(t: str, everything: list[str], groups: list | None = None) -> list[Wish]:
    """Patches kept clear with their size (``clear_region``, region ``patch``, judged and
    pulled: ``wishes._patch``): 'i need an empty bit in the centre of the desk, at least
    50cm across and 30cm deep, nothing in it', 'keep a strip along the front edge clear -
    about 60 cm long and 20 cm deep'. The first size is across the table (or both, said
    'square' or alone), the second front to back; 'deep' says front to back. A strip or band
    said with one size runs the whole table ('a strip about 20 cm deep along the front', 'a
    band 40 cm wide running front to back down the middle', 'a runner 50 cm wide along the
    centre, end to end'); 'keep the creams out of a strip ...' keeps those things out."""
    out: list[Wish] = []
    for sentence in re.finditer(r"[^.!?]+", t):
        text, base = sentence.group(0), sentence.start()
        area = _CORNER_PATCH_RE.search(text) or re.search(_PATCH, text)
        if area is None:
            continue
        # 'there's a runner 50 cm wide along the centre ... Please keep our settings off it.'
        later = re.match(_OFF_IT, t[sentence.end():]) or (re.match(
            _NOTHING_OVER, t[sentence.end():]) if re.search(_FEATURES, area.group(0)) else None)
        if later:
            text = text + t[sentence.end():sentence.end() + later.end()]
        rest = text[area.end():]
        said = area.groupdict()
        kept = said.get("clear") or said.get("verb") == "clear" or re.search(
            r"\b(?:clear|free|empty|bare)\b|nothing (?:at all )?(?:in|on) it|\boff (?:of )?it\b",
            rest) or (later is not None and later.re.pattern == _NOTHING_OVER) or \
            re.search(r"\bout of (?:an? |the |this |that )?(?:\w+\s+){0,2}$", text[:area.start()])
        sizes = []
        for m in re.finditer(measure_pattern(), rest):
            value = metres(m)
            dim = re.match(_DIMENSION, rest[m.end():])
            if value:
                sizes.append((value / SCALE, dim.group("dim") if dim else None,
                              m.end() + (dim.end() if dim else 0)))
        if not kept or not sizes:
            continue
        width = depth = None
        for i, (units, dim, _end) in enumerate(sizes[:2]):
            if dim == "square" or (len(sizes) == 1 and dim in (None, "by", "x")):
                width = depth = units
            elif dim == "deep" or (dim is None and i == 1) or (i == 1 and sizes[0][1] in (
                    "by", "x")):
                depth = units
            else:
                width = units
        where = re.search(_PATCH_AT, text)
        at = "centre"
        that = re.search(r"\b(?:in|at|into|of) (?:that|this|the same) corner\b", text)
        named = list(re.finditer(r"\b(?P<fb>front|back|far|near)[ -]?(?P<lr>left|right)(?:[ -]"
                                 r"hand)? corner\b", t[:base + area.start()])) if that else []
        if area.re is _CORNER_PATCH_RE:  # 'a crack in the front right corner, a foot square'
            where, at = None, f"{area.group('fb')}_{area.group('lr')}"
        elif named:  # 'I rest it in the front right corner ... a patch ... in that corner'
            fb = {"far": "back", "near": "front"}.get(named[-1].group("fb"),
                                                      named[-1].group("fb"))
            where, at = None, f"{fb}_{named[-1].group('lr')}"
        elif where is not None:
            at = ("front" if where.group("me") else where.group("lr") or {
                "near": "front", "far": "back"}.get(where.group("e") or "", where.group("e")
                                                    or where.group("e2")) or "centre")
        whole = None
        one = (width is None) != (depth is None)
        if re.search(r"\b(?:strip|band|stretch|lane|runner)\b", area.group(0)) and one and \
                where is not None and at != "centre":
            # 'a strip about 20 cm deep along the front': one size said, the strip runs the
            # whole edge
            whole = "length" if at in ("front", "back") else "depth"
        elif re.search(r"\b(?:strip|band|lane|runner)\b", area.group(0)) and one:
            runs = re.search(r"\b(?P<d>front to back|back to front|(?:straight )?up the (?:middle|"
                             r"centre|center))\b|\b(?P<l>end to end|left to right|side to side|"
                             r"along the (?:centre|center|middle)|down the (?:middle|centre|"
                             r"center))\b", text)
            if runs is not None:  # a band across the middle: the size said is its width
                at, whole = "centre", "depth" if runs.group("d") else "length"
                size = width if width is not None else depth
                width, depth = (size, None) if whole == "depth" else (None, size)
        width = width if width is not None else depth
        depth = depth if depth is not None else width
        stop = area.end() + max(end for *_s, end in sizes[:2])
        tail = re.search(r"(?:\s*[,;:-]+\s*|\s+)(?:with )?nothing (?:at all )?(?:in|on) it\b|\s+"
                         r"(?:clear|free|empty)\b(?:\s*[,;:-]+\s*(?:and )?nothing (?:at all )?"
                         r"(?:should|must|can|is to|to)? ?(?:be )?(?:kept|put|placed|left|go|goes|"
                         r"sit|sits|stand|stands)?\s*(?:there|in it|on it)\b)?", text[stop:])
        if tail:
            stop += tail.end()
        runs = (r"(?:,?\s+(?:running |going |that runs )?(?:front to back|back to front|end to "
                r"end|left to right|side to side))?")
        after = re.match(r"(?:\s+" + _PATCH_AT + r"(?: of the (?:\w+ )?(?:table|desk))?)?(?:\s+for "
                         r"(?:(?:my|our|the|a|an|some) \w+|\w+ing))?" + runs + r"(?:,?\s+(?:down|"
                         r"along) the (?:middle|centre|center)(?: of the (?:\w+ )?(?:table|"
                         r"desk))?)?" + runs, text[stop:])
        stop += after.end()
        off = re.match(r"[\w ,']*?" + _OFF_IT, text[stop:]) if re.search(_OFF_IT, text[stop:]) \
            else None
        if off:  # ', and keep everything off it'
            stop += off.end()
        start = area.start()
        kept_out = re.search(r"\b(?:keep|keeping|leave|move|put|get)\s+(?P<what>.+?)\s+out of\s+"
                             r"(?:an? |the |this |that )?(?:\w+\s+){0,2}$", text[:area.start()])
        objects = list(everything)
        ends = re.search(r"\bfrom (?:the |my )?(?P<a>[a-z]+(?: [a-z]+)?) to (?:the |my )?"
                         r"(?P<b>[a-z]+(?: [a-z]+)?)\b", text[area.start():stop])
        if ends is not None and groups:  # 'a strip up the middle from keyboard to monitor':
            a = base + area.start() + ends.start("a")  # the two it runs between are its ends,
            named = [n for g in groups if a <= g.start < base + area.start() + ends.end("b")
                     for n in g.objects]  # not in it
            objects = [n for n in objects if n not in named] if len(named) >= 2 else objects
        if kept_out is not None and groups:  # 'keep the moisturiser, cleanser and serum out of
            # a strip ...': those things only
            a, b = base + kept_out.start("what"), base + kept_out.end("what")
            named = [n for g in groups if a <= g.start < b for n in g.objects]
            objects = list(dict.fromkeys(named)) or objects
            start = kept_out.start()
        detail = {"region": "patch", "at": at, "width": round(width, 4),
                  "depth": round(depth, 4), **({"whole": whole} if whole else {}),
                  **({"fixed": True} if re.search(_FEATURES, area.group(0)) else {}),
                  "said": " by ".join(text[area.end():][m.start():m.end()] for m in list(
                      re.finditer(measure_pattern(), rest))[:2]),
                  "whole_table": True}
        out.append(Wish("clear_region", objects, text[start:stop].strip(),
                        (base + start, base + stop), detail=detail))
        if later is not None and later.re.pattern == _NOTHING_OVER:  # the next sentence's
            # 'nothing sits over that window' says the same wish again
            a = sentence.end() + len(later.group(0)) - len(later.group(0).lstrip(" ,.;!?"))
            b = sentence.end() + later.end()
            out.append(Wish("clear_region", objects, t[a:b].strip(), (a, b), detail=dict(
                detail)))
    return out


#: Two things as close as can be without touching: 'nearly touching, but not quite'.
_ALL_BUT_TOUCHING = (r"\b(?:(?:so (?:that )?they(?:'re| are)|they(?:'re| are)|be|are|is|so)\s+)?"
                     r"(?:nearly|almost|all but|just about|practically|virtually|very nearly)\s+"
                     r"touching(?:\s+each other| one another)?(?:\s*[,-]?\s*(?:but|though|just)\s+"
                     r"not(?: quite)?(?: touching)?)?")
#: The gap 'nearly touching' leaves at most (table units, about 2 cm).
ALL_BUT_TOUCHING = 0.06


#: Every two of a group touching: 'each one touching the other two', 'every one touching
#: both the others', 'all of them touching each other'.
_EACH_TOUCHING = (r"\b(?:with )?(?:each|every)(?: one| single one)?(?: of them)? (?:touching|"
                  r"against|up against|in contact with) (?:both|all|each)?(?: of)?(?: the)? "
                  r"others?(?: two| three)?\b|\b(?:with )?(?:each|every)(?: one)?(?: of them)? "
                  r"touching the other (?:two|three|ones)\b|\ball (?:of them |three |four )?"
                  r"touching (?:each other|one another)\b")
#: The gap 'touching' leaves at most (table units, under a centimetre).
TOUCHING = 0.02


def read_touching(t: str, groups: list[Group], earlier: list[Wish]) -> list[Wish]:
    """'Could the two candles be close together - nearly touching, but not quite': the things
    of the last wish before it (or named just before it) at most ``ALL_BUT_TOUCHING`` apart
    (a ``distance`` wish, judged); 'huddled together, each one touching the other two': every
    two of them at most ``TOUCHING`` apart."""
    out = []
    for m in re.finditer(_EACH_TOUCHING, t):
        sentence = _sentence_start(t, m.start())
        wish = next((w for w in reversed(earlier) if sentence <= w.span[0] < m.start()
                     and len(w.objects) >= 2), None)
        named = [g for g in groups if sentence <= g.start and g.end <= m.start()
                 and len(g.objects) >= 2]
        objects = wish.objects if wish else named[-1].objects if named else []
        if len(objects) >= 2:
            out.append(Wish("distance", list(objects), m.group(0).strip(), m.span(),
                            detail={"said": "touching", "at_most": TOUCHING, "apart": True}))
    for m in re.finditer(_ALL_BUT_TOUCHING, t):
        if any(w.span[0] <= m.start() < w.span[1] for w in earlier):
            continue  # 'the lamp's practically touching the monitor': a complaint, read
        sentence = _sentence_start(t, m.start())
        wish = next((w for w in reversed(earlier) if sentence <= w.span[0] < m.start()
                     and len(w.objects) + len(w.targets) >= 2), None)
        named = [g for g in groups if sentence <= g.start and g.end <= m.start()
                 and len(g.objects) >= 2]
        if wish is not None and wish.targets:  # 'the mug right up against the laptop,
            out.append(Wish("distance", list(wish.objects), m.group(0).strip(), m.span(),
                            targets=list(wish.targets), detail={  # almost touching'
                                "said": "nearly touching", "at_most": ALL_BUT_TOUCHING}))
            continue
        objects = wish.objects if wish else named[-1].objects if named else []
        if not objects:
            continue
        out.append(Wish("distance", list(objects), m.group(0).strip(), m.span(),
                        detail={"said": "nearly touching", "at_most": ALL_BUT_TOUCHING,
                                "apart": True}))
    return out


#: Room asked round one thing with no size said: 'more elbow room round the plate', 'some
#: space around the palette' (the vocabulary's ``measures.unsaid.room``, metres).
_ROOM_ROUND = (r"\b(?:more|some|a bit of|a bit more|a little|plenty of|enough|lots of|loads of|"
               r"extra)\s+(?:elbow |breathing |free |clear |empty )?(?:room|space|clearance)\s+"
               r"(?:all\s+)?(?:round|around|about)\s+")


def read_room_round(t: str, groups: list[Group], everything: list[str],
                    earlier: list[Wish]) -> list[Wish]:
    """'More elbow room round the plate': every other thing at least the room the vocabulary
    gives when no size is said (a ``distance`` wish, judged), unless a measure said it."""
    room = float(active().measures.get("unsaid", {}).get("room", 0.09))
    out = []
    for m in re.finditer(_ROOM_ROUND, t):
        g = next((g for g in groups if m.end() <= g.start <= m.end() + 12 and re.fullmatch(
            r"(?:the |my |our |his |her |their |your )?", t[m.end():g.start])), None)
        if g is None or len(g.objects) > 2:
            continue
        if any(w.kind == "distance" and w.detail.get("round") and set(w.objects) & set(
                g.objects) for w in earlier):
            continue  # its size said ('room round it - nothing closer than 10 cm')
        others = [n for n in everything if n not in g.objects]
        out.append(Wish("distance", list(g.objects), t[m.start():g.end].strip(),
                        (m.start(), g.end), targets=others,
                        detail={"said": m.group(0).strip(), "at_least": round(room / SCALE, 4),
                                "metres": room, "round": True}))
    return out
