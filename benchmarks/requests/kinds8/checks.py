"""One objective geometric check per kinds8 request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``, and
judges the WHOLE wish: every part of it must hold.  The checks use only the
primitives of the shared layout API: ``s.W, s.D, s.x, s.y, s.ext, s.gap,
s.share, s.names, s.xy`` and the objects' poses and sizes in ``s.o``.  The
word-predicates are defined HERE, below, so that this docstring is exactly
what is checked, whatever thresholds the shared runner gives its own helpers.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "front" is the speaker's edge
and "left/right" are as the seated speaker sees them (the table's).
Positions are object centres; extents are the axis-aligned footprint
``s.ext(n)`` = (xmin, xmax, ymin, ymax); a "gap" is the shortest distance
between two footprints (0 when they touch or overlap).  theta is counter-
clockwise seen from above (x towards y), so the speaker's "counterclockwise"
is +theta.

Scale: the 3-unit table is taken as about 1.4 m (the scale kinds6 states), so
1 unit is about 46.7 cm and 1 cm is 3/140 = 0.0214 units.  Lengths named in
the requests: 1 inch = 2.54 cm, 1 foot = 30.5 cm, a hand's width (across the
palm) about 8-10 cm, a finger's width about 1.5-2 cm.  Tolerances, fair to a
reasonable reading:
  "at least" a distance (margins, clear areas): met at the 1.5 m reading
      (the stated length x 3/150, about 7 % short of the 1.4 m reading) or
      better; a hand's width from 8.4 cm, three fingers from 4.7 cm;
  "no more than" a distance: the 1.4 m reading plus 0.02 (about 1 cm);
  orientations: a direction within AXIS_TOL = 10 degrees; a turn by an
      amount within AMOUNT_TOL = 8 degrees of it.
Each stated length is physically possible at the 1.4 m reading: selftest.py's
hand-made layouts meet every one at that stricter reading too (``STRICT``).

Words -> geometry (thresholds a careful human would accept):
  Places (as kinds6):
    left half:                    x <= W/2 - 0.15
    left end / right end:         x < W/3  /  x > 2W/3   (the outer third)
    at the front (of the table):  y < D/3
    close to me / near to me:     y < D/3 and |x - W/2| <= W/3
    a corner:                     both coordinates in the outer quarter:
                                  x <= W/4 or x >= 3W/4, y <= D/4 or
                                  y >= 3D/4 (front-left, front-right,
                                  back-left, back-right)
    the middle of the table (a clear area's centre, J17):
                                  |x - W/2| <= W/4 and |y - D/2| <= D/6
    right in front of me (a clear area's centre, J18):
                                  |x - W/2| <= W/4 and y <= D/3
  Relations:
    A above B (seen from above, J21, as kinds6):  ymin(A) >= ymax(B) - 0.05,
                                  the x-ranges overlap, gap <= 0.5
    A just behind B (J29):        ymin(A) >= ymax(B) - 0.05, A's centre
                                  within B's x-range widened by 0.1 each
                                  side, gap <= 0.3 (about 14 cm)
    A right in front of B (J30):  ymax(A) <= ymin(B) + 0.05, A's centre
                                  within B's x-range widened by 0.1 each
                                  side, gap <= 0.3
    A just to the right of B (J32):  xmin(A) >= xmax(B) - 0.05, A's centre
                                  within B's y-range widened by 0.1 each
                                  side, gap <= 0.2 (about 9 cm)
    A on B (J31):                 at least 90 % of A's footprint over B's
  Kind 1, someone else's seat (J1-J4):
    seated at the left / right end (J2-J4):  each of their things in that
        end's outer third (x < W/3 / x > 2W/3) and not out at the far side
        (y < 2D/3): the sitter may be at the short edge or at that end of
        the front edge, and either reading passes;
    at the head of the table at the left-hand end (J1, two diners): the
        guest's plate is the plate that is not nearest the speaker's seat;
        his things are, for each of napkin, fork, knife, spoon and glass,
        the one nearest his plate; his plate and each of his things at the
        left end (x < W/3), and his plate within the middle half of the depth
        (|y - D/2| <= D/4): the head is the end edge's middle, not a corner.
  Kind 2, a margin in from every edge: the footprint's distance to each of
    the four table edges, min(xmin, W - xmax, ymin, D - ymax), at least
        15 cm (J5):          >= 0.30
        4 inches (J6):       >= 0.20    (10.2 cm)
        half a foot (J7):    >= 0.30    (15.2 cm)
        a hand's width (J8): >= 0.18    (as kinds6's hand)
  Kind 3, an orientation: an object's long axis is its longer size side
    turned by theta, as an angle in [0, 180) from the x axis (left-right is
    0, front-back is 90); a 180-degree turn is not told apart.
        sideways, left to right, parallel with the edge (J9):  the knife's
            long axis within 10 degrees of 0
        about 20 degrees counterclockwise (J10):  the keyboard's long axis
            (0 by default) within 8 degrees of +20
        long side going front to back (J11):  the tray's long axis within 10
            degrees of 90
        a quarter turn (J12):  the hairbrush's long axis (90 by default)
            within 8 degrees of 0 (90 degrees either way)
  Kind 4, one to an end or one to a corner:
        one at each end (J13):  one plate at the left end, the other at the
            right end
        one at one end and one at the other (J14):  the lamp and the mug at
            the two different ends, either way round
        one in each corner / every one its own corner (J15, J16):  each
            object in a corner, no two in the same corner
  Kind 5, clear areas: an axis-aligned rectangle inside the table that no
    object's footprint (its axis-aligned bounding box) enters; its centre
    where the wish puts it.
        a clear square about a foot and a half each way in the middle (J17):
            a square of side >= 0.9 (45.7 cm is 0.98; 0.914 at 1.5 m), centre
            in the middle of the table
        around 40 cm by 30 cm just in front of me (J18):  a rectangle 0.8 x
            0.6, either way round, centre right in front of me
        at least 60 by 60 cm somewhere (J19):  a square of side >= 1.2,
            anywhere on the table
        3 fingers of space all round the palette (J20):  every other
            object's footprint gap to the palette >= 0.10
  Kind 6, picked out by size among their kind (sizes as the objects are
    given: cutlery fork 0.44, knife 0.44, spoon 0.40 long; screens monitor
    1.5 x 0.4, laptop 1.02 x 0.6; vase 0.3, candles 0.24 across; skincare
    moisturiser 0.25, cleanser 0.15, serum 0.12 across):
        the shortest piece of cutlery, above the plate (J21):  the spoon
            above the plate
        the smaller of the two screens, on the left half (J22):  the laptop
            on the left half
        out of the vase and the two candles, the smaller ones to the left
            end (J23):  both candles at the left end
        the most small skincare bottle, to the front near me (J24):  the
            serum close to me
  Kind 7, within a distance (footprint gaps):
        no more than two inches (J25):      glass-plate gap <= 0.13
        right up against, almost touching (J26):  mug-laptop gap <= 0.05
            (about 2 cm)
        no more than a hand apart (J27):    candle-candle gap <= 0.23
        not more than 3 inches gap (J28):   hairbrush-makeup brush gap
            <= 0.19
  Kind 8, a place and a relation to it: BOTH parts.
        the plate at the left end, the glass just behind it (J29)
        the lamp in the back left corner, the mug right in front of it (J30)
        the tray in the back left corner, the vase on it (J31)
        the palette in the front left corner, the lipstick just to the right
            of it (J32)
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
    raise ImportError("kinds8: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import checker  # noqa: E402

CHECKS = {}
# id -> function(s) -> the one length the wish states a bound on (a margin, a
# clear side, a gap), for selftest's STRICT test at the 1.4 m reading.
MEASURES = {}


def cm(v):
    """Centimetres in table units at the 1.4 m reading."""
    return v * 3 / 140


# --- thresholds (see the docstring) -------------------------------------
SIDE_MARGIN = 0.15    # left half: x <= W/2 - SIDE_MARGIN
TOL = 0.05            # footprint tolerance of above / behind / in front / right of
COLUMN = 0.1          # behind / in front / right of: centre within B's range +- this
NEAR_GAP = 0.5        # above: gap at most this
JUST_GAP = 0.3        # just behind / right in front of: gap at most this
JUST_SIDE = 0.2       # just to the right of: gap at most this
ON_SHARE = 0.9        # on: share of A's footprint over B's
AXIS_TOL = 10.0       # degrees, a direction
AMOUNT_TOL = 8.0      # degrees, a turn by an amount
MARGIN_15CM = 0.30    # J5
MARGIN_4IN = 0.20     # J6
MARGIN_HALF_FOOT = 0.30   # J7
MARGIN_HAND = 0.18    # J8
SQUARE_FOOT_HALF = 0.9    # J17
PATCH = (0.8, 0.6)    # J18
SQUARE_60 = 1.2       # J19
FINGERS3 = 0.10       # J20
WITHIN_2IN = 0.13     # J25
TOUCHING = 0.05       # J26
WITHIN_HAND = 0.23    # J27
WITHIN_3IN = 0.19     # J28


check = checker(CHECKS)  # registers each check below in CHECKS


def measure(rid):
    def deco(fn):
        MEASURES[rid] = fn
        return fn
    return deco


# --- word-predicates -----------------------------------------------------
def _f(v):
    return f"{v:.2f}"


def at_front(s, n):
    return s.y(n) < s.D / 3


def left_half(s, n):
    return s.x(n) <= s.W / 2 - SIDE_MARGIN


def left_end(s, n):
    return s.x(n) < s.W / 3


def right_end(s, n):
    return s.x(n) > 2 * s.W / 3


def end_of(s, n):
    return "left" if left_end(s, n) else "right" if right_end(s, n) else None


def close_to_me(s, n):
    return at_front(s, n) and abs(s.x(n) - s.W / 2) <= s.W / 3


def corner_of(s, n):
    """'front-left' etc. when n's centre is in a corner, else None."""
    x, y = s.x(n), s.y(n)
    lr = "left" if x <= s.W / 4 else "right" if x >= 3 * s.W / 4 else None
    fb = "front" if y <= s.D / 4 else "back" if y >= 3 * s.D / 4 else None
    return f"{fb}-{lr}" if lr and fb else None


def in_front_of_seat(s, n, end):
    """n in front of someone seated at the left / right end: that end's outer
    third, not out at the far side (y < 2D/3)."""
    return end_of(s, n) == end and s.y(n) < 2 * s.D / 3


def x_overlap(s, a, b):
    ax0, ax1, _, _ = s.ext(a)
    bx0, bx1, _, _ = s.ext(b)
    return ax0 < bx1 and bx0 < ax1


def above(s, a, b):
    return (s.ext(a)[2] >= s.ext(b)[3] - TOL and x_overlap(s, a, b)
            and s.gap(a, b) <= NEAR_GAP)


def in_column(s, a, b):
    x0, x1, _, _ = s.ext(b)
    return x0 - COLUMN <= s.x(a) <= x1 + COLUMN


def in_row(s, a, b):
    _, _, y0, y1 = s.ext(b)
    return y0 - COLUMN <= s.y(a) <= y1 + COLUMN


def just_behind(s, a, b):
    return (s.ext(a)[2] >= s.ext(b)[3] - TOL and in_column(s, a, b)
            and s.gap(a, b) <= JUST_GAP)


def right_in_front_of(s, a, b):
    return (s.ext(a)[3] <= s.ext(b)[2] + TOL and in_column(s, a, b)
            and s.gap(a, b) <= JUST_GAP)


def just_right_of(s, a, b):
    return (s.ext(a)[0] >= s.ext(b)[1] - TOL and in_row(s, a, b)
            and s.gap(a, b) <= JUST_SIDE)


def on(s, a, b):
    return s.share(a, b) >= ON_SHARE


def margin(s, n):
    """The footprint's least distance to the four table edges."""
    x0, x1, y0, y1 = s.ext(n)
    return min(x0, s.W - x1, y0, s.D - y1)


def long_axis(s, n):
    """The long axis of n, degrees in [0, 180) from the x axis."""
    o = s.o[n]
    length, depth = o["size"]
    a = math.degrees(o["pose"][2]) + (0.0 if length >= depth else 90.0)
    return a % 180.0


def axis_off(a, target):
    """Degrees between two axes (mod 180), in [0, 90]."""
    d = abs(a - target) % 180.0
    return min(d, 180.0 - d)


def every(s, prefix, n):
    """The n objects named prefix*; fewer is a missing object."""
    ns = s.names(prefix)
    if len(ns) < n:
        raise KeyError(f"{prefix} ({len(ns)} of {n})")
    return ns


def _boxes(s, skip=()):
    return [s.ext(n) for n in s.o if n not in skip]


def clear_rect(s, w, h, cx=(None, None), cy=(None, None)):
    """(x0, y0) of a w x h axis-aligned rectangle inside the table that no
    footprint's bounding box enters, its centre within cx x cy (None: the
    table's own limit), or None.  Exact: a rectangle that fits can be slid
    left, then down, until it meets a box, a table edge or a centre limit,
    so it is found among those positions."""
    bx = _boxes(s)
    lo_x = max(0.0, (cx[0] - w / 2) if cx[0] is not None else 0.0)
    hi_x = min(s.W - w, (cx[1] - w / 2) if cx[1] is not None else s.W - w)
    lo_y = max(0.0, (cy[0] - h / 2) if cy[0] is not None else 0.0)
    hi_y = min(s.D - h, (cy[1] - h / 2) if cy[1] is not None else s.D - h)
    if hi_x < lo_x - 1e-12 or hi_y < lo_y - 1e-12:
        return None
    xs = sorted({lo_x} | {b[1] for b in bx if lo_x <= b[1] <= hi_x})
    ys = sorted({lo_y} | {b[3] for b in bx if lo_y <= b[3] <= hi_y})
    eps = 1e-9
    for x0 in xs:
        for y0 in ys:
            if all(min(x0 + w, b[1]) - max(x0, b[0]) <= eps
                   or min(y0 + h, b[3]) - max(y0, b[2]) <= eps for b in bx):
                return x0, y0
    return None


def largest(fits, hi):
    """The largest k in [0, hi] with fits(k) (fits is monotone), to 0.005."""
    lo = 0.0
    if fits(hi):
        return hi
    for _ in range(12):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if fits(mid) else (lo, mid)
    return lo


def min_gap_to_others(s, n):
    others = [o for o in s.o if o != n]
    return min((s.gap(n, o), o) for o in others)


PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")
HIS = ("napkin", "fork", "knife", "spoon", "glass")


# ------------------------- 1: someone else sits at an end or a side
def guest_plate(s):
    """The plate that is not nearest the speaker's seat (W/2, 0)."""
    ps = every(s, "serving_plate", 2)
    me = min(ps, key=lambda p: math.hypot(s.x(p) - s.W / 2, s.y(p)))
    return [p for p in ps if p != me][0]


@check("J1", "the guest's plate (not the one nearest my seat) and his napkin, "
             "fork, knife, spoon, glass (each the one nearest his plate) at "
             "the left end (x < W/3), his plate mid-depth (|y - D/2| <= D/4)")
def _j1(s):
    g = guest_plate(s)
    things = []
    for k in HIS:
        cands = s.names(k)
        if not cands:
            raise KeyError(k)
        things.append(min(cands, key=lambda c: math.hypot(s.x(c) - s.x(g),
                                                          s.y(c) - s.y(g))))
    head = abs(s.y(g) - s.D / 2) <= s.D / 4
    ok = left_end(s, g) and head and all(left_end(s, t) for t in things)
    return ok, f"his plate {g}, head (mid-depth) {head}; " + s.xy(g, *things)


@check("J2", "the laptop in front of a seat at the right end: x > 2W/3 and "
             "y < 2D/3")
def _j2(s):
    return in_front_of_seat(s, "laptop", "right"), s.xy("laptop")


@check("J3", "the remote in front of a seat at the left end: x < W/3 and "
             "y < 2D/3")
def _j3(s):
    r = "remote_controller"
    return in_front_of_seat(s, r, "left"), s.xy(r)


@check("J4", "the jewellery box and the watch both in front of a seat at the "
             "right end: x > 2W/3 and y < 2D/3")
def _j4(s):
    ns = ("jewellery_box", "watch")
    return all(in_front_of_seat(s, n, "right") for n in ns), s.xy(*ns)


# ------------------------------------ 2: a margin in from every edge
def _margin_check(s, n, least):
    m = margin(s, n)
    return m >= least, f"{n}'s least distance to an edge {_f(m)} (want >= {least}); " + s.xy(n)


@check("J5", "the glass's footprint at least 0.30 (15 cm) from each of the "
             "four edges")
def _j5(s):
    return _margin_check(s, "glass_1", MARGIN_15CM)


@check("J6", "the mug's footprint at least 0.20 (4 inches) from each of the "
             "four edges")
def _j6(s):
    return _margin_check(s, "mug", MARGIN_4IN)


@check("J7", "the tray's footprint at least 0.30 (half a foot) from each of "
             "the four edges")
def _j7(s):
    return _margin_check(s, "tray", MARGIN_HALF_FOOT)


@check("J8", "the mirror's footprint at least 0.18 (a hand's width) from "
             "each of the four edges")
def _j8(s):
    return _margin_check(s, "mirror", MARGIN_HAND)


for _rid, _n in (("J5", "glass_1"), ("J6", "mug"), ("J7", "tray"),
                 ("J8", "mirror")):
    MEASURES[_rid] = (lambda n: lambda s: margin(s, n))(_n)


# ------------------------------------------------- 3: an orientation
def _axis_check(s, n, target, tol):
    a = long_axis(s, n)
    off = axis_off(a, target)
    return off <= tol, (f"{n}'s long axis at {a:.1f} deg, {off:.1f} off "
                        f"{target} (tolerance {tol})")


@check("J9", "the knife's long axis left to right: within 10 degrees of the "
             "x axis")
def _j9(s):
    return _axis_check(s, "knife_1", 0.0, AXIS_TOL)


@check("J10", "the keyboard turned about 20 degrees counterclockwise: its "
              "long axis within 8 degrees of +20")
def _j10(s):
    return _axis_check(s, "keyboard", 20.0, AMOUNT_TOL)


@check("J11", "the tray's long side front to back: its long axis within 10 "
              "degrees of the y axis")
def _j11(s):
    return _axis_check(s, "tray", 90.0, AXIS_TOL)


@check("J12", "the hairbrush given a quarter turn: its long axis (front to "
              "back by default) within 8 degrees of left to right")
def _j12(s):
    return _axis_check(s, "hairbrush", 0.0, AMOUNT_TOL)


# ----------------------------------- 4: one to an end, one to a corner
@check("J13", "one plate at the left end (x < W/3), the other at the right "
              "end (x > 2W/3)")
def _j13(s):
    ps = every(s, "serving_plate", 2)[:2]
    ends = sorted(str(end_of(s, p)) for p in ps)
    return ends == ["left", "right"], "ends " + ", ".join(ends) + "; " + s.xy(*ps)


@check("J14", "the lamp and the mug at different ends (one x < W/3, the "
              "other x > 2W/3), either way round")
def _j14(s):
    ends = sorted(str(end_of(s, n)) for n in ("lamp", "mug"))
    return ends == ["left", "right"], (f"lamp {end_of(s, 'lamp')}, mug "
                                       f"{end_of(s, 'mug')}; " + s.xy("lamp", "mug"))


def _corners_check(s, ns):
    cs = {n: corner_of(s, n) for n in ns}
    vals = list(cs.values())
    ok = None not in vals and len(set(vals)) == len(vals)
    return ok, ", ".join(f"{k} {v}" for k, v in cs.items())


@check("J15", "the four magazines each in a corner (outer quarters), no two "
              "in the same corner")
def _j15(s):
    return _corners_check(s, every(s, "magazine", 4))


@check("J16", "the three perfumes each in a corner (outer quarters), no two "
              "in the same corner")
def _j16(s):
    return _corners_check(s, PERFUMES)


# --------------------- 5: a clear area, or space all round a thing
def _middle(s):
    return ((s.W / 4, 3 * s.W / 4), (s.D / 2 - s.D / 6, s.D / 2 + s.D / 6))


def _front_of_me(s):
    return ((s.W / 4, 3 * s.W / 4), (None, s.D / 3))


@measure("J17")
def _m17(s):
    cx, cy = _middle(s)
    return largest(lambda k: clear_rect(s, k, k, cx, cy) is not None,
                   min(s.W, s.D))


@check("J17", "a clear square of side >= 0.9 (a foot and a half) whose "
              "centre is in the middle (|x - W/2| <= W/4, |y - D/2| <= D/6)")
def _j17(s):
    cx, cy = _middle(s)
    r = clear_rect(s, SQUARE_FOOT_HALF, SQUARE_FOOT_HALF, cx, cy)
    return r is not None, (f"largest clear square in the middle "
                           f"{_f(_m17(s))}" + (f", one at {_f(r[0])},{_f(r[1])}" if r else ""))


def _patch_fits(s, k):
    cx, cy = _front_of_me(s)
    w, h = PATCH
    return (clear_rect(s, w * k, h * k, cx, cy) is not None
            or clear_rect(s, h * k, w * k, cx, cy) is not None)


@measure("J18")
def _m18(s):
    """The largest clear 4:3 patch in front of me, as its long side."""
    return PATCH[0] * largest(lambda k: _patch_fits(s, k), 2.0)


@check("J18", "a clear 0.8 x 0.6 rectangle (40 x 30 cm, either way round) "
              "whose centre is right in front of me (|x - W/2| <= W/4, "
              "y <= D/3)")
def _j18(s):
    ok = _patch_fits(s, 1.0)
    return ok, f"largest clear 4:3 patch in front of me {_f(_m18(s))} long"


@measure("J19")
def _m19(s):
    return largest(lambda k: clear_rect(s, k, k) is not None, min(s.W, s.D))


@check("J19", "a clear square of side >= 1.2 (60 x 60 cm) anywhere on the "
              "table")
def _j19(s):
    r = clear_rect(s, SQUARE_60, SQUARE_60)
    return r is not None, f"largest clear square {_f(_m19(s))}"


@measure("J20")
def _m20(s):
    return min_gap_to_others(s, "palette")[0]


@check("J20", "every other object's footprint at least 0.10 (3 fingers) "
              "from the palette's")
def _j20(s):
    g, o = min_gap_to_others(s, "palette")
    return g >= FINGERS3, f"nearest to the palette: {o}, gap {_f(g)}"


# ---------------------- 6: picked out by size among their kind
@check("J21", "the shortest cutlery (the spoon, 0.40 against 0.44) above the "
              "plate: beyond its far edge, in its column, gap <= 0.5")
def _j21(s):
    sp, p = "spoon_1", "serving_plate_1"
    return above(s, sp, p), f"gap {_f(s.gap(sp, p))}; " + s.xy(sp, p)


@check("J22", "the smaller screen (the laptop) on the left half "
              "(x <= W/2 - 0.15)")
def _j22(s):
    return left_half(s, "laptop"), s.xy("laptop")


@check("J23", "the smaller ones of the vase and candles (both candles) at "
              "the left end (x < W/3)")
def _j23(s):
    cs = every(s, "candle", 2)
    return all(left_end(s, c) for c in cs), s.xy(*cs)


@check("J24", "the smallest skincare bottle (the serum) close to me "
              "(y < D/3, |x - W/2| <= W/3)")
def _j24(s):
    return close_to_me(s, "serum"), s.xy("serum")


# ------------------------ 7: within a distance, or almost touching
def _gap_check(s, a, b, most):
    g = s.gap(a, b)
    return g <= most, f"gap {_f(g)} (want <= {most}); " + s.xy(a, b)


@check("J25", "the glass-plate footprint gap <= 0.13 (two inches)")
def _j25(s):
    return _gap_check(s, "glass_1", "serving_plate_1", WITHIN_2IN)


@check("J26", "the mug almost touching the laptop: footprint gap <= 0.05")
def _j26(s):
    return _gap_check(s, "mug", "laptop", TOUCHING)


@check("J27", "the two candles' footprint gap <= 0.23 (a hand)")
def _j27(s):
    c1, c2 = every(s, "candle", 2)[:2]
    return _gap_check(s, c1, c2, WITHIN_HAND)


@check("J28", "the hairbrush-makeup brush footprint gap <= 0.19 (3 inches)")
def _j28(s):
    return _gap_check(s, "hairbrush", "makeup_brush", WITHIN_3IN)


for _rid, _a, _b in (("J25", "glass_1", "serving_plate_1"),
                     ("J27", "candle_1", "candle_2"),
                     ("J28", "hairbrush", "makeup_brush")):
    MEASURES[_rid] = (lambda a, b: lambda s: s.gap(a, b))(_a, _b)


# --------------- 8: one thing at a place, another relative to it
@check("J29", "the plate at the left end (x < W/3) AND the glass just behind "
              "it (beyond its back edge, in its column, gap <= 0.3)")
def _j29(s):
    p, g = "serving_plate_1", "glass_1"
    a, b = left_end(s, p), just_behind(s, g, p)
    return a and b, (f"plate at left end {a}, glass just behind {b}, gap "
                     f"{_f(s.gap(g, p))}; " + s.xy(p, g))


@check("J30", "the lamp in the back left corner (x <= W/4, y >= 3D/4) AND "
              "the mug right in front of it (before its front edge, in its "
              "column, gap <= 0.3)")
def _j30(s):
    a = corner_of(s, "lamp") == "back-left"
    b = right_in_front_of(s, "mug", "lamp")
    return a and b, (f"lamp in the back left corner {a}, mug in front {b}, "
                     f"gap {_f(s.gap('mug', 'lamp'))}; " + s.xy("lamp", "mug"))


@check("J31", "the tray in the back left corner (x <= W/4, y >= 3D/4) AND "
              "the vase on it (>= 90% of its footprint over the tray's)")
def _j31(s):
    a = corner_of(s, "tray") == "back-left"
    sh = s.share("vase", "tray")
    return a and on(s, "vase", "tray"), (f"tray in the back left corner {a}, vase's "
                                  f"share on it {sh:.0%}; " + s.xy("tray", "vase"))


@check("J32", "the palette in the front left corner (x <= W/4, y <= D/4) AND "
              "the lipstick just to the right of it (beyond its right edge, "
              "in its row, gap <= 0.2)")
def _j32(s):
    a = corner_of(s, "palette") == "front-left"
    b = just_right_of(s, "lipstick", "palette")
    return a and b, (f"palette in the front left corner {a}, lipstick just "
                     f"right {b}, gap {_f(s.gap('lipstick', 'palette'))}; "
                     + s.xy("palette", "lipstick"))
