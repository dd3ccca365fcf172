"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (poses as in the heldout
set's self-test, copied there from ``setitup arrange --family F`` on the
default request; dining's one-diner default from "Please set the table for
one." on the one-diner objects) must FAIL the check, and the same layout with
the wished-for object(s) moved by hand must PASS it, with nothing off the
table and no overlap that is not an intended stack.  Also checks that the set
is well formed: 28 ids K1-K28, 7 requests per family, 4 per kind of language
and one of each kind per family, object names from the defaults, every id in
KINDS / TIES / WARN_ABOUT / CHECKS, the warning words quoted verbatim from the
instruction, and each instruction carrying its kind's marker words.

``S`` is the shared layout class (../runner.py), as the runner gives it to the
checks.
"""
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds2_requests", "requests.py")
CHECKS = _load("kinds2_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES

PI = math.pi

S = runner.Layout  # the layout class the runner gives the checks


# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import (  # noqa: E402
    DEFAULTS, default_key, layout_problems, selftest)


def _shift(key, names, dx, dy=0.0):
    objs = DEFAULTS[key][1]
    return {n: (objs[n][0][0] + dx, objs[n][0][1] + dy) for n in names}


DINER_1 = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1",
           "glass_1"]
DINER_2 = ["serving_plate_2", "napkin_2", "fork_2", "knife_2", "spoon_2",
           "glass_2"]

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: stacking said from below
    "K1": {"napkin_1": (1.939, 0.43)},
    "K2": {"lamp": (1.80, 1.00)},
    "K3": {"vase": (1.75, 0.35), "keys": (1.20, 0.20),
           "remote_controller": (1.40, 0.30)},
    "K4": {"perfume_small": (0.35, 0.32)},
    # 2: swapping
    "K5": {"fork_1": (1.778, 0.428), "knife_1": (1.141, 0.446)},
    "K6": {"mug": (1.961, 1.40), "lamp": (2.728, 0.753)},
    "K7": {"vase": (1.509, 0.314), "tray": (1.52, 1.05),
           "keys": (1.43, 0.97), "remote_controller": (1.64, 1.04),
           "candle_1": (0.80, 0.60), "candle_2": (2.30, 1.05)},
    "K8": {"serum": (0.627, 1.246), "cleanser": (0.829, 1.248)},
    # 3: superlatives of nearness
    "K9": {"glass_1": (1.476, 0.64)},
    "K10": {"mug": (1.50, 0.13), "keyboard": (1.526, 0.46),
            "laptop": (1.504, 0.96), "lamp": (2.30, 1.40)},
    "K11": {"vase": (1.10, 1.50)},
    "K12": {"lipstick": (1.46, 1.17)},
    # 4: relative ends
    "K13": {**_shift("dining_two", DINER_1, -1.0),
            **_shift("dining_two", DINER_2, +1.0)},
    "K14": {"lamp": (0.40, 1.40)},
    "K15": {"vase": (2.60, 1.03)},
    "K16": {"palette": (0.90, 0.60)},
    # 5: contrast
    "K17": {"napkin_1": (2.35, 0.45)},
    "K18": {"mug": (0.30, 0.753)},
    "K19": {m: (0.65, 0.40) for m in
            ("magazine_1", "magazine_2", "magazine_3", "magazine_4")},
    "K20": {"hairbrush": (2.735, 1.20)},
    # 6: moving verbs with adverbs
    "K21": {"spoon_1": (0.98, 0.45)},
    "K22": {"laptop": (2.05, 0.905)},
    "K23": {"remote_controller": (1.53, 0.74)},
    "K24": {"watch": (2.50, 0.30)},
    # 7: typos
    "K25": {**_shift("dining_two", DINER_1, -0.9),
            "serving_plate_2": (2.00, 0.364), "napkin_2": (1.67, 0.44),
            "fork_2": (1.67, 0.44), "knife_2": (2.30, 0.44),
            "spoon_2": (2.46, 0.41), "glass_2": (2.67, 0.26)},
    "K26": {"lamp": (0.60, 0.36)},
    "K27": {"tray": (2.40, 0.33), "keys": (2.31, 0.24),
            "remote_controller": (2.52, 0.31)},
    "K28": {"serum": (1.30, 1.00)},
}

# Words that mark each kind of language (at least one must be in the text).
MARKERS = {
    1: r"\b(under|beneath|underneath)\b",
    2: r"\b(swap|switch|trade places|the other way round)\b",
    3: r"\b(closest|nearest)\b",
    4: r"\b(opposite ends?|other end|at the end)\b",
    5: r"(rather than|instead of|, not\b)",
    6: r"\b(shove|pop|slide|scoot)\b",
    7: r"\b(teh|tabel|pleese|infront|rigth|cuold)\b",
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"), ("vase", "tray"),
          ("lamp", "laptop"), ("perfume_small", "jewellery_box"),
          ("watch", "jewellery_box"), ("magazine", "magazine")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"K{i}" for i in range(1, 29)]:
        problems.append("ids are not K1..K28 in order")
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 7:
            problems.append(f"{fam}: {n} requests, not 7")
    for k in KIND_NAMES:
        n = sum(1 for v in KINDS.values() if v == k)
        if n != 4:
            problems.append(f"kind {k}: {n} requests, not 4")
        fams = sorted(r[1] for r in R if KINDS.get(r[0]) == k)
        if fams != sorted(FAMILIES):
            problems.append(f"kind {k}: families {fams}, not one each")
    texts = [r[2].lower() for r in R]
    if len(set(texts)) != len(texts):
        problems.append("duplicate instructions")
    for rid, fam, text, objects in R:
        known = DEFAULTS[default_key(fam, objects)][1]
        bad = [o for o in objects if o not in known]
        if bad or sorted(objects) != sorted(known):
            problems.append(f"{rid}: objects are not the default set {bad}")
        tables = {"KINDS": KINDS, "TIES": TIES, "WARN_ABOUT": WARN_ABOUT,
                  "CHECKS": CHECKS, "MET": MET}
        for table, d in tables.items():
            if rid not in d:
                problems.append(f"{rid}: missing from {table}")
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
        k = KINDS.get(rid)
        if k not in KIND_NAMES:
            problems.append(f"{rid}: unknown kind {k}")
        elif not re.search(MARKERS[k], text.lower()):
            problems.append(f"{rid}: no kind-{k} marker words in the text")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words != words.lower():
                problems.append(f"{rid}: warn words {words!r} not lower case")
            if words not in text.lower():
                problems.append(f"{rid}: warn words {words!r} not in text")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(KINDS)
             | set(MET)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


def main():
    return selftest(R, CHECKS, MET, S, feasible, well_formed(), [("K26", "study", ["keyboard"]), ("K5", "dining_one", ["glass_1"]),
                     ("K11", "coffee", ["vase", "tray"])], TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)

if __name__ == "__main__":
    sys.exit(main())
