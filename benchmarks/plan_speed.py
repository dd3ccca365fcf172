"""How long the offline planner takes to read a request: ``python -m benchmarks.plan_speed``.

Planning is the step a user waits on before any pose is sampled, and the one issue 28's
reading (clauses, mentions, grammar, accounting) made longer. For every installed family's
default request: the first ``plan`` in this process (cold: the family's data and any model a
clause needs load then) and the median of ``--repeats`` more. With ``--requests DIR``, also
the median over the foreign set's requests (some name objects outside the catalogs, which
loads the sentence encoder once).
"""

from __future__ import annotations

import argparse
import importlib
import statistics
import sys
import time
from pathlib import Path

from setitup import api


def _timed(family: str, instruction: str, objects: list[str], reg) -> float:
    t0 = time.perf_counter()
    api.plan(family, instruction, objects, registry=reg)
    return time.perf_counter() - t0


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--requests", type=Path, help="a foreign request set (foreign_requests.py)")
    args = p.parse_args()
    reg = api.registry()
    warm_all = []
    for name in sorted(reg.families):
        instruction, objects = reg.family(name).default_request()
        cold = _timed(name, instruction, objects, reg)
        warm = [_timed(name, instruction, objects, reg) for _ in range(args.repeats)]
        warm_all += warm
        print(f"{name:<16} cold {cold:.3f} s, warm median {statistics.median(warm):.3f} s "
              f"-- {instruction}")
    print(f"default requests: warm median {statistics.median(warm_all):.3f} s")
    if args.requests:
        sys.path.insert(0, str(args.requests))
        cases = importlib.import_module("foreign_requests").R
        judge = importlib.import_module("check")
        seconds = [_timed(family, text, judge.fix_names(objects), reg)
                   for _, family, text, objects in cases]
        print(f"foreign requests ({len(seconds)}): median {statistics.median(seconds):.3f} s, "
              f"max {max(seconds):.3f} s")


if __name__ == "__main__":
    main()
