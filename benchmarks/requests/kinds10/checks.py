"""One objective geometric check per kinds10 request (see requests.py).

Each check takes the layout object ``s`` and returns ``(ok, measured)``, and
judges the WHOLE wish: every part of it must hold.  The checks use only the
primitives of the shared layout API: ``s.W, s.D, s.x, s.y, s.ext, s.gap,
s.share, s.names, s.xy`` and the objects' poses and sizes in ``s.o`` (for
long axes).  The word-predicates are defined HERE, below, so that this
docstring is exactly what is checked, whatever thresholds the shared runner
gives its own helpers.  A missing object fails the check (``KeyError`` ->
``(False, "missing object ...")``, family_defaults.checker) instead of
raising.

Frame: table W x D (3.0 x 2.0; dressing 3.0 x 1.5), origin at the front-left
corner, x to the right, y away from the viewer.  The speaker sits at the
middle of the front edge, (W/2, 0), facing +y; "front", "my edge", "the front
of the desk / table" are the edge y = 0, and "left/right" are as the seated
speaker sees them (the table's; the one diner of DINING_ONE sits at the
front, so his left is the table's left).  Positions are object centres;
extents are the axis-aligned footprint ``s.ext(n)`` = (xmin, xmax, ymin,
ymax); a "gap" is the shortest distance between two footprints (0 when they
touch or overlap); a "share" is the part of one footprint lying over
another's.

Scale (as kinds9): the 3-unit table is taken as about 1.4 m, so 1 unit is
about 46.7 cm and 1 cm is 3/140 = 0.0214 units; the 1.5 m reading is 1 cm =
3/150 = 0.02 units.  An inch 2.54 cm, a foot 30.48 cm, a hand width / a
hand's width about 9 cm.  Tolerances, fair to a reasonable reading:
  "at least X" / "X or more" / "X clear of":  >= X at the 1.5 m reading
      (about 7 % short of the 1.4 m reading);
  "within X" / "no more than X":  <= X at the 1.4 m reading + 0.02 (~1 cm);
each stated length is physically possible at the 1.4 m reading: the
self-test's hand-made layouts meet every one there too (``STRICT``).

Words -> geometry (thresholds a careful human would accept):
  Places:
    left end / right end:          x < W/3  /  x > 2W/3   (the outer third)
    left side (half) of the desk:  x <= W/2 - 0.1
    at the front:                  y <= D/3
    at the back / back side:       y >= 2D/3
    the back half:                 y >= D/2
    a corner:                      both coordinates in the outer quarter:
                                   x <= W/4 or x >= 3W/4, y <= D/4 or
                                   y >= 3D/4
    the middle of the table:       |x - W/2| <= W/4 and |y - D/2| <= D/6
    off X:                         share of A over X <= 0.1
  Sides of a thing X (kinds 2, 4, 6):
    A on X's left / right:         clear of X on that side: xmax(A) <=
                                   xmin(X) + 0.05 / xmin(A) >= xmax(X) -
                                   0.05, and beside it, not diagonally in
                                   front or behind: y(A) within X's y-range
                                   widened by 0.1 each side
    A in front of / behind X:      ymax(A) <= ymin(X) + 0.05 / ymin(A) >=
                                   ymax(X) - 0.05, and x(A) within X's
                                   x-range widened by 0.1 each side
    near enough:                   kind 2 (loose): gap <= 0.4 (~19 cm);
                                   kind 4 ("next to", "beside", "at X's
                                   side"): gap <= 0.3 (~14 cm)
  Kind 1, a bound on a distance (a footprint's distance to an edge, or a
    footprint gap):
        the glass 30 cm or more in from my (the speaker's, front) edge
            (J1): ymin(glass) >= 0.60
        the mug no more than 4 inches back from the desk's front (J2):
            ymin(mug) <= 0.238
        the vase at least a foot clear of both candles (J3): its gap to
            each candle >= 0.610
        the serum within two hand widths of the right-hand edge, the edge
            named in the sentence before (J4): W - xmax(serum) <= 0.406
  Kind 2, two things round a third: one of the two at each named side of
    the third, in either assignment (the words do not say which goes where);
    each at its side as above, gap <= 0.4.
        the candles one either side (left and right) of the tray (J5)
        the mouse and the mug one left, one right of the laptop (J6)
        the spoon and the glass one each side (left, right) of the plate (J7)
        the lipstick and the makeup brush one in front of the palette, one
            behind it (J8)
  Kind 3, a pronoun for the previous sentence's subject: the SUBJECT meets
    the wish (the nearest noun moved instead leaves the subject failing it).
        the watch (not the perfume) within a hand's width of the hairbrush:
            gap <= 0.213 (9 cm + 1 cm) (J9)
        the lamp (not the monitor) at the left end (J10)
        the remote (not the tray) off the tray AND at the right end (J11)
        the knife (not the glass) lying crossways, parallel with the
            speaker's edge: its long axis within 10 degrees of the x axis
            (J12)
  Kind 4, a side of another object, "its" = that object: on that side of
    it as above, gap <= 0.3.
        the mug on the laptop's left (J13); the vase on the tray's left
        (J14); the watch on the jewellery box's left (J15); the glass on the
        plate's left (J16)
  Kind 5, a group named before picked back up: EVERY member at the place.
        both candles in the back right corner (J17)
        serum, cleanser and moisturiser all at the front (J18)
        the mouse and the mug on the left side (J19)
        both glasses in the middle, between the plates: the middle of the
            table (J20)
  Kind 6, centred on / with / lined up with the middle of X, on a side of
    X: on that side of X (front / behind as above), centred: |x(A) - x(X)|
    <= 0.08 (~3.7 cm) (X's own centre, not the table's), gap <= 0.4; for
    the magazine pile X is the box round the four magazines.
        the mug behind the mouse, centred on it (J21)
        the vase in front of the magazine pile, centred with it (J22)
        the large perfume behind the hairbrush, lined up with its middle
            (J23)
        the glass behind the knife, centred on the knife (J24)
  Kind 7, the speaker's own place moved:
        my place on the opposite (far, back) side (J25, one diner): the
            plate at the back (y >= 2D/3), and the napkin, fork, knife, spoon and glass each
            in the back half (y >= D/2) with its centre within 0.8 of the
            plate
        I sit at the left end, my things there (J26, two diners): some
            plate at the left end (x < W/3) and, for each of napkin, fork,
            knife, spoon and glass, one at the left end (x < W/3) within 0.8
            of that plate
        my place at the right end of the desk (J27): the keyboard and the
            mouse (where one sits to work) each at the right end (x > 2W/3)
        my spot at the back side of the desk (J28): the keyboard and the
            mouse each at the back (y >= 2D/3)
  Long axis (J12): an object's long axis is its longer size side turned by
    theta, as an angle in [0, 180) from the x axis (left-right is 0,
    front-back is 90); within AXIS_TOL = 10 degrees of the direction asked.
"""
import math
import os
import sys


def _shared_dir():
    """The folder of the shared helpers (see requests.py)."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds10: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import checker  # noqa: E402

CHECKS = {}
# id -> function(s) -> the one length the wish states a bound on, for
# selftest's STRICT test at the 1.4 m reading.
MEASURES = {}


def cm(v):
    """Centimetres in table units at the 1.4 m reading."""
    return v * 3 / 140


def cm15(v):
    """Centimetres in table units at the 1.5 m reading."""
    return v * 3 / 150


INCH_CM = 2.54
FOOT_CM = 30.48
HAND_CM = 9.0


def at_least(v_cm):
    return cm15(v_cm)


def at_most(v_cm):
    return cm(v_cm) + 0.02


# --- thresholds (see the docstring) -------------------------------------
IN_FROM_MY_EDGE = at_least(30)          # J1  0.60
FRONT_4IN = at_most(4 * INCH_CM)        # J2  0.238
FOOT_CLEAR = at_least(FOOT_CM)          # J3  0.610
TWO_HANDS = at_most(2 * HAND_CM)        # J4  0.406
HAND_MAX = at_most(HAND_CM)             # J9  0.213
OFF_SHARE = 0.1
SIDE_TOL = 0.05      # clear of X on a side, footprint tolerance
ACROSS = 0.1         # beside / in front: centre within X's range +- this
ROUND_GAP = 0.4      # kind 2 and 6: gap at most this
BESIDE = 0.3         # kind 4: gap at most this
CENTRE_TOL = 0.08    # kind 6: centres' offset across at most this
SETTING_REACH = 0.8  # kind 7: a setting's things within this of the plate
AXIS_TOL = 10.0      # degrees

check = checker(CHECKS)  # registers each check below in CHECKS


def measure(rid):
    def deco(fn):
        MEASURES[rid] = fn
        return fn
    return deco


# --- word-predicates -----------------------------------------------------
def _f(v):
    return f"{v:.2f}"


def left_end(s, n):
    return s.x(n) < s.W / 3


def right_end(s, n):
    return s.x(n) > 2 * s.W / 3


def left_side(s, n):
    return s.x(n) <= s.W / 2 - 0.1


def at_front(s, n):
    return s.y(n) <= s.D / 3


def at_back(s, n):
    return s.y(n) >= 2 * s.D / 3


def back_half(s, n):
    return s.y(n) >= s.D / 2


def middle(s, n):
    return (abs(s.x(n) - s.W / 2) <= s.W / 4
            and abs(s.y(n) - s.D / 2) <= s.D / 6)


def corner_of(s, n):
    """'front-left' etc. when n's centre is in a corner, else None."""
    x, y = s.x(n), s.y(n)
    lr = "left" if x <= s.W / 4 else "right" if x >= 3 * s.W / 4 else None
    fb = "front" if y <= s.D / 4 else "back" if y >= 3 * s.D / 4 else None
    return f"{fb}-{lr}" if lr and fb else None


def every(s, prefix, n):
    """The n objects named prefix*; fewer is a missing object."""
    ns = s.names(prefix)
    if len(ns) < n:
        raise KeyError(f"{prefix} ({len(ns)} of {n})")
    return ns


def need(s, *ns):
    for n in ns:
        if n not in s.o:
            raise KeyError(n)


def box_of(s, ns):
    """(xmin, xmax, ymin, ymax) of the box round ns' footprints."""
    es = [s.ext(n) for n in ns]
    return (min(e[0] for e in es), max(e[1] for e in es),
            min(e[2] for e in es), max(e[3] for e in es))


def gap_to(s, a, xs):
    return min(s.gap(a, b) for b in xs)


def at_side(s, a, xs, side, most, centred=False):
    """(ok, words): a at the `side` ('left', 'right', 'front', 'behind') of
    xs (one thing, or a pile as the box round its members): clear of the box
    on that side (SIDE_TOL), across it within the box's range widened by
    ACROSS (or, centred, within CENTRE_TOL of the box's centre), gap to the
    nearest member at most `most`."""
    x0, x1, y0, y1 = box_of(s, xs)
    ax0, ax1, ay0, ay1 = s.ext(a)
    if side == "left":
        clear = ax1 <= x0 + SIDE_TOL
    elif side == "right":
        clear = ax0 >= x1 - SIDE_TOL
    elif side == "front":
        clear = ay1 <= y0 + SIDE_TOL
    else:
        clear = ay0 >= y1 - SIDE_TOL
    if side in ("left", "right"):
        lo, hi, v = y0, y1, s.y(a)
    else:
        lo, hi, v = x0, x1, s.x(a)
    if centred:
        off = abs(v - (lo + hi) / 2)
        across, aw = off <= CENTRE_TOL, f"off centre {_f(off)}"
    else:
        across = lo - ACROSS <= v <= hi + ACROSS
        aw = f"across within its range {across}"
    g = gap_to(s, a, xs)
    ok = clear and across and g <= most
    return ok, f"{a}: clear on the {side} {clear}, {aw}, gap {_f(g)}"


def round_two(s, a, b, x, sides):
    """(ok, words): one of a, b at each of the two sides of x, either way."""
    need(s, a, b, x)
    one, two = sides
    w1 = (at_side(s, a, [x], one, ROUND_GAP), at_side(s, b, [x], two, ROUND_GAP))
    w2 = (at_side(s, b, [x], one, ROUND_GAP), at_side(s, a, [x], two, ROUND_GAP))
    ok = (w1[0][0] and w1[1][0]) or (w2[0][0] and w2[1][0])
    best = w1 if w1[0][0] + w1[1][0] >= w2[0][0] + w2[1][0] else w2
    return ok, (f"{one}: {best[0][1]}; {two}: {best[1][1]}; "
                + s.xy(a, b, x))


def long_axis(s, n):
    """The long axis of n, degrees in [0, 180) from the x axis."""
    o = s.o[n]
    length, depth = o["size"]
    a = math.degrees(o["pose"][2]) + (0.0 if length >= depth else 90.0)
    return a % 180.0


def axis_off(a, target):
    """Degrees between two axes (mod 180), in [0, 90]."""
    d = abs(a - target) % 180.0
    return min(d, 180.0 - d)


def _all(s, ns, pred, label):
    bad = [n for n in ns if not pred(s, n)]
    return not bad, ((f"not {label}: {', '.join(bad)}" if bad
                      else f"all {label}") + "; " + s.xy(*ns))


SKINCARE = ("moisturiser", "cleanser", "serum")
SETTING_KINDS = ("napkin", "fork", "knife", "spoon", "glass")


# ---------------------------------------------- 1: a bound on a distance
@measure("J1")
def _m1(s):
    return s.ext("glass_1")[2]


@check("J1", "the glass 30 cm or more in from the speaker's (front) edge: "
             "ymin(glass) >= 0.60")
def _j1(s):
    v = _m1(s)
    return v >= IN_FROM_MY_EDGE, f"glass in from the front {_f(v)}; " + s.xy("glass_1")


@measure("J2")
def _m2(s):
    return s.ext("mug")[2]


@check("J2", "the mug no more than 4 inches back from the desk's front: "
             "ymin(mug) <= 0.238")
def _j2(s):
    v = _m2(s)
    return v <= FRONT_4IN, f"mug from the front {_f(v)}; " + s.xy("mug")


@measure("J3")
def _m3(s):
    return gap_to(s, "vase", every(s, "candle", 2))


@check("J3", "the vase at least a foot clear of both candles: its footprint "
             "gap to each >= 0.610")
def _j3(s):
    need(s, "vase")
    v = _m3(s)
    return v >= FOOT_CLEAR, f"least gap to a candle {_f(v)}; " + s.xy(
        "vase", *every(s, "candle", 2))


@measure("J4")
def _m4(s):
    return s.W - s.ext("serum")[1]


@check("J4", "the serum within two hand widths of the right-hand edge: "
             "W - xmax(serum) <= 0.406")
def _j4(s):
    v = _m4(s)
    return v <= TWO_HANDS, f"serum to the right edge {_f(v)}; " + s.xy("serum")


# ------------------------------------------- 2: two things round a third
@check("J5", "one candle on the tray's left, the other on its right (either "
             "way): clear of it, beside it, gap <= 0.4")
def _j5(s):
    a, b = every(s, "candle", 2)[:2]
    return round_two(s, a, b, "tray", ("left", "right"))


@check("J6", "the mouse and the mug one on the laptop's left, one on its "
             "right (either way): clear of it, beside it, gap <= 0.4")
def _j6(s):
    return round_two(s, "mouse", "mug", "laptop", ("left", "right"))


@check("J7", "the spoon and the glass one each side (left, right) of the "
             "plate (either way): clear of it, beside it, gap <= 0.4")
def _j7(s):
    return round_two(s, "spoon_1", "glass_1", "serving_plate_1",
                     ("left", "right"))


@check("J8", "the lipstick and the makeup brush one in front of the palette, "
             "one behind it (either way): clear of it, in its column, gap "
             "<= 0.4")
def _j8(s):
    return round_two(s, "lipstick", "makeup_brush", "palette",
                     ("front", "behind"))


# ------------------------------- 3: the pronoun is the previous subject
@measure("J9")
def _m9(s):
    return s.gap("watch", "hairbrush")


@check("J9", "the watch (the previous subject, not the perfume) within a "
             "hand's width of the hairbrush: gap <= 0.213")
def _j9(s):
    v = _m9(s)
    return v <= HAND_MAX, f"gap {_f(v)}; " + s.xy("watch", "hairbrush")


@check("J10", "the lamp (not the monitor) at the left end: x < W/3")
def _j10(s):
    need(s, "monitor")
    return left_end(s, "lamp"), s.xy("lamp", "monitor")


@check("J11", "the remote (not the tray) off the tray (share <= 0.1) AND at "
              "the right end (x > 2W/3)")
def _j11(s):
    sh = s.share("remote_controller", "tray")
    ok = sh <= OFF_SHARE and right_end(s, "remote_controller")
    return ok, (f"remote's share on the tray {sh:.0%}; "
                + s.xy("remote_controller", "tray"))


@check("J12", "the knife (not the glass) crossways, parallel with the "
              "speaker's edge: long axis within 10 degrees of the x axis")
def _j12(s):
    need(s, "glass_1")
    a = long_axis(s, "knife_1")
    off = axis_off(a, 0.0)
    return off <= AXIS_TOL, f"knife long axis {a:.1f} deg, {off:.1f} off 0"


# --------------------------------------- 4: a side of another object
@check("J13", "the mug on the laptop's left: xmax(mug) <= xmin(laptop) + "
              "0.05, y within its y-range +- 0.1, gap <= 0.3")
def _j13(s):
    need(s, "mug", "laptop")
    ok, w = at_side(s, "mug", ["laptop"], "left", BESIDE)
    return ok, w + "; " + s.xy("mug", "laptop")


@check("J14", "the vase on the tray's left: xmax(vase) <= xmin(tray) + 0.05, "
              "y within its y-range +- 0.1, gap <= 0.3")
def _j14(s):
    need(s, "vase", "tray")
    ok, w = at_side(s, "vase", ["tray"], "left", BESIDE)
    return ok, w + "; " + s.xy("vase", "tray")


@check("J15", "the watch on the jewellery box's left: xmax(watch) <= "
              "xmin(box) + 0.05, y within its y-range +- 0.1, gap <= 0.3")
def _j15(s):
    need(s, "watch", "jewellery_box")
    ok, w = at_side(s, "watch", ["jewellery_box"], "left", BESIDE)
    return ok, w + "; " + s.xy("watch", "jewellery_box")


@check("J16", "the glass on the plate's left: xmax(glass) <= xmin(plate) + "
              "0.05, y within its y-range +- 0.1, gap <= 0.3")
def _j16(s):
    need(s, "glass_1", "serving_plate_1")
    ok, w = at_side(s, "glass_1", ["serving_plate_1"], "left", BESIDE)
    return ok, w + "; " + s.xy("glass_1", "serving_plate_1")


# ------------------------------------ 5: a group picked back up, a place
@check("J17", "both candles in the back right corner (x >= 3W/4, y >= 3D/4)")
def _j17(s):
    return _all(s, every(s, "candle", 2),
                lambda s, n: corner_of(s, n) == "back-right",
                "in the back right corner")


@check("J18", "serum, cleanser and moisturiser all at the front (y <= D/3)")
def _j18(s):
    need(s, *SKINCARE)
    return _all(s, SKINCARE, at_front, "at the front")


@check("J19", "the mouse and the mug both on the left side (x <= W/2 - 0.1)")
def _j19(s):
    need(s, "mouse", "mug")
    return _all(s, ("mouse", "mug"), left_side, "on the left side")


@check("J20", "both glasses in the middle (|x - W/2| <= W/4, |y - D/2| <= "
              "D/6)")
def _j20(s):
    return _all(s, every(s, "glass", 2), middle, "in the middle")


# -------------------------------- 6: centred on X, on a side of X
def _centred(s, a, xs, side):
    need(s, a, *xs)
    ok, w = at_side(s, a, xs, side, ROUND_GAP, centred=True)
    return ok, w + "; " + s.xy(a, *xs)


@check("J21", "the mug behind the mouse, centred on it: ymin(mug) >= "
              "ymax(mouse) - 0.05, |dx| <= 0.08, gap <= 0.4")
def _j21(s):
    return _centred(s, "mug", ["mouse"], "behind")


@check("J22", "the vase in front of the magazine pile (the box round the "
              "four), centred with it: ymax(vase) <= its ymin + 0.05, |dx| "
              "to its centre <= 0.08, gap <= 0.4")
def _j22(s):
    return _centred(s, "vase", every(s, "magazine", 4), "front")


@check("J23", "the large perfume behind the hairbrush, lined up with its "
              "middle: ymin >= ymax(hairbrush) - 0.05, |dx| <= 0.08, gap "
              "<= 0.4")
def _j23(s):
    return _centred(s, "perfume_large", ["hairbrush"], "behind")


@check("J24", "the glass behind the knife, centred on it: ymin(glass) >= "
              "ymax(knife) - 0.05, |dx| <= 0.08, gap <= 0.4")
def _j24(s):
    return _centred(s, "glass_1", ["knife_1"], "behind")


# ------------------------------------------ 7: the speaker's place moved
@check("J25", "my place on the opposite side: the plate at the back (y >= 2D/3), "
              "napkin, fork, knife, spoon, glass each in the back half (y >= "
              "D/2) within 0.8 of the plate")
def _j25(s):
    p = "serving_plate_1"
    items = [f"{k}_1" for k in SETTING_KINDS]
    need(s, p, *items)
    bad = [n for n in items
           if not (back_half(s, n) and s.d(n, p) <= SETTING_REACH)]
    ok = at_back(s, p) and not bad
    return ok, (f"plate at the back {at_back(s, p)}; not with it at the back: "
                f"{', '.join(bad) or '-'}; " + s.xy(p, *items))


@check("J26", "my setting at the left end: a plate at x < W/3 and, for each "
              "of napkin, fork, knife, spoon, glass, one at x < W/3 within "
              "0.8 of that plate")
def _j26(s):
    plates = every(s, "serving_plate", 2)
    groups = {k: every(s, k, 2) for k in SETTING_KINDS}
    best = None
    for p in plates:
        if not left_end(s, p):
            continue
        lacking = [k for k, ns in groups.items()
                   if not any(left_end(s, n) and s.d(n, p) <= SETTING_REACH
                              for n in ns)]
        if not lacking:
            return True, f"{p} at the left end with a whole setting; " + s.xy(p)
        best = (p, lacking)
    if best is None:
        return False, "no plate at the left end; " + s.xy(*plates)
    return False, (f"{best[0]} at the left end, lacking there: "
                   f"{', '.join(best[1])}; " + s.xy(best[0]))


@check("J27", "my place at the right end: the keyboard and the mouse each "
              "at x > 2W/3")
def _j27(s):
    need(s, "keyboard", "mouse")
    return _all(s, ("keyboard", "mouse"), right_end, "at the right end")


@check("J28", "my spot at the back side: the keyboard and the mouse each at "
              "y >= 2D/3")
def _j28(s):
    need(s, "keyboard", "mouse")
    return _all(s, ("keyboard", "mouse"), at_back, "at the back")
