"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (poses copied from
``setitup arrange --family F`` on the default request; dining's one-diner
default from "Please set the table for one." on the one-diner objects) must
FAIL the check, and the same layout with the wished-for object(s) moved by
hand must PASS it.  Also checks that the set is well formed: 8 requests per
family, object names from the defaults, every id in TIES / WARN_ABOUT /
CHECKS, and the warning words quoted verbatim from the instruction.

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


_req = _load("heldout_requests", "requests.py")
CHECKS = _load("heldout_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT = _req.R, _req.TIES, _req.WARN_ABOUT
FAMILIES, TIE_KINDS = _req.FAMILIES, _req.TIE_KINDS

PI = math.pi


S = runner.Layout  # the layout class the runner gives the checks


# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import (  # noqa: E402
    DEFAULTS, default_key, layout_problems, selftest)

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    "HD1": {"fork_1": (0.98, 0.45)},
    "HD2": {"napkin_1": (1.78, 0.43), "fork_1": (1.14, 0.45)},
    "HD3": {"glass_1": (0.85, 0.40)},
    "HD4": {"knife_1": (1.94, 0.43), "spoon_1": (1.78, 0.41)},
    "HD5": {n: (x - 1.0, y) for n, x, y in [
        ("serving_plate_1", 1.476, 0.364), ("napkin_1", 1.144, 0.45),
        ("fork_1", 1.134, 0.454), ("knife_1", 1.779, 0.452),
        ("spoon_1", 1.939, 0.413), ("glass_1", 2.15, 0.26)]},
    "HD6": {n: (x + 1.0, y) for n, x, y in [
        ("serving_plate_2", 1.468, 1.681), ("napkin_2", 1.783, 1.673),
        ("fork_2", 1.795, 1.675), ("knife_2", 1.168, 1.642),
        ("spoon_2", 1.011, 1.683), ("glass_2", 0.811, 1.768)]},
    "HD7": {"knife_2": (1.80, 1.67), "napkin_2": (1.14, 1.67),
            "fork_2": (1.14, 1.67)},
    "HD8": {"glass_1": (1.48, 0.75)},
    "HS1": {"mouse": (0.60, 0.36)},
    "HS2": {"laptop": (0.70, 0.95)},
    "HS3": {"lamp": (0.35, 1.75)},
    "HS4": {"mug": (2.25, 1.40)},
    "HS5": {"laptop": (0.70, 1.00), "monitor": (2.05, 1.30),
            "lamp": (2.70, 1.80)},
    "HS6": {"keyboard": (2.10, 0.36), "mouse": (0.60, 0.36)},
    "HS7": {"lamp": (0.55, 1.75)},
    "HS8": {"mug": (0.40, 0.75)},
    "HC1": {"remote_controller": (2.10, 0.30)},
    "HC2": {"magazine_1": (0.30, 1.60), "magazine_2": (0.87, 1.60),
            "magazine_3": (1.44, 1.60), "magazine_4": (2.01, 1.60)},
    "HC3": {"vase": (2.40, 1.03), "candle_1": (2.10, 1.03),
            "candle_2": (2.70, 1.03)},
    "HC4": {"candle_1": (0.90, 0.95), "candle_2": (1.18, 1.03)},
    "HC5": {"tray": (1.51, 1.65), "keys": (1.42, 1.57),
            "remote_controller": (1.63, 1.64)},
    "HC6": {"tray": (0.55, 0.35), "keys": (0.46, 0.27),
            "remote_controller": (0.67, 0.34)},
    "HC7": {"keys": (1.80, 0.30), "remote_controller": (1.50, 0.30)},
    "HC8": {m: (2.45, 0.45) for m in
            ("magazine_1", "magazine_2", "magazine_3", "magazine_4")},
    "HT1": {"mirror": (0.55, 1.33), "moisturiser": (1.20, 1.29),
            "cleanser": (1.45, 1.25), "serum": (1.65, 1.25)},
    "HT2": {"perfume_large": (2.09, 1.29), "perfume_medium": (2.30, 1.29),
            "perfume_small": (2.46, 1.31)},
    "HT3": {"jewellery_box": (2.745, 1.28), "perfume_small": (2.03, 1.31),
            "perfume_medium": (2.18, 1.29), "perfume_large": (2.38, 1.29),
            "watch": (0.42, 0.32)},
    "HT4": {"watch": (0.42, 0.32)},
    "HT5": {"hairbrush": (1.46, 1.00, PI / 2)},
    "HT6": {"moisturiser": (0.98, 0.47)},
    "HT7": {"palette": (2.00, 0.47), "lipstick": (2.25, 0.40),
            "makeup_brush": (2.34, 0.41)},
    "HT8": {"lipstick": (1.41, 0.20)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("keys", "tray"),
          ("remote_controller", "tray"), ("watch", "jewellery_box"),
          ("magazine", "magazine")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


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
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


def main():
    return selftest(R, CHECKS, MET, S, feasible, well_formed(), [("HS1", "study", ["keyboard"])], TIES)

if __name__ == "__main__":
    sys.exit(main())
