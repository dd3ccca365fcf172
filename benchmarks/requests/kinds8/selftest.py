"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand (``MET``) must PASS it, with nothing off
the table and no overlap that is not an intended stack.  For every request
one or more NEAR MISSES (``NEAR_MISS``: feasible, one part of the wish not
met: the sitter's plate moved but not his things, or his place laid at a
corner rather than the head; the margin a little short; the turn or the
direction off; two of the group at one end or in one corner; the clear area
a little small or in the wrong place; the wrong-sized one picked; the gap a
little long; the place met without the relation, or the relation without the
place) must FAIL, so every part of the wish is checked.  For kind 4's "either
way round" and kind 3's "a quarter turn either way", the other way
(``OTHER_WAY``) must PASS too.

``STRICT``: every stated length is physically possible at the 1.4 m reading
of the table (1 unit = 46.7 cm): the MET layout meets it at that reading, not
only at the checks' tolerance.

Also checks that the set is well formed: 32 ids J1-J32, 8 requests per
family, 4 per kind and one of each kind per family (in the order dining,
study, coffee, dressing, kind after kind), the objects exactly a default set
(dining: DINING_ONE or DINING_TWO, two diners where two people sit: J1, J13,
J17), every id in KINDS / TIES / WARN_ABOUT / CHECKS / MET / NEAR_MISS /
PHRASES, the warning words quoted verbatim (lower case) from the
instruction, each request's kind phrase (``PHRASES``) verbatim with its
kind's marker words; kind 1 names a sitter other than the speaker; kinds 2,
5 and 7 state a length in a unit (but J26's "almost touching"); kind 6's
phrase does not name the thing its size picks out (``PICKED``); that a
layout missing an object fails rather than raises (``MISSING``, and every
check on every hand-made layout with any one object taken away returns a
verdict without raising); and, where the shared defaults/check.py is there,
that check.py's faults let J10's keyboard be turned and nothing else.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds8 sits there), else from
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
    sys.exit("kinds8: no runner.py / family_defaults.py beside this folder, "
             "in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds8_requests", "requests.py")
_checks = _load("kinds8_checks", "checks.py")
CHECKS, MEASURES, cm = _checks.CHECKS, _checks.MEASURES, _checks.cm
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES
TURNED = _req.TURNED

PI = math.pi

S = runner.Layout  # the layout class the runner gives the checks

from family_defaults import (DEFAULTS, DINING_ONE, DINING_TWO, default_key,  # noqa: E402
                             layout, layout_problems, selftest)

MAGS = ("magazine_1", "magazine_2", "magazine_3", "magazine_4")
SETTING1 = ("serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1",
            "glass_1")
SETTING2 = ("serving_plate_2", "napkin_2", "fork_2", "knife_2", "spoon_2",
            "glass_2")


def shifted(key, names, dx=0.0, dy=0.0, fix=None):
    """The default poses of ``names`` moved by (dx, dy); ``fix`` overrides."""
    objs = DEFAULTS[key][1]
    out = {n: (objs[n][0][0] + dx, objs[n][0][1] + dy) for n in names}
    out.update(fix or {})
    return out


# J1: the guest's place laid at the head of the table, the left end's middle,
# facing along the table (+x): his left is +y, so the fork lies on the
# napkin above the plate, the knife and spoon below it.
HEAD_LEFT = {
    "serving_plate_2": (0.25, 1.00), "napkin_2": (0.25, 1.30, PI / 2),
    "fork_2": (0.25, 1.30, PI / 2), "knife_2": (0.25, 0.72, PI / 2),
    "spoon_2": (0.25, 0.60, PI / 2), "glass_2": (0.60, 0.60),
}
# J17: my setting pushed to the front edge, the guest's to the back.
ROOM_MIDDLE = {**shifted("dining_two", SETTING1, dy=-0.18,
                         fix={"glass_1": (2.149, 0.10)}),
               **shifted("dining_two", SETTING2, dy=0.08)}

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: someone else sits at an end or a side
    "J1": HEAD_LEFT,
    "J2": {"laptop": (2.45, 0.92), "mug": (0.40, 0.75)},
    "J3": {"remote_controller": (0.40, 0.80)},
    "J4": {"jewellery_box": (2.25, 0.35), "watch": (2.25, 0.70)},
    # 2: a margin in from every edge
    "J5": {"glass_1": (2.15, 0.60)},
    "J6": {"mug": (2.50, 0.75)},
    "J7": {"tray": (1.509, 0.64), "keys": (1.416, 0.55),
           "remote_controller": (1.626, 0.60), "vase": (1.529, 1.30)},
    "J8": {"mirror": (1.464, 1.17)},
    # 3: an orientation
    "J9": {"knife_1": (1.476, 0.70, PI / 2)},
    "J10": {"keyboard": (1.40, 0.45, math.radians(20)),
            "laptop": (1.00, 1.22)},
    "J11": {"tray": (1.509, 0.48, PI / 2), "keys": (1.509, 0.30),
            "remote_controller": (1.509, 0.65), "vase": (1.529, 1.35)},
    "J12": {"hairbrush": (2.60, 0.20, PI / 2)},
    # 4: one to an end, one to a corner
    "J13": {**shifted("dining_two", SETTING1, dx=-0.85),
            **shifted("dining_two", SETTING2, dx=1.10)},
    "J14": {"lamp": (0.40, 1.40)},
    "J15": {"magazine_1": (0.35, 0.42), "magazine_2": (2.65, 0.42),
            "magazine_3": (0.40, 1.58), "magazine_4": (2.65, 1.58)},
    "J16": {"perfume_small": (0.15, 1.40), "perfume_medium": (0.09, 0.09)},
    # 5: a clear area, or space all round a thing
    "J17": ROOM_MIDDLE,
    "J18": {"laptop": (0.60, 0.95), "keyboard": (2.20, 0.95),
            "mug": (2.70, 0.40)},
    "J19": {"candle_2": (1.529, 1.45)},
    "J20": {"lipstick": (2.00, 0.45), "makeup_brush": (2.10, 0.45)},
    # 6: picked out by size among their kind
    "J21": {"spoon_1": (1.476, 0.75, PI / 2)},
    "J22": {"laptop": (0.70, 0.905)},
    "J23": {"candle_1": (0.25, 0.50), "candle_2": (0.25, 0.85)},
    "J24": {"serum": (1.10, 0.30)},
    # 7: within a distance, or almost touching
    "J25": {"glass_1": (1.476, 0.73)},
    "J26": {"mug": (2.15, 0.905)},
    "J27": {"candle_2": (1.212, 1.40)},
    "J28": {"makeup_brush": (2.45, 0.40)},
    # 8: one thing at a place, another relative to it
    "J29": {"serving_plate_1": (0.50, 0.364), "glass_1": (0.50, 0.70)},
    "J30": {"lamp": (0.40, 1.80), "mug": (0.40, 1.35)},
    "J31": {"tray": (0.50, 1.65), "vase": (0.50, 1.65),
            **{m: (2.50, 1.50) for m in MAGS}},
    "J32": {"jewellery_box": (2.25, 0.35), "watch": (2.25, 0.70),
            "palette": (0.30, 0.20), "lipstick": (0.60, 0.20)},
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check, so every part of the wish is checked.
NEAR_MISS = {
    # 1: his plate moved without his things; his place at a corner, not the
    # head; short of the end; at the end but out at the far side; one thing
    # left behind
    "J1": [{"serving_plate_2": (0.25, 1.00)},
           {"serving_plate_2": (0.45, 0.25), "napkin_2": (0.10, 0.30),
            "fork_2": (0.10, 0.30), "knife_2": (0.72, 0.30),
            "spoon_2": (0.85, 0.30), "glass_2": (0.95, 0.65)}],
    "J2": [{"laptop": (1.95, 0.92), "mug": (0.40, 0.75)}],
    "J3": [{"remote_controller": (0.20, 1.60)},
           {"remote_controller": (1.20, 0.80)}],
    "J4": [{"jewellery_box": (2.25, 0.35)}],
    # 2: the margin a little short, or met on three sides only
    "J5": [{"glass_1": (2.15, 0.34)}, {"glass_1": (2.85, 0.80)}],
    "J6": [{"mug": (2.70, 0.75)}],
    "J7": [{"tray": (1.509, 0.55), "keys": (1.416, 0.50),
            "remote_controller": (1.626, 0.55), "vase": (1.529, 1.30)}],
    "J8": [{"mirror": (1.464, 1.25)}],
    # 3: the direction or the turn off
    "J9": [{"knife_1": (1.476, 0.75, PI / 4)}],
    "J10": [{"keyboard": (1.40, 0.45, math.radians(-20)),
             "laptop": (1.00, 1.22)},
            {"keyboard": (0.80, 0.58, math.radians(30)),
             "laptop": (2.30, 0.95), "mug": (2.75, 0.30)}],
    "J11": [{"tray": (2.50, 0.60, PI / 3)}],
    "J12": [{"hairbrush": (2.60, 0.35, PI / 4)}],
    # 4: two at one end or in one corner, or one short of its end
    "J13": [{**shifted("dining_two", SETTING1, dx=-0.85),
             **shifted("dining_two", SETTING2, dx=0.30)}],
    "J14": [{"lamp": (0.40, 1.40), "mug": (0.40, 0.80)},
            {"lamp": (1.20, 1.40)}],
    "J15": [{"magazine_1": (0.35, 0.42), "magazine_2": (2.65, 0.42),
             "magazine_3": (0.40, 1.58), "magazine_4": (0.40, 1.58)}],
    "J16": [{"perfume_small": (0.15, 1.40), "perfume_medium": (2.75, 1.35)}],
    # 5: the clear area a little small, or not in front of me; the space
    # all round a little short
    "J17": [{**shifted("dining_two", SETTING1, dy=-0.10,
                       fix={"glass_1": (2.149, 0.15)})}],
    "J18": [{"laptop": (0.55, 0.95)}],
    "J19": [{"candle_2": (1.875, 1.60)}],
    "J20": [{"lipstick": (1.706, 0.474), "makeup_brush": (2.10, 0.45)}],
    # 6: the wrong-sized one picked
    "J21": [{"knife_1": (1.476, 0.75, PI / 2)}],
    "J22": [{"monitor": (0.76, 1.771)}],
    "J23": [{"candle_1": (0.25, 0.50), "vase": (0.30, 0.90)}],
    "J24": [{"cleanser": (1.10, 0.30)}],
    # 7: the gap a little long
    "J25": [{"glass_1": (1.476, 0.80)}],
    "J26": [{"mug": (2.22, 0.905)}],
    "J27": [{"candle_2": (1.212, 1.55)}],
    "J28": [{"makeup_brush": (2.40, 0.40)}],
    # 8: the place without the relation, the relation without the place
    "J29": [{"serving_plate_1": (0.50, 0.364), "glass_1": (0.80, 0.364)},
            {"serving_plate_1": (0.50, 0.364), "glass_1": (0.50, 1.10)},
            {"glass_1": (1.476, 0.70)}],
    "J30": [{"lamp": (0.40, 1.80), "mug": (0.40, 0.90)},
            {"lamp": (1.00, 1.40), "mug": (0.85, 1.05)}],
    "J31": [{"tray": (0.50, 1.65), "vase": (1.20, 1.65),
             **{m: (2.50, 1.50) for m in MAGS}},
            {"tray": (1.20, 1.65), "vase": (1.20, 1.65),
             **{m: (2.50, 1.50) for m in MAGS}}],
    "J32": [{"jewellery_box": (2.25, 0.35), "watch": (2.25, 0.70),
             "palette": (0.30, 0.20), "lipstick": (0.85, 0.20)},
            {"jewellery_box": (2.25, 0.35), "watch": (2.25, 0.70),
             "palette": (0.30, 0.20), "lipstick": (0.05, 0.20)}],
}

# The other way round must pass as well.
OTHER_WAY = {
    "J12": {"hairbrush": (2.60, 0.20, -PI / 2)},            # the other way
    "J13": {**shifted("dining_two", SETTING1, dx=0.90,      # my plate at the
                      fix={"glass_1": (2.381, 0.70)}),       # right end
            **shifted("dining_two", SETTING2, dx=-0.85,
                      fix={"glass_2": (0.618, 1.30)})},
    "J14": {"lamp": (2.45, 1.40), "mug": (0.40, 0.75)},     # lamp right, mug left
    "J18": {"laptop": (0.72, 0.65), "lamp": (2.60, 1.75),       # only 30
            "keyboard": (2.05, 0.76, PI / 2)},                  # wide, 40 deep
}

# STRICT: the stated length at the 1.4 m reading (cm x 3/140), which the MET
# layout meets: ("min" | "max", length in table units).
STRICT = {
    "J5": ("min", cm(15)),
    "J6": ("min", cm(4 * 2.54)),
    "J7": ("min", cm(30.48 / 2)),
    "J8": ("min", cm(9)),           # a hand's width, about 9 cm
    "J17": ("min", cm(1.5 * 30.48)),
    "J18": ("min", cm(40)),         # the patch's long side (4:3)
    "J19": ("min", cm(60)),
    "J20": ("min", cm(3 * 2)),      # three fingers, about 2 cm each
    "J25": ("max", cm(2 * 2.54)),
    "J27": ("max", cm(9)),
    "J28": ("max", cm(3 * 2.54)),
}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "J1": "he always takes the head of the table at the left-hand end",
    "J2": "sit at the right hand end of the desk",
    "J3": "nan always sits in the armchair at the left end of the coffee "
          "table",
    "J4": "sitting at the right side end of the dressing table",
    "J5": "at least 15 cm in from every edge",
    "J6": "4 inches or more from evry edge of the desk",
    "J7": "a good half a foot in from all four sides",
    "J8": "one hand's width away from each edge of the table, all around",
    "J9": "lay the knife sideways so it runs left to right",
    "J10": "rotate the keyboard about 20 degrees counterclockwise",
    "J11": "long side going front to back",
    "J12": "given a quarter turn",
    "J13": "one at each end of the table",
    "J14": "lamp at one end of the desk and the mug at the other",
    "J15": "a magazine in each corner of the table",
    "J16": "in different corners of the dressing table, every bottle its own "
           "corner",
    "J17": "a clear square about a foot and a half each way in the middle of "
           "the table",
    "J18": "one empty space of around 40 cm by 30 cm just in front of me",
    "J19": "clear a patch at least 60 by 60 cm",
    "J20": "3 fingers of space all round",
    "J21": "whichever piece of cutlery is shortest",
    "J22": "the smaller of the two screens",
    "J23": "can the smaller ones go down the left end",
    "J24": "the most small bottle from my skincare",
    "J25": "no more than two inches from the plate",
    "J26": "right up against the laptop, almost touching",
    "J27": "no more than a hand apart",
    "J28": "not more than 3 inches gap between them",
    "J29": "my plate go down at the left end of the table, with the glass "
           "just behind it",
    "J30": "lamp in the back left corner n the mug rite in front of it",
    "J31": "the tray live in the back left-hand corner, with the vase stood "
           "on it",
    "J32": "the palette in the front left corner and the lipstick just to "
           "the right of it",
}

UNIT = (r"(\b\d+(\.\d+)?\s*(cm|centimet\w*|inch(es)?|in|feet|foot|mm)\b|"
        r"\b(inch(es)?|foot|feet|hand'?s?( width| breadth)?|fingers?|cm)\b)")
# Words that mark each kind's phrase (the phrase must match).
MARKERS = {
    1: r"\b(sit|sits|sat|sitting|seated|takes the head)\b",
    2: r"\b(every|evry|each|all|any)\b.*\b(edge|edges|side|sides|around)\b",
    3: r"\b(sideways|lengthways|left to right|front to back|long side|turn|"
       r"turned|rotate|rotated|quarter turn|degrees|parallel|angled?)\b",
    4: r"\b(each|every|different|own|other|opposite|separate)\b.*"
       r"\b(corner|corners|end|ends|other)\b|\bone (end|corner)\b.*\bthe other\b",
    5: r"\b(clear|free|empty|space|room|patch|spot)\b",
    6: r"\b(small|smaller|smallest|big|bigger|biggest|large|larger|largest|"
       r"long|longer|longest|short|shorter|shortest|tiny|tiniest|little|"
       r"most small)\b",
    7: r"\b(within|no more than|not more than|at most|almost touching|"
       r"right up against|apart|gap)\b",
    8: r"\b(corner|end|side|middle|front|back)\b.*\b(it|its)\b",
}
SOMEONE_ELSE = r"\b(he|she|him|her|his|they|them|their)\b"

# Kind 6: the thing the size picks out, not named in the phrase (J21, J22,
# J24: nowhere in the request).
PICKED = {
    "J21": ("spoon", True),
    "J22": ("laptop", True),
    "J23": ("candle", False),
    "J24": ("serum", True),
}

# Footprints allowed to overlap in a hand-made layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("watch", "jewellery_box"),
          ("vase", "tray")}

# Layouts missing an object the check needs (id, default key, objects).
MISSING = [
    ("J1", "dining_two", ["serving_plate_1", "serving_plate_2", "fork_1"]),
    ("J13", "dining_two", ["serving_plate_1", "fork_1"]),
    ("J9", "dining_one", ["serving_plate_1", "fork_1"]),
    ("J26", "study", ["mug", "mouse"]),
    ("J15", "coffee", ["magazine_1", "magazine_2", "magazine_3", "vase"]),
    ("J23", "coffee", ["candle_1", "vase"]),
    ("J20", "dressing", ["mirror", "perfume_small", "lipstick"]),
    ("J32", "dressing", ["mirror", "palette"]),
]

ORDER = ["dining", "study", "coffee", "dressing"]
TWO_DINERS = ("J1", "J13", "J17")


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"J{i}" for i in range(1, 33)]:
        problems.append("ids are not J1..J32 in order")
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
            if k in (2, 5, 7) and rid != "J26" and not re.search(UNIT, phrase):
                problems.append(f"{rid}: phrase {phrase!r} states no length "
                                "in a unit")
        if k == 1 and not re.search(SOMEONE_ELSE, low):
            problems.append(f"{rid}: no sitter other than the speaker")
        if k == 6:
            word, nowhere = PICKED.get(rid, ("?", True))
            where = low if nowhere else phrase
            if word == "?" or re.search(rf"\b{word}", where):
                problems.append(f"{rid}: the picked {word!r} is named")
        if k in (2, 5, 7) and rid != "J26" and rid not in STRICT:
            problems.append(f"{rid}: a stated length without STRICT")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words != words.lower():
                problems.append(f"{rid}: warn words {words!r} not lower case")
            if words not in low:
                problems.append(f"{rid}: warn words {words!r} not in text")
    if sorted(PICKED) != sorted(r for r in KINDS if KINDS[r] == 6):
        problems.append("PICKED does not cover exactly kind 6")
    for rid, names in TURNED.items():
        if KINDS.get(rid) != 3:
            problems.append(f"{rid}: TURNED outside kind 3")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(KINDS)
             | set(MET) | set(NEAR_MISS) | set(PHRASES) | set(STRICT)
             | set(OTHER_WAY) | set(TURNED)) - set(ids)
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
    return problems


def strict():
    """The MET layout meets each stated length at the 1.4 m reading."""
    problems = []
    req = {r[0]: r for r in R}
    for rid, (way, length) in STRICT.items():
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects, MET[rid]))
        v = MEASURES[rid](s)
        good = v >= length if way == "min" else v <= length
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} strict (1.4 m): "
              f"{v:.3f} {'>=' if way == 'min' else '<='} {length:.3f}")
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
    """check.py's faults: J10's keyboard may be turned, nothing else may."""
    if not os.path.exists(os.path.join(SHARED, "defaults", "check.py")):
        print("faults: no defaults/check.py beside, not tested")
        return []
    cmod = _load("kinds8_check", "check.py")
    problems = []
    moves = MET["J10"]
    for rid, want_askew in (("J10", False), ("J9", True)):
        s = cmod.DEFAULTS_L(layout("study", _req.STUDY, moves))
        s.rid = rid
        why = cmod.faults(0, s)
        if bool(why) != want_askew:
            problems.append(f"faults for {rid} with the keyboard at 20 "
                            f"degrees: {why}")
    s = cmod.DEFAULTS_L(layout("study", _req.STUDY, {**moves, "mug": (2.728, 0.753, 0.3)}))
    s.rid = "J10"
    if not any("mug" in w for w in cmod.faults(0, s)):
        problems.append("faults for J10 do not catch an askew mug")
    wrapped = cmod.CHECKS["J10"][1]
    s = cmod.DEFAULTS_L(layout("study", _req.STUDY, moves))
    if not wrapped(s)[0] or getattr(s, "rid", None) != "J10":
        problems.append("check.py's J10 check does not tag its layout")
    print(f"faults: {'ok' if not problems else 'FAIL'} (J10's keyboard may "
          "turn, the rest may not)")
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
