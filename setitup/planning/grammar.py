"""Placements read by a grammar: clauses, the mentions in each, and what a spatial word
between them means.

A request is cut into clauses (sentence ends, dashes, "but", "so", "then", commas and "and"
where a new clause starts, never inside a list of objects). In each clause the mentions are
found: groups of objects (a name, a category or alias, a plural, a list "the phone, keys and
remote", a collective "everything"), people ("me", "us", "my wife", "the kids", "her") and
spatial words. A group followed by a spatial word compiles to a *wish* on the group: to a
region of the table ("in the middle", "at one end", "in the corner", "down the centre"), to
another group ("on", "left of", "next to", "between A and B", "away from", "off"), to a
person's place ("in front of me", "between us", "next to her"), as a row ("in a row",
"by size", "largest first"), or the table as a whole ("keep the middle clear"). A negator
whose scope holds the spatial word turns it into its opposite where the library has one
("not on the tray" -> ``not_on_top_of``, "not in the middle" -> ``clear_of_centre``).

The grammar only says what was asked; ``planning.placements`` turns each wish into the
library's relations with the seats, and ``planning.accounting`` checks that every clause was
read by something.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from itertools import pairwise

from setitup.models import natural_key
from setitup.robot import SCALE
from setitup.vocabulary import active

#: A superlative of place among everything on the table: 'the furthest back of anything',
#: 'the rightmost thing on it', 'the outermost thing on the right', 'closer to the front
#: edge than anything else' (``extreme``; the side is ``extreme_side``'s).
_EVERYTHING_ELSE = (r"(?:\s+(?:of|than|out of) (?:anything|everything|all(?: of them| the rest)?|"
                    r"the lot|the rest)(?: else)?)?(?:\s+(?:on|at) (?:it|(?:the |this |my )"
                    r"(?:\w+ )?(?:table|desk)))?")
_EXTREME = (r"(?:(?:the )?(?:very )?(?:furthest|farthest|most) (?P<xside>back|forward|front|"
            r"left|right)(?: (?:thing|one|object|item))?|(?:the )?(?:very )?(?P<mside>left|right|"
            r"front|back|fore|outer|outside)most(?: (?:thing|one|object|item))?(?: (?:on|to|at) "
            r"the (?P<oside>left|right)(?:[ -]hand)?(?: side)?)?|(?:closer|nearer) (?:to )?the "
            r"(?P<cedge>front|back|left|right|near|far)(?:[ -]hand)?(?: edge| side| end)? than "
            r"(?:anything|everything|all|the rest)(?: else)?|(?:further|farther|more) (?:to the )?"
            r"(?P<gside>left|right|back|forward) than (?:anything|everything|all|the rest)"
            r"(?: else)?)" + _EVERYTHING_ELSE)


#: A line said to go away from the speaker: 'in a queue going away from me', 'in a straight
#: line going back from where I sit' (a ``sequence`` front to back).
_GOING_BACK = (r"(?:(?:in )?(?:a |one )?(?:straight |neat |single |tidy )?(?:line|row|column|"
               r"queue|file)(?: going| running| that goes| leading)? (?:back|away|backwards)"
               r"(?: from (?:me|us|where (?:i|we) (?:sit|am)|the front))?|(?:up )?(?:in a "
               r"(?:line|row|queue) )?(?:(?:going|running) )?(?:from )?(?:the )?"
               r"(?P<fb>front|back) to (?:the )?(?:back|front)(?: of the (?:\w+ )?(?:table|desk))?"
               r"(?: in a (?:straight )?(?:line|row|column|queue))?)")
#: After a line, which end the small ones take: 'tiniest at the front, biggest at the back'.
_SIZE_END = (r"[\s,;:-]*(?:with )?(?:the )?(?P<small>smallest|tiniest|littlest|shortest|little "
             r"one|small one)|[\s,;:-]*(?:with )?(?:the )?(?P<big>biggest|largest|tallest|big one"
             r"|large one)")


#: A comparison of place with another thing: 'further back than the lamp', 'nearer to me
#: than the plate', 'further out than my fork', 'nearer the front edge than the palette is'
#: (``beyond``: the direction is ``compared_direction``'s).
COMPARED = (r"(?:(?:a bit|a little|slightly|even|much|a lot|way|a touch|a tad|just) )?(?:(?:"
             r"(?:further|farther|more) (?P<cdir>back|forward|left|right|out|outwards?|to the "
             r"(?:left|right))(?: from (?:me|us))?|(?:further|farther) (?P<cfrom>away|from me|"
             r"from us)(?: from (?:me|us))?|(?:nearer|closer)(?: to)? (?P<cto>me|us|my side)|"
             r"(?:nearer|closer) (?:to )?the (?P<cedge>front|back|left|right|near|far)"
             r"(?:[ -]hand)?(?: edge| side| end)?|(?P<cbare>nearer|closer))(?: of the (?:\w+ )?"
             r"(?:table|desk))? than|(?:further|farther) (?P<cpast>out|outwards?) (?:past|"
             r"beyond))")


#: Past an edge of another thing, its whole footprint beyond it: 'out past the right-hand
#: end of the monitor', 'just off the right end of the tray', 'beyond the far edge of the
#: plate', 'further left than the left end of the tray', 'properly clear of its front edge'
#: (``detail['clear']``).
_PAST_EDGE = (r"(?:(?:out|back|over|away|well|right|just|properly|completely|fully) )?(?:past|"
              r"beyond|outside|clear of|off|(?:further|farther|futher|more) (?P<pdir>left|"
              r"right|back|forward|out) than) (?:the |(?P<its>its ))(?P<pedge>far|near|front|"
              r"back|left|right|rear|top|bottom|outer)(?:[ -]hand)?(?: (?:edge|end|side|rim)"
              r"(?: of)?|(?<=top|tom) of)")
_PAST_SIDES = {"far": "behind", "back": "behind", "rear": "behind", "top": "behind",
               "near": "front", "front": "front", "bottom": "front", "forward": "front",
               "left": "left", "right": "right"}


def compared_direction(detail: dict) -> str | None:
    """The direction of a ``beyond`` wish: a side of the speaker's table, "out" (the way
    the thing's other place points), "farther" or "closer" (to the speaker)."""
    if detail.get("cfrom"):
        return "farther"
    if detail.get("cto") == "my side":
        return "front"
    if detail.get("cto") or detail.get("cbare"):
        return "closer"
    said = (detail.get("cdir") or detail.get("cedge") or detail.get("cpast") or "").replace(
        "to the ", "")
    said = {"forward": "front", "near": "front", "far": "back", "outward": "out",
            "outwards": "out"}.get(said, said)
    return said or None


#: Said before a side of a thing it is right beside: 'hard up against the left of the tray'.
_AGAINST = (r"(?:(?:(?:hard|snug|snugly|tight|tightly|right|flush|pushed|butted) )?(?:up )?"
            r"against |(?:right|close) by |nestled (?:up )?(?:at|on|to) |snug (?:at|on|to) )?")

#: Several piles of a group: 'split into two piles of two', 'in three little stacks'
#: (``piles``, the count ``PILE_COUNTS``'), and, before the group, 'make two piles of'.
PILE_COUNTS = {"two": 2, "three": 3, "four": 4, "2": 2, "3": 3, "4": 4}
_PILE = (r"(?P<n>two|three|four|2|3|4) (?:little |small |neat |separate |even |equal |tidy )?"
         r"(?:piles|stacks|heaps)")
_PILES = (r"(?:(?:split|divided|sorted|put|stacked|piled|arranged|laid)(?: up)? )?(?:(?:into|in|"
          r"as) )?" + _PILE + r"(?: of (?:two|three|2|3)(?: each)?| each)?")
_PILES_FIRST = (r"(?:make|do|form|build|create|want|have)(?: me)? " + _PILE + r" (?:out )?of")


def extreme_side(detail: dict) -> str | None:
    """The side of the speaker's table an ``extreme`` wish names (left, right, front, back),
    from the words its pattern caught; None where it names none ('the outermost' alone)."""
    said = next((detail.get(k) for k in ("xside", "oside", "mside", "cedge", "gside")
                 if detail.get(k) and detail.get(k) not in ("outer", "outside")), None)
    return {"forward": "front", "fore": "front", "near": "front", "far": "back"}.get(said, said)


#: Things other things are put on: a part of one said is on it ('the left part of the plate').
_HOLDER_WORDS = r"tray|plate|bowl|basket|box|dish|board|mat|coaster|stand|holder|pad|napkin"
#: Spatial phrases right after a group of objects: (pattern, kind, takes a target).
#: The first that matches wins, so longer phrases come first.
#: A bare 'left' or 'right' said as the way a thing moves ('shift left until', 'slide the mug
#: right a bit'), and how far in words: the end of the phrase, or a measure or limit after it.
_BARE_WAY = (r"(?:wards?)?(?: (?:a bit|a little|slightly|a touch|a tad)(?: more)?)?(?=\s*(?:"
             r"[,.;:!?]|$|(?:a bit|a little|slightly|a touch|a tad|until|till|so|and|by|about|"
             r"some|a few|\d)\b))")
SPATIAL: list[tuple[str, str, bool]] = [
    # 'the lamp goes where the mug is now', 'put the tray in the vase's place': it stands
    # where the family puts the other (which goes elsewhere; ``instead``)
    (r"(?:(?:to|into|in|at|over) )?(?:(?:exactly |just |right )?where|the (?:place|spot|position)"
     r" (?:where|of)|(?:the )?(?:same )?(?:place|spot|position) of|in place of)(?= (?:the|my|our|"
     r"his|her|their|that|this)\b)", "instead", True),
    (r"(?:at |to )?(?:about |around )?(?P<hour>1[0-2]|[1-9]|one|two|three|four|five|six|seven|"
     r"eight|nine|ten|eleven|twelve) ?o'? ?clock(?: position)?(?: (?:from|of|to|on|around))?",
     "clock", True),
    (r"(?:on |at |to )?(?:either|each|both) sides? of|(?:on |at )?(?:either|each) end of|"
     r"flanking", "flank", True),
    # 'all on one side of the plate, either side's fine', 'on the same side of the laptop':
    # the group together on one side, either ('one side of X and Y on the other': a flank)
    (r"(?:all )?(?:on |at |to |over on )?(?:the same|one|just one|only one) side of",
     "flank_one", True),
    (r"(?:(?:in|into) (?:the |that )?(?:space|gap|spot|room) )?(?:(?P<halfway>(?:exactly |"
     r"precisely |right |just |about )?(?:halfway|half way|half-way|midway|mid-way|equidistant|"
     r"equally|evenly|centred|centered|smack|dead centre|dead center|centre|center)) )?(?:in )?"
     r"between|(?P<halfway_from>(?:exactly |precisely |right |just |about )?(?:halfway|half way|"
     r"half-way|midway|mid-way)) from", "between", True),
    (_EXTREME, "extreme", False),
    (_PAST_EDGE, "past", True),
    # 'out past the glass on the right': beyond a thing, on the side said after it
    (r"(?:(?:out|over|way|just|right|well|a little|a bit) )?(?:past|beyond)(?= (?:the|my|your|"
     r"his|her|our|their) )", "past_thing", True),
    (COMPARED, "beyond", True),
    # 'the lipstick can go on the outside of it': further out than it
    (r"(?:(?:on|to|at) the )?(?P<cdir>out)(?:side|er side)(?: of)?(?= (?:the|my|it|them|" + \
     r"that|this|her|his|their)\b)", "beyond", True),
    # 'about halfway between front and back', 'halfway along the left edge', '(slide it along
    # the left edge) to about halfway': its centre in the middle of that way (``midway``)
    (r"(?:(?:to|at) )?(?:(?:about|roughly|around|more or less|just about|exactly|right) )?"
     r"(?:half ?way|mid ?way|mid-way)(?: (?:between|from) (?:the )?(?P<ma>front|back|left|right|"
     r"near|far)(?:[ -]hand)?(?: edges?| ends?| sides?)? (?:and|to) (?:the )?(?:front|back|left|"
     r"right|near|far)(?:[ -]hand)?(?: edges?| ends?| sides?)?(?: of the (?:\w+ )?(?:table|desk))?|"
     r" (?:(?:back|up|down|over|in|across) )?(?:along|down|up|by) (?:the )?(?P<medge>left|"
     r"right|front|back|near|far)(?:[ -]hand)? "
     r"(?:edge|end|side)(?: of the (?:\w+ )?(?:table|desk))?|"
     r" (?:back|up|in|across|along|over) from (?:the |my |our )?(?P<mfside>front|back|near|far|"
     r"left|right)(?:[ -]hand)?(?: edge| end| side)?(?: of the (?:\w+ )?(?:table|desk))?|"
     r"(?P<mback> (?:back|across|up|in)"
     r"(?: the (?:\w+ )?(?:table|desk))?)(?= *(?:[,.;:!?]|$))|(?= *(?:[,.;:!?]|$)))", "midway",
     False),
    # 'centred on the table's right half', 'in the middle of the back half': the middle of
    # that half, a quarter of the way in from its edge
    (r"(?:(?:right |just |nicely |neatly )?(?:centred|centered)(?: up)?|(?:right |smack |bang )?"
     r"(?:in|at) the (?:very )?(?:middle|centre|center)) (?:of|on|in|within) (?:the (?:\w+ )?"
     r"(?:table's |desk's )?|my |our )?(?P<chalf>left|right|front|back|near|far)(?:[ -]hand)? "
     r"half(?: of the (?:\w+ )?(?:table|desk))?", "midway", False),
    # 'a third of the way from my edge to the far edge', 'about a quarter of the way back
    # from the front', '3 quarters of the way along from the left': that far along the way
    (r"(?:(?:to|at) )?(?:(?:about|roughly|around|approximately|more or less|just about|"
     r"exactly) )?(?P<frac>a third|one third|1/3|a quarter|one quarter|1/4|three quarters|3 "
     r"quarters|3/4|two thirds|two-thirds|2/3|a fifth|one fifth)(?= (?:of the|the way|along|in|"
     r"back|across|up|down|over|forward|from|counting|measured)\b)(?: (?:of the way|the way|of "
     r"the (?:table's )?(?:length|depth|width)|along the (?:length|depth|width)(?: of the "
     r"(?:\w+ )?(?:table|desk))?))?(?: (?P<fdir>back|along|across|up|down|in|over|forward))?(?: "
     r"(?:from|out from|in from|counting from|measured from|starting from) (?:the |my |our )?"
     r"(?P<fstart>"
     r"front|back|left|right|near|far|my|me|us|rear)(?:[ -]hand)?(?: edge| end| side)?(?: of the "
     r"(?:\w+ )?(?:table|desk))?)?(?: (?:in )?from (?P<feach>each|either|both(?: the)?) (?:ends?|"
     r"sides?)(?: of the (?:\w+ )?(?:table|desk))?)?(?: (?:to|towards?) (?:the |my |our )?(?:very "
     r")?(?:front|back|left|right|near|far|other|rear)(?:[ -]hand)?(?: edge| end| side)?(?: of "
     r"the (?:\w+ )?(?:table|desk))?)?", "midway", False),
    # 'lay the magazines out two by two in a square', 'in a neat grid': a full grid of them
    (r"(?:(?:laid |set |spread )?out )?(?:in )?(?:a )?(?:two|2) ?(?:by|x) ?(?:two|2)(?: (?:grid|"
     r"square|block|pattern|formation))?(?: in a (?:square|grid)(?: (?:formation|pattern|"
     r"shape))?)?|"
     r"(?:out )?(?:in|into) (?:a|one) (?:neat |tidy |little |small |nice )?(?:grid|square)"
     r"(?: (?:formation|pattern|shape))?", "grid", False),
    # 'at least halfway across the table': its far half
    (r"(?:at least |more than |over |a good )?half ?way (?P<half>back|across|up)(?: the (?:\w+ )?"
     r"(?:table|desk))?", "half", False),
    # 'front and centre', 'centre front': by that edge, in the middle of it
    (r"(?:(?:right |dead |bang )?(?:at |in )?(?:the )?)?(?:(?P<half>front|back)(?: and |-and-|[ -])"
     r"cent(?:re|er)|cent(?:re|er)[ -](?P<fb>front|back))(?: of the (?:\w+ )?(?:table|desk))?",
     "half", False),
    # a degree word sharpens a side into its outer band: 'well back', 'way over on the
    # left', 'far left', 'all the way to the right' (``detail['degree']``)
    (r"(?P<degree>well|way|as far|far|(?:all )?the way|a long way|right over|right up|"
     r"right out)(?: over| up| out| down| off| back)?(?: (?:on|to|towards?|at|in|into|onto))?"
     r"(?: the)? (?P<half>"
     r"left|right|back|front)(?:[ -]hand)?(?: side| half| edge| end| part| bit)?(?: of the "
     r"(?:\w+ )?(?:table|desk)| on the (?:\w+ )?(?:table|desk))?(?!\s+of\b)", "half", False),
    # 'everything else should go back past the middle': the back half
    (r"(?:(?:back|further back|well back|right back) )?(?:past|beyond|behind) the (?:middle|centre|"
     r"center|halfway (?:line|mark|point))(?: line)?(?: of the (?:\w+ )?(?:table|desk))?",
     "past_middle", False),
    # moved from where it would stand: 'push my glass back a bit', 'bring the mug closer to
    # me', 'nudge the magazines in toward the middle', 'the lamp further left'
    (r"(?:(?:shift|shifts|move|moves|slide|slides|nudge|nudges|scoot|scoots|budge|shuffle|"
     r"inch|edge|push|pushed|shifted|moved|slid|nudged|scooted) (?:it |them )?(?:over )?(?:(?:a )?"
     r"(?:bit|little|touch|tad) )?(?:to the )?(?P<shift_bare>left|right)" + _BARE_WAY + r")|"
     r"(?:over )?(?:(?:a )?(?:bit|little|touch|tad) )?(?:to the )?(?P<moved_lr>left|right)"
     + _BARE_WAY + r"|"
     r"(?:(?:a )?(?:bit|little|touch|tad) |slightly |right |(?P<degree>much|a lot|lots|loads|"
     r"way|far|a good bit|a good deal|a fair bit|a great deal|heaps|significantly|"
     r"considerably|a whole lot) )?(?:in |over |out |up |down )?"
     r"(?:(?P<shift>forwards?|closer(?: to (?:me|us))?|nearer(?: to (?:me|us))?|towards? (?:me|"
     r"us)|back(?:wards)?(?!\s+(?:on|in|to|onto|into|where|at|by|next|beside|with|of|from|"
     r"than|along)\b)|(?:further|farther) (?:back|away|forward))|(?:further|farther|more) "
     r"(?:to the )?"
     r"(?P<shift_lr>left|right)|(?:in )?(?:towards?|closer to|nearer(?: to)?) the (?P<shift_mid>"
     r"middle|centre|center)(?: of the (?:\w+ )?(?:table|desk))?)(?: than (?:usual|normal|before|"
     r"now|it (?:is|was)(?: now)?|they (?:are|were)(?: now)?))?(?!\s+(?:than|of|from|to)\b)"
     r"(?: (?:a (?:bit|little|touch|tad)(?: more)?|slightly|a few inches|an inch or two))?",
     "shift", False),
    # 'the first thing to the right of my plate': beside it there, before what the family
    # stands on that side of it (``detail['first']``, ``context._first_beside``)
    (r"(?:the )?(?:very )?(?P<first>first|nearest|closest) (?:thing|one|item|object|piece) "
     r"(?:to|on) the left(?:[ -]hand)?(?: side)? of", "left", True),
    (r"(?:the )?(?:very )?(?P<first>first|nearest|closest) (?:thing|one|item|object|piece) "
     r"(?:to|on) the right(?:[ -]hand)?(?: side)? of", "right", True),
    (r"(?:further|farther|more) (?:to the )?left than", "left", True),
    (r"(?:further|farther|more) (?:to the )?right than", "right", True),
    (r"(?:on|to|at) (?:my |the |our |his |her |their )?(?P<whose>[a-z]+)'s (?P<lr>left|right)"
     r"(?:[ -]hand)?(?: side)?|(?:on|to|at) (?P<pron>his|her|their) (?P<lr2>left|right)"
     r"(?:[ -]hand)?(?: side)?", "their_side", False),
    (r"from the (?P<first>smallest|biggest|largest|tallest|shortest|widest|narrowest)"
     r"(?: one)? (?:at|on|in) the (?P<start>front|back|left|right) to the \w+(?: one)? (?:at|on|"
     r"in) the (?:front|back|left|right)", "sequence", False),
    (r"(?:in|at|on|to) the (?:(?P<fside>left|right|back|front|far|near|rear|top|bottom)(?:most)? |"
     r"(?P<mid>middle|centre|center|central) )(?P<part>third|quarter|fifth)(?: of the "
     r"(?:table|desk))?", "fraction", False),
    (r"(?:(?:well|far|further|safely|right|a (?:good )?(?:bit|way)) )?(?:(?:away|back|in) from|"
     r"clear of|out of reach of|not (?:too )?(?:near|close to)|nowhere near) (?:(?:every|each|"
     r"any|all(?: (?:four|4|of the|the))?) (?:edges?|sides?|borders?)|the (?:edges|sides|"
     r"borders)|the edge"
     r"(?! of (?:the|my|his|her|its|their) (?!table|desk)))(?: of the (?:\w+ )?(?:table|desk))?",
     "clear_edges", False),
    (r"(?:(?:well|far|further) )?(?:away|back) from (?:the (?P<half>back|front|left|right|rear)"
     r"(?:[ -]hand)?(?: edge| side| end| half| of the (?:\w+ )?(?:table|desk))?|(?P<mine>my|our) "
     r"(?:side|end|edge|place|seat)(?: of the (?:\w+ )?(?:table|desk))?)", "half_other", False),
    (r"(?:(?:way|much|a bit|a little|just|really|so|a tad|slightly) )?too (?:close|tight|"
     r"near|crammed|squashed|squeezed|bunched)(?: up)? together", "too_tight", False),
    (r"(?:(?:way|much|far|a bit|a little|just|really|so|a tad|slightly) )?(?:too (?:close|near)"
     r"(?: to| at| by)?|(?:practically|almost|nearly|basically|virtually|all but|pretty much) "
     r"touching(?= (?:the|my|our|your|his|her|their)\b))", "too_close", True),
    (r"(?:(?:way|much|a bit|a little|just|really|so|a tad|slightly) )?too far(?: away)? from "
     r"(?:me|us|my (?:chair|seat|place|spot))|(?:(?:way|much|a bit|a little|just|really|so|a "
     r"tad|slightly) )?too far away(?! from)", "reach", False),
    (r"(?:(?:way|much|a bit|a little|just|really|so|a tad|slightly) )?too far(?: away)? from",
     "next", True),
    (r"as far (?:away )?from|(?:far |well |further )?away from|far from|apart from|"
     r"at a distance from|"
     r"not (?:too )?(?:near|close to|next to)", "away", True),
    # 'the fork can just lie on the table on its own': on nothing else
    (r"(?:(?:(?:can|could|should|will|may) )?(?:just )?(?:lie|lay|sit|go|be|stand|rest)s? )?"
     r"(?:directly |straight |flat |right )?on the (?:table|desk)(?: top| surface)?(?:,? (?:on "
     r"its own|by itself|itself|on their own|by themselves))?(?! (?:next|beside|by|near|to|in|"
     r"at|on)\b)", "bare", False),
    # 'on the right-hand part of the tray', 'the left half of the board': on the holder, at
    # that end of it (``end_of``); a side of a tray too, but 'the right side of the plate' is
    # beside it
    (r"(?:over |right |just )?(?:on|in|onto|into) the (?:very )?(?P<side>left|"
     r"right|front|back|near|far)(?:[ -]hand)? (?:part|half|bit|area|portion|section|end|side|"
     r"edge)(?: bit)? of(?= (?:the |my |our |that |this )?(?:tray|board|mat|pad)\b)|"
     r"(?:(?:over |right |just )?(?:on|in|at|onto|into|to|towards?) )?the (?:very )?(?P<pside>"
     r"left|right|front|back|near|far)(?:[ -]hand)? (?:part|half|bit|area|portion|section)"
     r"(?: bit)? of(?= (?:(?:the |my |our |that |this )?(?:" + _HOLDER_WORDS + r")|it|them)\b)",
     "end_of", True),
    (r"off(?: of)?", "not_on", True),
    (r"across(?= (?:the|my|his|her|their|our|your) (?!(?:\w+ )?(?:table|desk|room)\b))|"
     r"on top of|onto(?! the (?:table|desk)\b)|on(?! the (?:left|right|side|far|near|back|"
     r"front|other|edge|table|"
     r"desk|middle|centre|center|corner|end|outside|outer|inside|inner))|upon|inside|"
     r"in(?= the (?:tray|bowl|basket|box|dish))", "on", True),
    (r"under(?:neath)?|beneath", "under", True),
    # 'the napkin on the other side of the plate': beside it, on the side the family does
    # not put it (``flipside``, its side found from the family's ties)
    (r"(?:on|to|at|onto) (?:the )?(?:other|opposite) side of", "flipside", True),
    # 'on the left-hand side of the mug', 'hard up against the left of the tray'
    (_AGAINST + r"(?:(?:to|on|at) )?(?:the )?left(?:[ -]hand)?(?: side| end| edge| face)? of",
     "left", True),
    (_AGAINST + r"(?:(?:to|on|at) )?(?:the )?right(?:[ -]hand)?(?: side| end| edge| face)? of",
     "right", True),
    (r"(?:(?:directly|right|straight|exactly|just) )?(?:across|opposite)(?: the (?:\w+ )?(?:table|"
     r"desk))? (?:from|to) (?:one another|each other)|(?:(?:directly|right|exactly) )?opposite "
     r"(?:one another|each other)|facing (?:one another|each other)(?: across the (?:\w+ )?"
     r"(?:table|desk))?", "across", False),
    (r"one (?:behind|in front of|after|before) (?:the other|another)(?: going (?:back|away)"
     r"(?: from (?:me|us|where (?:i|we) sit))?)?|" + _GOING_BACK, "column", False),
    # 'level with it', 'centred on it' (on its middle, not on top of it nor the table's
    # centre): in line with it, across or ahead as the rest of the wish says
    (r"(?:(?:lined|lining) up|in (?:a )?(?:straight )?line|level|aligned|squared up|in step)"
     r" with|(?:at|on) (?:the same|one) (?:level|depth|line|height|distance from (?:me|us|the "
     r"(?:front|front edge|edge)|my edge)) as|(?:centred|centered)(?: up)? (?:on|with)"
     r"(?! (?:the |this |my )?(?:\w+ )?(?:table|"
     r"desk)\b)", "inline", True),
    (r"(?:the )?(?:(?:one|thing|object|item) )?(?:closest|nearest)(?: (?:thing|one|object|"
     r"item))?(?: of (?:all|them))?(?: to)?",
     "nearest", True),
    # 'the spoon closer to the plate than the knife (is)': nearer it than that one
    # (``detail['than']``, ``_nearer_than``)
    (r"(?:(?:a bit|a little|slightly|much|even) )?(?:closer|nearer)(?: to)?(?=\s+(?:the |my |"
     r"your |our |his |her )?[\w' ]{2,30}?\s+than\b)", "nearest", True),
    (r"in ?front of|" + _AGAINST + r"the front(?: side| face| edge)? of|(?:on )?(?:this|my|our|"
     r"the near|the nearer) side of", "front", True),
    (r"behind|in back of|at the back of|beyond|" + _AGAINST + r"the back(?: side| face| edge)? of",
     "behind", True),
    (r"(?:(?:up|down|over|out|round) )?(?:near|nearer|towards?|closer to|over (?:on|at|to)|"
     r"up (?:at|by)|down (?:at|by)|by) the (?:(?P<far>(?:very |far )?far|very) )?"
     r"(?P<half>left|right|back|front|rear)(?:[ -]hand)?(?: side| half| part| bit| area)?"
     r"(?: of the (?:\w+ )?(?:table|desk))?(?!(?:[ -]hand)?\s+(?:of|edge|end|corner)\b)", "half",
     False),
    (r"next to|beside|besides|by|alongside|near to|near|close to|close by|nearby|right by|"
     r"(?:(?:right|hard|snug|snugly|tight) )?up (?:close )?to(?= (?:the|my|our|it|them|her|"
     r"his)\b)(?! (?:the |my |our |your |his |her |their )(?:(?:front|back|near|far|left|"
     r"right)(?:[ -]hand)? )?edge\b)|"
     r"(?:nestled|nestling|cosied|cozied|tucked|snuggled|butted|butting) (?:up )?(?:next to|"
     r"beside|against|to)|"
     r"(?:(?:right |hard |flat |pushed |snug |snugly |tight |tightly |flush )?(?:up )?against|"
     r"(?:just )?touching(?= "
     r"(?:the|my|our|your|his|her|their|it)\b))(?! (?:the |my |our |your |his |her |their |that |"
     r"this )?(?:(?:front|"
     r"back|near|far|left|right)(?:[ -]hand)? )?edge\b)",
     "next", True),
    (r"(?:in|at|to|into) (?:(?:about|roughly|around|more or less|just about) )?the (?:(?:\w+ )?"
     r"(?:table|desk)'s )?(?:very )?(?:middle|centre|center|heart)"
     r"(?: of the (?:\w+ )?(?:table|desk))?(?: (?:(?P<mid_lr>(?:from )?left to right|(?:from )?"
     r"side to side|widthways|widthwise)|(?P<mid_fb>(?:from )?front to back|depthways|"
     r"depthwise)))?|"
     r"(?:in|at) the cent(?:er|re) spot|centred|centered|in the middle", "centre", False),
    (r"(?:down|along|on) the (?:middle|centre|center|centre ?line|center ?line|mid ?line|axis)"
     r"(?: line)?(?: of the (?:\w+ )?(?:table|desk))?", "centreline", False),
    # 'one in each corner', 'in the two back corners (, one each)': a corner apiece
    (r"(?:one )?(?:in|at|into|to) (?:each(?: of the(?: two| four| 2| 4)?)?|every(?: one of the"
     r"(?: two| four| 2| 4)?)?|all(?: four| 4| the| of the(?: two| four| 2| 4)?)?|the (?:two|"
     r"four|2|4)|both(?: the| of the)?|(?:the )?(?:two|four|2|4)|separate|"
     r"different) (?:(?P<cfb>back|front|far|near|top|bottom)[ -])?corners?(?: of the (?:\w+ )?"
     r"(?:table|desk))?(?:,? one (?:in )?each(?: corner)?)?(?:[,\s]+(?:please[,\s]+)?(?:left and "
     r"right|right and left|front and back))?", "corners", False),
    (r"(?:in|at|into|to) (?:the|a|one) (?:(?P<fb>back|front|far|near|top|bottom)[ -]?)?"
     r"(?P<lr>left|right)?(?:[ -]hand)? ?corner|cornered|"
     # 'still in the back left': a corner said by its two ways alone
     r"(?:in|at|into|to) the (?P<fb2>back|front|far|near)[ -](?P<lr2>left|right)(?:[ -]hand)?"
     r"(?! (?:edge|end|side|half|part|of|corner)\b)(?=\s*(?:[,.;:!?]|$|(?:and|please|too|as)\b))",
     "corner", False),
    (r"(?:at|on|to) (?:the )?(?:opposite|other|far) end(?: of the (?:\w+ )?(?:table|desk))? "
     r"(?:from|to)", "end_from", True),
    (r"(?:(?:(?:at|on|to|down|up|over at|along at) )?(?P<that>that|this) end(?: of the (?:\w+ )?"
     r"(?:table|desk))?)", "end", False),
    (r"(?:(?:down|up|over|along|across|round)(?: at| to| by)?|at|on|to|into) (?:the|one|either|"
     r"each|both|opposite) (?:(?:very |far )?(?P<side>left|right|far|near|"
     r"other|short)(?:[ -]hand)? |same )?ends?(?: of the (?:\w+ )?(?:table|desk))?|(?:at|on|to) "
     r"the (?P<other>other)(?: one| side)?\b(?! of\b)", "end", False),
    (r"within (?:easy |arm'?s'? |arms |my |his |her |their |our )?(?:reach|length)(?: of "
     r"(?:me|my (?:chair|seat|place|spot)))?|close to (?:me|hand)|handy|near me|at hand|"
     r"nearby|close by|reachable|in reach|where (?:everyone|everybody|we all|all of us|we|"
     r"i|they) can (?:all )?reach (?:it|them)", "reach", False),
    (r"out of (?:the|my|our|your|his|her|their) way|aside|(?:off )?to (?:one|the) side|away|"
     r"out of sight|out of reach|put away|tucked away", "aside", False),
    (_PILES, "piles", False),
    (r"stacked|(?:all )?(?:in|into|make|makes|form|forms) (?:a|one|a single|the one|the same|one "
     r"big|one neat|a neat) (?:stack|pile|heap)|piled(?: up)?|on top of each other|on top of "
     r"(?:one another|another|any other|one of the others|the others?|anything(?: else)?)(?! "
     r"(?:one|thing|\w+s)\b)",
     "stack", False),
    (r"(?:in|by|ordered by|sorted by|arranged by|according to|in order of) (?:their )?"
     r"(?:size|width|height)(?: order)?|from (?:the )?(?:smallest|small|narrowest|tiniest|"
     r"shortest)(?: one)? to (?:the )?(?:largest|biggest|big|large|widest|tallest)"
     r"|smallest first|ascending|small to (?:big|large)", "sorted", False),
    (r"from (?:the )?(?:largest|biggest|big|large|widest|tallest)(?: one)?(?: down)? to "
     r"(?:the )?(?:smallest|small|narrowest|tiniest|shortest)|(?:largest|biggest|widest|"
     r"tallest) first|(?:largest|biggest) (?:down|on the left)|descending|big to small|"
     r"(?:by|in) (?:decreasing|descending) (?:size|width|order)", "sorted_descending", False),
    (r"(?:to )?(?:trade|swap|switch|change|exchange) (?:places|positions|spots|sides|over|"
     r"round|around)|(?:the )?other way (?:a)?round|(?:the )?opposite way (?:a)?round", "swap",
     False),
    (r"(?:in|on|along|into) (?:a|one|the same|a single|one single|(?P<own>their|its)) "
     r"(?:(?:neat|straight|"
     r"tidy|"
     r"single|nice|long|level) )*(?:row|line)(?: (?:running|going) (?:across|left to right|side "
     r"to side))?|lined up|line up|lines up|in line|side by side|"
     r"next to each other|next to one another|beside each other|(?P<lvl>(?:all )?level with "
     r"(?:each other|one another)|(?:all )?(?:at the same |on the same |on one )?level(?! with\b)"
     r"(?= *(?:[,.;:!?]|$))|(?:at|on) (?:the same|one) (?:level|depth|line)(?= *(?:[,.;:!?]|$)))",
     "row", False),
    (r"(?:huddled?|clustered|cluster)(?: up)?(?: together| close)?|in a (?:huddle|cluster)|"
     r"together|grouped|in a group|close together|as a group", "together", False),
    (r"apart|spread out|separated|separate|not together", "apart", False),
    (r"(?:on|at|along|by) (?:the |my |our )?(?:side|edge|end|part)(?: of the (?:\w+ )?(?:table|"
     r"desk))? (?:closest|nearest|close|near|next) to (?:me|us)|(?:on|at) (?:my|our) (?:side|end|"
     r"edge|half)(?: of the (?:\w+ )?(?:table|desk))?", "my_side", False),
    (r"(?:on|to|at|in|by|onto|into) (?:the|my|your|our) (?:(?P<far>(?:very |far )?far|very) |"
     r"near )?"
     r"(?P<half>left|right|back|front|rear)(?:[ -]hand)?(?: side| half| edge| part)?"
     r"(?: of the (?:\w+ )?(?:table|desk))?(?!(?:[ -]hand)?(?: side| half| edge| part)?\s+of\b)"
     r"(?![ -]hand\b)(?!(?:[ -]hand)? ends?\b)(?![ -](?:left|right)\b(?! of\b))",
     "half", False),
    (r"(?:by|at|on|along|near|down|up|to|up to|towards?|(?:(?:just |so )?(?:it )?(?:is )?)?"
     r"(?:touching|touches|touch)|(?:pressed|pushed|tight) (?:up )?(?:to|against)|(?:right |"
     r"hard |flat |pushed |shoved )?(?:up )?against|flush (?:with|against|to)|(?:right |"
     r"all the way )?(?:up |down |back |over )?to) (?:the (?:\w+ )?(?:table|desk)'s |the |my |our "
     r"|(?P<whose>your|his|her|their) |(?P<that>that|this) )?"
     r"(?:(?P<edge>front|back|near|far|left|"
     r"right)(?:[ -]hand)? )?edge|along (?:the |my |our )?(?P<along>back|front|far|near)"
     r"(?: side| wall)?(?: of the (?:\w+ )?(?:table|desk))?|"
     # 'with their fronts right on the front edge': that side of each on that edge, touching
     r"with (?:its|their) (?P<part>front|back|left|right|near|far)(?:s| edges?| sides?| ends?)"
     r" (?:(?:right|just|flush|hard|exactly|all) )?(?:on|at|against|touching|to|along|up "
     r"against|flush with) (?:the (?:\w+ )?(?:table|desk)'s |the )(?:very )?(?P<edge2>front|back|"
     r"left|right|near|far)(?:[ -]hand)? edge(?: of the (?:\w+ )?(?:table|desk))?|"
     # 'against the right end', 'go against that end': flush with that end's edge
     r"(?:(?:right |hard |flat |pushed |shoved |snug |tight )?(?:up )?against|flush (?:with|"
     r"against|to)|touching) (?:the (?:\w+ )?(?:table|desk)'s |the |(?P<thatend>that|this) )?"
     r"(?:(?P<eend>left|right)(?:[ -]hand)? )?end\b(?! of (?!the (?:\w+ )?(?:table|desk)\b))",
     "edge", False),
]
#: Verbs whose object is the group they place: "stack the books", "line up the cans".
VERB_FIRST: list[tuple[str, str]] = [
    (r"stack(?: up)?|pile(?: up)?", "stack"),
    (r"line up|put in a row|arrange in a row|set out in a row", "row"),
    (r"sort|order|arrange|rank|line up", "sorted?"),  # a row by size when a size word follows
    (r"group|gather|keep together|bunch|huddle|cluster", "together"),
    (r"spread(?: out)?|separate|split up", "apart"),
    (r"hide|clear away|put away|move away|push aside|push away|remove", "aside"),
    (r"swap|switch|exchange|trade|interchange|(?:put |have |set )?(?:the )?(?:other|opposite) "
     r"way (?:a)?round (?:for|with)", "swap"),
]
#: The opposite a negator makes of a kind (None: the library has no such relation).
NEGATED: dict[str, str | None] = {
    "on": "not_on", "next": "away", "reach": "aside", "centre": "clear_centre",
    "centreline": "clear_centre", "edge": "clear_edges", "together": "apart",
    "apart": "together", "not_on": "on", "away": "next", "aside": "reach",
    "front": None, "behind": None, "left": "right", "right": "left", "corner": None,
    "end": "clear_edges", "stack": "not_on", "row": None, "sorted": None,
    "sorted_descending": None, "between": None, "half": "half_other", "their_side": None,
    "fraction": None, "sequence": None, "clear_region": None, "clock": None,
    "my_side": "half_other", "under": "not_on", "swap": None,
    "nearest": None, "extreme": None, "beyond": None, "piles": None, "across": None, "inline": None,
    "end_from": None, "flipside": None,
    "flank": None, "flank_one": None, "one_side": None, "shift": None, "past": None,
    "stay": None,
    "past_thing": None,
    "turned": None, "corners": None, "bare": None, "too_close": None, "past_middle": None,
    "too_tight": None,
}
_DET = r"(?:the|my|our|your|his|her|their|its own|own|a|an|some|all|both|each|every|" \
       r"(?:every|each|any) (?:piece|bit|item) of|these|those|that|this|other|" \
       r"two|three|four|five|six|2|3|4|5|6|of|little|small|big|large|two of|all of|a few|" \
       r"few|couple of|pair of|a couple of|a pair of)"
_LIST_SEP = r"^\s*(?:,\s*(?:and\s+|&\s+|or\s+|plus\s+)?|and\s+|&\s+|or\s+|plus\s+|as well as\s+|" \
            r"along with\s+)(?:" + _DET + r"\s+)*$"
#: How a thing lies, said between it and its place ('the napkin folded on her plate', 'the
#: brush laid flat behind the box', 'the laptop folded shut and tucked away at the end'): a
#: participle in -ed (not one that says a place or an order itself: 'stacked', 'centred'),
#: the common irregular ones, their particles, and 'and' before another participle.
_MANNER = (r"(?!(?:nestled|cosied|cozied|snuggled|butted|stacked|piled|centred|centered|"
           r"cornered|mirrored|sorted|ordered|arranged|"
           r"grouped|lined|spaced|swapped|switched|reversed|flanked|aligned|paired|"
           r"opposed|separated|spread|clustered|bunched|crowded|mixed)\b)[a-z]{2,}ed|"
           r"laid|lain|shut|closed|open|flat|upright|rolled|folded|propped|face (?:up|down)|"
           r"tidily|carefully|loosely|and(?=\s+(?:[a-z]{2,}ed|laid|lain|set|put|kept)\b)")
#: A complaint of how near two things stand now, said as the wish's opposite ('the mug is
#: too close to the laptop': away from it; 'way too far from my plate': near it).
_TOO = (r"(?:(?:way|much|far|a bit|a little|just|really|so|a tad|slightly) )?(?:too (?:close|near|"
        r"far|tight)|(?:(?:practically|almost|nearly|basically|virtually|all but|pretty much) )"
        r"touching)\b")
_FILL = r"(?:(?:one(?! (?:behind|in front of|after|before) (?:the other|another))(?! (?:third|" \
        r"quarter|fifth|half)\b)|ones|is|" \
        r"are|goes|go|sits?|sat|stands?|stood|lies?|lay|should|must|can|could|would|" \
        r"will|to(?=\s+(?:be|go|sit|stand|stay|lie|live|rest|move|scoot|shift|slide|huddle|" \
        r"cluster)\b)|be|" \
        r"i(?= (?:want|need|'d like|would like|'d love|like|prefer) (?!(?:it|them|those|these|" \
        r"that|this|him|her|both|all)\b))|" \
        r"being|stay|stays|staying|kept|keep|placed|put|set|sit|stand|neatly|nicely|all|may|" \
        r"might|" \
        r"resting|rests|perched|sitting(?= (?:on|in|at|up)\b)|" \
        r"remain|remains|" \
        r"both(?! sides?\b)|each(?! sides?\b)|" \
        r"has|have|needs|need|got|gotta|wants|want|ought|belongs?|lives?|over|" \
        r"please|always|still|just|right(?= next| by| beside| behind| in| on| at| down| over| " \
        r"alongside| back (?:to|against|on|at|by|into)\b| up (?:to|against|next|beside|by|" \
        r"alongside|behind|close)\b| to the)|were|was|" \
        r"lived|lives|belonged|" \
        r"(?:smack|bang|slap|slap bang|dead|bang on)(?= in| on| at| centre| center| middle)|" \
        r"directly|straight(?= behind| in front| across| opposite| ahead| next| beside)|" \
        r"(?:snug|snugly|tight|tightly)(?= (?:up )?(?:behind|beside|next|in front|against|by)\b)|" \
        r"(?:fully|all the way|completely|properly|snugly|neatly|entirely|wholly|totally)(?= " \
        r"(?:in|into|to|against|" \
        r"up|over|back|onto|on)\b)|" \
        r"down(?!\s+the\s+(?:middle|cent|mid|axis|length|(?:(?:very |far )?(?:left|right|far|" \
        r"near|other|short|front|back))(?:[ -]hand)? (?:ends?|edge|side)\b))|" \
        r"moved|pushed|shifted|slid|tucked|popped|placed|dropped|brought|pulled|drawn|" \
        r"get|gets|getting(?= [a-z]+ed\b)|" \
        r"along(?= to\b)|" \
        r"going(?= (?:on|in|at|to the|into|onto|next|beside|behind|by|under|over|in front)\b)|" \
        r"(?:forwards?|over|across|along)(?= (?:to|into|onto) the\b)|" \
        r"out(?= (?:in|on|at) the (?:middle|centre|center|(?:\w+ )?(?:table|desk)'s)\b)|" \
        r"(?:come|comes|came)(?= off\b)|" \
        r"(?:about|roughly|approximately|more or less|pretty much|kind of|sort of)(?= (?:in|at|" \
        r"on) the\b)|" \
        r"(?:onto|on to|down onto) the (?:table|desk)(?= (?:right |just |directly )?(?:next|" \
        r"beside|by|near|in front|behind|between|close|against|at the|in the|on the|to the)\b)|" \
        r"(?:move|moves|shift|shifts|slide|slides|go|goes|come|comes|scoot|scoots|edge|edges|" \
        r"inch|inches|creep|creeps|nudge|nudged)(?= (?:(?:right|all the way|straight|further|" \
        r"forwards?|a bit|a little) )?(?:over|across|" \
        r"up|down|back|along|out|forwards?)? ?(?:to|on|into|onto|in|up to|up against)\b| " \
        r"(?:back )?(?:down|up|along|over|across) the\b)|" \
        r"somewhere|be placed|be put|go|lying|standing|sitting|them|it|there|here|also|" \
        r"alone|by itself|on its own|by themselves|on their own(?= (?:on|at|in|to|by|next)\b)|" \
        r"up(?! (?:close )?to (?:the|my|our|it|them|her|his)\b)|" \
        r"too(?! (?:close|near|far|tight)\b)|(?:'s|'re)(?= " + _TOO + r")|" \
        r"(?:'s|'re)(?= (?:just |right |almost |nearly |hard |flush |snug |tight |pressed |" \
        r"pushed )?(?:up )?(?:touching|next to|beside|behind|" \
        r"in front of|up against|against|on top of|on the (?:left|right)(?:[ -]hand)? side of|" \
        r"(?:to the )?(?:left|right) of)\b)|" \
        r"sideways|crossways|crosswise|lengthways|lengthwise|upright|flat|stood|perched|" \
        r"on the (?:table|desk)(?= (?:in|at|by|near|next|to|beside|towards?|over)\b| on " \
        r"(?!(?:its|their) own\b))|" \
        r"(?:i|we|you)(?= (?:want|need|would like|'d like|like|prefer)\b(?! (?:them|it|those|" \
        r"these|that)\b))|'d|better(?= (?:just |" \
        r"right )?(?:behind|in front|next|beside|by|on|at|in|to|near)\b)|" \
        r"out(?!\s+of\b)|back(?=\s+(?:on|in|onto|into|where|at|by|next|beside|with|to|against|" \
        r"towards?|along)\b)|" \
        r"for (?:my|our|his|her|their|your|each|every) (?:place|setting|seat|spot|person)|" \
        r"having|off(?= to the (?:left|right)\b| to (?:its|their) (?:left|right)\b)|" \
        + _MANNER + "|" \
        r"please)\s+)*"
#: A new clause after "and" or a comma: a subject or an imperative verb.
_STARTER = r"(?:i|i'm|i'll|i'd|i've|we|we're|we'd|we'll|you|he|she|they|it|it's|there|" \
           r"please|put|place|keep|leave|set|make|have|move|give|lay|stack|line|sort|arrange|" \
           r"hide|push|let|let's|can|could|would|also|then|my|our|his|her|their|the|" \
           r"everything|nothing|no(?! longer (?:with|near|next|beside|by|among)\b)|don't|do|" \
           r"each|every|everyone|everybody|both|one|" \
           r"clear|group|spread|order|gather)\b"
PERSON = (r"\b(?P<p>me|myself|us|ourselves|(?:my|our) (?:place|seat|setting|spot|chair)|"
          r"the two of us|both of us|each of us|all of us|everyone|everybody|each (?:diner|"
          r"person|guest)|the (?:diners|guests|people|kids|children|adults)|"
          r"(?:my|our|the) (?:wife|husband|partner|girlfriend|boyfriend|friend|son|daughter|"
          r"kid|child|baby|toddler|mum|mom|dad|mother|father|guest|sister|brother)"
          r"(?:'s (?:place|seat|setting|spot|chair))?|(?:his|her|their) (?:place|seat|setting|"
          r"spot|chair)|where (?:he|she|they) (?:sits?|is sitting|are sitting|'s sitting|works?|"
          r"is|are)|him|her|them)\b")


@dataclass
class Clause:
    start: int
    text: str

    @property
    def end(self) -> int:
        return self.start + len(self.text)


@dataclass
class Group:
    """A mention of one or more objects (a list or a plural counts as one group)."""

    start: int
    end: int
    objects: list[str]
    text: str


@dataclass
class Wish:
    """What one phrase asks for: ``kind`` on ``objects``, relative to ``targets`` (objects)
    or ``people`` (person words as said: 'speaker', 'other', 'child', 'all')."""

    kind: str
    objects: list[str]
    text: str
    span: tuple[int, int]
    targets: list[str] = field(default_factory=list)
    people: list[str] = field(default_factory=list)
    detail: dict = field(default_factory=dict)
    negated: bool = False
    #: the wish an ellipsis goes on with ('my knife on the left, *further out than my
    #: fork*'): its objects, once whose they are is read, are this one's too
    continues: Wish | None = None
    inherited: list[str] = field(default_factory=list)  # the objects it took from that one


_SURFACE = r"(?:the |my |our |this |your )?(?:[a-z]+ )?(?:table|desk)\b"


def plan_view(t: str) -> str:
    """Words of a table seen from above, as a plan is drawn, in the words of place the
    grammar reads: the top of the table is its far side, the bottom its near side ('the lamp
    at the bottom of the desk' is at the front); above a thing is beyond it and below it
    nearer ('the spoon above the plate, dessert style'; 'the watch just below the palette').
    What stands on a thing is said 'on', 'on top of', 'under' or 'beneath', never 'above'."""
    t = re.sub(r"\b(?:(?:up|down|over|right) )?(?:at|to|towards?|across|along|over|near|by|"
               r"on|in) the (top|bottom)(?: end| edge| part| half| side)? of (" + _SURFACE + ")",
               lambda m: ("at the back of " if m.group(1) == "top" else "at the front of ")
               + m.group(2), t)
    t = re.sub(r"\b(?:at|across|along|over|to|by) the (top|bottom) of(?= (?:the|my|your|her|his|"
               r"their|our) )", lambda m: "behind" if m.group(1) == "top" else "in front of", t)
    return re.sub(r"\babove\b", "behind", re.sub(r"\bbelow\b", "in front of", t))


def split_clauses(t: str, groups: list[Group]) -> list[Clause]:
    """Clauses of ``t``: at . ; ! ? and dashes, at 'but', 'so', 'then', 'because', 'while',
    and at commas and 'and' unless they separate the items of a list of objects, or a new
    clause does not start after the 'and'."""
    cuts: list[tuple[int, int]] = []
    # ('so' as a degree, 'not so close together', cuts nothing)
    for m in re.finditer(r"[.;!?:]|\s-+\s|\s+\u2014\s+|\b(?:(?<!\beverything )(?<!\banything )"
                         r"(?<!\ball )(?<!\bof it )(?<!\bof them )but|so that|(?<!\bor )so(?! (?:"
                         r"close|near|far|tight|tightly|much|many|bunched|crowded|cramped|packed|"
                         r"squashed)\b)|then|because|"
                         r"since|while|although|though|cause|cuz)\b|"
                         r"(?=\b(?:rather than|instead of)\b)", t):
        cuts.append((m.start(), m.end()))
    for m in re.finditer(r",|\band\b|&", t):
        if _separates_list(t, m, groups):
            continue
        if m.group(0) != "," and re.search(r"\bbetween\s+(?:\S+\s+){0,4}$", t[:m.start()]) \
                and re.match(r"\s*(?:the |my |our )?(?:front|back|left|right|near|far)"
                             r"(?:[ -]hand)? (?:edge|end|side)\b", t[m.end():]):
            continue  # 'between the mirror and the back edge': one thing said of two
        if m.group(0) != "," and not re.match(r"\s*" + _STARTER, t[m.end():]) and not \
                re.match(MISHAP, t[m.start():]):  # '... and that old bulb gets hot'
            continue
        cuts.append((m.start(), m.end()))
    cuts.sort()
    out, start = [], 0
    for a, b in cuts:
        if a >= start:
            out.append(Clause(start, t[start:a]))
            start = b
    out.append(Clause(start, t[start:]))
    return [c for c in out if c.text.strip(" ,")]


def _separates_list(t: str, m: re.Match, groups: list[Group]) -> bool:
    """Is this comma or 'and' inside a list of objects (one merged group)?"""
    return any(g.start < m.start() and m.end() <= g.end for g in groups)


_ORDINALS = {"first": 1, "1st": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3, "fourth": 4,
             "4th": 4, "fifth": 5, "5th": 5}


def _ordinal(t: str, g: Group) -> Group:
    """'the second serving plate': of the things a name names, the one with that number."""
    m = re.search(r"\b(?:the|my|your|our|that)\s+(?P<n>" + "|".join(_ORDINALS) + r")\s+$",
                  t[:g.start])
    if m is None or len(g.objects) < 2:
        return g
    n = _ORDINALS[m.group("n")]
    ranked = sorted(g.objects, key=natural_key)
    if n > len(ranked):
        return g
    return Group(m.start("n"), g.end, [ranked[n - 1]], t[m.start("n"):g.end])


_COUNTS = {"two": 2, "three": 3, "four": 4, "2": 2, "3": 3, "4": 4}


def _one_of_a_pile(t: str, g: Group) -> Group:
    """'one of the magazines in that pile', 'the magazine on the top of the pile': of several
    things of a kind, one, the top one (the last, as the family stacks them); 'two of the
    magazines': the top two."""
    if len(g.objects) < 2 or len({kind_of(n) for n in g.objects}) != 1:
        return g
    top = sorted(g.objects, key=natural_key)[-1]
    one = re.search(r"\bone of (?:the|my|those|these|our|your)\s+$", t[:g.start])
    if one:
        return Group(one.start(), g.end, [top], t[one.start():g.end])
    some = re.search(r"\b(?P<n>two|three|four|2|3|4|half) (?:of )?(?:the|my|those|these|our|"
                     r"your)\s+$", t[:g.start])
    said = some.group("n") if some else ""
    if said in ("two", "three", "four", "2", "3", "4") and not re.search(r"\bof\s+\w+\s+$",
                                                                  t[:g.start]):
        said = ""  # 'the two magazines' names them all
    n = len(g.objects) // 2 if said == "half" else _COUNTS.get(said, 0)
    if 1 < n < len(g.objects):  # 'two of the magazines': that many, the top ones
        return Group(some.start(), g.end, sorted(g.objects, key=natural_key)[-n:],
                     t[some.start():g.end])
    on_top = re.match(r"\s+(?:on|at|from) (?:the )?(?:very )?top of (?:the|that|this|my|our) "
                      r"(?:pile|stack|heap)\b", t[g.end:])
    if on_top and not g.text.endswith("s"):
        return Group(g.start, g.end + on_top.end(), [top], t[g.start:g.end + on_top.end()])
    return g


def _rest_of_a_pile(t: str, groups: list[Group]) -> list[Group]:
    """'the rest of the pile', 'the rest of them': the things of the pile spoken of, but the
    one taken from it (named before as one of them)."""
    out = list(groups)
    for m in re.finditer(r"\bthe rest(?: of (?:the|that|this|my|our) (?:pile|stack|heap)| of "
                         r"them)?\b", t):
        one = next((g for g in reversed(out) if g.end <= m.start() and re.search(
            r"\bone of\b|\btop of\b|^(?:two|three|four|2|3|4) of\b|^half\b", g.text)), None)
        if one is None:
            continue
        pile = [n for g in out for n in g.objects if kind_of(n) == kind_of(one.objects[0])]
        rest = sorted(set(pile) - set(one.objects), key=natural_key)
        if rest:
            out = [g for g in out if not (m.start() <= g.start < m.end())]
            out.append(Group(m.start(), m.end(), rest, m.group(0)))
    return sorted(out, key=lambda g: g.start)


def object_groups(t: str, index, everything: list[str]) -> list[Group]:
    """Object mentions of ``t`` merged into lists ('my phone and keys'), and the collective
    words ('everything', 'all of it', 'things', 'the rest') as every object."""
    mentions = [Group(s, e, list(names), t[s:e]) for s, e, names in index.find(t)
                if not _as_a_role(t, s) and not _as_a_verb(t, s)
                and not _as_a_modifier(t, e, index)]
    for i, g in enumerate(mentions):  # 'the tray along with all the things kept on it': the
        carried = re.match(_CARRIED, t[g.end:])  # tray, what stands on it going with it
        if carried:
            mentions[i] = Group(g.start, g.end + carried.end(), g.objects, t[g.start:g.end +
                                                                            carried.end()])
    for m in re.finditer(r"\b(?:everything(?: else)?|(?:every|each) (?:single )?(?:piece|item|"
                         r"thing|object)(?! of\b)|the whole (?:thing|group|set|bunch|row|line|"
                         r"stack|pile)|(?:the )?other (?:items|things|objects|"
                         r"stuff)|all of it|all the (?:things|stuff|"
                         r"objects|items)|the rest|things|stuff|anything|"
                         r"it all(?! the)|all of them|(?:both|all|the|our|all the) (?:place )?"
                         r"settings|(?:the )?whole lot|the lot|(?:(?:every|each) (?:single )?"
                         r"(?:piece|item|bit|thing|part) of )?(?:my|our|the|his|her|their) "
                         r"(?:whole |full |entire |complete )?(?:place setting|setting|place|"
                         r"things|stuff|lot|bits|belongings)(?= (?:(?:go|goes|to|at|on|in|down|"
                         r"up|over|moved?|shifted|should|can|could|please|about|around|"
                         r"roughly|some|just|a good|needs?|has|have|wants?|must|will|stays?|"
                         r"remains?|within|be|is|are|close|near|next|by|snug|kept|all|no|"
                         r"not)\b|\d)))\b",
                         t):
        if not any(g.start <= m.start() < g.end for g in mentions):
            mentions.append(Group(m.start(), m.end(), _the_lot(t, m, mentions, everything),
                                  m.group(0)))
    mentions.sort(key=lambda g: g.start)
    mentions = [_one_of_a_pile(t, _ordinal(t, g)) for g in mentions]
    mentions = _rest_of_a_pile(t, mentions)
    mentions = _size_ones(t, _appositions(t, mentions), index)
    merged: list[Group] = []
    for i, g in enumerate(mentions):
        sep = t[merged[-1].end:g.start] if merged else ""
        nxt = mentions[i + 1] if i + 1 < len(mentions) else None
        if sep == " " and nxt is not None and re.fullmatch(
                r"\s*(?:,\s*)?(?:and|&)\s+(?:" + _DET + r"\s+)*", t[g.end:nxt.start]):
            sep = ", "  # 'all the knives forks n spoons': a list typed without its commas
        if merged and sep == " " and g.objects == merged[-1].objects:
            last = merged[-1]  # 'the monitor screen': one thing, said in two words
            merged[-1] = Group(last.start, g.end, last.objects, t[last.start:g.end])
            continue
        own = _spatial_after(t, g.end) or ("," in sep and merged and _target_of(
            t, merged[-1].start) and _subject_run(t, mentions, i))
        if merged and re.fullmatch(r"\s*,?\s*(?:but|except(?: for)?|apart from|other than|besides|"
                                   r"save for|bar|excluding|not including)\s+(?:" + _DET +
                                   r"\s+)*", sep) and re.match(_ALL_SAID, merged[-1].text) and \
                set(g.objects) < set(merged[-1].objects):
            last = merged[-1]  # 'everything but the lamp': the rest, one group
            merged[-1] = Group(last.start, g.end, [n for n in last.objects if n not in g.objects],
                               t[last.start:g.end])
            continue
        if merged and re.fullmatch(r"\s*to\s+(?:" + _DET + r"\s+)*", sep) and re.search(
                r"\b(?:halfway|half way|half-way|midway|mid-way) from\s+(?:" + _DET + r"\s+)*$",
                t[:merged[-1].start]):  # 'half way from the tray to the pile': the two ends
            last = merged[-1]
            merged[-1] = Group(last.start, g.end, last.objects + [
                n for n in g.objects if n not in last.objects], t[last.start:g.end])
            continue
        if merged and re.fullmatch(_LIST_SEP, sep) and not (
                own and ("," in sep or _target_of(t, merged[-1].start))):
            # (not 'keys on the tray, plant in the middle' nor 'the vase on the tray and the
            # candles in the middle': after a placement's target, a group with a placement
            # of its own starts a new clause)
            last = merged[-1]
            names = last.objects + [n for n in g.objects if n not in last.objects]
            merged[-1] = Group(last.start, g.end, names, t[last.start:g.end])
        else:
            merged.append(g)
    return _pronouns(t, _same_head(merged), everything)


#: The words for all the things at once that an exception may follow ('everything but the
#: lamp', 'all of it except the mirror').
_ALL_SAID = r"(?:everything|anything|all\b|it all|every|each|the whole|the rest|the lot|things|" \
            r"stuff|the other)"


def _subject_run(t: str, mentions: list[Group], i: int) -> bool:
    """Is the list that starts at ``mentions[i]`` a clause's subject ('... right of my plate,
    *knife and spoon can go* further out'): its last member followed by a verb?"""
    j = i
    while j + 1 < len(mentions) and re.fullmatch(_LIST_SEP, t[mentions[j].end:
                                                              mentions[j + 1].start]):
        j += 1
    return re.match(r"\s+(?:can|could|should|shall|will|would|must|may|might|go|goes|sit|sits|"
                    r"stay|stays|need|needs|are|is|belong|belongs|live|lives)\b",
                    t[mentions[j].end:]) is not None


def _the_lot(t: str, m: re.Match, mentions: list[Group], everything: list[str]) -> list[str]:
    """What 'the whole lot' names: the several things just named, in this sentence or the
    one before ('shove the vase and both candles back ... push the whole lot back'), else
    everything."""
    if m.group(0) == "all of it":  # 'place the laptop so ... all of it on the left': the one
        sentence = max((e.end() for e in re.finditer(r"[.!?;]", t[:m.start()])), default=0)
        named = [g for g in mentions if sentence <= g.start and g.end <= m.start()
                 and len(g.objects) < len(everything)]  # thing said before it in the sentence
        return list(named[-1].objects) if named and len(named[-1].objects) == 1 else list(
            everything)
    if not re.fullmatch(r"(?:the )?(?:whole )?(?:lot|thing|group|set|bunch|row|line|stack|pile)",
                        m.group(0)):
        return list(everything)
    ends = [e.end() for e in re.finditer(r"[.!?]", t[:m.start()])]
    since = ends[-2] if len(ends) >= 2 else 0
    named = [g for g in mentions if since <= g.start and g.end <= m.start()
             and len(g.objects) < len(everything)]
    run: list[Group] = named[-1:]
    for g in reversed(named[:-1]):  # the last list of things named ('the vase and both
        if not re.fullmatch(_LIST_SEP, t[g.end:run[0].start]):  # candles')
            break
        run.insert(0, g)
    names = list(dict.fromkeys(n for g in run for n in g.objects))
    return names if len(names) > 1 else list(everything)


def _same_head(groups: list[Group]) -> list[Group]:
    """'the perfume bottles are standing too tight ... space between each of *the bottles*':
    a bare kind word said again stands for the things named with it before, not for every
    thing of that kind."""
    out: list[Group] = []
    for g in groups:
        head = re.search(r"([a-z]+)\s*$", g.text)
        said = next((h for h in reversed(out) if head and h.text.strip() != g.text.strip()
                     and re.search(r"\b[a-z]+\s+" + re.escape(head.group(1)) + r"\s*$", h.text)
                     and not re.match(r"(?:one|either|any) of\b", h.text)  # ('one of the
                     and set(h.objects) < set(g.objects)), None) if head else None  # candles':
        # one taken of them, not what the kind word said again stands for)
        if said is not None and re.fullmatch(r"\s*(?:(?:each|all|both|every one) of )?(?:the |"
                                             r"those |these |all the )?[a-z]+\s*", g.text):
            g = Group(g.start, g.end, list(said.objects), g.text)
        out.append(g)
    return out


#: What stands on a thing said to go with it: 'along with all the things kept on it', 'and
#: everything on it', 'with its stuff on'.
_CARRIED = (r"\s*,?\s*(?:along with|together with|with|and)\s+(?:all\s+)?(?:the things|the stuff|"
            r"everything|whatever(?:'s| is)|what(?:'s| is)|all that(?:'s| is)|its (?:things|stuff))"
            r"\s+(?:(?:kept|sitting|standing|that's|that is|that are|which is|which are)\s+)?"
            r"(?:on|on top of|in)\s+(?:it|them)\b(?:\s+on)?")


def _as_a_role(t: str, start: int) -> bool:
    """Is the mention at ``start`` a role another thing plays ('I run the laptop *as a second
    screen*', 'use the tray as a coaster'), not a thing of the scene spoken of?"""
    return bool(re.search(r"\b(?:use[sd]?|using|run|runs|running|treat|have|keep|works?|"
                          r"doubles?|serves?|acts?|it|them|[a-z]+ing)\s+(?:\w+\s+){0,3}?as\s+"
                          r"(?:a|an|my|our|a kind of|a sort of)\s+(?:\w+\s+)?$", t[:start]))


def _as_a_verb(t: str, start: int) -> bool:
    """Is the mention at ``start`` a verb its subject pronoun comes right before ('after I
    *brush* my hair', 'we *plate* up at six'), not a thing of the scene?"""
    return bool(re.search(r"(?:^|[^\w'])(?:i|we|they|he|she)\s+$", t[:start]))


#: Things named for what they serve ('a mouse *pad*', 'mug warmer *pads*', 'the watch
#: *charger*'): the word before names what they are for, not a thing of the scene.
_FOR_THINGS = (r"pads?|mats?|warmers?|holders?|chargers?|cables?|covers?|cases?|docks?|risers?|"
               r"leads?|cords?|straps?|cosy|cosies|coasters?|rests?")


def _as_a_modifier(t: str, end: int, index) -> bool:
    """Is the mention ending at ``end`` the first word of a thing named for what it serves
    ('a decent mouse pad'), the word after it a kind of thing the scene does not hold?"""
    after = re.match(r"\s+(?:" + _FOR_THINGS + r")\b", t[end:])
    return after is not None and not index.find(after.group(0))


#: 'The small one', 'the little ones', 'the bigger one': things of the kind spoken of last,
#: picked by their size.
_SIZE_ONE = (r"(?:\bthe |(?<=[,;:] )|(?<= and )|(?<=^ ))(?P<adj>small|smaller|smallest|little|"
             r"littler|littlest|tiny|tinier|tiniest|mini|medium|middle|mid-sized|medium-sized|"
             r"big|bigger|biggest|large|larger|largest|huge|tall|taller|tallest|short|shorter|"
             r"shortest|long|longer|longest|wide|wider|widest)"
             # 'the small one', 'small one on one side' (the article left out), 'and medium
             # on the other side' (the size word alone, a place after it)
             r"(?: (?P<n>ones?)\b|(?= (?:on|in|at|to|next|beside|behind|by|goes|go|should|"
             r"can|stays?|sits?)\b))")
_SMALL_WORDS = ("small", "little", "littl", "tin", "mini", "short")
_MID_WORDS = ("medium", "middle", "mid")


def _size_ones(t: str, groups: list[Group], index) -> list[Group]:
    """``groups`` with each 'the small one', 'the medium one', 'the little ones' added as a
    mention of things of the kind named last before it: one by a name that says its size
    (perfume_small), else the smallest or the largest of the kind; 'ones' the kind's things
    on that side of the size of the one named before (the little ones beside the big one)."""
    out = list(groups)
    scene = getattr(index, "scene", None)
    if scene is None:
        return out
    category = {o.name: re.sub(r"_(?:\d+|small|medium|large|big|little|tall|short|long|"
                               r"wide|narrow|mini)$", "", o.category) for o in scene.objects}
    area = {o.name: float(o.size[0] * o.size[1]) for o in scene.objects}
    for m in re.finditer(_SIZE_ONE, t):
        if any(g.start <= m.start() < g.end for g in out):
            continue
        before = [g for g in out if g.end <= m.start() and g.objects and len(g.objects) <= 3]
        if not before:
            continue
        last = before[-1]
        kind = category.get(last.objects[0])
        same = sorted((n for n, c in category.items() if c == kind), key=lambda n: area[n])
        if len(same) < 2:
            continue
        if not m.group("n") and m.group(0).startswith("the "):
            continue  # 'the smallest at the front': a superlative, read where it is said
        adj = m.group("adj")
        small = adj.startswith(_SMALL_WORDS)
        mid = adj.startswith(_MID_WORDS)
        word = "medium" if mid else "small" if small else "large"
        if m.group("n") == "ones":
            ref = area[last.objects[0]]
            names = [n for n in same if (area[n] < ref if small else area[n] > ref)
                     and n not in last.objects]
        else:
            named = [n for n in same if word in n or (word == "large" and "big" in n)]
            names = named[:1] or ([same[len(same) // 2]] if mid else same[:1] if small
                                  else same[-1:])
        if names:
            out.append(Group(m.start(), m.end(), names, m.group(0)))
    out += _shared_heads(t, out, category, area)
    out.sort(key=lambda g: g.start)
    return out


#: Size words a list may say before one head noun ('the small and the medium perfume').
_SIZES = (r"small|smaller|smallest|little|tiny|mini|medium|mid-sized|medium-sized|big|"
          r"bigger|biggest|large|larger|largest|tall|taller|tallest")


def _shared_heads(t: str, groups: list[Group], category: dict[str, str],
                  area: dict[str, float]) -> list[Group]:
    """'the small and the medium perfume', 'the big or small candle': a size word said before
    another sized thing's name, joined to it, names the thing of that kind with that size
    (a mention of its own, which the list merge then joins)."""
    out = []
    for g in groups:
        if len(g.objects) != 1 or not re.match(r"(?:" + _SIZES + r")\b", g.text) or re.search(
                r"\bones?$", g.text):
            continue  # (a name said with its size: 'the small one' is read on its own)
        m = re.search(r"(?:\bthe |\b)(?P<adj>" + _SIZES + r")\s*(?:,|and|&|or)\s+(?:the\s+)?$",
                      t[:g.start])
        if m is None or any(h.start <= m.start("adj") < h.end for h in groups):
            continue
        kind = category.get(g.objects[0])
        same = sorted((n for n, c in category.items() if c == kind), key=lambda n: area[n])
        adj = m.group("adj")
        word = "medium" if adj.startswith(_MID_WORDS) else "small" if adj.startswith(
            _SMALL_WORDS) else "large"
        named = [n for n in same if (word in n or (word == "large" and "big" in n))
                 and n not in g.objects]
        if named:
            out.append(Group(m.start("adj"), m.end("adj"), named[:1], m.group("adj")))
    return out


_COLLECTIVE = (r"\b(?:the|my|these|those|all the|all my|some|a few) (?:\w+ )?(?:bits|things|"
               r"items|stuff|bits and bobs|odds and ends|essentials|basics|ones|pieces|"
               r"products|tools)\b")


def _appositions(t: str, mentions: list[Group]) -> list[Group]:
    """'the little bits on the tray - lipstick, serum and the ring dish -': a collective
    phrase that a list after a dash or colon spells out names the things in that list."""
    out = list(mentions)
    for m in re.finditer(_COLLECTIVE, t):
        sentence_end = re.compile(r"[.;!?]").search(t, m.end())
        stop = sentence_end.start() if sentence_end else len(t)
        spelled = re.compile(r"\s(?:-+|\u2013|:)\s*").search(t, m.end(), stop)
        if not spelled:
            continue
        listed = [g for g in out if spelled.end() <= g.start < stop]
        run = []
        for g in sorted(listed, key=lambda g: g.start):  # the list: names joined by , and
            if run and not re.fullmatch(r"\s*(?:,\s*(?:and\s+)?|and\s+|&\s+)(?:\w+\s+)?",
                                        t[run[-1].end:g.start]):
                break
            if not run and t[spelled.end():g.start].strip(" ") not in ("", "the", "my", "a"):
                break
            run.append(g)
        if not run:
            continue
        names = list(dict.fromkeys(n for g in run for n in g.objects))
        out = [g for g in out if not (m.start() <= g.start < m.end())]
        out.append(Group(m.start(), m.end(), names, m.group(0)))
    return sorted(out, key=lambda g: g.start)


#: Words that stand for objects named before: 'put *it* in the middle', 'I want *them* at
#: the left end', 'the other one on its right'.
_PRONOUN = (r"\btheir (?:middles|centres|centers|midpoints|mid-points)\b|"
            r"\b(?:all (?:three|four|five|3|4|5)(?! of\b)|(?:all|the) (?:three|four|five|3|4|5) "
            r"of them|it(?!')|it(?='s (?:(?:just|right|almost|nearly|hard|flush|snug|tight|"
            r"pressed|pushed) )?(?:up )?(?:touching|next to|beside|behind|in front of|up against|"
            r"against|on top of)\b)|them|they|(?:those|these)(?: two| three| 2| 3)?|"
            r"(?:the|that|this) (?:pile|stack|heap|row|line)"
            r"(?!\s+of\b)|"
            r"the two(?= (?:make|go|sit|stand|together|in|"
            r"on|at|should|can|could|will|of them|need|stay)\b)|(?:the )?other ones?|the other"
            r"(?=\s*(?:[,.;:!?]|$|on|at|in|to|goes|go|is|should|can|next|by|beside|near|"
            r"behind)\b)|(?:the )?other (?:two|three|2|3)(?: of them)?|(?:each|every) (?:single )?"
            r"(?:one|of them)(?= "
            r"(?:staying|stays?|sits?|sitting|goes|go|is|should|can|next|by|beside|near|on|at|"
            r"in|within|no|not|kept|close)\b))\b"
            r"(?! (?:of|is|are)\b)|(?:^|(?<=[.;!?,]))\s*\bone\b(?= (?:goes|go|is|on|in|at|to|"
            r"next|by|should|can|will|stays?|sits?)\b)(?! (?:at|on|in|to) (?:each|either|both|"
            r"the other|every)\b)")


#: 'that' or 'this' as the thing a verb of placing moves ('could you lay that above the
#: plate'): a pronoun there, not a conjunction ('so that', 'make sure that').
_DEMONSTRATIVE = (r"\b(?:put|lay|place|move|stand|set|pop|stick|leave|shift|push|slide|bring|"
                  r"keep|have|get|pull|nudge|scoot|tuck)\s+(?P<d>that|this)\b(?!\s+(?:is|was|one|"
                  r"ones|way|the|a|an|my|your|our|it|i|we|you|he|she|they)\b)(?!\s+\w+s?\s+"
                  r"(?:on|in|to|at|behind|beside|next|by|near)\b)")


def _pronoun_matches(t: str) -> list[tuple[int, int, str]]:
    """``(start, end, text)`` of the pronouns of ``t``: it, them, the other one, ..., and a
    demonstrative a verb of placing moves."""
    said = [(m.start(), m.end(), m.group(0)) for m in re.finditer(_PRONOUN, t)]
    said += [(m.start("d"), m.end("d"), m.group("d")) for m in re.finditer(_DEMONSTRATIVE, t)]
    return sorted(said)


def _frame(t: str, g: Group) -> bool:
    """Does the sentence open with the holder ``g`` as the place of what it says ('On the
    tray, please put the remote in front')?"""
    start = max((m.end() for m in re.finditer(r"[.!?]", t[:g.start])), default=0)
    return bool(re.fullmatch(r"\s*(?:and |so |now |then )?(?:on|onto|in|inside|on top of) (?:" +
                             _DET + r"\s+)*", t[start:g.start])) and bool(
        re.match(r"\s*,?\s*(?:please |can you |could you |would you |just )?(?:put|place|set|"
                 r"have|keep|lay|stand|i'd like|i want)\b", t[g.end:]))


def _pronouns(t: str, mentions: list[Group], everything: list[str]) -> list[Group]:
    """``mentions`` with each pronoun added as a mention of the objects it stands for: the
    last group named before it ('the other one': the rest of that group's kind)."""
    out = list(mentions)
    for at, stop, said in _pronoun_matches(t):
        if any(g.start <= at < g.end for g in out):
            continue
        before = [g for g in out if g.end <= at and (g.objects != everything or said.startswith(
            ("their ", "each ", "every ")))]  # ('every piece on one line, *their middles*
        # level': all of them; 'all her bits ..., *every one* within 10 cm of it': them)
        if not before:
            continue
        # the last thing spoken of, not the last one something was put against ('the
        # remote on the tray ... leave *it* off the tray': the remote)
        targets = [g for g in before if _target_of(t, g.start) or re.search(
            r"\b(?:in|with|among|amongst|inside|into|from|towards?|at|against|past|across|"
            r"through|over|(?:corner|edge|side|end|bottom|top|half|front|back|middle|centre|"
            r"center|part|base|rim|tip|screen|shade)s? of)\s+(?:" + _DET + r"\s+)*$",
            t[:g.start])]  # ('... cutting off the bottom corner *of the monitor*. shift it')
        # ('a dessert spoon in with the cutlery': the spoon is spoken of; 'the brush sticks
        # out toward the mirror ... turn *it*': the brush)
        subjects = [g for g in before if g not in targets]
        refused = [g for g in subjects if re.search(r"\b(?:not|nor|never)\s+(?:on\s+)?(?:" + _DET
                                                    + r"\s+)*$", t[:g.start])]
        if len(refused) < len(subjects):  # 'not on anything, not the laptop, not the
            subjects = [g for g in subjects if g not in refused]  # keyboard. put *it* ...':
            # the thing spoken of, not the things it was kept off
        if _target_of(t, at) or re.search(r"\b(?:from|of|off|than|to|by|near|beside|"
                                    r"with)\s+$", t[:at]):
            framed = [g for g in targets if _frame(t, g)]
            # 'on the tray please put the remote in front, and the keys behind *it*': the
            # holder a sentence opens with frames it; the thing put there is spoken of
            subjects = [g for g in targets if g not in framed] or ([
                g for g in before if g not in framed and g.start > framed[-1].end]
                if framed else []) or targets  # 'close to my plate, ... 30cm from *it*'
        pool = subjects or before
        if _target_of(t, at):  # 'and the remote in front of *them*': not the thing the
            # pronoun's own phrase places (that would be 'itself')
            clause = max((m.end() for m in re.finditer(r"[,.;:!?]|\band\b", t[:at])), default=0)
            own = [g for g in pool if g.start >= clause]
            pool = [g for g in pool if g not in own[-1:]] or pool
        if not _target_of(t, at):  # 'put *it* next to the hairbrush': not the hairbrush
            stop_at = re.search(r"[,.;:!?]|$", t[stop:]).start() + stop
            placed_by = {tuple(g.objects) for g in mentions
                         if stop <= g.start < stop_at and _target_of(t, g.start)}
            pool = [g for g in pool if tuple(g.objects) not in placed_by] or [
                g for g in before if tuple(g.objects) not in placed_by] or pool
        main = [g for g in pool if not _subordinate(t, g.start)]
        if main and len(main) < len(pool) and not _subordinate(t, at):
            pool = main  # 'the watch goes on last, once the perfume is done. put *it* ...':
            # the watch, not what a clause of time or reason spoke of
        if re.fullmatch(r"\s*it", said):  # 'both candles in front of *it*': one thing, or
            # one group said as one ('the perfume line ... bring it forward')
            pool = [g for g in pool if len(g.objects) == 1 or g.text.endswith(GROUP_NOUNS)] or [
                g for g in before if len(g.objects) == 1] or pool
        if re.fullmatch(r"\s*(?:them|they|(?:those|these)(?: two| three| 2| 3)?|(?:the|that|"
                        r"this) (?:pile|stack|heap|row|line)|their \S+|(?:each|every) (?:single )?"
                        r"(?:one|of them))",
                        said):  # 'with the vase
            # behind *them*': a group, said last among those a phrase like this one points
            # at, else among all
            pool = [g for g in pool if len(g.objects) > 1] or [
                g for g in before if len(g.objects) > 1] or [
                g for g in pool if re.search(r"[a-z]s$", g.text)] or pool  # ('the keys off
            # the tray ... chuck *them* in the corner': the thing said in the plural)
            if re.match(r"\s*(?:each|every) ", said):  # 'all her bits snug around it, *every
                most = max(len(g.objects) for g in pool)  # one* within 10 cm': the things,
                pool = [g for g in pool if len(g.objects) == most]  # not what they go round
        counted = re.search(r"\b(three|four|five|3|4|5)\b", said)
        if counted:  # 'the serum, cleanser and moisturiser ... *all three* at the front'
            n = {"three": 3, "four": 4, "five": 5}.get(counted.group(1)) or int(counted.group(1))
            pool = [g for g in before if len(g.objects) == n]
            if not pool:  # 'one candle at each end, the vase between them, *all three* in a
                # line': the last three things named, one group
                named: list[str] = []
                for g in sorted(before, key=lambda g: -g.end):
                    named += [x for x in g.objects if x not in named]
                if len(named) < n or len({x for g in before for x in g.objects}) < n:
                    continue
                pool = [Group(before[-1].start, before[-1].end, named[:n][::-1], said)]
        last = _subject_first(t, at, pool, max(pool, key=lambda g: g.end))
        names = list(last.objects)
        if said.strip() == "the two":  # 'so the two make one stack': the last two named
            named: list[str] = []
            for g in sorted(before, key=lambda g: -g.end):
                named += [n for n in g.objects if n not in named]
            if len(named) < 2:
                continue
            names = named[:2][::-1]
        elif len(names) == 1 and re.search(r"\b(?:both|all|each|the two|the pair) of\s+$",
                                           t[:at]):
            # 'a napkin at each place ... stack both of them': all of that kind
            names = [n for n in everything if kind_of(n) == kind_of(names[0])] or names
            if len(names) == 1 and re.search(r"\b(?:both|the two|the pair) of\s+$", t[:at]):
                # 'the remote left of the keys. both of them on the tray': the last two named
                named = []
                for g in sorted(before, key=lambda g: -g.end):
                    named += [n for n in g.objects if n not in named]
                names = named[:2][::-1] if len(named) >= 2 else names
        elif said.strip() == "one":  # 'two books. one goes ...': the first of them
            if len(names) < 2:
                continue
            names = names[:1]
        elif "other" in said:
            if re.search(r"\b(?:two|three|2|3)\b", said):  # 'the other two': the rest of a
                counted = [g for g in pool if 1 < len(g.objects) < len(  # kind said in part
                    [n for n in everything if kind_of(n) == kind_of(g.objects[0])])]
                last = counted[-1] if counted else last
            named = {n for g in before[:-1] for n in g.objects} if len(before) > 1 else set()
            kinds = {kind_of(n) for n in last.objects}
            rest = [n for n in everything if kind_of(n) in kinds and n not in last.objects]
            names = rest or [n for n in last.objects if n not in named][1:] or names
        start = at + len(said) - len(said.lstrip())
        whole = re.search(r"\b(?:both|all|each|the two|the pair) of\s+$", t[:at])
        if whole and len(names) > 1:  # 'the pair of them': the whole phrase names them
            start = whole.start()
        out.append(Group(start, stop, names, t[start:stop].strip()))
    return sorted(out, key=lambda g: g.start)


#: Words for several things of a kind together, said after the kind ('the magazine stack',
#: 'the perfume line'): the kind's things, picked up again as one by 'it'.
GROUP_NOUNS = ("stack", "pile", "heap", "line", "row", "lineup", "set", "combo", "collection",
               "cluster", "bunch", "lot", "group")


def _subject_first(t: str, at: int, pool: list[Group], last: Group) -> Group:
    """A pronoun opening a new sentence stands for the last sentence's subject rather than
    what that subject did something to ('the laptop just drives the big screen through a
    dock. can *it* live behind the monitor': the laptop), where the subject opens it."""
    if _target_of(t, at):
        return last
    here = max((m.end() for m in re.finditer(r"[.!?]", t[:at])), default=0)
    if any(g.start >= here for g in pool) or last.start >= here:
        return last
    prev = max((m.end() for m in re.finditer(r"[.!?]", t[:here - 1])), default=0)
    said = sorted((g for g in pool if g.start >= prev), key=lambda g: g.start)
    if len(said) < 2 or said[0] is last:
        return last
    first = said[0]
    opens = re.fullmatch(r"\s*(?:(?:these days|nowadays|honestly|basically|so|well|now|"
                         r"lately|recently|usually),?\s+)?(?:the|my|our|this|that)\s+",
                         t[prev:first.start])
    verb = re.match(r"\s+(?:is|are|was|were|has|have|stays?|sits?|stands?|just|always|"
                    r"keeps?|gets?|[a-z]+s)\b", t[first.end:])
    return first if opens and verb and not _target_of(t, first.start) else last


#: A clause of time, reason or condition, said beside the main one ('once the perfume is
#: done', 'when the kids are home', 'because the lamp is hot').
_SUBORDINATOR = (r"(?:once|when|whenever|after|before|while|because|since|as soon as|until|"
                 r"till|if|unless|though|although|whereas)")


def _subordinate(t: str, at: int) -> bool:
    """Is ``at`` inside a subordinate clause (it starts after the last comma or sentence end
    before ``at`` with a subordinator)?"""
    start = max((m.end() for m in re.finditer(r"[,.;:!?]", t[:at])), default=0)
    return bool(re.match(r"\s*" + _SUBORDINATOR + r"\b", t[start:at]))


def _spatial_after(t: str, at: int) -> bool:
    rest = t[at:]
    fill = re.match(r"\s*" + _FILL, rest)
    rest = rest[fill.end():]
    return any(re.match(r"(?:" + p + r")\b", rest) for p, _k, _b in SPATIAL)


#: One word a thing's name may have before it that the scene does not know ('next to the
#: wooden box', 'the jewelery box'), not a word that joins or says a place.
_ADJECTIVE = (r"(?!(?:and|or|but|then|is|are|was|to|of|on|in|at|by|it|them|me|us|left|right|"
              r"front|back|middle|centre|center|side|end|edge|corner|table|desk|where|what|"
              r"which|who|that|this|there|here|with|from|into|onto|than|not|all|one|other|"
              r"same|way)\b)[a-z]{3,}")


def _target_of(t: str, start: int) -> bool:
    """Does a binary spatial phrase end right before ``start`` (is what starts there the
    reference of a placement)?"""
    before = t[:start]
    return any(re.search(r"(?<![\w'])(?:" + p + r")\s+(?:" + _DET + r"\s+)*(?:" + _PART_OF
                         + r"\s+(?:" + _DET + r"\s+)*)?(?:" + _DET + r"\s+" + _ADJECTIVE
                         + r"\s+)?$", before)  # (not 'reckon the'; 'the wooden tray')
               for p, _k, binary in SPATIAL if binary)


def person_at(text: str) -> tuple[str, int] | None:
    """The person a phrase starting ``text`` refers to (after determiners), and its length."""
    m = re.match(r"\s*" + PERSON, text)
    if not m:
        return None
    p = m.group("p")
    if re.search(r"\b(?:kid|kids|child|children|baby|toddler|son|daughter)\b", p):
        who = "child"
    elif re.search(r"\b(?:me|myself)\b|^(?:my|our) (?:place|seat|setting|spot|chair)$", p):
        who = "speaker"
    elif re.search(r"\b(?:us|ourselves|two of us|both of us|each|all|everyone|everybody|"
                   r"diners|guests|people|adults|them)\b", p):
        who = "all"
    else:
        who = "other"
    return who, m.end()


#: What runs across a table and things wobble on: a crack, the join of an extension leaf.
_LINE_WORDS = (r"(?:crack|join|joint|ridge|seam|gap|groove|split|line|leaf|dip|bump|edge of the "
               r"leaf)")

#: The conjunction a reason clause may open with ('and', 'because', 'cos').
_SO = r"^(?:(?:and|but|because|cause|cos|as|since|so) )?"

#: The kinds of clause that tell why a wish was made and ask for no place of their own, so no
#: wish is read in them (understanding's reason reader excuses them), each by name.
MISHAP_KINDS: dict[str, str] = {
    # 'I keep catching it with my sleeve', 'the cat always knocks it', 'we tend to spill it'
    "habit of someone": (
        _SO + r"(?:i|we|she|he|they|you|(?:(?:we've got|we have|we've|i have|i've got|there's) )?"
        r"(?:(?:my|our|the|a|an) )?(?:\w+-year-old|toddler|baby|kid|kids|child|children|son|"
        r"daughter|cat|cats|dog|dogs|puppy|kitten|labrador|spaniel|terrier|pup|pet|parrot|rabbit|husband|"
        r"wife|partner|flatmate|roommate|little one|hand|hands|elbow|elbows|arm|arms|sleeve|"
        r"sleeves|knee|knees|bump|belly|tummy)(?: whose \w+| who| that)?)"
        r"(?:'ve|'s|'re)?(?: (?:always|often|usually|constantly|sometimes|just|never|still))*"
        r"(?: (?!(?:put|keep|want|wants|like|need|needs|place|move|set|have|could|would|can|"
        r"please|leave|lay|give|bring|so|but|or|if|the|it|them)\b)[a-z']+(?: (?:round|around|"
        r"about|on|at) (?:it|the \w+))?(?: and)?){0,3}?"
        r" (?:(?:keep|kept|keeps|tend to|tends to|end up|ends up) |(?:always|often|usually|"
        r"constantly|sometimes|never|still) )?(?:los[et]|loos[e]|lost|knock|catch|caught|"
        r"bump|spill|spilt|drop|forget|forgot|miss|misplac|break|broke|tip|hit|kick|elbow|snag|"
        r"smudg|smear|nudg|clip|clink|scratch|grab|chew|paw|swipe|clear|sweep|swish|wag|patrol|"
        r"prowl|jump|climb|does laps|do laps)\w*\b"
        # the same said on without its subject ('my little guy sits on my right and *swipes at
        # anything in reach*')
        r"|(?:^\s*|(?<=\band ))(?:who |that )?(?:always |often |usually |constantly )?(?:"
        r"swipes?|grabs?|knocks?|pulls?|bats?|paws?|reaches? for|goes? for) (?:at )?(?:anything|"
        r"everything|whatever|things|stuff)\b"),
    # 'it bugs me that the glass sits closer to me than the plate does': how it is now, the
    # thing complained of (the wish is said after it)
    "how it is now, complained of": (
        _SO + r"(?:(?:it|that|this) (?:really |always |kind of |just )?(?:bugs|annoys|irritates|"
        r"bothers|niggles|drives) (?:me|us)(?: (?:mad|nuts|crazy|up the wall))?|(?:i|we) "
        r"(?:really |just )?(?:hate|can't stand|cannot stand|don't like|do not like|dislike) "
        r"(?:it )?)(?: (?:a bit|a little|slightly))? (?:that|how|when)\b"),
    # 'the brush pokes out past the palette towards me', 'right now they stick out past it':
    # how a thing lies now, said as the trouble
    "how a thing sticks out now": (
        _SO + r"(?:(?:right now|at the moment|currently|now) ,? )?(?:the |my |our |that |this |"
        r"it |they |these |those )?(?:[a-z][\w']* ){0,3}(?:pokes?|sticks?|juts?|hangs?|overhangs?|"
        r"stick|poke) (?:out|over)\b"),
    # 'the remote keeps getting buried', 'the candle keeps dripping': a thing's own habit
    "habit of a thing": (
        _SO + r"(?!(?:please|just|can|could|would|will|and|so|then|also|do|don't|always) )"
        r"(?:the |my |our |that |this |it |they )?(?:[a-z][\w']*(?: |'s ))"
        r"{0,4}(?:keeps|keep|kept) (?:on )?(?:(?:getting|gettin|being) [a-z]+|"
        r"(?![a-z]*thing\b)[a-z]+ing)\b"),
    # 'that old bulb gets properly hot', 'the wood goes sticky': how a thing is or gets
    "what a thing gets like": (
        _SO + r"(?:the |my |our |that |this |it |they )(?:[a-z][\w']* ){0,3}(?:gets?|goes|go|"
        r"is|are|'s|'re|can get|turns?) (?:(?:properly|really|very|so|quite|pretty|too|a bit|"
        r"super|way) )?(?:hot|warm|cold|wet|sticky|dusty|bright|dim|loud|greasy|dirty|grubby|"
        r"smeary|scratched|stained|wobbly|slippery)\b"),
    # 'I run the laptop as a second screen now', 'we use the tray as a coaster'
    "what it serves as": (
        _SO + r"(?:i|we|she|he|they) (?:run|runs|use|uses|treat|treats|have|has|keep|keeps) "
        r"(?:the |my |our |that |this )?[a-z]+ as (?:a|an|my|our)\b"),
    # 'there's a ridge where it joins, running front to back down the middle'
    "a flaw of the table": (
        _SO + r"(?:there(?:'s| is) (?:a|an) (?:\w+ )?" + _LINE_WORDS + r"\b|(?:running|that runs|"
        r"which runs) (?:from )?(?:the )?(?:front to (?:the )?back|back to (?:the )?front|left to "
        r"right|side to side)[\w ]{0,20}?\b(?:down|along|through|across) the (?:very )?(?:middle|"
        r"centre|center)\b)"),
    # 'we've pulled the extension leaf out'
    "what we did to the table": (
        _SO + r"(?:we've|we have|i've|i have|we|i) (?:just )?(?:pulled|put|taken|added|opened|"
        r"folded)\b[\w ]{0,20}\b(?:leaf|leaves|extension|flap)\b"),
    # 'the two candles and the vase make a row straight across my view of the television'
    "what is in the way": (
        _SO + r"[\w' ]{0,50}\b(?:make|makes|form|forms|is|are) a (?:row|line|wall) (?:straight |"
        r"right )?(?:across|in front of|blocking)\b"),
    # 'my mirror tilts', 'the lamp wobbles'
    "what a thing does": (
        _SO + r"(?:(?:the |my |our |that |this )[a-z]+(?: [a-z]+)? (?:tilts|wobbles|rocks|leaks|"
        r"drips|squeaks|sticks|swivels|creaks)|(?:the |my |our |those |these )?[a-z]+s (?:wobble|"
        r"rock|tip|tip over|slide|fall over|topple)(?: (?:on|over) it)?)\b"),
    # 'when I angle it back the top bangs into the wall'
    "what goes wrong when": (
        _SO + r"(?:when|whenever|every time|each time|if) (?:i|we|you|she|he|they)\b[\w' ]{0,60}?"
        r"\b(?:bangs?|hits?|knocks?|falls?|tips?|catches|touch(?:es)?|scrapes?|wobbles?|spills?|"
        r"slides?|drips?)\b"),
    # 'ppl grab their own', 'everyone helps themselves'
    "how we serve ourselves": (
        _SO + r"(?:people|ppl|everyone|everybody|we|they|guests|folks) (?:just |all )?(?:grab|"
        r"grabs|help|helps|serve|serves|take|takes) (?:their own|our own|themselves|ourselves)\b"),
    # 'I'm chronically late in the mornings', 'we're always in a rush'
    "how we are of late": (
        _SO + r"(?:i'm|i am|we're|we are) (?:(?:always|chronically|often|usually|so|very|really|"
        r"quite|a bit|pretty|constantly|forever) )*(?:late|busy|rushed|in a (?:rush|hurry)|"
        r"short[ -]sighted|long[ -]sighted|forgetful|tired|knackered)\b"),
    # 'while I'm doing my face', 'when we're eating'
    "what we are doing then": (
        r"^(?:(?:while|when|whenever|as|and) )?(?:i'm|i am|we're|we are|she's|he's|they're) "
        r"(?!(?:sitting|sat|seated|putting|placing|setting|laying|moving|hoping|wanting|"
        r"asking|thinking|planning|going to)\b)[a-z]+ing\b"),
    # 'I'd actually see the time', 'then we could reach it'
    "what it lets us do": (
        r"^(?:(?:and|then|so|because|that way) )?(?:i'd|we'd|i would|we would|i could|we could|"
        r"i can|we can|i'll|we'll)(?: (?:actually|then|finally|easily|at least|still|also|"
        r"properly))? (?:see|reach|read|watch|get to|grab|find|spot|be able to)\b|"
        # 'so i can just lift the lot away': what the place is for, not a place
        r"^(?:so (?:that )?)?(?:i|we) (?:can|could)(?: (?:just|easily|quickly|simply|then|"
        r"still|also))? (?!(?:put|place|keep|set|lay|leave|stack|pile|move|stand|have|store|fit|"
        r"squeeze|slide|push|pop|stick|hang|tuck|go|sit|be|stay|live|lie|rest|come|get|make|"
        r"arrange|line|sort|group|spread|turn|rotate|swap|shift|bring|pull)\b)[a-z]+\b"),
    # 'there are dried flowers in the vase at the moment', 'there's a crack in it'
    "what is there now": (
        _SO + r"there(?:'s| is| are|'re) [\w' ]{0,40}?\b(?:at the moment|right now|currently|today|"
        r"this week|these days|now)\b"),
    # 'I get nervous with naked flames that close', 'we get annoyed'
    "how it makes us feel": (
        _SO + r"(?:i|we|she|he|they) (?:get|gets|feel|feels|am|'m|are|'re|is|'s) (?:(?:so|really|"
        r"a bit|quite|very|a little|super|kind of) )?(?:nervous|anxious|worried|scared|paranoid|"
        r"twitchy|annoyed|fed up|irritated|stressed|uneasy|jumpy)\b"),
    # 'I'm a messy eater', 'we're clumsy people'
    "what we are like": (
        _SO + r"(?:i'm|i am|we're|we are) (?:a |an )?(?:(?:bit of a|very|really|such a|quite a|"
        r"bit) )?(?:messy|clumsy|slow|sloppy|careless|fussy|big|heavy|neat|tidy) (?:eaters?|"
        r"person|people|ones?|workers?|sort|type)\b"),
    # 'I always put my feet up on it'
    "where we rest": (
        _SO + r"(?:i|we) (?:(?:always|often|usually|like to) )?(?:put|rest|prop|have) (?:my|our) "
        r"(?:feet|legs|elbows|arms)\b"),
    # 'it looks daft there'
    "how it looks": (
        _SO + r"(?:the |my |that |this |it )?[\w ]{0,30}?\b(?:looks?|seems?) (?:a bit |really |"
        r"so |pretty |rather |kind of |a little )?(?:daft|silly|odd|weird|wrong|messy|untidy|"
        r"awkward|strange|funny|off|rubbish)\b"),
    # 'the lamp is standing in front of the screen', 'the pile is floating away from the
    # corner': where a thing stands now, said before the wish that moves it
    "where it stands now": (
        _SO + r"(?:the|my|our|that|this) (?:[a-z]+ ){0,3}?(?:is|are|'s|'re) (?:currently |now |"
        r"still |always |just |kind of |sort of )?(?:standing|sitting|lying|resting|perched|"
        r"parked|floating|hanging|stuck|wedged|crammed|squashed|hiding|blocking|covering)\b|"
        # 'sat in the middle like that it hides the telly'
        + _SO + r"(?:sat|stood|sitting|standing|lying|perched|stuck|parked) [\w' ]{0,40}?\blike "
        r"(?:that|this)\b"),
    # 'the perfume line beside the mirror is a faff to reach': how hard it is to get at
    "what is hard to reach": (
        _SO + r"(?:the|my|our|that|this) [\w' ]{0,40}?\b(?:is|are|'s|'re) (?:a (?:real |bit of a |"
        r"total |right )?(?:faff|pain|nuisance|hassle|bother|stretch|struggle|chore)|(?:so |too |"
        r"really |a bit |quite )?(?:hard|awkward|difficult|tricky|annoying|impossible)) to "
        r"(?:reach|get to|grab|get at|see|use)\b"),
    # 'at the moment ...'
    "how things are now": (
        _SO + r"(?:at the moment|right now|currently|at present|as it is|at the minute)\b"),
    # 'I work on it all day'
    "how we work": (
        _SO + r"(?:i|we) (?:do|work on|play|spend)\b[\w ]{0,30}?\b(?:all day|every day|for hours|"
        r"a lot|all the time)\b"),
    # 'the view matters more'
    "what matters": r"\b(?:matters?|counts?) (?:\w+ )?more\b",
    # 'she's the one who reads'
    "who does it": (
        _SO + r"(?:she|he|they)(?:'s| is|'re| are) the ones? (?:who|that)\b"),
    # 'it saves me reaching', 'that frees up the middle'
    "what it spares": (
        _SO + r"(?:it |that |this |which )?(?:(?:saves?|spares?) (?:me|us|him|her|them) (?:\w+ing|"
        r"the)\b|(?:frees?|opens?) up\b)"),
    # 'the vase blocks the view'
    "what it hides": (
        _SO + r"(?:the |my )?[a-z][\w ]{0,29}? (?:hides|blocks|obscures|covers up) (?:the|my|our|"
        r"its|their)\b"),
    # 'my back is sore'
    "how we are": (
        _SO + r"(?:my|his|her|their|our) (?:hearing|eyesight|eyes|sight|back|knees?|wrists?|"
        r"arms?|hands?|shoulders?) (?:isn't|is not|'s not|aren't|are not|is bad|is poor|are bad|"
        r"hurts?|is sore|are sore|is weak|is playing up)\b"),
    # 'every evening I pick up one magazine and the remote together'
    "what is used together": (
        _SO + r"(?:(?:every|each) (?:evening|morning|night|day|time) )?(?:i|we) (?:always |usually "
        r"|often |normally |tend to )?(?:pick up|grab|carry|use|pick|take up)\b[^,.;:!?]*?\b"
        r"(?:together|at the same time|at once|in one go)\b"),
    # 'it works better there'
    "what works better": (
        _SO + r"(?:it|that|this|they) (?:fits?|works?|looks?|sits?) (?:much |a lot |so much )?"
        r"better\b"),
}

#: Any of them.
MISHAP = "|".join(f"(?:{p})" for p in MISHAP_KINDS.values())


def reason_kind(clause: str) -> str | None:
    """The kind of reason (a ``MISHAP_KINDS`` name) a clause gives, if it gives one."""
    return next((name for name, p in MISHAP_KINDS.items() if re.search(p, clause)), None)


def read_wishes(t: str, clauses: list[Clause], groups: list[Group], negated: list,
                sizes: dict[str, float], everything: list[str]) -> list[Wish]:
    """Every wish the clauses hold (see the module's docstring)."""
    out: list[Wish] = []
    for clause in clauses:
        if re.search(MISHAP, t[clause.start:clause.end].strip(" ,")):
            continue  # 'i always lose it on there': a reason, not a place
        inside = [g for g in groups if clause.start <= g.start < clause.end]
        whole = _whole_table(t, clause, negated, everything)
        before = len(out)
        for i, g in enumerate(inside):
            nxt = inside[i + 1] if i + 1 < len(inside) else None
            previous = next((h for h in reversed(groups) if h.end <= g.start
                             and h.objects != everything), None)
            if _target_of(t, g.start) and re.match(r"\s*,?\s*(?:on|to|at) (?:its|their) (?:left"
                                                   r"|right)\b", t[g.end:]):
                continue  # 'next to the keyboard on its left': the keyboard's side, said of
                # what goes next to it (``_beside_on_a_side``), not a place for the keyboard
            g = _rest_of_target(t, g, out, before)
            if any(w.span[0] < g.start and g.end < w.span[1] and w.span[1] <= clause.end
                   and g.objects != w.objects for w in out[before:]):
                continue  # 'the keys off the tray onto the table next to the vase': the
                # words after the tray are already read, with the keys as their subject
            wish = _after(t, clause, g, nxt, negated, sizes, previous, out)
            verbs = _VERBS_OF.get(wish.kind) if wish is not None else None
            if verbs:  # 'stack the plates on top of each other', 'split the magazines into
                # two piles', 'line the perfumes up from front to back'
                verb = re.search(r"\b(?:" + verbs + r")(?: up)?\s+(?:" + _DET + r"\s+)*$",
                                 t[clause.start:g.start])
                if verb:
                    wish.span = (clause.start + verb.start(), wish.span[1])
            if wish is not None and wish.kind == "together" and len(wish.objects) >= 2 and \
                    re.search(r"\b(?:pile|stack|heap)(?: up)?\s+(?:" + _DET + r"\s+)*$",
                              t[clause.start:g.start]):  # 'pile both plates up together'
                wish.kind = "stack"
            if wish is None:
                wish = _verb_first(t, clause, g, negated, sizes)
            stacked = re.search(r"(?<!the )(?<!a )(?<!that )(?<!this )\b(?:stack|pile|heap)"
                                r"(?: up)?\s+(?!of\b)(?:" + _DET + r"\s+)*$",
                                t[clause.start:g.start])  # the verb, not 'the pile of
            if stacked and wish is not None and wish.kind not in (
                    "stack", "together", "piles", "row", "apart") and len(g.objects) >= 2:
                # 'stack both plates in front of me': one pile, and there
                start = clause.start + stacked.start()
                out.append(Wish("stack", list(g.objects), t[start:g.end], (start, g.end)))
            while wish is not None:
                _except(t, clause, wish, inside)
                out.append(wish)
                wish = _and_then(t, clause, g, wish, inside, negated, sizes, previous)
        own = [w for w in out[before:] if w.kind in ("clear_edges", "clear_centre")]
        out += [w for w in whole if not any(o.kind == w.kind and o.span[0] < w.span[1]
                                            and w.span[0] < o.span[1] for o in own)]
        out += _turned(t, clause, groups, out)
        out += _nothing_else(t, clause, out, everything)
        out += _nothing_beyond(t, clause, inside)
        out += _wholly_past_middle(t, clause, groups, sizes)
        out += _fronted_holder(t, clause, inside, negated, groups)
        out += _nothing_on(t, clause, groups, out, everything)
        out += _off_the_line(t, clause, everything)
        out += _nothing_in_region(t, clause, groups, everything)
        if not any(w.kind == "clear_region" and w.span[1] > clause.start for w in out):
            out += _kept_clear(t, clause, everything)
        out += _nothing_on_the_other_side(t, clause, out)
        if not inside or all(_target_of(t, g.start) for g in inside):
            out += _elliptic(t, clause, groups, out, negated, sizes, inside, clauses)
    out = _now_in_complaints(t, clauses, out)
    out = _now_before_a_move(t, clauses, out)
    out = [w for wish in out for w in _corner_apiece(wish)]
    out = [w for wish in out for w in _fraction_apiece(wish)]
    out = [_on_nothing(w, everything) for w in out]
    out += _each(t, clauses, groups, out)
    out += _piles_said(t, groups, out)
    out += _pile_named(groups, out)
    out += _sequences(t, groups, everything)
    out = _in_that_order(t, groups, out)
    out = _same_thing_other_side(t, out)
    out = _piles_side_by_side(t, out)
    out += _middle_of_that_edge(t, out)
    _complete(out)
    excepted(t, out, groups, everything)
    out = _beside_on_a_side(t, out)
    out = _nearer_than(t, groups, out)
    out = _one_apiece(t, groups, out)
    out = _one_line(t, out)
    out = _sides_in_a_row(t, out)
    _centre_across(out)
    _contrasts(out)
    _converses(out)
    _other_ends(out)
    out += _lying_along(out)
    _touching_it(t, out)
    out += _stays_said(t, groups, out, everything)
    out = [w for w in out if not (w.kind == "flank" and len(w.objects) == 1 and re.search(
        r"\beither side\b(?! of)", w.text))]  # ('the laptop can go either side': no side
    # asked, and one thing flanks nothing)
    out = _past_a_thing(t, out)
    out += _their_sides_on_an_edge(t, groups, out, everything)
    out = _sides_level_on_an_edge(t, out)
    _moved_until_an_edge(t, out)
    out = _against_its_edge(t, out)
    _same_gap_each_side(t, out)
    _wholly(t, out)
    _snug_on_its_side(t, out)
    _part_of_the_holder(t, out)
    return _that_end(_one_and_the_other(out))


def _part_of_the_holder(t: str, wishes: list[Wish]) -> None:
    """'the mouse on top of the laptop, on the right-hand half': a half said after a thing
    is put on another is a part of that other (``end_of`` on it), not of the table."""
    for w in wishes:
        said = re.fullmatch(r"(?:(?:over |right |just )?(?:on|in|onto|into) )?the (?:very )?"
                            r"(?P<side>left|right|front|back|near|far)(?:[ -]hand)? (?:half|part|"
                            r"bit|area|portion|section|end|side)(?: bit)?(?: of (?:it|them))?",
                            w.text) if w.kind == "half" and not w.negated else None
        sentence = max(t.rfind(c, 0, w.span[0]) for c in ".!?") + 1
        framed = next((v for v in wishes if v.kind == "on" and v.targets and not v.negated
                       and re.fullmatch(r"(?:on|onto|in|inside|on top of) (?:the|my|our) "
                                        r"[a-z]+", v.text) and sentence <= v.span[0] <
                       w.span[0] and set(v.objects) == set(w.objects)), None) \
            if w.kind == "half" and not w.negated and w.detail.get("half") in (
                "left", "right", "front", "back") else None
        if said is None and framed is None:
            continue  # ('on the tray please put the remote in front': on the tray's front)
        on = framed or next((v for v in reversed(wishes) if v.kind == "on" and v.targets and
                             not v.negated and sentence <= v.span[0] < w.span[0]), None)
        if on is None or (w.objects and set(w.objects) != set(on.objects)):
            continue
        side = said.group("side") if said else w.detail["half"]
        w.kind, w.objects, w.targets = "end_of", list(on.objects), list(on.targets)[:1]
        w.detail = {"side": {"front": "near", "back": "far"}.get(side, side)}
    for on in [v for v in wishes if v.kind == "on" and v.targets and not v.negated]:
        stop = min((i for i in (t.find(c, on.span[1]) for c in ".!?") if i >= 0),
                   default=len(t))
        for m in re.finditer(r"\b(?:on|in|onto|into) the (?:very )?(?P<side>left|right|front|"
                             r"back|near|far)(?:[ -]hand)? (?:half|part|bit|area|portion|"
                             r"section|end)(?: bit)?(?: of (?:it|them|the \w+))?",
                             t[on.span[1]:stop]):
            a, b = on.span[1] + m.start(), on.span[1] + m.end()
            if any(v.span[0] <= a < v.span[1] for v in wishes):
                continue  # ('on top of it, on the right-hand half of it': said alone)
            side = m.group("side")
            wishes.append(Wish("end_of", list(on.objects), t[a:b], (a, b),
                               targets=list(on.targets)[:1],
                               detail={"side": {"front": "near", "back": "far"}.get(side,
                                                                                    side)}))


def _touching_it(t: str, wishes: list[Wish]) -> None:
    """'snug against the left end of the mirror, touching it': touching said of the thing a
    wish just placed against is that wish, snug (its words joined to it); said of an edge
    ('right up to her edge of the table, touching it'), the edge flush."""
    for w in wishes:
        edge = w.kind == "edge"  # 'right down to the edge so it's touching it': flush
        if w.negated or (not edge and (w.kind not in ("next", "left", "right", "front",
                                                      "behind") or not w.targets)):
            continue
        at = w.span[1] + re.match(r"(?: of the (?:\w+ )?(?:table|desk))?" if edge else "",
                                  t[w.span[1]:]).end()
        m = re.match(r"\s*,?\s*(?:and |so (?:that )?)?(?:(?:it's|its|it is|they're|they are) )?"
                     r"(?:just |actually |properly )?touching (?:it|them|each other|one another)"
                     r"\b", t[at:])
        if m and not any(v.span[0] < at + m.end() and v.span[0] >= w.span[1]
                         for v in wishes if v is not w):
            w.detail["flush" if edge else "snug"] = "yes"
            w.span = (w.span[0], at + m.end())
            w.text = t[w.span[0]:w.span[1]].strip()


#: A move said to go on until the thing touches an edge: 'until it meets his edge of the
#: table', 'till its touching my side's edge of the desk', 'till it hits the back edge'.
_UNTIL_AN_EDGE = (r"[\s,]*(?:until|till|til|'til|so that|so) (?:it'?s touching |it'?s (?:right )?"
                  r"(?:up )?against |(?:it|they) (?:meets?|reach(?:es)?|touch(?:es)?|hits?|is "
                  r"touching|'s touching|s touching|are touching|'re touching|comes? (?:right )?"
                  r"up against|is (?:right )?(?:up )?against|'s (?:right )?(?:up )?against) )(?:"
                  r"(?:the|my|our)|(?P<whose>his|her|their|your))?\s*(?:(?:side's|own|end's) )?"
                  r"(?:(?P<e>front|back|near|far|left|right)(?:[ -]hand)? )?edge(?: of the "
                  r"(?:\w+ )?(?:table|desk))?\b")
#: The edge a move's way comes to (``shift``'s ``dir``), as an ``edge`` wish names it.
_WAY_EDGE = {"forward": "near", "closer": "near", "away": "far", "left": "left",
             "right": "right"}


def _moved_until_an_edge(t: str, wishes: list[Wish]) -> None:
    """'slide it forward until it meets his edge of the table': a move that goes on until
    the thing touches an edge ends at that edge, touching it (an ``edge`` wish, flush; the
    edge the way comes to when none is named; a person's own edge from their seat)."""
    for w in wishes:
        if w.kind != "shift" or w.negated or w.detail.get("dir") not in _WAY_EDGE:
            continue
        m = re.match(_UNTIL_AN_EDGE, t[w.span[1]:])
        if m is None:
            continue
        edge = m.group("e") or _WAY_EDGE[w.detail["dir"]]
        if m.group("whose") and not m.group("e"):
            w.people = ["other"]
            edge = None  # their own edge: the near one as they sit
        w.kind, w.detail = "edge", {"flush": "yes", **({"edge": edge} if edge else {})}
        w.span = (w.span[0], w.span[1] + m.end())
        w.text = t[w.span[0]:w.span[1]].strip()


#: A side of the things just named said on a table edge: 'their front edges sit right on the
#: front edge of the desk', 'their front ends all on the front edge of table'.
_THEIR_SIDES_ON = (r"\b(?:their|its) (?P<part>front|back|left|right|near|far)(?:[ -]hand)? "
                   r"(?:edges?|sides?|ends?|faces?)\s+(?:(?:all|both|each)\s+)?(?:(?:sit|sits|are|"
                   r"is|rest|rests|go|goes|lie|lies|should (?:be|sit|go)|must be|need to be|"
                   r"sitting|resting)\s+)?(?:(?:right|just|exactly|flush|hard|all)\s+)?(?:on|at|"
                   r"against|touching|along|to|flush with) (?:the (?:\w+ )?(?:table|desk)'s |the )?"
                   r"(?:very )?(?P<edge>front|back|left|right|near|far)(?:[ -]hand)? edge(?: of "
                   r"(?:the )?(?:\w+ )?(?:table|desk))?\b")


def _their_sides_on_an_edge(t: str, groups: list[Group], wishes: list[Wish],
                            everything: list[str]) -> list[Wish]:
    """'Could keyboard and mouse come forward so that their front edges sit right on the
    front edge of the desk': the things named last before it, each on that edge, touching
    it (an ``edge`` wish, flush), where no wish says so already."""
    out = []
    for m in re.finditer(_THEIR_SIDES_ON, t):
        named = [g for g in groups if g.end <= m.start() and g.objects != everything]
        if not named or any(w.kind == "edge" and w.span[0] <= m.start() < w.span[1]
                            for w in wishes):
            continue
        out.append(Wish("edge", list(named[-1].objects), m.group(0), m.span(),
                        detail={"edge": m.group("edge"), "flush": "yes"}))
    return out


#: Things said level with one another, alone after the place that makes them so.
_LEVEL_ALONE = (r"[\s,;]*(?:(?:please|pls)[\s,;]*)?(?:and\s+)?(?:all\s+)?(?:level with (?:each "
                r"other|one another)|in (?:one|a) (?:even |straight |neat |single )?(?:line|row)|"
                r"lined up|even with (?:each other|one another)|flush with (?:each other|one "
                r"another))")


def _sides_level_on_an_edge(t: str, wishes: list[Wish]) -> list[Wish]:
    """'with their fronts right on the front edge, level with each other': the sides said
    on one edge are level by it; 'level' there is of the sides, not of the centres (a row at
    one depth that things of different depths could not keep with their fronts on the
    edge), so it joins the edge wish."""
    out = list(wishes)
    for w in wishes:
        if w.kind != "edge" or not re.search(r"\b(?:its|their) (?:front|back|left|right|"
                                             r"near|far)", w.text):
            continue
        level = next((v for v in out if v.kind == "row" and set(v.objects) == set(w.objects)
                      and 0 <= v.span[0] - w.span[1] <= 12 and re.search(
                          r"\b(?:level|even|line|lined|flush)\b", v.text)), None)
        if level is not None:
            out.remove(level)
            w.span = (w.span[0], level.span[1])
            w.text = t[w.span[0]:w.span[1]].strip()
            continue
        said = re.match(_LEVEL_ALONE, t[w.span[1]:])
        if said:
            w.span = (w.span[0], w.span[1] + said.end())
            w.text = t[w.span[0]:w.span[1]].strip()
    return out


#: Where a thing is, said as where it stays: 'where it is (now)', 'as they are', 'in its corner'.
_WHERE_IT_IS = (r"(?:(?:just|exactly|right)\s+)?(?:(?:where|as|how) (?:it|they|she|he) (?:is|are|"
                r"was|were|sits?|stands?|lies?)(?:\s+now)?|put|(?:(?:stacked|piled) )?(?:in|at) "
                r"(?:its|their) (?:usual |own |same |old )?(?:corner|spot|place|end|home))")
#: A thing said to stay after it is named: 'the rest stays stacked in its corner', 'hers stays
#: where it is', 'my glass no change', 'my sister's place stays exactly as it is'.
_STAYS_AFTER = (r"\s*,?\s*(?:can |should |will |must |has to |is to |needs to )?(?:(?:stays?|"
                r"remains?|staying|(?:is|are|be) (?:left|kept)) (?:" + _WHERE_IT_IS + r")|(?:"
                r"stays?|remains?)(?=\s*(?:[,.;!?]|$))|no change|unchanged|untouched|as (?:it|"
                r"they) (?:is|are))\b")
#: A thing left where it is by a verb said before it: 'leave everything else exactly where it
#: is', 'keep the keys where they are'.
_LEFT_BEFORE = r"\b(?:leave|keep|let)\s+(?:" + _DET + r"\s+)*$"


def _stays_said(t: str, groups: list[Group], wishes: list[Wish], everything: list[str]
                ) -> list[Wish]:
    """'The rest stays stacked in its corner', 'leave everything else exactly where it is':
    things said to stay are kept where the family puts them (a ``stay`` wish, judged and
    pulled); 'everything else' is all that no other wish moves."""
    moved = {o for w in wishes if not w.negated for o in w.objects}
    out = []
    for g in groups:
        after = re.match(_STAYS_AFTER, t[g.end:])
        before = re.search(_LEFT_BEFORE, t[:g.start]) if after is None else None
        where = re.match(r"\s+" + _WHERE_IT_IS + r"\b", t[g.end:]) if before else None
        if after is None and where is None:
            continue
        objects, rest = list(g.objects), set(g.objects) == set(everything)
        if rest and after is not None and re.match(r"\s*,?\s*(?:can|may|could)\b", after.group(0)):
            continue  # 'the other things can stay': leave to stay, no place asked of them
        if rest:  # 'everything else': all no other wish moves (``understanding`` takes off
            objects = [n for n in everything if n not in moved]  # what a measure moves)
        if not objects:
            continue
        start = before.start() if before else g.start
        stop = g.end + (after or where).end()
        out.append(Wish("stay", objects, t[start:stop].strip(), (start, stop),
                        detail={"rest": "yes"} if rest else {}))
    for m in re.finditer(r"\b(?:hers|his|theirs|(?:my|our|the) (?P<who>[a-z]+)'s (?:place|"
                         r"setting|things|stuff|side|place setting))(?=" + _STAYS_AFTER + r")",
                         t):  # 'hers stays where it is', 'my sister's place stays as it is'
        stop = m.end() + re.match(_STAYS_AFTER, t[m.end():]).end()
        child = re.fullmatch(r"kid|child|son|daughter|baby|toddler|boy|girl", m.group("who") or "")
        out.append(Wish("stay", [n for n in everything if n not in moved], t[m.start():stop],
                        (m.start(), stop), people=["child" if child else "other"],
                        detail={"theirs": "yes", "rest": "yes"}))
    return out


def _past_a_thing(t: str, wishes: list[Wish]) -> list[Wish]:
    """'chuck the napkin out past the glass on the right': beyond a thing is beside it on the
    side said after it (``left``/``right`` of it; the half the side words made alone goes);
    with no side said, beyond it as the speaker looks (``behind``)."""
    out = list(wishes)
    for w in wishes:
        if w.kind != "past_thing":
            continue
        side = re.match(r"\s*,?\s*(?:on|to|towards?|over on) (?:the|my|your|his|her|its) "
                        r"(?P<s>left|right)(?:[ -]hand)?(?: side)?\b", t[w.span[1]:])
        w.kind = side.group("s") if side else "behind"
        if side:
            said = (w.span[1], w.span[1] + side.end())
            out = [v for v in out if v is w or not (v.kind == "half" and (
                said[0] <= v.span[1] <= said[1] + 1))]
            w.span = (w.span[0], said[1])
            w.text = t[w.span[0]:w.span[1]].strip()
        sentence_end = w.span[1] + len(_sentence(t, w.span[1]))
        out = [v for v in out if v is w or not (  # '..., just beyond it': said again
            v.kind in ("behind", "beyond") and v.objects == w.objects and v.targets == w.targets
            and w.span[1] <= v.span[0] < sentence_end and re.search(r"\b(?:beyond|past)\b",
                                                                    v.text))]
    return out


#: An edge said as touched after an end was named: ', up against the edge', 'so it's touching
#: the edge', 'flush with that edge'.
_AGAINST_THE_EDGE = (r"[\s,;-]*(?:and |so (?:that )?(?:it's |it is |its )?)?(?:(?:right|hard|"
                     r"flush|pushed|shoved|snug|tight|butted) )?(?:up )?(?:against|touching|flush "
                     r"(?:with|to|against)|right to) (?:the|that|its) (?:very )?edge\b")


def _against_its_edge(t: str, wishes: list[Wish]) -> list[Wish]:
    """'go right at that end, up against the edge': an end of the table said, then its edge
    touched, is that edge, flush (an ``edge`` wish); the words join it, and an edge wish
    they made alone on the same things (no edge named: the near one) is that one."""
    out = list(wishes)
    for w in wishes:
        side = w.detail.get("side")
        if w.kind != "end" or w.negated or side not in ("left", "right"):
            continue
        m = re.match(_AGAINST_THE_EDGE, t[w.span[1]:])
        if m is None:
            continue
        stop = w.span[1] + m.end()
        inside = [v for v in out if v is not w and (w.span[1] <= v.span[0] < stop or (
            v.kind == "edge" and w.span[1] < v.span[1] <= stop))]
        if any(v.kind != "edge" or v.detail.get("edge") or v.objects != w.objects
               for v in inside):
            continue
        out = [v for v in out if v not in inside]
        w.kind, w.detail = "edge", {"edge": side, "flush": "yes"}
        w.span = (w.span[0], max([stop, *(v.span[1] for v in inside)]))
        w.text = t[w.span[0]:w.span[1]].strip()
    return out


#: Gaps said equal after a place between two things: 'with the same gap in front of it as
#: behind it', 'as much room on its left as on its right', 'an equal space to each'.
_SAME_GAP = (r"[\s,;.?!-]*(?:(?:yeah|yes|ok|okay|please|pls|mate|thanks)[\s,;.?!-]+)?(?:with |and "
             r"|so (?:that )?(?:there's |there is )?|leaving )?(?:the same|an "
             r"equal|equal|as much|the same amount of|just as much|same)\s+(?:gap|space|room|"
             r"distance|"
             r"clearance)s?\s+(?:(?:in front of|behind|on|to|before|after|at|either side of|on "
             r"either side of)\s+(?:its \w+|it\b|each|both|either(?: side)?|the \w+)\s*)?(?:as\s+"
             r"(?:behind|in front of|on|to|before|after|at)\s+(?:its \w+|it\b|the \w+)|to each|"
             r"to both(?: of them)?|from both(?: of them)?|"
             r"on (?:each|both|either) side|either side)?")


def _same_gap_each_side(t: str, wishes: list[Wish]) -> None:
    """'halfway between the keyboard and the monitor, with the same gap in front of it as
    behind it': a place between two things said with equal gaps to them is halfway between
    them (``detail['halfway']``, judged by ``wishes._between``); the words join the wish."""
    for w in wishes:
        if w.kind != "between" or w.negated or len(w.targets) < 2:
            continue
        m = re.match(_SAME_GAP, t[w.span[1]:])
        if m is None or not re.search(r"\b(?:gap|space|room|distance|clearance)", m.group(0)):
            continue
        w.detail["halfway"] = "yes"
        w.span = (w.span[0], w.span[1] + m.end())
        w.text = t[w.span[0]:w.span[1]].strip()


#: Verbs of moving a thing a way: 'slide the mug right a bit', 'move the monitor left'.
MOVE_VERBS = ("shift", "shifts", "shifted", "move", "moves", "moved", "slide", "slides", "slid",
              "nudge", "nudges", "nudged", "scoot", "scoots", "scooted", "budge", "shuffle",
              "shuffled", "inch", "push", "pushed", "shove", "shoved", "bump", "bumped")
_MOVE_VERB = r"\b(?:" + "|".join(MOVE_VERBS) + r")\b"
#: Nothing of a thing over the middle line: 'none of it is past the middle of the desk', 'no
#: part of it over the centre line'.
_NONE_PAST = (r"\b(?:none|no part|no bit|not any|nothing|not one bit|no piece) of (?:it|them|the "
              r"[a-z]+(?: [a-z]+)?) (?:is |are |goes |sticks out |pokes out |reaches |hangs |"
              r"crosses |should be |must be |will be |ends up )?(?:(?:past|beyond|over|across|"
              r"(?:on|to) the other side of) the (?:middle|centre|center|midline|mid-line|"
              r"halfway (?:line|mark|point))(?: line| point)?(?: of the (?:\w+ )?(?:table|desk))?"
              r"|(?:forward|in front|ahead|behind|back|left|right) of (?:halfway|the (?:middle|"
              r"centre|center)(?: line)?))")
#: A thing's whole footprint said on one side of the middle line: 'so that whole of it is
#: standing on left side of centre line', 'all of it to the right of the centre'.
_WHOLE_ON_A_SIDE = (r"\b(?:the )?(?:whole|all) of (?:it|them) (?:is |are )?(?:[a-z]+ )?(?:on|to|"
                    r"at) (?:the )?(?P<side>left|right|front|back)(?:[ -]hand)?(?: side| half)? of "
                    r"(?:the )?(?:centre|center|middle|mid)(?: ?line| point)?\b")
#: A half said of all of a thing: 'entirely in the left half', 'completely on the right side'.
_WHOLLY = (r"\b(?:entirely|wholly|completely|fully|totally|all of (?:it|them)|every bit of "
           r"(?:it|them)|the whole (?:of it|of them|thing))\b")


def _wholly(t: str, wishes: list[Wish]) -> None:
    """'shift left until none of it is past the middle', 'entirely in the left half': a half
    (or a move to one side) said of the whole footprint is that half, wholly
    (``detail['wholly']``, judged by ``wishes._half``); the words join the wish."""
    for w in wishes:
        if w.kind == "half" and w.detail.get("half") in ("left", "right", "front", "back") and \
                not w.negated and re.search(_WHOLLY, w.text):
            w.detail["wholly"] = "yes"
    for m in [*re.finditer(_NONE_PAST, t), *re.finditer(_WHOLE_ON_A_SIDE, t)]:
        sentence = max(t.rfind(c, 0, m.start()) for c in ".!?") + 1
        stop = min((i for i in (t.find(c, m.end()) for c in ".!?") if i >= 0), default=len(t))
        side = m.groupdict().get("side")
        said = [w for w in wishes if sentence <= w.span[0] < stop and not w.negated and (
            (w.kind == "shift" and w.detail.get("dir") in ("left", "right")) or (
                w.kind == "half" and w.detail.get("half") in ("left", "right", "front", "back")))
            and (side is None or side in (w.detail.get("dir"), w.detail.get("half")))]
        if not said:
            continue
        w = min(said, key=lambda v: abs(v.span[0] - m.start()))  # the nearest said
        if w.kind == "shift":
            w.kind, w.detail = "half", {"half": w.detail["dir"]}
        w.detail["wholly"] = "yes"
        w.span = (min(w.span[0], m.start()), max(w.span[1], m.end()))
        w.text = t[w.span[0]:w.span[1]].strip()


def _snug_on_its_side(t: str, wishes: list[Wish]) -> None:
    """'the remote behind the vase, right up against it', 'the palette brought right up to the
    mirror, snug against its front': snug said with a side of the same two things in the
    sentence is that side, snug (not a second place beside it)."""
    for w in wishes:
        if w.kind != "next" or not w.detail.get("snug") or w.detail.get("side") or w.negated:
            continue
        sentence = max(t.rfind(c, 0, w.span[0]) for c in ".!?") + 1
        stop = min((i for i in (t.find(c, w.span[1]) for c in ".!?") if i >= 0), default=len(t))
        side = next((v for v in wishes if v.kind in ("front", "behind", "left", "right")
                     and sentence <= v.span[0] < stop and v.objects == w.objects
                     and v.targets == w.targets and not v.negated), None)
        if side is not None:
            w.kind = side.kind
            side.detail["snug"] = "yes"


def _lying_along(wishes: list[Wish]) -> list[Wish]:
    """'lying flat against that edge', 'laid along the right-hand edge', 'lengthwise along the
    left edge': a thing by an edge, said as lying along it, lies against it (flush), turned
    so its long side runs with that edge (``turned``), unless a turn is said of it already."""
    out = []
    for w in wishes:
        edge = w.detail.get("edge") if w.kind == "edge" and not w.negated else None
        if edge not in ("front", "back", "near", "far", "left", "right") or not re.search(
                r"\b(?:(?:lying|lie|lies|laid|lay|laying|sitting|sits|resting|rests)\s+(?:(?:flat|"
                r"flush|neatly|lengthways|lengthwise)\s+)?(?:along|against)|(?:lengthways|"
                r"lengthwise|longways|longwise)\s+along)\b", w.text):
            continue
        w.detail["flush"] = "yes"  # its long side lies along the edge: against it
        if any(v.kind == "turned" and set(v.objects) & set(w.objects) for v in wishes):
            continue
        axis = "depth" if edge in ("left", "right") else "width"
        out.append(Wish("turned", list(w.objects), w.text, w.span, detail={"axis": axis}))
    return out


def _now_before_a_move(t: str, clauses: list[Clause], wishes: list[Wish]) -> list[Wish]:
    """'That knife and spoon row on the right of my plate - can you move it over to the left':
    a place said with no verb, then the same things moved by a pronoun, is where they are."""
    def clause_of(w: Wish) -> str:
        c = next((c for c in clauses if c.start <= w.span[0] < c.end), None)
        return t[c.start:c.end] if c is not None else ""

    asking = r"\b(?:should|could|can|would|will|want|wanted|need|needs|like|please|pls|let|have|" \
             r"make|keep|leave|go|goes|sit|sits|stand|stands|be)\b"
    moving = r"\b(?:move|shift|bring|slide|push|put|take|pop|stick|swap|get|lift|pick)\b"
    out = []
    for i, w in enumerate(wishes):
        later = next((o for o in wishes[i + 1:] if set(o.objects) == set(w.objects)
                      and re.match(r"\s*(?:it|them|they|those)\b", o.text)), None)
        said = clause_of(w)  # ('take the keys off the tray and put them by the vase': a move)
        if later is not None and not re.search(_PUT_VERB + "|" + asking + "|" + moving, said) \
                and re.search(moving, clause_of(later)):
            continue
        out.append(w)
    return out


def _now_in_complaints(t: str, clauses: list[Clause], wishes: list[Wish]) -> list[Wish]:
    """A complaint of how far or near a thing stands says where it stands now too ('the
    hairbrush is too far from me *at the end*'): that region is not asked for."""
    out = []
    for w in wishes:
        clause = next((c for c in clauses if c.start <= w.span[0] < c.end), None)
        if clause is not None and w.kind in REGION_KINDS and w.kind != "reach" and any(
                o is not w and o.objects == w.objects and clause.start <= o.span[0] <= w.span[0]
                and re.search(_TOO, o.text) for o in wishes):
            continue
        out.append(w)
    return out


def _one_line(t: str, wishes: list[Wish]) -> list[Wish]:
    """A line said to run front to back ('lined up along the right-hand edge: mouse nearest
    me, then the mug, then the lamp', 'turn that row so it runs front to back') is the line:
    a row of the same things (left to right) said with it is that line, not another one, and
    of two orders of the same line the later, which says who goes where, stands; so does
    the later of two turns of the same things in one sentence ('turn the palette sideways,
    so its long side goes from front to back': front to back)."""
    lines = [w for w in wishes if w.kind == "sequence" and w.detail.get("axis") == "depth"
             and not w.negated]
    out = []
    for w in wishes:
        if (w.kind in ("row", "turned") or w.detail.get("asked") == "row") and any(
                set(w.objects) <= set(s.objects) and len(
                w.objects) >= 2 for s in lines):
            continue  # the row is the line said another way
        if w in lines and any(s is not w and set(s.objects) == set(w.objects)
                              and s.span[0] > w.span[0] for s in lines):
            continue  # said again later with its order
        later = next((s for s in wishes if s.kind == "turned" and s is not w
                      and not s.detail.get("converse_of") and not w.detail.get("converse_of")
                      and set(s.objects) == set(w.objects) and s.span[1] > w.span[1]
                      and s.detail.get("axis") != w.detail.get("axis")
                      and not re.search(r"[.!?]", t[w.span[1]:s.span[1]])), None)
        if w.kind == "turned" and later is not None:  # turned, and then said which way: one
            later.span = (min(later.span[0], w.span[0]), later.span[1])  # wish over both
            later.text = t[later.span[0]:later.span[1]].strip()
            continue
        out.append(w)
    return out


#: The side a thing placed beside another goes, said after it: 'beside the monitor on the
#: monitor's left', 'next to the plate, on the right', 'alongside it on its left'.
_SIDE_AFTER = (r"\s*,?\s*(?:(?:just|right|over) )?(?:on|to|at) (?:the |its |their |his |her )?"
               r"(?:(?P<whose>[a-z]+)'s )?(?P<lr>left|right)(?:[ -]hand)?(?: side)?\b(?!\s+of\b)"
               r"(?!(?:[ -]hand)?\s+(?:edge|end|half|corner|third)\b)")


def _beside_on_a_side(t: str, wishes: list[Wish]) -> list[Wish]:
    """A ``next`` wish followed by the side of its target ('the laptop beside the monitor on
    the monitor's left'): beside it on that side (``detail['side']``), one wish over both
    phrases. The words after it are not a wish of their own: 'on the left' there is not the
    table's left half, nor does it move the monitor."""
    out = list(wishes)
    for w in wishes:
        if w.kind != "next" or w.negated or len(w.targets) != 1 or w.detail.get("side"):
            continue
        sided = next((o for o in wishes if o.kind == "next" and o.detail.get("side") and
                      o.objects == w.objects and o.targets == w.targets), None)
        if sided is not None:  # 'to the tray's left, alongside it': on that side, said again
            w.detail["side"] = sided.detail["side"]
        m = re.match(_SIDE_AFTER, t[w.span[1]:])
        if not m:
            continue
        whose = m.group("whose")
        if whose and not kind_of(w.targets[0]).startswith(whose.rstrip("s")) and whose not in (
                w.targets[0], *w.targets[0].split("_")):
            continue  # 'beside the plate on my guest's left': someone's side, not the plate's
        stop = w.span[1] + m.end()
        w.detail["side"] = m.group("lr")
        gone = [o for o in out if o is not w and o.span[0] >= w.span[0]
                and w.span[1] < o.span[1] <= stop]
        out = [o for o in out if not any(o is g for g in gone)]
        w.span = (w.span[0], stop)
        w.text = t[w.span[0]:stop].strip()
    return out


def _that_end(wishes: list[Wish]) -> list[Wish]:
    """'that end': the end named before it ('the right-hand end is for my sketchbook, so
    keep that end clear'), where one was; said again of the same things, it is the same
    wish. With none named before, the end where the user sits (``context``)."""
    out: list[Wish] = []
    side = None
    for w in sorted(wishes, key=lambda w: w.span[0]):
        if w.kind in ("end", "clear_region") and w.detail.get("that") and side:
            w.detail.pop("that")
            w.detail["side"] = side
            same = next((o for o in out if o.kind == w.kind and o.objects == w.objects
                         and o.detail == w.detail), None)
            if same is not None:  # said again: the one wish, over both sayings
                same.span = (same.span[0], max(same.span[1], w.span[1]))
                continue
        elif w.kind in ("end", "clear_region") and w.detail.get("side") in ("left", "right"):
            side = w.detail["side"]
        out.append(w)
    return out


_CONVERSE = {"front": "behind", "behind": "front", "left": "right", "right": "left"}


def _converses(wishes: list[Wish]) -> None:
    """'Both candles in front of it, with the vase behind them': the second says the first
    again from the other side; it is judged, and asks no relations of its own
    (``detail['converse_of']``), which would line the vase up with one candle of the two
    the first lines up with it."""
    for i, w in enumerate(wishes):
        for v in wishes[:i]:
            if (not w.negated and not v.negated and _CONVERSE.get(v.kind) == w.kind
                    and set(w.objects) == set(v.targets) and set(w.targets) == set(v.objects)):
                w.detail["converse_of"] = v.text
                break


#: Places a thing is put that are not at its target's side: 'not beside it' after one of
#: them is the contrast ('the napkin on the plate, not beside it'), not a distance.
_NOT_SIDE_BY_SIDE = ("on", "front", "behind", "under", "stack")


def _contrasts(wishes: list[Wish]) -> None:
    """'On the plate, not beside it', 'behind the keyboard rather than beside it': a
    negated 'next to' on the thing a place of another kind was just said against denies
    that it stands at its side (judged, ``wishes._beside``), not that it is near."""
    for w in wishes:
        if w.kind != "away" or w.detail.get("asked") != "next" or not w.targets:
            continue
        if any(o is not w and not o.negated and o.kind in _NOT_SIDE_BY_SIDE
               and o.objects == w.objects and o.targets == w.targets for o in wishes):
            w.kind, w.detail["asked"] = "unsupported_negation", "beside"


_EXCEPT = r"\s*,?\s*(?:apart from|except(?: for)?|but not|other than|excluding|aside from|" \
          r"besides|save for|not including)\s+(?:" + _DET + r"\s+)*"


def _except(t: str, clause: Clause, wish: Wish, inside: list[Group]) -> None:
    """'keep all of it close to me *apart from the mirror*': the objects named after an
    exception leave the wish (and its words are the wish's)."""
    m = re.match(_EXCEPT, t[wish.span[1]:clause.end])
    if not m:
        return
    at = wish.span[1] + m.end()
    named = next((h for h in inside if h.start == at), None)
    if named is None:
        return
    kept = [n for n in wish.objects if n not in named.objects]
    if kept:
        wish.objects = kept
        wish.span = (wish.span[0], named.end)
        wish.text = t[wish.span[0]:named.end].strip()


def _pile_named(groups: list[Group], wishes: list[Wish]) -> list[Wish]:
    """'The magazine pile is floating away from the corner ... push it into the corner': a
    group named as a pile ('the magazine pile', not 'the pile' alone, which may be what is
    left of one) is one pile, whatever the family would split off it."""
    out: list[Wish] = []
    for g in groups:
        piled = [n for n in g.objects if kind_of(n) == kind_of(g.objects[-1])] if \
            g.objects else []  # ('the tray and the magazine pile': the magazines)
        if len(piled) >= 2 and re.search(r"\b(?!(?:the|that|this|a|one)\b)[a-z]+ (?:stack|pile|"
                                         r"heap)$", g.text) and not any(
                w.kind in ("stack", "piles", "apart", "row") and set(piled) & set(w.objects)
                for w in (*wishes, *out)):
            out.append(Wish("stack", piled, g.text, (g.start, g.end)))
    return out


def _piles_said(t: str, groups: list[Group], wishes: list[Wish]) -> list[Wish]:
    """'The pile of magazines behind the vase': a group said as a pile stays one (a
    ``stack``), and a place asked of it is asked of the pile, its bottom one, which the
    rest stand on."""
    out = []
    for g in groups:
        said = re.search(r"\b(?:the |a |my |our |that |this )?(?:pile|stack|heap)s? of\s+(?:the\s+"
                         r"|my\s+)?$", t[max(0, g.start - 24):g.start])
        if not said or len(g.objects) < 2:
            continue
        for w in wishes:  # every place asked of that group (its ellipses too)
            if w.objects == g.objects and w.kind not in ("stack", "piles", "not_on"):
                w.objects = g.objects[:1]
        start = g.start - (len(t[max(0, g.start - 24):g.start]) - said.start())
        out.append(Wish("stack", list(g.objects), t[start:g.end].strip(), (start, g.end)))
    return out


#: Verbs said before a group that a wish on it read after the group carries out.
_VERBS_OF = {"stack": r"stack|pile", "on": r"stack|pile",
             "piles": r"stack|pile|split|divide|sort|separate|arrange|put",
             "sequence": r"line|arrange|set|stand|put|order|queue",
             "together": r"huddle|cluster|group|bunch|gather|keep|put|bring"}


def _fronted_holder(t: str, clause: Clause, inside: list[Group], negated: list,
                    groups: list[Group] = ()) -> list[Wish]:
    """'On the tray put the keys in front of the remote', 'in the basket, the napkins': a
    holder said first is where the thing said next goes (on it), whatever else its own
    words ask of it (said with a comma, the holder opens the sentence on its own)."""
    sentence = max((m.end() for m in re.finditer(r"[.!?]", t[:clause.start])), default=0)
    alone = [g for g in groups if sentence <= g.start and g.end <= clause.start]
    if len(alone) == 1 and inside and re.fullmatch(
            r"\s*(?:(?:and|then|so|also|now)\s+)*(?:on|onto|upon|in|into|inside)(?: top of)?\s+"
            r"(?:" + _DET + r"\s+)*", t[sentence:alone[0].start]) and re.fullmatch(
                r"\s*,\s*", t[alone[0].end:clause.start]):
        clause = Clause(sentence, t[sentence:clause.end])  # 'On the tray, please put ...'
        inside = [alone[0], *inside]
    if len(inside) < 2:
        return []
    holder, thing = inside[0], inside[1]
    head = re.fullmatch(r"\s*(?:(?:and|then|so|also|please|now)\s+)*(?P<at>on|onto|upon|in|"
                        r"into|inside)(?: top of)?\s+(?:" + _DET + r"\s+)*",
                        t[clause.start:holder.start])
    verb = re.fullmatch(r"\s*,?\s*(?:(?:please|can you|could you|would you|just)\s+)*(?:put|"
                        r"place|set|stand|lay|leave|keep|have|pop|stick|go)?\s*(?:" + _DET
                        + r"\s+)*", t[holder.end:thing.start])
    targets = [n for n in holder.objects if n not in thing.objects]
    if not head or not verb or not targets:
        return []
    span = (clause.start + head.start("at"), holder.end)
    return [Wish("on", list(thing.objects), t[span[0]:span[1]].strip(), span,
                 targets=targets, negated=_is_negated(span[0], negated))]


def _nothing_beyond(t: str, clause: Clause, inside: list[Group]) -> list[Wish]:
    """'nothing on the desk should sit further left than the mug': the thing named after
    'than' is the furthest that way of everything (``extreme``)."""
    m = re.search(r"\b(?:nothing|no ?thing|no other thing|not a thing)(?: else)?\b[^.;!?]*?\b"
                  r"(?:further|farther|more)(?: to the| to)? (?P<gside>left|right|back|"
                  r"forward|front)(?:wards)? than\s+(?:" + _DET + r"\s+)*",
                  t[clause.start:clause.end])
    if not m:
        return []
    at = clause.start + m.end()
    named = next((g for g in inside if g.start == at), None)
    if named is None or len(named.objects) != 1:
        return []
    span = (clause.start + m.start(), named.end)
    return [Wish("extreme", list(named.objects), t[span[0]:span[1]].strip(), span,
                 detail={"side": extreme_side(m.groupdict())})]


def _wholly_past_middle(t: str, clause: Clause, groups: list[Group], sizes: dict[str, float]
                        ) -> list[Wish]:
    """'none of it is left of the monitor's middle', 'no part of the mug past the middle of
    the tray': the thing's whole footprint on the other side of that thing's centre line (an
    ``offset`` of its centre from that centre by at least half its width)."""
    m = re.search(r"\b(?:none|no part|not any|nothing|not one bit) of (?P<it>it|them|(?:the "
                  r"|my )?[a-z]+(?: [a-z]+)?) (?:is |should be |may be |can be |goes |sits |"
                  r"sticks out |ends up |must be |to be )?(?:(?:any )?further )?(?:to the )?"
                  r"(?P<side>left|right)(?:[ -]hand side)? of (?:the |my )?",
                  t[clause.start:clause.end])
    if not m:
        return []
    at = clause.start + m.end()
    ref = next((g for g in groups if at <= g.start <= at + 20 and re.fullmatch(
        r"(?:[a-z]+ )?", t[at:g.start])), None)
    mid = re.match(r"(?:'s|s') (?:middle|centre|center|cent(?:re|er) ?line|mid ?point)\b",
                   t[ref.end:clause.end]) if ref is not None else None
    if mid is None:
        return []
    start = clause.start + m.start("it")
    own = next((g for g in groups if g.start == start), None)
    if own is None or m.group("it") in ("it", "them"):
        own = next((g for g in reversed(groups) if g.end <= clause.start + m.start()
                    and not set(g.objects) & set(ref.objects)), own)
    if own is None:
        return []
    side = {"left": "right", "right": "left"}[m.group("side")]
    half = max(sizes.get(n, 0.0) for n in own.objects) / 2
    stop = ref.end + mid.end()
    span = (clause.start + m.start(), stop)
    return [Wish("offset", list(own.objects), t[span[0]:stop].strip(), span,
                 targets=list(ref.objects)[:1], detail={"side": side,
                                                        "at_least": round(half, 4)})]


def _nothing_on(t: str, clause: Clause, groups: list[Group], wishes: list[Wish],
               everything: list[str]) -> list[Wish]:
    """'don't put anything on the tray' (everything off it), 'so don't put anything *there*'
    (nothing in the place named before: a region kept clear)."""
    text = t[clause.start:clause.end]
    for g in (g for g in groups if clause.start <= g.start < clause.end):
        bare = re.match(r"\s*(?:(?:needs|has|have|need|ought|got|is going|'s going) to (?:be|stay)"
                        r"|must be|should be|is to be|to be|stays?|kept|left|is|'s|has been)?\s*"
                        r"(?:completely |totally |entirely |fully |quite |properly |kept |left |"
                        r"cleared and )?(?:clear|empty|free|bare|cleared)(?! of\b| for\b)\b",
                        t[g.end:clause.end])
        if bare and all(re.search(_HOLDERS, n) for n in g.objects):
            # 'the tray needs to be completely clear': nothing on it
            rest = [n for n in everything if n not in g.objects]
            stop = g.end + bare.end()
            return [Wish("not_on", rest, t[g.start:stop].strip(), (g.start, stop),
                         targets=list(g.objects), detail={"whole_table": True})] if rest else []
    m = re.search(r"\b(?:don't|do not|never|please don't|dont) (?:put|place|leave|stack|set)"
                  r" (?:anything|any(?:thing)? (?:stuff|things|objects))\s+|\bnothing (?:goes )?",
                  text)
    if not m:
        return []
    at = clause.start + m.end()
    on = re.match(r"(?:on|in|onto|into|on top of)\s+(?:the\s+|my\s+)?", t[at:clause.end])
    target = next((g for g in groups if on and g.start == at + on.end()), None)
    if target is not None:
        rest = [n for n in everything if n not in target.objects]
        return [Wish("not_on", rest, t[clause.start + m.start():target.end].strip(),
                     (clause.start + m.start(), target.end), targets=list(target.objects),
                     detail={"whole_table": True})] if rest else []
    there = re.match(r"(?:in |on |at |over )?there\b", t[at:clause.end])
    named = _last_region(t[:clause.start])
    if there and named is not None:
        stop = at + there.end()
        kind, detail, start = named  # the wish's words run from the place it points back to
        same = next((w for w in wishes if w.kind == "clear_region"
                     and w.detail == _cleared(kind, detail)), None)
        if same is not None:  # 'keep that end clear. Nothing there at all.': said again
            same.span = (same.span[0], stop)
            return []
        return [Wish("clear_region", list(everything), t[clause.start + m.start():stop].strip(),
                     (start, stop), detail=_cleared(kind, detail))]
    return []


def _nothing_on_the_other_side(t: str, clause: Clause, wishes: list[Wish]) -> list[Wish]:
    """'everything on the left of the plate? *Nothing on the right*': the last wish said
    again from its other side (judged with it: ``converse_of``)."""
    m = re.search(r"\b(?:nothing|no ?thing|not a thing)(?: at all)? (?:goes |at all )?(?:on|to) "
                  r"(?:the|its) (?P<lr>left|right)(?:[ -]hand)?(?: side| of it)?\b",
                  t[clause.start:clause.end])
    last = next((w for w in reversed(wishes) if w.span[1] <= clause.start + (
        m.start() if m else 0) and w.targets and not w.negated), None)
    if not m or last is None or last.kind != _CONVERSE.get(m.group("lr")):
        return []
    span = (clause.start + m.start(), clause.start + m.end())
    return [Wish(last.kind, list(last.objects), t[span[0]:span[1]], span,
                 targets=list(last.targets), detail={"converse_of": last.text})]


def _kept_clear(t: str, clause: Clause, everything: list[str]) -> list[Wish]:
    """'my cat sleeps on the right-hand end, so *keep that end clear*': the region named
    before, kept clear of everything (``clear_region``)."""
    m = re.search(r"\b(?:keep|leave|have|want)\s+(?:that|this|the|its)\s+(?:(?:whole|entire|"
                  r"full|complete)\s+)?(?:(?:left|right|back|"
                  r"front|far|near)(?:[ -]hand)?\s+)?(?:end|side|corner|half|part|bit|area|spot|"
                  r"third|quarter)(?:\s+of\s+the\s+(?:\w+\s+)?(?:table|desk))?\s+(?:(?:completely|"
                  r"totally|entirely|fully|nice and|all|quite|well)\s+)?(?:clear|free|empty|"
                  r"bare)\b", t[clause.start:clause.end])
    if m and re.search(r"\b(?:left|right|back|front|far|near)(?:[ -]hand)?\s+(?:third|quarter)\b",
                       m.group(0)):  # 'keep the right-hand third of the desk empty'
        said = re.search(r"(?P<fside>left|right|back|front|far|near)(?:[ -]hand)?\s+"
                         r"(?P<part>third|quarter)", m.group(0))
        start, stop = clause.start + m.start(), clause.start + m.end()
        return [Wish("clear_region", list(everything), t[start:stop].strip(), (start, stop),
                     detail=_cleared("fraction", {"fside": said.group("fside"),
                                                  "part": said.group("part")}))]
    taken = re.search(r"\b(?:is|are|'s)\s+(?:(?:all|completely|totally|already|mostly)\s+)?"
                      r"(?:covered|taken up|taken|occupied|full|cluttered|piled up|in use|"
                      r"spoken for)\b(?:\s+(?:in|with|by)\s+(?:my|our|his|her|their|the|a|an|"
                      r"some)\s+[a-z']+\b)?", t[clause.start:clause.end])
    stays = re.search(r"\b(?:has to|should|must|needs to|is to|will|can)?\s*(?:stay|be|remain|be "
                      r"kept|kept)\s+(?:completely\s+|totally\s+|entirely\s+|fully\s+)?(?:clear|"
                      r"empty|free|bare)\b", t[clause.start:clause.end])
    if m is None and taken is None and stays is not None:  # 'the left half has to stay empty'
        m = taken = stays
    if m is None and taken is not None:  # 'the right-hand end of the table is covered in
        m = taken  # my jigsaw': that region is kept clear of everything
    named = _last_region(t[:clause.start + (m.start() if m else 0)])
    inner = _last_region(t[:clause.start + m.end()]) if m is not None else None
    if inner is not None and inner[2] >= clause.start + m.start() and not inner[1].get(
            "that") and {"half", "side", "fside", "lr", "fb"} & set(inner[1]):
        named = inner  # 'keep the right half of the table clear': the region said in it
    if taken is not None and m is taken and named is not None and named[2] < clause.start:
        return []  # what is covered is named in this clause, not before it
    if not m or named is None:
        return []
    kind, detail, start = named
    stop = clause.start + m.end()
    return [Wish("clear_region", list(everything), t[start:stop].strip(), (start, stop),
                 detail=_cleared(kind, detail))]


#: A line across the table said before ('there's a ridge where it joins, running front to
#: back right down the middle'), and the wish to keep things off it ('keep everything off
#: that join'): no footprint across it (``clear_region``, region ``line``).
_LINE = (r"\b(?:a|an|the) (?:\w+ )?" + _LINE_WORDS + r"\b[^.;!?]{0,60}?\b(?:running|runs|going|"
         r"goes|that runs|which runs)?\s*(?:(?:from )?(?:the )?(?P<depth>front to (?:the )?back|"
         r"back to (?:the )?front)|(?:from )?(?P<width>left to right|right to left|side to side))"
         r"[^.;!?]{0,40}?\b(?:down|along|through|across) the (?:very )?(?:middle|centre|center)")
_OFF_LINE = (r"\b(?:keep|kept|put|have|leave|stay|stays)\b[^.;!?]{0,30}?\b(?:off|away from|clear "
             r"of|off of)\s+(?:that|the|this|it's|its)\s+(?:\w+ )?" + _LINE_WORDS + r"\b|\b(?:keep|"
             r"kept)\b[^.;!?]{0,30}?\boff it\b")


def _off_the_line(t: str, clause: Clause, everything: list[str]) -> list[Wish]:
    """'there's a crack running front to back right down the middle ... could everything be
    kept off that crack': everything off the line named before (``clear_region`` ``line``)."""
    m = re.search(_OFF_LINE, t[clause.start:clause.end])
    if not m:
        return []
    lines = list(re.finditer(_LINE, t[:clause.start + m.start()]))
    if not lines:
        return []
    line = lines[-1]
    start, stop = clause.start + m.start(), clause.start + m.end()
    return [Wish("clear_region", list(everything), t[start:stop].strip(), (start, stop),
                 detail={"region": "line", "axis": "depth" if line.group("depth") else "width",
                         "whole_table": True})]


#: 'nothing on the back half of the desk except the monitor': that region kept clear of all
#: but what is excepted.
_NOTHING_IN = (r"\b(?:nothing|no(?:thing)? (?:else|other things?|objects?|stuff|clutter))\s+(?:at "
               r"all\s+)?(?:on|in|at|along|across|down)\s+(?P<r>the (?:very )?(?:left|right|back|"
               r"front|far|near)(?:[ -]hand)? (?:half|third|quarter|end|side)(?: of the (?:\w+ )?"
               r"(?:table|desk))?)")
#: The words that except things from a wish on everything.
EXCEPT = r"\b(?:except(?: for)?|apart from|other than|besides|but not|save for|but)\s+"


def _nothing_in_region(t: str, clause: Clause, groups: list[Group], everything: list[str]
                       ) -> list[Wish]:
    """'nothing on the back half of the desk except the monitor pls': the region kept clear
    of everything but the things excepted (``clear_region``)."""
    m = re.search(_NOTHING_IN, t[clause.start:clause.end])
    if not m:
        return []
    named = _last_region(m.group("r") + " ")
    if named is None:
        return []
    kind, detail, _at = named
    stop = clause.start + m.end()
    kept: list[str] = []
    but = re.match(r"\s*,?\s*" + EXCEPT, t[stop:clause.end])
    if but:
        after = [g for g in groups if stop + but.end() <= g.start < clause.end]
        if after:
            kept = [n for g in after[:2] for n in g.objects]
            stop = after[min(1, len(after) - 1)].end
    start = clause.start + m.start()
    return [Wish("clear_region", [n for n in everything if n not in kept],
                 t[start:stop].strip(), (start, stop), detail=_cleared(kind, detail))]


def excepted(t: str, wishes: list[Wish], groups: list[Group], everything: list[str]) -> None:
    """'keep the front half of the desk free for my notebook? Apart from the keyboard and
    mouse, everything else should go back': what a wish on the whole table excepts, in its
    sentence or the next, is not kept out by it."""
    for w in wishes:
        if set(w.objects) != set(everything) or w.kind in ("stack", "row", "sorted"):
            continue
        begin = max(t.rfind(c, 0, w.span[0]) for c in ".!?") + 1
        ends = [m.end() for m in re.finditer(r"[.!?]", t[w.span[1]:])]
        end = w.span[1] + (ends[1] if len(ends) > 1 else ends[0] if ends else len(t))
        out: set[str] = set()
        for m in re.finditer(EXCEPT, t[begin:end]):
            at = begin + m.end()
            first = next((g for g in groups if g.start >= at and g.objects != everything), None)
            if first is None or t[at:first.start].strip(" ,") not in ("", "the", "my", "our"):
                continue
            out |= set(first.objects)
        if out and len(out) < len(w.objects):
            w.objects = [n for n in w.objects if n not in out]
            w.detail["excepted"] = sorted(out)


def _cleared(kind: str, detail: dict) -> dict:
    """A ``clear_region`` wish's detail for the region ``_last_region`` found."""
    return {"region": kind, **detail, "whole_table": True}


#: Fractions of a way said in words.
FRACTIONS = {"a third": 1 / 3, "one third": 1 / 3, "1/3": 1 / 3, "a quarter": 0.25,
             "one quarter": 0.25, "1/4": 0.25, "three quarters": 0.75, "3 quarters": 0.75,
             "3/4": 0.75, "two thirds": 2 / 3, "two-thirds": 2 / 3,
             "2/3": 2 / 3, "a fifth": 0.2, "one fifth": 0.2}


def midway_axis(said: dict, before: str) -> dict | None:
    """The way a 'halfway' runs: between the two edges named ('between front and back':
    front to back), along the edge named ('halfway along the left edge': front to back, by
    that edge), or along the edge said before it in the clause ('along the left edge to about
    halfway'); None where nothing says which way."""
    across = {"front": "depth", "back": "depth", "near": "depth", "far": "depth",
              "left": "length", "right": "length"}
    along = {"left": "depth", "right": "depth", "front": "length", "back": "length",
             "near": "length", "far": "length"}
    if said.get("chalf"):  # 'centred on the right half': the middle of that half
        half = {"near": "front", "far": "back"}.get(said["chalf"], said["chalf"])
        return {"axis": across[half], "at": 0.75 if half in ("right", "back") else 0.25,
                "from": "left" if half in ("left", "right") else "front"}
    if said.get("frac") and said.get("feach"):  # 'one a quarter in from each end': the
        # first from the left, the next from the right (``_fraction_apiece``)
        return {"axis": "length", "at": FRACTIONS[said["frac"]], "from": "left",
                "each_end": "yes"}
    if said.get("frac"):  # 'a third of the way back from the front': from that end
        at = FRACTIONS[said["frac"]]
        start = {"my": "front", "me": "front", "us": "front", "near": "front", "far": "back",
                 "rear": "back"}.get(said.get("fstart", ""), said.get("fstart"))
        if start is None:  # 'a quarter of the way back': from the speaker's edge; 'along':
            start = "left" if said.get("fdir") in ("along", "across", "over") else "front"
            named = re.findall(r"\b(front|back|near|far|left|right)(?:[ -]hand)? (?:edge|side)\b",
                               before)
            if named and said.get("fdir") != "back":  # along the edge said before it
                start = "front" if along[named[-1]] == "depth" else "left"
        return {"axis": across[start], "at": at, "from": start}
    if said.get("ma"):
        return {"axis": across[said["ma"]]}
    if said.get("mfside"):  # 'halfway back from the front': the middle of that way
        return {"axis": across[said["mfside"]]}
    if said.get("mback"):  # 'roughly halfway back': the middle front to back
        edges = re.findall(r"\b(left|right)(?:[ -]hand)? (?:edge|side)\b", before)
        return {"axis": "depth", **({"edge": edges[-1]} if edges else {})}
    if said.get("medge"):
        return {"axis": along[said["medge"]], "edge": said["medge"]}
    edges = re.findall(r"\b(front|back|near|far|left|right)(?:[ -]hand)? (?:edge|side)\b", before)
    return {"axis": along[edges[-1]]} if edges else None


def _last_region(before: str) -> tuple[str, dict, int] | None:
    """The last region of the table named in ``before`` ('my cat sleeps on *the left end*'),
    as (kind, detail, where it starts), whether or not a wish placed something there."""
    best = None
    for pattern, kind, binary in SPATIAL:
        if binary or kind not in ("half", "end", "corner", "fraction"):
            continue
        for m in re.finditer(r"(?:" + pattern + r")\b", before):
            if best is None or m.start() > best[0]:
                best = (m.start(), kind, {k: v for k, v in m.groupdict().items() if v})
    for m in re.finditer(r"\bthe (?:(?:table|desk)'s |(?:\w+ )?(?:table|desk)'s )?(?P<side>left|"
                         r"right)(?:[ -]hand)? end\b", before):  # its
        if best is None or m.start() > best[0]:  # subject: 'the left end is for my laptop'
            best = (m.start(), "end", {"side": m.group("side")})
    for m in re.finditer(r"\bthe (?P<side>left|right|back|front)(?:[ -]hand)? half\b", before):
        if best is None or m.start() > best[0]:  # 'the left half has to stay empty'
            best = (m.start(), "half", {"half": m.group("side")})
    for m in re.finditer(r"\bthe (?P<side>left|right|back|front|far|near)(?:[ -]hand)? "
                         r"(?P<part>third|quarter)\b", before):  # 'could the left third be
        if best is None or m.start() > best[0]:  # kept completely empty'
            best = (m.start(), "fraction", {"fside": m.group("side"), "part": m.group("part")})
    for m in re.finditer(r"\b(?:off|by|near|beside|next to|at|in|round|around) the (?:(?:table|"
                         r"desk)'s )?(?P<fb>back|front|far|near)[ -]?(?P<lr>left|right)?"
                         r"(?:[ -]hand)?"
                         r" corner\b", before):  # 'my bookshelf stands just off the back left
        if best is None or m.start() > best[0]:  # corner of the desk'
            best = (m.start(), "corner", {k: v for k, v in m.groupdict().items() if v})
    return (best[1], best[2], best[0]) if best else None


#: How a thing is turned: its long side along the table's width ('crossways', 'sideways',
#: 'parallel to my edge', 'runs left to right'), along its depth ('front to back', 'runs
#: away from the sofa', 'pointing at me'), or a quarter turn from how it lies ('rotate it
#: by ninety degrees', 'turned a quarter turn', 'lengthways'): ``turned`` wishes.
_ACROSS = (r"(?:longer|wider) (?:from )?(?:side[ -]to[ -]side|left to right)(?: than (?:it is )?"
           r"(?:from )?(?:front[ -]to[ -]back|deep))?|wider than (?:it is )?deep|"
           r"cross ?ways|cross ?wise|sideways|side ?on|across(?: the (?:table|desk))?(?! from)|"
           r"(?:from )?left to right|(?:from )?right to left|side to side|along the edge(?: of "
           r"the (?:\w+ )?(?:table|desk))?|"
           r"parallel (?:to|with) (?:(?:my|our) |the (?:front |near |back |far )?)edge(?: of the "
           r"(?:\w+ )?(?:table|desk))?|along (?:the (?:front|back|near|far) |my )edge|"
           r"(?:(?:its|the|that|this|their) )?(?:long|wide|broad)(?:er|est)? (?:side|edge|face)s? "
           r"(?:(?:is|are) )?(?:faces?|facing|towards?|to) (?:me|us|the front)")
_DEPTH = (r"(?:longer|deeper) (?:from )?(?:the )?front[ -]to[ -](?:the )?back(?: than (?:it is )?"
          r"(?:from )?(?:side[ -]to[ -]side|left to right|wide|across))?|deeper than (?:it is )?"
          r"wide|"
          r"(?:from )?(?:the )?front(?: of the (?:\w+ )?(?:table|desk))? to (?:the )?back|"
          r"(?:from )?(?:the )?back(?: of the (?:\w+ )?(?:table|desk))? to (?:the )?front|"
          r"(?:(?:length ?ways|length ?wise) )?(?:away|out) from (?:me|us|the (?:sofa|couch|"
          r"settee|chair))|towards? (?:me|us)|"
          r"end ?on|(?:pointing|poking|sticking)(?: out)? (?:at|towards?) (?:me|us|the (?:mirror|"
          r"monitor|screen|wall|back))|"
          r"parallel (?:to|with) the (?:left|right|side) (?:edge|end)s?|"
          r"(?:(?:its|the|that|this|their) )?(?:narrow|short|small|thin)(?:er|est)? (?:end|side|"
          r"edge|face)s? (?:(?:is|are) )?(?:faces?|facing|points?|pointing|towards?|to) (?:me|"
          r"us|the front)")
_QUARTER = (r"(?:by )?(?:90|ninety)(?: ?(?:degrees?|deg|°))?|a quarter(?:[ -]turn)?|"
            r"(?:a )?quarter[ -]turn|length ?ways|length ?wise|(?:the )?other way(?: round)?|"
            r"round|around")
_TURN_VERB = (r"(?:turn|turned|turning|rotate|rotated|rotating|spin|spun|twist|twisted|swivel|"
              r"swivelling|swiveling|swing|swings|swinging|swung|flip|flipped|give|given|"
              r"giving)")
#: (Verbs of how a thing lies: people sit and face, things lie, run and point; 'go' and 'be'
#: say where, not which way: 'the plates go along my edge'.)
_LIE = r"(?:lie|lies|lying|laid|lay|laying|run|runs|running|point|points|pointing|turned|rotated)"
_LONG = (r"(?:(?:its|the|their) )?long(?:er)? (?:side|edge|axis|end|way)s?(?: of (?:the |my |our |"
         r"its |their )?[a-z]+)?")


def _turned(t: str, clause: Clause, groups: list[Group], earlier: list[Wish]) -> list[Wish]:
    """'Could the knife lie crossways', 'rotate the laptop by ninety degrees', 'turn the tray
    lengthways, so its long side runs away from the sofa', 'could it be turned a quarter turn
    so it runs left to right': a ``turned`` wish (detail ``axis``: width, depth, or quarter:
    a quarter turn from how the thing lies). Said of the thing named before the words, else
    the one turned or named last."""
    text = t[clause.start:clause.end]
    out: list[Wish] = []
    found = []
    for axis, words in (("width", _ACROSS), ("depth", _DEPTH), ("quarter", _QUARTER)):
        lead = (_TURN_VERB + r"\b(?:\s+(?:it|them|this|that|\w+(?:\s+\w+){0,3}))??\s+(?:" + words
                + r")"
                if axis == "quarter" else
                r"(?:" + _LONG + r"\s+(?:(?:must|should|can|could|will|would|to)\s+)?(?:go|goes|"
                r"going|run|runs|running|point|points|pointing|lie|lies|lying|be)\s+|" + _LIE
                + r"\s+(?:\S+\s+){0,3}?|" + _TURN_VERB
                + r"\s+(?:\S+\s+){0,5}?(?:so (?:that )?(?:it|they) (?:runs?|goes?|lies?|"
                r"points?)\s+)?)"
                r"(?:(?:right|straight|neatly|nicely)\s+)?(?:" + words + r")")
        for m in re.finditer(r"\b(?:" + lead + r")\b", text):
            found.append((clause.start + m.start(), clause.start + m.end(), axis))
        alone = re.match(r"\s*(?:(?:instead of|rather than|not)\s+)?(?:(?:so\s+)?(?:(?:it|they|"
                         r"that|this)\s+(?:runs?|goes?|lies?|points?)|it's|it is|they're|they "
                         r"are)\s+)?(?P<w>" + words + r")\b",
                         text) if axis != "quarter" else None
        asked = re.search(r"\b" + _TURN_VERB + r"\b", t[max(0, clause.start - 60):
                                                                  clause.start])
        if alone and ([w for w in [*earlier, *out] if w.kind == "turned"] or asked):  # ', parallel
            found.append((clause.start + alone.start("w"), clause.start + alone.end("w"), axis))
    if not found:
        return out
    found.sort()
    taken: list[tuple[int, int, str]] = []
    for a, b, axis in found:  # the widest saying at each place
        if taken and a < taken[-1][1]:
            if axis != "quarter" and taken[-1][2] == "quarter":
                taken[-1] = (taken[-1][0], max(b, taken[-1][1]), axis)
            continue
        taken.append((a, b, axis))
    for a, b, axis in taken:
        named = [g for g in groups if g.objects and g.start < b and g.end > clause.start
                 and g.start >= clause.start]
        inside = [g for g in named if a <= g.start < b and not re.search(
            r"\b(?:at|towards?)\s+(?:the\s+|my\s+)?$", t[a:g.start])]  # not what it points at
        before = [g for g in groups if g.end <= a and g.objects]
        sentence = max(t.rfind(c, 0, a) for c in ".!?") + 1
        turned = next((w for w in reversed([*earlier, *out]) if w.kind == "turned"
                       and w.span[0] >= sentence), None)
        subject = (inside[0] if inside else named[0] if named and named[0].start < a
                   else Group(turned.span[0], turned.span[0], list(turned.objects), "")
                   if turned is not None else before[-1] if before else None)
        if subject is None or len(subject.objects) > (6 if re.search(
                r"\b(?:pile|stack|heap)\b", t[sentence:b]) else 3):
            continue  # (a pile turned round: each thing of it)
        start = min(a, subject.start) if subject.start >= clause.start else a
        said = re.search(r"\b" + _TURN_VERB + r"\s+(?:that|the|this|those|them|it)\b[^.;!?]*$",
                         t[max(sentence, clause.start - 60):clause.start])
        if said and not inside:  # 'please turn that
            start = max(sentence, clause.start - 60) + said.start()  # row, so it runs ...'
        if len(subject.objects) >= 2 and axis in ("depth", "width") and re.search(
                r"\b(?:line|row|column|queue|file)\b", t[sentence:b]):
            # 'could they make a line running from the front to the back', 'turn that row so
            # it runs from the front of the table to the back': the things in a line that
            # way, not each turned
            out.append(Wish("sequence", list(subject.objects), t[start:b].strip(), (start, b),
                            detail={"axis": axis, "reverse": False}))
            continue
        wrong = re.match(r"\s+(?:is|looks|seems|feels)\s+(?:\w+\s+)?(?:weird|wrong|odd|silly|"
                         r"daft|annoying|awkward|strange|bad|off|annoying)\b", t[b:clause.end])
        if wrong:  # 'pointing at me is weird'
            b += wrong.end()
        wish = Wish("turned", list(subject.objects), t[start:b].strip(), (start, b),
                    detail={"axis": axis}, negated=bool(wrong) or bool(re.search(
                        r"\b(?:instead of|rather than|not|never|no longer|isn't|doesn't)\s+$",
                        t[max(clause.start, a - 16):a])))
        if wish.negated:  # 'instead of pointing towards me': the other way
            wish.negated, wish.detail["axis"] = False, {"width": "depth", "depth": "width"}.get(
                axis, axis)
            wish.detail["converse_of"] = "turned"
        vague = next((w for w in reversed([*earlier, *out]) if w.kind == "turned" and
                      w.detail.get("axis") == "quarter" and w.objects == wish.objects and
                      w.span[0] >= sentence), None) if axis in ("width", "depth") else None
        if vague is not None:  # 'swing the palette round so it's longer front to back': the
            vague.detail["axis"] = axis  # way said is the turn
        out.append(wish)
    return out


#: What things stand on: a thing said to lie on the table itself stands on none of these.
_HOLDS_THINGS = r"tray|plate|bowl|basket|box|dish|board|mat|coaster|stand|holder|pad|napkin"


def _on_nothing(wish: Wish, everything: list[str]) -> Wish:
    """'The fork can just lie on the table on its own': not on any thing given that things
    stand on (``_HOLDS_THINGS``), a ``not_on`` wish on those."""
    if wish.kind != "bare":
        return wish
    holders = [n for n in everything if re.search(_HOLDS_THINGS, n) and n not in wish.objects]
    return Wish("not_on", list(wish.objects), wish.text, wish.span, targets=holders,
                negated=wish.negated, detail={"bare": "yes"})


def _corner_apiece(wish: Wish) -> list[Wish]:
    """'One in each corner', 'the lamp and mug in the two back corners': each object a corner
    of its own, in turn (back left, back right, front left, front right; those of the side
    named), as ``corner`` wishes; the one wish where there is one object."""
    if wish.kind != "corners":
        return [wish]
    fb = {"far": "back", "top": "back", "near": "front", "bottom": "front"}.get(
        wish.detail.get("cfb", ""), wish.detail.get("cfb"))
    corners = [(f, lr) for f in ([fb] if fb else ["back", "front"]) for lr in ("left", "right")]
    return [Wish("corner", [o], wish.text, wish.span, negated=wish.negated,
                 detail={"fb": corners[i % len(corners)][0], "lr": corners[i % len(corners)][1],
                         "apiece": "yes"})
            for i, o in enumerate(wish.objects)]


def _fraction_apiece(wish: Wish) -> list[Wish]:
    """'One candle a quarter of the way in from each end': each object that far in from an
    end of its own, in turn (the left, then the right), as ``midway`` wishes."""
    if wish.kind != "midway" or not wish.detail.pop("each_end", None):
        return [wish]
    return [Wish("midway", [o], wish.text, wish.span, negated=wish.negated,
                 detail={**wish.detail, "from": ("left", "right")[i % 2]})
            for i, o in enumerate(wish.objects)]


#: Wishes that place a thing front to back (by the speaker, at an edge, in a half).
_IN_DEPTH = ("front_of_person", "edge", "my_side")


def _centre_across(wishes: list[Wish]) -> None:
    """'The mouse right in front of me in the middle': 'in the middle' said of a thing
    another wish puts front or back is the middle across, not the table's centre."""
    for w in wishes:
        if w.kind != "centre" or w.detail.get("only") or w.negated:
            continue
        if any(o.kind in _IN_DEPTH or (o.kind == "front" and o.people)
               or (o.kind == "half" and o.detail.get("half") in ("front", "back", "rear"))
               for o in wishes if o is not w and set(o.objects) == set(w.objects)
               and not o.negated):
            w.detail["only"] = "across"


def _nothing_else(t: str, clause: Clause, wishes: list[Wish], everything: list[str]
                  ) -> list[Wish]:
    """'the perfumes go on the organizer, *nothing else on it*': every other object off
    what the last wish put things on."""
    m = re.search(r"\b(?:nothing|no ?thing) else (?:on|in|onto|into) (?:it|that|there|them|"
                  r"the \w+)\b", t[clause.start:clause.end])
    last = next((w for w in reversed(wishes) if w.kind == "on" and w.targets
                 and w.span[0] < clause.start + (m.start() if m else 0)), None)
    if not m or last is None:
        return []
    rest = [n for n in everything if n not in last.objects and n not in last.targets]
    span = (clause.start + m.start(), clause.start + m.end())
    return [Wish("not_on", rest, t[span[0]:span[1]], span, targets=list(last.targets),
                 detail={"whole_table": True})] if rest else []


#: A hand named as a person's: 'a leftie', 'left-handed', 'a southpaw'.
_HANDED = (r"\b(?:(?P<h>left|right)[- ]hand(?:ed|er)|(?P<h2>left|right)(?:ie|y|ies|ys)|"
           r"southpaws?)\b")


def _other_side(t: str, g: Group, at: int, clause: Clause, negated: list) -> Wish | None:
    """'the mug has to go on my *other side*' (the side not named before: 'with my right
    elbow'), 'keep the laptop away from *that side*' (the side named before); 'Dad's a
    leftie so *his chopsticks go on the other side*': the side of a hand named as a
    person's is the other side from the usual, their own hand's side of their dish."""
    m = re.match(r"(?:(?P<neg>away from|clear of|off|out of|not on|far from) |(?:on|to|at) )"
                 r"(?:my |the |his |her |their |that |this )?(?P<which>other|that|this|same) "
                 r"(?:side|end|half)\b", t[at:clause.end])
    if not m or re.match(r"(?: of the (?:\w+ )?(?:table|desk))? (?:from|to)\b",
                         t[at + m.end():clause.end]):
        return None  # 'at the other end from the mouse': from a thing, not a side said
    before = t[:g.start if m.group("which") != "that" else at]
    handed = list(re.finditer(_HANDED, before))
    plain = [s for s in re.finditer(r"\b(left|right)\b", before)
             if not any(h.start() <= s.start() < h.end() for h in handed)]
    whose = re.search(r"\b(my|his|her|their)\s+$", t[max(0, g.start - 8):g.start])
    if (handed and whose and m.group("which") == "other" and not m.group("neg")
            and (not plain or plain[-1].start() < handed[-1].start())):
        hand = handed[-1].group("h") or handed[-1].group("h2") or "left"
        stop = at + m.end()
        return Wish("their_side", list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                    detail={"lr": hand}, negated=_is_negated(g.start, negated),
                    people=["speaker" if whose.group(1) == "my" else f"{hand}_handed"])
    side = re.findall(r"\b(left|right)\b", before)
    if not side:
        return None
    half = side[-1]
    if (m.group("which") == "other") != bool(m.group("neg")):
        half = {"left": "right", "right": "left"}[half]
    stop = at + m.end()
    return Wish("half", list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                detail={"half": half, "said_side": side[-1]},
                negated=_is_negated(g.start, negated))


#: Verbs that put a thing somewhere: the clause they start is about that thing.
_PUT_VERB = (r"\b(?:put|lay|set|place|stand|leave|keep|pop|stick|move|slide|push)(?:s|ed|ing|"
             r"ping|ting|d)?\b")


def _elliptic(t: str, clause: Clause, groups: list[Group], earlier: list[Wish],
              negated: list, sizes: dict[str, float], inside: list[Group] = (),
              clauses: list[Clause] = ()) -> list[Wish]:
    """A clause that is only a place ('... on the right - no wait, *on the left*', 'the
    lamp next to the monitor, *to the left of it*', 'the tissue box, *please put at the
    corner*'): a wish on what the last wish placed, or on the thing a clause of its own
    named just before."""
    if re.match(r"\s*" + EXCEPT, t[clause.start:clause.end]):
        return []  # 'apart from the keyboard and mouse, everything else ...': an exception
    before = [w for w in earlier if w.span[1] <= clause.start and w.objects]
    named = [g for g in groups if g.end <= clause.start]
    prior = [c for c in clauses if c.end <= clause.start]
    while len(prior) > 1 and not any(g.start >= prior[-1].start for g in named) and len(
            t[prior[-1].start:prior[-1].end].split()) <= 3:
        prior.pop()  # '..., either end, but each still by its own plate': an aside between
    topic, source = None, None
    if prior and named and named[-1].start >= prior[-1].start and not re.sub(
            r"\b(?:the|my|a|an|our|your|this|that|and|as for|about|please)\b", "", t[
                prior[-1].start:prior[-1].end].replace(named[-1].text, "")).strip(" ,.;:!?-"):
        topic = named[-1]  # 'The tissue box, please put ...'
    if topic is None and prior and named and not before and named[-1].start >= prior[-1].start \
            and (re.search(_PUT_VERB, t[prior[-1].start:named[-1].start]) or any(
                re.match(r"\s+(?:go|goes|sit|sits|stand|stands|live|lives)\b", t[g.end:])
                and set(g.objects) == set(named[-1].objects)
                for g in named if g.start >= prior[-1].start)):
        topic = named[-1]  # 'lay my fork straight on the table, *not on the napkin*': the
        # thing a clause put somewhere and placed nothing goes on ('dinner for two' puts none)
    if topic is None and prior and named and not before and named[-1].start >= prior[-1].start \
            and t[prior[-1].end:clause.start].strip() == ":":
        topic = named[-1]  # 'I want it to take pride of place: *in the centre*': a colon
        # says where the thing its clause named goes
    if topic is None and prior and named and named[-1].start >= prior[-1].start and (
            not before or before[-1].span[1] <= named[-1].start) and re.search(
                r"\b(?:stay|stays|remain|remains|stay put|be left|kept|keep|sits?|lives?)\b",
                t[named[-1].end:prior[-1].end]):
        topic = named[-1]  # 'move the knife left; the spoon can stay where it is, *on the
        # right*': the thing the clause before kept, not the one the wish before it moved
    if topic is not None and (not before or before[-1].span[1] <= topic.start):
        objects = topic.objects
    elif before:  # what the last wish was said of ('the napkin under my knife, not ...')
        objects = before[-1].detail.get("under") or before[-1].objects
        source = None if before[-1].detail.get("under") else before[-1]
    else:  # an ellipsis goes on with a wish ('side by side' alone is about people)
        return []
    lead = re.match(r"\s*(?:(?:" + active().correction_pattern + r"|instead(?! of)|and|or|but|"
                    r"rather(?! than)|maybe|please|just|put (?:it|them)|put|place|make it|have it|"
                    r"each(?: one| of them)?|every one|one each|still|also|always)"
                    r"\b[\s,]*)*", t[clause.start:clause.end])
    start = clause.start + lead.end()
    bare = re.fullmatch(r"\s*(?:on |to |at )?(?:the )?(?P<half>left|right|front|back)(?:[ -]hand)?"
                        r" side\s*", t[start:clause.end])
    if bare:  # '..., right side'
        return [Wish("half", list(objects), t[start:clause.end].strip(), (start, clause.end),
                     detail={"half": bare.group("half")})]
    here = Group(start, start, list(objects), "")
    nxt = inside[0] if inside else None
    wish = _after(t, clause, here, nxt, negated, sizes, named[-1] if named else None,
                  earlier)
    said: list[Wish] = []
    grouped = source is not None and len(objects) >= 2  # '..., next to each other': them
    while wish is not None and (grouped or wish.kind not in (
            "row", "together", "apart", "stack", "sorted", "sorted_descending")):
        wish.text = t[wish.span[0]:wish.span[1]].strip() or wish.text
        said.append(wish)
        wish = _and_then(t, clause, here, wish, inside, negated, sizes, None)
    left = t[said[-1].span[1]:clause.end] if said else "?"
    if said and said[-1].kind == "next" and re.fullmatch(_SIDE_AFTER + r"[\s,.;:!?]*", left):
        left = ""  # 'next to the keyboard on its left side': the side, read with it
    left = re.sub(r"\b(?:please|thanks|thank you|ta|cheers|if you can|if possible)\s*[,.;:!?]*\s*$",
                  "", left)  # '..., each still by its own plate please'
    if not said or re.sub(r"^\s*(?:is|are|does|do|was|were)\b", "", left).strip(" ,.;:!?"):
        return []  # a place and nothing else ('... than the vase is'), or not an ellipsis
    for w in said:
        w.continues, w.inherited = source, list(objects)
    return said


def _and_then(t: str, clause: Clause, g: Group, wish: Wish, inside: list[Group],
              negated: list, sizes: dict[str, float], previous: Group | None) -> Wish | None:
    """A second spatial phrase right after a wish's on the same group: 'the perfumes
    together *on the left*', 'the printer in the corner *at the back*', 'the lamp at the
    back *on the right*'. Each phrase is a wish of its own, so none is dropped."""
    end = wish.span[1]
    link = re.match(r"\s*(?:,\s*)?(?:and\s+|but\s+|right\s+|just\s+|both\s+|all\s+)*",
                    t[end:clause.end])
    if not t[end + link.end():clause.end].strip():
        return None
    nxt = next((h for h in inside if h.start >= end), None)
    if nxt is not None and nxt.start == end + link.end():
        return None  # the next words name other objects
    tail = Group(g.start, end + link.end(), g.objects, g.text)
    more = _after(t, clause, tail, nxt, negated, sizes, previous)
    if more is None or more.span[1] <= end or (more.kind == wish.kind and not more.detail
                                               and more.negated == wish.negated) or (
            more.kind == "instead"):  # ('in the corner *where the box lives*': which corner)
        return None
    more.text = (g.text + " " + t[end + link.end():more.span[1]].strip(" ,")).strip()
    return more


_THEN = r"(?:,?\s*(?:and\s+)?then\b|\s*->|,?\s*followed by\b|,?\s*after (?:that|it)\b)"
_LAST = (r"\s+(?:(?:can|could|should|will|would) (?:be|go) |is |goes )?(?:last|at the end|"
         r"finally|on the (?:right|end|outside)(?! of\b)|at the (?:right|back)|"
         r"(?:the )?(?:furthest|farthest)(?: (?:out|away|back))?|outermost)\b")
#: Words that make an order said one of distance ('spoon closest, then fork, knife on the
#: outside'; 'mug closest to me, then the mouse'): from the thing named after 'from'/'to',
#: else from the speaker (front to back).
_OUTWARD = (r"\b(?:closest|nearest|furthest|farthest|outermost|innermost|on the outside(?! of\b)|"
            r"going out|out from|outwards?|further out|further away|going away)\b")
_DIRECTION = {
    "reverse": r"\b(?:(?:from |going |starting )?right to left|from the right|starting (?:on|at|"
               r"from) the right|back to front|from the back)\b",
    "depth": r"\b(?:front to back|back to front|from the (?:front|back)|(?:nearest|closest) "
             r"(?:to )?me first|going back)\b",
}


def _sequences(t: str, groups: list[Group], everything: list[str]) -> list[Wish]:
    """'maths then physics then chemistry going left to right', 'the tv one on the left,
    then the soundbar, then the aircon one', 'toner first, then the serum, and the cleanser
    last': named things in the order said, left to right unless the words say otherwise."""
    out = []
    for sentence in re.finditer(r"[^.;!?]+", t):
        inside = [g for g in groups if sentence.start() <= g.start < sentence.end()
                  and g.objects != everything]
        run: list[Group] = []
        for g in inside:
            if run:
                between = t[run[-1].end:g.start]
                linked = re.search(_THEN, between) and len(between.split()) <= 7
                last = re.match(r"\s*,?\s*(?:and\s+)?(?:the\s+)?$", between) and re.match(
                    _LAST, t[g.end:sentence.end()]) and not _target_of(t, run[-1].start)
                if not (linked or last):
                    out += _sequence(t, run, sentence, inside)
                    run = []
            run.append(g)
        out += _sequence(t, run, sentence, inside)
        out += _listed_in_order(t, inside, sentence)
    return [w for w in out if not re.search(_IN_TIME, t[max(0, w.span[0] - 40):w.span[0]])]


#: 'going out to the left in that order', 'going outwards in that order': the list said just
#: before, in its order, that way (``lr``) or outward from what it is placed by.
_THAT_ORDER = (r"\b(?:,\s*)?(?:going|running|heading|working) (?:out(?:wards?)?|outwards?)?(?: ?"
               r"(?:to|towards?) the (?P<lr>left|right))?,? in (?:that|this|the same|the given) "
               r"order\b")


def _piles_side_by_side(t: str, wishes: list[Wish]) -> list[Wish]:
    """'Make two piles of two, standing side by side': the line is of the piles, which a
    ``piles`` wish already stands side by side, not of every thing in them (its words are
    the piles wish's)."""
    out = []
    for w in wishes:
        piles = next((p for p in wishes if p.kind == "piles" and set(p.objects) == set(
            w.objects)), None) if w.kind in ("row", "together") else None
        if piles is None:
            out.append(w)
            continue
        if piles.span[1] <= w.span[0] and not re.search(r"[.;!?]", t[piles.span[1]:w.span[0]]):
            piles.span = (piles.span[0], w.span[1])
            piles.text = t[piles.span[0]:piles.span[1]].strip()
    return out


def _middle_of_that_edge(t: str, wishes: list[Wish]) -> list[Wish]:
    """'Could the hairbrush go against that end, about in the middle of it?': after a thing
    is put at an edge or an end, the middle *of it* is the middle along that edge (a
    ``centre`` wish on the one way)."""
    out = []
    for w in wishes:
        if w.kind != "edge" or (not w.detail.get("table_edge") and not w.detail.get("edge")):
            continue
        m = re.match(r"[\s,;-]*(?:and )?(?:(?:about|roughly|right|just|more or less|somewhere) )?"
                     r"(?:in|at|to(?:wards?)?) the (?:very )?(?:middle|centre|center) of (?:it|"
                     r"that (?:end|edge|side)|the (?:end|edge|side))\b", t[w.span[1]:])
        if m is None or any(v.kind == "centre" and set(v.objects) == set(w.objects)
                            for v in wishes):
            continue
        side = w.detail.get("table_edge") or w.detail.get("edge")
        span = (w.span[1] + len(m.group(0)) - len(m.group(0).lstrip(" ,;-")), w.span[1] + m.end())
        out.append(Wish("centre", list(w.objects), t[span[0]:span[1]].strip(), span,
                        detail={"only": "depth" if side in ("left", "right") else "across"}))
    return out


def _same_thing_other_side(t: str, wishes: list[Wish]) -> list[Wish]:
    """'Knife, spoon and glass on the left of the plate, ... and the napkin on the right': a
    bare side said after things were put on a side of one thing, in the same sentence, is
    that thing's other side (not the table's half)."""
    for w in wishes:
        if w.kind != "half" or w.detail.get("half") not in ("left", "right") or set(w.detail) - {
                "half"} or not re.search(r"\bon the (?:left|right)(?:[ -]hand)?(?: side)?$",
                                         w.text):
            continue
        sentence = max((e.end() for e in re.finditer(r"[.;!?]", t[:w.span[0]])), default=0)
        by = next((v for v in reversed(wishes) if v.kind in ("left", "right") and sentence <=
                   v.span[0] < w.span[0] and len(v.targets) == 1 and not v.negated
                   and not set(v.targets) & set(w.objects)), None)
        if by is not None:
            w.kind, w.targets, w.detail = w.detail["half"], list(by.targets), {}
    return wishes


def _in_that_order(t: str, groups: list[Group], wishes: list[Wish]) -> list[Wish]:
    """'Knife, spoon and glass on the left of the plate, going outwards in that order', 'then
    knife, spoon and glass going out to the left in that order': the list just before, in
    the order named, outward from the thing it is placed by (``sequence`` on ``out``), or
    that way; a longer order read across the sentence's lists gives way to it."""
    out = list(wishes)
    for m in re.finditer(_THAT_ORDER, t):
        if not re.search(r"\bout(?:wards?)?\b|\b(?:left|right)\b", m.group(0)):
            continue
        sentence = max((e.end() for e in re.finditer(r"[.;!?]", t[:m.start()])), default=0)
        run = [g for g in groups if sentence <= g.start and g.end <= m.start()
               and len(g.objects) >= 2]
        if not run:
            continue
        g = run[-1]
        if m.group("lr"):
            detail, targets = {"axis": "lateral", "reverse": m.group("lr") == "left"}, []
        else:
            by = next((w for w in reversed(out) if set(g.objects) <= set(w.objects)
                       and w.targets and w.kind != "sequence"), None)
            if by is None:
                continue
            detail, targets = {"axis": "out"}, list(by.targets[:1])
        out = [w for w in out if not (w.kind == "sequence" and set(g.objects) <= set(w.objects)
                                      and w.span[0] <= g.start)]
        out.append(Wish("sequence", list(g.objects), t[g.start:m.end()].strip(),
                        (g.start, m.end()), detail=detail, targets=targets))
    return out


#: An order said of time, not of place: 'my routine is skincare first, then make-up',
#: 'I use the toner first, then the serum'.
_IN_TIME = (r"\b(?:routine|(?:i|we) (?:always )?(?:use|apply|put on|start with|do|reach for)"
            r"(?: the| my)?)\s+(?:is\s+)?$")


def _listed_in_order(t: str, inside: list[Group], sentence: re.Match) -> list[Wish]:
    """'going left to right: remote, vase, keys': a list after the way it runs, in the
    order listed (one group of several names)."""
    out = []
    for g in inside:
        said = re.search(r"(?:(?:going|running|ordered|in order|order)\s+)?(?:from\s+)?(?P<way>"
                         r"left to right|right to left|front to back|back to front)\s*(?::|-+|"
                         r"\u2013)\s*(?:the\s+)?$", t[sentence.start():g.start])
        if not said or len(g.objects) < 2:
            continue
        way = said.group("way")
        start = sentence.start() + said.start()
        out.append(Wish("sequence", list(g.objects), t[start:g.end].strip(), (start, g.end),
                        detail={"axis": "depth" if "front" in way else "lateral",
                                "reverse": way in ("right to left", "back to front")}))
    return out


def _sequence(t: str, run: list[Group], sentence: re.Match, inside: list[Group] = ()
              ) -> list[Wish]:
    order = [n for g in run for n in g.objects]
    if len(run) < 2 or len(set(order)) != len(order):
        return []
    words = sentence.group(0)
    detail = {"axis": "depth" if re.search(_DIRECTION["depth"], words) else "lateral",
              "reverse": bool(re.search(_DIRECTION["reverse"], words))}
    targets: list[str] = []
    begin = run[0].start
    if re.search(_OUTWARD, words) and not re.search(r"left to right|right to left", words):
        # an order of distance: from a thing named after 'from'/'to' that is not in it,
        # else from the speaker, nearest first
        named = [n for g in inside if g not in run and re.search(
            r"\b(?:from|to)\s+(?:(?:the|my|our)\s+)?$", t[max(0, g.start - 16):g.start])
            for n in g.objects if n not in order]
        first_far = re.match(r"\s*(?:is |goes |can be )?(?:the )?(?:furthest|farthest|"
                             r"outermost)", t[run[0].end:])
        order = order[::-1] if first_far else order
        if named:
            detail, targets = {"axis": "out"}, named[:1]
            lead = next(g for g in inside if named[0] in g.objects)
            if lead.start < run[0].start:  # 'in order going out from the plate: spoon ...'
                begin = sentence.start() + len(words) - len(words.lstrip())
        else:
            detail = {"axis": "depth", "reverse": False}
    tail = re.match(r"(?:[\s,]+\w+){0,3}?[\s,]+(?:going |from )?(?:left to right|right to left|"
                    r"front to back|back to front)\b|" + _LAST, t[run[-1].end:sentence.end()])
    stop = run[-1].end + (tail.end() if tail else 0)
    return [Wish("sequence", order, t[begin:stop].strip(), (begin, stop),
                 detail=detail, targets=targets)]


#: Kinds that place a thing by another thing.
_TO_A_THING = ("on", "left", "right", "front", "behind", "next", "between", "flank", "clock")


def _complete(wishes: list[Wish]) -> None:
    """Wishes on the same objects said in parts complete each other: 'in the corner ... at
    the front ... right side' is the front-right corner; 'right next to the monitor, to the
    left of it' is next to it on its left; 'much closer to me, right behind the palette' is
    a move toward me to a place another wish gives."""
    for w in wishes:
        same = [o for o in wishes if o is not w and o.objects == w.objects and not o.negated]
        if w.kind == "reach" and w.detail.pop("much", None) and any(
                o.kind in _TO_A_THING for o in same):
            w.kind, w.detail = "shift", {"dir": "closer", "degree": "much"}
        if w.kind == "corner":
            for o in same:
                side = o.detail.get("half") if o.kind == "half" else None
                if side in ("left", "right"):
                    w.detail.setdefault("lr", side)
                elif side in ("front", "back", "rear"):
                    w.detail.setdefault("fb", {"rear": "back"}.get(side, side))
        if w.kind == "centre":  # 'in the middle at the back': the middle of that side
            side = next((o.detail.get("half") for o in same if o.kind == "half"), None)
            if side in ("front", "back", "rear", "left", "right"):
                w.detail["only"] = "depth" if side in ("left", "right") else "across"
        if w.kind == "next" and w.targets:
            side = next((o.kind for o in same if o.kind in ("left", "right")
                         and o.targets == w.targets), None)
            if side:
                w.detail["side"] = side
        if w.kind == "beyond" and w.detail.get("dir") == "out":  # 'further out than my fork'
            way = next((o.kind if o.kind != "extreme" else o.detail.get("side")
                        for o in same if o.kind in ("left", "right", "front", "behind",
                                                    "extreme")), None)
            w.detail["dir"] = {"behind": "back"}.get(way, way) if way else "out"
        if w.kind == "beyond" and w.detail.get("dir") in ("front", "back", "closer", "farther"):
            for o in same:  # 'by the vase, nearer to me than the vase': beside, not level
                if o.kind == "next" and o.targets == w.targets:
                    o.detail["level"] = "no"
        if w.kind == "inline" and not w.targets and w.people:  # 'lined up with my chair':
            w.kind, w.detail = "front", {"lined": "yes"}  # on that person's line ahead
        if w.kind == "inline" and w.targets:  # 'behind the mouse, lined up with it'
            ahead = any(o.kind in ("front", "behind") and o.targets == w.targets for o in same)
            w.kind = "relation"
            w.detail = {"relation": "vertically_aligned" if ahead else "horizontally_aligned",
                        "asked": "inline"}
            w.objects, w.targets = [*w.objects[:1], w.targets[0]], []


def kind_of(name: str) -> str:
    return re.sub(r"_\d+$", "", name)


def _each(t: str, clauses: list[Clause], groups: list[Group], wishes: list[Wish]
          ) -> list[Wish]:
    """'each with a notebook and a pencil', 'a glass and a plate apiece': the objects of
    several kinds, n of each, make n sets (the first of each kind together, ...)."""
    out = []
    for clause in clauses:
        text = t[clause.start:clause.end]
        if not re.search(r"\b(?:each|apiece|every(?:one|body) (?:gets|has)|per person|one "
                         r"each)\b", text):
            continue
        for g in (g for g in groups if clause.start <= g.start < clause.end):
            if any(set(w.objects) & set(g.objects) for w in wishes):
                continue
            kinds: dict[str, list[str]] = {}
            for n in g.objects:
                kinds.setdefault(kind_of(n), []).append(n)
            counts = {len(v) for v in kinds.values()}
            if len(kinds) >= 2 and len(counts) == 1 and counts.pop() >= 2:
                sets = [list(s) for s in zip(*kinds.values(), strict=True)]
                out.append(Wish("sets", list(g.objects), g.text, (g.start, g.end),
                                detail={"sets": sets}))
    return out


def _nearer_than(t: str, groups: list[Group], wishes: list[Wish]) -> list[Wish]:
    """'The spoon closer to the plate than the knife is': nearer the plate than the knife,
    not than everything (``detail['than']``); the words after 'than' are not a wish."""
    out = list(wishes)
    for w in wishes:
        if w.kind != "nearest" or not w.targets:
            continue
        m = re.match(r"\s+than\s+(?:" + _DET + r"\s+)*", t[w.span[1]:])
        if not m:
            continue
        at = w.span[1] + m.end()
        other = next((g for g in groups if g.start == at), None)
        if other is None:
            continue
        stop = other.end + (re.match(r"(?:\s+(?:is|are|does|do|sits|lies))?", t[other.end:])
                            or re.match("", "")).end()
        w.detail["than"] = [n for n in other.objects if n not in w.objects]
        out = [o for o in out if o is w or not (w.span[1] <= o.span[0] < stop)]
        w.span = (w.span[0], stop)
        w.text = t[w.span[0]:stop].strip()
    return out


def kept_piles(groups: list[Group], wishes: list[Wish]) -> list[Wish]:
    """'Keep the pile within 2 feet of me', 'move that stack to the left': the pile moved as
    it is, one pile of all of them (a ``stack`` wish), not only where the family had it."""
    out = []
    for g in groups:
        if len(g.objects) < 2 or not re.fullmatch(r"(?:the|that|this|my|our) (?:pile|stack|"
                                                  r"heap)", g.text):
            continue
        moved = any(w.span[0] == g.start and set(w.objects) == set(g.objects) and not
                    w.negated and w.kind not in ("stack", "apart", "piles") for w in wishes)
        if moved and not any(w.kind == "stack" and set(w.objects) == set(g.objects)
                             for w in [*wishes, *out]):
            out.append(Wish("stack", list(g.objects), g.text, (g.start, g.end)))
    return out


#: Kinds that say where on the table a thing ends up, so a move said before them only says
#: the way (not a place by another thing: 'much closer to me, right behind the palette' is
#: both a move and a place).
_WHERE = {"distance", "half", "edge", "end", "corner", "centre", "fraction", "midway"}
#: Places by another thing a move can end at ('till it's touching the monitor').
_BY = {"next", "front", "behind", "left", "right", "even"}


def moved_to_where(t: str, wishes: list[Wish]) -> None:
    """'Pull the screen forward so it's no more than a foot from the front', 'shove the
    laptop right back till it touches the monitor': the move is how it gets to the place
    said after it in the sentence, not a move from where the family would put it besides
    (``detail['where_said']``: the place is judged, the move is not)."""
    for w in wishes:
        if w.kind != "shift":
            continue
        stop = w.span[1] + len(_sentence(t, w.span[1]))
        side = {"away": "front", "forward": "behind", "closer": "behind", "left": "right",
                "right": "left"}.get(w.detail.get("dir", ""))
        for o in wishes:  # 'shove the laptop back till it's touching the monitor': it stops
            # against the monitor on the side it came from (in front of it)
            if o.kind == "next" and side and w.span[1] <= o.span[0] < stop and \
                    set(o.objects) == set(w.objects) and len(o.targets) == 1:
                if side in ("left", "right"):
                    o.detail["side"] = side
                else:
                    o.kind = side
        if any(o is not w and o.kind in _WHERE and not o.negated and set(w.objects) == set(
                o.objects) and o.span[1] <= w.span[0] and not o.targets for o in wishes):
            w.detail["where_said"] = True  # 'shove them back to the far edge ... push the
            continue  # whole lot back as far as it'll go': the move said again
        if any(o is not w and (o.kind in _WHERE or o.kind in _BY) and not o.negated and
               w.span[1] <= o.span[0] < stop and set(w.objects) <= set(o.objects) and (
                   not o.targets or o.kind in _BY) and (
                   o.kind != "distance" or o.detail.get("edge")) for o in wishes):
            w.detail["where_said"] = True


#: One side of a thing spoken of, as 'one ... one ...' gives a side to each of two things.
_APIECE_SIDES = {
    "left": r"(?:on|to|at) (?:its|their|the) left(?:[ -]hand)?(?: side)?(?: of (?:it|them|"
            r"(?:the|my) [a-z]+))?|(?:to the )?left of (?:it|them|(?:the|my) [a-z]+)",
    "right": r"(?:on|to|at) (?:its|their|the) right(?:[ -]hand)?(?: side)?(?: of (?:it|them|"
             r"(?:the|my) [a-z]+))?|(?:to the )?right of (?:it|them|(?:the|my) [a-z]+)",
    "front": r"(?:just |right )?in front(?: of (?:it|them|(?:the|my) [a-z]+))?",
    "behind": r"(?:just |right )?(?:behind(?: (?:it|them|(?:the|my) [a-z]+))?|at the back of "
              r"(?:it|them|(?:the|my) [a-z]+))",
}
_APIECE_SIDE = "|".join(f"(?:{p})" for p in _APIECE_SIDES.values())
_APIECE = (r"\bone (?:(?:goes|go|sits|stands|is|should go|can go) )?(?P<a>" + _APIECE_SIDE
           + r")\s*(?:[,;]\s*)?(?:and\s+)?(?:(?:the )?other(?: one)?|one) (?:(?:goes|go|sits|"
           r"stands|is|should go|can go|on the) )?(?P<b>" + _APIECE_SIDE + r")")


def _one_apiece(t: str, groups: list[Group], wishes: list[Wish]) -> list[Wish]:
    """'the candles by the tray: one on its left, one on its right', 'one in front of it and
    the other behind': each of the two things named before at its own side of the thing
    spoken of, a wish apiece (``detail['apiece']``: the two), in place of what the words
    were read as one by one."""
    out = list(wishes)
    for m in re.finditer(_APIECE, t):
        pair = [g for g in groups if g.end <= m.start() and len(g.objects) == 2]
        if not pair:
            continue
        two = pair[-1]
        inside = [g for g in groups if m.start() <= g.start < m.end() and g.objects[0] not in
                  two.objects]
        named = [g for g in groups if g.end <= m.start() and len(g.objects) == 1
                 and g.objects[0] not in two.objects]
        ref = inside[0] if inside else named[-1] if named else None
        if ref is None:
            continue
        sides = [next(k for k, p in _APIECE_SIDES.items() if re.fullmatch(p, m.group(x)))
                 for x in ("a", "b")]
        out = [w for w in out if not (m.start() <= w.span[0] < m.end())]
        by = [w for w in out if w.kind == "next" and w.objects == two.objects
              and w.targets == ref.objects and w.span[1] <= m.start()]
        out = [w for w in out if not any(w is b for b in by)]  # 'the candles by the tray:
        # one on its left, ...': by it, at those sides (one wish apiece over both phrases)
        spans = ((min([m.start(), *(b.span[0] for b in by)]), m.end("a")), (m.end("a"),
                                                                             m.end()))
        for name, side, span in zip(two.objects, sides, spans, strict=True):
            out.append(Wish(side, [name], t[span[0]:span[1]].strip(" ,;"), span,
                            targets=list(ref.objects), detail={"apiece": list(two.objects)}))
    return sorted(out, key=lambda w: w.span)


def _one_and_the_other(wishes: list[Wish]) -> list[Wish]:
    """'the lipstick on one side of the palette and the brush on the other': one thing on
    each side of the target, a ``flank`` of the two; 'a candle on each side of the tray'
    names one thing of a kind and means two of it (``flank`` on the group as read). One side
    with no other after it ('the knife, fork and spoon all on one side of the plate', 'on
    the same side of the laptop') is ``one_side``: the group together on either side."""
    out: list[Wish] = []
    for w in wishes:
        other = out[-1] if out else None
        if (w.kind == "end" and w.detail.get("side") == "other" and other is not None
                and other.kind == "flank_one" and len(other.objects) == 1 and other.targets):
            other.kind = "flank"
            other.objects = [*other.objects, *(o for o in w.objects if o not in other.objects)]
            other.text = f"{other.text} and {w.text}"
            other.span = (other.span[0], max(other.span[1], w.span[1]))
            continue
        out.append(w)
    for w in out:
        if w.kind == "flank_one":
            w.kind = "one_side"
    flanked = {w.targets[0]: w for w in out if w.kind == "flank" and len(w.targets) == 1}
    for w in out:  # 'the big bottle in the middle, the small one on one side of it and the
        # medium on the other': the middle of the three, not of the table
        flank = flanked.get(w.objects[0]) if len(w.objects) == 1 else None
        if w.kind == "centre" and flank is not None and not w.detail and \
                0 <= flank.span[0] - w.span[1] < 40:
            w.kind, w.targets = "between", list(flank.objects)
    return out


def _sides_in_a_row(t: str, wishes: list[Wish]) -> list[Wish]:
    """'the fork and spoon on the plate, side by side, fork on the left and spoon on the
    right': after a row of things, a side said of one of them is its side in that row (left
    of the others), not a half of the table."""
    out = list(wishes)
    for row in [w for w in wishes if w.kind in ("row", "together") and len(w.objects) >= 2
                and not w.negated]:
        sides = [w for w in out if w.kind == "half" and w.detail.get("half") in ("left", "right")
                 and not w.targets and len(w.objects) == 1 and w.objects[0] in row.objects
                 and w.span[0] >= row.span[1] and _sentence(t, row.span[0]).find(w.text) >= 0]
        for w in sides:
            others = [o for o in row.objects if o != w.objects[0]]
            w.kind, w.targets, w.detail = w.detail["half"], others, {}
    return out


def _rest_of_target(t: str, g: Group, out: list[Wish], before: int) -> Group:
    """'the lamp on one end of the laptop and my mug on the other end': a list read as one
    group whose first part a wish of this clause took as its target; what follows the 'and'
    is the next wish's subject, the group itself the rest of it (and a later place read with
    the first subject past that 'and' is the rest's, not its: dropped from ``out``)."""
    last = next((w for w in reversed(out[before:]) if w.targets and w.span[0] < g.start
                 < w.span[1]), None)
    if last is None or not set(last.targets) < set(g.objects):
        return g
    rest = [o for o in g.objects if o not in last.targets and o not in last.objects]
    joint = list(re.finditer(r"\s(?:and|&|with)\s+(?:" + _DET + r"\s+)*", t[g.start:g.end]))
    if not rest or not joint:
        return g
    start, split = g.start + joint[-1].end(), g.start + joint[-1].start()
    last.span = (last.span[0], min(last.span[1], split))
    last.text = t[last.span[0]:last.span[1]].strip()
    out[before:] = [w for w in out[before:] if w is last or w.objects != last.objects
                    or w.span[1] <= split]
    return Group(start, g.end, rest, t[start:g.end])


def _other_ends(wishes: list[Wish]) -> None:
    """'one at one end and the other at the other end': the two ends, in order."""
    ends = [w for w in wishes if w.kind in ("end", "end_of")]
    for first, second in pairwise(ends):
        if second.detail.get("side") == "other" and first.kind == "end_of" and (
                second.kind == "end"):  # '..., the remote at the other end': of the tray too
            second.kind, second.targets = "end_of", list(first.targets)
        if second.detail.get("side") == "other" and second.kind == first.kind:
            first.detail.setdefault("side", "left")
            second.detail["side"] = "right" if first.detail["side"] != "right" else "left"


def _sentence(t: str, start: int) -> str:
    """``t`` from ``start`` to the end of its sentence."""
    m = re.compile(r"[.;!?]").search(t, start)
    return t[start:m.start() if m else len(t)]


def _is_negated(pos: int, negated: list) -> bool:
    return any(a <= pos < b for a, b in negated)


def _contrasted(t: str, pos: int, negated: list) -> bool:
    """Is the negator over ``pos`` 'rather than' or 'instead of' (a place set against the
    one said with it, not ruled out for its opposite)?"""
    return any(a <= pos < b and re.match(r"(?:rather than|instead of)\b", t[a:b])
               for a, b in negated)


def _more_room() -> dict:
    """A ``distance`` wish's detail for more room than now, no size said: at least the room
    a person leaves (the vocabulary's ``measures.unsaid.room``)."""
    room = float(active().measures["unsaid"]["room"])
    return {"said": "more room", "at_least": round(room / SCALE, 4), "metres": room}


def _after(t: str, clause: Clause, g: Group, nxt: Group | None, negated: list,
           sizes: dict[str, float], previous: Group | None = None,
           earlier: list[Wish] = ()) -> Wish | None:
    """The wish a spatial phrase right after group ``g`` makes."""
    end = nxt.start if nxt is not None else clause.end
    rest = t[g.end:clause.end]
    fill = re.match(r"\s*(?:(?:not|n't|never|don't|do not|shouldn't|should not|mustn't|any ?more|"
                    r"no longer|"
                    r"isn't|aren't|won't|rather than|instead of|go|goes)\s+)*" + _FILL, rest)
    at = g.end + fill.end()
    said = (r"(?:(?:\s*(?:in|on|over|up))?\s*there\b|\s*(?:in|at|on|into|to) (?:that|this|the "
            r"same) (?:spot|place|area|corner|end|bit|space|gap|part)\b)(?:\s+(?:too|as well))?")
    inside, after = re.search(said, t[g.end:at]), re.match(said, t[at:clause.end])
    stop = g.end + inside.end() if inside else at + after.end() if after else None
    if stop is not None and not _spatial_after(t, stop):  # 'the vase can go there too'
        back = _there(t, g, stop, negated, sizes, previous, earlier)
        if back is not None or not re.search(r"\bthe same\b", t[g.end:stop]):
            return back  # ('both glasses at the same end', nothing said before: one end)
    its = re.match(r"\s*(?:(?:on|to|at) )?its (left|right)(?:[ -]hand)?(?: side)?\b",
                   t[at:clause.end])
    if its and previous is not None:  # 'the other one on its right': of the last thing named
        stop = at + its.end()
        wish = Wish(its.group(1), list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                    targets=[n for n in previous.objects if n not in g.objects],
                    negated=_is_negated(g.start, negated))
        return _finish(wish, sizes) if wish.targets else None
    top = re.match(r"\s*(?:(?:sitting|standing|perched|resting|balanced|placed|set) )?(?:up )?"
                   r"on (?:the )?top\b(?! of\b)", t[at:clause.end])
    if top and previous is not None and re.search(r"\bwith\s+(?:" + _DET + r"\s+)*(?:[a-z]+\s+)?$",
                                                  t[previous.end:g.start]):
        # 'a stack of magazines with the vase sitting up on top': on the last of them
        stop = at + top.end()
        under = [n for n in previous.objects if n not in g.objects]
        wish = Wish("on", list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                    targets=under[-1:], negated=_is_negated(g.start, negated))
        return _finish(wish, sizes) if wish.targets else None
    there = re.match(r"\s*(?:on|in|onto|into) (?:it|that|this)\b", t[g.end:clause.end])
    if there and previous is not None:  # 'put my keys on it': the last thing named
        stop = g.end + there.end()
        wish = Wish("on", list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                    targets=[n for n in previous.objects if n not in g.objects],
                    negated=_is_negated(g.start, negated))
        return _finish(wish, sizes) if wish.targets else None
    other = _other_side(t, g, at, clause, negated)
    if other is not None:
        return other
    owned = re.match(r"(?:(?:down|up|over|across|along|round|out) )?(?:on|to|at) (?:the |my |our "
                     r")?[a-z]+(?:'s|s') (?P<lr>left|right)(?:[ -]hand)?(?: side)?\b",
                     t[at:clause.end])
    if owned and nxt is not None and at <= nxt.start < at + owned.end() and not set(
            nxt.objects) & set(g.objects):  # 'the magazines to the tray's left': beside it
        stop = at + owned.end()
        wish = Wish("next", list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                    targets=list(nxt.objects[:1]), detail={"side": owned.group("lr")},
                    negated=_is_negated(g.start, negated))
        return _finish(wish, sizes)
    either = re.match(r"\s*(?:on |at |to )?(?:either|each|both) sides?\b(?!\s+of\b)(?!(?:'s|"
                      r"\s+is|\s+will|\s+would)?\s+(?:fine|ok|okay|good|do)\b)",
                      t[at:clause.end])
    if either and previous is not None and g.end > g.start and not set(
            previous.objects) & set(g.objects):  # (said of things named here, not an ellipsis)
        # 'the vase in the middle, candles on either side': of the thing named before
        stop = at + either.end()
        wish = Wish("flank", list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                    targets=list(previous.objects)[:1], negated=_is_negated(g.start, negated))
        return _finish(wish, sizes)
    if re.match(r"with\s", t[at:clause.end]) and (re.search(
            r"\b(?:goes|go|belongs?|stays?|sits?|lives?|kept|keep|be|any ?more|no longer)\b",
            t[g.end:at]) or re.search(_PUT_VERB + r"\s+(?:" + _DET + r"\s+)*(?:[a-z]+\s+)?$",
                                      t[clause.start:g.start])):
        kept = Wish("next", list(g.objects), "", (g.start, at + 4),
                    negated=_is_negated(g.start, negated) or bool(re.search(
                        r"\b(?:not|never|no longer)\b|n't\b", t[g.end:at])))
        # ('goes with the hair tools'; '... and not any more with the face bottles')
        if _target(t, clause, kept, nxt, at + 4, end, previous):
            kept.text = t[kept.span[0]:kept.span[1]].strip()
            return _finish(kept, sizes)
    for pattern, kind, binary in SPATIAL:
        m = re.match(r"(?:" + pattern + r")\b", t[at:clause.end])
        if not m:
            continue
        phrase_end = at + m.end()
        neg = _is_negated(at, negated) or (_is_negated(g.start, negated) and kind != "away")
        detail = {k: v for k, v in m.groupdict().items() if v}
        if "moved_lr" in detail and not re.search(_MOVE_VERB, t[clause.start:g.start]):
            continue  # a bare 'left' is a move only after a verb of moving ('slide the mug left')
        if neg and kind in ("left", "right") and _contrasted(t, at, negated):
            detail["contrast"] = "yes"  # 'rather than off to the right of it': judged, not left
        if detail.pop("other", None):
            detail["side"] = "other"
        if "along" in detail:  # 'along the back of the table': by that edge
            detail["edge"] = detail.pop("along")
        if kind == "midway":
            way = midway_axis(detail, t[clause.start:at])
            if way is None:
                continue
            detail = way
        if kind == "corner" and detail.get("fb2"):
            detail = {"fb": detail["fb2"], "lr": detail["lr2"]}
        if kind == "edge" and detail.get("eend"):
            detail["edge"] = detail.pop("eend")
        if kind == "edge" and detail.pop("thatend", None):
            detail["that"] = "that"
        if kind == "edge" and detail.pop("that", None) and "edge" not in detail:
            said = re.findall(r"\b(front|back|near|far|left|right)(?:[ -]hand)? (?:edge|end|"
                              r"side)\b", t[:at])  # 'along the left edge ..., still right
            # against that edge', 'the couch is up against the far side ... back to that edge'
            if said:
                detail["edge"] = said[-1]
        if kind == "extreme":
            side = extreme_side(detail)
            if side is None:
                continue
            detail = {"side": side}
        if kind == "beyond":
            detail = {"dir": compared_direction(detail)}
        if kind == "past":  # the side of the thing the edge is on, wholly beyond it
            side = _PAST_SIDES.get(detail.get("pdir") or detail.get("pedge", ""))
            if side is None:
                continue
            kind, its, detail = side, detail.get("its"), {"clear": "yes"}
            if its:  # 'clear of its front edge': of the last thing named
                if previous is None:
                    continue
                wish = Wish(kind, list(g.objects), t[g.start:phrase_end].strip(),
                            (g.start, phrase_end), negated=neg, detail=detail,
                            targets=[n for n in previous.objects if n not in g.objects])
                return _finish(wish, sizes, _sentence(t, phrase_end), phrase_end)
        if kind == "too_tight" and len(g.objects) >= 2:  # 'the perfume bottles are standing
            kind, detail = "distance", {**_more_room(), "apart": True}  # too tight together'
        if kind == "too_close":  # 'the mug is too close to the laptop': more room than now,
            # the room a person leaves when no size is said, not far away
            kind, detail = "distance", _more_room()
        if kind == "past_middle":
            kind, detail = "half", {"half": "back"}
        if kind == "piles":
            detail = {"count": PILE_COUNTS[detail["n"]]}
            if len(g.objects) < 2 * detail["count"] - 1:
                continue
        if kind == "column":  # 'the two candles one behind the other': a line going back
            kind, detail = "sequence", {"axis": "depth", "reverse": detail.get("fb") == "back"}
            ends = re.match(r"(?:" + _SIZE_END + r")(?: (?:one|ones|thing))? (?:at|in) the "
                            r"(?P<end>front|back|near|far)(?: nearest (?:me|us)| closest to "
                            r"(?:me|us))?(?:(?:,| and|,? with) (?:the )?"
                            r"(?:biggest|largest|tallest|smallest|tiniest|littlest|shortest)"
                            r"(?: one| ones)? (?:at|in) the (?:front|back|near|far))?",
                            _sentence(t, phrase_end))
            if ends and all(n in sizes for n in g.objects):  # 'tiniest at the front'
                small_first = bool(ends.group("small")) == (ends.group("end") in ("front",
                                                                                  "near"))
                g = Group(g.start, g.end, sorted(g.objects, key=lambda n: sizes[n],
                                                 reverse=not small_first), g.text)
                phrase_end += ends.end()
        if kind in ("across", "sequence") and len(g.objects) < 2:
            continue
        if kind == "grid":  # (a full grid needs two rows of two at least)
            if len(g.objects) < 4:
                continue
            kind, detail = "relation", {"relation": "regular_grid", "asked": "grid"}
        of = re.match(r" of (?:the |my |our |its |that |this )?", t[phrase_end:clause.end]) \
            if kind == "end" and nxt is not None else None
        if of and nxt.start == phrase_end + of.end() and not set(nxt.objects) & set(g.objects):
            # 'keys at one end of the tray': that end of the thing, not of the table
            wish = Wish("end_of", list(g.objects), t[g.start:nxt.end].strip(), (g.start, nxt.end),
                        negated=neg, detail=detail, targets=list(nxt.objects)[:1])
            return _finish(wish, sizes, _sentence(t, nxt.end), nxt.end)
        wish = Wish(kind, list(g.objects), "", (g.start, phrase_end), negated=neg,
                    detail=detail)
        if binary and not _target(t, clause, wish, nxt, phrase_end, end, previous):
            continue
        if kind == "instead":  # '... where the mug *is now*': the verb of the place said
            now = re.match(_STANDS_NOW, t[wish.span[1]:clause.end])
            wish.span = (wish.span[0], wish.span[1] + (now.end() if now else 0))
        wish.text = t[wish.span[0]:wish.span[1]].strip()
        return _finish(wish, sizes, _sentence(t, phrase_end), phrase_end)
    return None


#: The verb of where a thing stands now, after 'where the mug': 'is now', 'usually sits',
#: 'was before', "'s at the moment".
_STANDS_NOW = (r"\s*(?:'s|is|are|was|were|stands?|sits?|lies?|goes|go|lives?|used to (?:be|"
               r"sit|stand|go)|(?:normally|usually|always|currently) (?:is|sits|"
               r"stands|goes|lives))(?: (?:right )?now| currently| at the moment| at present|"
               r" normally| usually| these days|"
               r" today| before| at the minute)?\b")
#: Objects things are put on or in: 'there' after one of them is on it ('the tray in the
#: middle so I can put my keys there'), unless 'too' says the same place as it.
_HOLDERS = r"tray|plate|bowl|basket|box|dish|board|mat|coaster|stand|holder|pad"
#: Wishes that name a place on the table, not another object: what 'there' can point back to.
REGION_KINDS = {"centre", "centreline", "corner", "end", "half", "edge", "reach", "aside",
                "midway"}


def _there(t: str, g: Group, stop: int, negated: list, sizes: dict[str, float],
           previous: Group | None, earlier: list[Wish]) -> Wish | None:
    """'the vase can go there too': the last place named before, a region of the table
    (the same wish on these objects) or an object (on it)."""
    last_wish = next((w for w in reversed(earlier) if w.span[1] <= g.start), None)
    too = re.search(r"\b(?:too|as well|also)\b", t[g.start:stop + 12]) is not None
    holder = previous is not None and all(re.search(_HOLDERS, n) for n in previous.objects)
    if last_wish is not None and last_wish.kind in REGION_KINDS and (
            previous is None or last_wish.span[1] >= previous.end) and (too or not holder):
        wish = Wish(last_wish.kind, list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                    people=list(last_wish.people), detail=dict(last_wish.detail),
                    negated=_is_negated(g.start, negated))
        wish.detail["there"] = last_wish.text
        _flush(wish, t[stop:stop + 60], stop)
        return wish
    named = _last_region(t[:g.start])
    refused = re.search(r"\b(?:don't|do not|never|not|no|nothing|anything)\b(?:\s+\w+){0,3}\s*$",
                        t[max(0, g.start - 30):g.end])  # "don't put anything there": kept clear
    if named is not None and refused is None and (
            last_wish is None or named[2] >= last_wish.span[1]) and (
            previous is None or named[2] >= previous.end or not holder):
        kind, detail, _at = named  # 'the daylight falls on the left end, so the palette
        # over there': the region said last, though no wish placed anything in it
        wish = Wish(kind, list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                    detail={**detail, "there": t[_at:g.start].strip()},
                    negated=_is_negated(g.start, negated))
        _flush(wish, t[stop:stop + 60], stop)
        return wish
    if previous is None:
        return None
    for pattern, kind, binary in SPATIAL:  # 'a spot just in front of where the magazines
        # are stacked ... the candles can go in that spot': that place by the same thing
        if binary and kind in ("front", "behind", "left", "right", "next") and not holder and \
                re.search(r"(?<![\w'])(?:" + pattern + r")\s+(?:where\s+)?(?:" + _DET + r"\s+)*$",
                          t[:previous.start]):
            by = [n for n in previous.objects if n not in g.objects]
            if any(w.kind == "stack" and set(w.objects) == set(by) for w in earlier):
                by = by[:1]  # a pile: by its bottom
            return _finish(Wish(kind, list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                                targets=by, negated=_is_negated(g.start, negated)), sizes)
    wish = Wish("on", list(g.objects), t[g.start:stop].strip(), (g.start, stop),
                targets=[n for n in previous.objects if n not in g.objects],
                negated=_is_negated(g.start, negated))
    return _finish(wish, sizes) if wish.targets else None


#: A part of a thing a place is said against, which stands for the thing: 'just above the
#: tip of the knife', 'by the handle of the mug'.
_PART_OF = (r"(?:(?:very |pointy |sharp )?(?:tip|end|handle|blade|head|point|top|rim|base|lid|"
            r"spout|corner|middle|centre|center)s?) of")


def _target(t: str, clause: Clause, wish: Wish, nxt: Group | None, phrase_end: int,
            end: int, previous: Group | None = None) -> bool:
    """The reference a binary phrase names: the next group, or a person ('me', 'us')."""
    gap = t[phrase_end:nxt.start] if nxt is not None else None
    it = re.match(r"\s*(?:it|that|this one|that one)\b", t[phrase_end:clause.end])
    if it and nxt is not None and nxt.start == phrase_end + it.end() - len(nxt.text) and (
            not set(nxt.objects) & set(wish.objects)):
        it = None  # the pronoun's own reading ('both candles in front of *it*': the vase)
    if it and previous is not None:  # 'the snacks next to it': the last thing named
        wish.targets = [n for n in previous.objects if n not in wish.objects]
        if not wish.targets and set(previous.objects) < set(wish.objects):
            # 'the mirror ... not anything in front of it': all but it
            wish.objects = [n for n in wish.objects if n not in previous.objects]
            wish.targets = list(previous.objects)
        wish.span = (wish.span[0], phrase_end + it.end())
        return bool(wish.targets)
    # determiners, at most one short word a typo made of one ('teh', 'da') or one word the
    # scene does not know ('the jewelery box'), and how the thing lies ('on top of the
    # closed laptop')
    if nxt is not None and re.fullmatch(r"\s*(?:" + _DET + r"\s+)*(?:[a-z]{1,3}\s+|(?<=\s)"
                                        + _ADJECTIVE + r"\s+)?"
                                        r"(?:" + _DET + r"\s+)*(?:(?:" + _MANNER + r")\s+)?"
                                        r"(?:" + _PART_OF + r"\s+(?:" + _DET + r"\s+)*)?",
                                        gap):
        targets = [n for n in nxt.objects if n not in wish.objects]
        if not targets and set(nxt.objects) < set(wish.objects):  # 'everything left of the
            wish.objects = [n for n in wish.objects if n not in nxt.objects]  # plate': but it
            targets = list(nxt.objects)
        if wish.kind == "between" and len(targets) == 2 and re.match(
                r"\s*(?:and|&)\s+(?:his|hers|theirs|yours)\b", t[nxt.end:clause.end]):
            # 'between my plate and hers': the two of that kind, one each
            m = re.match(r"\s*(?:and|&)\s+(?:his|hers|theirs|yours)\b", t[nxt.end:clause.end])
            wish.targets = targets
            wish.span = (wish.span[0], nxt.end + m.end())
            wish.detail["each_theirs"] = "yes"
            return True
        if wish.kind == "between" and len(targets) < 2:
            m = re.match(r"\s*(?:and|&|to)\s+", t[nxt.end:clause.end])
            other = person_at(t[nxt.end + m.end():clause.end]) if m else None
            if other is None:
                return False
            wish.people = [other[0]]
            wish.span = (wish.span[0], nxt.end + m.end() + other[1])
        if not targets:
            return False
        wish.targets = targets
        wish.span = (wish.span[0], max(wish.span[1], nxt.end))
        return True
    person = person_at(t[phrase_end:clause.end])
    if person is None:
        return False
    who, length = person
    wish.people = [who]
    stop = phrase_end + length
    if wish.kind == "between":
        m = re.match(r"\s*(?:and|&)\s+", t[stop:clause.end])
        second = person_at(t[stop + m.end():clause.end]) if m else None
        if second is not None:
            wish.people.append(second[0])
            stop += m.end() + second[1]
        elif who != "all":
            return False
    wish.span = (wish.span[0], stop)
    return True


def _verb_first(t: str, clause: Clause, g: Group, negated: list, sizes: dict[str, float]
                ) -> Wish | None:
    """'stack the books', 'line up the cans', 'sort the books from largest to smallest',
    'make two piles of the magazines'."""
    before = t[clause.start:g.start]
    piles = re.search(r"\b" + _PILES_FIRST + r"\s+(?:" + _DET + r"\s+)*$", before)
    if piles and len(g.objects) >= 2 * PILE_COUNTS[piles.group("n")] - 1:
        start = clause.start + piles.start()
        tail = re.match(r"[\s,]*(?:(?:two|three|2|3) (?:each|apiece|a pile|per pile)|each)\b",
                        _sentence(t, g.end))
        stop = g.end + (tail.end() if tail else 0)
        return Wish("piles", list(g.objects), t[start:stop].strip(), (start, stop),
                    detail={"count": PILE_COUNTS[piles.group("n")]})
    for pattern, kind in VERB_FIRST:
        # 'swap the places of the hairbrush and the box': what is swapped is theirs
        places = r"(?:(?:the|their) (?:places|positions|spots|sides) of\s+)?" if kind == "swap" \
            else ""
        m = re.search(r"\b(?:" + pattern + r")\s+(?:up\s+)?" + places + r"(?:" + _DET + r"\s+)*$",
                      before)
        if not m:
            continue
        start = clause.start + m.start()
        stop = g.end
        if kind == "sorted?":
            tail = t[g.end:clause.end]
            for pat, k, _b in SPATIAL:
                if k in ("sorted", "sorted_descending"):
                    s = re.match(r"\s*(?:" + pat + r")\b", tail)
                    if s:
                        kind, stop = k, g.end + s.end()
                        break
            else:
                if pattern.startswith("line"):
                    kind = "row"
                else:
                    continue
        if kind == "swap":  # 'swap the knife and spoon (round)': two kinds of thing
            if len(g.objects) < 2:
                continue
            tail = re.match(r"\s+(?:round|around|over|about|places|positions|sides|"
                            r"(?:their|the) places|(?:their|the) positions)\b", t[stop:clause.end])
            stop += tail.end() if tail else 0
        wish = Wish(kind, list(g.objects), t[start:stop].strip(), (start, stop),
                    negated=_is_negated(start, negated))
        return _finish(wish, sizes, _sentence(t, stop), stop)
    return None


def _whole_table(t: str, clause: Clause, negated: list, everything: list[str]) -> list[Wish]:
    """Wishes about the whole table: 'keep the middle clear', 'nothing near the edges'."""
    text = t[clause.start:clause.end]
    out = []
    area = {"centre": r"(?:middle|centre|center)(?: of the (?:\w+ )?(?:table|desk))?",
            "edges": r"(?:edges?|sides?|borders?|rim)(?: of the (?:\w+ )?(?:table|desk))?"
                     r"(?! of (?:the|my|his|her|its|their|our|your) )"}
    for name, region in area.items():
        kind = "clear_centre" if name == "centre" else "clear_edges"
        patterns = [
            r"(?:keep|leave|have|want|need|let)\s+(?:the\s+)?" + region
            + r"\s+(?:(?:completely|totally|entirely|fully|nice and|all|quite)\s+)?(?:clear|free|"
            r"empty|open|uncluttered|bare|clean|tidy)",
            r"(?:the\s+)?" + region + r"\s+(?:should|must|has to|needs to)?\s*(?:be|stay|stays|"
            r"remain)\s+(?:clear|free|empty|open|uncluttered|bare)",
            r"(?:clear|free up|empty)\s+(?:the\s+)?" + region,
            r"(?:clear|free up|leave|keep|make)\s+(?:a|some|an?\s+\w+)\s+(?:patch|space|spot|area|"
            r"square|gap|bit)\s+(?:clear\s+|free\s+|empty\s+)?(?:in|at)\s+the\s+" + region,
            r"(?:nothing|no clutter|no objects?|no things|no stuff|not anything|don't put "
            r"anything|do not put anything|put nothing)\s+(?:in|at|on|near|by|close to|"
            r"too close to|along)\s+(?:the\s+)?" + region,
            r"(?:everything|things|stuff|it all|all of it|objects|items)\s+(?:well\s+)?"
            r"(?:away from|clear of|off|out of|back from|not (?:too )?(?:near|close to))"
            r"\s+(?:the\s+)?" + region,
            r"(?:away from|clear of|back from|not (?:too )?(?:near|close to))\s+(?:the\s+)?"
            + region,
        ]
        for p in patterns:
            m = re.search(r"\b" + p + r"\b", text)
            if m:
                s = clause.start + m.start()
                out.append(Wish(kind, list(everything), m.group(0).strip(),
                                (s, clause.start + m.end()), detail={"whole_table": True}))
                break
    return out


_DESCENDING = (r"\b(?:largest|biggest|widest|tallest|big|large)(?: one)?(?: ones)? (?:first|"
               r"down|on the left|to the left)|\bdescending|\bdecreasing|\bbig to small|"
               r"\bfrom (?:the )?(?:largest|biggest|big|large|widest|tallest)")


#: 'A under B' stacks B on A where B's footprint is at most this share of A's; else B is
#: as big as A ('the keyboard under the monitor') and A stands in front of it, as one sees
#: the two from above.
UNDER_FITS = 0.8


def under(wish: Wish, areas: dict[str, float]) -> Wish:
    """A wish read from 'A under B' (an ``on`` of B on A) as it can hold on these objects."""
    said = wish.detail.get("under")
    if not said or wish.kind != "on" or wish.negated:
        return wish
    if all(areas.get(b, 0.0) <= UNDER_FITS * areas.get(a, 0.0)
           for a in wish.targets for b in wish.objects):
        return wish
    wish.kind, wish.objects, wish.targets = "front", list(said), list(wish.objects)
    return wish


#: Places that say where a thing put out of the way goes ('tuck it away in the back corner').
_PUT_AWAY_IN = ("corner", "end", "half", "edge", "fraction")


def away_into(wishes: list[Wish], clauses: list[Clause]) -> list[Wish]:
    """'Tuck the hairbrush away in the back left corner': out of the way *in* a place said in
    the same clause is that place, not an 'aside' of its own (the family's out-of-the-way
    place may be the other end). The aside's words join the place's wish (they are read)."""
    def clause_of(w: Wish) -> int:
        return next((i for i, c in enumerate(clauses) if c.start <= w.span[0] < c.end), -1)

    out = []
    for w in wishes:
        place = next((p for p in wishes if p.kind in _PUT_AWAY_IN and not p.negated
                      and set(w.objects) <= set(p.objects) and clause_of(p) == clause_of(w)),
                     None) if w.kind == "aside" and not w.people and not w.negated else None
        if place is None:
            out.append(w)
            continue
        place.span = (min(place.span[0], w.span[0]), max(place.span[1], w.span[1]))
    return out


#: A corner's two edges said as touched: 'pushed up against both edges', 'flush with the two
#: sides', 'touching both edges'.
_BOTH_EDGES = (r"(?:touching|touches|(?:(?:pushed|pressed|shoved|jammed|butted|snug|hard|"
               r"tight|right|flat) )?(?:up )?against|flush (?:with|against|to)) (?:the )?(?:both|"
               r"two|the two|both the) (?:edges|sides)\b")


def _flush(wish: Wish, rest: str = "", rest_start: int = 0) -> None:
    """An edge or a corner said as touched, not only neared: ``detail['flush']``; words after
    the wish that say it ('..., pushed up against both edges') join its span."""
    if wish.kind == "edge" and re.search(r"\b(?:at|to|onto) the (?:very )?(?:front|back|left|"
                                         r"right|near|far)(?:[ -]hand)? edge\b", wish.text):
        wish.detail["flush"] = "yes"  # 'the vase at the back edge', 'to the front edge'
    if wish.kind == "edge" and re.search(r"\b(?:right|all the way|fully|flush|hard|snug) (?:back|"
                                         r"up|against|to)\b|\b(?:flush|touch|touches|touching|"
                                         r"pressed|against)\b", wish.text):
        wish.detail["flush"] = "yes"  # 'shove the vase right back to the far edge'
    if wish.kind == "corner" and (re.search(r"\b(?:fully|all the way|right|properly|snugly|"
                                            r"tight|flush) (?:in|into|in to|up)\b", wish.text)
                                  or re.search(r"\b" + _BOTH_EDGES, wish.text)):
        wish.detail["flush"] = "yes"  # 'push it fully into the back left corner'
    after = re.match(r"[\s,]*(?:and |with it |so it's |so it is |so it's )?" + _BOTH_EDGES,
                     rest) if wish.kind == "corner" else None
    if after:
        wish.detail["flush"] = "yes"
        wish.span = (wish.span[0], max(wish.span[1], rest_start + after.end()))


def _finish(wish: Wish, sizes: dict[str, float], rest: str = "", rest_start: int = 0) -> Wish:
    """Negation applied; a sorted row's objects in the order its relation lists them ('by
    size, biggest first' is a descending row)."""
    cue = re.search(_DESCENDING, rest) if wish.kind == "sorted" else None
    if cue:
        wish.kind = "sorted_descending"
        wish.span = (wish.span[0], max(wish.span[1], rest_start + cue.end()))
    away = re.match(r"\s*,?\s*(?:going |running |getting bigger |getting larger )?(?:away from "
                    r"(?:me|us)|back from (?:me|us)|(?:from )?(?:the )?front to (?:the )?back)\b",
                    rest) if wish.kind in ("sorted", "sorted_descending") else None
    if away:  # 'order them by size going away from me': front to back, the smallest nearest
        wish.kind, wish.detail = "sequence", {"axis": "depth", "reverse": False,
                                              "first": "smallest" if wish.kind == "sorted"
                                              else "largest", "start": "front"}
        wish.span = (wish.span[0], max(wish.span[1], rest_start + away.end()))
    if wish.kind == "sequence" and "first" in wish.detail:  # 'from the smallest at the front'
        small = wish.detail.pop("first") in ("smallest", "shortest", "narrowest")
        start = wish.detail.pop("start")
        wish.objects = sorted(wish.objects, key=lambda n: sizes.get(n, 0.0), reverse=not small)
        wish.detail.update({"axis": "depth" if start in ("front", "back") else "lateral",
                            "reverse": start in ("back", "right")})
    at_end = re.search(r"\b(?:on|at) (?:one|the|either|each) (?:(?P<s>left|right)(?:[ -]hand)? )?"
                       r"end of\b", wish.text) if wish.kind == "on" else None
    if at_end:  # 'the lamp on one end of the laptop': at that end of it
        wish.kind, wish.targets = "end_of", wish.targets[:1]
        wish.detail = {"side": at_end.group("s")} if at_end.group("s") else {}
    if wish.kind == "on" and len(wish.targets) > 1 and re.search(
            r"\b(?:on|onto|on top of)\b.*\b(?:along with|as well as|together with)\b", wish.text):
        # 'the knife and spoon on the napkin along with the fork': the fork goes there too
        wish.objects += [n for n in wish.targets[1:] if n not in wish.objects]
        wish.targets = wish.targets[:1]
    if wish.kind == "under" and wish.targets:  # 'the napkin under my knife': the knife on it
        wish.detail["under"] = list(wish.objects)  # what was said to go under (see ``under``)
        wish.kind, wish.objects, wish.targets = "on", list(wish.targets), list(wish.objects)
    edge = re.search(r"\b(?:to|at|on|by) the (?:very )?(front|back|left|right|near|far)"
                     r"(?:[ -]hand)? edge\b", wish.text) if wish.kind == "half" else None
    if edge and not wish.negated:  # 'the moisturiser to the front edge': by that edge
        wish.kind, wish.detail = "edge", {"edge": edge.group(1)}
    _flush(wish, rest, rest_start)
    if wish.kind in ("next", "left", "right", "front", "behind") and re.search(
            r"\b(?:snug|snugly|hard up|butted|butting|cosied|cozied|nestled|snuggled|right up|"
            r"flush|tight|tightly|touching)\b", wish.text):  # 'hard up against it': snug
        wish.detail["snug"] = "yes"
    if wish.kind == "on" and len(wish.objects) == 1 and len(wish.targets) > 1 and len(
            {kind_of(n) for n in wish.targets}) == 1 and re.search(
                r"\b(?:stack|pile|heap)s?\b", wish.text):  # 'on top of the magazine pile':
        wish.targets = sorted(wish.targets, key=natural_key)[-1:]  # on its top one
    if wish.kind == "end_of" and ("pside" in wish.detail or "side" in wish.detail):
        side = wish.detail.pop("pside", None) or wish.detail.pop("side")
        wish.detail["side"] = {"front": "near", "back": "far"}.get(side, side)
    if wish.kind == "end_from":  # 'at the opposite end of the desk from the mouse'
        wish.kind, wish.detail["from"] = "end", "opposite"
    if wish.kind == "half" and wish.detail.get("half") in ("across", "up"):  # 'halfway across'
        wish.detail["half"] = "back"
    if wish.kind == "half" and wish.detail.get("degree"):  # 'well back': by that edge
        wish.detail["far"] = "very"
    if wish.kind == "half" and re.search(r"(?:front|back)(?: and |-and-|[ -])cent(?:re|er)|"
                                         r"cent(?:re|er)[ -](?:front|back)", wish.text):
        wish.detail["half"] = wish.detail.pop("fb", None) or wish.detail.get("half")
        wish.detail.update({"far": "at", "centred": "yes"})  # 'front and centre'
    if wish.kind == "half" and re.search(r"\b(?:at|near|by) the (?:very )?(?:back|front|rear)"
                                         r"\b(?! half)", wish.text):
        wish.detail.setdefault("far", "at")  # 'at the back of the desk': along the back
    if wish.kind == "shift":  # which way from where it would stand
        said = wish.detail.pop("shift", "")
        lr = wish.detail.pop("shift_lr", None) or wish.detail.pop("shift_bare", None) or \
            wish.detail.pop("moved_lr", None)
        mid = wish.detail.pop("shift_mid", None)
        wish.detail["dir"] = lr or ("centre" if mid else "closer" if re.search(
            r"closer|nearer|toward", said) else "away" if re.search(r"back|away", said)
            else "forward")
        if wish.detail.get("degree") and wish.detail["dir"] == "closer" and re.search(
                r"\b(?:me|us)\b", said):  # 'much closer to me': right by me, within reach
            wish.kind = "reach"
            wish.detail = {"much": "closer"}
    if wish.kind == "my_side":  # 'on the side of the table close to me': the speaker's half
        wish.kind, wish.detail["half"], wish.detail["mine"] = "half", "front", "yes"
    if wish.kind == "half_other" and wish.detail.pop("mine", None):  # 'back from my side'
        wish.detail["half"] = "front"
    if wish.kind == "clock":  # 'my glass at 10 o'clock from the plate'
        hour = wish.detail.get("hour", "12")
        words = ["twelve", "one", "two", "three", "four", "five", "six", "seven", "eight",
                 "nine", "ten", "eleven"]
        wish.detail["hour"] = int(hour) % 12 if hour.isdigit() else words.index(hour)
    if wish.kind == "between" and (wish.detail.get("halfway") or wish.detail.pop(
            "halfway_from", None)):  # 'exactly halfway between', 'half way from X to Y'
        wish.detail["halfway"] = "yes"
    if wish.kind == "centre" and (wish.detail.get("mid_lr") or wish.detail.get("mid_fb")):
        wish.detail["only"] = "across" if wish.detail.pop("mid_lr", None) else "depth"
        wish.detail.pop("mid_fb", None)  # 'in the middle left to right': the middle across
    if wish.kind == "edge" and wish.detail.get("edge2"):  # 'with their fronts right on the
        wish.detail["edge"] = wish.detail.pop("edge2")  # front edge': on it, touching
        wish.detail.pop("part", None)
        wish.detail["flush"] = "yes"
    if wish.kind == "edge" and wish.detail.pop("whose", None):  # 'her edge of the table':
        wish.people = ["other"]  # the edge at that person's seat
    if wish.kind == "their_side":  # 'on my guest's right': that person's right
        whose = wish.detail.pop("whose", None) or wish.detail.pop("pron", "")
        wish.detail["lr"] = wish.detail.pop("lr", None) or wish.detail.pop("lr2", "right")
        wish.people = ["child" if re.fullmatch(r"kid|child|son|daughter|baby|toddler|boy|girl",
                                               whose) else "other"]
    if wish.negated:
        opposite = NEGATED.get(wish.kind)
        if wish.kind == "half" and wish.detail.get("far"):  # 'not at the front edge': out of
            opposite = None  # that outer band (judged), not the whole other half
        if wish.detail.pop("contrast", None):
            opposite = None
        if wish.kind in ("left", "right") and re.match(r"(?:anything|everything|any ?thing)\b",
                                                      wish.text):
            opposite = None  # 'not anything to the left of my plate': that stretch kept clear
            # (judged), not everything moved to its right
        wish.detail["asked"] = wish.kind
        if wish.kind == "stack" and not wish.targets:  # 'not in a pile': none on another
            wish.targets = list(wish.objects)
        wish.kind = opposite if opposite else "unsupported_negation"
    if wish.kind == "centre":  # the biggest at the centre, the rest around it
        wish.objects = sorted(wish.objects, key=lambda n: -sizes.get(n, 0.0))
    if wish.kind in ("sorted", "sorted_descending"):
        wish.objects = sorted(wish.objects, key=lambda n: sizes.get(n, 0.0),
                              reverse=wish.kind == "sorted_descending")
    return wish
