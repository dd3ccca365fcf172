"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand (``MET``) must PASS it, with nothing off
the table and no overlap that is not an intended stack (``STACKS``: things
laid on a holder).  For every request one or more NEAR MISSES
(``NEAR_MISS``: feasible, the wish met but for one part: one thing still a
little inside the kept region, a little short of the edge, not straight in
front, not quite level, on the wrong side, still on the holder, not next to
the other thing, the rest of the pile broken up or moved, the wrong half,
the order swapped, not enough over the holder, not turned, turned but in
the wrong place, the gap a little short or long, not quite touching) must
FAIL, so every part of the wish is checked; where the wish allows more than
one way (another magazine, the fork on the knife's other side, the napkin
either way round, the gap at the other reading) the other way
(``OTHER_WAY``) must PASS too.

``STRICT``: every region of a stated size (kind 1) is kept clear by the MET
layout at the 1.4 m reading of the table (1 unit = 46.7 cm, the larger
region), not only at the checks' 1.5 m reading.  ``margins``: for every
bounded number (``checks.MEASURES``: the deepest intrusion into a kept
region, edge distances and the halfway error, the level / flush errors, the
share over the old holder, the gap to the thing it should be next to, how
far short of behind / right of a thing, the share over the holder, the
order error, the width less the depth, the gap less or more than the bound)
the default is on the wrong side of the bound by 0.1 (~4.7 cm, or 10 points
of share) or more.  Parts the default already meets (the stay parts: still
straight in front, still on the right, kept in front of the mirror, still
on the tray, the study's and dressing's off-a-holder part, as those
families set nothing on a holder) are not bounded numbers; the default
fails each request by another part.

``repeats``: no instruction repeats one of heldout10's or kinds12's (their
requests.py, loaded, never printed), and none shares a run of 5 or more
words with one of theirs, save runs made only of stock place words
(``STOCK``).

Also checks that the set is well formed: 32 ids M1-M32 in order, kinds 1-8
in id order with 4 requests each and each kind on all four families, 8
requests per family, the objects exactly a family's default set (dining:
DINING_ONE: no request seats two), every id in KINDS / TIES / WARN_ABOUT /
CHECKS / MET / NEAR_MISS / PHRASES / MEASURES, each request's kind phrase
(``PHRASES``) verbatim in it with its kind's marker words, the warning words
quoted verbatim (lower case), no duplicate instructions; that a layout
missing an object fails rather than raises (``MISSING``; every check on
every hand-made layout with any one object taken away; every check on an
empty table); and, where the shared defaults/check.py is there, that
check.py passes every MET layout with no fault and catches a thing left
askew and a non-zero exit.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds13 sits there), else from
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
    sys.exit("kinds13: no runner.py / family_defaults.py beside this folder, "
             "in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds13_requests", "requests.py")
_checks = _load("kinds13_checks", "checks.py")
CHECKS, MEASURES, STRICT_REGION, cm = (_checks.CHECKS, _checks.MEASURES,
                                       _checks.STRICT_REGION, _checks.cm)
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES
TURNED = _req.TURNED

PI = math.pi
Q = PI / 2  # a quarter turn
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
    # 1: a region kept empty
    "M1": {"glass_1": (1.80, 0.85)},
    "M2": {"monitor": (1.498, 1.37), "laptop": (1.504, 0.868),
           "lamp": (2.50, 1.30)},
    "M3": {"vase": (1.529, 1.55), "candle_1": (1.05, 1.00),
           "candle_2": (1.95, 1.00)},
    "M4": {"hairbrush": (2.735, 0.95)},
    # 2: touching edges
    "M5": {"serving_plate_1": (1.476, 0.18)},
    "M6": {"lamp": (2.90, 1.85)},
    "M7": {"tray": (2.55, 1.00), "keys": (2.40, 0.90),
           "remote_controller": (2.75, 1.05)},
    "M8": {"jewellery_box": (0.25, 1.325), "moisturiser": (0.424, 0.315)},
    # 3: level / flush
    "M9": {"glass_1": (2.15, 0.454)},
    "M10": {"mug": (2.675, 0.327)},
    "M11": {"tray": (0.83, 0.314), "keys": (0.737, 0.227),
            "remote_controller": (0.947, 0.296)},
    "M12": {"makeup_brush": (1.744, 0.599)},
    # 4: off a holder
    "M13": {"fork_1": (1.88, 0.454), "spoon_1": (2.00, 0.413)},
    "M14": {"mug": (1.40, 1.385)},
    "M15": {"magazine_1": (2.25, 0.40)},
    "M16": {"watch": (1.406, 0.75)},
    # 5: on a holder
    "M17": {"knife_1": (1.60, 0.364)},
    "M18": {"mouse": (1.80, 0.905)},
    "M19": {"remote_controller": (0.65, 1.30)},
    "M20": {"perfume_small": (0.424, 0.21), "perfume_medium": (0.424, 0.40)},
    # 6: laid on a holder
    "M21": {"napkin_1": (1.476, 0.364)},
    "M22": {"keyboard": (1.504, 0.905)},
    "M23": {"magazine_1": (1.329, 0.37), "keys": (1.75, 0.45),
            "remote_controller": (1.78, 0.18)},
    "M24": {"makeup_brush": (1.406, 0.474, Q)},
    # 7: orientation
    "M25": {"spoon_1": (1.476, 0.62, Q)},
    "M26": {"lamp": (1.961, 1.45, Q)},
    "M27": {"remote_controller": (1.65, 0.30, Q)},
    "M28": {"palette": (1.406, 0.55, Q)},
    # 8: snug / a gap
    "M29": {"napkin_1": (0.75, 0.45), "fork_1": (0.74, 0.454)},
    "M30": {"mug": (1.20, 1.44)},
    "M31": {"keys": (1.30, 0.227), "remote_controller": (1.70, 0.296)},
    "M32": {"moisturiser": (0.839, 1.33), "serum": (0.355, 1.292)},
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check.
NEAR_MISS = {
    # 1: one thing still a little inside the region
    "M1": [{"glass_1": (2.05, 0.85)},
           {"glass_1": (1.80, 0.85), "spoon_1": (2.10, 0.413)}],
    "M2": [{"monitor": (1.498, 1.42), "lamp": (2.50, 1.30)}],
    "M3": [{"vase": (1.529, 1.55), "candle_2": (1.95, 1.00)},
           {"vase": (1.529, 1.28), "candle_1": (1.05, 1.00),
            "candle_2": (1.95, 1.00)}],
    "M4": [{"hairbrush": (2.735, 0.85)}],
    # 2: a little short of an edge, the place said missed
    "M5": [{"serving_plate_1": (1.476, 0.25)},
           {"serving_plate_1": (0.60, 0.18)}],
    "M6": [{"lamp": (2.90, 1.75)}, {"lamp": (2.70, 1.85)}],
    "M7": [{"tray": (2.55, 0.50), "keys": (2.40, 0.40),
            "remote_controller": (2.75, 0.55)},
           {"tray": (2.45, 1.00), "keys": (2.30, 0.90),
            "remote_controller": (2.65, 1.05)}],
    "M8": [{"jewellery_box": (0.32, 1.325), "moisturiser": (0.424, 0.315),
            "cleanser": (0.65, 1.248)},
           {"jewellery_box": (0.25, 1.20), "moisturiser": (0.424, 0.315)}],
    # 3: not quite level, the other part missed
    "M9": [{"glass_1": (2.15, 0.40)}, {"glass_1": (0.85, 0.454)}],
    "M10": [{"mug": (2.675, 0.40)}, {"mug": (0.60, 0.327)}],
    "M11": [{"tray": (0.90, 0.314), "keys": (0.807, 0.227),
             "remote_controller": (1.017, 0.296)},
            {"tray": (0.83, 0.314), "keys": (0.737, 0.227),
             "remote_controller": (0.947, 0.296),
             "magazine_4": (2.50, 1.60)}],
    "M12": [{"makeup_brush": (1.744, 0.55)},
            {"makeup_brush": (1.15, 0.599)}],
    # 4: still on the holder, not next to / behind the other thing
    "M13": [{"fork_1": (0.95, 0.454)}, {"fork_1": (2.45, 0.454)}],
    "M14": [{"mug": (0.70, 1.385)}, {"mug": (1.40, 1.00)}],
    "M15": [{"magazine_1": (2.25, 0.40), "magazine_3": (2.45, 1.50)},
            {"magazine_1": (2.30, 1.20)}],
    "M16": [{"watch": (1.66, 0.76)}, {"watch": (1.406, 0.95)}],
    # 5: the wrong half, not enough over the holder, the order swapped
    "M17": [{"knife_1": (1.35, 0.364)}, {"knife_1": (1.70, 0.364)}],
    "M18": [{"mouse": (1.20, 0.905)}, {"mouse": (2.00, 0.905)}],
    "M19": [{"remote_controller": (0.65, 1.70)},
            {"remote_controller": (0.95, 1.30)}],
    "M20": [{"perfume_small": (0.424, 0.40), "perfume_medium": (0.424, 0.21)},
            {"perfume_small": (0.30, 0.315),
             "perfume_medium": (0.55, 0.315)}],
    # 6: not enough over the holder, the rest of the pile broken or moved
    "M21": [{"napkin_1": (1.25, 0.364)}],
    "M22": [{"keyboard": (1.504, 0.62)}],
    "M23": [{"magazine_1": (1.329, 0.37), "keys": (1.75, 0.45),
             "remote_controller": (1.78, 0.18), "magazine_2": (2.50, 1.60)},
            {"magazine_1": (1.329, 0.37), "keys": (1.75, 0.45),
             "remote_controller": (1.78, 0.18),
             **_all_at(MAGS[1:], (2.45, 1.50))}],
    "M24": [{"makeup_brush": (1.406, 0.80, Q)}],
    # 7: turned but in the wrong place, in place but not turned
    "M25": [{"spoon_1": (1.476, 0.10, Q)}, {"spoon_1": (1.476, 0.80)}],
    "M26": [{"lamp": (0.30, 1.45, Q)}],
    "M27": [{"remote_controller": (2.20, 0.30, Q)}],
    "M28": [{"palette": (0.30, 0.75, Q)}],
    # 8: the gap a little short or long, not quite touching, the wrong side
    "M29": [{"napkin_1": (1.00, 0.45), "fork_1": (0.99, 0.454)},
            {"napkin_1": (0.60, 0.45), "fork_1": (0.59, 0.454)},
            {"napkin_1": (0.75, 1.00), "fork_1": (0.74, 1.004)}],
    "M30": [{"mug": (1.20, 1.40)}, {"mug": (2.38, 1.771)}],
    "M31": [{"keys": (1.40, 0.227)},
            {"keys": (1.80, 0.227), "remote_controller": (1.40, 0.296)}],
    "M32": [{"moisturiser": (0.78, 1.33), "serum": (0.355, 1.292),
             "cleanser": (0.20, 1.248)},
            {"moisturiser": (0.839, 1.00), "serum": (0.355, 1.292)}],
}

# Other ways the wish allows: each must PASS.
OTHER_WAY = {
    "M13": {"fork_1": (1.705, 0.454), "knife_1": (1.80, 0.452)},
    "M15": {"magazine_3": (2.25, 0.40)},
    "M21": {"napkin_1": (1.476, 0.364, Q)},
    "M23": {"magazine_4": (1.329, 0.37), "keys": (1.75, 0.45),
            "remote_controller": (1.78, 0.18)},
    "M29": {"napkin_1": (0.80, 0.45), "fork_1": (0.79, 0.454)},
    "M31": {"keys": (1.35, 0.227), "remote_controller": (1.70, 0.296)},
}

# STRICT: the regions of a stated size at the 1.4 m reading, which the MET
# layout keeps clear.
STRICT = {rid: cm for rid in ("M2", "M3", "M4")}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "M1": "leave that right-hand third completely bare",
    "M2": "keep a strip about 20cm deep along the back edge clear",
    "M3": "make sure nothing sits over that window",
    "M4": "leave a patch of about 30 cm by 30 cm in that corner empty",
    "M5": "bring my plate forward till its rim's touching the front edge",
    "M6": "put the lamp into the back right corner, touching both edges "
          "there",
    "M7": "so it's hard against the right-hand edge, roughly halfway back",
    "M8": "tight against both the back and the left edge",
    "M9": "its far side is level with the far edge of the plate",
    "M10": "the front edges of the two lined up",
    "M11": "its left end is flush with the left side of the magazine pile",
    "M12": "its near end is even with the front edge of the palette",
    "M13": "take it off the napkin and keep it right next to the knife",
    "M14": "dont ever park my mug on the laptop, nearly had a tea disaster "
           "last week. just put it on the desk right behind the laptop",
    "M15": "take it off the pile and put it just to the right of the tray",
    "M16": "the watch is not to sit on the box any more. please put it just "
           "behind the palette",
    "M17": "put the knife on the plate itself, on the right-hand half of it",
    "M18": "the mouse go on top of it, on the right-hand half",
    "M19": "remote goes on top of the magazine pile instead, on the front "
           "half of the pile",
    "M20": "the small and the medium perfume stand on it, with the medium "
           "one behind the small one",
    "M21": "the napkin folded and laid across his plate",
    "M22": "sit the keyboard on top of the laptop",
    "M23": "could it lie on the tray",
    "M24": "lay the make up brush on the palette",
    "M25": "the spoon should lie crosswise just past the far edge of my plate",
    "M26": "turn it so it runs left to right",
    "M27": "the remote lying crosswise on the tray",
    "M28": "swinging the palette round so it's longer front-to-back than "
           "side to side",
    "M29": "leave a gap of about 20 cm between the plate and the napkin",
    "M30": "tucked right up against the front of the monitor, touching it",
    "M31": "leave about 10 cm between the remote and the keys",
    "M32": "snug against the left end of the mirror, touching it",
}

# Words that mark each kind's phrase (the phrase must match all of a kind's).
MARKERS = {
    1: [r"\b(third|half|strip|patch|window|corner)\b",
        r"\b(bare|clear|empty|free|nothing)\b"],
    2: [r"\b(touching|touches|against|flush)\b", r"\bedges?\b"],
    3: [r"\b(level with|even with|flush with|lined up|line up|lines up)\b",
        r"\b(edges?|ends?|sides?)\b"],
    4: [r"\b(off|not|dont|don't)\b",
        r"\b(next to|behind|in front of|right of|left of|beside)\b"],
    5: [r"\bon\b", r"\b(half|behind|in front of)\b"],
    6: [r"\b(on|across)\b", r"\b(lay|laid|lie|lying|sit|rest)\b"],
    7: [r"\b(turn|swinging|crosswise|sideways|left to right|"
        r"front-to-back)\b"],
    8: [r"(\b\d+ ?cm\b.*\bbetween\b|\b(snug|right up against|touching)\b)"],
}

# Footprints allowed to overlap in a hand-made layout (things laid on
# others: the default stacks and this set's holders).
STACKS = {("fork", "napkin"), ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("knife", "serving_plate"),
          ("napkin", "serving_plate"), ("mouse", "laptop"),
          ("mug", "laptop"), ("keyboard", "laptop"),
          ("remote_controller", "magazine"), ("magazine", "tray"),
          ("perfume_small", "jewellery_box"),
          ("perfume_medium", "jewellery_box"), ("makeup_brush", "palette")}


def _without(objs, *gone):
    return [o for o in objs if o not in gone]


# Layouts missing an object the check needs (id, default key, objects).
MISSING = [
    ("M1", "dining_one", _without(DINING_ONE, "glass_1")),
    ("M2", "study", _without(STUDY, "mug")),
    ("M3", "coffee", _without(COFFEE, "magazine_2")),
    ("M5", "dining_one", _without(DINING_ONE, "serving_plate_1")),
    ("M11", "coffee", _without(COFFEE, "magazine_3")),
    ("M13", "dining_one", _without(DINING_ONE, "knife_1")),
    ("M14", "study", _without(STUDY, "monitor")),
    ("M15", "coffee", _without(COFFEE, "tray")),
    ("M19", "coffee", _without(COFFEE, "magazine_1")),
    ("M20", "dressing", _without(DRESSING, "perfume_medium")),
    ("M23", "coffee", _without(COFFEE, "magazine_4")),
    ("M28", "dressing", _without(DRESSING, "mirror")),
    ("M31", "coffee", _without(COFFEE, "tray")),
    ("M32", "dressing", _without(DRESSING, "moisturiser")),
]

ORDER = ["dining", "study", "coffee", "dressing"]
N_KINDS = 8
OTHER_SETS = ("heldout10", "kinds12")
RUN = 5  # no run of this many words shared with another set
# Stock place words: a shared run made only of these is not a repeat.
STOCK = {"the", "a", "of", "to", "on", "in", "at", "by", "from", "and",
         "left", "right", "front", "back", "far", "edge", "end", "side",
         "middle", "centre", "center", "table", "desk", "hand", "way",
         "it", "its", "my", "half", "corner", "right-hand", "left-hand"}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"M{i}" for i in range(1, 4 * N_KINDS + 1)]:
        problems.append(f"ids are not M1..M{4 * N_KINDS} in order")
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
             | set(OTHER_WAY) | set(TURNED) | set(MEASURES)
             | set(STRICT_REGION)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    if set(STRICT_REGION) != set(STRICT):
        problems.append("STRICT_REGION and STRICT differ")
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
    bad = {p.split(":")[0] for p in problems if p.startswith("M")}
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
             + [(rid, m, True, "other way") for rid, m in OTHER_WAY.items()])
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
    print(f"near misses: {n_near} cases, other ways: {len(OTHER_WAY)}")
    return problems


def strict():
    """The MET layout keeps each region of a stated size clear at the 1.4 m
    reading."""
    problems = []
    req = {r[0]: r for r in R}
    for rid, reading in STRICT.items():
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects, MET[rid]))
        v = STRICT_REGION[rid](s, reading)
        good = v <= 1e-9
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} strict (1.4 m): "
              f"deepest intrusion {v:.3f}")
        if not good:
            problems.append(f"{rid}: the region is entered by {v:.3f} at "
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
            if wrong < 0.1 - 1e-9:
                problems.append(f"{rid}: the default misses the bound "
                                f"({label}) by only {wrong:.3f}")
    print(f"margins: {n - len(problems)}/{n} bounded numbers "
          f"({len(MEASURES)} requests) missed by the default by 0.1 or more")
    return problems


def take_one_away():
    """Every check on every hand-made layout with one object taken away, and
    on an empty table, gives a verdict (a bool and words) and never raises;
    where it says an object is missing, the verdict is False; on the empty
    table every verdict is False."""
    problems = []
    n = 0
    for rid, fam, _text, objects in R:
        fn = CHECKS[rid][1]
        key = default_key(fam, objects)
        for moves in [MET[rid]] + NEAR_MISS[rid] + (
                [OTHER_WAY[rid]] if rid in OTHER_WAY else []):
            for gone in objects:
                objs = [o for o in objects if o != gone]
                s = S(layout(key, objs, moves))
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
        try:
            ok, m = fn(S(layout(key, [])))
            if ok is not False or "missing" not in m:
                problems.append(f"{rid}: on an empty table: {ok!r}, {m!r}")
        except Exception as e:  # noqa: BLE001
            problems.append(f"{rid}: on an empty table the check raised "
                            f"{e!r}")
    print(f"take one away: {n} layouts judged, and {len(R)} empty tables, "
          f"{len(problems)} problems")
    return problems


def run_faults():
    """check.py: every MET layout passes through its wrapped check with no
    fault (the quarter turns are square); a thing left at 20 degrees and a
    non-zero exit are faults."""
    if not os.path.exists(os.path.join(SHARED, "defaults", "check.py")):
        print("faults: no defaults/check.py beside, not tested")
        return []
    cmod = _load("kinds13_check", "check.py")
    problems = []
    for rid, fam, _text, objects in R:
        s = cmod.DEFAULTS_L(layout(default_key(fam, objects), objects,
                                   MET[rid]))
        ok, _m = cmod.CHECKS[rid][1](s)
        why = cmod.faults(0, s)
        if not ok or why or getattr(s, "rid", None) != rid:
            problems.append(f"{rid}: through check.py: {ok}, faults {why}")
    s = cmod.DEFAULTS_L(layout("study", STUDY,
                               {"mouse": (1.80, 0.905, RAD(20))}))
    s.rid = "M18"
    if not any("mouse" in w for w in cmod.faults(0, s)):
        problems.append("faults for M18 do not catch a mouse at 20 degrees")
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
