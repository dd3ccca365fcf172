"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones recorded in ../family_defaults.py (copied from ``setitup arrange
--family F`` on the default request; dining's one-diner default from "Please
set the table for one." on the one-diner objects); this set's author did not
run setitup.  Also checks that the set is well formed: 8 requests per family,
ids HD1-HD8, HS1-HS8, HC1-HC8, HT1-HT8, each family's default objects
exactly, every id in TIES / WARN_ABOUT / CHECKS / MET, the tie kinds from
TIE_KINDS, the warning words quoted verbatim (and in lower case, as the
runner matches them) from the instruction, and that no instruction repeats
one of the earlier held-out sets' (../heldout5 to ../heldout11 requests.py,
when they are there; the other request sets are not opened), nor shares a
run of 6 or more words with one of them (stock phrases about the table's
edges, ends, sides and corners aside, ``STOCK``).

Works both from benchmarks/requests/heldout12/ and from a copy elsewhere (it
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


_req = _load("heldout12_requests", "requests.py")
CHECKS = _load("heldout12_checks", "checks.py").CHECKS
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


_HERS = ("serving_plate_2", "napkin_2", "fork_2", "knife_2", "spoon_2", "glass_2")

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # the glass moved up to about two o'clock (55 degrees) from the plate
    "HD1": {"glass_1": (2.008, 0.737)},
    # the setting mirrored about the plate: knife, spoon, glass on the left, napkin and fork
    # on the right
    "HD2": {"knife_1": (1.173, 0.452), "spoon_1": (1.013, 0.413), "glass_1": (0.802, 0.26),
            "napkin_1": (1.808, 0.45), "fork_1": (1.818, 0.454)},
    # the whole setting slid left so the plate is a third of the way along
    "HD3": _shift("dining_one", DEFAULTS["dining_one"][1], dx=1.0 - 1.476),
    # fork, knife and spoon pulled down to an inch from the edge, the napkin with them
    "HD4": {"napkin_1": (1.144, 0.29), "fork_1": (1.134, 0.275), "knife_1": (1.779, 0.275),
            "spoon_1": (1.939, 0.255)},
    # Gran's spoon tucked in, her glass brought round in front of her knife
    "HD5": {"spoon_2": (1.07, 1.683), "glass_2": (1.168, 1.3)},
    # both glasses brought in, well clear of every edge
    "HD6": {"glass_1": (2.0, 0.8), "glass_2": (1.0, 1.2)},
    # the two glasses brought in towards each other on the right of the plates
    "HD7": {"glass_1": (1.85, 0.85), "glass_2": (1.85, 1.25)},
    # her whole setting slid along to the left end, mine left where it is
    "HD8": _shift("dining_two", _HERS, dx=0.9 - 1.468),
    # the lamp in the back right corner, further than the monitor
    "HS1": {"lamp": (2.85, 1.8)},
    # the laptop in the front right corner, keyboard and mouse moved left
    "HS2": {"laptop": (2.45, 0.32), "keyboard": (0.95, 0.364), "mouse": (1.82, 0.3)},
    # the lamp in front of the monitor's middle, the laptop moved to the left
    "HS3": {"lamp": (1.498, 1.42), "laptop": (0.52, 0.95)},
    # the mug just left of the monitor's left end, at the back
    "HS4": {"mug": (0.6, 1.77)},
    # the laptop moved back for a 0.32 slot, the lamp out of its way
    "HS5": {"laptop": (1.504, 1.184), "lamp": (2.35, 1.35)},
    # lamp and mug brought in within reach
    "HS6": {"lamp": (2.25, 0.95), "mug": (2.5, 0.62)},
    # the mouse on the closed laptop
    "HS7": {"mouse": (1.504, 0.905)},
    # lamp and mug swapped
    "HS8": {"lamp": (2.728, 0.753), "mug": (1.961, 1.4)},
    # one magazine in each corner
    "HC1": {"magazine_1": (0.3, 0.4), "magazine_2": (2.7, 0.4), "magazine_3": (0.3, 1.6),
            "magazine_4": (2.7, 1.6)},
    # candles at the quarter marks, vase in the middle, the row a little forward
    "HC2": {"candle_1": (0.75, 0.95), "vase": (1.5, 0.95), "candle_2": (2.25, 0.95)},
    # the vase at the front middle, the tray (with keys and remote) moved back behind it
    "HC3": {"vase": (1.5, 0.17), "tray": (1.5, 0.64), "keys": (1.41, 0.55),
            "remote_controller": (1.62, 0.62)},
    # two piles of two side by side at the back left
    "HC4": {"magazine_1": (0.3, 1.6), "magazine_2": (0.3, 1.6), "magazine_3": (0.86, 1.6),
            "magazine_4": (0.86, 1.6)},
    # the tray with keys and remote centred on the right half
    "HC5": {"tray": (2.25, 0.314), "keys": (2.157, 0.227), "remote_controller": (2.367, 0.296)},
    # one candle forward, the other back
    "HC6": {"candle_1": (1.212, 0.75), "candle_2": (1.875, 1.45)},
    # the keys off the tray, just in front of the vase
    "HC7": {"keys": (1.529, 0.76)},
    # the remote against the back edge in the middle
    "HC8": {"remote_controller": (1.5, 1.87)},
    # box, watch, moisturiser and cleanser moved right, clear of the left end
    "HT1": {"jewellery_box": (0.56, 0.315), "watch": (0.95, 0.229), "moisturiser": (0.435, 1.292),
            "cleanser": (0.64, 1.248)},
    # the cleanser at the right end
    "HT2": {"cleanser": (2.85, 1.2)},
    # the serum next to the hairbrush
    "HT3": {"serum": (2.5, 0.5)},
    # the brush turned a quarter and laid across the palette
    "HT4": {"makeup_brush": (1.406, 0.474, Q)},
    # the watch moved well away from the box
    "HT5": {"watch": (2.2, 0.3)},
    # the hairbrush moved in to match the box's distance from the mirror's middle
    "HT6": {"hairbrush": (2.504, 0.376)},
    # the three skincare bottles huddled together
    "HT7": {"cleanser": (0.556, 1.25), "serum": (0.5, 1.1)},
    # the box beside the mirror's left end, the skincare moved out of its way
    "HT8": {"jewellery_box": (0.7, 1.3), "moisturiser": (0.15, 1.29), "cleanser": (0.35, 0.9),
            "serum": (0.6, 0.9)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"),
          ("mouse", "laptop"),
          ("makeup_brush", "palette")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _words(t):
    return re.findall(r"[a-z0-9']+", t.lower())


EARLIER = ("heldout5", "heldout6", "heldout7", "heldout8", "heldout9", "heldout10",
           "heldout11")


def _earlier_texts():
    """The fifth to eleventh held-out sets' instructions, when they are there."""
    texts = []
    for name in EARLIER:
        path = os.path.join(REQ, name, "requests.py")
        if not os.path.exists(path):
            print(f"(no {name}/requests.py beside the helpers: not compared)")
            continue
        mod = runner.load(os.path.dirname(path), f"{name}_requests_for_h12",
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
    prefix = {"dining": "HD", "study": "HS", "coffee": "HC", "dressing": "HT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    expected = {f"{p}{i}" for p in prefix.values() for i in range(1, 9)}
    if set(ids) != expected:
        problems.append(f"ids not HD1-HD8, HS1-HS8, HC1-HC8, HT1-HT8: "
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
MISSING = [("HD1", "dining_one", [n for n in _D1 if n != "glass_1"]),
           ("HD2", "dining_one", [n for n in _D1 if n != "spoon_1"]),
           ("HD3", "dining_one", [n for n in _D1 if n != "napkin_1"]),
           ("HD4", "dining_one", [n for n in _D1 if n != "knife_1"]),
           ("HD5", "dining_two", [n for n in _D2 if n != "glass_2"]),
           ("HD6", "dining_two", [n for n in _D2 if n != "glass_1"]),
           ("HD7", "dining_one", _D1),
           ("HD8", "dining_two", [n for n in _D2 if n != "fork_2"]),
           ("HS1", "study", [n for n in _ST if n != "monitor"]),
           ("HS3", "study", [n for n in _ST if n != "monitor"]),
           ("HS6", "study", [n for n in _ST if n != "mug"]),
           ("HS8", "study", ["lamp", "monitor", "laptop"]),
           ("HC1", "coffee", [n for n in _CO if n != "magazine_2"]),
           ("HC2", "coffee", ["candle_1", "candle_2", "tray"]),
           ("HC3", "coffee", [n for n in _CO if n != "remote_controller"]),
           ("HC4", "coffee", [n for n in _CO if n != "magazine_4"]),
           ("HC7", "coffee", [n for n in _CO if n != "vase"]),
           ("HT1", "dressing", [n for n in _DR if n != "watch"]),
           ("HT3", "dressing", ["serum", "hairbrush"]),
           ("HT6", "dressing", [n for n in _DR if n != "mirror"]),
           ("HT7", "dressing", [n for n in _DR if n != "cleanser"]),
           *((r[0], default_key(r[1], r[3]), []) for r in R)]


def main():
    print(f"shared helpers from {REQ}")
    return selftest(R, CHECKS, MET, S, feasible,
                    well_formed(), MISSING, TIES)


if __name__ == "__main__":
    sys.exit(main())
