"""One objective geometric check per kinds3 request (see requests.py).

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
between two footprints (0 when they touch or overlap).  On a 3-unit table of
about 1.4 m, 0.1 is about 4.5 cm.

Words -> geometry (thresholds a careful human would accept):
  column / x-ranges overlap:  A's footprint and B's share some x (A is in
                            B's column, seen from the speaker)
  level with B (for "left of" / "right of"):  A's y-range overlaps B's
                            y-range widened by 0.25 either way (a glass a
                            little above or below the plate's line still
                            reads as on its left)
  A above B (kind 1):       as a table is seen from above, NOT stacked: A is
                            beyond B, farther from the speaker: A's footprint
                            starts at or beyond B's far edge (ymin(A) >=
                            ymax(B) - 0.05), the x-ranges overlap, and the
                            footprint gap is at most 0.5 (just past it, not
                            across the table)
  A below B (kind 1):       the mirror image: nearer the speaker (ymax(A) <=
                            ymin(B) + 0.05), x-ranges overlap, gap <= 0.5
  at the bottom of the desk / at the top of the table (kind 1):  the near
                            third y < D/3 / the far third y > 2D/3
  at the front / at the back, near the front, towards the back, along the
  back edge:                y < D/3  /  y > 2D/3   (the near / far third)
  left side / right side (left-hand side):  x <= W/2 - 0.15  /
                            x >= W/2 + 0.15 (within 0.15 of the middle line
                            still reads as "in the middle")
  left end / right end, near / over at the right(-hand) end:  x < W/3  /
                            x > 2W/3   (the outer third)
  A left of B / A right of B:  A's footprint lies left (right) of B's, with a
                            0.05 tolerance (xmax(A) <= xmin(B) + 0.05), and A
                            is level with B (above)
  A behind B (plain, Q8):   the same as "A above B"
  next to / beside / by:    footprint gap <= 0.2 (about 9 cm)
  manner words (kind 2):    add nothing to the place ("rolled up beside" is
                            "beside"); "standing neatly in a line along the
                            back edge" (Q7): both candles at the back and
                            their centres' y within 0.1 of each other
  Negated places (kind 3), read broadly, so that the layout really avoids
  what the speaker does not want:
    not to the left of B:   A's centre is not left of B's left edge,
                            x(A) >= xmin(B)
    not behind B:           not (A's centre farther than B's far edge,
                            y(A) > ymax(B), with the x-ranges overlapping)
    not in front of B:      not (A's centre nearer than B's centre, y(A) <
                            y(B), with the x-ranges overlapping: A would
                            hide B from the speaker)
    not next to B:          footprint gap > 0.2
  Movement (kind 5), from the thing's default place (the pose recorded in
  family_defaults.DEFAULTS for this family and set of objects):
    push back a bit:        y at least 0.1 more than the default; for my
                            glass (Q17) still in my half, y < D/2
    pull forward a bit:     y at least 0.1 less than the default
    bring closer to me:     centre distance to the speaker's seat (W/2, 0)
                            at least 0.15 less than the default's
    nudge in toward the middle a bit:  (the magazines' mean centre) distance
                            to the table's centre (W/2, D/2) at least 0.15
                            less than the default's
  A and B either side of C / on each side of C / A on one side of C and B on
  the other (kind 6):       both A and B level with C in the strict sense
                            (their y-ranges overlap C's), one left of C and
                            the other right of C (footprints, 0.05
                            tolerance), and each within a gap of 0.5 of C
                            (flanking it, not at the far ends)
Whose object (dining): my plate = the serving plate nearest the speaker's
seat (W/2, 0); "my glass" = the glass nearest (centre distance) to my plate.
"""
import math
import os
import sys


def _shared_dir():
    """The folder of the shared helpers (see requests.py)."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), "/work/main/benchmarks/requests"):
        if all(os.path.exists(os.path.join(d, f))
               for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds3: no runner.py / family_defaults.py beside this "
                      "folder nor in /work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import DEFAULTS, checker  # noqa: E402

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / above / below
LEVEL_SLACK = 0.25    # "level with B": B's y-range widened by this
NEAR_GAP = 0.5        # above / below / either side: gap at most this
NEXT_TO = 0.2         # next to: footprint gap <= NEXT_TO
SIDE_MARGIN = 0.15    # left/right side: beyond W/2 -+ SIDE_MARGIN
IN_LINE = 0.1         # "in a line": centres' y within this
BIT = 0.1             # "a bit" back / forward: at least this far
CLOSER = 0.15         # "closer to me" / "toward the middle": at least this


check = checker(CHECKS)  # registers each check below in CHECKS


# --- word-predicates -----------------------------------------------------
def _f(v):
    return f"{v:.2f}"


def at_front(s, n):
    return s.y(n) < s.D / 3


def at_back(s, n):
    return s.y(n) > 2 * s.D / 3


def left_side(s, n):
    return s.x(n) <= s.W / 2 - SIDE_MARGIN


def right_end(s, n):
    return s.x(n) > 2 * s.W / 3


def left_end(s, n):
    return s.x(n) < s.W / 3


def x_overlap(s, a, b):
    ax0, ax1, _, _ = s.ext(a)
    bx0, bx1, _, _ = s.ext(b)
    return ax0 < bx1 and bx0 < ax1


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


def above(s, a, b):
    """Beyond b, seen from above: farther from the speaker, in b's column,
    just past it."""
    return (s.ext(a)[2] >= s.ext(b)[3] - TOL and x_overlap(s, a, b)
            and s.gap(a, b) <= NEAR_GAP)


def below(s, a, b):
    """Nearer the speaker than b, in b's column, just short of it."""
    return (s.ext(a)[3] <= s.ext(b)[2] + TOL and x_overlap(s, a, b)
            and s.gap(a, b) <= NEAR_GAP)


def next_to(s, a, b):
    return s.gap(a, b) <= NEXT_TO


def flanked(s, c, a, b):
    """(ok, why): a and b either side of c."""
    if not (y_overlap(s, a, c) and y_overlap(s, b, c)):
        return False, "not both level with " + c
    strict_l = lambda p: s.ext(p)[1] <= s.ext(c)[0] + TOL  # noqa: E731
    strict_r = lambda p: s.ext(p)[0] >= s.ext(c)[1] - TOL  # noqa: E731
    if not ((strict_l(a) and strict_r(b)) or (strict_l(b) and strict_r(a))):
        return False, "not on opposite sides of " + c
    far = [p for p in (a, b) if s.gap(p, c) > NEAR_GAP]
    if far:
        return False, f"{far[0]} gap {_f(s.gap(far[0], c))} > {NEAR_GAP}"
    return True, "either side"


def reach(s, n):
    """Centre distance from the speaker's seat (W/2, 0)."""
    return math.hypot(s.x(n) - s.W / 2, s.y(n))


def default_pose(key, n):
    """(x, y) of n in the recorded default layout ``key``."""
    return tuple(DEFAULTS[key][1][n][0][:2])


def my_plate(s):
    plates = s.names("serving_plate")
    if not plates:
        raise KeyError("serving_plate")
    return min(plates, key=lambda p: math.hypot(s.x(p) - s.W / 2, s.y(p)))


def owned(s, prefix, plate):
    ns = s.names(prefix)
    if not ns:
        raise KeyError(prefix)
    return min(ns, key=lambda n: math.hypot(s.x(n) - s.x(plate),
                                            s.y(n) - s.y(plate)))


def magazines(s):
    mags = s.names("magazine")
    if not mags:
        raise KeyError("magazine")
    return mags


# ----------------------------------- 1: above / below, seen from above
@check("Q1", "the spoon is above the plate: beyond its far edge, in its "
             "column, gap <= 0.5")
def _q1(s):
    return above(s, "spoon_1", "serving_plate_1"), (
        f"gap {_f(s.gap('spoon_1', 'serving_plate_1'))}; "
        + s.xy("spoon_1", "serving_plate_1"))


@check("Q2", "the lamp is at the bottom (near third) of the desk, y < D/3")
def _q2(s):
    return at_front(s, "lamp"), s.xy("lamp")


@check("Q3", "the remote is above the tray: beyond its far edge, in its "
             "column, gap <= 0.5 (so not on it)")
def _q3(s):
    r, t = "remote_controller", "tray"
    return above(s, r, t), f"gap {_f(s.gap(r, t))}; " + s.xy(r, t)


@check("Q4", "the watch is below the palette: nearer than its near edge, in "
             "its column, gap <= 0.5")
def _q4(s):
    return below(s, "watch", "palette"), (
        f"gap {_f(s.gap('watch', 'palette'))}; " + s.xy("watch", "palette"))


# ------------------------------------------------------- 2: manner words
@check("Q5", "the napkin is beside the glass (footprint gap <= 0.2)")
def _q5(s):
    g = s.gap("napkin_1", "glass_1")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("napkin_1", "glass_1")


@check("Q6", "the laptop is at the left end (x < W/3)")
def _q6(s):
    return left_end(s, "laptop"), s.xy("laptop")


@check("Q7", "both candles at the back (y > 2D/3), in a line (centres' y "
             "within 0.1)")
def _q7(s):
    a, b = "candle_1", "candle_2"
    ok = at_back(s, a) and at_back(s, b) and abs(s.y(a) - s.y(b)) <= IN_LINE
    return ok, s.xy(a, b)


@check("Q8", "the hairbrush is behind the jewellery box: beyond its far "
             "edge, in its column, gap <= 0.5")
def _q8(s):
    return above(s, "hairbrush", "jewellery_box"), (
        f"gap {_f(s.gap('hairbrush', 'jewellery_box'))}; "
        + s.xy("hairbrush", "jewellery_box"))


# ---------------------------------------------------- 3: negated places
@check("Q9", "the fork is not left of the plate: its centre x >= the "
             "plate's left edge")
def _q9(s):
    x0 = s.ext("serving_plate_1")[0]
    return s.x("fork_1") >= x0, (f"plate left edge {_f(x0)}; "
                                 + s.xy("fork_1", "serving_plate_1"))


@check("Q10", "the lamp is not behind the laptop: not (y > laptop's far edge "
              "and x-ranges overlap)")
def _q10(s):
    bad = s.y("lamp") > s.ext("laptop")[3] and x_overlap(s, "lamp", "laptop")
    return not bad, s.xy("lamp", "laptop")


@check("Q11", "the tray is not in front of the vase: not (tray centre nearer "
              "than the vase's and x-ranges overlap)")
def _q11(s):
    bad = s.y("tray") < s.y("vase") and x_overlap(s, "tray", "vase")
    return not bad, s.xy("tray", "vase")


@check("Q12", "the watch is not next to the jewellery box (footprint gap > "
              "0.2)")
def _q12(s):
    g = s.gap("watch", "jewellery_box")
    return g > NEXT_TO, f"gap {_f(g)}; " + s.xy("watch", "jewellery_box")


# -------------------------------------------- 4: regions said with near
@check("Q13", "my plate is near the right-hand end (x > 2W/3)")
def _q13(s):
    return right_end(s, "serving_plate_1"), s.xy("serving_plate_1")


@check("Q14", "the monitor is at the right end (x > 2W/3)")
def _q14(s):
    return right_end(s, "monitor"), s.xy("monitor")


@check("Q15", "the vase is towards the back (y > 2D/3)")
def _q15(s):
    return at_back(s, "vase"), s.xy("vase")


@check("Q16", "all three perfumes near the front (y < D/3)")
def _q16(s):
    ps = ["perfume_small", "perfume_medium", "perfume_large"]
    return all(at_front(s, p) for p in ps), s.xy(*ps)


# ------------------------------------------------- 5: movement from here
@check("Q17", "my glass at least 0.1 farther back than its default (y >= "
              "0.35) and still in my half (y < D/2)")
def _q17(s):
    g = owned(s, "glass", my_plate(s))
    y0 = default_pose("dining_two", "glass_1")[1]
    ok = y0 + BIT <= s.y(g) < s.D / 2
    return ok, f"default y {_f(y0)}; " + s.xy(g)


@check("Q18", "the mug's distance to the speaker's seat at least 0.15 less "
              "than its default's")
def _q18(s):
    x0, y0 = default_pose("study", "mug")
    r0, r = math.hypot(x0 - s.W / 2, y0), reach(s, "mug")
    return r <= r0 - CLOSER, f"reach {_f(r)} (default {_f(r0)}); " + s.xy(
        "mug")


@check("Q19", "the magazines' mean centre at least 0.15 nearer the table's "
              "centre than by default")
def _q19(s):
    mags = magazines(s)
    mx = sum(s.x(m) for m in mags) / len(mags)
    my = sum(s.y(m) for m in mags) / len(mags)
    x0, y0 = default_pose("coffee", "magazine_1")
    cx, cy = s.W / 2, s.D / 2
    d0, d = math.hypot(x0 - cx, y0 - cy), math.hypot(mx - cx, my - cy)
    return d <= d0 - CLOSER, (f"to centre {_f(d)} (default {_f(d0)}); "
                              + s.xy(*mags))


@check("Q20", "the mirror at least 0.1 nearer the front than its default "
              "(y <= 1.23)")
def _q20(s):
    y0 = default_pose("dressing", "mirror")[1]
    return s.y("mirror") <= y0 - BIT, f"default y {_f(y0)}; " + s.xy(
        "mirror")


# ------------------------------------------------ 6: one on each side
@check("Q21", "the spoon and the glass either side of the plate (level, "
              "opposite sides, gaps <= 0.5)")
def _q21(s):
    ok, why = flanked(s, "serving_plate_1", "spoon_1", "glass_1")
    return ok, why + "; " + s.xy("spoon_1", "serving_plate_1", "glass_1")


@check("Q22", "the lamp and the mug either side of the monitor (level, "
              "opposite sides, gaps <= 0.5)")
def _q22(s):
    ok, why = flanked(s, "monitor", "lamp", "mug")
    return ok, why + "; " + s.xy("lamp", "monitor", "mug")


@check("Q23", "a candle on each side of the tray (level, opposite sides, "
              "gaps <= 0.5)")
def _q23(s):
    ok, why = flanked(s, "tray", "candle_1", "candle_2")
    return ok, why + "; " + s.xy("candle_1", "tray", "candle_2")


@check("Q24", "the lipstick and the makeup brush on either side of the "
              "palette (level, opposite sides, gaps <= 0.5)")
def _q24(s):
    ok, why = flanked(s, "palette", "lipstick", "makeup_brush")
    return ok, why + "; " + s.xy("lipstick", "palette", "makeup_brush")


# ------------------------------------------------- 7: letter-change typos
@check("Q25", "the knife is left of the plate (footprint left, level)")
def _q25(s):
    return left_of(s, "knife_1", "serving_plate_1"), s.xy(
        "knife_1", "serving_plate_1")


@check("Q26", "the mouse is left of the keyboard (footprint left, level)")
def _q26(s):
    return left_of(s, "mouse", "keyboard"), s.xy("mouse", "keyboard")


@check("Q27", "every magazine is right of the vase (footprint right, level)")
def _q27(s):
    mags = magazines(s)
    return all(right_of(s, m, "vase") for m in mags), s.xy("vase", *mags)


@check("Q28", "the cleanser is next to the palette (footprint gap <= 0.2)")
def _q28(s):
    g = s.gap("cleanser", "palette")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("cleanser", "palette")


# ---------------------------------- 8: clause-final contrast / time words
@check("Q29", "my glass is left of my plate (footprint left, level)")
def _q29(s):
    p = my_plate(s)
    g = owned(s, "glass", p)
    return left_of(s, g, p), s.xy(g, p)


@check("Q30", "the mug is on the left-hand side (x <= W/2 - 0.15)")
def _q30(s):
    return left_side(s, "mug"), s.xy("mug")


@check("Q31", "the keys are next to the vase (footprint gap <= 0.2)")
def _q31(s):
    g = s.gap("keys", "vase")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("keys", "vase")


@check("Q32", "the lipstick is left of the palette (footprint left, level)")
def _q32(s):
    return left_of(s, "lipstick", "palette"), s.xy("lipstick", "palette")
