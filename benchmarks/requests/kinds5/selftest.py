"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand must PASS it, with nothing off the table
and no overlap that is not an intended stack.  Also checks that the set is
well formed: 32 ids V1-V32, 8 requests per family, 8 per kind of language
and two of each kind per family (in the order dining, study, coffee,
dressing, twice over), the objects exactly the default set, every id in
KINDS / TIES / WARN_ABOUT / CHECKS, the warning words quoted verbatim (lower
case) from the instruction, and each instruction carrying its kind's clause
(``CLAUSES``) verbatim, after the wish, with its kind's marker words; the
reason (kind 1) and purpose (kind 2) clauses name no place of their own.
Kind 3: a layout where the relation holds but the comparative does not
(``RELATION_ONLY``) fails its check, so both parts are checked.  Kind 4: the
place each request contrasts with (``CONTRASTED``) holds in the family's
default and not in the wish-met layout.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds5 sits there), else from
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
    sys.exit("kinds5: no runner.py / family_defaults.py beside this folder "
             "nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.dont_write_bytecode = True  # leave the shared folder as it is
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds5_requests", "requests.py")
CHECKS = _load("kinds5_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES

PI = math.pi

S = runner.Layout  # the layout class the runner gives the checks

# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import DEFAULTS, default_key, layout_problems, selftest  # noqa: E402

MAGS = ("magazine_1", "magazine_2", "magazine_3", "magazine_4")

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: wish + reason / consequence clause
    "V1": {"glass_1": (0.85, 0.36)},
    "V2": {"lamp": (2.45, 1.77)},
    "V3": {"vase": (2.55, 1.03)},
    "V4": {"watch": (1.10, 1.00)},
    "V5": {"glass_1": (1.35, 1.00), "glass_2": (1.65, 1.00)},
    "V6": {"laptop": (1.00, 0.905)},
    "V7": {"keys": (0.50, 0.30)},
    "V8": {"hairbrush": (0.90, 0.80)},
    # 2: place + purpose phrase
    "V9": {"napkin_1": (2.40, 0.45)},
    "V10": {"monitor": (0.95, 1.771)},
    "V11": {"candle_1": (1.90, 1.75), "candle_2": (2.30, 1.75)},
    "V12": {"serum": (1.00, 0.25)},
    "V13": {"glass_1": (1.481, 0.75)},
    "V14": {"mug": (2.75, 0.30)},
    "V15": {m: (0.50, 0.40) for m in MAGS},
    "V16": {"jewellery_box": (2.74, 0.95)},
    # 3: relation + sharpening comparative
    "V17": {"spoon_1": (1.476, 0.78, PI / 2)},
    "V18": {"lamp": (0.60, 1.20)},
    "V19": {"remote_controller": (1.529, 0.74)},
    "V20": {"cleanser": (2.70, 1.25)},
    "V21": {"knife_1": (0.95, 0.428)},
    "V22": {"mug": (1.20, 1.34)},
    "V23": {"tray": (1.53, 1.60)},
    "V24": {"makeup_brush": (1.10, 0.30)},
    # 4: positive place + contrastive negation
    "V25": {"napkin_1": (1.476, 0.364)},
    "V26": {"mouse": (2.15, 0.70)},
    "V27": {"vase": (1.80, 0.35), "remote_controller": (1.20, 0.45)},
    "V28": {"perfume_small": (0.35, 1.00), "perfume_medium": (0.55, 1.00),
            "perfume_large": (0.80, 1.00)},
    "V29": {"fork_1": (2.35, 0.428)},
    "V30": {"mug": (0.60, 0.90)},
    "V31": {m: (2.40, 1.50) for m in MAGS},
    "V32": {"watch": (0.424, 0.315)},
}

# Kind 3: layouts where the relation holds but the comparative does not (the
# default with these objects moved); each must FAIL its check, so the
# comparative is checked, not only the relation.
RELATION_ONLY = {
    "V17": {"spoon_1": (1.476, 0.62, PI / 2)},      # behind, nearer than glass
    "V18": {"lamp": (0.60, 0.75)},                  # left, further forward
    "V19": {"remote_controller": (1.529, 1.32)},    # by the vase, beyond it
    "V20": {"cleanser": (2.05, 1.00)},              # right, short of perfumes
    "V21": {"knife_1": (1.25, 0.90)},               # left, inside the fork
    "V22": {"mug": (1.00, 1.40)},                   # behind, beyond the lamp
    "V23": {"tray": (1.53, 1.55),                   # behind, short of the
            **{m: (0.65, 1.62) for m in MAGS}},     # magazines
    "V24": {"makeup_brush": (1.10, 0.60)},          # left, further back
}

# Kind 4: the place each request contrasts with (what it says NOT to do);
# the family's default shows it, and the wish-met layout does not.
_chk = _load("kinds5_checks_predicates", "checks.py")
CONTRASTED = {
    "V25": lambda s: _chk.beside(s, "napkin_1", "serving_plate_1"),
    "V26": lambda s: _chk.beside(s, "mouse", "keyboard"),
    "V27": lambda s: _chk.behind(s, "vase", "tray"),
    "V28": lambda s: any(_chk.right_of(s, p, "mirror")
                         for p in _chk.PERFUMES),
    "V29": lambda s: _chk.left_of(s, "fork_1", "serving_plate_1"),
    "V30": lambda s: _chk.right_of(s, "mug", "laptop"),
    "V31": lambda s: any(_chk.left_side(s, m) for m in MAGS),
    "V32": lambda s: _chk.beside(s, "watch", "jewellery_box"),
}

# Each request's clause of its kind, verbatim (lower case): the reason
# (kind 1), the purpose phrase (kind 2), the comparative (kind 3), the
# contrastive negation (kind 4).
CLAUSES = {
    "V1": "otherwise i knock it flying every time i reach for the knife",
    "V2": "otherwise it hides the bottom of the screen",
    "V3": "or the cat has it over when she jumps up",
    "V4": "otherwise i walk out of the door without it on my wrist",
    "V5": "or we'll be reaching round each other's plates all evening for "
          "the wine",
    "V6": "or else its fan blows hot air over my mouse hand",
    "V7": "or i'm rummaging under the remote for them on my way out",
    "V8": "i keep knocking the perfumes over when i reach for it otherwise",
    "V9": "handy for wiping my fingers",
    "V10": "facing the window",
    "V11": "to throw a warm glow on the wall",
    "V12": "as a reminder to actually use it",
    "V13": "out of the way of my elbow",
    "V14": "within easy reach for my morning coffee",
    "V15": "where i can grab one from the settee",
    "V16": "as a bookend for the perfumes",
    "V17": "further from me than the glass",
    "V18": "a bit further back than it",
    "V19": "nearer to me than the vase is",
    "V20": "even further out than the perfumes",
    "V21": "further out than my fork",
    "V22": "nearer to me than the lamp",
    "V23": "further back than the magazines",
    "V24": "nearer the front edge than the palette is",
    "V25": "not beside it",
    "V26": "rather than beside it",
    "V27": "rather than behind it",
    "V28": "rather than the right",
    "V29": "not the left",
    "V30": "not its right",
    "V31": "rather than the left",
    "V32": "not beside it",
}

# Words that mark each kind's clause (the clause must match).
MARKERS = {
    1: r"\b(otherwise|or else|or the|or i'm|or we'll|or i'll)\b",
    2: r"\b(facing|as a|to throw|to catch|within easy reach|handy for|"
       r"where i can|out of the way of)\b",
    3: r"\b(further|farther|nearer|closer)\b[^.?!]*\bthan\b",
    4: r"\b(not|rather than)\s+(beside it|behind it|next to it|in front of "
       r"it|the left|the right|its left|its right)\b",
}

# A reason (kind 1) or purpose (kind 2) clause must not name a place of its
# own: none of these words may appear in it.
PLACE_WORDS = (r"\b(left|right|behind|in front|next to|beside|by the|middle|"
               r"end|back|front|on top|near|nearer|closer)\b")

# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("napkin", "serving_plate"),
          ("vase", "tray"), ("watch", "jewellery_box")}

ORDER = ["dining", "study", "coffee", "dressing"]


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"V{i}" for i in range(1, 33)]:
        problems.append("ids are not V1..V32 in order")
    if sorted(FAMILIES) != sorted(ORDER):
        problems.append(f"families {sorted(FAMILIES)}, not {sorted(ORDER)}")
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    if sorted(KIND_NAMES) != list(range(1, 5)):
        problems.append("KIND_NAMES is not kinds 1..4")
    for k in KIND_NAMES:
        n = sum(1 for v in KINDS.values() if v == k)
        if n != 8:
            problems.append(f"kind {k}: {n} requests, not 8")
        fams = [r[1] for r in R if KINDS.get(r[0]) == k]
        if fams != ORDER * 2:
            problems.append(f"kind {k}: families {fams}, not dining, study, "
                            "coffee, dressing twice over")
    for i, (rid, _f, _t, _o) in enumerate(R):
        if KINDS.get(rid) != i // 8 + 1:
            problems.append(f"{rid}: kind {KINDS.get(rid)}, not {i // 8 + 1}")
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
                  "CHECKS": CHECKS, "MET": MET, "CLAUSES": CLAUSES}
        for table, d in tables.items():
            if rid not in d:
                problems.append(f"{rid}: missing from {table}")
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
        k = KINDS.get(rid)
        if k not in KIND_NAMES:
            problems.append(f"{rid}: unknown kind {k}")
        clause = CLAUSES.get(rid, "")
        if clause:
            if clause not in low:
                problems.append(f"{rid}: clause {clause!r} not in the text")
            elif k in MARKERS and not re.search(MARKERS[k], clause):
                problems.append(f"{rid}: clause {clause!r} has no kind-{k} "
                                "marker words")
            if k in (1, 2) and re.search(PLACE_WORDS, clause):
                problems.append(f"{rid}: kind-{k} clause {clause!r} names a "
                                "place of its own")
            wish = (WARN_ABOUT.get(rid) or ("",))[0]
            if wish and wish in low and clause in low and k != 1 \
                    and low.index(clause) < low.index(wish):
                problems.append(f"{rid}: clause comes before the wish")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words != words.lower():
                problems.append(f"{rid}: warn words {words!r} not lower case")
            if words not in low:
                problems.append(f"{rid}: warn words {words!r} not in text")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(KINDS)
             | set(MET) | set(CLAUSES)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


def sharpened():
    """Kind 3's relation-only layouts fail (and are feasible); kind 4's
    contrasted place holds in the default and not in the wish-met layout."""
    from family_defaults import layout
    problems = []
    req = {r[0]: r for r in R}
    for rid, moves in RELATION_ONLY.items():
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects, moves))
        ok, m = CHECKS[rid][1](s)
        clash = feasible(s, objects)
        good = not ok and not clash
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} relation only, "
              f"comparative not met: check={ok}")
        if not good:
            problems.append(f"{rid}: relation-only layout passes or clashes "
                            f"({m}; {clash})")
    for rid, fn in CONTRASTED.items():
        _rid, fam, _text, objects = req[rid]
        key = default_key(fam, objects)
        d = fn(S(layout(key, objects)))
        w = fn(S(layout(key, objects, MET[rid])))
        good = d and not w
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} contrasted place: "
              f"default={d} met={w}")
        if not good:
            problems.append(f"{rid}: contrasted place not shown by the "
                            "default, or kept by the wish-met layout")
    if sorted(RELATION_ONLY) != sorted(r for r in KINDS if KINDS[r] == 3):
        problems.append("RELATION_ONLY does not cover exactly kind 3")
    if sorted(CONTRASTED) != sorted(r for r in KINDS if KINDS[r] == 4):
        problems.append("CONTRASTED does not cover exactly kind 4")
    return problems


def main():
    print(f"shared helpers from {SHARED}")
    return selftest(R, CHECKS, MET, S, feasible, well_formed() + sharpened(),
                    [("V21", "dining_two", ["serving_plate_1",
                                            "serving_plate_2", "fork_1",
                                            "fork_2"]),
                     ("V22", "study", ["laptop", "mug"]),
                     ("V23", "coffee", ["tray", "vase"]),
                     ("V28", "dressing", ["mirror", "perfume_small"])], TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)


if __name__ == "__main__":
    sys.exit(main())
