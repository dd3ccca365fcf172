"""One objective geometric check per kinds7 request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``; each
judges the WHOLE wish, every part of it.  The checks use only the unambiguous
primitives of the shared layout API: ``s.W, s.D, s.x, s.y, s.ext, s.gap,
s.names, s.xy`` and the objects' poses and sizes in ``s.o``.  The
word-predicates are defined HERE, below, so that this docstring is exactly
what is checked, whatever thresholds the shared runner gives its own helpers.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "front" is the speaker's edge
and "left/right" are as the seated speaker sees them (the table's).
Positions are object centres; extents are the axis-aligned footprint
``s.ext(n)`` = (xmin, xmax, ymin, ymax); a "gap" is the shortest distance
between two footprints (0 when they touch or overlap, ``s.gap``); "overlap"
is the area shared by two extents (exact at quarter turns).  Scale: a 3-unit
table is taken as about 1.4 m (the scale kinds6 states), so 0.1 is about
4.7 cm and 1 cm about 0.021; where a size given in cm / inches / feet reads
slightly smaller at a 1.5 m table, the more lenient of the two readings is
accepted.

What each kind adds to the check:
  kind 1 (K1-K4):   another person's seat: the things said to be theirs are
                    at that end / side of the table and in front of the seat
                    (at the person's own edge, not off to a corner).
  kind 2 (K5-K8):   the WHOLE footprint at least the margin from each of the
                    four edges: margin(n) = min(xmin, ymin, W - xmax,
                    D - ymax) >= the stated size.
  kind 3 (K9-K12):  the thing's LONG axis (its size's longer side, turned by
                    its theta) along the direction said, within ANGLE_TOL =
                    10 degrees (mod 180); and nothing else askew: every other
                    object's theta within SKEW = 2 degrees of a multiple of
                    90 (as defaults/check.py's faults).
  kind 4 (K13-K16): every member in a named corner / end, no two in the same
                    one (either assignment passes).
  kind 5 (K17-K20): the ring round a thing (every other footprint at least
                    the size away) or the patch (an axis-aligned rectangle of
                    the size, on the table, where said, that no footprint
                    overlaps: searched on a 0.01 grid).  Kinds 3 and 5 need
                    every default object of the family in the layout (a lost
                    one fails the check, as a missing object does).
  kind 6 (K21-K24): the reference resolved from the objects' sizes as
                    family_defaults.DEFAULTS records them (never from the
                    layout under test), then the wish checked on those.
  kind 7 (K25-K28): footprint gap at most the size said, and the two not
                    overlapping (shared extent area <= 1e-6).
  kind 8 (K29-K32): both parts: the first thing's place AND the second
                    thing's relation to it.

Words -> geometry (thresholds a careful human would accept):
  at the front / at the back:       y < D/3  /  y > 2D/3
  left end / right end (of a desk, sofa, dressing table, or of the table for
      a thing):                     x < W/3  /  x > 2W/3 (the outer third)
  right half / left side:           x >= W/2 + 0.15  /  x <= W/2 - 0.15
  the middle of the table:          |x - W/2| <= W/4 and |y - D/2| <= D/6
  a corner (front/back, left/right):  both coordinates in the outer quarter
                                    (x <= W/4 or >= 3W/4; y <= D/4 or
                                    >= 3D/4)
  level with B:                     A's y-range overlaps B's y-range widened
                                    by 0.25 either way
  A right of B / A left of B (A on the right of the plate, left side of the
      mirror, candles to the right of the vase):  A's footprint past B's
                                    right (left) edge within 0.05 (xmin(A)
                                    >= xmax(B) - 0.05 / xmax(A) <= xmin(B) +
                                    0.05) and level with B
  on top of B:                      >= 90% of A's footprint over B's
  off B:                            <= 10% of A's footprint over B's
  just behind B (K29):              A's centre beyond B's far edge (y >
                                    ymax(B)), within B's x-range, gap <= 0.25
  right in front of B (K30):        A's centre nearer the front than B's
                                    near edge (y < ymin(B)), |x(A) - x(B)| <=
                                    half B's x-extent + 0.1, gap <= 0.25
  Seats (kind 1):
    at the right-hand end of the (dining) table (K1): a diner at the short
        right edge; his plate = the plate nearest the middle of that edge
        (W, D/2), his things = of napkin, fork, knife, spoon and glass the
        one nearest his plate.  His plate within 0.5 of that edge (x >=
        W - 0.5) and in front of his chair (|y - D/2| <= D/4); each of his
        things at the right end (x > 2W/3) and within 0.8 of his plate
        (centres); my plate (the other) not also down there (x <= 2W/3).
    sitting at the left end of it (the desk, K2): the laptop at the left end
        (x < W/3) and at the front (y < D/3), in front of her.
    on the far side of the coffee table (K3): the remote at the back (y >
        2D/3) and in front of him (|x - W/2| <= W/3, not off in a corner).
    the right end of the dressing table (K4): the watch AND the jewellery box
        at the right end (x > 2W/3) and at the front (y < D/3).
  Margins (kind 2):
    a foot (30.5 cm; 0.65 at 1.4 m, 0.61 at 1.5 m), K5:  margin >= 0.6
    10 cm (0.21 / 0.2), K6:                              margin >= 0.2
    15cm (0.32 / 0.3), K7:                               margin >= 0.3
    3 inches (7.6 cm; 0.16 / 0.15), K8:                  margin >= 0.15
  Directions (kind 3):
    crossways, parallel to my edge (K9); runs left to right (K12):  long
        axis along x
    from the front to the back (K10); lengthways, long side running away
        from the sofa (K11):        long axis along y
  Corners / ends (kind 4):
    one plate at either end (K13):  one plate x < W/3, the other x > 2W/3
    the two back corners (K14):     the lamp and the mug, one in the back
                                    left corner, the other in the back right
    one in each corner (K15):       the four magazines in the four corners,
                                    one each
    opposite ends, one down each end (K16):  the two brushes (hairbrush,
                                    makeup brush), one x < W/3, the other
                                    x > 2W/3
  Clear areas (kind 5):
    nothing closer than about 10 cm to the plate on any side (K17):  every
        other object's footprint gap to the plate >= 0.2
    an empty bit in the centre of the desk, at least 50cm across and 30cm
        deep (K18):  an empty 1.0 x 0.6 rectangle (x by y; 1.07 x 0.64 at
        1.4 m, 1.0 x 0.6 at 1.5 m) whose centre is in the middle of the
        table (above)
    a strip along the front edge clear, about 60 cm long and 20 cm deep
        (K19):  an empty 1.2 x 0.4 rectangle from the front edge (y 0..0.4),
        its centre |x - W/2| <= W/4 (the front where the sofa's middle is)
    nothing within 5 centimetres of the palette (K20):  every other
        object's footprint gap to the palette >= 0.1
  Sizes (kind 6), from family_defaults.DEFAULTS:
    the two longer bits of cutlery (K21):  of fork, knife, spoon the two with
        the longest longer side (fork 0.44, knife 0.44; spoon 0.40): both
        right of the plate (above), footprint gap to it <= 0.8
    the wider of the two screens (K22):  of monitor and laptop, the larger
        x-extent as laid (monitor 1.5, laptop 1.02): in the right half
    the smaller of the two things on the tray (K23):  of the objects >= 90%
        over the tray in the default (keys, remote), the smaller footprint
        area (keys 0.029, remote 0.036): off the tray and at the right end
    the two smaller perfumes (K24):  of the perfumes the two smallest
        footprint areas (small, medium): both left of the mirror (above)
  Maximum distances (kind 7):
    no more than a hand's breadth (8-10 cm), K25:  gap(glass, plate) <= 0.22
    5cm between them max (0.107 / 0.1), K26:       gap(mug, lamp) <= 0.12
    nearly touching, but not quite, K27:           gap(candles) <= 0.06
                                                   (under about 3 cm)
    within 10 cm of each other (0.21 / 0.2), K28:  gap(moisturiser, serum)
                                                   <= 0.22
    and in each, no overlap (not on top of each other; for K27, "not quite"
    touching is read as not overlapping: a touch under 1 mm is not visible)
  Place + relative (kind 8):
    K29: the plate in the middle of the table AND the glass just behind it
    K30: the lamp in the back left corner AND the mug right in front of it
    K31: the vase in the front left corner AND both candles right of it
    K32: the jewellery box in the back right corner AND the watch on top of
         it
"""
import math
import os
import sys


def _shared_dir():
    """The folder of the shared helpers (see requests.py)."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), here,
              os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds7: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import DEFAULTS, checker  # noqa: E402

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / right_of
LEVEL_SLACK = 0.25    # "level with B": B's y-range widened by this
SIDE_MARGIN = 0.15    # right half / left side: beyond W/2 +- this
ANGLE_TOL = math.radians(10)   # kind 3: the long axis within this
SKEW = math.radians(2)         # kind 3: everything else within this of 90s
ON = 0.9              # on top of: share of the footprint over the other
OFF = 0.1             # off: at most this share over the other
GRID = 0.01           # kind 5: the patch search's step
NEAR = 0.25           # just behind / right in front: gap at most this
FRONT_X = 0.1         # right in front: |dx| <= half B's width + this
# kind 1
END_EDGE = 0.5        # K1: his plate within this of the right edge
SEAT_Y = 0.25         # K1: |y - D/2| <= SEAT_Y * D
REACH = 0.8           # K1: his things within this of his plate
# kind 2 margins
FOOT = 0.6            # K5
CM10 = 0.2            # K6
CM15 = 0.3            # K7
INCH3 = 0.15          # K8
# kind 5
PLATE_ROOM = 0.2      # K17
SKETCH = (1.0, 0.6)   # K18: x by y
FEET = (1.2, 0.4)     # K19: x by y
PALETTE_ROOM = 0.1    # K20
BY_PLATE = 0.8        # K21: the cutlery by the plate
# kind 7
HAND = 0.22           # K25
CM5 = 0.12            # K26
NEARLY = 0.06         # K27
CM10_MAX = 0.22       # K28
NO_OVERLAP = 1e-6     # kind 7: shared extent area at most this


check = checker(CHECKS)  # registers each check below in CHECKS


# --- word-predicates -----------------------------------------------------
def _f(v):
    return f"{v:.2f}"


def at_front(s, n):
    return s.y(n) < s.D / 3


def at_back(s, n):
    return s.y(n) > 2 * s.D / 3


def left_end(s, n):
    return s.x(n) < s.W / 3


def right_end(s, n):
    return s.x(n) > 2 * s.W / 3


def right_half(s, n):
    return s.x(n) >= s.W / 2 + SIDE_MARGIN


def middle(s, n):
    return (abs(s.x(n) - s.W / 2) <= s.W / 4
            and abs(s.y(n) - s.D / 2) <= s.D / 6)


def corner_of(s, n):
    """'front left' / 'front right' / 'back left' / 'back right', else None."""
    x, y = s.x(n), s.y(n)
    lr = "left" if x <= s.W / 4 else "right" if x >= 3 * s.W / 4 else None
    fb = "front" if y <= s.D / 4 else "back" if y >= 3 * s.D / 4 else None
    return f"{fb} {lr}" if lr and fb else None


def end_of(s, n):
    """'left' / 'right' end (outer third), else None."""
    return "left" if left_end(s, n) else "right" if right_end(s, n) else None


def y_overlap(s, a, b, slack=0.0):
    _, _, ay0, ay1 = s.ext(a)
    _, _, by0, by1 = s.ext(b)
    return ay0 < by1 + slack and by0 - slack < ay1


def level(s, a, b):
    return y_overlap(s, a, b, LEVEL_SLACK)


def left_of(s, a, b):
    return s.ext(a)[1] <= s.ext(b)[0] + TOL and level(s, a, b)


def right_of(s, a, b):
    return s.ext(a)[0] >= s.ext(b)[1] - TOL and level(s, a, b)


def shared(s, a, b):
    """Area shared by the extents of a and b."""
    ax0, ax1, ay0, ay1 = s.ext(a)
    bx0, bx1, by0, by1 = s.ext(b)
    return (max(0.0, min(ax1, bx1) - max(ax0, bx0))
            * max(0.0, min(ay1, by1) - max(ay0, by0)))


def share(s, a, b):
    """Share of a's footprint over b's."""
    x0, x1, y0, y1 = s.ext(a)
    return shared(s, a, b) / max((x1 - x0) * (y1 - y0), 1e-12)


def margin(s, n):
    """The footprint's distance from the nearest of the four edges."""
    x0, x1, y0, y1 = s.ext(n)
    return min(x0, y0, s.W - x1, s.D - y1)


def long_axis(s, n):
    """The long axis' angle (radians, mod pi) of n as laid."""
    o = s.o[n]
    L, Dp = o["size"][0], o["size"][1]
    t = o["pose"][2] + (0.0 if L >= Dp else math.pi / 2)
    return t % math.pi


def off_x(s, n):
    """How far n's long axis is from the x direction (0..pi/2)."""
    a = long_axis(s, n)
    return min(a, math.pi - a)


def off_quarter(t):
    """How far theta t is from a multiple of 90 degrees."""
    return abs(((t + math.pi / 4) % (math.pi / 2)) - math.pi / 4)


def askew_others(s, n):
    """{name: degrees off} of every object but n more than SKEW off 90s."""
    return {m: math.degrees(off_quarter(o["pose"][2]))
            for m, o in s.o.items()
            if m != n and off_quarter(o["pose"][2]) > SKEW}


def axis_check(s, n, along):
    """(ok, measured): n's long axis along 'x' or 'y', nothing else askew."""
    dx = off_x(s, n)
    dev = dx if along == "x" else math.pi / 2 - dx
    sk = askew_others(s, n)
    ok = dev <= ANGLE_TOL and not sk
    return ok, (f"{n}'s long axis {math.degrees(dev):.1f} deg off {along}; "
                + (("askew: " + ", ".join(f"{k} {v:.1f}" for k, v in
                                          sorted(sk.items())))
                   if sk else "nothing else askew"))


def ring(s, n, size):
    """(ok, measured): every other footprint at least size from n's."""
    g = {m: s.gap(m, n) for m in s.o if m != n}
    near = {m: v for m, v in g.items() if v < size}
    if not g:
        return True, "no other objects"
    within = ", ".join(f"{m} {_f(v)}" for m, v in sorted(near.items()))
    return not near, (f"within {_f(size)} of {n}: {within or 'nothing'}; "
                      f"nearest gap {_f(min(g.values()))}")


def empty_rect(s, w, h, xs, ys):
    """An empty w x h axis-aligned rectangle on the table with its lower-left
    corner at some (x0, y0), x0 in xs, y0 in ys: the corner found, or None."""
    boxes = [s.ext(m) for m in s.o]
    for x0 in xs:
        for y0 in ys:
            x1, y1 = x0 + w, y0 + h
            if x0 < -1e-9 or y0 < -1e-9 or x1 > s.W + 1e-9 or y1 > s.D + 1e-9:
                continue
            if all(min(x1, bx1) - max(x0, bx0) <= 1e-6
                   or min(y1, by1) - max(y0, by0) <= 1e-6
                   for bx0, bx1, by0, by1 in boxes):
                return x0, y0
    return None


def grid(lo, hi):
    n = int(math.floor((hi - lo) / GRID + 1e-9))
    return [lo + i * GRID for i in range(n + 1)]


def all_present(s, key):
    """Every default object of the family (``key`` in DEFAULTS) is in the
    layout; a lost one raises KeyError (a missing object fails the check: a
    lost object would leave a patch or a ring clear, or not askew, for
    nothing)."""
    for n in _default(key):
        if n not in s.o:
            raise KeyError(n)


def dist(s, a, b):
    return math.hypot(s.x(a) - s.x(b), s.y(a) - s.y(b))


def every(s, prefix, n):
    """The n objects named prefix_*; fewer is a missing object."""
    ns = s.names(prefix)
    if len(ns) < n:
        raise KeyError(f"{prefix} ({len(ns)} of {n})")
    return ns


def nearest(s, n, cands):
    return min(cands, key=lambda c: dist(s, n, c))


def max_gap(s, a, b, size):
    """(ok, measured): footprint gap at most size, no overlap."""
    g, ov = s.gap(a, b), shared(s, a, b)
    return g <= size and ov <= NO_OVERLAP, (f"gap {_f(g)}, overlap "
                                            f"{ov:.4f}; " + s.xy(a, b))


# --- kind 6: references resolved from the recorded default sizes ---------
def _default(key):
    return DEFAULTS[key][1]


def longest(key, names, k):
    """The k of names with the longest longer side (stable: names' order)."""
    objs = _default(key)
    return sorted(names, key=lambda n: -max(objs[n][1]))[:k]


def widest(key, names):
    """The one of names with the largest x-extent as laid (size[0] at theta
    0, every default theta here being 0)."""
    objs = _default(key)
    return max(names, key=lambda n: objs[n][1][0])


def smallest(key, names, k):
    """The k of names with the smallest footprint area."""
    objs = _default(key)
    return sorted(names, key=lambda n: objs[n][1][0] * objs[n][1][1])[:k]


def on_in_default(key, base):
    """The objects >= 90% over base's footprint in the default (theta 0 or
    pi: the extents are the sizes about the centres)."""
    objs = _default(key)

    def ext(n):
        (x, y, _t), (L, Dp) = objs[n]
        return x - L / 2, x + L / 2, y - Dp / 2, y + Dp / 2
    bx0, bx1, by0, by1 = ext(base)
    out = []
    for n in objs:
        if n == base:
            continue
        x0, x1, y0, y1 = ext(n)
        a = (max(0, min(x1, bx1) - max(x0, bx0))
             * max(0, min(y1, by1) - max(y0, by0)))
        if a >= ON * (x1 - x0) * (y1 - y0):
            out.append(n)
    return sorted(out)


CUTLERY = ("fork_1", "knife_1", "spoon_1")
LONGER_CUTLERY = longest("dining_one", CUTLERY, 2)            # fork, knife
WIDER_SCREEN = widest("study", ("monitor", "laptop"))         # monitor
ON_TRAY = on_in_default("coffee", "tray")                     # keys, remote
SMALLER_ON_TRAY = smallest("coffee", ON_TRAY, 1)[0]           # keys
PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")
SMALLER_PERFUMES = smallest("dressing", PERFUMES, 2)          # small, medium


# ------------------------------ 1: another person seated at an end/side
@check("K1", "dad's setting at the right-hand end: his plate (nearest "
             "(W, D/2)) x >= W - 0.5 and |y - D/2| <= D/4; his napkin, fork, "
             "knife, spoon, glass (nearest his plate) x > 2W/3, within 0.8 "
             "of it; my plate x <= 2W/3")
def _k1(s):
    plates = every(s, "serving_plate", 2)
    his = min(plates, key=lambda p: math.hypot(s.x(p) - s.W, s.y(p) - s.D / 2))
    mine = [p for p in plates if p != his]
    things = [nearest(s, his, every(s, k, 2))
              for k in ("napkin", "fork", "knife", "spoon", "glass")]
    seat = s.x(his) >= s.W - END_EDGE and abs(s.y(his) - s.D / 2) <= SEAT_Y * s.D
    down = all(right_end(s, t) and dist(s, t, his) <= REACH for t in things)
    mine_ok = all(s.x(p) <= 2 * s.W / 3 for p in mine)
    return seat and down and mine_ok, (f"his plate {his} seat {seat}, his "
                                       f"things down there {down}, my plate "
                                       f"elsewhere {mine_ok}; "
                                       + s.xy(his, *things, *mine))


@check("K2", "the laptop at the left end (x < W/3) and at the front "
             "(y < D/3), in front of her seat")
def _k2(s):
    return left_end(s, "laptop") and at_front(s, "laptop"), s.xy("laptop")


@check("K3", "the remote on the far side (y > 2D/3), in front of him "
             "(|x - W/2| <= W/3)")
def _k3(s):
    r = "remote_controller"
    return at_back(s, r) and abs(s.x(r) - s.W / 2) <= s.W / 3, s.xy(r)


@check("K4", "the watch and the jewellery box both at the right end "
             "(x > 2W/3) and at the front (y < D/3), in front of him")
def _k4(s):
    ns = ("watch", "jewellery_box")
    return all(right_end(s, n) and at_front(s, n) for n in ns), s.xy(*ns)


# ----------------------------------------- 2: away from every edge
def _margin_check(s, n, size):
    m = margin(s, n)
    x0, x1, y0, y1 = s.ext(n)
    return m >= size, (f"{n} margin {_f(m)} (left {_f(x0)}, front {_f(y0)}, "
                       f"right {_f(s.W - x1)}, back {_f(s.D - y1)}), "
                       f"need {_f(size)}")


@check("K5", "the glass's whole footprint at least a foot (0.6) from every "
             "edge")
def _k5(s):
    return _margin_check(s, "glass_1", FOOT)


@check("K6", "the mug's whole footprint at least 10 cm (0.2) from all four "
             "edges")
def _k6(s):
    return _margin_check(s, "mug", CM10)


@check("K7", "the tray's whole footprint at least 15cm (0.3) from every "
             "edge")
def _k7(s):
    return _margin_check(s, "tray", CM15)


@check("K8", "the hairbrush's whole footprint at least 3 inches (0.15) from "
             "every edge")
def _k8(s):
    return _margin_check(s, "hairbrush", INCH3)


# --------------------------------------------- 3: angle / orientation
@check("K9", "the knife's long axis crossways (along x) within 10 deg; "
             "nothing else askew (2 deg)")
def _k9(s):
    all_present(s, "dining_one")
    return axis_check(s, "knife_1", "x")


@check("K10", "the laptop's long axis front to back (along y) within 10 "
              "deg; nothing else askew (2 deg)")
def _k10(s):
    all_present(s, "study")
    return axis_check(s, "laptop", "y")


@check("K11", "the tray's long axis lengthways, away from the sofa (along "
              "y) within 10 deg; nothing else askew (2 deg)")
def _k11(s):
    all_present(s, "coffee")
    return axis_check(s, "tray", "y")


@check("K12", "the hairbrush's long axis left to right (along x) within 10 "
              "deg; nothing else askew (2 deg)")
def _k12(s):
    all_present(s, "dressing")
    return axis_check(s, "hairbrush", "x")


# ----------------------------------- 4: one to each corner / each end
def _spread(s, names, where, wanted):
    got = {n: where(s, n) for n in names}
    ok = sorted(map(str, got.values())) == sorted(wanted)
    return ok, ", ".join(f"{n} {v}" for n, v in got.items()) + "; " + s.xy(*names)


@check("K13", "one plate at either end: one x < W/3, the other x > 2W/3")
def _k13(s):
    return _spread(s, every(s, "serving_plate", 2)[:2], end_of,
                   ["left", "right"])


@check("K14", "the lamp and the mug one in each back corner (x <= W/4 or "
              ">= 3W/4, y >= 3D/4), not the same one")
def _k14(s):
    return _spread(s, ("lamp", "mug"), corner_of, ["back left", "back right"])


@check("K15", "the four magazines one in each corner (outer quarters), all "
              "four corners used")
def _k15(s):
    return _spread(s, every(s, "magazine", 4)[:4], corner_of,
                   ["back left", "back right", "front left", "front right"])


@check("K16", "the hairbrush and the makeup brush at opposite ends: one "
              "x < W/3, the other x > 2W/3")
def _k16(s):
    return _spread(s, ("hairbrush", "makeup_brush"), end_of, ["left", "right"])


# ---------------------------- 5: the size of a clear area / of room
@check("K17", "room round the plate: every other footprint at least 10 cm "
              "(0.2) from the plate's")
def _k17(s):
    all_present(s, "dining_one")
    return ring(s, "serving_plate_1", PLATE_ROOM)


@check("K18", "an empty 1.0 x 0.6 rectangle (50 x 30 cm) on the desk with "
              "its centre in the middle (|x-W/2| <= W/4, |y-D/2| <= D/6)")
def _k18(s):
    all_present(s, "study")
    w, h = SKETCH
    xs = grid(s.W / 2 - s.W / 4 - w / 2, s.W / 2 + s.W / 4 - w / 2)
    ys = grid(s.D / 2 - s.D / 6 - h / 2, s.D / 2 + s.D / 6 - h / 2)
    at = empty_rect(s, w, h, xs, ys)
    return at is not None, (f"clear {w} x {h} patch at "
                            f"({_f(at[0])}, {_f(at[1])})" if at else
                            f"no clear {w} x {h} patch in the middle")


@check("K19", "an empty 1.2 x 0.4 strip (60 x 20 cm) from the front edge "
              "(y 0..0.4), its centre |x - W/2| <= W/4")
def _k19(s):
    all_present(s, "coffee")
    w, h = FEET
    xs = grid(s.W / 2 - s.W / 4 - w / 2, s.W / 2 + s.W / 4 - w / 2)
    at = empty_rect(s, w, h, xs, [0.0])
    return at is not None, (f"clear strip x {_f(at[0])}..{_f(at[0] + w)}"
                            if at else f"no clear {w} x {h} strip at the front")


@check("K20", "breathing room: every other footprint at least 5 cm (0.1) "
              "from the palette's")
def _k20(s):
    all_present(s, "dressing")
    return ring(s, "palette", PALETTE_ROOM)


# ------------------------------- 6: things referred to by their size
@check("K21", "the two longer bits of cutlery (fork, knife: 0.44 vs the "
              "spoon's 0.40) both right of the plate (footprint, level), "
              "gap <= 0.8")
def _k21(s):
    p = "serving_plate_1"
    ok = all(right_of(s, c, p) and s.gap(c, p) <= BY_PLATE
             for c in LONGER_CUTLERY)
    return ok, (f"{', '.join(LONGER_CUTLERY)}; plate x to "
                f"{_f(s.ext(p)[1])}; " + s.xy(p, *LONGER_CUTLERY))


@check("K22", "the wider screen (the monitor: 1.5 vs the laptop's 1.02) on "
              "the right half (x >= W/2 + 0.15)")
def _k22(s):
    return right_half(s, WIDER_SCREEN), f"{WIDER_SCREEN}; " + s.xy(WIDER_SCREEN)


@check("K23", "the smaller thing on the tray (the keys) off the tray "
              "(<= 10% over it) and at the right end (x > 2W/3)")
def _k23(s):
    k = SMALLER_ON_TRAY
    sh = share(s, k, "tray")
    return sh <= OFF and right_end(s, k), (f"{k}, share on the tray "
                                           f"{sh:.0%}; " + s.xy(k, "tray"))


@check("K24", "the two smaller perfumes (small, medium) both left of the "
              "mirror (footprint, level)")
def _k24(s):
    ok = all(left_of(s, p, "mirror") for p in SMALLER_PERFUMES)
    return ok, (f"mirror x from {_f(s.ext('mirror')[0])}; "
                + s.xy("mirror", *SMALLER_PERFUMES))


# -------------------------------------------- 7: a maximum distance
@check("K25", "the glass no more than a hand's breadth from the plate: "
              "footprint gap <= 0.22, not overlapping")
def _k25(s):
    return max_gap(s, "glass_1", "serving_plate_1", HAND)


@check("K26", "the mug and the lamp 5cm apart at most: footprint gap <= "
              "0.12, not overlapping")
def _k26(s):
    return max_gap(s, "mug", "lamp", CM5)


@check("K27", "the two candles nearly touching: footprint gap <= 0.06, not "
              "overlapping")
def _k27(s):
    a, b = every(s, "candle", 2)[:2]
    return max_gap(s, a, b, NEARLY)


@check("K28", "the moisturiser and the serum within 10 cm: footprint gap "
              "<= 0.22, not overlapping")
def _k28(s):
    return max_gap(s, "moisturiser", "serum", CM10_MAX)


# ------------------------ 8: a place, and another thing relative to it
@check("K29", "the plate in the middle (|x-W/2| <= W/4, |y-D/2| <= D/6) AND "
              "the glass just behind it (beyond its far edge, in its "
              "x-range, gap <= 0.25)")
def _k29(s):
    p, g = "serving_plate_1", "glass_1"
    x0, x1, _, y1 = s.ext(p)
    behind = s.y(g) > y1 and x0 <= s.x(g) <= x1 and s.gap(g, p) <= NEAR
    mid = middle(s, p)
    return mid and behind, (f"plate in the middle {mid}, glass just behind "
                            f"{behind} (gap {_f(s.gap(g, p))}); " + s.xy(p, g))


@check("K30", "the lamp in the back left corner (x <= W/4, y >= 3D/4) AND "
              "the mug right in front of it (y < lamp's near edge, |dx| <= "
              "half its width + 0.1, gap <= 0.25)")
def _k30(s):
    lx0, lx1, ly0, _ = s.ext("lamp")
    front = (s.y("mug") < ly0
             and abs(s.x("mug") - s.x("lamp")) <= (lx1 - lx0) / 2 + FRONT_X
             and s.gap("mug", "lamp") <= NEAR)
    c = corner_of(s, "lamp")
    return c == "back left" and front, (f"lamp's corner {c}, mug right in "
                                        f"front {front}; " + s.xy("lamp", "mug"))


@check("K31", "the vase in the front left corner (x <= W/4, y <= D/4) AND "
              "both candles right of it (footprint, level)")
def _k31(s):
    cs = every(s, "candle", 2)[:2]
    c = corner_of(s, "vase")
    right = all(right_of(s, n, "vase") for n in cs)
    return c == "front left" and right, (f"vase's corner {c}, candles right "
                                         f"of it {right}; " + s.xy("vase", *cs))


@check("K32", "the jewellery box in the back right corner (x >= 3W/4, "
              "y >= 3D/4) AND the watch on top of it (>= 90% over it)")
def _k32(s):
    c = corner_of(s, "jewellery_box")
    sh = share(s, "watch", "jewellery_box")
    return c == "back right" and sh >= ON, (f"box's corner {c}, watch's "
                                            f"share on it {sh:.0%}; "
                                            + s.xy("jewellery_box", "watch"))
