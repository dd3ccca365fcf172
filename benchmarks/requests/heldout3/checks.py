"""One objective geometric check per request of the third held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.on, s.names, s.xy``, and ``s.o``
only for the names of the objects on the table.  The
word-predicates are defined HERE, below, so that this docstring is exactly
what is checked, whatever thresholds the runner or other sets use.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back" and
"nearest me" are the speaker's.  Positions are object centres; extents are
the axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax).

Words -> geometry (the tolerance a reasonable person would accept):
  left end / right end:     x < W/3  /  x > 2W/3   (the outer third)
  at the front / at the back:  y < D/3  /  y > 2D/3   (the near / far third)
  corner (front|back, left|right):  both, e.g. front-left: x < W/3, y < D/3
  in the middle of the table (XC3):  W/3 < x < 2W/3 and D/3 < y < 2D/3
  in the middle at the back (XC4):   W/3 < x < 2W/3 and y > 2D/3
  A left of B / A right of B:  A's footprint lies left (right) of B's, with
                            a 0.05 tolerance (xmax(A) <= xmin(B) + 0.05),
                            and the two are level: their y-ranges overlap
  A in front of B / A behind B:  A's footprint lies nearer to (farther from)
                            the front edge than B's, 0.05 tolerance, and
                            their x-ranges overlap
  A in between B and C (XD5, XS8):  A's footprint lies in the gap between
                            the footprints of B and C along x (0.05
                            tolerance each side, whichever of B, C is on the
                            left), and A is level with both (y-ranges overlap)
  next to / beside / right by / right up against / pushed together:
                            footprint gap <= 0.2 (about 9 cm on a 3-unit
                            table of about 1.4 m)
  on / on the tray:         s.on(a, b): >= 90% of A's footprint over B's
  not on / off:             <= 10% of A's footprint over B's
  a pile (XC8):             every magazine of a pile is >= 90% over the
                            others of that pile (s.on both ways)
  two piles of two (XC8):   the four magazines split into two piles of two,
                            and no magazine of one pile is more than 10%
                            over a magazine of the other
  directly across the table from each other (XD6):  the x-ranges of the two
                            footprints overlap, and one is on the near half
                            (y < D/2), the other on the far half (y > D/2)
  across from each other (XD3): one plate on the near half, one on the far
  the outermost thing on the right (XD1):  its centre is right of the plate
                            and right of every other object's centre
  on the far right, beyond the glass (XD8):  centre right of the plate's and
                            right of the glass's centre
  everything on the left of the plate, nothing on the right (XD2): every
                            other object's centre is left of the plate's
                            centre (x < x(plate)); a thing behind the plate
                            and a little left of its middle counts as left
  the nearest / closest thing to me (XD7, XT4):  the smallest centre
                            distance to the speaker's seat (W/2, 0) of all
                            objects on the table
  keep that (right-hand) end completely clear (XS4):  no footprint reaches
                            more than 0.1 into the right third (every
                            xmax <= 2W/3 + 0.1)
  order left to right (XT1):  centres' x strictly increasing in that order
  lined up front to back, smallest at the front (XT5):  centres' y strictly
                            increasing small, medium, large, and each
                            consecutive pair's x-ranges overlap (one file
                            going away from the speaker)
  swap the places of A and B (XT3):  A (the jewellery box, default front
                            left) is now at the right end and B (the
                            hairbrush, default front right) at the left end
  in front of my skincare bottles instead of under the mirror (XT7):  the
                            palette is in front of at least one of
                            moisturiser / cleanser / serum, and its centre
                            lies within the x-span of the three bottles
Whose object (dining): with one diner the names end in _1; with two, the
checks here are about both settings at once (both plates, both glasses), so
no owner needs to be decided.
"""

import itertools

from family_defaults import checker  # noqa: E402

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / in_front_of / between
NEXT_TO = 0.2         # next to: footprint gap <= NEXT_TO
OFF = 0.10            # "not on": at most this share of A's area over B
CLEAR_OVERHANG = 0.1  # XS4: how far a footprint may reach into the right third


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


def mid_x(s, n):
    return s.W / 3 < s.x(n) < 2 * s.W / 3


def mid_y(s, n):
    return s.D / 3 < s.y(n) < 2 * s.D / 3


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


def between(s, a, b, c):
    """a's footprint in the x-gap between b's and c's, level with both."""
    lo, hi = sorted((b, c), key=s.x)
    ax0, ax1, _, _ = s.ext(a)
    return (ax0 >= s.ext(lo)[1] - TOL and ax1 <= s.ext(hi)[0] + TOL
            and _y_overlap(s, a, b) and _y_overlap(s, a, c))


def next_to(s, a, b):
    return s.gap(a, b) <= NEXT_TO


def over_share(s, a, b):
    """Share of a's footprint area that lies over b's footprint."""
    ax0, ax1, ay0, ay1 = s.ext(a)
    bx0, bx1, by0, by1 = s.ext(b)
    w = max(0.0, min(ax1, bx1) - max(ax0, bx0))
    h = max(0.0, min(ay1, by1) - max(ay0, by0))
    area = (ax1 - ax0) * (ay1 - ay0)
    return w * h / area if area > 0 else 0.0


def reach(s, n):
    """Centre distance from the speaker's seat (W/2, 0)."""
    return ((s.x(n) - s.W / 2) ** 2 + s.y(n) ** 2) ** 0.5


def nearest_to_me(s, n):
    """(is n strictly the nearest object to the speaker, the runner-up)."""
    others = [o for o in s.o if o != n]
    best = min(others, key=lambda o: reach(s, o))
    return reach(s, n) < reach(s, best), best


def near_half(s, n):
    return s.y(n) < s.D / 2


def opposite_halves(s, a, b):
    return near_half(s, a) != near_half(s, b)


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


# --- dining --------------------------------------------------------------
@check("XD1", "the spoon is right of the plate and right of every other "
              "object (outermost on the right)")
def _xd1(s):
    p, sp = one(s, "serving_plate"), one(s, "spoon")
    others = [o for o in s.o if o != sp]
    ok = all(s.x(sp) > s.x(o) for o in others)
    return ok, s.xy(p, sp, *[o for o in others if o != p])


@check("XD2", "every other object of the setting is left of the plate's "
              "centre")
def _xd2(s):
    p = one(s, "serving_plate")
    others = [o for o in s.o if o != p]
    right = [o for o in others if s.x(o) >= s.x(p)]
    return not right, (f"right of the plate: {right or 'none'}; "
                       + s.xy(p, *others))


@check("XD3", "both plates at the left end (x < W/3), one on each half")
def _xd3(s):
    a, b = two(s, "serving_plate")
    ok = left_end(s, a) and left_end(s, b) and opposite_halves(s, a, b)
    return ok, s.xy(a, b)


@check("XD4", "the two plates are next to each other (footprint gap <= 0.2)")
def _xd4(s):
    a, b = two(s, "serving_plate")
    g = s.gap(a, b)
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy(a, b)


@check("XD5", "the glass is in between the plate and the knife (x-gap, "
              "level with both)")
def _xd5(s):
    p, g, k = one(s, "serving_plate"), one(s, "glass"), one(s, "knife")
    ok = s.x(p) < s.x(g) < s.x(k) and between(s, g, p, k)
    return ok, s.xy(p, g, k)


@check("XD6", "the two glasses directly across from each other (x-ranges "
              "overlap, one on each half)")
def _xd6(s):
    a, b = two(s, "glass")
    ok = _x_overlap(s, a, b) and opposite_halves(s, a, b)
    return ok, s.xy(a, b)


@check("XD7", "the glass is the nearest object to the speaker's seat")
def _xd7(s):
    g = one(s, "glass")
    ok, best = nearest_to_me(s, g)
    return ok, (f"reach glass {_f(reach(s, g))}, next {best} "
                f"{_f(reach(s, best))}; " + s.xy(g, best))


@check("XD8", "the napkin is right of the plate's and the glass's centres")
def _xd8(s):
    p, n, g = one(s, "serving_plate"), one(s, "napkin"), one(s, "glass")
    ok = s.x(n) > s.x(p) and s.x(n) > s.x(g)
    return ok, s.xy(p, n, g)


# --- study ---------------------------------------------------------------
@check("XS1", "the mug is in the front-left corner (x < W/3, y < D/3)")
def _xs1(s):
    return corner(s, "mug", "front", "left"), s.xy("mug")


@check("XS2", "the laptop is in front of the monitor and next to it "
              "(footprint gap <= 0.2)")
def _xs2(s):
    g = s.gap("laptop", "monitor")
    ok = g <= NEXT_TO and in_front_of(s, "laptop", "monitor")
    return ok, f"gap {_f(g)}; " + s.xy("laptop", "monitor")


@check("XS3", "the lamp is left of the keyboard (footprint left, level) and "
              "next to it (gap <= 0.2)")
def _xs3(s):
    g = s.gap("lamp", "keyboard")
    ok = left_of(s, "lamp", "keyboard") and g <= NEXT_TO
    return ok, f"gap {_f(g)}; " + s.xy("lamp", "keyboard")


@check("XS4", "no footprint reaches more than 0.1 into the right third "
              "(xmax <= 2W/3 + 0.1)")
def _xs4(s):
    limit = 2 * s.W / 3 + CLEAR_OVERHANG
    bad = [f"{n} to {_f(s.ext(n)[1])}" for n in s.o if s.ext(n)[1] > limit]
    return not bad, f"limit {_f(limit)}; in the end: {bad or 'none'}"


@check("XS5", "the lamp is behind the monitor (farther from the front, "
              "x-ranges overlap)")
def _xs5(s):
    return behind(s, "lamp", "monitor"), s.xy("lamp", "monitor")


@check("XS6", "the mug is right of the monitor (footprint right, level) and "
              "next to it (gap <= 0.2)")
def _xs6(s):
    g = s.gap("mug", "monitor")
    ok = right_of(s, "mug", "monitor") and g <= NEXT_TO
    return ok, f"gap {_f(g)}; " + s.xy("mug", "monitor")


@check("XS7", "the laptop is in the back-left corner (x < W/3, y > 2D/3)")
def _xs7(s):
    return corner(s, "laptop", "back", "left"), s.xy("laptop")


@check("XS8", "the lamp is in between the laptop and the mug (x-gap, level "
              "with both)")
def _xs8(s):
    ok = between(s, "lamp", "laptop", "mug")
    return ok, s.xy("laptop", "lamp", "mug")


# --- coffee --------------------------------------------------------------
@check("XC1", "both candles are in front of the vase (nearer the front, "
              "x-ranges overlap)")
def _xc1(s):
    cs = s.names("candle")
    ok = bool(cs) and all(in_front_of(s, c, "vase") for c in cs)
    return ok, s.xy("vase", *cs)


@check("XC2", "both candles are at the back (y > 2D/3)")
def _xc2(s):
    cs = s.names("candle")
    ok = bool(cs) and all(at_back(s, c) for c in cs)
    return ok, s.xy(*cs)


@check("XC3", "the tray is in the middle of the table (middle third both "
              "ways)")
def _xc3(s):
    return mid_x(s, "tray") and mid_y(s, "tray"), s.xy("tray")


@check("XC4", "every magazine is behind the vase and in the middle at the "
              "back (W/3 < x < 2W/3, y > 2D/3)")
def _xc4(s):
    ms = s.names("magazine")
    ok = bool(ms) and all(behind(s, m, "vase") and mid_x(s, m)
                          and at_back(s, m) for m in ms)
    return ok, s.xy("vase", *ms)


@check("XC5", "the keys are off the tray (<= 10% over it) and in the "
              "front-right corner (x > 2W/3, y < D/3)")
def _xc5(s):
    share = over_share(s, "keys", "tray")
    ok = share <= OFF and corner(s, "keys", "front", "right")
    return ok, f"over tray {share:.0%}; " + s.xy("keys", "tray")


@check("XC6", "every magazine is next to the tray (footprint gap <= 0.2)")
def _xc6(s):
    ms = s.names("magazine")
    gaps = {m: s.gap(m, "tray") for m in ms}
    ok = bool(ms) and all(g <= NEXT_TO for g in gaps.values())
    return ok, (" ".join(f"{m} gap {_f(g)}" for m, g in gaps.items())
                + "; " + s.xy("tray"))


@check("XC7", "keys and remote on the tray, the keys in front of the remote "
              "(nearer the front, x-ranges overlap)")
def _xc7(s):
    k, r = "keys", "remote_controller"
    ok = (s.on(k, "tray") and s.on(r, "tray") and in_front_of(s, k, r))
    return ok, s.xy(k, r, "tray")


@check("XC8", "the magazines form two piles of two (each pile >= 90% "
              "overlap, piles <= 10% over each other)")
def _xc8(s):
    ms = s.names("magazine")
    if len(ms) != 4:
        return False, f"{len(ms)} magazines; " + s.xy(*ms)
    for pair in itertools.combinations(ms, 2):
        if ms[0] not in pair:
            continue  # each split counted once: the pile holding ms[0]
        rest = [m for m in ms if m not in pair]
        piles_ok = all(s.on(a, b) and s.on(b, a) for a, b in (pair, rest))
        apart = all(over_share(s, a, b) <= OFF and over_share(s, b, a) <= OFF
                    for a in pair for b in rest)
        if piles_ok and apart:
            return True, f"piles {list(pair)} / {rest}; " + s.xy(*ms)
    return False, "no split into two separate piles of two; " + s.xy(*ms)


# --- dressing ------------------------------------------------------------
@check("XT1", "left to right: cleanser, serum, moisturiser")
def _xt1(s):
    order = ["cleanser", "serum", "moisturiser"]
    xs = [s.x(n) for n in order]
    return xs[0] < xs[1] < xs[2], s.xy(*order)


@check("XT2", "the jewellery box is next to the mirror (footprint gap <= "
              "0.2)")
def _xt2(s):
    g = s.gap("jewellery_box", "mirror")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("jewellery_box", "mirror")


@check("XT3", "swapped: the jewellery box at the right end (x > 2W/3), the "
              "hairbrush at the left end (x < W/3)")
def _xt3(s):
    ok = right_end(s, "jewellery_box") and left_end(s, "hairbrush")
    return ok, s.xy("jewellery_box", "hairbrush")


@check("XT4", "the watch is the nearest object to the speaker's seat")
def _xt4(s):
    ok, best = nearest_to_me(s, "watch")
    return ok, (f"reach watch {_f(reach(s, 'watch'))}, next {best} "
                f"{_f(reach(s, best))}; " + s.xy("watch", best))


@check("XT5", "perfumes in one file front to back: y small < medium < "
              "large, consecutive x-ranges overlap")
def _xt5(s):
    order = ["perfume_small", "perfume_medium", "perfume_large"]
    ys = [s.y(n) for n in order]
    in_file = all(_x_overlap(s, a, b) for a, b in itertools.pairwise(order))
    return ys[0] < ys[1] < ys[2] and in_file, s.xy(*order)


@check("XT6", "the make-up brush is next to the hairbrush (footprint gap <= "
              "0.2)")
def _xt6(s):
    g = s.gap("makeup_brush", "hairbrush")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("makeup_brush", "hairbrush")


@check("XT7", "the palette is in front of a skincare bottle, its centre "
              "within the bottles' x-span")
def _xt7(s):
    bottles = ["moisturiser", "cleanser", "serum"]
    lo = min(s.ext(b)[0] for b in bottles)
    hi = max(s.ext(b)[1] for b in bottles)
    ok = (any(in_front_of(s, "palette", b) for b in bottles)
          and lo <= s.x("palette") <= hi)
    return ok, f"bottles span {_f(lo)}-{_f(hi)}; " + s.xy("palette", *bottles)


@check("XT8", "the moisturiser is right of the mirror (footprint right, "
              "level)")
def _xt8(s):
    return right_of(s, "moisturiser", "mirror"), s.xy("moisturiser", "mirror")
