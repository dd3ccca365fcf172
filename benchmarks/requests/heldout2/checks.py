"""One objective geometric check per request of the second held-out set
(see requests.py).

Each check takes the layout object ``s`` (the shared runner's layout class)
and returns ``(ok, measured)``.  The checks use only plain primitives of the
shared layout API: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.on, s.share, s.d,
s.reach, s.names, s.o, s.xy``.  The word-predicates are defined HERE, below,
so that this docstring is exactly what is checked, whatever thresholds the
shared runner gives its own helpers.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y, unless the request says
otherwise (GD4: the lone diner sits at the far side); "left/right" are the
speaker's (the table's).  Positions are object centres; extents are the
axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax).

Words -> geometry (thresholds a careful human would accept):
  on the left / on the right (of the table), on my right:
                            x <= W/2 - 0.1  /  x >= W/2 + 0.1
                            (within 0.1 of the middle line still reads as
                            "in the middle", so it does not count as a side)
  at the front / near the front:   y < D/3  (the near third)
  at the back / back edge / far side:   y > 2D/3  (the far third)
  not at the front (GT3):   y >= D/3  (the centre is out of the near third)
  off the back edge, to about the middle (GS8):  y < 2D/3  (the centre is
                            out of the far third)
  back left corner:         x < W/3 and y > 2D/3
  two-part place "at the front, on the left/right": both tests above
  left-hand short end / head of the table (GD7):  x < W/4 and
                            D/4 < y < 3D/4 (by the left end, mid-depth)
  in the middle of the table (GD5):  |x - W/2| <= W/4 and |y - D/2| <= D/6
  together / next to / right next to / just to the right of:
                            footprint gap <= 0.2 (about 9 cm on a 3-unit
                            table of about 1.4 m)
  A left of B / A right of B:  A's footprint lies left (right) of B's, 0.05
                            tolerance (xmax(A) <= xmin(B) + 0.05), and the
                            two are level: their y-ranges overlap.
                            GT1 ("the perfumes on the left of the mirror")
                            asks only that each perfume's footprint lie left
                            of the mirror's (no level test: a perfume at the
                            front left is still left of the mirror)
  A in front of B / A behind B / above B (dining: the far side of the plate
                            from its diner):  A's footprint lies nearer to
                            (farther from) the front edge than B's, 0.05
                            tolerance, and their x-ranges overlap
  across the top of the plate (GD1):  behind the plate as above, and within
                            0.25 of it (footprint gap)
  just behind (GS6):        behind as above, footprint gap <= 0.3
  not in front of the monitor (GS2):  the lamp's x-range overlaps the
                            monitor's by at most 0.05 (anything standing
                            between the speaker and the screen is "in front
                            of" it, however far forward)
  on / on top of (GC1, GC2):  s.on(a, b): >= 90% of A's footprint over B's
  napkin folded on her plate (GD3):  the napkin's centre lies over the plate's
                            footprint and >= 50% of the napkin's area lies
                            over the plate (a 0.48-long napkin cannot lie 90%
                            on a 0.36 plate, folded or not)
  either side of the tray (GC6):  one candle left of the tray, the other right
                            of it (level, as above), each within 0.2 of it
  not right at the edge (GC3):  every side of the tray's footprint at least
                            0.15 (about 7 cm) from the table's edge
  A between B and C (GT4):  A's centre projects onto the segment between B's
                            and C's centres strictly inside it (0 < t < 1)
                            and lies within 0.15 of that segment
  both places along my side (GD2):  both plates on the speaker's half,
                            y < D/2
  the closest thing to me (GS5, GC7, GT7):  the object's centre is nearer the
                            speaker's seat (W/2, 0) than every other object's
                            centre
Whose object (dining): my plate = the serving plate nearest the speaker's
seat (W/2, 0); her plate (the friend's, the guest's) = the other one.
"""
import math

from family_defaults import checker  # noqa: E402

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
SIDE_MARGIN = 0.1     # left/right side: beyond W/2 -+ SIDE_MARGIN
TOL = 0.05            # footprint tolerance of left_of / in_front_of / behind
NEXT_TO = 0.2         # next to: footprint gap <= NEXT_TO
TOP_GAP = 0.25        # GD1: across the top of the plate, gap <= TOP_GAP
JUST_BEHIND = 0.3     # GS6: just behind, gap <= JUST_BEHIND
EDGE_CLEAR = 0.15     # GC3: not right at the edge, clearance >= EDGE_CLEAR
BETWEEN_OFF = 0.15    # GT4: between, off the segment by <= BETWEEN_OFF
FOLDED_ON = 0.5       # GD3: share of the napkin over the plate
X_OVERLAP_OK = 0.05   # GS2: x-overlap with the monitor still "beside it"


check = checker(CHECKS)  # registers each check below in CHECKS


# --- word-predicates -----------------------------------------------------
def left_side(s, n):
    return s.x(n) <= s.W / 2 - SIDE_MARGIN


def right_side(s, n):
    return s.x(n) >= s.W / 2 + SIDE_MARGIN


def at_front(s, n):
    return s.y(n) < s.D / 3


def at_back(s, n):
    return s.y(n) > 2 * s.D / 3


def _y_overlap(s, a, b):
    _, _, ay0, ay1 = s.ext(a)
    _, _, by0, by1 = s.ext(b)
    return ay0 < by1 and by0 < ay1


def _x_overlap_len(s, a, b):
    ax0, ax1, _, _ = s.ext(a)
    bx0, bx1, _, _ = s.ext(b)
    return min(ax1, bx1) - max(ax0, bx0)


def _x_overlap(s, a, b):
    return _x_overlap_len(s, a, b) > 0


def left_of(s, a, b, level=True):
    return (s.ext(a)[1] <= s.ext(b)[0] + TOL
            and (not level or _y_overlap(s, a, b)))


def right_of(s, a, b):
    return s.ext(a)[0] >= s.ext(b)[1] - TOL and _y_overlap(s, a, b)


def in_front_of(s, a, b):
    return s.ext(a)[3] <= s.ext(b)[2] + TOL and _x_overlap(s, a, b)


def behind(s, a, b):
    return s.ext(a)[2] >= s.ext(b)[3] - TOL and _x_overlap(s, a, b)


def next_to(s, a, b):
    return s.gap(a, b) <= NEXT_TO


def closest_to_me(s, n):
    """n's centre is nearer the speaker's seat than every other object's."""
    others = [o for o in s.o if o != n]
    return all(s.reach(n) < s.reach(o) for o in others)


def nearest_other(s, n):
    others = [o for o in s.o if o != n]
    return min(others, key=s.reach)


def between(s, a, b, c):
    """a's centre projects strictly inside the segment b-c, within
    BETWEEN_OFF of it; returns (ok, t, off)."""
    bx, by, cx, cy = s.x(b), s.y(b), s.x(c), s.y(c)
    vx, vy = cx - bx, cy - by
    L2 = vx * vx + vy * vy
    if L2 == 0:
        return False, 0.0, float("inf")
    px, py = s.x(a) - bx, s.y(a) - by
    t = (px * vx + py * vy) / L2
    off = abs(px * vy - py * vx) / L2 ** 0.5
    return (0.0 < t < 1.0 and off <= BETWEEN_OFF), t, off


def edge_clearance(s, n):
    x0, x1, y0, y1 = s.ext(n)
    return min(x0, y0, s.W - x1, s.D - y1)


def centre_over(s, a, b):
    """a's centre lies inside b's footprint (b's own frame, so rotation-safe)."""
    ob = s.o[b]
    th = ob["pose"][2] if len(ob["pose"]) > 2 else 0.0
    dx, dy = s.x(a) - s.x(b), s.y(a) - s.y(b)
    u = dx * math.cos(th) + dy * math.sin(th)
    v = -dx * math.sin(th) + dy * math.cos(th)
    L, Dp = ob["size"][0], ob["size"][1]
    return abs(u) <= L / 2 + 1e-9 and abs(v) <= Dp / 2 + 1e-9


def my_plate(s, prefix="serving_plate"):
    """The plate nearest the speaker's seat at (W/2, 0)."""
    plates = s.names(prefix)
    return min(plates, key=lambda p: (s.x(p) - s.W / 2) ** 2 + s.y(p) ** 2)


def guest_plate(s, prefix="serving_plate"):
    mine = my_plate(s, prefix)
    others = [p for p in s.names(prefix) if p != mine]
    if not others:
        raise KeyError(f"a second {prefix}")
    return others[0]


def owned(s, prefix, plate):
    """The object named prefix* nearest (centre distance) to plate."""
    return min(s.names(prefix), key=lambda n: s.d(n, plate))


def _f(v):
    return f"{v:.2f}"


# --- dining --------------------------------------------------------------
@check("GD1", "the spoon lies across the top of the plate: behind it "
              "(farther from the diner, x-ranges overlap), gap <= 0.25")
def _gd1(s):
    sp, p = "spoon_1", "serving_plate_1"
    g = s.gap(sp, p)
    ok = behind(s, sp, p) and g <= TOP_GAP
    return ok, f"gap {_f(g)}; " + s.xy(sp, p)


@check("GD2", "both plates on the speaker's half (y < D/2)")
def _gd2(s):
    plates = s.names("serving_plate")
    ok = len(plates) == 2 and all(s.y(p) < s.D / 2 for p in plates)
    return ok, s.xy(*plates)


@check("GD3", "the friend's napkin is on her plate: its centre over the "
              "plate and >= 50% of it over the plate")
def _gd3(s):
    g = guest_plate(s)
    nap = owned(s, "napkin", g)
    share = s.share(nap, g)
    ok = centre_over(s, nap, g) and share >= FOLDED_ON
    return ok, f"{nap} over {g} {share:.0%}; " + s.xy(nap, g)


@check("GD4", "the lone diner's plate is at the back (y > 2D/3)")
def _gd4(s):
    p = "serving_plate_1"
    return at_back(s, p), s.xy(p)


@check("GD5", "both glasses in the middle of the table (|x-W/2| <= W/4, "
              "|y-D/2| <= D/6) and together (gap <= 0.2)")
def _gd5(s):
    gl = s.names("glass")
    mid = all(abs(s.x(n) - s.W / 2) <= s.W / 4
              and abs(s.y(n) - s.D / 2) <= s.D / 6 for n in gl)
    g = s.gap(*gl) if len(gl) == 2 else float("inf")
    ok = len(gl) == 2 and mid and g <= NEXT_TO
    return ok, f"gap {_f(g)}; " + s.xy(*gl)


@check("GD6", "the fork is right of the plate (footprint right, level)")
def _gd6(s):
    return right_of(s, "fork_1", "serving_plate_1"), s.xy("fork_1",
                                                          "serving_plate_1")


@check("GD7", "the friend's plate is at the left short end (x < W/4, "
              "D/4 < y < 3D/4)")
def _gd7(s):
    g = guest_plate(s)
    ok = s.x(g) < s.W / 4 and s.D / 4 < s.y(g) < 3 * s.D / 4
    return ok, s.xy(g, my_plate(s))


@check("GD8", "the glass is above (behind) the fork: farther from the "
              "diner, x-ranges overlap")
def _gd8(s):
    return behind(s, "glass_1", "fork_1"), s.xy("glass_1", "fork_1",
                                                "serving_plate_1")


# --- study ---------------------------------------------------------------
@check("GS1", "the laptop is at the front (y < D/3) on the right "
              "(x >= W/2 + 0.1)")
def _gs1(s):
    return at_front(s, "laptop") and right_side(s, "laptop"), s.xy("laptop")


@check("GS2", "the lamp is not in front of the monitor: x-ranges overlap "
              "by <= 0.05")
def _gs2(s):
    ov = _x_overlap_len(s, "lamp", "monitor")
    return ov <= X_OVERLAP_OK, (f"x-overlap {_f(max(ov, 0.0))}; "
                                + s.xy("lamp", "monitor"))


@check("GS3", "the monitor is in the back-left corner (x < W/3, y > 2D/3)")
def _gs3(s):
    ok = s.x("monitor") < s.W / 3 and at_back(s, "monitor")
    return ok, s.xy("monitor")


@check("GS4", "the mouse is right of the laptop (footprint right, level) "
              "and next to it (gap <= 0.2)")
def _gs4(s):
    g = s.gap("mouse", "laptop")
    ok = right_of(s, "mouse", "laptop") and g <= NEXT_TO
    return ok, f"gap {_f(g)}; " + s.xy("mouse", "laptop")


@check("GS5", "the laptop's centre is nearer the speaker's seat than any "
              "other object's")
def _gs5(s):
    n = nearest_other(s, "laptop")
    return closest_to_me(s, "laptop"), (
        f"laptop {_f(s.reach('laptop'))}, next {n} {_f(s.reach(n))}")


@check("GS6", "the mug is just behind the mouse (farther from the front, "
              "x-ranges overlap, gap <= 0.3)")
def _gs6(s):
    g = s.gap("mug", "mouse")
    ok = behind(s, "mug", "mouse") and g <= JUST_BEHIND
    return ok, f"gap {_f(g)}; " + s.xy("mug", "mouse")


@check("GS7", "the lamp is by the speaker's right hand: at the front "
              "(y < D/3) on the right (x >= W/2 + 0.1)")
def _gs7(s):
    return at_front(s, "lamp") and right_side(s, "lamp"), s.xy("lamp")


@check("GS8", "the monitor is off the back, out of the far third "
              "(y < 2D/3)")
def _gs8(s):
    return s.y("monitor") < 2 * s.D / 3, s.xy("monitor")


# --- coffee --------------------------------------------------------------
@check("GC1", "the keys are on a magazine (>= 90% over it)")
def _gc1(s):
    on = [m for m in s.names("magazine") if s.on("keys", m)]
    return bool(on), f"on {on or 'none'}; " + s.xy("keys")


@check("GC2", "a candle is on the tray (>= 90% over it)")
def _gc2(s):
    on = [c for c in s.names("candle") if s.on(c, "tray")]
    return bool(on), f"on tray: {on or 'none'}; " + s.xy(
        "tray", *s.names("candle"))


@check("GC3", "the tray's footprint is >= 0.15 from every table edge")
def _gc3(s):
    c = edge_clearance(s, "tray")
    return c >= EDGE_CLEAR, f"clearance {_f(c)}; " + s.xy("tray")


@check("GC4", "the remote is at the front (y < D/3) on the left "
              "(x <= W/2 - 0.1)")
def _gc4(s):
    r = "remote_controller"
    return at_front(s, r) and left_side(s, r), s.xy(r)


@check("GC5", "the vase is in front of the magazines (nearer the front "
              "than all of them, x-ranges overlap one)")
def _gc5(s):
    mags = s.names("magazine")
    ok = bool(mags) and (
        all(s.ext("vase")[3] <= s.ext(m)[2] + TOL for m in mags)
        and any(_x_overlap(s, "vase", m) for m in mags))
    return ok, s.xy("vase", *mags)


@check("GC6", "one candle left of the tray, the other right of it (level), "
              "each within 0.2 of it")
def _gc6(s):
    c = s.names("candle")
    t = "tray"

    def flank(a, b):
        return (left_of(s, a, t) and right_of(s, b, t)
                and next_to(s, a, t) and next_to(s, b, t))
    ok = len(c) == 2 and (flank(c[0], c[1]) or flank(c[1], c[0]))
    gaps = ", ".join(f"{n} gap {_f(s.gap(n, t))}" for n in c)
    return ok, gaps + "; " + s.xy(t, *c)


@check("GC7", "the remote's centre is nearer the speaker's seat than any "
              "other object's")
def _gc7(s):
    r = "remote_controller"
    n = nearest_other(s, r)
    return closest_to_me(s, r), (f"remote {_f(s.reach(r))}, next {n} "
                                 f"{_f(s.reach(n))}")


@check("GC8", "every magazine is next to the tray (footprint gap <= 0.2)")
def _gc8(s):
    mags = s.names("magazine")
    gaps = [s.gap(m, "tray") for m in mags]
    ok = bool(mags) and max(gaps) <= NEXT_TO
    return ok, f"worst gap {_f(max(gaps))}; " + s.xy("tray", *mags)


# --- dressing ------------------------------------------------------------
@check("GT1", "every perfume's footprint is left of the mirror's "
              "(xmax <= mirror xmin + 0.05)")
def _gt1(s):
    ps = s.names("perfume")
    ok = bool(ps) and all(left_of(s, p, "mirror", level=False) for p in ps)
    return ok, s.xy("mirror", *ps)


@check("GT2", "the hairbrush is in the back-left corner (x < W/3, "
              "y > 2D/3)")
def _gt2(s):
    h = "hairbrush"
    return s.x(h) < s.W / 3 and at_back(s, h), s.xy(h)


@check("GT3", "the jewellery box is not at the front (y >= D/3)")
def _gt3(s):
    b = "jewellery_box"
    return s.y(b) >= s.D / 3, s.xy(b)


@check("GT4", "the serum lies between the cleanser and the moisturiser "
              "(projects inside their segment, within 0.15 of it)")
def _gt4(s):
    ok, t, off = between(s, "serum", "cleanser", "moisturiser")
    return ok, (f"t {_f(t)}, off {_f(off)}; "
                + s.xy("cleanser", "serum", "moisturiser"))


@check("GT5", "the watch is on the speaker's right (x >= W/2 + 0.1)")
def _gt5(s):
    return right_side(s, "watch"), s.xy("watch")


@check("GT6", "the make-up brush is left of the palette (footprint left, "
              "level)")
def _gt6(s):
    return left_of(s, "makeup_brush", "palette"), s.xy("makeup_brush",
                                                       "palette")


@check("GT7", "the mirror's centre is nearer the speaker's seat than any "
              "other object's")
def _gt7(s):
    n = nearest_other(s, "mirror")
    return closest_to_me(s, "mirror"), (
        f"mirror {_f(s.reach('mirror'))}, next {n} {_f(s.reach(n))}")


@check("GT8", "the cleanser is at the front (y < D/3) on the right "
              "(x >= W/2 + 0.1)")
def _gt8(s):
    c = "cleanser"
    return at_front(s, c) and right_side(s, c), s.xy(c)
