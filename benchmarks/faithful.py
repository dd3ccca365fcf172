"""How much of the authors' own layouts our layouts keep: ``python -m benchmarks.faithful``.

For each dev case of every family with reference layouts, the case is arranged from its
objects and instruction alone (the offline planner, ``--seeds``). The relations that hold in
the authors' hand-placed layout of the case are read with the authors' rules as we read them
(``setitup.evaluation.authors.extract``, independent of the relation plugins), and so are the
relations that hold in ours. Printed: the share of the authors' relations ours keep, per case
and per relation type, and the relations ours hold that the authors' layout does not.

No relation is judged incidental here: every relation the reading finds in a reference counts.
"""

from __future__ import annotations

import argparse
import collections
import sys
import time

from benchmarks import commit


def _cases(reg, families: list[str] | None):
    for name in sorted(reg.families):
        if families and name not in families:
            continue
        for case in reg.families[name].dev_cases():
            if case.scene.is_posed:
                yield name, case


def measure(seeds: list[int], families: list[str] | None = None) -> dict:
    from setitup.arrangement import arrange
    from setitup.evaluation.authors import extract
    from setitup.registry import get_registry

    reg = get_registry()
    rows, by_type, extra = [], collections.defaultdict(lambda: [0, 0]), collections.Counter()
    for name, case in _cases(reg, families):
        reference = extract(case.scene)
        objects = case.scene.model_copy(update={"objects": [
            o.model_copy(update={"pose": None}) for o in case.scene.objects]})
        for seed in seeds:
            t0 = time.perf_counter()
            ours = extract(arrange(name, case.instruction, scene=objects, seed=seed,
                                   registry=reg).scene)
            kept = reference & ours
            for relation, _ in reference:
                by_type[relation][1] += 1
            for relation, _ in kept:
                by_type[relation][0] += 1
            extra.update(relation for relation, _ in ours - reference)
            rows.append((name, case.index, seed, len(kept), len(reference),
                         time.perf_counter() - t0))
            print(f"  {name} case {case.index} seed {seed}: {len(kept)}/{len(reference)}",
                  file=sys.stderr, flush=True)
    return {"rows": rows, "by_type": dict(by_type), "extra": dict(extra)}


def report(result: dict, seeds: list[int]) -> str:
    rows = result["rows"]
    kept, total = sum(r[3] for r in rows), sum(r[4] for r in rows)
    lines = [f"python -m benchmarks.faithful --seeds {','.join(map(str, seeds))}   "
             f"(commit {commit()})",
             f"authors' relations kept: {kept}/{total} = {100 * kept / max(total, 1):.1f}%",
             "", "per case (kept/authors')", f"{'family':<16}{'case':>5}{'seed':>5}"
             f"{'kept':>7}{'of':>6}{'share':>8}{'s':>7}"]
    for name, index, seed, k, n, seconds in rows:
        lines.append(f"{name:<16}{index:>5}{seed:>5}{k:>7}{n:>6}{100 * k / max(n, 1):>7.1f}%"
                     f"{seconds:>7.1f}")
    lines += ["", "per relation type (kept/authors')"]
    for relation, (k, n) in sorted(result["by_type"].items(), key=lambda kv: kv[1][0] / kv[1][1]):
        lines.append(f"  {relation:<32}{k:>5}/{n:<5}{100 * k / n:>6.1f}%")
    lines += ["", "held in ours, not in the authors' layout"]
    for relation, count in sorted(result["extra"].items(), key=lambda kv: -kv[1]):
        lines.append(f"  {relation:<32}{count:>5}")
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="0", help="comma-separated (default 0)")
    parser.add_argument("--families", default="", help="comma-separated (default: all)")
    args = parser.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    families = [f for f in args.families.split(",") if f] or None
    sys.stdout.write(report(measure(seeds, families), seeds))
    return 0


if __name__ == "__main__":
    sys.exit(main())
