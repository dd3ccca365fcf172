"""defaults: 40 requests, ten per family (dining, study, coffee, dressing), each on the family's
default objects with ONE plain wish that moves an object away from where the family's defaults
tie it (on top of another, beside another, central, in a row or sorted line, at an edge or in a
corner, aligned or symmetric), written by a helper kept away from the planner before the planner
was changed (requests.py). Each is run through `setitup arrange` and judged: PASS only when the
run exited 0, the wish holds geometrically in the layout (one objective check per id, below),
and nothing is askew (every theta within 2 degrees of a multiple of 90; no request asks for an
angle). A development set: use it to find the wishes the planner lets its defaults override,
not as phrases to match.

usage: python3 benchmarks/requests/defaults/check.py [--setitup PATH] [--out DIR] [--only DF1,SD2]
                                                     [--rejudge] [--seeds N]
prints one line per request (per request and seed with --seeds N > 1): PASS / FAIL /
FAIL (warned) / ERROR, the exit code, whether stderr or report.warnings carried warnings, seconds,
what the check asks and what it measured; then one line per family and one per kind of tie, and
'defaults: P/N understood'. 'FAIL (warned)' is still a fail: the tool warned about exactly the
part the check judges (a warning whose quoted words or leading object name contain one of the
request's WARN_ABOUT words). ERROR: no layout came back (or the check itself crashed). Exit 1
when fewer than 80% pass. Each run's stdout/stderr and layout.json are kept under --out
DIR/<id>/ (DIR/<id>/seed<k>/ for seeds k > 0) with a results.jsonl in DIR; --rejudge judges what
is already there again without running setitup (after editing a check).
Runs are `arrange --seed K --json --no-render` for K = 0..N-1 (--seeds N, default 1); each seed
is one case.
Frame: origin at the table's front-left corner, x to the right, y away from the viewer; the
speaker sits at the front edge, y = 0, at the middle of it. Layout units are table units
(3 x 2; dressing 3 x 1.5).

Words -> geometry (centres unless said; W the table's length, D its depth):
  left / right side (half) of the table: x <= W/2 - 0.1 / x >= W/2 + 0.1 (beyond the middle by
      the relations' ALIGN_TOL, so a centred object does not pass by noise)
  left / right end: x < W/3 / x > 2W/3 (as kinds AN3, RM3)
  at the front / at the back (of the table): y <= D/3 / y >= 2D/3
  a corner: both coordinates in the outer quarter (x <= W/4 or >= 3W/4; y <= D/4 or >= 3D/4)
  the middle of the table: |x - W/2| <= W/4 and |y - D/2| <= D/6 (kinds' central)
  close to me / in front of me: y <= D/3 and |x - W/2| <= W/3 (kinds NW2)
  next to X: footprints within 0.15 (kinds AN4)
  on X / not on X: >= 90% / <= 10% of the object's footprint over X's (kinds' on / off)
  left of X / right of X (X a thing): centre beyond X's footprint's left / right edge
  left / right of my plate: on the diner's side, |dx| >= 0.15, centres within 0.8 (kinds SQ4)
  behind X: centre beyond X's back edge (larger y), within X's x-span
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
from requests import FAMILIES, TIE_KINDS, TIES, WARN_ABOUT, R  # noqa: E402  (requests.py beside this file, not the HTTP library)

SIDE = 0.1          # how far beyond the middle a "left/right side" object's centre must be
NEXT = 0.15         # "next to": the gap between the footprints
SKEW = math.radians(2)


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
    def share(self, a, b): return overlap(self.o[a], self.o[b]) / area(corners(self.o[a]))
    def names(self, prefix): return sorted(n for n in self.o if n.startswith(prefix))
    def nearest(self, n, cands): return min(cands, key=lambda c: self.d(n, c))
    def diner_side(self, item, plate):
        """'left'/'right' of item beside plate, as the diner at plate's edge sees it."""
        dx = self.x(item) - self.x(plate)
        return ("right" if dx > 0 else "left") if self.front(plate) else ("left" if dx > 0 else "right")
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
    def speaker_plate(self, plates):
        """The plate nearest the speaker's seat."""
        return min(plates, key=self.reach)
    # ---- the words of the wishes (module docstring)
    def left_side(self, n): return self.x(n) <= self.W / 2 - SIDE
    def right_side(self, n): return self.x(n) >= self.W / 2 + SIDE
    def left_end(self, n): return self.x(n) < self.W / 3
    def right_end(self, n): return self.x(n) > 2 * self.W / 3
    def at_front(self, n): return self.y(n) <= self.D / 3
    def at_back(self, n): return self.y(n) >= 2 * self.D / 3
    def corner(self, n, fb, lr):
        okx = self.x(n) <= self.W / 4 if lr == "left" else self.x(n) >= 3 * self.W / 4
        oky = self.y(n) <= self.D / 4 if fb == "front" else self.y(n) >= 3 * self.D / 4
        return okx and oky
    def close_to_me(self, n): return self.y(n) <= self.D / 3 and abs(self.x(n) - self.W / 2) <= self.W / 3
    def next_to(self, a, b): return self.gap(a, b) <= NEXT
    def left_of(self, a, b): return self.x(a) < self.ext(b)[0]
    def right_of(self, a, b): return self.x(a) > self.ext(b)[1]
    def behind(self, a, b):
        x0, x1, _, y1 = self.ext(b)
        return self.y(a) > y1 and x0 <= self.x(a) <= x1
    def beside_plate(self, item, plate, side):
        """item on the diner's `side` of plate, |dx| >= 0.15, centres within 0.8."""
        dx = abs(self.x(item) - self.x(plate)); dd = self.d(item, plate)
        sd = self.diner_side(item, plate)
        return sd == side and dx >= 0.15 and dd <= 0.8, f"{item} on the diner's {sd} of {plate}, |dx| {dx:.2f}, distance {dd:.2f}"
    def askew(self):
        """Objects whose theta is more than 2 degrees off a multiple of 90: {name: degrees off}."""
        out = {}
        for n, o in self.o.items():
            t = o["pose"][2]
            off = abs(((t + math.pi / 4) % (math.pi / 2)) - math.pi / 4)
            if off > SKEW:
                out[n] = math.degrees(off)
        return out


def mine(s, prefix):
    """(my plate, my `prefix` object): the plate nearest the speaker's seat, and the object of that
    kind nearest to it."""
    p = s.names("serving_plate")
    me = s.speaker_plate(p)
    return me, s.nearest(me, s.names(prefix))


# ------------------------------------------------------------------ the checks
# Each: id -> (what it asks, function(s) -> (ok, measured)).
CHECKS = {}


def check(rid, what):
    def deco(f):
        CHECKS[rid] = (what, f)
        return f
    return deco


# ================================================================ DF: dining
@check("DF1", "my fork (nearest the plate nearest the front middle) on no napkin (<= 10% overlap with each)")
def _(s):
    me, f = mine(s, "fork")
    sh = {n: s.share(f, n) for n in s.names("napkin")}
    return all(v <= 0.1 for v in sh.values()), f"my plate {me}, my fork {f}: " + ", ".join(f"{k} {v:.0%}" for k, v in sh.items())


@check("DF2", "my glass (nearest my plate) on my left of my plate: |dx| >= 0.15, within 0.8")
def _(s):
    me, g = mine(s, "glass")
    return s.beside_plate(g, me, "left")


@check("DF3", "the knife on the diner's left of the plate: |dx| >= 0.15, within 0.8")
def _(s):
    return s.beside_plate("knife_1", "serving_plate_1", "left")


@check("DF4", "my spoon behind my plate (centre beyond its back edge, within its x-span), nearer my plate than the guest's")
def _(s):
    me, sp = mine(s, "spoon")
    others = [p for p in s.names("serving_plate") if p != me]
    nearer = all(s.d(sp, me) < s.d(sp, p) for p in others)
    x0, x1, _, y1 = s.ext(me)
    return s.behind(sp, me) and nearer, f"{me} x {x0:.2f}..{x1:.2f}, back edge y {y1:.2f}; {s.xy(sp)}; nearer mine {nearer}"


@check("DF5", "my plate at the left end (x < W/3)")
def _(s):
    return s.left_end("serving_plate_1"), s.xy("serving_plate_1")


@check("DF6", "both glasses in the middle of the table (|x-W/2| <= W/4, |y-D/2| <= D/6)")
def _(s):
    g = s.names("glass")
    return len(g) == 2 and all(s.central(n) for n in g), s.xy(*g)


@check("DF7", "the guest's plate (not the one nearest the front middle) on the right side (x >= W/2 + 0.1) and >= 0.36 right of mine")
def _(s):
    p = s.names("serving_plate")
    if len(p) != 2:
        return False, f"{len(p)} plates"
    me = s.speaker_plate(p); g = [q for q in p if q != me][0]
    dx = s.x(g) - s.x(me)
    return s.right_side(g) and dx >= 0.36, f"guest {g}, x offset from mine {dx:.2f}; {s.xy(me, g)}"


@check("DF8", "both glasses at the right end (x > 2W/3)")
def _(s):
    g = s.names("glass")
    return len(g) == 2 and all(s.right_end(n) for n in g), s.xy(*g)


@check("DF9", "my napkin (nearest my plate) on my right of my plate: |dx| >= 0.15, within 0.8")
def _(s):
    me, n = mine(s, "napkin")
    return s.beside_plate(n, me, "right")


@check("DF10", "the glass in the back right corner: x >= 3W/4 AND y >= 3D/4")
def _(s):
    return s.corner("glass_1", "back", "right"), s.xy("glass_1")


# ================================================================ SD: study
@check("SD1", "mouse's centre left of the keyboard's footprint")
def _(s):
    return s.left_of("mouse", "keyboard"), f"keyboard x from {s.ext('keyboard')[0]:.2f}; {s.xy('mouse', 'keyboard')}"


@check("SD2", "lamp on the left (x <= W/2 - 0.1)")
def _(s):
    return s.left_side("lamp"), s.xy("lamp")


@check("SD3", "lamp in the back left corner: x <= W/4 AND y >= 3D/4")
def _(s):
    return s.corner("lamp", "back", "left"), s.xy("lamp")


@check("SD4", "mug on the left side (x <= W/2 - 0.1)")
def _(s):
    return s.left_side("mug"), s.xy("mug")


@check("SD5", "mug at the front, close to me: y <= D/3 AND |x - W/2| <= W/3")
def _(s):
    return s.close_to_me("mug"), s.xy("mug")


@check("SD6", "monitor on the right side (x >= W/2 + 0.1)")
def _(s):
    return s.right_side("monitor"), s.xy("monitor")


@check("SD7", "laptop on the left side (x <= W/2 - 0.1)")
def _(s):
    return s.left_side("laptop"), s.xy("laptop")


@check("SD8", "keyboard at the back (y >= 2D/3)")
def _(s):
    return s.at_back("keyboard"), s.xy("keyboard")


@check("SD9", "laptop next to the monitor (footprints within 0.15), its centre right of the monitor's footprint")
def _(s):
    g = s.gap("laptop", "monitor")
    return s.right_of("laptop", "monitor") and g <= NEXT, f"gap {g:.2f}, monitor x to {s.ext('monitor')[1]:.2f}; {s.xy('laptop', 'monitor')}"


@check("SD10", "mouse behind the keyboard (centre beyond its back edge, within its x-span)")
def _(s):
    x0, x1, _, y1 = s.ext("keyboard")
    return s.behind("mouse", "keyboard"), f"keyboard x {x0:.2f}..{x1:.2f}, back edge y {y1:.2f}; {s.xy('mouse')}"


# ================================================================ CT: coffee
@check("CT1", "keys off the tray (<= 10% overlap) AND in front of me: y <= D/3, |x - W/2| <= W/3")
def _(s):
    sh = s.share("keys", "tray")
    return sh <= 0.1 and s.close_to_me("keys"), f"keys' share on the tray {sh:.0%}; {s.xy('keys', 'tray')}"


@check("CT2", "remote at the left end (x < W/3)")
def _(s):
    return s.left_end("remote_controller"), s.xy("remote_controller")


@check("CT3", "vase in the back right corner: x >= 3W/4 AND y >= 3D/4")
def _(s):
    return s.corner("vase", "back", "right"), s.xy("vase")


@check("CT4", "both candles at the right end (x > 2W/3)")
def _(s):
    c = s.names("candle")
    return len(c) == 2 and all(s.right_end(n) for n in c), s.xy(*c)


@check("CT5", "magazines side by side along the back: no two overlapping > 10%, all y >= 2D/3, y span <= 0.1")
def _(s):
    m = s.names("magazine")
    ov = max((max(s.share(a, b), s.share(b, a)) for a, b in itertools.combinations(m, 2)), default=0.0)
    ys = [s.y(n) for n in m]
    ok = len(m) == 4 and ov <= 0.1 and all(s.at_back(n) for n in m) and max(ys) - min(ys) <= 0.1
    return ok, f"largest overlap {ov:.0%}, y span {max(ys) - min(ys):.2f}; {s.xy(*m)}"


@check("CT6", "all magazines on the right side (x >= W/2 + 0.1)")
def _(s):
    m = s.names("magazine")
    return len(m) == 4 and all(s.right_side(n) for n in m), s.xy(*m)


@check("CT7", "tray at the left end (x < W/3)")
def _(s):
    return s.left_end("tray"), s.xy("tray")


@check("CT8", "tray at the back (y >= 2D/3)")
def _(s):
    return s.at_back("tray"), s.xy("tray")


@check("CT9", "both candles' centres left of the vase's footprint")
def _(s):
    c = s.names("candle")
    return len(c) == 2 and all(s.left_of(n, "vase") for n in c), f"vase x from {s.ext('vase')[0]:.2f}; {s.xy('vase', *c)}"


@check("CT10", "remote next to the vase (footprints within 0.15)")
def _(s):
    g = s.gap("remote_controller", "vase")
    return g <= NEXT, f"gap {g:.2f}; {s.xy('remote_controller', 'vase')}"


# ================================================================ DT: dressing
PERFUMES = ("perfume_small", "perfume_medium", "perfume_large")


@check("DT1", "all three perfumes at the front (y <= D/3)")
def _(s):
    return all(s.at_front(n) for n in PERFUMES), s.xy(*PERFUMES)


@check("DT2", "all three perfumes on the left side (x <= W/2 - 0.1)")
def _(s):
    return all(s.left_side(n) for n in PERFUMES), s.xy(*PERFUMES)


@check("DT3", "mirror at the left end (x < W/3)")
def _(s):
    return s.left_end("mirror"), s.xy("mirror")


@check("DT4", "jewellery box in the back right corner: x >= 3W/4 AND y >= 3D/4")
def _(s):
    return s.corner("jewellery_box", "back", "right"), s.xy("jewellery_box")


@check("DT5", "watch on top of the jewellery box (>= 90% of its footprint over the box's)")
def _(s):
    return s.on("watch", "jewellery_box"), f"watch's share on the box {s.share('watch', 'jewellery_box'):.0%}; {s.xy('watch', 'jewellery_box')}"


@check("DT6", "lipstick's centre left of the palette's footprint")
def _(s):
    return s.left_of("lipstick", "palette"), f"palette x from {s.ext('palette')[0]:.2f}; {s.xy('lipstick', 'palette')}"


@check("DT7", "hairbrush on the left (x <= W/2 - 0.1) AND close to me (y <= D/3, |x - W/2| <= W/3)")
def _(s):
    return s.left_side("hairbrush") and s.close_to_me("hairbrush"), s.xy("hairbrush")


@check("DT8", "moisturiser in the front right corner: x >= 3W/4 AND y <= D/4")
def _(s):
    return s.corner("moisturiser", "front", "right"), s.xy("moisturiser")


@check("DT9", "palette on the right side (x >= W/2 + 0.1)")
def _(s):
    return s.right_side("palette"), s.xy("palette")


@check("DT10", "serum's footprint within 0.15 of a perfume's")
def _(s):
    g = {n: s.gap("serum", n) for n in PERFUMES}
    return min(g.values()) <= NEXT, "gaps " + ", ".join(f"{k} {v:.2f}" for k, v in g.items())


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
        if os.path.dirname(os.path.relpath(f, od)).startswith("seed"):
            continue  # another seed's output, under seed 0's folder
        with open(f) as fh:
            return json.load(fh)
    return None


def default_setitup():
    for c in ("./.venv/bin/setitup", os.path.join(REPO, ".venv", "bin", "setitup"),
              os.environ.get("SETITUP", ""), shutil.which("setitup") or ""):
        if c and os.access(c, os.X_OK):
            return c
    return "./.venv/bin/setitup"


def family_of(rid):
    return rid.rstrip("0123456789")


def judge(rc, doc, fn):
    """(verdict, measured): True only when rc is 0, the wish holds and nothing is askew; None when
    there is no layout or the check crashed."""
    if doc is None:
        return None, None
    try:
        s = L(doc)
        ok, measured = fn(s)
        ok = bool(ok)
    except KeyError as e:  # an object the check needs is not in the layout: the tool lost it
        return False, f"check could not find {e}"
    except Exception:  # a bug in the check itself: say so loudly, never count it as a pass
        traceback.print_exc()
        return None, "CHECK BUG: " + traceback.format_exc().strip().splitlines()[-1]
    why = [] if ok else ["wish not held"]
    if rc != 0:
        why.append(f"exit {rc}")
    sk = s.askew()
    if sk:
        why.append("askew: " + ", ".join(f"{n} {v:.1f} deg off" for n, v in sorted(sk.items())))
    return not why, ("; ".join(why) + " | " if why else "") + measured


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--setitup", default=default_setitup())
    ap.add_argument("--out", default=None)
    ap.add_argument("--only", default="")
    ap.add_argument("--rejudge", action="store_true",
                    help="judge the outputs already under --out again, without running setitup")
    ap.add_argument("--seeds", type=int, default=1,
                    help="run each request at seeds 0..N-1 (each seed is one case)")
    a = ap.parse_args()
    if a.rejudge and not a.out:
        sys.exit("--rejudge needs --out DIR")
    if a.seeds < 1:
        sys.exit("--seeds must be at least 1")
    out = a.out or tempfile.mkdtemp(prefix="defaults-")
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
            old = {(r["id"], r.get("seed", 0)): r for r in map(json.loads, filter(str.strip, fh))}
    for rid, fam, ins, objs in R:
        if only and rid not in only:
            continue
        what, fn = CHECKS[rid]
        for seed in range(a.seeds):
            od = os.path.join(out, rid) if seed == 0 else os.path.join(out, rid, f"seed{seed}")
            label = rid if a.seeds == 1 else f"{rid}@{seed}"
            cmd = [a.setitup, "arrange", "--family", fam, "-i", ins, "-o", ",".join(objs),
                   "--seed", str(seed), "--json", "--no-render", "--out", od]
            if a.rejudge:
                if not os.path.exists(os.path.join(od, "stdout.txt")):
                    continue
                with open(os.path.join(od, "stdout.txt")) as fh:
                    so = fh.read()
                with open(os.path.join(od, "stderr.txt")) as fh:
                    se = fh.read()
                rec = old.get((rid, seed), {})
                rc, dt = rec.get("rc", "?"), rec.get("seconds", 0.0)
            else:
                if seed == 0:  # no stale layout.json from an earlier run (keeps the seed<k> folders)
                    for f in ("layout.json", "stdout.txt", "stderr.txt"):
                        if os.path.exists(os.path.join(od, f)):
                            os.remove(os.path.join(od, f))
                    for d in glob.glob(os.path.join(od, "*")):
                        if os.path.isdir(d) and not os.path.basename(d).startswith("seed"):
                            shutil.rmtree(d, ignore_errors=True)
                else:
                    shutil.rmtree(od, ignore_errors=True)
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
            try:
                doc = read_doc(so, od)
            except (ValueError, OSError):
                doc = None
            warns = warnings_of(doc, se)
            verdict, measured = judge(rc, doc, fn)
            if doc is None:
                measured = f"no layout (exit {rc}): " + (se.strip().splitlines() or ["(no stderr)"])[-1][:160]
            n += 1
            passed += verdict is True
            about = [w for w in warns if about_check(w, WARN_ABOUT.get(rid, ()))]
            tag = "PASS" if verdict else ("ERROR" if verdict is None else ("FAIL (warned)" if about else "FAIL"))
            status = ((doc or {}).get("report") or {}).get("status")
            print(f"{label} {tag:13s} rc={rc} warnings={'yes' if warns else 'no'}({len(warns)}) "
                  f"status={status} {dt:5.1f}s  [{fam}] {ins[:60]!r}")
            print(f"    check: {what}\n    measured: {measured}")
            for w in warns:
                print(f"    warning{' (about this)' if w in about else ''}: {w[:200]}")
            results.append({"id": rid, "seed": seed, "family": fam, "tie": TIES[rid][0],
                            "instruction": ins, "verdict": tag, "rc": rc, "status": status,
                            "warnings": warns, "warned_about_check": bool(about), "check": what,
                            "measured": measured, "seconds": round(dt, 1)})
            sys.stdout.flush()
    old.update({(r["id"], r["seed"]): r for r in results})  # a run with --only keeps the others' records
    order = [x[0] for x in R]
    with open(os.path.join(out, "results.jsonl"), "w") as fh:
        for r in sorted(old.values(), key=lambda r: (order.index(r["id"]) if r["id"] in CHECKS else 99,
                                                     r.get("seed", 0))):
            fh.write(json.dumps(r) + "\n")
    print()

    def line(label, rs, desc):
        c = {t: sum(r["verdict"] == t for r in rs) for t in ("PASS", "FAIL", "FAIL (warned)", "ERROR")}
        print(f"{label}: PASS {c['PASS']} / FAIL {c['FAIL']} / FAIL (warned) {c['FAIL (warned)']} / "
              f"ERROR {c['ERROR']}  ({c['PASS']}/{len(rs)})  {desc}")

    for k in FAMILIES:
        rs = [r for r in results if family_of(r["id"]) == k]
        if rs:
            line(k, rs, FAMILIES[k].split(" (")[0])
    for k in TIE_KINDS:
        rs = [r for r in results if r["tie"] == k]
        if rs:
            line(f"tie {k}", rs, TIE_KINDS[k])
    print(f"defaults: {passed}/{n} understood ({passed / max(n, 1):.0%})  [outputs in {out}]")
    sys.exit(0 if n and passed / n >= 0.8 else 1)


if __name__ == "__main__":
    main()
