"""One objective geometric check per request of the twelfth held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.share, s.names, s.xy``, and
``s.o`` only for the names of the objects on the table; the speaker's seat is
(W/2, 0), where the runner's ``reach`` puts it.  The word-predicates are
defined HERE, below, so that this docstring is exactly what is checked,
whatever thresholds the runner or other sets use.  A check needs every object
its wish is about; one that is not in the layout fails the check ("missing
object ..."), never raises; the wishes about everything on the table, or
about a whole setting (HD3, HD5, HD8, HS1, HS6, HT1), need all of the
family's default objects.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"me", "where I sit", "my edge" are the speaker's (with one diner the speaker
is that diner).  With two diners, "my" plate is the plate nearest the
speaker's seat, the guest's ("her", "Gran's", "my friend's") plate the other
one; of each other kind (napkin, fork, knife, spoon, glass) "hers" is the one
whose centre is nearer her plate.  Positions are object centres; extents are
the axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax); a gap is
the shortest distance between two footprints (``s.gap``, 0 when they touch or
overlap); "reach" is the distance of a centre from the seat (W/2, 0).  No
check needs an object to keep its name's number.  "Where X is now" (HS8) is
X's recorded default position (``DEFAULTS`` in ../family_defaults.py).

Scale: the 3-unit table is taken as about 1.4 m, as heldout5 to heldout11,
so 1 unit is about 47 cm, 10 cm about 0.21, an inch about 0.054, a foot about
0.65, 150 mm about 0.32.  A distance the user states is converted at that
scale and given some slack in the layout's favour: "one inch from the
table's edge" (0.054) is met by a near end 0.02 to 0.09 from the front edge;
"within 10 cm of the plate's rim" (0.21) by a gap of 0.25 or less; "at least
30 cm in from every edge" (0.64) by a footprint 0.6 or more from each edge;
"no more than a ruler's length apart (30cm)" (0.64) by a gap of 0.7 or less;
"a slot of about 150 mm" (0.32) by a gap of 0.25 to 0.40; "within 60 cm of
where I sit" (1.28) by a reach of 1.35 or less; "at least 30 cm further back"
(0.64) by centres 0.58 or more apart in y; "within 15 cm of that left end"
(0.32) is kept clear when every footprint is 0.3 or more from the left edge;
"a foot or more from the jewelry box" (0.65) by a gap of 0.6 or more.

Words -> geometry (the tolerance a reasonable person would accept):
  about two o'clock from my plate, picturing the plate as a clock face (HD1):
                            the glass's clock position round the plate, as
                            the diner sees it (12 o'clock straight across the
                            table away from the diner, 3 o'clock to the
                            diner's right), between 1:30 and 2:30 (45 to 75
                            degrees), the centres within 0.8 (the defaults'
                            "beside my plate")
  the mirror image of the usual one: knife, spoon and glass on the left of the
                            plate, going outwards in that order, the napkin
                            with the fork on it on the right (HD2):  the
                            knife's, spoon's and glass's centres left of the
                            plate's footprint (x < xmin(plate)) with x(knife)
                            > x(spoon) > x(glass); the napkin's and fork's
                            centres right of it (x > xmax(plate)); the fork
                            on the napkin; all five within 0.8 of the plate's
                            centre
  one third of the way along from the left end; my whole setting, my plate
                            right under that light, on my side (HD3):
                            |x(plate) - W/3| <= 0.1, the plate in the front
                            half (y < D/2), every other object within 0.8 of
                            the plate's centre
  the handle ends of the knife, fork and spoon one inch from the table's edge
                            / an inch in from my edge (HD4):  each one's near
                            end (ymin) between 0.02 and 0.09
  all her bits snug around it, every one within 10 cm of the plate's rim
                            (HD5):  of each kind, hers has a footprint gap of
                            0.25 or less to her plate
  both glasses at least 30 cm in from every edge (HD6):  each glass's
                            footprint at least 0.6 from all four edges
  our 2 glasses no more than a ruler's length apart (30cm), each one staying
                            next to its own plate (HD7):  the glasses' footprint gap
                            <= 0.7; one glass's centre within 0.8 of my
                            plate's, the other's within 0.8 of hers
  her whole setting moved along to the table's left end, my setting stays in
                            the middle (HD8):  her plate x < W/3 and
                            y > D/2; my plate |x - W/2| <= 0.1 and y < D/2;
                            of each kind one within 0.8 of my plate's centre
                            and the other within 0.8 of hers
  further away from me than everything else on the desk (HS1):  the lamp's
                            reach greater than every other object's
  the front right corner (HS2):  x >= 3W/4 and y <= D/4 (the defaults'
                            corner), for the laptop's centre
  just below the screen, centred on the monitor (HS3):
                            |x(lamp) - x(monitor)| <= 0.15, the lamp's centre
                            in front of the monitor's front edge (y <
                            ymin(monitor)), footprint gap <= 0.15
  at the monitor's left end, right next to it, at the back (HS4) / just beside
                            the mirror on its left side, level with it
                            (HT8):  the centre left of the footprint (x <
                            xmin), footprint gap <= 0.15, the centre's y
                            within the footprint's y-range
  a slot of about 150 mm between the back of the keyboard and the front of the
                            laptop; the laptop straight behind the keyboard
                            (HS5):  ymin(laptop) - ymax(keyboard) between
                            0.25 and 0.40; |x(laptop) - x(keyboard)| <= 0.15
  everything except the monitor within 60 cm of where I sit (HS6):  every
                            other object's reach <= 1.35
  on top of (HS7) / on the tray, stay on the tray (HC3, HC5):  >= 90% of the
                            object's footprint over the other's
  off the tray (HC7, HC8):  <= 10% of the object's footprint over the tray's
  swap the lamp and the mug: the lamp where the mug is now, the mug where the
                            lamp is now (HS8):  each centre within 0.25 in x
                            and in y of the other's recorded default centre
  one magazine in each of the four corners, none on top of another (HC1):
                            each corner (x <= W/4 or >= 3W/4, y <= D/4 or
                            >= 3D/4, the defaults' corner) holds exactly one
                            magazine's centre; no two magazines overlapping
                            by more than 10% of either's footprint
  one candle a quarter of the way in from each end, the vase right in the
                            middle between them, all three in a straight line
                            (HC2):  one candle |x - W/4| <= 0.1, the other
                            |x - 3W/4| <= 0.1, the vase |x - W/2| <= 0.1, the
                            three centres' y within 0.08 of each other
  directly in front of the tray, between me and the tray; front and centre (HC3):
                            the vase's centre in front of the tray's front
                            edge (y < ymin(tray)) and within the tray's
                            x-range, |x(vase) - W/2| <= 0.25, the vase <= 10%
                            over the tray
  a pile:                   two magazines sharing >= 50% of a footprint
  2 piles of 2, side by side and touching, still in the back left (HC4):  the
                            magazines split into two piles; across the piles
                            no overlap above 10%, the smallest footprint gap
                            <= 0.05; the two piles level (centres' y within
                            0.1); every magazine's centre with x < W/2 and
                            y > D/2
  centred on the table's right half and still at the front (HC5):
                            |x(tray) - 3W/4| <= 0.12 and y(tray) <= D/3
  stagger them, one candle at least 30 cm further back than the other (HC6):
                            |y(candle 1) - y(candle 2)| >= 0.58
  right next to (HC7) / directly next to (HT3):  footprint gap <= 0.15;
                            "not any more with the face bottles" (HT3): the
                            serum's gap to the moisturiser and to the
                            cleanser each > 0.15
  right against the back edge, about in the middle (HC8):  ymax >= D - 0.05
                            and |x - W/2| <= 0.3
  nothing at all within 15 cm of that left end (HT1):  every footprint's
                            xmin >= 0.3
  at the right end of the table (HT2):  x > 2W/3 (the defaults' right end)
  the brush lie on the palette (HT4):  >= 45% of the brush's footprint over
                            the palette's (the 0.5-long brush is longer than
                            the palette, so its handle may stick out)
  a foot or more from the jewelry box (HT5):  footprint gap >= 0.6
  one on the left and one on the right, each the same distance out from the
                            middle of the mirror (HT6):  the box's and the
                            hairbrush's centres on opposite sides of the
                            mirror's centre, each at least 0.15 to its side,
                            their horizontal distances from it (|dx|) within
                            0.06 of each other
  huddle together, each one touching the other two (HT7):  the footprint gap
                            of every two of the three skincare bottles <=
                            0.03

The wishes:
  HD1  the glass at 45-75 degrees round the plate, within 0.8 of it
  HD2  as "the mirror image ..." above
  HD3  |x(plate) - W/3| <= 0.1, y(plate) < D/2, the rest within 0.8 of it
  HD4  ymin in [0.02, 0.09] for the fork, the knife and the spoon
  HD5  her napkin, fork, knife, spoon and glass each with gap <= 0.25 to her
       plate
  HD6  each glass's footprint >= 0.6 from every edge
  HD7  gap(glass, glass) <= 0.7; one within 0.8 of my plate, the other of hers
  HD8  as "her whole setting moved along ..." above
  HS1  reach(lamp) > reach of every other object
  HS2  x(laptop) >= 3W/4 and y(laptop) <= D/4
  HS3  |x(lamp) - x(monitor)| <= 0.15, y(lamp) < ymin(monitor), gap <= 0.15
  HS4  x(mug) < xmin(monitor), gap <= 0.15, y(mug) in the monitor's y-range
  HS5  ymin(laptop) - ymax(keyboard) in [0.25, 0.40], |dx| <= 0.15
  HS6  reach <= 1.35 for every object but the monitor
  HS7  >= 90% of the mouse over the laptop
  HS8  the lamp within 0.25 (x and y) of (2.728, 0.753), the mug within 0.25
       of (1.961, 1.4): each where the other was in the recorded default
  HC1  as "one magazine in each ..." above
  HC2  as "one candle a quarter of the way in ..." above
  HC3  as "directly in front of the tray ..." above; keys and remote >= 90% over
       the tray
  HC4  as "2 piles of 2 ..." above
  HC5  |x(tray) - 3W/4| <= 0.12, y(tray) <= D/3; keys and remote >= 90% over
       the tray
  HC6  |y(candle 1) - y(candle 2)| >= 0.58
  HC7  the keys <= 10% over the tray, gap(keys, vase) <= 0.15
  HC8  the remote <= 10% over the tray, ymax >= D - 0.05, |x - W/2| <= 0.3
  HT1  every footprint's xmin >= 0.3
  HT2  x(cleanser) > 2W/3
  HT3  gap(serum, hairbrush) <= 0.15; gap to moisturiser and cleanser > 0.15
  HT4  >= 45% of the makeup brush over the palette
  HT5  gap(watch, jewellery box) >= 0.6
  HT6  as "one on the left and one on the right ..." above
  HT7  gap <= 0.03 between every two of moisturiser, cleanser, serum
  HT8  x(box) < xmin(mirror), gap <= 0.15, y(box) in the mirror's y-range
"""

import itertools
import math

from family_defaults import DEFAULTS, DINING_ONE, DINING_TWO, DRESSING, STUDY, checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
SETTING_R = 0.8       # by a diner's plate: centres within this
CLOCK = (45.0, 75.0)  # HD1: "about two o'clock" (1:30 to 2:30)
ON = 0.9              # on / on top of / on the tray
OFF = 0.1             # off / not on
THIRD_TOL = 0.1       # HD3: plate's x within this of W/3
INCH = (0.02, 0.09)   # HD4: "one inch from the table's edge"
RIM10 = 0.25          # HD5: "within 10 cm of the plate's rim"
CM30_IN = 0.6         # HD6: "at least 30 cm in from every edge"
RULER = 0.7           # HD7: "no more than a ruler's length apart (30cm)"
MIDDLE = 0.1          # HD8: "my setting stays in the middle"
CLOSE = 0.15          # right next to / just beside / just below: gap <= CLOSE
CENTRED = 0.15        # HS3, HS5: centres' x within this
SLOT = (0.25, 0.40)   # HS5: "a slot of about 150 mm"
REACH60 = 1.35        # HS6: "within 60 cm of where I sit"
SWAP = 0.25           # HS8: within this (x and y) of the other's default centre
QUARTER_TOL = 0.1     # HC2: x within this of W/4, W/2, 3W/4
LINE = 0.08           # HC2: "in a straight line" (centres' y spread)
FRONT_CENTRE = 0.25   # HC3: the vase's |x - W/2|
PILE = 0.5            # a pile
TOUCH_PILES = 0.05    # HC4: "touching"
LEVEL = 0.1           # HC4: "side by side"
HALF_CENTRE = 0.12    # HC5: tray centred on the right half
STAGGER = 0.58        # HC6: "at least 30 cm further back"
AGAINST = 0.05        # right against the back edge
BACK_MIDDLE = 0.3     # HC8: "about in the middle"
CM15_END = 0.3        # HT1: "within 15 cm of that left end"
BRUSH_ON = 0.45       # HT4: the brush lying on the palette
FOOT = 0.6            # HT5: "a foot or more from the jewelry box"
SIDE = 0.15           # HT6: each at least this far to its side of the mirror's centre
SAME = 0.06           # HT6: "the same distance out"
TOUCH = 0.03          # HT7: touching

check = checker(CHECKS)  # registers each check below in CHECKS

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


def reach(s, n):
    sx, sy = seat(s)
    return math.hypot(s.x(n) - sx, s.y(n) - sy)


def dist(s, a, b):
    return math.hypot(s.x(a) - s.x(b), s.y(a) - s.y(b))


def mine_and_hers(s):
    """(my plate, her plate): the plate nearest the speaker's seat, and the other."""
    a, b = two(s, "serving_plate")
    me = min((a, b), key=lambda p: reach(s, p))
    return me, (b if me == a else a)


def hers(s, kind, her):
    """Of the two objects of `kind`, the one whose centre is nearer her plate."""
    a, b = two(s, kind)
    return min((a, b), key=lambda n: dist(s, n, her))


def clock(s, item, plate):
    """Clock position in degrees (12 o'clock = 0, 3 o'clock = 90) of item round plate, as the
    diner at that plate's edge sees it (a plate in the back half: the diner faces -y)."""
    dx, dy = s.x(item) - s.x(plate), s.y(item) - s.y(plate)
    if s.y(plate) >= s.D / 2:
        dx, dy = -dx, -dy
    return math.degrees(math.atan2(dx, dy)) % 360


def left_beside_level(s, a, b):
    """a's centre left of b's footprint, footprint gap <= CLOSE, a's centre y within b's
    y-range."""
    x0, _, y0, y1 = s.ext(b)
    return s.x(a) < x0 and s.gap(a, b) <= CLOSE and y0 <= s.y(a) <= y1


def overlap_share(s, a, b):
    """The larger of the two shares: how much of either footprint lies over the other."""
    return max(s.share(a, b), s.share(b, a))


def corner_of(s, n):
    """'front left' ... 'back right' when n's centre is in that corner, else None."""
    lr = "left" if s.x(n) <= s.W / 4 else "right" if s.x(n) >= 3 * s.W / 4 else None
    fb = "front" if s.y(n) <= s.D / 4 else "back" if s.y(n) >= 3 * s.D / 4 else None
    return f"{fb} {lr}" if lr and fb else None


def kept_with_plates(s, me, her):
    """Of each kind, one within SETTING_R of my plate and the other within SETTING_R of hers."""
    kept = {}
    for kind in KINDS:
        a, b = two(s, kind)
        kept[kind] = any(dist(s, x, me) <= SETTING_R and dist(s, y, her) <= SETTING_R
                         for x, y in ((a, b), (b, a)))
    return kept


def _f(v):
    return f"{v:.2f}"


# --- dining: one diner ---------------------------------------------------
@check("HD1", "the glass between 1:30 and 2:30 round the plate (45-75 degrees), within 0.8")
def _hd1(s):
    g, p = one(s, "glass"), one(s, "serving_plate")
    a = clock(s, g, p)
    d = dist(s, g, p)
    ok = CLOCK[0] <= a <= CLOCK[1] and d <= SETTING_R
    return ok, f"glass at {a:.0f} degrees ({a / 30:.1f} o'clock), {_f(d)} from the plate; " + s.xy(g, p)


@check("HD2", "knife, spoon, glass left of the plate, x(knife) > x(spoon) > x(glass); napkin "
              "and fork right of it, the fork on the napkin; all within 0.8")
def _hd2(s):
    p, n, f = one(s, "serving_plate"), one(s, "napkin"), one(s, "fork")
    k, sp, g = one(s, "knife"), one(s, "spoon"), one(s, "glass")
    x0, x1 = s.ext(p)[0], s.ext(p)[1]
    left = all(s.x(m) < x0 for m in (k, sp, g))
    order = s.x(k) > s.x(sp) > s.x(g)
    right = all(s.x(m) > x1 for m in (n, f))
    on = s.share(f, n)
    near = all(dist(s, m, p) <= SETTING_R for m in (n, f, k, sp, g))
    ok = left and order and right and on >= ON and near
    return ok, (f"knife/spoon/glass left {left}, in order outwards {order}; napkin and fork "
                f"right {right}, fork on the napkin {on:.0%}; near the plate {near}; "
                + s.xy(p, k, sp, g, n, f))


@check("HD3", "|x(plate) - W/3| <= 0.1, y(plate) < D/2, every other object within 0.8 of it")
def _hd3(s):
    need(s, DINING_ONE)
    p = one(s, "serving_plate")
    off = s.x(p) - s.W / 3
    far = [n for n in sorted(s.o) if n != p and dist(s, n, p) > SETTING_R]
    ok = abs(off) <= THIRD_TOL and s.y(p) < s.D / 2 and not far
    return ok, (f"plate {_f(off)} from the third mark; left behind: "
                + (", ".join(far) or "nothing") + "; " + s.xy(p))


@check("HD4", "ymin in [0.02, 0.09] for the fork, the knife and the spoon")
def _hd4(s):
    ns = [one(s, "fork"), one(s, "knife"), one(s, "spoon")]
    y0 = {n: s.ext(n)[2] for n in ns}
    ok = all(INCH[0] <= v <= INCH[1] for v in y0.values())
    return ok, "near ends " + ", ".join(f"{n} {_f(v)}" for n, v in y0.items())


# --- dining: two diners --------------------------------------------------
@check("HD5", "her napkin, fork, knife, spoon and glass each with footprint gap <= 0.25 to "
              "her plate")
def _hd5(s):
    need(s, DINING_TWO)
    _, her = mine_and_hers(s)
    g = {k: s.gap(hers(s, k, her), her) for k in KINDS}
    ok = all(v <= RIM10 for v in g.values())
    return ok, f"her plate {her}; gaps " + ", ".join(f"{k} {_f(v)}" for k, v in g.items())


@check("HD6", "each glass's footprint at least 0.6 from every edge")
def _hd6(s):
    out = {}
    for g in two(s, "glass"):
        x0, x1, y0, y1 = s.ext(g)
        out[g] = min(x0, s.W - x1, y0, s.D - y1)
    ok = all(v >= CM30_IN for v in out.values())
    return ok, "nearest edge " + ", ".join(f"{g} {_f(v)}" for g, v in out.items())


@check("HD7", "gap(glass, glass) <= 0.7; one within 0.8 of my plate, the other of hers")
def _hd7(s):
    me, her = mine_and_hers(s)
    a, b = two(s, "glass")
    gg = s.gap(a, b)
    by = any(dist(s, x, me) <= SETTING_R and dist(s, y, her) <= SETTING_R
             for x, y in ((a, b), (b, a)))
    return gg <= RULER and by, f"glasses {_f(gg)} apart, each by its plate {by}; " + s.xy(a, b, me, her)


@check("HD8", "her plate x < W/3, y > D/2; my plate |x - W/2| <= 0.1, y < D/2; of each kind "
              "one within 0.8 of my plate, the other within 0.8 of hers")
def _hd8(s):
    need(s, DINING_TWO)
    me, her = mine_and_hers(s)
    moved = s.x(her) < s.W / 3 and s.y(her) > s.D / 2
    stays = abs(s.x(me) - s.W / 2) <= MIDDLE and s.y(me) < s.D / 2
    kept = kept_with_plates(s, me, her)
    ok = moved and stays and all(kept.values())
    return ok, (f"her plate at the left end {moved}, mine in the middle {stays}; with their "
                "plates: " + ", ".join(f"{k} {v}" for k, v in kept.items()) + "; "
                + s.xy(me, her))


# --- study ---------------------------------------------------------------
@check("HS1", "reach(lamp) greater than every other object's reach")
def _hs1(s):
    need(s, STUDY)
    r = {n: reach(s, n) for n in sorted(s.o)}
    further = {n: v for n, v in r.items() if n != "lamp" and v >= r["lamp"]}
    return not further, (f"lamp {_f(r['lamp'])} from the seat; as far or further: "
                         + (", ".join(f"{n} {_f(v)}" for n, v in further.items()) or "nothing"))


@check("HS2", "x(laptop) >= 3W/4 and y(laptop) <= D/4")
def _hs2(s):
    ok = s.x("laptop") >= 3 * s.W / 4 and s.y("laptop") <= s.D / 4
    return ok, s.xy("laptop")


@check("HS3", "|x(lamp) - x(monitor)| <= 0.15, y(lamp) < ymin(monitor), gap <= 0.15")
def _hs3(s):
    dx = s.x("lamp") - s.x("monitor")
    front = s.y("lamp") < s.ext("monitor")[2]
    g = s.gap("lamp", "monitor")
    ok = abs(dx) <= CENTRED and front and g <= CLOSE
    return ok, (f"lamp {_f(dx)} off the monitor's middle, in front {front}, gap {_f(g)}; "
                + s.xy("lamp", "monitor"))


@check("HS4", "x(mug) < xmin(monitor), gap <= 0.15, y(mug) within the monitor's y-range")
def _hs4(s):
    ok = left_beside_level(s, "mug", "monitor")
    return ok, (f"gap {_f(s.gap('mug', 'monitor'))}, monitor x from {_f(s.ext('monitor')[0])}; "
                + s.xy("mug", "monitor"))


@check("HS5", "ymin(laptop) - ymax(keyboard) in [0.25, 0.40], |x(laptop) - x(keyboard)| <= 0.15")
def _hs5(s):
    slot = s.ext("laptop")[2] - s.ext("keyboard")[3]
    dx = s.x("laptop") - s.x("keyboard")
    ok = SLOT[0] <= slot <= SLOT[1] and abs(dx) <= CENTRED
    return ok, f"slot {_f(slot)}, laptop {_f(dx)} off the keyboard's middle; " + s.xy("keyboard", "laptop")


@check("HS6", "reach <= 1.35 for every object but the monitor")
def _hs6(s):
    need(s, STUDY)
    far = {n: reach(s, n) for n in sorted(s.o) if n != "monitor" and reach(s, n) > REACH60}
    return not far, "out of reach: " + (", ".join(f"{n} {_f(v)}" for n, v in far.items()) or "nothing")


@check("HS7", ">= 90% of the mouse's footprint over the laptop's")
def _hs7(s):
    sh = s.share("mouse", "laptop")
    return sh >= ON, f"mouse over the laptop {sh:.0%}; " + s.xy("mouse", "laptop")


@check("HS8", "the lamp within 0.25 (x and y) of the mug's default centre, the mug within 0.25 "
              "of the lamp's")
def _hs8(s):
    objs = DEFAULTS["study"][1]
    (mx, my, _), (lx, ly, _) = objs["mug"][0], objs["lamp"][0]
    lamp = abs(s.x("lamp") - mx) <= SWAP and abs(s.y("lamp") - my) <= SWAP
    mug = abs(s.x("mug") - lx) <= SWAP and abs(s.y("mug") - ly) <= SWAP
    return lamp and mug, (f"lamp where the mug was {lamp}, mug where the lamp was {mug}; "
                          + s.xy("lamp", "mug"))


# --- coffee --------------------------------------------------------------
@check("HC1", "each corner holds exactly one magazine's centre; no two magazines overlap by "
              "more than 10%")
def _hc1(s):
    ms = four(s, "magazine")
    where = {m: corner_of(s, m) for m in ms}
    corners = [c for c in where.values() if c]
    spread = len(corners) == 4 and len(set(corners)) == 4
    apart = all(overlap_share(s, a, b) <= OFF for a, b in itertools.combinations(ms, 2))
    return spread and apart, (f"one in each corner {spread}, none on another {apart}; "
                              + ", ".join(f"{m} {c}" for m, c in where.items()))


@check("HC2", "one candle |x - W/4| <= 0.1, the other |x - 3W/4| <= 0.1, the vase |x - W/2| "
              "<= 0.1, the three y within 0.08")
def _hc2(s):
    c1, c2 = two(s, "candle")
    ends = any(abs(s.x(a) - s.W / 4) <= QUARTER_TOL and abs(s.x(b) - 3 * s.W / 4) <= QUARTER_TOL
               for a, b in ((c1, c2), (c2, c1)))
    mid = abs(s.x("vase") - s.W / 2) <= QUARTER_TOL
    ys = [s.y(n) for n in (c1, c2, "vase")]
    line = max(ys) - min(ys) <= LINE
    return ends and mid and line, (f"candles at the quarter marks {ends}, vase in the middle "
                                   f"{mid}, in a line {line}; " + s.xy(c1, "vase", c2))


@check("HC3", "the vase's centre in front of the tray's front edge and within its x-range, "
              "|x - W/2| <= 0.25, <= 10% over the tray; keys and remote >= 90% over the tray")
def _hc3(s):
    v, t = "vase", "tray"
    x0, x1, y0, _ = s.ext(t)
    front = s.y(v) < y0 and x0 <= s.x(v) <= x1 and abs(s.x(v) - s.W / 2) <= FRONT_CENTRE
    off = s.share(v, t) <= OFF
    kept = {n: s.share(n, t) for n in ("keys", "remote_controller")}
    ok = front and off and all(x >= ON for x in kept.values())
    return ok, (f"vase in front of the tray {front}, off it {off}; on the tray: "
                + ", ".join(f"{n} {x:.0%}" for n, x in kept.items()) + "; " + s.xy(v, t))


@check("HC4", "two piles of two, not overlapping each other, smallest gap <= 0.05, level within "
              "0.1; every magazine x < W/2, y > D/2")
def _hc4(s):
    ms = four(s, "magazine")
    where = all(s.x(m) < s.W / 2 and s.y(m) > s.D / 2 for m in ms)
    a = ms[0]
    for b in ms[1:]:
        p1, p2 = [a, b], [m for m in ms if m not in (a, b)]
        piles = (overlap_share(s, *p1) >= PILE and overlap_share(s, *p2) >= PILE)
        cross = [(x, y) for x in p1 for y in p2]
        apart = all(overlap_share(s, x, y) <= OFF for x, y in cross)
        touch = min(s.gap(x, y) for x, y in cross) <= TOUCH_PILES
        level = abs(s.y(p1[0]) - s.y(p2[0])) <= LEVEL
        if piles and apart and touch and level and where:
            return True, f"piles {', '.join(p1)} and {', '.join(p2)} side by side, touching"
    return False, (f"no split into two touching, level piles; all back left {where}; "
                   + s.xy(*ms))


@check("HC5", "|x(tray) - 3W/4| <= 0.12, y(tray) <= D/3; keys and remote >= 90% over the tray")
def _hc5(s):
    t = "tray"
    placed = abs(s.x(t) - 3 * s.W / 4) <= HALF_CENTRE and s.y(t) <= s.D / 3
    kept = {n: s.share(n, t) for n in ("keys", "remote_controller")}
    ok = placed and all(x >= ON for x in kept.values())
    return ok, (f"tray centred on the right half at the front {placed}; on it: "
                + ", ".join(f"{n} {x:.0%}" for n, x in kept.items()) + "; " + s.xy(t))


@check("HC6", "|y(candle 1) - y(candle 2)| >= 0.58")
def _hc6(s):
    a, b = two(s, "candle")
    dy = abs(s.y(a) - s.y(b))
    return dy >= STAGGER, f"candles {_f(dy)} apart front to back; " + s.xy(a, b)


@check("HC7", "the keys <= 10% over the tray, gap(keys, vase) <= 0.15")
def _hc7(s):
    sh = s.share("keys", "tray")
    g = s.gap("keys", "vase")
    return sh <= OFF and g <= CLOSE, f"keys over the tray {sh:.0%}, gap to the vase {_f(g)}; " + s.xy("keys", "vase")


@check("HC8", "the remote <= 10% over the tray, ymax >= D - 0.05, |x - W/2| <= 0.3")
def _hc8(s):
    r = "remote_controller"
    sh = s.share(r, "tray")
    y1 = s.ext(r)[3]
    ok = sh <= OFF and y1 >= s.D - AGAINST and abs(s.x(r) - s.W / 2) <= BACK_MIDDLE
    return ok, f"remote over the tray {sh:.0%}, ymax {_f(y1)}; " + s.xy(r)


# --- dressing ------------------------------------------------------------
@check("HT1", "every footprint's xmin >= 0.3")
def _ht1(s):
    need(s, DRESSING)
    near = {n: s.ext(n)[0] for n in sorted(s.o) if s.ext(n)[0] < CM15_END}
    return not near, ("nearer than 0.3 to the left end: "
                      + (", ".join(f"{n} {_f(v)}" for n, v in near.items()) or "nothing"))


@check("HT2", "x(cleanser) > 2W/3")
def _ht2(s):
    return s.x("cleanser") > 2 * s.W / 3, s.xy("cleanser")


@check("HT3", "gap(serum, hairbrush) <= 0.15; gap(serum, moisturiser) and gap(serum, cleanser) "
              "> 0.15")
def _ht3(s):
    g = {n: s.gap("serum", n) for n in ("hairbrush", "moisturiser", "cleanser")}
    ok = g["hairbrush"] <= CLOSE and g["moisturiser"] > CLOSE and g["cleanser"] > CLOSE
    return ok, "serum gaps " + ", ".join(f"{n} {_f(v)}" for n, v in g.items())


@check("HT4", ">= 45% of the makeup brush's footprint over the palette's")
def _ht4(s):
    sh = s.share("makeup_brush", "palette")
    return sh >= BRUSH_ON, f"brush over the palette {sh:.0%}; " + s.xy("makeup_brush", "palette")


@check("HT5", "gap(watch, jewellery box) >= 0.6")
def _ht5(s):
    g = s.gap("watch", "jewellery_box")
    return g >= FOOT, f"gap {_f(g)}; " + s.xy("watch", "jewellery_box")


@check("HT6", "box and hairbrush on opposite sides of the mirror's centre, each >= 0.15 out, "
              "their |dx| within 0.06")
def _ht6(s):
    b, h, m = "jewellery_box", "hairbrush", "mirror"
    db, dh = s.x(b) - s.x(m), s.x(h) - s.x(m)
    sides = db * dh < 0 and abs(db) >= SIDE and abs(dh) >= SIDE
    same = abs(abs(db) - abs(dh)) <= SAME
    return sides and same, (f"box {_f(db)}, hairbrush {_f(dh)} from the mirror's middle; "
                            + s.xy(b, h, m))


@check("HT7", "gap <= 0.03 between every two of moisturiser, cleanser, serum")
def _ht7(s):
    ns = need(s, SKINCARE)
    g = {(a, b): s.gap(a, b) for a, b in itertools.combinations(ns, 2)}
    return all(v <= TOUCH for v in g.values()), ("gaps " + ", ".join(
        f"{a}-{b} {_f(v)}" for (a, b), v in g.items()))


@check("HT8", "x(box) < xmin(mirror), gap <= 0.15, y(box) within the mirror's y-range")
def _ht8(s):
    ok = left_beside_level(s, "jewellery_box", "mirror")
    return ok, (f"gap {_f(s.gap('jewellery_box', 'mirror'))}; "
                + s.xy("jewellery_box", "mirror"))
