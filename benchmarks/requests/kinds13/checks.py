"""One objective geometric check per kinds13 request (see requests.py).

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
middle of the front edge, (W/2, 0), facing +y; "front", "my edge", "nearest
me" are towards y = 0, "the back", "far" towards y = D, and "left/right" are
as the seated speaker sees them (the one diner of DINING_ONE sits at the
front, so his left is the table's left).  Positions are object centres;
extents are the axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin,
ymax); a footprint's width is xmax - xmin, its depth ymax - ymin; a "gap" is
the shortest distance between two footprints (0 when they touch or
overlap); a "share" is the part of one footprint lying over another's.

Scale (as kinds9 to kinds12): the 3-unit table is taken as about 1.4 m, so 1
unit is about 46.7 cm and 1 cm is 3/140 = 0.0214 units; the 1.5 m reading
is 1 cm = 3/150 = 0.02 units.  Where a stated size could be read either way
the check takes the reading fairer to the planner (the smaller region kept
empty; a band round a stated gap that covers both readings), and the
self-test shows the stricter reading can be met too (``STRICT``).

Shared side words (kinds 3, 4, 7, 8), for objects A and X:
  A on X's right / left: clear of X on that side: xmin(A) >= xmax(X) -
      SIDE_TOL / xmax(A) <= xmin(X) + SIDE_TOL (SIDE_TOL = 0.03);
  beside (not diagonally in front or behind): y(A) within X's y-range
      widened by ACROSS = 0.1 each side;
  A behind X / just behind X: y(A) > ymax(X) and xmin(X) <= x(A) <= xmax(X)
      (within X's x-span), and, for "just" / "right behind" / "just past",
      gap <= NEXT = 0.15 (~7 cm);
  A in front of X (X a thing at the back: the monitor, the mirror, the
      pile): ymax(A) <= ymin(X) + SIDE_TOL and x(A) within X's x-span;
  next to X: gap <= NEXT = 0.15; just to X's right (kind 3): on its right
      and gap <= BESIDE = 0.3.

Words -> geometry (thresholds a careful human would accept):

  Kind 1, a region of the table kept empty (M1-M4): no footprint of any
  object the family sets out enters the region by more than KEEP_TOL = 0.01
  (a rectangle: an object's intrusion is the lesser of its overlaps with
  the region across and along, 0 when it does not overlap it; a round
  window: the radius less the distance from the window's centre to the
  footprint, 0 when that is negative).  Sizes at the 1.5 m reading (the
  smaller region); the hand-made layouts keep the 1.4 m region clear too.
        the right-hand third of the table: x >= 2W/3, the whole depth (M1)
        a strip about 20 cm deep along the back edge: y >= D - 0.40, the
            whole length (M2; 1.4 m reading D - 0.43)
        a round window about 30 cm across in the middle: a disc of radius
            0.30 round (W/2, D/2) (M3; 1.4 m reading 0.32)
        a patch about 30 cm by 30 cm in the front right corner: x >= W -
            0.60, y <= 0.60 (M4; 1.4 m reading 0.64)

  Kind 2, touching an edge / pushed into a corner (M5-M8): the object's
  footprint within AGAINST = 0.05 (~2.3 cm) of each edge named and not over
  it by more than OVER_TOL = 0.01: the left edge -0.01 <= xmin <= 0.05, the
  right -0.01 <= W - xmax <= 0.05, the front -0.01 <= ymin <= 0.05, the
  back -0.01 <= D - ymax <= 0.05; plus the position said:
        the plate's rim touching the front edge AND still straight in front
            of my chair: |x - W/2| <= INLINE = 0.15 (M5)
        the lamp in the back right corner touching both edges (M6)
        the tray hard against the right-hand edge AND roughly halfway
            back: |y - D/2| <= HALFWAY = 0.06 D (0.12) (M7)
        the jewellery box in the back left corner against both the back and
            the left edge (M8)

  Kind 3, edges or ends made level / even / flush / lined up (M9-M12): the
  two named extents within FLUSH = 0.04 (~1.9 cm) of each other, plus the
  other part said:
        the glass's far side level with the plate's far edge: |ymax(glass)
            - ymax(plate)| <= 0.04 AND still on the right of the plate:
            x(glass) > xmax(plate) (M9)
        the mug just to the mouse's right with their front edges lined up:
            |ymin(mug) - ymin(mouse)| <= 0.04 AND on its right, gap <= 0.3
            (M10)
        the tray's left end flush with the left side of the magazine pile:
            |xmin(tray) - xmin(m)| <= 0.04 for every magazine AND the tray
            in front of the pile: ymax(tray) <= min ymin(m) + 0.03 (M11)
        the makeup brush's near end even with the palette's front edge:
            |ymin(brush) - ymin(palette)| <= 0.04 AND still on the
            palette's right, gap <= 0.3 (M12)

  Kind 4, off (or kept off) a holder and put next to / behind another
  object (M13-M16): at most OFF_SHARE = 10 % of the thing's footprint over
  the holder, AND the relation said:
        the fork off the napkin, right next to the knife (gap <= 0.15), on
            the right-hand side of the plate: x(fork) > xmax(plate) (M13)
        the mug off the laptop, right behind the laptop (behind it, gap <=
            0.15), between it and the monitor: ymax(mug) <= ymin(monitor)
            + 0.03 (M14)
        one magazine off the pile (<= 10 % over each other magazine), just
            to the right of the tray, by itself (on its right, beside it,
            gap <= 0.15), AND the rest still in a pile: the other three
            each >= PILE = 90 % over one another (M15)
        the watch not on the jewellery box, just behind the palette (M16)
  (The study and dressing families set nothing on a holder by default:
  there the wish keeps the thing off a holder, a part the default already
  meets, and the relation is what moves it.)

  Kind 5, the side, half or order of things on a holder (M17-M20): each
  thing over the holder by at least ON_CUTLERY = 75 % (cutlery on the
  plate, which it overhangs a little) or ON_SMALL = 90 % (things that fit
  easily); none over another by more than OFF_SHARE; and the part said:
        on the right-hand half of X: xmin(thing) >= x(X) - HALF_TOL (0.02):
            the knife on the plate (M17), the mouse on the laptop (M18)
        on the front half of the pile (nearest me): ymax(remote) <= y(m) +
            0.02 for the magazine m it is on (M19)
        the medium perfume behind the small one on the jewellery box:
            ymin(medium) >= ymax(small) - ORDER_TOL (0.02), and not off to
            one side: x(medium) within the small one's x-range widened by
            0.1 (M20)

  Kind 6, something longer than its holder laid on it (M21-M24): at least
  LAID = 50 % of the thing's footprint over the holder (it cannot lie
  wholly on it), plus anything said to stay:
        the napkin laid across the plate (M21)
        the keyboard on top of the laptop (M22)
        a magazine lying on the tray AND the rest of the pile left where it
            is: the other three each >= 90 % over one another, their mean
            centre within PLACE_TOL = 0.15 of the recorded default pile's
            (M23)
        the make up brush on the palette (M24)

  Kind 7, an orientation, with a place (M25-M28): lying crosswise / running
  left to right: width - depth >= ORIENT = 0.03; longer front-to-back than
  side to side: depth - width >= 0.03; AND the place said:
        the spoon crosswise just past the far edge of the plate: just
            behind it (M25)
        the lamp running left to right along the front of the monitor: in
            front of the monitor, gap <= 0.15 (M26)
        the remote crosswise, still on the tray: share >= 90 % (M27)
        the palette longer front-to-back, kept in front of the mirror (M28)

  Kind 8, snug / touching, or a stated gap (M29-M32): snug, right up
  against, touching: gap <= SNUG = 0.04 (~1.9 cm); a gap of about N cm: the
  footprint gap within [N at 1.5 m - a quarter of N at 1.4 m, N at 1.4 m +
  a quarter of it] (either reading, a quarter either way); plus the side:
        a gap of about 20 cm between the plate and the napkin: [0.29, 0.54],
            the napkin still on the plate's left, beside it (M29)
        the mug right up against the front of the monitor, touching it: in
            front of the monitor (M30)
        about 10 cm between the keys and the remote: [0.15, 0.27], both
            still on the tray (>= 90 %), the keys on the left (M31)
        the moisturiser snug against the left end of the mirror: on the
            mirror's left, beside it (M32)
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
    raise ImportError("kinds13: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DEFAULTS, DINING_ONE,  # noqa: E402
                             DRESSING, STUDY, checker)

CHECKS = {}
# id -> [(function(s) -> a number the wish bounds, "max" | "min", the bound,
# label)]: for selftest's margins (the default on the wrong side of each by
# 0.1 or more).  Parts the default already meets are not listed.
MEASURES = {}
# id -> function(s, c) -> the deepest intrusion into the region read by c
# (centimetres -> table units): for selftest's STRICT test at the 1.4 m
# reading (kind 1's stated sizes).
STRICT_REGION = {}


def cm(v):
    """Centimetres in table units at the 1.4 m reading."""
    return v * 3 / 140


def cm15(v):
    """Centimetres in table units at the 1.5 m reading."""
    return v * 3 / 150


KEEP_TOL = 0.01      # kind 1
AGAINST = 0.05       # kind 2: footprint within this of the edge
OVER_TOL = 0.01      # kind 2: ... and not over it by more than this
INLINE = 0.15        # kind 2: straight in front of my chair
HALFWAY = 0.06       # kind 2: halfway back, share of the depth
FLUSH = 0.04         # kind 3
SIDE_TOL = 0.03      # on X's side: clear of it
ACROSS = 0.1         # beside: y within X's range +- this
BESIDE = 0.3         # just to X's right (kind 3): gap at most this
NEXT = 0.15          # next to / just behind: gap at most this
OFF_SHARE = 0.1      # off a holder / not over another
PILE = 0.9           # magazines still in a pile
ON_CUTLERY = 0.75    # kind 5: cutlery over the plate
ON_SMALL = 0.9       # kind 5, 7, 8: small things over a holder
HALF_TOL = 0.02      # kind 5: on a half
ORDER_TOL = 0.02     # kind 5: one behind the other
LAID = 0.5           # kind 6
PLACE_TOL = 0.15     # kind 6: left where it is
ORIENT = 0.03        # kind 7
SNUG = 0.04          # kind 8
GAP_TOL = 0.25       # kind 8: a quarter of the stated gap either way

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


def width(s, n):
    x0, x1, _, _ = s.ext(n)
    return x1 - x0


def depth(s, n):
    _, _, y0, y1 = s.ext(n)
    return y1 - y0


def edge_dist(s, n, edge):
    """How far n's footprint is from the table's `edge` (negative: over
    it)."""
    x0, x1, y0, y1 = s.ext(n)
    return {"left": x0, "right": s.W - x1, "front": y0,
            "back": s.D - y1}[edge]


def touching(s, n, edge):
    v = edge_dist(s, n, edge)
    return -OVER_TOL <= v <= AGAINST, f"{n} {_f(v)} from the {edge} edge"


def right_of(s, a, x):
    return s.ext(a)[0] >= s.ext(x)[1] - SIDE_TOL


def left_of(s, a, x):
    return s.ext(a)[1] <= s.ext(x)[0] + SIDE_TOL


def across(s, a, x):
    _, _, y0, y1 = s.ext(x)
    return y0 - ACROSS <= s.y(a) <= y1 + ACROSS


def outside_span(s, a, x):
    """How far a's centre is outside x's x-span (<= 0: within it)."""
    x0, x1, _, _ = s.ext(x)
    return max(x0 - s.x(a), s.x(a) - x1)


def in_span(s, a, x):
    return outside_span(s, a, x) <= 0


def behind(s, a, x, most=None):
    """(ok, words): a behind x (centre beyond its back edge, within its
    x-span), with gap <= most when given."""
    y1 = s.ext(x)[3]
    g = s.gap(a, x)
    ok = s.y(a) > y1 and in_span(s, a, x) and (most is None or g <= most)
    return ok, (f"{a} behind {x}: y {_f(s.y(a))} vs its back {_f(y1)}, "
                f"x {_f(s.x(a))} outside its span by "
                f"{_f(max(0.0, outside_span(s, a, x)))}, gap {_f(g)}")


def in_front(s, a, x):
    """(ok, words): a in front of x: its back side no further back than
    x's front side + SIDE_TOL, its centre within x's x-span."""
    ok = s.ext(a)[3] <= s.ext(x)[2] + SIDE_TOL and in_span(s, a, x)
    return ok, (f"{a} in front of {x}: back side {_f(s.ext(a)[3])} vs its "
                f"front {_f(s.ext(x)[2])}, x outside its span by "
                f"{_f(max(0.0, outside_span(s, a, x)))}")


def intrusion(s, n, area):
    """The lesser of n's footprint's overlaps with the rectangle area across
    and along (0 when it does not overlap it)."""
    ax0, ax1, ay0, ay1 = area
    x0, x1, y0, y1 = s.ext(n)
    ox = min(x1, ax1) - max(x0, ax0)
    oy = min(y1, ay1) - max(y0, ay0)
    return max(0.0, min(ox, oy))


def disc_intrusion(s, n, cx, cy, r):
    """The radius r less the distance from (cx, cy) to n's footprint (0 when
    that is negative)."""
    x0, x1, y0, y1 = s.ext(n)
    dx = max(x0 - cx, 0.0, cx - x1)
    dy = max(y0 - cy, 0.0, cy - y1)
    return max(0.0, r - math.hypot(dx, dy))


def deepest(s, family, intr):
    """(deepest intrusion, its object, the objects in) over family."""
    need(s, *family)
    ins = sorted(((intr(n), n) for n in family), reverse=True)
    return ins[0][0], ins[0][1], [n for v, n in ins if v > KEEP_TOL]


def _kept(s, family, intr, what):
    v, worst, inside = deepest(s, family, intr)
    return v <= KEEP_TOL, (f"{what}: deepest {worst} {_f(v)}; in it: "
                           f"{', '.join(inside) or '-'}")


def gap_band(v_cm):
    """(lo, hi) in table units for 'a gap of about v_cm' (kind 8)."""
    v14, v15 = cm(v_cm), cm15(v_cm)
    return v15 - GAP_TOL * v14, v14 + GAP_TOL * v14


def most_over(s, a, others):
    """The largest share of a over any of others (0 with none)."""
    return max((s.share(a, b) for b in others), default=0.0)


def piled(s, ns):
    """(ok, least pairwise share): ns still one pile (each >= PILE over
    each other)."""
    least = min((min(s.share(a, b), s.share(b, a))
                 for i, a in enumerate(ns) for b in ns[i + 1:]), default=1.0)
    return least >= PILE, least


# ------------------------------------------------ 1: a region kept empty
def _third(s, c=None):
    return lambda n: intrusion(s, n, (2 * s.W / 3, s.W, 0.0, s.D))


def _strip(s, c=cm15):
    return lambda n: intrusion(s, n, (0.0, s.W, s.D - c(20), s.D))


def _window(s, c=cm15):
    return lambda n: disc_intrusion(s, n, s.W / 2, s.D / 2, c(15))


def _patch(s, c=cm15):
    return lambda n: intrusion(s, n, (s.W - c(30), s.W, 0.0, c(30)))


@measure("M1", "max", KEEP_TOL, "deepest into the right-hand third")
def _m1(s):
    return deepest(s, DINING_ONE, _third(s))[0]


@check("M1", "the right-hand third of the table bare: no footprint into x >= "
             "2W/3 by more than 0.01")
def _c1(s):
    return _kept(s, DINING_ONE, _third(s), "right-hand third x >= 2.00")


@measure("M2", "max", KEEP_TOL, "deepest into the back strip")
def _m2(s):
    return deepest(s, STUDY, _strip(s))[0]


@check("M2", "a strip about 20 cm deep along the back edge clear: no "
             "footprint into y >= D - 0.40 by more than 0.01")
def _c2(s):
    return _kept(s, STUDY, _strip(s), f"back strip y >= {_f(s.D - cm15(20))}")


@measure("M3", "max", KEEP_TOL, "deepest into the window")
def _m3(s):
    return deepest(s, COFFEE, _window(s))[0]


@check("M3", "nothing over the round window about 30 cm across in the "
             "middle: no footprint within 0.30 - 0.01 of (W/2, D/2)")
def _c3(s):
    return _kept(s, COFFEE, _window(s), "window r 0.30 round the middle")


@measure("M4", "max", KEEP_TOL, "deepest into the front right patch")
def _m4(s):
    return deepest(s, DRESSING, _patch(s))[0]


@check("M4", "a patch about 30 cm by 30 cm in the front right corner empty: "
             "no footprint into x >= W - 0.60, y <= 0.60 by more than 0.01")
def _c4(s):
    return _kept(s, DRESSING, _patch(s), "front right patch 0.60 x 0.60")


STRICT_REGION["M2"] = lambda s, c: deepest(s, STUDY, _strip(s, c))[0]
STRICT_REGION["M3"] = lambda s, c: deepest(s, COFFEE, _window(s, c))[0]
STRICT_REGION["M4"] = lambda s, c: deepest(s, DRESSING, _patch(s, c))[0]


# ------------------------------------------------ 2: touching edges
@measure("M5", "max", AGAINST, "plate from the front edge")
def _m5(s):
    return edge_dist(s, "serving_plate_1", "front")


@check("M5", "the plate touching the front edge (-0.01 <= ymin <= 0.05) AND "
             "straight in front of my chair (|x - W/2| <= 0.15)")
def _c5(s):
    p = "serving_plate_1"
    ok1, w1 = touching(s, p, "front")
    dx = abs(s.x(p) - s.W / 2)
    return ok1 and dx <= INLINE, f"{w1}; |x - W/2| {_f(dx)}; " + s.xy(p)


@measure("M6", "max", AGAINST, "lamp from the right edge")
def _m6(s):
    return edge_dist(s, "lamp", "right")


@measure("M6", "max", AGAINST, "lamp from the back edge")
def _m6b(s):
    return edge_dist(s, "lamp", "back")


@check("M6", "the lamp in the back right corner touching both edges: "
             "-0.01 <= W - xmax <= 0.05 AND -0.01 <= D - ymax <= 0.05")
def _c6(s):
    ok1, w1 = touching(s, "lamp", "right")
    ok2, w2 = touching(s, "lamp", "back")
    return ok1 and ok2, f"{w1}; {w2}; " + s.xy("lamp")


@measure("M7", "max", AGAINST, "tray from the right edge")
def _m7(s):
    return edge_dist(s, "tray", "right")


@measure("M7", "max", HALFWAY * 2.0, "tray's y off D/2")
def _m7b(s):
    return abs(s.y("tray") - s.D / 2)


@check("M7", "the tray hard against the right-hand edge (-0.01 <= W - xmax "
             "<= 0.05) AND roughly halfway back (|y - D/2| <= 0.06 D)")
def _c7(s):
    ok1, w1 = touching(s, "tray", "right")
    dy = abs(s.y("tray") - s.D / 2)
    return ok1 and dy <= HALFWAY * s.D, (f"{w1}; |y - D/2| {_f(dy)}; "
                                         + s.xy("tray"))


@measure("M8", "max", AGAINST, "jewellery box from the left edge")
def _m8(s):
    return edge_dist(s, "jewellery_box", "left")


@measure("M8", "max", AGAINST, "jewellery box from the back edge")
def _m8b(s):
    return edge_dist(s, "jewellery_box", "back")


@check("M8", "the jewellery box in the back left corner against both edges: "
             "-0.01 <= xmin <= 0.05 AND -0.01 <= D - ymax <= 0.05")
def _c8(s):
    ok1, w1 = touching(s, "jewellery_box", "left")
    ok2, w2 = touching(s, "jewellery_box", "back")
    return ok1 and ok2, f"{w1}; {w2}; " + s.xy("jewellery_box")


# ------------------------------------------------ 3: level / flush
@measure("M9", "max", FLUSH, "glass's far side off the plate's far edge")
def _m9(s):
    return abs(s.ext("glass_1")[3] - s.ext("serving_plate_1")[3])


@check("M9", "the glass's far side level with the plate's far edge "
             "(|ymax(glass) - ymax(plate)| <= 0.04) AND on the plate's right "
             "(x(glass) > xmax(plate))")
def _c9(s):
    g, p = "glass_1", "serving_plate_1"
    need(s, g, p)
    d = abs(s.ext(g)[3] - s.ext(p)[3])
    right = s.x(g) > s.ext(p)[1]
    return d <= FLUSH and right, (f"far sides {_f(s.ext(g)[3])} vs "
                                  f"{_f(s.ext(p)[3])}, off by {_f(d)}; on the "
                                  f"right {right}; " + s.xy(g, p))


@measure("M10", "max", FLUSH, "mug's front off the mouse's front")
def _m10(s):
    return abs(s.ext("mug")[2] - s.ext("mouse")[2])


@check("M10", "the mug's and the mouse's front edges lined up (|ymin(mug) - "
              "ymin(mouse)| <= 0.04) AND the mug just to the mouse's right "
              "(clear on its right, gap <= 0.3)")
def _c10(s):
    need(s, "mug", "mouse")
    d = abs(s.ext("mug")[2] - s.ext("mouse")[2])
    right = right_of(s, "mug", "mouse")
    g = s.gap("mug", "mouse")
    ok = d <= FLUSH and right and g <= BESIDE
    return ok, (f"fronts off by {_f(d)}; on the mouse's right {right}, gap "
                f"{_f(g)}; " + s.xy("mug", "mouse"))


@measure("M11", "max", FLUSH, "tray's left end off a magazine's left side")
def _m11(s):
    return max(abs(s.ext("tray")[0] - s.ext(m)[0])
               for m in every(s, "magazine", 4))


@check("M11", "the tray's left end flush with the magazine pile's left side "
              "(|xmin(tray) - xmin(m)| <= 0.04, every magazine) AND the tray "
              "in front of the pile (ymax(tray) <= ymin(m) + 0.03)")
def _c11(s):
    ms = every(s, "magazine", 4)
    need(s, "tray")
    d = max(abs(s.ext("tray")[0] - s.ext(m)[0]) for m in ms)
    front = s.ext("tray")[3] <= min(s.ext(m)[2] for m in ms) + SIDE_TOL
    return d <= FLUSH and front, (f"left ends off by up to {_f(d)}; tray in "
                                  f"front of the pile {front}; "
                                  + s.xy("tray", *ms))


@measure("M12", "max", FLUSH, "brush's near end off the palette's front")
def _m12(s):
    return abs(s.ext("makeup_brush")[2] - s.ext("palette")[2])


@check("M12", "the makeup brush's near end even with the palette's front "
              "edge (|ymin(brush) - ymin(palette)| <= 0.04) AND still on "
              "the palette's right (clear on its right, gap <= 0.3)")
def _c12(s):
    b, p = "makeup_brush", "palette"
    need(s, b, p)
    d = abs(s.ext(b)[2] - s.ext(p)[2])
    right = right_of(s, b, p)
    g = s.gap(b, p)
    ok = d <= FLUSH and right and g <= BESIDE
    return ok, (f"near end off the front by {_f(d)}; on the palette's right "
                f"{right}, gap {_f(g)}; " + s.xy(b, p))


# ------------------------------------------------ 4: off a holder
@measure("M13", "max", OFF_SHARE, "fork's share over the napkin")
def _m13(s):
    return s.share("fork_1", "napkin_1")


@measure("M13", "max", NEXT, "gap from the fork to the knife")
def _m13b(s):
    return s.gap("fork_1", "knife_1")


@measure("M13", "max", 0.0, "fork short of the plate's right side")
def _m13c(s):
    return s.ext("serving_plate_1")[1] - s.x("fork_1")


@check("M13", "the fork off the napkin (<= 10 % over it), right next to the "
              "knife (gap <= 0.15), on the plate's right (x(fork) > "
              "xmax(plate))")
def _c13(s):
    f, n, k, p = "fork_1", "napkin_1", "knife_1", "serving_plate_1"
    need(s, f, n, k, p)
    sh = s.share(f, n)
    g = s.gap(f, k)
    right = s.x(f) > s.ext(p)[1]
    ok = sh <= OFF_SHARE and g <= NEXT and right
    return ok, (f"fork over the napkin {sh:.0%}; gap to the knife {_f(g)}; on "
                f"the plate's right {right}; " + s.xy(f, k, p))


@measure("M14", "max", 0.0, "mug short of the laptop's back edge")
def _m14(s):
    return s.ext("laptop")[3] - s.y("mug")


@measure("M14", "max", 0.0, "mug outside the laptop's x-span")
def _m14b(s):
    return outside_span(s, "mug", "laptop")


@check("M14", "the mug off the laptop (<= 10 % over it), right behind the "
              "laptop (behind it, gap <= 0.15), between it and the monitor "
              "(ymax(mug) <= ymin(monitor) + 0.03)")
def _c14(s):
    need(s, "mug", "laptop", "monitor")
    sh = s.share("mug", "laptop")
    ok1, w1 = behind(s, "mug", "laptop", NEXT)
    between = s.ext("mug")[3] <= s.ext("monitor")[2] + SIDE_TOL
    ok = sh <= OFF_SHARE and ok1 and between
    return ok, (f"mug over the laptop {sh:.0%}; {w1}; in front of the monitor "
                f"{between}; " + s.xy("mug", "laptop", "monitor"))


def _m15_cands(s):
    ms = every(s, "magazine", 4)
    need(s, "tray")
    out = []
    for m in ms:
        rest = [o for o in ms if o != m]
        off = most_over(s, m, rest)
        g = s.gap(m, "tray")
        right = right_of(s, m, "tray")
        side = across(s, m, "tray")
        pile_ok, least = piled(s, rest)
        ok = off <= OFF_SHARE and right and side and g <= NEXT and pile_ok
        out.append((ok, m, off, g, right, side, least))
    return out


@measure("M15", "max", OFF_SHARE, "least share of a magazine over the others")
def _m15(s):
    return min(c[2] for c in _m15_cands(s))


@measure("M15", "max", 0.0, "magazine short of clear on the tray's right")
def _m15b(s):
    t = s.ext("tray")[1] - SIDE_TOL
    return min(t - s.ext(m)[0] for m in every(s, "magazine", 4))


@check("M15", "one magazine off the pile (<= 10 % over each other one), just "
              "right of the tray (clear on its right, beside it, gap <= "
              "0.15), AND the other three still in a pile (each >= 90 % over "
              "each other)")
def _c15(s):
    cs = _m15_cands(s)
    best = sorted(cs, key=lambda c: (not c[0], c[2], c[3]))[0]
    ok, m, off, g, right, side, least = best
    return ok, (f"best {m}: over the others {off:.0%}, right of the tray "
                f"{right}, beside it {side}, gap {_f(g)}; the rest piled "
                f"(least share {least:.0%}); " + s.xy(m, "tray"))


@measure("M16", "max", 0.0, "watch short of the palette's back edge")
def _m16(s):
    return s.ext("palette")[3] - s.y("watch")


@measure("M16", "max", 0.0, "watch outside the palette's x-span")
def _m16b(s):
    return outside_span(s, "watch", "palette")


@check("M16", "the watch not on the jewellery box (<= 10 % over it) AND just "
              "behind the palette (behind it, gap <= 0.15)")
def _c16(s):
    need(s, "watch", "jewellery_box", "palette")
    sh = s.share("watch", "jewellery_box")
    ok1, w1 = behind(s, "watch", "palette", NEXT)
    return sh <= OFF_SHARE and ok1, (f"watch over the box {sh:.0%}; {w1}; "
                                     + s.xy("watch", "palette"))


# ------------------------------------------------ 5: on a holder
@measure("M17", "min", ON_CUTLERY, "knife's share over the plate")
def _m17(s):
    return s.share("knife_1", "serving_plate_1")


@check("M17", "the knife on the plate (>= 75 % over it) on its right-hand "
              "half (xmin(knife) >= x(plate) - 0.02)")
def _c17(s):
    k, p = "knife_1", "serving_plate_1"
    need(s, k, p)
    sh = s.share(k, p)
    half = s.ext(k)[0] >= s.x(p) - HALF_TOL
    return sh >= ON_CUTLERY and half, (f"knife over the plate {sh:.0%}; on "
                                       f"its right half {half}; "
                                       + s.xy(k, p))


@measure("M18", "min", ON_SMALL, "mouse's share over the laptop")
def _m18(s):
    return s.share("mouse", "laptop")


@check("M18", "the mouse on top of the laptop (>= 90 % over it) on its "
              "right-hand half (xmin(mouse) >= x(laptop) - 0.02)")
def _c18(s):
    need(s, "mouse", "laptop")
    sh = s.share("mouse", "laptop")
    half = s.ext("mouse")[0] >= s.x("laptop") - HALF_TOL
    return sh >= ON_SMALL and half, (f"mouse over the laptop {sh:.0%}; on "
                                     f"its right half {half}; "
                                     + s.xy("mouse", "laptop"))


@measure("M19", "min", ON_SMALL, "remote's share over a magazine")
def _m19(s):
    return max(s.share("remote_controller", m)
               for m in every(s, "magazine", 4))


@check("M19", "the remote on top of the magazine pile (>= 90 % over a "
              "magazine) on its front half (ymax(remote) <= y(magazine) + "
              "0.02)")
def _c19(s):
    r = "remote_controller"
    need(s, r)
    ms = every(s, "magazine", 4)
    res = sorted(((s.share(r, m) >= ON_SMALL
                   and s.ext(r)[3] <= s.y(m) + HALF_TOL, s.share(r, m), m)
                  for m in ms), reverse=True)
    ok, sh, m = res[0]
    return ok, (f"remote over {m} {sh:.0%}, its back side "
                f"{_f(s.ext(r)[3])} vs the magazine's middle {_f(s.y(m))}; "
                + s.xy(r, m))


@measure("M20", "min", ON_SMALL, "least share of the two perfumes over the "
                                 "box")
def _m20(s):
    return min(s.share(n, "jewellery_box")
               for n in ("perfume_small", "perfume_medium"))


@measure("M20", "max", 0.0, "medium perfume short of behind the small one")
def _m20b(s):
    return (s.ext("perfume_small")[3] - ORDER_TOL) - s.ext("perfume_medium")[2]


@check("M20", "the small and the medium perfume on the jewellery box (each "
              ">= 90 % over it, not over each other) with the medium one "
              "behind the small one (ymin(medium) >= ymax(small) - 0.02, "
              "x(medium) within the small one's x-range +- 0.1)")
def _c20(s):
    a, b, box = "perfume_small", "perfume_medium", "jewellery_box"
    need(s, a, b, box)
    sa, sb = s.share(a, box), s.share(b, box)
    over = max(s.share(a, b), s.share(b, a))
    x0, x1, _, _ = s.ext(a)
    order = (s.ext(b)[2] >= s.ext(a)[3] - ORDER_TOL
             and x0 - ACROSS <= s.x(b) <= x1 + ACROSS)
    ok = sa >= ON_SMALL and sb >= ON_SMALL and over <= OFF_SHARE and order
    return ok, (f"over the box: small {sa:.0%}, medium {sb:.0%}; over each "
                f"other {over:.0%}; medium behind small {order}; "
                + s.xy(a, b, box))


# ------------------------------------------------ 6: laid on a holder
def _laid(s, a, holder):
    need(s, a, holder)
    sh = s.share(a, holder)
    return sh >= LAID - 1e-9, f"{a} over the {holder} {sh:.0%}; " + s.xy(a,
                                                                        holder)


@measure("M21", "min", LAID, "napkin's share over the plate")
def _m21(s):
    return s.share("napkin_1", "serving_plate_1")


@check("M21", "the napkin laid across the plate: >= 50 % over it")
def _c21(s):
    return _laid(s, "napkin_1", "serving_plate_1")


@measure("M22", "min", LAID, "keyboard's share over the laptop")
def _m22(s):
    return s.share("keyboard", "laptop")


@check("M22", "the keyboard on top of the laptop: >= 50 % over it")
def _c22(s):
    return _laid(s, "keyboard", "laptop")


PILE_HOME = tuple(DEFAULTS["coffee"][1]["magazine_1"][0][:2])


def _m23_cands(s):
    ms = every(s, "magazine", 4)
    need(s, "tray")
    out = []
    for m in ms:
        rest = [o for o in ms if o != m]
        sh = s.share(m, "tray")
        pile_ok, least = piled(s, rest)
        cx = sum(s.x(o) for o in rest) / len(rest)
        cy = sum(s.y(o) for o in rest) / len(rest)
        moved = math.hypot(cx - PILE_HOME[0], cy - PILE_HOME[1])
        ok = sh >= LAID and pile_ok and moved <= PLACE_TOL
        out.append((ok, sh, m, least, moved))
    return out


@measure("M23", "min", LAID, "largest share of a magazine over the tray")
def _m23(s):
    return max(c[1] for c in _m23_cands(s))


@check("M23", "a magazine lying on the tray (>= 50 % over it) AND the rest of "
              "the pile left where it is (the other three each >= 90 % over "
              "each other, their centre within 0.15 of the default pile's)")
def _c23(s):
    ok, sh, m, least, moved = sorted(_m23_cands(s), reverse=True)[0]
    return ok, (f"best {m}: over the tray {sh:.0%}; the rest piled (least "
                f"share {least:.0%}), moved {_f(moved)} from "
                f"({PILE_HOME[0]:.2f},{PILE_HOME[1]:.2f}); " + s.xy(m, "tray"))


@measure("M24", "min", LAID, "brush's share over the palette")
def _m24(s):
    return s.share("makeup_brush", "palette")


@check("M24", "the make up brush on the palette: >= 50 % over it")
def _c24(s):
    return _laid(s, "makeup_brush", "palette")


# ------------------------------------------------ 7: orientation
def _wide(s, n):
    """width - depth of n's footprint (> 0: wider than deep)."""
    return width(s, n) - depth(s, n)


@measure("M25", "min", ORIENT, "spoon's width less its depth")
def _m25(s):
    return _wide(s, "spoon_1")


@measure("M25", "max", 0.0, "spoon short of the plate's far edge")
def _m25b(s):
    return s.ext("serving_plate_1")[3] - s.y("spoon_1")


@check("M25", "the spoon crosswise (width - depth >= 0.03) just past the "
              "plate's far edge (behind it, within its x-span, gap <= 0.15)")
def _c25(s):
    sp, p = "spoon_1", "serving_plate_1"
    need(s, sp, p)
    w = _wide(s, sp)
    ok1, w1 = behind(s, sp, p, NEXT)
    return w >= ORIENT and ok1, (f"spoon width - depth {_f(w)}; {w1}; "
                                 + s.xy(sp, p))


@measure("M26", "min", ORIENT, "lamp's width less its depth")
def _m26(s):
    return _wide(s, "lamp")


@check("M26", "the lamp running left to right (width - depth >= 0.03) along "
              "the front of the monitor (in front of it, gap <= 0.15)")
def _c26(s):
    need(s, "lamp", "monitor")
    w = _wide(s, "lamp")
    ok1, w1 = in_front(s, "lamp", "monitor")
    g = s.gap("lamp", "monitor")
    ok = w >= ORIENT and ok1 and g <= NEXT
    return ok, (f"lamp width - depth {_f(w)}; {w1}, gap {_f(g)}; "
                + s.xy("lamp", "monitor"))


@measure("M27", "min", ORIENT, "remote's width less its depth")
def _m27(s):
    return _wide(s, "remote_controller")


@check("M27", "the remote lying crosswise (width - depth >= 0.03) still on "
              "the tray (>= 90 % over it)")
def _c27(s):
    r = "remote_controller"
    need(s, r, "tray")
    w = _wide(s, r)
    sh = s.share(r, "tray")
    return w >= ORIENT and sh >= ON_SMALL, (f"remote width - depth {_f(w)}, "
                                            f"over the tray {sh:.0%}; "
                                            + s.xy(r, "tray"))


@measure("M28", "min", ORIENT, "palette's depth less its width")
def _m28(s):
    return -_wide(s, "palette")


@check("M28", "the palette longer front-to-back (depth - width >= 0.03) AND "
              "kept in front of the mirror")
def _c28(s):
    need(s, "palette", "mirror")
    d = -_wide(s, "palette")
    ok1, w1 = in_front(s, "palette", "mirror")
    return d >= ORIENT and ok1, (f"palette depth - width {_f(d)}; {w1}; "
                                 + s.xy("palette", "mirror"))


# ------------------------------------------------ 8: snug / a gap
B20 = gap_band(20)
B10 = gap_band(10)


@measure("M29", "min", B20[0], "gap between the plate and the napkin")
def _m29(s):
    return s.gap("napkin_1", "serving_plate_1")


@check("M29", "a gap of about 20 cm between the plate and the napkin (gap in "
              "[0.29, 0.54]) AND the napkin still on the plate's left "
              "(clear on its left, beside it)")
def _c29(s):
    n, p = "napkin_1", "serving_plate_1"
    need(s, n, p)
    g = s.gap(n, p)
    left = left_of(s, n, p) and across(s, n, p)
    ok = B20[0] <= g <= B20[1] and left
    return ok, (f"gap {_f(g)} (band {_f(B20[0])}..{_f(B20[1])}); napkin on "
                f"the plate's left, beside it {left}; " + s.xy(n, p))


@measure("M30", "max", SNUG, "gap between the mug and the monitor")
def _m30(s):
    return s.gap("mug", "monitor")


@measure("M30", "max", 0.0, "mug outside the monitor's x-span")
def _m30b(s):
    return outside_span(s, "mug", "monitor")


@check("M30", "the mug right up against the front of the monitor, touching "
              "it (gap <= 0.04, in front of it)")
def _c30(s):
    need(s, "mug", "monitor")
    g = s.gap("mug", "monitor")
    ok1, w1 = in_front(s, "mug", "monitor")
    return g <= SNUG and ok1, (f"gap {_f(g)}; {w1}; "
                               + s.xy("mug", "monitor"))


@measure("M31", "min", B10[0], "gap between the keys and the remote")
def _m31(s):
    return s.gap("keys", "remote_controller")


@check("M31", "about 10 cm between the keys and the remote (gap in [0.15, "
              "0.27]), both still on the tray (>= 90 %), the keys on the "
              "left (clear of the remote on its left)")
def _c31(s):
    k, r = "keys", "remote_controller"
    need(s, k, r, "tray")
    g = s.gap(k, r)
    sk, sr = s.share(k, "tray"), s.share(r, "tray")
    left = left_of(s, k, r)
    ok = B10[0] <= g <= B10[1] and sk >= ON_SMALL and sr >= ON_SMALL and left
    return ok, (f"gap {_f(g)} (band {_f(B10[0])}..{_f(B10[1])}); over the "
                f"tray keys {sk:.0%}, remote {sr:.0%}; keys on the left "
                f"{left}; " + s.xy(k, r, "tray"))


@measure("M32", "max", SNUG, "gap between the moisturiser and the mirror")
def _m32(s):
    return s.gap("moisturiser", "mirror")


@check("M32", "the moisturiser snug against the left end of the mirror (gap "
              "<= 0.04, clear on its left, beside it)")
def _c32(s):
    m, mi = "moisturiser", "mirror"
    need(s, m, mi)
    g = s.gap(m, mi)
    left = left_of(s, m, mi) and across(s, m, mi)
    return g <= SNUG and left, (f"gap {_f(g)}; on the mirror's left, beside "
                                f"it {left}; " + s.xy(m, mi))
