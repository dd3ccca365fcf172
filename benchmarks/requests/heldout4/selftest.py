"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout must FAIL the check, and the
same layout with the wished-for object(s) moved by hand (``MET``) must PASS
it; the hand-made layout must also be collision-free and on the table (only
things laid on others, ``STACKS``, may overlap).  The default poses are the
ones recorded in ../family_defaults.py (copied from ``setitup arrange
--family F`` on the default request; dining's one-diner default from "Please
set the table for one." on the one-diner objects); this set's author did not
run setitup.  Also checks that the set is well formed: 8 requests per family,
object names from the defaults, every id in TIES / WARN_ABOUT / CHECKS / MET,
the warning words quoted verbatim (and in lower case, as the runner matches
them) from the instruction, and that no instruction repeats one of the
earlier held-out set's (../heldout/requests.py, when it is there).

Works both from benchmarks/requests/heldout4/ and from a copy elsewhere (it
then finds the shared helpers in /work/main/benchmarks/requests, or in the
folder named by $SETITUP_REQUESTS).

``S`` is the shared layout class (runner.py), as the runner gives it to the checks.
"""
import math
import os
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


_req = _load("heldout4_requests", "requests.py")
CHECKS = _load("heldout4_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT = _req.R, _req.TIES, _req.WARN_ABOUT
FAMILIES, TIE_KINDS = _req.FAMILIES, _req.TIE_KINDS

PI = math.pi


S = runner.Layout  # the layout class the runner gives the checks


# Default poses [x, y, theta] and sizes [length, depth].
from family_defaults import DEFAULTS, default_key, layout_problems, selftest  # noqa: E402


def _shift(key, names, dx=0.0, dy=0.0):
    """Default poses of ``names`` in ``key``, moved by (dx, dy)."""
    objs = DEFAULTS[key][1]
    return {n: (objs[n][0][0] + dx, objs[n][0][1] + dy) for n in names}


_TWO = DEFAULTS["dining_two"][1]

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    # knife to the far left past the napkin, fork (off the napkin) where the knife was
    "YD1": {"knife_1": (0.98, 0.45), "fork_1": (1.779, 0.454)},
    # spoon laid across, just beyond the plate
    "YD2": {"spoon_1": (1.476, 0.75, PI / 2)},
    "YD3": {"glass_1": (2.15, 1.05)},
    # spoon and knife change places: plate, spoon, knife
    "YD4": {"spoon_1": (1.779, 0.413), "knife_1": (1.939, 0.452)},
    # both settings along the front, the second laid as the first, further right
    "YD5": {"serving_plate_1": (0.75, 0.364), "napkin_1": (0.42, 0.45),
            "fork_1": (0.41, 0.454), "knife_1": (1.05, 0.452),
            "spoon_1": (1.21, 0.413), "glass_1": (1.42, 0.26),
            "serving_plate_2": (2.2, 0.364), "napkin_2": (1.87, 0.45),
            "fork_2": (1.86, 0.454), "knife_2": (2.5, 0.452),
            "spoon_2": (2.66, 0.413), "glass_2": (2.87, 0.26)},
    # one diner at each short end, cutlery laid along the table's depth
    "YD6": {"serving_plate_1": (0.3, 1.0), "napkin_1": (0.3, 1.33, PI / 2),
            "fork_1": (0.3, 1.33, PI / 2), "knife_1": (0.3, 0.67, PI / 2),
            "spoon_1": (0.3, 0.53, PI / 2), "glass_1": (0.6, 0.4),
            "serving_plate_2": (2.7, 1.0), "napkin_2": (2.7, 0.67, PI / 2),
            "fork_2": (2.7, 0.67, PI / 2), "knife_2": (2.7, 1.33, PI / 2),
            "spoon_2": (2.7, 1.47, PI / 2), "glass_2": (2.4, 1.6)},
    # the far setting slid 0.9 to the right
    "YD7": _shift("dining_two", [n for n in _TWO if n.endswith("_2")], dx=0.9),
    # both glasses together between the settings, right of the middle
    "YD8": {"glass_1": (2.15, 0.86), "glass_2": (2.15, 1.08)},
    "YS1": {"mug": (2.25, 1.4)},
    "YS2": {"lamp": (2.5, 1.75)},
    "YS3": {"mouse": (2.15, 0.905)},
    # monitor brought forward onto the laptop's place, laptop to the back
    "YS4": {"monitor": (1.498, 0.90), "laptop": (1.5, 1.6), "lamp": (2.5, 1.6)},
    "YS5": {"monitor": (1.498, 1.62), "lamp": (2.45, 1.4)},
    "YS6": {"keyboard": (0.76, 0.364)},
    "YS7": {"mouse": (2.4, 0.25), "mug": (2.7, 0.2), "lamp": (2.75, 0.55)},
    # keyboard to the front edge, laptop back, lamp out of its way
    "YS8": {"keyboard": (1.526, 0.21), "laptop": (1.504, 1.08),
            "lamp": (2.45, 1.4)},
    "YC1": {"remote_controller": (0.65, 1.503)},
    "YC2": {"candle_1": (0.85, 0.314), "candle_2": (2.15, 0.314)},
    # keys and remote to the tray's left half, the vase on its right half
    "YC3": {"keys": (1.25, 0.15), "remote_controller": (1.25, 0.45),
            "vase": (1.75, 0.314)},
    "YC4": {m: (0.5, 0.45) for m in
            ("magazine_1", "magazine_2", "magazine_3", "magazine_4")},
    "YC5": {"keys": (1.529, 1.30)},
    # the tray (with keys and remote) pulled 0.186 back
    "YC6": {"tray": (1.509, 0.5), "keys": (1.416, 0.413),
            "remote_controller": (1.626, 0.482)},
    "YC7": {"candle_1": (2.4, 1.5), "candle_2": (2.75, 1.5)},
    "YC8": {"vase": (1.529, 1.83)},
    "YT1": {"perfume_large": (2.13, 1.288), "perfume_medium": (2.33, 1.29),
            "perfume_small": (2.49, 1.311)},
    "YT2": {"watch": (0.424, 0.65)},
    "YT3": {"mirror": (1.464, 0.85)},
    # the skincare row moved in front of the perfumes
    "YT4": {"moisturiser": (2.2, 0.9), "cleanser": (2.5, 0.9),
            "serum": (2.75, 0.9)},
    "YT5": {"hairbrush": (2.85, 1.15)},
    "YT6": {"serum": (1.2, 1.0)},
    # jewellery box to the front middle, palette, lipstick and brush to the left
    "YT7": {"jewellery_box": (1.464, 0.3), "palette": (0.5, 0.3),
            "lipstick": (0.85, 0.55), "makeup_brush": (1.0, 0.35)},
    "YT8": {"palette": (0.95, 0.4), "watch": (1.3, 0.23)},
}


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("keys", "tray"), ("remote_controller", "tray"),
          ("magazine", "magazine"), ("remote_controller", "magazine"),
          ("vase", "tray")}


def feasible(s, objects):
    """Off the table, or overlapping but for this set's ``STACKS``."""
    return layout_problems(s, objects, STACKS)


def _earlier_texts():
    """The earlier held-out set's instructions, when ../heldout/requests.py is there."""
    path = os.path.join(REQ, "heldout", "requests.py")
    if not os.path.exists(path):
        return set()
    mod = runner.load(os.path.dirname(path), "heldout_requests_for_h4",
                      "requests.py")
    return {" ".join(r[2].lower().split()) for r in mod.R}


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if len(set(ids)) != len(ids):
        problems.append("duplicate ids")
    prefix = {"dining": "YD", "study": "YS", "coffee": "YC", "dressing": "YT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    earlier = _earlier_texts()
    for rid, fam, text, objects in R:
        if not rid.startswith(prefix[fam]):
            problems.append(f"{rid}: id prefix does not match {fam}")
        known = DEFAULTS[default_key(fam, objects)][1]
        bad = [o for o in objects if o not in known]
        if bad:
            problems.append(f"{rid}: objects not in the default {bad}")
        if " ".join(text.lower().split()) in earlier:
            problems.append(f"{rid}: repeats an earlier held-out instruction")
        tables = {"TIES": TIES, "WARN_ABOUT": WARN_ABOUT,
                  "CHECKS": CHECKS, "MET": MET}
        for table, d in tables.items():
            if rid not in d:
                problems.append(f"{rid}: missing from {table}")
        if rid in TIES and TIES[rid][0] not in TIE_KINDS:
            problems.append(f"{rid}: unknown tie kind {TIES[rid][0]}")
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
                    well_formed(), [("YS1", "study", ["keyboard", "laptop"]),
                     ("YD8", "dining_one", ["serving_plate_1", "glass_1"])], TIES)

if __name__ == "__main__":
    sys.exit(main())
