"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand (``MET``) must PASS it, with nothing off
the table and no overlap that is not an intended stack (``STACKS``).  For
every request one or more NEAR MISSES (``NEAR_MISS``: feasible, the wish met
but for one part: the place a little off, the table's half taken for the
object's side, one member of a group left level / left behind, the gap a
little too wide, the wrong side, the wrong corner, the knife moved instead
of the glass, the area entered a little, the pile spread out, the line
broken, the combo split) must FAIL, so every part of the wish is checked;
where the wish allows more than one way (the mouse either side of the
keyboard, a fanned stack, an unnamed thing in K28's strip) the other way
(``OTHER_WAY``) must PASS too.

``STRICT``: every keep-out area (kind 7) can be kept clear at the 1.4 m
reading of the table (1 unit = 46.7 cm, the larger area): the MET layout
keeps it clear there, not only at the checks' 1.5 m reading.  ``margins``:
for every bounded number (``checks.MEASURES``: the level offsets, the
adjacency gaps, the far-edge distance, the keep-out intrusions) the default
is on the wrong side of the bound by 0.1 (~4.7 cm) or more.

``repeats``: no instruction repeats one of kinds9's or kinds10's (their
requests.py, loaded, never printed), and none shares a run of 6 or more
words with one of theirs.

Also checks that the set is well formed: 32 ids K1-K32 in order, kinds 1-8
in id order with 4 requests each and each kind on all four families, 8
requests per family, the objects exactly a default set (dining: DINING_ONE,
or DINING_TWO exactly where two people sit: K5), every id in KINDS / TIES /
WARN_ABOUT / CHECKS / MET / NEAR_MISS / PHRASES, each request's kind phrase
(``PHRASES``) verbatim in it with its kind's marker words, the warning words
quoted verbatim (lower case), no duplicate instructions; that a layout
missing an object fails rather than raises (``MISSING``, and every check on
every hand-made layout with any one object taken away returns a verdict
without raising, never passing while saying an object is missing); and,
where the shared defaults/check.py is there, that check.py passes every MET
layout with no fault and catches a thing left askew and a non-zero exit.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds11 sits there), else from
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
    sys.exit("kinds11: no runner.py / family_defaults.py beside this folder, "
             "in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds11_requests", "requests.py")
_checks = _load("kinds11_checks", "checks.py")
CHECKS, MEASURES, KEEPOUT, cm = (_checks.CHECKS, _checks.MEASURES,
                                 _checks.KEEPOUT, _checks.cm)
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES
TURNED = _req.TURNED

PI = math.pi
RAD = math.radians

S = runner.Layout  # the layout class the runner gives the checks

from family_defaults import (COFFEE, DEFAULTS, DINING_ONE, DINING_TWO,  # noqa: E402
                             DRESSING, STUDY, default_key, layout,
                             layout_problems, selftest)


def _shifted(key, names, dy):
    """The default poses of names moved back by dy."""
    objs = DEFAULTS[key][1]
    return {n: (objs[n][0][0], objs[n][0][1] + dy) for n in names}


SETTING_BACK = _shifted("dining_one", DINING_ONE, 0.20)
NAPKIN_RIGHT = {"napkin_1": (1.745, 0.45), "knife_1": (1.90, 0.452),
                "spoon_1": (2.04, 0.413), "glass_1": (2.25, 0.26)}
CARD_BAND = {"tray": (2.45, 0.40), "keys": (2.35, 0.35),
             "remote_controller": (2.60, 0.40), "vase": (0.65, 0.45),
             "candle_1": (0.65, 0.90), "candle_2": (2.45, 1.10)}
SKIN_AWAY = {"moisturiser": (2.75, 1.25), "cleanser": (0.85, 0.90)}
MAGS_RIGHT = {f"magazine_{i}": (2.50, 1.50) for i in range(1, 5)}
PERFUMES_FRONT = {"perfume_small": (1.95, 0.30), "perfume_medium": (2.13, 0.30),
                  "perfume_large": (2.36, 0.30)}
ROW_LEFT = {"knife_1": (0.98, 0.452), "spoon_1": (0.84, 0.413)}

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: dropped articles, non-native grammar
    "K1": NAPKIN_RIGHT,
    "K2": {"monitor": (2.20, 1.771)},
    "K3": {"vase": (0.40, 0.30)},
    "K4": {"cleanser": (1.05, 0.25)},
    # 2: level
    "K5": {"glass_1": (1.30, 1.00), "glass_2": (1.70, 1.00)},
    "K6": {"lamp": (2.15, 0.90), "mug": (2.45, 0.90), "mouse": (2.75, 0.90)},
    "K7": {"remote_controller": (2.30, 1.03)},
    "K8": {"moisturiser": (1.00, 0.474)},
    # 3: intensifiers
    "K9": {"serving_plate_1": (1.476, 1.00)},
    "K10": {"laptop": (1.50, 0.35), "keyboard": (1.50, 0.95)},
    "K11": {"tray": (1.509, 1.69), "keys": (1.416, 1.60),
            "remote_controller": (1.626, 1.67)},
    "K12": {"jewellery_box": (1.50, 0.85)},
    # 4: the left / right side of an object
    "K13": {"mouse": (2.45, 0.753)},
    "K14": {"vase": (1.10, 1.50)},
    "K15": {"watch": (2.50, 0.376)},
    "K16": {"spoon_1": (2.33, 0.30)},
    # 5: adjacency
    "K17": {"mug": (2.15, 0.905)},
    "K18": {"keys": (0.945, 0.30)},
    "K19": {"hairbrush": (1.10, 0.474)},
    "K20": {"glass_1": (1.476, 0.65)},
    # 6: there, pointing back
    "K21": {"lamp": (0.40, 1.75)},
    "K22": {"candle_1": (0.45, 0.95), "candle_2": (0.75, 0.95)},
    "K23": {"palette": (2.30, 0.40)},
    "K24": {"glass_1": (0.60, 0.40)},
    # 7: keep-out areas
    "K25": SETTING_BACK,
    "K26": {"mouse": (2.25, 0.75), "mug": (2.728, 0.80)},
    "K27": CARD_BAND,
    "K28": SKIN_AWAY,
    # 8: a group word, then it / the whole thing
    "K29": MAGS_RIGHT,
    "K30": PERFUMES_FRONT,
    "K31": {"keyboard": (0.76, 0.364), "mouse": (1.62, 0.302)},
    "K32": ROW_LEFT,
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check.
NEAR_MISS = {
    # 1
    "K1": [{**NAPKIN_RIGHT, "napkin_1": (1.75, 0.95)},      # right but behind
           {"napkin_1": (0.85, 0.45)}],                    # further left
    "K2": [{"monitor": (1.90, 1.771)}],                    # right half only
    "K3": [{"vase": (0.40, 0.80)},                         # left, not front
           {"vase": (0.90, 0.30)}],                        # front, not corner
    "K4": [{"cleanser": (1.05, 0.60)}],
    # 2: not quite level, one of the group left out
    "K5": [{"glass_1": (1.30, 1.00), "glass_2": (1.70, 1.12)}],
    "K6": [{"lamp": (2.15, 0.90), "mug": (2.45, 0.90)},     # mouse left out
           {"lamp": (2.15, 0.90), "mug": (2.45, 0.99), "mouse": (2.75, 0.90)}],
    "K7": [{"remote_controller": (2.30, 0.90)},
           {"tray": (2.50, 1.03), "keys": (2.40, 0.95),      # level, on the
            "remote_controller": (2.60, 1.03)}],             # tray moved
    "K8": [{"moisturiser": (1.00, 0.62)}],
    # 3: the place a little off; "right" taken as the right side
    "K9": [{"serving_plate_1": (1.476, 0.60)}],
    "K10": [{"laptop": (0.55, 0.90)}],
    "K11": [{"tray": (1.509, 1.60), "keys": (1.416, 1.50),
             "remote_controller": (1.626, 1.60)},
            {"tray": (2.50, 0.314), "keys": (2.40, 0.25),
             "remote_controller": (2.60, 0.30)}],            # right, front
    "K12": [{"jewellery_box": (2.35, 0.85)}],
    # 4: the table's half, too far, diagonal
    "K13": [{"mouse": (0.50, 0.30)}, {"mouse": (2.45, 1.10)}],
    "K14": [{"vase": (2.20, 1.50)}, {"vase": (1.40, 1.50)}],
    "K15": [{"watch": (0.30, 0.70)}, {"watch": (2.50, 0.90)}],
    "K16": [{"spoon_1": (2.70, 0.30)}, {"spoon_1": (2.33, 0.75)}],
    # 5: a little too far, the wrong side
    "K17": [{"mug": (2.30, 0.905)}, {"mug": (0.85, 0.905)}],
    "K18": [{"keys": (0.80, 0.30)}, {"keys": (2.07, 0.30)}],
    "K19": [{"hairbrush": (0.95, 0.474), "watch": (0.60, 0.80)}],
    "K20": [{"glass_1": (1.476, 0.78)}],
    # 6: the wrong corner, not quite there, the knife moved instead
    "K21": [{"lamp": (0.40, 1.30)}, {"lamp": (2.60, 1.75)}],
    "K22": [{"candle_1": (0.50, 0.95)},                    # one left behind
            {"candle_1": (0.45, 0.50), "candle_2": (0.75, 0.50)}],  # too far
    "K23": [{"palette": (1.95, 0.90)}],
    "K24": [{"knife_1": (0.60, 0.452)}, {"glass_1": (1.20, 0.90)}],
    # 7: the area entered a little, one thing left in it
    "K25": [_shifted("dining_one", DINING_ONE, 0.10),
            {**SETTING_BACK, "glass_1": (2.15, 0.26)}],
    "K26": [{"mouse": (2.43, 0.55)},
            {**MET["K26"], "lamp": (2.80, 0.20)}],
    "K27": [{**CARD_BAND, "candle_2": (1.875, 1.082)},
            {**CARD_BAND, "vase": (1.20, 1.50)}],
    "K28": [{"moisturiser": (2.75, 1.25)}],                # cleanser stays
    # 8: spread out, one left behind, the group broken
    "K29": [{f"magazine_{i}": (1.50 + 0.30 * i, 1.60) for i in range(1, 5)},
            {f"magazine_{i}": (2.50, 1.50) for i in range(1, 4)}],
    "K30": [{"perfume_small": (1.95, 0.30), "perfume_medium": (2.13, 0.45),
             "perfume_large": (2.40, 0.20)},
            {"perfume_small": (1.95, 0.30), "perfume_medium": (2.13, 0.30)},
            {"perfume_small": (1.85, 0.30), "perfume_medium": (2.00, 0.30),
             "perfume_large": (2.45, 0.30)}],              # gap too wide
    "K31": [{"keyboard": (0.76, 0.364)},                   # mouse left behind
            {"keyboard": (0.76, 0.364), "mouse": (0.50, 0.80)}],
    "K32": [{"knife_1": (0.98, 0.452)},
            {"knife_1": (0.98, 0.452), "spoon_1": (0.84, 0.90)}],
}

# Other ways the wish allows: each must PASS.
OTHER_WAY = {
    "K29": {f"magazine_{i}": (2.35 + 0.05 * i, 1.50) for i in range(1, 5)},
    "K31": {"keyboard": (0.95, 0.364), "mouse": (0.10, 0.30)},
    "K28": {**SKIN_AWAY, "watch": (0.10, 0.80)},
}

# STRICT: the keep-out areas at the 1.4 m reading, which the MET layout
# keeps clear.
STRICT = {rid: cm for rid in ("K25", "K26", "K27", "K28")}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "K1": "napkin is going on other side of plate",
    "K2": "move monitr to right end of desk",
    "K3": "keep the vase in front left corner of table",
    "K4": "i want it at front of table",
    "K5": "our two glasses level with each other",
    "K6": "the lamp, the mug and the mouse be arranged so their middles are "
          "level",
    "K7": "the remote at the same level as the vase",
    "K8": "the moisturiser could sit in line with the palette",
    "K9": "the serving plate bang in the centre of the table",
    "K10": "laptop straight in front of me",
    "K11": "the tray right back against the far edge",
    "K12": "the jewellery box smack in the middle of the dressing table",
    "K13": "the mouse on the left-hand side of the mug",
    "K14": "the vase go on the right-hand side of the magazines",
    "K15": "watch on the left hand side of the hairbrush",
    "K16": "the spoon to the right side of the glass",
    "K17": "the mug snug against the laptop, on the laptop's right",
    "K18": "keys hard up against the left of the tray",
    "K19": "butted up to the palette, at the palette's left",
    "K20": "my glass be cosied up next to the plate",
    "K21": "the back left corner of the desk and i can never read the spines "
           "in the evening. could the lamp go there",
    "K22": "in front of where the magazines are stacked. both candles can "
           "go in that spot",
    "K23": "by the table's right end, so i'd like the palette over there",
    "K24": "at the table's left end, so put the knife... no, sorry, the "
           "glass. put the glass there",
    "K25": "a strip about 15 cm deep along the front with nothing in it",
    "K26": "front right corner of the desk, roughly a foot square. leave it "
           "clear",
    "K27": "a band about 40 cm wide running front to back down the middle, "
           "and keep everything off it",
    "K28": "keep the moisturiser, cleanser and serum out of a strip about 30 "
           "cm wide along the left edge",
    "K29": "that magazine stack hogs the back left. shift the whole thing "
           "over to the table's right end",
    "K30": "the perfume line beside the mirror is a faff to reach. could you "
           "bring it forward to the front",
    "K31": "the keyboard and mouse combo and slide the whole thing over to "
           "the desk's left end",
    "K32": "that knife and spoon row on the right of my plate, can u move it "
           "over to the left side of the plate",
}

# Words that mark each kind's phrase (the phrase must match all of a kind's).
MARKERS = {
    1: [r"\b(in|on|at|to) (other side|middle|front|back|(front|back) "
        r"(left|right) corner|(left|right) end)\b",
        r"\bof (plate|table|desk)\b"],
    2: [r"\b(level with|at the same level as|in line with|middles are level|"
        r"middles level)\b"],
    3: [r"\b(straight|bang|dead|smack|slap bang|right back|directly) "
        r"(in|against|behind|on)\b"],
    4: [r"\b(on|to) the (left|right)(-| )?(hand )?side of the \w+"],
    5: [r"\b(snug against|right by|hard up against|butted up to|cosied up "
        r"next to|nestled beside)\b"],
    6: [r"\b(corner|end|edge|in front of|beside|behind)\b.*"
        r"\b(over there|there|that spot|that corner)$"],
    7: [r"\b(about|roughly) (\d+ ?cm|a foot)\b",
        r"\b(nothing in it|leave it clear|keep everything off it|out of a "
        r"strip)\b"],
    8: [r"\b(stack|pile|line|row|combo)\b.*\b(it|the whole thing)\b"],
}
# Kind 4: the object whose side is meant, and how far off the table's centre
# line it is (it must be well off, so the table-half reading fails).
SIDE_OF = {"K13": "mug", "K14": ("magazine_", 4), "K15": "hairbrush",
           "K16": "glass_1"}
OFF_CENTRE = 0.3

# Footprints allowed to overlap in a hand-made layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine")}


def _without(objs, *gone):
    return [o for o in objs if o not in gone]


# Layouts missing an object the check needs (id, default key, objects).
MISSING = [
    ("K1", "dining_one", _without(DINING_ONE, "napkin_1")),
    ("K5", "dining_two", _without(DINING_TWO, "glass_2")),
    ("K6", "study", _without(STUDY, "mouse")),
    ("K7", "coffee", _without(COFFEE, "tray")),
    ("K14", "coffee", _without(COFFEE, "magazine_2")),
    ("K22", "coffee", _without(COFFEE, "candle_1")),
    ("K24", "dining_one", _without(DINING_ONE, "knife_1")),
    ("K25", "dining_one", _without(DINING_ONE, "fork_1")),
    ("K28", "dressing", _without(DRESSING, "serum")),
    ("K29", "coffee", _without(COFFEE, "magazine_4")),
    ("K30", "dressing", _without(DRESSING, "perfume_medium")),
    ("K31", "study", _without(STUDY, "keyboard")),
    ("K32", "dining_one", _without(DINING_ONE, "spoon_1")),
]

ORDER = ["dining", "study", "coffee", "dressing"]
TWO_DINERS = ("K5",)
N_KINDS = 8
OTHER_SETS = ("kinds9", "kinds10")
RUN = 6  # no run of this many words shared with another set


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"K{i}" for i in range(1, 4 * N_KINDS + 1)]:
        problems.append(f"ids are not K1..K{4 * N_KINDS} in order")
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
            for m in MARKERS.get(k, ()):
                if not re.search(m, phrase):
                    problems.append(f"{rid}: phrase {phrase!r} lacks the "
                                    f"kind-{k} marker {m!r}")
        if k == 7 and rid not in STRICT:
            problems.append(f"{rid}: a keep-out area without STRICT")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words != words.lower():
                problems.append(f"{rid}: warn words {words!r} not lower case")
            if words not in low:
                problems.append(f"{rid}: warn words {words!r} not in text")
    # kind 4: the object whose side is meant is well off the centre line
    for rid, what in SIDE_OF.items():
        _rid, fam, _t, objects = next(r for r in R if r[0] == rid)
        s = S(layout(default_key(fam, objects), objects))
        if isinstance(what, tuple):
            ns = s.names(what[0])
            x = (min(s.ext(n)[0] for n in ns) + max(s.ext(n)[1] for n in ns)) / 2
        else:
            x = s.x(what)
        if abs(x - s.W / 2) < OFF_CENTRE:
            problems.append(f"{rid}: {what} only {abs(x - s.W / 2):.2f} off "
                            "the centre line")
    for rid in TURNED:
        problems.append(f"{rid}: TURNED (no request turns off the square)")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(KINDS)
             | set(MET) | set(NEAR_MISS) | set(PHRASES) | set(STRICT)
             | set(OTHER_WAY) | set(TURNED) | set(MEASURES) | set(KEEPOUT)
             | set(SIDE_OF)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    if set(KEEPOUT) != set(STRICT):
        problems.append("KEEPOUT and STRICT differ")
    return problems


def _words(text):
    return re.findall(r"[a-z0-9]+(?:'[a-z]+)?", text.lower())


def _runs(text, n=RUN):
    w = _words(text)
    return {tuple(w[i:i + n]) for i in range(len(w) - n + 1)}


def _norm(text):
    return " ".join(_words(text))


def repeats():
    """No instruction equal to, or sharing a RUN-word run with, one of the
    other sets' (loaded from their requests.py; their texts are not
    printed)."""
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
    for rid, _fam, text, _objs in R:
        mine_n, mine_r = _norm(text), _runs(text)
        for name, texts in theirs.items():
            for t in texts:
                if _norm(t) == mine_n:
                    problems.append(f"{rid}: repeats an instruction of {name}")
                shared = mine_r & _runs(t)
                if shared:
                    run = " ".join(sorted(shared)[0])
                    problems.append(f"{rid}: shares a {RUN}-word run with "
                                    f"{name} (my words: {run!r})")
    bad = {p.split(":")[0] for p in problems if p.startswith("K")}
    print(f"repeats: {len(R) - len(bad)}/{len(R)} requests repeat none of "
          f"{n_theirs} instructions of {', '.join(theirs)} "
          f"(no {RUN}-word run shared)")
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
    """The MET layout keeps each keep-out area clear at the 1.4 m reading."""
    problems = []
    req = {r[0]: r for r in R}
    for rid, reading in STRICT.items():
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects, MET[rid]))
        v = KEEPOUT[rid](s, reading)
        good = v <= 1e-9
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} strict (1.4 m): "
              f"deepest intrusion {v:.3f}")
        if not good:
            problems.append(f"{rid}: the area is entered by {v:.3f} at 1.4 m "
                            "in the hand-made layout")
    return problems


def margins():
    """The default fails by a clear margin: each bounded number is on the
    wrong side of its bound by 0.1 (~4.7 cm) or more in the default."""
    problems = []
    req = {r[0]: r for r in R}
    for rid, (fn, way, bound) in MEASURES.items():
        _rid, fam, _text, objects = req[rid]
        v = fn(S(layout(default_key(fam, objects), objects)))
        wrong = (bound - v) if way == "min" else (v - bound)
        if wrong < 0.1:
            problems.append(f"{rid}: the default misses the bound by only "
                            f"{wrong:.3f}")
    print(f"margins: {len(MEASURES) - len(problems)}/{len(MEASURES)} bounded "
          "numbers missed by the default by 0.1 or more")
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
    cmod = _load("kinds11_check", "check.py")
    problems = []
    for rid, fam, _text, objects in R:
        s = cmod.DEFAULTS_L(layout(default_key(fam, objects), objects, MET[rid]))
        ok, _m = cmod.CHECKS[rid][1](s)
        why = cmod.faults(0, s)
        if not ok or why or getattr(s, "rid", None) != rid:
            problems.append(f"{rid}: through check.py: {ok}, faults {why}")
    s = cmod.DEFAULTS_L(layout("study", STUDY,
                               {"mouse": (2.45, 0.753, RAD(20))}))
    s.rid = "K13"
    if not any("mouse" in w for w in cmod.faults(0, s)):
        problems.append("faults for K13 do not catch a mouse at 20 degrees")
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
