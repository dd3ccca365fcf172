"""One objective geometric check per request of the eleventh held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.share, s.names, s.xy``, and
``s.o`` only for the names of the objects on the table; the speaker's seat is
(W/2, 0), where the runner's ``reach`` puts it.  The word-predicates are
defined HERE, below, so that this docstring is exactly what is checked,
whatever thresholds the runner or other sets use.  A check needs every object
its wish is about; one that is not in the layout fails the check ("missing
object ..."), never raises; the wishes about everything on the table (GD1,
GD3, GD6, GS3, GS4, GC6) need all of the family's default objects.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"me", "where I sit", "straight ahead of me" are the speaker's (with one diner
the speaker is that diner).  With two diners, "my" plate is the plate nearest
the speaker's seat, the guest's ("her") plate the other one; "my glass" is the
glass nearer my plate, "her glass" the other.  A diner's own left and right
are as that diner sees them from their own edge (for a plate in the front half
left is -x, for a plate in the back half left is +x).  Positions are object
centres; extents are the axis-aligned footprint ``s.ext(n)`` = (xmin, xmax,
ymin, ymax); a gap is the shortest distance between two footprints (``s.gap``,
0 when they touch or overlap).  No check needs an object to keep its name's
number: the guest's glass is whichever glass the wish's geometry picks out.

Scale: the 3-unit table is taken as about 1.4 m, as heldout5 to heldout10, so
1 unit is about 47 cm, 10 cm about 0.21, an inch about 0.054, a foot about
0.65.  A distance the user states is converted at that scale and given some
slack in the layout's favour: "about 30cm to the right" (0.64) is met by a
shift of 0.45 to 0.85; "a foot or more clear of that very center" (0.65) by
every footprint 0.58 or more from the centre point; "a strip ~20cm wide"
(0.43) by a clear strip 0.4 wide; "minimum 10 cm inside from all the edges"
(0.21) by every footprint 0.17 or more from each edge; "at least 70 cm from
where I sit" (1.5) by each candle's footprint 1.42 or more from the seat;
"about 16 inches wide n a foot deep" (0.87 x 0.65) by an empty 0.8 x 0.6
patch; "40 cm or more from that end" (0.86) by each perfume's footprint 0.8
or more from the right edge; "at least 8 inches away" (0.43) by a gap of 0.38
or more; "at least 10 cm gap between each" (0.21) by every gap 0.18 or more.

Words -> geometry (the tolerance a reasonable person would accept):
  nothing (at all) to the left of my plate (GD1):  no other footprint reaching
                            further left than the plate's left rim (xmin >=
                            xmin(plate) - 0.02)
  right down to the edge, touching it / right up to her edge of the table,
                            touching it / right against that edge / up against
                            the edge / fronts right on the front edge:  the
                            footprint within 0.03 (touching) or 0.05 (against,
                            up against) of that edge; "her edge" is the long
                            edge she sits at, the back one (y = D)
  reach out the same distance on either side of the plate (GD3):  how far the
                            setting's other footprints reach left of the
                            plate's centre (x(plate) - their smallest xmin)
                            and right of it (their largest xmax - x(plate))
                            differ by 0.06 or less
  A past / beyond B on the right, just beyond it (GD4):  A's centre right of B's
                            footprint (x(A) > xmax(B)), footprint gap <= 0.15
  on the left / by itself on the left (of the plate) (GD4):  the centre left of
                            the plate's footprint (x < xmin(plate))
  on her left side, close to her plate / my glass no change (GD5):  on that
                            diner's own left (right) of their plate, the
                            centres' x at least 0.15 apart, and within 0.8 of
                            the plate's centre (the defaults' "beside my
                            plate")
  a foot or more clear of that very center (GD6):  every footprint at least
                            0.58 from the table's centre point (W/2, D/2)
  slide my whole setting about 30cm to the right, hers stays where it is
                            (GD8):  x(my plate) - W/2 in [0.45, 0.85]; her
                            plate's |x - W/2| <= 0.1 and y >= 2D/3; of each
                            kind (napkin, fork, knife, spoon, glass) one within
                            0.8 of my plate and the other within 0.8 of hers
  just to the left of X, right beside its left end (GS1) / right next to X on
                            its left, about level with it (GS2):  the centre
                            left of X's footprint (x < xmin(X)), footprint gap
                            <= 0.15, the centre's y within X's y-range
  a strip ~20cm wide straight up the middle from keyboard to monitor with
                            nothing in it (GS3):  the keyboard in the front
                            half, the monitor in the back half, and no other
                            footprint overlapping [W/2 - 0.2, W/2 + 0.2] x
                            [ymax(keyboard), ymin(monitor)] by more than 0.01
                            in both x and y
  every item minimum 10 cm inside from all the edges (GS4):  every footprint
                            inside [0.17, W - 0.17] x [0.17, D - 0.17]
  the back left corner (GS5):  x <= W/4 and y >= 3D/4
  the front right / front left corner (GT4):  x >= 3W/4 / x <= W/4, and
                            y <= D/4 (the defaults' corner)
  lengthwise along the left edge, long side running from front to back (GS6):
                            the footprint deeper in y than wide in x, and
                            xmin <= 0.05
  none of it past the middle of the desk (GS7):  xmax(monitor) <= W/2 + 0.03
  exactly halfway between the keyboard and the monitor, the same gap in front
                            of it as behind it (GS8):  the laptop's x-range
                            overlapping both; the front gap ymin(laptop) -
                            ymax(keyboard) and the back gap ymin(monitor) -
                            ymax(laptop) both >= 0 and within 0.05 of each
                            other
  on top of the pile (GC1):  >= 90% of the keys' footprint over a magazine's,
                            the magazines still a pile
  a pile / one stack / stacked up:  every two of its magazines share >= 50% of
                            a footprint
  on / lie across / keep it on the tray:  >= 90% of the object's footprint
                            over the tray's; a magazine (0.54 x 0.74, deeper
                            than the 0.6-deep tray) laid on the tray (GC7):
                            >= 75% of it over the tray
  off the tray / not on:    <= 10% of the object's footprint over the tray's
  at least 70 cm from where I sit (GC2):  each candle's footprint at least 1.42
                            from the seat (W/2, 0)
  the right end of the table, right against that edge (GC3) / up against the
                            edge at the right end (GC8):  xmax >= W - 0.05
  in the table's middle (GC4):  |x - W/2| <= W/4 and |y - D/2| <= D/6 (the
                            kinds' and defaults' central), for every magazine
  lie across the tray, pointing to the right side, not pointing forward (GC5):
                            the footprint wider in x than deep in y (which way
                            round it points is not told by a footprint)
  a spot at the front edge straight ahead of where I'm sitting, about 16 inches
                            wide and a foot deep, totally empty (GC6):  no
                            footprint overlapping [W/2 - 0.4, W/2 + 0.4] x
                            [0, 0.6] by more than 0.01 in both x and y
  their corner (GC7):       the back left, where the pile is: x < W/3 and
                            y > D/2
  kept 40 cm or more from that end (GT1):  each perfume's xmax <= W - 0.8
  all go over at the right end (GT2):  x > 2W/3 for each
  standing up on the mirror's base (GT3):  >= 90% of the small perfume's
                            footprint over the mirror's
  right up beside the palette, any side (GT5):  footprint gap <= 0.15
  at least 8 inches away from the lipstick (GT6):  footprint gap >= 0.38
  at least 10 cm gap between each of the three skincare bottles (GT7):  the
                            footprint gap of every two of them >= 0.18
  fronts right on the table's front edge, level with each other (GT8):  each
                            ymin <= 0.03 (so their fronts are level within
                            0.03)

The wishes:
  GD1  every object but the plate with xmin >= xmin(plate) - 0.02
  GD2  ymin(plate) <= 0.03
  GD3  |(x(plate) - min xmin) - (max xmax - x(plate))| <= 0.06 over the others
  GD4  x(napkin) > xmax(glass), gap(napkin, glass) <= 0.15; x(fork) <
       xmin(plate); the fork <= 10% over the napkin
  GD5  one glass on her own left of her plate (|dx| >= 0.15, within 0.8), the
       other on my own right of my plate (|dx| >= 0.15, within 0.8)
  GD6  every footprint at least 0.58 from (W/2, D/2)
  GD7  her plate in the back half, ymax(her plate) >= D - 0.03
  GD8  as "slide my whole setting ..." above
  GS1  x(lamp) < xmin(keyboard), gap <= 0.15, y(lamp) within the keyboard's
       y-range
  GS2  x(mug) < xmin(laptop), gap <= 0.15, y(mug) within the laptop's y-range
  GS3  as "a strip ~20cm wide ..." above
  GS4  as "every item minimum 10 cm ..." above
  GS5  x(mouse) <= W/4 and y(mouse) >= 3D/4
  GS6  the keyboard deeper than wide, xmin(keyboard) <= 0.05
  GS7  xmax(monitor) <= W/2 + 0.03
  GS8  as "exactly halfway ..." above
  GC1  keys >= 90% over a magazine, <= 10% over the tray; the magazines a pile
  GC2  both candles' footprints >= 1.42 from (W/2, 0)
  GC3  xmax(vase) >= W - 0.05
  GC4  the four magazines a pile, each in the table's middle
  GC5  the remote wider than deep and >= 90% over the tray
  GC6  as "a spot at the front edge ..." above
  GC7  two magazines each >= 75% over the tray; the other two a pile, each
       <= 10% over the tray, x < W/3 and y > D/2
  GC8  xmax(remote) >= W - 0.05, the remote <= 10% over the tray
  GT1  each perfume's xmax <= W - 0.8
  GT2  x(palette), x(lipstick), x(makeup brush) > 2W/3
  GT3  >= 90% of the small perfume over the mirror
  GT4  the jewellery box x >= 3W/4, y <= D/4; the hairbrush x <= W/4, y <= D/4
  GT5  gap(serum, palette) <= 0.15
  GT6  gap(makeup brush, lipstick) >= 0.38
  GT7  gap >= 0.18 between every two of moisturiser, cleanser, serum
  GT8  ymin <= 0.03 for the jewellery box, the palette and the hairbrush
"""

import itertools
import math

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, STUDY, checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
LEFT_RIM = 0.02       # GD1: how far past the plate's left rim a footprint may reach
TOUCH = 0.03          # touching an edge / fronts on the front edge
AGAINST = 0.05        # right against / up against an edge, lengthwise along an edge
EVEN_REACH = 0.06     # GD3: the two reaches differ by at most this
CLOSE = 0.15          # just beyond / right beside / right next to: gap <= CLOSE
SIDE_DX = 0.15        # GD5: on a diner's side of the plate
SETTING_R = 0.8       # GD5, GD8: by a diner's plate
FOOT_CLEAR = 0.58     # GD6: "a foot or more clear of that very center"
SHIFT30 = (0.45, 0.85)  # GD8: "about 30cm to the right"
STAYS = 0.1           # GD8: her plate still at the middle
STRIP_HALF = 0.2      # GS3: half of the "~20cm wide" strip
INTRUDE = 0.01        # GS3, GC6: an overlap this thin with a region is let through
MARGIN = 0.17         # GS4: "minimum 10 cm inside from all the edges"
SAME_GAP = 0.05       # GS8: front and back gaps within
ON = 0.9              # on / on top of / on the tray
ON_MAG = 0.75         # GC7: a magazine laid on the tray
OFF = 0.1             # off / not on
PILE = 0.5            # a pile / one stack
CM70 = 1.42           # GC2: "at least 70 cm from where I sit"
SPOT = (0.4, 0.6)     # GC6: half-width and depth of the empty spot
CM40 = 0.8            # GT1: "40 cm or more from that end"
IN8 = 0.38            # GT6: "at least 8 inches away"
CM10 = 0.18           # GT7: "at least 10 cm gap between each"

check = checker(CHECKS)  # registers each check below in CHECKS

PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")
SKINCARE = ("moisturiser", "cleanser", "serum")
KINDS = ("napkin", "fork", "knife", "spoon", "glass")


# --- word-predicates -----------------------------------------------------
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


def seat(s):
    return s.W / 2, 0.0


def dist(s, a, b):
    return math.hypot(s.x(a) - s.x(b), s.y(a) - s.y(b))


def mine_and_hers(s):
    """(my plate, her plate): the plate nearest the speaker's seat, and the other."""
    a, b = two(s, "serving_plate")
    sx, sy = seat(s)
    me = min((a, b), key=lambda p: math.hypot(s.x(p) - sx, s.y(p) - sy))
    return me, (b if me == a else a)


def diner_side_ok(s, item, plate, side):
    """item on the diner's own `side` ('left'/'right') of plate, |dx| >= SIDE_DX, within
    SETTING_R of it, as the diner at that plate's edge sees it."""
    dx = s.x(item) - s.x(plate)
    if s.y(plate) >= s.D / 2:  # a diner at the back edge faces -y: their left is +x
        dx = -dx
    on_side = dx <= -SIDE_DX if side == "left" else dx >= SIDE_DX
    return on_side and dist(s, item, plate) <= SETTING_R


def left_of_level(s, a, b):
    """a's centre left of b's footprint, footprint gap <= CLOSE, a's centre y within b's
    y-range."""
    x0, _, y0, y1 = s.ext(b)
    return s.x(a) < x0 and s.gap(a, b) <= CLOSE and y0 <= s.y(a) <= y1


def deeper(s, n):
    x0, x1, y0, y1 = s.ext(n)
    return y1 - y0 > x1 - x0


def wider(s, n):
    x0, x1, y0, y1 = s.ext(n)
    return x1 - x0 > y1 - y0


def pile(s, ms):
    return all(max(s.share(a, b), s.share(b, a)) >= PILE
               for a, b in itertools.combinations(ms, 2))


def central(s, n):
    return abs(s.x(n) - s.W / 2) <= s.W / 4 and abs(s.y(n) - s.D / 2) <= s.D / 6


def point_gap(s, n, px, py):
    """Distance from the point (px, py) to n's footprint (0 when inside it)."""
    x0, x1, y0, y1 = s.ext(n)
    return math.hypot(max(x0 - px, 0.0, px - x1), max(y0 - py, 0.0, py - y1))


def intruders(s, x0, x1, y0, y1, skip=()):
    """Objects whose footprint overlaps [x0, x1] x [y0, y1] by more than INTRUDE in both x
    and y."""
    bad = []
    for n in sorted(s.o):
        if n in skip:
            continue
        a0, a1, b0, b1 = s.ext(n)
        if min(a1, x1) - max(a0, x0) > INTRUDE and min(b1, y1) - max(b0, y0) > INTRUDE:
            bad.append(n)
    return bad


def _f(v):
    return f"{v:.2f}"


# --- dining: one diner ---------------------------------------------------
@check("GD1", "every object but the plate with xmin >= xmin(plate) - 0.02")
def _gd1(s):
    need(s, DINING_ONE)
    p = one(s, "serving_plate")
    lim = s.ext(p)[0] - LEFT_RIM
    bad = {n: s.ext(n)[0] for n in sorted(s.o) if n != p and s.ext(n)[0] < lim}
    return not bad, (f"plate's left rim {_f(s.ext(p)[0])}; reaching further left: "
                     + (", ".join(f"{n} to x {_f(v)}" for n, v in bad.items()) or "nothing"))


@check("GD2", "ymin(plate) <= 0.03")
def _gd2(s):
    p = one(s, "serving_plate")
    y0 = s.ext(p)[2]
    return y0 <= TOUCH, f"plate ymin {_f(y0)}; " + s.xy(p)


@check("GD3", "the other footprints reach as far left of the plate's centre as right of "
              "it, within 0.06")
def _gd3(s):
    need(s, DINING_ONE)
    p = one(s, "serving_plate")
    others = [n for n in sorted(s.o) if n != p]
    left = s.x(p) - min(s.ext(n)[0] for n in others)
    right = max(s.ext(n)[1] for n in others) - s.x(p)
    return abs(left - right) <= EVEN_REACH, (f"reach left {_f(left)}, right {_f(right)}; "
                                             + s.xy(p))


@check("GD4", "x(napkin) > xmax(glass), gap <= 0.15; the fork's centre left of the plate's "
              "footprint, <= 10% over the napkin")
def _gd4(s):
    n, g, f, p = one(s, "napkin"), one(s, "glass"), one(s, "fork"), one(s, "serving_plate")
    past = s.x(n) > s.ext(g)[1]
    gg = s.gap(n, g)
    left = s.x(f) < s.ext(p)[0]
    sh = s.share(f, n)
    ok = past and gg <= CLOSE and left and sh <= OFF
    return ok, (f"napkin past the glass {past}, gap {_f(gg)}; fork left of the plate {left}, "
                f"over the napkin {sh:.0%}; " + s.xy(p, n, f, g))


# --- dining: two diners --------------------------------------------------
@check("GD5", "one glass on her own left of her plate, the other on my own right of mine "
              "(|dx| >= 0.15, within 0.8)")
def _gd5(s):
    me, her = mine_and_hers(s)
    a, b = two(s, "glass")
    for hg, mg in ((a, b), (b, a)):
        if diner_side_ok(s, hg, her, "left") and diner_side_ok(s, mg, me, "right"):
            return True, f"{hg} on her left of {her}, {mg} on my right of {me}; " + s.xy(hg, mg)
    return False, f"my plate {me}, hers {her}; " + s.xy(me, her, a, b)


@check("GD6", "every footprint at least 0.58 from (W/2, D/2)")
def _gd6(s):
    need(s, DINING_TWO)
    near = {n: point_gap(s, n, s.W / 2, s.D / 2) for n in sorted(s.o)}
    bad = {n: v for n, v in near.items() if v < FOOT_CLEAR}
    return not bad, ("nearer than 0.58 to the centre: "
                     + (", ".join(f"{n} {_f(v)}" for n, v in bad.items()) or "nothing"))


@check("GD7", "her plate in the back half with ymax >= D - 0.03")
def _gd7(s):
    _, her = mine_and_hers(s)
    y1 = s.ext(her)[3]
    ok = s.y(her) > s.D / 2 and y1 >= s.D - TOUCH
    return ok, f"her plate {her} ymax {_f(y1)}; " + s.xy(her)


@check("GD8", "x(my plate) - W/2 in [0.45, 0.85]; her plate |x - W/2| <= 0.1, y >= 2D/3; "
              "of each kind one within 0.8 of my plate, the other within 0.8 of hers")
def _gd8(s):
    me, her = mine_and_hers(s)
    off = s.x(me) - s.W / 2
    shifted = SHIFT30[0] <= off <= SHIFT30[1]
    stays = abs(s.x(her) - s.W / 2) <= STAYS and s.y(her) >= 2 * s.D / 3
    kept = {}
    for kind in KINDS:
        a, b = two(s, kind)
        kept[kind] = any(dist(s, x, me) <= SETTING_R and dist(s, y, her) <= SETTING_R
                         for x, y in ((a, b), (b, a)))
    ok = shifted and stays and all(kept.values())
    return ok, (f"my plate {_f(off)} right of the middle, hers stays {stays}; with their "
                "plates: " + ", ".join(f"{k} {v}" for k, v in kept.items()) + "; "
                + s.xy(me, her))


# --- study ---------------------------------------------------------------
@check("GS1", "x(lamp) < xmin(keyboard), gap <= 0.15, y(lamp) within the keyboard's y-range")
def _gs1(s):
    ok = left_of_level(s, "lamp", "keyboard")
    return ok, (f"gap {_f(s.gap('lamp', 'keyboard'))}, keyboard x from "
                f"{_f(s.ext('keyboard')[0])}; " + s.xy("lamp", "keyboard"))


@check("GS2", "x(mug) < xmin(laptop), gap <= 0.15, y(mug) within the laptop's y-range")
def _gs2(s):
    ok = left_of_level(s, "mug", "laptop")
    return ok, (f"gap {_f(s.gap('mug', 'laptop'))}, laptop x from {_f(s.ext('laptop')[0])}; "
                + s.xy("mug", "laptop"))


@check("GS3", "keyboard in the front half, monitor in the back half; nothing else over "
              "[W/2 - 0.2, W/2 + 0.2] x [ymax(keyboard), ymin(monitor)]")
def _gs3(s):
    need(s, STUDY)
    y0, y1 = s.ext("keyboard")[3], s.ext("monitor")[2]
    placed = s.y("keyboard") < s.D / 2 < s.y("monitor") and y1 > y0
    bad = intruders(s, s.W / 2 - STRIP_HALF, s.W / 2 + STRIP_HALF, y0, y1,
                    skip=("keyboard", "monitor")) if placed else []
    return placed and not bad, (f"strip y {_f(y0)}..{_f(y1)}, keyboard front / monitor back "
                                f"{placed}; in the strip: " + (", ".join(bad) or "nothing"))


@check("GS4", "every footprint inside [0.17, W - 0.17] x [0.17, D - 0.17]")
def _gs4(s):
    need(s, STUDY)
    bad = []
    for n in sorted(s.o):
        x0, x1, y0, y1 = s.ext(n)
        worst = min(x0, s.W - x1, y0, s.D - y1)
        if worst < MARGIN:
            bad.append(f"{n} {_f(worst)} from an edge")
    return not bad, "nearer than 0.17 to an edge: " + (", ".join(bad) or "nothing")


@check("GS5", "x(mouse) <= W/4 and y(mouse) >= 3D/4")
def _gs5(s):
    ok = s.x("mouse") <= s.W / 4 and s.y("mouse") >= 3 * s.D / 4
    return ok, s.xy("mouse")


@check("GS6", "the keyboard deeper than wide, xmin(keyboard) <= 0.05")
def _gs6(s):
    x0, x1, y0, y1 = s.ext("keyboard")
    ok = deeper(s, "keyboard") and x0 <= AGAINST
    return ok, (f"keyboard {_f(x1 - x0)} wide, {_f(y1 - y0)} deep, xmin {_f(x0)}; "
                + s.xy("keyboard"))


@check("GS7", "xmax(monitor) <= W/2 + 0.03")
def _gs7(s):
    x1 = s.ext("monitor")[1]
    return x1 <= s.W / 2 + TOUCH, f"monitor xmax {_f(x1)}; " + s.xy("monitor")


@check("GS8", "the laptop's x-range overlapping keyboard's and monitor's; front and back gaps "
              ">= 0 and within 0.05 of each other")
def _gs8(s):
    lx0, lx1, ly0, ly1 = s.ext("laptop")
    col = all(lx0 < s.ext(n)[1] and s.ext(n)[0] < lx1 for n in ("keyboard", "monitor"))
    front = ly0 - s.ext("keyboard")[3]
    back = s.ext("monitor")[2] - ly1
    ok = col and front >= 0 and back >= 0 and abs(front - back) <= SAME_GAP
    return ok, (f"in the column {col}, gap in front {_f(front)}, behind {_f(back)}; "
                + s.xy("keyboard", "laptop", "monitor"))


# --- coffee --------------------------------------------------------------
@check("GC1", "keys >= 90% over a magazine and <= 10% over the tray; the magazines a pile")
def _gc1(s):
    ms = four(s, "magazine")
    top = max(s.share("keys", m) for m in ms)
    tray = s.share("keys", "tray")
    p = pile(s, ms)
    ok = top >= ON and tray <= OFF and p
    return ok, (f"keys over a magazine {top:.0%}, over the tray {tray:.0%}, stacked {p}; "
                + s.xy("keys", ms[0]))


@check("GC2", "both candles' footprints at least 1.42 from the seat (W/2, 0)")
def _gc2(s):
    cs = two(s, "candle")
    sx, sy = seat(s)
    d = {c: point_gap(s, c, sx, sy) for c in cs}
    return all(v >= CM70 for v in d.values()), ("from the seat: "
                                                + ", ".join(f"{c} {_f(v)}" for c, v in d.items()))


@check("GC3", "xmax(vase) >= W - 0.05")
def _gc3(s):
    x1 = s.ext("vase")[1]
    return x1 >= s.W - AGAINST, f"vase xmax {_f(x1)}; " + s.xy("vase")


@check("GC4", "the four magazines a pile, each with |x - W/2| <= W/4 and |y - D/2| <= D/6")
def _gc4(s):
    ms = four(s, "magazine")
    p = pile(s, ms)
    c = all(central(s, m) for m in ms)
    return p and c, f"stacked {p}, in the middle {c}; " + s.xy(*ms)


@check("GC5", "the remote wider than deep and >= 90% over the tray")
def _gc5(s):
    r = "remote_controller"
    x0, x1, y0, y1 = s.ext(r)
    sh = s.share(r, "tray")
    ok = wider(s, r) and sh >= ON
    return ok, f"remote {_f(x1 - x0)} wide, {_f(y1 - y0)} deep, on the tray {sh:.0%}; " + s.xy(r)


@check("GC6", "no footprint over [W/2 - 0.4, W/2 + 0.4] x [0, 0.6]")
def _gc6(s):
    need(s, COFFEE)
    bad = intruders(s, s.W / 2 - SPOT[0], s.W / 2 + SPOT[0], 0.0, SPOT[1])
    return not bad, "in the spot: " + (", ".join(bad) or "nothing")


@check("GC7", "two magazines each >= 75% over the tray; the other two a pile, each <= 10% over "
              "the tray, x < W/3 and y > D/2")
def _gc7(s):
    ms = four(s, "magazine")
    on = {m: s.share(m, "tray") for m in ms}
    for pair in itertools.combinations(ms, 2):
        rest = [m for m in ms if m not in pair]
        if (all(on[m] >= ON_MAG for m in pair) and pile(s, rest)
                and all(on[m] <= OFF and s.x(m) < s.W / 3 and s.y(m) > s.D / 2 for m in rest)):
            return True, f"{', '.join(pair)} on the tray; {', '.join(rest)} stacked back left"
    return False, ("over the tray: " + ", ".join(f"{m} {v:.0%}" for m, v in on.items())
                   + "; " + s.xy(*ms))


@check("GC8", "xmax(remote) >= W - 0.05, the remote <= 10% over the tray")
def _gc8(s):
    r = "remote_controller"
    x1 = s.ext(r)[1]
    sh = s.share(r, "tray")
    ok = x1 >= s.W - AGAINST and sh <= OFF
    return ok, f"remote xmax {_f(x1)}, on the tray {sh:.0%}; " + s.xy(r)


# --- dressing ------------------------------------------------------------
@check("GT1", "each perfume's xmax <= W - 0.8")
def _gt1(s):
    x1 = {n: s.ext(n)[1] for n in need(s, PERFUMES)}
    lim = s.W - CM40
    ok = all(v <= lim for v in x1.values())
    return ok, ("xmax " + ", ".join(f"{n} {_f(v)}" for n, v in x1.items())
                + f" vs {_f(lim)}")


@check("GT2", "x(palette), x(lipstick), x(makeup brush) > 2W/3")
def _gt2(s):
    ns = need(s, ("palette", "lipstick", "makeup_brush"))
    return all(s.x(n) > 2 * s.W / 3 for n in ns), s.xy(*ns)


@check("GT3", ">= 90% of the small perfume over the mirror")
def _gt3(s):
    sh = s.share("perfume_small", "mirror")
    return sh >= ON, f"small perfume over the mirror {sh:.0%}; " + s.xy("perfume_small", "mirror")


@check("GT4", "jewellery box x >= 3W/4, y <= D/4; hairbrush x <= W/4, y <= D/4")
def _gt4(s):
    b, h = "jewellery_box", "hairbrush"
    box = s.x(b) >= 3 * s.W / 4 and s.y(b) <= s.D / 4
    brush = s.x(h) <= s.W / 4 and s.y(h) <= s.D / 4
    return box and brush, f"box front right {box}, hairbrush front left {brush}; " + s.xy(b, h)


@check("GT5", "gap(serum, palette) <= 0.15")
def _gt5(s):
    g = s.gap("serum", "palette")
    return g <= CLOSE, f"gap {_f(g)}; " + s.xy("serum", "palette")


@check("GT6", "gap(makeup brush, lipstick) >= 0.38")
def _gt6(s):
    g = s.gap("makeup_brush", "lipstick")
    return g >= IN8, f"gap {_f(g)}; " + s.xy("makeup_brush", "lipstick")


@check("GT7", "gap >= 0.18 between every two of moisturiser, cleanser, serum")
def _gt7(s):
    ns = need(s, SKINCARE)
    g = {(a, b): s.gap(a, b) for a, b in itertools.combinations(ns, 2)}
    return all(v >= CM10 for v in g.values()), ("gaps " + ", ".join(
        f"{a}-{b} {_f(v)}" for (a, b), v in g.items()))


@check("GT8", "ymin <= 0.03 for the jewellery box, the palette and the hairbrush")
def _gt8(s):
    ns = need(s, ("jewellery_box", "palette", "hairbrush"))
    y0 = {n: s.ext(n)[2] for n in ns}
    ok = all(v <= TOUCH for v in y0.values())
    return ok, "ymin " + ", ".join(f"{n} {_f(v)}" for n, v in y0.items())
