"""One objective geometric check per held-out request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``.  The
checks use only the unambiguous primitives of the shared layout API:
``s.W, s.D, s.x, s.y, s.ext, s.gap, s.on, s.d, s.names, s.xy`` (``s.o`` is
not needed).  The word-predicates are defined HERE, below, so that this
docstring is exactly what is checked, whatever thresholds the shared runner
gives its own ``left_side`` / ``next_to`` / ... helpers.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y, unless the request says
otherwise; "left/right" are the speaker's (the table's), except where a
request names another person's left/right (HD7).  Positions are object
centres; extents are the axis-aligned footprint ``s.ext(n)`` =
(xmin, xmax, ymin, ymax).

Words -> geometry (thresholds a careful human would accept):
  left side / right side:   x <= W/2 - 0.1  /  x >= W/2 + 0.1
                            (within 0.1 of the middle line still reads as
                            "in the middle", so it does not count as a side)
  left end / right end:     x < W/3  /  x > 2W/3   (the outer third)
  at the front / at the back:  y < D/3  /  y > 2D/3   (the near / far third;
                            "by the far edge" is read the same as "at the
                            back": a third is how far a person would accept)
  corner (front|back, left|right):  both of the above, e.g. back-left corner:
                            x < W/3 and y > 2D/3
  A left of B / A right of B:  A's footprint lies left (right) of B's, with a
                            0.05 tolerance (xmax(A) <= xmin(B) + 0.05), and
                            the two are level: their y-ranges overlap
  A in front of B / A behind B:  A's footprint lies nearer to (farther from)
                            the front edge than B's, 0.05 tolerance, and
                            their x-ranges overlap
  next to / beside:         footprint gap <= 0.2 (about 9 cm on a 3-unit
                            table of about 1.4 m)
  side by side (HS5):       the "right of" test above (level, no x-overlap)
  on / on top of:           s.on(a, b): >= 90% of A's footprint over B's
  not on / off:             <= 10% of A's footprint area over B's
  not stacked (HC2):        every pair of magazines overlaps <= 10% of a
                            magazine's footprint
  opposite end (HS8):       one object in the left third, the other in the
                            right third
  order left to right:      centres' x strictly increasing in that order
  closest to the plate:     smaller footprint gap to the plate
Whose object (dining): my plate = the serving plate nearest the speaker's
seat (W/2, 0); the guest's plate = the other one; "my knife" / "her knife" /
"my glass" = the object of that kind nearest to that plate.
"""

from family_defaults import checker  # noqa: E402

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
SIDE_MARGIN = 0.1     # left/right side: beyond W/2 -+ SIDE_MARGIN
TOL = 0.05            # footprint tolerance of left_of / in_front_of / behind
NEXT_TO = 0.2         # next to: footprint gap <= NEXT_TO
OFF = 0.10            # "not on": at most this share of A's area over B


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
@check("HD1", "the fork is not on the napkin (<= 10% of it over the napkin)")
def _hd1(s):
    share = over_share(s, "fork_1", "napkin_1")
    return share <= OFF, (f"fork over napkin {share:.0%}; "
                          + s.xy("fork_1", "napkin_1"))


@check("HD2", "my knife (nearest my plate) lies on a napkin")
def _hd2(s):
    plate = my_plate(s)
    knife = owned(s, "knife", plate)
    on = [n for n in s.names("napkin") if s.on(knife, n)]
    shares = ", ".join(f"{n} {over_share(s, knife, n):.0%}"
                       for n in s.names("napkin"))
    return bool(on), f"{knife} over {shares}; " + s.xy(knife, plate)


@check("HD3", "the glass is left of the plate (footprint left, level)")
def _hd3(s):
    ok = left_of(s, "glass_1", "serving_plate_1")
    return ok, s.xy("glass_1", "serving_plate_1")


@check("HD4", "knife and spoon right of the plate, spoon nearer the plate")
def _hd4(s):
    p = "serving_plate_1"
    both_right = s.x("knife_1") > s.x(p) and s.x("spoon_1") > s.x(p)
    gs, gk = s.gap("spoon_1", p), s.gap("knife_1", p)
    ok = both_right and s.x("spoon_1") < s.x("knife_1") and gs < gk
    return ok, (f"gap spoon {_f(gs)} knife {_f(gk)}; "
                + s.xy(p, "spoon_1", "knife_1"))


@check("HD5", "my plate is at the left end (x < W/3) at the front (y < D/3)")
def _hd5(s):
    p = "serving_plate_1"
    return corner(s, p, "front", "left"), s.xy(p)


@check("HD6", "the friend's plate is at the end to my right (x > 2W/3), "
              "on the far half (y > D/2)")
def _hd6(s):
    g = guest_plate(s)
    ok = right_end(s, g) and s.y(g) > s.D / 2
    return ok, s.xy(g, my_plate(s))


@check("HD7", "the guest's knife is on her left = table-right of her plate "
              "(she sits at the back, facing the speaker)")
def _hd7(s):
    g = guest_plate(s)
    knife = owned(s, "knife", g)
    ok = s.y(g) > s.D / 2 and right_of(s, knife, g)
    return ok, s.xy(knife, g)


@check("HD8", "my glass is behind my plate (farther from me, x-ranges "
              "overlap) and still on my half")
def _hd8(s):
    p = my_plate(s)
    glass = owned(s, "glass", p)
    ok = behind(s, glass, p) and s.y(glass) < s.D / 2
    return ok, s.xy(glass, p)


# --- study ---------------------------------------------------------------
@check("HS1", "the mouse is left of the keyboard (footprint left, level)")
def _hs1(s):
    return left_of(s, "mouse", "keyboard"), s.xy("mouse", "keyboard")


@check("HS2", "the laptop is at the left end (x < W/3)")
def _hs2(s):
    return left_end(s, "laptop"), s.xy("laptop")


@check("HS3", "the lamp is in the back-left corner (x < W/3, y > 2D/3)")
def _hs3(s):
    return corner(s, "lamp", "back", "left"), s.xy("lamp")


@check("HS4", "the mug is next to the lamp (footprint gap <= 0.2)")
def _hs4(s):
    g = s.gap("mug", "lamp")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("mug", "lamp")


@check("HS5", "monitor and laptop side by side, the monitor right of the "
              "laptop (no x-overlap, level)")
def _hs5(s):
    return right_of(s, "monitor", "laptop"), s.xy("monitor", "laptop")


@check("HS6", "the keyboard is on the right side (x >= W/2 + 0.1)")
def _hs6(s):
    return right_side(s, "keyboard"), s.xy("keyboard")


@check("HS7", "the lamp is left of the monitor (footprint left, level)")
def _hs7(s):
    return left_of(s, "lamp", "monitor"), s.xy("lamp", "monitor")


@check("HS8", "mug and mouse at opposite ends (one x < W/3, other x > 2W/3)")
def _hs8(s):
    ok = ((left_end(s, "mug") and right_end(s, "mouse"))
          or (right_end(s, "mug") and left_end(s, "mouse")))
    return ok, s.xy("mug", "mouse")


# --- coffee --------------------------------------------------------------
@check("HC1", "the remote is off the tray (<= 10% over it) and next to it "
              "(gap <= 0.2)")
def _hc1(s):
    r, t = "remote_controller", "tray"
    share, g = over_share(s, r, t), s.gap(r, t)
    ok = share <= OFF and g <= NEXT_TO
    return ok, f"over tray {share:.0%}, gap {_f(g)}; " + s.xy(r, t)


@check("HC2", "no magazine overlaps another by more than 10%")
def _hc2(s):
    mags = s.names("magazine")
    worst, pair = 0.0, ""
    for i, a in enumerate(mags):
        for b in mags[i + 1:]:
            share = max(over_share(s, a, b), over_share(s, b, a))
            if share > worst:
                worst, pair = share, f"{a}/{b}"
    return worst <= OFF, f"worst overlap {worst:.0%} {pair}; " + s.xy(*mags)


@check("HC3", "the vase is at the right end (x > 2W/3)")
def _hc3(s):
    return right_end(s, "vase"), s.xy("vase")


@check("HC4", "both candles are left of the vase (footprint left, level)")
def _hc4(s):
    ok = all(left_of(s, c, "vase") for c in s.names("candle"))
    return ok, s.xy("vase", *s.names("candle"))


@check("HC5", "the tray is at the back (y > 2D/3)")
def _hc5(s):
    return at_back(s, "tray"), s.xy("tray")


@check("HC6", "the tray is in the front-left corner (x < W/3, y < D/3)")
def _hc6(s):
    return corner(s, "tray", "front", "left"), s.xy("tray")


@check("HC7", "the keys are right of the remote (footprint right, level)")
def _hc7(s):
    ok = right_of(s, "keys", "remote_controller")
    return ok, s.xy("keys", "remote_controller")


@check("HC8", "every magazine is at the front (y < D/3) on the right side "
              "(x >= W/2 + 0.1)")
def _hc8(s):
    mags = s.names("magazine")
    ok = bool(mags) and all(at_front(s, m) and right_side(s, m) for m in mags)
    return ok, s.xy(*mags)


# --- dressing ------------------------------------------------------------
@check("HT1", "the mirror is at the left end (x < W/3)")
def _ht1(s):
    return left_end(s, "mirror"), s.xy("mirror")


@check("HT2", "perfumes left to right: large, medium, small")
def _ht2(s):
    order = ["perfume_large", "perfume_medium", "perfume_small"]
    xs = [s.x(n) for n in order]
    return xs[0] < xs[1] < xs[2], s.xy(*order)


@check("HT3", "the jewellery box is in the back-right corner (x > 2W/3, "
              "y > 2D/3)")
def _ht3(s):
    return corner(s, "jewellery_box", "back", "right"), s.xy("jewellery_box")


@check("HT4", "the watch is on the jewellery box (>= 90% over it)")
def _ht4(s):
    share = over_share(s, "watch", "jewellery_box")
    return (s.on("watch", "jewellery_box"),
            f"over box {share:.0%}; " + s.xy("watch", "jewellery_box"))


@check("HT5", "the hairbrush is next to the mirror (footprint gap <= 0.2)")
def _ht5(s):
    g = s.gap("hairbrush", "mirror")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("hairbrush", "mirror")


@check("HT6", "the moisturiser is next to the palette (footprint gap <= 0.2)")
def _ht6(s):
    g = s.gap("moisturiser", "palette")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("moisturiser", "palette")


@check("HT7", "the palette is on the right side (x >= W/2 + 0.1)")
def _ht7(s):
    return right_side(s, "palette"), s.xy("palette", "mirror")


@check("HT8", "the lipstick is in front of the palette (nearer the front "
              "edge, x-ranges overlap)")
def _ht8(s):
    return in_front_of(s, "lipstick", "palette"), s.xy("lipstick", "palette")
