"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects, the two-diner default for kinds 5 and 8) must FAIL
the check, and the same layout with the wished-for object(s) moved by hand
(``MET``) must PASS it, with nothing off the table and no overlap that is
not an intended stack (``STACKS``: things laid on a holder).  For every
request one or more NEAR MISSES (``NEAR_MISS``: feasible, the wish met but
for one part: a little short of the edge, touching it but not at the place
said, a little over the middle line, a little too near the point, one item
a little inside the margin, the gaps a little unequal or the object not
between, the fork left off the napkin, one thing not quite on the holder or
on the other thing, three magazines on the tray or the rest moved, still on
the holder, on another thing, not in the corner, the shift a little short,
the other setting nudged, one front a little off the edge) must FAIL, so
every part of the wish is checked; where the wish allows more than one way
(other magazines, the glass on either side of the line, things on the lid
either way round) the other way (``OTHER_WAY``) must PASS too.

``STRICT``: the hand's width of N15 is kept by the MET layout at 10 cm too
(a larger hand), not only at the checks' 8 cm.  ``margins``: for every
bounded number (``checks.MEASURES``: edge distances, how far over the middle
line, the distance from the point, the least margin, the gap difference,
how far short of clear on a side, the shares over a holder, how far from
the corner or from midway, the shift) the default is on the wrong side of
the bound by 0.1 (~4.7 cm, or 10 points of share) or more.  Parts the
default already meets (on the right of the plate, at the right end, in the
middle left to right, the fork still on the napkin, the study's and
dressing's off-a-holder part, the others unmoved) are not bounded numbers;
the default fails each request by another part.

``repeats``: no instruction repeats one of kinds9..kinds13's or
heldout5..heldout10's (their requests.py, loaded, never printed), and none
shares a run of 6 or more words with one of theirs, save runs made only of
stock place words (``STOCK``).

Also checks that the set is well formed: 32 ids N1-N32 in order, kinds 1-8
in id order with 4 requests each and each kind on all four families, 8
requests per family, the objects exactly a family's default set (dining:
DINING_ONE, DINING_TWO only in kinds 5 and 8), every id in KINDS / TIES /
WARN_ABOUT / CHECKS / MET / NEAR_MISS / PHRASES / MEASURES, each request's
kind phrase (``PHRASES``) verbatim in it with its kind's marker words, the
warning words quoted verbatim (lower case), no duplicate instructions; that
a layout missing an object fails rather than raises (``MISSING``; every
check on every hand-made layout with any one object taken away; every check
on an empty table); and, where the shared defaults/check.py is there, that
check.py passes every MET layout with no fault and catches a thing left
askew and a non-zero exit.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds14 sits there), else from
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
    sys.exit("kinds14: no runner.py / family_defaults.py beside this folder, "
             "in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds14_requests", "requests.py")
_checks = _load("kinds14_checks", "checks.py")
CHECKS, MEASURES, cm = _checks.CHECKS, _checks.MEASURES, _checks.cm
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES
TURNED = _req.TURNED

PI = math.pi
Q = PI / 2  # a quarter turn
RAD = math.radians

S = runner.Layout  # the layout class the runner gives the checks

from family_defaults import (COFFEE, DEFAULTS, DINING_ONE,  # noqa: E402
                             DINING_TWO, DRESSING, STUDY, default_key, layout,
                             layout_problems, selftest)

MAGS = [f"magazine_{i}" for i in range(1, 5)]
FOOT = cm(30.48)


def _shift(key, names, dx, dy):
    """names moved by (dx, dy) from the recorded default ``key``."""
    objs = DEFAULTS[key][1]
    return {n: (objs[n][0][0] + dx, objs[n][0][1] + dy) for n in names}


MINE = [n for n in DINING_TWO if n.endswith("_1")]
HERS = [n for n in DINING_TWO if n.endswith("_2")]
GROUP = ["vase", "candle_1", "candle_2"]
DINE_ALL = DINING_ONE

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: touching an edge
    "N1": {"glass_1": (2.15, 0.10)},
    "N2": {"mug": (2.728, 0.13)},
    "N3": {"vase": (1.529, 1.84)},
    "N4": {"hairbrush": (0.11, 0.82)},
    # 2: wholly in one half
    "N5": {"serving_plate_1": (1.30, 0.364), "napkin_1": (0.95, 0.45),
           "fork_1": (0.95, 0.454)},
    "N6": {"laptop": (0.99, 0.905)},
    "N7": {"vase": (1.35, 1.40)},
    "N8": {"jewellery_box": (0.424, 0.95)},
    # 3: clear of a point
    "N9": {"glass_1": (2.15, 0.80)},
    "N10": {"lamp": (2.75, 1.45)},
    "N11": {"candle_1": (1.20, 1.85), "candle_2": (1.90, 1.85)},
    "N12": {"perfume_small": (1.97, 1.05), "perfume_medium": (2.12, 1.05),
            "perfume_large": (2.32, 1.05)},
    # 4: a margin from the edges
    "N13": _shift("dining_one", DINING_ONE, 0.0, 0.16),
    "N14": {"mug": (2.50, 0.80), "mouse": (2.43, 0.45)},
    "N15": {"tray": (1.509, 0.52), "keys": (1.416, 0.433),
            "remote_controller": (1.626, 0.502),
            **{m: (0.65, 1.41) for m in MAGS}},
    "N16": {"perfume_small": (2.059, 1.15), "perfume_medium": (2.216, 1.15),
            "perfume_large": (2.414, 1.15)},
    # 5: midway between two
    "N17": {"glass_1": (1.475, 1.0225)},
    "N18": {"laptop": (1.504, 1.0675), "lamp": (2.40, 1.30)},
    "N19": {"vase": (1.24, 0.94), "candle_1": (1.55, 1.05)},
    "N20": {"watch": (0.94, 0.40)},
    # 6: piles and holders
    "N21": {"napkin_1": (2.40, 0.45), "fork_1": (2.40, 0.454)},
    "N22": {"lamp": (1.30, 0.905), "mug": (1.75, 0.905)},
    "N23": {"magazine_1": (1.43, 0.314, Q), "magazine_2": (1.43, 0.314, Q)},
    "N24": {"watch": (0.30, 0.315), "lipstick": (0.55, 0.315)},
    # 7: off a holder, placed
    "N25": {"fork_1": (1.476, 0.364)},
    "N26": {"mouse": (0.10, 0.30)},
    "N27": {"keys": (0.40, 0.20)},
    "N28": {"lipstick": (2.96, 0.75)},
    # 8: fronts level / a shift
    "N29": _shift("dining_two", MINE, -FOOT, 0.0),
    "N30": {"keyboard": (1.526, 0.20), "mouse": (2.43, 0.10)},
    "N31": _shift("coffee", GROUP, 0.0, cm(20)),
    "N32": {"palette": (1.406, 0.125), "lipstick": (1.652, 0.03),
            "makeup_brush": (1.744, 0.25)},
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check.
NEAR_MISS = {
    # 1: a little short of the edge, at the edge but not where said
    "N1": [{"glass_1": (2.15, 0.16)}, {"glass_1": (0.80, 0.10)}],
    "N2": [{"mug": (2.728, 0.20)}, {"mug": (0.40, 0.13)}],
    "N3": [{"vase": (1.529, 1.77)}, {"vase": (2.30, 1.84)}],
    "N4": [{"hairbrush": (0.18, 0.82)}],
    # 2: a little over the middle line
    "N5": [{"serving_plate_1": (1.36, 0.364), "napkin_1": (0.95, 0.45),
            "fork_1": (0.95, 0.454)}],
    "N6": [{"laptop": (1.06, 0.905)}],
    "N7": [{"vase": (1.40, 1.40)}],
    "N8": [{"jewellery_box": (0.424, 0.88)}],
    # 3: a little too near the point; one of several too near
    "N9": [{"glass_1": (2.15, 0.70)}],
    "N10": [{"lamp": (2.30, 1.30)}],
    "N11": [{"candle_1": (1.20, 1.85)},
            {"candle_1": (1.20, 1.85), "candle_2": (1.90, 1.38)}],
    "N12": [{"perfume_small": (1.97, 1.05), "perfume_medium": (2.12, 1.05)},
            {"perfume_small": (1.97, 1.05), "perfume_medium": (2.12, 1.05),
             "perfume_large": (2.36, 1.05)}],
    # 4: one item a little inside the margin
    "N13": [_shift("dining_one", DINING_ONE, 0.0, 0.12),
            {**_shift("dining_one", DINING_ONE, 0.0, 0.16),
             "glass_1": (2.60, 0.42)}],
    "N14": [{"mug": (2.60, 0.80), "mouse": (2.43, 0.45)},
            {"mug": (2.50, 0.80)}],
    "N15": [{"tray": (1.509, 0.52), "keys": (1.416, 0.433),
             "remote_controller": (1.626, 0.502)},
            {"tray": (1.509, 0.45), "keys": (1.416, 0.363),
             "remote_controller": (1.626, 0.432),
             **{m: (0.65, 1.41) for m in MAGS}}],
    "N16": [{"perfume_small": (2.059, 1.15), "perfume_medium": (2.216, 1.15),
             "perfume_large": (2.414, 1.20)}],
    # 5: the gaps a little unequal; equal gaps but not between
    "N17": [{"glass_1": (1.475, 1.10)}, {"glass_1": (2.10, 1.0225)}],
    "N18": [{"laptop": (1.504, 1.00), "lamp": (2.40, 1.30)}],
    "N19": [{"vase": (1.24, 1.00), "candle_1": (1.55, 1.05)}],
    "N20": [{"watch": (0.88, 0.40)}, {"watch": (0.94, 0.80)}],
    # 6: the fork left behind, not past the glass, not quite on, on each
    # other, three on the tray, the rest moved or split
    "N21": [{"napkin_1": (2.40, 0.45)}, {"napkin_1": (2.25, 0.45),
                                         "fork_1": (2.25, 0.454),
                                         "glass_1": (2.15, 0.80)}],
    "N22": [{"lamp": (1.30, 0.905), "mug": (1.94, 0.905)},
            {"lamp": (1.60, 0.905), "mug": (1.60, 0.905)}],
    "N23": [{"magazine_1": (1.43, 0.314, Q), "magazine_2": (1.43, 0.314, Q),
             "magazine_3": (1.43, 0.314, Q)},
            {"magazine_1": (1.43, 0.314, Q), "magazine_2": (1.43, 0.314, Q),
             "magazine_3": (0.65, 1.30), "magazine_4": (0.65, 1.30)},
            {"magazine_1": (1.43, 0.314, Q), "magazine_2": (1.43, 0.314, Q),
             "magazine_3": (0.50, 1.50)},
            {"magazine_1": (1.43, 0.314, Q), "magazine_2": (2.40, 1.50)}],
    "N24": [{"watch": (0.30, 0.315), "lipstick": (0.67, 0.315)},
            {"watch": (0.30, 0.315), "lipstick": (0.30, 0.315)}],
    # 7: still on the holder, not on the plate, on another thing, not at
    # the place
    "N25": [{"fork_1": (1.17, 0.454)}, {"fork_1": (0.90, 0.454)}],
    "N26": [{"mouse": (0.17, 0.30)}, {"mouse": (0.85, 0.30)}],
    "N27": [{"keys": (1.10, 0.20)}, {"keys": (0.85, 0.20)},
            {"keys": (0.40, 0.60)}],
    "N28": [{"lipstick": (2.90, 0.75)}, {"lipstick": (2.96, 0.90)},
            {"lipstick": (2.735, 0.376)}],
    # 8: the shift a little short, the other setting nudged, one front off
    "N29": [_shift("dining_two", MINE, -0.45, 0.0),
            {**_shift("dining_two", MINE, -FOOT, 0.0),
             "glass_2": (0.65, 1.768)},
            {**_shift("dining_two", MINE, -FOOT, 0.0),
             "glass_1": (2.149, 0.25)}],
    "N30": [{"keyboard": (1.526, 0.25), "mouse": (2.43, 0.10)},
            {"keyboard": (1.526, 0.20)}],
    "N31": [_shift("coffee", GROUP, 0.0, 0.30),
            {**_shift("coffee", GROUP, 0.0, cm(20)), "tray": (1.509, 0.45),
             "keys": (1.416, 0.363), "remote_controller": (1.626, 0.432)},
            {**_shift("coffee", GROUP, 0.0, cm(20)), "candle_2": (2.10, 1.082)}],
    "N32": [{"palette": (1.406, 0.125), "lipstick": (1.652, 0.03)},
            {"palette": (1.406, 0.17), "lipstick": (1.652, 0.03),
             "makeup_brush": (1.744, 0.25)}],
}

# Other ways the wish allows: each must PASS.
OTHER_WAY = {
    "N17": {"glass_1": (1.70, 1.0225)},
    "N23": {"magazine_3": (1.43, 0.314, Q), "magazine_4": (1.43, 0.314, Q)},
    "N24": {"watch": (0.55, 0.315), "lipstick": (0.30, 0.315)},
    "N29": _shift("dining_two", MINE, -cm(28), 0.04),
}

# STRICT: a larger reading the MET layout keeps too (N15: a 10 cm hand).
STRICT = {"N15": (COFFEE, cm(_checks.HAND_STRICT))}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "N1": "slide it forward until it meets his edge of the table",
    "N2": "till its touching my side's edge of the desk",
    "N3": "push the vase back to that edge so it's touching it",
    "N4": "shift the hairbrush to her end, it should be touching the edge "
          "on her side",
    "N5": "sit entirely to the left of that join, with none of it crossing "
          "over",
    "N6": "no part of it is over the middle line, all of it on the left",
    "N7": "so that whole of it is standing on left side of centre line",
    "N8": "completely in the back half, none of it forward of halfway",
    "N9": "a good 40 centimetres clear of where i sit",
    "N10": "keep it 35cm or more from the centre of the desk",
    "N11": "stay two feet or more from where i'm sitting",
    "N12": "at least 30 cm from that corner",
    "N13": "at least 6 inches in from all four edges",
    "N14": "minimum 15 cm away from all the edges",
    "N15": "everything a hand's width in from every edge",
    "N16": "at least 4 inches back from each edge",
    "N17": "halfway between my plate and hers, with the same gap to each",
    "N18": "in the middle of the space separating keyboard and monitor, "
           "with the same room in front of it as behind it",
    "N19": "exactly half way from the tray to the magazines pile, same "
           "distance to both",
    "N20": "dead centre between the jewellery box and the palette, yeah? "
           "equal space either side",
    "N21": "with the fork still lying on it? move the two of them together",
    "N22": "stand the lamp and the mug both up on it",
    "N23": "half the magazines onto the tray",
    "N24": "the watch and the lipstick both resting on top of it, not piled "
           "on each other",
    "N25": "the fork mustn't be left on it. rest the fork on the plate",
    "N26": "mouse shouldnt sit on anything",
    "N27": "keys off the tray",
    "N28": "lipstick should not be kept on top of anything. put it alone at "
           "the right-hand end",
    "N29": "my whole setting needs to scoot about a foot to the left",
    "N30": "their front edges sit right on the front edge of the desk, "
           "level with one another",
    "N31": "shift the vase plus both candles back by about 20 cm",
    "N32": "their front ends all on the front edge of table please, in one "
           "even line",
}

# Words that mark each kind's phrase (the phrase must match all of a kind's).
MARKERS = {
    1: [r"\b(touching|touches|meets|meet|against)\b", r"\b(edge|end)\b",
        r"\b(his|her|my|it|that|its)\b"],
    2: [r"\b(entirely|wholly|whole|all|none|no part|completely)\b",
        r"\b(half|halfway|middle|centre|center|join|line)\b"],
    3: [r"\b(at least|or more|a good|minimum)\b",
        r"\b(\d+ ?cm|\d+ centimetres|\d+ inch(es)?|two feet|a foot)\b|\d+cm",
        r"\b(where i sit|where i'm sitting|centre|center|corner|chair)\b"],
    4: [r"\b(at least|minimum|a hand's width)\b", r"\bedges?\b",
        r"\b(all|every|each|any)\b"],
    5: [r"\b(halfway|half way|midway|middle of the space|dead centre)\b",
        r"\b(same|equal)\b"],
    6: [r"\b(on it|onto|on top of it|still lying on it)\b|\bup on\b",
        r"\b(magazines|fork|lamp|mug|watch|lipstick)\b"],
    7: [r"\b(off|not|mustn't|shouldnt|shouldn't)\b"],
    8: [r"\b(front edges?|front ends?|shift|scoot)\b",
        r"(\bfoot\b|\b\d+ ?cm\b|\blevel\b|\beven\b)"],
}

# Footprints allowed to overlap in a hand-made layout (things laid on
# others: the default stacks and this set's holders).
STACKS = {("fork", "napkin"), ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("fork", "serving_plate"),
          ("lamp", "laptop"), ("mug", "laptop"), ("magazine", "tray"),
          ("keys", "magazine"), ("remote_controller", "magazine"),
          ("watch", "jewellery_box"), ("lipstick", "jewellery_box")}


# Near misses that put a thing on another on purpose (the "on nothing" and
# "not on each other" parts): those overlaps are allowed there only.
NEAR_STACKS = {"N22": {("lamp", "mug")}, "N24": {("lipstick", "watch")},
               "N26": {("mouse", "keyboard")},
               "N28": {("lipstick", "hairbrush")}}


def _without(objs, *gone):
    return [o for o in objs if o not in gone]


# Layouts missing an object the check needs (id, default key, objects).
MISSING = [
    ("N1", "dining_one", _without(DINING_ONE, "glass_1")),
    ("N3", "coffee", _without(COFFEE, "vase")),
    ("N11", "coffee", _without(COFFEE, "candle_2")),
    ("N12", "dressing", _without(DRESSING, "perfume_large")),
    ("N13", "dining_one", _without(DINING_ONE, "spoon_1")),
    ("N15", "coffee", _without(COFFEE, "magazine_3")),
    ("N17", "dining_two", _without(DINING_TWO, "serving_plate_2")),
    ("N19", "coffee", _without(COFFEE, "magazine_1", "magazine_2",
                               "magazine_3", "magazine_4")),
    ("N21", "dining_one", _without(DINING_ONE, "fork_1")),
    ("N23", "coffee", _without(COFFEE, "magazine_4")),
    ("N26", "study", _without(STUDY, "keyboard")),
    ("N29", "dining_two", _without(DINING_TWO, "knife_2")),
    ("N31", "coffee", _without(COFFEE, "tray")),
    ("N32", "dressing", _without(DRESSING, "makeup_brush")),
]

ORDER = ["dining", "study", "coffee", "dressing"]
N_KINDS = 8
TWO_DINER_KINDS = (5, 8)
OTHER_SETS = ("kinds9", "kinds10", "kinds11", "kinds12", "kinds13",
              "heldout5", "heldout6", "heldout7", "heldout8", "heldout9",
              "heldout10")
RUN = 6  # no run of this many words shared with another set
# Stock place words: a shared run made only of these is not a repeat.
STOCK = {"the", "a", "of", "to", "on", "in", "at", "by", "from", "and",
         "left", "right", "front", "back", "far", "edge", "edges", "end",
         "side", "middle", "centre", "center", "table", "desk", "hand", "way",
         "it", "its", "my", "half", "corner", "right-hand", "left-hand"}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"N{i}" for i in range(1, 4 * N_KINDS + 1)]:
        problems.append(f"ids are not N1..N{4 * N_KINDS} in order")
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
        fams = [r[1] for r in R if KINDS.get(r[0]) == k]
        if sorted(fams) != sorted(ORDER):
            problems.append(f"kind {k}: on {sorted(fams)}, not once on each")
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
        want = {"dining": (DINING_TWO if KINDS.get(rid) in TWO_DINER_KINDS
                           else DINING_ONE),
                "study": STUDY, "coffee": COFFEE, "dressing": DRESSING}[fam]
        if list(objects) != list(want):
            problems.append(f"{rid}: objects are not the family's default "
                            "list as family_defaults names it")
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
             | set(OTHER_WAY) | set(TURNED) | set(MEASURES)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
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
    bad = {p.split(":")[0] for p in problems if p.startswith("N")}
    print(f"repeats: {len(R) - len(bad)}/{len(R)} requests repeat none of "
          f"{n_theirs} instructions of {len(theirs)} sets "
          f"({', '.join(theirs)}) (no {RUN}-word run shared; {stock_runs} "
          "runs of stock place words only)")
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
        clash = layout_problems(s, objects, STACKS | NEAR_STACKS.get(rid, set())
                                if not want else STACKS)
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
    """The MET layout keeps the larger reading too (N15: a 10 cm hand)."""
    problems = []
    req = {r[0]: r for r in R}
    for rid, (names, least) in STRICT.items():
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects, MET[rid]))
        v = min(_checks.margin(s, n) for n in names)
        good = v >= least - 1e-9
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} strict: least margin "
              f"{v:.3f} (at least {least:.3f})")
        if not good:
            problems.append(f"{rid}: the hand-made layout keeps only {v:.3f} "
                            f"from the edges, not {least:.3f}")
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
    fault (the quarter turn of N23 is square); a thing left at 20 degrees
    and a non-zero exit are faults."""
    if not os.path.exists(os.path.join(SHARED, "defaults", "check.py")):
        print("faults: no defaults/check.py beside, not tested")
        return []
    cmod = _load("kinds14_check", "check.py")
    problems = []
    for rid, fam, _text, objects in R:
        s = cmod.DEFAULTS_L(layout(default_key(fam, objects), objects,
                                   MET[rid]))
        ok, _m = cmod.CHECKS[rid][1](s)
        why = cmod.faults(0, s)
        if not ok or why or getattr(s, "rid", None) != rid:
            problems.append(f"{rid}: through check.py: {ok}, faults {why}")
    s = cmod.DEFAULTS_L(layout("study", STUDY,
                               {"mouse": (0.10, 0.30, RAD(20))}))
    s.rid = "N26"
    if not any("mouse" in w for w in cmod.faults(0, s)):
        problems.append("faults for N26 do not catch a mouse at 20 degrees")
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
