"""One objective geometric check per request of the fourth held-out set (see requests.py).

Each check takes the layout object ``s`` (the shared runner's ``Layout``) and
returns ``(ok, measured)``.  The checks use only the plain primitives of that
class: ``s.W, s.D, s.x, s.y, s.ext, s.gap, s.on, s.names, s.xy``, and ``s.o``
only for the names of the objects on the table.  The word-predicates are
defined HERE, below, so that this docstring is exactly what is checked,
whatever thresholds the runner or other sets use.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "left/right", "front/back",
"far side" and "closer to me" are the speaker's (with one diner the speaker
is that diner).  Positions are object centres; extents are the axis-aligned
footprint ``s.ext(n)`` = (xmin, xmax, ymin, ymax).  As a scale, the 3-unit
table is taken as about 1.4 m, so a hand's width (about 9 cm) is about 0.2;
0.15 is accepted as "a hand's width or so".

Words -> geometry (the tolerance a reasonable person would accept):
  left end / right end:     x < W/3  /  x > 2W/3   (the outer third)
  at the front (edge) / at the back:  y < D/3  /  y > 2D/3
  corner (front|back, left|right):  both, e.g. front-right: x > 2W/3, y < D/3
  front and centre (YT7):   W/3 < x < 2W/3 and y < D/3
  A left of B / A right of B (YD1, YS3, YC2):  A's footprint lies left
                            (right) of B's, 0.05 tolerance
                            (xmax(A) <= xmin(B) + 0.05), and the two are
                            level: their y-ranges overlap
  A in front of B / A behind B (YS4, YS8, YC5, YT2, YT3, YT6):  A's
                            footprint lies nearer to (farther from) the front
                            edge than B's, 0.05 tolerance, and their x-ranges
                            overlap (A is straight in front of / behind B)
  above the plate (YD2):    the diner's far side of it: the spoon behind the
                            plate (as above) and its footprint within 0.25
                            of the plate's
  right behind / just to the right of / right by / next to:  the footprint
                            gap <= 0.2, on top of the relation named
  out past the right-hand edge of the monitor (YS2):  the lamp's footprint
                            starts right of the monitor's right edge:
                            xmin(lamp) >= xmax(monitor) - 0.05 (any depth)
  well back, at least halfway across the table (YD3):  the glass's centre
                            y >= D/2 - 0.05
  nearest the plate / further out than it (YD4):  spoon and knife on the same
                            side of the plate's centre, and the spoon's centre
                            nearer the plate's centre along x than the knife's
  both places along the front edge, side by side (YD5):  both plates' centres
                            at the front (y < D/3)
  one place at each end (YD6):  one plate at the left end, the other at the
                            right end
  on the far side but moved along to the right, the plates not lining up
  (YD7):                    one plate on the near half (y < D/2), the other
                            on the far half, and the far plate's footprint
                            lies right of the near plate's x-range:
                            xmin(far) >= xmax(near) - 0.05
  the glasses together, right next to each other (YD8):  gap <= 0.2
  leave a hand's width behind the monitor (YS5):  D - ymax(monitor) >= 0.15
  all together in the front right-hand corner (YS7):  each of the three
                            centres in the front-right corner
  a clear space between keyboard and laptop at least as deep as the keyboard
  (YS8):                    the laptop behind the keyboard, and
                            ymin(laptop) - ymax(keyboard) >= the keyboard's
                            depth (ymax - ymin) - 0.05
  on top of the magazine pile (YC1):  s.on(remote, m) for some magazine m
                            (>= 90% of the remote's footprint over it)
  on the tray (YC3):        s.on(vase, tray)
  either side of the tray, one on its left and one on its right (YC2):
                            one candle left of the tray, the other right of
                            it (footprints, level, as above)
  the magazine stack in the front left corner (YC4):  every magazine's
                            centre in the front-left corner
  pull the tray back from the front edge a hand's width or so (YC6):
                            ymin(tray) >= 0.15
  both candles at the opposite end from the magazines (YC7):  every magazine
                            centre on one half (x < W/2, or x > W/2) and
                            every candle in the outer third at the other end
                            (x > 2W/3, or x < W/3)
  right at the back edge (YC8):  ymax(vase) >= D - 0.1
  biggest bottle closest to the mirror, smallest furthest out (YT1):
                            footprint gaps to the mirror strictly increasing
                            large < medium < small (either side of it)
  all the bottles on one side of the mirror (YT4):  the six bottles'
                            centres (moisturiser, cleanser, serum, the three
                            perfumes) all right of the mirror's xmax, or all
                            left of its xmin
Whose object (dining): with one diner the names end in _1; with two, the
checks are about both settings at once (both plates, both glasses), and
"the other place" of YD7 is the plate on the far half, so no owner needs to
be decided.
"""

from family_defaults import checker

CHECKS = {}

# --- thresholds (see the docstring) -------------------------------------
TOL = 0.05            # footprint tolerance of left_of / in_front_of / behind
NEXT_TO = 0.2         # next to / right by / right behind: footprint gap <= NEXT_TO
ABOVE = 0.25          # YD2: a spoon "above the plate" within this of it
HAND = 0.15           # "a hand's width or so"
BACK_EDGE = 0.1       # YC8: "right at the back edge": ymax >= D - BACK_EDGE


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


def near_half(s, n):
    return s.y(n) < s.D / 2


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


# --- dining: one diner ---------------------------------------------------
@check("YD1", "knife and fork swapped: the knife left of the plate, the fork "
              "right of it (footprints, level)")
def _yd1(s):
    p, k, f = one(s, "serving_plate"), one(s, "knife"), one(s, "fork")
    ok = left_of(s, k, p) and right_of(s, f, p)
    return ok, s.xy(p, k, f)


@check("YD2", "the spoon above the plate: behind it (x-ranges overlap) and "
              "within 0.25 of it")
def _yd2(s):
    p, sp = one(s, "serving_plate"), one(s, "spoon")
    g = s.gap(sp, p)
    ok = behind(s, sp, p) and g <= ABOVE
    return ok, f"gap {_f(g)}; " + s.xy(p, sp)


@check("YD3", "the glass at least halfway across the table (y >= D/2 - 0.05)")
def _yd3(s):
    g = one(s, "glass")
    return s.y(g) >= s.D / 2 - TOL, s.xy(g)


@check("YD4", "spoon and knife on the same side of the plate, the spoon "
              "nearer the plate along x")
def _yd4(s):
    p, sp, k = one(s, "serving_plate"), one(s, "spoon"), one(s, "knife")
    ds, dk = s.x(sp) - s.x(p), s.x(k) - s.x(p)
    ok = ds * dk > 0 and abs(ds) < abs(dk)
    return ok, f"dx spoon {_f(ds)}, knife {_f(dk)}; " + s.xy(p, sp, k)


# --- dining: two diners --------------------------------------------------
@check("YD5", "both plates at the front (y < D/3)")
def _yd5(s):
    a, b = two(s, "serving_plate")
    return at_front(s, a) and at_front(s, b), s.xy(a, b)


@check("YD6", "one plate at the left end (x < W/3), the other at the right "
              "end (x > 2W/3)")
def _yd6(s):
    a, b = two(s, "serving_plate")
    ok = ((left_end(s, a) and right_end(s, b))
          or (left_end(s, b) and right_end(s, a)))
    return ok, s.xy(a, b)


@check("YD7", "plates on opposite halves, the far plate's footprint right of "
              "the near plate's x-range")
def _yd7(s):
    a, b = two(s, "serving_plate")
    if near_half(s, a) == near_half(s, b):
        return False, "both plates on one half; " + s.xy(a, b)
    near, far = (a, b) if near_half(s, a) else (b, a)
    ok = s.ext(far)[0] >= s.ext(near)[1] - TOL
    return ok, (f"far xmin {_f(s.ext(far)[0])}, near xmax "
                f"{_f(s.ext(near)[1])}; " + s.xy(near, far))


@check("YD8", "the two glasses next to each other (footprint gap <= 0.2)")
def _yd8(s):
    a, b = two(s, "glass")
    g = s.gap(a, b)
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy(a, b)


# --- study ---------------------------------------------------------------
@check("YS1", "the mug next to the lamp (footprint gap <= 0.2)")
def _ys1(s):
    g = s.gap("mug", "lamp")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("mug", "lamp")


@check("YS2", "the lamp's footprint past the monitor's right edge "
              "(xmin(lamp) >= xmax(monitor) - 0.05)")
def _ys2(s):
    lx, mx = s.ext("lamp")[0], s.ext("monitor")[1]
    return lx >= mx - TOL, (f"lamp xmin {_f(lx)}, monitor xmax {_f(mx)}; "
                            + s.xy("lamp", "monitor"))


@check("YS3", "the mouse right of the laptop (footprint right, level) and "
              "next to it (gap <= 0.2)")
def _ys3(s):
    g = s.gap("mouse", "laptop")
    ok = right_of(s, "mouse", "laptop") and g <= NEXT_TO
    return ok, f"gap {_f(g)}; " + s.xy("mouse", "laptop")


@check("YS4", "the monitor behind the keyboard (x-ranges overlap) and next "
              "to it (gap <= 0.2)")
def _ys4(s):
    g = s.gap("monitor", "keyboard")
    ok = behind(s, "monitor", "keyboard") and g <= NEXT_TO
    return ok, f"gap {_f(g)}; " + s.xy("monitor", "keyboard")


@check("YS5", "at least 0.15 clear behind the monitor (D - ymax >= 0.15)")
def _ys5(s):
    clear = s.D - s.ext("monitor")[3]
    return clear >= HAND, f"clear behind {_f(clear)}; " + s.xy("monitor")


@check("YS6", "the keyboard at the left end (x < W/3)")
def _ys6(s):
    return left_end(s, "keyboard"), s.xy("keyboard")


@check("YS7", "mouse, mug and lamp all in the front-right corner (x > 2W/3, "
              "y < D/3)")
def _ys7(s):
    ns = ["mouse", "mug", "lamp"]
    out = [n for n in ns if not corner(s, n, "front", "right")]
    return not out, f"outside the corner: {out or 'none'}; " + s.xy(*ns)


@check("YS8", "the laptop behind the keyboard with a clear gap >= the "
              "keyboard's depth - 0.05")
def _ys8(s):
    _, _, ky0, ky1 = s.ext("keyboard")
    g = s.ext("laptop")[2] - ky1
    need = (ky1 - ky0) - TOL
    ok = behind(s, "laptop", "keyboard") and g >= need
    return ok, (f"gap {_f(g)}, needed {_f(need)}; "
                + s.xy("keyboard", "laptop"))


# --- coffee --------------------------------------------------------------
@check("YC1", "the remote on a magazine (>= 90% of it over one)")
def _yc1(s):
    ms = s.names("magazine")
    on = [m for m in ms if s.on("remote_controller", m)]
    return bool(on), (f"on {on or 'no magazine'}; "
                      + s.xy("remote_controller", *ms))


@check("YC2", "one candle left of the tray, the other right of it "
              "(footprints, level)")
def _yc2(s):
    a, b = two(s, "candle")
    ok = ((left_of(s, a, "tray") and right_of(s, b, "tray"))
          or (left_of(s, b, "tray") and right_of(s, a, "tray")))
    return ok, s.xy("tray", a, b)


@check("YC3", "the vase on the tray (>= 90% of it over the tray)")
def _yc3(s):
    return s.on("vase", "tray"), s.xy("vase", "tray")


@check("YC4", "every magazine in the front-left corner (x < W/3, y < D/3)")
def _yc4(s):
    ms = s.names("magazine")
    ok = bool(ms) and all(corner(s, m, "front", "left") for m in ms)
    return ok, s.xy(*ms)


@check("YC5", "the keys behind the vase (farther from the front, x-ranges "
              "overlap)")
def _yc5(s):
    return behind(s, "keys", "vase"), s.xy("keys", "vase")


@check("YC6", "the tray's front edge at least 0.15 from the table's "
              "(ymin >= 0.15)")
def _yc6(s):
    y0 = s.ext("tray")[2]
    return y0 >= HAND, f"tray ymin {_f(y0)}; " + s.xy("tray")


@check("YC7", "the magazines on one half, both candles in the outer third "
              "at the other end")
def _yc7(s):
    ms, cs = s.names("magazine"), s.names("candle")
    if not ms or not cs:
        raise KeyError("magazine" if not ms else "candle")
    left = (all(s.x(m) < s.W / 2 for m in ms)
            and all(right_end(s, c) for c in cs))
    right = (all(s.x(m) > s.W / 2 for m in ms)
             and all(left_end(s, c) for c in cs))
    return left or right, s.xy(*cs, *ms)


@check("YC8", "the vase right at the back edge (ymax >= D - 0.1)")
def _yc8(s):
    y1 = s.ext("vase")[3]
    return y1 >= s.D - BACK_EDGE, f"vase ymax {_f(y1)}; " + s.xy("vase")


# --- dressing ------------------------------------------------------------
PERFUMES = ["perfume_small", "perfume_medium", "perfume_large"]
BOTTLES = ["moisturiser", "cleanser", "serum", *PERFUMES]


@check("YT1", "gaps to the mirror strictly increasing: large < medium < "
              "small")
def _yt1(s):
    g = {n: s.gap(n, "mirror") for n in PERFUMES}
    ok = g["perfume_large"] < g["perfume_medium"] < g["perfume_small"]
    return ok, " ".join(f"{n} gap {_f(v)}" for n, v in g.items())


@check("YT2", "the watch behind the jewellery box (farther from the front, "
              "x-ranges overlap)")
def _yt2(s):
    return (behind(s, "watch", "jewellery_box"),
            s.xy("watch", "jewellery_box"))


@check("YT3", "the mirror behind the palette (x-ranges overlap) and next to "
              "it (gap <= 0.2)")
def _yt3(s):
    g = s.gap("mirror", "palette")
    ok = behind(s, "mirror", "palette") and g <= NEXT_TO
    return ok, f"gap {_f(g)}; " + s.xy("mirror", "palette")


@check("YT4", "all six bottles' centres on one side of the mirror (all > "
              "its xmax or all < its xmin)")
def _yt4(s):
    x0, x1, _, _ = s.ext("mirror")
    ok = (all(s.x(b) > x1 for b in BOTTLES)
          or all(s.x(b) < x0 for b in BOTTLES))
    return ok, f"mirror x {_f(x0)}..{_f(x1)}; " + s.xy(*BOTTLES)


@check("YT5", "the hairbrush in the back-right corner (x > 2W/3, y > 2D/3)")
def _yt5(s):
    return corner(s, "hairbrush", "back", "right"), s.xy("hairbrush")


@check("YT6", "the serum in front of the mirror (nearer the front, x-ranges "
              "overlap)")
def _yt6(s):
    return in_front_of(s, "serum", "mirror"), s.xy("serum", "mirror")


@check("YT7", "the jewellery box front and centre (W/3 < x < 2W/3, "
              "y < D/3)")
def _yt7(s):
    ok = mid_x(s, "jewellery_box") and at_front(s, "jewellery_box")
    return ok, s.xy("jewellery_box")


@check("YT8", "the palette next to the jewellery box (footprint gap <= 0.2)")
def _yt8(s):
    g = s.gap("palette", "jewellery_box")
    return g <= NEXT_TO, f"gap {_f(g)}; " + s.xy("palette", "jewellery_box")
