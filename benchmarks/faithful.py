"""How much of the authors' own layouts our layouts keep: ``python -m benchmarks.faithful``.

For each dev case of every family with reference layouts, the case is arranged from its
objects and instruction alone (the offline planner, ``--seeds``). The relations that hold in
the authors' hand-placed layout of the case are read with the authors' rules as we read them
(``setitup.evaluation.authors.extract``, independent of the relation plugins), and so are the
relations that hold in ours (``--cases examples``: the same for the families' training
examples, each arranged from its own instruction: a second set beside the dev cases, which
most tidiness rules were judged on). Printed: the share of the authors' relations ours
keep, per case and per relation type, and the relations ours hold that the authors' layout
does not.

Every relation the reading finds in a reference counts in the first figure. The second leaves
out those judged incidental by one rule over relation types and roles (``incidental``): a
pairwise alignment or mirror image about the table's centreline (``horizontally_aligned``,
``vertically_aligned``, ``vertical_/horizontal_symmetry_on_table``) between two objects of
different roles in the family's catalog that are not neighbours in the authors' layout (their
boxes farther apart, along x or along y, than the authors' own "immediately beside" gap, 0.3
of the table's scale). Such a pair shares no group and nothing places one by the other, so
their lining up says where each went, not that they belong together: the parent's knife and
the child's plate level across two settings, a lamp and a book at mirrored ends of a desk.
Three-object line symmetries, rows, halves, edges, stacks and every relation between
neighbours or objects of one role always count.
Identical objects are interchangeable, though: the authors' ``beverage_1`` and ours need not be
the same one of six identical cans, so besides the share by name the share is given with ours
relabelled within each group of identical objects (same name but for its number, same
footprint) to keep the most (``best_relabelling``); the per-type table uses the latter.
"""

from __future__ import annotations

import argparse
import collections
import itertools
import sys
import time

from benchmarks import commit


def _cases(reg, families: list[str] | None, which: str = "dev"):
    """``(family, index, instruction, scene)`` of every posed dev case (``which`` "dev") or
    of every training example ("examples": the families' few-shot layouts, numbered from 1)."""
    for name in sorted(reg.families):
        if families and name not in families:
            continue
        family = reg.families[name]
        if which == "examples":
            for i, ex in enumerate(family.examples(), 1):
                yield name, ex.index or i, ex.instruction, ex.scene
            continue
        for case in family.dev_cases():
            if case.scene.is_posed:
                yield name, case.index, case.instruction, case.scene


def interchangeable(scene) -> list[list[str]]:
    """Groups of objects a person would not tell apart: the same name but for its number and
    the same footprint."""
    groups: dict[tuple, list[str]] = collections.defaultdict(list)
    for o in scene.objects:
        stem, _, number = o.name.rpartition("_")
        if stem and number.isdigit():
            groups[(stem, round(o.size[0], 3), round(o.size[1], 3))].append(o.name)
    return [g for g in groups.values() if len(g) > 1]


def _relabel(relations: set, mapping: dict[str, str]) -> set:
    from setitup.evaluation.authors import _key

    return {_key(r, tuple(mapping.get(n, n) for n in objs)) for r, objs in relations}


def best_relabelling(reference: set, ours: set, groups: list[list[str]]) -> set:
    """``ours`` with the names within each group of identical objects permuted to keep the
    most of ``reference``: every permutation of a group of up to six, else swaps while one
    gains; group by group, twice over (a group's best order can depend on another's)."""
    current = ours
    for _ in range(2):
        for group in groups:
            if len(group) <= 6:
                orders = (dict(zip(group, perm, strict=True))
                          for perm in itertools.permutations(group))
            else:
                orders = ({a: b, b: a} for a, b in itertools.combinations(group, 2))
            for mapping in orders:
                relabelled = _relabel(current, mapping)
                if len(reference & relabelled) > len(reference & current):
                    current = relabelled
    return current


#: Pairwise tidiness relations: the ones a rule may judge incidental (see the module's text).
PAIRWISE_TIDY = {"horizontally_aligned", "vertically_aligned", "vertical_symmetry_on_table",
                 "horizontal_symmetry_on_table"}
#: The authors' "immediately beside" gap (their ``left_of``), in table scale units.
NEIGHBOUR_GAP = 0.3


def incidental(reference: set, scene, roles: dict[str, str]) -> set:
    """The reference's relations judged incidental: pairwise tidiness between two objects of
    different roles that are not neighbours in ``scene`` (the authors' layout)."""
    from setitup.evaluation.authors import _frame, boxes

    frame, box = _frame(scene), dict(zip(scene.names, boxes(scene), strict=True))

    def neighbours(a: str, b: str) -> bool:
        u, v = box[a], box[b]
        gap_x = abs(u.cx - v.cx) - (u.w + v.w) / 2
        gap_y = abs(u.cy - v.cy) - (u.h + v.h) / 2
        return gap_x < NEIGHBOUR_GAP * frame.sx and gap_y < NEIGHBOUR_GAP * frame.sy

    return {(relation, objs) for relation, objs in reference if relation in PAIRWISE_TIDY
            and roles[objs[0]] != roles[objs[1]] and not neighbours(*objs)}


def measure(seeds: list[int], families: list[str] | None = None, which: str = "dev",
            tidiness: str = "") -> dict:
    """``tidiness``: "under" (the family's rules) or "instead" (of their aesthetic relations),
    with the offline planner's preferences from people's layouts (``setitup.planning.
    tidiness``: the examples and the dev cases); the case arranged is held out of them."""
    from setitup.arrangement import arrange
    from setitup.evaluation.authors import extract
    from setitup.planning.tidiness import holding_out
    from setitup.registry import get_registry

    reg = get_registry()
    rows, by_type, extra = [], collections.defaultdict(lambda: [0, 0]), collections.Counter()
    judged = collections.defaultdict(lambda: [0, 0])  # per type: incidental kept, incidental
    for name, index, instruction, scene in _cases(reg, families, which):
        reference = extract(scene)
        catalog = reg.families[name].catalog()
        chance = incidental(reference, scene, {o.name: catalog.role_of(o) for o in scene.objects})
        objects = scene.model_copy(update={"objects": [
            o.model_copy(update={"pose": None}) for o in scene.objects]})
        for seed in seeds:
            t0 = time.perf_counter()
            held = ({f"{'example' if which == 'examples' else 'dev'} {index}"}
                    if tidiness else None)
            with holding_out(held, instead=tidiness == "instead"):
                ours = extract(arrange(name, instruction, scene=objects, seed=seed,
                                       registry=reg).scene)
            by_name = len(reference & ours)
            ours = best_relabelling(reference, ours, interchangeable(scene))
            kept = reference & ours
            for relation, _ in reference:
                by_type[relation][1] += 1
            for relation, _ in kept:
                by_type[relation][0] += 1
            extra.update(relation for relation, _ in ours - reference)
            for relation, _ in chance:
                judged[relation][1] += 1
            for relation, _ in chance & kept:
                judged[relation][0] += 1
            rows.append((name, index, seed, len(kept), len(reference),
                         time.perf_counter() - t0, by_name, len(kept - chance),
                         len(reference - chance)))
            print(f"  {name} case {index} seed {seed}: {len(kept)}/{len(reference)} "
                  f"({by_name} by name)", file=sys.stderr, flush=True)
    return {"rows": rows, "by_type": dict(by_type), "extra": dict(extra),
            "incidental": dict(judged), "tidiness": tidiness}


def report(result: dict, seeds: list[int], which: str = "dev") -> str:
    rows = result["rows"]
    kept, total = sum(r[3] for r in rows), sum(r[4] for r in rows)
    by_name = sum(r[6] for r in rows)
    meant_kept, meant = sum(r[7] for r in rows), sum(r[8] for r in rows)
    flag = ("" if which == "dev" else f" --cases {which}") + (
        f" --tidiness {result['tidiness']}" if result.get("tidiness") else "")
    lines = [f"python -m benchmarks.faithful --seeds {','.join(map(str, seeds))}{flag}   "
             f"(commit {commit()})",
             f"authors' relations kept: {kept}/{total} = {100 * kept / max(total, 1):.1f}% "
             f"with identical objects interchangeable; {by_name}/{total} = "
             f"{100 * by_name / max(total, 1):.1f}% by name",
             f"without those judged incidental (pairwise alignment or table symmetry between "
             f"objects of different roles that are not neighbours): {meant_kept}/{meant} = "
             f"{100 * meant_kept / max(meant, 1):.1f}%",
             "", "per case (kept/authors'; 'meant': without the incidental ones)",
             f"{'family':<16}{'case':>5}{'seed':>5}"
             f"{'kept':>7}{'of':>6}{'share':>8}{'by name':>9}{'meant':>8}{'s':>7}"]
    for name, index, seed, k, n, seconds, k_name, mk, m in rows:
        lines.append(f"{name:<16}{index:>5}{seed:>5}{k:>7}{n:>6}{100 * k / max(n, 1):>7.1f}%"
                     f"{100 * k_name / max(n, 1):>8.1f}%{100 * mk / max(m, 1):>7.1f}%"
                     f"{seconds:>7.1f}")
    lines += ["", "per relation type (kept/authors', identical objects interchangeable)"]
    for relation, (k, n) in sorted(result["by_type"].items(), key=lambda kv: kv[1][0] / kv[1][1]):
        lines.append(f"  {relation:<32}{k:>5}/{n:<5}{100 * k / n:>6.1f}%")
    lines += ["", "judged incidental (kept/judged), per relation type"]
    for relation, (k, n) in sorted(result["incidental"].items()):
        lines.append(f"  {relation:<32}{k:>5}/{n:<5}")
    lines += ["", "held in ours, not in the authors' layout"]
    for relation, count in sorted(result["extra"].items(), key=lambda kv: -kv[1]):
        lines.append(f"  {relation:<32}{count:>5}")
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="0", help="comma-separated (default 0)")
    parser.add_argument("--families", default="", help="comma-separated (default: all)")
    parser.add_argument("--cases", choices=("dev", "examples"), default="dev",
                        help="the dev cases (default), or the families' training examples "
                             "arranged from their own instructions")
    parser.add_argument("--tidiness", choices=("under", "instead"), default="",
                        help="with the offline planner's preferences from people's layouts "
                             "(planning.tidiness; off by default, as in the planner), under "
                             "the family's rules or instead of their aesthetic relations; the "
                             "case arranged is held out of them")
    args = parser.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    families = [f for f in args.families.split(",") if f] or None
    sys.stdout.write(report(measure(seeds, families, args.cases, args.tidiness),
                            seeds, args.cases))
    return 0


if __name__ == "__main__":
    sys.exit(main())
