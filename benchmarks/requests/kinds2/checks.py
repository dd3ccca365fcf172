"""One objective geometric check per kinds2 request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``.  The
checks use only the unambiguous primitives of the shared layout API:
``s.W, s.D, s.x, s.y, s.ext, s.gap, s.d, s.names, s.xy`` and the object
names in ``s.o`` (the candidates of a superlative).  The word-predicates are
defined HERE, below, so that this docstring is exactly what is checked,
whatever thresholds the shared runner gives its own helpers.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "front" is the speaker's edge
and "left/right" are as the seated speaker sees them (the table's).
Positions are object centres; extents are the axis-aligned footprint
``s.ext(n)`` = (xmin, xmax, ymin, ymax); a "gap" is the shortest distance
between two footprints (0 when they touch or overlap).

Words -> geometry (thresholds a careful human would accept):
  A under / beneath / underneath B (kind 1): B stands on A: at least 80% of
                            B's footprint area lies over A's footprint (the
                            thing said to be below is the base)
  swap / switch round / trade places / the other way round (kind 2): the two
                            objects' order along the axis that separates
                            them by default turns round:
                              K5  my knife's centre left of my plate's centre
                                  and my fork's centre right of it (the fork
                                  and knife exchange sides of the plate);
                              K6  the mug-minus-lamp vector (centres) has a
                                  negative dot product with its default
                                  direction (+0.77, -0.65): by default the
                                  mug is right of and in front of the lamp;
                              K7  the vase's centre nearer the front than
                                  the tray's, and the vase not on the tray
                                  (<= 10% of it over the tray);
                              K8  the serum's centre left of the cleanser's
  X closest to / nearest Y (kind 3): X's footprint gap to Y is at most every
                            other object's gap to Y plus 0.02 (a tie counts:
                            the objects not named are all candidates; for the
                            magazines, Y's gap is to the nearest magazine)
  X the closest thing to me (kind 3): X's centre distance to the speaker's
                            seat (W/2, 0) is at most every other object's
                            plus 0.05
  left end / right end:     x < W/3  /  x > 2W/3   (the outer third)
  at opposite ends / at the other end to X / the opposite end from X
                            (kind 4): one of the two in the left third and
                            the other in the right third; for a group
                            (magazines) its mean centre x decides its end
  as far from X as possible, at the end: the same as the opposite end
  left side / right side:   x <= W/2 - 0.1  /  x >= W/2 + 0.1
  at the front / at the back:  y < D/3  /  y > 2D/3   (the near / far third)
  A right of B:             A's footprint lies right of B's, 0.05 tolerance
                            (xmin(A) >= xmax(B) - 0.05), and the two are
                            level: their y-ranges overlap
  A in front of B:          A's footprint lies nearer the front edge than
                            B's, 0.05 tolerance (ymax(A) <= ymin(B) + 0.05),
                            and their x-ranges overlap
  next to / beside / by:    footprint gap <= 0.2 (about 9 cm on a 3-unit
                            table of about 1.4 m)
  on the same side of the table as me (K25): both plates' centres in the
                            speaker's half, y < D/2
Whose object (dining): my plate = the serving plate nearest the speaker's
seat (W/2, 0); "my fork" / "my knife" = the object of that kind nearest
(centre distance) to my plate.
"""
import math

from family_defaults import checker  # noqa: E402

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
STANDS_ON = 0.8       # B on A: at least this share of B's area over A
OFF = 0.10            # "not on": at most this share of A's area over B
SIDE_MARGIN = 0.1     # left/right side: beyond W/2 -+ SIDE_MARGIN
TOL = 0.05            # footprint tolerance of right_of / in_front_of
NEXT_TO = 0.2         # next to: footprint gap <= NEXT_TO
GAP_TIE = 0.02        # "closest to Y": a gap this much above the best ties
REACH_TIE = 0.05      # "closest thing to me": a reach this much above ties


check = checker(CHECKS)  # registers each check below in CHECKS


# --- word-predicates -----------------------------------------------------
def left_side(s, n):
    return s.x(n) <= s.W / 2 - SIDE_MARGIN


def right_side(s, n):
    return s.x(n) >= s.W / 2 + SIDE_MARGIN


def left_end(s, n):
    return s.x(n) < s.W / 3


def right_end(s, n):
    return s.x(n) > 2 * s.W / 3


def at_front(s, n):
    return s.y(n) < s.D / 3


def at_back(s, n):
    return s.y(n) > 2 * s.D / 3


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


def over_share(s, a, b):
    """Share of a's footprint area that lies over b's footprint."""
    ax0, ax1, ay0, ay1 = s.ext(a)
    bx0, bx1, by0, by1 = s.ext(b)
    w = max(0.0, min(ax1, bx1) - max(ax0, bx0))
    h = max(0.0, min(ay1, by1) - max(ay0, by0))
    area = (ax1 - ax0) * (ay1 - ay0)
    return w * h / area if area > 0 else 0.0


def stands_on(s, top, base):
    return over_share(s, top, base) >= STANDS_ON


def reach(s, n):
    """Centre distance from the speaker's seat (W/2, 0)."""
    return math.hypot(s.x(n) - s.W / 2, s.y(n))


def opposite_ends(s, a, b):
    """a and b (names, or lists of names: their mean x) in opposite thirds."""
    def xa(v):
        vs = v if isinstance(v, list) else [v]
        if not vs:
            raise KeyError("an object of the group")
        return sum(s.x(n) for n in vs) / len(vs)
    xa_, xb_ = xa(a), xa(b)
    lo, hi = s.W / 3, 2 * s.W / 3
    return (xa_ < lo and xb_ > hi) or (xb_ < lo and xa_ > hi)


def gap_to(s, n, target):
    """Footprint gap from n to target (a name, or a list: the nearest one)."""
    ts = target if isinstance(target, list) else [target]
    if not ts:
        raise KeyError("the target")
    return min(s.gap(n, t) for t in ts)


def closest_to(s, n, target):
    """(ok, n's gap, the best other gap, its name): n's gap to target is at
    most every other object's gap plus GAP_TIE."""
    ts = target if isinstance(target, list) else [target]
    others = [o for o in s.o if o != n and o not in ts]
    g = gap_to(s, n, target)
    best = min(others, key=lambda o: gap_to(s, o, target))
    gb = gap_to(s, best, target)
    return g <= gb + GAP_TIE, g, gb, best


def my_plate(s, prefix="serving_plate"):
    """The plate nearest the speaker's seat at (W/2, 0)."""
    plates = s.names(prefix)
    if not plates:
        raise KeyError(prefix)
    return min(plates, key=lambda p: (s.x(p) - s.W / 2) ** 2 + s.y(p) ** 2)


def owned(s, prefix, plate):
    """The object named prefix* nearest (centre distance) to plate."""
    ns = s.names(prefix)
    if not ns:
        raise KeyError(prefix)
    return min(ns, key=lambda n: s.d(n, plate))


def _f(v):
    return f"{v:.2f}"


# ------------------------------------------- 1: stacking said from below
@check("K1", "the spoon stands on the napkin (>= 80% of it over the napkin)")
def _k1(s):
    sh = over_share(s, "spoon_1", "napkin_1")
    return sh >= STANDS_ON, f"spoon over napkin {sh:.0%}; " + s.xy(
        "spoon_1", "napkin_1")


@check("K2", "the lamp stands on the laptop (>= 80% of it over the laptop)")
def _k2(s):
    sh = over_share(s, "lamp", "laptop")
    return sh >= STANDS_ON, f"lamp over laptop {sh:.0%}; " + s.xy(
        "lamp", "laptop")


@check("K3", "the vase stands on the tray (>= 80% of it over the tray)")
def _k3(s):
    sh = over_share(s, "vase", "tray")
    return sh >= STANDS_ON, f"vase over tray {sh:.0%}; " + s.xy(
        "vase", "tray")


@check("K4", "the small perfume stands on the jewellery box (>= 80% of it "
             "over the box)")
def _k4(s):
    sh = over_share(s, "perfume_small", "jewellery_box")
    return sh >= STANDS_ON, f"perfume over box {sh:.0%}; " + s.xy(
        "perfume_small", "jewellery_box")


# ------------------------------------------------------------ 2: swapping
@check("K5", "my knife left of my plate's centre, my fork right of it")
def _k5(s):
    p = my_plate(s)
    fork, knife = owned(s, "fork", p), owned(s, "knife", p)
    ok = s.x(knife) < s.x(p) < s.x(fork)
    return ok, s.xy(knife, p, fork)


@check("K6", "mug and lamp the other way round: (mug - lamp) . (0.77, -0.65) "
             "< 0")
def _k6(s):
    dx, dy = s.x("mug") - s.x("lamp"), s.y("mug") - s.y("lamp")
    dot = dx * 0.767 + dy * -0.647
    return dot < 0, f"dot {_f(dot)}; " + s.xy("mug", "lamp")


@check("K7", "the vase nearer the front than the tray (centres) and not on "
             "it (<= 10% over it)")
def _k7(s):
    sh = over_share(s, "vase", "tray")
    ok = s.y("vase") < s.y("tray") and sh <= OFF
    return ok, f"vase over tray {sh:.0%}; " + s.xy("vase", "tray")


@check("K8", "the serum's centre left of the cleanser's")
def _k8(s):
    return s.x("serum") < s.x("cleanser"), s.xy("serum", "cleanser")


# ------------------------------------------ 3: superlatives of nearness
@check("K9", "the glass's gap to the plate is the smallest of all objects' "
             "(+0.02 tie)")
def _k9(s):
    ok, g, gb, best = closest_to(s, "glass_1", "serving_plate_1")
    return ok, (f"glass gap {_f(g)}, best other {best} {_f(gb)}; "
                + s.xy("glass_1", "serving_plate_1"))


@check("K10", "the mug's centre is the nearest to the speaker's seat (+0.05 "
              "tie)")
def _k10(s):
    others = [o for o in s.o if o != "mug"]
    best = min(others, key=lambda o: reach(s, o))
    rm, rb = reach(s, "mug"), reach(s, best)
    return rm <= rb + REACH_TIE, (f"mug reach {_f(rm)}, best other {best} "
                                  f"{_f(rb)}; " + s.xy("mug", best))


@check("K11", "the vase's gap to the magazines is the smallest of all "
              "non-magazine objects' (+0.02 tie)")
def _k11(s):
    mags = s.names("magazine")
    ok, g, gb, best = closest_to(s, "vase", mags)
    return ok, (f"vase gap {_f(g)}, best other {best} {_f(gb)}; "
                + s.xy("vase", *mags))


@check("K12", "the lipstick's gap to the mirror is the smallest of all "
              "objects' (+0.02 tie)")
def _k12(s):
    ok, g, gb, best = closest_to(s, "lipstick", "mirror")
    return ok, (f"lipstick gap {_f(g)}, best other {best} {_f(gb)}; "
                + s.xy("lipstick", "mirror"))


# ------------------------------------------------------ 4: relative ends
@check("K13", "the two plates at opposite ends (one x < W/3, other x > 2W/3)")
def _k13(s):
    ok = opposite_ends(s, "serving_plate_1", "serving_plate_2")
    return ok, s.xy("serving_plate_1", "serving_plate_2")


@check("K14", "lamp and mug at opposite ends (one x < W/3, other x > 2W/3)")
def _k14(s):
    return opposite_ends(s, "lamp", "mug"), s.xy("lamp", "mug")


@check("K15", "vase and magazines (mean x) at opposite ends")
def _k15(s):
    mags = s.names("magazine")
    return opposite_ends(s, "vase", mags), s.xy("vase", *mags)


@check("K16", "palette and hairbrush at opposite ends (one x < W/3, other "
              "x > 2W/3)")
def _k16(s):
    return opposite_ends(s, "palette", "hairbrush"), s.xy(
        "palette", "hairbrush")


# ------------------------------------------------------------ 5: contrast
@check("K17", "the napkin is right of the plate (footprint right, level)")
def _k17(s):
    return right_of(s, "napkin_1", "serving_plate_1"), s.xy(
        "napkin_1", "serving_plate_1")


@check("K18", "the mug is on the left side (x <= W/2 - 0.1)")
def _k18(s):
    return left_side(s, "mug"), s.xy("mug")


@check("K19", "every magazine is at the front (y < D/3)")
def _k19(s):
    mags = s.names("magazine")
    ok = bool(mags) and all(at_front(s, m) for m in mags)
    return ok, s.xy(*mags)


@check("K20", "the hairbrush is at the back (y > 2D/3)")
def _k20(s):
    return at_back(s, "hairbrush"), s.xy("hairbrush")


# ------------------------------------------- 6: moving verbs + adverbs
@check("K21", "the spoon is next to the fork (footprint gap <= 0.2)")
def _k21(s):
    g = s.gap("spoon_1", "fork_1")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("spoon_1", "fork_1")


@check("K22", "the laptop is at the right end (x > 2W/3)")
def _k22(s):
    return right_end(s, "laptop"), s.xy("laptop")


@check("K23", "the remote is next to the vase (footprint gap <= 0.2)")
def _k23(s):
    g = s.gap("remote_controller", "vase")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("remote_controller", "vase")


@check("K24", "the watch is next to the hairbrush (footprint gap <= 0.2)")
def _k24(s):
    g = s.gap("watch", "hairbrush")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("watch", "hairbrush")


# ---------------------------------------------------------------- 7: typos
@check("K25", "both plates on the speaker's half (y < D/2)")
def _k25(s):
    plates = s.names("serving_plate")
    ok = len(plates) == 2 and all(s.y(p) < s.D / 2 for p in plates)
    return ok, s.xy(*plates)


@check("K26", "the lamp is next to the keyboard (footprint gap <= 0.2)")
def _k26(s):
    g = s.gap("lamp", "keyboard")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("lamp", "keyboard")


@check("K27", "the tray is on the right side (x >= W/2 + 0.1)")
def _k27(s):
    return right_side(s, "tray"), s.xy("tray")


@check("K28", "the serum is in front of the mirror (nearer the front edge, "
              "x-ranges overlap)")
def _k28(s):
    return in_front_of(s, "serum", "mirror"), s.xy("serum", "mirror")
