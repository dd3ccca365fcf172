"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones recorded in ../family_defaults.py (copied from ``setitup arrange
--family F`` on the default request; dining's one-diner default from "Please
set the table for one." on the one-diner objects); this set's author did not
run setitup.  Also checks that the set is well formed: 8 requests per family,
object names from the defaults, every id in TIES / WARN_ABOUT / CHECKS / MET,
the warning words quoted verbatim (and in lower case, as the runner matches
them) from the instruction, and that no instruction repeats one of the
earlier held-out set's (../heldout4/requests.py, when it is there; the
other request sets are not opened).

Works both from benchmarks/requests/heldout5/ and from a copy elsewhere (it
then finds the shared helpers in /work/main/benchmarks/requests, or in the
folder named by $SETITUP_REQUESTS).

``S`` is the shared layout class (runner.py), as the runner gives it to the checks.
"""
import math
import os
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


_req = _load("heldout5_requests", "requests.py")
CHECKS = _load("heldout5_checks", "checks.py").CHECKS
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

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # the glass just beyond the knife's tip
    "ZD1": {"glass_1": (1.779, 0.80)},
    # napkin and fork out by 0.08, knife, spoon and glass out to the right
    "ZD2": {**_shift("dining_one", ["napkin_1", "fork_1"], dx=-0.08),
            "knife_1": (1.859, 0.452), "spoon_1": (2.039, 0.413),
            "glass_1": (2.25, 0.26)},
    # the spoon outside the napkin, on the left
    "ZD3": {"spoon_1": (0.98, 0.413)},
    # the napkin on the plate, the fork beside it on the table
    "ZD4": {"napkin_1": (1.476, 0.364), "fork_1": (1.2, 0.454)},
    # the second diner at the right end, cutlery laid along the table's length
    "ZD5": {"serving_plate_2": (2.7, 1.0), "napkin_2": (2.7, 0.67, Q),
            "fork_2": (2.7, 0.67, Q), "knife_2": (2.7, 1.33, Q),
            "spoon_2": (2.7, 1.47, Q), "glass_2": (2.4, 1.6)},
    # both settings 0.2 in towards the middle
    "ZD6": {**_shift("dining_two", _FIRST, dy=0.2),
            **_shift("dining_two", _SECOND, dy=-0.2)},
    "ZD7": {"glass_2": (0.85, 0.30)},
    # both settings slid into the right half
    "ZD8": {**_shift("dining_two", _FIRST, dx=0.45),
            **_shift("dining_two", _SECOND, dx=0.8)},
    "ZS1": {"mug": (1.2, 1.39)},
    # keyboard and mouse back, laptop back, lamp out of its way
    "ZS2": {"keyboard": (1.526, 0.47), "mouse": (2.43, 0.40),
            "laptop": (1.504, 1.0), "lamp": (2.45, 1.4)},
    # monitor forward, the lamp behind it against the back edge
    "ZS3": {"monitor": (1.498, 1.5), "lamp": (1.5, 1.85)},
    "ZS4": {"mouse": (1.6, 0.30), "keyboard": (0.77, 0.364)},
    # everything into the left two thirds
    "ZS5": {"monitor": (1.25, 1.771), "laptop": (1.3, 0.905),
            "keyboard": (1.25, 0.364), "mouse": (0.3, 0.30),
            "lamp": (1.94, 1.4), "mug": (0.3, 1.0)},
    "ZS6": {"mug": (2.43, 0.60)},
    "ZS7": {"mug": (2.55, 0.90)},
    "ZS8": {"laptop": (1.5, 0.35), "keyboard": (1.5, 0.95)},
    # two of the magazines to a second pile on the right
    "ZC1": {"magazine_3": (2.4, 1.5), "magazine_4": (2.4, 1.5)},
    # the vase out to the right, both candles together on its left
    "ZC2": {"vase": (2.2, 1.03), "candle_2": (1.46, 1.066)},
    # the tray a quarter turn, a little back; the vase back out of its way
    "ZC3": {"tray": (1.509, 0.46, Q), "vase": (1.529, 1.2)},
    "ZC4": {"candle_1": (0.2, 1.85), "candle_2": (2.8, 1.85)},
    # the remote to the tray's front middle, the keys to its back left
    "ZC5": {"remote_controller": (1.5, 0.13), "keys": (1.25, 0.45)},
    "ZC6": {"candle_1": (1.42, 0.74), "candle_2": (1.68, 0.74)},
    # vase and candles out of the middle
    "ZC7": {"vase": (2.5, 1.3), "candle_1": (0.2, 0.9), "candle_2": (2.5, 0.9)},
    "ZC8": {"keys": (2.7, 0.20)},
    "ZT1": {"cleanser": (0.3, 1.248), "serum": (0.5, 1.246),
            "moisturiser": (0.75, 1.292)},
    "ZT2": {"makeup_brush": (1.406, 0.20, Q)},
    "ZT3": {"jewellery_box": (2.3, 0.30)},
    "ZT4": {"lipstick": (1.406, 0.474)},
    "ZT5": {"perfume_small": (2.25, 1.311), "perfume_medium": (2.42, 1.29),
            "perfume_large": (2.65, 1.288)},
    # the two small ones in front, the large one behind them
    "ZT6": {"perfume_small": (2.26, 1.10), "perfume_medium": (2.41, 1.10),
            "perfume_large": (2.36, 1.35)},
    "ZT7": {"watch": (1.62, 0.20)},
    "ZT8": {"moisturiser": (0.95, 0.474)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("napkin", "serving_plate"),
          ("lipstick", "palette")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _earlier_texts():
    """The fourth held-out set's instructions (../heldout4), when it is there."""
    texts = set()
    for name in ("heldout4",):
        path = os.path.join(REQ, name, "requests.py")
        if not os.path.exists(path):
            continue
        mod = runner.load(os.path.dirname(path), f"{name}_requests_for_h5",
                          "requests.py")
        texts |= {" ".join(r[2].lower().split()) for r in mod.R}
    return texts


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if len(set(ids)) != len(ids):
        problems.append("duplicate ids")
    prefix = {"dining": "ZD", "study": "ZS", "coffee": "ZC", "dressing": "ZT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    expected = {f"{p}{i}" for p in prefix.values() for i in range(1, 9)}
    if set(ids) != expected:
        problems.append(f"ids not ZD1-ZD8, ZS1-ZS8, ZC1-ZC8, ZT1-ZT8: "
                        f"{sorted(set(ids) ^ expected)}")
    earlier = _earlier_texts()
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
        if " ".join(text.lower().split()) in earlier:
            problems.append(f"{rid}: repeats an earlier held-out instruction")
        tables = {"TIES": TIES, "WARN_ABOUT": WARN_ABOUT,
                  "CHECKS": CHECKS, "MET": MET}
        for table, d in tables.items():
            if rid not in d:
                problems.append(f"{rid}: missing from {table}")
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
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


def main():
    print(f"shared helpers from {REQ}")
    return selftest(R, CHECKS, MET, S, feasible,
                    well_formed(), [("ZS1", "study", ["keyboard", "laptop"]),
                     ("ZD7", "dining_one", ["serving_plate_1", "glass_1"]),
                     ("ZC1", "coffee", ["tray", "magazine_1", "magazine_2"]),
                     ("ZT6", "dressing", ["mirror", "perfume_small"])], TIES)


if __name__ == "__main__":
    sys.exit(main())
