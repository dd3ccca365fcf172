"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones recorded in ../family_defaults.py (copied from ``setitup arrange
--family F`` on the default request; dining's one-diner default from "Please
set the table for one." on the one-diner objects); this set's author did not
run setitup.  Also checks that the set is well formed: 8 requests per family,
ids BD1-BD8, BS1-BS8, BC1-BC8, BT1-BT8, each family's default objects
exactly, every id in TIES / WARN_ABOUT / CHECKS / MET, the tie kinds from
TIE_KINDS, the warning words quoted verbatim (and in lower case, as the
runner matches them) from the instruction, and that no instruction repeats
one of the earlier held-out sets' (../heldout5/requests.py and
../heldout6/requests.py, when they are there; the other request sets are not
opened), nor shares a run of 8 or more words with one of them.

Works both from benchmarks/requests/heldout7/ and from a copy elsewhere (it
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


_req = _load("heldout7_requests", "requests.py")
CHECKS = _load("heldout7_checks", "checks.py").CHECKS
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


_ONE = list(DEFAULTS["dining_one"][1])
_TWO = DEFAULTS["dining_two"][1]
_FIRST = [n for n in _TWO if n.endswith("_1")]
_SECOND = [n for n in _TWO if n.endswith("_2")]

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
_ONE_AS_FAR = {n.replace("_2", "_1"): tuple(_TWO[n][0]) for n in _SECOND}

MET = {
    # spoon and knife swap places in the row right of the plate
    "BD1": {"spoon_1": (1.779, 0.413), "knife_1": (1.939, 0.452)},
    # the glass well back from the speaker's edge
    "BD2": {"glass_1": (1.9, 1.2)},
    # the napkin laid out as a coaster right of the spoon, the glass on it; the fork stays
    "BD3": {"napkin_1": (2.15, 0.45, 0.0), "glass_1": (2.15, 0.45)},
    # the one setting laid where the second diner's goes: at the back, mirrored
    "BD4": _ONE_AS_FAR,
    # both settings side by side along the front, each as the first diner's
    "BD5": {**_shift("dining_two", _FIRST, dx=-0.65),
            **{n.replace("_1", "_2"): (_TWO[n][0][0] + 0.65, _TWO[n][0][1], _TWO[n][0][2])
               for n in _FIRST}},
    # the guest's fork (with its napkin) and knife swapped round
    "BD6": {"knife_2": (1.795, 1.675), "fork_2": (1.168, 1.642),
            "napkin_2": (1.168, 1.642)},
    # the guest's glass straight across from the speaker's
    "BD7": {"glass_2": (2.149, 1.768)},
    # the guest's plate stacked on the speaker's
    "BD8": {"serving_plate_2": (1.481, 0.364)},
    # monitor forward and to the right, laptop out to the left, lamp behind the monitor
    "BS1": {"monitor": (1.9, 1.1), "laptop": (0.55, 1.0), "lamp": (1.9, 1.6)},
    # the lamp centred behind the laptop
    "BS2": {"lamp": (1.504, 1.4)},
    # laptop pushed back against the monitor, lamp out to the right
    "BS3": {"laptop": (1.504, 1.25), "lamp": (2.5, 1.3)},
    # the keyboard shifted left of the monitor's centre, the mouse left where it was
    "BS4": {"keyboard": (1.25, 0.364)},
    # keyboard and mouse to the right, laptop at the front on the keyboard's left
    "BS5": {"keyboard": (1.95, 0.364), "mouse": (2.83, 0.302), "laptop": (0.6, 0.40)},
    # the mug just right of the lamp
    "BS6": {"mug": (2.3, 1.4)},
    # mouse, mug, lamp one behind the other at the right end
    "BS7": {"mouse": (2.75, 0.3), "mug": (2.75, 0.75), "lamp": (2.75, 1.25)},
    # the mug further back along the right edge
    "BS8": {"mug": (2.728, 1.2)},
    # the magazines fanned out along x, each 0.12 on from the one before
    "BC1": {f"magazine_{i}": (0.4 + 0.12 * (i - 1), 1.503) for i in range(1, 5)},
    # one candle either side of the tray, the vase left in the centre
    "BC2": {"candle_1": (0.9, 0.3), "candle_2": (2.1, 0.3)},
    # the vase on the tray's left, keys and remote budged to its right
    "BC3": {"vase": (1.25, 0.35), "keys": (1.6, 0.12), "remote_controller": (1.8, 0.35)},
    # the magazine pile brought down to the front left
    "BC4": {f"magazine_{i}": (0.6, 0.45) for i in range(1, 5)},
    # the remote on top of the magazine pile
    "BC5": {"remote_controller": (0.65, 1.5)},
    # the tray (with keys and remote) further in, vase and candles a little back
    "BC6": {**_shift("coffee", ["tray", "keys", "remote_controller"], dy=0.3),
            **_shift("coffee", ["vase", "candle_1", "candle_2"], dy=0.1)},
    # remote and keys swapped round on the tray
    "BC7": {"remote_controller": (1.35, 0.3), "keys": (1.6, 0.25)},
    # the vase just in front of the magazine pile
    "BC8": {"vase": (0.65, 0.95)},
    # the perfumes reversed: large by the mirror, small furthest out
    "BT1": {"perfume_large": (2.1, 1.288), "perfume_medium": (2.32, 1.29),
            "perfume_small": (2.5, 1.311)},
    # the palette in front of the skincare at the back left
    "BT2": {"palette": (0.6, 0.95)},
    # the watch just left of the hairbrush
    "BT3": {"watch": (2.5, 0.3)},
    # the jewellery box right of the palette, lipstick to its left, brush further right
    "BT4": {"jewellery_box": (1.9, 0.474), "lipstick": (1.1, 0.45),
            "makeup_brush": (2.3, 0.409)},
    # the cleanser just behind the jewellery box
    "BT5": {"cleanser": (0.424, 0.6)},
    # the perfumes (still sorted) down at the right end
    "BT6": {"perfume_small": (2.35, 1.311), "perfume_medium": (2.55, 1.29),
            "perfume_large": (2.8, 1.288)},
    # the skincare at the front right, between the brush and the hairbrush
    "BT7": {"moisturiser": (2.1, 0.3), "cleanser": (2.35, 0.3), "serum": (2.52, 0.3)},
    # the hairbrush a quarter turn, lying along the front edge
    "BT8": {"hairbrush": (2.6, 0.15, Q)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("glass", "napkin"), ("serving_plate", "serving_plate"),
          ("keys", "tray"), ("remote_controller", "tray"), ("vase", "tray"),
          ("magazine", "magazine"), ("remote_controller", "magazine")}

def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _words(t):
    return re.findall(r"[a-z0-9']+", t.lower())


def _earlier_texts():
    """The fifth and sixth held-out sets' instructions (../heldout5, ../heldout6),
    when they are there."""
    texts = []
    for name in ("heldout5", "heldout6"):
        path = os.path.join(REQ, name, "requests.py")
        if not os.path.exists(path):
            print(f"(no {name}/requests.py beside the helpers: not compared)")
            continue
        mod = runner.load(os.path.dirname(path), f"{name}_requests_for_h7",
                          "requests.py")
        texts += [(name, r[0], r[2]) for r in mod.R]
    return texts


RUN = 8  # a shared run of this many words counts as a repeated phrasing


def _runs(t, n=RUN):
    w = _words(t)
    return {tuple(w[i:i + n]) for i in range(len(w) - n + 1)}


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if len(set(ids)) != len(ids):
        problems.append("duplicate ids")
    prefix = {"dining": "BD", "study": "BS", "coffee": "BC", "dressing": "BT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    expected = {f"{p}{i}" for p in prefix.values() for i in range(1, 9)}
    if set(ids) != expected:
        problems.append(f"ids not BD1-BD8, BS1-BS8, BC1-BC8, BT1-BT8: "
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
            shared = mine & _runs(t)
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
MISSING = [("BS2", "study", ["keyboard", "laptop"]),
           ("BD6", "dining_one", list(DEFAULTS["dining_one"][1])),
           ("BD5", "dining_one", ["serving_plate_1", "glass_1"]),
           ("BC1", "coffee", ["tray", "magazine_1", "magazine_2", "magazine_3"]),
           ("BC8", "coffee", ["vase", "magazine_1"]),
           ("BT1", "dressing", ["mirror", "perfume_small", "perfume_medium"]),
           ("BT2", "dressing", ["palette", "serum"]),
           ("BD4", "dining_one", ["serving_plate_1", "fork_1", "knife_1"]),
           ("BS7", "study", ["mouse", "mug"]),
           *((r[0], default_key(r[1], r[3]), []) for r in R)]


def main():
    print(f"shared helpers from {REQ}")
    return selftest(R, CHECKS, MET, S, feasible,
                    well_formed(), MISSING, TIES)


if __name__ == "__main__":
    sys.exit(main())
