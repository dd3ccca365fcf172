"""How well the offline planner understands requests: ``python -m benchmarks.understanding``.

Runs the request suite of ``tests/planning/request_suite.py`` (requests phrased as people type
them, written before the parser was changed) and prints the share of expected parameters the
planner gets right, per family and per class, the misses, and with ``--geometry`` the
geometric checks on arranged layouts and the arrange wall times.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import defaultdict

from setitup import api
from setitup.arrangement import arrange
from tests.planning.request_suite import (
    HELD_OUT,
    NEW_STYLES,
    SUITE,
    geometric,
    parameter_results,
    resolve,
)


def run(geometry: bool, candidates: int, verbose: bool, suite=SUITE) -> int:
    reg = api.registry()
    right = total = 0
    per: dict[str, list[int]] = defaultdict(lambda: [0, 0])
    misses = []
    for req, name, ok, detail in parameter_results(suite):
        cls = req.id.rsplit("-", 1)[0]
        right, total = right + ok, total + 1
        per[cls][0] += ok
        per[cls][1] += 1
        if not ok:
            misses.append(f"{req.id}: {name} ({detail}) -- {req.instruction}")
    print(f"parameters right: {right}/{total} = {100 * right / total:.1f}% "
          f"over {len(suite)} requests")
    for cls, (r, t) in sorted(per.items()):
        print(f"  {cls:<10} {r:>3}/{t:<3} {100 * r / t:5.1f}%")
    if verbose:
        for m in misses:
            print("  miss", m)
    failed_checks = 0
    if geometry:
        checks = passed = 0
        seconds, best_effort, slow, silent = [], [], [], []
        for req in suite:
            if not req.geometry:
                continue
            t0 = time.perf_counter()
            a = arrange(req.family, req.instruction, req.objects, seed=0,
                        candidates=candidates, registry=reg)
            seconds.append(time.perf_counter() - t0)
            slow.append((seconds[-1], req.id, len(a.scene.objects)))
            if not a.ok:
                best_effort.append(req.id)
            missed = False
            for check in resolve(req, a.scene):
                ok, detail = geometric(check, a.scene)
                checks += 1
                passed += ok
                if not ok:
                    failed_checks += 1
                    missed = True
                    print(f"  geometry miss {req.id}: {check} ({detail}) -- {req.instruction}")
            if missed and a.ok and not a.plan.warnings:
                silent.append(req.id)  # ok, no warning, and the wish not done
        print(f"geometric checks passed: {passed}/{checks} on "
              f"{sum(bool(r.geometry) for r in suite)} arranged requests; best-effort "
              f"layouts: {len(best_effort)} {best_effort}")
        print(f"silent misses (a check failed on an ok layout with no warning): "
              f"{len(silent)} {silent}")
        if not seconds:
            return failed_checks
        print(f"arrange wall time (in-process, K={candidates}): median "
              f"{statistics.median(seconds):.2f}s, max {max(seconds):.2f}s; over 3.5s: "
              + (", ".join(f"{i} ({n} objects) {t:.1f}s" for t, i, n in sorted(slow)[::-1]
                           if t > 3.5) or "none"))
    return failed_checks


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--geometry", action="store_true", help="also arrange and check layouts")
    p.add_argument("--candidates", type=int, default=16)
    p.add_argument("-v", "--verbose", action="store_true", help="list every miss")
    p.add_argument("--held-out", action="store_true",
                   help="the requests written after the parser changes (not tuned to)")
    p.add_argument("--new-styles", action="store_true",
                   help="only the requests written for issue 28 (voice, typos, ...)")
    args = p.parse_args()
    suite = HELD_OUT if args.held_out else NEW_STYLES if args.new_styles else SUITE
    run(args.geometry, args.candidates, args.verbose, suite)


if __name__ == "__main__":
    main()
