"""One objective geometric check per request of the fifth held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.on, s.share, s.reach, s.names,
s.xy``, and ``s.o`` only for the names of the objects on the table.  The
word-predicates are defined HERE, below, so that this docstring is exactly
what is checked, whatever thresholds the runner or other sets use.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"my half", "in front of me" and "closest to me" are the speaker's (with one
diner the speaker is that diner).  Positions are object centres; extents are
the axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax).

Scale: the 3-unit table is taken as about 1.4 m, so 1 unit is about 47 cm,
10 cm about 0.21, an inch about 0.054.  A hand's width (about 9 cm) is about
0.2; 0.15 is accepted for "a hand's width" (as heldout4).  A distance the
user states is converted at that scale and given about 20-25 % slack in the
layout's favour: "at least 15 cm" (0.32) is met from 0.25, "at least 8
inches" (0.43) from 0.3, "30 cm max" (0.64) up to 0.8, "about 40 cm square"
(0.85) by a clear square of side 0.75.

Words -> geometry (the tolerance a reasonable person would accept):
  left end / right end:     x < W/3  /  x > 2W/3   (the outer third)
  at the front / at the back:  y < D/3  /  y > 2D/3
  corner (front|back, left|right):  both, e.g. back-left: x < W/3, y > 2D/3
  A left of B / A right of B:  A's footprint lies left (right) of B's, 0.05
                            tolerance (xmax(A) <= xmin(B) + 0.05), and the
                            two are level: their y-ranges overlap
  A in front of B / A behind B:  A's footprint lies nearer to (farther from)
                            the front edge than B's, 0.05 tolerance, and
                            their x-ranges overlap (straight in front/behind)
  beside / next to / near to / just behind:  footprint gap <= 0.2, on top of
                            any relation named
  right up against (ZS3):   footprint gap <= 0.1
  on top of (ZT4):          s.on: >= 90% of the object's footprint over the
                            other's
  folded on the plate (ZD4):  the napkin (longer than the plate is wide)
                            has its centre inside the plate's footprint and
                            >= 50% of its footprint over the plate; "the
                            fork on its own": <= 10% of the fork over the
                            napkin
  just above the tip of the knife (ZD1):  the glass behind the knife (as
                            above) and next to it (gap <= 0.2)
  a hand's width between the plate and the cutlery on both sides (ZD2):
                            napkin and fork left of the plate, knife and
                            spoon right of it (footprints, level); the gap
                            from the plate to each of napkin, fork and knife
                            (the nearest things either side) between 0.15
                            and 0.4 (about a hand, not sent away)
  on the left beside the fork (ZD3):  the spoon left of the plate
                            (footprints, level) and next to the fork
  round the corner, me on the long side, him at the right-hand end (ZD5):
                            one plate at the front (y < D/3) and not at an
                            end (x <= 2W/3); the other at the right end
                            (x > 2W/3) with D/4 <= y <= 3D/4 (at the end,
                            not along a long side)
  plates in closer across the table, 30 cm max (ZD6):  plates on opposite
                            halves (y < D/2 and y >= D/2) and their footprint
                            gap <= 0.8
  both glasses on my half (ZD7):  both glasses' centres y < D/2
  left half completely empty (ZD8):  every object's footprint xmin >=
                            W/2 - 0.05
  in the gap between the laptop and the monitor (ZS1):  the mug behind the
                            laptop and in front of the monitor (as above)
  back from the front edge by at least 15 cm (ZS2):  ymin >= 0.25 for both
                            keyboard and mouse
  right in front of me in the middle, keyboard to the left of it (ZS4):
                            the mouse's centre |x - W/2| <= 0.25 and
                            y < D/3; the keyboard left of the mouse (as
                            above)
  right-hand third completely empty (ZS5):  every object's footprint xmax
                            <= 2W/3 + 0.05
  at least 8 inches in from every edge (ZS7):  the mug's footprint >= 0.3
                            from each of the four edges
  the laptop in front of the keyboard (ZS8):  as "in front of" above
  two piles, kept apart (ZC1):  the four magazines split into two pairs,
                            each pair stacked (s.on one way), and no
                            magazine of one pile with more than 10% of its
                            footprint over one of the other
  right beside each other, on the same side of the vase (ZC2):  candle
                            footprint gap <= 0.2 (as beside) and both
                            candles' centres beyond the same edge of the
                            vase's footprint (both left of xmin, or both
                            right of xmax, or both in front of ymin, or
                            both behind ymax)
  runs front to back, long side away from me (ZC3):  the tray's footprint
                            deeper (y) than it is wide (x)
  one candle in each back corner (ZC4):  one candle back-left, the other
                            back-right
  the closest thing to me out of everything (ZC5):  the remote's centre
                            strictly nearer the speaker's seat than every
                            other object's centre; the tray, which things
                            lie on, is not counted
  both candles in front of the vase (ZC6):  each candle in front of the
                            vase (as above)
  a clear patch in the middle, about 40 cm square (ZC7):  no object's
                            footprint meets the open square |x - W/2| <
                            0.375, |y - D/2| < 0.375
  keys in the front right corner, off the tray (ZC8):  front-right corner
                            and <= 10% of the keys over the tray
  in the order I use it, left to right (ZT1):  x(cleanser) < x(serum) <
                            x(moisturiser), the three level (y-ranges
                            overlapping pairwise)
  sideways in front of the palette, along the edge (ZT2):  the brush in
                            front of the palette (as above) and its
                            footprint wider (x) than deep (y)
  a good hand's width away from the mirror (ZT5):  each perfume's footprint
                            gap to the mirror >= 0.15
  at the back, behind the small one and the medium one (ZT6):  the large
                            perfume behind each of the other two (as above)
  right next to the palette, on its left-hand side (ZT8):  the moisturiser
                            left of the palette and next to it
Whose object (dining): with one diner the names end in _1; with two, the
checks are about both settings at once (both plates, both glasses, all
objects), so no owner needs to be decided.
"""

import itertools

from family_defaults import checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / in_front_of / behind
NEXT_TO = 0.2         # beside / next to / near to: footprint gap <= NEXT_TO
AGAINST = 0.1         # ZS3 "right up against": gap <= AGAINST
HAND = 0.15           # "a hand's width"
HAND_MAX = 0.4        # ZD2: not more than about two hands
CLOSER = 0.8          # ZD6: "30 cm max" between the plates
WRIST = 0.25          # ZS2: "at least 15 cm" back from the front edge
CAT = 0.3             # ZS7: "at least 8 inches" from every edge
PATCH = 0.375         # ZC7: half the side of the clear square
MIDDLE = 0.25         # ZS4: "in the middle": |x - W/2| <= MIDDLE


check = checker(CHECKS)  # registers each check below in CHECKS


# --- word-predicates -----------------------------------------------------
def left_end(s, n):
    return s.x(n) < s.W / 3


def right_end(s, n):
    return s.x(n) > 2 * s.W / 3


def at_front(s, n):
    return s.y(n) < s.D / 3


def at_back(s, n):
    return s.y(n) > 2 * s.D / 3


def corner(s, n, fb, lr):
    return ((at_front if fb == "front" else at_back)(s, n)
            and (left_end if lr == "left" else right_end)(s, n))


def _y_overlap(s, a, b):
    _, _, ay0, ay1 = s.ext(a)
    _, _, by0, by1 = s.ext(b)
    return ay0 < by1 and by0 < ay1


def _x_overlap(s, a, b):
    ax0, ax1, _, _ = s.ext(a)
    bx0, bx1, _, _ = s.ext(b)
    return ax0 < bx1 and bx0 < ax1


def left_of(s, a, b):
    return s.ext(a)[1] <= s.ext(b)[0] + TOL and _y_overlap(s, a, b)


def right_of(s, a, b):
    return s.ext(a)[0] >= s.ext(b)[1] - TOL and _y_overlap(s, a, b)


def in_front_of(s, a, b):
    return s.ext(a)[3] <= s.ext(b)[2] + TOL and _x_overlap(s, a, b)


def behind(s, a, b):
    return s.ext(a)[2] >= s.ext(b)[3] - TOL and _x_overlap(s, a, b)


def next_to(s, a, b):
    return s.gap(a, b) <= NEXT_TO


def near_half(s, n):
    return s.y(n) < s.D / 2


def width(s, n):
    x0, x1, _, _ = s.ext(n)
    return x1 - x0


def depth(s, n):
    _, _, y0, y1 = s.ext(n)
    return y1 - y0


def one(s, prefix):
    """The only object named prefix* (a one-diner setting)."""
    ns = s.names(prefix)
    if not ns:
        raise KeyError(prefix)
    return ns[0]


def two(s, prefix):
    ns = s.names(prefix)
    if len(ns) < 2:
        raise KeyError(f"two {prefix}")
    return ns[0], ns[1]


def _f(v):
    return f"{v:.2f}"


# --- dining: one diner ---------------------------------------------------
@check("ZD1", "the glass just above the knife's tip: behind the knife (x-ranges "
              "overlap) and within 0.2 of it")
def _zd1(s):
    g, k = one(s, "glass"), one(s, "knife")
    gp = s.gap(g, k)
    ok = behind(s, g, k) and gp <= NEXT_TO
    return ok, f"gap {_f(gp)}; " + s.xy(g, k)


@check("ZD2", "napkin and fork left of the plate, knife and spoon right of it, "
              "and 0.15 <= gap(plate, napkin|fork|knife) <= 0.4")
def _zd2(s):
    p = one(s, "serving_plate")
    n, f = one(s, "napkin"), one(s, "fork")
    k, sp = one(s, "knife"), one(s, "spoon")
    sides = (left_of(s, n, p) and left_of(s, f, p)
             and right_of(s, k, p) and right_of(s, sp, p))
    g = {m: s.gap(m, p) for m in (n, f, k)}
    room = all(HAND <= v <= HAND_MAX for v in g.values())
    return sides and room, (f"sides {sides}; gaps "
                            + ", ".join(f"{m} {_f(v)}" for m, v in g.items())
                            + "; " + s.xy(p, n, f, k, sp))


@check("ZD3", "the spoon left of the plate (footprints, level) and next to the "
              "fork (gap <= 0.2)")
def _zd3(s):
    p, sp, f = one(s, "serving_plate"), one(s, "spoon"), one(s, "fork")
    g = s.gap(sp, f)
    ok = left_of(s, sp, p) and g <= NEXT_TO
    return ok, f"gap to fork {_f(g)}; " + s.xy(p, sp, f)


@check("ZD4", "the napkin's centre inside the plate's footprint with >= 50% of it "
              "over the plate; <= 10% of the fork over the napkin")
def _zd4(s):
    p, n, f = one(s, "serving_plate"), one(s, "napkin"), one(s, "fork")
    x0, x1, y0, y1 = s.ext(p)
    inside = x0 <= s.x(n) <= x1 and y0 <= s.y(n) <= y1
    sh, fsh = s.share(n, p), s.share(f, n)
    ok = inside and sh >= 0.5 and fsh <= 0.1
    return ok, (f"napkin centre inside {inside}, on plate {sh:.0%}; fork on "
                f"napkin {fsh:.0%}; " + s.xy(p, n, f))


# --- dining: two diners --------------------------------------------------
@check("ZD5", "one plate at the front (y < D/3, x <= 2W/3), the other at the "
              "right end (x > 2W/3, D/4 <= y <= 3D/4)")
def _zd5(s):
    a, b = two(s, "serving_plate")

    def long_side(n):
        return at_front(s, n) and s.x(n) <= 2 * s.W / 3

    def right_end_seat(n):
        return right_end(s, n) and s.D / 4 <= s.y(n) <= 3 * s.D / 4

    ok = ((long_side(a) and right_end_seat(b))
          or (long_side(b) and right_end_seat(a)))
    return ok, s.xy(a, b)


@check("ZD6", "plates on opposite halves and their footprint gap <= 0.8")
def _zd6(s):
    a, b = two(s, "serving_plate")
    across = near_half(s, a) != near_half(s, b)
    g = s.gap(a, b)
    return across and g <= CLOSER, (f"across {across}, gap {_f(g)}; "
                                    + s.xy(a, b))


@check("ZD7", "both glasses on the speaker's half (y < D/2)")
def _zd7(s):
    a, b = two(s, "glass")
    return near_half(s, a) and near_half(s, b), s.xy(a, b)


@check("ZD8", "the left half empty: every footprint's xmin >= W/2 - 0.05")
def _zd8(s):
    lim = s.W / 2 - TOL
    out = [n for n in sorted(s.o) if s.ext(n)[0] < lim]
    return not out, (f"reaching into the left half: {out or 'none'}; "
                     + " ".join(f"{n} xmin {_f(s.ext(n)[0])}" for n in out))


# --- study ---------------------------------------------------------------
@check("ZS1", "the mug behind the laptop and in front of the monitor (x-ranges "
              "overlap)")
def _zs1(s):
    ok = behind(s, "mug", "laptop") and in_front_of(s, "mug", "monitor")
    return ok, s.xy("mug", "laptop", "monitor")


@check("ZS2", "keyboard and mouse both >= 0.25 back from the front edge (ymin)")
def _zs2(s):
    k, m = s.ext("keyboard")[2], s.ext("mouse")[2]
    return k >= WRIST and m >= WRIST, (f"keyboard ymin {_f(k)}, mouse ymin "
                                       f"{_f(m)}")


@check("ZS3", "the lamp behind the monitor (x-ranges overlap) and right up "
              "against it (gap <= 0.1)")
def _zs3(s):
    g = s.gap("lamp", "monitor")
    ok = behind(s, "lamp", "monitor") and g <= AGAINST
    return ok, f"gap {_f(g)}; " + s.xy("lamp", "monitor")


@check("ZS4", "the mouse in front of me in the middle (|x - W/2| <= 0.25, "
              "y < D/3), the keyboard left of it (footprints, level)")
def _zs4(s):
    mid = abs(s.x("mouse") - s.W / 2) <= MIDDLE and at_front(s, "mouse")
    ok = mid and left_of(s, "keyboard", "mouse")
    return ok, f"mouse in the middle front {mid}; " + s.xy("mouse", "keyboard")


@check("ZS5", "the right-hand third empty: every footprint's xmax <= 2W/3 + 0.05")
def _zs5(s):
    lim = 2 * s.W / 3 + TOL
    out = [n for n in sorted(s.o) if s.ext(n)[1] > lim]
    return not out, (f"reaching into the right third: {out or 'none'}; "
                     + " ".join(f"{n} xmax {_f(s.ext(n)[1])}" for n in out))


@check("ZS6", "the mug just behind the mouse (x-ranges overlap, gap <= 0.2)")
def _zs6(s):
    g = s.gap("mug", "mouse")
    ok = behind(s, "mug", "mouse") and g <= NEXT_TO
    return ok, f"gap {_f(g)}; " + s.xy("mug", "mouse")


@check("ZS7", "the mug's footprint >= 0.3 from every edge of the desk")
def _zs7(s):
    x0, x1, y0, y1 = s.ext("mug")
    m = {"left": x0, "right": s.W - x1, "front": y0, "back": s.D - y1}
    return min(m.values()) >= CAT, ", ".join(f"{k} {_f(v)}" for k, v in m.items())


@check("ZS8", "the laptop in front of the keyboard (footprints, x-ranges "
              "overlap)")
def _zs8(s):
    return in_front_of(s, "laptop", "keyboard"), s.xy("laptop", "keyboard")


# --- coffee --------------------------------------------------------------
@check("ZC1", "the magazines in two stacked pairs, no magazine >10% over one "
              "of the other pile")
def _zc1(s):
    ms = s.names("magazine")
    if len(ms) != 4:
        raise KeyError("four magazines")
    for rest in itertools.combinations(ms[1:], 1):
        p1 = [ms[0], rest[0]]
        p2 = [m for m in ms if m not in p1]
        stacked = all(s.on(a, b) or s.on(b, a) for a, b in (p1, p2))
        apart = all(s.share(a, b) <= 0.1 and s.share(b, a) <= 0.1
                    for a in p1 for b in p2)
        if stacked and apart:
            return True, f"piles {p1} and {p2}; " + s.xy(*ms)
    return False, "no split into two separate stacked pairs; " + s.xy(*ms)


@check("ZC2", "the candles beside each other (gap <= 0.2), both beyond the same "
              "edge of the vase's footprint")
def _zc2(s):
    a, b = two(s, "candle")
    x0, x1, y0, y1 = s.ext("vase")
    sides = {"left": lambda n: s.x(n) < x0, "right": lambda n: s.x(n) > x1,
             "front": lambda n: s.y(n) < y0, "behind": lambda n: s.y(n) > y1}
    same = [k for k, f in sides.items() if f(a) and f(b)]
    g = s.gap(a, b)
    return bool(same) and g <= NEXT_TO, (f"gap {_f(g)}, same side "
                                         f"{same or 'none'}; "
                                         + s.xy("vase", a, b))


@check("ZC3", "the tray's footprint deeper (y) than wide (x)")
def _zc3(s):
    w, d = width(s, "tray"), depth(s, "tray")
    return d > w, f"tray {_f(w)} wide, {_f(d)} deep; " + s.xy("tray")


@check("ZC4", "one candle in the back-left corner, the other in the back-right "
              "(x < W/3 | x > 2W/3, y > 2D/3)")
def _zc4(s):
    a, b = two(s, "candle")
    ok = ((corner(s, a, "back", "left") and corner(s, b, "back", "right"))
          or (corner(s, b, "back", "left") and corner(s, a, "back", "right")))
    return ok, s.xy(a, b)


@check("ZC5", "the remote's centre nearer the speaker's seat than every other "
              "object's but the tray's")
def _zc5(s):
    r = s.reach("remote_controller")
    others = {n: s.reach(n) for n in s.o
              if n not in ("remote_controller", "tray")}
    near = min(others, key=others.get)
    return r < others[near], (f"remote {_f(r)}, nearest other {near} "
                              f"{_f(others[near])}")


@check("ZC6", "both candles in front of the vase (footprints, x-ranges overlap)")
def _zc6(s):
    a, b = two(s, "candle")
    ok = in_front_of(s, a, "vase") and in_front_of(s, b, "vase")
    return ok, s.xy("vase", a, b)


@check("ZC7", "nothing's footprint meets the square |x - W/2| < 0.375, "
              "|y - D/2| < 0.375")
def _zc7(s):
    X0, X1 = s.W / 2 - PATCH, s.W / 2 + PATCH
    Y0, Y1 = s.D / 2 - PATCH, s.D / 2 + PATCH
    inside = []
    for n in sorted(s.o):
        x0, x1, y0, y1 = s.ext(n)
        if x0 < X1 and x1 > X0 and y0 < Y1 and y1 > Y0:
            inside.append(n)
    return not inside, f"in the patch: {inside or 'none'}"


@check("ZC8", "the keys in the front-right corner (x > 2W/3, y < D/3) and off "
              "the tray (<= 10% over it)")
def _zc8(s):
    sh = s.share("keys", "tray")
    ok = corner(s, "keys", "front", "right") and sh <= 0.1
    return ok, f"keys over the tray {sh:.0%}; " + s.xy("keys", "tray")


# --- dressing ------------------------------------------------------------
PERFUMES = ["perfume_small", "perfume_medium", "perfume_large"]


@check("ZT1", "cleanser, serum, moisturiser left to right (centres), level "
              "(y-ranges overlap pairwise)")
def _zt1(s):
    ns = ["cleanser", "serum", "moisturiser"]
    order = s.x("cleanser") < s.x("serum") < s.x("moisturiser")
    level = all(_y_overlap(s, a, b) for a, b in itertools.combinations(ns, 2))
    return order and level, f"order {order}, level {level}; " + s.xy(*ns)


@check("ZT2", "the makeup brush in front of the palette (x-ranges overlap), "
              "lying sideways (footprint wider than deep)")
def _zt2(s):
    b = "makeup_brush"
    side = width(s, b) > depth(s, b)
    ok = in_front_of(s, b, "palette") and side
    return ok, f"sideways {side}; " + s.xy(b, "palette")


@check("ZT3", "the jewellery box next to the hairbrush (gap <= 0.2)")
def _zt3(s):
    g = s.gap("jewellery_box", "hairbrush")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("jewellery_box", "hairbrush")


@check("ZT4", "the lipstick on the palette (>= 90% of it over the palette)")
def _zt4(s):
    return s.on("lipstick", "palette"), s.xy("lipstick", "palette")


@check("ZT5", "every perfume's footprint >= 0.15 from the mirror's")
def _zt5(s):
    g = {n: s.gap(n, "mirror") for n in PERFUMES}
    return min(g.values()) >= HAND, " ".join(f"{n} gap {_f(v)}"
                                             for n, v in g.items())


@check("ZT6", "the large perfume behind the small and the medium one "
              "(footprints, x-ranges overlap)")
def _zt6(s):
    ok = (behind(s, "perfume_large", "perfume_small")
          and behind(s, "perfume_large", "perfume_medium"))
    return ok, s.xy(*PERFUMES)


@check("ZT7", "the watch next to the lipstick (gap <= 0.2)")
def _zt7(s):
    g = s.gap("watch", "lipstick")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("watch", "lipstick")


@check("ZT8", "the moisturiser left of the palette (footprints, level) and next "
              "to it (gap <= 0.2)")
def _zt8(s):
    g = s.gap("moisturiser", "palette")
    ok = left_of(s, "moisturiser", "palette") and g <= NEXT_TO
    return ok, f"gap {_f(g)}; " + s.xy("moisturiser", "palette")
