"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones recorded in ../family_defaults.py (copied from ``setitup arrange
--family F`` on the default request; dining's one-diner default from "Please
set the table for one." on the one-diner objects); this set's author did not
run setitup.  Also checks that the set is well formed: 8 requests per family,
ids ED1-ED8, ES1-ES8, EC1-EC8, ET1-ET8, each family's default objects
exactly, every id in TIES / WARN_ABOUT / CHECKS / MET, the tie kinds from
TIE_KINDS, the warning words quoted verbatim (and in lower case, as the
runner matches them) from the instruction, and that no instruction repeats
one of the earlier held-out sets' (../heldout5, ../heldout6, ../heldout7
and ../heldout8 requests.py, when they are there; the other request sets
are not opened), nor shares a run of 6 or more words with one of them (stock phrases about
the table's edges, ends, sides and corners aside, ``STOCK``).

Works both from benchmarks/requests/heldout9/ and from a copy elsewhere (it
then finds the shared helpers in /work/main/benchmarks/requests, or in the
folder named by $SETITUP_REQUESTS).

``S`` is the shared layout class (runner.py), as the runner gives it to the checks.
"""
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def requests_dir():
    """The folder holding runner.py and family_defaults.py: this folder's parent when
    the set sits in benchmarks/requests/, else $SETITUP_REQUESTS or the main checkout's."""
    for d in (os.path.join(HERE, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    sys.exit("cannot find benchmarks/requests (runner.py, family_defaults.py); "
             "set SETITUP_REQUESTS")


REQ = requests_dir()
sys.path.insert(0, REQ)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("heldout9_requests", "requests.py")
CHECKS = _load("heldout9_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT = _req.R, _req.TIES, _req.WARN_ABOUT
FAMILIES, TIE_KINDS = _req.FAMILIES, _req.TIE_KINDS

PI = math.pi
Q = PI / 2  # a quarter turn


S = runner.Layout  # the layout class the runner gives the checks


# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import DEFAULTS, default_key, layout_problems, selftest  # noqa: E402


def _shift(key, names, dx=0.0, dy=0.0):
    """Default poses of ``names`` in ``key``, moved by (dx, dy)."""
    objs = DEFAULTS[key][1]
    return {n: (objs[n][0][0] + dx, objs[n][0][1] + dy) for n in names}


_TWO = DEFAULTS["dining_two"][1]
_FIRST = [n for n in _TWO if n.endswith("_1")]
_SECOND = [n for n in _TWO if n.endswith("_2")]
_MAGS = [f"magazine_{i}" for i in range(1, 5)]

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # the glass brought in next to the plate, knife and spoon moved out past it
    "ED1": {"glass_1": (1.80, 0.36), "knife_1": (1.98, 0.452), "spoon_1": (2.14, 0.413)},
    # the napkin turned to lie along the front edge under the plate's front rim
    "ED2": {"napkin_1": (1.476, 0.09, Q)},
    # the whole setting slid 0.55 to the left
    "ED3": _shift("dining_one", DEFAULTS["dining_one"][1], dx=-0.55),
    # knife and spoon laid on the napkin with the fork
    "ED4": {"knife_1": (1.144, 0.45), "spoon_1": (1.144, 0.45)},
    # one diner at each end, each setting turned to face along the table
    "ED5": {"serving_plate_1": (0.3, 1.0), "napkin_1": (0.3, 1.33, Q),
            "fork_1": (0.3, 1.33, Q), "knife_1": (0.3, 0.70, Q),
            "spoon_1": (0.3, 0.58, Q), "glass_1": (0.75, 0.55),
            "serving_plate_2": (2.7, 1.0), "napkin_2": (2.7, 0.67, Q),
            "fork_2": (2.7, 0.67, Q), "knife_2": (2.7, 1.30, Q),
            "spoon_2": (2.7, 1.42, Q), "glass_2": (2.25, 1.45)},
    # each napkin out beyond its fork, the fork on the table next to the plate
    "ED6": {"napkin_1": (0.98, 0.45), "fork_1": (1.2, 0.446),
            "napkin_2": (1.95, 1.673), "fork_2": (1.73, 1.675)},
    # each spoon turned crosswise just beyond its plate
    "ED7": {"spoon_1": (1.481, 0.62, Q), "spoon_2": (1.468, 1.43, Q)},
    # the guest's glass brought round to the right-hand end, on her left
    "ED8": {"glass_2": (2.0, 1.78)},
    # the mouse out to the right, the mug brought in behind it
    "ES1": {"mouse": (2.8, 0.302), "mug": (2.5, 0.95)},
    # the laptop against the left edge
    "ES2": {"laptop": (0.51, 0.905)},
    # the laptop slid right, still in front of the monitor
    "ES3": {"laptop": (2.05, 0.905)},
    # the lamp just behind the mouse
    "ES4": {"lamp": (2.43, 0.58)},
    # the mug just left of the keyboard
    "ES5": {"mug": (0.6, 0.364)},
    # the mouse out to the right, the mug in the gap
    "ES6": {"mouse": (2.75, 0.302), "mug": (2.45, 0.36)},
    # the monitor against the right edge
    "ES7": {"monitor": (2.25, 1.771)},
    # keyboard and mouse forward, the laptop centred in the space, the lamp out right
    "ES8": {"keyboard": (1.526, 0.2), "mouse": (2.43, 0.2), "laptop": (1.504, 0.95),
            "lamp": (2.6, 1.45)},
    # the magazines in a 2 x 2 block at the left, the tray (with keys and remote) along
    "EC1": {"magazine_1": (0.27, 0.37), "magazine_2": (0.815, 0.37),
            "magazine_3": (0.27, 1.12), "magazine_4": (0.815, 1.12),
            **_shift("coffee", ("tray", "keys", "remote_controller"), dx=0.091)},
    # two magazines flanking the tray
    "EC2": {"magazine_3": (0.7, 0.4), "magazine_4": (2.3, 0.4)},
    # keys and remote in the back right corner
    "EC3": {"keys": (2.75, 1.85), "remote_controller": (2.5, 1.8)},
    # keys at the tray's left end, remote at its right end
    "EC4": {"keys": (1.17, 0.227), "remote_controller": (1.88, 0.296)},
    # the candles spread out either side of the vase
    "EC5": {"candle_1": (0.45, 0.85), "candle_2": (2.6, 1.0)},
    # the vase just left of the tray
    "EC6": {"vase": (0.85, 0.35)},
    # the tray at the right end, halfway back
    "EC7": {"tray": (2.55, 1.0)},
    # the tray (with keys and remote) in front of the pile
    "EC8": {"tray": (0.6, 0.7), "keys": (0.5, 0.6), "remote_controller": (0.75, 0.7)},
    # the small perfume left of the mirror, in front of the serum's end
    "ET1": {"perfume_small": (0.9, 1.0)},
    # the hairbrush just in front of the big perfume
    "ET2": {"hairbrush": (2.41, 0.85)},
    # the box nudged right, the watch on its left
    "ET3": {"jewellery_box": (0.6, 0.315), "watch": (0.2, 0.229)},
    # palette, lipstick and brush moved out to the right, by the hairbrush
    "ET4": {"palette": (2.25, 0.4), "lipstick": (2.52, 0.4), "makeup_brush": (2.59, 0.409)},
    # the palette on the box
    "ET5": {"palette": (0.424, 0.315)},
    # the brush on the palette's left
    "ET6": {"makeup_brush": (1.17, 0.474)},
    # the box halfway back along the left edge
    "ET7": {"jewellery_box": (0.25, 0.75)},
    # the skincare in a row right of the mirror, in front of the perfumes
    "ET8": {"moisturiser": (2.2, 0.95), "cleanser": (2.45, 0.95), "serum": (2.65, 0.95)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("fork", "knife"), ("fork", "spoon"), ("knife", "spoon"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("palette", "jewellery_box")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _words(t):
    return re.findall(r"[a-z0-9']+", t.lower())


EARLIER = ("heldout5", "heldout6", "heldout7", "heldout8")


def _earlier_texts():
    """The fifth to eighth held-out sets' instructions, when they are there."""
    texts = []
    for name in EARLIER:
        path = os.path.join(REQ, name, "requests.py")
        if not os.path.exists(path):
            print(f"(no {name}/requests.py beside the helpers: not compared)")
            continue
        mod = runner.load(os.path.dirname(path), f"{name}_requests_for_h9",
                          "requests.py")
        texts += [(name, r[0], r[2]) for r in mod.R]
    return texts


RUN = 6  # a shared run of this many words counts as a repeated phrasing
# Stock words about the table's edges, ends, sides and corners: a shared run made only
# of these (and naming an edge, end, side or corner) is a stock phrase, not a repeat.
STOCK = {"the", "a", "of", "to", "at", "on", "in", "from", "by", "along", "table",
         "front", "back", "left", "right", "far", "hand", "edge", "edges", "end",
         "ends", "side", "sides", "corner", "corners", "desk", "right-hand",
         "left-hand"}
PLACES = {"edge", "edges", "end", "ends", "side", "sides", "corner", "corners"}


def _runs(t, n=RUN):
    w = _words(t)
    return {tuple(w[i:i + n]) for i in range(len(w) - n + 1)}


def _stock(run):
    return set(run) <= STOCK and bool(set(run) & PLACES)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if len(set(ids)) != len(ids):
        problems.append("duplicate ids")
    prefix = {"dining": "ED", "study": "ES", "coffee": "EC", "dressing": "ET"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    expected = {f"{p}{i}" for p in prefix.values() for i in range(1, 9)}
    if set(ids) != expected:
        problems.append(f"ids not ED1-ED8, ES1-ES8, EC1-EC8, ET1-ET8: "
                        f"{sorted(set(ids) ^ expected)}")
    earlier = _earlier_texts()
    same = {" ".join(_words(t)): (n, i) for n, i, t in earlier}
    for rid, fam, text, objects in R:
        if not rid.startswith(prefix[fam]):
            problems.append(f"{rid}: id prefix does not match {fam}")
        if fam == "dining":
            want = (_req.DINING_ONE if int(rid[2:]) <= 4 else _req.DINING_TWO)
            if list(objects) != list(want):
                problems.append(f"{rid}: objects are not the family's default "
                                f"{'one' if int(rid[2:]) <= 4 else 'two'}-diner set")
        else:
            want = {"study": _req.STUDY, "coffee": _req.COFFEE,
                    "dressing": _req.DRESSING}[fam]
            if list(objects) != list(want):
                problems.append(f"{rid}: objects are not the family's defaults")
        known = DEFAULTS[default_key(fam, objects)][1]
        bad = [o for o in objects if o not in known]
        if bad:
            problems.append(f"{rid}: objects not in the default {bad}")
        key = " ".join(_words(text))
        if key in same:
            problems.append(f"{rid}: repeats {same[key][0]} {same[key][1]}")
        mine = _runs(text)
        for name, oid, t in earlier:
            shared = {r for r in mine & _runs(t) if not _stock(r)}
            if shared:
                problems.append(f"{rid}: shares the phrasing "
                                f"{' '.join(sorted(shared)[0])!r} with {name} {oid}")
        tables = {"TIES": TIES, "WARN_ABOUT": WARN_ABOUT,
                  "CHECKS": CHECKS, "MET": MET}
        for table, d in tables.items():
            if rid not in d:
                problems.append(f"{rid}: missing from {table}")
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words.lower() not in text.lower():
                problems.append(f"{rid}: warn words {words!r} not in text")
            if words != words.lower():
                # the runner matches them against lower-cased warnings
                problems.append(f"{rid}: warn words {words!r} not lower case")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(MET)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


# Layouts that lack objects a check needs (id, default key, the objects kept): each
# check must fail on them ("missing ..."), never raise; every id on an empty table too.
_D1 = list(DEFAULTS["dining_one"][1])
_D2 = list(DEFAULTS["dining_two"][1])
MISSING = [("ED1", "dining_one", [n for n in _D1 if n != "glass_1"]),
           ("ED3", "dining_one", [n for n in _D1 if n != "fork_1"]),
           ("ED5", "dining_one", _D1),
           ("ED6", "dining_one", _D1),
           ("ED8", "dining_two", [n for n in _D2 if n != "glass_2"]),
           ("ES1", "study", [n for n in DEFAULTS["study"][1] if n != "mug"]),
           ("ES8", "study", ["laptop", "keyboard"]),
           ("EC1", "coffee", ["tray", "magazine_1", "magazine_2", "magazine_3"]),
           ("EC2", "coffee", _MAGS),
           ("EC5", "coffee", ["candle_1", "candle_2"]),
           ("ET2", "dressing", ["hairbrush", "perfume_small", "perfume_medium"]),
           ("ET4", "dressing", [n for n in DEFAULTS["dressing"][1] if n != "palette"]),
           ("ET8", "dressing", ["mirror", "moisturiser", "cleanser"]),
           *((r[0], default_key(r[1], r[3]), []) for r in R)]


def main():
    print(f"shared helpers from {REQ}")
    return selftest(R, CHECKS, MET, S, feasible,
                    well_formed(), MISSING, TIES)


if __name__ == "__main__":
    sys.exit(main())
