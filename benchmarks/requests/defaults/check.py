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
import functools
import itertools
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, ".."))
import runner  # noqa: E402  (../runner.py: what the request sets share)
from requests import FAMILIES, TIE_KINDS, TIES, WARN_ABOUT, R  # noqa: E402  (requests.py beside this file, not the HTTP library)

SIDE = 0.1          # how far beyond the middle a "left/right side" object's centre must be
NEXT = 0.15         # "next to": the gap between the footprints
SKEW = math.radians(2)


class L(runner.Layout):
    """runner.Layout, with the words of the wishes and the askew test."""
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
check = functools.partial(runner.check, CHECKS)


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
def faults(rc, s):
    """What fails a case besides the wish: a non-zero exit, objects askew."""
    why = []
    if rc != 0:
        why.append(f"exit {rc}")
    sk = s.askew()
    if sk:
        why.append("askew: " + ", ".join(f"{n} {v:.1f} deg off" for n, v in sorted(sk.items())))
    return why


def main():
    groups = ([(k, FAMILIES[k].split(" (")[0], lambda r, k=k: runner.group_of(r["id"]) == k)
               for k in FAMILIES]
              + [(f"tie {k}", TIE_KINDS[k], lambda r, k=k: r["tie"] == k) for k in TIE_KINDS])
    runner.main("defaults", R, CHECKS, WARN_ABOUT, groups, layout=L, faults=faults, seeds=True,
                head=lambda rid, seed, fam: {"id": rid, "seed": seed, "family": fam,
                                             "tie": TIES[rid][0]},
                no_layout="no layout (exit {rc}): ")


if __name__ == "__main__":
    main()
