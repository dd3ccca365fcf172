"""One objective geometric check per kinds15 request (see requests.py).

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
"closer to me" are towards y = 0, "the back", "further back" towards y = D,
and "left/right" are as the seated speaker sees them ("the left end" is
x = 0, "the right end" x = W).  At the dining table the one diner of
DINING_ONE sits there too ("his place", "my plate"); with DINING_TWO (kind
6) the speaker's plate is serving_plate_1 (at the front in the recorded
default) and the other diner's ("her plate") serving_plate_2, across at the
back; "to my left" is still the speaker's left (smaller x).  Positions are
object centres; extents are the axis-aligned footprint ``s.ext(n)`` =
(xmin, xmax, ymin, ymax); a "gap" is the shortest distance between two
footprints (0 when they touch or overlap); a "share" is the part of one
footprint lying over another's; "where X is now" is X's centre in the
family's recorded default layout (family_defaults.DEFAULTS).

Scale (as kinds9 to kinds14): the 3-unit table is taken as about 1.4 m, so
1 unit is about 46.7 cm and 1 cm is 3/140 = 0.0214 units (``cm``); an inch
is 2.54 cm; a finger's width is taken as 2 cm.  Every stated distance is
read at 1.4 m; a stated gap is judged within GAP_TOL = max(0.03, 30 % of
it) either way, and a stated offset in a band a quarter of it either way,
which covers the 1.5 m reading (1 cm = 0.02 units) as well.  A fraction of
the table is judged within FRAC = 5 % of that axis's length (0.15 along
the length, 0.1 / 0.075 across the depth).

Shared words, for objects A and X:
  A on X's right / left (clear of X on that side): xmin(A) >= xmax(X) -
      SIDE_TOL / xmax(A) <= xmin(X) + SIDE_TOL (SIDE_TOL = 0.03);
  A touching an edge: A's footprint within AGAINST = 0.05 (~2.3 cm) of that
      edge and not over it by more than OVER_TOL = 0.01;
  A at an end (left / right): A's footprint within END = 0.15 (7 cm) of
      that end's edge (xmin <= 0.15 / W - xmax <= 0.15);
  A in a corner: A's footprint within CORNER = 0.15 of both its edges;
  A next to / by / beside X: gap <= NEXT = 0.15 (7 cm);
  A touching X: gap <= TOUCH = 0.03 (1.4 cm);
  on X / off X: share over X >= PILE = 90 % / <= OFF_SHARE = 10 %;
  A lined up / level with X: the centres within ALIGN = 0.08 (3.7 cm) on
      the axis across the gap (x for a thing behind or in front, y for a
      thing to the side);
  A where X is now: A's centre within SPOT = 0.1 (4.7 cm) of X's recorded
      default centre.

Words -> geometry (thresholds a careful human would accept):

  Kind 1, a fraction of the table's length or depth (P1-P4): the centre
  within FRAC = 0.05 of the axis's length of the fraction point:
        my plate two-thirds of the way along from the left end: |x - 2W/3|
            <= 0.15 (P1)
        the lamp a quarter of the way in from the left end: |x - W/4| <=
            0.15, AND the mug a quarter in from the right end: |x - 3W/4|
            <= 0.15 (P2)
        the vase centred on the right half, in the middle of that half:
            |x - 3W/4| <= 0.15 AND |y - D/2| <= 0.1 (P3)
        the watch a quarter of the way along from the left end: |x - W/4|
            <= 0.15, AND halfway back: |y - D/2| <= 0.075 (P4)

  Kind 2, one at each of several places / a group split (P5-P8):
        everything spread out, nothing on top of anything else: every
            object over every other by at most OFF_SHARE = 10 % (P5)
        the lamp and the mug one in each of the back corners (either way
            round): one in the back left corner, the other in the back
            right (each footprint within 0.15 of its side edge and of the
            back edge) (P6)
        the magazines made into two piles of two side by side: the four
            split into two pairs, each pair still a pile (each >= 90 % over
            the other), no magazine of one pile over one of the other by
            more than 10 %, and the piles' footprints within NEXT = 0.15 of
            each other (P7)
        the large and the small perfume one at each end (either way round):
            one within 0.15 of the left edge, the other of the right (P8)

  Kind 3, a group kept close (P9-P12):
        every piece of the setting (napkin, fork, knife, spoon, glass)
            within 4 inches (10.16 cm, 0.218) of the plate's rim: each gap
            to the plate <= 0.218 (P9)
        the mouse, the mug and the lamp huddled, each touching the other
            two: every pairwise gap <= TOUCH = 0.03, none over another by
            more than 10 % (P10)
        the two candles no more than 10 cm (0.214) apart (gap <= 0.214,
            neither over the other by more than 10 %) AND each still right
            beside the vase (gap <= NEXT = 0.15) (P11)
        the moisturiser, the cleanser and the serum each within 15 cm
            (0.321) of the mirror: each gap to the mirror <= 0.321 (P12)

  Kind 4, swaps and mirrors relative to where things are now (P13-P16):
        his place laid as the mirror image of the usual one: the napkin and
            the fork on the right of the plate (clear of it), the knife,
            the spoon and the glass on its left (clear of it), going out to
            the left in that order: x(knife) > x(spoon) > x(glass) (P13)
        the lamp and the mug swap: the lamp where the mug is now AND the
            mug where the lamp is now (each within SPOT = 0.1) (P14)
        the tray where the vase is now (within SPOT = 0.1) (P15)
        the perfumes and the skincare swap sides of the mirror: all three
            perfumes on the mirror's left (clear of it), all three skincare
            things (moisturiser, cleanser, serum) on its right (P16)

  Kind 5, a gap between named sides of two things, kept lined up
  (P17-P20): the signed distance between the two named sides (negative
  when the one is not past the other) within GAP_TOL = max(0.03, 0.3 g) of
  the stated gap g, AND the thing lined up (ALIGN):
        about 5 cm (0.107) between the back of the plate and the front of
            the glass: ymin(glass) - ymax(plate), within 0.032; the glass
            lined up with the plate's middle: |x(glass) - x(plate)| <= 0.08
            (P17)
        the mouse left of the keyboard, a 3 cm (0.064) gap between the
            mouse's right side and the keyboard's left side: xmin(keyboard)
            - xmax(mouse), within 0.03; at the same level as the keyboard:
            |y(mouse) - y(keyboard)| <= 0.08 (P18)
        a finger's width (2 cm, 0.043) between the tray's back edge and the
            front of the vase: ymin(vase) - ymax(tray), within 0.03; lined
            up with the tray's middle: |x(vase) - x(tray)| <= 0.08 (P19)
        the lipstick left of the palette, an inch (0.054) between the
            lipstick's right side and the palette's left side: xmin(palette)
            - xmax(lipstick), within 0.03; level with the palette:
            |y(lipstick) - y(palette)| <= 0.08 (P20)

  Kind 6, staggered / offset (P21-P24): A's offset from B along the axis
  said within [0.75 d, 1.25 d] of the stated d, read by the centres or by
  the two front sides (the two left sides, for an offset to the left),
  whichever reading fits (they agree for things of the same size; they
  differ only for the mouse and the keyboard, by 0.1):
        her plate about 20 cm (0.429) further to my left than mine: x(my
            plate) - x(her plate) in [0.321, 0.536] (P21)
        the mouse about 15 cm (0.321) further back than the keyboard: y(mouse)
            - y(keyboard) in [0.241, 0.402] (P22)
        the left-hand candle (the one with the smaller x) roughly 10 cm
            (0.214) closer to me than the right-hand one: y(right) - y(left)
            in [0.161, 0.268] (P23)
        the makeup brush about 5 cm (0.107) more to the left than the
            lipstick: x(lipstick) - x(brush) in [0.080, 0.134] (P24)

  Kind 7, casual verbs of placing with a plain place (P25-P28):
        the glass in front of my plate, between me and it: ymax(glass) <=
            ymin(plate) + SIDE_TOL AND xmin(plate) <= x(glass) <= xmax(plate)
            (P25)
        the mouse right up against the right edge: -0.01 <= W - xmax <=
            0.05 (P26)
        the remote parked in the back right corner: within CORNER = 0.15 of
            the right edge and of the back edge (P27)
        the lipstick by the serum, right next to it: gap <= NEXT = 0.15
            (P28)

  Kind 8, a clear zone or a measured offset from an edge or end (P29-P32):
        the knife, the fork and the spoon each with its bottom end an inch
            (0.054) in from my (the front) edge: each ymin within IN_TOL =
            0.03 of 0.054 (0.024..0.084) (P29)
        nothing at all within 45 cm (0.964) of the left end: every object's
            xmin >= 0.964 (P30)
        a 20 cm (0.429) strip along the front edge clear, nothing at all in
            it: every object's ymin >= 0.429 (P31)
        the hairbrush against the right-hand end, about in the middle of it:
            -0.01 <= W - xmax <= 0.05 AND |y - D/2| <= MID = 5 % of D (0.075)
            (P32)
"""
import itertools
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
    raise ImportError("kinds15: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DEFAULTS, DINING_ONE,  # noqa: E402
                             STUDY, checker)

CHECKS = {}
# id -> [(function(s) -> a number the wish bounds, "max" | "min", the bound,
# label)]: for selftest's margins (the default on the wrong side of each by
# 0.1 or more).  Parts the default already meets are not listed.
MEASURES = {}


def cm(v):
    """Centimetres in table units at the 1.4 m reading."""
    return v * 3 / 140


INCH = 2.54          # cm
FINGER = 2.0         # cm, a finger's width

FRAC = 0.05          # kind 1: share of the axis's length
AGAINST = 0.05       # touching an edge: footprint within this of it
OVER_TOL = 0.01      # ... and not over it by more than this
END = 0.15           # at an end: footprint within this of the end's edge
CORNER = 0.15        # in a corner: within this of both edges
SIDE_TOL = 0.03      # on X's side: clear of it
NEXT = 0.15          # next to / by / beside
TOUCH = 0.03         # touching another thing
OFF_SHARE = 0.1      # not over another
PILE = 0.9           # still a pile
SPOT = 0.1           # where X is now
ALIGN = 0.08         # lined up / level
GAP_MIN_TOL = 0.03   # kind 5: a stated gap within max(this, GAP_SHARE * g)
GAP_SHARE = 0.3
OFFSET_TOL = 0.25    # kind 6: a quarter of the stated offset either way
IN_TOL = 0.03        # kind 8: an inch in, within this
MID = 0.05           # kind 8: about the middle of an edge, share of it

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


def home(key, n):
    return tuple(DEFAULTS[key][1][n][0][:2])


def edge_dist(s, n, edge):
    """How far n's footprint is from the table's `edge` (negative: over
    it)."""
    x0, x1, y0, y1 = s.ext(n)
    return {"left": x0, "right": s.W - x1, "front": y0,
            "back": s.D - y1}[edge]


def touching_edge(s, n, edge):
    v = edge_dist(s, n, edge)
    return -OVER_TOL <= v <= AGAINST, f"{n} {_f(v)} from the {edge} edge"


def corner_dist(s, n, side, fb):
    """The larger of n's distances from the two edges of a corner."""
    return max(edge_dist(s, n, side), edge_dist(s, n, fb))


def right_of(s, a, x):
    return s.ext(a)[0] >= s.ext(x)[1] - SIDE_TOL


def left_of(s, a, x):
    return s.ext(a)[1] <= s.ext(x)[0] + SIDE_TOL


def over(s, a, b):
    """The larger share of a over b or b over a."""
    return max(s.share(a, b), s.share(b, a))


def gap_tol(g):
    return max(GAP_MIN_TOL, GAP_SHARE * g)


def both_ways(s, a, b, places):
    """One of a, b at each of two places, either way round: places are two
    functions n -> a distance the wish bounds; returns (the better
    assignment's larger distance, words)."""
    p, q = places
    ab = max(p(a), q(b))
    ba = max(p(b), q(a))
    return min(ab, ba), (f"{a} then {b}: {_f(ab)}; {b} then {a}: "
                         f"{_f(ba)}")


def offsets(s, a, b, axis, sign):
    """A's offset from b along axis ('x' or 'y'), sign * (a - b), read by
    the centres and by the low sides (the fronts, or the left sides)."""
    ia = 0 if axis == "x" else 2
    ca = s.x(a) if axis == "x" else s.y(a)
    cb = s.x(b) if axis == "x" else s.y(b)
    ea, eb = s.ext(a), s.ext(b)
    return {"centres": sign * (ca - cb),
            "low sides": sign * (ea[ia] - eb[ia])}


def offset_miss(s, a, b, axis, sign, d):
    """(how far the best reading is outside [0.75 d, 1.25 d] (0 inside),
    words)."""
    need(s, a, b)
    lo, hi = (1 - OFFSET_TOL) * d, (1 + OFFSET_TOL) * d
    vs = offsets(s, a, b, axis, sign)
    miss = {k: max(lo - v, 0.0, v - hi) for k, v in vs.items()}
    best = min(miss, key=miss.get)
    return miss[best], (f"band {_f(lo)}..{_f(hi)}; offsets: "
                        + ", ".join(f"{k} {_f(v)}" for k, v in vs.items())
                        + f"; best reading {best}; " + s.xy(a, b))


def all_objects(s, family_list):
    """Every object the family sets out (each must be there) and any other
    in the layout."""
    need(s, *family_list)
    return sorted(set(family_list) | set(s.o))


# ------------------------------------------------ 1: fractions
def _near(s, n, axis, target, tol):
    v = s.x(n) if axis == "x" else s.y(n)
    return abs(v - target) <= tol, abs(v - target)


@measure("P1", "max", FRAC * 3.0, "plate's x off 2W/3")
def _m1(s):
    return abs(s.x("serving_plate_1") - 2 * s.W / 3)


@check("P1", "my plate two-thirds of the way along from the left end: "
             "|x - 2W/3| <= 0.15")
def _c1(s):
    p = "serving_plate_1"
    need(s, p)
    ok, d = _near(s, p, "x", 2 * s.W / 3, FRAC * s.W)
    return ok, f"|x - 2W/3| {_f(d)} (at most {_f(FRAC * s.W)}); " + s.xy(p)


@measure("P2", "max", FRAC * 3.0, "lamp's x off W/4")
def _m2(s):
    return abs(s.x("lamp") - s.W / 4)


@measure("P2", "max", FRAC * 3.0, "mug's x off 3W/4")
def _m2b(s):
    return abs(s.x("mug") - 3 * s.W / 4)


@check("P2", "the lamp a quarter in from the left end (|x - W/4| <= 0.15) "
             "AND the mug a quarter in from the right end (|x - 3W/4| <= "
             "0.15)")
def _c2(s):
    need(s, "lamp", "mug")
    ok1, d1 = _near(s, "lamp", "x", s.W / 4, FRAC * s.W)
    ok2, d2 = _near(s, "mug", "x", 3 * s.W / 4, FRAC * s.W)
    return ok1 and ok2, (f"lamp |x - W/4| {_f(d1)}, mug |x - 3W/4| "
                         f"{_f(d2)} (each at most {_f(FRAC * s.W)}); "
                         + s.xy("lamp", "mug"))


@measure("P3", "max", FRAC * 3.0, "vase's x off 3W/4")
def _m3(s):
    return abs(s.x("vase") - 3 * s.W / 4)


@check("P3", "the vase centred on the right half: |x - 3W/4| <= 0.15 AND "
             "|y - D/2| <= 0.1")
def _c3(s):
    need(s, "vase")
    ok1, dx = _near(s, "vase", "x", 3 * s.W / 4, FRAC * s.W)
    ok2, dy = _near(s, "vase", "y", s.D / 2, FRAC * s.D)
    return ok1 and ok2, (f"|x - 3W/4| {_f(dx)} (at most {_f(FRAC * s.W)}), "
                         f"|y - D/2| {_f(dy)} (at most {_f(FRAC * s.D)}); "
                         + s.xy("vase"))


@measure("P4", "max", FRAC * 1.5, "watch's y off D/2")
def _m4(s):
    return abs(s.y("watch") - s.D / 2)


@check("P4", "the watch a quarter of the way along from the left end "
             "(|x - W/4| <= 0.15) AND halfway back (|y - D/2| <= 0.075)")
def _c4(s):
    need(s, "watch")
    ok1, dx = _near(s, "watch", "x", s.W / 4, FRAC * s.W)
    ok2, dy = _near(s, "watch", "y", s.D / 2, FRAC * s.D)
    return ok1 and ok2, (f"|x - W/4| {_f(dx)} (at most {_f(FRAC * s.W)}), "
                         f"|y - D/2| {_f(dy)} (at most {_f(FRAC * s.D)}); "
                         + s.xy("watch"))


# ------------------------------------------------ 2: one at each / split
def _most_on(s, names):
    best = (0.0, "-", "-")
    for a, b in itertools.permutations(names, 2):
        best = max(best, (s.share(a, b), a, b))
    return best


@measure("P5", "max", OFF_SHARE, "largest share of one thing over another")
def _m5(s):
    return _most_on(s, all_objects(s, DINING_ONE))[0]


@check("P5", "everything spread out flat: no object over another by more "
             "than 10 %")
def _c5(s):
    v, a, b = _most_on(s, all_objects(s, DINING_ONE))
    return v <= OFF_SHARE, f"largest share: {a} over {b} {v:.0%} (at most 10 %)"


def _p6(s):
    need(s, "lamp", "mug")
    return both_ways(s, "lamp", "mug",
                     (lambda n: corner_dist(s, n, "left", "back"),
                      lambda n: corner_dist(s, n, "right", "back")))


@measure("P6", "max", CORNER, "the better way's larger corner distance")
def _m6(s):
    return _p6(s)[0]


@check("P6", "the lamp and the mug one in each back corner, either way "
             "round (each footprint within 0.15 of its side edge and the "
             "back edge)")
def _c6(s):
    v, w = _p6(s)
    return v <= CORNER, (f"larger corner distance (left corner first) {w} "
                         f"(at most {_f(CORNER)}); " + s.xy("lamp", "mug"))


def _pairings(ms):
    a = ms[0]
    for b in ms[1:]:
        rest = [m for m in ms if m not in (a, b)]
        yield [a, b], rest


def _p7(s):
    """(the best pairing's cross share, its words, ok)."""
    ms = every(s, "magazine", 4)
    best = None
    for p, q in _pairings(ms):
        piled = min(min(s.share(x, y), s.share(y, x)) for x, y in (p, q))
        cross = max(over(s, x, y) for x in p for y in q)
        gap = min(s.gap(x, y) for x in p for y in q)
        ok = piled >= PILE and cross <= OFF_SHARE and gap <= NEXT
        words = (f"piles {'+'.join(p)} / {'+'.join(q)}: least share within "
                 f"a pile {piled:.0%}, largest across {cross:.0%}, gap "
                 f"{_f(gap)}")
        cand = (not ok, cross, words, ok)
        if best is None or cand[:2] < best[:2]:
            best = cand
    return best[1], best[2], best[3]


@measure("P7", "max", OFF_SHARE, "the best pairing's largest share across")
def _m7(s):
    return _p7(s)[0]


@check("P7", "the magazines two piles of two side by side: each pair >= 90 "
             "% over each other, <= 10 % across, piles within 0.15")
def _c7(s):
    _v, w, ok = _p7(s)
    return ok, w + "; " + s.xy(*every(s, "magazine", 4))


def _p8(s):
    need(s, "perfume_small", "perfume_large")
    return both_ways(s, "perfume_small", "perfume_large",
                     (lambda n: edge_dist(s, n, "left"),
                      lambda n: edge_dist(s, n, "right")))


@measure("P8", "max", END, "the better way's larger end distance")
def _m8(s):
    return _p8(s)[0]


@check("P8", "the large and the small perfume one at each end, either way "
             "round (within 0.15 of the left edge / of the right)")
def _c8(s):
    v, w = _p8(s)
    return v <= END, (f"larger end distance (left end first) {w} (at most "
                      f"{_f(END)}); " + s.xy("perfume_small", "perfume_large"))


# ------------------------------------------------ 3: kept close
SETTING = ["napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1"]
HUDDLE = ["mouse", "mug", "lamp"]
CANDLES = ["candle_1", "candle_2"]
SKINCARE = ["moisturiser", "cleanser", "serum"]
PERFUMES = ["perfume_small", "perfume_medium", "perfume_large"]


def _gaps_to(s, names, x):
    need(s, x, *names)
    return {n: s.gap(n, x) for n in names}


@measure("P9", "max", cm(4 * INCH), "largest gap of the setting to the plate")
def _m9(s):
    return max(_gaps_to(s, SETTING, "serving_plate_1").values())


@check("P9", "every piece of the setting within 4 inches (0.218) of the "
             "plate's rim")
def _c9(s):
    g = _gaps_to(s, SETTING, "serving_plate_1")
    return max(g.values()) <= cm(4 * INCH), (
        "gaps to the plate: " + ", ".join(f"{n} {_f(v)}" for n, v in g.items())
        + f" (each at most {_f(cm(4 * INCH))})")


@measure("P10", "max", TOUCH, "largest gap among mouse, mug, lamp")
def _m10(s):
    need(s, *HUDDLE)
    return max(s.gap(a, b) for a, b in itertools.combinations(HUDDLE, 2))


@check("P10", "the mouse, the mug and the lamp huddled, each touching the "
              "other two (gaps <= 0.03), none over another by more than 10 %")
def _c10(s):
    need(s, *HUDDLE)
    g = {(a, b): s.gap(a, b) for a, b in itertools.combinations(HUDDLE, 2)}
    ov = max(over(s, a, b) for a, b in g)
    ok = max(g.values()) <= TOUCH and ov <= OFF_SHARE
    return ok, ("gaps " + ", ".join(f"{a}-{b} {_f(v)}" for (a, b), v in
                                    g.items())
                + f" (each at most {_f(TOUCH)}); largest share over another "
                f"{ov:.0%}; " + s.xy(*HUDDLE))


@measure("P11", "max", cm(10), "gap between the candles")
def _m11(s):
    return s.gap(*CANDLES)


@check("P11", "the two candles no more than 10 cm (0.214) apart, neither "
              "over the other, AND each beside the vase (gap <= 0.15)")
def _c11(s):
    need(s, "vase", *CANDLES)
    g = s.gap(*CANDLES)
    ov = over(s, *CANDLES)
    gv = {c: s.gap(c, "vase") for c in CANDLES}
    ok = g <= cm(10) and ov <= OFF_SHARE and max(gv.values()) <= NEXT
    return ok, (f"candles {_f(g)} apart (at most {_f(cm(10))}), over each "
                f"other {ov:.0%}; gaps to the vase "
                + ", ".join(f"{c} {_f(v)}" for c, v in gv.items())
                + f" (each at most {_f(NEXT)}); " + s.xy("vase", *CANDLES))


@measure("P12", "max", cm(15), "largest gap of the skincare to the mirror")
def _m12(s):
    return max(_gaps_to(s, SKINCARE, "mirror").values())


@check("P12", "the moisturiser, the cleanser and the serum each within 15 cm "
              "(0.321) of the mirror")
def _c12(s):
    g = _gaps_to(s, SKINCARE, "mirror")
    return max(g.values()) <= cm(15), (
        "gaps to the mirror: " + ", ".join(f"{n} {_f(v)}" for n, v in g.items())
        + f" (each at most {_f(cm(15))})")


# ------------------------------------------------ 4: swaps and mirrors
RIGHT_OF_PLATE = ["napkin_1", "fork_1"]
LEFT_OF_PLATE = ["knife_1", "spoon_1", "glass_1"]


def _short_right(s, a, x):
    """How far a is short of clear on x's right (<= 0: clear)."""
    return (s.ext(x)[1] - SIDE_TOL) - s.ext(a)[0]


def _short_left(s, a, x):
    """How far a is short of clear on x's left (<= 0: clear)."""
    return s.ext(a)[1] - (s.ext(x)[0] + SIDE_TOL)


for _n in RIGHT_OF_PLATE:
    measure("P13", "max", 0.0, f"{_n} short of clear on the plate's right")(
        lambda s, n=_n: _short_right(s, n, "serving_plate_1"))
for _n in LEFT_OF_PLATE:
    measure("P13", "max", 0.0, f"{_n} short of clear on the plate's left")(
        lambda s, n=_n: _short_left(s, n, "serving_plate_1"))


@check("P13", "the mirror image: napkin and fork clear on the plate's right, "
              "knife, spoon, glass clear on its left going out in that order "
              "(x knife > x spoon > x glass)")
def _c13(s):
    p = "serving_plate_1"
    need(s, p, *RIGHT_OF_PLATE, *LEFT_OF_PLATE)
    r = {n: right_of(s, n, p) for n in RIGHT_OF_PLATE}
    lf = {n: left_of(s, n, p) for n in LEFT_OF_PLATE}
    order = s.x("knife_1") > s.x("spoon_1") > s.x("glass_1")
    ok = all(r.values()) and all(lf.values()) and order
    return ok, ("right of the plate: " + ", ".join(f"{n} {v}" for n, v in
                                                    r.items())
                + "; left of it: " + ", ".join(f"{n} {v}" for n, v in
                                               lf.items())
                + f"; knife-spoon-glass going out left {order}; "
                + s.xy(p, *RIGHT_OF_PLATE, *LEFT_OF_PLATE))


def _from_home(s, n, key, other):
    hx, hy = home(key, other)
    return math.hypot(s.x(n) - hx, s.y(n) - hy)


@measure("P14", "max", SPOT, "lamp from where the mug is now")
def _m14(s):
    return _from_home(s, "lamp", "study", "mug")


@measure("P14", "max", SPOT, "mug from where the lamp is now")
def _m14b(s):
    return _from_home(s, "mug", "study", "lamp")


@check("P14", "the lamp where the mug is now AND the mug where the lamp is "
              "now (each centre within 0.1 of the other's recorded default)")
def _c14(s):
    need(s, "lamp", "mug")
    a = _from_home(s, "lamp", "study", "mug")
    b = _from_home(s, "mug", "study", "lamp")
    return a <= SPOT and b <= SPOT, (f"lamp {_f(a)} from the mug's spot, mug "
                                     f"{_f(b)} from the lamp's (each at most "
                                     f"{_f(SPOT)}); " + s.xy("lamp", "mug"))


@measure("P15", "max", SPOT, "tray from where the vase is now")
def _m15(s):
    return _from_home(s, "tray", "coffee", "vase")


@check("P15", "the tray where the vase is now (centre within 0.1 of the "
              "vase's recorded default)")
def _c15(s):
    need(s, "tray")
    a = _from_home(s, "tray", "coffee", "vase")
    hx, hy = home("coffee", "vase")
    return a <= SPOT, (f"tray {_f(a)} from the vase's spot ({hx:.2f},"
                       f"{hy:.2f}) (at most {_f(SPOT)}); " + s.xy("tray"))


@measure("P16", "max", 0.0, "worst perfume short of clear on the mirror's "
                            "left")
def _m16(s):
    return max(_short_left(s, n, "mirror") for n in PERFUMES)


@measure("P16", "max", 0.0, "worst skincare short of clear on the mirror's "
                            "right")
def _m16b(s):
    return max(_short_right(s, n, "mirror") for n in SKINCARE)


@check("P16", "the perfumes and the skincare swap sides: all three perfumes "
              "clear on the mirror's left, moisturiser, cleanser and serum "
              "clear on its right")
def _c16(s):
    need(s, "mirror", *PERFUMES, *SKINCARE)
    lf = {n: left_of(s, n, "mirror") for n in PERFUMES}
    r = {n: right_of(s, n, "mirror") for n in SKINCARE}
    ok = all(lf.values()) and all(r.values())
    return ok, ("left of the mirror: " + ", ".join(f"{n} {v}" for n, v in
                                                   lf.items())
                + "; right of it: " + ", ".join(f"{n} {v}" for n, v in
                                                r.items())
                + "; " + s.xy("mirror", *PERFUMES, *SKINCARE))


# ------------------------------------------------ 5: a gap between sides
def _side_gap(s, spec):
    """spec = (a, a's side, b, b's side): the signed distance from a's named
    side to b's, positive when b's side lies beyond a's in the direction
    the wish says (back: +y, left: -x)."""
    a, sa, b, sb = spec
    idx = {"left": 0, "right": 1, "front": 2, "back": 3}
    va, vb = s.ext(a)[idx[sa]], s.ext(b)[idx[sb]]
    return vb - va if sa in ("back", "right") else va - vb


GAPS = {
    # id: ((first, its side, second, its side), gap, lined-up axis, label)
    "P17": (("serving_plate_1", "back", "glass_1", "front"), cm(5), "x",
            "back of the plate to the front of the glass"),
    "P18": (("keyboard", "left", "mouse", "right"), cm(3), "y",
            "keyboard's left side to the mouse's right side"),
    "P19": (("tray", "back", "vase", "front"), cm(FINGER), "x",
            "tray's back edge to the front of the vase"),
    "P20": (("palette", "left", "lipstick", "right"), cm(INCH), "y",
            "palette's left side to the lipstick's right side"),
}


def _gap_parts(s, rid):
    spec, g, axis, label = GAPS[rid]
    a, _sa, b, _sb = spec
    need(s, a, b)
    v = _side_gap(s, spec)
    off = abs(s.x(b) - s.x(a)) if axis == "x" else abs(s.y(b) - s.y(a))
    return v, g, off, axis, label, a, b


def _gap_check(s, rid):
    v, g, off, axis, label, a, b = _gap_parts(s, rid)
    t = gap_tol(g)
    ok = abs(v - g) <= t and off <= ALIGN
    return ok, (f"{label} {_f(v)} (want {_f(g)} within {_f(t)}); |d{axis}| "
                f"of the centres {_f(off)} (at most {_f(ALIGN)}); "
                + s.xy(a, b))


for _rid in GAPS:
    measure(_rid, "max", gap_tol(GAPS[_rid][1]),
            f"{GAPS[_rid][3]} off the stated gap")(
        lambda s, rid=_rid: abs(_gap_parts(s, rid)[0] - GAPS[rid][1]))
measure("P17", "max", ALIGN, "glass's x off the plate's")(
    lambda s: _gap_parts(s, "P17")[2])


@check("P17", "about 5 cm (0.107) between the back of the plate and the "
              "front of the glass (within 0.032), the glass lined up with "
              "the plate (|dx| <= 0.08)")
def _c17(s):
    return _gap_check(s, "P17")


@check("P18", "a 3 cm (0.064) gap between the mouse's right side and the "
              "keyboard's left side (within 0.03), the mouse level with the "
              "keyboard (|dy| <= 0.08)")
def _c18(s):
    return _gap_check(s, "P18")


@check("P19", "a finger's width (0.043) between the tray's back edge and "
              "the front of the vase (within 0.03), the vase lined up with "
              "the tray (|dx| <= 0.08)")
def _c19(s):
    return _gap_check(s, "P19")


@check("P20", "an inch (0.054) between the lipstick's right side and the "
              "palette's left side (within 0.03), the lipstick level with "
              "the palette (|dy| <= 0.08)")
def _c20(s):
    return _gap_check(s, "P20")


# ------------------------------------------------ 6: staggered / offset
def _p23_pair(s):
    a, b = CANDLES
    need(s, a, b)
    left, right = (a, b) if s.x(a) <= s.x(b) else (b, a)
    return right, left


OFFSETS = {
    # id: (function(s) -> (a, b), axis, sign, d, what): a's offset from b
    "P21": (lambda s: ("serving_plate_1", "serving_plate_2"), "x", 1.0,
            cm(20), "her plate further to my left than mine"),
    "P22": (lambda s: ("mouse", "keyboard"), "y", 1.0, cm(15),
            "mouse further back than the keyboard"),
    "P23": (_p23_pair, "y", 1.0, cm(10),
            "left-hand candle closer to me than the right-hand one"),
    "P24": (lambda s: ("lipstick", "makeup_brush"), "x", 1.0, cm(5),
            "brush more to the left than the lipstick"),
}


def _offset(s, rid):
    pair, axis, sign, d, _what = OFFSETS[rid]
    a, b = pair(s)
    return offset_miss(s, a, b, axis, sign, d)


for _rid in OFFSETS:
    measure(_rid, "max", 0.0, f"{OFFSETS[_rid][4]}: outside the band")(
        lambda s, rid=_rid: _offset(s, rid)[0])


def _offset_check(s, rid):
    miss, w = _offset(s, rid)
    return miss <= 1e-9, w


@check("P21", "her plate about 20 cm (0.429) further to my left than mine: "
              "x(mine) - x(hers) in [0.32, 0.54]")
def _c21(s):
    return _offset_check(s, "P21")


@check("P22", "the mouse about 15 cm (0.321) further back than the keyboard: "
              "y offset in [0.24, 0.40] (centres or fronts)")
def _c22(s):
    return _offset_check(s, "P22")


@check("P23", "the left-hand candle roughly 10 cm (0.214) closer to me than "
              "the right-hand one: y(right) - y(left) in [0.16, 0.27]")
def _c23(s):
    return _offset_check(s, "P23")


@check("P24", "the makeup brush about 5 cm (0.107) more to the left than the "
              "lipstick: x(lipstick) - x(brush) in [0.08, 0.13] (centres "
              "or left sides)")
def _c24(s):
    return _offset_check(s, "P24")


# ------------------------------------------------ 7: casual verbs
def _outside_span(s, a, x):
    x0, x1, _y0, _y1 = s.ext(x)
    return max(x0 - s.x(a), 0.0, s.x(a) - x1)


@measure("P25", "max", 0.0, "glass short of clear in front of the plate")
def _m25(s):
    return s.ext("glass_1")[3] - (s.ext("serving_plate_1")[2] + SIDE_TOL)


@measure("P25", "max", 0.0, "glass's x outside the plate's span")
def _m25b(s):
    return _outside_span(s, "glass_1", "serving_plate_1")


@check("P25", "the glass in front of my plate, between me and it: "
              "ymax(glass) <= ymin(plate) + 0.03 AND x(glass) within the "
              "plate's x-span")
def _c25(s):
    g, p = "glass_1", "serving_plate_1"
    need(s, g, p)
    short = s.ext(g)[3] - (s.ext(p)[2] + SIDE_TOL)
    out = _outside_span(s, g, p)
    return short <= 0 and out <= 0, (f"glass's back {_f(s.ext(g)[3])}, the "
                                     f"plate's front {_f(s.ext(p)[2])}; x "
                                     f"outside the plate's span {_f(out)}; "
                                     + s.xy(g, p))


@measure("P26", "max", AGAINST, "mouse from the right edge")
def _m26(s):
    return edge_dist(s, "mouse", "right")


@check("P26", "the mouse right up against the right edge: -0.01 <= W - xmax "
              "<= 0.05")
def _c26(s):
    need(s, "mouse")
    ok, w = touching_edge(s, "mouse", "right")
    return ok, w + "; " + s.xy("mouse")


@measure("P27", "max", CORNER, "remote from the right edge")
def _m27(s):
    return edge_dist(s, "remote_controller", "right")


@measure("P27", "max", CORNER, "remote from the back edge")
def _m27b(s):
    return edge_dist(s, "remote_controller", "back")


@check("P27", "the remote in the back right corner: within 0.15 of the "
              "right edge and of the back edge")
def _c27(s):
    r = "remote_controller"
    need(s, r)
    v = corner_dist(s, r, "right", "back")
    return v <= CORNER, (f"remote {_f(edge_dist(s, r, 'right'))} from the "
                         f"right edge, {_f(edge_dist(s, r, 'back'))} from the "
                         f"back (each at most {_f(CORNER)}); " + s.xy(r))


@measure("P28", "max", NEXT, "gap between the lipstick and the serum")
def _m28(s):
    return s.gap("lipstick", "serum")


@check("P28", "the lipstick right next to the serum: gap <= 0.15")
def _c28(s):
    need(s, "lipstick", "serum")
    g = s.gap("lipstick", "serum")
    return g <= NEXT, (f"gap {_f(g)} (at most {_f(NEXT)}); "
                       + s.xy("lipstick", "serum"))


# ------------------------------------------------ 8: clear zones, offsets
CUTLERY = ["knife_1", "fork_1", "spoon_1"]

for _n in CUTLERY:
    measure("P29", "max", IN_TOL, f"{_n}'s bottom end off an inch in")(
        lambda s, n=_n: abs(edge_dist(s, n, "front") - cm(INCH)))


@check("P29", "the knife, the fork and the spoon each with its bottom end an "
              "inch (0.054) in from the front edge: each ymin in "
              "0.024..0.084")
def _c29(s):
    need(s, *CUTLERY)
    v = {n: edge_dist(s, n, "front") for n in CUTLERY}
    ok = all(abs(x - cm(INCH)) <= IN_TOL for x in v.values())
    return ok, ("bottom ends from the front edge: "
                + ", ".join(f"{n} {_f(x)}" for n, x in v.items())
                + f" (each {_f(cm(INCH) - IN_TOL)}..{_f(cm(INCH) + IN_TOL)})")


def _least_from(s, family_list, edge):
    ns = all_objects(s, family_list)
    v = {n: edge_dist(s, n, edge) for n in ns}
    worst = min(v, key=v.get)
    return v[worst], worst


@measure("P30", "min", cm(45), "nearest object to the left end")
def _m30(s):
    return _least_from(s, STUDY, "left")[0]


@check("P30", "nothing at all within 45 cm (0.964) of the left end: every "
              "object's xmin >= 0.964")
def _c30(s):
    v, n = _least_from(s, STUDY, "left")
    return v >= cm(45), (f"nearest the left end: {n} {_f(v)} (at least "
                         f"{_f(cm(45))})")


@measure("P31", "min", cm(20), "nearest object to the front edge")
def _m31(s):
    return _least_from(s, COFFEE, "front")[0]


@check("P31", "a 20 cm (0.429) strip along the front edge clear: every "
              "object's ymin >= 0.429")
def _c31(s):
    v, n = _least_from(s, COFFEE, "front")
    return v >= cm(20), (f"nearest the front edge: {n} {_f(v)} (at least "
                         f"{_f(cm(20))})")


@measure("P32", "max", AGAINST, "hairbrush from the right edge")
def _m32(s):
    return edge_dist(s, "hairbrush", "right")


@measure("P32", "max", MID * 1.5, "hairbrush's y off D/2")
def _m32b(s):
    return abs(s.y("hairbrush") - s.D / 2)


@check("P32", "the hairbrush against the right-hand end (-0.01 <= W - xmax "
              "<= 0.05) AND about in the middle of it (|y - D/2| <= 0.075)")
def _c32(s):
    need(s, "hairbrush")
    ok1, w = touching_edge(s, "hairbrush", "right")
    dy = abs(s.y("hairbrush") - s.D / 2)
    return ok1 and dy <= MID * s.D, (f"{w}; |y - D/2| {_f(dy)} (at most "
                                     f"{_f(MID * s.D)}); " + s.xy("hairbrush"))
