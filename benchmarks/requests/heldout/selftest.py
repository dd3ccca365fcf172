"""Self-test of checks.py without the planner: python3 selftest.py

For every request, the family's default layout (poses copied from
``setitup arrange --family F`` on the default request; dining's one-diner
default from "Please set the table for one." on the one-diner objects) must
FAIL the check, and the same layout with the wished-for object(s) moved by
hand must PASS it.  Also checks that the set is well formed: 8 requests per
family, object names from the defaults, every id in TIES / WARN_ABOUT /
CHECKS, and the warning words quoted verbatim from the instruction.

``S`` is the shared layout class (../runner.py), as the runner gives it to the checks.
"""
import copy
import importlib.util
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import runner  # noqa: E402


def _load(name, filename):
    # by path, so that this folder's requests.py never meets the PyPI
    # "requests" package
    spec = importlib.util.spec_from_file_location(
        name, os.path.join(HERE, filename))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


_req = _load("heldout_requests", "requests.py")
CHECKS = _load("heldout_checks", "checks.py").CHECKS
R, TIES, WARN_ABOUT = _req.R, _req.TIES, _req.WARN_ABOUT
FAMILIES, TIE_KINDS = _req.FAMILIES, _req.TIE_KINDS

PI = math.pi


S = runner.Layout  # the layout class the runner gives the checks


# Default poses [x, y, theta] and sizes [length, depth].
DEFAULTS = {
    "dining_one": ((3.0, 2.0), {
        "serving_plate_1": ([1.476, 0.364, 0.0], [0.36, 0.36]),
        "napkin_1": ([1.144, 0.45, -PI], [0.15, 0.48]),
        "fork_1": ([1.134, 0.454, -PI], [0.09, 0.44]),
        "knife_1": ([1.779, 0.452, PI], [0.09, 0.44]),
        "spoon_1": ([1.939, 0.413, -PI], [0.09, 0.4]),
        "glass_1": ([2.15, 0.26, 0.0], [0.18, 0.18]),
    }),
    "dining_two": ((3.0, 2.0), {
        "serving_plate_1": ([1.481, 0.364, 0.0], [0.36, 0.36]),
        "napkin_1": ([1.147, 0.438, -PI], [0.15, 0.48]),
        "fork_1": ([1.141, 0.446, -PI], [0.09, 0.44]),
        "knife_1": ([1.778, 0.428, PI], [0.09, 0.44]),
        "spoon_1": ([1.942, 0.393, 0.0], [0.09, 0.4]),
        "glass_1": ([2.149, 0.25, 0.0], [0.18, 0.18]),
        "serving_plate_2": ([1.468, 1.681, 0.0], [0.36, 0.36]),
        "napkin_2": ([1.783, 1.673, 0.0], [0.15, 0.48]),
        "fork_2": ([1.795, 1.675, 0.0], [0.09, 0.44]),
        "knife_2": ([1.168, 1.642, 0.0], [0.09, 0.44]),
        "spoon_2": ([1.011, 1.683, 0.0], [0.09, 0.4]),
        "glass_2": ([0.811, 1.768, 0.0], [0.18, 0.18]),
    }),
    "study": ((3.0, 2.0), {
        "monitor": ([1.498, 1.771, 0.0], [1.5, 0.4]),
        "laptop": ([1.504, 0.905, 0.0], [1.02, 0.6]),
        "keyboard": ([1.526, 0.364, 0.0], [1.5, 0.4]),
        "mouse": ([2.43, 0.302, 0.0], [0.15, 0.2]),
        "lamp": ([1.961, 1.4, 0.0], [0.2, 0.3]),
        "mug": ([2.728, 0.753, 0.0], [0.25, 0.25]),
    }),
    "coffee": ((3.0, 2.0), {
        "tray": ([1.509, 0.314, 0.0], [0.9, 0.6]),
        "keys": ([1.416, 0.227, 0.0], [0.21, 0.14]),
        "remote_controller": ([1.626, 0.296, 0.0], [0.15, 0.24]),
        "vase": ([1.529, 1.03, 0.0], [0.3, 0.3]),
        "candle_1": ([1.212, 1.066, 0.0], [0.24, 0.24]),
        "candle_2": ([1.875, 1.082, 0.0], [0.24, 0.24]),
        "magazine_1": ([0.65, 1.503, 0.0], [0.54, 0.74]),
        "magazine_2": ([0.65, 1.503, 0.0], [0.54, 0.74]),
        "magazine_3": ([0.65, 1.503, 0.0], [0.54, 0.74]),
        "magazine_4": ([0.65, 1.503, 0.0], [0.54, 0.74]),
    }),
    "dressing": ((3.0, 1.5), {
        "mirror": ([1.464, 1.33, 0.0], [1.0, 0.25]),
        "perfume_small": ([2.059, 1.311, 0.0], [0.12, 0.12]),
        "perfume_medium": ([2.216, 1.29, 0.0], [0.16, 0.16]),
        "perfume_large": ([2.414, 1.288, 0.0], [0.22, 0.22]),
        "moisturiser": ([0.355, 1.292, 0.0], [0.25, 0.25]),
        "cleanser": ([0.627, 1.248, 0.0], [0.15, 0.15]),
        "serum": ([0.829, 1.246, 0.0], [0.12, 0.12]),
        "palette": ([1.406, 0.474, 0.0], [0.4, 0.25]),
        "lipstick": ([1.652, 0.402, 0.0], [0.06, 0.06]),
        "makeup_brush": ([1.744, 0.409, 0.0], [0.05, 0.5]),
        "hairbrush": ([2.735, 0.376, 0.0], [0.2, 0.6]),
        "jewellery_box": ([0.424, 0.315, 0.0], [0.5, 0.35]),
        "watch": ([0.825, 0.229, 0.0], [0.15, 0.2]),
    }),
}

# The hand-made "wish met" layouts: the default with these objects moved
# to (x, y) or (x, y, theta).
MET = {
    "HD1": {"fork_1": (0.98, 0.45)},
    "HD2": {"napkin_1": (1.78, 0.43), "fork_1": (1.14, 0.45)},
    "HD3": {"glass_1": (0.85, 0.40)},
    "HD4": {"knife_1": (1.94, 0.43), "spoon_1": (1.78, 0.41)},
    "HD5": {n: (x - 1.0, y) for n, x, y in [
        ("serving_plate_1", 1.476, 0.364), ("napkin_1", 1.144, 0.45),
        ("fork_1", 1.134, 0.454), ("knife_1", 1.779, 0.452),
        ("spoon_1", 1.939, 0.413), ("glass_1", 2.15, 0.26)]},
    "HD6": {n: (x + 1.0, y) for n, x, y in [
        ("serving_plate_2", 1.468, 1.681), ("napkin_2", 1.783, 1.673),
        ("fork_2", 1.795, 1.675), ("knife_2", 1.168, 1.642),
        ("spoon_2", 1.011, 1.683), ("glass_2", 0.811, 1.768)]},
    "HD7": {"knife_2": (1.80, 1.67), "napkin_2": (1.14, 1.67),
            "fork_2": (1.14, 1.67)},
    "HD8": {"glass_1": (1.48, 0.75)},
    "HS1": {"mouse": (0.60, 0.36)},
    "HS2": {"laptop": (0.70, 0.95)},
    "HS3": {"lamp": (0.35, 1.75)},
    "HS4": {"mug": (2.25, 1.40)},
    "HS5": {"laptop": (0.70, 1.00), "monitor": (2.05, 1.30),
            "lamp": (2.70, 1.80)},
    "HS6": {"keyboard": (2.10, 0.36), "mouse": (0.60, 0.36)},
    "HS7": {"lamp": (0.55, 1.75)},
    "HS8": {"mug": (0.40, 0.75)},
    "HC1": {"remote_controller": (2.10, 0.30)},
    "HC2": {"magazine_1": (0.30, 1.60), "magazine_2": (0.87, 1.60),
            "magazine_3": (1.44, 1.60), "magazine_4": (2.01, 1.60)},
    "HC3": {"vase": (2.40, 1.03), "candle_1": (2.10, 1.03),
            "candle_2": (2.70, 1.03)},
    "HC4": {"candle_1": (0.90, 0.95), "candle_2": (1.18, 1.03)},
    "HC5": {"tray": (1.51, 1.65), "keys": (1.42, 1.57),
            "remote_controller": (1.63, 1.64)},
    "HC6": {"tray": (0.55, 0.35), "keys": (0.46, 0.27),
            "remote_controller": (0.67, 0.34)},
    "HC7": {"keys": (1.80, 0.30), "remote_controller": (1.50, 0.30)},
    "HC8": {m: (2.45, 0.45) for m in
            ("magazine_1", "magazine_2", "magazine_3", "magazine_4")},
    "HT1": {"mirror": (0.55, 1.33), "moisturiser": (1.20, 1.29),
            "cleanser": (1.45, 1.25), "serum": (1.65, 1.25)},
    "HT2": {"perfume_large": (2.09, 1.29), "perfume_medium": (2.30, 1.29),
            "perfume_small": (2.46, 1.31)},
    "HT3": {"jewellery_box": (2.745, 1.28), "perfume_small": (2.03, 1.31),
            "perfume_medium": (2.18, 1.29), "perfume_large": (2.38, 1.29),
            "watch": (0.42, 0.32)},
    "HT4": {"watch": (0.42, 0.32)},
    "HT5": {"hairbrush": (1.46, 1.00, PI / 2)},
    "HT6": {"moisturiser": (0.98, 0.47)},
    "HT7": {"palette": (2.00, 0.47), "lipstick": (2.25, 0.40),
            "makeup_brush": (2.34, 0.41)},
    "HT8": {"lipstick": (1.41, 0.20)},
}


def default_key(family, objects):
    if family == "dining":
        return "dining_two" if "serving_plate_2" in objects else "dining_one"
    return family


def layout(key, objects, moves=None):
    (W, D), objs = DEFAULTS[key]
    doc = {"table": {"length": W, "depth": D}, "objects": []}
    for n in objects:
        pose, size = copy.deepcopy(objs[n])
        if moves and n in moves:
            m = moves[n]
            pose = [m[0], m[1], m[2] if len(m) > 2 else pose[2]]
        doc["objects"].append({"name": n, "pose": pose, "size": size})
    return doc


# Footprints allowed to overlap in a "wish met" layout (things laid on others).
STACKS = {("fork", "napkin"), ("knife", "napkin"), ("keys", "tray"),
          ("remote_controller", "tray"), ("watch", "jewellery_box"),
          ("magazine", "magazine")}


def _kind(n):
    head, _, tail = n.rpartition("_")
    return head if tail.isdigit() else n


def feasible(s, objects):
    """Problems of a hand-made layout: off the table, or overlaps that are
    not an intended stack (so each wish is shown to be physically doable)."""
    bad = []
    for n in objects:
        x0, x1, y0, y1 = s.ext(n)
        if x0 < -1e-6 or y0 < -1e-6 or x1 > s.W + 1e-6 or y1 > s.D + 1e-6:
            bad.append(f"{n} off the table")
    for i, a in enumerate(objects):
        for b in objects[i + 1:]:
            if ((_kind(a), _kind(b)) in STACKS
                    or (_kind(b), _kind(a)) in STACKS):
                continue
            ax0, ax1, ay0, ay1 = s.ext(a)
            bx0, bx1, by0, by1 = s.ext(b)
            if (min(ax1, bx1) - max(ax0, bx0) > 1e-6
                    and min(ay1, by1) - max(ay0, by0) > 1e-6):
                bad.append(f"{a} overlaps {b}")
    return bad


def well_formed():
    problems = []
    ids = [r[0] for r in R]
    if len(set(ids)) != len(ids):
        problems.append("duplicate ids")
    prefix = {"dining": "HD", "study": "HS", "coffee": "HC", "dressing": "HT"}
    for fam in FAMILIES:
        n = sum(1 for r in R if r[1] == fam)
        if n != 8:
            problems.append(f"{fam}: {n} requests, not 8")
    for rid, fam, text, objects in R:
        if not rid.startswith(prefix[fam]):
            problems.append(f"{rid}: id prefix does not match {fam}")
        known = DEFAULTS[default_key(fam, objects)][1]
        bad = [o for o in objects if o not in known]
        if bad:
            problems.append(f"{rid}: objects not in the default {bad}")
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
    extra = (set(TIES) | set(WARN_ABOUT) | set(CHECKS)) - set(ids)
    if extra:
        problems.append(f"ids without a request: {sorted(extra)}")
    return problems


def main():
    problems = well_formed()
    for p in problems:
        print("SET  ", p)
    failures = 0
    for rid, fam, _text, objects in R:
        what, fn = CHECKS[rid]
        key = default_key(fam, objects)
        met = S(layout(key, objects, MET[rid]))
        ok_met, m_met = fn(met)
        ok_def, m_def = fn(S(layout(key, objects)))
        clash = feasible(met, objects)
        good = ok_met and not ok_def and not clash
        failures += not good
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} met={ok_met!s:5s} "
              f"default={ok_def!s:5s} {what}")
        if not good:
            print(f"       met: {m_met}\n       default: {m_def}")
            if clash:
                print(f"       met layout not feasible: {clash}")
    # a layout missing an object fails rather than raises
    what, fn = CHECKS["HS1"]
    ok, m = fn(S(layout("study", ["keyboard"])))
    if ok or "missing" not in m:
        failures += 1
        print("FAIL missing-object handling:", ok, m)
    counts = {}
    for kind, _ in TIES.values():
        counts[kind] = counts.get(kind, 0) + 1
    print("per tie kind:", counts)
    n = len(R)
    print(f"{n - failures}/{n} checks pass their wish-met layout and fail "
          f"the default; {len(problems)} set problems")
    return 1 if failures or problems else 0


if __name__ == "__main__":
    sys.exit(main())
