"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones recorded in ../family_defaults.py (copied from ``setitup arrange
--family F`` on the default request; dining's one-diner default from "Please
set the table for one." on the one-diner objects); this set's author did not
run setitup.  Also checks that the set is well formed: 8 requests per family,
ids FD1-FD8, FS1-FS8, FC1-FC8, FT1-FT8, each family's default objects
exactly, every id in TIES / WARN_ABOUT / CHECKS / MET, the tie kinds from
TIE_KINDS, the warning words quoted verbatim (and in lower case, as the
runner matches them) from the instruction, and that no instruction repeats
one of the earlier held-out sets' (../heldout5 to ../heldout9 requests.py,
when they are there; the other request sets are not opened), nor shares a
run of 6 or more words with one of them (stock phrases about the table's
edges, ends, sides and corners aside, ``STOCK``).

Works both from benchmarks/requests/heldout10/ and from a copy elsewhere (it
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


_req = _load("heldout10_requests", "requests.py")
CHECKS = _load("heldout10_checks", "checks.py").CHECKS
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
MET = {
    # the glass moved out so a bottle fits between it and the spoon
    "FD1": {"glass_1": (2.39, 0.26)},
    # the spoon laid aside on the far side of the table
    "FD2": {"spoon_1": (1.5, 1.6)},
    # the napkin just beyond the plate's far rim, the fork left where it is
    "FD3": {"napkin_1": (1.476, 0.80)},
    # knife, fork and spoon (and the napkin under the fork) slid down so their
    # far ends meet the plate's far rim
    "FD4": {"napkin_1": (1.144, 0.33), "fork_1": (1.134, 0.324),
            "knife_1": (1.779, 0.324), "spoon_1": (1.939, 0.344)},
    # the guest's fork put aside at the left end
    "FD5": {"fork_2": (0.4, 1.0)},
    # the guest's fork, knife and spoon side by side on her plate
    "FD6": {"fork_2": (1.368, 1.681), "knife_2": (1.468, 1.681),
            "spoon_2": (1.568, 1.681)},
    # the guest's plate brought into the middle of the table
    "FD7": {"serving_plate_2": (1.5, 1.0)},
    # both spoons together at the right end
    "FD8": {"spoon_1": (2.5, 0.5), "spoon_2": (2.62, 0.5)},
    # the mug in the front right corner
    "FS1": {"mug": (2.875, 0.125)},
    # the lamp just right of the laptop, level with it
    "FS2": {"lamp": (2.12, 0.9)},
    # keyboard and mouse slid right, out of the front left patch
    "FS3": {"keyboard": (1.72, 0.364), "mouse": (2.62, 0.302)},
    # the laptop turned a quarter, standing clear at the left
    "FS4": {"laptop": (0.4, 1.0, Q)},
    # the keyboard pulled to the front edge
    "FS5": {"keyboard": (1.526, 0.2)},
    # the laptop moved off the centre, to the left
    "FS6": {"laptop": (0.88, 0.905)},
    # the laptop slid right until its right side meets the keyboard's right end
    "FS7": {"laptop": (1.766, 0.905)},
    # the monitor-laptop-keyboard column moved a foot to the left
    "FS8": _shift("study", ("monitor", "laptop", "keyboard"), dx=-0.65),
    # the left candle moved well away from the magazines
    "FC1": {"candle_1": (1.75, 1.55)},
    # the keys just in front of the magazine pile
    "FC2": {"keys": (0.65, 1.03)},
    # the remote tucked behind the vase
    "FC3": {"remote_controller": (1.529, 1.32)},
    # on the tray, the remote at the front with the keys behind it
    "FC4": {"keys": (1.5, 0.45), "remote_controller": (1.5, 0.2)},
    # everything on the left half
    "FC5": {"tray": (0.5, 0.32), "keys": (0.35, 0.25), "remote_controller": (0.65, 0.3),
            "vase": (1.25, 1.5), "candle_1": (1.25, 0.9), "candle_2": (1.25, 0.35)},
    # the magazine pile moved along the back to behind the vase
    "FC6": {m: (1.529, 1.58) for m in _MAGS},
    # keys and remote on the tray's right half
    "FC7": {"keys": (1.65, 0.2), "remote_controller": (1.86, 0.3)},
    # the vase moved back, well clear of the tray
    "FC8": {"vase": (1.529, 1.62)},
    # the hairbrush halfway back along the right edge
    "FT1": {"hairbrush": (2.9, 0.75)},
    # the medium perfume at the left end, in front of the cleanser
    "FT2": {"perfume_medium": (0.55, 0.8)},
    # the lipstick on the jewellery box
    "FT3": {"lipstick": (0.424, 0.315)},
    # the watch at the middle of the front edge
    "FT4": {"watch": (1.5, 0.1)},
    # the jewellery box turned a quarter in the front left corner
    "FT5": {"jewellery_box": (0.3, 0.3, Q)},
    # the serum just in front of the cleanser
    "FT6": {"serum": (0.627, 1.05)},
    # the palette right up against the mirror's front
    "FT7": {"palette": (1.464, 1.07)},
    # the watch just behind the jewellery box
    "FT8": {"watch": (0.424, 0.6)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("fork", "knife"), ("fork", "spoon"), ("knife", "spoon"),
          ("fork", "serving_plate"), ("knife", "serving_plate"),
          ("spoon", "serving_plate"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"),
          ("lipstick", "jewellery_box")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _words(t):
    return re.findall(r"[a-z0-9']+", t.lower())


EARLIER = ("heldout5", "heldout6", "heldout7", "heldout8", "heldout9")


def _earlier_texts():
    """The fifth to ninth held-out sets' instructions, when they are there."""
    texts = []
    for name in EARLIER:
        path = os.path.join(REQ, name, "requests.py")
        if not os.path.exists(path):
            print(f"(no {name}/requests.py beside the helpers: not compared)")
            continue
        mod = runner.load(os.path.dirname(path), f"{name}_requests_for_h10",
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
    prefix = {"dining": "FD", "study": "FS", "coffee": "FC", "dressing": "FT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    expected = {f"{p}{i}" for p in prefix.values() for i in range(1, 9)}
    if set(ids) != expected:
        problems.append(f"ids not FD1-FD8, FS1-FS8, FC1-FC8, FT1-FT8: "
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
MISSING = [("FD1", "dining_one", [n for n in _D1 if n != "glass_1"]),
           ("FD3", "dining_one", [n for n in _D1 if n != "fork_1"]),
           ("FD4", "dining_one", [n for n in _D1 if n != "spoon_1"]),
           ("FD5", "dining_one", _D1),
           ("FD6", "dining_two", [n for n in _D2 if n != "knife_2"]),
           ("FD7", "dining_one", _D1),
           ("FD8", "dining_two", [n for n in _D2 if n != "spoon_2"]),
           ("FS3", "study", [n for n in _ST if n != "mug"]),
           ("FS6", "study", ["monitor", "keyboard"]),
           ("FS8", "study", [n for n in _ST if n != "laptop"]),
           ("FC1", "coffee", ["candle_1", "candle_2", "magazine_1"]),
           ("FC5", "coffee", [n for n in _CO if n != "vase"]),
           ("FC6", "coffee", ["vase", "magazine_1", "magazine_2", "magazine_3"]),
           ("FC8", "coffee", ["tray", "keys", "remote_controller"]),
           ("FT2", "dressing", ["mirror", "perfume_small", "perfume_medium"]),
           ("FT5", "dressing", ["mirror", "watch"]),
           *((r[0], default_key(r[1], r[3]), []) for r in R)]


def main():
    print(f"shared helpers from {REQ}")
    return selftest(R, CHECKS, MET, S, feasible,
                    well_formed(), MISSING, TIES)


if __name__ == "__main__":
    sys.exit(main())
