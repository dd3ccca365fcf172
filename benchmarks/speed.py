"""Speed side by side with another checkout: ``python -m benchmarks.speed --baseline DIR``.

``DIR`` is a checkout of the code to compare with (e.g. ``git worktree add /tmp/base <rev>``);
it runs with this environment's packages and plugins, its own ``setitup`` and ``cli`` first
on ``PYTHONPATH``. Both trees run on the same machine in the same run, interleaved, so the
ratios hold even when the machine's speed drifts:

1. ``setitup arrange --family dining`` (the README's main command) with seeds 0..``--runs``-1,
   with the renders and with ``--no-render``: wall and grounding seconds (one seed's first
   batch may fail in one tree and not the other, so a single seed says little);
2. grounding (``setitup.grounding.ground``, K = 16, the defaults) of random collision-free
   scenes of 4-32 objects reduced to their active relations (the grounding benchmark's
   scenes): seconds per layout, relations satisfied, graphs fully satisfied;
3. best effort: the same graphs plus a contradiction (``left_of(a, b)`` and ``left_of(b, a)``),
   which no layout meets; its seconds against the satisfiable graph's;
4. with ``--shares 0.5,1``: this tree's dev-case success (dining, coffee, study desk;
   ``--seeds`` seeds) with retry batches of that share of the candidates
   (``GroundingSettings.retry_share``; 1 is the old full-size retry), the figures behind its
   default;
5. the authors' reference layouts (the grounding benchmark's hardest graphs: 10-15 objects,
   20-180 relations each) reduced to their active relations, through ``ground()`` with the
   defaults (everything the arrange pipeline does after planning: batches, refinement,
   polish, retries): graphs fully satisfied, relations, seconds per layout, batches drawn.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks import commit

ROOT = Path(__file__).resolve().parents[1]

CHILD = r"""
import json, sys, time
import numpy as np, torch
torch.set_num_threads(2)
from benchmarks.grounding import random_scene, reference_scenes
from setitup.extract import active_relations
from setitup.grounding import GroundingSettings, ground
from setitup.grounding import report as reports
from setitup.grounding.graph import compile_graph
from setitup.models import GroundRelation
from setitup.registry import get_registry

n, seed, contradict = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3] == "1"
library = dict(get_registry().relations)
# n = 0: the seed-th reference layout (grounded with that seed, as the grounding benchmark does)
posed = reference_scenes()[seed][1] if n == 0 else random_scene(n, seed=1000 * n + seed)
relations = active_relations(posed, library.values())
if contradict:
    a, b = posed.names[0], posed.names[1]
    relations = relations + [GroundRelation.model_validate(["left_of", a, b]),
                             GroundRelation.model_validate(["left_of", b, a])]
scene = posed  # its poses are not used: nothing is fixed, every object is placed anew
graph = compile_graph(scene, relations, library)
for f in graph.factors:
    f.relation.denoiser()  # weights load outside the timed part
t0 = time.perf_counter()
result = ground(scene, relations, library,
                settings=GroundingSettings.create(seed=seed if n == 0 else 0))
seconds = time.perf_counter() - t0
best = result.layout.scene.poses()[None]
s = reports.score(graph, best)
ok = float(s.failed[0] == 0 and s.collisions[0] == 0 and s.off_table[0] == 0)
print(json.dumps({"seconds": seconds, "relations": 1 - int(s.failed[0]) / max(len(relations), 1),
                  "graph": ok, "n_relations": len(relations),
                  "batches": result.seconds["batches"]}))
"""


def _env(tree: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(tree), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    return env


def _child(tree: Path, n: int, seed: int, contradict: bool) -> dict:
    out = subprocess.run([sys.executable, "-c", CHILD, str(n), str(seed), str(int(contradict))],
                         cwd=tree, env=_env(tree), capture_output=True, text=True, check=False)
    if out.returncode != 0:  # a crash is a result too (the baseline can return NaN poses)
        last = (out.stderr.strip().splitlines() or ["?"])[-1]
        print(f"    {tree.name}: {n} objects, graph {seed}, contradiction {contradict}: "
              f"crashed ({last[:120]})", flush=True)
        return {"seconds": float("nan"), "relations": float("nan"), "graph": float("nan"),
                "n_relations": float("nan"), "crashed": True}
    return json.loads(out.stdout.strip().splitlines()[-1])


def _arrange(tree: Path, render: bool, seed: int) -> tuple[float, float, int]:
    """Wall seconds, grounding seconds (``report.timings``) and exit code of one run."""
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-c", "from cli.app import main; main()", "arrange", "--family",
               "dining", "--seed", str(seed), "--out", tmp] + ([] if render else ["--no-render"])
        t0 = time.perf_counter()
        out = subprocess.run(cmd, cwd=tree, env=_env(tree), capture_output=True, check=False)
        wall = time.perf_counter() - t0
        if out.returncode not in (0, 1):
            raise RuntimeError(f"{tree}: arrange failed:\n{out.stderr.decode()[-2000:]}")
        doc = json.loads((Path(tmp) / "layout.json").read_text())
        return wall, doc["report"]["timings"]["ground"], out.returncode


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, required=True, help="checkout to compare with")
    parser.add_argument("--runs", type=int, default=6, help="arrange seeds per tree")
    parser.add_argument("--graphs", type=int, default=3, help="random graphs per size")
    parser.add_argument("--sizes", default="4,8,16,24,32")
    parser.add_argument("--shares", default="", help="e.g. 0.5,1 (section 4)")
    parser.add_argument("--seeds", type=int, default=2, help="seeds per dev case (section 4)")
    parser.add_argument("--skip", default="", help="sections to leave out, e.g. 1,2")
    parser.add_argument("--references", type=int, default=30,
                        help="reference layouts in section 5 (the first N)")
    args = parser.parse_args()
    trees = {"baseline": args.baseline.resolve(), "this": ROOT}
    base_rev = subprocess.run(["git", "-C", str(trees["baseline"]), "rev-parse", "--short",
                               "HEAD"], capture_output=True, text=True).stdout.strip()
    print(f"this tree: commit {commit()} (+ working-tree changes if any); baseline "
          f"{trees['baseline']} at {base_rev or '?'}; {os.cpu_count()} CPUs")

    skip = {int(x) for x in args.skip.split(",") if x}
    print(f"\n1. `setitup arrange --family dining --seed S`, S = 0..{args.runs - 1} (one run "
          "each, the trees alternating): mean and median wall seconds, mean grounding seconds "
          "(report.timings), runs that ended best-effort (exit 1)")
    for render in (() if 1 in skip else (True, False)):
        runs: dict[str, list[tuple[float, float, int]]] = {k: [] for k in trees}
        for seed in range(args.runs):
            for name, tree in trees.items():
                runs[name].append(_arrange(tree, render, seed))
        label = "with renders" if render else "--no-render"
        stat = {k: (statistics.fmean(r[0] for r in v), statistics.median(r[0] for r in v),
                    statistics.fmean(r[1] for r in v), sum(r[2] == 1 for r in v))
                for k, v in runs.items()}
        b, t = stat["baseline"], stat["this"]
        print(f"  {label:<13} baseline mean {b[0]:.2f} s (median {b[1]:.2f}), ground {b[2]:.2f} s,"
              f" {b[3]} best-effort | this mean {t[0]:.2f} s (median {t[1]:.2f}), ground "
              f"{t[2]:.2f} s, {t[3]} best-effort | wall ratio {t[0] / b[0]:.2f}x (median "
              f"{t[1] / b[1]:.2f}x), grounding ratio {t[2] / b[2]:.2f}x", flush=True)

    sizes = [] if 2 in skip else [int(s) for s in args.sizes.split(",")]
    print(f"\n2./3. grounding (ground(), K = 16, defaults), {args.graphs} random graphs per "
          "size; best effort = the same graph plus a contradiction")
    print(f"  {'objects':>7} {'rels':>5} | {'base s':>7} {'this s':>7} {'ratio':>6} | "
          f"{'base rel/ok':>11} {'this rel/ok':>11} | {'best-effort s (base, this)':>27} "
          f"{'this BE / sat':>13}")
    for n in sizes:
        rows: dict[tuple[str, bool], list[dict]] = {}
        for g in range(args.graphs):
            for contradict in (False, True):
                for name, tree in trees.items():
                    rows.setdefault((name, contradict), []).append(
                        _child(tree, n, g, contradict))

        def mean(name, contradict, key, rows=rows):
            values = [r[key] for r in rows[(name, contradict)] if not r.get("crashed")]
            return statistics.fmean(values) if values else float("nan")

        sat = {k: mean(k, False, "seconds") for k in trees}
        be = {k: mean(k, True, "seconds") for k in trees}
        worst = max(b["seconds"] / s["seconds"] for b, s in
                    zip(rows[("this", True)], rows[("this", False)], strict=True))
        crashes = {k: sum(r.get("crashed", False) for c in (False, True) for r in rows[(k, c)])
                   for k in trees}
        print(f"  {n:>7} {mean('this', False, 'n_relations'):>5.0f} | {sat['baseline']:>7.2f} "
              f"{sat['this']:>7.2f} {sat['this'] / sat['baseline']:>5.2f}x | "
              f"{mean('baseline', False, 'relations'):>6.1%}/{mean('baseline', False, 'graph'):.0%}"
              f" {mean('this', False, 'relations'):>6.1%}/{mean('this', False, 'graph'):.0%} | "
              f"{be['baseline']:>13.2f} {be['this']:>13.2f} "
              f"{be['this'] / sat['this']:>6.2f}x (max {worst:.2f}x)"
              + "".join(f"  {k} crashed {v}x" for k, v in crashes.items() if v), flush=True)
    if 5 not in skip:
        references(trees, args.references)
    if args.shares:
        print(f"\n4. dev cases (3 paper families x 5 cases x {args.seeds} seeds) by retry share")
        for share in args.shares.split(","):
            print("  " + shares(float(share), args.seeds), flush=True)


def references(trees: dict[str, Path], count: int) -> None:
    from benchmarks.grounding import reference_scenes

    count = min(count, len(reference_scenes()))
    print(f"\n5. the authors' reference layouts (first {count}) through ground(), defaults, "
          "seed = the layout's index, the trees alternating")
    rows: dict[str, list[dict]] = {k: [] for k in trees}
    for i in range(count):
        for name, tree in trees.items():
            rows[name].append(_child(tree, 0, i, False))
    for name, got in rows.items():
        done = [r for r in got if not r.get("crashed")]
        seconds = [r["seconds"] for r in done]
        print(f"  {name:<9} graphs ok {statistics.fmean(r['graph'] for r in done):.0%}, "
              f"relations {statistics.fmean(r['relations'] for r in done):.1%}, s/layout mean "
              f"{statistics.fmean(seconds):.2f} median {statistics.median(seconds):.2f}, "
              f"batches {statistics.fmean(r.get('batches', float('nan')) for r in done):.2f}"
              f"{f', crashed {len(got) - len(done)}x' if len(done) < len(got) else ''}",
              flush=True)


def shares(share: float, seeds: int) -> str:
    from setitup.arrangement import arrange
    from setitup.grounding import pipeline
    from setitup.registry import get_registry

    create = pipeline.GroundingSettings.create.__func__

    def patched(cls, *a, **k):
        s = create(cls, *a, **k)
        s.retry_share = share
        return s

    pipeline.GroundingSettings.create = classmethod(patched)
    try:
        reg = get_registry()
        ok = n = sat = total = 0
        t0 = time.perf_counter()
        for name in ("dining_table", "coffee_table", "study_desk"):
            for case in reg.family(name).dev_cases():
                for seed in range(seeds):
                    a = arrange(name, case.instruction, scene=case.scene, seed=seed)
                    ok, n = ok + a.ok, n + 1
                    sat, total = sat + a.report.satisfied, total + len(a.report.relations)
        return (f"retry_share {share}: {ok}/{n} layouts ok, {sat}/{total} relations, "
                f"{time.perf_counter() - t0:.0f} s")
    finally:
        pipeline.GroundingSettings.create = classmethod(create)


if __name__ == "__main__":
    main()
