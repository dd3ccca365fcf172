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
one of the earlier held-out sets' (../heldout5 to ../heldout12 requests.py,
when they are there; the other request sets are not opened), nor shares a
run of 6 or more words with one of them (stock phrases about the table's
edges, ends, sides and corners aside, ``STOCK``).

Works both from benchmarks/requests/heldout13/ and from a copy elsewhere (it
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


_req = _load("heldout13_requests", "requests.py")
CHECKS = _load("heldout13_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT = _req.R, _req.TIES, _req.WARN_ABOUT
FAMILIES, TIE_KINDS = _req.FAMILIES, _req.TIE_KINDS

PI = math.pi
Q = PI / 2  # a quarter turn


S = runner.Layout  # the layout class the runner gives the checks


# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import DEFAULTS, default_key, layout_problems, selftest  # noqa: E402


# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # the knife turned a quarter and laid across in front of the plate
    "HD1": {"knife_1": (1.476, 0.1, Q)},
    # spoon and glass stepped back: each some 0.12-0.21 further back than the one before
    "HD2": {"spoon_1": (1.939, 0.57), "glass_1": (2.1, 0.78)},
    # the glass brought in to the front edge, in front of the spoon
    "HD3": {"glass_1": (1.95, 0.1)},
    # the spoon moved out a phone's length from the knife, the glass beyond it
    "HD4": {"spoon_1": (2.2, 0.413), "glass_1": (2.45, 0.26)},
    # his plate brought forward a little, his glass straight in front of it by his edge
    "HD5": {"serving_plate_2": (1.468, 1.55), "glass_2": (1.468, 1.86)},
    # my glass moved out to the right, well clear of my plate
    "HD6": {"glass_1": (2.45, 0.25)},
    # both glasses brought in off the flaps, each behind its diner's knife
    "HD7": {"glass_1": (1.9, 0.75), "glass_2": (1.1, 1.25)},
    # her glass brought forward in front of her knife, within the host's reach
    "HD8": {"glass_2": (1.0, 1.2)},
    # the lamp at 45 degrees to the right, beside the mug
    "HS1": {"lamp": (2.45, 0.95)},
    # the mug brought in to the mouse's distance from the seat
    "HS2": {"mug": (2.2, 0.72)},
    # the mug moved down to the front right, away from the lamp
    "HS3": {"mug": (2.8, 0.2)},
    # the monitor brought forward to the laptop's back edge, the lamp out to the right
    "HS4": {"monitor": (1.498, 1.42), "lamp": (2.45, 1.45)},
    # the laptop slid right under the monitor's right half
    "HS5": {"laptop": (1.873, 0.905)},
    # the mug at the front right, the seat-to-mug line passing in front of the keyboard
    "HS6": {"mug": (2.75, 0.15)},
    # the lamp just behind the keyboard's right end
    "HS7": {"lamp": (2.16, 0.72)},
    # the keyboard slid left, the mouse just right of the middle
    "HS8": {"keyboard": (1.0, 0.364), "mouse": (1.9, 0.3)},
    # the keys in the tray's back left corner
    "HC1": {"keys": (1.169, 0.539)},
    # one magazine under the vase at the back right, three left in the pile
    "HC2": {"magazine_4": (2.4, 1.5), "vase": (2.4, 1.5)},
    # the candle-vase-candle line on a 40-degree slant
    "HC3": {"candle_1": (1.2, 0.75), "candle_2": (1.85, 1.3)},
    # the vase in the front left corner
    "HC4": {"vase": (0.3, 0.3)},
    # the candles a runner's length apart, the vase in the middle
    "HC5": {"candle_1": (0.98, 1.0), "candle_2": (2.07, 1.0)},
    # the vase moved 0.43 left onto the stain, the left candle moved to the vase's old spot
    "HC6": {"vase": (1.1, 1.03), "candle_1": (1.5, 1.05)},
    # the magazines in an L: three along the back edge from the corner, one down the left end
    "HC7": {"magazine_1": (0.28, 1.62), "magazine_2": (0.83, 1.62),
            "magazine_3": (1.38, 1.62), "magazine_4": (0.28, 0.875)},
    # the remote off the tray, halfway between the seat and the right end's middle
    "HC8": {"remote_controller": (2.25, 0.5)},
    # the watch moved into the mirror's span: four things each side
    "HT1": {"watch": (1.0, 0.229)},
    # the mirror brought forward and the perfumes hidden behind it
    "HT2": {"mirror": (1.464, 1.08), "perfume_small": (1.2, 1.36),
            "perfume_medium": (1.45, 1.36), "perfume_large": (1.75, 1.36)},
    # the six bottles along the back, biggest at the left
    "HT3": {"moisturiser": (0.2, 1.3), "perfume_large": (0.45, 1.3),
            "perfume_medium": (0.66, 1.3), "cleanser": (0.85, 1.3),
            "perfume_small": (2.06, 1.3), "serum": (2.22, 1.3)},
    # the mirror centred on the right half, the perfumes moved to its left
    "HT4": {"mirror": (2.25, 1.33), "perfume_small": (1.16, 1.3),
            "perfume_medium": (1.36, 1.3), "perfume_large": (1.6, 1.3)},
    # box, palette and hairbrush over the three drawers, lipstick and brush moved right
    "HT5": {"jewellery_box": (0.45, 0.315), "palette": (1.5, 0.474),
            "lipstick": (1.76, 0.402), "makeup_brush": (1.85, 0.409),
            "hairbrush": (2.5, 0.376)},
    # the box moved in from the corner
    "HT6": {"jewellery_box": (0.7, 0.65)},
    # the moisturiser right behind the watch
    "HT7": {"moisturiser": (0.825, 0.46)},
    # the watch on the table's centre
    "HT8": {"watch": (1.5, 0.75)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"),
          ("vase", "magazine")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _words(t):
    return re.findall(r"[a-z0-9']+", t.lower())


EARLIER = ("heldout5", "heldout6", "heldout7", "heldout8", "heldout9", "heldout10",
           "heldout11", "heldout12")


def _earlier_texts():
    """The fifth to twelfth held-out sets' instructions, when they are there."""
    texts = []
    for name in EARLIER:
        path = os.path.join(REQ, name, "requests.py")
        if not os.path.exists(path):
            print(f"(no {name}/requests.py beside the helpers: not compared)")
            continue
        mod = runner.load(os.path.dirname(path), f"{name}_requests_for_h13",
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
MISSING = [("HD1", "dining_one", [n for n in _D1 if n != "knife_1"]),
           ("HD2", "dining_one", [n for n in _D1 if n != "spoon_1"]),
           ("HD3", "dining_one", [n for n in _D1 if n != "glass_1"]),
           ("HD4", "dining_one", [n for n in _D1 if n != "serving_plate_1"]),
           ("HD5", "dining_two", [n for n in _D2 if n != "glass_2"]),
           ("HD6", "dining_one", _D1),
           ("HD7", "dining_two", [n for n in _D2 if n != "napkin_2"]),
           ("HD8", "dining_two", [n for n in _D2 if n != "serving_plate_2"]),
           ("HS1", "study", [n for n in _ST if n != "lamp"]),
           ("HS2", "study", [n for n in _ST if n != "mug"]),
           ("HS4", "study", [n for n in _ST if n != "monitor"]),
           ("HS6", "study", [n for n in _ST if n != "mug"]),
           ("HS7", "study", [n for n in _ST if n != "keyboard"]),
           ("HC1", "coffee", [n for n in _CO if n != "keys"]),
           ("HC2", "coffee", [n for n in _CO if n != "magazine_3"]),
           ("HC3", "coffee", [n for n in _CO if n != "candle_2"]),
           ("HC7", "coffee", [n for n in _CO if n != "magazine_1"]),
           ("HC8", "coffee", [n for n in _CO if n != "tray"]),
           ("HT1", "dressing", [n for n in _DR if n != "watch"]),
           ("HT3", "dressing", [n for n in _DR if n != "serum"]),
           ("HT5", "dressing", [n for n in _DR if n != "hairbrush"]),
           ("HT6", "dressing", ["watch", "mirror"]),
           *((r[0], default_key(r[1], r[3]), []) for r in R)]


def main():
    print(f"shared helpers from {REQ}")
    return selftest(R, CHECKS, MET, S, feasible,
                    well_formed(), MISSING, TIES)


if __name__ == "__main__":
    sys.exit(main())
