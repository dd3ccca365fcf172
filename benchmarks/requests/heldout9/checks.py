"""One objective geometric check per request of the ninth held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.share, s.reach, s.names, s.xy``,
and ``s.o`` only for the names of the objects on the table.  The
word-predicates are defined HERE, below, so that this docstring is exactly
what is checked, whatever thresholds the runner or other sets use.  A check
needs every object its wish is about; one that is not in the layout fails
the check ("missing object ..."), never raises; the wishes about everything
else on the table (ES1, ES8, ET4) need all of the family's default objects.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"me" and "in front of me" are the speaker's (with one diner the speaker is
that diner).  A diner's own left and right (ED6) are as that diner sees them
from their own edge: for a plate in the front half the diner's left is -x,
for a plate in the back half it is +x.  Positions are object centres; extents
are the axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax); a gap
is the shortest distance between two footprints (``s.gap``, 0 when they
touch).

Scale: the 3-unit table is taken as about 1.4 m, as heldout5 to heldout8, so
1 unit is about 47 cm, 10 cm about 0.21, an inch about 0.054, a foot about
0.65.  A distance the user states is converted at that scale and given some
slack in the layout's favour: "about 25 centimeters left of center" (0.54) is
met anywhere from 0.38 to 0.75 left of W/2; "about 5 inches of open desk all
the way around" (0.27) from a gap of 0.22; "at least three feet apart" (1.96)
from 1.7 between the candles' centres.

Words -> geometry (the tolerance a reasonable person would accept):
  at the front (of the table):  y < D/3
  at the back:              y > 2D/3
  a corner (back right):    both coordinates in the outer quarter
                            (x >= 3W/4 and y >= 3D/4)
  at each end of the table (ED5):  one centre x <= W/6, the other x >= 5W/6
  touching / flush with / right against an edge:  the footprint within 0.05
                            of that edge
  halfway between front and back / about halfway along an edge:  the
                            centre's y within 0.25 (coffee, D = 2) / 0.2
                            (dressing, D = 1.5) of D/2
  A left of B / A right of B (footprints):  A's footprint lies left (right)
                            of B's, 0.05 tolerance (xmax(A) <= xmin(B) + 0.05;
                            xmin(A) >= xmax(B) - 0.05), and the two are level:
                            their y-ranges overlap
  A in front of B / A behind B (footprints):  A's footprint lies nearer to
                            (farther from) the front edge than B's, 0.05
                            tolerance, and their x-ranges overlap (straight in
                            front / behind)
  next to / right beside / right up next to / close to / close up to /
                            just behind / just below:  footprint gap <= 0.15,
                            on top of any relation named
  on / on top of / sit up on top of:  >= 90% of the object's footprint over the
                            other's (the runner's ``share``); the cutlery on a
                            15 cm napkin (ED4): >= 50% of each piece
  not on / off / never under:  <= 10% of the object's footprint over the
                            other's
  a stack / stay stacked:   every two of its magazines share >= 50% of a
                            footprint
  by its own plate / the setting kept together:  centre within 0.8 of that
                            plate's centre (the defaults' "within 0.8")
  the same end of the table, either end (ED8):  both centres on the same half
                            beyond the middle by 0.1 (x <= W/2 - 0.1 for both,
                            or x >= W/2 + 0.1 for both)
  lying crosswise / along the edge:  the footprint wider in x than deep in y
  the top of a diner's plate (ED7):  its far side, away from that diner's
                            edge: +y for a plate in the front half, -y for one
                            in the back half

The wishes:
  the glass the first thing to the right of my plate, knife and spoon further
                            out past it (ED1):  the glass right of the plate
                            (centre x > plate x + 0.15) and within 0.6 of it;
                            its gap to the plate smaller than the knife's and
                            the spoon's, and than that of any other piece whose
                            centre is right of the plate's by 0.15
  the napkin flat along the edge of the table, just in front of my plate
                            (ED2):  the napkin in front of the plate
                            (footprints) with gap <= 0.15, lying along the
                            edge (wider in x than deep), its footprint within
                            0.1 of the front edge (ymin <= 0.1)
  my whole place setting about 25 centimeters left of center (ED3):
                            W/2 - x(plate) in [0.38, 0.75], the plate at the
                            front; every other piece within 0.8 of the plate,
                            the fork still left of it and the knife still
                            right of it (centres beyond its footprint)
  knife and spoon also on the napkin with the fork, all three together (ED4):
                            fork, knife and spoon each >= 50% over the napkin
  one of us at each end of the table, facing down its length (ED5):  one
                            plate's centre x <= W/6, the other's >= 5W/6, both
                            with |y - D/2| <= D/4
  each napkin at the diner's left, outside the fork, the fork on the table
                            between napkin and plate (ED6):  for each plate,
                            its nearest fork and nearest napkin (two different
                            napkins for the two plates): the fork <= 10% over
                            every napkin; fork and napkin on the diner's left
                            of the plate (centre beyond the plate's centre by
                            0.15); gap(napkin, plate) > gap(fork, plate); the
                            napkin within 0.8 of the plate
  each spoon crosswise just past the top of its own plate (ED7):  for each
                            plate, its nearest spoon lies crosswise, beyond
                            the plate's far edge (footprints, 0.05 tolerance),
                            x-ranges overlapping, gap <= 0.15
  both glasses at the same end, either end, each still by its own plate
                            (ED8):  the same end (above); each plate's nearest
                            glass within 0.8 of it, the two plates' nearest
                            glasses different
  nothing further out to the right than the mouse (ES1):  the mouse's xmax
                            larger than every other object's xmax
  the laptop touches the left edge of the desk (ES2):  xmin(laptop) <= 0.05
  none of the laptop left of the monitor's middle, kept in front of the
                            monitor (ES3):  xmin(laptop) >= x(monitor); the
                            laptop in front of the monitor (footprints)
  the lamp right behind the mouse, close (ES4):  the lamp behind the mouse
                            (footprints) with gap <= 0.15
  the mug on the left of the keyboard, right up next to it (ES5):  the mug
                            left of the keyboard (footprints, level) with gap
                            <= 0.15
  the mug in the gap between the keyboard and the mouse, on the same line
                            (ES6):  xmin(mug) >= xmax(keyboard) - 0.05 and
                            xmax(mug) <= xmin(mouse) + 0.05; the mug's y-range
                            overlapping both the keyboard's and the mouse's
  the screen at the right-hand end, its right end flush with the edge, still
                            at the back (ES7):  xmax(monitor) >= W - 0.05;
                            the monitor at the back
  about 5 inches of open desk all the way around the laptop (ES8):  the gap
                            from the laptop to every other object >= 0.22
  the magazines two by two in a square, none covering another (EC1):  no
                            magazine > 10% over another; sorted by x, the two
                            left centres within 0.1 of each other in x, the
                            two right ones too, the two columns >= 0.4 apart;
                            the same for y (two rows); the four footprints
                            together within 1.7 x 1.7 (one square block)
  2 magazines off the pile, one each side of the tray, the other 2 stacked
                            (EC2):  two magazines each <= 10% over every other
                            magazine and over the tray, one left of the tray,
                            one right of it (footprints, level), each with gap
                            <= 0.2 to it; the other two a stack (above)
  the keys and the remote both in the back right corner (EC3):  both centres
                            in the back right corner
  keys at one end of the tray, remote at the other, both still on it (EC4):
                            keys and remote each >= 90% over the tray; one's
                            xmin within 0.1 of the tray's xmin and the other's
                            xmax within 0.1 of the tray's xmax
  candles at least three feet apart, the vase somewhere in between (EC5):
                            the candles' centres >= 1.7 apart; x(vase) between
                            their x
  the vase at the front, right beside the tray on its left (EC6):  the vase
                            left of the tray (footprints, level) with gap <=
                            0.15
  the tray at the right-hand end, touching the right edge, about halfway
                            between front and back (EC7):  xmax(tray) >= W -
                            0.05, |y(tray) - D/2| <= 0.25
  the tray straight in front of the magazine pile, close up to it (EC8):
                            the tray in front of every magazine (footprints)
                            with gap <= 0.15 to each
  the small perfume on the left side of the mirror, medium and large left on
                            the right side (ET1):  x(small) < xmin(mirror);
                            x(medium) and x(large) > xmax(mirror)
  the hairbrush right in front of the perfume bottles, just below them
                            (ET2):  the hairbrush in front of some perfume
                            (footprints) with gap <= 0.15 to it
  the watch on the left of the jewellery box, right next to it (ET3):  the
                            watch left of the box (footprints, level), gap <=
                            0.15
  the space between me and the mirror kept empty, nothing straight in front
                            of it (ET4):  no other object's footprint overlaps,
                            by more than 0.03 in x, the mirror's x-range while
                            reaching below the mirror's front edge (ymin <
                            ymin(mirror))
  the palette sitting up on top of the jewellery box (ET5):  >= 90% of the
                            palette over the box
  the makeup brush on the left side of the palette, close to it; the lipstick
                            on its right side (ET6):  the brush left of the
                            palette (footprints, level) with gap <= 0.15; the
                            lipstick right of it (footprints, level) with gap
                            <= 0.15
  the jewellery box slid back along the left edge to about halfway, still
                            right against that edge (ET7):  xmin(box) <= 0.05,
                            |y(box) - D/2| <= 0.2
  all 3 skincare bottles to the right of the mirror (ET8):  moisturiser,
                            cleanser and serum each with centre x >
                            xmax(mirror)
"""

import itertools
import math

from family_defaults import DRESSING, STUDY, checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left/right/in front/behind
NEXT_TO = 0.15        # next to / right beside / close to: gap <= NEXT_TO
ON = 0.9              # on / on top of
ON_NAPKIN = 0.5       # ED4: each piece of cutlery on the napkin
OFF = 0.1             # off / never under
PILE = 0.5            # still a stack
SIDE_DX = 0.15        # a piece right / left of a plate: centres this far apart in x
SETTING_R = 0.8       # by its own plate / the setting kept together
GLASS_R = 0.6         # ED1: the glass still at the place
AT_EDGE = 0.1         # ED2: the napkin's ymin
CM25 = (0.38, 0.75)   # ED3: "about 25 centimeters left of center"
SAME_END = 0.1        # ED8: beyond the middle by
FLUSH = 0.05          # touching / flush with / right against an edge
INCHES5 = 0.22        # ES8: "about 5 inches of open desk"
COL = 0.1             # EC1: centres of one column / row within
COL_APART = 0.4       # EC1: the two columns / rows apart
BLOCK = 1.7           # EC1: the four footprints together within
FLANK = 0.2           # EC2: each side of the tray
TRAY_END = 0.1        # EC4: at one end of the tray
FEET3 = 1.7           # EC5: "at least three feet apart"
HALF_COFFEE = 0.25    # EC7: about halfway between front and back (D = 2)
HALF_DRESSING = 0.2   # ET7: about halfway along the left edge (D = 1.5)
CLEAR_X = 0.03        # ET4: an x-overlap this small with the mirror's range is let through


check = checker(CHECKS)  # registers each check below in CHECKS


# --- word-predicates -----------------------------------------------------
def at_front(s, n):
    return s.y(n) < s.D / 3


def at_back(s, n):
    return s.y(n) > 2 * s.D / 3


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


def left_of(s, a, b):
    return s.ext(a)[1] <= s.ext(b)[0] + TOL and _y_overlap(s, a, b)


def right_of(s, a, b):
    return s.ext(a)[0] >= s.ext(b)[1] - TOL and _y_overlap(s, a, b)


def in_front_of(s, a, b):
    return s.ext(a)[3] <= s.ext(b)[2] + TOL and _x_overlap(s, a, b)


def behind(s, a, b):
    return s.ext(a)[2] >= s.ext(b)[3] - TOL and _x_overlap(s, a, b)


def crosswise(s, n):
    x0, x1, y0, y1 = s.ext(n)
    return x1 - x0 > y1 - y0


def pile(s, ms):
    return all(max(s.share(a, b), s.share(b, a)) >= PILE
               for a, b in itertools.combinations(ms, 2))


def dist(s, a, b):
    return math.hypot(s.x(a) - s.x(b), s.y(a) - s.y(b))


def nearest(s, n, cands):
    return min(cands, key=lambda c: dist(s, n, c))


def diner_left(s, item, plate):
    """item on the diner's left of plate (its centre beyond the plate's by SIDE_DX), as the
    diner at that plate's edge sees it."""
    dx = s.x(item) - s.x(plate)
    return dx <= -SIDE_DX if s.y(plate) < s.D / 2 else dx >= SIDE_DX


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
@check("ED1", "the glass right of the plate (x > plate x + 0.15), within 0.6 of it, its gap "
              "to the plate smaller than the knife's, the spoon's and any other right-hand "
              "piece's")
def _ed1(s):
    p, g, k, sp = (one(s, n) for n in ("serving_plate", "glass", "knife", "spoon"))
    others = [one(s, n) for n in SETTING if n not in ("serving_plate", "glass")]
    right = s.x(g) > s.x(p) + SIDE_DX
    d = dist(s, g, p)
    gg = s.gap(g, p)
    rivals = {n for n in others if s.x(n) > s.x(p) + SIDE_DX} | {k, sp}
    first = all(gg < s.gap(n, p) for n in rivals)
    ok = right and d <= GLASS_R and first
    return ok, (f"glass right {right}, {_f(d)} from the plate, gap {_f(gg)}; "
                + ", ".join(f"{n} gap {_f(s.gap(n, p))}" for n in sorted(rivals))
                + "; " + s.xy(p, g, k, sp))


@check("ED2", "the napkin in front of the plate (footprints, x-overlap), gap <= 0.15, wider "
              "in x than deep, ymin <= 0.1")
def _ed2(s):
    n, p = one(s, "napkin"), one(s, "serving_plate")
    f = in_front_of(s, n, p)
    g = s.gap(n, p)
    along = crosswise(s, n)
    y0 = s.ext(n)[2]
    ok = f and g <= NEXT_TO and along and y0 <= AT_EDGE
    return ok, (f"in front {f}, gap {_f(g)}, along the edge {along}, ymin {_f(y0)}; "
                + s.xy(n, p))


@check("ED3", "W/2 - x(plate) in [0.38, 0.75], the plate at the front; every piece within 0.8 "
              "of it, the fork left of its footprint, the knife right of it")
def _ed3(s):
    ns = [one(s, n) for n in SETTING]
    p, f, k = ns[0], ns[2], ns[3]
    off = s.W / 2 - s.x(p)
    fr = at_front(s, p)
    far = [n for n in ns[1:] if dist(s, n, p) > SETTING_R]
    x0, x1, _, _ = s.ext(p)
    sides = s.x(f) < x0 and s.x(k) > x1
    ok = CM25[0] <= off <= CM25[1] and fr and not far and sides
    return ok, (f"plate {_f(off)} left of the middle, at the front {fr}, away from it "
                f"{far or 'none'}, fork left and knife right {sides}; " + s.xy(p, f, k))


@check("ED4", "fork, knife and spoon each >= 50% over the napkin")
def _ed4(s):
    n = one(s, "napkin")
    sh = {c: s.share(one(s, c), n) for c in ("fork", "knife", "spoon")}
    ok = all(v >= ON_NAPKIN for v in sh.values())
    return ok, "over the napkin: " + ", ".join(f"{c} {v:.0%}" for c, v in sh.items())


# --- dining: two diners --------------------------------------------------
@check("ED5", "one plate's x <= W/6, the other's >= 5W/6, both |y - D/2| <= D/4")
def _ed5(s):
    a, b = two(s, "serving_plate")
    lo, hi = sorted((a, b), key=s.x)
    ends = s.x(lo) <= s.W / 6 and s.x(hi) >= 5 * s.W / 6
    mid = all(abs(s.y(n) - s.D / 2) <= s.D / 4 for n in (a, b))
    return ends and mid, f"one at each end {ends}, both halfway back {mid}; " + s.xy(a, b)


@check("ED6", "per plate: nearest fork <= 10% over every napkin; fork and nearest napkin on the "
              "diner's left; gap(napkin) > gap(fork); napkin within 0.8; two napkins")
def _ed6(s):
    plates = two(s, "serving_plate")
    napkins, forks = two(s, "napkin"), two(s, "fork")
    ok, out, used = True, [], set()
    for p in plates:
        f, n = nearest(s, p, forks), nearest(s, p, napkins)
        used.add(n)
        under = max(s.share(f, m) for m in napkins)
        left = diner_left(s, f, p) and diner_left(s, n, p)
        gf, gn = s.gap(f, p), s.gap(n, p)
        d = dist(s, n, p)
        ok = ok and under <= OFF and left and gn > gf and d <= SETTING_R
        out.append(f"{p}: {f} over a napkin {under:.0%}, both on the diner's left {left}, "
                   f"gaps fork {_f(gf)} napkin {_f(gn)}, napkin {_f(d)} away")
    ok = ok and len(used) == 2
    return ok, "; ".join(out)


@check("ED7", "per plate: its nearest spoon crosswise, beyond the plate's far edge (footprints, "
              "0.05 tolerance), x-overlap, gap <= 0.15")
def _ed7(s):
    plates, spoons = two(s, "serving_plate"), two(s, "spoon")
    ok, out = True, []
    for p in plates:
        sp = nearest(s, p, spoons)
        far = behind(s, sp, p) if s.y(p) < s.D / 2 else in_front_of(s, sp, p)
        cw = crosswise(s, sp)
        g = s.gap(sp, p)
        ok = ok and far and cw and g <= NEXT_TO
        out.append(f"{p}: {sp} crosswise {cw}, past its top {far}, gap {_f(g)}")
    return ok, "; ".join(out) + "; " + s.xy(*spoons)


@check("ED8", "both glasses x <= W/2 - 0.1 or both >= W/2 + 0.1; each plate's nearest glass "
              "within 0.8, two different glasses")
def _ed8(s):
    plates, glasses = two(s, "serving_plate"), two(s, "glass")
    xs = [s.x(g) for g in glasses]
    same = (all(x <= s.W / 2 - SAME_END for x in xs)
            or all(x >= s.W / 2 + SAME_END for x in xs))
    own = {p: nearest(s, p, glasses) for p in plates}
    near = all(dist(s, own[p], p) <= SETTING_R for p in plates)
    ok = same and near and len(set(own.values())) == 2
    return ok, (f"same end {same}, "
                + ", ".join(f"{p}'s {g} {_f(dist(s, g, p))} away" for p, g in own.items())
                + "; " + s.xy(*glasses))


# --- study ---------------------------------------------------------------
@check("ES1", "the mouse's xmax larger than every other object's xmax")
def _es1(s):
    need(s, STUDY)
    mx = s.ext("mouse")[1]
    beyond = {n: s.ext(n)[1] for n in sorted(s.o) if n != "mouse" and s.ext(n)[1] >= mx}
    return not beyond, (f"mouse xmax {_f(mx)}; further right: "
                        + (", ".join(f"{n} {_f(v)}" for n, v in beyond.items()) or "nothing"))


@check("ES2", "the laptop's xmin <= 0.05")
def _es2(s):
    x0 = s.ext("laptop")[0]
    return x0 <= FLUSH, f"laptop xmin {_f(x0)}; " + s.xy("laptop")


@check("ES3", "xmin(laptop) >= x(monitor), the laptop in front of the monitor (footprints, "
              "x-overlap)")
def _es3(s):
    x0 = s.ext("laptop")[0]
    mx = s.x("monitor")
    f = in_front_of(s, "laptop", "monitor")
    return x0 >= mx and f, (f"laptop xmin {_f(x0)} vs the monitor's middle {_f(mx)}, in "
                            f"front {f}; " + s.xy("laptop", "monitor"))


@check("ES4", "the lamp behind the mouse (footprints, x-overlap), gap <= 0.15")
def _es4(s):
    b = behind(s, "lamp", "mouse")
    g = s.gap("lamp", "mouse")
    return b and g <= NEXT_TO, f"behind {b}, gap {_f(g)}; " + s.xy("lamp", "mouse")


@check("ES5", "the mug left of the keyboard (footprints, level), gap <= 0.15")
def _es5(s):
    l = left_of(s, "mug", "keyboard")
    g = s.gap("mug", "keyboard")
    return l and g <= NEXT_TO, f"left and level {l}, gap {_f(g)}; " + s.xy("mug", "keyboard")


@check("ES6", "xmin(mug) >= xmax(keyboard) - 0.05, xmax(mug) <= xmin(mouse) + 0.05, the mug's "
              "y-range overlapping the keyboard's and the mouse's")
def _es6(s):
    m0, m1, _, _ = s.ext("mug")
    k1 = s.ext("keyboard")[1]
    r0 = s.ext("mouse")[0]
    between = m0 >= k1 - TOL and m1 <= r0 + TOL
    line = _y_overlap(s, "mug", "keyboard") and _y_overlap(s, "mug", "mouse")
    return between and line, (f"mug x {_f(m0)}..{_f(m1)} between keyboard end {_f(k1)} and "
                              f"mouse start {_f(r0)}: {between}, on their line {line}; "
                              + s.xy("keyboard", "mug", "mouse"))


@check("ES7", "xmax(monitor) >= W - 0.05, the monitor at the back (y > 2D/3)")
def _es7(s):
    x1 = s.ext("monitor")[1]
    b = at_back(s, "monitor")
    return x1 >= s.W - FLUSH and b, f"monitor xmax {_f(x1)}, at the back {b}; " + s.xy("monitor")


@check("ES8", "the laptop's gap to every other object >= 0.22")
def _es8(s):
    need(s, STUDY)
    g = {n: s.gap("laptop", n) for n in sorted(s.o) if n != "laptop"}
    close = {n: v for n, v in g.items() if v < INCHES5}
    return bool(g) and not close, ("closer than 0.22: "
                                   + (", ".join(f"{n} {_f(v)}" for n, v in close.items())
                                      or "nothing") + "; " + s.xy("laptop"))


# --- coffee --------------------------------------------------------------
def _two_groups(vals):
    """Sorted values split 2 + 2: each pair within COL, the pairs >= COL_APART apart."""
    v = sorted(vals)
    return v[1] - v[0] <= COL and v[3] - v[2] <= COL and v[2] - v[1] >= COL_APART


@check("EC1", "no magazine > 10% over another; centres in two columns and two rows (each "
              "within 0.1, >= 0.4 apart); all four within 1.7 x 1.7")
def _ec1(s):
    ms = four(s, "magazine")
    ov = max(max(s.share(a, b), s.share(b, a)) for a, b in itertools.combinations(ms, 2))
    cols = _two_groups([s.x(m) for m in ms])
    rows = _two_groups([s.y(m) for m in ms])
    ex = [s.ext(m) for m in ms]
    w = max(e[1] for e in ex) - min(e[0] for e in ex)
    d = max(e[3] for e in ex) - min(e[2] for e in ex)
    ok = ov <= OFF and cols and rows and w <= BLOCK and d <= BLOCK
    return ok, (f"largest overlap {ov:.0%}, two columns {cols}, two rows {rows}, block "
                f"{_f(w)} x {_f(d)}; " + s.xy(*ms))


@check("EC2", "two magazines each <= 10% over the others and the tray, one left and one right "
              "of the tray (footprints, level) with gap <= 0.2; the other two a stack")
def _ec2(s):
    ms = four(s, "magazine")
    need(s, ("tray",))

    def alone(m):
        return (all(s.share(m, n) <= OFF and s.share(n, m) <= OFF for n in ms if n != m)
                and s.share(m, "tray") <= OFF)

    for a, b in itertools.permutations(ms, 2):
        rest = [m for m in ms if m not in (a, b)]
        if (alone(a) and alone(b)
                and left_of(s, a, "tray") and s.gap(a, "tray") <= FLANK
                and right_of(s, b, "tray") and s.gap(b, "tray") <= FLANK
                and pile(s, rest)):
            return True, f"{a} left of the tray, {b} right of it, the rest stacked; " + s.xy(a, b, "tray")
    return False, "no two magazines flanking the tray with the other two stacked; " + s.xy("tray", *ms)


@check("EC3", "keys and remote both in the back right corner: x >= 3W/4 AND y >= 3D/4")
def _ec3(s):
    k, r = "keys", "remote_controller"
    ok = back_right_corner(s, k) and back_right_corner(s, r)
    return ok, s.xy(k, r)


@check("EC4", "keys and remote each >= 90% over the tray; one's xmin within 0.1 of the tray's "
              "xmin, the other's xmax within 0.1 of the tray's xmax")
def _ec4(s):
    k, r, t = "keys", "remote_controller", "tray"
    on = s.share(k, t) >= ON and s.share(r, t) >= ON
    t0, t1, _, _ = s.ext(t)

    def ends(a, b):
        return s.ext(a)[0] - t0 <= TRAY_END and t1 - s.ext(b)[1] <= TRAY_END

    apart = ends(k, r) or ends(r, k)
    return on and apart, (f"on the tray: keys {s.share(k, t):.0%}, remote {s.share(r, t):.0%}; "
                          f"at the two ends {apart}; tray x {_f(t0)}..{_f(t1)}; " + s.xy(k, r))


@check("EC5", "the candles' centres >= 1.7 apart, x(vase) between their x")
def _ec5(s):
    a, b = two(s, "candle")
    d = dist(s, a, b)
    between = min(s.x(a), s.x(b)) < s.x("vase") < max(s.x(a), s.x(b))
    return d >= FEET3 and between, (f"candles {_f(d)} apart, vase between {between}; "
                                    + s.xy(a, "vase", b))


@check("EC6", "the vase left of the tray (footprints, level), gap <= 0.15")
def _ec6(s):
    l = left_of(s, "vase", "tray")
    g = s.gap("vase", "tray")
    return l and g <= NEXT_TO, f"left and level {l}, gap {_f(g)}; " + s.xy("vase", "tray")


@check("EC7", "xmax(tray) >= W - 0.05, |y(tray) - D/2| <= 0.25")
def _ec7(s):
    x1 = s.ext("tray")[1]
    dy = abs(s.y("tray") - s.D / 2)
    return x1 >= s.W - FLUSH and dy <= HALF_COFFEE, (f"tray xmax {_f(x1)}, {_f(dy)} off "
                                                     f"halfway back; " + s.xy("tray"))


@check("EC8", "the tray in front of every magazine (footprints, x-overlap), gap <= 0.15 to each")
def _ec8(s):
    ms = four(s, "magazine")
    f = all(in_front_of(s, "tray", m) for m in ms)
    g = max(s.gap("tray", m) for m in ms)
    return f and g <= NEXT_TO, f"in front {f}, largest gap {_f(g)}; " + s.xy("tray", ms[0])


# --- dressing ------------------------------------------------------------
SKINCARE = ["moisturiser", "cleanser", "serum"]


@check("ET1", "x(small perfume) < xmin(mirror); x(medium), x(large) > xmax(mirror)")
def _et1(s):
    x0, x1, _, _ = s.ext("mirror")
    sm = s.x("perfume_small") < x0
    rest = s.x("perfume_medium") > x1 and s.x("perfume_large") > x1
    return sm and rest, (f"small left of the mirror {sm}, medium and large right of it {rest}; "
                         + s.xy("mirror", "perfume_small", "perfume_medium", "perfume_large"))


@check("ET2", "the hairbrush in front of some perfume (footprints, x-overlap), gap <= 0.15 to it")
def _et2(s):
    ps = need(s, ("perfume_small", "perfume_medium", "perfume_large"))
    h = "hairbrush"
    hit = [p for p in ps if in_front_of(s, h, p) and s.gap(h, p) <= NEXT_TO]
    return bool(hit), (f"in front of and close to: {hit or 'none'}; gaps "
                       + ", ".join(f"{p} {_f(s.gap(h, p))}" for p in ps) + "; " + s.xy(h))


@check("ET3", "the watch left of the jewellery box (footprints, level), gap <= 0.15")
def _et3(s):
    l = left_of(s, "watch", "jewellery_box")
    g = s.gap("watch", "jewellery_box")
    return l and g <= NEXT_TO, f"left and level {l}, gap {_f(g)}; " + s.xy("watch", "jewellery_box")


@check("ET4", "no other footprint overlapping the mirror's x-range by > 0.03 with ymin below "
              "the mirror's front edge")
def _et4(s):
    need(s, DRESSING)
    x0, x1, y0, _ = s.ext("mirror")
    bad = []
    for n in sorted(s.o):
        if n == "mirror":
            continue
        a0, a1, b0, _ = s.ext(n)
        if min(a1, x1) - max(a0, x0) > CLEAR_X and b0 < y0:
            bad.append(n)
    return not bad, (f"in front of the mirror (x {_f(x0)}..{_f(x1)}, y < {_f(y0)}): "
                     + (", ".join(bad) or "nothing"))


@check("ET5", ">= 90% of the palette over the jewellery box")
def _et5(s):
    sh = s.share("palette", "jewellery_box")
    return sh >= ON, f"palette over the box {sh:.0%}; " + s.xy("palette", "jewellery_box")


@check("ET6", "the brush left of the palette (footprints, level), gap <= 0.15; the lipstick "
              "right of it (footprints, level), gap <= 0.15")
def _et6(s):
    p, b, l = "palette", "makeup_brush", "lipstick"
    bl = left_of(s, b, p) and s.gap(b, p) <= NEXT_TO
    lr = right_of(s, l, p) and s.gap(l, p) <= NEXT_TO
    return bl and lr, (f"brush left and close {bl} (gap {_f(s.gap(b, p))}), lipstick right "
                       f"and close {lr} (gap {_f(s.gap(l, p))}); " + s.xy(p, b, l))


@check("ET7", "xmin(jewellery box) <= 0.05, |y - D/2| <= 0.2")
def _et7(s):
    x0 = s.ext("jewellery_box")[0]
    dy = abs(s.y("jewellery_box") - s.D / 2)
    return x0 <= FLUSH and dy <= HALF_DRESSING, (f"box xmin {_f(x0)}, {_f(dy)} off halfway; "
                                                 + s.xy("jewellery_box"))


@check("ET8", "moisturiser, cleanser and serum each with centre x > xmax(mirror)")
def _et8(s):
    x1 = s.ext("mirror")[1]
    bad = [n for n in SKINCARE if s.x(n) <= x1]
    return not bad, (f"mirror to x {_f(x1)}; not right of it: {bad or 'none'}; "
                     + s.xy(*SKINCARE))
