"""One objective geometric check per kinds5 request (see requests.py).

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

What each kind adds (and does not add) to the check:
  kind 1 (V1-V8):   the reason or consequence clause ("otherwise I knock it
                    flying every time I reach for the knife") asks for
                    nothing; only the plain wish before it is checked.  The
                    objects, hands and reaching it mentions are left free.
  kind 2 (V9-V16):  the purpose phrase after the place ("facing the window",
                    "as a bookend for the perfumes") asks for nothing more;
                    only the place is checked (no orientation, no contact).
  kind 3 (V17-V24): the relation AND the comparative are both checked; the
                    comparative compares with the object it names.
  kind 4 (V25-V32): the positive place holds, and the place it is contrasted
                    with ("not beside it", "rather than the right") does not.

Words -> geometry (thresholds a careful human would accept):
  level with B (for "left of" / "right of"):  A's y-range overlaps B's
                            y-range widened by 0.25 either way
  A left of B / A right of B:  A's footprint lies left (right) of B's, with a
                            0.05 tolerance (xmax(A) <= xmin(B) + 0.05), and A
                            is level with B; "on the laptop's left" is "left
                            of the laptop"
  A behind B:               as a table is seen from above, NOT stacked: A is
                            beyond B, farther from the speaker: A's footprint
                            starts at or beyond B's far edge (ymin(A) >=
                            ymax(B) - 0.05), the x-ranges overlap (A is in
                            B's column), and the footprint gap is at most 0.5
                            (just past it, not across the table)
  next to / by:             footprint gap <= 0.2 (about 9 cm)
  beside B (only as the place contrasted in kind 4, "not beside it"): A is
                            level with B in the strict sense (the y-ranges
                            overlap), A's and B's x-ranges do not overlap (A
                            is to one side, not on or behind it), and the gap
                            is at most 0.5
  A on B / on top of B:     A's centre lies within B's footprint and A's
                            footprint within B's widened by 0.05 (a napkin on
                            a plate, V25, is longer than the plate and drapes
                            over its rim: widened by 0.1)
  at the front / at the back (of the table, desk):  y < D/3  /  y > 2D/3
  left side / right(-hand) side:  x <= W/2 - 0.15  /  x >= W/2 + 0.15
  left end / right(-hand) end:  x < W/3  /  x > 2W/3   (the outer third)
  in the middle of the table:  |x - W/2| <= W/4 and |y - D/2| <= D/6
  Comparatives (kind 3), between centres:
    further from me / nearer to me than C:  the centre distance to the
                            speaker's seat (W/2, 0) is larger / smaller than
                            C's
    further back than C / a bit further back than it:  y(A) > y(C)
    nearer the front edge than C:  y(A) < y(C)
    further out than the perfumes (V20, to the right of the mirror, whose
    row runs rightwards):   x(A) > x of every perfume
    further out than my fork (V21, on the left of my plate):  x(A) < x(fork),
                            beyond the fork on the plate's left
  Contrasts (kind 4): "not beside it" / "rather than beside it": not beside
    B (above); "rather than behind it": not behind B (above); "not the left"
    / "rather than the right" / "not its right": not left of / right of B
    (above), or for a side of the table not on that side (above).
Whose object (dining): my plate = the serving plate nearest the speaker's
seat (W/2, 0); my glass / knife / fork = the glass / knife / fork nearest
(centre distance) to my plate.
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
    raise ImportError("kinds5: no runner.py / family_defaults.py beside this "
                      "folder nor in /work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import checker  # noqa: E402

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / behind / on
LEVEL_SLACK = 0.25    # "level with B": B's y-range widened by this
NEAR_GAP = 0.5        # behind / beside: gap at most this
NEXT_TO = 0.2         # next to / by: footprint gap <= NEXT_TO
SIDE_MARGIN = 0.15    # left/right side: beyond W/2 -+ SIDE_MARGIN
DRAPE = 0.1           # a napkin on a plate may hang this far over its rim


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


def right_side(s, n):
    return s.x(n) >= s.W / 2 + SIDE_MARGIN


def left_end(s, n):
    return s.x(n) < s.W / 3


def right_end(s, n):
    return s.x(n) > 2 * s.W / 3


def middle(s, n):
    return (abs(s.x(n) - s.W / 2) <= s.W / 4
            and abs(s.y(n) - s.D / 2) <= s.D / 6)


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


def behind(s, a, b):
    """Beyond b, seen from above: farther from the speaker, in b's column,
    just past it (never stacked on it)."""
    return (s.ext(a)[2] >= s.ext(b)[3] - TOL and x_overlap(s, a, b)
            and s.gap(a, b) <= NEAR_GAP)


def next_to(s, a, b):
    return s.gap(a, b) <= NEXT_TO


def beside(s, a, b):
    """Level with b (strict), to one side of it, within NEAR_GAP."""
    return (y_overlap(s, a, b) and not x_overlap(s, a, b)
            and s.gap(a, b) <= NEAR_GAP)


def on_top(s, a, b, slack=TOL):
    """a's centre within b's footprint, a's footprint within b's widened by
    slack."""
    ax0, ax1, ay0, ay1 = s.ext(a)
    bx0, bx1, by0, by1 = s.ext(b)
    centre_in = bx0 <= s.x(a) <= bx1 and by0 <= s.y(a) <= by1
    return (centre_in and ax0 >= bx0 - slack and ax1 <= bx1 + slack
            and ay0 >= by0 - slack and ay1 <= by1 + slack)


def reach(s, n):
    """Centre distance from the speaker's seat (W/2, 0)."""
    return math.hypot(s.x(n) - s.W / 2, s.y(n))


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


def every(s, prefix, n):
    """The n objects named prefix_*; fewer is a missing object."""
    ns = s.names(prefix)
    if len(ns) < n:
        raise KeyError(f"{prefix} ({len(ns)} of {n})")
    return ns


PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")


# ------------------------------- 1: wish + reason / consequence clause
@check("V1", "the glass is left of the plate (footprint left, level); the "
             "knife is left free")
def _v1(s):
    return left_of(s, "glass_1", "serving_plate_1"), s.xy(
        "glass_1", "serving_plate_1")


@check("V2", "the lamp is right of the monitor (footprint right, level)")
def _v2(s):
    return right_of(s, "lamp", "monitor"), s.xy("lamp", "monitor")


@check("V3", "the vase is at the right-hand end (x > 2W/3)")
def _v3(s):
    return right_end(s, "vase"), s.xy("vase")


@check("V4", "the watch is next to the mirror (footprint gap <= 0.2)")
def _v4(s):
    g = s.gap("watch", "mirror")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("watch", "mirror")


@check("V5", "both glasses in the middle of the table (|x - W/2| <= W/4, "
             "|y - D/2| <= D/6)")
def _v5(s):
    gs = every(s, "glass", 2)
    return all(middle(s, g) for g in gs), s.xy(*gs)


@check("V6", "the laptop is on the left side (x <= W/2 - 0.15)")
def _v6(s):
    return left_side(s, "laptop"), s.xy("laptop")


@check("V7", "the keys are at the left end (x < W/3); the remote is left "
             "free")
def _v7(s):
    return left_end(s, "keys"), s.xy("keys")


@check("V8", "the hairbrush is at the left end (x < W/3); the perfumes are "
             "left free")
def _v8(s):
    return left_end(s, "hairbrush"), s.xy("hairbrush")


# ------------------------------------ 2: place + purpose phrase
@check("V9", "the napkin is right of the plate (footprint right, level)")
def _v9(s):
    return right_of(s, "napkin_1", "serving_plate_1"), s.xy(
        "napkin_1", "serving_plate_1")


@check("V10", "the monitor is at the left end (x < W/3); no orientation "
              "checked")
def _v10(s):
    return left_end(s, "monitor"), s.xy("monitor")


@check("V11", "both candles at the back (y > 2D/3)")
def _v11(s):
    cs = every(s, "candle", 2)
    return all(at_back(s, c) for c in cs), s.xy(*cs)


@check("V12", "the serum is at the front (y < D/3)")
def _v12(s):
    return at_front(s, "serum"), s.xy("serum")


@check("V13", "my glass is behind my plate: beyond its far edge, in its "
              "column, gap <= 0.5")
def _v13(s):
    p = my_plate(s)
    g = owned(s, "glass", p)
    return behind(s, g, p), f"gap {_f(s.gap(g, p))}; " + s.xy(g, p)


@check("V14", "the mug is at the front (y < D/3)")
def _v14(s):
    return at_front(s, "mug"), s.xy("mug")


@check("V15", "every magazine at the front (y < D/3)")
def _v15(s):
    ms = every(s, "magazine", 4)
    return all(at_front(s, m) for m in ms), s.xy(*ms)


@check("V16", "the jewellery box is at the right end (x > 2W/3)")
def _v16(s):
    return right_end(s, "jewellery_box"), s.xy("jewellery_box")


# ------------------------------ 3: relation + sharpening comparative
@check("V17", "the spoon is behind the plate (beyond its far edge, in its "
              "column, gap <= 0.5) AND farther from the speaker's seat than "
              "the glass")
def _v17(s):
    sp, p, g = "spoon_1", "serving_plate_1", "glass_1"
    ok = behind(s, sp, p) and reach(s, sp) > reach(s, g)
    return ok, (f"behind {behind(s, sp, p)}, reach {_f(reach(s, sp))} vs "
                f"glass {_f(reach(s, g))}; " + s.xy(sp, p, g))


@check("V18", "the lamp is left of the laptop (footprint left, level) AND "
              "its centre further back (y) than the laptop's")
def _v18(s):
    ok = left_of(s, "lamp", "laptop") and s.y("lamp") > s.y("laptop")
    return ok, s.xy("lamp", "laptop")


@check("V19", "the remote is by the vase (footprint gap <= 0.2) AND nearer "
              "the speaker's seat than the vase")
def _v19(s):
    r, v = "remote_controller", "vase"
    g = s.gap(r, v)
    ok = g <= NEXT_TO and reach(s, r) < reach(s, v)
    return ok, (f"gap {_f(g)}, reach {_f(reach(s, r))} vs vase "
                f"{_f(reach(s, v))}; " + s.xy(r, v))


@check("V20", "the cleanser is right of the mirror (footprint right, level) "
              "AND its centre further right than every perfume's")
def _v20(s):
    far = max(s.x(p) for p in PERFUMES)
    ok = right_of(s, "cleanser", "mirror") and s.x("cleanser") > far
    return ok, (f"rightmost perfume x {_f(far)}; "
                + s.xy("cleanser", "mirror"))


@check("V21", "my knife is left of my plate (footprint left, level) AND its "
              "centre further left than my fork's")
def _v21(s):
    p = my_plate(s)
    k, f = owned(s, "knife", p), owned(s, "fork", p)
    ok = left_of(s, k, p) and s.x(k) < s.x(f)
    return ok, s.xy(k, f, p)


@check("V22", "the mug is behind the laptop (beyond its far edge, in its "
              "column, gap <= 0.5) AND nearer the speaker's seat than the "
              "lamp")
def _v22(s):
    ok = behind(s, "mug", "laptop") and reach(s, "mug") < reach(s, "lamp")
    return ok, (f"behind {behind(s, 'mug', 'laptop')}, reach "
                f"{_f(reach(s, 'mug'))} vs lamp {_f(reach(s, 'lamp'))}; "
                + s.xy("mug", "laptop", "lamp"))


@check("V23", "the tray is behind the vase (beyond its far edge, in its "
              "column, gap <= 0.5) AND its centre further back than every "
              "magazine's")
def _v23(s):
    ms = every(s, "magazine", 4)
    top = max(s.y(m) for m in ms)
    ok = behind(s, "tray", "vase") and s.y("tray") > top
    return ok, (f"behind {behind(s, 'tray', 'vase')}, backmost magazine y "
                f"{_f(top)}; " + s.xy("tray", "vase"))


@check("V24", "the makeup brush is left of the palette (footprint left, "
              "level) AND its centre nearer the front (y) than the "
              "palette's")
def _v24(s):
    b, p = "makeup_brush", "palette"
    ok = left_of(s, b, p) and s.y(b) < s.y(p)
    return ok, s.xy(b, p)


# ------------------------------- 4: positive place + contrastive negation
@check("V25", "the napkin is on the plate (centre within it, footprint "
              "within it widened by 0.1) and not beside it")
def _v25(s):
    n, p = "napkin_1", "serving_plate_1"
    ok = on_top(s, n, p, DRAPE) and not beside(s, n, p)
    return ok, f"gap {_f(s.gap(n, p))}; " + s.xy(n, p)


@check("V26", "the mouse is behind the keyboard (beyond its far edge, in "
              "its column, gap <= 0.5) and not beside it")
def _v26(s):
    m, k = "mouse", "keyboard"
    ok = behind(s, m, k) and not beside(s, m, k)
    return ok, f"gap {_f(s.gap(m, k))}; " + s.xy(m, k)


@check("V27", "the vase is on the tray (centre within it, footprint within "
              "it widened by 0.05) and not behind it")
def _v27(s):
    v, t = "vase", "tray"
    ok = on_top(s, v, t) and not behind(s, v, t)
    return ok, s.xy(v, t)


@check("V28", "every perfume is left of the mirror (footprint left, level) "
              "and none right of it")
def _v28(s):
    ok = (all(left_of(s, p, "mirror") for p in PERFUMES)
          and not any(right_of(s, p, "mirror") for p in PERFUMES))
    return ok, s.xy("mirror", *PERFUMES)


@check("V29", "my fork is right of my plate (footprint right, level) and "
              "not left of it")
def _v29(s):
    p = my_plate(s)
    f = owned(s, "fork", p)
    ok = right_of(s, f, p) and not left_of(s, f, p)
    return ok, s.xy(f, p)


@check("V30", "the mug is left of the laptop (footprint left, level) and "
              "not right of it")
def _v30(s):
    ok = left_of(s, "mug", "laptop") and not right_of(s, "mug", "laptop")
    return ok, s.xy("mug", "laptop")


@check("V31", "every magazine on the right-hand side (x >= W/2 + 0.15) and "
              "none on the left side")
def _v31(s):
    ms = every(s, "magazine", 4)
    ok = (all(right_side(s, m) for m in ms)
          and not any(left_side(s, m) for m in ms))
    return ok, s.xy(*ms)


@check("V32", "the watch is on top of the jewellery box (centre within it, "
              "footprint within it widened by 0.05) and not beside it")
def _v32(s):
    w, b = "watch", "jewellery_box"
    ok = on_top(s, w, b) and not beside(s, w, b)
    return ok, f"gap {_f(s.gap(w, b))}; " + s.xy(w, b)
