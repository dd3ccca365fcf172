"""One objective geometric check per kinds9 request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``, and
judges the WHOLE wish: every part of it must hold.  The checks use only the
primitives of the shared layout API: ``s.W, s.D, s.x, s.y, s.ext, s.gap,
s.share, s.names, s.xy`` and the objects' poses and sizes in ``s.o`` (for
long axes).  The word-predicates are defined HERE, below, so that this
docstring is exactly what is checked, whatever thresholds the shared runner
gives its own helpers.  A missing object fails the check (``KeyError`` ->
``(False, "missing object ...")``, family_defaults.checker) instead of
raising.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "front" is the speaker's edge
and "left/right" are as the seated speaker sees them (the table's; the one
diner of DINING_ONE sits at the front, so his left is the table's left).
Positions are object centres; extents are the axis-aligned footprint
``s.ext(n)`` = (xmin, xmax, ymin, ymax); a "gap" is the shortest distance
between two footprints (0 when they touch or overlap); a "share" is the part
of one footprint lying over another's.

Scale (as kinds6 / kinds8): the 3-unit table is taken as about 1.4 m, so 1
unit is about 46.7 cm and 1 cm is 3/140 = 0.0214 units; the 1.5 m reading is
1 cm = 3/150 = 0.02 units.  Body and rough measures: a palm / a hand's width
/ a hand's breadth about 9 cm, a finger's width about 1.75 cm, a foot 30.48
cm, an inch 2.54 cm.  Tolerances, fair to a reasonable reading:
  "at least X" / "X away from":  >= X at the 1.5 m reading (about 7 % short
      of the 1.4 m reading);
  "within X" / "no more than X": <= X at the 1.4 m reading + 0.02 (~1 cm);
  "about X" (a gap, or space between two things): between 0.6 x X at the
      1.5 m reading and 1.5 x X at the 1.4 m reading + 0.02;
each stated length is physically possible at the 1.4 m reading: the
self-test's hand-made layouts meet every one there too (``STRICT``).

Words -> geometry (thresholds a careful human would accept):
  Places:
    left end / right end:         x < W/3  /  x > 2W/3   (the outer third)
    at the back (of the table):   y >= 2D/3
    a corner:                     both coordinates in the outer quarter:
                                  x <= W/4 or x >= 3W/4, y <= D/4 or
                                  y >= 3D/4
    the middle of the table:      |x - W/2| <= W/4 and |y - D/2| <= D/6
  Relations:
    A on B (travels with it):     share of A over B >= 0.9
    A off B:                      share of A over B <= 0.1
    A and B in one pile / stack:  the larger of the two shares (A over B, B
                                  over A) >= 0.6 (a footprint cannot tell
                                  which is on top, so either way passes)
    still stacked (a pile of n):  every pair's larger share >= 0.8
    A on B's right / left (kinds 4 and 8; B a thing, or a pile as the box
                                  round its members):
        clear of B on that side:  xmin(A) >= xmax(B) - 0.05 (right) /
                                  xmax(A) <= xmin(B) + 0.05 (left)
        level with B ("same distance back", "level with", "alongside"):
                                  |y(A) - y(B)| <= 0.15 (~7 cm)
        beside it:                gap <= 0.3 (~14 cm); "just left of" the
                                  napkin (G27): gap <= 0.2 (~9 cm)
    A to the left of B, not in front of it (G24):  x(A) < xmin(B), the
                                  y-ranges of the footprints overlap (side by
                                  side, not one in front), gap <= 0.3
    A right in front of B (G26):  ymax(A) <= ymin(B) + 0.05, x(A) within B's
                                  x-range widened by 0.1 each side, gap <= 0.3
  Kind 1, a distance in a body or rough measure (footprint gaps, or the
    footprint's distance to an edge or to the speaker's seat (W/2, 0)):
        glass within a palm of my plate (G1):  gap <= 0.213 (9 cm + 1 cm)
        mouse at least a hand's width away from the keyboard (G2):
            gap >= 0.18
        about a hand's breadth between the monitor and the back edge (G3):
            D - ymax(monitor) in [0.108, 0.310]
        about two fingers of space between the lipstick and the palette
            (G4):  gap in [0.042, 0.133]
        the little perfume (perfume_small) no more than a foot from where I
            sit (G5):  its footprint's nearest point within 0.673 of (W/2, 0)
  Kind 2, a named group to a place: EVERY member there.
        my whole place setting (all six DINING_ONE objects) at the left end
            (G6)
        all the cutlery (both forks, knives, spoons) in the middle (G7)
        the tray in the back right corner AND the keys and the remote (the
            things kept on it) each still on it (G8)
        all my skincare (moisturiser, cleanser, serum) at the right end (G9)
  Kind 3, separate things gathered into one pile at a place: one pile AND
    each member at the place.
        both plates one pile, both at the left end (G10)
        keys and remote one pile, both in the front left corner (G11)
        palette and jewellery box one stack, both in the front left corner
            (G12)
  Kind 4, a possessive side (clear of B on that side, level, beside):
        the mug on the lamp's right, same distance back (G13)
        the keys on the magazines' (the pile's box) right, level (G14)
        the knife on the fork's left, right alongside (G15)
  Kind 5, a line: "one behind the other" / "from front to back" means the
    centres' x-spread <= 0.15 (one column) and, taken front to back, each
    one's footprint behind the one before: ymin(next) >= ymax(prev) - 0.05;
    "along the right-hand edge" means each footprint within 0.15 (~7 cm) of
    the right edge (W - xmax <= 0.15) and, front to back, each behind the one
    before as above.  A stated order is the order front to back ("nearest
    me first").
        knife, spoon, glass one behind the other, knife nearest (G16)
        mouse, mug, lamp along the right edge, in that order from me (G17)
        vase and both candles in a line front to back, any order (G18)
        serum, cleanser, moisturiser front to back, in that order (G19)
  Kind 6, a keep-out zone: no footprint enters the zone by more than 0.03
    (~1.4 cm); the objects named as allowed are exempt.
        the right half (x > W/2) clear: every xmax <= W/2 + 0.03 (G20)
        nothing on the back half (y > D/2) but the monitor: every other
            ymax <= D/2 + 0.03 (G21)
        the left third (x < W/3) empty: every xmin >= W/3 - 0.03 (G22)
        everything off the front-to-back crack down the middle (x = W/2):
            no footprint with xmin < W/2 - 0.03 and xmax > W/2 + 0.03 (G23)
  Kind 7, a conditional or hypothetical wish: judged as the plain wish.
        the laptop to the left of the monitor, not in front of it (G24)
        both candles at the back (G25)
        the watch right in front of the mirror (G26)
  Kind 8, off what it sits on and beside it: BOTH parts.
        the fork off the napkin AND just left of the napkin, level (G27)
        the keys off the tray AND on the tray's left, level, beside (G28)
        exactly one magazine off each of the others (share <= 0.1 both
            ways), the other three still stacked, AND the lone one on the
            pile's (the three's box) right, level, beside (G29)
  Kind 9, a quarter turn: an object's long axis is its longer size side
    turned by theta, as an angle in [0, 180) from the x axis (left-right is
    0, front-back is 90); within AXIS_TOL = 10 degrees of the direction asked.
        the laptop (long side left-right by default) long side front to back
            (G30)
        every magazine long side left to right (front to back by default)
            AND the four still one stack (G31)
        the palette (long side left-right by default) long side front to
            back (G32)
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
    raise ImportError("kinds9: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import COFFEE, DINING_ONE, DRESSING, STUDY, checker  # noqa: E402

CHECKS = {}
# id -> function(s) -> the one length the wish states a bound on, for
# selftest's STRICT test at the 1.4 m reading.
MEASURES = {}


def cm(v):
    """Centimetres in table units at the 1.4 m reading."""
    return v * 3 / 140


def cm15(v):
    """Centimetres in table units at the 1.5 m reading."""
    return v * 3 / 150


HAND_CM = 9.0
FINGER_CM = 1.75
FOOT_CM = 30.48


def at_least(v_cm):
    return cm15(v_cm)


def at_most(v_cm):
    return cm(v_cm) + 0.02


def about(v_cm):
    return 0.6 * cm15(v_cm), 1.5 * cm(v_cm) + 0.02


# --- thresholds (see the docstring) -------------------------------------
PALM_MAX = at_most(HAND_CM)            # G1  0.213
HAND_MIN = at_least(HAND_CM)           # G2  0.18
HAND_ABOUT = about(HAND_CM)            # G3  0.108 .. 0.309
FINGERS2_ABOUT = about(2 * FINGER_CM)  # G4  0.042 .. 0.1325
FOOT_MAX = at_most(FOOT_CM)            # G5  0.673
ON_SHARE = 0.9
OFF_SHARE = 0.1
PILE_SHARE = 0.6
STACKED_SHARE = 0.8
SIDE_TOL = 0.05       # clear of B on a side / in front, footprint tolerance
LEVEL = 0.15          # level with: centres' y within this
BESIDE = 0.3          # beside: gap at most this
JUST_BESIDE = 0.2     # "just left of" (G27)
COLUMN = 0.1          # right in front of: centre within B's x-range +- this
LINE_SPREAD = 0.15    # a front-to-back line: centres' x within this
LINE_TOL = 0.05       # each behind the one before: footprint tolerance
EDGE_NEAR = 0.15      # along an edge: footprint within this of it
ZONE_TOL = 0.03       # a keep-out zone may be entered by this much
AXIS_TOL = 10.0       # degrees

check = checker(CHECKS)  # registers each check below in CHECKS


def measure(rid):
    def deco(fn):
        MEASURES[rid] = fn
        return fn
    return deco


# --- word-predicates -----------------------------------------------------
def _f(v):
    return f"{v:.2f}"


def left_end(s, n):
    return s.x(n) < s.W / 3


def right_end(s, n):
    return s.x(n) > 2 * s.W / 3


def at_back(s, n):
    return s.y(n) >= 2 * s.D / 3


def middle(s, n):
    return (abs(s.x(n) - s.W / 2) <= s.W / 4
            and abs(s.y(n) - s.D / 2) <= s.D / 6)


def corner_of(s, n):
    """'front-left' etc. when n's centre is in a corner, else None."""
    x, y = s.x(n), s.y(n)
    lr = "left" if x <= s.W / 4 else "right" if x >= 3 * s.W / 4 else None
    fb = "front" if y <= s.D / 4 else "back" if y >= 3 * s.D / 4 else None
    return f"{fb}-{lr}" if lr and fb else None


def pile_share(s, a, b):
    return max(s.share(a, b), s.share(b, a))


def every(s, prefix, n):
    """The n objects named prefix*; fewer is a missing object."""
    ns = s.names(prefix)
    if len(ns) < n:
        raise KeyError(f"{prefix} ({len(ns)} of {n})")
    return ns


def need(s, *ns):
    for n in ns:
        if n not in s.o:
            raise KeyError(n)


def box_of(s, ns):
    """(xmin, xmax, ymin, ymax, cx, cy) of the box round ns' footprints."""
    es = [s.ext(n) for n in ns]
    x0, x1 = min(e[0] for e in es), max(e[1] for e in es)
    y0, y1 = min(e[2] for e in es), max(e[3] for e in es)
    return x0, x1, y0, y1, (x0 + x1) / 2, (y0 + y1) / 2


def side_of(s, a, bs, side, most=BESIDE):
    """(ok, words): a on the `side` of bs (one thing or a pile): clear of its
    box on that side, level with the box's centre, gap to the nearest member
    at most `most`."""
    x0, x1, _y0, _y1, _cx, cy = box_of(s, bs)
    ax0, ax1, _, _ = s.ext(a)
    clear = ax0 >= x1 - SIDE_TOL if side == "right" else ax1 <= x0 + SIDE_TOL
    dy = abs(s.y(a) - cy)
    g = min(s.gap(a, b) for b in bs)
    ok = clear and dy <= LEVEL and g <= most
    return ok, (f"{a} clear on the {side} {clear}, level offset {_f(dy)}, gap "
                f"{_f(g)}; " + s.xy(a, *bs))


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


def stacked(s, ns, least=STACKED_SHARE):
    """The smallest pairwise larger share among ns."""
    vals = [pile_share(s, a, b) for i, a in enumerate(ns) for b in ns[i + 1:]]
    return min(vals) >= least, min(vals) if vals else 1.0


def behind_each(s, ns):
    """(ok, words): ns taken in the given order, each footprint behind the one
    before (ymin(next) >= ymax(prev) - LINE_TOL)."""
    bad = [f"{b} not behind {a}" for a, b in zip(ns, ns[1:])
           if s.ext(b)[2] < s.ext(a)[3] - LINE_TOL]
    return not bad, ", ".join(bad) or "each behind the one before"


def column(s, ns, ordered=True):
    """(ok, words): ns one behind another in one column (x-spread <=
    LINE_SPREAD), in the given order front to back (or in any order)."""
    order = list(ns) if ordered else sorted(ns, key=s.y)
    spread = max(s.x(n) for n in ns) - min(s.x(n) for n in ns)
    ok_b, words = behind_each(s, order)
    return spread <= LINE_SPREAD and ok_b, (f"x spread {_f(spread)}; "
                                             f"{words}; " + s.xy(*order))


def seat_distance(s, n):
    """The least distance from n's footprint to the speaker's seat (W/2, 0)."""
    x0, x1, y0, y1 = s.ext(n)
    px, py = s.W / 2, 0.0
    dx = max(x0 - px, 0.0, px - x1)
    dy = max(y0 - py, 0.0, py - y1)
    return math.hypot(dx, dy)


PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")
SKINCARE = ("moisturiser", "cleanser", "serum")


# ---------------------------------------- 1: a distance in a body measure
def _band(v, lo_hi):
    lo, hi = lo_hi
    return lo <= v <= hi


@measure("G1")
def _m1(s):
    return s.gap("glass_1", "serving_plate_1")


@check("G1", "the glass's footprint within a palm of the plate's: gap <= "
             "0.213 (9 cm + 1 cm)")
def _g1(s):
    g = _m1(s)
    return g <= PALM_MAX, f"gap {_f(g)}; " + s.xy("glass_1", "serving_plate_1")


@measure("G2")
def _m2(s):
    return s.gap("mouse", "keyboard")


@check("G2", "the mouse at least a hand's width from the keyboard: footprint "
             "gap >= 0.18")
def _g2(s):
    g = _m2(s)
    return g >= HAND_MIN, f"gap {_f(g)}; " + s.xy("mouse", "keyboard")


@measure("G3")
def _m3(s):
    return s.D - s.ext("monitor")[3]


@check("G3", "about a hand's breadth between the monitor and the back edge: "
             "D - ymax(monitor) in [0.108, 0.31]")
def _g3(s):
    v = _m3(s)
    return _band(v, HAND_ABOUT), f"monitor to back edge {_f(v)}; " + s.xy("monitor")


@measure("G4")
def _m4(s):
    return s.gap("lipstick", "palette")


@check("G4", "about two fingers of space between the lipstick and the "
             "palette: footprint gap in [0.042, 0.133]")
def _g4(s):
    g = _m4(s)
    return _band(g, FINGERS2_ABOUT), f"gap {_f(g)}; " + s.xy("lipstick", "palette")


@measure("G5")
def _m5(s):
    return seat_distance(s, "perfume_small")


@check("G5", "the little perfume's footprint within a foot of the speaker's "
             "seat (W/2, 0): <= 0.673")
def _g5(s):
    d = _m5(s)
    return d <= FOOT_MAX, f"distance to my seat {_f(d)}; " + s.xy("perfume_small")


# ------------------------------------------------ 2: a group to a place
def _all(s, ns, pred, label):
    bad = [n for n in ns if not pred(s, n)]
    return not bad, (f"not {label}: {', '.join(bad)}" if bad else f"all {label}") + "; " + s.xy(*ns)


SETTING1 = ("serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1",
            "glass_1")


@check("G6", "my whole place setting (plate, napkin, fork, knife, spoon, "
             "glass) each at the left end (x < W/3)")
def _g6(s):
    need(s, *SETTING1)
    return _all(s, SETTING1, left_end, "at the left end")


@check("G7", "all the cutlery (both forks, both knives, both spoons) in the "
             "middle (|x - W/2| <= W/4, |y - D/2| <= D/6)")
def _g7(s):
    ns = every(s, "fork", 2) + every(s, "knife", 2) + every(s, "spoon", 2)
    return _all(s, ns, middle, "in the middle")


@check("G8", "the tray in the back right corner (x >= 3W/4, y >= 3D/4) AND "
             "the keys and the remote each still on it (share >= 0.9)")
def _g8(s):
    need(s, "tray", "keys", "remote_controller")
    c = corner_of(s, "tray")
    sh = {n: s.share(n, "tray") for n in ("keys", "remote_controller")}
    ok = c == "back-right" and all(v >= ON_SHARE for v in sh.values())
    return ok, (f"tray corner {c}; on the tray: "
                + ", ".join(f"{k} {v:.0%}" for k, v in sh.items()) + "; "
                + s.xy("tray", "keys", "remote_controller"))


@check("G9", "all my skincare (moisturiser, cleanser, serum) each at the "
             "right end (x > 2W/3)")
def _g9(s):
    need(s, *SKINCARE)
    return _all(s, SKINCARE, right_end, "at the right end")


# ------------------------------------ 3: gathered into one pile at a place
def _pile_at(s, a, b, place, label):
    need(s, a, b)
    sh = pile_share(s, a, b)
    where = [n for n in (a, b) if not place(s, n)]
    ok = sh >= PILE_SHARE and not where
    return ok, (f"pile share {sh:.0%}; not {label}: {', '.join(where) or '-'}; "
                + s.xy(a, b))


@check("G10", "both plates one pile (larger share >= 0.6) AND both at the "
              "left end (x < W/3)")
def _g10(s):
    a, b = every(s, "serving_plate", 2)[:2]
    return _pile_at(s, a, b, left_end, "at the left end")


def _front_left(s, n):
    return corner_of(s, n) == "front-left"


@check("G11", "the keys and the remote one pile (larger share >= 0.6) AND "
              "both in the front left corner (x <= W/4, y <= D/4)")
def _g11(s):
    return _pile_at(s, "keys", "remote_controller", _front_left,
                    "in the front left corner")


@check("G12", "the palette and the jewellery box one stack (larger share >= "
              "0.6) AND both in the front left corner (x <= W/4, y <= D/4)")
def _g12(s):
    return _pile_at(s, "palette", "jewellery_box", _front_left,
                    "in the front left corner")


# ------------------------------------------------ 4: a possessive side
@check("G13", "the mug on the lamp's right: xmin(mug) >= xmax(lamp) - 0.05, "
              "|dy| <= 0.15, gap <= 0.3")
def _g13(s):
    need(s, "mug", "lamp")
    return side_of(s, "mug", ["lamp"], "right")


@check("G14", "the keys on the magazine pile's right: xmin(keys) >= the "
              "pile's xmax - 0.05, |dy| to the pile's centre <= 0.15, gap "
              "<= 0.3")
def _g14(s):
    need(s, "keys")
    return side_of(s, "keys", every(s, "magazine", 4), "right")


@check("G15", "the knife on the fork's left: xmax(knife) <= xmin(fork) + "
              "0.05, |dy| <= 0.15, gap <= 0.3")
def _g15(s):
    need(s, "knife_1", "fork_1")
    return side_of(s, "knife_1", ["fork_1"], "left")


# --------------------------------------------------- 5: a line
@check("G16", "knife, spoon, glass one behind the other, knife nearest: "
              "x-spread <= 0.15, each behind the one before in that order")
def _g16(s):
    ns = ("knife_1", "spoon_1", "glass_1")
    need(s, *ns)
    return column(s, ns)


@check("G17", "mouse, mug, lamp along the right edge (each W - xmax <= "
              "0.15), front to back in that order, each behind the one "
              "before")
def _g17(s):
    ns = ("mouse", "mug", "lamp")
    need(s, *ns)
    far = {n: s.W - s.ext(n)[1] for n in ns}
    ok_b, words = behind_each(s, ns)
    ok = all(v <= EDGE_NEAR for v in far.values()) and ok_b
    return ok, ("to the right edge: " + ", ".join(f"{k} {_f(v)}" for k, v in far.items())
                + f"; {words}; " + s.xy(*ns))


@check("G18", "the vase and both candles in one front-to-back line, any "
              "order: x-spread <= 0.15, each behind the one before")
def _g18(s):
    ns = ["vase"] + every(s, "candle", 2)
    need(s, "vase")
    return column(s, ns, ordered=False)


@check("G19", "serum, cleanser, moisturiser front to back in that order: "
              "x-spread <= 0.15, each behind the one before")
def _g19(s):
    ns = ("serum", "cleanser", "moisturiser")
    need(s, *ns)
    return column(s, ns)


# --------------------------------------------------- 6: a keep-out zone
def _zone(s, enters, allowed=()):
    bad = [n for n in s.o if n not in allowed and enters(s.ext(n))]
    return not bad, ("in the zone: " + ", ".join(
        f"{n} {tuple(round(v, 2) for v in s.ext(n))}" for n in bad)
        if bad else "zone clear")


@check("G20", "the right half clear: every footprint's xmax <= W/2 + 0.03")
def _g20(s):
    need(s, *DINING_ONE)
    return _zone(s, lambda e: e[1] > s.W / 2 + ZONE_TOL)


@check("G21", "nothing but the monitor on the back half: every other "
              "footprint's ymax <= D/2 + 0.03")
def _g21(s):
    need(s, *STUDY)
    return _zone(s, lambda e: e[3] > s.D / 2 + ZONE_TOL, allowed=("monitor",))


@check("G22", "the left third empty: every footprint's xmin >= W/3 - 0.03")
def _g22(s):
    need(s, *COFFEE)
    return _zone(s, lambda e: e[0] < s.W / 3 - ZONE_TOL)


@check("G23", "everything off the front-to-back crack at x = W/2: no "
              "footprint with xmin < W/2 - 0.03 and xmax > W/2 + 0.03")
def _g23(s):
    need(s, *DRESSING)
    return _zone(s, lambda e: e[0] < s.W / 2 - ZONE_TOL
                 and e[1] > s.W / 2 + ZONE_TOL)


# --------------------------------------------- 7: conditional / hypothetical
@check("G24", "the laptop to the left of the monitor, not in front: x(laptop) "
              "< xmin(monitor), y-ranges overlap, gap <= 0.3")
def _g24(s):
    need(s, "laptop", "monitor")
    lx0, lx1, ly0, ly1 = s.ext("laptop")
    mx0, mx1, my0, my1 = s.ext("monitor")
    left = s.x("laptop") < mx0
    level = min(ly1, my1) - max(ly0, my0) > 0
    g = s.gap("laptop", "monitor")
    return left and level and g <= BESIDE, (
        f"centre left of the monitor {left}, side by side {level}, gap {_f(g)}; "
        + s.xy("laptop", "monitor"))


@check("G25", "both candles at the back (y >= 2D/3)")
def _g25(s):
    return _all(s, every(s, "candle", 2), at_back, "at the back")


@check("G26", "the watch right in front of the mirror: ymax(watch) <= "
              "ymin(mirror) + 0.05, x within its x-range +- 0.1, gap <= 0.3")
def _g26(s):
    need(s, "watch", "mirror")
    x0, x1, y0, _ = s.ext("mirror")
    front = s.ext("watch")[3] <= y0 + SIDE_TOL
    col = x0 - COLUMN <= s.x("watch") <= x1 + COLUMN
    g = s.gap("watch", "mirror")
    return front and col and g <= BESIDE, (
        f"before its front edge {front}, in its column {col}, gap {_f(g)}; "
        + s.xy("watch", "mirror"))


# ------------------------------------- 8: off what it sits on, beside it
@check("G27", "the fork off the napkin (share <= 0.1) AND just left of it: "
              "xmax(fork) <= xmin(napkin) + 0.05, |dy| <= 0.15, gap <= 0.2")
def _g27(s):
    need(s, "fork_1", "napkin_1")
    sh = s.share("fork_1", "napkin_1")
    ok, words = side_of(s, "fork_1", ["napkin_1"], "left", JUST_BESIDE)
    return sh <= OFF_SHARE and ok, f"fork's share on the napkin {sh:.0%}; {words}"


@check("G28", "the keys off the tray (share <= 0.1) AND on its left: "
              "xmax(keys) <= xmin(tray) + 0.05, |dy| <= 0.15, gap <= 0.3")
def _g28(s):
    need(s, "keys", "tray")
    sh = s.share("keys", "tray")
    ok, words = side_of(s, "keys", ["tray"], "left")
    return sh <= OFF_SHARE and ok, f"keys' share on the tray {sh:.0%}; {words}"


@check("G29", "exactly one magazine off the others (share <= 0.1 both ways), "
              "the other three still stacked (>= 0.8), AND the lone one on "
              "the three's right: clear of them, |dy| <= 0.15, gap <= 0.3")
def _g29(s):
    ms = every(s, "magazine", 4)
    lone = [m for m in ms
            if all(max(s.share(m, o), s.share(o, m)) <= OFF_SHARE
                   for o in ms if o != m)]
    if len(lone) != 1:
        return False, f"{len(lone)} magazines off the others; " + s.xy(*ms)
    rest = [m for m in ms if m != lone[0]]
    st, least = stacked(s, rest)
    ok, words = side_of(s, lone[0], rest, "right")
    return st and ok, (f"lone {lone[0]}, the rest stacked {st} (least share "
                       f"{least:.0%}); {words}")


# ------------------------------------------------- 9: a quarter turn
def _axis(s, n, target):
    a = long_axis(s, n)
    off = axis_off(a, target)
    return off <= AXIS_TOL, f"{n} long axis {a:.1f} deg, {off:.1f} off {target:.0f}"


@check("G30", "the laptop's long side front to back: long axis within 10 "
              "degrees of the y axis")
def _g30(s):
    return _axis(s, "laptop", 90.0)


@check("G31", "every magazine's long side left to right (long axis within 10 "
              "degrees of the x axis) AND the four still one stack (every "
              "pair's larger share >= 0.8)")
def _g31(s):
    ms = every(s, "magazine", 4)
    axes = [_axis(s, m, 0.0) for m in ms]
    st, least = stacked(s, ms)
    ok = all(a[0] for a in axes) and st
    return ok, "; ".join(a[1] for a in axes) + f"; stacked {st} (least {least:.0%})"


@check("G32", "the palette's long side front to back: long axis within 10 "
              "degrees of the y axis")
def _g32(s):
    return _axis(s, "palette", 90.0)
