"""One objective geometric check per kinds14 request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``, and
judges the WHOLE wish: every part of it must hold.  The checks use only the
primitives of the shared layout API: ``s.W, s.D, s.x, s.y, s.ext, s.gap,
s.share, s.names, s.xy`` and the objects in ``s.o``.  The word-predicates
are defined HERE, below, so that this docstring is exactly what is checked,
whatever thresholds the shared runner gives its own helpers.  A missing
object fails the check (``KeyError`` -> ``(False, "missing object ...")``,
family_defaults.checker) instead of raising.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, SEAT = (W/2, 0), facing +y; "front", "my edge",
"towards me" are towards y = 0, "the back", "far" towards y = D, and
"left/right" are as the seated speaker sees them.  At the dining table the
one diner of DINING_ONE sits there too ("his edge", "where I sit"); with
DINING_TWO (kinds 5 and 8) the speaker's setting is the objects named *_1
(the setting at the front in the recorded default) and the other diner's
("hers", "my sister's") the objects named *_2, across at the back.
Positions are object centres; extents are the axis-aligned footprint
``s.ext(n)`` = (xmin, xmax, ymin, ymax); a "gap" is the shortest distance
between two footprints (0 when they touch or overlap); a "share" is the part
of one footprint lying over another's; the distance of a footprint from a
point is the shortest distance from the point to the footprint rectangle (0
when the point is inside it).

Scale (as kinds9 to kinds13): the 3-unit table is taken as about 1.4 m, so
1 unit is about 46.7 cm and 1 cm is 3/140 = 0.0214 units (``cm``); an inch
is 2.54 cm, a foot 30.48 cm; a hand's width is taken as 8 cm (0.171 units,
a smallish hand, the reading fairer to the planner), and the hand-made
layout keeps a 10 cm hand's width too (selftest ``STRICT``).  Every stated
distance is read at 1.4 m; a stated shift (kind 8) is judged in a band a
quarter of it either way, which covers the 1.5 m reading (1 cm = 0.02
units) as well.

Shared words, for objects A and X:
  A on X's right / left (clear of X on that side): xmin(A) >= xmax(X) -
      SIDE_TOL / xmax(A) <= xmin(X) + SIDE_TOL (SIDE_TOL = 0.03);
  A touching an edge: A's footprint within AGAINST = 0.05 (~2.3 cm) of that
      edge and not over it by more than OVER_TOL = 0.01: the left edge
      -0.01 <= xmin <= 0.05, the right -0.01 <= W - xmax <= 0.05, the front
      -0.01 <= ymin <= 0.05, the back -0.01 <= D - ymax <= 0.05;
  on X / off X / not on anything: share over X >= ON_SMALL = 90 % (small
      things that fit easily), >= ON_CUTLERY = 75 % (cutlery on a plate,
      which it overhangs a little), >= LAID = 50 % (a magazine, longer than
      the tray) / <= OFF_SHARE = 10 % over X / <= 10 % over every other
      object;
  still a pile: each of the things >= PILE = 90 % over each other one.

Words -> geometry (thresholds a careful human would accept):

  Kind 1, pushed to an edge so that it touches it, the edge named by whose
  seat it is or with a pronoun / typo (N1-N4): touching that edge (above),
  plus the other part said:
        the glass meets his edge of the table (the diner sits at the front:
            the front edge) AND on the right of his plate (clear of it on
            its right) (N1)
        the mug touching my side's edge of the desk (the front edge) AND at
            the right end: x > 2W/3 (N2)
        the vase pushed back to the far side, touching it (the back edge),
            AND in the middle left to right: |x - W/2| <= INLINE = 0.15 (N3)
        the hairbrush at her end, touching the edge on her side (she stands
            at the left-hand end: the left edge) (N4)

  Kind 2, wholly on one side of the middle line / in one half (N5-N8): the
  whole footprint beyond the middle line (x = W/2 for left / right, y = D/2
  for front / back), over it by at most LINE_TOL = 0.03:
        the plate entirely left of the join down the middle: xmax <= W/2 +
            0.03 (N5)
        no part of the laptop over the middle line, all on the left: xmax
            <= W/2 + 0.03 (N6)
        the whole vase on the left side of the centre line: xmax <= W/2 +
            0.03 (N7)
        the jewellery box completely in the back half, none forward of
            halfway: ymin >= D/2 - 0.03 (N8)

  Kind 3, a minimum clearance from a point or a seat (N9-N12): every named
  footprint at least the stated distance from the point (1.4 m reading):
        the glass a good 40 cm (0.857) from where I sit, SEAT (N9)
        the lamp 35 cm or more (0.75) from the centre of the desk, (W/2,
            D/2) (N10)
        both candles two feet or more (60.96 cm, 1.306) from where I'm
            sitting, SEAT (N11)
        all three perfumes at least 30 cm (0.643) from the back right
            corner, (W, D) (N12)

  Kind 4, a margin from every edge (N13-N16): every named footprint (every
  object the family sets out, for "every single thing" / "everything") at
  least the stated margin from each of the four edges: min(xmin, W - xmax,
  ymin, D - ymax) >= margin:
        every thing at least 6 inches (15.24 cm, 0.327) in from all four
            edges (N13)
        the mouse and the mug at least 15 cm (0.321) from all the edges
            (N14)
        everything a hand's width (8 cm, 0.171) in from every edge (N15)
        the three perfumes at least 4 inches (10.16 cm, 0.218) from each
            edge (N16)

  Kind 5, halfway / centred between two others, equal gaps (N17-N20): the
  object's gaps to the two within EQUAL = 0.05 of each other, AND the object
  between them: its centre's projection on the line through the two
  others' centres falls strictly between them (0 < t < 1) and the centre is
  within BETWEEN_OFF = 0.25 of that line:
        my glass halfway between my plate and hers (N17)
        the laptop in the middle of the gap between the keyboard and the
            monitor (N18)
        the vase half way from the tray to the magazine pile (the pile: the
            magazine nearest the vase) (N19)
        the watch dead centre between the jewellery box and the palette
            (N20)

  Kind 6, a pile split, topped or moved whole, things on a holder
  (N21-N24):
        the napkin over on the right past the glass (clear of the glass on
            its right) with the fork still lying on it (>= 90 % over it),
            moved together (N21)
        the lamp and the mug both up on the shut laptop (each >= 90 % over
            it), not over each other (<= 10 %) (N22)
        half the magazines onto the tray: exactly two magazines >= 50 %
            over the tray, AND the rest still stacked in the same spot: the
            other two >= 90 % over each other, their mean centre within
            PLACE_TOL = 0.15 of the recorded default pile's (N23)
        the watch and the lipstick both on top of the jewellery box (each
            >= 90 % over it), not on each other (<= 10 %) (N24)

  Kind 7, off (or kept off) a holder and put at an end / edge / corner /
  named place (N25-N28): at most OFF_SHARE = 10 % of the thing over the
  holder (over every other object, for "not on anything"), AND the place:
        the fork off the napkin and resting on the plate (>= 75 % over
            it) (N25)
        the mouse on nothing (<= 10 % over every other object) at the far
            left end against the edge: touching the left edge (N26)
        the keys off the tray, in the front left corner: x <= W/4 AND y <=
            D/4 (N27)
        the lipstick on nothing, alone at the right-hand end touching the
            edge (the right edge) AND midway from front to back: |y - D/2|
            <= HALFWAY = 0.06 D (N28)
  (The study and dressing families set nothing on a holder by default:
  there the off part is one the default already meets, and the place is
  what moves the thing.)

  Kind 8, fronts on an edge and level, or a group shifted while the rest
  stays (N29-N32):
        fronts on the front edge, level with each other: each named
            object's ymin within LEVEL = 0.03 of the front edge (-0.01 <=
            ymin <= 0.03; so level with each other within 0.04): the
            keyboard and the mouse (N30); the palette, the lipstick and the
            makeup brush (N32)
        a group shifted by about d: each moved object's centre displaced
            from its recorded default by d along the direction said, within
            a quarter of d either way ([0.75 d, 1.25 d]), and by at most a
            quarter of d across it; every other object unmoved, its centre
            within STAY = 0.1 of its recorded default:
              my whole setting (the *_1 objects) about a foot (0.653) to the
                  left, my sister's (the *_2 objects) exactly as it is (N29)
              the vase and the two candles back by about 20 cm (0.429), all
                  three together, everything else where it is (N31)
"""
import math
import os
import sys


def _shared_dir():
    """The folder of the shared helpers (see requests.py)."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds14: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DEFAULTS, DINING_ONE,  # noqa: E402
                             DINING_TWO, checker)

CHECKS = {}
# id -> [(function(s) -> a number the wish bounds, "max" | "min", the bound,
# label)]: for selftest's margins (the default on the wrong side of each by
# 0.1 or more).  Parts the default already meets are not listed.
MEASURES = {}


def cm(v):
    """Centimetres in table units at the 1.4 m reading."""
    return v * 3 / 140


INCH = 2.54          # cm
FOOT = 30.48         # cm
HAND = 8.0           # cm, a hand's width (the fairer reading)
HAND_STRICT = 10.0   # cm, the larger hand the hand-made layout keeps too

AGAINST = 0.05       # touching an edge: footprint within this of it
OVER_TOL = 0.01      # ... and not over it by more than this
SIDE_TOL = 0.03      # on X's side: clear of it
INLINE = 0.15        # kind 1: in the middle left to right
LINE_TOL = 0.03      # kind 2: over the middle line by at most this
EQUAL = 0.05         # kind 5: the two gaps equal within this
BETWEEN_OFF = 0.25   # kind 5: the centre within this of the line
OFF_SHARE = 0.1      # off a holder / not over another
ON_SMALL = 0.9       # small things on a holder
ON_CUTLERY = 0.75    # cutlery on a plate
LAID = 0.5           # a magazine on the tray
PILE = 0.9           # still a pile
PLACE_TOL = 0.15     # kind 6: the pile in the same spot
HALFWAY = 0.06       # kind 7: midway front to back, share of the depth
LEVEL = 0.03         # kind 8: front on the front edge
SHIFT_TOL = 0.25     # kind 8: a quarter of the stated shift either way
STAY = 0.1           # kind 8: the others unmoved

check = checker(CHECKS)  # registers each check below in CHECKS


def measure(rid, way, bound, label):
    def deco(fn):
        MEASURES.setdefault(rid, []).append((fn, way, bound, label))
        return fn
    return deco


# --- word-predicates -----------------------------------------------------
def _f(v):
    return f"{v:.2f}"


def need(s, *ns):
    for n in ns:
        if n not in s.o:
            raise KeyError(n)


def every(s, prefix, n):
    """The n objects named prefix*; fewer is a missing object."""
    ns = s.names(prefix)
    if len(ns) < n:
        raise KeyError(f"{prefix} ({len(ns)} of {n})")
    return ns


def seat(s):
    return (s.W / 2, 0.0)


def edge_dist(s, n, edge):
    """How far n's footprint is from the table's `edge` (negative: over
    it)."""
    x0, x1, y0, y1 = s.ext(n)
    return {"left": x0, "right": s.W - x1, "front": y0,
            "back": s.D - y1}[edge]


def touching(s, n, edge, most=AGAINST):
    v = edge_dist(s, n, edge)
    return -OVER_TOL <= v <= most, f"{n} {_f(v)} from the {edge} edge"


def right_of(s, a, x):
    return s.ext(a)[0] >= s.ext(x)[1] - SIDE_TOL


def margin(s, n):
    """The least distance of n's footprint from the four edges."""
    return min(edge_dist(s, n, e) for e in ("left", "right", "front", "back"))


def point_dist(s, n, px, py):
    """The shortest distance from (px, py) to n's footprint (0 inside)."""
    x0, x1, y0, y1 = s.ext(n)
    dx = max(x0 - px, 0.0, px - x1)
    dy = max(y0 - py, 0.0, py - y1)
    return math.hypot(dx, dy)


def over_line(s, n, side):
    """How far n's footprint reaches past the middle line from `side`
    ('left', 'right', 'front', 'back' half; negative: short of it)."""
    x0, x1, y0, y1 = s.ext(n)
    return {"left": x1 - s.W / 2, "right": s.W / 2 - x0,
            "front": y1 - s.D / 2, "back": s.D / 2 - y0}[side]


def most_over(s, a, others):
    """The largest share of a over any of others (0 with none)."""
    return max((s.share(a, b) for b in others), default=0.0)


def on_nothing(s, a):
    """(largest share of a over any other object, that object)."""
    best = (0.0, "-")
    for b in s.o:
        if b != a:
            best = max(best, (s.share(a, b), b))
    return best


def piled(s, ns):
    """(ok, least pairwise share): ns still one pile."""
    least = min((min(s.share(a, b), s.share(b, a))
                 for i, a in enumerate(ns) for b in ns[i + 1:]), default=1.0)
    return least >= PILE, least


def between(s, a, p, q):
    """(t, off): the projection parameter of a's centre on the line from p's
    centre to q's, and the centre's distance from that line."""
    px, py, qx, qy = s.x(p), s.y(p), s.x(q), s.y(q)
    vx, vy = qx - px, qy - py
    L2 = vx * vx + vy * vy
    ax, ay = s.x(a) - px, s.y(a) - py
    if L2 < 1e-12:
        return -1.0, math.hypot(ax, ay)
    t = (ax * vx + ay * vy) / L2
    off = abs(ax * vy - ay * vx) / math.sqrt(L2)
    return t, off


def midway(s, a, p, q):
    """(ok, |gap to p - gap to q|, words)."""
    need(s, a, p, q)
    gp, gq = s.gap(a, p), s.gap(a, q)
    t, off = between(s, a, p, q)
    d = abs(gp - gq)
    ok = d <= EQUAL and 0.0 < t < 1.0 and off <= BETWEEN_OFF
    return ok, d, (f"gap to {p} {_f(gp)}, to {q} {_f(gq)} (differ by "
                   f"{_f(d)}); along {p}->{q} t {_f(t)}, off the line "
                   f"{_f(off)}; " + s.xy(a, p, q))


def home(key, n):
    return tuple(DEFAULTS[key][1][n][0][:2])


def shifted(s, key, moved, rest, d, direction):
    """(ok, least along-shift, words): each of moved displaced from its
    recorded default by d (within a quarter of d) along direction (a unit
    (dx, dy)), at most a quarter of d across; each of rest within STAY."""
    need(s, *moved, *rest)
    ux, uy = direction
    lo, hi = (1 - SHIFT_TOL) * d, (1 + SHIFT_TOL) * d
    ok, words, least = True, [], float("inf")
    for n in moved:
        hx, hy = home(key, n)
        dx, dy = s.x(n) - hx, s.y(n) - hy
        along = dx * ux + dy * uy
        acr = abs(dx * uy - dy * ux)
        least = min(least, along)
        good = lo <= along <= hi and acr <= SHIFT_TOL * d
        ok &= good
        if not good:
            words.append(f"{n} moved {_f(along)} along, {_f(acr)} across")
    worst = (0.0, "-")
    for n in rest:
        hx, hy = home(key, n)
        worst = max(worst, (math.hypot(s.x(n) - hx, s.y(n) - hy), n))
    ok &= worst[0] <= STAY
    return ok, least, (f"shift band {_f(lo)}..{_f(hi)}; least shift "
                       f"{_f(least)}; " + ("; ".join(words) or "all in band")
                       + f"; most moved of the rest {worst[1]} {_f(worst[0])}")


# ------------------------------------------------ 1: touching an edge
@measure("N1", "max", AGAINST, "glass from the front edge")
def _m1(s):
    return edge_dist(s, "glass_1", "front")


@check("N1", "the glass touching his (the front) edge (-0.01 <= ymin <= 0.05) "
             "AND on the right of his plate (xmin(glass) >= xmax(plate) - "
             "0.03)")
def _c1(s):
    g, p = "glass_1", "serving_plate_1"
    need(s, g, p)
    ok1, w1 = touching(s, g, "front")
    right = right_of(s, g, p)
    return ok1 and right, f"{w1}; right of the plate {right}; " + s.xy(g, p)


@measure("N2", "max", AGAINST, "mug from the front edge")
def _m2(s):
    return edge_dist(s, "mug", "front")


@check("N2", "the mug touching my side's (the front) edge (-0.01 <= ymin <= "
             "0.05) AND at the right end (x > 2W/3)")
def _c2(s):
    need(s, "mug")
    ok1, w1 = touching(s, "mug", "front")
    end = s.x("mug") > 2 * s.W / 3
    return ok1 and end, f"{w1}; at the right end {end}; " + s.xy("mug")


@measure("N3", "max", AGAINST, "vase from the back edge")
def _m3(s):
    return edge_dist(s, "vase", "back")


@check("N3", "the vase touching the far (back) edge (-0.01 <= D - ymax <= "
             "0.05) AND in the middle left to right (|x - W/2| <= 0.15)")
def _c3(s):
    need(s, "vase")
    ok1, w1 = touching(s, "vase", "back")
    dx = abs(s.x("vase") - s.W / 2)
    return ok1 and dx <= INLINE, (f"{w1}; |x - W/2| {_f(dx)}; "
                                  + s.xy("vase"))


@measure("N4", "max", AGAINST, "hairbrush from the left edge")
def _m4(s):
    return edge_dist(s, "hairbrush", "left")


@check("N4", "the hairbrush touching the edge on her side (the left-hand "
             "end): -0.01 <= xmin <= 0.05")
def _c4(s):
    need(s, "hairbrush")
    ok, w = touching(s, "hairbrush", "left")
    return ok, w + "; " + s.xy("hairbrush")


# ------------------------------------------------ 2: wholly in one half
def _half(s, n, side):
    need(s, n)
    v = over_line(s, n, side)
    return v <= LINE_TOL, (f"{n} reaches {_f(v)} past the middle line from "
                           f"the {side} half (at most {_f(LINE_TOL)}); "
                           + s.xy(n))


@measure("N5", "max", LINE_TOL, "plate past the middle line")
def _m5(s):
    return over_line(s, "serving_plate_1", "left")


@check("N5", "the plate entirely left of the join down the middle: xmax <= "
             "W/2 + 0.03")
def _c5(s):
    return _half(s, "serving_plate_1", "left")


@measure("N6", "max", LINE_TOL, "laptop past the middle line")
def _m6(s):
    return over_line(s, "laptop", "left")


@check("N6", "no part of the laptop over the middle line, all on the left: "
             "xmax <= W/2 + 0.03")
def _c6(s):
    return _half(s, "laptop", "left")


@measure("N7", "max", LINE_TOL, "vase past the middle line")
def _m7(s):
    return over_line(s, "vase", "left")


@check("N7", "the whole vase on the left side of the centre line: xmax <= "
             "W/2 + 0.03")
def _c7(s):
    return _half(s, "vase", "left")


@measure("N8", "max", LINE_TOL, "jewellery box forward of halfway")
def _m8(s):
    return over_line(s, "jewellery_box", "back")


@check("N8", "the jewellery box completely in the back half: ymin >= D/2 - "
             "0.03")
def _c8(s):
    return _half(s, "jewellery_box", "back")


# ------------------------------------------------ 3: clear of a point
def _clear(s, names, pt, dist, what):
    need(s, *names)
    ds = {n: point_dist(s, n, *pt) for n in names}
    worst = min(ds, key=ds.get)
    return ds[worst] >= dist, (f"least distance from {what} "
                               f"({_f(pt[0])},{_f(pt[1])}): {worst} "
                               f"{_f(ds[worst])} (at least {_f(dist)}); "
                               + s.xy(*names))


def _least(s, names, pt):
    return min(point_dist(s, n, *pt) for n in names)


PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")
CANDLES = ("candle_1", "candle_2")


@measure("N9", "min", cm(40), "glass from the seat")
def _m9(s):
    return _least(s, ["glass_1"], seat(s))


@check("N9", "the glass at least 40 cm (0.857) from where I sit (W/2, 0)")
def _c9(s):
    return _clear(s, ["glass_1"], seat(s), cm(40), "the seat")


@measure("N10", "min", cm(35), "lamp from the desk's centre")
def _m10(s):
    return _least(s, ["lamp"], (s.W / 2, s.D / 2))


@check("N10", "the lamp 35 cm or more (0.75) from the centre of the desk "
              "(W/2, D/2)")
def _c10(s):
    return _clear(s, ["lamp"], (s.W / 2, s.D / 2), cm(35), "the centre")


@measure("N11", "min", cm(2 * FOOT), "nearer candle from the seat")
def _m11(s):
    return _least(s, CANDLES, seat(s))


@check("N11", "both candles two feet or more (1.306) from where I'm sitting "
              "(W/2, 0)")
def _c11(s):
    return _clear(s, CANDLES, seat(s), cm(2 * FOOT), "the seat")


@measure("N12", "min", cm(30), "nearest perfume from the back right corner")
def _m12(s):
    return _least(s, PERFUMES, (s.W, s.D))


@check("N12", "all three perfumes at least 30 cm (0.643) from the back right "
              "corner (W, D)")
def _c12(s):
    return _clear(s, PERFUMES, (s.W, s.D), cm(30), "the back right corner")


# ------------------------------------------------ 4: a margin from the edges
def _margins(s, names, m):
    need(s, *names)
    ms = {n: margin(s, n) for n in names}
    worst = min(ms, key=ms.get)
    return ms[worst] >= m, (f"least margin {worst} {_f(ms[worst])} (at least "
                            f"{_f(m)}); " + s.xy(*names))


@measure("N13", "min", cm(6 * INCH), "least margin of the setting")
def _m13(s):
    return min(margin(s, n) for n in DINING_ONE)


@check("N13", "every thing at least 6 inches (0.327) in from all four edges")
def _c13(s):
    return _margins(s, DINING_ONE, cm(6 * INCH))


@measure("N14", "min", cm(15), "least margin of the mouse and the mug")
def _m14(s):
    return min(margin(s, n) for n in ("mouse", "mug"))


@check("N14", "the mouse and the mug at least 15 cm (0.321) from all the "
              "edges")
def _c14(s):
    return _margins(s, ["mouse", "mug"], cm(15))


@measure("N15", "min", cm(HAND), "least margin of everything")
def _m15(s):
    return min(margin(s, n) for n in COFFEE)


@check("N15", "everything a hand's width (8 cm, 0.171) in from every edge")
def _c15(s):
    return _margins(s, COFFEE, cm(HAND))


@measure("N16", "min", cm(4 * INCH), "least margin of the perfumes")
def _m16(s):
    return min(margin(s, n) for n in PERFUMES)


@check("N16", "the three perfumes at least 4 inches (0.218) from each edge")
def _c16(s):
    return _margins(s, PERFUMES, cm(4 * INCH))


# ------------------------------------------------ 5: midway between two
def _nearest_mag(s, a):
    ms = every(s, "magazine", 4)
    return min(ms, key=lambda m: s.gap(a, m))


@measure("N17", "max", EQUAL, "glass's gaps to the two plates differ by")
def _m17(s):
    return midway(s, "glass_1", "serving_plate_1", "serving_plate_2")[1]


@check("N17", "my glass halfway between my plate and hers: gaps equal within "
              "0.05, between them (0 < t < 1, within 0.25 of the line)")
def _c17(s):
    ok, _d, w = midway(s, "glass_1", "serving_plate_1", "serving_plate_2")
    return ok, w


@measure("N18", "max", EQUAL, "laptop's gaps to keyboard and monitor differ "
                              "by")
def _m18(s):
    return midway(s, "laptop", "keyboard", "monitor")[1]


@check("N18", "the laptop in the middle of the gap between the keyboard and "
              "the monitor: gaps equal within 0.05, between them")
def _c18(s):
    ok, _d, w = midway(s, "laptop", "keyboard", "monitor")
    return ok, w


@measure("N19", "max", EQUAL, "vase's gaps to the tray and the pile differ "
                              "by")
def _m19(s):
    need(s, "vase")
    return midway(s, "vase", "tray", _nearest_mag(s, "vase"))[1]


@check("N19", "the vase half way from the tray to the magazine pile (its "
              "nearest magazine): gaps equal within 0.05, between them")
def _c19(s):
    need(s, "vase", "tray")
    ok, _d, w = midway(s, "vase", "tray", _nearest_mag(s, "vase"))
    return ok, w


@measure("N20", "max", EQUAL, "watch's gaps to the box and the palette "
                              "differ by")
def _m20(s):
    return midway(s, "watch", "jewellery_box", "palette")[1]


@check("N20", "the watch dead centre between the jewellery box and the "
              "palette: gaps equal within 0.05, between them")
def _c20(s):
    ok, _d, w = midway(s, "watch", "jewellery_box", "palette")
    return ok, w


# ------------------------------------------------ 6: piles and holders
@measure("N21", "max", 0.0, "napkin short of clear on the glass's right")
def _m21(s):
    return (s.ext("glass_1")[1] - SIDE_TOL) - s.ext("napkin_1")[0]


@check("N21", "the napkin over on the right past the glass (xmin(napkin) >= "
              "xmax(glass) - 0.03) with the fork still on it (>= 90 %)")
def _c21(s):
    n, f, g = "napkin_1", "fork_1", "glass_1"
    need(s, n, f, g)
    right = right_of(s, n, g)
    sh = s.share(f, n)
    return right and sh >= ON_SMALL, (f"napkin clear on the glass's right "
                                      f"{right}; fork over the napkin "
                                      f"{sh:.0%}; " + s.xy(n, f, g))


def _both_on(s, a, b, holder):
    need(s, a, b, holder)
    sa, sb = s.share(a, holder), s.share(b, holder)
    over = max(s.share(a, b), s.share(b, a))
    ok = sa >= ON_SMALL and sb >= ON_SMALL and over <= OFF_SHARE
    return ok, (f"over the {holder}: {a} {sa:.0%}, {b} {sb:.0%}; over each "
                f"other {over:.0%}; " + s.xy(a, b, holder))


@measure("N22", "min", ON_SMALL, "lamp's share over the laptop")
def _m22(s):
    return s.share("lamp", "laptop")


@measure("N22", "min", ON_SMALL, "mug's share over the laptop")
def _m22b(s):
    return s.share("mug", "laptop")


@check("N22", "the lamp and the mug both up on the shut laptop (each >= 90 % "
              "over it), not over each other (<= 10 %)")
def _c22(s):
    return _both_on(s, "lamp", "mug", "laptop")


PILE_HOME = home("coffee", "magazine_1")


def _n23(s):
    ms = every(s, "magazine", 4)
    need(s, "tray")
    sh = {m: s.share(m, "tray") for m in ms}
    on = [m for m in ms if sh[m] >= LAID]
    rest = [m for m in ms if m not in on]
    pile_ok, least = piled(s, rest)
    if rest:
        cx = sum(s.x(m) for m in rest) / len(rest)
        cy = sum(s.y(m) for m in rest) / len(rest)
        moved = math.hypot(cx - PILE_HOME[0], cy - PILE_HOME[1])
    else:
        moved = float("inf")
    return sh, on, rest, pile_ok, least, moved


@measure("N23", "min", LAID, "second-largest magazine share over the tray")
def _m23(s):
    sh = sorted(_n23(s)[0].values(), reverse=True)
    return sh[1]


@check("N23", "half the magazines on the tray (exactly two >= 50 % over it) "
              "AND the other two still stacked (>= 90 % over each other) in "
              "the same spot (their centre within 0.15 of the default "
              "pile's)")
def _c23(s):
    sh, on, rest, pile_ok, least, moved = _n23(s)
    ok = len(on) == 2 and pile_ok and moved <= PLACE_TOL
    return ok, ("over the tray: " + ", ".join(f"{m} {v:.0%}" for m, v in
                                               sorted(sh.items()))
                + f"; the rest piled (least share {least:.0%}), moved "
                f"{_f(moved)} from ({PILE_HOME[0]:.2f},{PILE_HOME[1]:.2f})")


@measure("N24", "min", ON_SMALL, "watch's share over the box")
def _m24(s):
    return s.share("watch", "jewellery_box")


@measure("N24", "min", ON_SMALL, "lipstick's share over the box")
def _m24b(s):
    return s.share("lipstick", "jewellery_box")


@check("N24", "the watch and the lipstick both on top of the jewellery box "
              "(each >= 90 % over it), not on each other (<= 10 %)")
def _c24(s):
    return _both_on(s, "watch", "lipstick", "jewellery_box")


# ------------------------------------------------ 7: off a holder, placed
@measure("N25", "max", OFF_SHARE, "fork's share over the napkin")
def _m25(s):
    return s.share("fork_1", "napkin_1")


@measure("N25", "min", ON_CUTLERY, "fork's share over the plate")
def _m25b(s):
    return s.share("fork_1", "serving_plate_1")


@check("N25", "the fork off the napkin (<= 10 % over it) and resting on the "
              "plate (>= 75 % over it)")
def _c25(s):
    f, n, p = "fork_1", "napkin_1", "serving_plate_1"
    need(s, f, n, p)
    sn, sp = s.share(f, n), s.share(f, p)
    return sn <= OFF_SHARE and sp >= ON_CUTLERY, (f"fork over the napkin "
                                                  f"{sn:.0%}, over the "
                                                  f"plate {sp:.0%}; "
                                                  + s.xy(f, n, p))


@measure("N26", "max", AGAINST, "mouse from the left edge")
def _m26(s):
    return edge_dist(s, "mouse", "left")


@check("N26", "the mouse on nothing (<= 10 % over every other object) at "
              "the far left end against the edge (-0.01 <= xmin <= 0.05)")
def _c26(s):
    need(s, "mouse", "laptop", "keyboard")
    sh, on = on_nothing(s, "mouse")
    ok1, w1 = touching(s, "mouse", "left")
    return sh <= OFF_SHARE and ok1, (f"mouse over {on} {sh:.0%}; {w1}; "
                                     + s.xy("mouse"))


@measure("N27", "max", OFF_SHARE, "keys' share over the tray")
def _m27(s):
    return s.share("keys", "tray")


@measure("N27", "max", 0.0, "keys right of the left quarter")
def _m27b(s):
    return s.x("keys") - s.W / 4


@check("N27", "the keys off the tray (<= 10 % over it) in the front left "
              "corner (x <= W/4 AND y <= D/4)")
def _c27(s):
    need(s, "keys", "tray")
    sh = s.share("keys", "tray")
    corner = s.x("keys") <= s.W / 4 and s.y("keys") <= s.D / 4
    return sh <= OFF_SHARE and corner, (f"keys over the tray {sh:.0%}; in "
                                        f"the front left corner {corner}; "
                                        + s.xy("keys"))


@measure("N28", "max", AGAINST, "lipstick from the right edge")
def _m28(s):
    return edge_dist(s, "lipstick", "right")


@measure("N28", "max", HALFWAY * DEFAULTS["dressing"][0][1],
         "lipstick's y off D/2")
def _m28b(s):
    return abs(s.y("lipstick") - s.D / 2)


@check("N28", "the lipstick on nothing (<= 10 % over every other object) at "
              "the right-hand end touching the edge (-0.01 <= W - xmax <= "
              "0.05) AND midway front to back (|y - D/2| <= 0.06 D)")
def _c28(s):
    need(s, "lipstick")
    sh, on = on_nothing(s, "lipstick")
    ok1, w1 = touching(s, "lipstick", "right")
    dy = abs(s.y("lipstick") - s.D / 2)
    ok = sh <= OFF_SHARE and ok1 and dy <= HALFWAY * s.D
    return ok, (f"lipstick over {on} {sh:.0%}; {w1}; |y - D/2| {_f(dy)}; "
                + s.xy("lipstick"))


# ------------------------------------------------ 8: fronts level / a shift
MINE = [n for n in DINING_TWO if n.endswith("_1")]
HERS = [n for n in DINING_TWO if n.endswith("_2")]
GROUP = ["vase", "candle_1", "candle_2"]
STILL = [n for n in COFFEE if n not in GROUP]


@measure("N29", "min", (1 - SHIFT_TOL) * cm(FOOT), "least leftward shift of "
                                                   "my setting")
def _m29(s):
    return shifted(s, "dining_two", MINE, HERS, cm(FOOT), (-1.0, 0.0))[1]


@check("N29", "my whole setting (the *_1 objects) about a foot (0.653) to "
              "the left, each within [0.49, 0.82] left and 0.16 across; my "
              "sister's (*_2) within 0.1 of where it was")
def _c29(s):
    ok, _least, w = shifted(s, "dining_two", MINE, HERS, cm(FOOT),
                            (-1.0, 0.0))
    return ok, w


def _fronts(s, names):
    need(s, *names)
    vs = {n: edge_dist(s, n, "front") for n in names}
    ok = all(-OVER_TOL <= v <= LEVEL for v in vs.values())
    return ok, ("fronts from the front edge: "
                + ", ".join(f"{n} {_f(v)}" for n, v in vs.items())
                + f" (each -0.01..{_f(LEVEL)})")


@measure("N30", "max", LEVEL, "keyboard's front from the front edge")
def _m30(s):
    return edge_dist(s, "keyboard", "front")


@measure("N30", "max", LEVEL, "mouse's front from the front edge")
def _m30b(s):
    return edge_dist(s, "mouse", "front")


@check("N30", "the keyboard's and the mouse's fronts on the front edge, level "
              "(each -0.01 <= ymin <= 0.03)")
def _c30(s):
    return _fronts(s, ["keyboard", "mouse"])


@measure("N31", "min", (1 - SHIFT_TOL) * cm(20), "least backward shift of "
                                                 "the vase and candles")
def _m31(s):
    return shifted(s, "coffee", GROUP, STILL, cm(20), (0.0, 1.0))[1]


@check("N31", "the vase and both candles back by about 20 cm (0.429), each "
              "within [0.32, 0.54] back and 0.11 across; everything else "
              "within 0.1 of where it was")
def _c31(s):
    ok, _least, w = shifted(s, "coffee", GROUP, STILL, cm(20), (0.0, 1.0))
    return ok, w


FRONT3 = ["palette", "lipstick", "makeup_brush"]


@measure("N32", "max", LEVEL, "palette's front from the front edge")
def _m32(s):
    return edge_dist(s, "palette", "front")


@measure("N32", "max", LEVEL, "lipstick's front from the front edge")
def _m32b(s):
    return edge_dist(s, "lipstick", "front")


@measure("N32", "max", LEVEL, "brush's front from the front edge")
def _m32c(s):
    return edge_dist(s, "makeup_brush", "front")


@check("N32", "the palette's, the lipstick's and the makeup brush's fronts "
              "on the front edge in one even line (each -0.01 <= ymin <= "
              "0.03)")
def _c32(s):
    return _fronts(s, FRONT3)
