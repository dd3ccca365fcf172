"""Edges made even: "so its far side is level with the far edge of the plate", "until its
left end is flush with the left side of the pile", "their top ends even with the top of the
plate's rim", "the front edges of the two lined up".

A side of one thing said level, even, flush or lined up with the same side of another is an
``even`` wish: the objects' outer sides that way (as the speaker sees it) at one line with the
target's. The two sides name one direction even when the words differ ("its near end even
with the front edge of the palette"), so one ``side`` says it. The library has no relation for
it; it is judged on the layout (``setitup.wishes``) and pulled by a grounding term.
"""

from __future__ import annotations

import re

from setitup.planning.grammar import Group, Wish

#: Side words, as the speaker sees them, and the direction each names.
SIDES = {"left": "left", "right": "right", "front": "front", "near": "front",
         "nearer": "front", "bottom": "front", "back": "back", "far": "back", "further": "back",
         "farther": "back", "top": "back", "rear": "back"}
_SIDE = r"(?P<{n}>left|right|front|near|nearer|bottom|back|far|further|farther|top|rear)"
_PART = r"(?:[ -]hand)?(?: (?:side|end|edge|face|rim|tip|corner)s?)"
#: Said to be at one line: 'is level with', 'lines up with', 'are even with', 'flush with'.
_EVEN = (r"(?:(?:is|are|'s|'re|sits?|be|comes?|come|gets?|stays?|ends? up)\s+)?(?:(?:exactly|"
         r"dead|perfectly|nicely|neatly|all|just|right)\s+)?(?:level|even|flush|in line|lined "
         r"up|aligned|square|line up|lines up|lining up)")
#: A side of one thing at one line with a side of another: 'its far side is level with the
#: far edge of the plate', 'the brush's near end even with the palette's front edge'.
_WITH = (r"\b(?:(?P<poss>its|their|his|her)\s+|(?:the|my|our)\s+(?P<owner>[a-z]+(?: [a-z]+)?)"
         r"'s\s+|(?:the\s+)?)" + _SIDE.format(n="s") + _PART + r"\s+(?:\w+\s+){0,2}?" + _EVEN
         + r"\s+with\s+(?:the\s+)?(?:(?:" + _SIDE.format(n="s2") + _PART + r"|top|front|back|"
         r"edge|side)\s+of\s+)?")
#: A side of each of two things at one line, said without 'with': 'the front edges of the two
#: lined up', 'their right ends even', 'edges flush'.
_BOTH = (r"\b(?:(?:the|their)\s+)?" + _SIDE.format(n="s") + r"(?:[ -]hand)? (?:sides|ends|edges|"
         r"faces|rims)(?:\s+of\s+(?:the\s+two|both|them|the\s+pair)(?:\s+of\s+them)?)?\s+"
         + _EVEN + r"\b")


def read_evens(t: str, groups: list[Group], earlier: list[Wish]) -> list[Wish]:
    """The ``even`` wishes of ``t``: each side said at one line with another thing's, on the
    thing whose side it is (the owner named, else the thing spoken of last in the sentence
    before it) against the thing named after 'with' (or, said of two things, the last wish's
    pair)."""
    out: list[Wish] = []
    for m in re.finditer(_WITH, t):
        target = next((g for g in groups if g.start >= m.end() - 1 and g.start <= m.end() + 40
                       and g.objects), None)
        if target is None:
            continue
        owner = _owner(t, m, groups, target)
        if owner is None:
            continue
        objects = [n for n in owner.objects if n not in target.objects]
        if not objects:
            continue
        end = target.end
        after = re.match(r"'s\s+(?:(?:" + _SIDE.format(n="s3") + r")" + _PART + r"|rim|edge|"
                         r"side|end)", t[end:])
        if after:  # 'with the top of the plate's rim', 'with the palette's front edge'
            end += after.end()
        start = _start(t, m.start(), owner, earlier)
        out.append(Wish("even", objects, t[start:end].strip(), (start, end),
                        targets=list(target.objects)[:1],
                        detail={"side": SIDES[m.group("s")]}))
    for m in re.finditer(_BOTH, t):
        if any(w.span[0] <= m.start() < w.span[1] for w in out):
            continue
        pair = _pair(t, m.start(), groups, [*earlier, *out])
        if pair is None:
            continue
        objects, target = pair
        out.append(Wish("even", objects, m.group(0).strip(), m.span(), targets=[target],
                        detail={"side": SIDES[m.group("s")]}))
    return out


def _start(t: str, at: int, owner: Group, earlier: list[Wish]) -> int:
    """Where the words of an even wish start: at the thing whose side it is, with the move
    that brings it there ('could *the laptop slide over until* its right side lines up'),
    unless another wish holds those words ('slide *it back* so its near end ...': from
    'so'); else at the side said."""
    between = t[owner.end:at]
    joined = re.fullmatch(r"(?:\s+[a-z']+){0,4}?\s+(?:until|till|so that|so|such that)\s+",
                          between)
    if joined and owner.start < at and not any(w.span[0] <= owner.start < w.span[1]
                                               or owner.end <= w.span[0] < at
                                               for w in earlier):
        return owner.start
    said = re.search(r"\b(?:until|till|so that|so|such that)\s+$", t[:at])
    return said.start() if said else at


def _owner(t: str, m: re.Match, groups: list[Group], target: Group) -> Group | None:
    """The thing whose side a match names: the one in 'the brush's', else for 'its' / 'their'
    / no owner the last thing named before it in its sentence ('could the laptop slide over
    until its right side lines up ...': the laptop)."""
    if m.group("owner"):
        inside = [g for g in groups if m.start() <= g.start < m.start("s")]
        return inside[0] if inside else None
    sentence = max(t.rfind(c, 0, m.start()) for c in ".!?") + 1
    before = [g for g in groups if sentence <= g.start and g.end <= m.start() and g.objects
              and set(g.objects) != set(target.objects)]
    return before[-1] if before else None


def _pair(t: str, at: int, groups: list[Group], earlier: list[Wish]
          ) -> tuple[list[str], str] | None:
    """The two things a side said of both belongs to: the last wish before it in the sentence
    with a target (its objects even with that target), else the two last things named."""
    sentence = max(t.rfind(c, 0, at) for c in ".!?") + 1
    wish = next((w for w in reversed(earlier) if sentence <= w.span[0] < at and w.targets
                 and w.kind != "even"), None)
    if wish is not None:
        return list(wish.objects), wish.targets[0]
    named = [g for g in groups if sentence <= g.start and g.end <= at and g.objects]
    if len(named) >= 2 and not set(named[-2].objects) & set(named[-1].objects):
        return list(named[-2].objects), named[-1].objects[0]
    return None
