"""One objective geometric check per kinds4 request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``.  The
checks use only the unambiguous primitives of the shared layout API:
``s.W, s.D, s.x, s.y, s.ext, s.gap, s.names, s.xy`` and the object names in
``s.o``.  The word-predicates are defined HERE, below, so that this docstring
is exactly what is checked, whatever thresholds the shared runner gives its
own helpers.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "front" is the speaker's edge
and "left/right" are as the seated speaker sees them (the table's).
Positions are object centres; extents are the axis-aligned footprint
``s.ext(n)`` = (xmin, xmax, ymin, ymax); a "gap" is the shortest distance
between two footprints (0 when they touch or overlap); an "overlap" is the
area shared by two axis-aligned footprints, computed from ``s.ext``.  On a
3-unit table of about 1.4 m, 0.1 is about 4.5 cm.

Words -> geometry (thresholds a careful human would accept):
  Superlatives among everything on the table (kind 1): "furthest back of
  anything", "nothing further left than X", "the rightmost thing", "closer
  to the front edge than anything else": for EVERY other object on the
  table, X's centre is strictly beyond that object's centre in that
  direction, and X's footprint edge on that side is not short of that
  object's edge on the same side by more than 0.02 (nothing sticks out
  past it).  Back = larger y, front = smaller y, left = smaller x, right =
  larger x.
  level with B (for "left of" / "right of"):  A's y-range overlaps B's
                            y-range widened by 0.25 either way
  A left of B / A right of B:  A's footprint lies left (right) of B's, with a
                            0.05 tolerance (xmax(A) <= xmin(B) + 0.05), and A
                            is level with B
  left side / left-hand side:  centre x <= W/2 - 0.15
  at the front (of the table):  centre y < D/3 (the near third)
  Quantifiers (kind 2): "every / all / both" members of the named group
  meet the place; the groups: cutlery = fork, knife, spoon; both screens =
  the monitor and the laptop; all of the magazines = magazine_1..4; all my
  skincare = moisturiser, cleanser, serum.
  In line (kind 3): A and B are "in line" front to back when their x-ranges
  overlap by at least half the narrower one's width.
    directly across the table from one another:  in line, and on opposite
                            halves of the table (one centre y < D/2, the
                            other y > D/2)
    A straight behind B / one behind the other:  in line, and A's
                            footprint starts at or beyond B's far edge,
                            ymin(A) >= ymax(B) - 0.05 (for "one behind the
                            other" either way round)
    A directly in front of B:  in line, and ymax(A) <= ymin(B) + 0.05
  Piles (kind 4): A and B are "in one pile" (stacked, one on top of the
  other) when their footprints overlap by at least half the smaller
  footprint's area and the smaller one's centre lies inside the larger's
  footprint (which one is on top is not seen from above).  Piles are the
  connected groups of that relation.
    stack the two plates / the keyboard on the laptop / the palette on the
    jewellery box:          the two are in one pile
    two little piles of the magazines, two apiece:  the magazines make
                            exactly two piles of two, and the two piles do
                            not overlap at all
  Orders (kind 5): a listed order "from left to right: A, B, C" (or "going
  left to right") means the centres' x increase in the listed order, each at
  least 0.05 beyond the one before; "in order of size, smallest on the
  left": the same, with the objects sorted by footprint area; "in a queue
  going away from me, tiniest at the front, biggest at the back": the
  centres' y increase by footprint area, each at least 0.05 beyond the one
  before, and each consecutive pair in line (as kind 3).
  Instead of / rather than (kind 6): only the new arrangement is checked:
    just behind the plate:  beyond its far edge (ymin(A) >= ymax(plate) -
                            0.05), the x-ranges overlap, footprint gap <= 0.5
    next to:                footprint gap <= 0.2 (about 9 cm)
    laid out side by side in a row (magazines):  no two overlap by more
                            than 5% of a magazine's area, and their centres'
                            y lie within 0.1 of each other
    both just in front of the palette:  each nearer than its near edge
                            (ymax(A) <= ymin(palette) + 0.05), the x-ranges
                            overlap, footprint gap <= 0.5
  Negated edges and regions (kind 7), read broadly so the layout really
  keeps clear of what the speaker does not want:
    away from the front edge / mustn't go by the right-hand edge:  the
                            footprint at least 0.3 (about 14 cm) from that
                            edge of the table (ymin >= 0.3; W - xmax >= 0.3)
    nowhere near an edge:   the footprint at least 0.3 from all four edges
    not in a corner:        the footprint not within 0.3 of two adjacent
                            edges at once (front-left, front-right,
                            back-left, back-right)
  Between A and B (kind 8): A and B lie apart along one axis (their
  x-ranges do not overlap: the axis is x; else their y-ranges do not
  overlap: the axis is y; else nothing is between them); X is between them
  when X's centre lies strictly inside the open gap between A's and B's
  facing edges along that axis, and X's range along the other axis
  overlaps both A's and B's ranges (level with both, in their line).
Whose object (dining, two diners): the glasses are glass_1 and glass_2; the
plates serving_plate_1 and serving_plate_2 (W9 and W13 name both).
"""
import os
import sys


def _shared_dir():
    """The folder of the shared helpers (see requests.py)."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), "/work/main/benchmarks/requests"):
        if all(os.path.exists(os.path.join(d, f))
               for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds4: no runner.py / family_defaults.py beside this "
                      "folder nor in /work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

import itertools

from family_defaults import checker  # noqa: E402

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / behind / in front
LEVEL_SLACK = 0.25    # "level with B": B's y-range widened by this
EDGE_TOL = 0.02       # superlatives: an edge may fall short by this much
SIDE_MARGIN = 0.15    # left side: x <= W/2 - SIDE_MARGIN
IN_LINE = 0.5         # in line: x-overlap >= IN_LINE * narrower width
PILE = 0.5            # one pile: overlap >= PILE * smaller footprint area
ORDER_GAP = 0.05      # ordered: each centre at least this beyond the last
NEAR_GAP = 0.5        # just behind / just in front: gap at most this
NEXT_TO = 0.2         # next to: footprint gap <= NEXT_TO
ROW_Y = 0.1           # in a row: centres' y within this
ROW_OVERLAP = 0.05    # side by side: overlap <= this share of the area
EDGE_CLEAR = 0.3      # away from an edge: footprint at least this from it
CORNER = 0.3          # in a corner: within this of two adjacent edges


check = checker(CHECKS)  # registers each check below in CHECKS


# --- word-predicates -----------------------------------------------------
def _f(v):
    return f"{v:.2f}"


def _c(s, n, axis):
    return s.x(n) if axis == "x" else s.y(n)


def _rng(s, n, axis):
    x0, x1, y0, y1 = s.ext(n)
    return (x0, x1) if axis == "x" else (y0, y1)


def _len(s, n, axis):
    lo, hi = _rng(s, n, axis)
    return hi - lo


def _ov(s, a, b, axis):
    """Length shared by a's and b's ranges along axis (<= 0: apart)."""
    a0, a1 = _rng(s, a, axis)
    b0, b1 = _rng(s, b, axis)
    return min(a1, b1) - max(a0, b0)


def area(s, n):
    return _len(s, n, "x") * _len(s, n, "y")


def overlap_area(s, a, b):
    return max(0.0, _ov(s, a, b, "x")) * max(0.0, _ov(s, a, b, "y"))


SIDES = {"left": ("x", -1), "right": ("x", +1),
         "front": ("y", -1), "back": ("y", +1)}


def extreme(s, n, side):
    """(ok, why): n is the furthest of everything on the table toward side."""
    axis, sign = SIDES[side]
    def edge(m):
        return _rng(s, m, axis)[1 if sign > 0 else 0]
    cn, en = _c(s, n, axis), edge(n)
    bad = [m for m in s.o if m != n
           and not (sign * (cn - _c(s, m, axis)) > 0
                    and sign * (en - edge(m)) >= -EDGE_TOL)]
    if bad:
        m = bad[0]
        return False, (f"{m} is as far {side} or further (centre "
                       f"{_f(_c(s, m, axis))} vs {_f(cn)}, edge "
                       f"{_f(edge(m))} vs {_f(en)})")
    return True, f"furthest {side} of all ({axis} {_f(cn)}, edge {_f(en)})"


def level(s, a, b):
    _, _, ay0, ay1 = s.ext(a)
    _, _, by0, by1 = s.ext(b)
    return ay0 < by1 + LEVEL_SLACK and by0 - LEVEL_SLACK < ay1


def left_of(s, a, b):
    return s.ext(a)[1] <= s.ext(b)[0] + TOL and level(s, a, b)


def right_of(s, a, b):
    return s.ext(a)[0] >= s.ext(b)[1] - TOL and level(s, a, b)


def left_side(s, n):
    return s.x(n) <= s.W / 2 - SIDE_MARGIN


def at_front(s, n):
    return s.y(n) < s.D / 3


def in_line(s, a, b):
    """Front to back in one line: x-ranges overlap by >= half the narrower."""
    narrow = min(_len(s, a, "x"), _len(s, b, "x"))
    return _ov(s, a, b, "x") >= IN_LINE * narrow


def behind(s, a, b):
    """a straight behind b: in line, a's footprint beyond b's far edge."""
    return in_line(s, a, b) and s.ext(a)[2] >= s.ext(b)[3] - TOL


def in_front(s, a, b):
    """a directly in front of b: in line, a's footprint short of b's near
    edge."""
    return in_line(s, a, b) and s.ext(a)[3] <= s.ext(b)[2] + TOL


def just_behind(s, a, b):
    return (s.ext(a)[2] >= s.ext(b)[3] - TOL and _ov(s, a, b, "x") > 0
            and s.gap(a, b) <= NEAR_GAP)


def just_in_front(s, a, b):
    return (s.ext(a)[3] <= s.ext(b)[2] + TOL and _ov(s, a, b, "x") > 0
            and s.gap(a, b) <= NEAR_GAP)


def one_pile(s, a, b):
    """a and b stacked: overlap >= half the smaller's area, the smaller's
    centre inside the larger's footprint."""
    small, big = sorted((a, b), key=lambda n: area(s, n))
    x0, x1, y0, y1 = s.ext(big)
    inside = x0 <= s.x(small) <= x1 and y0 <= s.y(small) <= y1
    return inside and overlap_area(s, a, b) >= PILE * area(s, small)


def piles(s, names):
    """The connected groups of the one-pile relation, as sorted lists."""
    left, out = list(names), []
    while left:
        group, todo = [], [left.pop(0)]
        while todo:
            n = todo.pop()
            group.append(n)
            for m in [m for m in left if one_pile(s, n, m)]:
                left.remove(m)
                todo.append(m)
        out.append(sorted(group))
    return out


def ordered(s, names, axis):
    """Centres increase along axis in this order, each by >= ORDER_GAP."""
    cs = [_c(s, n, axis) for n in names]
    return all(b - a >= ORDER_GAP for a, b in itertools.pairwise(cs))


def by_size(s, names):
    return sorted(names, key=lambda n: area(s, n))


def edge_gaps(s, n):
    """Distances of n's footprint from the table's four edges."""
    x0, x1, y0, y1 = s.ext(n)
    return {"left": x0, "right": s.W - x1, "front": y0, "back": s.D - y1}


def in_corner(s, n):
    """The corner n is tucked into (within CORNER of two adjacent edges), or
    None."""
    g = edge_gaps(s, n)
    for fb in ("front", "back"):
        for lr in ("left", "right"):
            if g[fb] <= CORNER and g[lr] <= CORNER:
                return f"{fb}-{lr}"
    return None


def between(s, n, a, b):
    """(ok, why): n in the gap between a and b, level with both."""
    if _ov(s, a, b, "x") <= 0:
        axis, other = "x", "y"
    elif _ov(s, a, b, "y") <= 0:
        axis, other = "y", "x"
    else:
        return False, f"{a} and {b} overlap: no gap between them"
    lo_obj, hi_obj = sorted((a, b), key=lambda m: _c(s, m, axis))
    lo, hi = _rng(s, lo_obj, axis)[1], _rng(s, hi_obj, axis)[0]
    c = _c(s, n, axis)
    if not lo < c < hi:
        return False, (f"{n} {axis} {_f(c)} not in the gap {_f(lo)}.."
                       f"{_f(hi)} between {lo_obj} and {hi_obj}")
    off = [m for m in (a, b) if _ov(s, n, m, other) <= 0]
    if off:
        return False, f"{n} not level with {off[0]} along {other}"
    return True, f"{n} {axis} {_f(c)} in the gap {_f(lo)}..{_f(hi)}"


def magazines(s):
    mags = s.names("magazine")
    if not mags:
        raise KeyError("magazine")
    return mags


# ------------------------------------- 1: superlative among everything
@check("W1", "the glass is the furthest back of everything (centre beyond "
             "every other's, far edge not short by > 0.02)")
def _w1(s):
    ok, why = extreme(s, "glass_1", "back")
    return ok, why + "; " + s.xy("glass_1")


@check("W2", "the mug is the furthest left of everything (centre left of "
             "every other's, left edge not short by > 0.02)")
def _w2(s):
    ok, why = extreme(s, "mug", "left")
    return ok, why + "; " + s.xy("mug")


@check("W3", "the remote is the rightmost thing (centre right of every "
             "other's, right edge not short by > 0.02)")
def _w3(s):
    ok, why = extreme(s, "remote_controller", "right")
    return ok, why + "; " + s.xy("remote_controller")


@check("W4", "the small perfume is the nearest the front edge of "
             "everything (centre and near edge)")
def _w4(s):
    ok, why = extreme(s, "perfume_small", "front")
    return ok, why + "; " + s.xy("perfume_small")


# ------------------------------------------ 2: a quantifier over a group
@check("W5", "fork, knife and spoon each left of the plate (footprint left, "
             "level)")
def _w5(s):
    cut = ["fork_1", "knife_1", "spoon_1"]
    bad = [c for c in cut if not left_of(s, c, "serving_plate_1")]
    return not bad, (f"not left: {bad}; " if bad else "") + s.xy(
        "serving_plate_1", *cut)


@check("W6", "both screens (monitor, laptop) on the left-hand side (x <= "
             "W/2 - 0.15)")
def _w6(s):
    scr = ["monitor", "laptop"]
    return all(left_side(s, n) for n in scr), s.xy(*scr)


@check("W7", "every magazine at the front (centre y < D/3)")
def _w7(s):
    mags = magazines(s)
    return all(at_front(s, m) for m in mags), s.xy(*mags)


@check("W8", "moisturiser, cleanser and serum each right of the mirror "
             "(footprint right, level)")
def _w8(s):
    sk = ["moisturiser", "cleanser", "serum"]
    bad = [n for n in sk if not right_of(s, n, "mirror")]
    return not bad, (f"not right: {bad}; " if bad else "") + s.xy(
        "mirror", *sk)


# ----------------------------- 3: directly across / in line / one behind
@check("W9", "the two glasses directly across: in line (x-overlap >= half "
             "the narrower), on opposite halves (y < D/2 and y > D/2)")
def _w9(s):
    a, b = "glass_1", "glass_2"
    opp = (s.y(a) < s.D / 2) != (s.y(b) < s.D / 2)
    return in_line(s, a, b) and opp, (
        f"x-overlap {_f(_ov(s, a, b, 'x'))}; " + s.xy(a, b))


@check("W10", "the mug straight behind the mouse: in line, ymin(mug) >= "
              "ymax(mouse) - 0.05")
def _w10(s):
    return behind(s, "mug", "mouse"), (
        f"x-overlap {_f(_ov(s, 'mug', 'mouse', 'x'))}; "
        + s.xy("mug", "mouse"))


@check("W11", "the candles one behind the other: in line, one's footprint "
              "beyond the other's far edge")
def _w11(s):
    a, b = "candle_1", "candle_2"
    ok = behind(s, a, b) or behind(s, b, a)
    return ok, f"x-overlap {_f(_ov(s, a, b, 'x'))}; " + s.xy(a, b)


@check("W12", "the jewellery box directly in front of the mirror: in line, "
              "ymax(box) <= ymin(mirror) + 0.05")
def _w12(s):
    a, b = "jewellery_box", "mirror"
    return in_front(s, a, b), f"x-overlap {_f(_ov(s, a, b, 'x'))}; " + s.xy(
        a, b)


# --------------------------------------------------- 4: piles and stacks
def _pile_msg(s, a, b):
    ov = overlap_area(s, a, b)
    small = min(area(s, a), area(s, b))
    return f"overlap {ov / small:.0%} of the smaller; " + s.xy(a, b)


@check("W13", "the two plates in one pile (overlap >= half the smaller, its "
              "centre inside the other)")
def _w13(s):
    a, b = "serving_plate_1", "serving_plate_2"
    return one_pile(s, a, b), _pile_msg(s, a, b)


@check("W14", "the keyboard and the laptop in one pile (overlap >= half the "
              "smaller, its centre inside the other)")
def _w14(s):
    return one_pile(s, "keyboard", "laptop"), _pile_msg(s, "keyboard",
                                                        "laptop")


@check("W15", "the magazines make exactly two piles of two, the piles not "
              "overlapping")
def _w15(s):
    mags = magazines(s)
    ps = piles(s, mags)
    ok = len(mags) == 4 and sorted(map(len, ps)) == [2, 2]
    if ok:
        ok = all(overlap_area(s, a, b) <= 1e-9
                 for a in ps[0] for b in ps[1])
    return ok, f"piles {ps}; " + s.xy(*mags)


@check("W16", "the palette and the jewellery box in one pile (overlap >= "
              "half the palette, its centre on the box)")
def _w16(s):
    return one_pile(s, "palette", "jewellery_box"), _pile_msg(
        s, "palette", "jewellery_box")


# ---------------------------------------- 5: an order, listed or by size
@check("W17", "left to right glass, spoon, knife: centres' x increasing, "
              "each >= 0.05 beyond the last")
def _w17(s):
    ns = ["glass_1", "spoon_1", "knife_1"]
    return ordered(s, ns, "x"), s.xy(*ns)


@check("W18", "mouse, mug, laptop sorted by footprint area, centres' x "
              "increasing with size, each >= 0.05 beyond the last")
def _w18(s):
    ns = by_size(s, ["mouse", "mug", "laptop"])
    return ordered(s, ns, "x"), "by size " + s.xy(*ns)


@check("W19", "left to right remote, vase, keys: centres' x increasing, "
              "each >= 0.05 beyond the last")
def _w19(s):
    ns = ["remote_controller", "vase", "keys"]
    return ordered(s, ns, "x"), s.xy(*ns)


@check("W20", "the perfumes front to back by size (y increasing, each >= "
              "0.05 beyond the last), each consecutive pair in line")
def _w20(s):
    ns = by_size(s, ["perfume_small", "perfume_medium", "perfume_large"])
    lined = all(in_line(s, a, b) for a, b in itertools.pairwise(ns))
    return ordered(s, ns, "y") and lined, f"in line {lined}; " + s.xy(*ns)


# ------------------------------------------- 6: instead of / rather than
@check("W21", "the glass just behind the plate: beyond its far edge, "
              "x-ranges overlap, gap <= 0.5")
def _w21(s):
    a, b = "glass_1", "serving_plate_1"
    return just_behind(s, a, b), f"gap {_f(s.gap(a, b))}; " + s.xy(a, b)


@check("W22", "the lamp next to the mug (footprint gap <= 0.2)")
def _w22(s):
    g = s.gap("lamp", "mug")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("lamp", "mug")


@check("W23", "the magazines side by side in a row: no two overlapping by "
              "> 5%, centres' y within 0.1")
def _w23(s):
    mags = magazines(s)
    worst = max((overlap_area(s, a, b) / min(area(s, a), area(s, b))
                 for i, a in enumerate(mags) for b in mags[i + 1:]),
                default=0.0)
    ys = [s.y(m) for m in mags]
    ok = worst <= ROW_OVERLAP and max(ys) - min(ys) <= ROW_Y
    return ok, (f"largest overlap {worst:.0%}, y span "
                f"{_f(max(ys) - min(ys))}; " + s.xy(*mags))


@check("W24", "the lipstick and the makeup brush both just in front of the "
              "palette: short of its near edge, x-ranges overlap, gap <= "
              "0.5")
def _w24(s):
    its = ["lipstick", "makeup_brush"]
    bad = [n for n in its if not just_in_front(s, n, "palette")]
    return not bad, (f"not in front: {bad}; " if bad else "") + s.xy(
        "palette", *its)


# ------------------------------------- 7: a negated edge or region
@check("W25", "the glass's footprint at least 0.3 from the front edge "
              "(ymin >= 0.3)")
def _w25(s):
    g = edge_gaps(s, "glass_1")["front"]
    return g >= EDGE_CLEAR, f"from the front edge {_f(g)}; " + s.xy(
        "glass_1")


@check("W26", "the mug's footprint at least 0.3 from the right edge (W - "
              "xmax >= 0.3)")
def _w26(s):
    g = edge_gaps(s, "mug")["right"]
    return g >= EDGE_CLEAR, f"from the right edge {_f(g)}; " + s.xy("mug")


@check("W27", "every magazine's footprint at least 0.3 from all four "
              "edges")
def _w27(s):
    mags = magazines(s)
    near = {m: min(edge_gaps(s, m).values()) for m in mags}
    worst = min(near.values())
    return worst >= EDGE_CLEAR, f"nearest edge {_f(worst)}; " + s.xy(*mags)


@check("W28", "the jewellery box not in a corner (not within 0.3 of two "
              "adjacent edges)")
def _w28(s):
    c = in_corner(s, "jewellery_box")
    g = edge_gaps(s, "jewellery_box")
    return c is None, (f"corner {c}; edges "
                       + ", ".join(f"{k} {_f(v)}" for k, v in g.items())
                       + "; " + s.xy("jewellery_box"))


# --------------------------------------- 8: between two named objects
@check("W29", "the glass between the knife and the spoon: centre in their "
              "gap, level with both")
def _w29(s):
    ok, why = between(s, "glass_1", "knife_1", "spoon_1")
    return ok, why + "; " + s.xy("knife_1", "glass_1", "spoon_1")


@check("W30", "the lamp between the laptop and the mug: centre in their "
              "gap, level with both")
def _w30(s):
    ok, why = between(s, "lamp", "laptop", "mug")
    return ok, why + "; " + s.xy("laptop", "lamp", "mug")


@check("W31", "the remote between the tray and the vase: centre in their "
              "gap, in their line")
def _w31(s):
    ok, why = between(s, "remote_controller", "tray", "vase")
    return ok, why + "; " + s.xy("tray", "remote_controller", "vase")


@check("W32", "the lipstick between the jewellery box and the palette: "
              "centre in their gap, level with both")
def _w32(s):
    ok, why = between(s, "lipstick", "jewellery_box", "palette")
    return ok, why + "; " + s.xy("jewellery_box", "lipstick", "palette")
