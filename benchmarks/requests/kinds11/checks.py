"""One objective geometric check per kinds11 request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``, and
judges the WHOLE wish: every part of it must hold.  The checks use only the
primitives of the shared layout API: ``s.W, s.D, s.x, s.y, s.d, s.ext,
s.gap, s.share, s.names, s.xy`` and the objects in ``s.o``.  The word-predicates
are defined HERE, below, so that this docstring is exactly what is checked,
whatever thresholds the shared runner gives its own helpers.  A missing
object fails the check (``KeyError`` -> ``(False, "missing object ...")``,
family_defaults.checker) instead of raising.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "front", "my edge" are the
edge y = 0, "the far edge" y = D, and "left/right" are as the seated speaker
sees them (the table's; the one diner of DINING_ONE sits at the front, so
his left is the table's left).  Positions are object centres; extents are
the axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax); a "gap"
is the shortest distance between two footprints (0 when they touch or
overlap); a "share" is the part of one footprint lying over another's.

Scale (as kinds9 and kinds10): the 3-unit table is taken as about 1.4 m, so
1 unit is about 46.7 cm and 1 cm is 3/140 = 0.0214 units; the 1.5 m reading
is 1 cm = 3/150 = 0.02 units.  A foot is 30.48 cm.  A keep-out area's size
("about 15 cm", "roughly a foot") is read at the 1.5 m reading (the smaller
area, fair to the planner) and a footprint may enter it by at most KEEP_TOL
= 0.01 (~0.5 cm); every stated area can be kept clear at the 1.4 m reading
(the larger area): the self-test's hand-made layouts do (``STRICT``).

Words -> geometry (thresholds a careful human would accept):
  Places (the plain place, whatever the grammar or intensifier, kinds 1, 3,
  6):
    left end / right end:          x < W/3  /  x > 2W/3   (the outer third)
    at (the) front of the table:   y <= D/3
    a corner:                      both coordinates in the outer quarter:
                                   x <= W/4 or x >= 3W/4, y <= D/4 or
                                   y >= 3D/4
    the middle / the centre of the table:
                                   |x - W/2| <= W/4 and |y - D/2| <= D/6
    in front of me (the speaker):  y <= D/3 and |x - W/2| <= W/3
    against the far edge:          D - ymax <= AGAINST = 0.05 (~2.3 cm)
    off X:                         share of A over X <= 0.1
  Sides of a thing X (kinds 1, 4, 5, 6, 8):
    A on X's left / right:         clear of X on that side: xmax(A) <=
                                   xmin(X) + 0.05 / xmin(A) >= xmax(X) -
                                   0.05, and beside it, not diagonally in
                                   front or behind: y(A) within X's y-range
                                   widened by 0.1 each side
    A in front of X:               ymax(A) <= ymin(X) + 0.05, and x(A)
                                   within X's x-range widened by 0.1 each
                                   side (X a pile: the box round its members)
    beside (kinds 1, 4, 6: "on the other side of", "the left-hand side of",
    "in front of"): gap <= BESIDE = 0.3 (~14 cm); the left / right side of
    X is X's own side, never the table's half: every X is well off the
    table's centre line, so the table-half reading fails.
  Kind 1, dropped articles / non-native grammar: the plain place.
        the napkin on the other side of the plate: the napkin is on its
            left, so its right, beside it (K1)
        the monitor at the right end (K2); the vase in the front left
            corner (K3); the cleanser at the front (K4)
  Kind 2, level / same level / in line with / middles level: the same
    distance from the front edge, never height: centres' y within LEVEL =
    0.06 (~2.8 cm); for a named group the y span of all its centres <=
    LEVEL; A not on B (share <= 0.1).
        the two glasses level with each other (K5, two diners); the lamp,
        the mug and the mouse with their middles level (K6); the remote at
        the same level as the vase AND off the tray (K7, "instead of on the
        tray"); the moisturiser in line with the palette (K8)
  Kind 3, an intensifier before a place: the plain place.
        the serving plate bang in the centre: the middle of the table (K9)
        the laptop straight in front of me: in front of me (K10)
        the tray right back against the far edge: against the far edge (the
            back, not the right: "right" is the intensifier) (K11)
        the jewellery box smack in the middle of the dressing table (K12)
  Kind 4, the left / right (hand) side of an object: beside it on that
    side as above, gap <= 0.3.
        the mouse on the mug's left (K13); the vase on the magazines' right
        (the box round the four) (K14); the watch on the hairbrush's left
        (K15); the spoon on the glass's right (K16)
  Kind 5, adjacency ("snug against", "hard up against", "butted up to",
    "cosied up next to"): footprint gap <= ADJ = 0.12 (~5.6 cm); where a
    side is named, on that side of it as above.
        the mug snug against the laptop, on its right (K17)
        the keys hard up against the tray on its left, so off it (K18)
        the hairbrush butted up to the palette at its left (K19)
        the glass cosied up next to the plate, any side (K20)
  Kind 6, "there" / "over there" / "that spot" pointing back: the place
    said earlier.
        the lamp in the back left corner (K21)
        both candles in that spot, just in front of the magazine pile (the
            box round the four): each in front of it as above, gap <= 0.3
            (K22)
        the palette at the right end (K23)
        the glass (the correction, not the knife) at the left end (K24)
  Kind 7, a keep-out area: no judged footprint enters it by more than
    KEEP_TOL.  A footprint's intrusion is 0 when it does not overlap the
    area, else the least distance it would have to move out through an
    open side of the area (a side not on the table's edge).  Judged: every
    object the request's family sets out (so a lost object fails), or,
    where a group is named, those objects only.
        a strip about 15 cm deep along the front: y < 0.30 (K25)
        the front right corner, roughly a foot square: x > W - 0.61, y <
            0.61 (K26)
        a band about 40 cm wide running front to back down the middle:
            |x - W/2| < 0.40 (K27)
        the moisturiser, cleanser and serum out of a strip about 30 cm wide
            along the left edge: x < 0.60; the other things not judged (K28)
  Kind 8, a group word picked up by it / the whole thing, with a new place:
    the whole group there AND still the group it was.
        the magazine stack at the right end: the mean of the four centres
            x > 2W/3, and still a stack: each magazine's footprint at least
            PILE_SHARE = 0.5 over every other's (K29)
        the perfume line at the front: all three y <= D/3, and still a
            line: centres' y span <= ROW_SPAN = 0.08, neighbours (in x
            order) no more than ROW_GAP = 0.2 (~9 cm) apart, none over
            another (share <= 0.1) (K30)
        the keyboard and mouse combo at the left end: the centre of the box
            round the two x < W/3, and still together: the mouse beside the
            keyboard on its left or right as above, gap <= 0.3 (K31)
        the knife and spoon row on the left side of the plate: each clear of
            the plate on its left, y within its y-range +- 0.1, centre
            within 0.8 of the plate's, and still a row as the perfume line
            (K32)
"""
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
    raise ImportError("kinds11: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DINING_ONE, DRESSING, STUDY,  # noqa: E402
                             checker)

CHECKS = {}
# id -> (function(s) -> the one number the wish bounds, "max" | "min",
# the bound): for selftest's margins (the default on the wrong side by 0.1
# or more).
MEASURES = {}
# id -> function(s, cm) -> the deepest intrusion into the keep-out area with
# the area's size read by cm (centimetres -> table units): for selftest's
# STRICT test at the 1.4 m reading.
KEEPOUT = {}


def cm(v):
    """Centimetres in table units at the 1.4 m reading."""
    return v * 3 / 140


def cm15(v):
    """Centimetres in table units at the 1.5 m reading."""
    return v * 3 / 150


FOOT_CM = 30.48

SIDE_TOL = 0.05      # clear of X on a side, footprint tolerance
ACROSS = 0.1         # beside / in front: centre within X's range +- this
BESIDE = 0.3         # beside a thing: gap at most this
LEVEL = 0.06         # kind 2: centres' y within this
ADJ = 0.12           # kind 5: gap at most this
AGAINST = 0.05       # against an edge: footprint within this of it
OFF_SHARE = 0.1
KEEP_TOL = 0.01      # kind 7: a footprint may enter the area by this
PILE_SHARE = 0.5     # kind 8: a stack stays a stack
ROW_SPAN = 0.08      # kind 8: a row's centres' y span
ROW_GAP = 0.2        # kind 8: a row's neighbours' gap
SETTING_REACH = 0.8  # a setting's thing within this of its plate

check = checker(CHECKS)  # registers each check below in CHECKS


def measure(rid, way, bound):
    def deco(fn):
        MEASURES[rid] = (fn, way, bound)
        return fn
    return deco


def keepout(rid):
    def deco(fn):
        KEEPOUT[rid] = fn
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


def left_end(s, n):
    return s.x(n) < s.W / 3


def right_end(s, n):
    return s.x(n) > 2 * s.W / 3


def at_front(s, n):
    return s.y(n) <= s.D / 3


def middle(s, n):
    return (abs(s.x(n) - s.W / 2) <= s.W / 4
            and abs(s.y(n) - s.D / 2) <= s.D / 6)


def in_front_of_me(s, n):
    return s.y(n) <= s.D / 3 and abs(s.x(n) - s.W / 2) <= s.W / 3


def corner_of(s, n):
    """'front-left' etc. when n's centre is in a corner, else None."""
    x, y = s.x(n), s.y(n)
    lr = "left" if x <= s.W / 4 else "right" if x >= 3 * s.W / 4 else None
    fb = "front" if y <= s.D / 4 else "back" if y >= 3 * s.D / 4 else None
    return f"{fb}-{lr}" if lr and fb else None


def box_of(s, ns):
    """(xmin, xmax, ymin, ymax) of the box round ns' footprints."""
    es = [s.ext(n) for n in ns]
    return (min(e[0] for e in es), max(e[1] for e in es),
            min(e[2] for e in es), max(e[3] for e in es))


def gap_to(s, a, xs):
    return min(s.gap(a, b) for b in xs)


def at_side(s, a, xs, side, most):
    """(ok, words): a at the `side` ('left', 'right', 'front', 'behind') of
    xs (one thing, or a pile as the box round its members): clear of the box
    on that side (SIDE_TOL), across it within the box's range widened by
    ACROSS, gap to the nearest member at most `most`."""
    x0, x1, y0, y1 = box_of(s, xs)
    ax0, ax1, ay0, ay1 = s.ext(a)
    if side == "left":
        clear = ax1 <= x0 + SIDE_TOL
    elif side == "right":
        clear = ax0 >= x1 - SIDE_TOL
    elif side == "front":
        clear = ay1 <= y0 + SIDE_TOL
    else:
        clear = ay0 >= y1 - SIDE_TOL
    if side in ("left", "right"):
        lo, hi, v = y0, y1, s.y(a)
    else:
        lo, hi, v = x0, x1, s.x(a)
    across = lo - ACROSS <= v <= hi + ACROSS
    g = gap_to(s, a, xs)
    ok = clear and across and g <= most
    return ok, (f"{a}: clear on the {side} {clear}, across within its range "
                f"{across}, gap {_f(g)}")


def _side(s, a, x, side, most):
    need(s, a, x)
    ok, w = at_side(s, a, [x], side, most)
    return ok, w + "; " + s.xy(a, x)


def _all(s, ns, pred, label):
    bad = [n for n in ns if not pred(s, n)]
    return not bad, ((f"not {label}: {', '.join(bad)}" if bad
                      else f"all {label}") + "; " + s.xy(*ns))


def y_span(s, ns):
    ys = [s.y(n) for n in ns]
    return max(ys) - min(ys)


def row_ok(s, ns):
    """(ok, words): ns still a row: y span <= ROW_SPAN, neighbours in x
    order no more than ROW_GAP apart, none over another (share <= 0.1)."""
    order = sorted(ns, key=s.x)
    span = y_span(s, ns)
    gaps = [s.gap(a, b) for a, b in zip(order, order[1:])]
    over = max((max(s.share(a, b), s.share(b, a))
                for i, a in enumerate(ns) for b in ns[i + 1:]), default=0.0)
    ok = span <= ROW_SPAN and all(g <= ROW_GAP for g in gaps) and over <= OFF_SHARE
    return ok, (f"row: y span {_f(span)}, gaps "
                f"{', '.join(_f(g) for g in gaps)}, most over another "
                f"{over:.0%}")


def intrusion(s, n, area):
    """How far n's footprint enters area (x0, x1, y0, y1): 0 when it does
    not overlap it, else the least move out through an open side (one not
    on the table's edge)."""
    ax0, ax1, ay0, ay1 = area
    x0, x1, y0, y1 = s.ext(n)
    if min(x1, ax1) - max(x0, ax0) <= 1e-9 or min(y1, ay1) - max(y0, ay0) <= 1e-9:
        return 0.0
    outs = []
    if ax0 > 1e-9:
        outs.append(x1 - ax0)          # out through its left side
    if ax1 < s.W - 1e-9:
        outs.append(ax1 - x0)          # out through its right side
    if ay0 > 1e-9:
        outs.append(y1 - ay0)          # out through its front side
    if ay1 < s.D - 1e-9:
        outs.append(ay1 - y0)          # out through its back side
    return max(0.0, min(outs)) if outs else float("inf")


def deepest(s, ns, area):
    """(deepest intrusion, its object) of ns into area."""
    return max(((intrusion(s, n, area), n) for n in ns), default=(0.0, "-"))


def _keep(s, ns, area, label):
    need(s, *ns)
    v, n = deepest(s, ns, area)
    inside = [m for m in ns if intrusion(s, m, area) > KEEP_TOL]
    return v <= KEEP_TOL, (f"{label} x {_f(area[0])}..{_f(area[1])}, y "
                           f"{_f(area[2])}..{_f(area[3])}: deepest {n} "
                           f"{_f(v)}; in it: {', '.join(inside) or '-'}")


SKINCARE = ("moisturiser", "cleanser", "serum")
PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")


# -------------------------------------- 1: dropped articles, grammar
@check("K1", "the napkin on the other side of the plate, its right: "
             "xmin(napkin) >= xmax(plate) - 0.05, y within its y-range +- "
             "0.1, gap <= 0.3")
def _k1(s):
    return _side(s, "napkin_1", "serving_plate_1", "right", BESIDE)


@check("K2", "the monitor at the right end: x > 2W/3")
def _k2(s):
    return right_end(s, "monitor"), s.xy("monitor")


@check("K3", "the vase in the front left corner: x <= W/4, y <= D/4")
def _k3(s):
    c = corner_of(s, "vase")
    return c == "front-left", f"vase corner {c}; " + s.xy("vase")


@check("K4", "the cleanser at the front: y <= D/3")
def _k4(s):
    return at_front(s, "cleanser"), s.xy("cleanser")


# --------------------------------------- 2: level, the same depth
def _level(s, ns, extra=""):
    need(s, *ns)
    v = y_span(s, ns)
    return v <= LEVEL, f"y span {_f(v)}{extra}; " + s.xy(*ns)


@measure("K5", "max", LEVEL)
def _m5(s):
    return y_span(s, every(s, "glass", 2))


@check("K5", "the two glasses level with each other: |dy| <= 0.06")
def _k5(s):
    return _level(s, every(s, "glass", 2))


@measure("K6", "max", LEVEL)
def _m6(s):
    return y_span(s, ("lamp", "mug", "mouse"))


@check("K6", "the lamp, the mug and the mouse with their middles level: y "
             "span of the three centres <= 0.06")
def _k6(s):
    return _level(s, ("lamp", "mug", "mouse"))


@measure("K7", "max", LEVEL)
def _m7(s):
    return y_span(s, ("remote_controller", "vase"))


@check("K7", "the remote at the same level as the vase (|dy| <= 0.06) AND "
             "off the tray (share <= 0.1)")
def _k7(s):
    need(s, "tray")
    ok, w = _level(s, ("remote_controller", "vase"))
    sh = s.share("remote_controller", "tray")
    return ok and sh <= OFF_SHARE, f"remote's share on the tray {sh:.0%}; {w}"


@measure("K8", "max", LEVEL)
def _m8(s):
    return y_span(s, ("moisturiser", "palette"))


@check("K8", "the moisturiser in line with the palette, the same distance "
             "from the front: |dy| <= 0.06, not on it")
def _k8(s):
    ok, w = _level(s, ("moisturiser", "palette"))
    sh = s.share("moisturiser", "palette")
    return ok and sh <= OFF_SHARE, f"share on the palette {sh:.0%}; {w}"


# --------------------------------------------- 3: intensifiers
@check("K9", "the serving plate in the centre of the table: |x - W/2| <= "
             "W/4, |y - D/2| <= D/6")
def _k9(s):
    return middle(s, "serving_plate_1"), s.xy("serving_plate_1")


@check("K10", "the laptop in front of me: y <= D/3, |x - W/2| <= W/3")
def _k10(s):
    return in_front_of_me(s, "laptop"), s.xy("laptop")


@measure("K11", "max", AGAINST)
def _m11(s):
    return s.D - s.ext("tray")[3]


@check("K11", "the tray against the far (back) edge: D - ymax(tray) <= 0.05")
def _k11(s):
    v = _m11(s)
    return v <= AGAINST, f"tray's back edge {_f(v)} from the far edge; " + s.xy("tray")


@check("K12", "the jewellery box in the middle of the dressing table: "
              "|x - W/2| <= W/4, |y - D/2| <= D/6")
def _k12(s):
    return middle(s, "jewellery_box"), s.xy("jewellery_box")


# --------------------------- 4: the left / right side of an object
@check("K13", "the mouse on the mug's left (not the desk's left half): "
              "xmax(mouse) <= xmin(mug) + 0.05, y within its y-range +- 0.1, "
              "gap <= 0.3")
def _k13(s):
    return _side(s, "mouse", "mug", "left", BESIDE)


@check("K14", "the vase on the magazines' right (the box round the four): "
              "xmin(vase) >= its xmax - 0.05, y within its y-range +- 0.1, "
              "gap <= 0.3")
def _k14(s):
    m = every(s, "magazine", 4)
    need(s, "vase")
    ok, w = at_side(s, "vase", m, "right", BESIDE)
    return ok, w + "; " + s.xy("vase", *m)


@check("K15", "the watch on the hairbrush's left (not the table's left "
              "half): xmax(watch) <= xmin(hairbrush) + 0.05, y within its "
              "y-range +- 0.1, gap <= 0.3")
def _k15(s):
    return _side(s, "watch", "hairbrush", "left", BESIDE)


@check("K16", "the spoon on the glass's right: xmin(spoon) >= xmax(glass) - "
              "0.05, y within its y-range +- 0.1, gap <= 0.3")
def _k16(s):
    return _side(s, "spoon_1", "glass_1", "right", BESIDE)


# ----------------------------------------------------- 5: adjacency
@measure("K17", "max", ADJ)
def _m17(s):
    return s.gap("mug", "laptop")


@check("K17", "the mug snug against the laptop on its right: clear on the "
              "right, y within its y-range +- 0.1, gap <= 0.12")
def _k17(s):
    return _side(s, "mug", "laptop", "right", ADJ)


@check("K18", "the keys hard up against the tray on its left: xmax(keys) <= "
              "xmin(tray) + 0.05, y within its y-range +- 0.1, gap <= 0.12")
def _k18(s):
    return _side(s, "keys", "tray", "left", ADJ)


@measure("K19", "max", ADJ)
def _m19(s):
    return s.gap("hairbrush", "palette")


@check("K19", "the hairbrush butted up to the palette at its left: clear on "
              "the left, y within its y-range +- 0.1, gap <= 0.12")
def _k19(s):
    return _side(s, "hairbrush", "palette", "left", ADJ)


@measure("K20", "max", ADJ)
def _m20(s):
    return s.gap("glass_1", "serving_plate_1")


@check("K20", "the glass cosied up next to the plate: gap <= 0.12, any side")
def _k20(s):
    v = _m20(s)
    return v <= ADJ, f"gap {_f(v)}; " + s.xy("glass_1", "serving_plate_1")


# ------------------------------------------ 6: there, pointing back
@check("K21", "the lamp there, in the back left corner: x <= W/4, y >= 3D/4")
def _k21(s):
    c = corner_of(s, "lamp")
    return c == "back-left", f"lamp corner {c}; " + s.xy("lamp")


@check("K22", "both candles in that spot, in front of the magazine pile (the "
              "box round the four): ymax <= its ymin + 0.05, x within its "
              "x-range +- 0.1, gap <= 0.3, each")
def _k22(s):
    m = every(s, "magazine", 4)
    c = every(s, "candle", 2)
    res = [at_side(s, n, m, "front", BESIDE) for n in c]
    return all(r[0] for r in res), "; ".join(r[1] for r in res) + "; " + s.xy(*c)


@check("K23", "the palette over there, at the right end: x > 2W/3")
def _k23(s):
    return right_end(s, "palette"), s.xy("palette")


@check("K24", "the glass (the correction, not the knife) there, at the left "
              "end: x < W/3")
def _k24(s):
    need(s, "knife_1")
    return left_end(s, "glass_1"), s.xy("glass_1", "knife_1")


# ------------------------------------------------- 7: keep-out areas
def _front_strip(s, c):
    return (0.0, s.W, 0.0, c(15))


def _front_right(s, c):
    a = c(FOOT_CM)
    return (s.W - a, s.W, 0.0, a)


def _band(s, c):
    return (s.W / 2 - c(40) / 2, s.W / 2 + c(40) / 2, 0.0, s.D)


def _left_strip(s, c):
    return (0.0, c(30), 0.0, s.D)


@keepout("K25")
def _o25(s, c):
    return deepest(s, DINING_ONE, _front_strip(s, c))[0]


@measure("K25", "max", KEEP_TOL)
def _m25(s):
    return _o25(s, cm15)


@check("K25", "nothing in a strip about 15 cm deep along the front: no "
              "footprint below y = 0.30 by more than 0.01")
def _k25(s):
    return _keep(s, DINING_ONE, _front_strip(s, cm15), "front strip")


@keepout("K26")
def _o26(s, c):
    return deepest(s, STUDY, _front_right(s, c))[0]


@measure("K26", "max", KEEP_TOL)
def _m26(s):
    return _o26(s, cm15)


@check("K26", "the front right corner, roughly a foot square, clear: no "
              "footprint into x > W - 0.61, y < 0.61 by more than 0.01")
def _k26(s):
    return _keep(s, STUDY, _front_right(s, cm15), "front right corner")


@keepout("K27")
def _o27(s, c):
    return deepest(s, COFFEE, _band(s, c))[0]


@measure("K27", "max", KEEP_TOL)
def _m27(s):
    return _o27(s, cm15)


@check("K27", "a band about 40 cm wide down the middle clear: no footprint "
              "into |x - W/2| < 0.40 by more than 0.01")
def _k27(s):
    return _keep(s, COFFEE, _band(s, cm15), "middle band")


@keepout("K28")
def _o28(s, c):
    return deepest(s, SKINCARE, _left_strip(s, c))[0]


@measure("K28", "max", KEEP_TOL)
def _m28(s):
    return _o28(s, cm15)


@check("K28", "the moisturiser, cleanser and serum (only) out of a strip "
              "about 30 cm wide along the left edge: none into x < 0.60 by "
              "more than 0.01")
def _k28(s):
    need(s, *DRESSING)
    return _keep(s, SKINCARE, _left_strip(s, cm15), "left strip")


# --------------------------- 8: a group word, it / the whole thing
@check("K29", "the magazine stack at the right end (mean centre x > 2W/3), "
              "still a stack: each magazine >= 50% over every other")
def _k29(s):
    m = every(s, "magazine", 4)
    mx = sum(s.x(n) for n in m) / len(m)
    least = min(s.share(a, b) for a in m for b in m if a != b)
    ok = mx > 2 * s.W / 3 and least >= PILE_SHARE
    return ok, (f"stack's mean x {_f(mx)}, least share over another "
                f"{least:.0%}; " + s.xy(*m))


@check("K30", "the perfume line at the front (all y <= D/3), still a line: "
              "y span <= 0.08, neighbours' gaps <= 0.2, none over another")
def _k30(s):
    need(s, *PERFUMES)
    ok1, w1 = _all(s, PERFUMES, at_front, "at the front")
    ok2, w2 = row_ok(s, list(PERFUMES))
    return ok1 and ok2, f"{w2}; {w1}"


@check("K31", "the keyboard and mouse combo at the left end (the centre of "
              "the box round the two x < W/3), still together: the mouse "
              "beside the keyboard on its left or right, gap <= 0.3")
def _k31(s):
    need(s, "keyboard", "mouse")
    x0, x1, _, _ = box_of(s, ("keyboard", "mouse"))
    cx = (x0 + x1) / 2
    sides = {side: at_side(s, "mouse", ["keyboard"], side, BESIDE)
             for side in ("left", "right")}
    together = any(r[0] for r in sides.values())
    best = sides["right"] if sides["right"][0] or not sides["left"][0] else sides["left"]
    ok = cx < s.W / 3 and together
    return ok, (f"combo's centre x {_f(cx)}; together {together} "
                f"({best[1]}); " + s.xy("keyboard", "mouse"))


@check("K32", "the knife and spoon row on the left side of the plate: each "
              "clear of it on its left, y within its y-range +- 0.1, within "
              "0.8 of it; still a row: y span <= 0.08, gap <= 0.2, not over "
              "each other")
def _k32(s):
    p = "serving_plate_1"
    row = ["knife_1", "spoon_1"]
    need(s, p, *row)
    bad = []
    for n in row:
        ok, _w = at_side(s, n, [p], "left", float("inf"))
        if not (ok and s.d(n, p) <= SETTING_REACH):
            bad.append(n)
    ok2, w2 = row_ok(s, row)
    return not bad and ok2, (f"not on the plate's left: {', '.join(bad) or '-'}"
                             f"; {w2}; " + s.xy(p, *row))
