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
import argparse
import glob
import itertools
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(REPO, "..", "shared", "requests"))
from geom import area, corners, overlap  # noqa: E402
from requests import KINDS, WARN_ABOUT, R  # noqa: E402  (requests.py beside this file, not the HTTP library)


def _seg_dist(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    L2 = ax * ax + ay * ay
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / L2))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)


class L:
    def __init__(self, doc):
        self.D = doc["table"]["depth"]; self.W = doc["table"]["length"]
        self.o = {o["name"]: o for o in doc["objects"]}
    def x(self, n): return self.o[n]["pose"][0]
    def y(self, n): return self.o[n]["pose"][1]
    def d(self, a, b): return math.hypot(self.x(a) - self.x(b), self.y(a) - self.y(b))
    def front(self, n): return self.y(n) < self.D / 2
    def on(self, a, b): return overlap(self.o[a], self.o[b]) >= 0.9 * area(corners(self.o[a]))
    def off(self, a, b): return overlap(self.o[a], self.o[b]) <= 0.1 * area(corners(self.o[a]))
    def names(self, prefix): return sorted(n for n in self.o if n.startswith(prefix))
    def nearest(self, n, cands): return min(cands, key=lambda c: self.d(n, c))
    def diner_side(self, item, plate):
        """'left'/'right' of item beside plate, as the diner at plate's edge sees it."""
        dx = self.x(item) - self.x(plate)
        return ("right" if dx > 0 else "left") if self.front(plate) else ("left" if dx > 0 else "right")
    def apart(self, names, r=0.3):
        return all(self.d(a, b) >= r for a, b in itertools.combinations(names, 2))
    def central(self, n): return abs(self.x(n) - self.W / 2) <= self.W / 4 and abs(self.y(n) - self.D / 2) <= self.D / 6
    def xy(self, *ns): return " ".join(f"{n}=({self.x(n):.2f},{self.y(n):.2f})" for n in ns)
    def ext(self, n):
        """(xmin, xmax, ymin, ymax) of n's footprint."""
        c = corners(self.o[n])
        return min(p[0] for p in c), max(p[0] for p in c), min(p[1] for p in c), max(p[1] for p in c)
    def gap(self, a, b):
        """Shortest distance between the footprints of a and b (0 when they touch or overlap)."""
        if overlap(self.o[a], self.o[b]) > 1e-9:
            return 0.0
        ca, cb = corners(self.o[a]), corners(self.o[b])
        return min(min(_seg_dist(p, q[i - 1], q[i]) for p in P for i in range(len(q)))
                   for P, q in ((ca, cb), (cb, ca)))
    def reach(self, n, seat=None):
        """Distance of n's centre from a seat (default: the speaker's, the middle of the front edge)."""
        sx, sy = seat if seat else (self.W / 2, 0.0)
        return math.hypot(self.x(n) - sx, self.y(n) - sy)
    def x_order(self, names):
        return all(self.x(a) < self.x(b) for a, b in zip(names, names[1:]))
    def speaker_plate(self, plates):
        """The plate nearest the speaker's seat."""
        return min(plates, key=self.reach)
    def clock(self, item, plate):
        """Clock position (0-360 degrees, 12 o'clock = 0, 3 o'clock = 90) of item around plate, as the
        diner at plate's edge sees it: 12 o'clock points away from the diner, across the table."""
        dx, dy = self.x(item) - self.x(plate), self.y(item) - self.y(plate)
        if not self.front(plate):
            dx, dy = -dx, -dy
        return math.degrees(math.atan2(dx, dy)) % 360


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


def check(rid, what):
    def deco(f):
        CHECKS[rid] = (what, f)
        return f
    return deco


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
def _norm(w):
    return re.sub(r"\s+", " ", re.sub(r"^\s*warn(ing)?s?\s*:\s*", "", w, flags=re.I)).strip()


def warnings_of(doc, stderr):
    """Warnings the tool gave: report.warnings, plus any warning on stderr not already among them
    (stderr wraps long lines: a 'warning:' line runs on until a blank or a new prefixed line)."""
    w = []
    rep = (doc or {}).get("report") or {}
    for x in rep.get("warnings") or []:
        w.append(_norm(x if isinstance(x, str) else json.dumps(x)))
    chunks, cur = [], None
    for line in stderr.splitlines():
        if re.match(r"^\s*warn(ing)?s?\b", line, re.I):
            cur = [line]; chunks.append(cur)
        elif cur is not None and line.strip() and not re.match(r"^\s*(\w+:|\[|error|info)", line, re.I):
            cur.append(line)
        else:
            cur = None
    for c in chunks:
        t = _norm(" ".join(c))
        if t and not any(t == x or t in x or x in t for x in w):
            w.append(t)
    return w


def about_check(w, keys):
    """Is warning w about the part the check judges? Only the user's words it quotes and the object
    it names first ('candle: ...') are matched against the request's WARN_ABOUT words."""
    quoted = re.findall(r"(?:^|\s)'([^']+)'(?=\W|$)", w)
    head = re.match(r"^([\w.-]+):\s", w)
    text = " ".join(quoted + ([head[1]] if head else [])) if (quoted or head) else w
    return any(k in text.lower() for k in keys)


def read_doc(stdout, od):
    if "{" in stdout:
        try:
            return json.loads(stdout[stdout.find("{"):])
        except ValueError:
            pass
    for f in sorted(glob.glob(os.path.join(od, "**", "layout.json"), recursive=True)):
        with open(f) as fh:
            return json.load(fh)
    return None


def default_setitup():
    for c in ("./.venv/bin/setitup", os.path.join(REPO, ".venv", "bin", "setitup"),
              os.environ.get("SETITUP", ""), shutil.which("setitup") or ""):
        if c and os.access(c, os.X_OK):
            return c
    return "./.venv/bin/setitup"


def kind_of(rid):
    return rid.rstrip("0123456789")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--setitup", default=default_setitup())
    ap.add_argument("--out", default=None)
    ap.add_argument("--only", default="")
    ap.add_argument("--rejudge", action="store_true",
                    help="judge the outputs already under --out again, without running setitup")
    a = ap.parse_args()
    if a.rejudge and not a.out:
        sys.exit("--rejudge needs --out DIR")
    out = a.out or tempfile.mkdtemp(prefix="kinds-")
    os.makedirs(out, exist_ok=True)
    only = set(filter(None, a.only.split(",")))
    unknown = only - {r[0] for r in R}
    if unknown:
        sys.exit(f"unknown ids: {', '.join(sorted(unknown))}")
    missing = {r[0] for r in R} - set(CHECKS)
    if missing:
        sys.exit(f"requests without a check: {', '.join(sorted(missing))}")
    passed = n = 0
    results = []
    old = {}
    if os.path.exists(os.path.join(out, "results.jsonl")):
        with open(os.path.join(out, "results.jsonl")) as fh:
            old = {r["id"]: r for r in map(json.loads, filter(str.strip, fh))}
    for rid, fam, ins, objs in R:
        if only and rid not in only:
            continue
        what, fn = CHECKS[rid]
        od = os.path.join(out, rid)
        cmd = [a.setitup, "arrange", "--family", fam, "-i", ins, "-o", ",".join(objs),
               "--seed", "0", "--json", "--no-render", "--out", od]
        if a.rejudge:
            if not os.path.isdir(od):
                continue
            with open(os.path.join(od, "stdout.txt")) as fh:
                so = fh.read()
            with open(os.path.join(od, "stderr.txt")) as fh:
                se = fh.read()
            rc, dt = old.get(rid, {}).get("rc", "?"), old.get(rid, {}).get("seconds", 0.0)
        else:
            shutil.rmtree(od, ignore_errors=True)  # no stale layout.json from an earlier run
            t = time.time()
            try:
                p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
                rc, so, se = p.returncode, p.stdout, p.stderr
            except subprocess.TimeoutExpired as e:
                rc, so, se = "timeout", e.stdout or "", e.stderr or ""
                so = so.decode() if isinstance(so, bytes) else so
                se = se.decode() if isinstance(se, bytes) else se
            dt = time.time() - t
            os.makedirs(od, exist_ok=True)
            with open(os.path.join(od, "stdout.txt"), "w") as fh:
                fh.write(so)
            with open(os.path.join(od, "stderr.txt"), "w") as fh:
                fh.write(se)
        doc = None
        try:
            doc = read_doc(so, od)
        except (ValueError, OSError):
            doc = None
        warns = warnings_of(doc, se)
        if doc is None:
            verdict, measured = None, "no layout: " + (se.strip().splitlines() or ["(no stderr)"])[-1][:160]
        else:
            try:
                verdict, measured = fn(L(doc))
                verdict = bool(verdict)
            except KeyError as e:  # an object the check needs is not in the layout: the tool lost it
                verdict, measured = False, f"check could not find {e}"
            except Exception:  # a bug in the check itself: say so loudly, never count it as a pass
                verdict, measured = None, "CHECK BUG: " + traceback.format_exc().strip().splitlines()[-1]
                traceback.print_exc()
        n += 1
        passed += verdict is True
        about = [w for w in warns if about_check(w, WARN_ABOUT.get(rid, ()))]
        tag = "PASS" if verdict else ("ERROR" if verdict is None else ("FAIL (warned)" if about else "FAIL"))
        status = ((doc or {}).get("report") or {}).get("status")
        print(f"{rid} {tag:13s} rc={rc} warnings={'yes' if warns else 'no'}({len(warns)}) "
              f"status={status} {dt:5.1f}s  [{fam}] {ins[:60]!r}")
        print(f"    check: {what}\n    measured: {measured}")
        for w in warns:
            print(f"    warning{' (about this)' if w in about else ''}: {w[:200]}")
        results.append({"id": rid, "kind": kind_of(rid), "family": fam, "instruction": ins, "verdict": tag,
                        "rc": rc, "status": status, "warnings": warns, "warned_about_check": bool(about),
                        "check": what, "measured": measured, "seconds": round(dt, 1)})
        sys.stdout.flush()
    old.update({r["id"]: r for r in results})  # a run with --only keeps the others' records
    order = [x[0] for x in R]
    with open(os.path.join(out, "results.jsonl"), "w") as fh:
        for r in sorted(old.values(), key=lambda r: order.index(r["id"]) if r["id"] in CHECKS else 99):
            fh.write(json.dumps(r) + "\n")
    print()
    for k in KINDS:
        rs = [r for r in results if r["kind"] == k]
        if not rs:
            continue
        c = {t: sum(r["verdict"] == t for r in rs) for t in ("PASS", "FAIL", "FAIL (warned)", "ERROR")}
        print(f"{k}: PASS {c['PASS']} / FAIL {c['FAIL']} / FAIL (warned) {c['FAIL (warned)']} / "
              f"ERROR {c['ERROR']}  ({c['PASS']}/{len(rs)})  {KINDS[k]}")
    print(f"kinds: {passed}/{n} understood ({passed / max(n, 1):.0%})  [outputs in {out}]")
    sys.exit(0 if n and passed / n >= 0.8 else 1)


if __name__ == "__main__":
    main()
