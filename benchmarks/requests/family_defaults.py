"""The families' default objects and their default layouts, shared by the request sets
written against them (heldout, heldout2, kinds2): the objects exactly as the families'
default requests name them, and the poses ``setitup arrange --family F`` gave on them
(dining's one-diner default from "Please set the table for one." on the one-diner
objects), recorded once so that each set's self-test fails the default layout."""

import copy
import math

PI = math.pi

DINING_ONE = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1",
              "glass_1"]
DINING_TWO = [*DINING_ONE, "serving_plate_2", "napkin_2", "fork_2",
              "knife_2", "spoon_2", "glass_2"]
STUDY = ["monitor", "laptop", "keyboard", "mouse", "lamp", "mug"]
COFFEE = ["tray", "keys", "remote_controller", "vase", "candle_1", "candle_2",
          "magazine_1", "magazine_2", "magazine_3", "magazine_4"]
DRESSING = ["mirror", "perfume_small", "perfume_medium", "perfume_large",
            "moisturiser", "cleanser", "serum", "palette", "lipstick",
            "makeup_brush", "hairbrush", "jewellery_box", "watch"]

#: Each family's defaults, in words.
FAMILIES = {
    "dining": "3.0 x 2.0; one setting per diner, plate on the centre column at "
              "the diner's edge, fork on the napkin left of the plate, knife, "
              "spoon, glass in a row right of it; a second diner sits across "
              "at the back, mirrored",
    "study": "3.0 x 2.0; monitor at the back middle, laptop in the middle, "
             "keyboard at the front middle (all on one column), mouse right "
             "of the keyboard, lamp back right just in front of the monitor, "
             "mug at the right edge",
    "coffee": "3.0 x 2.0; tidy storage: tray at the front middle with the "
              "keys left of the remote on it, vase in the centre between two "
              "candles in a row, magazines stacked at the back left",
    "dressing": "3.0 x 1.5; mirror at the back middle, skincare in a row left "
                "of it (moisturiser, cleanser, serum), perfumes sorted small "
                "to large right of it, palette front middle with lipstick and "
                "brush right of it, jewellery box front left with the watch "
                "beside it, hairbrush front right",
}

#: The kinds of default tie a wish can fight.
TIE_KINDS = {
    "on_top": "an object kept on top of another (fork on napkin, keys and "
              "remote on the tray, magazines in a stack)",
    "beside": "an object kept on a given side of another object or of the "
              "table (knife right of the plate, mouse right of the keyboard)",
    "central": "an object kept on the centre column / in the middle of the "
               "table",
    "row": "objects kept in a row or a sorted line (knife-spoon-glass, "
           "candle-vase-candle, perfumes by size, skincare row)",
    "edge": "an object kept at an edge or in a corner (tray at the front "
            "edge, mug at the right edge, jewellery box front left)",
    "aligned": "objects kept aligned or symmetric (plates facing each other, "
               "monitor behind the laptop, palette under the mirror)",
}

#: Default poses [x, y, theta] and sizes [length, depth], with each table's size.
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


def _kind(n):
    head, _, tail = n.rpartition("_")
    return head if tail.isdigit() else n


def layout_problems(s, objects, stacks):
    """Problems of a hand-made layout: off the table, or overlaps that are not one of
    ``stacks`` (pairs of kinds laid one on the other), so each wish is shown doable."""
    bad = []
    for n in objects:
        x0, x1, y0, y1 = s.ext(n)
        if x0 < -1e-6 or y0 < -1e-6 or x1 > s.W + 1e-6 or y1 > s.D + 1e-6:
            bad.append(f"{n} off the table")
    for i, a in enumerate(objects):
        for b in objects[i + 1:]:
            if ((_kind(a), _kind(b)) in stacks
                    or (_kind(b), _kind(a)) in stacks):
                continue
            ax0, ax1, ay0, ay1 = s.ext(a)
            bx0, bx1, by0, by1 = s.ext(b)
            if (min(ax1, bx1) - max(ax0, bx0) > 1e-6
                    and min(ay1, by1) - max(ay0, by0) > 1e-6):
                bad.append(f"{a} overlaps {b}")
    return bad


def default_key(family, objects):
    """Which recorded default a request's objects are (one diner or two at the dining table)."""
    if family == "dining":
        return "dining_two" if "serving_plate_2" in objects else "dining_one"
    return family


def layout(key, objects, moves=None):
    """The recorded default ``key`` on ``objects``, with ``moves`` {name: (x, y[, theta])}."""
    (W, D), objs = DEFAULTS[key]
    doc = {"table": {"length": W, "depth": D}, "objects": []}
    for n in objects:
        pose, size = copy.deepcopy(objs[n])
        if moves and n in moves:
            m = moves[n]
            pose = [m[0], m[1], m[2] if len(m) > 2 else pose[2]]
        doc["objects"].append({"name": n, "pose": pose, "size": size})
    return doc


def checker(table):
    """The ``check(rid, what)`` decorator of a set's checks.py: registers fn in ``table``
    as the check of request rid; a missing object fails the check instead of raising."""
    def check(rid, what):
        """Register fn as the check of request rid; ``what`` says what it tests.

        A missing object fails the check instead of raising."""
        def deco(fn):
            def wrapped(s):
                try:
                    return fn(s)
                except KeyError as e:
                    return False, f"missing object {e}"
            wrapped.__name__ = fn.__name__
            wrapped.__doc__ = fn.__doc__
            table[rid] = (what, wrapped)
            return wrapped
        return deco

    return check


def check_each(requests, checks, met, layout_class, feasible, label=lambda rid: ""):
    """Each request's check on its hand-made "wish met" layout (must pass, and be
    feasible) and on the family's default (must fail); prints a line each, returns how
    many did not."""
    failures = 0
    for rid, fam, _text, objects in requests:
        what, fn = checks[rid]
        key = default_key(fam, objects)
        done = layout_class(layout(key, objects, met[rid]))
        ok_met, m_met = fn(done)
        ok_def, m_def = fn(layout_class(layout(key, objects)))
        clash = feasible(done, objects)
        good = ok_met and not ok_def and not clash
        failures += not good
        print(f"{'ok  ' if good else 'FAIL'} {rid:4s} {label(rid)}met={ok_met!s:5s} "
              f"default={ok_def!s:5s} {what}")
        if not good:
            print(f"       met: {m_met}\n       default: {m_def}")
            if clash:
                print(f"       met layout not feasible: {clash}")
    return failures


def selftest(requests, checks, met, layout_class, feasible, problems, missing, ties,
             label=lambda rid: "", kinds=None, kind_names=()):
    """A set's whole self-test (every set's ``selftest.py`` main): the set's own problems,
    ``check_each``, each check in ``missing`` ((id, default key, objects) of a layout that
    lacks an object) failing rather than raising, the counts per tie kind (and per kind of
    language, with ``kinds``: id -> kind), and the summary line. Returns the exit code."""
    for p in problems:
        print("SET  ", p)
    failures = check_each(requests, checks, met, layout_class, feasible, label=label)
    for rid, key, objs in missing:  # a layout missing an object fails rather than raises
        _what, fn = checks[rid]
        ok, m = fn(layout_class(layout(key, objs)))
        if ok or "missing" not in m:
            failures += 1
            print(f"FAIL missing-object handling ({rid}):", ok, m)
    counts = {}
    for kind, _ in ties.values():
        counts[kind] = counts.get(kind, 0) + 1
    print("per tie kind:", counts)
    if kinds is not None:
        print("per kind of language:", {k: sum(v == k for v in kinds.values())
                                        for k in kind_names})
    n = len(requests)
    print(f"{n - failures}/{n} checks pass their wish-met layout and fail "
          f"the default; {len(problems)} set problems")
    return 1 if failures or problems else 0
