"""One objective geometric check per kinds6 request (see requests.py).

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
between two footprints (0 when they touch or overlap); "reach" is a centre's
distance from the speaker's seat (W/2, 0).  Scale: a 3-unit table is taken
as about 1.4 m, so 0.1 is about 4.7 cm (the scale kinds5 states).

What each kind adds to the check:
  kind 1 (U1-U4):   the place AND its degree: the plain place ("on the left",
                    "at the front", "at the back", "close to me") holds, and
                    the degree word's stricter threshold (below) holds too.
  kind 2 (U5-U8):   where the seats put things: two diners side by side
                    along one edge (both plates), or the sitter's things in
                    front of the seat named (every thing named).
  kind 3 (U9-U12):  the wish is checked on the antecedent (the thing named in
                    the earlier sentence); nothing else named is checked.
  kind 4 (U13-U16): every member of the group the name stands for.
  kind 5 (U17-U20): every member on the same side of the object, left or
                    right: all left OR all right passes, a split fails.
  kind 6 (U21-U24): the WHOLE footprint is past the named edge, not only the
                    centre.
  kind 7 (U25-U28): the footprint gap is at least the size given.
  kind 8 (U29-U32): every step of the order holds, each distance at least
                    ORDER_MARGIN = 0.05 (about 2 cm) beyond the one before.

Words -> geometry (thresholds a careful human would accept):
  level with B (for "left of" / "right of" / "a side of"):  A's y-range
                            overlaps B's y-range widened by 0.25 either way
  A left of B / A right of B / on one side of B:  A's footprint lies left
                            (right) of B's, with a 0.05 tolerance (xmax(A) <=
                            xmin(B) + 0.05), and A is level with B
  A above B (a spoon above the plate, U9; the table seen from above):  A is
                            beyond B's far edge (ymin(A) >= ymax(B) - 0.05),
                            the x-ranges overlap (in B's column), footprint
                            gap at most 0.5
  next to:                  footprint gap <= 0.2 (about 9 cm)
  at the front / at the back (of the table, desk):  y < D/3  /  y > 2D/3
  left side / left half / right side:  x <= W/2 - 0.15  /  x >= W/2 + 0.15
  left end / right end:     x < W/3  /  x > 2W/3   (the outer third)
  front right-hand corner:  x >= 3W/4 and y <= D/4 (the outer quarters)
  close to me:              y < D/3 and |x - W/2| <= W/3
  Degrees (kind 1):
    way over on the left, pretty much at the end (U1):  left side AND
                            x <= W/6 (the outer sixth; "the left end" alone
                            would be the outer third)
    right at the front edge (U2):  at the front AND the footprint's near edge
                            within 0.05 of the table's front edge (ymin <=
                            0.05, about 2 cm)
    well back (U3):         at the back AND y >= 5D/6 (the back sixth)
    much closer to me (U4): close to me AND reach <= 0.45 (about 21 cm)
  Seats (kind 2):
    sit side by side along my edge of the table (U5, two diners):  both
                            plates at the front (y < D/3, the speaker's
                            edge), in a row (|dy| <= 0.15), side by side:
                            0.6 <= |dx| <= W/2 (room for cutlery between the
                            plates, not at opposite ends of the table)
    in front of a seat at the right-hand / left end (U6, U7, U8):  each thing
                            named at that end (x > 2W/3 / x < W/3) and at
                            the front (y < D/3)
  Edges (kind 6), whole footprint, tolerance EDGE_TOL = 0.02 (about 1 cm):
    beyond the far edge of B:            ymin(A) >= ymax(B) - 0.02
    out past the right-hand end of B:    xmin(A) >= xmax(B) - 0.02
    further left than the left end of B: xmax(A) <= xmin(B) + 0.02
    in front of B, clear of its front edge:  ymax(A) <= ymin(B) + 0.02 AND
                            A's centre within B's x-range (in front of it,
                            not off to one side)
  Sizes (kind 7), as footprint gaps:
    a hand's width (about 9 cm, 0.19):   gap >= 0.18
    as deep as the keyboard itself:      gap >= the keyboard's y-extent
                            (its depth as it lies, 0.4 by default) - 0.02
    20 cm:                               gap >= 0.4 (20 cm is 0.43 at the
                            1.4 m scale and 0.4 at 1.5 m; 0.4 accepted)
    a couple inches (2 in, 5.1 cm, 0.11): every pairwise gap >= 0.1
  Orders (kind 8):
    in order going out from the plate (U29):  centre distance to the plate:
                            spoon < fork < knife
    closest to me ... furthest away (U30):  reach: mug < mouse < lamp
    by size going away from me (U31):  reach: both candles < vase < tray
    ordered by size from the mirror outwards (U32):  footprint gap to the
                            mirror: large < medium < small
    each "<" by at least ORDER_MARGIN.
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
    raise ImportError("kinds6: no runner.py / family_defaults.py beside this "
                      "folder nor in /work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import checker  # noqa: E402

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / right_of / above
LEVEL_SLACK = 0.25    # "level with B": B's y-range widened by this
NEAR_GAP = 0.5        # above: gap at most this
NEXT_TO = 0.2         # next to: footprint gap <= NEXT_TO
SIDE_MARGIN = 0.15    # left/right side: beyond W/2 -+ SIDE_MARGIN
EDGE_TOL = 0.02       # kind 6: the footprint past the edge, within this
ORDER_MARGIN = 0.05   # kind 8: each step of an order at least this
FRONT_EDGE = 0.05     # U2: "right at the front edge"
MUCH_CLOSER = 0.45    # U4: "much closer to me", reach at most this
ROW_DY = 0.15         # U5: the two plates in a row along the edge
SIDE_BY_SIDE = 0.6    # U5: plates' centres at least this far apart in x
HAND = 0.18           # U25: a hand's width
CM20 = 0.4            # U27: 20 cm
INCHES2 = 0.1         # U28: a couple of inches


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


def close_to_me(s, n):
    return at_front(s, n) and abs(s.x(n) - s.W / 2) <= s.W / 3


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


def side_of(s, a, b):
    """'left' / 'right' when a is left / right of b (above), else None."""
    return "left" if left_of(s, a, b) else "right" if right_of(s, a, b) else None


def one_side(s, group, b):
    """(ok, sides): every member of group on the same side of b, either."""
    sides = {n: side_of(s, n, b) for n in group}
    vals = set(sides.values())
    return len(vals) == 1 and None not in vals, sides


def above(s, a, b):
    """Beyond b's far edge, seen from above, in b's column, just past it."""
    return (s.ext(a)[2] >= s.ext(b)[3] - TOL and x_overlap(s, a, b)
            and s.gap(a, b) <= NEAR_GAP)


def reach(s, n):
    """Centre distance from the speaker's seat (W/2, 0)."""
    return math.hypot(s.x(n) - s.W / 2, s.y(n))


def dist(s, a, b):
    return math.hypot(s.x(a) - s.x(b), s.y(a) - s.y(b))


def ordered(vals):
    """Each value at least ORDER_MARGIN above the one before."""
    return all(b - a >= ORDER_MARGIN for a, b in zip(vals, vals[1:]))


def every(s, prefix, n):
    """The n objects named prefix_*; fewer is a missing object."""
    ns = s.names(prefix)
    if len(ns) < n:
        raise KeyError(f"{prefix} ({len(ns)} of {n})")
    return ns


def _sides(d):
    return ", ".join(f"{k} {v}" for k, v in d.items())


PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")
SKINCARE = ("moisturiser", "cleanser", "serum")
CUTLERY = ("fork_1", "knife_1", "spoon_1")


# ------------------------------------------ 1: degree words on a place
@check("U1", "the glass on the left side (x <= W/2 - 0.15) AND way over: in "
             "the outer sixth (x <= W/6)")
def _u1(s):
    g = "glass_1"
    return left_side(s, g) and s.x(g) <= s.W / 6, s.xy(g)


@check("U2", "the mug at the front (y < D/3) AND right at the front edge: "
             "its footprint's near edge within 0.05 of it (ymin <= 0.05)")
def _u2(s):
    y0 = s.ext("mug")[2]
    return (at_front(s, "mug") and y0 <= FRONT_EDGE,
            f"footprint ymin {_f(y0)}; " + s.xy("mug"))


@check("U3", "the vase at the back (y > 2D/3) AND well back: in the back "
             "sixth (y >= 5D/6)")
def _u3(s):
    return at_back(s, "vase") and s.y("vase") >= 5 * s.D / 6, s.xy("vase")


@check("U4", "the large perfume close to me (y < D/3, |x - W/2| <= W/3) AND "
             "much closer: reach <= 0.45")
def _u4(s):
    p = "perfume_large"
    r = reach(s, p)
    return close_to_me(s, p) and r <= MUCH_CLOSER, f"reach {_f(r)}; " + s.xy(p)


# -------------------------------------- 2: where people sit along it
@check("U5", "both plates at the front (y < D/3), in a row (|dy| <= 0.15), "
             "side by side (0.6 <= |dx| <= W/2)")
def _u5(s):
    p1, p2 = every(s, "serving_plate", 2)[:2]
    dx, dy = abs(s.x(p1) - s.x(p2)), abs(s.y(p1) - s.y(p2))
    ok = (at_front(s, p1) and at_front(s, p2) and dy <= ROW_DY
          and SIDE_BY_SIDE <= dx <= s.W / 2)
    return ok, f"|dx| {_f(dx)}, |dy| {_f(dy)}; " + s.xy(p1, p2)


@check("U6", "the keyboard and the mouse both at the right end (x > 2W/3) "
             "and at the front (y < D/3), in front of the seat there")
def _u6(s):
    ns = ("keyboard", "mouse")
    return all(right_end(s, n) and at_front(s, n) for n in ns), s.xy(*ns)


@check("U7", "the keys and the remote both at the left end (x < W/3) and at "
             "the front (y < D/3), in front of the sofa's left end")
def _u7(s):
    ns = ("keys", "remote_controller")
    return all(left_end(s, n) and at_front(s, n) for n in ns), s.xy(*ns)


@check("U8", "the hairbrush at the left end (x < W/3) and at the front "
             "(y < D/3), in front of the left-end seat")
def _u8(s):
    h = "hairbrush"
    return left_end(s, h) and at_front(s, h), s.xy(h)


# ------------------------- 3: a reference back to an earlier sentence
@check("U9", "the spoon (the antecedent of 'that') above the plate: beyond "
             "its far edge, in its column, gap <= 0.5")
def _u9(s):
    sp, p = "spoon_1", "serving_plate_1"
    return above(s, sp, p), f"gap {_f(s.gap(sp, p))}; " + s.xy(sp, p)


@check("U10", "the lamp (the antecedent of 'it') left of the monitor "
              "(footprint left, level)")
def _u10(s):
    return (left_of(s, "lamp", "monitor"),
            f"monitor x from {_f(s.ext('monitor')[0])}; " + s.xy("lamp", "monitor"))


@check("U11", "the tray (the antecedent of 'it') at the left end (x < W/3)")
def _u11(s):
    return left_end(s, "tray"), s.xy("tray")


@check("U12", "the moisturiser (the antecedent of 'it') next to the "
              "palette (footprint gap <= 0.2)")
def _u12(s):
    g = s.gap("moisturiser", "palette")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("moisturiser", "palette")


# --------------------------------- 4: a collective or compound name
@check("U13", "all the cutlery (fork, knife and spoon) right of the plate "
              "(footprint right, level)")
def _u13(s):
    ok = all(right_of(s, c, "serving_plate_1") for c in CUTLERY)
    return ok, s.xy("serving_plate_1", *CUTLERY)


@check("U14", "both screens (monitor and laptop) on the left half "
              "(x <= W/2 - 0.15)")
def _u14(s):
    ns = ("monitor", "laptop")
    return all(left_side(s, n) for n in ns), s.xy(*ns)


@check("U15", "the magazine stack (all four magazines) in the front "
              "right-hand corner (x >= 3W/4, y <= D/4)")
def _u15(s):
    ms = every(s, "magazine", 4)
    ok = all(s.x(m) >= 3 * s.W / 4 and s.y(m) <= s.D / 4 for m in ms)
    return ok, s.xy(*ms)


@check("U16", "my skincare bits (moisturiser, cleanser, serum) all right of "
              "the mirror (footprint right, level)")
def _u16(s):
    ok = all(right_of(s, n, "mirror") for n in SKINCARE)
    return ok, s.xy("mirror", *SKINCARE)


# ---------------------------- 5: all on one side, either side allowed
@check("U17", "knife, fork and spoon all on the same side of the plate "
              "(all left or all right: footprint beyond it, level)")
def _u17(s):
    ok, sides = one_side(s, CUTLERY, "serving_plate_1")
    return ok, _sides(sides)


@check("U18", "the lamp and the mug on the same side of the laptop (both "
              "left or both right: footprint beyond it, level)")
def _u18(s):
    ok, sides = one_side(s, ("lamp", "mug"), "laptop")
    return ok, _sides(sides) + "; " + s.xy("lamp", "mug", "laptop")


@check("U19", "both candles on the same side of the vase (both left or both "
              "right: footprint beyond it, level)")
def _u19(s):
    cs = every(s, "candle", 2)
    ok, sides = one_side(s, cs, "vase")
    return ok, _sides(sides) + "; " + s.xy("vase", *cs)


@check("U20", "the three perfumes, moisturiser, cleanser and serum all on "
              "the same side of the mirror (all left or all right)")
def _u20(s):
    ok, sides = one_side(s, PERFUMES + SKINCARE, "mirror")
    return ok, _sides(sides)


# ------------------------------------ 6: beyond an object's edge
@check("U21", "the whole glass beyond the plate's far edge "
              "(ymin(glass) >= ymax(plate) - 0.02)")
def _u21(s):
    g0, p1 = s.ext("glass_1")[2], s.ext("serving_plate_1")[3]
    return (g0 >= p1 - EDGE_TOL,
            f"glass ymin {_f(g0)}, plate's far edge {_f(p1)}; "
            + s.xy("glass_1", "serving_plate_1"))


@check("U22", "the whole lamp out past the monitor's right-hand end "
              "(xmin(lamp) >= xmax(monitor) - 0.02)")
def _u22(s):
    l0, m1 = s.ext("lamp")[0], s.ext("monitor")[1]
    return (l0 >= m1 - EDGE_TOL,
            f"lamp xmin {_f(l0)}, monitor's right end {_f(m1)}; "
            + s.xy("lamp", "monitor"))


@check("U23", "the whole remote further left than the tray's left end "
              "(xmax(remote) <= xmin(tray) + 0.02)")
def _u23(s):
    r1, t0 = s.ext("remote_controller")[1], s.ext("tray")[0]
    return (r1 <= t0 + EDGE_TOL,
            f"remote xmax {_f(r1)}, tray's left end {_f(t0)}; "
            + s.xy("remote_controller", "tray"))


@check("U24", "the whole lipstick in front of the palette's front edge "
              "(ymax(lipstick) <= ymin(palette) + 0.02), its centre within "
              "the palette's x-range")
def _u24(s):
    px0, px1, py0, _ = s.ext("palette")
    l1 = s.ext("lipstick")[3]
    ok = l1 <= py0 + EDGE_TOL and px0 <= s.x("lipstick") <= px1
    return ok, (f"lipstick ymax {_f(l1)}, palette's front edge {_f(py0)}, "
                f"x {_f(px0)}..{_f(px1)}; " + s.xy("lipstick", "palette"))


# ---------------------------------------- 7: a gap with a size
@check("U25", "at least a hand's width between the fork and the plate "
              "(footprint gap >= 0.18)")
def _u25(s):
    g = s.gap("fork_1", "serving_plate_1")
    return g >= HAND, f"gap {_f(g)}; " + s.xy("fork_1", "serving_plate_1")


@check("U26", "the keyboard-laptop footprint gap at least the keyboard's "
              "depth (its y-extent) - 0.02")
def _u26(s):
    k = s.ext("keyboard")
    depth = k[3] - k[2]
    g = s.gap("keyboard", "laptop")
    return g >= depth - EDGE_TOL, (f"gap {_f(g)}, keyboard depth {_f(depth)}; "
                                   + s.xy("keyboard", "laptop"))


@check("U27", "each candle at least 20 cm from the vase (footprint gap "
              ">= 0.4)")
def _u27(s):
    cs = every(s, "candle", 2)
    g = {c: s.gap(c, "vase") for c in cs}
    return all(v >= CM20 for v in g.values()), "gaps " + ", ".join(
        f"{k} {_f(v)}" for k, v in g.items())


@check("U28", "a couple inches between each of the perfumes (every "
              "pairwise footprint gap >= 0.1)")
def _u28(s):
    pairs = [(a, b) for i, a in enumerate(PERFUMES) for b in PERFUMES[i + 1:]]
    g = {f"{a}-{b}": s.gap(a, b) for a, b in pairs}
    return all(v >= INCHES2 for v in g.values()), "gaps " + ", ".join(
        f"{k} {_f(v)}" for k, v in g.items())


# ------------------------------- 8: an order by distance or by size
@check("U29", "centre distance to the plate: spoon < fork < knife, each "
              "step >= 0.05")
def _u29(s):
    p = "serving_plate_1"
    d = [dist(s, n, p) for n in ("spoon_1", "fork_1", "knife_1")]
    return ordered(d), "distances spoon, fork, knife " + ", ".join(map(_f, d))


@check("U30", "reach from my seat: mug < mouse < lamp, each step >= 0.05")
def _u30(s):
    d = [reach(s, n) for n in ("mug", "mouse", "lamp")]
    return ordered(d), "reach mug, mouse, lamp " + ", ".join(map(_f, d))


@check("U31", "reach from my seat: both candles < vase < tray, each step "
              ">= 0.05")
def _u31(s):
    cs = every(s, "candle", 2)
    c = max(reach(s, n) for n in cs)
    d = [c, reach(s, "vase"), reach(s, "tray")]
    return ordered(d), ("reach farther candle, vase, tray "
                        + ", ".join(map(_f, d)))


@check("U32", "footprint gap to the mirror: large < medium < small, each "
              "step >= 0.05")
def _u32(s):
    d = [s.gap(n, "mirror") for n in reversed(PERFUMES)]
    return ordered(d), "gaps large, medium, small " + ", ".join(map(_f, d))
