"""One objective geometric check per request of the thirteenth held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.share, s.names, s.xy``, and
``s.o`` only for the names of the objects on the table; the speaker's seat is
(W/2, 0), where the runner's ``reach`` puts it.  The word-predicates are
defined HERE, below, so that this docstring is exactly what is checked,
whatever thresholds the runner or other sets use.  A check needs every object
its wish is about; one that is not in the layout fails the check ("missing
object ..."), never raises; the wishes about everything on the table, about
both settings, or about a count of things (HD7, HT1) need all of the family's
default objects.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"me", "my chair", "where I sit" are the speaker's (with one diner the speaker
is that diner).  With two diners, "my" plate is the plate nearest the
speaker's seat, the other diner's ("his", "her", "my friend's", "my mate's")
plate the other one; of each other kind (napkin, fork, knife, spoon, glass)
"hers" is the one whose centre is nearer her plate, "mine" the one nearer
mine.  Positions are object centres; extents are the axis-aligned footprint
``s.ext(n)`` = (xmin, xmax, ymin, ymax); a gap is the shortest distance
between two footprints (``s.gap``, 0 when they touch or overlap); "reach" is
the distance of a centre from the seat (W/2, 0); a "bearing" is the angle at
the seat between straight ahead (+y) and the line to a centre, positive to
the right.  No check needs an object to keep its name's number.  "Where the
vase is standing now" (HC6) is the vase's recorded default position
(``DEFAULTS`` in ../family_defaults.py).

Scale: the 3-unit table is taken as about 1.4 m, as heldout5 to heldout12,
so 1 unit is about 47 cm, 5 cm about 0.107, 10 cm about 0.21, 15 cm (a
phone's length) about 0.32, 20 cm about 0.43, 30 cm about 0.64, 40 cm about
0.86, 45 cm about 0.96, 50 cm about 1.07, 65 cm (an arm's length) about 1.39,
a foot about 0.65, 2 feet about 1.30.  A distance the user states is
converted at that scale and given some slack in the layout's favour: "5 cm
further back" (0.107) is met by 0.09 or more; "at least a phone's length,
say 15 cm" (0.32) by a gap of 0.28 or more; "minimum 30 cm away" (0.64) by a
gap of 0.6 or more; "nothing closer than 45 cm to either end" (0.96) by
every footprint 0.9 or more from both ends; "no more than 2 feet from me"
(1.30) by a reach of 1.35 or less; "at least 40cm apart" (0.86) by a gap of
0.8 or more; "about an arm's length, roughly 65 cm" (1.39) by a reach of
1.25 to 1.5; "10 to 20 cm right of my middle" (0.21-0.43) by 0.18 to 0.47;
"50cm apart centre to centre" (1.07) by 0.97 to 1.17; "about 20 cm to the
left of where the vase is standing now" by a centre within 0.1 of that spot;
"at least 20 cm from the left end / from the front edge" (0.43) by 0.4 or
more; "roughly 45 degrees" by 35 to 55 degrees.

Words -> geometry (the tolerance a reasonable person would accept):
  lay across in front of my plate, between me and the plate (HD1):  the
                            knife turned crosswise (its footprint wider in x
                            than in y), its centre in front of the plate's
                            front edge (y < ymin(plate)) and within the
                            plate's x-range, <= 10% of it over the plate
  like steps on the right of the plate, each 5 cm further back (HD2):  the
                            knife's, spoon's and glass's centres right of
                            the plate's footprint with x(knife) < x(spoon) <
                            x(glass); y(spoon) - y(knife) >= 0.09 and
                            y(glass) - y(spoon) >= 0.09; all three within
                            0.8 of the plate's centre
  no further from me than the knife is (HD3):  reach(glass) <= reach(knife)
                            + 0.02, the knife still by the plate (within
                            0.8 of its centre)
  at least a phone's length from the knife, on the right of the plate (HD4):
                            gap(spoon, knife) >= 0.28; the spoon's centre
                            right of the plate's footprint and within 0.8 of
                            its centre
  straight in front of his plate, between him and it, on his side (HD5):  his
                            plate in the back half (y > D/2); his glass's
                            centre beyond his plate's edge nearest him (y >
                            ymax(plate)) and within the plate's x-range, <=
                            10% of it over the plate
  my glass minimum 30 cm away from my plate, on my side; for my friend no
                            change (HD6):  gap(my glass, my plate) >= 0.6,
                            my glass's centre in the front half (y < D/2);
                            her glass within 0.8 of her plate's centre
  both place settings on the solid middle part, nothing closer than 45 cm to
                            either end (HD7):  every footprint with xmin >=
                            0.9 and xmax <= W - 0.9
  her glass no more than 2 feet from me, still by her own plate (HD8):
                            reach(her glass) <= 1.35 and her glass within
                            0.8 of her plate's centre
  roughly 45 degrees to my right (HS1):  the lamp's bearing 35 to 55 degrees
  the mouse and the mug the same distance from me, both under my (right)
                            hand (HS2):  |reach(mouse) - reach(mug)| <= 0.06
                            and both centres right of the middle (x > W/2)
  lamp n mug at least 40cm apart (HS3):  gap(lamp, mug) >= 0.8
  the monitor at about an arm's length, roughly 65 cm, from me (HS4):
                            reach(monitor) between 1.25 and 1.5
  under the right half of the monitor, in front of it, centred on that half
                            (HS5):  |x(laptop) - (xmin(monitor) + 3/4 of
                            its length)| <= 0.1 and y(laptop) <
                            ymin(monitor)
  nothing at all in the way of a straight reach from my chair to the mug
                            (HS6):  the straight segment from the seat to
                            the mug's centre crosses no other object's
                            footprint
  just behind the keyboard at its right end (HS7):  the lamp's centre behind
                            the keyboard's back edge (y > ymax(keyboard)),
                            its x within the keyboard's right third
                            (xmax - 0.5 to xmax), gap <= 0.1
  only 10 to 20 cm right of my middle, still down the front (HS8):
                            0.18 <= x(mouse) - W/2 <= 0.47 and y(mouse) <=
                            D/3
  on / stays on the tray:   >= 90% of the object's footprint over the tray's
  off the tray:             <= 10% of the object's footprint over the tray's
  in that (back left) corner of the tray, snug against its back and left
                            sides (HC1):  the keys on the tray, xmin(keys) -
                            xmin(tray) <= 0.06 and ymax(tray) - ymax(keys)
                            <= 0.06
  a pile:                   every two of its magazines sharing >= 50% of a
                            footprint
  one of the magazines underneath the vase, the other three left in their
                            pile (HC2):  one magazine with >= 90% of the
                            vase's footprint over it; the other three a pile
                            in the back left (centres x < W/2, y > D/2),
                            none with more than 10% of the vase over it or
                            overlapping the first by more than 10% of
                            either's footprint
  on a slant, left candle nearer the front, right candle further back, the
                            vase still in the middle of the line (HC3):  the
                            line through the candles' centres rises to the
                            right at 25 to 65 degrees from the table's
                            length; the vase's centre within 0.08 of that
                            line and between the candles (its projection 30%
                            to 70% of the way from one to the other)
  into the front left corner (HC4):  x <= W/4 and y <= D/4 (the defaults'
                            corner), for the vase's centre
  candles 50cm apart centre to centre, vase in the middle, all in a line left
                            to right (HC5):  the candles' centres 0.97 to
                            1.17 apart, their y within 0.1 of each other,
                            the vase's centre within 0.1 of their midpoint
  about 20 cm to the left of where the vase is standing now, onto the stain
                            (HC6):  the vase's centre within 0.1 of (x0 -
                            0.43, y0), (x0, y0) its recorded default centre
  an L round the back left corner, a couple along the back edge and a couple
                            down the left end, none covering another (HC7):
                            no two magazines overlapping by more than 10% of
                            either's footprint; each magazine's footprint
                            within 0.05 of the back edge (ymax >= D - 0.05)
                            or of the left end (xmin <= 0.05); at least one
                            along the back away from the left end (xmin >=
                            0.3) and at least one along the left end away
                            from the back (ymax <= D - 0.3); the four linked
                            into one shape, each within 0.1 of another
  halfway between his chair (at the right end: (W, D/2)) and me (HC8):  the
                            remote off the tray, its centre within 0.12 of
                            the midpoint of (W/2, 0) and (W, D/2)
  left of / right of the mirror (HT1):  a centre with x < xmin(mirror) / x >
                            xmax(mirror); things whose centre is within the
                            mirror's x-range are on neither side
  the same number of things on each side of the mirror (HT1):  as many
                            objects (the mirror aside) left of the mirror as
                            right of it
  behind the mirror (HT2):  the centre beyond the mirror's back edge (y >
                            ymax(mirror)) and within its x-range, for each of
                            the three perfumes
  all six in a single row along the back, biggest at the left end down to the
                            smallest at the right (HT3):  biggest = the
                            larger footprint side (moisturiser 0.25, large
                            perfume 0.22, medium perfume 0.16, cleanser
                            0.15, small perfume and serum 0.12 each, those
                            two in either order); x(moisturiser) <
                            x(perfume_large) < x(perfume_medium) <
                            x(cleanser) < x(perfume_small), x(serum); the
                            six centres' y within 0.1 of each other and all
                            y >= 2D/3
  centred on the right half (HT4):  |x(mirror) - 3W/4| <= 0.12
  over the left / middle / right drawer of three evenly spaced across the
                            front (HT5):  the drawers' middles at W/6, W/2,
                            5W/6; the jewellery box's, palette's and
                            hairbrush's centres each within 0.1 of its
                            drawer's middle in x, and each at the front (y
                            <= D/3)
  at least 20 cm from the left end and 20 cm from the front edge (HT6):  the
                            jewellery box's xmin >= 0.4 and ymin >= 0.4
  right beside (HT7):       footprint gap <= 0.1
  on that spot, the exact center of the table (HT8):  |x(watch) - W/2| <= 0.08
                            and |y(watch) - D/2| <= 0.08

The wishes:
  HD1  the knife crosswise, y < ymin(plate), x in the plate's x-range, <= 10%
       over it
  HD2  as "like steps ..." above
  HD3  reach(glass) <= reach(knife) + 0.02, the knife within 0.8 of the plate
  HD4  gap(spoon, knife) >= 0.28, spoon right of the plate, within 0.8
  HD5  as "straight in front of his plate ..." above
  HD6  gap(my glass, my plate) >= 0.6, y(my glass) < D/2; her glass within
       0.8 of her plate
  HD7  every footprint in x from 0.9 to W - 0.9
  HD8  reach(her glass) <= 1.35, her glass within 0.8 of her plate
  HS1  bearing(lamp) in [35, 55] degrees
  HS2  |reach(mouse) - reach(mug)| <= 0.06, both x > W/2
  HS3  gap(lamp, mug) >= 0.8
  HS4  reach(monitor) in [1.25, 1.5]
  HS5  |x(laptop) - (xmin(monitor) + 0.75 * length)| <= 0.1, y(laptop) <
       ymin(monitor)
  HS6  the seat-to-mug segment crosses no other footprint
  HS7  y(lamp) > ymax(keyboard), x(lamp) in [xmax - 0.5, xmax], gap <= 0.1
  HS8  x(mouse) - W/2 in [0.18, 0.47], y(mouse) <= D/3
  HC1  keys >= 90% on the tray, within 0.06 of its left and back sides;
       remote >= 90% on the tray
  HC2  as "one of the magazines underneath ..." above
  HC3  as "on a slant ..." above
  HC4  x(vase) <= W/4, y(vase) <= D/4
  HC5  as "candles 50cm apart ..." above
  HC6  the vase within 0.1 of (1.099, 1.03)
  HC7  as "an L round the back left corner ..." above
  HC8  the remote <= 10% over the tray, within 0.12 of (3W/4, D/4)
  HT1  as many objects left of the mirror as right of it
  HT2  each perfume y > ymax(mirror), x in the mirror's x-range
  HT3  as "all six in a single row ..." above
  HT4  |x(mirror) - 3W/4| <= 0.12
  HT5  box |x - W/6|, palette |x - W/2|, hairbrush |x - 5W/6| each <= 0.1;
       each y <= D/3
  HT6  xmin(jewellery box) >= 0.4 and ymin(jewellery box) >= 0.4
  HT7  gap(moisturiser, watch) <= 0.1
  HT8  |x(watch) - W/2| <= 0.08, |y(watch) - D/2| <= 0.08
"""

import itertools
import math

from family_defaults import DEFAULTS, DINING_TWO, DRESSING, checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
SETTING_R = 0.8       # by a diner's plate: centres within this
ON = 0.9              # on / stays on the tray
OFF = 0.1             # off / not on / not covering
STEP = 0.09           # HD2: "5 cm further back"
REACH_SLACK = 0.02    # HD3: "no further from me than the knife"
PHONE = 0.28          # HD4: "at least a phone's length, say 15 cm"
CM30_AWAY = 0.6       # HD6: "minimum 30 cm away"
CM45_END = 0.9        # HD7: "nothing closer than 45 cm to either end"
FEET2 = 1.35          # HD8: "no more than 2 feet from me"
BEARING = (35.0, 55.0)  # HS1: "roughly 45 degrees to my right"
SAME_REACH = 0.06     # HS2: "the same distance from me"
CM40_APART = 0.8      # HS3: "at least 40cm apart"
ARM = (1.25, 1.5)     # HS4: "about an arm's length, roughly 65 cm"
HALF_CENTRE = 0.1     # HS5: "centred on that half"
BEHIND_END = 0.5      # HS7: "at its right end": the keyboard's right third
JUST = 0.1            # HS7 "just behind", HT7 "right beside": gap <= JUST
MIDDLE_RIGHT = (0.18, 0.47)  # HS8: "10 to 20 cm right of my middle"
SNUG = 0.06           # HC1: "snug against its back and left sides"
PILE = 0.5            # a pile
SLANT = (25.0, 65.0)  # HC3: "on a slant"
ON_LINE = 0.08        # HC3: the vase on the candles' line
BETWEEN = (0.3, 0.7)  # HC3: "still in the middle of the line"
RUNNER = (0.97, 1.17)  # HC5: "50cm apart centre to centre"
LEVEL = 0.1           # HC5: "in a line left to right"; HT3 "a single row"
MID = 0.1             # HC5: "in the middle of the runner"
STAIN_DX = 0.43       # HC6: "about 20 cm to the left"
STAIN = 0.1           # HC6: on the stain
EDGE_TOUCH = 0.05     # HC7: along an edge
AWAY = 0.3            # HC7: away from the other edge
LINKED = 0.1          # HC7: linked into one shape
HALFWAY = 0.12        # HC8: "halfway between his chair and me"
HALF_MIRROR = 0.12    # HT4: "centred on the right half"
DRAWER = 0.1          # HT5: over its drawer
CM20 = 0.4            # HT6: "at least 20 cm from"
CENTRE = 0.08         # HT8: "the exact center of the table"

check = checker(CHECKS)  # registers each check below in CHECKS

PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")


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


def reach(s, n):
    sx, sy = seat(s)
    return math.hypot(s.x(n) - sx, s.y(n) - sy)


def bearing(s, n):
    """Degrees between straight ahead from the seat (+y) and the line to n, + to the right."""
    sx, sy = seat(s)
    return math.degrees(math.atan2(s.x(n) - sx, s.y(n) - sy))


def dist(s, a, b):
    return math.hypot(s.x(a) - s.x(b), s.y(a) - s.y(b))


def mine_and_hers(s):
    """(my plate, her plate): the plate nearest the speaker's seat, and the other."""
    a, b = two(s, "serving_plate")
    me = min((a, b), key=lambda p: reach(s, p))
    return me, (b if me == a else a)


def nearer(s, kind, plate):
    """Of the two objects of `kind`, the one whose centre is nearer `plate`."""
    a, b = two(s, kind)
    return min((a, b), key=lambda n: dist(s, n, plate))


def overlap_share(s, a, b):
    """The larger of the two shares: how much of either footprint lies over the other."""
    return max(s.share(a, b), s.share(b, a))


def segment_hits(p, q, box):
    """Does the segment p-q cross the box (xmin, xmax, ymin, ymax)? (Liang-Barsky.)"""
    x0, x1, y0, y1 = box
    dx, dy = q[0] - p[0], q[1] - p[1]
    lo, hi = 0.0, 1.0
    for d, a, b in ((dx, p[0] - x0, x1 - p[0]), (dy, p[1] - y0, y1 - p[1])):
        if abs(d) < 1e-12:
            if a < 0 or b < 0:
                return False
            continue
        t0, t1 = -a / d, b / d
        if t0 > t1:
            t0, t1 = t1, t0
        lo, hi = max(lo, t0), min(hi, t1)
        if lo > hi:
            return False
    return True


def side_of_mirror(s, n):
    """'left' / 'right' when n's centre is beyond the mirror's left / right end, else None."""
    x0, x1 = s.ext("mirror")[0], s.ext("mirror")[1]
    return "left" if s.x(n) < x0 else "right" if s.x(n) > x1 else None


def _f(v):
    return f"{v:.2f}"


# --- dining: one diner ---------------------------------------------------
@check("HD1", "the knife crosswise, in front of the plate's front edge, within its x-range, "
              "<= 10% over it")
def _hd1(s):
    k, p = one(s, "knife"), one(s, "serving_plate")
    x0, x1, y0, y1 = s.ext(k)
    px0, px1, py0, _ = s.ext(p)
    across = (x1 - x0) > (y1 - y0)
    front = s.y(k) < py0 and px0 <= s.x(k) <= px1
    off = s.share(k, p) <= OFF
    return across and front and off, (f"knife crosswise {across}, in front of the plate "
                                      f"{front}, off it {off}; " + s.xy(k, p))


@check("HD2", "knife, spoon, glass right of the plate, x in that order, each >= 0.09 further "
              "back than the one before; all within 0.8")
def _hd2(s):
    p, k, sp, g = (one(s, "serving_plate"), one(s, "knife"), one(s, "spoon"),
                   one(s, "glass"))
    x1 = s.ext(p)[1]
    right = all(s.x(m) > x1 for m in (k, sp, g))
    order = s.x(k) < s.x(sp) < s.x(g)
    s1, s2 = s.y(sp) - s.y(k), s.y(g) - s.y(sp)
    near = all(dist(s, m, p) <= SETTING_R for m in (k, sp, g))
    ok = right and order and s1 >= STEP and s2 >= STEP and near
    return ok, (f"right of the plate {right}, in order {order}, steps {_f(s1)} and {_f(s2)}, "
                f"near {near}; " + s.xy(p, k, sp, g))


@check("HD3", "reach(glass) <= reach(knife) + 0.02; the knife within 0.8 of the plate")
def _hd3(s):
    g, k, p = one(s, "glass"), one(s, "knife"), one(s, "serving_plate")
    rg, rk = reach(s, g), reach(s, k)
    kept = dist(s, k, p) <= SETTING_R
    return rg <= rk + REACH_SLACK and kept, (f"glass {_f(rg)} from the seat, knife {_f(rk)}, "
                                             f"knife by the plate {kept}; " + s.xy(g, k))


@check("HD4", "gap(spoon, knife) >= 0.28; the spoon right of the plate, within 0.8")
def _hd4(s):
    sp, k, p = one(s, "spoon"), one(s, "knife"), one(s, "serving_plate")
    g = s.gap(sp, k)
    right = s.x(sp) > s.ext(p)[1] and dist(s, sp, p) <= SETTING_R
    return g >= PHONE and right, (f"spoon {_f(g)} from the knife, right of the plate {right}; "
                                  + s.xy(sp, k, p))


# --- dining: two diners --------------------------------------------------
@check("HD5", "his plate in the back half; his glass beyond the plate's edge nearest him, "
              "within its x-range, <= 10% over it")
def _hd5(s):
    _, his = mine_and_hers(s)
    g = nearer(s, "glass", his)
    x0, x1, _, y1 = s.ext(his)
    side = s.y(his) > s.D / 2
    front = s.y(g) > y1 and x0 <= s.x(g) <= x1
    off = s.share(g, his) <= OFF
    return side and front and off, (f"his plate {his} on the far side {side}; his glass in "
                                    f"front of it {front}, off it {off}; " + s.xy(g, his))


@check("HD6", "gap(my glass, my plate) >= 0.6, y(my glass) < D/2; her glass within 0.8 of "
              "her plate")
def _hd6(s):
    me, her = mine_and_hers(s)
    mg, hg = nearer(s, "glass", me), nearer(s, "glass", her)
    if mg == hg:
        return False, "one glass is nearer both plates; " + s.xy(mg)
    g = s.gap(mg, me)
    mine_side = s.y(mg) < s.D / 2
    kept = dist(s, hg, her) <= SETTING_R
    ok = g >= CM30_AWAY and mine_side and kept
    return ok, (f"my glass {_f(g)} from my plate, on my side {mine_side}; her glass by her "
                f"plate {kept}; " + s.xy(mg, me, hg, her))


@check("HD7", "every footprint from x = 0.9 to x = W - 0.9")
def _hd7(s):
    need(s, DINING_TWO)
    out = {n: (s.ext(n)[0], s.W - s.ext(n)[1]) for n in sorted(s.o)}
    bad = {n: min(v) for n, v in out.items() if min(v) < CM45_END}
    return not bad, ("nearer than 0.9 to an end: "
                     + (", ".join(f"{n} {_f(v)}" for n, v in bad.items()) or "nothing"))


@check("HD8", "reach(her glass) <= 1.35, her glass within 0.8 of her plate")
def _hd8(s):
    _, her = mine_and_hers(s)
    g = nearer(s, "glass", her)
    r, d = reach(s, g), dist(s, g, her)
    return r <= FEET2 and d <= SETTING_R, (f"her glass {_f(r)} from me, {_f(d)} from her "
                                           "plate; " + s.xy(g, her))


# --- study ---------------------------------------------------------------
@check("HS1", "bearing(lamp) from the seat 35 to 55 degrees right of straight ahead")
def _hs1(s):
    b = bearing(s, "lamp")
    return BEARING[0] <= b <= BEARING[1], f"lamp at {b:.0f} degrees; " + s.xy("lamp")


@check("HS2", "|reach(mouse) - reach(mug)| <= 0.06, both right of the middle")
def _hs2(s):
    rm, rg = reach(s, "mouse"), reach(s, "mug")
    right = s.x("mouse") > s.W / 2 and s.x("mug") > s.W / 2
    ok = abs(rm - rg) <= SAME_REACH and right
    return ok, f"mouse {_f(rm)}, mug {_f(rg)} from the seat, both right {right}; " + s.xy("mouse", "mug")


@check("HS3", "gap(lamp, mug) >= 0.8")
def _hs3(s):
    g = s.gap("lamp", "mug")
    return g >= CM40_APART, f"gap {_f(g)}; " + s.xy("lamp", "mug")


@check("HS4", "reach(monitor) between 1.25 and 1.5")
def _hs4(s):
    r = reach(s, "monitor")
    return ARM[0] <= r <= ARM[1], f"monitor {_f(r)} from the seat; " + s.xy("monitor")


@check("HS5", "|x(laptop) - (xmin(monitor) + 3/4 length)| <= 0.1, y(laptop) < ymin(monitor)")
def _hs5(s):
    x0, x1, y0, _ = s.ext("monitor")
    target = x0 + 0.75 * (x1 - x0)
    off = s.x("laptop") - target
    front = s.y("laptop") < y0
    ok = abs(off) <= HALF_CENTRE and front
    return ok, (f"laptop {_f(off)} from the right half's middle ({_f(target)}), in front "
                f"{front}; " + s.xy("laptop", "monitor"))


@check("HS6", "the segment from the seat to the mug crosses no other footprint")
def _hs6(s):
    q = (s.x("mug"), s.y("mug"))
    hit = [n for n in sorted(s.o) if n != "mug" and segment_hits(seat(s), q, s.ext(n))]
    return not hit, "in the way: " + (", ".join(hit) or "nothing") + "; " + s.xy("mug")


@check("HS7", "y(lamp) > ymax(keyboard), x(lamp) in the keyboard's right third, gap <= 0.1")
def _hs7(s):
    x0, x1, _, y1 = s.ext("keyboard")
    behind = s.y("lamp") > y1
    end = x1 - BEHIND_END <= s.x("lamp") <= x1
    g = s.gap("lamp", "keyboard")
    ok = behind and end and g <= JUST
    return ok, (f"behind {behind}, at the right end {end}, gap {_f(g)}; "
                + s.xy("lamp", "keyboard"))


@check("HS8", "x(mouse) - W/2 in [0.18, 0.47], y(mouse) <= D/3")
def _hs8(s):
    dx = s.x("mouse") - s.W / 2
    ok = MIDDLE_RIGHT[0] <= dx <= MIDDLE_RIGHT[1] and s.y("mouse") <= s.D / 3
    return ok, f"mouse {_f(dx)} right of the middle; " + s.xy("mouse")


# --- coffee --------------------------------------------------------------
@check("HC1", "keys >= 90% on the tray, within 0.06 of its left and back sides; remote >= 90% "
              "on the tray")
def _hc1(s):
    k, t, r = "keys", "tray", "remote_controller"
    on_k, on_r = s.share(k, t), s.share(r, t)
    dl = s.ext(k)[0] - s.ext(t)[0]
    db = s.ext(t)[3] - s.ext(k)[3]
    ok = on_k >= ON and on_r >= ON and dl <= SNUG and db <= SNUG
    return ok, (f"keys on the tray {on_k:.0%}, {_f(dl)} from its left side, {_f(db)} from its "
                f"back; remote on it {on_r:.0%}; " + s.xy(k, r, t))


@check("HC2", "one magazine under >= 90% of the vase; the other three a pile at the back left, "
              "clear of the vase and of the first")
def _hc2(s):
    ms, v = four(s, "magazine"), "vase"
    for mat in ms:
        if s.share(v, mat) < ON:
            continue
        rest = [m for m in ms if m != mat]
        pile = all(overlap_share(s, a, b) >= PILE for a, b in itertools.combinations(rest, 2))
        where = all(s.x(m) < s.W / 2 and s.y(m) > s.D / 2 for m in rest)
        clear = all(s.share(v, m) <= OFF and overlap_share(s, m, mat) <= OFF for m in rest)
        if pile and where and clear:
            return True, f"vase on {mat}; {', '.join(rest)} piled at the back left"
        return False, (f"vase on {mat}; the rest piled {pile}, at the back left {where}, "
                       f"clear {clear}; " + s.xy(v, *ms))
    return False, "no magazine under the vase; " + s.xy(v, *ms)


@check("HC3", "the candles' line rising right at 25-65 degrees; the vase within 0.08 of it, "
              "30-70% of the way between them")
def _hc3(s):
    a, b = sorted(two(s, "candle"), key=s.x)
    v = "vase"
    dx, dy = s.x(b) - s.x(a), s.y(b) - s.y(a)
    L = math.hypot(dx, dy)
    ang = math.degrees(math.atan2(dy, dx))
    vx, vy = s.x(v) - s.x(a), s.y(v) - s.y(a)
    t = (vx * dx + vy * dy) / (L * L) if L > 0 else -1.0
    perp = abs(vx * dy - vy * dx) / L if L > 0 else float("inf")
    ok = SLANT[0] <= ang <= SLANT[1] and perp <= ON_LINE and BETWEEN[0] <= t <= BETWEEN[1]
    return ok, (f"line at {ang:.0f} degrees, vase {_f(perp)} off it at {t:.0%} along; "
                + s.xy(a, v, b))


@check("HC4", "x(vase) <= W/4 and y(vase) <= D/4")
def _hc4(s):
    ok = s.x("vase") <= s.W / 4 and s.y("vase") <= s.D / 4
    return ok, s.xy("vase")


@check("HC5", "candles 0.97-1.17 apart, their y within 0.1, the vase within 0.1 of their "
              "midpoint")
def _hc5(s):
    a, b = two(s, "candle")
    d = dist(s, a, b)
    level = abs(s.y(a) - s.y(b)) <= LEVEL
    mx, my = (s.x(a) + s.x(b)) / 2, (s.y(a) + s.y(b)) / 2
    dv = math.hypot(s.x("vase") - mx, s.y("vase") - my)
    ok = RUNNER[0] <= d <= RUNNER[1] and level and dv <= MID
    return ok, (f"candles {_f(d)} apart, level {level}, vase {_f(dv)} from their midpoint; "
                + s.xy(a, "vase", b))


@check("HC6", "the vase within 0.1 of 0.43 left of its recorded default centre")
def _hc6(s):
    x0, y0, _ = DEFAULTS["coffee"][1]["vase"][0]
    tx, ty = x0 - STAIN_DX, y0
    d = math.hypot(s.x("vase") - tx, s.y("vase") - ty)
    return d <= STAIN, f"vase {_f(d)} from the stain at ({_f(tx)}, {_f(ty)}); " + s.xy("vase")


@check("HC7", "magazines in an L: none overlapping > 10%, each along the back or the left "
              "end, one along the back away from the left, one along the left away from the "
              "back, linked")
def _hc7(s):
    ms = four(s, "magazine")
    apart = all(overlap_share(s, a, b) <= OFF for a, b in itertools.combinations(ms, 2))
    back = {m: s.ext(m)[3] >= s.D - EDGE_TOUCH for m in ms}
    left = {m: s.ext(m)[0] <= EDGE_TOUCH for m in ms}
    along = all(back[m] or left[m] for m in ms)
    arm_b = any(back[m] and s.ext(m)[0] >= AWAY for m in ms)
    arm_l = any(left[m] and s.ext(m)[3] <= s.D - AWAY for m in ms)
    seen, todo = {ms[0]}, [ms[0]]
    while todo:
        a = todo.pop()
        for b in ms:
            if b not in seen and s.gap(a, b) <= LINKED:
                seen.add(b)
                todo.append(b)
    linked = len(seen) == 4
    ok = apart and along and arm_b and arm_l and linked
    return ok, (f"none covering another {apart}, all along an edge {along}, back arm {arm_b}, "
                f"left arm {arm_l}, linked {linked}; " + s.xy(*ms))


@check("HC8", "the remote <= 10% over the tray, within 0.12 of (3W/4, D/4)")
def _hc8(s):
    r = "remote_controller"
    sh = s.share(r, "tray")
    tx, ty = (s.W / 2 + s.W) / 2, (0.0 + s.D / 2) / 2
    d = math.hypot(s.x(r) - tx, s.y(r) - ty)
    ok = sh <= OFF and d <= HALFWAY
    return ok, f"remote over the tray {sh:.0%}, {_f(d)} from the halfway point; " + s.xy(r)


# --- dressing ------------------------------------------------------------
@check("HT1", "as many objects left of the mirror as right of it")
def _ht1(s):
    need(s, DRESSING)
    sides = {n: side_of_mirror(s, n) for n in sorted(s.o) if n != "mirror"}
    lt = [n for n, v in sides.items() if v == "left"]
    rt = [n for n, v in sides.items() if v == "right"]
    return len(lt) == len(rt), f"left {len(lt)} ({', '.join(lt)}), right {len(rt)} ({', '.join(rt)})"


@check("HT2", "each perfume's centre behind the mirror's back edge, within its x-range")
def _ht2(s):
    x0, x1, _, y1 = s.ext("mirror")
    hid = {p: s.y(p) > y1 and x0 <= s.x(p) <= x1 for p in PERFUMES}
    return all(hid.values()), ("hidden: " + ", ".join(f"{p} {v}" for p, v in hid.items())
                               + "; " + s.xy("mirror", *PERFUMES))


@check("HT3", "moisturiser, large, medium, cleanser, then small and serum left to right; y "
              "within 0.1, all at the back")
def _ht3(s):
    seq = ["moisturiser", "perfume_large", "perfume_medium", "cleanser"]
    last = ["perfume_small", "serum"]
    need(s, seq + last)
    order = (all(s.x(a) < s.x(b) for a, b in itertools.pairwise(seq))
             and all(s.x("cleanser") < s.x(n) for n in last))
    ys = [s.y(n) for n in seq + last]
    row = max(ys) - min(ys) <= LEVEL
    back = all(y >= 2 * s.D / 3 for y in ys)
    return order and row and back, (f"in size order {order}, one row {row} (y spread "
                                    f"{_f(max(ys) - min(ys))}), at the back {back}; "
                                    + s.xy(*seq, *last))


@check("HT4", "|x(mirror) - 3W/4| <= 0.12")
def _ht4(s):
    off = s.x("mirror") - 3 * s.W / 4
    return abs(off) <= HALF_MIRROR, f"mirror {_f(off)} from the right half's middle; " + s.xy("mirror")


@check("HT5", "box, palette, hairbrush each within 0.1 of W/6, W/2, 5W/6 in x, and y <= D/3")
def _ht5(s):
    want = {"jewellery_box": s.W / 6, "palette": s.W / 2, "hairbrush": 5 * s.W / 6}
    off = {n: s.x(n) - c for n, c in want.items()}
    front = all(s.y(n) <= s.D / 3 for n in want)
    ok = all(abs(v) <= DRAWER for v in off.values()) and front
    return ok, ("off their drawers " + ", ".join(f"{n} {_f(v)}" for n, v in off.items())
                + f", at the front {front}")


@check("HT6", "xmin(jewellery box) >= 0.4 and ymin(jewellery box) >= 0.4")
def _ht6(s):
    x0, _, y0, _ = s.ext("jewellery_box")
    return x0 >= CM20 and y0 >= CM20, (f"box {_f(x0)} from the left end, {_f(y0)} from the "
                                       "front edge")


@check("HT7", "gap(moisturiser, watch) <= 0.1")
def _ht7(s):
    g = s.gap("moisturiser", "watch")
    return g <= JUST, f"gap {_f(g)}; " + s.xy("moisturiser", "watch")


@check("HT8", "|x(watch) - W/2| <= 0.08, |y(watch) - D/2| <= 0.08")
def _ht8(s):
    dx, dy = s.x("watch") - s.W / 2, s.y("watch") - s.D / 2
    ok = abs(dx) <= CENTRE and abs(dy) <= CENTRE
    return ok, f"watch {_f(dx)}, {_f(dy)} off the centre; " + s.xy("watch")
