"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand (``MET``) must PASS it, with nothing off
the table and no overlap that is not an intended stack.  For every request a
NEAR MISS (``NEAR_MISS``: feasible, one part of the wish not met: one of the
sitter's things left behind or the thing at the end but not in front of the
seat, one edge a little short, the angle off or something else askew, two
members in the same corner/end, the clear area or the ring a little small,
the wrong thing of the size reference, the gap a little too big, the place
met but not the relation) must FAIL, so every part of the wish is checked;
and for kind 4 the other assignment of members to corners/ends
(``ANY_ORDER``) must PASS too.

Also checks that the set is well formed: 32 ids K1-K32, 8 requests per
family, 4 per kind of language and one of each kind per family (in the order
dining, study, coffee, dressing, kind after kind), the objects exactly a
default set (dining: DINING_ONE or DINING_TWO; two diners where two sit:
kind 1 and kind 4's dining requests), every id in KINDS / TIES / WARN_ABOUT
/ CHECKS / MET / NEAR_MISS / PHRASES, the warning words quoted verbatim
(lower case) from the instruction, each request's kind phrase (``PHRASES``)
verbatim with its kind's marker words; for kind 1 the sitter someone other
than the speaker (no "I sit" / "I'm sat"); for kind 6 the things referred to
by size not named in the request (``REFERENT``) and the reference resolving
to them from the default sizes; that a layout missing an object fails
rather than raises.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds7 sits there), else this
folder, else $SETITUP_REQUESTS, else /work/main/benchmarks/requests.  ``S``
is the shared layout class, as the runner gives it to the checks.
"""
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def _shared_dir():
    for d in (os.path.join(HERE, ".."), HERE,
              os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    sys.exit("kinds7: no runner.py / family_defaults.py beside this folder, "
             "in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.dont_write_bytecode = True  # leave the shared folder as it is
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds7_requests", "requests.py")
_checks = _load("kinds7_checks", "checks.py")
CHECKS = _checks.CHECKS
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES

PI = math.pi

S = runner.Layout  # the layout class the runner gives the checks

# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import (DEFAULTS, DINING_ONE, DINING_TWO, default_key,  # noqa: E402
                             layout, layout_problems, selftest)

MAGS = ("magazine_1", "magazine_2", "magazine_3", "magazine_4")

# Dad's setting at the right-hand end (K1): plate in front of his chair, the
# cutlery turned to lie along x, fork and napkin on his left (the front).
DAD_END = {
    "serving_plate_2": (2.60, 1.00, 0.0), "napkin_2": (2.62, 0.62, PI / 2),
    "fork_2": (2.62, 0.62, PI / 2), "knife_2": (2.62, 1.38, PI / 2),
    "spoon_2": (2.62, 1.52, PI / 2), "glass_2": (2.50, 1.75),
}
MAGS_CORNERS = {"magazine_1": (0.40, 0.40), "magazine_2": (0.40, 1.60),
                "magazine_3": (2.60, 0.40), "magazine_4": (2.60, 1.60)}
TRAY_IN = {"tray": (1.509, 0.65), "keys": (1.416, 0.563),
           "remote_controller": (1.626, 0.632), "vase": (1.529, 1.35),
           "candle_1": (1.212, 1.35), "candle_2": (1.875, 1.35)}
BOX_BACK_RIGHT = {"jewellery_box": (2.80, 1.20, PI / 2)}

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: another person seated at an end / side
    "K1": DAD_END,
    "K2": {"laptop": (0.60, 0.35), "keyboard": (1.90, 0.364),
           "mouse": (2.80, 0.30)},
    "K3": {"remote_controller": (1.50, 1.60)},
    "K4": {"jewellery_box": (2.22, 0.20), "watch": (2.55, 0.229)},
    # 2: away from every edge
    "K5": {"glass_1": (1.50, 0.80)},
    "K6": {"mug": (2.50, 0.80)},
    "K7": TRAY_IN,
    "K8": {"hairbrush": (2.60, 0.55)},
    # 3: angle / orientation
    "K9": {"knife_1": (1.476, 0.65, PI / 2)},
    "K10": {"laptop": (0.40, 1.00, PI / 2)},
    "K11": {"tray": (0.50, 0.50, PI / 2), "keys": (0.50, 0.30, PI / 2),
            "remote_controller": (0.50, 0.65)},
    "K12": {"hairbrush": (2.60, 0.30, PI / 2)},
    # 4: one to each corner / each end
    "K13": {"serving_plate_1": (0.50, 1.00), "serving_plate_2": (2.50, 1.00)},
    "K14": {"lamp": (0.30, 1.80), "mug": (2.75, 1.80)},
    "K15": MAGS_CORNERS,
    "K16": {"makeup_brush": (0.90, 0.60)},
    # 5: the size of a clear area / of room
    "K17": {"napkin_1": (0.95, 0.45), "fork_1": (0.95, 0.454),
            "knife_1": (1.95, 0.452), "spoon_1": (2.10, 0.413),
            "glass_1": (2.35, 0.26)},
    "K18": {"laptop": (0.52, 1.00)},
    "K19": {"tray": (2.50, 0.314), "keys": (2.407, 0.227),
            "remote_controller": (2.617, 0.296)},
    "K20": {"lipstick": (1.85, 0.40), "makeup_brush": (1.95, 0.409)},
    # 6: things referred to by their size
    "K21": {"fork_1": (2.35, 0.454)},
    "K22": {"monitor": (2.20, 1.771)},
    "K23": {"keys": (2.50, 0.30)},
    "K24": {"perfume_small": (0.60, 1.00), "perfume_medium": (0.85, 1.00)},
    # 7: a maximum distance
    "K25": {"glass_1": (1.476, 0.72)},
    "K26": {"mug": (2.25, 1.40)},
    "K27": {"candle_2": (1.212, 0.80)},
    "K28": {"serum": (0.355, 1.05)},
    # 8: a place, and another thing relative to it
    "K29": {"serving_plate_1": (1.50, 1.00), "glass_1": (1.50, 1.35)},
    "K30": {"lamp": (0.30, 1.75), "mug": (0.30, 1.35)},
    "K31": {"vase": (0.40, 0.35), "candle_1": (0.72, 0.35),
            "candle_2": (0.72, 0.62)},
    "K32": {**BOX_BACK_RIGHT, "watch": (2.80, 1.20)},
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check, so every part of the wish is checked.
NEAR_MISS = {
    # 1: the seat half met
    "K1": {k: v for k, v in DAD_END.items() if k != "glass_2"},  # his glass
                                                    # left at the back
    "K2": {"laptop": (0.60, 0.90)},                # left end, not in front
    "K3": {"remote_controller": (2.75, 1.60)},     # far side, off in the
                                                    # corner
    "K4": {"jewellery_box": (2.22, 0.20)},         # the watch left behind
    # 2: one edge a little short
    "K5": {"glass_1": (1.50, 0.65)},               # 0.56 from the front
    "K6": {"mug": (2.70, 0.80)},                   # 0.175 from the right
    "K7": {**TRAY_IN, "tray": (1.509, 0.55),       # 0.25 from the front
           "keys": (1.416, 0.463), "remote_controller": (1.626, 0.532)},
    "K8": {"hairbrush": (2.60, 0.42)},             # 0.12 from the front
    # 3: the angle off, or something else askew
    "K9": {"knife_1": (1.476, 0.80, PI / 2 + math.radians(30))},
    "K10": {"laptop": (0.40, 1.00, PI / 2), "mug": (2.728, 0.753,
                                                    math.radians(15))},
    "K11": {"tray": (0.60, 0.60, PI / 2 - math.radians(17)),
            "keys": (0.50, 0.30, PI / 2), "remote_controller": (0.50, 0.65)},
    "K12": {"hairbrush": (2.60, 0.30, PI / 2),
            "jewellery_box": (0.424, 0.315, math.radians(10))},
    # 4: two in the same corner / end
    "K13": {"serving_plate_1": (2.60, 0.90), "serving_plate_2": (2.60, 1.40)},
    "K14": {"lamp": (0.30, 1.80), "mug": (0.30, 0.30)},  # mug front left
    "K15": {**MAGS_CORNERS, "magazine_4": (2.60, 0.40)},  # front right twice
    "K16": {"makeup_brush": (2.30, 0.60)},         # both at the right end
    # 5: the clear area or the ring a little small
    "K17": {"napkin_1": (1.05, 0.45), "fork_1": (1.05, 0.454),  # napkin 0.17
            "knife_1": (1.95, 0.452), "spoon_1": (2.10, 0.413),
            "glass_1": (2.35, 0.26)},
    "K18": {"laptop": (0.52, 1.00), "mug": (2.00, 0.95)},  # 0.85 wide only
    "K19": {"tray": (1.509, 0.55), "keys": (1.416, 0.463),  # 0.25 deep only
            "remote_controller": (1.626, 0.532)},
    "K20": {"lipstick": (1.70, 0.40), "makeup_brush": (1.95, 0.409)},  # 0.06
    # 6: the wrong thing of the size reference
    "K21": {"fork_1": (2.35, 0.454), "knife_1": (0.95, 0.452)},  # spoon and
                                                    # fork right, not knife
    "K22": {"laptop": (2.25, 0.95), "mug": (0.40, 0.90)},  # the laptop moved
    "K23": {"remote_controller": (2.50, 0.30)},    # the bigger one moved
    "K24": {"perfume_small": (0.60, 1.00), "perfume_large": (0.85, 1.00)},
    # 7: the gap a little too big
    "K25": {"glass_1": (1.476, 0.90)},             # 0.27
    "K26": {"mug": (2.35, 1.40)},                  # 0.16
    "K27": {"candle_2": (1.212, 0.74)},            # 0.09
    "K28": {"serum": (0.355, 0.88)},               # 0.23
    # 8: the place met, not the relation
    "K29": {"serving_plate_1": (1.50, 1.00), "glass_1": (1.85, 1.00)},
    "K30": {"lamp": (0.30, 1.75), "mug": (0.30, 1.00)},  # in front, far off
    "K31": {"vase": (0.40, 0.35), "candle_1": (0.72, 0.35),
            "candle_2": (0.40, 0.75)},             # one candle behind it
    "K32": {**BOX_BACK_RIGHT, "watch": (2.50, 1.00)},  # beside, not on it
}

# Kind 4: the other assignment of members to corners / ends passes too.
ANY_ORDER = {
    "K13": {"serving_plate_1": (2.50, 1.00), "serving_plate_2": (0.50, 1.00)},
    "K14": {"lamp": (2.75, 1.80), "mug": (0.30, 1.80)},
    "K15": {"magazine_1": (2.60, 1.60), "magazine_2": (2.60, 0.40),
            "magazine_3": (0.40, 1.60), "magazine_4": (0.40, 0.40)},
    "K16": {"hairbrush": (0.90, 0.75), "makeup_brush": (2.735, 0.376)},
}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "K1": "he always sits at the right-hand end of the table",
    "K2": "she is sitting at the left end of it",
    "K3": "my son sits on the floor on the far side",
    "K4": "my husband uses the right end of the dressing table",
    "K5": "at least a foot in from every edge",
    "K6": "well away from all four edges",
    "K7": "at least 15cm from every edge",
    "K8": "at least 3 inches from any edge",
    "K9": "lie crossways, parallel to my edge of the table",
    "K10": "rotate the laptop by ninety degree",
    "K11": "turn the tray lengthways",
    "K12": "turned a quarter turn so it runs left to right",
    "K13": "one plate at either end",
    "K14": "in the two back corners of the desk, one each corner",
    "K15": "one in each corner",
    "K16": "at opposite ends of the dressing table - one down each end",
    "K17": "nothing closer than about 10 cm on any side",
    "K18": "at least 50cm across and 30cm deep",
    "K19": "about 60 cm long and 20 cm deep",
    "K20": "nothing within 5 centimetres of it",
    "K21": "the two longer bits of cutlery",
    "K22": "the wider of the two screens",
    "K23": "the smaller of the two things on the tray",
    "K24": "the two smaller perfumes",
    "K25": "no more than a hand's breadth from the plate",
    "K26": "5cm between them max",
    "K27": "close together - nearly touching, but not quite",
    "K28": "within 10 cm of each other",
    "K29": "the plate in the middle of the table, and the glass just behind "
           "it",
    "K30": "lamp in the back left corner and the mug right in front of it",
    "K31": "vase in the front left corner, please, with both candles to the "
           "right of it",
    "K32": "the jewellery box live in the back right corner, with the watch "
           "sitting on top of it",
}

# Words that mark each kind's phrase (the phrase must match).
MARKERS = {
    1: r"\b(he|she|my son|my husband|my dad|my flatmate|they)\b.*\b(sits|"
       r"sitting|uses|works)\b.*\b(end|side)\b",
    2: r"\b(every|any|all four)\b.*\bedges?\b",
    3: r"\b(crossways|sideways|lengthways|ninety|quarter turn|rotate|turn|"
       r"turned|parallel)\b",
    4: r"\b(either end|each corner|back corners|opposite ends|each end|front "
       r"corners)\b",
    5: r"\d+\s?(cm|centimetres)\b",
    6: r"\b(longer|wider|smaller|smallest|bigger|biggest|larger|little|"
       r"taller|shorter)\b",
    7: r"\b(no more than|max|nearly touching|within|at most)\b",
    8: r"\b(middle|corner)\b.*\b(behind|in front of|right of|left of|on top "
       r"of) it\b",
}

# Kind 1: the speaker is not the sitter.
SPEAKER_SITS = r"\b(i sit|i'm sat|i am sat|i'll be sat|i'm sitting|i sits)\b"

# Kind 6: (the objects the reference resolves to, the words that must not
# name them in the request).
REFERENT = {
    "K21": (("fork_1", "knife_1"), ("fork", "knife", "spoon")),
    "K22": (("monitor",), ("monitor", "laptop")),
    "K23": (("keys",), ("keys", "remote")),
    "K24": (("perfume_small", "perfume_medium"), ("small", "medium",
                                                  "large")),
}
RESOLVED = {"K21": tuple(_checks.LONGER_CUTLERY),
            "K22": (_checks.WIDER_SCREEN,),
            "K23": (_checks.SMALLER_ON_TRAY,),
            "K24": tuple(_checks.SMALLER_PERFUMES)}

# Where two people sit at the dining table.
TWO_DINERS = {"K1", "K13"}

# Footprints allowed to overlap in a hand-made layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("watch", "jewellery_box")}

ORDER = ["dining", "study", "coffee", "dressing"]


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"K{i}" for i in range(1, 33)]:
        problems.append("ids are not K1..K32 in order")
    if sorted(FAMILIES) != sorted(ORDER):
        problems.append(f"families {sorted(FAMILIES)}, not {sorted(ORDER)}")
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
            problems.append(f"kind {k}: families {fams}, not dining, study, "
                            "coffee, dressing")
    for i, (rid, _f, _t, _o) in enumerate(R):
        if KINDS.get(rid) != i // 4 + 1:
            problems.append(f"{rid}: kind {KINDS.get(rid)}, not {i // 4 + 1}")
    texts = [r[2].lower() for r in R]
    if len(set(texts)) != len(texts):
        problems.append("duplicate instructions")
    tables = {"KINDS": KINDS, "TIES": TIES, "WARN_ABOUT": WARN_ABOUT,
              "CHECKS": CHECKS, "MET": MET, "NEAR_MISS": NEAR_MISS,
              "PHRASES": PHRASES}
    for rid, fam, text, objects in R:
        low = text.lower()
        known = DEFAULTS[default_key(fam, objects)][1]
        bad = [o for o in objects if o not in known]
        if bad or sorted(objects) != sorted(known):
            problems.append(f"{rid}: objects are not the default set {bad}")
        if fam == "dining":
            if objects not in (DINING_ONE, DINING_TWO):
                problems.append(f"{rid}: dining objects neither DINING_ONE "
                                "nor DINING_TWO")
            elif (objects == DINING_TWO) != (rid in TWO_DINERS):
                problems.append(f"{rid}: two diners {objects == DINING_TWO}, "
                                f"want {rid in TWO_DINERS}")
        for table, d in tables.items():
            if rid not in d:
                problems.append(f"{rid}: missing from {table}")
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
        k = KINDS.get(rid)
        if k not in KIND_NAMES:
            problems.append(f"{rid}: unknown kind {k}")
        phrase = PHRASES.get(rid, "")
        if phrase:
            if phrase != phrase.lower():
                problems.append(f"{rid}: phrase {phrase!r} not lower case")
            if phrase not in low:
                problems.append(f"{rid}: phrase {phrase!r} not in the text")
            elif k in MARKERS and not re.search(MARKERS[k], phrase):
                problems.append(f"{rid}: phrase {phrase!r} has no kind-{k} "
                                "marker words")
        if k == 1 and re.search(SPEAKER_SITS, low):
            problems.append(f"{rid}: the speaker is the sitter")
        if k == 6:
            want, words = REFERENT.get(rid, ((), ("?",)))
            named = [w for w in words if w == "?" or re.search(rf"\b{w}\b", low)]
            if named:
                problems.append(f"{rid}: referents named {named}")
            if tuple(sorted(RESOLVED.get(rid, ()))) != tuple(sorted(want)):
                problems.append(f"{rid}: the size reference resolves to "
                                f"{RESOLVED.get(rid)}, not {want}")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words != words.lower():
                problems.append(f"{rid}: warn words {words!r} not lower case")
            if words not in low:
                problems.append(f"{rid}: warn words {words!r} not in text")
    if sorted(REFERENT) != sorted(r for r in KINDS if KINDS[r] == 6):
        problems.append("REFERENT does not cover exactly kind 6")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(KINDS)
             | set(MET) | set(NEAR_MISS) | set(PHRASES)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


def near_misses():
    """Every near miss fails (and is feasible); kind 4's other assignment
    passes (and is feasible)."""
    problems = []
    req = {r[0]: r for r in R}
    n_ok = {"near miss": 0, "any order": 0}
    for table, want, label in ((NEAR_MISS, False, "near miss"),
                               (ANY_ORDER, True, "any order")):
        for rid, moves in table.items():
            _rid, fam, _text, objects = req[rid]
            s = S(layout(default_key(fam, objects), objects, moves))
            ok, m = CHECKS[rid][1](s)
            clash = feasible(s, objects)
            good = ok == want and not clash
            n_ok[label] += good
            print(f"{'ok  ' if good else 'FAIL'} {rid:4s} {label}: "
                  f"check={ok} (want {want})")
            if not good:
                problems.append(f"{rid}: {label} layout gives {ok} or "
                                f"clashes ({m}; {clash})")
    if sorted(ANY_ORDER) != sorted(r for r in KINDS if KINDS[r] == 4):
        problems.append("ANY_ORDER does not cover exactly kind 4")
    print(f"{n_ok['near miss']}/{len(NEAR_MISS)} near misses fail, "
          f"{n_ok['any order']}/{len(ANY_ORDER)} other assignments pass")
    return problems


def main():
    print(f"shared helpers from {SHARED}")
    return selftest(R, CHECKS, MET, S, feasible, well_formed() + near_misses(),
                    [("K1", "dining_two", [n for n in DINING_TWO
                                           if n != "glass_2"]),
                     ("K10", "study", ["mug", "mouse"]),
                     ("K15", "coffee", ["magazine_1", "magazine_2",
                                        "magazine_3", "tray"]),
                     ("K24", "dressing", ["mirror", "perfume_medium"]),
                     ("K18", "study", ["keyboard", "mouse"]),
                     ("K32", "dressing", ["jewellery_box"])], TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)


if __name__ == "__main__":
    sys.exit(main())
