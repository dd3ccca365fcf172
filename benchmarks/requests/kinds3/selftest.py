"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand must PASS it, with nothing off the table
and no overlap that is not an intended stack.  Also checks that the set is
well formed: 32 ids Q1-Q32, 8 requests per family, 4 per kind of language
and one of each kind per family, the objects exactly the default set, every
id in KINDS / TIES / WARN_ABOUT / CHECKS, the warning words quoted verbatim
(lower case) from the instruction, each instruction carrying its kind's
marker words, and each kind-7 typo a real word with one letter changed.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds3 sits there), else from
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
    sys.exit("kinds3: no runner.py / family_defaults.py beside this folder "
             "nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.dont_write_bytecode = True  # leave the shared folder as it is
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds3_requests", "requests.py")
CHECKS = _load("kinds3_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES

PI = math.pi

S = runner.Layout  # the layout class the runner gives the checks

# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import (  # noqa: E402
    DEFAULTS, default_key, layout_problems, selftest)

MAGS = ("magazine_1", "magazine_2", "magazine_3", "magazine_4")


def _shift(key, names, dx, dy=0.0):
    objs = DEFAULTS[key][1]
    return {n: (objs[n][0][0] + dx, objs[n][0][1] + dy) for n in names}


# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: above / below, seen from above
    "Q1": {"spoon_1": (1.476, 0.64, PI / 2)},
    "Q2": {"lamp": (0.55, 0.35)},
    "Q3": {"remote_controller": (1.20, 0.75)},
    "Q4": {"watch": (1.35, 0.14)},
    # 2: manner words
    "Q5": {"napkin_1": (2.35, 0.30)},
    "Q6": {"laptop": (0.52, 0.905)},
    "Q7": {"candle_1": (1.90, 1.75), "candle_2": (2.30, 1.75)},
    "Q8": {"hairbrush": (0.40, 0.82)},
    # 3: negated places
    "Q9": {"fork_1": (1.71, 0.45), "knife_1": (1.82, 0.45),
           "spoon_1": (1.96, 0.413), "glass_1": (2.17, 0.26)},
    "Q10": {"lamp": (2.35, 1.40)},
    "Q11": {"vase": (2.40, 1.03)},
    "Q12": {"watch": (1.00, 0.20)},
    # 4: regions said with near
    "Q13": _shift("dining_one", _req.DINING_ONE, +0.75),
    "Q14": {"monitor": (2.20, 1.771)},
    "Q15": {"vase": (1.53, 1.60)},
    "Q16": {"perfume_small": (1.90, 0.30), "perfume_medium": (2.10, 0.30),
            "perfume_large": (2.35, 0.30)},
    # 5: movement from here
    "Q17": {"glass_1": (2.149, 0.45)},
    "Q18": {"mug": (2.45, 0.60)},
    "Q19": {m: (0.80, 1.28) for m in MAGS},
    "Q20": {"mirror": (1.464, 1.20)},
    # 6: one on each side
    "Q21": {"glass_1": (0.90, 0.36)},
    "Q22": {"lamp": (0.55, 1.77), "mug": (2.45, 1.77)},
    "Q23": {"candle_1": (0.85, 0.30), "candle_2": (2.15, 0.30)},
    "Q24": {"lipstick": (1.10, 0.47)},
    # 7: letter-change typos
    "Q25": {"knife_1": (0.95, 0.45)},
    "Q26": {"mouse": (0.55, 0.36)},
    "Q27": {m: (2.30, 1.40) for m in MAGS},
    "Q28": {"cleanser": (1.05, 0.47)},
    # 8: clause-final contrast / time words
    "Q29": {"glass_1": (0.90, 0.30)},
    "Q30": {"mug": (0.45, 0.80)},
    "Q31": {"keys": (1.529, 0.75)},
    "Q32": {"lipstick": (1.10, 0.47)},
}

# Words that mark each kind of language (the lower-cased text must match).
MARKERS = {
    1: r"\b(above|below|at the top of|at the bottom of)\b",
    2: r"\b(rolled up|folded shut|tucked away|standing neatly|laid flat)\b",
    3: r"\b(don't|do not|rather not|never)\b[^.?!]*\b(in front of|behind|"
       r"to the left of|to the right of|next to|beside)\b",
    4: r"\b(near|towards?|over at|up at|down near)\s+the\s+"
       r"((right|left)(-hand)?\s+)?(front|back|left|right|end|side)\b",
    5: r"\b(bring|push|pull|nudge|move|shift)\b[^.?!]*\b(forward|back|closer|"
       r"further|toward|towards)\b",
    6: r"(either side of|each side of|on one side of .+ on the other)",
    7: None,  # see TYPOS
    8: r"\b(instead|this time|for once|for a change|though)\s*([.,;!?]|$)",
}

# Kind 7: each typo, and the word it was made from by changing one letter.
TYPOS = {
    "Q25": (("knite", "knife"), ("lefy", "left")),
    "Q26": (("lwft", "left"), ("keyboarf", "keyboard")),
    "Q27": (("magazimes", "magazines"), ("rigjt", "right")),
    "Q28": (("cleamser", "cleanser"), ("nezt", "next")),
}

# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def one_letter_changed(typo, word):
    """Same length, exactly one position differs (a changed letter, not a
    swap of two neighbours)."""
    if len(typo) != len(word) or typo == word:
        return False
    return sum(a != b for a, b in zip(typo, word)) == 1


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"Q{i}" for i in range(1, 33)]:
        problems.append("ids are not Q1..Q32 in order")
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
        fams = sorted(r[1] for r in R if KINDS.get(r[0]) == k)
        if fams != sorted(FAMILIES):
            problems.append(f"kind {k}: families {fams}, not one each")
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
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
        k = KINDS.get(rid)
        if k not in KIND_NAMES:
            problems.append(f"{rid}: unknown kind {k}")
        elif k == 7:
            pairs = TYPOS.get(rid, ())
            if not 1 <= len(pairs) <= 2:
                problems.append(f"{rid}: {len(pairs)} typos, not one or two")
            for typo, word in pairs:
                if not re.search(rf"\b{typo}\b", low):
                    problems.append(f"{rid}: typo {typo!r} not in the text")
                if not one_letter_changed(typo, word):
                    problems.append(f"{rid}: {typo!r} is not {word!r} with "
                                    "one letter changed")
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
             | set(MET) | set(TYPOS)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    if set(TYPOS) != {rid for rid in ids if KINDS.get(rid) == 7}:
        problems.append("TYPOS does not cover exactly the kind-7 requests")
    return problems


def main():
    print(f"shared helpers from {SHARED}")
    return selftest(R, CHECKS, MET, S, feasible, well_formed(), [("Q26", "study", ["keyboard"]),
                     ("Q29", "dining_two", ["glass_1", "glass_2"]),
                     ("Q19", "coffee", ["vase", "tray"]),
                     ("Q24", "dressing", ["palette", "lipstick"])], TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)

if __name__ == "__main__":
    sys.exit(main())
