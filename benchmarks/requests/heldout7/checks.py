"""One objective geometric check per request of the seventh held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.share, s.reach, s.names, s.xy``,
and ``s.o`` only for the names of the objects on the table.  The
word-predicates are defined HERE, below, so that this docstring is exactly
what is checked, whatever thresholds the runner or other sets use.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"me", "my edge" and "my side" are the speaker's (with one diner the speaker is
that diner).  Positions are object centres; extents are the axis-aligned
footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax); a gap is the shortest
distance between two footprints (``s.gap``, 0 when they touch).

Scale: the 3-unit table is taken as about 1.4 m, as heldout5 and heldout6,
so 1 unit is about 47 cm, 10 cm about 0.21, an inch about 0.054, a foot about
0.65.  A hand's width (about 9 cm) is about 0.2, a finger's width (about
2 cm) about 0.04.  A distance the user states is converted at that scale and
given about 20-25 % slack in the layout's favour: "at least half a metre"
(1.07) is met from 0.85, "no more than a foot and a half" (0.98) up to 1.18,
"about 4 inches" (0.22) anywhere from 0.14 to 0.45 (about: neither half nor
double), "at least 30 centimetres" (0.64) from 0.5, "within 2 feet" (1.3) up
to 1.55, "a good 15 cm" (0.32) from 0.25, "no more than a hand's width" (0.2)
up to 0.25, "within 2 fingers" (0.08) up to 0.11, "within a foot of that
edge" (0.65) up to 0.8, "maximum 25 centimetre" (0.54) up to 0.66.

Words -> geometry (the tolerance a reasonable person would accept):
  left end / right end:     x < W/3  /  x > 2W/3   (the outer third)
  at the front / at the back:  y < D/3  /  y > 2D/3
  the middle (of the table):  |x - W/2| <= W/4 and |y - D/2| <= D/6 (the
                            runner's and kinds' "central")
  A left of B / A right of B:  A's footprint lies left (right) of B's, 0.05
                            tolerance (xmax(A) <= xmin(B) + 0.05), and the
                            two are level: their y-ranges overlap
  A in front of B / A behind B:  A's footprint lies nearer to (farther from)
                            the front edge than B's, 0.05 tolerance, and
                            their x-ranges overlap (straight in front/behind)
  beside / next to / alongside / right by:  footprint gap <= 0.2, on top of
                            any relation named
  on / standing on / on top of:  >= 90% of the object's footprint over the
                            other's (BD3: >= 60%, as a 9 cm glass cannot lie
                            90% on a 7 cm wide napkin)
  a diner's left / right (BD4, BD6):  as that diner sees it: for a plate in
                            the front half the diner faces +y (right = +x),
                            for one in the back half the diner faces -y
                            (right = -x); "my" / "the guest's" plate: the
                            plate nearest / not nearest the speaker's seat;
                            a diner's fork / knife: the one nearest their
                            plate
  the spoon closer to the plate than the knife, both on my right (BD1):  the
                            spoon's and the knife's centres right of the
                            plate's (x > plate x + 0.15) and gap(spoon, plate)
                            < gap(knife, plate)
  the glass at least half a metre in from my edge (BD2):  the glass's
                            footprint ymin >= 0.85
  the napkin as a coaster, the glass standing on it (BD3):  >= 60% of the
                            glass's footprint over the napkin's
  my place on the far side, facing the kitchen (BD4):  the plate at the back
                            edge (ymax >= D - 0.25); fork on that diner's
                            left and knife on that diner's right (above);
                            the napkin, fork, knife, spoon and glass each in
                            the back half (y > D/2) and within 0.9 of the
                            plate: the whole setting laid for a diner there
  side by side along my side of the table, not across (BD5):  both plates at
                            the front (y < D/3), their centres >= 0.6 apart
                            (one place each, side by side), and every object
                            in the front half (y < D/2): neither setting
                            left across the table
  the guest's fork at her right hand, knife at her left, mine as normal
                            (BD6):  the guest's fork on the guest's right and
                            her knife on her left, each within 0.8 of her
                            plate; my fork on my left, my knife on my right
  our two glasses directly across the table from each other (BD7):  the
                            glasses' centres' x within 0.15, one in the
                            front half and one in the back half
  stack both plates in front of me (BD8):  one plate with >= 80% of its
                            footprint over the other's; the stack (the two
                            centres' mean) in front of me: y < D/3 and
                            |x - W/2| <= W/6
  the screen no more than a foot and a half from the front of the desk
                            (BS1):  the monitor's footprint ymin (its front)
                            <= 1.18
  the lamp directly behind the laptop, centred on it (BS2):  lamp behind the
                            laptop (above), gap <= 0.25, centres' x within
                            0.15
  the laptop right back, touching the monitor, a clear patch between it and
                            the keyboard (BS3):  laptop in front of the
                            monitor (above) with gap <= 0.1 ("touching", a
                            few cm forgiven), and gap(laptop, keyboard) >=
                            0.3 (about 14 cm, a notepad's patch)
  the keyboard about 4 inches left of the screen's centre, so the mouse
                            gets more room (BS4):  x(monitor) - x(keyboard)
                            in [0.14, 0.45]; the mouse still right of the
                            keyboard (footprints, level) with a gap >= 0.12
                            (more than the default's 0.08)
  the laptop to the front, next to the keyboard on its left, in one line
                            (BS5):  laptop left of the keyboard (footprints,
                            level: the "one line"), gap <= 0.25, the
                            laptop's centre at the front (y < D/3)
  the mug right beside the lamp (BS6):  gap <= 0.2
  right-hand end: mouse, then mug, then lamp, one behind the other in a
                            straight line from the front (BS7):  all three
                            centres at the right end (x > 2W/3), their x
                            within 0.2 of each other (max - min), and mouse,
                            mug, lamp in that order from the front, each
                            behind the one before (above)
  the mug at least 30 centimetres clear of the mouse (BS8):  gap >= 0.5
  fan the magazines out, still as one heap, a strip of each cover showing
                            (BC1):  every two magazines' centres >= 0.1
                            apart (about 5 cm of each cover shows), and the
                            four still one heap: linking two magazines when
                            one has >= 25% of its footprint over the other,
                            all four are linked together
  one candle on the tray's left, one on its right, no more than a hand's
                            width from it, the vase left in the middle
                            (BC2):  one candle left of the tray and the other
                            right of it (footprints, level), each with gap
                            <= 0.25; the vase in the middle (above)
  the vase on the tray (BC3):  >= 90% of the vase over the tray
  keep the pile within 2 feet of me (BC4):  every magazine's centre <= 1.55
                            from the speaker's seat (W/2, 0), and still a
                            pile: every two magazines share >= 50% of a
                            footprint
  the remote on top of the magazine pile (BC5):  >= 90% of the remote over
                            some magazine's footprint
  the tray a good 15 cm in from the front edge (BC6):  tray's ymin >= 0.25
  the remote on the left side of the keys, both still on the tray (BC7):
                            remote left of the keys (footprints, level), and
                            >= 90% of each over the tray
  the vase right in front of the pile, hiding it (BC8):  the vase in front of
                            every magazine (above), its centre's x within
                            every magazine's x-range (it stands before the
                            pile, not off to a side), gap to the pile <= 0.25
  the perfumes the other way round: biggest right beside the mirror, then
                            the medium, the little one furthest out (BT1):
                            all three on the same side of the mirror's centre,
                            their distance from the mirror's centre growing
                            large < medium < small, and the large one beside
                            the mirror (gap <= 0.2)
  the palette just in front of the moisturiser, cleanser and serum, not in
                            the middle (BT2):  the palette in front of at
                            least one of the three (above) with gap <= 0.25,
                            and its centre out of the middle third (x < W/3
                            or x > 2W/3)
  the watch within 2 fingers of the hairbrush (BT3):  gap <= 0.11
  the jewellery box on the palette's right, right alongside (BT4):  box right
                            of the palette (footprints, level), gap <= 0.2
  the cleanser right next to the jewellery box (BT5):  gap <= 0.2
  the perfumes within a foot of the right-hand edge (BT6):  every perfume's
                            footprint xmin >= W - 0.8
  moisturiser, cleanser and serum maximum 25 centimetre from the front edge
                            (BT7):  each centre's y <= 0.66
  the hairbrush turned to lie along the front edge (BT8):  its footprint wider
                            (x) than deep (y), and its ymin <= 0.2 (along the
                            front edge)
Whose object (dining): with one diner the names end in _1; with two, the
checks are about both settings at once (both plates, both glasses, all
objects), or about "my" and "the guest's" plate as defined above.
"""

import itertools
import math

from family_defaults import checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / in_front_of / behind
NEXT_TO = 0.2         # beside / next to / alongside: gap <= NEXT_TO
ON = 0.9              # on / on top of
COASTER = 0.6         # BD3: the glass on the napkin
SIDE_DX = 0.15        # BD1: right of the plate, centre beyond x + 0.15
TODDLER = 0.85        # BD2: "at least half a metre in from my edge"
FAR_EDGE = 0.25       # BD4: the plate at the back edge
SETTING = 0.9         # BD4: a piece of the setting within this of its plate
APART = 0.6           # BD5: two places side by side
OWN = 0.8             # BD6: a diner's fork / knife within this of the plate
ACROSS = 0.15         # BD7: "directly across", x within
STACK = 0.8           # BD8: one plate over the other
SCREEN = 1.18         # BS1: "no more than a foot and a half"
CENTRED = 0.15        # BS2: centred on it
TOUCH = 0.1           # BS3: "touching"
PATCH = 0.3           # BS3: "a decent clear patch"
INCHES4 = (0.14, 0.45)  # BS4: "about 4 inches"
ROOM = 0.12           # BS4: "more room" for the mouse
LINE = 0.2            # BS7: x spread of the line
CLEAR30 = 0.5         # BS8: "at least 30 centimetres"
STAGGER = 0.1         # BC1: each cover's strip
HEAP = 0.25           # BC1: still one heap
HANDW = 0.25          # BC2: "no more than a hand's width"
FEET2 = 1.55          # BC4: "within 2 feet of me"
PILE = 0.5            # BC4: still a pile
KNEES = 0.25          # BC6: "a good 15 cm in"
HIDE = 0.25           # BC8: right in front of the pile
FINGERS2 = 0.11       # BT3: "within 2 fingers"
FOOT_EDGE = 0.8       # BT6: "within a foot of that edge"
CM25 = 0.66           # BT7: "maximum 25 centimetre"
ALONG = 0.2           # BT8: "along the front edge"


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


def on(s, a, b, share=ON):
    return s.share(a, b) >= share


def width(s, n):
    x0, x1, _, _ = s.ext(n)
    return x1 - x0


def depth(s, n):
    _, _, y0, y1 = s.ext(n)
    return y1 - y0


def dist(s, a, b):
    return math.hypot(s.x(a) - s.x(b), s.y(a) - s.y(b))


def diner_side(s, item, plate):
    """'left' / 'right' of item beside plate, as the diner at that plate sees it."""
    dx = s.x(item) - s.x(plate)
    if s.y(plate) >= s.D / 2:  # a diner at the back edge faces the front
        dx = -dx
    return "right" if dx > 0 else "left"


def nearest(s, n, cands):
    return min(cands, key=lambda c: dist(s, n, c))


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


# --- dining: one diner ---------------------------------------------------
@check("BD1", "spoon and knife both right of the plate (centre x > plate x + 0.15), "
              "the spoon's gap to the plate smaller than the knife's")
def _bd1(s):
    p, sp, k = one(s, "serving_plate"), one(s, "spoon"), one(s, "knife")
    right = all(s.x(n) > s.x(p) + SIDE_DX for n in (sp, k))
    gs, gk = s.gap(sp, p), s.gap(k, p)
    return right and gs < gk, (f"both right {right}, gap spoon {_f(gs)} knife "
                               f"{_f(gk)}; " + s.xy(p, sp, k))


@check("BD2", "the glass's footprint ymin >= 0.85 (half a metre in from the front)")
def _bd2(s):
    g = one(s, "glass")
    y0 = s.ext(g)[2]
    return y0 >= TODDLER, f"glass ymin {_f(y0)}; " + s.xy(g)


@check("BD3", ">= 60% of the glass's footprint over the napkin's")
def _bd3(s):
    g, n = one(s, "glass"), one(s, "napkin")
    sh = s.share(g, n)
    return sh >= COASTER, f"glass over the napkin {sh:.0%}; " + s.xy(g, n)


@check("BD4", "plate at the back edge (ymax >= D - 0.25), fork on that diner's left, "
              "knife on their right, every piece in the back half within 0.9 of the plate")
def _bd4(s):
    p = one(s, "serving_plate")
    rest = [one(s, k) for k in ("napkin", "fork", "knife", "spoon", "glass")]
    f, k = rest[1], rest[2]
    back = s.ext(p)[3] >= s.D - FAR_EDGE
    sides = diner_side(s, f, p) == "left" and diner_side(s, k, p) == "right"
    loose = [n for n in rest if not (s.y(n) > s.D / 2 and dist(s, n, p) <= SETTING)]
    ok = back and sides and not loose
    return ok, (f"plate ymax {_f(s.ext(p)[3])}, fork on the diner's "
                f"{diner_side(s, f, p)}, knife on the diner's {diner_side(s, k, p)}, "
                f"not with the plate: {loose or 'none'}; " + s.xy(p, *rest))


# --- dining: two diners --------------------------------------------------
@check("BD5", "both plates at the front (y < D/3), centres >= 0.6 apart, every "
              "object in the front half (y < D/2)")
def _bd5(s):
    a, b = two(s, "serving_plate")
    front = at_front(s, a) and at_front(s, b)
    d = dist(s, a, b)
    across = [n for n in sorted(s.o) if s.y(n) >= s.D / 2]
    ok = front and d >= APART and not across
    return ok, (f"plates at the front {front}, {_f(d)} apart, in the back half: "
                f"{across or 'none'}; " + s.xy(a, b))


@check("BD6", "guest's fork (nearest her plate) on her right, her knife on her left, "
              "each within 0.8 of her plate; my fork on my left, my knife on my right")
def _bd6(s):
    plates = list(two(s, "serving_plate"))
    forks, knives = s.names("fork"), s.names("knife")
    if len(forks) < 2 or len(knives) < 2:
        raise KeyError("two forks and two knives")
    me = min(plates, key=s.reach)
    guest = [p for p in plates if p != me][0]
    gf, gk = nearest(s, guest, forks), nearest(s, guest, knives)
    mf, mk = nearest(s, me, forks), nearest(s, me, knives)
    guest_ok = (diner_side(s, gf, guest) == "right" and diner_side(s, gk, guest) == "left"
                and dist(s, gf, guest) <= OWN and dist(s, gk, guest) <= OWN)
    mine_ok = diner_side(s, mf, me) == "left" and diner_side(s, mk, me) == "right"
    return guest_ok and mine_ok, (
        f"guest {guest}: fork {gf} on her {diner_side(s, gf, guest)}, knife {gk} on her "
        f"{diner_side(s, gk, guest)}; me {me}: fork on my {diner_side(s, mf, me)}, knife "
        f"on my {diner_side(s, mk, me)}; " + s.xy(guest, gf, gk))


@check("BD7", "the glasses' x within 0.15, one in the front half and one in the back half")
def _bd7(s):
    a, b = two(s, "glass")
    dx = abs(s.x(a) - s.x(b))
    halves = (s.y(a) < s.D / 2) != (s.y(b) < s.D / 2)
    return dx <= ACROSS and halves, f"x apart {_f(dx)}, one each side {halves}; " + s.xy(a, b)


@check("BD8", "one plate >= 80% over the other, the stack at the front middle "
              "(mean y < D/3, |mean x - W/2| <= W/6)")
def _bd8(s):
    a, b = two(s, "serving_plate")
    sh = max(s.share(a, b), s.share(b, a))
    mx, my = (s.x(a) + s.x(b)) / 2, (s.y(a) + s.y(b)) / 2
    here = my < s.D / 3 and abs(mx - s.W / 2) <= s.W / 6
    return sh >= STACK and here, (f"overlap {sh:.0%}, in front of me {here}; "
                                  + s.xy(a, b))


# --- study ---------------------------------------------------------------
@check("BS1", "the monitor's footprint ymin <= 1.18")
def _bs1(s):
    y0 = s.ext("monitor")[2]
    return y0 <= SCREEN, f"monitor ymin {_f(y0)}; " + s.xy("monitor")


@check("BS2", "the lamp behind the laptop (footprints), gap <= 0.25, x within 0.15")
def _bs2(s):
    b = behind(s, "lamp", "laptop")
    g = s.gap("lamp", "laptop")
    dx = abs(s.x("lamp") - s.x("laptop"))
    return b and g <= 0.25 and dx <= CENTRED, (f"behind {b}, gap {_f(g)}, off centre "
                                               f"{_f(dx)}; " + s.xy("lamp", "laptop"))


@check("BS3", "laptop in front of the monitor with gap <= 0.1, and >= 0.3 from the keyboard")
def _bs3(s):
    f = in_front_of(s, "laptop", "monitor")
    gm, gk = s.gap("laptop", "monitor"), s.gap("laptop", "keyboard")
    ok = f and gm <= TOUCH and gk >= PATCH
    return ok, (f"in front {f}, gap to monitor {_f(gm)}, to keyboard {_f(gk)}; "
                + s.xy("laptop", "monitor", "keyboard"))


@check("BS4", "x(monitor) - x(keyboard) in [0.14, 0.45]; mouse right of the keyboard "
              "(footprints, level) with gap >= 0.12")
def _bs4(s):
    off = s.x("monitor") - s.x("keyboard")
    r = right_of(s, "mouse", "keyboard")
    g = s.gap("mouse", "keyboard")
    ok = INCHES4[0] <= off <= INCHES4[1] and r and g >= ROOM
    return ok, (f"keyboard left of the screen's centre by {_f(off)}, mouse right {r}, "
                f"gap {_f(g)}; " + s.xy("monitor", "keyboard", "mouse"))


@check("BS5", "laptop left of the keyboard (footprints, level), gap <= 0.25, at the "
              "front (y < D/3)")
def _bs5(s):
    lo = left_of(s, "laptop", "keyboard")
    g = s.gap("laptop", "keyboard")
    fr = at_front(s, "laptop")
    return lo and g <= 0.25 and fr, (f"left and level {lo}, gap {_f(g)}, at the front "
                                     f"{fr}; " + s.xy("laptop", "keyboard"))


@check("BS6", "the mug beside the lamp (gap <= 0.2)")
def _bs6(s):
    g = s.gap("mug", "lamp")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("mug", "lamp")


@check("BS7", "mouse, mug, lamp at the right end (x > 2W/3), x spread <= 0.2, in that "
              "order from the front, each behind the one before")
def _bs7(s):
    ns = ["mouse", "mug", "lamp"]
    ends = all(right_end(s, n) for n in ns)
    xs = [s.x(n) for n in ns]
    spread = max(xs) - min(xs)
    col = all(behind(s, b, a) for a, b in itertools.pairwise(ns))
    ok = ends and spread <= LINE and col
    return ok, (f"at the right end {ends}, x spread {_f(spread)}, in order one behind "
                f"the other {col}; " + s.xy(*ns))


@check("BS8", "the mug's footprint >= 0.5 from the mouse's")
def _bs8(s):
    g = s.gap("mug", "mouse")
    return g >= CLEAR30, f"gap {_f(g)}; " + s.xy("mug", "mouse")


# --- coffee --------------------------------------------------------------
def _linked(s, ms, share):
    """Are all of ms linked together, two linked when one has >= share over the other?"""
    seen, todo = {ms[0]}, [ms[0]]
    while todo:
        a = todo.pop()
        for b in ms:
            if b not in seen and max(s.share(a, b), s.share(b, a)) >= share:
                seen.add(b)
                todo.append(b)
    return len(seen) == len(ms)


@check("BC1", "every two magazines' centres >= 0.1 apart, and all four one heap "
              "(linked by >= 25% overlaps)")
def _bc1(s):
    ms = four(s, "magazine")
    d = min(dist(s, a, b) for a, b in itertools.combinations(ms, 2))
    heap = _linked(s, ms, HEAP)
    return d >= STAGGER and heap, (f"closest two centres {_f(d)} apart, one heap "
                                   f"{heap}; " + s.xy(*ms))


@check("BC2", "one candle left of the tray, the other right of it (footprints, level), "
              "each gap <= 0.25; the vase in the middle")
def _bc2(s):
    a, b = two(s, "candle")
    t = "tray"

    def flank(l, r):
        return (left_of(s, l, t) and s.gap(l, t) <= HANDW
                and right_of(s, r, t) and s.gap(r, t) <= HANDW)
    fl = flank(a, b) or flank(b, a)
    mid = middle(s, "vase")
    return fl and mid, (f"either side of the tray {fl} (gaps {_f(s.gap(a, t))}, "
                        f"{_f(s.gap(b, t))}), vase in the middle {mid}; "
                        + s.xy(t, a, b, "vase"))


@check("BC3", ">= 90% of the vase over the tray")
def _bc3(s):
    sh = s.share("vase", "tray")
    return sh >= ON, f"vase over the tray {sh:.0%}; " + s.xy("vase", "tray")


@check("BC4", "every magazine's centre <= 1.55 from the seat (W/2, 0), every two "
              "sharing >= 50%")
def _bc4(s):
    ms = four(s, "magazine")
    far = max(s.reach(m) for m in ms)
    pile = all(max(s.share(a, b), s.share(b, a)) >= PILE
               for a, b in itertools.combinations(ms, 2))
    return far <= FEET2 and pile, (f"farthest {_f(far)} from the seat, still a pile "
                                   f"{pile}; " + s.xy(*ms))


@check("BC5", ">= 90% of the remote over some magazine")
def _bc5(s):
    r = "remote_controller"
    ms = s.names("magazine")
    if not ms:
        raise KeyError("magazine")
    sh = max(s.share(r, m) for m in ms)
    return sh >= ON, f"remote over a magazine {sh:.0%}; " + s.xy(r, *ms[:1])


@check("BC6", "the tray's footprint ymin >= 0.25")
def _bc6(s):
    y0 = s.ext("tray")[2]
    return y0 >= KNEES, f"tray ymin {_f(y0)}; " + s.xy("tray")


@check("BC7", "remote left of the keys (footprints, level), >= 90% of each over the tray")
def _bc7(s):
    r = "remote_controller"
    lo = left_of(s, r, "keys")
    sr, sk = s.share(r, "tray"), s.share("keys", "tray")
    ok = lo and sr >= ON and sk >= ON
    return ok, (f"left and level {lo}, on the tray remote {sr:.0%} keys {sk:.0%}; "
                + s.xy(r, "keys", "tray"))


@check("BC8", "the vase in front of every magazine, its centre within each magazine's "
              "x-range, gap to the pile <= 0.25")
def _bc8(s):
    ms = four(s, "magazine")
    v = "vase"
    fr = all(in_front_of(s, v, m) for m in ms)
    within = all(s.ext(m)[0] <= s.x(v) <= s.ext(m)[1] for m in ms)
    g = min(s.gap(v, m) for m in ms)
    ok = fr and within and g <= HIDE
    return ok, (f"in front {fr}, before the pile {within}, gap {_f(g)}; "
                + s.xy(v, *ms))


# --- dressing ------------------------------------------------------------
PERFUMES = ["perfume_large", "perfume_medium", "perfume_small"]
SKINCARE = ["moisturiser", "cleanser", "serum"]


@check("BT1", "perfumes on one side of the mirror, distance from its centre large < "
              "medium < small, the large one beside the mirror (gap <= 0.2)")
def _bt1(s):
    m = "mirror"
    sides = {s.x(p) > s.x(m) for p in PERFUMES}
    ds = [abs(s.x(p) - s.x(m)) for p in PERFUMES]
    order = ds[0] < ds[1] < ds[2]
    g = s.gap(PERFUMES[0], m)
    ok = len(sides) == 1 and order and g <= NEXT_TO
    return ok, (f"one side {len(sides) == 1}, large < medium < small outward {order}, "
                f"large's gap to the mirror {_f(g)}; " + s.xy(m, *PERFUMES))


@check("BT2", "the palette in front of one of moisturiser / cleanser / serum with gap "
              "<= 0.25, its centre outside the middle third")
def _bt2(s):
    p = "palette"
    near = [n for n in SKINCARE if in_front_of(s, p, n) and s.gap(p, n) <= 0.25]
    out = s.x(p) < s.W / 3 or s.x(p) > 2 * s.W / 3
    return bool(near) and out, (f"just in front of {near or 'none'}, out of the middle "
                                f"{out}; " + s.xy(p, *SKINCARE))


@check("BT3", "the watch within 0.11 of the hairbrush (footprint gap)")
def _bt3(s):
    g = s.gap("watch", "hairbrush")
    return g <= FINGERS2, f"gap {_f(g)}; " + s.xy("watch", "hairbrush")


@check("BT4", "the jewellery box right of the palette (footprints, level), gap <= 0.2")
def _bt4(s):
    r = right_of(s, "jewellery_box", "palette")
    g = s.gap("jewellery_box", "palette")
    return r and g <= NEXT_TO, (f"right and level {r}, gap {_f(g)}; "
                                + s.xy("jewellery_box", "palette"))


@check("BT5", "the cleanser next to the jewellery box (gap <= 0.2)")
def _bt5(s):
    g = s.gap("cleanser", "jewellery_box")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("cleanser", "jewellery_box")


@check("BT6", "every perfume's footprint xmin >= W - 0.8")
def _bt6(s):
    lim = s.W - FOOT_EDGE
    out = [p for p in PERFUMES if s.ext(p)[0] < lim]
    return not out, (f"further than a foot from the right edge: {out or 'none'}; "
                     + " ".join(f"{p} xmin {_f(s.ext(p)[0])}" for p in PERFUMES))


@check("BT7", "moisturiser, cleanser and serum each with centre y <= 0.66")
def _bt7(s):
    far = [n for n in SKINCARE if s.y(n) > CM25]
    return not far, f"too far back: {far or 'none'}; " + s.xy(*SKINCARE)


@check("BT8", "the hairbrush's footprint wider (x) than deep (y), ymin <= 0.2")
def _bt8(s):
    h = "hairbrush"
    w, d, y0 = width(s, h), depth(s, h), s.ext(h)[2]
    return w > d and y0 <= ALONG, (f"{_f(w)} wide x {_f(d)} deep, ymin {_f(y0)}; "
                                   + s.xy(h))
