"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand must PASS it, with nothing off the table
and no overlap that is not an intended stack.  For every request a NEAR MISS
(``NEAR_MISS``: feasible, one part of the wish not met: the place without its
degree, one of two sitters' things left behind, the antecedent just off the
spot, part of the group left behind, the group split, the centre past the
edge but not the footprint, the gap a little short, one step of the order
swapped) must FAIL, so every part of the wish is checked; and for kind 5 the
group on the OTHER side (``OTHER_SIDE``) must PASS too (either side allowed).

Also checks that the set is well formed: 32 ids U1-U32, 8 requests per
family, 4 per kind of language and one of each kind per family (in the order
dining, study, coffee, dressing, kind after kind), the objects exactly a
default set (dining: DINING_ONE or DINING_TWO, two diners for the seats of
kind 2), every id in KINDS / TIES / WARN_ABOUT / CHECKS / MET / NEAR_MISS /
PHRASES, the warning words quoted verbatim (lower case) from the
instruction, each request's kind phrase (``PHRASES``) verbatim with its
kind's marker words; for kind 3 the antecedent in an earlier sentence than
the pronoun, and not named again in the pronoun's sentence (``ANTECEDENT``);
for kind 4 the group's members not named outside the collective name
(``MEMBERS``); that a layout missing an object fails rather than raises.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds6 sits there), else from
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
    sys.exit("kinds6: no runner.py / family_defaults.py beside this folder "
             "nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.dont_write_bytecode = True  # leave the shared folder as it is
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds6_requests", "requests.py")
CHECKS = _load("kinds6_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES

PI = math.pi

S = runner.Layout  # the layout class the runner gives the checks

# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import (DEFAULTS, DINING_ONE, DINING_TWO, default_key,  # noqa: E402
                             layout, layout_problems, selftest)

MAGS = ("magazine_1", "magazine_2", "magazine_3", "magazine_4")

# Two diners side by side along the front edge (U5): each setting as the
# default's, the plates 1.2 apart.
SIDE_BY_SIDE = {
    "serving_plate_1": (0.90, 0.364), "napkin_1": (0.57, 0.438),
    "fork_1": (0.57, 0.446), "knife_1": (1.20, 0.428),
    "spoon_1": (1.36, 0.393), "glass_1": (1.57, 0.25),
    "serving_plate_2": (2.10, 0.364), "napkin_2": (1.77, 0.438),
    "fork_2": (1.77, 0.446), "knife_2": (2.40, 0.428),
    "spoon_2": (2.56, 0.393), "glass_2": (2.77, 0.25),
}
SKIN_RIGHT = {"moisturiser": (2.15, 1.00), "cleanser": (2.42, 1.00),
              "serum": (2.62, 1.00)}

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: degree words on a place
    "U1": {"glass_1": (0.35, 0.36)},
    "U2": {"mug": (2.75, 0.13)},
    "U3": {"vase": (1.529, 1.75)},
    "U4": {"perfume_large": (1.50, 0.15)},
    # 2: where people sit along the table
    "U5": SIDE_BY_SIDE,
    "U6": {"keyboard": (2.20, 0.21), "mouse": (2.45, 0.52)},
    "U7": {"keys": (0.40, 0.20), "remote_controller": (0.75, 0.25)},
    "U8": {"hairbrush": (0.85, 0.35), "watch": (0.42, 0.30)},
    # 3: a reference back to an earlier sentence
    "U9": {"spoon_1": (1.476, 0.64, PI / 2)},
    "U10": {"lamp": (0.55, 1.75)},
    "U11": {"tray": (0.50, 0.314), "keys": (0.40, 0.227),
            "remote_controller": (0.65, 0.296)},
    "U12": {"moisturiser": (1.00, 0.474)},
    # 4: a collective or compound name
    "U13": {"fork_1": (2.35, 0.45)},
    "U14": {"monitor": (0.80, 1.771), "laptop": (0.70, 0.905)},
    "U15": {m: (2.60, 0.40) for m in MAGS},
    "U16": SKIN_RIGHT,
    # 5: all on one side, either side allowed (here: the left)
    "U17": {"knife_1": (0.95, 0.452), "spoon_1": (0.80, 0.413)},
    "U18": {"lamp": (0.70, 1.10), "mug": (0.40, 0.80)},
    "U19": {"candle_1": (2.20, 1.066)},
    "U20": {"perfume_small": (0.30, 1.00), "perfume_medium": (0.50, 1.00),
            "perfume_large": (0.75, 1.00)},
    # 6: beyond an object's edge
    "U21": {"glass_1": (2.15, 0.70)},
    "U22": {"lamp": (2.45, 1.75)},
    "U23": {"remote_controller": (0.80, 0.30)},
    "U24": {"lipstick": (1.40, 0.25)},
    # 7: a gap with a size
    "U25": {"napkin_1": (0.90, 0.45), "fork_1": (0.90, 0.454)},
    "U26": {"keyboard": (1.526, 0.21), "laptop": (1.504, 1.25),
            "lamp": (2.45, 1.75)},
    "U27": {"candle_1": (0.70, 0.90), "candle_2": (2.40, 1.00)},
    "U28": {"perfume_small": (2.06, 1.30), "perfume_medium": (2.32, 1.30),
            "perfume_large": (2.63, 1.30)},
    # 8: an order by distance or by size
    "U29": {"spoon_1": (1.779, 0.43), "fork_1": (1.939, 0.43),
            "knife_1": (2.35, 0.45)},
    "U30": {"mug": (2.45, 0.30), "mouse": (2.60, 0.75)},
    "U31": {"tray": (1.50, 1.65), "keys": (1.40, 1.60),
            "remote_controller": (1.65, 1.60), "candle_1": (1.20, 0.30),
            "candle_2": (1.80, 0.30)},
    "U32": {"perfume_large": (2.09, 1.30), "perfume_medium": (2.30, 1.30),
            "perfume_small": (2.47, 1.30)},
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check, so every part of the wish is checked.
NEAR_MISS = {
    # 1: the place without its degree
    "U1": {"glass_1": (0.80, 0.30)},               # on the left, not way over
    "U2": {"mug": (2.75, 0.50)},                   # at the front, off the edge
    "U3": {"vase": (1.529, 1.45)},                 # at the back, not well back
    "U4": {"perfume_large": (2.30, 0.30)},         # close, not much closer
    # 2: the seats half met
    "U5": {**SIDE_BY_SIDE,                          # both at the front, but
           "serving_plate_2": (2.10, 0.60)},        # staggered, not in a row
    "U6": {"keyboard": (1.75, 0.21),               # mouse down that end, the
           "mouse": (2.45, 0.52)},                  # keyboard short of it
    "U7": {"keys": (0.40, 0.20)},                  # the remote left behind
    "U8": {"hairbrush": (0.85, 0.85)},             # left end, not the front
    # 3: the antecedent just off the spot
    "U9": {"spoon_1": (2.00, 0.80, PI / 2)},        # beyond the far edge, off
                                                    # the plate's column
    "U10": {"lamp": (0.85, 1.38)},                 # under the monitor's left
                                                    # end, not left of it
    "U11": {"tray": (1.20, 0.314)},                # left half, not left end
    "U12": {"moisturiser": (0.80, 0.70)},          # nearer, not next to
    # 4: part of the group left behind
    "U13": {"fork_1": (2.35, 0.45),                # spoon moved to the left
            "spoon_1": (1.00, 0.45)},
    "U14": {"laptop": (0.70, 0.905)},              # the monitor left behind
    "U15": {m: (2.60, 0.40) for m in MAGS[:3]},    # one magazine left behind
    "U16": {k: v for k, v in SKIN_RIGHT.items()    # the serum left behind
            if k != "serum"},
    # 5: the group split
    "U17": {"knife_1": (0.95, 0.452)},             # spoon still on the right
    "U18": {"lamp": (0.70, 1.10)},                 # mug still on the right
    "U19": {"candle_1": (1.529, 1.45)},            # behind the vase, no side
    "U20": {"perfume_small": (0.30, 1.00),         # the large perfume still
            "perfume_medium": (0.50, 1.00)},        # on the right
    # 6: the centre past the edge, not the whole footprint
    "U21": {"glass_1": (2.15, 0.60)},
    "U22": {"lamp": (2.30, 1.40)},
    "U23": {"remote_controller": (1.05, 0.30)},
    "U24": {"lipstick": (1.10, 0.25)},             # in front, but off to the
                                                    # palette's left
    # 7: the gap a little short
    "U25": {"napkin_1": (1.101, 0.45), "fork_1": (1.101, 0.454)},  # 0.15
    "U26": {"keyboard": (1.526, 0.21), "laptop": (1.504, 1.01),   # 0.30
            "lamp": (2.45, 1.75)},
    "U27": {"candle_1": (0.959, 0.80), "candle_2": (2.099, 1.03)},  # 0.30
    "U28": {"perfume_small": (2.06, 1.30), "perfume_medium": (2.26, 1.30),
            "perfume_large": (2.51, 1.30)},                       # 0.06
    # 8: one step of the order swapped
    "U29": {"spoon_1": (1.779, 0.43), "knife_1": (1.939, 0.43),
            "fork_1": (2.35, 0.45)},                # knife before the fork
    "U30": {"mug": (2.45, 0.30), "mouse": (2.60, 1.50)},  # mouse past lamp
    "U31": {"tray": (1.50, 1.20), "keys": (1.40, 1.20),    # vase behind the
            "remote_controller": (1.65, 1.20),              # tray
            "vase": (1.50, 1.72), "candle_1": (1.20, 0.30),
            "candle_2": (1.80, 0.30)},
    "U32": {"perfume_large": (2.09, 1.30), "perfume_small": (2.28, 1.30),
            "perfume_medium": (2.47, 1.30)},        # small before medium
}

# Kind 5: the group on the other side (the right) must pass as well.
OTHER_SIDE = {
    "U17": {"fork_1": (2.35, 0.45)},
    "U18": {"lamp": (2.35, 1.10)},
    "U19": {"candle_2": (0.85, 0.90)},
    "U20": SKIN_RIGHT,
}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "U1": "way over on the left",
    "U2": "right at the front edge",
    "U3": "well back",
    "U4": "much closer to me",
    "U5": "sit side by side along my edge of the table",
    "U6": "sat at the right-hand end of the desk",
    "U7": "sit at the left end of the sofa",
    "U8": "she sits at the left end of the dressing table",
    "U9": "lay that above the plate",
    "U10": "stand it to the left of the monitor",
    "U11": "could it go at the left end of the table",
    "U12": "put it next to the palette",
    "U13": "all the cutlery",
    "U14": "both screens",
    "U15": "the magazine stack",
    "U16": "my skincare bits",
    "U17": "all on one side of the plate - either side's fine",
    "U18": "on the same side of the laptop; i don't mind which side",
    "U19": "on the same side of the vase? either side, not fussy",
    "U20": "all on one side of the mirror - honestly don't mind which",
    "U21": "beyond the far edge of the plate",
    "U22": "out past the right-hand end of the monitor",
    "U23": "futher left than the left end of the tray",
    "U24": "clear of its front edge",
    "U25": "at least a hand's width between the fork and the plate",
    "U26": "at least as deep as the keyboard itself",
    "U27": "at least 20 cm from the vase",
    "U28": "a couple inches between each of the perfumes",
    "U29": "spoon closest, then fork, knife on the outside",
    "U30": "mug closest to me, then the mouse, and the lamp can be the "
           "furthest away",
    "U31": "candles nearest, then the vase, and the big tray furthest back",
    "U32": "ordered by size from the mirror outwards",
}

# Words that mark each kind's phrase (the phrase must match).
MARKERS = {
    1: r"\b(way over|right at|well back|much closer|a good bit|right out)\b",
    2: r"\b(sit|sits|sat|sitting|seated)\b",
    3: r"\b(it|that|this|them|those)\b",
    4: r"\b(all the|both|stack|bits|set|pile|collection)\b",
    5: r"\b(one side|same side)\b.*\b(either|don't mind|whichever|not fussy|"
       r"don't care)\b",
    6: r"\b(beyond|past|further left than|futher left than|further right "
       r"than|clear of)\b.*\b(edge|end)\b",
    7: r"\b(at least|leave|a couple)\b.*(hand's width|\bcm\b|inch|deep as)",
    8: r"\b(closest|nearest|furthest|ordered|order)\b",
}

# Kind 3: (the antecedent, the pronoun or short reference that points back).
ANTECEDENT = {
    "U9": ("spoon", "that"),
    "U10": ("lamp", "it"),
    "U11": ("tray", "it"),
    "U12": ("moisturiser", "it"),
}

# Kind 4: the words of the group's members, none named outside the name.
MEMBERS = {
    "U13": ("fork", "knife", "spoon"),
    "U14": ("monitor", "laptop"),
    "U15": ("magazine",),
    "U16": ("moisturiser", "cleanser", "serum"),
}

# Footprints allowed to overlap in a hand-made layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("watch", "jewellery_box")}

ORDER = ["dining", "study", "coffee", "dressing"]


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def sentences(text):
    return [x for x in re.split(r"(?<=[.?!])\s+", text.lower()) if x]


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"U{i}" for i in range(1, 33)]:
        problems.append("ids are not U1..U32 in order")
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
        if fam == "dining" and objects not in (DINING_ONE, DINING_TWO):
            problems.append(f"{rid}: dining objects neither DINING_ONE nor "
                            "DINING_TWO")
        for table, d in tables.items():
            if rid not in d:
                problems.append(f"{rid}: missing from {table}")
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
        k = KINDS.get(rid)
        if k not in KIND_NAMES:
            problems.append(f"{rid}: unknown kind {k}")
        if k == 2 and fam == "dining" and objects != DINING_TWO:
            problems.append(f"{rid}: two diners' seats without DINING_TWO")
        phrase = PHRASES.get(rid, "")
        if phrase:
            if phrase not in low:
                problems.append(f"{rid}: phrase {phrase!r} not in the text")
            elif k in MARKERS and not re.search(MARKERS[k], phrase):
                problems.append(f"{rid}: phrase {phrase!r} has no kind-{k} "
                                "marker words")
        if k == 3:
            noun, pron = ANTECEDENT.get(rid, ("", ""))
            ss = sentences(text)
            first = [i for i, x in enumerate(ss) if re.search(rf"\b{noun}\b", x)]
            later = [i for i, x in enumerate(ss)
                     if re.search(rf"\b{pron}\b", x) and phrase in x]
            if not noun or not first or not later or later[0] <= first[0]:
                problems.append(f"{rid}: antecedent {noun!r} not in an "
                                f"earlier sentence than {pron!r}")
            elif noun in ss[later[0]]:
                problems.append(f"{rid}: the pronoun's sentence names "
                                f"{noun!r} again")
        if k == 4:
            rest = low.replace(phrase, " ")
            named = [m for m in MEMBERS.get(rid, ("?",))
                     if m == "?" or re.search(rf"\b{m}", rest)]
            if named:
                problems.append(f"{rid}: members {named} named outside the "
                                "collective name")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words != words.lower():
                problems.append(f"{rid}: warn words {words!r} not lower case")
            if words not in low:
                problems.append(f"{rid}: warn words {words!r} not in text")
    if sorted(ANTECEDENT) != sorted(r for r in KINDS if KINDS[r] == 3):
        problems.append("ANTECEDENT does not cover exactly kind 3")
    if sorted(MEMBERS) != sorted(r for r in KINDS if KINDS[r] == 4):
        problems.append("MEMBERS does not cover exactly kind 4")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(KINDS)
             | set(MET) | set(NEAR_MISS) | set(PHRASES)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


def near_misses():
    """Every near miss fails (and is feasible); kind 5's other side passes
    (and is feasible)."""
    problems = []
    req = {r[0]: r for r in R}
    for table, want, label in ((NEAR_MISS, False, "near miss"),
                               (OTHER_SIDE, True, "other side")):
        for rid, moves in table.items():
            _rid, fam, _text, objects = req[rid]
            s = S(layout(default_key(fam, objects), objects, moves))
            ok, m = CHECKS[rid][1](s)
            clash = feasible(s, objects)
            good = ok == want and not clash
            print(f"{'ok  ' if good else 'FAIL'} {rid:4s} {label}: "
                  f"check={ok} (want {want})")
            if not good:
                problems.append(f"{rid}: {label} layout gives {ok} or "
                                f"clashes ({m}; {clash})")
    if sorted(OTHER_SIDE) != sorted(r for r in KINDS if KINDS[r] == 5):
        problems.append("OTHER_SIDE does not cover exactly kind 5")
    return problems


def main():
    print(f"shared helpers from {SHARED}")
    return selftest(R, CHECKS, MET, S, feasible, well_formed() + near_misses(),
                    [("U5", "dining_two", ["serving_plate_1", "fork_1"]),
                     ("U30", "study", ["mug", "mouse"]),
                     ("U15", "coffee", ["magazine_1", "magazine_2",
                                        "magazine_3", "vase"]),
                     ("U20", "dressing", ["mirror", "perfume_small",
                                          "moisturiser"])], TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)


if __name__ == "__main__":
    sys.exit(main())
