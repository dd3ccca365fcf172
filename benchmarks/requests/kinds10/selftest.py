"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (the poses recorded in the
shared family_defaults.py, from ``setitup arrange --family F`` on the default
request; dining's one-diner default from "Please set the table for one." on
the one-diner objects) must FAIL the check, and the same layout with the
wished-for object(s) moved by hand (``MET``) must PASS it, with nothing off
the table and no overlap that is not an intended stack (``STACKS``).  For
every request one or more NEAR MISSES (``NEAR_MISS``: feasible, the wish met
but for one part: the distance a little off, both things on one side or one
too far or not level, the nearest noun moved instead of the subject, the
side right but too far or diagonal, one member of the group left behind, the
side right but off centre or the centre right but the wrong side, one thing
of the setting left behind) must FAIL, so every part of the wish is checked;
where the wish allows either way (which of the two goes on which side, the
quarter turn either way) the other way (``OTHER_WAY``) must PASS too.

``STRICT``: every stated length is physically possible at the 1.4 m reading
of the table (1 unit = 46.7 cm): the MET layout meets it at that reading, not
only at the checks' tolerance.

``REPEATS``: no instruction repeats one of the sets heldout5, heldout6,
heldout7 and kinds9 (their requests.py, loaded, never printed), and none
shares a run of 6 or more words with one of theirs.

Also checks that the set is well formed: 28 ids J1-J28 in order, kinds 1-7
in id order with 4 requests each, every kind on at least two families and
kind 7 on dining and study only, every family on at least 6 requests, the
objects exactly a default set (dining: DINING_ONE, or DINING_TWO exactly
where two people sit: J20, J26), every id in KINDS / TIES / WARN_ABOUT /
CHECKS / MET / NEAR_MISS / PHRASES, each request's kind phrase (``PHRASES``)
verbatim in it with its kind's marker words, the warning words quoted
verbatim (lower case), no duplicate instructions; that a layout missing an
object fails rather than raises (``MISSING``, and every check on every
hand-made layout with any one object taken away returns a verdict without
raising, never passing while saying an object is missing); and, where the
shared defaults/check.py is there, that check.py's faults let the quarter
turn pass and catch a thing left askew.

The shared helpers (runner.py, family_defaults.py) are taken from the folder
beside this one (benchmarks/requests/ once kinds10 sits there), else from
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
    sys.exit("kinds10: no runner.py / family_defaults.py beside this folder, "
             "in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds10_requests", "requests.py")
_checks = _load("kinds10_checks", "checks.py")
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

SKIN_FRONT = {"moisturiser": (2.10, 0.20), "cleanser": (2.35, 0.20),
              "serum": (2.52, 0.20)}
FAR_SIDE = {"serving_plate_1": (1.50, 1.636), "napkin_1": (1.85, 1.55, 0.0),
            "fork_1": (1.85, 1.55, 0.0), "knife_1": (1.20, 1.55, 0.0),
            "spoon_1": (1.05, 1.59, 0.0), "glass_1": (0.85, 1.74)}
LEFT_END = {"serving_plate_1": (0.35, 1.00), "napkin_1": (0.30, 1.30, PI / 2),
            "fork_1": (0.30, 1.30, PI / 2), "knife_1": (0.30, 0.72, PI / 2),
            "spoon_1": (0.30, 0.60, PI / 2), "glass_1": (0.70, 0.50)}
RIGHT_END = {"keyboard": (2.75, 1.00, PI / 2), "mouse": (2.45, 1.00),
             "mug": (2.20, 0.30)}
BACK_SIDE = {"monitor": (1.50, 0.25), "keyboard": (1.50, 1.75),
             "mouse": (2.43, 1.75), "lamp": (2.60, 1.20)}

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # 1: a bound on a distance
    "J1": {"glass_1": (2.15, 0.85)},
    "J2": {"mug": (2.728, 0.20)},
    "J3": {"vase": (2.70, 0.40)},
    "J4": {"serum": (2.75, 1.00)},
    # 2: two things round a third
    "J5": {"candle_1": (0.90, 0.314), "candle_2": (2.12, 0.314)},
    "J6": {"mouse": (0.85, 0.90), "mug": (2.20, 0.90)},
    "J7": {"spoon_1": (1.00, 0.45), "glass_1": (1.95, 0.40)},
    "J8": {"lipstick": (1.406, 0.20), "makeup_brush": (1.406, 0.86)},
    # 3: the pronoun is the previous subject
    "J9": {"watch": (2.45, 0.30)},
    "J10": {"lamp": (0.50, 1.30)},
    "J11": {"remote_controller": (2.60, 0.40)},
    "J12": {"knife_1": (1.80, 0.08, PI / 2)},
    # 4: a side of another object
    "J13": {"mug": (0.80, 0.905)},
    "J14": {"vase": (0.85, 0.314)},
    "J15": {"watch": (0.09, 0.30)},
    "J16": {"glass_1": (0.96, 0.364)},
    # 5: a group picked back up
    "J17": {"candle_1": (2.45, 1.70), "candle_2": (2.75, 1.70)},
    "J18": SKIN_FRONT,
    "J19": {"mouse": (0.60, 0.30), "mug": (0.40, 0.75)},
    "J20": {"glass_1": (1.40, 1.00), "glass_2": (1.65, 1.00)},
    # 6: centred on X, on a side of X
    "J21": {"mug": (2.43, 0.60)},
    "J22": {"vase": (0.65, 0.90)},
    "J23": {"perfume_large": (2.735, 0.85)},
    "J24": {"glass_1": (1.779, 0.85)},
    # 7: the speaker's place moved
    "J25": FAR_SIDE,
    "J26": LEFT_END,
    "J27": RIGHT_END,
    "J28": BACK_SIDE,
}

# Near misses: feasible layouts that meet the wish but for one part; each
# must FAIL its check.
NEAR_MISS = {
    # 1: the distance a little off
    "J1": [{"glass_1": (2.15, 0.64)}],                   # 0.55 in
    "J2": [{"mug": (2.728, 0.425)}],                     # 0.30 from the front
    "J3": [{"vase": (2.55, 0.45)}],                      # 0.54 clear
    "J4": [{"serum": (2.44, 1.00)}],                     # 0.50 from the edge
    # 2: both one side, one too far, or one not level
    "J5": [{"candle_1": (0.90, 0.314), "candle_2": (2.12, 0.85)},
           {"candle_1": (0.90, 0.20), "candle_2": (0.90, 0.50)},
           {"candle_1": (0.90, 0.314), "candle_2": (2.50, 0.314)}],
    "J6": [{"mouse": (0.85, 0.90)},
           {"mouse": (0.85, 0.90), "mug": (2.20, 1.40)}],
    "J7": [{"spoon_1": (1.00, 0.45)},
           {"spoon_1": (0.70, 0.45), "glass_1": (1.95, 0.40)}],
    "J8": [{"lipstick": (1.406, 0.20)},
           {"lipstick": (1.406, 0.20), "makeup_brush": (1.80, 0.86)}],
    # 3: the distance off, the nearest noun moved instead, half met
    "J9": [{"watch": (2.26, 0.30)},
           {"perfume_small": (2.45, 0.30)}],             # the perfume moved
    "J10": [{"lamp": (1.20, 1.38)},
            {"monitor": (0.30, 1.20, PI / 2), "lamp": (1.961, 1.40)}],
    "J11": [{"tray": (2.40, 0.314), "keys": (2.30, 0.25),
             "remote_controller": (2.50, 0.30)},          # the tray moved
            {"remote_controller": (0.70, 0.30)}],
    "J12": [{"knife_1": (1.90, 0.95, PI / 2 + RAD(30))}],
    # 4: the side right but too far, or diagonal
    "J13": [{"mug": (0.50, 0.905)}, {"mug": (0.80, 1.40)}],
    "J14": [{"vase": (0.85, 0.80)}, {"vase": (0.55, 0.314)}],
    "J15": [{"watch": (0.30, 0.70)}],
    "J16": [{"glass_1": (0.60, 0.364)}, {"glass_1": (0.96, 0.80)}],
    # 5: one member left behind
    "J17": [{"candle_1": (2.45, 1.70)}],
    "J18": [{k: v for k, v in SKIN_FRONT.items() if k != "serum"}],
    "J19": [{"mouse": (0.60, 0.30)}],
    "J20": [{"glass_1": (1.40, 1.00)}],
    # 6: off centre, the wrong side, or too far
    "J21": [{"mug": (2.58, 0.60)}, {"mug": (2.43, 1.40)}],
    "J22": [{"vase": (0.85, 0.90)}, {"vase": (1.50, 0.90)}],
    "J23": [{"perfume_large": (2.585, 0.85)}],
    "J24": [{"glass_1": (1.779, 0.10)}, {"glass_1": (1.95, 0.85)}],
    # 7: one thing of the place left behind
    "J25": [{k: v for k, v in FAR_SIDE.items() if k != "glass_1"}],
    "J26": [{k: v for k, v in LEFT_END.items() if k != "knife_1"}],
    "J27": [{**RIGHT_END, "mouse": (0.60, 0.30)}],
    "J28": [{k: v for k, v in BACK_SIDE.items() if k != "mouse"}],
}

# The other way round must pass as well.
OTHER_WAY = {
    "J5": {"candle_2": (0.90, 0.314), "candle_1": (2.12, 0.314)},
    "J6": {"mug": (0.80, 0.90), "mouse": (2.10, 0.90)},
    "J7": {"glass_1": (0.96, 0.364)},
    "J8": {"makeup_brush": (1.406, 0.15, PI / 2), "lipstick": (1.406, 0.70)},
    "J12": {"knife_1": (1.80, 0.08, -PI / 2)},
}

INCH, FOOT, HAND = _checks.INCH_CM, _checks.FOOT_CM, _checks.HAND_CM
# STRICT: the stated length at the 1.4 m reading (cm x 3/140), which the MET
# layout meets: ("min" | "max", length in table units).
STRICT = {
    "J1": ("min", cm(30)),
    "J2": ("max", cm(4 * INCH)),
    "J3": ("min", cm(FOOT)),
    "J4": ("max", cm(2 * HAND)),
    "J9": ("max", cm(HAND)),
}

# Each request's phrase of its kind, verbatim (lower case).
PHRASES = {
    "J1": "the glass must stand 30 cm or more in from my edge",
    "J2": "the mug was kept no more than 4 inches back from the desk's front",
    "J3": "could the vase be put at least a foot clear of both candles",
    "J4": "the right side edge of my dressing table is near the window, "
          "light is best there. the serum should be kept within two hand "
          "widths of that edge",
    "J5": "candles one either side of the tray",
    "J6": "can the mouse and the mug flank it, one to the left and one to "
          "the right",
    "J7": "the spoon and the glass could sit one each side of my plate",
    "J8": "one in front of the palette and one behind it",
    "J9": "the watch goes on last, once the perfume is done. could you put "
          "it within a hand's width of the hairbrush",
    "J10": "lamp glares right onto the monitor screen. move it to the left "
           "end",
    "J11": "the remote keeps getting buried under the keys on the tray. "
           "just leave it at the right end",
    "J12": "the knife is pointing straight at the glass, which looks odd. "
           "would you turn it",
    "J13": "the mug go next to the laptop, on its left side",
    "J14": "the vase beside the tray on its left side",
    "J15": "watch next to the jewelery box on its left side",
    "J16": "the glass at the plate's left-hand side",
    "J17": "both of them in the back right corner",
    "J18": "all three at the front",
    "J19": "the pair of them put on the left side of desk",
    "J20": "stick the two of them in the middle, between our plates",
    "J21": "mug straight behind the mouse, centred on it",
    "J22": "the vase in front of the magazine pile, centred with it",
    "J23": "behind the hairbrush, lined up with the middle of it",
    "J24": "the glass behind the knife, centred on the knife",
    "J25": "do my place over on the opposite side of the table",
    "J26": "i'll sit at the left end tonight",
    "J27": "i will be sitting at the right end of the desk",
    "J28": "work from the back side of the desk",
}

# Words that mark each kind's phrase (the phrase must match all of a kind's).
MARKERS = {
    1: [r"\b(cm|inch(es)?|foot|feet|metre|hand widths?|hand's width)\b",
        r"\b(at least|no more than|within|or more)\b",
        r"\b(has to|have to|must|should|could|can|would|be put|be kept|"
        r"was kept|is kept)\b",
        r"\b(in from my edge|(desk|table)'s front|clear of|that edge)\b"],
    2: [r"\bone (to the left and one to the right|either side of|each "
        r"side of|in front of .* and one behind)\b"],
    3: [r"^(the )?\w+\b.*\.\s.*\bit\b"],
    4: [r"\b(next to|beside) the [\w ]+,? on its (left|right) side\b|"
        r"\bat the \w+'s (left|right)-hand side\b"],
    5: [r"\b(both of them|the pair of them|the two of them|all three)\b"],
    6: [r"\b(centred on|centred with|lined up with the middle of)\b",
        r"\b(behind|in front of)\b"],
    7: [r"\b(my place|i'll sit|i will be sitting|work from)\b",
        r"\b(opposite side|left end|right end|back side)\b"],
}
# The antecedent (the previous sentence's subject) and the nearest noun
# before the pronoun, kind 3: the check judges the first.
ANTECEDENT = {"J9": ("watch", "perfume"), "J10": ("lamp", "monitor"),
              "J11": ("remote", "tray"), "J12": ("knife", "glass")}

# Footprints allowed to overlap in a hand-made layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("spoon", "napkin"),
          ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine")}


def _without(objs, *gone):
    return [o for o in objs if o not in gone]


# Layouts missing an object the check needs (id, default key, objects).
MISSING = [
    ("J1", "dining_one", _without(DINING_ONE, "glass_1")),
    ("J3", "coffee", _without(COFFEE, "candle_2")),
    ("J5", "coffee", _without(COFFEE, "tray")),
    ("J8", "dressing", _without(DRESSING, "makeup_brush")),
    ("J12", "dining_one", _without(DINING_ONE, "knife_1")),
    ("J20", "dining_two", _without(DINING_TWO, "glass_2")),
    ("J22", "coffee", _without(COFFEE, "magazine_3")),
    ("J26", "dining_two", _without(DINING_TWO, "spoon_2")),
    ("J27", "study", _without(STUDY, "mouse")),
    ("J25", "dining_one", _without(DINING_ONE, "napkin_1")),
]

ORDER = ["dining", "study", "coffee", "dressing"]
TWO_DINERS = ("J20", "J26")
OTHER_SETS = ("heldout5", "heldout6", "heldout7", "kinds9")
RUN = 6  # no run of this many words shared with another set


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if ids != [f"J{i}" for i in range(1, 29)]:
        problems.append("ids are not J1..J28 in order")
    if sorted(FAMILIES) != sorted(ORDER):
        problems.append(f"families {sorted(FAMILIES)}, not {sorted(ORDER)}")
    for fam in ORDER:
        n = sum(1 for r in R if r[1] == fam)
        if n < 6:
            problems.append(f"{fam}: {n} requests, fewer than 6")
    if sorted(KIND_NAMES) != list(range(1, 8)):
        problems.append("KIND_NAMES is not kinds 1..7")
    ks = [KINDS.get(r[0]) for r in R]
    if ks != sorted(ks, key=lambda k: (k is None, k or 0)):
        problems.append("kinds not in id order")
    for k in KIND_NAMES:
        n = sum(1 for v in KINDS.values() if v == k)
        if n != 4:
            problems.append(f"kind {k}: {n} requests, not 4")
        fams = {r[1] for r in R if KINDS.get(r[0]) == k}
        if len(fams) < 2:
            problems.append(f"kind {k}: on {len(fams)} family")
        if k == 7 and not fams <= {"dining", "study"}:
            problems.append(f"kind 7 on {sorted(fams)}: dining and study only")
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
        if k == 1 and rid not in STRICT:
            problems.append(f"{rid}: a stated length without STRICT")
        if k == 3:
            subj, near = ANTECEDENT.get(rid, ("?", "?"))
            first, _, second = low.partition(". ")
            pron = re.search(r"\bit\b", second)
            if (not first.startswith(("the " + subj, subj)) or not pron
                    or near not in first or first.rfind(near) < first.find(subj)):
                problems.append(f"{rid}: the subject {subj!r} does not open "
                                f"the sentence before the pronoun, or the "
                                f"nearer noun {near!r} is not after it")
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
             | set(ANTECEDENT)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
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
    bad = {p.split(":")[0] for p in problems if p.startswith("J")}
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
    """The MET layout meets each stated length at the 1.4 m reading."""
    problems = []
    req = {r[0]: r for r in R}
    for rid, (way, length) in STRICT.items():
        _rid, fam, _text, objects = req[rid]
        s = S(layout(default_key(fam, objects), objects, MET[rid]))
        v = MEASURES[rid](s)
        if way == "min":
            good, how = v >= length, f">= {length:.3f}"
        else:
            good, how = v <= length, f"<= {length:.3f}"
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} strict (1.4 m): "
              f"{v:.3f} {how}")
        if not good:
            problems.append(f"{rid}: the stated length {length:.3f} not met "
                            f"at 1.4 m by the hand-made layout ({v:.3f})")
    return problems


def margins():
    """The default fails by a clear margin: for each stated length, the
    default's measure is at least 0.1 (~4.7 cm) on the wrong side."""
    problems = []
    req = {r[0]: r for r in R}
    for rid, fn in MEASURES.items():
        _rid, fam, _text, objects = req[rid]
        v = fn(S(layout(default_key(fam, objects), objects)))
        way, length = STRICT[rid]
        wrong = (length - v) if way == "min" else (v - length)
        if wrong < 0.1:
            problems.append(f"{rid}: the default misses the length by only "
                            f"{wrong:.3f}")
    print(f"margins: {len(MEASURES) - len(problems)}/{len(MEASURES)} stated "
          "lengths missed by the default by 0.1 or more")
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
    """check.py's faults: the quarter turns (J12, J26, J27, J8's other way)
    are not askew; a thing left at 20 degrees is."""
    if not os.path.exists(os.path.join(SHARED, "defaults", "check.py")):
        print("faults: no defaults/check.py beside, not tested")
        return []
    cmod = _load("kinds10_check", "check.py")
    problems = []
    req = {r[0]: r for r in R}
    for rid in ("J12", "J26", "J27"):
        _rid, fam, _text, objects = req[rid]
        s = cmod.DEFAULTS_L(layout(default_key(fam, objects), objects, MET[rid]))
        wrapped = cmod.CHECKS[rid][1]
        ok, _m = wrapped(s)
        why = cmod.faults(0, s)
        if not ok or why or getattr(s, "rid", None) != rid:
            problems.append(f"{rid}: through check.py: {ok}, faults {why}")
    s = cmod.DEFAULTS_L(layout("dining_one", DINING_ONE,
                               {"knife_1": (1.80, 0.08, PI / 2 + RAD(20))}))
    s.rid = "J12"
    if not any("knife_1" in w for w in cmod.faults(0, s)):
        problems.append("faults for J12 do not catch a knife at 20 degrees")
    if not cmod.faults(3, s) or "exit 3" not in cmod.faults(3, s)[0]:
        problems.append("faults do not catch a non-zero exit")
    print(f"faults: {'ok' if not problems else 'FAIL'} (quarter turns pass, "
          "20 degrees is askew)")
    return problems


def main():
    print(f"shared helpers from {SHARED}")
    problems = (well_formed() + repeats() + near_misses() + strict()
                + margins() + take_one_away() + turned_faults())
    return selftest(R, CHECKS, MET, S, feasible, problems, MISSING, TIES,
                    label=lambda rid: f"kind {KINDS[rid]} ", kinds=KINDS,
                    kind_names=KIND_NAMES)


if __name__ == "__main__":
    sys.exit(main())
