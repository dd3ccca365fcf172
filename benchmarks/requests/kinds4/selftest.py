"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand must PASS it, with nothing off the table
and no overlap that is not an intended stack.  Also checks that the set is
well formed: 32 ids W1-W32, 8 requests per family, 4 per kind of language
and one of each kind per family in the order dining, study, coffee,
dressing, the objects exactly the default set, every id in KINDS / TIES /
WARN_ABOUT / CHECKS / MET, every hand-moved object one of the request's,
the warning words quoted verbatim (lower case) from the instruction, and
each instruction carrying its kind's marker words.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds4 sits there), else from
/work/main/benchmarks/requests.  ``S`` is the shared layout class, as the
runner gives it to the checks.
"""
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def _shared_dir():
    for d in (os.path.join(HERE, ".."), "/work/main/benchmarks/requests"):
        if all(os.path.exists(os.path.join(d, f))
               for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    sys.exit("kinds4: no runner.py / family_defaults.py beside this folder "
             "nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.dont_write_bytecode = True  # leave the shared folder as it is
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds4_requests", "requests.py")
CHECKS = _load("kinds4_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES

PI = math.pi

S = runner.Layout  # the layout class the runner gives the checks

# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import DEFAULTS, default_key, layout_problems, selftest  # noqa: E402

MAGS = ("magazine_1", "magazine_2", "magazine_3", "magazine_4")
ORDER = ["dining", "study", "coffee", "dressing"]

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: superlative among everything
    "W1": {"glass_1": (1.476, 0.80)},
    "W2": {"mug": (0.30, 0.90)},
    "W3": {"remote_controller": (2.60, 0.50)},
    "W4": {"perfume_small": (1.10, 0.065)},
    # 2: a quantifier over a group
    "W5": {"knife_1": (0.95, 0.45), "spoon_1": (0.82, 0.43)},
    "W6": {"monitor": (0.90, 1.771), "laptop": (0.60, 0.905)},
    "W7": {m: (0.55, 0.42) for m in MAGS},
    "W8": {"moisturiser": (2.15, 1.00), "cleanser": (2.42, 1.00),
           "serum": (2.62, 1.00)},
    # 3: directly across / in line / one behind the other
    "W9": {"glass_2": (2.149, 1.75)},
    "W10": {"mug": (2.43, 0.75)},
    "W11": {"candle_2": (1.212, 1.45)},
    "W12": {"jewellery_box": (1.464, 0.93)},
    # 4: piles and stacks
    "W13": {"serving_plate_2": (1.481, 0.364)},
    "W14": {"keyboard": (1.504, 0.905)},
    "W15": {"magazine_3": (2.35, 1.503), "magazine_4": (2.35, 1.503)},
    "W16": {"palette": (0.424, 0.315)},
    # 5: an order, listed or by size
    "W17": {"glass_1": (1.779, 0.36), "knife_1": (2.10, 0.45)},
    "W18": {"mouse": (0.35, 0.35), "mug": (0.65, 0.90)},
    "W19": {"remote_controller": (1.15, 0.30), "keys": (1.80, 0.25)},
    "W20": {"perfume_small": (2.30, 0.75), "perfume_medium": (2.30, 0.95),
            "perfume_large": (2.30, 1.20)},
    # 6: instead of / rather than
    "W21": {"glass_1": (1.476, 0.70)},
    "W22": {"lamp": (2.728, 1.15)},
    "W23": {"magazine_1": (0.35, 1.60), "magazine_2": (0.95, 1.60),
            "magazine_3": (1.55, 1.60), "magazine_4": (2.15, 1.60)},
    "W24": {"makeup_brush": (1.45, 0.20, PI / 2), "lipstick": (1.30, 0.08)},
    # 7: a negated edge or region
    "W25": {"glass_1": (2.15, 0.60)},
    "W26": {"mug": (2.40, 0.753)},
    "W27": {m: (0.75, 1.00) for m in MAGS},
    "W28": {"jewellery_box": (0.95, 0.80)},
    # 8: between two named objects
    "W29": {"glass_1": (1.92, 0.35), "spoon_1": (2.10, 0.413)},
    "W30": {"lamp": (2.30, 0.80)},
    "W31": {"remote_controller": (1.529, 0.75)},
    "W32": {"lipstick": (0.95, 0.40)},
}

# Words that mark each kind of language (the lower-cased text must match).
MARKERS = {
    1: r"\b(furthest|farthest|further \w+ than|rightmost|leftmost|"
       r"outermost|than anything else|of anything|of everything|of all)\b",
    2: r"\b(every|all|both|each)\b",
    3: r"\b(directly (across|in front of|behind)|straight behind|"
       r"one behind the other|lined up with|across the table from)\b",
    4: r"\b(stack|stacks|stacked|pile|piles|piled|on top of)\b",
    5: r"\b(left to right|right to left|front to back|in order of size|"
       r"smallest|tiniest|biggest|largest)\b",
    6: r"\b(instead of|rather than)\b",
    7: r"\b(not|mustn't|must not|don't|do not|never|nowhere|away from)\b"
       r"[^.?!]*\b(edge|edges|corner|corners)\b",
    8: r"\b(between|in between|halfway between)\b",
}

# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("serving_plate", "serving_plate"),
          ("keyboard", "laptop"), ("palette", "jewellery_box")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"W{i}" for i in range(1, 33)]:
        problems.append("ids are not W1..W32 in order")
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    if sorted(KIND_NAMES) != list(range(1, 9)):
        problems.append("KIND_NAMES is not kinds 1..8")
    for k in KIND_NAMES:
        n = sum(1 for v in KINDS.values() if v == k)
        if n != 4:
            problems.append(f"kind {k}: {n} requests, not 4")
        fams = [r[1] for r in R if KINDS.get(r[0]) == k]
        if fams != ORDER:
            problems.append(f"kind {k}: families {fams}, not one each in "
                            f"the order {ORDER}")
    texts = [r[2].lower() for r in R]
    if len(set(texts)) != len(texts):
        problems.append("duplicate instructions")
    for rid, fam, text, objects in R:
        low = text.lower()
        known = DEFAULTS[default_key(fam, objects)][1]
        bad = [o for o in objects if o not in known]
        if bad or sorted(objects) != sorted(known):
            problems.append(f"{rid}: objects are not the default set {bad}")
        tables = {"KINDS": KINDS, "TIES": TIES, "WARN_ABOUT": WARN_ABOUT,
                  "CHECKS": CHECKS, "MET": MET}
        for table, d in tables.items():
            if rid not in d:
                problems.append(f"{rid}: missing from {table}")
        stray = [n for n in MET.get(rid, {}) if n not in objects]
        if stray:
            problems.append(f"{rid}: MET moves objects not in the request "
                            f"{stray}")
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
        k = KINDS.get(rid)
        if k not in KIND_NAMES:
            problems.append(f"{rid}: unknown kind {k}")
        elif not re.search(MARKERS[k], low):
            problems.append(f"{rid}: no kind-{k} marker words in the text")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words != words.lower():
                problems.append(f"{rid}: warn words {words!r} not lower case")
            if words not in low:
                problems.append(f"{rid}: warn words {words!r} not in text")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(KINDS)
             | set(MET)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


def main():
    print(f"shared helpers from {SHARED}")
    return selftest(R, CHECKS, MET, S, feasible, well_formed(),
                    [("W1", "dining_one", ["serving_plate_1", "knife_1"]),
                     ("W9", "dining_two", ["glass_1", "serving_plate_2"]),
                     ("W15", "coffee", ["vase", "tray"]),
                     ("W30", "study", ["laptop", "lamp"]),
                     ("W20", "dressing", ["perfume_small", "mirror"])], TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)


if __name__ == "__main__":
    sys.exit(main())
