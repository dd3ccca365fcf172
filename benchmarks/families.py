"""Task-family figures: ``python -m benchmarks.families``.

For each family: the share of the offline planner's relations that hold on the authors'
training layouts (the goal is >= 90%) and on the dev reference layouts (not tuned on), and the
functionality score the rules give each reference dev layout.
"""

from __future__ import annotations

from setitup.extract import check_relations
from setitup.registry import get_registry


def held(family, items, relations) -> tuple[int, int]:
    hold = total = 0
    for instruction, scene in items:
        results = check_relations(scene, family.rule_plan(instruction, scene).relations,
                                  relations)
        hold += sum(h for _, h, _ in results)
        total += len(results)
    return hold, total


def main() -> None:
    reg = get_registry()
    print(f"{'family':<14}{'train layouts':>18}{'dev layouts':>16}{'reference functionality':>26}")
    for fam in reg.families.values():
        th, tt = held(fam, [(e.instruction, e.scene) for e in fam.examples()], reg.relations)
        cases = fam.dev_cases()
        dh, dt = held(fam, [(c.instruction, c.scene) for c in cases], reg.relations)
        scores = [fam.score(c.scene, c.parameters) for c in cases]
        checks = sum(len(fam.functionality(c.scene, c.parameters)) for c in cases)
        print(f"{fam.name:<14}{f'{th}/{tt} = {th / tt:.1%}':>18}{f'{dh}/{dt} = {dh / dt:.1%}':>16}"
              f"{f'min {min(scores):.0%} ({checks} checks)':>26}")


if __name__ == "__main__":
    main()
