"""One objective geometric check per kinds12 request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``, and
judges the WHOLE wish: every part of it must hold.  The checks use only the
primitives of the shared layout API: ``s.W, s.D, s.x, s.y, s.d, s.ext,
s.gap, s.share, s.names, s.xy`` and the objects in ``s.o``.  The word-
predicates are defined HERE, below, so that this docstring is exactly what
is checked, whatever thresholds the shared runner gives its own helpers.  A
missing object fails the check (``KeyError`` -> ``(False, "missing object
...")``, family_defaults.checker) instead of raising.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "front", "my edge" are the
edge y = 0, "the far edge", "the back edge" y = D, and "left/right" are as
the seated speaker sees them (the one diner of DINING_ONE sits at the front,
so his left is the table's left).  Positions are object centres; extents
are the axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax); a
"gap" is the shortest distance between two footprints (0 when they touch or
overlap); a "share" is the part of one footprint lying over another's.

Scale (as kinds9, kinds10 and kinds11): the 3-unit table is taken as about
1.4 m, so 1 unit is about 46.7 cm and 1 cm is 3/140 = 0.0214 units; the
1.5 m reading is 1 cm = 3/150 = 0.02 units.  A foot is 30.48 cm, an inch
2.54 cm, a hand's width HAND_CM = 10 cm.  Where a stated size could be read
either way, the check takes the reading fairer to the planner, and the
self-test shows that the stricter reading can be met too.

Words -> geometry (thresholds a careful human would accept):

  Kind 1, touching / against / flush with a table edge (L1-L4), said as a
  state or a result clause ("so that it touches", "with its right side
  flush with", "so it sits right against", "such that its front side is
  touching"): the object's footprint within AGAINST = 0.05 (~2.3 cm) of
  that edge and not over it by more than OVER_TOL = 0.01: for the left edge
  -0.01 <= xmin <= 0.05, the right edge -0.01 <= W - xmax <= 0.05, the front
  edge -0.01 <= ymin <= 0.05, the back edge -0.01 <= D - ymax <= 0.05.
        the glass touching the right-hand edge (L1); the lamp's right side
        flush with the right edge (L2); the magazine pile right against the
        left edge: every magazine (L3); the palette touching the front
        edge (L4)

  Kind 2, a fraction along an edge or between two edges (L5-L8): the
  object's centre at that fraction f of the edge's length (or of the depth
  between the two edges), measured from the named end, within FRAC_TOL =
  0.06 of that length (W: 0.18 ~8.4 cm; D = 2: 0.12; D = 1.5: 0.09); where
  an edge is named, touching it as kind 1.
        the plate a third of the way from my (front) edge to the far edge:
            |y - D/3| <= 0.12, AND still lined up with my chair: |x - W/2|
            <= INLINE = 0.15 (L5)
        the mug against the left edge, a quarter of the way back from the
            front: the left edge as kind 1 AND |y - D/4| <= 0.12 (L6)
        the vase at the back edge, a third of the way along from the right
            end: the back edge as kind 1 AND |(W - x) - W/3| <= 0.18 (L7)
        the moisturiser at the front edge, three quarters of the way along
            from the left: the front edge as kind 1 AND |x - 3W/4| <= 0.18
            (L8)

  Kind 3, an offset from a centre (L9-L12): the centre-to-centre offset
  along the stated direction within the band [v15 - OFFSET_TOL * v14,
  v14 + OFFSET_TOL * v14], v14 and v15 the stated distance at the 1.4 m and
  the 1.5 m readings, OFFSET_TOL = 0.25 (about: a quarter of it either way,
  and either reading); on the stated side (a signed offset).
        the glass about 30 cm straight behind the middle of the plate:
            y(glass) - y(plate) in [0.439, 0.804] AND straight behind:
            |x(glass) - x(plate)| <= STRAIGHT = 0.1 (L9)
        the lamp about 35 cm to the left of the middle of the desk:
            W/2 - x(lamp) in [0.513, 0.938] AND still at the back: y >=
            2D/3 (L10)
        the remote a hand's width left of the middle of the tray:
            x(tray) - x(remote) in [0.146, 0.268] AND still on the tray:
            share over it >= ON_TRAY = 0.9 (L11)
        the lipstick roughly 8 inches (20.32 cm) left of the mirror's
            middle: x(mirror) - x(lipstick) in [0.297, 0.544] (L12)

  Kind 4, an extreme over every other object (L13-L16): the named object's
  footprint reaches at least as far that way as every other object's the
  family sets out (so a lost object fails), within EXT_TOL = 0.01:
        nothing further right than the spoon: xmax(spoon) >= xmax(B) - 0.01
            for every other B (L13)
        the mug nearest the front edge, nothing further forward:
            ymin(mug) <= ymin(B) + 0.01 (L14)
        the keys the furthest-left thing: xmin(keys) <= xmin(B) + 0.01
            (L15)
        nothing further back than the watch: ymax(watch) >= ymax(B) - 0.01
            (L16)

  Kind 5, a space next to an object kept clear (L17-L20): the band between
  the object X's footprint and the table's edge on the named side, as wide
  (across) as X's footprint: in front of X: X's x-range, y from 0 to
  ymin(X); behind X: X's x-range, y from ymax(X) to D; to the left of X:
  x from 0 to xmin(X), X's y-range.  No footprint of any other object the
  family sets out enters it by more than KEEP_TOL = 0.01: an object's
  intrusion is the lesser of its overlaps with the band across and along
  (0 when it does not overlap it).
        the table to the left of my plate, right out to the end (L17)
        the desk in front of the lamp (across: the lamp's own x-range),
            down to my edge (L18)
        the table behind the tray (L19)
        the space to the left of the palette, all the way to the edge (L20)

  Kind 6, a permissive or stay clause (L21-L24): the moved object where
  the wish puts it AND the kept object still on its default side.  Sides
  of a thing X: A on X's left / right: clear of X on that side: xmax(A) <=
  xmin(X) + SIDE_TOL / xmin(A) >= xmax(X) - SIDE_TOL (SIDE_TOL = 0.05),
  beside it, not diagonally in front or behind: y(A) within X's y-range
  widened by ACROSS = 0.1 each side, and gap <= BESIDE = 0.3 (~14 cm).
        the knife on the plate's left AND the spoon still on its right
            (L21)
        the mouse on the keyboard's left AND the mug still over on the
            right: x(mug) >= W/2 + 0.1 and right of the keyboard's
            footprint (x(mug) > xmax(keyboard)) (L22)
        the vase at the right-hand end: x > 2W/3 AND the candles still one
            either side of the middle: one x <= W/2 - 0.1, the other x >=
            W/2 + 0.1 (L23)
        the hairbrush on the jewellery box's left AND the watch still on
            its right (L24)

  Kind 7, several objects on one holder (L25-L28): each named object mostly
  over the holder: share over it >= ON_SHARE = 0.75; none over another
  (share <= OFF_SHARE = 0.1); and the arrangement said:
        side by side: centres' |dy| <= SBS_DY = 0.1 and gap <= SBS_GAP =
            0.15; the fork and spoon on the plate side by side, the fork on
            the left: x(fork) < x(spoon) (L25); the watch and the lipstick
            on the jewellery box next to each other, either order (L28)
        one at each end of the laptop: one centre in the left third of the
            laptop's x-range, the other in the right third, either way
            round (L26)
        all three on the tray: the vase and both candles (L27)

  Kind 8, a minimum distance (L29-L32): the gap between the footprints of
  each pair named at least the stated distance at the 1.5 m reading (the
  shorter distance); the self-test's hand-made layouts keep it at the 1.4 m
  reading too (``STRICT``).
        at least 15 cm of bare table all round the glass: gap from the
            glass to every other object >= 0.30 (L29)
        the mug at least a foot from the keyboard and from the mouse: both
            gaps >= 0.61 (L30)
        the vase at least 20 cm from each candle: both gaps >= 0.40 (L31)
        the palette no closer than a hand's width to the lipstick or the
            makeup brush: both gaps >= 0.20 (L32)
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
    raise ImportError("kinds12: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DINING_ONE, DRESSING, STUDY,  # noqa: E402
                             checker)

CHECKS = {}
# id -> [(function(s) -> a number the wish bounds, "max" | "min", the bound,
# label)]: for selftest's margins (the default on the wrong side of each by
# 0.1 or more).
MEASURES = {}
# id -> function(s, c) -> the least named gap less the stated distance read
# by c (centimetres -> table units): for selftest's STRICT test at the
# 1.4 m reading (kind 8).
MINDIST = {}


def cm(v):
    """Centimetres in table units at the 1.4 m reading."""
    return v * 3 / 140


def cm15(v):
    """Centimetres in table units at the 1.5 m reading."""
    return v * 3 / 150


FOOT_CM = 30.48
INCH_CM = 2.54
HAND_CM = 10.0

AGAINST = 0.05       # kind 1: footprint within this of the edge
OVER_TOL = 0.01      # kind 1: ... and not over it by more than this
FRAC_TOL = 0.06      # kind 2: share of the edge's length
INLINE = 0.15        # kind 2: still lined up with my chair
OFFSET_TOL = 0.25    # kind 3: share of the stated distance
STRAIGHT = 0.1       # kind 3: straight behind
ON_TRAY = 0.9        # kind 3: still on the tray
EXT_TOL = 0.01       # kind 4
KEEP_TOL = 0.01      # kind 5
SIDE_TOL = 0.05      # sides of a thing: clear of it
ACROSS = 0.1         # sides of a thing: y within its range +- this
BESIDE = 0.3         # sides of a thing: gap at most this
HALF = 0.1           # a side of the table: beyond the middle by this
ON_SHARE = 0.75      # kind 7: mostly over the holder
OFF_SHARE = 0.1      # kind 7: not over another
SBS_DY = 0.1         # kind 7: side by side, centres' dy
SBS_GAP = 0.15       # kind 7: side by side, gap

check = checker(CHECKS)  # registers each check below in CHECKS


def measure(rid, way, bound, label):
    def deco(fn):
        MEASURES.setdefault(rid, []).append((fn, way, bound, label))
        return fn
    return deco


def mindist(rid):
    def deco(fn):
        MINDIST[rid] = fn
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


def edge_dist(s, n, edge):
    """How far n's footprint is from the table's `edge` (negative: over
    it)."""
    x0, x1, y0, y1 = s.ext(n)
    return {"left": x0, "right": s.W - x1, "front": y0,
            "back": s.D - y1}[edge]


def touching(s, n, edge):
    v = edge_dist(s, n, edge)
    return -OVER_TOL <= v <= AGAINST, f"{n} {_f(v)} from the {edge} edge"


def box_of(s, ns):
    """(xmin, xmax, ymin, ymax) of the box round ns' footprints."""
    es = [s.ext(n) for n in ns]
    return (min(e[0] for e in es), max(e[1] for e in es),
            min(e[2] for e in es), max(e[3] for e in es))


def at_side(s, a, x, side, most=BESIDE):
    """(ok, words): a on the `side` ('left' / 'right') of thing x: clear of
    it on that side (SIDE_TOL), y within its y-range widened by ACROSS, gap
    at most `most`."""
    x0, x1, y0, y1 = s.ext(x)
    ax0, ax1, _ay0, _ay1 = s.ext(a)
    clear = ax1 <= x0 + SIDE_TOL if side == "left" else ax0 >= x1 - SIDE_TOL
    across = y0 - ACROSS <= s.y(a) <= y1 + ACROSS
    g = s.gap(a, x)
    ok = clear and across and g <= most
    return ok, (f"{a} on {x}'s {side}: clear {clear}, across within its "
                f"range {across}, gap {_f(g)}")


def band(s, x, side):
    """The band between x's footprint and the table's edge on `side`, as
    wide across as x's footprint: (x0, x1, y0, y1)."""
    x0, x1, y0, y1 = s.ext(x)
    return {"front": (x0, x1, 0.0, y0), "behind": (x0, x1, y1, s.D),
            "left": (0.0, x0, y0, y1), "right": (x1, s.W, y0, y1)}[side]


def intrusion(s, n, area):
    """The lesser of n's footprint's overlaps with area across and along (0
    when it does not overlap it)."""
    ax0, ax1, ay0, ay1 = area
    x0, x1, y0, y1 = s.ext(n)
    ox = min(x1, ax1) - max(x0, ax0)
    oy = min(y1, ay1) - max(y0, ay0)
    return max(0.0, min(ox, oy))


def _clear(s, x, side, family):
    need(s, *family)
    area = band(s, x, side)
    others = [n for n in family if n != x]
    ins = sorted(((intrusion(s, n, area), n) for n in others), reverse=True)
    v, worst = ins[0]
    inside = [n for i, n in ins if i > KEEP_TOL]
    return v <= KEEP_TOL, (f"band {side} of {x}: x {_f(area[0])}..{_f(area[1])}"
                           f", y {_f(area[2])}..{_f(area[3])}; deepest "
                           f"{worst} {_f(v)}; in it: {', '.join(inside) or '-'}")


def _deepest(s, x, side, family):
    area = band(s, x, side)
    return max(intrusion(s, n, area) for n in family if n != x)


def offset_band(v_cm):
    """(lo, hi) in table units for 'about v_cm' (kind 3)."""
    v14, v15 = cm(v_cm), cm15(v_cm)
    return v15 - OFFSET_TOL * v14, v14 + OFFSET_TOL * v14


def in_band(v, lohi):
    return lohi[0] <= v <= lohi[1]


def on_holder(s, ns, holder):
    """(ok, words): each of ns mostly over holder (share >= ON_SHARE), none
    over another (share <= OFF_SHARE)."""
    sh = {n: s.share(n, holder) for n in ns}
    over = max((max(s.share(a, b), s.share(b, a))
                for i, a in enumerate(ns) for b in ns[i + 1:]), default=0.0)
    ok = all(v >= ON_SHARE for v in sh.values()) and over <= OFF_SHARE
    return ok, ("over the " + holder + ": "
                + ", ".join(f"{n} {v:.0%}" for n, v in sh.items())
                + f"; most over another {over:.0%}")


def side_by_side(s, a, b):
    dy = abs(s.y(a) - s.y(b))
    g = s.gap(a, b)
    return dy <= SBS_DY and g <= SBS_GAP, f"side by side: dy {_f(dy)}, gap {_f(g)}"


def _mingap(s, a, others, c, v_cm):
    """The least gap from a to others, less v_cm read by c."""
    return min(s.gap(a, b) for b in others) - c(v_cm)


def _apart(s, a, others, v_cm):
    need(s, a, *others)
    gs = {b: s.gap(a, b) for b in others}
    bound = cm15(v_cm)
    near = [b for b, g in gs.items() if g < bound]
    low = min(gs, key=gs.get)
    return not near, (f"gaps from {a} >= {_f(bound)}: least {low} "
                      f"{_f(gs[low])}; too near: {', '.join(near) or '-'}")


SETTING = DINING_ONE


# ------------------------------ 1: touching / against / flush with an edge
@measure("L1", "max", AGAINST, "glass from the right edge")
def _m1(s):
    return edge_dist(s, "glass_1", "right")


@check("L1", "the glass touching the right-hand edge: -0.01 <= W - "
             "xmax(glass) <= 0.05")
def _l1(s):
    ok, w = touching(s, "glass_1", "right")
    return ok, w + "; " + s.xy("glass_1")


@measure("L2", "max", AGAINST, "lamp from the right edge")
def _m2(s):
    return edge_dist(s, "lamp", "right")


@check("L2", "the lamp's right side flush with the desk's right edge: "
             "-0.01 <= W - xmax(lamp) <= 0.05")
def _l2(s):
    ok, w = touching(s, "lamp", "right")
    return ok, w + "; " + s.xy("lamp")


@measure("L3", "max", AGAINST, "the magazine furthest from the left edge")
def _m3(s):
    return max(edge_dist(s, n, "left") for n in every(s, "magazine", 4))


@check("L3", "the magazine pile right against the left edge: every "
             "magazine -0.01 <= xmin <= 0.05")
def _l3(s):
    m = every(s, "magazine", 4)
    res = [touching(s, n, "left") for n in m]
    return all(r[0] for r in res), "; ".join(r[1] for r in res)


@measure("L4", "max", AGAINST, "palette from the front edge")
def _m4(s):
    return edge_dist(s, "palette", "front")


@check("L4", "the palette touching the front edge: -0.01 <= ymin(palette) "
             "<= 0.05")
def _l4(s):
    ok, w = touching(s, "palette", "front")
    return ok, w + "; " + s.xy("palette")


# ------------------------------------------------ 2: fractions
@measure("L5", "max", FRAC_TOL * 2.0, "plate's y off D/3")
def _m5(s):
    return abs(s.y("serving_plate_1") - s.D / 3)


@check("L5", "the plate a third of the way from the front edge to the far "
             "edge (|y - D/3| <= 0.06 D) AND lined up with my chair "
             "(|x - W/2| <= 0.15)")
def _l5(s):
    p = "serving_plate_1"
    dy = abs(s.y(p) - s.D / 3)
    dx = abs(s.x(p) - s.W / 2)
    ok = dy <= FRAC_TOL * s.D and dx <= INLINE
    return ok, f"|y - D/3| {_f(dy)}, |x - W/2| {_f(dx)}; " + s.xy(p)


@measure("L6", "max", FRAC_TOL * 2.0, "mug's y off D/4")
def _m6(s):
    return abs(s.y("mug") - s.D / 4)


@measure("L6", "max", AGAINST, "mug from the left edge")
def _m6b(s):
    return edge_dist(s, "mug", "left")


@check("L6", "the mug against the left edge (-0.01 <= xmin <= 0.05) AND a "
             "quarter of the way back (|y - D/4| <= 0.06 D)")
def _l6(s):
    ok1, w1 = touching(s, "mug", "left")
    dy = abs(s.y("mug") - s.D / 4)
    return ok1 and dy <= FRAC_TOL * s.D, (f"{w1}; |y - D/4| {_f(dy)}; "
                                          + s.xy("mug"))


@measure("L7", "max", FRAC_TOL * 3.0, "vase's distance from the right end "
                                      "off W/3")
def _m7(s):
    return abs((s.W - s.x("vase")) - s.W / 3)


@measure("L7", "max", AGAINST, "vase from the back edge")
def _m7b(s):
    return edge_dist(s, "vase", "back")


@check("L7", "the vase at the back edge (-0.01 <= D - ymax <= 0.05) AND a "
             "third of the way along from the right end (|(W - x) - W/3| "
             "<= 0.06 W)")
def _l7(s):
    ok1, w1 = touching(s, "vase", "back")
    dx = abs((s.W - s.x("vase")) - s.W / 3)
    return ok1 and dx <= FRAC_TOL * s.W, (f"{w1}; |(W - x) - W/3| {_f(dx)}; "
                                          + s.xy("vase"))


@measure("L8", "max", FRAC_TOL * 3.0, "moisturiser's x off 3W/4")
def _m8(s):
    return abs(s.x("moisturiser") - 3 * s.W / 4)


@measure("L8", "max", AGAINST, "moisturiser from the front edge")
def _m8b(s):
    return edge_dist(s, "moisturiser", "front")


@check("L8", "the moisturiser at the front edge (-0.01 <= ymin <= 0.05) AND "
             "three quarters of the way along from the left (|x - 3W/4| <= "
             "0.06 W)")
def _l8(s):
    ok1, w1 = touching(s, "moisturiser", "front")
    dx = abs(s.x("moisturiser") - 3 * s.W / 4)
    return ok1 and dx <= FRAC_TOL * s.W, (f"{w1}; |x - 3W/4| {_f(dx)}; "
                                          + s.xy("moisturiser"))


# ------------------------------------------------ 3: offsets
B30 = offset_band(30)
B35 = offset_band(35)
BHAND = offset_band(HAND_CM)
B8IN = offset_band(8 * INCH_CM)


@measure("L9", "min", B30[0], "glass behind the plate's middle")
def _m9(s):
    return s.y("glass_1") - s.y("serving_plate_1")


@check("L9", "the glass about 30 cm straight behind the middle of the "
             "plate: dy in [0.44, 0.80], |dx| <= 0.1")
def _l9(s):
    g, p = "glass_1", "serving_plate_1"
    need(s, g, p)
    dy = s.y(g) - s.y(p)
    dx = abs(s.x(g) - s.x(p))
    ok = in_band(dy, B30) and dx <= STRAIGHT
    return ok, f"dy {_f(dy)} (band {_f(B30[0])}..{_f(B30[1])}), |dx| {_f(dx)}; " + s.xy(g, p)


@measure("L10", "min", B35[0], "lamp left of the desk's middle")
def _m10(s):
    return s.W / 2 - s.x("lamp")


@check("L10", "the lamp about 35 cm left of the middle of the desk: W/2 - "
              "x in [0.51, 0.94], AND still at the back: y >= 2D/3")
def _l10(s):
    d = s.W / 2 - s.x("lamp")
    ok = in_band(d, B35) and s.y("lamp") >= 2 * s.D / 3
    return ok, f"left of the middle by {_f(d)} (band {_f(B35[0])}..{_f(B35[1])}); " + s.xy("lamp")


@measure("L11", "min", BHAND[0], "remote left of the tray's middle")
def _m11(s):
    return s.x("tray") - s.x("remote_controller")


@check("L11", "the remote a hand's width left of the tray's middle: x(tray) "
              "- x(remote) in [0.15, 0.27], AND still on the tray: share "
              ">= 0.9")
def _l11(s):
    r = "remote_controller"
    need(s, r, "tray")
    d = s.x("tray") - s.x(r)
    sh = s.share(r, "tray")
    ok = in_band(d, BHAND) and sh >= ON_TRAY
    return ok, (f"left of the tray's middle by {_f(d)} (band {_f(BHAND[0])}.."
                f"{_f(BHAND[1])}), on the tray {sh:.0%}; " + s.xy(r, "tray"))


@measure("L12", "min", B8IN[0], "lipstick left of the mirror's middle")
def _m12(s):
    return s.x("mirror") - s.x("lipstick")


@check("L12", "the lipstick roughly 8 inches left of the mirror's middle: "
              "x(mirror) - x(lipstick) in [0.30, 0.54]")
def _l12(s):
    need(s, "mirror", "lipstick")
    d = s.x("mirror") - s.x("lipstick")
    return in_band(d, B8IN), (f"left of the mirror's middle by {_f(d)} (band "
                              f"{_f(B8IN[0])}..{_f(B8IN[1])}); "
                              + s.xy("lipstick", "mirror"))


# ------------------------------------------------ 4: extremes
def _extreme(s, a, family, which):
    """(ok, words, worst excess): a's footprint reaches furthest `which`
    way ('right', 'front', 'left', 'back') of all the family's objects."""
    need(s, *family)
    i = {"left": 0, "right": 1, "front": 2, "back": 3}[which]
    sign = 1 if which in ("right", "back") else -1
    mine = sign * s.ext(a)[i]
    excess = {n: sign * s.ext(n)[i] - mine for n in family if n != a}
    worst = max(excess, key=excess.get)
    v = excess[worst]
    return v <= EXT_TOL, (f"furthest {which} beyond {a}: {worst} by {_f(v)}; "
                          + s.xy(a, worst)), v


@measure("L13", "max", EXT_TOL, "furthest right beyond the spoon")
def _m13(s):
    return _extreme(s, "spoon_1", DINING_ONE, "right")[2]


@check("L13", "nothing further right than the spoon: xmax(spoon) >= xmax "
              "of every other object - 0.01")
def _l13(s):
    return _extreme(s, "spoon_1", DINING_ONE, "right")[:2]


@measure("L14", "max", EXT_TOL, "furthest forward beyond the mug")
def _m14(s):
    return _extreme(s, "mug", STUDY, "front")[2]


@check("L14", "the mug nearest the front edge, nothing further forward: "
              "ymin(mug) <= ymin of every other object + 0.01")
def _l14(s):
    return _extreme(s, "mug", STUDY, "front")[:2]


@measure("L15", "max", EXT_TOL, "furthest left beyond the keys")
def _m15(s):
    return _extreme(s, "keys", COFFEE, "left")[2]


@check("L15", "the keys the furthest-left thing: xmin(keys) <= xmin of "
              "every other object + 0.01")
def _l15(s):
    return _extreme(s, "keys", COFFEE, "left")[:2]


@measure("L16", "max", EXT_TOL, "furthest back beyond the watch")
def _m16(s):
    return _extreme(s, "watch", DRESSING, "back")[2]


@check("L16", "nothing further back than the watch: ymax(watch) >= ymax of "
              "every other object - 0.01")
def _l16(s):
    return _extreme(s, "watch", DRESSING, "back")[:2]


# ------------------------------------------------ 5: a space kept clear
@measure("L17", "max", KEEP_TOL, "deepest into the band left of the plate")
def _m17(s):
    return _deepest(s, "serving_plate_1", "left", DINING_ONE)


@check("L17", "the table to the left of the plate clear out to the end: no "
              "other footprint into x < xmin(plate), plate's y-range, by "
              "more than 0.01")
def _l17(s):
    return _clear(s, "serving_plate_1", "left", DINING_ONE)


@measure("L18", "max", KEEP_TOL, "deepest into the band in front of the "
                                 "lamp")
def _m18(s):
    return _deepest(s, "lamp", "front", STUDY)


@check("L18", "the desk in front of the lamp empty down to the "
              "front edge: no other footprint into the lamp's x-range, y < "
              "ymin(lamp), by more than 0.01")
def _l18(s):
    return _clear(s, "lamp", "front", STUDY)


@measure("L19", "max", KEEP_TOL, "deepest into the band behind the tray")
def _m19(s):
    return _deepest(s, "tray", "behind", COFFEE)


@check("L19", "the table behind the tray empty: no other footprint into the "
              "tray's x-range, y > ymax(tray), by more than 0.01")
def _l19(s):
    return _clear(s, "tray", "behind", COFFEE)


@measure("L20", "max", KEEP_TOL, "deepest into the band left of the "
                                 "palette")
def _m20(s):
    return _deepest(s, "palette", "left", DRESSING)


@check("L20", "the space to the left of the palette free to the edge: no "
              "other footprint into x < xmin(palette), palette's y-range, "
              "by more than 0.01")
def _l20(s):
    return _clear(s, "palette", "left", DRESSING)


# ------------------------------------------------ 6: a stay clause
def _clear_of(s, a, x, side):
    """How far a's footprint is from being clear of x on `side` (<= 0:
    clear)."""
    x0, x1, _, _ = s.ext(x)
    ax0, ax1, _, _ = s.ext(a)
    return ax1 - (x0 + SIDE_TOL) if side == "left" else (x1 - SIDE_TOL) - ax0


@measure("L21", "max", 0.0, "knife short of the plate's left")
def _m21(s):
    return _clear_of(s, "knife_1", "serving_plate_1", "left")


@check("L21", "the knife on the plate's left AND the spoon still on its "
              "right (each clear of it on that side, y within its y-range "
              "+- 0.1, gap <= 0.3)")
def _l21(s):
    p = "serving_plate_1"
    need(s, p, "knife_1", "spoon_1")
    ok1, w1 = at_side(s, "knife_1", p, "left")
    ok2, w2 = at_side(s, "spoon_1", p, "right")
    return ok1 and ok2, f"{w1}; {w2}; " + s.xy(p, "knife_1", "spoon_1")


@measure("L22", "max", 0.0, "mouse short of the keyboard's left")
def _m22(s):
    return _clear_of(s, "mouse", "keyboard", "left")


@check("L22", "the mouse on the keyboard's left (clear of it, y within its "
              "y-range +- 0.1, gap <= 0.3) AND the mug still on the right: "
              "x >= W/2 + 0.1 and right of the keyboard's footprint")
def _l22(s):
    need(s, "mouse", "keyboard", "mug")
    ok1, w1 = at_side(s, "mouse", "keyboard", "left")
    ok2 = (s.x("mug") >= s.W / 2 + HALF
           and s.x("mug") > s.ext("keyboard")[1])
    return ok1 and ok2, (f"{w1}; mug on the right {ok2}; "
                         + s.xy("mouse", "keyboard", "mug"))


@measure("L23", "min", 2 * 3.0 / 3, "vase's x")
def _m23(s):
    return s.x("vase")


@check("L23", "the vase at the right-hand end (x > 2W/3) AND the candles "
              "still one either side of the middle (one x <= W/2 - 0.1, the "
              "other x >= W/2 + 0.1)")
def _l23(s):
    c = every(s, "candle", 2)
    need(s, "vase")
    xs = sorted(s.x(n) for n in c)
    ok2 = xs[0] <= s.W / 2 - HALF and xs[-1] >= s.W / 2 + HALF
    ok1 = s.x("vase") > 2 * s.W / 3
    return ok1 and ok2, (f"vase at the right end {ok1}, candles either side "
                         f"{ok2}; " + s.xy("vase", *c))


@measure("L24", "max", 0.0, "hairbrush short of the box's left")
def _m24(s):
    return _clear_of(s, "hairbrush", "jewellery_box", "left")


@check("L24", "the hairbrush on the jewellery box's left AND the watch still "
              "on its right (each clear of it on that side, y within its "
              "y-range +- 0.1, gap <= 0.3)")
def _l24(s):
    b = "jewellery_box"
    need(s, b, "hairbrush", "watch")
    ok1, w1 = at_side(s, "hairbrush", b, "left")
    ok2, w2 = at_side(s, "watch", b, "right")
    return ok1 and ok2, f"{w1}; {w2}; " + s.xy(b, "hairbrush", "watch")


# ------------------------------------------------ 7: on one holder
def _least_share(s, ns, holder):
    return min(s.share(n, holder) for n in ns)


@measure("L25", "min", ON_SHARE, "least share over the plate")
def _m25(s):
    return _least_share(s, ("fork_1", "spoon_1"), "serving_plate_1")


@check("L25", "the fork and the spoon on the plate (each >= 75% over it, "
              "not over each other), side by side (|dy| <= 0.1, gap <= "
              "0.15), the fork on the left")
def _l25(s):
    f, sp, p = "fork_1", "spoon_1", "serving_plate_1"
    need(s, f, sp, p)
    ok1, w1 = on_holder(s, [f, sp], p)
    ok2, w2 = side_by_side(s, f, sp)
    ok3 = s.x(f) < s.x(sp)
    return ok1 and ok2 and ok3, (f"{w1}; {w2}; fork on the left {ok3}; "
                                 + s.xy(f, sp, p))


@measure("L26", "min", ON_SHARE, "least share over the laptop")
def _m26(s):
    return _least_share(s, ("lamp", "mug"), "laptop")


@check("L26", "the lamp and the mug on the laptop (each >= 75% over it, not "
              "over each other), one at each end: one centre in the left "
              "third of its x-range, the other in the right third")
def _l26(s):
    need(s, "lamp", "mug", "laptop")
    ok1, w1 = on_holder(s, ["lamp", "mug"], "laptop")
    x0, x1, _, _ = s.ext("laptop")
    third = (x1 - x0) / 3

    def end(n):
        return ("left" if s.x(n) <= x0 + third
                else "right" if s.x(n) >= x1 - third else "middle")
    ends = {end("lamp"), end("mug")}
    ok2 = ends == {"left", "right"}
    return ok1 and ok2, (f"{w1}; ends lamp {end('lamp')}, mug {end('mug')}; "
                         + s.xy("lamp", "mug", "laptop"))


@measure("L27", "min", ON_SHARE, "least share over the tray")
def _m27(s):
    return _least_share(s, ["vase", *every(s, "candle", 2)], "tray")


@check("L27", "the vase and both candles on the tray (each >= 75% over it, "
              "none over another)")
def _l27(s):
    ns = ["vase", *every(s, "candle", 2)]
    need(s, "tray", *ns)
    ok, w = on_holder(s, ns, "tray")
    return ok, w + "; " + s.xy("tray", *ns)


@measure("L28", "min", ON_SHARE, "least share over the jewellery box")
def _m28(s):
    return _least_share(s, ("watch", "lipstick"), "jewellery_box")


@check("L28", "the watch and the lipstick on the jewellery box (each >= 75% "
              "over it, not over each other), next to each other (|dy| <= "
              "0.1, gap <= 0.15)")
def _l28(s):
    need(s, "watch", "lipstick", "jewellery_box")
    ok1, w1 = on_holder(s, ["watch", "lipstick"], "jewellery_box")
    ok2, w2 = side_by_side(s, "watch", "lipstick")
    return ok1 and ok2, f"{w1}; {w2}; " + s.xy("watch", "lipstick",
                                               "jewellery_box")


# ------------------------------------------------ 8: minimum distances
GLASS_OTHERS = [n for n in DINING_ONE if n != "glass_1"]


@mindist("L29")
def _d29(s, c):
    return _mingap(s, "glass_1", GLASS_OTHERS, c, 15)


@measure("L29", "min", 0.0, "least gap from the glass less 15 cm")
def _m29(s):
    return _d29(s, cm15)


@check("L29", "at least 15 cm of bare table all round the glass: its gap to "
              "every other object >= 0.30")
def _l29(s):
    return _apart(s, "glass_1", GLASS_OTHERS, 15)


@mindist("L30")
def _d30(s, c):
    return _mingap(s, "mug", ["keyboard", "mouse"], c, FOOT_CM)


@measure("L30", "min", 0.0, "least gap from the mug less a foot")
def _m30(s):
    return _d30(s, cm15)


@check("L30", "the mug at least a foot from the keyboard and from the "
              "mouse: both gaps >= 0.61")
def _l30(s):
    return _apart(s, "mug", ["keyboard", "mouse"], FOOT_CM)


@mindist("L31")
def _d31(s, c):
    return _mingap(s, "vase", every(s, "candle", 2), c, 20)


@measure("L31", "min", 0.0, "least gap from the vase less 20 cm")
def _m31(s):
    return _d31(s, cm15)


@check("L31", "the vase at least 20 cm from each candle: both gaps >= 0.40")
def _l31(s):
    return _apart(s, "vase", every(s, "candle", 2), 20)


@mindist("L32")
def _d32(s, c):
    return _mingap(s, "palette", ["lipstick", "makeup_brush"], c, HAND_CM)


@measure("L32", "min", 0.0, "least gap from the palette less a hand's width")
def _m32(s):
    return _d32(s, cm15)


@check("L32", "the palette no closer than a hand's width to the lipstick or "
              "the makeup brush: both gaps >= 0.20")
def _l32(s):
    return _apart(s, "palette", ["lipstick", "makeup_brush"], HAND_CM)
