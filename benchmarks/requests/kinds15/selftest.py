"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects, the two-diner default for kind 6) must FAIL the
check, and the same layout with the wished-for object(s) moved by hand
(``MET``) must PASS it, with nothing off the table and no overlap that is
not an intended stack (``STACKS``: the default's own stacks).  For every
request one or more NEAR MISSES (``NEAR_MISS``: feasible, the wish met but
for one part: a fraction point a little off, the other thing at the wrong
end, a little short of a corner or an end, a thing a little over another,
piles a little apart or not quite piled or split three and one, one piece
a little too far from the rim, one pair not quite touching, the candles a
little too far apart or one not by the vase, the order or a side wrong in
the mirror image, one of a swap a little off the spot, one thing left on
its old side, the gap a little too wide or the thing not lined up, the
offset a little short or long or the wrong way, the glass beside rather
than in front or not clear of the plate, a little short of the edge or
the corner, one cutlery end a little too far in, one object a little
inside the clear zone, the hairbrush off the middle) must FAIL, so every
part of the wish is checked; where the wish allows more than one way
(either way round in a corner or at the ends, another pairing of the
magazines, the fronts reading of an offset) the other way (``OTHER_WAY``)
must PASS too.

``READING``: every MET layout that states a distance keeps it at the 1.5 m
reading of the table too (1 cm = 0.02 units) where the check's band allows
both, so the hand-made layouts do not lean on the 1.4 m reading alone.
``margins``: for every bounded number (``checks.MEASURES``) the default is on
the wrong side of the bound by 0.1 (~4.7 cm, or 10 points of share) or more.
Parts the default already meets are not bounded numbers; the default fails
each request by another part.

``repeats``: no instruction repeats one of kinds9..kinds14's or
heldout5..heldout12's (their requests.py, loaded, never printed), and none
shares a run of 6 or more words with one of theirs, save runs made only of
stock place words (``STOCK``, kinds14's list).

Also checks that the set is well formed: 32 ids P1-P32 in order, kinds 1-8
in id order with 4 requests each and each kind on all four families (in the
order dining, study, coffee, dressing), 8 requests per family, the objects
exactly a family's default list (dining: DINING_ONE, DINING_TWO only in
kind 6), every id in KINDS / TIES / WARN_ABOUT / CHECKS / MET / NEAR_MISS /
PHRASES / MEASURES, each request's kind phrase (``PHRASES``) verbatim in it
with its kind's marker words, no phrase used twice, the warning words
quoted verbatim (lower case), no duplicate instructions; that a layout
missing an object fails rather than raises (``MISSING``; every check on
every hand-made, near-miss and other-way layout with any one object taken
away; every check on an empty table); and, where the shared
defaults/check.py is there, that check.py passes every MET layout with no
fault and catches a thing left askew and a non-zero exit.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds15 sits there), else from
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
    sys.exit("kinds15: no runner.py / family_defaults.py beside this folder, "
             "in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds15_requests", "requests.py")
_checks = _load("kinds15_checks", "checks.py")
CHECKS, MEASURES, cm = _checks.CHECKS, _checks.MEASURES, _checks.cm
R, TIES, WARN_ABOUT, KINDS = _req.R, _req.TIES, _req.WARN_ABOUT, _req.KINDS
FAMILIES, TIE_KINDS, KIND_NAMES = _req.FAMILIES, _req.TIE_KINDS, _req.KIND_NAMES
TURNED = _req.TURNED

RAD = math.radians

S = runner.Layout  # the layout class the runner gives the checks

from family_defaults import (COFFEE, DEFAULTS, DINING_ONE,  # noqa: E402
                             DINING_TWO, DRESSING, STUDY, default_key, layout,
                             layout_problems, selftest)

MAGS = [f"magazine_{i}" for i in range(1, 5)]


def _shift(key, names, dx, dy):
    """names moved by (dx, dy) from the recorded default ``key``."""
    objs = DEFAULTS[key][1]
    return {n: (objs[n][0][0] + dx, objs[n][0][1] + dy) for n in names}


def _mirror(key, names, about):
    """names mirrored left-right about x = about, from the recorded default."""
    objs = DEFAULTS[key][1]
    return {n: (2 * about - objs[n][0][0], objs[n][0][1]) for n in names}


SETTING_ONE = DINING_ONE
HERS = [n for n in DINING_TWO if n.endswith("_2")]
TRAY_SET = ["tray", "keys", "remote_controller"]
VASE_SET = ["vase", "candle_1", "candle_2"]
P13_MET = _mirror("dining_one", ["napkin_1", "fork_1", "knife_1", "spoon_1",
                                 "glass_1"], 1.476)
P16_MET = {"perfume_large": (0.40, 1.29), "perfume_medium": (0.627, 1.29),
           "perfume_small": (0.829, 1.29), "serum": (2.059, 1.311),
           "cleanser": (2.216, 1.29), "moisturiser": (2.45, 1.29)}
P29_MET = {"napkin_1": (1.144, 0.29), "fork_1": (1.134, 0.274),
           "knife_1": (1.779, 0.274), "spoon_1": (1.939, 0.254)}
P30_MET = {"monitor": (1.718, 1.771), "keyboard": (1.746, 0.364),
           "mouse": (2.60, 0.302)}
P31_MET = {**_shift("coffee", TRAY_SET, 0.0, 0.42),
           **_shift("coffee", VASE_SET, 0.0, 0.42)}

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: fractions
    "P1": _shift("dining_one", SETTING_ONE, 0.524, 0.0),
    "P2": {"lamp": (0.75, 1.40), "mug": (2.25, 0.753)},
    "P3": {"vase": (2.25, 1.0)},
    "P4": {"watch": (0.75, 0.75)},
    # 2: one at each / split
    "P5": {"fork_1": (0.95, 0.454)},
    "P6": {"lamp": (0.15, 1.80), "mug": (2.85, 1.85)},
    "P7": {"magazine_3": (1.25, 1.56), "magazine_4": (1.25, 1.56)},
    "P8": {"perfume_small": (0.10, 1.29), "perfume_large": (2.85, 1.29)},
    # 3: kept close
    "P9": {"glass_1": (1.60, 0.75), "spoon_1": (1.88, 0.413)},
    "P10": {"mug": (2.60, 0.50), "lamp": (2.825, 0.525),
            "mouse": (2.725, 0.275)},
    "P11": {"candle_1": (1.25, 1.03), "candle_2": (1.30, 1.31)},
    "P12": {"serum": (0.90, 1.25), "cleanser": (0.74, 1.25),
            "moisturiser": (1.20, 1.00)},
    # 4: swaps and mirrors
    "P13": P13_MET,
    "P14": {"lamp": (2.728, 0.753), "mug": (1.961, 1.40)},
    "P15": {"tray": (1.529, 1.03), "keys": (1.436, 0.943),
            "remote_controller": (1.646, 1.012), "vase": (1.529, 0.35),
            "candle_1": (0.85, 0.90), "candle_2": (2.20, 1.082)},
    "P16": P16_MET,
    # 5: a gap between named sides
    "P17": {"glass_1": (1.476, 0.544 + cm(5) + 0.09)},
    "P18": {"mouse": (0.776 - cm(3) - 0.075, 0.364)},
    "P19": {"vase": (1.509, 0.614 + cm(2) + 0.15)},
    "P20": {"lipstick": (1.206 - cm(2.54) - 0.03, 0.474)},
    # 6: staggered / offset
    "P21": _shift("dining_two", HERS, -cm(20), 0.0),
    "P22": {"mouse": (2.43, 0.364 + cm(15))},
    "P23": {"candle_1": (1.212, 1.082 - cm(10))},
    "P24": {"lipstick": (1.80, 0.402), "makeup_brush": (1.80 - cm(5), 0.409)},
    # 7: casual verbs
    "P25": {"serving_plate_1": (1.476, 0.50), "glass_1": (1.476, 0.14)},
    "P26": {"mouse": (2.92, 0.302)},
    "P27": {"remote_controller": (2.90, 1.85)},
    "P28": {"lipstick": (0.83, 1.10)},
    # 8: clear zones, offsets from an edge
    "P29": P29_MET,
    "P30": P30_MET,
    "P31": P31_MET,
    "P32": {"hairbrush": (2.90, 0.75)},
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check.
NEAR_MISS = {
    # 1: a fraction point a little off; the other part off
    "P1": [_shift("dining_one", SETTING_ONE, 0.32, 0.0),
           _shift("dining_one", SETTING_ONE, -0.476, 0.0)],
    "P2": [{"lamp": (0.75, 1.40), "mug": (2.45, 0.753)},
           {"lamp": (2.25, 1.40), "mug": (0.75, 0.753)}],
    "P3": [{"vase": (2.25, 1.30)}, {"vase": (2.45, 1.0)}],
    "P4": [{"watch": (0.75, 0.95)}, {"watch": (1.10, 0.75)}],
    # 2: a little over another; short of a corner / an end; piles apart,
    # not quite piled, three and one, overlapping
    "P5": [{"fork_1": (1.069 - 0.045 + 0.018, 0.454)},
           {"fork_1": (0.95, 0.454), "spoon_1": (1.80, 0.413)}],
    "P6": [{"lamp": (0.15, 1.80), "mug": (2.85, 1.60)},
           {"lamp": (0.15, 0.20), "mug": (2.85, 1.85)}],
    "P7": [{"magazine_3": (1.40, 1.56), "magazine_4": (1.40, 1.56)},
           {"magazine_3": (1.25, 1.56), "magazine_4": (1.35, 1.56)},
           {"magazine_4": (1.25, 1.56)},
           {"magazine_3": (1.028, 1.56), "magazine_4": (1.028, 1.56)}],
    "P8": [{"perfume_small": (0.26, 0.90), "perfume_large": (2.85, 1.29)},
           {"perfume_small": (2.85, 0.90), "perfume_large": (2.85, 1.29)}],
    # 3: one piece a little far; one pair not touching; candles apart or
    # one not by the vase; one bottle a little far
    "P9": [{"glass_1": (1.60, 0.544 + 0.25 + 0.09), "spoon_1": (1.88, 0.413)},
           {"glass_1": (1.60, 0.75)}],
    "P10": [{"mug": (2.60, 0.50), "lamp": (2.825, 0.585),
             "mouse": (2.725, 0.275)}],
    "P11": [{"candle_1": (1.25, 1.03), "candle_2": (1.01, 1.00)},
            {"candle_1": (1.25, 1.03), "candle_2": (1.80, 1.03)}],
    "P12": [{"serum": (0.90, 1.25), "cleanser": (0.74, 1.25),
             "moisturiser": (0.50, 1.29)}],
    # 4: order wrong, one side wrong; one of the swap off the spot; the
    # tray a little short of the spot; one thing left on its old side
    "P13": [{**P13_MET, "knife_1": P13_MET["spoon_1"],
             "spoon_1": P13_MET["knife_1"]},
            {**P13_MET, "glass_1": (2.15, 0.26)}],
    "P14": [{"lamp": (2.728, 0.753), "mug": (2.20, 1.40)}],
    "P15": [{"tray": (1.529, 0.85), "keys": (1.436, 0.763),
             "remote_controller": (1.646, 0.832), "vase": (1.529, 0.35),
             "candle_1": (0.85, 0.90), "candle_2": (2.20, 1.082)}],
    "P16": [{**P16_MET, "moisturiser": (1.20, 1.00)}],
    # 5: the gap a little wide; the thing not lined up
    "P17": [{"glass_1": (1.476, 0.544 + cm(10) + 0.09)},
            {"glass_1": (1.60, 0.544 + cm(5) + 0.09)}],
    "P18": [{"mouse": (0.776 - 0.12 - 0.075, 0.364)},
            {"mouse": (0.776 - cm(3) - 0.075, 0.50)}],
    "P19": [{"vase": (1.509, 0.614 + 0.10 + 0.15)},
            {"vase": (1.65, 0.614 + cm(2) + 0.15)}],
    "P20": [{"lipstick": (1.206 - 0.10 - 0.03, 0.474)},
            {"lipstick": (1.206 - cm(2.54) - 0.03, 0.60)}],
    # 6: the offset a little short / long / the wrong way
    "P21": [_shift("dining_two", HERS, -0.30, 0.0),
            _shift("dining_two", HERS, cm(20), 0.0)],
    "P22": [{"mouse": (2.43, 0.48)}, {"mouse": (2.43, 0.80)}],
    "P23": [{"candle_1": (1.212, 0.962)},
            {"candle_2": (1.875, 1.066 - cm(10))}],
    "P24": [{"lipstick": (1.86, 0.402), "makeup_brush": (1.80, 0.409)},
            {"lipstick": (1.90, 0.402), "makeup_brush": (1.70, 0.409)}],
    # 7: beside rather than in front, not clear of the plate; a little
    # short of the edge / the corner; a little too far from the serum
    "P25": [{"serving_plate_1": (1.476, 0.50), "glass_1": (1.80, 0.14)},
            {"glass_1": (1.476, 0.14)}],
    "P26": [{"mouse": (2.845, 0.302)}],
    "P27": [{"remote_controller": (2.725, 1.85)},
            {"remote_controller": (2.90, 0.15)}],
    "P28": [{"lipstick": (0.83, 0.95)}],
    # 8: one end a little too far in; one thing a little inside the zone;
    # off the middle, a little short of the end
    "P29": [{**P29_MET, "spoon_1": (1.939, 0.30)}],
    "P30": [{**P30_MET, "monitor": (1.65, 1.771)}],
    "P31": [{**_shift("coffee", TRAY_SET, 0.0, 0.366),
             **_shift("coffee", VASE_SET, 0.0, 0.42)}],
    "P32": [{"hairbrush": (2.90, 0.90)}, {"hairbrush": (2.82, 0.75)}],
}

# Other ways the wish allows: each must PASS.
OTHER_WAY = {
    "P6": {"lamp": (2.85, 1.80), "mug": (0.15, 1.85)},
    "P7": {"magazine_2": (1.25, 1.56), "magazine_4": (1.25, 1.56)},
    "P8": {"perfume_small": (2.90, 1.29), "perfume_large": (0.15, 0.90)},
    "P22": {"mouse": (2.43, 0.164 + cm(15) + 0.10)},
}

# READING: (id, the MET layout's moves at the 1.5 m reading): each must PASS
# too (1 cm = 0.02 units).
CM15 = 0.02
READING = {
    "P17": {"glass_1": (1.476, 0.544 + 5 * CM15 + 0.09)},
    "P18": {"mouse": (0.776 - 3 * CM15 - 0.075, 0.364)},
    "P19": {"vase": (1.509, 0.614 + 2 * CM15 + 0.15)},
    "P20": {"lipstick": (1.206 - 2.54 * CM15 - 0.03, 0.474)},
    "P21": _shift("dining_two", HERS, -20 * CM15, 0.0),
    "P22": {"mouse": (2.43, 0.364 + 15 * CM15)},
    "P23": {"candle_1": (1.212, 1.082 - 10 * CM15)},
    "P24": {"lipstick": (1.80, 0.402), "makeup_brush": (1.80 - 5 * CM15,
                                                        0.409)},
    "P29": {**P29_MET, "fork_1": (1.134, 2.54 * CM15 + 0.22),
            "knife_1": (1.779, 2.54 * CM15 + 0.22),
            "spoon_1": (1.939, 2.54 * CM15 + 0.20)},
}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "P1": "two-thirds along from the left-hand end",
    "P2": "lamp a quarter in from the left end, mug a quarter in frm "
          "the right end",
    "P3": "centred on the right half instead, smack in the middle of that "
          "half",
    "P4": "one quarter along the length counting from the left end, and "
          "halfway back",
    "P5": "spread everything out flat, with nothing sitting on top of "
          "anything else",
    "P6": "one in each back corner",
    "P7": "two piles of two, standing side by side",
    "P8": "one at each end",
    "P9": "within 4 inches of the plate's rim",
    "P10": "huddle my mouse mug n lamp together, every one touching "
           "both the others",
    "P11": "no more than 10 cm apart, though each of them should still be "
           "right beside the vase",
    "P12": "all three, within 15 cm of the mirror",
    "P13": "laid out as the mirror image of how we normally do it",
    "P14": "swap the lamp n the mug, lamp where the mug is now and mug where "
           "the lamp is",
    "P15": "shift the tray to where the vase is sitting now",
    "P16": "the perfumes and the skincare to swap sides of the mirror",
    "P17": "about 5 cm between the back of the plate and the front of the "
           "glass, lined up",
    "P18": "3 cm gap between right side of mouse and left side of keyboard",
    "P19": "a finger's width between the tray's back edge and the front of "
           "the vase, lined up",
    "P20": "an inch between the lipstick's right side n the palette's left "
           "side",
    "P21": "about 20 cm further to my left than mine",
    "P22": "about 15cm further back than the keyboard",
    "P23": "roughly 10 cm closer to me than the right-hand one",
    "P24": "about 5 cm more to the left than the lipstick",
    "P25": "pop my glass in front of my plate, between me and the plate",
    "P26": "gotta be right up against the right edge",
    "P27": "park the remote in the back right corner",
    "P28": "belongs over with my skincare. let it sit by the serum, right "
           "next to it",
    "P29": "their bottom end an inch in from the edge nearest me",
    "P30": "nothing at all within 45 cm of that end",
    "P31": "keep a 20 cm strip along the front edge totally clear, nothing "
           "at all in it",
    "P32": "go against that end, about in the middle of it",
}

# Words that mark each kind's phrase (the phrase must match all of a kind's).
MARKERS = {
    1: [r"\b(third|thirds|quarter|halfway|centred|middle)\b",
        r"\b(end|half|back)\b"],
    2: [r"\b(each|two piles|nothing)\b",
        r"\b(corners?|ends?|side by side|on top)\b"],
    3: [r"\b(within|touching|no more than)\b",
        r"(\d+ ?cm|\d+ inches|\b(others|beside|rim|mirror)\b)"],
    4: [r"\b(swap|mirror image|where the)\b"],
    5: [r"\b(between)\b", r"(\d+ ?cm|\binch\b|finger's width)",
        r"\b(back|front|left|right)\b"],
    6: [r"\b(further|closer|more to)\b", r"(\d+ ?cm)",
        r"\b(than)\b"],
    7: [r"\b(pop|gotta|park|belongs over|sit by)\b",
        r"\b(in front of|against|corner|next to)\b"],
    8: [r"\b(nothing at all|an inch in|about in the middle)\b",
        r"\b(edge|end)\b"],
}

# Footprints allowed to overlap in a hand-made layout (things laid on
# others: the default stacks).
STACKS = {("fork", "napkin"), ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine")}

# Near misses that put a thing over another on purpose (a thing a little on
# another, the glass not clear of the plate): those overlaps are allowed
# there only.
NEAR_STACKS = {"P5": {("spoon", "knife")},
               "P25": {("glass", "serving_plate")}}


def _without(objs, *gone):
    return [o for o in objs if o not in gone]


# Layouts missing an object the check needs (id, default key, objects).
MISSING = [
    ("P1", "dining_one", _without(DINING_ONE, "serving_plate_1")),
    ("P2", "study", _without(STUDY, "mug")),
    ("P5", "dining_one", _without(DINING_ONE, "napkin_1")),
    ("P7", "coffee", _without(COFFEE, "magazine_2")),
    ("P8", "dressing", _without(DRESSING, "perfume_large")),
    ("P9", "dining_one", _without(DINING_ONE, "glass_1")),
    ("P10", "study", _without(STUDY, "lamp")),
    ("P11", "coffee", _without(COFFEE, "vase")),
    ("P13", "dining_one", _without(DINING_ONE, "spoon_1")),
    ("P16", "dressing", _without(DRESSING, "serum")),
    ("P21", "dining_two", _without(DINING_TWO, "serving_plate_2")),
    ("P23", "coffee", _without(COFFEE, "candle_1")),
    ("P30", "study", _without(STUDY, "keyboard")),
    ("P31", "coffee", _without(COFFEE, "magazine_4")),
]

ORDER = ["dining", "study", "coffee", "dressing"]
N_KINDS = 8
TWO_DINER_KINDS = (6,)
OTHER_SETS = ("kinds9", "kinds10", "kinds11", "kinds12", "kinds13", "kinds14",
              "heldout5", "heldout6", "heldout7", "heldout8", "heldout9",
              "heldout10", "heldout11", "heldout12")
RUN = 6  # no run of this many words shared with another set
# Stock place words (kinds14's list): a shared run made only of these is not
# a repeat.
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
    if ids != [f"P{i}" for i in range(1, 4 * N_KINDS + 1)]:
        problems.append(f"ids are not P1..P{4 * N_KINDS} in order")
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
        if fams != ORDER:
            problems.append(f"kind {k}: on {fams}, not once on each in "
                            f"the order {ORDER}")
    texts = [r[2].lower() for r in R]
    if len(set(texts)) != len(texts):
        problems.append("duplicate instructions")
    phrases = list(PHRASES.values())
    if len(set(phrases)) != len(phrases):
        problems.append("a kind phrase used twice")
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
             | set(MET) | set(NEAR_MISS) | set(PHRASES) | set(READING)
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
    bad = {p.split(":")[0] for p in problems if p.startswith("P")}
    print(f"repeats: {len(R) - len(bad)}/{len(R)} requests repeat none of "
          f"{n_theirs} instructions of {len(theirs)} sets "
          f"({', '.join(theirs)}) (no {RUN}-word run shared; {stock_runs} "
          "runs of stock place words only)")
    return problems


def near_misses():
    """Every near miss fails (and is feasible); every other way and every
    1.5 m reading passes (and is feasible)."""
    problems = []
    req = {r[0]: r for r in R}
    cases = ([(rid, m, False, f"near miss {i + 1}")
              for rid, ms in NEAR_MISS.items() for i, m in enumerate(ms)]
             + [(rid, m, True, "other way") for rid, m in OTHER_WAY.items()]
             + [(rid, m, True, "1.5 m reading") for rid, m in READING.items()])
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
    print(f"near misses: {n_near} cases, other ways: {len(OTHER_WAY)}, "
          f"1.5 m readings: {len(READING)}")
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
        for moves in ([MET[rid]] + NEAR_MISS[rid]
                      + ([OTHER_WAY[rid]] if rid in OTHER_WAY else [])
                      + ([READING[rid]] if rid in READING else [])):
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
    fault; a thing left at 20 degrees and a non-zero exit are faults."""
    if not os.path.exists(os.path.join(SHARED, "defaults", "check.py")):
        print("faults: no defaults/check.py beside, not tested")
        return []
    cmod = _load("kinds15_check", "check.py")
    problems = []
    for rid, fam, _text, objects in R:
        s = cmod.DEFAULTS_L(layout(default_key(fam, objects), objects,
                                   MET[rid]))
        ok, _m = cmod.CHECKS[rid][1](s)
        why = cmod.faults(0, s)
        if not ok or why or getattr(s, "rid", None) != rid:
            problems.append(f"{rid}: through check.py: {ok}, faults {why}")
    s = cmod.DEFAULTS_L(layout("study", STUDY,
                               {"mouse": (2.92, 0.302, RAD(20))}))
    s.rid = "P26"
    if not any("mouse" in w for w in cmod.faults(0, s)):
        problems.append("faults for P26 do not catch a mouse at 20 degrees")
    if not cmod.faults(3, s) or "exit 3" not in cmod.faults(3, s)[0]:
        problems.append("faults do not catch a non-zero exit")
    print(f"faults: {'ok' if not problems else 'FAIL'} (every MET layout "
          "passes through check.py unfaulted, 20 degrees is askew)")
    return problems


def main():
    print(f"shared helpers from {SHARED}")
    problems = (well_formed() + repeats() + near_misses() + margins()
                + take_one_away() + run_faults())
    fams = {f: sum(r[1] == f for r in R) for f in ORDER}
    print("per family:", fams)
    return selftest(R, CHECKS, MET, S, feasible, problems, MISSING, TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)


if __name__ == "__main__":
    sys.exit(main())
