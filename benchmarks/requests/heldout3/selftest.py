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
earlier held-out set's (../heldout/requests.py, when it is there).

Works both from benchmarks/requests/heldout3/ and from a copy elsewhere (it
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


_req = _load("heldout3_requests", "requests.py")
CHECKS = _load("heldout3_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT = _req.R, _req.TIES, _req.WARN_ABOUT
FAMILIES, TIE_KINDS = _req.FAMILIES, _req.TIE_KINDS

PI = math.pi


S = runner.Layout  # the layout class the runner gives the checks


# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import (  # noqa: E402
    DEFAULTS, default_key, layout_problems, selftest)


def _shift(key, names, dx=0.0, dy=0.0):
    """Default poses of ``names`` in ``key``, moved by (dx, dy)."""
    objs = DEFAULTS[key][1]
    return {n: (objs[n][0][0] + dx, objs[n][0][1] + dy) for n in names}


_TWO = DEFAULTS["dining_two"][1]

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # glass and spoon change places: knife, glass, spoon
    "XD1": {"glass_1": (1.96, 0.26), "spoon_1": (2.20, 0.413)},
    # knife, spoon and glass carried over to the left of the fork
    "XD2": {"knife_1": (0.98, 0.45), "spoon_1": (0.86, 0.41),
            "glass_1": (0.65, 0.30)},
    # both settings slid 0.6 to the left, still facing each other
    "XD3": _shift("dining_two", list(_TWO), dx=-0.6),
    # plates pushed to 0.18 apart, each setting centred on its plate's depth
    "XD4": {"serving_plate_1": (1.481, 0.70), "napkin_1": (1.147, 0.70),
            "fork_1": (1.141, 0.70), "knife_1": (1.778, 0.70),
            "spoon_1": (1.942, 0.70), "glass_1": (2.149, 0.60),
            "serving_plate_2": (1.468, 1.24), "napkin_2": (1.783, 1.24),
            "fork_2": (1.795, 1.24), "knife_2": (1.168, 1.24),
            "spoon_2": (1.011, 1.24), "glass_2": (0.811, 1.30)},
    "XD5": {"glass_1": (1.78, 0.30), "knife_1": (1.95, 0.45),
            "spoon_1": (2.10, 0.41)},
    "XD6": {"glass_2": (2.149, 1.768)},
    "XD7": {"glass_1": (1.48, 0.10), "serving_plate_1": (1.476, 0.40)},
    "XD8": {"napkin_1": (2.35, 0.40)},
    "XS1": {"mug": (0.40, 0.30)},
    "XS2": {"laptop": (1.504, 1.20), "lamp": (2.40, 1.40)},
    "XS3": {"lamp": (0.60, 0.40)},
    # everything within the left two thirds; the mug by the lamp
    "XS4": {"monitor": (1.25, 1.771), "laptop": (1.0, 0.905),
            "keyboard": (1.0, 0.364), "mouse": (1.90, 0.30),
            "lamp": (1.85, 1.40), "mug": (1.85, 0.85)},
    # monitor brought forward, the lamp behind it at the back edge
    "XS5": {"monitor": (1.498, 1.40), "laptop": (1.504, 0.88),
            "lamp": (1.961, 1.80)},
    "XS6": {"mug": (2.40, 1.77)},
    "XS7": {"laptop": (0.52, 1.68), "monitor": (2.20, 1.771)},
    "XS8": {"lamp": (2.31, 0.80)},
    "XC1": {"vase": (1.529, 1.35), "candle_1": (1.40, 1.00),
            "candle_2": (1.66, 1.00)},
    "XC2": {"candle_1": (1.25, 1.75), "candle_2": (1.85, 1.75)},
    # tray (with keys and remote on it) in the middle, vase and candles behind
    "XC3": {"tray": (1.50, 1.00), "keys": (1.41, 0.91),
            "remote_controller": (1.62, 0.98), "vase": (1.50, 1.65),
            "candle_1": (1.10, 1.65), "candle_2": (1.90, 1.65)},
    "XC4": {m: (1.53, 1.60) for m in
            ("magazine_1", "magazine_2", "magazine_3", "magazine_4")},
    "XC5": {"keys": (2.60, 0.20)},
    "XC6": {m: (0.75, 0.40) for m in
            ("magazine_1", "magazine_2", "magazine_3", "magazine_4")},
    "XC7": {"keys": (1.51, 0.11), "remote_controller": (1.51, 0.40)},
    "XC8": {"magazine_3": (1.25, 1.60), "magazine_4": (1.25, 1.60)},
    "XT1": {"cleanser": (0.30, 1.25), "serum": (0.50, 1.25),
            "moisturiser": (0.75, 1.29)},
    "XT2": {"jewellery_box": (1.464, 0.95)},
    "XT3": {"jewellery_box": (2.70, 0.30), "hairbrush": (0.30, 0.40)},
    "XT4": {"watch": (1.50, 0.12)},
    "XT5": {"perfume_small": (2.25, 0.60), "perfume_medium": (2.25, 0.85),
            "perfume_large": (2.25, 1.20)},
    "XT6": {"makeup_brush": (2.55, 0.40)},
    "XT7": {"palette": (0.60, 0.80)},
    "XT8": {"moisturiser": (2.12, 1.29), "perfume_small": (2.35, 1.311),
            "perfume_medium": (2.52, 1.29), "perfume_large": (2.75, 1.288)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _earlier_texts():
    """The earlier held-out set's instructions, when ../heldout/requests.py is there."""
    path = os.path.join(REQ, "heldout", "requests.py")
    if not os.path.exists(path):
        return set()
    mod = runner.load(os.path.dirname(path), "heldout_requests_for_h3",
                      "requests.py")
    return {" ".join(r[2].lower().split()) for r in mod.R}


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if len(set(ids)) != len(ids):
        problems.append("duplicate ids")
    prefix = {"dining": "XD", "study": "XS", "coffee": "XC", "dressing": "XT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    earlier = _earlier_texts()
    for rid, fam, text, objects in R:
        if not rid.startswith(prefix[fam]):
            problems.append(f"{rid}: id prefix does not match {fam}")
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
    return selftest(R, CHECKS, MET, S, feasible, well_formed(), [("XS6", "study", ["keyboard", "laptop"]),
                     ("XD6", "dining_one", ["serving_plate_1", "glass_1"])], TIES)

if __name__ == "__main__":
    sys.exit(main())
