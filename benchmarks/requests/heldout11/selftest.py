"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones recorded in ../family_defaults.py (copied from ``setitup arrange
--family F`` on the default request; dining's one-diner default from "Please
set the table for one." on the one-diner objects); this set's author did not
run setitup.  Also checks that the set is well formed: 8 requests per family,
ids GD1-GD8, GS1-GS8, GC1-GC8, GT1-GT8, each family's default objects
exactly, every id in TIES / WARN_ABOUT / CHECKS / MET, the tie kinds from
TIE_KINDS, the warning words quoted verbatim (and in lower case, as the
runner matches them) from the instruction, and that no instruction repeats
one of the earlier held-out sets' (../heldout5 to ../heldout10 requests.py,
when they are there; the other request sets are not opened), nor shares a
run of 6 or more words with one of them (stock phrases about the table's
edges, ends, sides and corners aside, ``STOCK``).

Works both from benchmarks/requests/heldout11/ and from a copy elsewhere (it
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


_req = _load("heldout11_requests", "requests.py")
CHECKS = _load("heldout11_checks", "checks.py").CHECKS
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


_MAGS = [f"magazine_{i}" for i in range(1, 5)]

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
_MINE = ("serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1")
MET = {
    # napkin and fork moved over to the right, past the glass: nothing left of the plate
    "GD1": {"napkin_1": (2.4, 0.45), "fork_1": (2.39, 0.454)},
    # the plate pulled down to the front edge
    "GD2": {"serving_plate_1": (1.476, 0.18)},
    # napkin and fork a little further left, the glass tucked in behind the knife and spoon
    "GD3": {"napkin_1": (1.04, 0.45), "fork_1": (1.03, 0.454), "glass_1": (1.9, 0.77)},
    # the napkin just past the glass, the fork left alone on the table
    "GD4": {"napkin_1": (2.4, 0.45)},
    # her glass moved over to her own left (+x, as she sits at the back)
    "GD5": {"glass_2": (2.0, 1.75)},
    # both settings pushed out to their edges, clear of the centre point
    "GD6": {"serving_plate_1": (1.481, 0.2), "napkin_1": (1.147, 0.24),
            "fork_1": (1.141, 0.24), "knife_1": (1.778, 0.23), "spoon_1": (1.942, 0.25),
            "serving_plate_2": (1.468, 1.8), "napkin_2": (1.85, 1.76),
            "fork_2": (1.85, 1.76), "knife_2": (1.168, 1.75)},
    # her plate brought right up to the back edge
    "GD7": {"serving_plate_2": (1.468, 1.82)},
    # my whole setting slid 0.64 (about 30 cm) to the right, hers left where it is
    "GD8": _shift("dining_two", _MINE, dx=0.64),
    # the lamp just left of the keyboard's left end, level with it
    "GS1": {"lamp": (0.6, 0.364)},
    # the mug just left of the laptop, level with it
    "GS2": {"mug": (0.8, 0.905)},
    # the laptop moved to the left, out of the middle strip
    "GS3": {"laptop": (0.55, 0.95)},
    # monitor and keyboard brought in from the back and front edges, lamp and mug moved
    "GS4": {"monitor": (1.498, 1.6), "keyboard": (1.526, 0.38), "lamp": (2.5, 1.5),
            "mug": (2.6, 0.753)},
    # the mouse parked in the back left corner
    "GS5": {"mouse": (0.3, 1.8)},
    # the keyboard turned a quarter and laid along the left edge
    "GS6": {"keyboard": (0.2, 0.9, Q)},
    # the monitor slid left, all of it left of the middle
    "GS7": {"monitor": (0.77, 1.771)},
    # the laptop halfway between keyboard and monitor, the lamp moved out of its way
    "GS8": {"laptop": (1.504, 1.0675), "lamp": (2.4, 1.4)},
    # the keys on top of the magazine pile
    "GC1": {"keys": (0.65, 1.503)},
    # the candles in the two back corners
    "GC2": {"candle_1": (0.15, 1.85), "candle_2": (2.85, 1.85)},
    # the vase against the right edge
    "GC3": {"vase": (2.85, 1.03)},
    # the pile in the middle, vase and candles moved out of its way
    "GC4": {**{m: (1.5, 1.25) for m in _MAGS}, "vase": (1.5, 1.85),
            "candle_1": (0.5, 1.0), "candle_2": (2.5, 1.0)},
    # the remote turned a quarter, lying across the tray
    "GC5": {"remote_controller": (1.75, 0.296, Q)},
    # tray (with keys and remote) moved to the right, the front middle left empty
    "GC6": {"tray": (2.45, 0.314), "keys": (2.3, 0.227), "remote_controller": (2.6, 0.296)},
    # two magazines turned a quarter and laid on the tray, two left in the corner
    "GC7": {"magazine_1": (1.509, 0.314, Q), "magazine_2": (1.509, 0.314, Q)},
    # the remote off the tray, against the right edge
    "GC8": {"remote_controller": (2.9, 0.5)},
    # the perfumes in single file just right of the mirror, clear of the right end
    "GT1": {"perfume_large": (2.08, 1.3), "perfume_medium": (2.08, 1.05),
            "perfume_small": (2.08, 0.85)},
    # palette, lipstick and brush over at the right end
    "GT2": {"palette": (2.3, 0.3), "lipstick": (2.05, 0.55), "makeup_brush": (2.55, 0.6)},
    # the small perfume on the mirror's base
    "GT3": {"perfume_small": (1.464, 1.33)},
    # jewellery box and hairbrush swapped between the front corners
    "GT4": {"jewellery_box": (2.7, 0.2), "hairbrush": (0.3, 0.3)},
    # the serum just left of the palette
    "GT5": {"serum": (1.1, 0.474)},
    # the makeup brush moved well right of the lipstick
    "GT6": {"makeup_brush": (2.2, 0.4)},
    # the skincare spread out with wider gaps
    "GT7": {"moisturiser": (0.15, 1.29), "cleanser": (0.55, 1.25), "serum": (0.87, 1.246)},
    # box, palette and hairbrush pulled to the front edge
    "GT8": {"jewellery_box": (0.424, 0.175), "palette": (1.406, 0.125),
            "hairbrush": (2.735, 0.3)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("keys", "magazine"), ("remote_controller", "magazine"), ("magazine", "tray"),
          ("magazine", "magazine"),
          ("perfume_small", "mirror")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _words(t):
    return re.findall(r"[a-z0-9']+", t.lower())


EARLIER = ("heldout5", "heldout6", "heldout7", "heldout8", "heldout9", "heldout10")


def _earlier_texts():
    """The fifth to tenth held-out sets' instructions, when they are there."""
    texts = []
    for name in EARLIER:
        path = os.path.join(REQ, name, "requests.py")
        if not os.path.exists(path):
            print(f"(no {name}/requests.py beside the helpers: not compared)")
            continue
        mod = runner.load(os.path.dirname(path), f"{name}_requests_for_h11",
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
    prefix = {"dining": "GD", "study": "GS", "coffee": "GC", "dressing": "GT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    expected = {f"{p}{i}" for p in prefix.values() for i in range(1, 9)}
    if set(ids) != expected:
        problems.append(f"ids not GD1-GD8, GS1-GS8, GC1-GC8, GT1-GT8: "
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
_ST = list(DEFAULTS["study"][1])
_CO = list(DEFAULTS["coffee"][1])
_DR = list(DEFAULTS["dressing"][1])
MISSING = [("GD1", "dining_one", [n for n in _D1 if n != "fork_1"]),
           ("GD3", "dining_one", [n for n in _D1 if n != "glass_1"]),
           ("GD4", "dining_one", [n for n in _D1 if n != "napkin_1"]),
           ("GD5", "dining_two", [n for n in _D2 if n != "glass_2"]),
           ("GD6", "dining_two", [n for n in _D2 if n != "knife_2"]),
           ("GD7", "dining_one", _D1),
           ("GD8", "dining_two", [n for n in _D2 if n != "spoon_1"]),
           ("GS1", "study", [n for n in _ST if n != "lamp"]),
           ("GS3", "study", [n for n in _ST if n != "laptop"]),
           ("GS4", "study", [n for n in _ST if n != "mug"]),
           ("GS8", "study", ["laptop", "keyboard"]),
           ("GC1", "coffee", [n for n in _CO if n != "keys"]),
           ("GC2", "coffee", ["candle_1", "vase"]),
           ("GC4", "coffee", [n for n in _CO if n != "magazine_3"]),
           ("GC6", "coffee", [n for n in _CO if n != "vase"]),
           ("GC7", "coffee", [n for n in _CO if n != "magazine_4"]),
           ("GT1", "dressing", [n for n in _DR if n != "perfume_large"]),
           ("GT2", "dressing", ["palette", "lipstick"]),
           ("GT7", "dressing", [n for n in _DR if n != "serum"]),
           ("GT8", "dressing", [n for n in _DR if n != "hairbrush"]),
           *((r[0], default_key(r[1], r[3]), []) for r in R)]


def main():
    print(f"shared helpers from {REQ}")
    return selftest(R, CHECKS, MET, S, feasible,
                    well_formed(), MISSING, TIES)


if __name__ == "__main__":
    sys.exit(main())
