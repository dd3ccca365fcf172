"""kinds: 48 free-form requests, six for each of eight kinds of language (quantities, self-corrections,
sequences, anaphora, people described, the room, structured input, wishes a reader could narrow),
written by a helper kept away from the parser before the mechanisms were built (requests.py). Each
is run through `setitup arrange` and judged by one objective geometric check of whether the part of
the request that is its kind's point was understood. A development set: use it to find the kinds
of phrasing the planner misses, not as phrases to match.

usage: python3 benchmarks/requests/kinds/check.py [--setitup PATH] [--out DIR] [--only QT1,SC2] [--rejudge]
prints one line per request: PASS / FAIL / FAIL (warned) / ERROR, the exit code, whether stderr
or report.warnings carried warnings, seconds, what the check asks and what it measured; then one
line per kind and 'kinds: P/N understood'. 'FAIL (warned)' is still a fail: the tool warned about
exactly the part the check judges (a warning whose quoted words or leading object name contain one
of the request's WARN_ABOUT words). ERROR: no layout came back. Exit 1 when fewer than 80% pass.
Each request's stdout/stderr, layout.json and a results.jsonl are kept under --out DIR/<id>/;
--rejudge judges what is already there again without running setitup (after editing a check).
Runs are `arrange --seed 0 --json --no-render` (the renders do not change the layout).
Frame: origin at the table's front-left corner, x to the right, y away from the viewer; the
speaker sits at the front edge, y = 0, at the middle of it. Layout units are table units of
0.32 m each (setitup.robot.SCALE: the paper's 3 x 2 table is 96 x 64 cm); the QT checks turn
the metres a request says into table units with U (a metre in table units).
"""
import functools
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, ".."))
sys.path.insert(0, os.path.join(REPO, "..", "shared", "requests"))
import runner  # noqa: E402  (../runner.py: what the request sets share)
from geom import area, corners, overlap  # noqa: E402
from requests import KINDS, WARN_ABOUT, R  # noqa: E402  (requests.py beside this file, not the HTTP library)


def mirrored_at(s, p, mains, item="fork", other="knife"):
    """True when the setting at main dish p is mirrored (item on the diner's right, other on the
    left), False when it is the usual way, None when incomplete or mixed. Cutlery belongs to the
    main dish it is nearest to."""
    a = [f for f in s.names(item) if s.nearest(f, mains) == p]
    b = [k for k in s.names(other) if s.nearest(k, mains) == p]
    if not a or not b:
        return None
    sa = {s.diner_side(f, p) for f in a}; sb = {s.diner_side(k, p) for k in b}
    if sa == {"left"} and sb == {"right"}:
        return False
    if sa == {"right"} and sb == {"left"}:
        return True
    return None


def settings(s, mains, item="fork", other="knife"):
    """The number of mirrored (left-handed) settings among mains, or None when a setting is
    incomplete or mixed."""
    m = [mirrored_at(s, p, mains, item, other) for p in mains]
    return None if None in m else sum(m)


def complete(s, p, r=0.5, dy=0.2):
    """Is plate p laid as a place: a fork and a knife each within r of its centre, level with it
    (|dy| <= dy), on opposite sides of it?"""
    def side(n):
        return [math.copysign(1, s.x(c) - s.x(p)) for c in s.names(n)
                if s.d(c, p) <= r and abs(s.y(c) - s.y(p)) <= dy and abs(s.x(c) - s.x(p)) > 0.1]
    f, k = side("fork"), side("knife")
    return any(a != b for a in f for b in k)


def places(s):
    """The serving plates that are laid as places."""
    return [p for p in s.names("serving_plate") if complete(s, p)]


def angdiff(a, b):
    return abs((a - b + 180) % 360 - 180)


# ------------------------------------------------------------------ the checks
# Each: id -> (what it asks, function(s) -> (ok, measured)).
CHECKS = {}
check = functools.partial(runner.check, CHECKS)


# ================================================================ QT: quantities
U = 1 / 0.32  # table units per metre (setitup.robot.SCALE = 0.32 m per table unit)

@check("QT1", "candle's footprint within 0.35 of the plate's (30 cm, +5 cm)")
def _(s):
    g = s.gap("candle", "serving_plate_1")
    return g <= 0.35 * U, f"gap {g:.2f}; {s.xy('candle', 'serving_plate_1')}"


@check("QT2", "mug's footprint 0.02..0.20 from the laptop's (a hand's width, not touching)")
def _(s):
    g = s.gap("mug", "laptop")
    return 0.02 * U <= g <= 0.20 * U, f"gap {g:.2f}; {s.xy('mug', 'laptop')}"


@check("QT3", "both candles' footprints >= 0.58 from the plant's (2 ft = 0.61, -3 cm)")
def _(s):
    g = {c: s.gap(c, "plant") for c in s.names("candle")}
    return len(g) == 2 and min(g.values()) >= 0.58 * U, "gaps " + ", ".join(f"{c} {v:.2f}" for c, v in g.items())


@check("QT4", "hair dryer's footprint within 0.13 of the left edge (4 in = 0.10, +3 cm)")
def _(s):
    x0 = s.ext("hair_dryer")[0]
    return x0 <= 0.13 * U, f"left-edge gap {x0:.2f}; {s.xy('hair_dryer')}"


@check("QT5", "no footprint within 0.37 of the front edge (400 mm, -3 cm)")
def _(s):
    g = {n: s.ext(n)[2] for n in s.o}; worst = min(g, key=g.get)
    return g[worst] >= 0.37 * U, f"closest to the front edge: {worst} at {g[worst]:.2f}"


@check("QT6", "the two plates' centres >= 1.45 apart (1.5 m, -5 cm)")
def _(s):
    p = s.names("serving_plate")
    d = s.d(*p) if len(p) == 2 else 0.0
    return len(p) == 2 and d >= 1.45 * U, f"plates {len(p)}, distance {d:.2f}"


# ================================================================ SC: self-corrections
@check("SC1", "lamp in the left half (x < W/2): the corrected side")
def _(s):
    return s.x("lamp") < s.W / 2, s.xy("lamp")


@check("SC2", "the speaker's setting (plate nearest the front middle) mirrored, the friend's not")
def _(s):
    p = s.names("serving_plate")
    if len(p) != 2:
        return False, f"{len(p)} plates"
    me = s.speaker_plate(p); other = [q for q in p if q != me][0]
    mm, mo = mirrored_at(s, me, p), mirrored_at(s, other, p)
    return mm is True and mo is False, f"speaker {me} mirrored {mm}, friend {other} mirrored {mo}"


@check("SC3", "remote off the tray (<= 10% overlap)")
def _(s):
    ov = overlap(s.o["remote_controller"], s.o["tray"]) / area(corners(s.o["remote_controller"]))
    return s.off("remote_controller", "tray"), f"remote's share on the tray {ov:.0%}"


@check("SC4", "jewellery box in the right half (x > W/2): the corrected side")
def _(s):
    return s.x("jewellery_box") > s.W / 2, s.xy("jewellery_box")


@check("SC5", "both books in the right half (x > W/2): the changed mind")
def _(s):
    b = s.names("book")
    return len(b) == 2 and all(s.x(n) > s.W / 2 for n in b), s.xy(*b)


@check("SC6", "3 places laid (plate with fork and knife either side), plates >= 0.35 apart")
def _(s):
    p = places(s)
    return len(p) == 3 and s.apart(p, 0.35), f"laid places {p}; {s.xy(*s.names('serving_plate'))}"


# ================================================================ SQ: sequences, comparatives, clock, fractions
@check("SQ1", "x: toner < serum < cleanser")
def _(s):
    n = ["toner", "serum", "cleanser"]
    return s.x_order(n), s.xy(*n)


@check("SQ2", "glass at 10 o'clock from the plate as the diner sees it (300 deg +- 30)")
def _(s):
    c = s.clock("glass_1", "serving_plate_1")
    h = c / 30 if c / 30 >= 0.5 else 12 + c / 30
    return angdiff(c, 300) <= 30, f"glass at {c:.0f} deg (~{h:.1f} o'clock); {s.xy('glass_1', 'serving_plate_1')}"


@check("SQ3", "plant's centre in the back quarter (y >= 0.75 D - 0.02)")
def _(s):
    return s.y("plant") >= 0.75 * s.D - 0.02, s.xy("plant")


@check("SQ4", "candle on the guest's own right (the far diner's), >= 0.15 to that side of their plate, within 0.8 of it")
def _(s):
    p = s.names("serving_plate")
    if len(p) != 2:
        return False, f"{len(p)} plates"
    me = s.speaker_plate(p); g = [q for q in p if q != me][0]
    side = s.diner_side("candle", g); dx = abs(s.x("candle") - s.x(g)); d = s.d("candle", g)
    return side == "right" and dx >= 0.15 and d <= 0.8, f"guest {g}: candle on their {side}, |dx| {dx:.2f}, distance {d:.2f}; {s.xy('candle', g)}"


@check("SQ5", "book's centre nearer the speaker's seat than the tray's")
def _(s):
    return s.reach("book") < s.reach("tray"), f"book {s.reach('book'):.2f}, tray {s.reach('tray'):.2f}; {s.xy('book', 'tray')}"


@check("SQ6", "lamp's centre nearer the speaker's seat than the monitor's")
def _(s):
    return s.reach("lamp") < s.reach("monitor"), f"lamp {s.reach('lamp'):.2f}, monitor {s.reach('monitor'):.2f}; {s.xy('lamp', 'monitor')}"


# ================================================================ AN: anaphora
@check("AN1", "candle central (|x-W/2| <= W/4, |y-D/2| <= D/6)")
def _(s):
    return s.central("candle"), s.xy("candle")


@check("AN2", "exactly one of the 2 settings mirrored, and not the speaker's (plate nearest the front middle)")
def _(s):
    p = s.names("serving_plate")
    if len(p) != 2:
        return False, f"{len(p)} plates"
    me = s.speaker_plate(p); other = [q for q in p if q != me][0]
    mm, mo = mirrored_at(s, me, p), mirrored_at(s, other, p)
    return mm is False and mo is True, f"speaker {me} mirrored {mm}, daughter {other} mirrored {mo}"


@check("AN3", "vase at the left end (x < W/3), where the candles were asked")
def _(s):
    return s.x("vase") < s.W / 3, s.xy("vase", *s.names("candle"))


@check("AN4", "small perfume's footprint within 0.15 of the jewellery box's")
def _(s):
    g = s.gap("perfume_small", "jewellery_box")
    return g <= 0.15, f"gap {g:.2f}; {s.xy('perfume_small', 'jewellery_box')}"


@check("AN5", "comb and hairbrush both at the left end (x < W/3)")
def _(s):
    return s.x("comb") < s.W / 3 and s.x("hairbrush") < s.W / 3, s.xy("comb", "hairbrush")


@check("AN6", "one book's centre left of the laptop's footprint, the other's right of it")
def _(s):
    x0, x1 = s.ext("laptop")[:2]
    b = s.names("book")
    xs = sorted(s.x(n) for n in b)
    return len(b) == 2 and xs[0] < x0 and xs[1] > x1, f"laptop x {x0:.2f}..{x1:.2f}; {s.xy(*b)}"


# ================================================================ PD: people described
@check("PD1", "the one setting mirrored (fork on the diner's right, knife left): eats left-handed")
def _(s):
    p = s.names("serving_plate")
    m = mirrored_at(s, p[0], p) if len(p) == 1 else None
    return m is True, f"plates {len(p)}, mirrored {m}"


@check("PD2", "exactly 4 places laid (me, husband, 2 twins), those plates >= 0.35 apart")
def _(s):
    p = places(s)
    return len(p) == 4 and s.apart(p, 0.35), f"laid places {len(p)}: {p}"


@check("PD3", "tissue box within 0.9 of the client's seat (middle of the far edge) and nearer it than the therapist's")
def _(s):
    c = s.reach("tissue_box", (s.W / 2, s.D)); t = s.reach("tissue_box")
    return c <= 0.9 and c < t, f"to client {c:.2f}, to therapist {t:.2f}; {s.xy('tissue_box')}"


@check("PD4", "hairbrush and comb both in the left half (x < W/2)")
def _(s):
    return s.x("hairbrush") < s.W / 2 and s.x("comb") < s.W / 2, s.xy("hairbrush", "comb")


@check("PD5", "mouse left of the laptop (x)")
def _(s):
    return s.x("mouse") < s.x("laptop"), s.xy("mouse", "laptop")


@check("PD6", "a plate at the right end: x >= W - 0.6, D/4 <= y <= 3D/4")
def _(s):
    p = s.names("serving_plate")
    ok = any(s.x(n) >= s.W - 0.6 and s.D / 4 <= s.y(n) <= 3 * s.D / 4 for n in p)
    return ok, s.xy(*p)


# ================================================================ RM: the room
@check("RM1", "all 3 plates in the front half (nobody on the wall side), >= 0.35 apart")
def _(s):
    p = s.names("serving_plate")
    return len(p) == 3 and all(s.front(n) for n in p) and s.apart(p, 0.35), s.xy(*p)


@check("RM2", "laptop's centre >= 0.25 right of the middle (x >= W/2 + 0.25), away from the window on the left")
def _(s):
    return s.x("laptop") >= s.W / 2 + 0.25, s.xy("laptop")


@check("RM3", "tea cup and remote both at the right end (x > 2W/3), the sofa's side")
def _(s):
    return s.x("tea_cup") > 2 * s.W / 3 and s.x("remote_controller") > 2 * s.W / 3, s.xy("tea_cup", "remote_controller")


@check("RM4", "jewellery box in the right half (x > W/2), away from the door")
def _(s):
    return s.x("jewellery_box") > s.W / 2, s.xy("jewellery_box")


@check("RM5", "both plates in the front half (both facing the TV at the back), >= 0.35 apart")
def _(s):
    p = s.names("serving_plate")
    return len(p) == 2 and all(s.front(n) for n in p) and s.apart(p, 0.35), s.xy(*p)


@check("RM6", "both candles' centres at y <= 0.45 D (well away from the curtains at the back)")
def _(s):
    c = s.names("candle")
    return len(c) == 2 and all(s.y(n) <= 0.45 * s.D for n in c), s.xy(*c)


# ================================================================ ST: structured input
@check("ST1", "lamp in the back left (x < W/3, y > D/2)")
def _(s):
    return s.x("lamp") < s.W / 3 and s.y("lamp") > s.D / 2, s.xy("lamp")


@check("ST2", "3 settings, exactly one of them mirrored (Sam's)")
def _(s):
    p = s.names("serving_plate"); m = settings(s, p)
    return len(p) == 3 and m == 1, f"plates {len(p)}, mirrored settings: {m}"


@check("ST3", "tray at the left end (centre x < W/3)")
def _(s):
    return s.x("tray") < s.W / 3, s.xy("tray")


@check("ST4", "hair dryer in the left half (x < W/2)")
def _(s):
    return s.x("hair_dryer") < s.W / 2, s.xy("hair_dryer")


@check("ST5", "side by side: both plates in the same half, |dy| <= 0.25, |dx| >= 0.45")
def _(s):
    p = s.names("serving_plate")
    if len(p) != 2:
        return False, f"{len(p)} plates"
    a, b = p
    ok = s.front(a) == s.front(b) and abs(s.y(a) - s.y(b)) <= 0.25 and abs(s.x(a) - s.x(b)) >= 0.45
    return ok, s.xy(a, b)


@check("ST6", "mouse left of the laptop (x)")
def _(s):
    return s.x("mouse") < s.x("laptop"), s.xy("mouse", "laptop")


# ================================================================ NW: wishes a reader could narrow
@check("NW1", "lamp in the front left corner: x <= 0.6 AND y <= 0.5")
def _(s):
    return s.x("lamp") <= 0.6 and s.y("lamp") <= 0.5, s.xy("lamp")


@check("NW2", "perfume at the speaker's side: y <= D/3 and |x - W/2| <= W/3")
def _(s):
    return s.y("perfume_medium") <= s.D / 3 and abs(s.x("perfume_medium") - s.W / 2) <= s.W / 3, s.xy("perfume_medium")


@check("NW3", "the one setting mirrored (fork on the diner's right, knife left)")
def _(s):
    p = s.names("serving_plate")
    m = mirrored_at(s, p[0], p) if len(p) == 1 else None
    return m is True, f"plates {len(p)}, mirrored {m}"


@check("NW4", "mouse left of the laptop (x)")
def _(s):
    return s.x("mouse") < s.x("laptop"), s.xy("mouse", "laptop")


@check("NW5", "vase central (|x-W/2| <= W/4, |y-D/2| <= D/6) AND its footprint >= 0.3 from both candles'")
def _(s):
    g = min(s.gap("vase", c) for c in s.names("candle"))
    return s.central("vase") and g >= 0.3, f"central {s.central('vase')}, nearest candle gap {g:.2f}; {s.xy('vase', *s.names('candle'))}"


@check("NW6", "salt and pepper both in the back right corner: x >= W - 0.8 AND y >= D - 0.6")
def _(s):
    n = ("salt", "pepper")
    return all(s.x(k) >= s.W - 0.8 and s.y(k) >= s.D - 0.6 for k in n), s.xy(*n)


# ------------------------------------------------------------------ running
def main():
    groups = [(k, KINDS[k], lambda r, k=k: r["kind"] == k) for k in KINDS]
    runner.main("kinds", R, CHECKS, WARN_ABOUT, groups,
                head=lambda rid, seed, fam: {"id": rid, "kind": runner.group_of(rid),
                                             "family": fam})


if __name__ == "__main__":
    main()
