"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones recorded in ../family_defaults.py (copied from ``setitup arrange
--family F`` on the default request; dining's one-diner default from "Please
set the table for one." on the one-diner objects); this set's author did not
run setitup.  Also checks that the set is well formed: 8 requests per family,
ids CD1-CD8, CS1-CS8, CC1-CC8, CT1-CT8, each family's default objects
exactly, every id in TIES / WARN_ABOUT / CHECKS / MET, the tie kinds from
TIE_KINDS, the warning words quoted verbatim (and in lower case, as the
runner matches them) from the instruction, and that no instruction repeats
one of the earlier held-out sets' (../heldout5, ../heldout6 and ../heldout7
requests.py, when they are there; the other request sets are not opened),
nor shares a run of 6 or more words with one of them (stock phrases about
the table's edges, ends, sides and corners aside, ``STOCK``).

Works both from benchmarks/requests/heldout8/ and from a copy elsewhere (it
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


_req = _load("heldout8_requests", "requests.py")
CHECKS = _load("heldout8_checks", "checks.py").CHECKS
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


_TWO = DEFAULTS["dining_two"][1]
_FIRST = [n for n in _TWO if n.endswith("_1")]
_SECOND = [n for n in _TWO if n.endswith("_2")]
_MAGS = [f"magazine_{i}" for i in range(1, 5)]

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # the glass brought in beside the knife, the spoon out beyond it
    "CD1": {"glass_1": (1.95, 0.30), "spoon_1": (2.2, 0.413)},
    # the setting squeezed up, the glass behind knife and spoon: 0.72 across
    "CD2": {"napkin_1": (1.20, 0.45), "fork_1": (1.20, 0.454),
            "serving_plate_1": (1.465, 0.364), "knife_1": (1.70, 0.452),
            "spoon_1": (1.80, 0.413), "glass_1": (1.75, 0.80)},
    # the knife laid across the plate
    "CD3": {"knife_1": (1.476, 0.364, Q)},
    # every piece's centre at y = 0.43
    "CD4": {"serving_plate_1": (1.476, 0.43), "napkin_1": (1.144, 0.43),
            "fork_1": (1.134, 0.43), "knife_1": (1.779, 0.43),
            "spoon_1": (1.939, 0.43), "glass_1": (2.15, 0.43)},
    # my setting slid right, the guest's slid left: diagonally across
    "CD5": {**_shift("dining_two", _FIRST, dx=0.4),
            **_shift("dining_two", _SECOND, dx=-0.45)},
    # both settings pushed out towards their edges, off the runner
    "CD6": {**_shift("dining_two", _FIRST, dy=-0.15),
            **_shift("dining_two", _SECOND, dy=0.05)},
    # each glass just beyond its own plate
    "CD7": {"glass_1": (1.481, 0.66), "glass_2": (1.468, 1.39)},
    # the guest's knife laid crosswise just beyond my plate
    "CD8": {"knife_2": (1.48, 0.65, Q)},
    # the mouse beside the laptop's right side
    "CS1": {"mouse": (2.2, 0.9)},
    # the keyboard slid under the monitor
    "CS2": {"keyboard": (1.498, 1.771)},
    # the mug in the back right corner
    "CS3": {"mug": (2.75, 1.75)},
    # the lamp at the back, just right of the monitor
    "CS4": {"lamp": (2.45, 1.75)},
    # monitor forward, laptop behind it, lamp out to the right
    "CS5": {"monitor": (1.5, 1.05), "laptop": (1.5, 1.65), "lamp": (2.5, 1.3)},
    # keyboard and mouse slid right
    "CS6": {"keyboard": (1.93, 0.364), "mouse": (2.80, 0.302)},
    # the lamp out at the right end
    "CS7": {"lamp": (2.65, 1.35)},
    # the mug just right of the mouse at the front
    "CS8": {"mug": (2.7, 0.3)},
    # the vase on the magazine pile
    "CC1": {"vase": (0.65, 1.5)},
    # keys to the front left, the remote to the right, both off the tray
    "CC2": {"keys": (0.5, 0.2), "remote_controller": (2.2, 0.3)},
    # the pile turned and laid on the tray, keys and remote in the strip beside it
    "CC3": {**{m: (1.429, 0.314, Q) for m in _MAGS},
            "keys": (1.88, 0.45, Q), "remote_controller": (1.88, 0.15)},
    # both candles just behind the vase
    "CC4": {"candle_1": (1.40, 1.33), "candle_2": (1.66, 1.33)},
    # the remote in front of the vase, in the middle of the table
    "CC5": {"remote_controller": (1.53, 0.75)},
    # the pile pushed into the back left corner
    "CC6": {m: (0.27, 1.63) for m in _MAGS},
    # candle, vase, candle along the back edge
    "CC7": {"candle_1": (1.212, 1.85), "vase": (1.529, 1.83), "candle_2": (1.875, 1.85)},
    # one magazine out at the front left
    "CC8": {"magazine_4": (0.45, 0.40)},
    # the skincare in a row just in front of the mirror
    "CT1": {"moisturiser": (1.15, 1.05), "cleanser": (1.45, 1.05), "serum": (1.70, 1.05)},
    # the jewellery box centred between the palette and the mirror
    "CT2": {"jewellery_box": (1.464, 0.85)},
    # makeup brush and lipstick swapped
    "CT3": {"makeup_brush": (1.64, 0.409), "lipstick": (1.75, 0.402)},
    # everything at the front moved back
    "CT4": {"jewellery_box": (0.424, 0.60), "watch": (0.825, 0.55),
            "palette": (1.406, 0.60), "lipstick": (1.652, 0.60),
            "makeup_brush": (1.744, 0.70), "hairbrush": (2.735, 0.75)},
    # the palette beside the jewellery box, the watch out of its way
    "CT5": {"palette": (0.9, 0.315), "watch": (1.3, 0.25)},
    # small, large, medium
    "CT6": {"perfume_small": (2.06, 1.311), "perfume_large": (2.26, 1.288),
            "perfume_medium": (2.47, 1.29)},
    # the lipstick just in front of the palette
    "CT7": {"lipstick": (1.406, 0.29)},
    # the hairbrush in the back right corner
    "CT8": {"hairbrush": (2.85, 1.15)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "serving_plate"), ("keyboard", "monitor"),
          ("keys", "tray"), ("remote_controller", "tray"), ("magazine", "tray"),
          ("magazine", "magazine"), ("vase", "magazine")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _words(t):
    return re.findall(r"[a-z0-9']+", t.lower())


EARLIER = ("heldout5", "heldout6", "heldout7")


def _earlier_texts():
    """The fifth to seventh held-out sets' instructions, when they are there."""
    texts = []
    for name in EARLIER:
        path = os.path.join(REQ, name, "requests.py")
        if not os.path.exists(path):
            print(f"(no {name}/requests.py beside the helpers: not compared)")
            continue
        mod = runner.load(os.path.dirname(path), f"{name}_requests_for_h8",
                          "requests.py")
        texts += [(name, r[0], r[2]) for r in mod.R]
    return texts


RUN = 6  # a shared run of this many words counts as a repeated phrasing
# Stock words about the table's edges, ends, sides and corners: a shared run made only
# of these (and naming an edge, end, side or corner) is a stock phrase, not a repeat.
STOCK = {"the", "a", "of", "to", "at", "on", "in", "from", "by", "along", "table",
         "front", "back", "left", "right", "far", "hand", "edge", "edges", "end",
         "ends", "side", "sides", "corner", "corners", "desk", "right-hand",
         "left-hand"}
PLACES = {"edge", "edges", "end", "ends", "side", "sides", "corner", "corners"}


def _runs(t, n=RUN):
    w = _words(t)
    return {tuple(w[i:i + n]) for i in range(len(w) - n + 1)}


def _stock(run):
    return set(run) <= STOCK and bool(set(run) & PLACES)


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if len(set(ids)) != len(ids):
        problems.append("duplicate ids")
    prefix = {"dining": "CD", "study": "CS", "coffee": "CC", "dressing": "CT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    expected = {f"{p}{i}" for p in prefix.values() for i in range(1, 9)}
    if set(ids) != expected:
        problems.append(f"ids not CD1-CD8, CS1-CS8, CC1-CC8, CT1-CT8: "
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
            shared = {r for r in mine & _runs(t) if not _stock(r)}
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


# Layouts that lack objects a check needs (id, default key, the objects kept): each
# check must fail on them ("missing ..."), never raise; every id on an empty table too.
_D1 = list(DEFAULTS["dining_one"][1])
MISSING = [("CD2", "dining_one", [n for n in _D1 if n != "glass_1"]),
           ("CD6", "dining_one", _D1),
           ("CD8", "dining_one", _D1),
           ("CS5", "study", ["laptop", "keyboard"]),
           ("CC2", "coffee", ["tray", "keys"]),
           ("CC7", "coffee", ["vase", "candle_1"]),
           ("CC8", "coffee", ["tray", "magazine_1", "magazine_2", "magazine_3"]),
           ("CT4", "dressing", [n for n in DEFAULTS["dressing"][1] if n != "watch"]),
           ("CT6", "dressing", ["perfume_small", "perfume_medium"]),
           *((r[0], default_key(r[1], r[3]), []) for r in R)]


def main():
    print(f"shared helpers from {REQ}")
    return selftest(R, CHECKS, MET, S, feasible,
                    well_formed(), MISSING, TIES)


if __name__ == "__main__":
    sys.exit(main())
