"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones recorded in ../family_defaults.py (copied from ``setitup arrange
--family F`` on the default request; dining's one-diner default from "Please
set the table for one." on the one-diner objects); this set's author did not
run setitup.  Also checks that the set is well formed: 8 requests per family,
ids AD1-AD8, AS1-AS8, AC1-AC8, AT1-AT8, each family's default objects
exactly, every id in TIES / WARN_ABOUT / CHECKS / MET, the tie kinds from
TIE_KINDS, the warning words quoted verbatim (and in lower case, as the
runner matches them) from the instruction, and that no instruction repeats
one of the earlier held-out sets' (../heldout4/requests.py and
../heldout5/requests.py, when they are there; the other request sets are not
opened), nor shares a run of 8 or more words with one of them.

Works both from benchmarks/requests/heldout6/ and from a copy elsewhere (it
then finds the shared helpers in /work/main/benchmarks/requests, or in the
folder named by $SETITUP_REQUESTS).

``S`` is the shared layout class (runner.py), as the runner gives it to the checks.
"""
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def requests_dir():
    """The folder holding runner.py and family_defaults.py: this folder's parent when
    the set sits in benchmarks/requests/, else $SETITUP_REQUESTS or the main checkout's."""
    for d in (os.path.join(HERE, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    sys.exit("cannot find benchmarks/requests (runner.py, family_defaults.py); "
             "set SETITUP_REQUESTS")


REQ = requests_dir()
sys.path.insert(0, REQ)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("heldout6_requests", "requests.py")
CHECKS = _load("heldout6_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT = _req.R, _req.TIES, _req.WARN_ABOUT
FAMILIES, TIE_KINDS = _req.FAMILIES, _req.TIE_KINDS

PI = math.pi
Q = PI / 2  # a quarter turn


S = runner.Layout  # the layout class the runner gives the checks


# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import DEFAULTS, default_key, layout_problems, selftest  # noqa: E402


def _shift(key, names, dx=0.0, dy=0.0):
    """Default poses of ``names`` in ``key``, moved by (dx, dy)."""
    objs = DEFAULTS[key][1]
    return {n: (objs[n][0][0] + dx, objs[n][0][1] + dy) for n in names}


_ONE = list(DEFAULTS["dining_one"][1])
_TWO = DEFAULTS["dining_two"][1]
_FIRST = [n for n in _TWO if n.endswith("_1")]
_SECOND = [n for n in _TWO if n.endswith("_2")]

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # fork to the right of the plate, knife and spoon a little further out
    "AD1": {"fork_1": (1.71, 0.454), "knife_1": (1.82, 0.452),
            "spoon_1": (1.96, 0.413)},
    # the glass just behind the plate
    "AD2": {"glass_1": (1.476, 0.75)},
    # the whole setting 0.8 to the right, the glass behind the spoon
    "AD3": {**_shift("dining_one", [n for n in _ONE if n != "glass_1"], dx=0.8),
            "glass_1": (2.75, 0.80)},
    # the plate further in from the edge
    "AD4": {"serving_plate_1": (1.476, 0.56)},
    # one setting slid to the left, the other to the right
    "AD5": {**_shift("dining_two", _FIRST, dx=-1.0),
            **_shift("dining_two", _SECOND, dx=1.0)},
    # both napkins in one pile at the left end, the forks left where they were
    "AD6": {"napkin_1": (0.5, 1.0, 0.0), "napkin_2": (0.5, 1.0, 0.0)},
    # each setting clear of the centre line
    "AD7": {**_shift("dining_two", _FIRST, dx=-0.75),
            **_shift("dining_two", _SECOND, dx=0.8)},
    # the six pieces of cutlery side by side in the middle
    "AD8": {"fork_1": (1.2, 1.0, 0.0), "fork_2": (1.3, 1.0, 0.0),
            "knife_1": (1.4, 1.0, 0.0), "knife_2": (1.6, 1.0, 0.0),
            "spoon_1": (1.7, 1.0, 0.0), "spoon_2": (1.8, 1.0, 0.0)},
    # monitor to the right, laptop beside it on its left at the back
    "AS1": {"monitor": (1.95, 1.771), "laptop": (0.65, 1.70)},
    # mug out to the right edge, laptop a little to the left
    "AS2": {"mug": (2.8, 0.753), "laptop": (1.45, 0.905)},
    # laptop, lamp and mug back behind the middle
    "AS3": {"laptop": (1.504, 1.27), "lamp": (2.4, 1.4), "mug": (2.7, 1.1)},
    # laptop to the back right, monitor to the left, lamp out of its way
    "AS4": {"laptop": (2.4, 1.65), "monitor": (0.95, 1.771), "lamp": (1.6, 1.3)},
    "AS5": {"lamp": (2.6, 1.5)},
    "AS6": {"mouse": (2.55, 0.302)},
    "AS7": {"lamp": (0.5, 1.771), "mug": (2.55, 1.771)},
    "AS8": {"lamp": (2.4, 0.9)},
    # the magazine pile down at the front, left of the tray
    "AC1": {f"magazine_{i}": (0.7, 0.4) for i in range(1, 5)},
    "AC2": {"remote_controller": (2.1, 0.3)},
    # both candles on the tray's left, keys and remote budged up on its right
    "AC3": {"candle_1": (1.2, 0.314), "candle_2": (1.46, 0.314),
            "keys": (1.75, 0.15), "remote_controller": (1.8, 0.45)},
    "AC4": {"vase": (2.5, 1.0)},
    # the tray (with keys and remote) to the middle, vase and candles to the right
    "AC5": {"tray": (1.5, 1.0), "keys": (1.35, 0.95),
            "remote_controller": (1.65, 1.0), "vase": (2.45, 1.6),
            "candle_1": (2.25, 0.9), "candle_2": (2.65, 0.9)},
    # the magazine pile a quarter turn
    "AC6": {f"magazine_{i}": (0.65, 1.503, Q) for i in range(1, 5)},
    "AC7": {"candle_1": (0.7, 0.85), "candle_2": (2.35, 1.03)},
    # candle, vase, candle from front to back on the middle column
    "AC8": {"candle_1": (1.529, 0.76), "vase": (1.529, 1.05),
            "candle_2": (1.529, 1.35)},
    "AT1": {"perfume_small": (1.0, 0.229)},
    "AT2": {"lipstick": (1.406, 0.70)},
    "AT3": {"makeup_brush": (2.5, 0.376)},
    "AT4": {"watch": (1.85, 1.0)},
    # the medium and the large perfume spread out to the right
    "AT5": {"perfume_medium": (2.3, 1.29), "perfume_large": (2.58, 1.288)},
    # serum, cleanser, moisturiser up the left edge, front to back
    "AT6": {"serum": (0.12, 0.70), "cleanser": (0.13, 0.95),
            "moisturiser": (0.15, 1.30)},
    "AT7": {"mirror": (1.464, 1.10)},
    "AT8": {"perfume_large": (1.5, 0.90)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("napkin", "napkin"), ("candle", "tray")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _words(t):
    return re.findall(r"[a-z0-9']+", t.lower())


def _earlier_texts():
    """The fourth and fifth held-out sets' instructions (../heldout4, ../heldout5),
    when they are there."""
    texts = []
    for name in ("heldout4", "heldout5"):
        path = os.path.join(REQ, name, "requests.py")
        if not os.path.exists(path):
            print(f"(no {name}/requests.py beside the helpers: not compared)")
            continue
        mod = runner.load(os.path.dirname(path), f"{name}_requests_for_h6",
                          "requests.py")
        texts += [(name, r[0], r[2]) for r in mod.R]
    return texts


RUN = 8  # a shared run of this many words counts as a repeated phrasing


def _runs(t, n=RUN):
    w = _words(t)
    return {tuple(w[i:i + n]) for i in range(len(w) - n + 1)}


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if len(set(ids)) != len(ids):
        problems.append("duplicate ids")
    prefix = {"dining": "AD", "study": "AS", "coffee": "AC", "dressing": "AT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    expected = {f"{p}{i}" for p in prefix.values() for i in range(1, 9)}
    if set(ids) != expected:
        problems.append(f"ids not AD1-AD8, AS1-AS8, AC1-AC8, AT1-AT8: "
                        f"{sorted(set(ids) ^ expected)}")
    earlier = _earlier_texts()
    same = {" ".join(_words(t)): (n, i) for n, i, t in earlier}
    for rid, fam, text, objects in R:
        if not rid.startswith(prefix[fam]):
            problems.append(f"{rid}: id prefix does not match {fam}")
        if fam == "dining":
            want = (_req.DINING_ONE if int(rid[2:]) <= 4 else _req.DINING_TWO)
            if list(objects) != list(want):
                problems.append(f"{rid}: objects are not the family's default "
                                f"{'one' if int(rid[2:]) <= 4 else 'two'}-diner set")
        else:
            want = {"study": _req.STUDY, "coffee": _req.COFFEE,
                    "dressing": _req.DRESSING}[fam]
            if list(objects) != list(want):
                problems.append(f"{rid}: objects are not the family's defaults")
        known = DEFAULTS[default_key(fam, objects)][1]
        bad = [o for o in objects if o not in known]
        if bad:
            problems.append(f"{rid}: objects not in the default {bad}")
        key = " ".join(_words(text))
        if key in same:
            problems.append(f"{rid}: repeats {same[key][0]} {same[key][1]}")
        mine = _runs(text)
        for name, oid, t in earlier:
            shared = mine & _runs(t)
            if shared:
                problems.append(f"{rid}: shares the phrasing "
                                f"{' '.join(sorted(shared)[0])!r} with {name} {oid}")
        tables = {"TIES": TIES, "WARN_ABOUT": WARN_ABOUT,
                  "CHECKS": CHECKS, "MET": MET}
        for table, d in tables.items():
            if rid not in d:
                problems.append(f"{rid}: missing from {table}")
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
        if not WARN_ABOUT.get(rid):
            problems.append(f"{rid}: no warning words")
        for words in WARN_ABOUT.get(rid, ()):
            if words.lower() not in text.lower():
                problems.append(f"{rid}: warn words {words!r} not in text")
            if words != words.lower():
                # the runner matches them against lower-cased warnings
                problems.append(f"{rid}: warn words {words!r} not lower case")
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS) | set(MET)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


def main():
    print(f"shared helpers from {REQ}")
    return selftest(R, CHECKS, MET, S, feasible,
                    well_formed(), [("AS1", "study", ["keyboard", "laptop"]),
                     ("AD5", "dining_one", ["serving_plate_1", "glass_1"]),
                     ("AC8", "coffee", ["tray", "vase", "candle_1"]),
                     ("AT6", "dressing", ["mirror", "serum"]),
                     ("AD3", "dining_one", ["serving_plate_1", "fork_1"]),
                     ("AT3", "dressing", ["makeup_brush", "palette"])], TIES)


if __name__ == "__main__":
    sys.exit(main())
