"""One objective geometric check per request of the sixth held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.share, s.reach, s.names, s.xy``,
and ``s.o`` only for the names of the objects on the table.  The
word-predicates are defined HERE, below, so that this docstring is exactly
what is checked, whatever thresholds the runner or other sets use.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"me" and "face me" are the speaker's (with one diner the speaker is that
diner).  Positions are object centres; extents are the axis-aligned
footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax); a gap is the shortest
distance between two footprints (``s.gap``, 0 when they touch).

Scale: the 3-unit table is taken as about 1.4 m, as heldout5, so 1 unit is
about 47 cm, 10 cm about 0.21, an inch about 0.054, a foot about 0.65.  A
palm's or hand's width (about 9 cm) is about 0.2, two fingers (about 4 cm)
about 0.08.  A distance the user states is converted at that scale and given
about 20-25 % slack in the layout's favour: "within a palm's width" (0.2) is
met up to 0.25, "at least 20 cm" (0.43) from 0.33, "at least a metre" (2.14)
from 1.6, "at least 40 cm" (0.85) from 0.64, "a hand or so" from 0.15 (as
heldout4/5 take a hand's width), "minimum 10 cm" (0.21) from 0.16, "within
about 50cm" (1.07) up to 1.34, "a good foot" (0.65) from 0.5, "at least two
fingers" (0.08) from 0.06, "about 4 inches" (0.22) from 0.16 (a clearance:
more is never worse).

Words -> geometry (the tolerance a reasonable person would accept):
  left end / right end:     x < W/3  /  x > 2W/3   (the outer third)
  at the front / at the back:  y < D/3  /  y > 2D/3
  corner (front|back, left|right):  both, e.g. back-right: x > 2W/3, y > 2D/3
  the middle / centre of the table:  |x - W/2| <= W/4 and |y - D/2| <= D/6 (the
                            runner's and kinds' "central")
  A left of B / A right of B:  A's footprint lies left (right) of B's, 0.05
                            tolerance (xmax(A) <= xmin(B) + 0.05), and the
                            two are level: their y-ranges overlap
  A in front of B / A behind B:  A's footprint lies nearer to (farther from)
                            the front edge than B's, 0.05 tolerance, and
                            their x-ranges overlap (straight in front/behind)
  beside / next to / alongside / just behind / just off:  footprint gap
                            <= 0.2, on top of any relation named
  on the tray (AC3):        >= 90% of each candle's footprint over the tray's
  a pile / stacked (AD6):   one napkin with >= 50% of its footprint over the
                            other (a loose pile, not a squared stack)
  fork on the right of the plate as well, with the knife (AD1):  fork and
                            knife both right of the plate (footprints, level)
  within a palm's width of the plate (AD2):  gap(glass, plate) <= 0.25
  my full place setting to the right-hand end (AD3):  the plate at the right
                            end (x > 2W/3) and every other piece of the
                            setting (napkin, fork, knife, spoon, glass) with
                            its centre on the right half (x > W/2): nothing
                            left behind on the left side
  at least 20 cm back from the edge (AD4):  the plate's ymin >= 0.33
  at least a metre between the two plates (AD5):  gap(plate, plate) >= 1.6
  both napkins in one pile at the left end (AD6):  the pile (above) with both
                            napkins' centres at the left end
  keep everything off the join down the middle (AD7):  no footprint spans
                            the line x = W/2: every object has xmax <=
                            W/2 + 0.02 or xmin >= W/2 - 0.02 (a centimetre's
                            overhang forgiven)
  all the knives forks n spoons in the centre of the table (AD8):  every fork, knife
                            and spoon in the middle of the table (above)
  beside the monitor on its left, same distance back (AS1):  laptop left of
                            the monitor (footprints, level) and gap <= 0.2
  at least 40 cm away from the laptop (AS2):  gap(mug, laptop) >= 0.64
  front half free but for keyboard and mouse, the rest back past the middle
                            (AS3):  every other object's footprint ymin >=
                            D/2 - 0.05
  the laptop in the back right corner (AS4):  corner (above)
  a hand or so of clear space from the screen (AS5):  gap(lamp, monitor)
                            >= 0.15
  mouse on the right with minimum 10 cm between them (AS6):  the mouse right
                            of the keyboard (footprints, level) and their
                            gap >= 0.16
  the lamp on one side of the monitor and the mug on the other (AS7):  one of
                            them left of the monitor and the other right of
                            it (footprints, level)
  the lamp within about 50cm of me (AS8):  the lamp's centre <= 1.34 from
                            the speaker's seat (W/2, 0)
  the magazine pile to the tray's left, alongside it (AC1):  every magazine
                            left of the tray (footprints, level) and next to
                            it (gap <= 0.2)
  the remote on the table just off the right end of the tray (AC2):  <= 10%
                            of the remote over the tray, the remote right of
                            the tray (footprints, level) and gap <= 0.2
  the vase at one end, any end (AC4):  the vase at the left end or the right
                            end (above)
  the tray smack in the center of the table (AC5):  the tray in the middle
                            (above)
  the magazines turned sideways, spines facing me (AC6):  every magazine's
                            footprint wider (x) than deep (y): the long side
                            (the spine) along the front
  each candle a good foot away from the vase (AC7):  gap(candle, vase) >= 0.5
                            for both candles
  candles and vase in a row from front to back, one behind the other (AC8):
                            the three centres' x within 0.15 of each other
                            (max - min), and, ordered by y, each footprint
                            behind the one before (as "behind" above)
  the small perfume directly beside the watch (AT1):  gap <= 0.2
  the lipstick just behind the palette (AT2):  behind (above) and gap <= 0.2
  the makeup brush nearer to the hairbrush than to anything else (AT3):  the
                            hairbrush's footprint strictly the nearest to
                            the brush's of all the objects
  the watch right next to the mirror (AT4):  gap <= 0.2
  at least two fingers of space between each of the bottles (AT5):  every
                            pair of perfumes with a gap >= 0.06
  moisturiser, cleanser and serum down the left-hand edge, front to back in a
                            line (AT6):  each footprint's xmin <= 0.25 (within
                            about 12 cm of the left edge) and, ordered by y,
                            each behind the one before (as "behind" above)
  about 4 inches between the mirror and the back edge (AT7):  D - the
                            mirror's ymax >= 0.16
  the big perfume out in the middle (AT8):  the large perfume in the middle
                            of the table (above)
Whose object (dining): with one diner the names end in _1; with two, the
checks are about both settings at once (both plates, both napkins, all the
cutlery, all objects), so no owner needs to be decided.
"""

import itertools

from family_defaults import checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / in_front_of / behind
NEXT_TO = 0.2         # beside / next to / alongside / just behind: gap <= NEXT_TO
PILE = 0.5            # AD6: one napkin at least half over the other
PALM = 0.25           # AD2: "within a palm's width"
BUMP = 0.33           # AD4: "at least 20 cm back from the edge"
METRE = 1.6           # AD5: "at least a metre between the two plates"
JOIN = 0.02           # AD7: overhang over the join forgiven
SPILL = 0.64          # AS2: "at least 40 cm away"
HAND = 0.15           # AS5: "a hand or so"
ROOM = 0.16           # AS6: "minimum 10 cm"
REACH = 1.34          # AS8: "within about 50cm of me"
FOOT = 0.5            # AC7: "a good foot"
LINE = 0.15           # AC8: x spread of a front-to-back line
FINGERS = 0.06        # AT5: "two fingers of space"
EDGE = 0.25           # AT6: "down the left-hand edge"
TILT = 0.16           # AT7: "about 4 inches" behind the mirror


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


def middle(s, n):
    return (abs(s.x(n) - s.W / 2) <= s.W / 4
            and abs(s.y(n) - s.D / 2) <= s.D / 6)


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


def width(s, n):
    x0, x1, _, _ = s.ext(n)
    return x1 - x0


def depth(s, n):
    _, _, y0, y1 = s.ext(n)
    return y1 - y0


def column(s, names):
    """Ordered by y (front to back), each footprint behind the one before."""
    order = sorted(names, key=s.y)
    return all(behind(s, b, a) for a, b in zip(order, order[1:])), order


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
@check("AD1", "fork and knife both right of the plate (footprints, level)")
def _ad1(s):
    p, f, k = one(s, "serving_plate"), one(s, "fork"), one(s, "knife")
    rf, rk = right_of(s, f, p), right_of(s, k, p)
    return rf and rk, f"fork right {rf}, knife right {rk}; " + s.xy(p, f, k)


@check("AD2", "the glass within 0.25 of the plate (footprint gap)")
def _ad2(s):
    g, p = one(s, "glass"), one(s, "serving_plate")
    gp = s.gap(g, p)
    return gp <= PALM, f"gap {_f(gp)}; " + s.xy(g, p)


@check("AD3", "the plate at the right end (x > 2W/3), every other piece of the "
              "setting with its centre right of W/2")
def _ad3(s):
    p = one(s, "serving_plate")
    rest = [one(s, k) for k in ("napkin", "fork", "knife", "spoon", "glass")]
    left = [n for n in rest if s.x(n) <= s.W / 2]
    ok = right_end(s, p) and not left
    return ok, (f"plate at the right end {right_end(s, p)}, left behind: "
                f"{left or 'none'}; " + s.xy(p, *rest))


@check("AD4", "the plate's footprint >= 0.33 back from the front edge (ymin)")
def _ad4(s):
    p = one(s, "serving_plate")
    y0 = s.ext(p)[2]
    return y0 >= BUMP, f"plate ymin {_f(y0)}; " + s.xy(p)


# --- dining: two diners --------------------------------------------------
@check("AD5", "the two plates' footprints >= 1.6 apart")
def _ad5(s):
    a, b = two(s, "serving_plate")
    g = s.gap(a, b)
    return g >= METRE, f"gap {_f(g)}; " + s.xy(a, b)


@check("AD6", "the napkins in one pile (>= 50% of one over the other), both "
              "centres at the left end (x < W/3)")
def _ad6(s):
    a, b = two(s, "napkin")
    sh = max(s.share(a, b), s.share(b, a))
    ends = left_end(s, a) and left_end(s, b)
    return sh >= PILE and ends, (f"overlap {sh:.0%}, at the left end {ends}; "
                                 + s.xy(a, b))


@check("AD7", "no footprint spans the line x = W/2 (0.02 overhang forgiven)")
def _ad7(s):
    lo, hi = s.W / 2 - JOIN, s.W / 2 + JOIN
    on = [n for n in sorted(s.o) if s.ext(n)[0] < lo and s.ext(n)[1] > hi]
    return not on, (f"on the join: {on or 'none'}; "
                    + " ".join(f"{n} x {_f(s.ext(n)[0])}..{_f(s.ext(n)[1])}"
                               for n in on))


@check("AD8", "every fork, knife and spoon in the middle of the table "
              "(|x - W/2| <= W/4, |y - D/2| <= D/6)")
def _ad8(s):
    ns = [n for k in ("fork", "knife", "spoon") for n in two(s, k)]
    out = [n for n in ns if not middle(s, n)]
    return not out, f"not in the middle: {out or 'none'}; " + s.xy(*ns)


# --- study ---------------------------------------------------------------
@check("AS1", "the laptop left of the monitor (footprints, level) and beside it "
              "(gap <= 0.2)")
def _as1(s):
    g = s.gap("laptop", "monitor")
    lo = left_of(s, "laptop", "monitor")
    return lo and g <= NEXT_TO, (f"left and level {lo}, gap {_f(g)}; "
                                 + s.xy("laptop", "monitor"))


@check("AS2", "the mug's footprint >= 0.64 from the laptop's")
def _as2(s):
    g = s.gap("mug", "laptop")
    return g >= SPILL, f"gap {_f(g)}; " + s.xy("mug", "laptop")


@check("AS3", "every object but the keyboard and the mouse with its footprint's "
              "ymin >= D/2 - 0.05")
def _as3(s):
    lim = s.D / 2 - TOL
    rest = [n for n in sorted(s.o) if n not in ("keyboard", "mouse")]
    if not rest:
        raise KeyError("the other objects")
    out = [n for n in rest if s.ext(n)[2] < lim]
    return not out, (f"in the front half: {out or 'none'}; "
                     + " ".join(f"{n} ymin {_f(s.ext(n)[2])}" for n in rest))


@check("AS4", "the laptop in the back-right corner (x > 2W/3, y > 2D/3)")
def _as4(s):
    return corner(s, "laptop", "back", "right"), s.xy("laptop")


@check("AS5", "the lamp's footprint >= 0.15 from the monitor's")
def _as5(s):
    g = s.gap("lamp", "monitor")
    return g >= HAND, f"gap {_f(g)}; " + s.xy("lamp", "monitor")


@check("AS6", "the mouse right of the keyboard (footprints, level) with a gap "
              ">= 0.16")
def _as6(s):
    g = s.gap("mouse", "keyboard")
    r = right_of(s, "mouse", "keyboard")
    return r and g >= ROOM, (f"right and level {r}, gap {_f(g)}; "
                             + s.xy("mouse", "keyboard"))


@check("AS7", "one of lamp and mug left of the monitor, the other right of it "
              "(footprints, level)")
def _as7(s):
    m = "monitor"
    ok = ((left_of(s, "lamp", m) and right_of(s, "mug", m))
          or (left_of(s, "mug", m) and right_of(s, "lamp", m)))
    return ok, s.xy("lamp", m, "mug")


@check("AS8", "the lamp's centre <= 1.34 from the speaker's seat (W/2, 0)")
def _as8(s):
    r = s.reach("lamp")
    return r <= REACH, f"lamp {_f(r)} from the seat; " + s.xy("lamp")


# --- coffee --------------------------------------------------------------
@check("AC1", "every magazine left of the tray (footprints, level) and beside it "
              "(gap <= 0.2)")
def _ac1(s):
    ms = s.names("magazine")
    if len(ms) != 4:
        raise KeyError("four magazines")
    bad = [m for m in ms
           if not (left_of(s, m, "tray") and next_to(s, m, "tray"))]
    return not bad, (f"not alongside on the left: {bad or 'none'}; gaps "
                     + ", ".join(_f(s.gap(m, "tray")) for m in ms)
                     + "; " + s.xy("tray", *ms))


@check("AC2", "the remote off the tray (<= 10% over it), right of it "
              "(footprints, level) and beside it (gap <= 0.2)")
def _ac2(s):
    r = "remote_controller"
    sh, g = s.share(r, "tray"), s.gap(r, "tray")
    ro = right_of(s, r, "tray")
    ok = sh <= 0.1 and ro and g <= NEXT_TO
    return ok, (f"over the tray {sh:.0%}, right and level {ro}, gap {_f(g)}; "
                + s.xy(r, "tray"))


@check("AC3", "both candles on the tray (>= 90% of each over it)")
def _ac3(s):
    a, b = two(s, "candle")
    sa, sb = s.share(a, "tray"), s.share(b, "tray")
    return sa >= 0.9 and sb >= 0.9, (f"{a} {sa:.0%}, {b} {sb:.0%} over the "
                                     f"tray; " + s.xy("tray", a, b))


@check("AC4", "the vase at the left end or the right end (x < W/3 or x > 2W/3)")
def _ac4(s):
    return left_end(s, "vase") or right_end(s, "vase"), s.xy("vase")


@check("AC5", "the tray in the middle of the table (|x - W/2| <= W/4, "
              "|y - D/2| <= D/6)")
def _ac5(s):
    return middle(s, "tray"), s.xy("tray")


@check("AC6", "every magazine's footprint wider (x) than deep (y)")
def _ac6(s):
    ms = s.names("magazine")
    if len(ms) != 4:
        raise KeyError("four magazines")
    bad = [m for m in ms if not width(s, m) > depth(s, m)]
    return not bad, (f"still upright: {bad or 'none'}; " + ", ".join(
        f"{m} {_f(width(s, m))} x {_f(depth(s, m))}" for m in ms))


@check("AC7", "each candle's footprint >= 0.5 from the vase's")
def _ac7(s):
    a, b = two(s, "candle")
    ga, gb = s.gap(a, "vase"), s.gap(b, "vase")
    return min(ga, gb) >= FOOT, (f"gaps {a} {_f(ga)}, {b} {_f(gb)}; "
                                 + s.xy("vase", a, b))


@check("AC8", "candles and vase in a front-to-back line: x spread <= 0.15, "
              "each (by y) behind the one before")
def _ac8(s):
    a, b = two(s, "candle")
    ns = [a, "vase", b]
    xs = [s.x(n) for n in ns]
    spread = max(xs) - min(xs)
    col, order = column(s, ns)
    return spread <= LINE and col, (f"x spread {_f(spread)}, one behind the "
                                    f"other {col} ({' < '.join(order)}); "
                                    + s.xy(*ns))


# --- dressing ------------------------------------------------------------
PERFUMES = ["perfume_small", "perfume_medium", "perfume_large"]
SKINCARE = ["moisturiser", "cleanser", "serum"]


@check("AT1", "the small perfume beside the watch (gap <= 0.2)")
def _at1(s):
    g = s.gap("perfume_small", "watch")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("perfume_small", "watch")


@check("AT2", "the lipstick behind the palette (x-ranges overlap) and just "
              "behind it (gap <= 0.2)")
def _at2(s):
    g = s.gap("lipstick", "palette")
    b = behind(s, "lipstick", "palette")
    return b and g <= NEXT_TO, (f"behind {b}, gap {_f(g)}; "
                                + s.xy("lipstick", "palette"))


@check("AT3", "the hairbrush strictly the nearest object to the makeup brush "
              "(footprint gaps)")
def _at3(s):
    b = "makeup_brush"
    g = {n: s.gap(b, n) for n in s.o if n != b}
    if "hairbrush" not in g:
        raise KeyError("hairbrush")
    rest = {n: v for n, v in g.items() if n != "hairbrush"}
    near = min(rest, key=rest.get) if rest else None
    ok = near is None or g["hairbrush"] < rest[near]
    return ok, (f"hairbrush {_f(g['hairbrush'])}, nearest other {near} "
                f"{_f(rest[near]) if near else '-'}")


@check("AT4", "the watch next to the mirror (gap <= 0.2)")
def _at4(s):
    g = s.gap("watch", "mirror")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("watch", "mirror")


@check("AT5", "every pair of perfumes with a footprint gap >= 0.06")
def _at5(s):
    g = {(a, b): s.gap(a, b) for a, b in itertools.combinations(PERFUMES, 2)}
    return min(g.values()) >= FINGERS, " ".join(
        f"{a[8:]}-{b[8:]} {_f(v)}" for (a, b), v in g.items())


@check("AT6", "moisturiser, cleanser, serum each with xmin <= 0.25, in a "
              "front-to-back line (by y, each behind the one before)")
def _at6(s):
    near = {n: s.ext(n)[0] for n in SKINCARE}
    by_edge = all(v <= EDGE for v in near.values())
    col, order = column(s, SKINCARE)
    return by_edge and col, (f"xmin " + ", ".join(f"{n} {_f(v)}"
                                                  for n, v in near.items())
                             + f"; one behind the other {col} "
                               f"({' < '.join(order)})")


@check("AT7", "the mirror's footprint >= 0.16 from the back edge (D - ymax)")
def _at7(s):
    g = s.D - s.ext("mirror")[3]
    return g >= TILT, f"behind the mirror {_f(g)}; " + s.xy("mirror")


@check("AT8", "the large perfume in the middle of the table (|x - W/2| <= W/4, "
              "|y - D/2| <= D/6)")
def _at8(s):
    return middle(s, "perfume_large"), s.xy("perfume_large")
