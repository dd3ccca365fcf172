"""Measured distances as a refinement energy, on and off: ``python -m benchmarks.distances
[--seeds 0,1,2]``.

The requests of ``benchmarks/requests/kinds`` that say a quantity (QT*), arranged in process
with the distance energy (``grounding.wish_terms``) and without it, alternating per
request and seed. Prints, per request, how many seeds hold the distance wish (its predicate,
``setitup.wishes``) and the layout's status, both ways, and the totals (after one warm-up
pass, so loading the denoisers and the sentence encoder is in neither).
"""

from __future__ import annotations

import argparse
import time

from benchmarks import commit, devsets
from setitup import arrangement


def _requests() -> list[tuple[str, str, str, list[str]]]:
    return [r for r in devsets.load(devsets.KINDS) if r[0].startswith("QT")]


def run_one(family: str, text: str, objects: list[str], seed: int, energy: bool):
    saved = arrangement.wish_terms
    if not energy:
        arrangement.wish_terms = lambda *_args: ()
    try:
        t0 = time.perf_counter()
        a = arrangement.arrange(family, text, objects, seed=seed)
        seconds = time.perf_counter() - t0
    finally:
        arrangement.wish_terms = saved
    held = [w.held for w in a.report.wishes if w.kind == "distance"]
    return all(held) if held else None, a.ok, seconds


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", default="0,1,2")
    args = ap.parse_args(argv)
    seeds = [int(s) for s in args.seeds.split(",")]
    print(f"commit {commit()}; seeds {seeds}; in process, alternating energy on / off")
    for _rid, family, text, objects in _requests():  # warm: models, and the encoder
        run_one(family, text, objects, seeds[0], True)
    totals = {True: [0, 0, 0.0], False: [0, 0, 0.0]}
    for rid, family, text, objects in _requests():
        row = {True: [0, 0], False: [0, 0]}
        for seed in seeds:
            for energy in (True, False):
                held, ok, seconds = run_one(family, text, objects, seed, energy)
                row[energy][0] += bool(held)
                row[energy][1] += bool(ok)
                totals[energy][0] += bool(held)
                totals[energy][1] += bool(ok)
                totals[energy][2] += seconds
        print(f"  {rid}: distance held {row[True][0]}/{len(seeds)} with the energy, "
              f"{row[False][0]}/{len(seeds)} without; status ok {row[True][1]} / "
              f"{row[False][1]}  -- {text[:70]}")
    n = len(_requests()) * len(seeds)
    for energy in (True, False):
        held, ok, seconds = totals[energy]
        print(f"{'with' if energy else 'without'} the energy: distance wishes held {held}/{n}, "
              f"layouts ok {ok}/{n}, {seconds / n:.2f} s a layout")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
