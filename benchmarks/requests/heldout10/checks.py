"""One objective geometric check per request of the tenth held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.share, s.reach, s.names, s.xy``,
and ``s.o`` only for the names of the objects on the table.  The
word-predicates are defined HERE, below, so that this docstring is exactly
what is checked, whatever thresholds the runner or other sets use.  A check
needs every object its wish is about; one that is not in the layout fails
the check ("missing object ..."), never raises; the wishes about everything
on the table (FS3, FS6, FC5) need all of the family's default objects.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"me", "near to me", "in front of me" are the speaker's (with one diner the
speaker is that diner).  With two diners, "my" plate is the plate nearest
the speaker's seat (``s.reach``), the guest's ("her") plate the other one; a
diner's own left is as that diner sees it from their own edge (for a plate
in the front half -x, for a plate in the back half +x).  Positions are
object centres; extents are the axis-aligned footprint ``s.ext(n)`` = (xmin,
xmax, ymin, ymax); a gap is the shortest distance between two footprints
(``s.gap``, 0 when they touch or overlap).  No check needs an object to keep
its name's number: the guest's fork is whichever fork the wish's geometry
picks out, and so on.

Scale: the 3-unit table is taken as about 1.4 m, as heldout5 to heldout9, so
1 unit is about 47 cm, 10 cm about 0.21, an inch about 0.054, a foot about
0.65.  A distance the user states is converted at that scale and given some
slack in the layout's favour: "a gap of like 15cm" (0.32) is met by a gap
from 0.25 to 0.5; "a patch about 50cm x 50cm" (1.07 square) by an empty
0.95 x 0.95 square; "a hole about 8 cm across" (radius 0.09) by nothing
within 0.07 of the desk's centre point; "roughly one foot left of the
middle" (0.65) by 0.45 to 0.9; "at least 30 cm clear" (0.64) by a gap of
0.55 or more; "a good 40 cm away" (0.86) by a gap of 0.75 or more.

Words -> geometry (the tolerance a reasonable person would accept):
  the far side of the table (from a diner at the front):  y >= 2D/3
  the left end / the right end of the table:  x < W/3 / x > 2W/3
  the centre / middle of the table (FD7):  |x - W/2| <= W/4 and |y - D/2| <= D/6
                            (the kinds' and defaults' central)
  at a diner's edge (FD7):  y <= D/3 or y >= 2D/3
  right into a corner, pushed up against both edges / right to an edge /
                            right at the lip / flat against an edge:  the
                            footprint within 0.05 of that edge (of both)
  in the front left corner (FT5):  x <= W/4 and y <= D/4
  halfway back along an edge (FT1):  the centre's y within 0.2 of D/2
                            (dressing, D = 1.5)
  the middle of the front edge (FT4):  |x - W/2| <= 0.15 and the footprint
                            within 0.05 of the front edge
  A to the right of B (footprints), standing just to its right:  xmin(A) >=
                            xmax(B) - 0.05 (a 0.05 tolerance); "level with
                            B" adds: A's centre y within B's y-range
  A in front of B / A behind B / A just above B (footprints):  A's footprint
                            nearer to (farther from) the front edge than B's,
                            0.05 tolerance (ymax(A) <= ymin(B) + 0.05;
                            ymin(A) >= ymax(B) - 0.05), and their x-ranges
                            overlap (straight in front / behind); "above a
                            plate" is its far side, away from the diner
  just / right up against / close to / next to each other:  footprint gap
                            <= 0.15, on top of any relation named; snug
                            against (FT7):  gap <= 0.05
  on / sitting on / on the lid of:  >= 90% of the object's footprint
                            over the other's (the runner's ``share``); a
                            knife, fork or spoon resting on a 36 cm plate
                            (FD6): >= 50% of each piece
  not on / off:             <= 10% of the object's footprint over the other's
  a pile / still stacked / stay in the pile:  every two of its magazines
                            share >= 50% of a footprint
  by my plate / as usual (my own setting kept):  centre within 0.8 of my
                            plate's centre (the defaults' "within 0.8")
  the long side goes from the front to the back / the narrow end faces me:
                            the footprint deeper in y than wide in x
  even with / lines up with / edges flush:  the two footprint edges named
                            within 0.03 of each other
  nothing on it / anything over it / keep it clear:  no footprint overlapping
                            the region (by more than 0.01 in both x and y,
                            or for a point, no footprint within the radius)

The wishes:
  a gap of like 15cm between the spoon and the glass (FD1):  0.25 <=
                            gap(spoon, glass) <= 0.5
  the spoon laid over on the far side of the table, well away from me (FD2):
                            y(spoon) >= 2D/3
  the napkin just above the plate, on the side far from me; the fork alone on
                            the table at the left of the plate (FD3):  the
                            napkin behind the plate (footprints, x-overlap),
                            gap <= 0.15; the fork's centre left of the plate's
                            footprint (x < xmin(plate)); the fork <= 10% over
                            the napkin
  the top ends of knife, fork and spoon even with the top of the plate's rim
                            (FD4):  for each piece, its far end (ymax for a
                            plate in the front half, ymin in the back half)
                            within 0.03 of the plate's
  her fork aside at the left end of the table, not on her napkin; my own fork
                            as usual (FD5):  one fork with x < W/3 and <= 10%
                            over every napkin; the other fork within 0.8 of my
                            plate and on my (the diner's) left of it (centre
                            beyond the plate's by 0.15)
  her knife, fork and spoon sitting on her plate; mine laid out normal (FD6):
                            for each of fork, knife, spoon: one of the two
                            >= 50% over her plate, the other within 0.8 of my
                            plate and <= 10% over it
  the second serving plate smack in the centre, halfway between the two of us
                            (FD7):  one plate in the middle of the table
                            (above), the other at a diner's edge
  both spoons together at the right end, next to each other (FD8):  both
                            spoons x > 2W/3, gap between them <= 0.15
  the mug right into the front right corner, against both edges (FS1):
                            xmax(mug) >= W - 0.05 and ymin(mug) <= 0.05
  the lamp level with the laptop, standing just to its right (FS2):  the lamp
                            right of the laptop (footprints), its centre y
                            within the laptop's y-range, gap <= 0.15
  a patch about 50cm x 50cm in the front left corner with nothing on it
                            (FS3):  no footprint overlapping the square
                            [0, 0.95] x [0, 0.95] by more than 0.01 in both x
                            and y
  the laptop turned so its long side goes from the front to the back (FS4):
                            the laptop's footprint deeper than wide
  the keyboard right at the front edge of the desk (FS5):  ymin(keyboard) <=
                            0.05
  nothing over the hole (about 8 cm across) in the dead centre of the desk
                            (FS6):  every footprint at least 0.07 from the
                            point (W/2, D/2)
  the laptop's right side lined up with the keyboard's right end, one
                            straight above the other (FS7):  |xmax(laptop) -
                            xmax(keyboard)| <= 0.03; the laptop behind the
                            keyboard (footprints, x-overlap)
  monitor, laptop and keyboard shifted roughly one foot left of the middle,
                            one behind the other (FS8):  for each, W/2 - x in
                            [0.45, 0.9]; their x within 0.1 of each other;
                            y(keyboard) < y(laptop) < y(monitor)
  both candles at least 30 cm clear of the magazine pile (FC1):  the gap from
                            each candle to each magazine >= 0.55
  the keys just this side of the magazine stack, off the tray (FC2):  the keys
                            <= 10% over the tray; in front of every magazine
                            (footprints, x-overlap) with gap <= 0.15 to each
  the remote behind the vase, right up against it (FC3):  the remote behind
                            the vase (footprints, x-overlap), gap <= 0.15, and
                            <= 10% over the tray
  on the tray the remote in front, the keys behind it, both on the tray
                            (FC4):  keys and remote each >= 90% over the tray;
                            the remote in front of the keys (footprints,
                            x-overlap)
  the right half of the coffee table kept clear, everything on the left half
                            (FC5):  every footprint's xmax <= W/2 + 0.03
  the magazine pile moved along the back to sit right behind the vase, still
                            stacked (FC6):  the four magazines a pile; each
                            behind the vase (footprints, x-overlap) with gap
                            <= 0.15
  keys and remote both on the tray's right-hand side, its left part empty
                            (FC7):  keys and remote each >= 90% over the tray,
                            each with xmin >= x(tray) - 0.02
  the vase a good 40 cm away from the tray (FC8):  gap(vase, tray) >= 0.75
  the hairbrush halfway back along the right hand edge, lying flat against it
                            (FT1):  xmax(hairbrush) >= W - 0.05, |y - D/2| <=
                            0.2, its footprint deeper than wide (lying along
                            that edge)
  the middle-sized perfume at the left end, small and large ones right of the
                            mirror (FT2):  x(medium) < W/3; x(small) and
                            x(large) > xmax(mirror)
  the lipstick on the lid of the jewellery box (FT3):  >= 90% of the lipstick
                            over the box
  the watch right in front of me at the middle of the front edge (FT4):
                            |x(watch) - W/2| <= 0.15 and ymin(watch) <= 0.05
  the jewellery box turned so its narrow end faces me, kept in the front left
                            corner (FT5):  the box deeper than wide; x <= W/4,
                            y <= D/4
  the serum right in front of the cleanser, nearer me (FT6):  the serum in
                            front of the cleanser (footprints, x-overlap),
                            gap <= 0.15
  the palette right up to the mirror, snug against its front (FT7):  the
                            palette in front of the mirror (footprints,
                            x-overlap), gap <= 0.05
  the watch straight behind the jewellery box, close to it (FT8):  the watch
                            behind the box (footprints, x-overlap), gap <=
                            0.15
"""

import itertools
import math

from family_defaults import COFFEE, STUDY, checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of right of / in front of / behind
CLOSE = 0.15          # just / right up against / close to / next to: gap <= CLOSE
SNUG = 0.05           # FT7: snug against
FLUSH = 0.05          # right to / against an edge: the footprint within FLUSH of it
EVEN = 0.03           # even with / lines up with / flush: two edges within EVEN
ON = 0.9              # on / on the lid of
ON_PLATE = 0.5        # FD6: a piece of cutlery resting on a plate
OFF = 0.1             # not on / off
PILE = 0.5            # a pile / still stacked
SIDE_DX = 0.15        # FD5: a fork on the diner's left of the plate
SETTING_R = 0.8       # by my plate / my own setting kept
GAP15 = (0.25, 0.5)   # FD1: "a gap of like 15cm"
PATCH = 0.95          # FS3: "a patch about 50cm x 50cm"
INTRUDE = 0.01        # FS3: an overlap this thin with the patch is let through
HOLE = 0.07           # FS6: "a hole about 8 cm across": nothing this near the centre point
FOOT = (0.45, 0.9)    # FS8: "roughly one foot left of the middle"
COLUMN = 0.1          # FS8: one behind the other: centres' x within
CM30 = 0.55           # FC1: "at least 30 cm clear"
CM40 = 0.75           # FC8: "a good 40 cm away"
HALF_CLEAR = 0.03     # FC5: footprints' xmax at most W/2 + HALF_CLEAR
TRAY_HALF = 0.02      # FC7: xmin at least x(tray) - TRAY_HALF
HALFWAY = 0.2         # FT1: halfway back along the edge (D = 1.5)
MIDDLE_X = 0.15       # FT4: the middle of the front edge


check = checker(CHECKS)  # registers each check below in CHECKS


# --- word-predicates -----------------------------------------------------
def _y_overlap(s, a, b):
    _, _, ay0, ay1 = s.ext(a)
    _, _, by0, by1 = s.ext(b)
    return ay0 < by1 and by0 < ay1


def _x_overlap(s, a, b):
    ax0, ax1, _, _ = s.ext(a)
    bx0, bx1, _, _ = s.ext(b)
    return ax0 < bx1 and bx0 < ax1


def right_of(s, a, b):
    """a's footprint right of b's (0.05 tolerance)."""
    return s.ext(a)[0] >= s.ext(b)[1] - TOL


def level_with(s, a, b):
    """a's centre within b's y-range."""
    _, _, y0, y1 = s.ext(b)
    return y0 <= s.y(a) <= y1


def in_front_of(s, a, b):
    return s.ext(a)[3] <= s.ext(b)[2] + TOL and _x_overlap(s, a, b)


def behind(s, a, b):
    return s.ext(a)[2] >= s.ext(b)[3] - TOL and _x_overlap(s, a, b)


def deeper(s, n):
    """n's footprint deeper in y than wide in x."""
    x0, x1, y0, y1 = s.ext(n)
    return y1 - y0 > x1 - x0


def pile(s, ms):
    return all(max(s.share(a, b), s.share(b, a)) >= PILE
               for a, b in itertools.combinations(ms, 2))


def dist(s, a, b):
    return math.hypot(s.x(a) - s.x(b), s.y(a) - s.y(b))


def central(s, n):
    return abs(s.x(n) - s.W / 2) <= s.W / 4 and abs(s.y(n) - s.D / 2) <= s.D / 6


def at_a_diners_edge(s, n):
    return s.y(n) <= s.D / 3 or s.y(n) >= 2 * s.D / 3


def diner_left(s, item, plate):
    """item on the diner's left of plate (its centre beyond the plate's by SIDE_DX), as the
    diner at that plate's edge sees it."""
    dx = s.x(item) - s.x(plate)
    return dx <= -SIDE_DX if s.y(plate) < s.D / 2 else dx >= SIDE_DX


def point_gap(s, n, px, py):
    """Distance from the point (px, py) to n's footprint (0 when inside it)."""
    x0, x1, y0, y1 = s.ext(n)
    dx = max(x0 - px, 0.0, px - x1)
    dy = max(y0 - py, 0.0, py - y1)
    return math.hypot(dx, dy)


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


def mine_and_hers(s):
    """(my plate, her plate): the plate nearest the speaker's seat, and the other."""
    a, b = two(s, "serving_plate")
    me = min((a, b), key=s.reach)
    return me, (b if me == a else a)


def _f(v):
    return f"{v:.2f}"


# --- dining: one diner ---------------------------------------------------
@check("FD1", "0.25 <= gap(spoon, glass) <= 0.5")
def _fd1(s):
    sp, g = one(s, "spoon"), one(s, "glass")
    gg = s.gap(sp, g)
    return GAP15[0] <= gg <= GAP15[1], f"gap {_f(gg)}; " + s.xy(sp, g)


@check("FD2", "the spoon's y >= 2D/3 (the far side of the table)")
def _fd2(s):
    sp = one(s, "spoon")
    return s.y(sp) >= 2 * s.D / 3, s.xy(sp)


@check("FD3", "the napkin behind the plate (footprints, x-overlap), gap <= 0.15; the fork's "
              "centre left of the plate's footprint and <= 10% over the napkin")
def _fd3(s):
    n, p, f = one(s, "napkin"), one(s, "serving_plate"), one(s, "fork")
    b = behind(s, n, p)
    g = s.gap(n, p)
    left = s.x(f) < s.ext(p)[0]
    sh = s.share(f, n)
    ok = b and g <= CLOSE and left and sh <= OFF
    return ok, (f"napkin behind {b}, gap {_f(g)}; fork left of the plate {left}, over the "
                f"napkin {sh:.0%}; " + s.xy(p, n, f))


@check("FD4", "the far ends of fork, knife and spoon each within 0.03 of the plate's far "
              "edge")
def _fd4(s):
    p = one(s, "serving_plate")
    far = 3 if s.y(p) < s.D / 2 else 2
    top = s.ext(p)[far]
    off = {c: abs(s.ext(one(s, c))[far] - top) for c in ("fork", "knife", "spoon")}
    ok = all(v <= EVEN for v in off.values())
    return ok, (f"plate's far edge {_f(top)}; off it: "
                + ", ".join(f"{c} {_f(v)}" for c, v in off.items()))


# --- dining: two diners --------------------------------------------------
@check("FD5", "one fork x < W/3 and <= 10% over every napkin; the other within 0.8 of my "
              "plate, on my left of it")
def _fd5(s):
    me, _ = mine_and_hers(s)
    forks, napkins = two(s, "fork"), two(s, "napkin")
    for a, b in itertools.permutations(forks):
        aside = s.x(a) < s.W / 3 and all(s.share(a, n) <= OFF for n in napkins)
        usual = dist(s, b, me) <= SETTING_R and diner_left(s, b, me)
        if aside and usual:
            return True, f"{a} aside at the left end, {b} by my plate {me}; " + s.xy(a, b, me)
    return False, ("no fork aside at the left end off the napkins with the other by my plate "
                   f"{me}; " + s.xy(*forks, *napkins))


@check("FD6", "for each of fork, knife, spoon: one >= 50% over her plate, the other within 0.8 "
              "of my plate and <= 10% over it")
def _fd6(s):
    me, her = mine_and_hers(s)
    ok, out = True, []
    for kind in ("fork", "knife", "spoon"):
        a, b = two(s, kind)
        good = any(s.share(x, her) >= ON_PLATE and dist(s, y, me) <= SETTING_R
                   and s.share(y, me) <= OFF for x, y in ((a, b), (b, a)))
        ok = ok and good
        out.append(f"{kind}: {a} on hers {s.share(a, her):.0%}, {b} on hers "
                   f"{s.share(b, her):.0%} ({good})")
    return ok, f"my plate {me}, hers {her}; " + "; ".join(out)


@check("FD7", "one plate in the middle (|x - W/2| <= W/4, |y - D/2| <= D/6), the other at a "
              "diner's edge (y <= D/3 or >= 2D/3)")
def _fd7(s):
    a, b = two(s, "serving_plate")
    ok = any(central(s, p) and at_a_diners_edge(s, q) for p, q in ((a, b), (b, a)))
    return ok, s.xy(a, b)


@check("FD8", "both spoons x > 2W/3, gap between them <= 0.15")
def _fd8(s):
    a, b = two(s, "spoon")
    end = s.x(a) > 2 * s.W / 3 and s.x(b) > 2 * s.W / 3
    g = s.gap(a, b)
    return end and g <= CLOSE, f"both at the right end {end}, gap {_f(g)}; " + s.xy(a, b)


# --- study ---------------------------------------------------------------
@check("FS1", "xmax(mug) >= W - 0.05 and ymin(mug) <= 0.05")
def _fs1(s):
    x0, x1, y0, y1 = s.ext("mug")
    ok = x1 >= s.W - FLUSH and y0 <= FLUSH
    return ok, f"mug xmax {_f(x1)}, ymin {_f(y0)}; " + s.xy("mug")


@check("FS2", "the lamp right of the laptop (footprints), its centre y within the laptop's "
              "y-range, gap <= 0.15")
def _fs2(s):
    r = right_of(s, "lamp", "laptop")
    lv = level_with(s, "lamp", "laptop")
    g = s.gap("lamp", "laptop")
    return r and lv and g <= CLOSE, (f"right {r}, level {lv}, gap {_f(g)}; "
                                     + s.xy("lamp", "laptop"))


@check("FS3", "no footprint overlapping [0, 0.95] x [0, 0.95] by > 0.01 in both x and y")
def _fs3(s):
    need(s, STUDY)
    bad = []
    for n in sorted(s.o):
        x0, x1, y0, y1 = s.ext(n)
        if min(x1, PATCH) - max(x0, 0.0) > INTRUDE and min(y1, PATCH) - max(y0, 0.0) > INTRUDE:
            bad.append(n)
    return not bad, "in the front left patch: " + (", ".join(bad) or "nothing")


@check("FS4", "the laptop's footprint deeper in y than wide in x")
def _fs4(s):
    x0, x1, y0, y1 = s.ext("laptop")
    return deeper(s, "laptop"), f"laptop {_f(x1 - x0)} wide, {_f(y1 - y0)} deep; " + s.xy("laptop")


@check("FS5", "ymin(keyboard) <= 0.05")
def _fs5(s):
    y0 = s.ext("keyboard")[2]
    return y0 <= FLUSH, f"keyboard ymin {_f(y0)}; " + s.xy("keyboard")


@check("FS6", "every footprint at least 0.07 from (W/2, D/2)")
def _fs6(s):
    need(s, STUDY)
    cx, cy = s.W / 2, s.D / 2
    near = {n: point_gap(s, n, cx, cy) for n in sorted(s.o)}
    bad = {n: v for n, v in near.items() if v < HOLE}
    return not bad, ("nearer than 0.07 to the centre: "
                     + (", ".join(f"{n} {_f(v)}" for n, v in bad.items()) or "nothing"))


@check("FS7", "|xmax(laptop) - xmax(keyboard)| <= 0.03; the laptop behind the keyboard "
              "(footprints, x-overlap)")
def _fs7(s):
    d = abs(s.ext("laptop")[1] - s.ext("keyboard")[1])
    b = behind(s, "laptop", "keyboard")
    return d <= EVEN and b, (f"right ends {_f(d)} apart, laptop behind the keyboard {b}; "
                             + s.xy("laptop", "keyboard"))


@check("FS8", "monitor, laptop, keyboard each with W/2 - x in [0.45, 0.9], their x within 0.1, "
              "y(keyboard) < y(laptop) < y(monitor)")
def _fs8(s):
    ns = ("monitor", "laptop", "keyboard")
    off = {n: s.W / 2 - s.x(n) for n in ns}
    shifted = all(FOOT[0] <= v <= FOOT[1] for v in off.values())
    xs = [s.x(n) for n in ns]
    column = max(xs) - min(xs) <= COLUMN
    order = s.y("keyboard") < s.y("laptop") < s.y("monitor")
    ok = shifted and column and order
    return ok, ("left of the middle by " + ", ".join(f"{n} {_f(v)}" for n, v in off.items())
                + f"; one column {column}, front-to-back order {order}")


# --- coffee --------------------------------------------------------------
@check("FC1", "the gap from each candle to each magazine >= 0.55")
def _fc1(s):
    cs, ms = two(s, "candle"), four(s, "magazine")
    g = min(s.gap(c, m) for c in cs for m in ms)
    return g >= CM30, f"smallest candle-magazine gap {_f(g)}; " + s.xy(*cs, ms[0])


@check("FC2", "the keys <= 10% over the tray; in front of every magazine (footprints, "
              "x-overlap), gap <= 0.15 to each")
def _fc2(s):
    ms = four(s, "magazine")
    sh = s.share("keys", "tray")
    f = all(in_front_of(s, "keys", m) for m in ms)
    g = max(s.gap("keys", m) for m in ms)
    ok = sh <= OFF and f and g <= CLOSE
    return ok, (f"keys over the tray {sh:.0%}, in front of the stack {f}, largest gap {_f(g)}; "
                + s.xy("keys", ms[0]))


@check("FC3", "the remote behind the vase (footprints, x-overlap), gap <= 0.15, <= 10% over "
              "the tray")
def _fc3(s):
    r = "remote_controller"
    b = behind(s, r, "vase")
    g = s.gap(r, "vase")
    sh = s.share(r, "tray")
    ok = b and g <= CLOSE and sh <= OFF
    return ok, f"behind {b}, gap {_f(g)}, over the tray {sh:.0%}; " + s.xy(r, "vase")


@check("FC4", "keys and remote each >= 90% over the tray; the remote in front of the keys "
              "(footprints, x-overlap)")
def _fc4(s):
    k, r = "keys", "remote_controller"
    on = s.share(k, "tray") >= ON and s.share(r, "tray") >= ON
    f = in_front_of(s, r, k)
    return on and f, (f"on the tray: keys {s.share(k, 'tray'):.0%}, remote "
                      f"{s.share(r, 'tray'):.0%}; remote in front of the keys {f}; "
                      + s.xy(k, r))


@check("FC5", "every footprint's xmax <= W/2 + 0.03")
def _fc5(s):
    need(s, COFFEE)
    lim = s.W / 2 + HALF_CLEAR
    bad = {n: s.ext(n)[1] for n in sorted(s.o) if s.ext(n)[1] > lim}
    return not bad, ("reaching into the right half: "
                     + (", ".join(f"{n} to x {_f(v)}" for n, v in bad.items()) or "nothing"))


@check("FC6", "the four magazines a pile; each behind the vase (footprints, x-overlap), gap "
              "<= 0.15")
def _fc6(s):
    ms = four(s, "magazine")
    p = pile(s, ms)
    b = all(behind(s, m, "vase") for m in ms)
    g = max(s.gap(m, "vase") for m in ms)
    return p and b and g <= CLOSE, (f"stacked {p}, behind the vase {b}, largest gap {_f(g)}; "
                                    + s.xy("vase", ms[0]))


@check("FC7", "keys and remote each >= 90% over the tray, each with xmin >= x(tray) - 0.02")
def _fc7(s):
    k, r, t = "keys", "remote_controller", "tray"
    on = s.share(k, t) >= ON and s.share(r, t) >= ON
    lim = s.x(t) - TRAY_HALF
    right = s.ext(k)[0] >= lim and s.ext(r)[0] >= lim
    return on and right, (f"on the tray {on}; xmin keys {_f(s.ext(k)[0])}, remote "
                          f"{_f(s.ext(r)[0])} vs the tray's middle {_f(s.x(t))}")


@check("FC8", "gap(vase, tray) >= 0.75")
def _fc8(s):
    g = s.gap("vase", "tray")
    return g >= CM40, f"gap {_f(g)}; " + s.xy("vase", "tray")


# --- dressing ------------------------------------------------------------
@check("FT1", "xmax(hairbrush) >= W - 0.05, |y - D/2| <= 0.2, its footprint deeper than wide")
def _ft1(s):
    h = "hairbrush"
    x1 = s.ext(h)[1]
    dy = abs(s.y(h) - s.D / 2)
    along = deeper(s, h)
    ok = x1 >= s.W - FLUSH and dy <= HALFWAY and along
    return ok, f"xmax {_f(x1)}, {_f(dy)} off halfway, along the edge {along}; " + s.xy(h)


@check("FT2", "x(medium perfume) < W/3; x(small), x(large) > xmax(mirror)")
def _ft2(s):
    x1 = s.ext("mirror")[1]
    med = s.x("perfume_medium") < s.W / 3
    rest = s.x("perfume_small") > x1 and s.x("perfume_large") > x1
    return med and rest, (f"medium at the left end {med}, small and large right of the mirror "
                          f"{rest}; " + s.xy("perfume_small", "perfume_medium", "perfume_large"))


@check("FT3", ">= 90% of the lipstick over the jewellery box")
def _ft3(s):
    sh = s.share("lipstick", "jewellery_box")
    return sh >= ON, f"lipstick over the box {sh:.0%}; " + s.xy("lipstick", "jewellery_box")


@check("FT4", "|x(watch) - W/2| <= 0.15 and ymin(watch) <= 0.05")
def _ft4(s):
    dx = abs(s.x("watch") - s.W / 2)
    y0 = s.ext("watch")[2]
    return dx <= MIDDLE_X and y0 <= FLUSH, f"{_f(dx)} off the middle, ymin {_f(y0)}; " + s.xy("watch")


@check("FT5", "the jewellery box deeper than wide; x <= W/4, y <= D/4")
def _ft5(s):
    b = "jewellery_box"
    d = deeper(s, b)
    corner = s.x(b) <= s.W / 4 and s.y(b) <= s.D / 4
    return d and corner, f"narrow end to me {d}, in the front left corner {corner}; " + s.xy(b)


@check("FT6", "the serum in front of the cleanser (footprints, x-overlap), gap <= 0.15")
def _ft6(s):
    f = in_front_of(s, "serum", "cleanser")
    g = s.gap("serum", "cleanser")
    return f and g <= CLOSE, f"in front {f}, gap {_f(g)}; " + s.xy("serum", "cleanser")


@check("FT7", "the palette in front of the mirror (footprints, x-overlap), gap <= 0.05")
def _ft7(s):
    f = in_front_of(s, "palette", "mirror")
    g = s.gap("palette", "mirror")
    return f and g <= SNUG, f"in front {f}, gap {_f(g)}; " + s.xy("palette", "mirror")


@check("FT8", "the watch behind the jewellery box (footprints, x-overlap), gap <= 0.15")
def _ft8(s):
    b = behind(s, "watch", "jewellery_box")
    g = s.gap("watch", "jewellery_box")
    return b and g <= CLOSE, f"behind {b}, gap {_f(g)}; " + s.xy("watch", "jewellery_box")
