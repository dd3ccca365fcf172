"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones the earlier held-out set recorded (../heldout/selftest.py, copied from
``setitup arrange --family F`` on the default request; dining's one-diner
default from "Please set the table for one." on the one-diner objects); this
set's author did not run setitup.  Also checks that the set is well formed:
8 requests per family, object names from the defaults, every id in TIES /
WARN_ABOUT / CHECKS / MET, and the warning words quoted verbatim (and in
lower case, as the runner matches them) from the instruction.

``S`` is the shared layout class (../runner.py), as the runner gives it to the checks.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("heldout2_requests", "requests.py")
CHECKS = _load("heldout2_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT = _req.R, _req.TIES, _req.WARN_ABOUT
FAMILIES, TIE_KINDS = _req.FAMILIES, _req.TIE_KINDS

PI = math.pi


S = runner.Layout  # the layout class the runner gives the checks


# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import (  # noqa: E402
    DEFAULTS, default_key, layout_problems, selftest)

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
_BACK_DINER = {  # diner 2's default setting (the far side, mirrored)
    "serving_plate": (1.468, 1.681), "napkin": (1.783, 1.673, 0.0),
    "fork": (1.795, 1.675, 0.0), "knife": (1.168, 1.642, 0.0),
    "spoon": (1.011, 1.683, 0.0), "glass": (0.811, 1.768)}
MET = {
    "GD1": {"spoon_1": (1.476, 0.64, PI / 2)},
    # diner 1 slid left, diner 2 laid as a front diner to the right
    "GD2": {"serving_plate_1": (0.90, 0.364), "napkin_1": (0.566, 0.438),
            "fork_1": (0.560, 0.446), "knife_1": (1.197, 0.428),
            "spoon_1": (1.361, 0.393), "glass_1": (1.568, 0.25),
            "serving_plate_2": (2.15, 0.364), "napkin_2": (1.818, 0.438, -PI),
            "fork_2": (1.812, 0.446, -PI), "knife_2": (2.447, 0.428, PI),
            "spoon_2": (2.611, 0.393), "glass_2": (2.818, 0.25)},
    "GD3": {"napkin_2": (1.468, 1.681)},
    "GD4": {f"{k}_1": v for k, v in _BACK_DINER.items()},
    "GD5": {"glass_1": (1.38, 1.00), "glass_2": (1.62, 1.00)},
    "GD6": {"fork_1": (2.33, 0.45)},
    # the friend sits at the left short end facing +x: her left is +y
    "GD7": {"serving_plate_2": (0.30, 1.00), "napkin_2": (0.38, 1.33, PI / 2),
            "fork_2": (0.38, 1.33, PI / 2), "knife_2": (0.38, 0.67, PI / 2),
            "spoon_2": (0.36, 0.51, PI / 2), "glass_2": (0.55, 0.30)},
    "GD8": {"glass_1": (1.144, 0.80)},
    "GS1": {"keyboard": (1.00, 0.30), "laptop": (2.45, 0.35),
            "mouse": (1.85, 0.30), "mug": (2.728, 0.90)},
    "GS2": {"lamp": (2.55, 1.75)},
    "GS3": {"monitor": (0.76, 1.77)},
    "GS4": {"mouse": (2.15, 0.90)},
    "GS5": {"laptop": (1.50, 0.33), "keyboard": (1.50, 0.95)},
    "GS6": {"mug": (2.43, 0.60)},
    "GS7": {"lamp": (2.75, 0.30)},
    "GS8": {"monitor": (1.50, 0.85), "laptop": (1.00, 1.60)},
    "GC1": {"keys": (0.65, 1.50)},
    "GC2": {"candle_1": (1.83, 0.35)},
    "GC3": {"tray": (1.509, 0.48), "keys": (1.416, 0.393),
            "remote_controller": (1.626, 0.462)},
    "GC4": {"remote_controller": (0.50, 0.30)},
    "GC5": {"vase": (0.65, 0.85)},
    "GC6": {"candle_1": (0.85, 0.35), "candle_2": (2.17, 0.35)},
    "GC7": {"remote_controller": (1.50, 0.14), "keys": (1.20, 0.35)},
    "GC8": {m: (0.65, 0.45) for m in
            ("magazine_1", "magazine_2", "magazine_3", "magazine_4")},
    "GT1": {"perfume_small": (0.30, 1.30), "perfume_medium": (0.50, 1.30),
            "perfume_large": (0.75, 1.30), "moisturiser": (2.20, 1.30),
            "cleanser": (2.45, 1.30), "serum": (2.65, 1.30)},
    "GT2": {"hairbrush": (0.11, 1.14)},
    "GT3": {"jewellery_box": (0.45, 0.80)},
    "GT4": {"cleanser": (0.75, 1.25), "serum": (0.58, 1.25)},
    "GT5": {"watch": (2.30, 0.25)},
    "GT6": {"makeup_brush": (1.15, 0.45)},
    "GT7": {"mirror": (1.50, 0.20), "makeup_brush": (1.75, 0.80)},
    "GT8": {"cleanser": (2.30, 0.30)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("keys", "tray"),
          ("remote_controller", "tray"), ("watch", "jewellery_box"),
          ("magazine", "magazine"), ("napkin", "serving_plate"),
          ("keys", "magazine"), ("candle", "tray")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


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
    for rid, fam, text, objects in R:
        if not rid.startswith(prefix[fam]):
            problems.append(f"{rid}: id prefix does not match {fam}")
        known = DEFAULTS[default_key(fam, objects)][1]
        bad = [o for o in objects if o not in known]
        if bad:
            problems.append(f"{rid}: objects not in the default {bad}")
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
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


def main():
    return selftest(R, CHECKS, MET, S, feasible, well_formed(), [("GS4", "study", ["keyboard", "laptop"])], TIES)

if __name__ == "__main__":
    sys.exit(main())
