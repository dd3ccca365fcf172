"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand (``MET``) must PASS it, with nothing off
the table and no overlap that is not an intended stack (``STACKS``: things
laid on a holder).  For every request one or more NEAR MISSES
(``NEAR_MISS``: feasible, the wish met but for one part: a little short of
the edge, one magazine left behind, the fraction or the offset a little
off, on the wrong side, not lined up, off the tray, one object still
reaching a little further, one thing left in the band, the kept object
moved off its side, one of the group left off the holder, both at one end,
the order swapped, one gap a little short) must FAIL, so every part of the
wish is checked; where the wish allows more than one way (the plate moved
instead of the napkin, the candles' sides swapped, either order on the
laptop or the box, the magazines not kept in one pile) the other way
(``OTHER_WAY``) must PASS too.

``STRICT``: every minimum distance (kind 8) is kept by the MET layout at the
1.4 m reading of the table (1 unit = 46.7 cm, the longer distance), not only
at the checks' 1.5 m reading.  ``margins``: for every bounded number
(``checks.MEASURES``: edge distances, fraction and offset errors, the
furthest reach beyond the named object, the deepest intrusion into a kept
band, the moved object's distance from the side it should be clear on, the
least share over a holder, the least gap less the stated distance) the
default is on the wrong side of the bound by 0.1 (~4.7 cm) or more.

``repeats``: no instruction repeats one of heldout9's or kinds11's (their
requests.py, loaded, never printed), and none shares a run of 5 or more
words with one of theirs, save runs made only of stock place words
(``STOCK``).

Also checks that the set is well formed: 32 ids L1-L32 in order, kinds 1-8
in id order with 4 requests each and each kind on all four families, 8
requests per family, the objects exactly a family's default set (dining:
DINING_ONE: no request seats two), every id in KINDS / TIES / WARN_ABOUT /
CHECKS / MET / NEAR_MISS / PHRASES / MEASURES, each request's kind phrase
(``PHRASES``) verbatim in it with its kind's marker words, the warning words
quoted verbatim (lower case), no duplicate instructions; that a layout
missing an object fails rather than raises (``MISSING``, and every check on
every hand-made layout with any one object taken away returns a verdict
without raising, never passing while saying an object is missing); that in
kind 6 the kept object already meets its part in the default (it is a stay
clause); and, where the shared defaults/check.py is there, that check.py
passes every MET layout with no fault and catches a thing left askew and a
non-zero exit.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds12 sits there), else from
$SETITUP_REQUESTS, else from /work/main/benchmarks/requests.  ``S`` is the
shared layout class, as the runner gives it to the checks.
"""
import math
import os
import re
import sys

sys.dont_write_bytecode = True  # leave the shared folder as it is
HERE = os.path.dirname(os.path.abspath(__file__))


def _shared_dir():
    for d in (os.path.join(HERE, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    sys.exit("kinds12: no runner.py / family_defaults.py beside this folder, "
             "in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds12_requests", "requests.py")
_checks = _load("kinds12_checks", "checks.py")
CHECKS, MEASURES, MINDIST, cm = (_checks.CHECKS, _checks.MEASURES,
                                 _checks.MINDIST, _checks.cm)
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES
TURNED = _req.TURNED

PI = math.pi
RAD = math.radians

S = runner.Layout  # the layout class the runner gives the checks

from family_defaults import (COFFEE, DEFAULTS, DINING_ONE,  # noqa: E402
                             DRESSING, STUDY, default_key, layout,
                             layout_problems, selftest)

MAGS = [f"magazine_{i}" for i in range(1, 5)]


def _all_at(names, xy):
    return {n: xy for n in names}


# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: touching / flush / against an edge
    "L1": {"glass_1": (2.91, 0.26)},
    "L2": {"lamp": (2.90, 1.40)},
    "L3": _all_at(MAGS, (0.27, 1.503)),
    "L4": {"palette": (1.406, 0.125)},
    # 2: fractions
    "L5": {"serving_plate_1": (1.50, 0.667)},
    "L6": {"mug": (0.125, 0.50)},
    "L7": {"vase": (2.00, 1.85)},
    "L8": {"moisturiser": (2.25, 0.125)},
    # 3: offsets
    "L9": {"glass_1": (1.476, 1.00)},
    "L10": {"lamp": (0.75, 1.40)},
    "L11": {"remote_controller": (1.30, 0.40), "keys": (1.75, 0.25)},
    "L12": {"lipstick": (1.03, 0.40)},
    # 4: extremes
    "L13": {"spoon_1": (2.35, 0.413)},
    "L14": {"mug": (2.728, 0.125)},
    "L15": {"keys": (0.20, 0.40)},
    "L16": {"watch": (2.80, 1.40)},
    # 5: a space kept clear
    "L17": {"napkin_1": (1.476, 0.85), "fork_1": (1.476, 0.85)},
    "L18": {"lamp": (0.50, 1.40)},
    "L19": {"vase": (2.45, 1.00), "candle_1": (0.60, 0.70),
            "candle_2": (2.45, 1.50)},
    "L20": {"jewellery_box": (0.45, 0.80)},
    # 6: a stay clause
    "L21": {"knife_1": (0.98, 0.452)},
    "L22": {"mouse": (0.65, 0.364)},
    "L23": {"vase": (2.60, 1.00)},
    "L24": {"jewellery_box": (0.474, 0.315), "hairbrush": (0.10, 0.376)},
    # 7: on one holder
    "L25": {"fork_1": (1.41, 0.364), "spoon_1": (1.54, 0.364)},
    "L26": {"lamp": (1.12, 0.905), "mug": (1.86, 0.905)},
    "L27": {"vase": (1.50, 0.45), "candle_1": (1.20, 0.47),
            "candle_2": (1.80, 0.47), "keys": (1.25, 0.12),
            "remote_controller": (1.75, 0.15)},
    "L28": {"watch": (0.35, 0.315), "lipstick": (0.50, 0.315)},
    # 8: minimum distances
    "L29": {"glass_1": (2.50, 0.26)},
    "L30": {"mug": (2.728, 1.30)},
    "L31": {"vase": (1.529, 1.82)},
    "L32": {"palette": (1.19, 0.474)},
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check.
NEAR_MISS = {
    # 1: a little short of the edge, one left behind
    "L1": [{"glass_1": (2.85, 0.26)}],
    "L2": [{"lamp": (2.82, 1.40)}, {"lamp": (2.40, 1.40)}],
    "L3": [_all_at(MAGS[:3], (0.27, 1.503)),
           _all_at(MAGS, (0.35, 1.503))],
    "L4": [{"palette": (1.406, 0.20)}],
    # 2: the fraction off, the edge missed, not lined up
    "L5": [{"serving_plate_1": (1.50, 0.50)},
           {"serving_plate_1": (2.30, 0.667)}],
    "L6": [{"mug": (0.125, 0.90)}, {"mug": (0.30, 0.50)}],
    "L7": [{"vase": (1.50, 1.85)}, {"vase": (2.00, 1.60)}],
    "L8": [{"moisturiser": (2.25, 0.30)}, {"moisturiser": (1.50, 0.125)}],
    # 3: the offset short, off the line, the wrong side, off the tray
    "L9": [{"glass_1": (1.476, 0.70)}, {"glass_1": (1.75, 1.00)}],
    "L10": [{"lamp": (1.30, 1.40)}, {"lamp": (0.75, 0.90)}],
    "L11": [{"remote_controller": (1.05, 0.30)},
            {"remote_controller": (1.71, 0.40)}],
    "L12": [{"lipstick": (1.35, 0.70)}, {"lipstick": (1.95, 0.70)}],
    # 4: one thing still reaching further
    "L13": [{"spoon_1": (2.15, 0.60)}],
    "L14": [{"mug": (2.728, 0.35)}],
    "L15": [{"keys": (0.55, 0.40)}],
    "L16": [{"watch": (2.80, 1.30)}],
    # 5: one thing left in the band
    "L17": [{"napkin_1": (0.60, 0.40), "fork_1": (0.60, 0.40)},
            {"napkin_1": (1.476, 0.85)}],
    "L18": [{"lamp": (2.45, 1.40)}, {"lamp": (0.70, 1.40)}],
    "L19": [{"vase": (2.45, 1.00), "candle_1": (0.60, 0.70)}],
    "L20": [{"jewellery_box": (0.45, 0.80), "watch": (0.825, 0.45)},
            {"jewellery_box": (0.424, 0.55)}],
    # 6: the kept object moved off its side, the moved one not there
    "L21": [{"knife_1": (0.98, 0.452), "spoon_1": (0.84, 0.413)},
            {"knife_1": (0.60, 0.452)}],
    "L22": [{"mouse": (0.65, 0.364), "mug": (0.30, 0.753)},
            {"mouse": (0.50, 1.00)}],
    "L23": [{"vase": (2.60, 1.00), "candle_2": (0.90, 0.70)},
            {"vase": (1.90, 1.50)}],
    "L24": [{"jewellery_box": (0.474, 0.315), "hairbrush": (0.10, 0.376),
             "watch": (0.825, 0.80)},
            {"hairbrush": (0.10, 0.95)}],
    # 7: one left off, the order swapped, both at one end, not side by side
    "L25": [{"fork_1": (1.54, 0.364), "spoon_1": (1.41, 0.364)},
            {"fork_1": (1.41, 0.364)}],
    "L26": [{"lamp": (1.12, 0.905), "mug": (1.40, 0.905)},
            {"lamp": (1.12, 0.905)}],
    "L27": [{"vase": (1.50, 0.45), "candle_1": (1.20, 0.47),
             "keys": (1.25, 0.12), "remote_controller": (1.75, 0.15)}],
    "L28": [{"watch": (0.35, 0.315)},
            {"watch": (0.30, 0.25), "lipstick": (0.60, 0.45)}],
    # 8: one gap a little short
    "L29": [{"glass_1": (2.30, 0.26)}],
    "L30": [{"mug": (2.728, 1.05)}],
    "L31": [{"vase": (1.529, 1.65)}, {"vase": (2.30, 1.10)}],
    "L32": [{"palette": (1.25, 0.474)}, {"lipstick": (1.00, 0.90)}],
}

# Other ways the wish allows: each must PASS.
OTHER_WAY = {
    "L3": {**_all_at(MAGS[:2], (0.27, 0.60)), **_all_at(MAGS[2:], (0.27, 1.40))},
    "L17": {"serving_plate_1": (0.20, 0.364)},
    "L23": {"vase": (2.60, 1.00), "candle_1": (1.875, 1.082),
            "candle_2": (1.212, 1.066)},
    "L26": {"mug": (1.13, 0.905), "lamp": (1.87, 0.905)},
    "L28": {"lipstick": (0.30, 0.315), "watch": (0.45, 0.315)},
}

# STRICT: the minimum distances at the 1.4 m reading, which the MET layout
# keeps.
STRICT = {rid: cm for rid in ("L29", "L30", "L31", "L32")}

# Kind 6: the kept object's part holds in the default (a stay clause): the
# default with only the moved object put where MET puts it passes.
STAY = {"L21": {"knife_1": (0.98, 0.452)}, "L22": {"mouse": (0.65, 0.364)},
        "L23": {"vase": (2.60, 1.00)},
        "L24": {"jewellery_box": (0.474, 0.315), "hairbrush": (0.10, 0.376)}}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "L1": "so that it touches the right-hand edge of the table",
    "L2": "with its right side flush with the desk's edge",
    "L3": "so it sits right against the table's left edge",
    "L4": "such that its front side is touching the front edge of the table",
    "L5": "roughly a third of the way from my edge to the far edge",
    "L6": "about a quarter of the way back from the front. reckon the mug "
          "could live on it, hard against that edge",
    "L7": "vase sit at the back edge, about a third of the way along from "
          "the right end",
    "L8": "to the front edge pls, about 3 quarters of the way along from the "
          "left",
    "L9": "about 30 cm back from the middle of my plate",
    "L10": "about 35 cm to the left of the middle of the desk",
    "L11": "a hands width left of the middle of the tray",
    "L12": "roughly 8 inches left of the big mirror's middle",
    "L13": "nothing on the table should sit further right than the spoon",
    "L14": "nothing further forward than it",
    "L15": "nothing further left than them",
    "L16": "nothing on the table should be further back than the watch",
    "L17": "keep the table to the left of my plate completely clear",
    "L18": "the desk in front of the lamp kept empty",
    "L19": "keep the table behind the tray empty",
    "L20": "keep the space to the left of the palette free",
    "L21": "the spoon can stay where it is, on the right",
    "L22": "the mug can stay over on the right-hand side",
    "L23": "the candles can stay put, one either side of the middle",
    "L24": "the watch may remain on the box's right",
    "L25": "the fork and spoon on the plate itself, side by side",
    "L26": "the lamp stand on one end of the laptop and my mug on the other "
           "end",
    "L27": "the vase and both candles on the tray",
    "L28": "watch and lipstick i want both sitting on it, next to each other",
    "L29": "at least 15 cm of bare table all round the glass",
    "L30": "the mug stays at least a foot from the keyboard and a foot from "
           "the mouse",
    "L31": "keep the vase at least 20 cm away from each candle",
    "L32": "no closer than a hand's width to the lipstick or the makeup brush",
}

# Words that mark each kind's phrase (the phrase must match all of a kind's).
MARKERS = {
    1: [r"\b(touch(es|ing)?|flush with|right against|hard against|pressed "
        r"(to|against))\b",
        r"\b(so that it|so it|such that its|with its|until it)\b",
        r"\bedge\b"],
    2: [r"\b(halfway|midway|a third|two thirds|a quarter|three quarters|3 "
        r"quarters)\b", r"\bof the way\b"],
    3: [r"(\b\d+ ?(cm|inches)|\ba hand'?s width)\b",
        r"\b(left|right|back|behind|in front) (of|from)\b",
        r"\b(middle|centre|center)\b"],
    4: [r"\bnothing\b.*\bfurther (right|left|forward|back)\b"],
    5: [r"\b(in front of|behind|to the left of|to the right of)\b",
        r"\b(clear|empty|free)\b"],
    6: [r"\b(can stay|may stay|may remain|can remain)\b"],
    7: [r"\b(on the (tray|plate)|on it|on one end of)\b"],
    8: [r"\b(at least|no closer than)\b",
        r"(\b\d+ ?cm|\ba foot|\ba hand'?s width)\b"],
}

# Footprints allowed to overlap in a hand-made layout (things laid on
# others: the default stacks and this set's holders).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("fork", "serving_plate"),
          ("spoon", "serving_plate"), ("lamp", "laptop"), ("mug", "laptop"),
          ("vase", "tray"), ("candle", "tray"), ("watch", "jewellery_box"),
          ("lipstick", "jewellery_box")}


def _without(objs, *gone):
    return [o for o in objs if o not in gone]


# Layouts missing an object the check needs (id, default key, objects).
MISSING = [
    ("L1", "dining_one", _without(DINING_ONE, "glass_1")),
    ("L3", "coffee", _without(COFFEE, "magazine_3")),
    ("L9", "dining_one", _without(DINING_ONE, "serving_plate_1")),
    ("L11", "coffee", _without(COFFEE, "tray")),
    ("L13", "dining_one", _without(DINING_ONE, "glass_1")),
    ("L15", "coffee", _without(COFFEE, "magazine_1")),
    ("L17", "dining_one", _without(DINING_ONE, "napkin_1")),
    ("L19", "coffee", _without(COFFEE, "candle_2")),
    ("L21", "dining_one", _without(DINING_ONE, "spoon_1")),
    ("L23", "coffee", _without(COFFEE, "candle_1")),
    ("L24", "dressing", _without(DRESSING, "watch")),
    ("L26", "study", _without(STUDY, "laptop")),
    ("L27", "coffee", _without(COFFEE, "candle_2")),
    ("L29", "dining_one", _without(DINING_ONE, "knife_1")),
    ("L31", "coffee", _without(COFFEE, "candle_1")),
    ("L32", "dressing", _without(DRESSING, "makeup_brush")),
]

ORDER = ["dining", "study", "coffee", "dressing"]
N_KINDS = 8
OTHER_SETS = ("heldout9", "kinds11")
RUN = 5  # no run of this many words shared with another set
# Stock place words: a shared run made only of these is not a repeat.
STOCK = {"the", "a", "of", "to", "on", "in", "at", "by", "from", "and",
         "left", "right", "front", "back", "far", "edge", "end", "side",
         "middle", "centre", "center", "table", "desk", "hand", "way",
         "it", "its", "of", "my", "half", "corner", "right-hand",
         "left-hand"}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"L{i}" for i in range(1, 4 * N_KINDS + 1)]:
        problems.append(f"ids are not L1..L{4 * N_KINDS} in order")
    if sorted(FAMILIES) != sorted(ORDER):
        problems.append(f"families {sorted(FAMILIES)}, not {sorted(ORDER)}")
    for fam in ORDER:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    if sorted(KIND_NAMES) != list(range(1, N_KINDS + 1)):
        problems.append(f"KIND_NAMES is not kinds 1..{N_KINDS}")
    ks = [KINDS.get(r[0]) for r in R]
    if ks != sorted(ks, key=lambda k: (k is None, k or 0)):
        problems.append("kinds not in id order")
    for k in KIND_NAMES:
        n = sum(1 for v in KINDS.values() if v == k)
        if n != 4:
            problems.append(f"kind {k}: {n} requests, not 4")
        fams = {r[1] for r in R if KINDS.get(r[0]) == k}
        if fams != set(ORDER):
            problems.append(f"kind {k}: on {sorted(fams)}, not all four")
    texts = [r[2].lower() for r in R]
    if len(set(texts)) != len(texts):
        problems.append("duplicate instructions")
    tables = {"KINDS": KINDS, "TIES": TIES, "WARN_ABOUT": WARN_ABOUT,
              "CHECKS": CHECKS, "MET": MET, "NEAR_MISS": NEAR_MISS,
              "PHRASES": PHRASES, "MEASURES": MEASURES}
    for rid, fam, text, objects in R:
        low = text.lower()
        known = DEFAULTS[default_key(fam, objects)][1]
        if sorted(objects) != sorted(known):
            problems.append(f"{rid}: objects are not the default set")
        if fam == "dining" and objects != DINING_ONE:
            problems.append(f"{rid}: dining objects not DINING_ONE")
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
            if phrase not in low:
                problems.append(f"{rid}: phrase {phrase!r} not in the text")
            for m in MARKERS.get(k, ()):
                if not re.search(m, phrase):
                    problems.append(f"{rid}: phrase {phrase!r} lacks the "
                                    f"kind-{k} marker {m!r}")
        if k == 8 and rid not in STRICT:
            problems.append(f"{rid}: a minimum distance without STRICT")
        if k == 6 and rid not in STAY:
            problems.append(f"{rid}: a stay clause without STAY")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words != words.lower():
                problems.append(f"{rid}: warn words {words!r} not lower case")
            if words not in low:
                problems.append(f"{rid}: warn words {words!r} not in text")
    for rid in TURNED:
        problems.append(f"{rid}: TURNED (no request turns off the square)")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(KINDS)
             | set(MET) | set(NEAR_MISS) | set(PHRASES) | set(STRICT)
             | set(OTHER_WAY) | set(TURNED) | set(MEASURES) | set(MINDIST)
             | set(STAY)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    if set(MINDIST) != set(STRICT):
        problems.append("MINDIST and STRICT differ")
    return problems


def _words(text):
    return re.findall(r"[a-z0-9]+(?:['-][a-z]+)*", text.lower())


def _runs(text, n=RUN):
    w = _words(text)
    return {tuple(w[i:i + n]) for i in range(len(w) - n + 1)}


def _norm(text):
    return " ".join(_words(text))


def repeats():
    """No instruction equal to, or sharing a RUN-word run (other than one of
    stock place words only) with, one of the other sets' (loaded from their
    requests.py; their texts are not printed)."""
    problems = []
    theirs = {}
    for name in OTHER_SETS:
        path = None
        for d in (os.path.join(HERE, ".."), SHARED):
            p = os.path.join(d, name, "requests.py")
            if os.path.exists(p):
                path = p
                break
        if path is None:
            problems.append(f"repeats: {name}/requests.py not found")
            continue
        try:
            mod = runner.load(os.path.dirname(path), f"_other_{name}",
                              "requests.py")
        except Exception as e:  # noqa: BLE001
            problems.append(f"repeats: {name}/requests.py did not load "
                            f"({type(e).__name__})")
            continue
        texts = [r[2] for r in getattr(mod, "R", ())
                 if len(r) > 2 and isinstance(r[2], str)]
        if not texts:
            problems.append(f"repeats: {name} has no instructions in R")
        theirs[name] = texts
    n_theirs = sum(len(v) for v in theirs.values())
    stock_runs = 0
    for rid, _fam, text, _objs in R:
        mine_n, mine_r = _norm(text), _runs(text)
        for name, texts in theirs.items():
            for t in texts:
                if _norm(t) == mine_n:
                    problems.append(f"{rid}: repeats an instruction of {name}")
                shared = mine_r & _runs(t)
                stock = {r for r in shared if set(r) <= STOCK}
                stock_runs += len(stock)
                shared -= stock
                if shared:
                    run = " ".join(sorted(shared)[0])
                    problems.append(f"{rid}: shares a {RUN}-word run with "
                                    f"{name} (my words: {run!r})")
    bad = {p.split(":")[0] for p in problems if p.startswith("L")}
    print(f"repeats: {len(R) - len(bad)}/{len(R)} requests repeat none of "
          f"{n_theirs} instructions of {', '.join(theirs)} "
          f"(no {RUN}-word run shared; {stock_runs} runs of stock place "
          "words only)")
    return problems


def near_misses():
    """Every near miss fails (and is feasible); every other way passes (and
    is feasible)."""
    problems = []
    req = {r[0]: r for r in R}
    cases = ([(rid, m, False, f"near miss {i + 1}")
              for rid, ms in NEAR_MISS.items() for i, m in enumerate(ms)]
             + [(rid, m, True, "other way") for rid, m in OTHER_WAY.items()]
             + [(rid, m, True, "stay (kept part holds in the default)")
                for rid, m in STAY.items()])
    for rid, moves, want, label in cases:
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects, moves))
        ok, m = CHECKS[rid][1](s)
        clash = feasible(s, objects)
        good = ok == want and not clash
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} {label}: check={ok} "
              f"(want {want})")
        if not good:
            problems.append(f"{rid}: {label} layout gives {ok} or clashes "
                            f"({m}; {clash})")
    n_near = sum(len(v) for v in NEAR_MISS.values())
    print(f"near misses: {n_near} cases, other ways: {len(OTHER_WAY)}, "
          f"stay clauses: {len(STAY)}")
    return problems


def strict():
    """The MET layout keeps each minimum distance at the 1.4 m reading."""
    problems = []
    req = {r[0]: r for r in R}
    for rid, reading in STRICT.items():
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects, MET[rid]))
        v = MINDIST[rid](s, reading)
        good = v >= -1e-9
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} strict (1.4 m): "
              f"least gap less the distance {v:.3f}")
        if not good:
            problems.append(f"{rid}: the distance is missed by {-v:.3f} at "
                            "1.4 m in the hand-made layout")
    return problems


def margins():
    """The default fails by a clear margin: each bounded number is on the
    wrong side of its bound by 0.1 (~4.7 cm) or more in the default."""
    problems = []
    req = {r[0]: r for r in R}
    n = 0
    for rid, ms in MEASURES.items():
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects))
        for fn, way, bound, label in ms:
            n += 1
            v = fn(s)
            wrong = (bound - v) if way == "min" else (v - bound)
            if wrong < 0.1:
                problems.append(f"{rid}: the default misses the bound "
                                f"({label}) by only {wrong:.3f}")
    print(f"margins: {n - len(problems)}/{n} bounded numbers "
          f"({len(MEASURES)} requests) missed by the default by 0.1 or more")
    return problems


def take_one_away():
    """Every check on every hand-made layout with one object taken away gives
    a verdict (a bool and words) and never raises; where it says an object
    is missing, the verdict is False."""
    problems = []
    n = 0
    for rid, fam, _text, objects in R:
        fn = CHECKS[rid][1]
        for moves in [MET[rid]] + NEAR_MISS[rid] + (
                [OTHER_WAY[rid]] if rid in OTHER_WAY else []):
            for gone in objects:
                objs = [o for o in objects if o != gone]
                s = S(layout(default_key(fam, objects), objs, moves))
                n += 1
                try:
                    ok, m = fn(s)
                except Exception as e:  # noqa: BLE001
                    problems.append(f"{rid}: without {gone} the check "
                                    f"raised {e!r}")
                    continue
                if not isinstance(ok, bool) or not isinstance(m, str):
                    problems.append(f"{rid}: without {gone}: {ok!r}, {m!r}")
                elif "missing" in m and ok:
                    problems.append(f"{rid}: without {gone} passes though "
                                    "missing")
    print(f"take one away: {n} layouts judged, {len(problems)} problems")
    return problems


def run_faults():
    """check.py: every MET layout passes through its wrapped check with no
    fault (nothing askew: no request turns anything); a thing left at 20
    degrees and a non-zero exit are faults."""
    if not os.path.exists(os.path.join(SHARED, "defaults", "check.py")):
        print("faults: no defaults/check.py beside, not tested")
        return []
    cmod = _load("kinds12_check", "check.py")
    problems = []
    for rid, fam, _text, objects in R:
        s = cmod.DEFAULTS_L(layout(default_key(fam, objects), objects, MET[rid]))
        ok, _m = cmod.CHECKS[rid][1](s)
        why = cmod.faults(0, s)
        if not ok or why or getattr(s, "rid", None) != rid:
            problems.append(f"{rid}: through check.py: {ok}, faults {why}")
    s = cmod.DEFAULTS_L(layout("study", STUDY,
                               {"mouse": (0.65, 0.364, RAD(20))}))
    s.rid = "L22"
    if not any("mouse" in w for w in cmod.faults(0, s)):
        problems.append("faults for L22 do not catch a mouse at 20 degrees")
    if not cmod.faults(3, s) or "exit 3" not in cmod.faults(3, s)[0]:
        problems.append("faults do not catch a non-zero exit")
    print(f"faults: {'ok' if not problems else 'FAIL'} (every MET layout "
          "passes through check.py unfaulted, 20 degrees is askew)")
    return problems


def main():
    print(f"shared helpers from {SHARED}")
    problems = (well_formed() + repeats() + near_misses() + strict()
                + margins() + take_one_away() + run_faults())
    fams = {f: sum(r[1] == f for r in R) for f in ORDER}
    print("per family:", fams)
    return selftest(R, CHECKS, MET, S, feasible, problems, MISSING, TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)


if __name__ == "__main__":
    sys.exit(main())
