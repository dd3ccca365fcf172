"""Drawing together against one after another: ``python -m benchmarks.together [--pairs 9]
[--baseline DIR]``.

In process, on one torch thread (what a server's worker runs): pairs of the default dining
request at two seeds, drawn together (``arrangement.arrange_together``) and then one after
another (``arrangement.arrange``), alternating, so drift of a shared machine falls on both.
Prints the medians, their ratio and whether every pair drawn together got exactly the poses
its requests get alone.

``--baseline DIR`` (a checkout, e.g. ``git worktree add /tmp/base <rev>``) runs the same in
that tree (its ``setitup`` first on ``PYTHONPATH``) before and after this tree's run, twice.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from benchmarks import commit


def measure(pairs: int) -> str:
    """One tree's line: medians of ``pairs`` alternations."""
    import torch

    from setitup.arrangement import arrange, arrange_together
    from setitup.registry import get_registry

    torch.set_num_threads(1)
    instruction, objects = get_registry().family("dining").default_request()

    def call(seed: int) -> dict:
        return {"family": "dining", "instruction": instruction, "objects": objects,
                "seed": seed}

    arrange_together([call(0), call(1)])  # warm: weights, folded layers, plans
    together, after, same = [], [], True
    for seed in range(pairs):
        t = time.perf_counter()
        drawn = arrange_together([call(seed), call(seed + 100)])
        together.append(time.perf_counter() - t)
        t = time.perf_counter()
        alone = [arrange(**call(seed)), arrange(**call(seed + 100))]
        after.append(time.perf_counter() - t)
        same &= all(d.poses == a.poses for d, a in zip(drawn, alone, strict=True))
    t, a = statistics.median(together), statistics.median(after)
    return (f"together {t:.3f} s, after another {a:.3f} s, ratio {t / a:.3f}; "
            f"drawn together == alone: {same}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=9)
    parser.add_argument("--baseline", type=Path, default=None)
    parser.add_argument("--measure-only", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.measure_only:
        print(measure(args.pairs))
        return
    print(f"commit {commit()}; {args.pairs} pairs of the default dining request, one thread")
    rounds = 2 if args.baseline else 1
    for _ in range(rounds):
        if args.baseline:
            print(f"baseline {args.baseline}: {_run_in(args.baseline, args.pairs)}")
        print(f"this tree: {_run_in(Path.cwd(), args.pairs)}")


def _run_in(tree: Path, pairs: int) -> str:
    """This file run with ``tree``'s packages first (a baseline tree need not have it)."""
    env = dict(os.environ, PYTHONPATH=str(tree.resolve()))
    out = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--measure-only",
                          "--pairs", str(pairs)], env=env, capture_output=True, text=True,
                         check=True, cwd=tree)
    return out.stdout.strip()


if __name__ == "__main__":
    main()
