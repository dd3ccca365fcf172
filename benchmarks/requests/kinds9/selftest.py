"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand (``MET``) must PASS it, with nothing off
the table and no overlap that is not an intended stack (``STACKS``).  For
every request one or more NEAR MISSES (``NEAR_MISS``: feasible, the wish met
but for one part: the distance a little off, one member of the group left
behind, the pile not piled or not at its place, the side right but not level
or too far, the line out of order or not one column, one thing left in the
zone, the relation half met, the thing off but not beside, the turn 15 or 45
degrees off or the pile split) must FAIL, so every part of the wish is
checked; where the wish allows either way (any order, which one on top, a
quarter turn either way) the other way (``OTHER_WAY``) must PASS too.

``STRICT``: every stated length is physically possible at the 1.4 m reading
of the table (1 unit = 46.7 cm): the MET layout meets it at that reading
("about X" within 25 % of it), not only at the checks' tolerance.

Also checks that the set is well formed: 32 ids G1-G32 in order, kinds 1-9
in id order with 3 to 5 requests each (kind 1, the
measures, has five: object, object, edge, space between, the speaker), every kind on at least two families
and every family on at least 7 requests, the objects exactly a default set
(dining: DINING_ONE, or DINING_TWO exactly where two people sit: G7, G10),
every id in KINDS / TIES / WARN_ABOUT / CHECKS / MET / NEAR_MISS / PHRASES,
each request's kind phrase (``PHRASES``) verbatim in it with its kind's
marker words (kind 1: a rough or body measure), the warning words quoted
verbatim (lower case), no duplicate instructions; that a layout missing an
object fails rather than raises (``MISSING``, and every check on every
hand-made layout with any one object taken away returns a verdict without
raising, never passing while saying an object is missing); and, where the
shared defaults/check.py is there, that check.py's faults let the quarter
turns pass and catch a thing left askew.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds9 sits there), else from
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
    sys.exit("kinds9: no runner.py / family_defaults.py beside this folder, "
             "in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds9_requests", "requests.py")
_checks = _load("kinds9_checks", "checks.py")
CHECKS, MEASURES, cm = _checks.CHECKS, _checks.MEASURES, _checks.cm
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES
TURNED = _req.TURNED

PI = math.pi
RAD = math.radians

S = runner.Layout  # the layout class the runner gives the checks

from family_defaults import (COFFEE, DEFAULTS, DINING_ONE, DINING_TWO,  # noqa: E402
                             DRESSING, STUDY, default_key, layout,
                             layout_problems, selftest)

MAGS = ("magazine_1", "magazine_2", "magazine_3", "magazine_4")
SKIN_RIGHT = {"moisturiser": (2.20, 0.30), "cleanser": (2.45, 0.30),
              "serum": (2.20, 0.60)}
SETTING_LEFT = {"serving_plate_1": (0.50, 0.364), "napkin_1": (0.17, 0.45),
                "fork_1": (0.17, 0.45), "knife_1": (0.75, 0.45),
                "spoon_1": (0.87, 0.41), "glass_1": (0.80, 0.80)}
CUTLERY_MIDDLE = {"fork_1": (1.25, 1.0), "fork_2": (1.35, 1.0),
                  "knife_1": (1.45, 1.0), "knife_2": (1.55, 1.0),
                  "spoon_1": (1.65, 1.0), "spoon_2": (1.75, 1.0)}
LEFT_HALF = {"serving_plate_1": (1.00, 0.364), "napkin_1": (0.65, 0.45),
             "fork_1": (0.65, 0.45), "knife_1": (1.25, 0.45),
             "spoon_1": (1.37, 0.43), "glass_1": (1.35, 0.90)}
FRONT_HALF = {"keyboard": (1.526, 0.20), "laptop": (1.504, 0.705),
              "lamp": (2.60, 0.80), "mug": (0.40, 0.50)}
OFF_CRACK = {"mirror": (0.98, 1.33), "moisturiser": (0.25, 0.80),
             "cleanser": (0.55, 0.80), "serum": (0.80, 0.80),
             "palette": (1.20, 0.474)}

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: a distance in a body or rough measure
    "G1": {"glass_1": (1.476, 0.70)},
    "G2": {"mouse": (2.62, 0.30)},
    "G3": {"monitor": (1.498, 1.62), "lamp": (2.40, 1.20)},
    "G4": {"lipstick": (1.50, 0.709)},
    "G5": {"perfume_small": (1.10, 0.15)},
    # 2: a named group to a place
    "G6": SETTING_LEFT,
    "G7": CUTLERY_MIDDLE,
    "G8": {"tray": (2.50, 1.60), "keys": (2.35, 1.60),
           "remote_controller": (2.65, 1.60)},
    "G9": SKIN_RIGHT,
    # 3: gathered into one pile at a place
    "G10": {"serving_plate_1": (0.50, 1.00), "serving_plate_2": (0.50, 1.00)},
    "G11": {"keys": (0.40, 0.30), "remote_controller": (0.40, 0.30)},
    "G12": {"palette": (0.424, 0.315)},
    # 4: a possessive side
    "G13": {"mug": (2.25, 1.40)},
    "G14": {"keys": (1.10, 1.50)},
    "G15": {"knife_1": (0.98, 0.454)},
    # 5: a line
    "G16": {"knife_1": (1.85, 0.30), "spoon_1": (1.85, 0.78),
            "glass_1": (1.85, 1.15)},
    "G17": {"mouse": (2.90, 0.30), "mug": (2.85, 0.75),
            "lamp": (2.87, 1.35)},
    "G18": {"candle_1": (2.50, 0.35), "vase": (2.50, 0.75),
            "candle_2": (2.50, 1.15)},
    "G19": {"serum": (0.35, 0.62), "cleanser": (0.35, 0.85),
            "moisturiser": (0.35, 1.20)},
    # 6: a keep-out zone
    "G20": LEFT_HALF,
    "G21": FRONT_HALF,
    "G22": {m: (2.50, 1.50) for m in MAGS},
    "G23": OFF_CRACK,
    # 7: conditional / hypothetical
    "G24": {"monitor": (1.90, 1.771), "laptop": (0.60, 1.50)},
    "G25": {"candle_1": (1.20, 1.60), "candle_2": (1.85, 1.60)},
    "G26": {"watch": (1.46, 1.00)},
    # 8: off what it sits on, beside it
    "G27": {"fork_1": (0.98, 0.45)},
    "G28": {"keys": (0.90, 0.30)},
    "G29": {"magazine_4": (1.30, 1.60)},
    # 9: a quarter turn
    "G30": {"laptop": (0.45, 1.00, PI / 2)},
    "G31": {m: (0.65, 1.60, PI / 2) for m in MAGS},
    "G32": {"palette": (1.406, 0.474, PI / 2)},
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check.
NEAR_MISS = {
    # 1: the distance a little off
    "G1": [{"glass_1": (1.476, 0.885)}],                 # gap 0.25
    "G2": [{"mouse": (2.45, 0.30)}],                     # gap 0.10
    "G3": [{"monitor": (1.498, 1.72), "lamp": (2.40, 1.20)},   # 0.08
           {"monitor": (1.498, 1.45), "lamp": (2.40, 1.00)}],  # 0.35
    "G4": [{"lipstick": (1.50, 0.90)},                   # gap 0.27
           {"lipstick": (1.50, 0.649)}],                 # gap 0.02
    "G5": [{"perfume_small": (2.20, 0.60)}],             # 0.84 from me
    # 2: one member left behind, or the place missed
    "G6": [{k: v for k, v in SETTING_LEFT.items() if k != "glass_1"}],
    "G7": [{k: v for k, v in CUTLERY_MIDDLE.items() if k != "spoon_2"}],
    "G8": [{"tray": (2.50, 1.60), "remote_controller": (2.65, 1.60)},
           {"tray": (2.00, 1.60), "keys": (1.85, 1.60),
            "remote_controller": (2.15, 1.60)}],
    "G9": [{k: v for k, v in SKIN_RIGHT.items() if k != "serum"}],
    # 3: not piled, or not at the place
    "G10": [{"serving_plate_1": (0.30, 0.80), "serving_plate_2": (0.30, 1.20)},
            {"serving_plate_1": (1.50, 1.00), "serving_plate_2": (1.50, 1.00)}],
    "G11": [{"keys": (0.40, 0.90), "remote_controller": (0.40, 0.90)},
            {"keys": (0.20, 0.20), "remote_controller": (0.55, 0.30)}],
    "G12": [{"palette": (0.674, 0.315), "watch": (1.00, 0.70)},  # half on
            {"palette": (0.424, 0.80), "jewellery_box": (0.424, 0.80)}],
    # 4: not level, or too far
    "G13": [{"mug": (2.25, 1.10)}, {"mug": (2.55, 1.40)}],
    "G14": [{"keys": (1.10, 1.75)}, {"keys": (1.36, 1.50)}],
    "G15": [{"knife_1": (0.70, 0.454)}, {"knife_1": (0.98, 0.85)}],
    # 5: out of order, or not one column / not along the edge
    "G16": [{"spoon_1": (1.85, 0.30), "knife_1": (1.85, 0.78),
             "glass_1": (1.85, 1.15)},
            {"knife_1": (1.85, 0.30), "spoon_1": (2.10, 0.78),
             "glass_1": (2.35, 1.15)}],
    "G17": [{"mouse": (2.90, 0.30), "mug": (2.85, 0.75)},
            {"mug": (2.85, 0.30), "mouse": (2.90, 0.75),
             "lamp": (2.87, 1.35)}],
    "G18": [{"candle_1": (2.50, 0.35), "vase": (2.50, 0.75),
             "candle_2": (2.75, 1.15)}],
    "G19": [{"cleanser": (0.35, 0.62), "serum": (0.35, 0.85),
             "moisturiser": (0.35, 1.20)}],
    # 6: one thing left in the zone
    "G20": [{k: v for k, v in LEFT_HALF.items() if k != "glass_1"}],
    "G21": [{k: v for k, v in FRONT_HALF.items() if k != "laptop"}],
    "G22": [{m: (2.50, 1.50) for m in MAGS[:3]}],
    "G23": [{**OFF_CRACK, "mirror": (1.20, 1.33)}],
    # 7: the relation half met
    "G24": [{"monitor": (1.90, 1.771), "laptop": (0.60, 0.905)}],
    "G25": [{"candle_1": (1.20, 1.60)}],
    "G26": [{"watch": (1.46, 0.75)}],
    # 8: off but not beside, or beside but still partly on
    "G27": [{"fork_1": (1.05, 0.45)}, {"fork_1": (0.98, 0.80)}],
    "G28": [{"keys": (1.50, 0.75)}, {"keys": (1.10, 0.30)}],
    "G29": [{"magazine_3": (1.30, 1.60), "magazine_4": (1.30, 1.60)},
            {"magazine_4": (0.65, 0.60)}],
    # 9: the turn off, or the pile split
    "G30": [{"laptop": (0.45, 0.95, RAD(75)), "keyboard": (1.65, 0.30),
             "mouse": (2.60, 0.30)}],
    "G31": [{**{m: (0.65, 1.60, PI / 2) for m in MAGS[:3]},
             "magazine_4": (0.65, 0.90, PI / 2)}],
    "G32": [{"palette": (1.30, 0.55, PI / 4)}],
}

# The other way round must pass as well.
OTHER_WAY = {
    "G10": {"serving_plate_1": (0.40, 0.80), "serving_plate_2": (0.45, 0.85)},
    "G12": {"palette": (0.30, 0.20), "jewellery_box": (0.30, 0.20)},
    "G18": {"vase": (2.50, 0.35), "candle_1": (2.50, 1.15),
            "candle_2": (2.50, 0.75)},
    "G30": {"laptop": (0.45, 1.00, -PI / 2)},
    "G32": {"palette": (1.406, 0.474, -PI / 2)},
}

HAND, FINGER, FOOT = _checks.HAND_CM, _checks.FINGER_CM, _checks.FOOT_CM
# STRICT: the stated length at the 1.4 m reading (cm x 3/140), which the MET
# layout meets: ("min" | "max" | "about", length in table units).
STRICT = {
    "G1": ("max", cm(HAND)),
    "G2": ("min", cm(HAND)),
    "G3": ("about", cm(HAND)),
    "G4": ("about", cm(2 * FINGER)),
    "G5": ("max", cm(FOOT)),
}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "G1": "glass within a palm of my plate",
    "G2": "at least a hand's width away from the keyboard",
    "G3": "about a hand's breadth between the monitor and the back edge",
    "G4": "about two finger of space between lipstick and the palette",
    "G5": "no more than a foot from where i sit",
    "G6": "my whole place setting go down the left end of the table",
    "G7": "all the cutlery in the middle of the table, every knife fork and "
          "spoon",
    "G8": "shift the tray along with all the things kept on it to the back "
          "right corner",
    "G9": "all my skincare down the right end",
    "G10": "pile both plates up together at the left end",
    "G11": "keys n remote in one pile in the front left corner",
    "G12": "pop the palette on top of the jewellery box, so the two make one "
           "stack in the front left corner",
    "G13": "the mug go on the lamp's right, same distance back as the lamp",
    "G14": "the keys on the magazines' right-hand side, level with the pile",
    "G15": "the knife go to the fork's left, right alongside it",
    "G16": "knife spoon n glass one behind the other going away from me",
    "G17": "the mouse, the mug and the lamp lined up along the right-hand "
           "edge of the desk: mouse nearest me, then the mug, then the lamp",
    "G18": "make a line running from the front to the back of the table "
           "instead of across it",
    "G19": "in a line from front to back, each one behind the one before, "
           "the serum nearest me",
    "G20": "keep the right half of the table clear",
    "G21": "nothing on the back half of the desk except the monitor",
    "G22": "the left third of the table be kept completely empty",
    "G23": "could everything be kept off that crack",
    "G24": "if the laptop sat to the left of the monitor rather than in "
           "front of it",
    "G25": "it'd be great if both candles were at the back",
    "G26": "i wish the watch lived right in front of the mirror",
    "G27": "take the fork off the napkin n put it just left of the napkin",
    "G28": "the keys come off the tray and sit just to the left of it",
    "G29": "take one magazine off the pile and lay it on the pile's right",
    "G30": "given a quarter turn, so its long side runs front to back",
    "G31": "turn the magazine pile a quarter turn so the long side of the "
           "mags goes left to right",
    "G32": "turn the palette sideways, so its long side goes from front to "
           "back",
}

# Words that mark each kind's phrase (the phrase must match).
MARKERS = {
    1: r"\b(palm|hand'?s?|fingers?|foot|feet|inch(es)?|cm)\b",
    2: r"\b(whole|all|every|the lot|along with)\b",
    3: r"\b(pile|stack|heap)\b",
    4: r"\w('s|s')\s+(right|left)\b",
    5: r"\b(line|lined up|one behind the other|front to (the )?back)\b",
    6: r"\b(clear|empty|free|nothing|off)\b.*|"
       r"\b(half|third|strip|crack|line)\b",
    7: r"^(if|it'd be|it would be|i wish|i'd love)\b",
    8: r"\boff the\b.*\b(left|right|beside|next to)\b",
    9: r"\b(turn|turned|sideways|rotate)\b.*\blong side\b|"
       r"\blong side\b.*\b(turn|turned|sideways)\b",
}
ZONE = r"\b(half|third|strip|crack|line|edge|side)\b"

# Footprints allowed to overlap in a hand-made layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("serving_plate", "serving_plate"),
          ("keys", "remote_controller"), ("palette", "jewellery_box")}


def _without(objs, *gone):
    return [o for o in objs if o not in gone]


# Layouts missing an object the check needs (id, default key, objects).
MISSING = [
    ("G1", "dining_one", _without(DINING_ONE, "glass_1")),
    ("G7", "dining_two", _without(DINING_TWO, "spoon_2")),
    ("G8", "coffee", _without(COFFEE, "keys")),
    ("G13", "study", _without(STUDY, "lamp")),
    ("G14", "coffee", _without(COFFEE, "magazine_1")),
    ("G22", "coffee", _without(COFFEE, "magazine_4")),
    ("G23", "dressing", _without(DRESSING, "hairbrush")),
    ("G29", "coffee", _without(COFFEE, "magazine_2")),
    ("G31", "coffee", _without(COFFEE, "magazine_3")),
    ("G5", "dressing", _without(DRESSING, "perfume_small")),
]

ORDER = ["dining", "study", "coffee", "dressing"]
TWO_DINERS = ("G7", "G10")


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"G{i}" for i in range(1, 33)]:
        problems.append("ids are not G1..G32 in order")
    if sorted(FAMILIES) != sorted(ORDER):
        problems.append(f"families {sorted(FAMILIES)}, not {sorted(ORDER)}")
    for fam in ORDER:
        n = sum(1 for r in R if r[1] == fam)
        if n < 7:
            problems.append(f"{fam}: {n} requests, fewer than 7")
    if sorted(KIND_NAMES) != list(range(1, 10)):
        problems.append("KIND_NAMES is not kinds 1..9")
    ks = [KINDS.get(r[0]) for r in R]
    if ks != sorted(ks, key=lambda k: (k is None, k or 0)):
        problems.append("kinds not in id order")
    for k in KIND_NAMES:
        n = sum(1 for v in KINDS.values() if v == k)
        if n not in (3, 4, 5):
            problems.append(f"kind {k}: {n} requests, not 3 to 5")
        fams = {r[1] for r in R if KINDS.get(r[0]) == k}
        if len(fams) < 2:
            problems.append(f"kind {k}: on {len(fams)} family")
    texts = [r[2].lower() for r in R]
    if len(set(texts)) != len(texts):
        problems.append("duplicate instructions")
    tables = {"KINDS": KINDS, "TIES": TIES, "WARN_ABOUT": WARN_ABOUT,
              "CHECKS": CHECKS, "MET": MET, "NEAR_MISS": NEAR_MISS,
              "PHRASES": PHRASES}
    for rid, fam, text, objects in R:
        low = text.lower()
        known = DEFAULTS[default_key(fam, objects)][1]
        if sorted(objects) != sorted(known):
            problems.append(f"{rid}: objects are not the default set")
        if fam == "dining" and objects not in (DINING_ONE, DINING_TWO):
            problems.append(f"{rid}: dining objects neither DINING_ONE nor "
                            "DINING_TWO")
        if fam == "dining" and (objects == DINING_TWO) != (rid in TWO_DINERS):
            problems.append(f"{rid}: DINING_TWO exactly where two sit "
                            f"({', '.join(TWO_DINERS)})")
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
            elif k in MARKERS and not re.search(MARKERS[k], phrase):
                problems.append(f"{rid}: phrase {phrase!r} has no kind-{k} "
                                "marker words")
            if k == 6 and not re.search(ZONE, phrase):
                problems.append(f"{rid}: no strip, half or line named")
        if k == 1 and rid not in STRICT:
            problems.append(f"{rid}: a stated length without STRICT")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words != words.lower():
                problems.append(f"{rid}: warn words {words!r} not lower case")
            if words not in low:
                problems.append(f"{rid}: warn words {words!r} not in text")
    for rid in TURNED:
        if KINDS.get(rid) != 9:
            problems.append(f"{rid}: TURNED outside kind 9")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(KINDS)
             | set(MET) | set(NEAR_MISS) | set(PHRASES) | set(STRICT)
             | set(OTHER_WAY) | set(TURNED) | set(MEASURES)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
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
    """The MET layout meets each stated length at the 1.4 m reading."""
    problems = []
    req = {r[0]: r for r in R}
    for rid, (way, length) in STRICT.items():
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects, MET[rid]))
        v = MEASURES[rid](s)
        if way == "min":
            good, how = v >= length, f">= {length:.3f}"
        elif way == "max":
            good, how = v <= length, f"<= {length:.3f}"
        else:
            good = 0.75 * length <= v <= 1.25 * length
            how = f"in {0.75 * length:.3f}..{1.25 * length:.3f}"
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} strict (1.4 m): "
              f"{v:.3f} {how}")
        if not good:
            problems.append(f"{rid}: the stated length {length:.3f} not met "
                            f"at 1.4 m by the hand-made layout ({v:.3f})")
    return problems


def take_one_away():
    """Every check on every hand-made layout with one object taken away gives
    a verdict (a bool and words) and never raises; where it says an object
    is missing, the verdict is False."""
    problems = []
    n = 0
    for rid, fam, _text, objects in R:
        fn = CHECKS[rid][1]
        for moves in [MET[rid]] + NEAR_MISS[rid]:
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


def turned_faults():
    """check.py's faults: the quarter turns (G30-G32) are not askew; a thing
    left at 20 degrees is."""
    if not os.path.exists(os.path.join(SHARED, "defaults", "check.py")):
        print("faults: no defaults/check.py beside, not tested")
        return []
    cmod = _load("kinds9_check", "check.py")
    problems = []
    req = {r[0]: r for r in R}
    for rid in ("G30", "G31", "G32"):
        _rid, fam, _text, objects = req[rid]
        s = cmod.DEFAULTS_L(layout(default_key(fam, objects), objects, MET[rid]))
        wrapped = cmod.CHECKS[rid][1]
        ok, _m = wrapped(s)
        why = cmod.faults(0, s)
        if not ok or why or getattr(s, "rid", None) != rid:
            problems.append(f"{rid}: through check.py: {ok}, faults {why}")
    s = cmod.DEFAULTS_L(layout("dressing", DRESSING,
                               {"palette": (1.406, 0.474, RAD(20))}))
    s.rid = "G32"
    if not any("palette" in w for w in cmod.faults(0, s)):
        problems.append("faults for G32 do not catch a palette at 20 degrees")
    if not cmod.faults(3, s) or "exit 3" not in cmod.faults(3, s)[0]:
        problems.append("faults do not catch a non-zero exit")
    print(f"faults: {'ok' if not problems else 'FAIL'} (quarter turns pass, "
          "20 degrees is askew)")
    return problems


def main():
    print(f"shared helpers from {SHARED}")
    problems = (well_formed() + near_misses() + strict() + take_one_away()
                + turned_faults())
    return selftest(R, CHECKS, MET, S, feasible, problems, MISSING, TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)


if __name__ == "__main__":
    sys.exit(main())
