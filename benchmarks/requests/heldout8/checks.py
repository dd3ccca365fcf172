"""One objective geometric check per request of the eighth held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.share, s.reach, s.names, s.xy``,
and ``s.o`` only for the names of the objects on the table.  The
word-predicates are defined HERE, below, so that this docstring is exactly
what is checked, whatever thresholds the runner or other sets use.  A check
needs every object its wish is about; one that is not in the layout fails
the check ("missing object ..."), never raises.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"me", "my end", "my plate" and "where I sit" are the speaker's (with one diner
the speaker is that diner).  Positions are object centres; extents are the
axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax); a gap is the
shortest distance between two footprints (``s.gap``, 0 when they touch).

Scale: the 3-unit table is taken as about 1.4 m, as heldout5, heldout6 and
heldout7, so 1 unit is about 47 cm, 10 cm about 0.21, a foot about 0.65.  A
distance the user states is converted at that scale and given some slack in
the layout's favour: "a gap maybe 40cm wide" (0.86) is met up to 0.95;
"a runner about 50 cm wide" along the centre (half-width 0.535) must be kept
clear over |y - D/2| < 0.47; "maybe 20 cm from the middle" (0.43) anywhere
from 0.3 to 0.65; "at least a foot away" (0.65) from 0.5; "a strip about
20 cm deep along the front" (0.43) from 0.35.

Words -> geometry (the tolerance a reasonable person would accept):
  at the front (of the table):  y < D/3
  the middle of the table:  |x - W/2| <= W/4 and |y - D/2| <= D/6 (the
                            runner's and kinds' "central")
  left end:                 x < W/3 (the outer third)
  a corner (back right / back left):  both coordinates in the outer quarter
                            (x >= 3W/4 or <= W/4; y >= 3D/4)
  A right of B:             A's footprint lies right of B's, 0.05 tolerance
                            (xmin(A) >= xmax(B) - 0.05), and the two are
                            level: their y-ranges overlap
  A in front of B / A behind B:  A's footprint lies nearer to (farther from)
                            the front edge than B's, 0.05 tolerance, and
                            their x-ranges overlap (straight in front/behind)
  next to / right by / snug against:  footprint gap <= 0.15, on top of any
                            relation named
  on / on top of / sitting on:  >= 90% of the object's footprint over the
                            other's (CD3: >= 60%, as a 44 cm knife cannot lie
                            90% on a 36 cm plate; CC3: >= 80% of each
                            magazine, a 0.74 x 0.54 magazine on a 0.9 x 0.6
                            tray)
  off / clear of X:         <= 10% of the object's footprint over X's
  a pile / still in the pile:  every two of its magazines share >= 50% of a
                            footprint
  "my plate" / "the guest's plate" (CD8):  the plate nearest / not nearest
                            the speaker's seat
  a diner's "far side" of their plate (CD7):  away from that diner's edge:
                            +y for a plate in the front half, -y for one in
                            the back half
  the spoon at the very end of the row, further out than the glass (CD1):
                            spoon and glass both right of the plate (centre
                            x > plate x + 0.15), gap(spoon, plate) larger
                            than gap(glass, plate) and than gap(knife,
                            plate), and the spoon within 1.0 of the plate's
                            centre (still at the place)
  the whole setting fits in a gap maybe 40cm wide (CD2):  the x-extent of all
                            six footprints (min xmin to max xmax) <= 0.95
  the butter knife on top of the plate (CD3):  >= 60% of the knife's
                            footprint over the plate's
  every piece on one straight line running across, middles level (CD4):
                            the six centres' y within 0.06 of each other
                            (max - min, about 3 cm)
  diagonally opposite, one on each long side (CD5):  one plate at the front
                            (y < D/3), the other at the back (y > 2D/3), the
                            plates' centres' x at least 0.6 apart (about
                            28 cm, a plate and a half: not face to face)
  both settings completely off a 50 cm runner along the centre, end to end
                            (CD6):  no footprint of either setting reaches
                            into |y - D/2| < 0.47
  each glass straight above its own plate, on its far side, not at the side
                            (CD7):  for each plate, the glass nearest it has
                            its centre within 0.12 of the plate's in x,
                            beyond the plate's centre on the diner's far side
                            by >= 0.2, and within 0.6 of the plate's centre
  both knives over by my plate, no knife anywhere near her (CD8):  every
                            knife's centre within 0.6 of my plate's centre
                            and >= 0.8 (about 37 cm) from the guest's plate's
  the mouse right of the laptop, next to it (CS1):  mouse right of the laptop
                            (above, level) with gap <= 0.15
  the keyboard slid in under the monitor (CS2):  >= 50% of the keyboard's
                            footprint under the monitor's
  the mug in the far right-hand corner at the back (CS3):  back right corner
  the lamp on the right side of the monitor, next to it, at the same level
                            (CS4):  lamp right of the monitor (above, level)
                            with gap <= 0.15
  the laptop behind the monitor, hidden (CS5):  laptop behind the monitor
                            (above), and its x-range within the monitor's
                            (0.05 tolerance either side)
  keyboard and mouse moved to where I sit, maybe 20 cm right of the middle
                            (CS6):  x(keyboard) - W/2 in [0.3, 0.65], the
                            keyboard still at the front (y < D/3, in front
                            of where I sit); the mouse right of the keyboard
                            (above, level) with gap <= 0.15 (moved with it)
  the lamp at least a foot away from the laptop (CS7):  gap >= 0.5
  the mug just to the right of the mouse, level with it (CS8):  mug right of
                            the mouse (above), centres' y within 0.1, gap
                            <= 0.15
  the vase on top of a stack of magazines (CC1):  >= 90% of the vase over
                            some magazine's footprint
  the tray completely clear (CC2):  every other object (keys and remote
                            among them) <= 10% over the tray
  all the magazines stacked on the tray (CC3):  >= 80% of each magazine over
                            the tray, and still a pile (above)
  both candles just behind the vase (CC4):  each candle behind the vase
                            (above) with gap <= 0.2
  the remote in the middle of the table, not on the tray (CC5):  the remote
                            in the middle (above) and off the tray (above)
  the magazine pile fully into the back left corner, touching both edges
                            (CC6):  every magazine's footprint xmin <= 0.06
                            and ymax >= D - 0.06, and still a pile (above)
  the vase and both candles right back at the far edge, still in their line
                            (CC7):  each footprint's ymax >= D - 0.15; the
                            vase's centre between the candles' in x; the
                            three centres' y within 0.1 (one line across)
  one magazine separate, in front towards the sofa, the other three in the
                            pile (CC8):  one magazine with <= 10% of its
                            footprint over each other one's (and none of
                            theirs over it), its centre at the front; the
                            other three a pile (above)
  all three skincare bottles in a row at the foot of the mirror, in front of
                            it (CT1):  moisturiser, cleanser and serum each
                            in front of the mirror (above) with gap <= 0.25,
                            their centres' y within 0.1 (a row)
  the jewellery box bang in the centre, straight in front of the mirror
                            (CT2):  the box in front of the mirror (above),
                            centres' x within 0.15, and the box's x within
                            0.2 of W/2 (the table's centre)
  the makeup brush right by the palette, the lipstick on the outside of it
                            (CT3):  brush and lipstick centres both right of
                            the palette's footprint (x > xmax(palette)), gap
                            (brush, palette) <= 0.15 and smaller than gap
                            (lipstick, palette)
  a strip about 20 cm deep along the front with nothing in it (CT4):  every
                            object's footprint ymin >= 0.35
  the palette at the left end, snug against the jewellery box on its right
                            (CT5):  palette right of the box (above, level),
                            gap <= 0.15, the palette's centre at the left end
  the big perfume in the middle, small one side, medium the other, close
                            together in a line (CT6):  x(large) between
                            x(small) and x(medium); the three centres' y
                            within 0.1; gap(large, small) and gap(large,
                            medium) each <= 0.15
  the lipstick in front of the palette, between me and it (CT7):  lipstick in
                            front of the palette (above) with gap <= 0.15
  the hairbrush in the far back right corner (CT8):  back right corner
"""

import itertools
import math

from family_defaults import DRESSING, checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of right_of / in_front_of / behind
NEXT_TO = 0.15        # next to / right by / snug against: gap <= NEXT_TO
ON = 0.9              # on / on top of
OFF = 0.1             # off / clear of
PILE = 0.5            # still a pile
SIDE_DX = 0.15        # CD1: right of the plate
AT_PLACE = 1.0        # CD1: the spoon still at the place
GAP40 = 0.95          # CD2: "a gap maybe 40cm wide"
KNIFE_ON = 0.6        # CD3: the knife on the plate
LEVEL = 0.06          # CD4: middles all level
DIAG = 0.6            # CD5: diagonally opposite, x apart
RUNNER = 0.47         # CD6: half-width kept clear
ABOVE_DX = 0.12       # CD7: straight above, x within
ABOVE_DY = 0.2        # CD7: beyond the plate's centre by
OWN = 0.6             # CD7, CD8: within this of a plate
AWAY = 0.8            # CD8: not anywhere near her
UNDER = 0.5           # CS2: under the monitor
CM20 = (0.3, 0.65)    # CS6: "maybe 20 cm from the middle"
FOOT = 0.5            # CS7: "at least a foot"
ROW_Y = 0.1           # CS8, CC7, CT1, CT6: level / one line
TRAY_ON = 0.8         # CC3: each magazine on the tray
BEHIND = 0.2          # CC4: just behind
FLUSH = 0.06          # CC6: touching the edges
FAR_EDGE = 0.15       # CC7: right back at the far edge
MIRROR_FOOT = 0.25    # CT1: at the foot of the mirror
CENTRED = 0.15        # CT2: straight in front of the mirror
CENTRE = 0.2          # CT2: bang in the centre of the table
STRIP = 0.35          # CT4: "about 20 cm deep"


check = checker(CHECKS)  # registers each check below in CHECKS


# --- word-predicates -----------------------------------------------------
def at_front(s, n):
    return s.y(n) < s.D / 3


def at_back(s, n):
    return s.y(n) > 2 * s.D / 3


def middle(s, n):
    return (abs(s.x(n) - s.W / 2) <= s.W / 4
            and abs(s.y(n) - s.D / 2) <= s.D / 6)


def left_end(s, n):
    return s.x(n) < s.W / 3


def back_right_corner(s, n):
    return s.x(n) >= 3 * s.W / 4 and s.y(n) >= 3 * s.D / 4


def _y_overlap(s, a, b):
    _, _, ay0, ay1 = s.ext(a)
    _, _, by0, by1 = s.ext(b)
    return ay0 < by1 and by0 < ay1


def _x_overlap(s, a, b):
    ax0, ax1, _, _ = s.ext(a)
    bx0, bx1, _, _ = s.ext(b)
    return ax0 < bx1 and bx0 < ax1


def right_of(s, a, b):
    return s.ext(a)[0] >= s.ext(b)[1] - TOL and _y_overlap(s, a, b)


def in_front_of(s, a, b):
    return s.ext(a)[3] <= s.ext(b)[2] + TOL and _x_overlap(s, a, b)


def behind(s, a, b):
    return s.ext(a)[2] >= s.ext(b)[3] - TOL and _x_overlap(s, a, b)


def pile(s, ms):
    return all(max(s.share(a, b), s.share(b, a)) >= PILE
               for a, b in itertools.combinations(ms, 2))


def dist(s, a, b):
    return math.hypot(s.x(a) - s.x(b), s.y(a) - s.y(b))


def nearest(s, n, cands):
    return min(cands, key=lambda c: dist(s, n, c))


def need(s, names):
    """Raise KeyError (the check then fails as 'missing object') unless every name is there."""
    for n in names:
        if n not in s.o:
            raise KeyError(n)
    return list(names)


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


def four(s, prefix):
    ns = s.names(prefix)
    if len(ns) != 4:
        raise KeyError(f"four {prefix}s")
    return ns


def _f(v):
    return f"{v:.2f}"


SETTING = ("serving_plate", "napkin", "fork", "knife", "spoon", "glass")


# --- dining: one diner ---------------------------------------------------
@check("CD1", "spoon and glass right of the plate (x > plate x + 0.15), the spoon's gap "
              "to the plate larger than the glass's and the knife's, spoon within 1.0 of it")
def _cd1(s):
    p, sp, g, k = (one(s, n) for n in ("serving_plate", "spoon", "glass", "knife"))
    right = all(s.x(n) > s.x(p) + SIDE_DX for n in (sp, g))
    gs, gg, gk = s.gap(sp, p), s.gap(g, p), s.gap(k, p)
    d = dist(s, sp, p)
    ok = right and gs > gg and gs > gk and d <= AT_PLACE
    return ok, (f"both right {right}, gaps to the plate: spoon {_f(gs)} glass {_f(gg)} "
                f"knife {_f(gk)}, spoon {_f(d)} from it; " + s.xy(p, sp, g, k))


@check("CD2", "the x-extent of the whole setting's footprints <= 0.95")
def _cd2(s):
    ns = [one(s, n) for n in SETTING]
    x0 = min(s.ext(n)[0] for n in ns)
    x1 = max(s.ext(n)[1] for n in ns)
    return x1 - x0 <= GAP40, f"setting spans x {_f(x0)}..{_f(x1)} = {_f(x1 - x0)}"


@check("CD3", ">= 60% of the knife's footprint over the plate's")
def _cd3(s):
    k, p = one(s, "knife"), one(s, "serving_plate")
    sh = s.share(k, p)
    return sh >= KNIFE_ON, f"knife over the plate {sh:.0%}; " + s.xy(k, p)


@check("CD4", "the six centres' y within 0.06 of each other")
def _cd4(s):
    ns = [one(s, n) for n in SETTING]
    ys = [s.y(n) for n in ns]
    return max(ys) - min(ys) <= LEVEL, f"y spread {_f(max(ys) - min(ys))}; " + s.xy(*ns)


# --- dining: two diners --------------------------------------------------
@check("CD5", "one plate at the front (y < D/3), the other at the back (y > 2D/3), their "
              "x at least 0.6 apart")
def _cd5(s):
    a, b = two(s, "serving_plate")
    sides = (at_front(s, a) and at_back(s, b)) or (at_front(s, b) and at_back(s, a))
    dx = abs(s.x(a) - s.x(b))
    return sides and dx >= DIAG, f"one each long side {sides}, x apart {_f(dx)}; " + s.xy(a, b)


@check("CD6", "no footprint of either setting reaches into |y - D/2| < 0.47")
def _cd6(s):
    ns = [n for k in SETTING for n in two(s, k)]
    lo, hi = s.D / 2 - RUNNER, s.D / 2 + RUNNER
    on = [n for n in ns if s.ext(n)[2] < hi and s.ext(n)[3] > lo]
    return not on, (f"on the runner (y {_f(lo)}..{_f(hi)}): "
                    + (", ".join(f"{n} y {_f(s.ext(n)[2])}..{_f(s.ext(n)[3])}" for n in on)
                       or "none"))


@check("CD7", "each plate's nearest glass within 0.12 of it in x, beyond its centre on the "
              "diner's far side by >= 0.2, within 0.6 of it")
def _cd7(s):
    plates, glasses = two(s, "serving_plate"), two(s, "glass")
    ok, out = True, []
    for p in plates:
        g = nearest(s, p, glasses)
        dx = abs(s.x(g) - s.x(p))
        beyond = (s.y(g) - s.y(p)) if s.y(p) < s.D / 2 else (s.y(p) - s.y(g))
        d = dist(s, g, p)
        ok = ok and dx <= ABOVE_DX and beyond >= ABOVE_DY and d <= OWN
        out.append(f"{p}: {g} dx {_f(dx)} beyond {_f(beyond)} dist {_f(d)}")
    return ok, "; ".join(out)


@check("CD8", "every knife within 0.6 of my plate (nearest the seat) and >= 0.8 from the "
              "guest's plate")
def _cd8(s):
    plates = list(two(s, "serving_plate"))
    knives = list(two(s, "knife"))
    me = min(plates, key=s.reach)
    guest = [p for p in plates if p != me][0]
    ok = all(dist(s, k, me) <= OWN and dist(s, k, guest) >= AWAY for k in knives)
    return ok, (f"my plate {me}, the guest's {guest}: "
                + ", ".join(f"{k} {_f(dist(s, k, me))} from mine, {_f(dist(s, k, guest))} "
                            f"from hers" for k in knives))


# --- study ---------------------------------------------------------------
@check("CS1", "the mouse right of the laptop (footprints, level), gap <= 0.15")
def _cs1(s):
    r = right_of(s, "mouse", "laptop")
    g = s.gap("mouse", "laptop")
    return r and g <= NEXT_TO, f"right and level {r}, gap {_f(g)}; " + s.xy("mouse", "laptop")


@check("CS2", ">= 50% of the keyboard's footprint under the monitor's")
def _cs2(s):
    sh = s.share("keyboard", "monitor")
    return sh >= UNDER, f"keyboard under the monitor {sh:.0%}; " + s.xy("keyboard", "monitor")


@check("CS3", "the mug in the back right corner: x >= 3W/4 AND y >= 3D/4")
def _cs3(s):
    return back_right_corner(s, "mug"), s.xy("mug")


@check("CS4", "the lamp right of the monitor (footprints, level), gap <= 0.15")
def _cs4(s):
    r = right_of(s, "lamp", "monitor")
    g = s.gap("lamp", "monitor")
    return r and g <= NEXT_TO, f"right and level {r}, gap {_f(g)}; " + s.xy("lamp", "monitor")


@check("CS5", "the laptop behind the monitor (footprints), its x-range within the "
              "monitor's (0.05 tolerance)")
def _cs5(s):
    b = behind(s, "laptop", "monitor")
    lx0, lx1, _, _ = s.ext("laptop")
    mx0, mx1, _, _ = s.ext("monitor")
    within = lx0 >= mx0 - TOL and lx1 <= mx1 + TOL
    return b and within, (f"behind {b}, within the monitor's width {within}; "
                          + s.xy("laptop", "monitor"))


@check("CS6", "x(keyboard) - W/2 in [0.3, 0.65], the keyboard at the front (y < D/3); the mouse right of the keyboard "
              "(footprints, level), gap <= 0.15")
def _cs6(s):
    off = s.x("keyboard") - s.W / 2
    fr = at_front(s, "keyboard")
    r = right_of(s, "mouse", "keyboard")
    g = s.gap("mouse", "keyboard")
    ok = CM20[0] <= off <= CM20[1] and fr and r and g <= NEXT_TO
    return ok, (f"keyboard {_f(off)} right of the middle, at the front {fr}, mouse right "
                f"and level {r}, gap {_f(g)}; " + s.xy("keyboard", "mouse"))


@check("CS7", "the lamp's footprint >= 0.5 from the laptop's")
def _cs7(s):
    g = s.gap("lamp", "laptop")
    return g >= FOOT, f"gap {_f(g)}; " + s.xy("lamp", "laptop")


@check("CS8", "the mug right of the mouse (footprints, level), centres' y within 0.1, "
              "gap <= 0.15")
def _cs8(s):
    r = right_of(s, "mug", "mouse")
    dy = abs(s.y("mug") - s.y("mouse"))
    g = s.gap("mug", "mouse")
    ok = r and dy <= ROW_Y and g <= NEXT_TO
    return ok, f"right {r}, y apart {_f(dy)}, gap {_f(g)}; " + s.xy("mug", "mouse")


# --- coffee --------------------------------------------------------------
@check("CC1", ">= 90% of the vase over some magazine")
def _cc1(s):
    ms = s.names("magazine")
    if not ms:
        raise KeyError("magazine")
    sh = max(s.share("vase", m) for m in ms)
    return sh >= ON, f"vase over a magazine {sh:.0%}; " + s.xy("vase", *ms[:1])


@check("CC2", "every other object (keys and remote among them) <= 10% over the tray")
def _cc2(s):
    need(s, ("tray", "keys", "remote_controller"))
    on = {n: s.share(n, "tray") for n in sorted(s.o) if n != "tray"}
    bad = {n: v for n, v in on.items() if v > OFF}
    return not bad, ("on the tray: " + (", ".join(f"{n} {v:.0%}" for n, v in bad.items())
                                        or "nothing") + "; " + s.xy("keys", "remote_controller"))


@check("CC3", ">= 80% of each magazine over the tray, every two sharing >= 50%")
def _cc3(s):
    ms = four(s, "magazine")
    sh = {m: s.share(m, "tray") for m in ms}
    p = pile(s, ms)
    ok = all(v >= TRAY_ON for v in sh.values()) and p
    return ok, ("on the tray " + ", ".join(f"{m} {v:.0%}" for m, v in sh.items())
                + f", still a pile {p}")


@check("CC4", "each candle behind the vase (footprints, x-overlap), gap <= 0.2")
def _cc4(s):
    cs = two(s, "candle")
    b = {c: behind(s, c, "vase") for c in cs}
    g = {c: s.gap(c, "vase") for c in cs}
    ok = all(b.values()) and all(v <= BEHIND for v in g.values())
    return ok, (", ".join(f"{c} behind {b[c]} gap {_f(g[c])}" for c in cs) + "; "
                + s.xy("vase", *cs))


@check("CC5", "the remote in the middle of the table and <= 10% over the tray")
def _cc5(s):
    r = "remote_controller"
    mid = middle(s, r)
    sh = s.share(r, "tray")
    return mid and sh <= OFF, f"in the middle {mid}, on the tray {sh:.0%}; " + s.xy(r)


@check("CC6", "every magazine's xmin <= 0.06 and ymax >= D - 0.06, every two sharing >= 50%")
def _cc6(s):
    ms = four(s, "magazine")
    x0 = max(s.ext(m)[0] for m in ms)
    y1 = min(s.ext(m)[3] for m in ms)
    p = pile(s, ms)
    ok = x0 <= FLUSH and y1 >= s.D - FLUSH and p
    return ok, (f"largest xmin {_f(x0)}, smallest ymax {_f(y1)}, still a pile {p}; "
                + s.xy(ms[0]))


@check("CC7", "vase and candles each with ymax >= D - 0.15, the vase between the candles "
              "in x, the three centres' y within 0.1")
def _cc7(s):
    a, b = two(s, "candle")
    v = "vase"
    ns = [a, v, b]
    back = all(s.ext(n)[3] >= s.D - FAR_EDGE for n in ns)
    between = min(s.x(a), s.x(b)) < s.x(v) < max(s.x(a), s.x(b))
    ys = [s.y(n) for n in ns]
    line = max(ys) - min(ys) <= ROW_Y
    ok = back and between and line
    return ok, (f"at the far edge {back}, vase between {between}, y spread "
                f"{_f(max(ys) - min(ys))}; " + s.xy(*ns))


@check("CC8", "one magazine <= 10% over each other and they <= 10% over it, its centre at "
              "the front (y < D/3); the other three every two sharing >= 50%")
def _cc8(s):
    ms = four(s, "magazine")
    for m in ms:
        rest = [n for n in ms if n != m]
        apart = all(s.share(m, n) <= OFF and s.share(n, m) <= OFF for n in rest)
        if apart and at_front(s, m) and pile(s, rest):
            return True, f"{m} on its own at the front; the rest a pile; " + s.xy(m, rest[0])
    return False, "no magazine alone at the front with the other three a pile; " + s.xy(*ms)


# --- dressing ------------------------------------------------------------
PERFUMES = ["perfume_small", "perfume_medium", "perfume_large"]
SKINCARE = ["moisturiser", "cleanser", "serum"]


@check("CT1", "moisturiser, cleanser, serum each in front of the mirror (footprints, "
              "x-overlap) with gap <= 0.25, centres' y within 0.1")
def _ct1(s):
    m = "mirror"
    bad = [n for n in SKINCARE if not (in_front_of(s, n, m) and s.gap(n, m) <= MIRROR_FOOT)]
    ys = [s.y(n) for n in SKINCARE]
    row = max(ys) - min(ys) <= ROW_Y
    return not bad and row, (f"not at the mirror's foot: {bad or 'none'}, y spread "
                             f"{_f(max(ys) - min(ys))}; " + s.xy(m, *SKINCARE))


@check("CT2", "the jewellery box in front of the mirror (footprints), centres' x within 0.15, "
              "its x within 0.2 of W/2")
def _ct2(s):
    j, m = "jewellery_box", "mirror"
    f = in_front_of(s, j, m)
    dx = abs(s.x(j) - s.x(m))
    dc = abs(s.x(j) - s.W / 2)
    ok = f and dx <= CENTRED and dc <= CENTRE
    return ok, (f"in front {f}, x off the mirror's {_f(dx)}, off the table's middle "
                f"{_f(dc)}; " + s.xy(j, m))


@check("CT3", "brush and lipstick centres right of the palette's footprint, gap(brush) "
              "<= 0.15 and < gap(lipstick)")
def _ct3(s):
    p, b, l = "palette", "makeup_brush", "lipstick"
    x1 = s.ext(p)[1]
    right = s.x(b) > x1 and s.x(l) > x1
    gb, gl = s.gap(b, p), s.gap(l, p)
    ok = right and gb <= NEXT_TO and gb < gl
    return ok, (f"both right {right}, gap brush {_f(gb)} lipstick {_f(gl)}; "
                + s.xy(p, b, l))


@check("CT4", "every object's footprint ymin >= 0.35")
def _ct4(s):
    need(s, DRESSING)
    bad = {n: s.ext(n)[2] for n in sorted(s.o) if s.ext(n)[2] < STRIP}
    return not bad, ("in the front strip: "
                     + (", ".join(f"{n} ymin {_f(v)}" for n, v in bad.items()) or "nothing"))


@check("CT5", "the palette right of the jewellery box (footprints, level), gap <= 0.15, "
              "its centre at the left end (x < W/3)")
def _ct5(s):
    p, j = "palette", "jewellery_box"
    r = right_of(s, p, j)
    g = s.gap(p, j)
    le = left_end(s, p)
    ok = r and g <= NEXT_TO and le
    return ok, f"right and level {r}, gap {_f(g)}, left end {le}; " + s.xy(p, j)


@check("CT6", "x(large) between x(small) and x(medium), centres' y within 0.1, the large "
              "one's gaps to each <= 0.15")
def _ct6(s):
    sm, md, lg = PERFUMES
    between = min(s.x(sm), s.x(md)) < s.x(lg) < max(s.x(sm), s.x(md))
    ys = [s.y(n) for n in PERFUMES]
    line = max(ys) - min(ys) <= ROW_Y
    gs, gm = s.gap(lg, sm), s.gap(lg, md)
    ok = between and line and gs <= NEXT_TO and gm <= NEXT_TO
    return ok, (f"large in the middle {between}, y spread {_f(max(ys) - min(ys))}, gaps "
                f"{_f(gs)} / {_f(gm)}; " + s.xy(*PERFUMES))


@check("CT7", "the lipstick in front of the palette (footprints, x-overlap), gap <= 0.15")
def _ct7(s):
    f = in_front_of(s, "lipstick", "palette")
    g = s.gap("lipstick", "palette")
    return f and g <= NEXT_TO, f"in front {f}, gap {_f(g)}; " + s.xy("lipstick", "palette")


@check("CT8", "the hairbrush in the back right corner: x >= 3W/4 AND y >= 3D/4")
def _ct8(s):
    return back_right_corner(s, "hairbrush"), s.xy("hairbrush")
