"""Pose-grounding benchmark: ``python -m benchmarks.grounding [--graphs N] [--quick]``.

``--refined-only`` runs the first two methods alone (the default path, without the
baselines); ``--prefer-weight W`` sets ``RefineSettings.prefer_weight`` (0: the relations'
preferences off), to compare grounding quality with and without them.

1. Single-relation success of every registered relation's shipped denoiser: the share of 256
   samples (shapes from the relation's generator) its classifier accepts.
2. Composed grounding on satisfiable graphs: posed scenes (the authors' reference layouts from
   ``../shared/data`` and random collision-free scenes of 4-32 objects) are reduced to their
   active relations, and each method must satisfy all of them from scratch:
   - ``diffusion``: the composed annealed-ULA sampler alone (best of K candidates);
   - ``diffusion+refine``: the same samples after the short violation refinement (the default);
   - ``rejection``: uniform random layouts, as many as the sampler evaluates denoisers
     (candidates x sampler steps), best kept;
   - ``optimiser``: the refinement's gradient descent on violations plus physical penalties
     from K random starts (one pass: a fixed amount of work, the time unit below);
   - ``optimiser same time``: random restarts of it until the wall time of
     ``diffusion+refine`` is spent.
   Per object count: share of ground relations satisfied, share of graphs fully satisfied (all
   relations and collision-free and on the table), share of objects collision-free, denoiser
   evaluations, wall seconds per layout, and those seconds as a multiple of the one-pass
   optimiser's on the same graphs in the same run (``x opt``): a figure that carries from one
   machine, or one moment of a shared machine, to another.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from collections import defaultdict
from pathlib import Path

import numpy as np
import torch

from benchmarks import commit
from setitup import geometry
from setitup.diffusion.schedule import Schedule
from setitup.diffusion.train import success_rate
from setitup.extract import active_relations
from setitup.grounding import report as reports
from setitup.grounding.graph import compile_graph
from setitup.grounding.pipeline import GroundingSettings, graph_schedule
from setitup.grounding.refine import refine
from setitup.grounding.sampler import ComposedSampler
from setitup.models import Scene, Table
from setitup.registry import get_registry

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"
SIZES = (4, 8, 12, 16, 24, 32)


def reference_scenes() -> list[tuple[str, Scene]]:
    out = []
    for name in ("paper_layouts_train.json", "paper_layouts_dev_test.json"):
        path = SHARED / name
        if not path.exists():
            continue
        data = json.loads(path.read_text())
        for family, fam in data["families"].items():
            for ex in fam["examples"]:
                objects = [{"name": o["name"], "size": o["size"], "pose": o["pose"]}
                           for o in ex["objects"]]
                scene = Scene.model_validate({"table": fam["table"], "objects": objects})
                out.append((f"{family}/{ex['index']}", scene))
    return out


def random_scene(n: int, seed: int) -> Scene:
    """``n`` household-sized boxes dropped uniformly on a 3 x 2 table without collisions."""
    from setitup.plugin import sample_sizes, sample_thetas

    rng = np.random.default_rng(seed)
    table = Table()
    sizes, poses = [], []
    scale = 1.0
    while len(sizes) < n:
        for _ in range(200):
            s = sample_sizes(rng, (1,))[0] * scale
            th = float(sample_thetas(rng, (1,))[0])
            half = geometry.half_extents(s, th)
            p = np.array([rng.uniform(half[0], table.length - half[0]),
                          rng.uniform(half[1], table.depth - half[1]), th])
            if not sizes or not geometry.overlaps(np.array(sizes), np.array(poses), s, p).any():
                sizes.append(s)
                poses.append(p)
                break
        else:
            scale *= 0.9  # crowded: smaller objects from here on
    objects = [{"name": f"obj_{i}", "size": list(s), "pose": list(p)}
               for i, (s, p) in enumerate(zip(sizes, poses, strict=True))]
    return Scene.model_validate({"table": table.model_dump(), "objects": objects})


def single_relation(relations) -> dict[str, float]:
    out = {}
    for rel in relations:
        model = rel.denoiser()
        steps = int(rel.denoiser_metadata().schedule["steps"])
        out[rel.name] = success_rate(rel, model, Schedule.cosine(steps), 256, 50, seed=1)
    return out


def uniform_layouts(graph, count: int, rng: np.random.Generator) -> np.ndarray:
    t = graph.scene.table
    n = graph.num_objects
    theta = np.where(rng.uniform(size=(count, n)) < 0.8, 0.0,
                     rng.uniform(-np.pi, np.pi, (count, n)))
    half = geometry.half_extents(graph.sizes[None], theta)
    x = half[..., 0] + rng.uniform(size=(count, n)) * np.maximum(t.length - 2 * half[..., 0], 0)
    y = half[..., 1] + rng.uniform(size=(count, n)) * np.maximum(t.depth - 2 * half[..., 1], 0)
    return np.stack([x, y, theta], -1)


def measure(graph, poses: np.ndarray) -> dict[str, float]:
    s = reports.score(graph, poses[None])
    n_rel = len(graph.relations)
    hit = np.zeros(graph.num_objects, bool)
    bad = graph.pairs[s.penetration[0] > reports.COLLISION_TOL]
    hit[bad.reshape(-1)] = True
    return {"relations": (n_rel - int(s.failed[0])) / max(n_rel, 1),
            "graph": float(s.failed[0] == 0 and s.collisions[0] == 0 and s.off_table[0] == 0),
            "collision_free": 1 - hit.mean()}


def run_graph(scene: Scene, library, settings: GroundingSettings, seed: int,
              refined_only: bool = False):
    relations = active_relations(scene, library.values())
    graph = compile_graph(scene, relations, library)
    settings.sampler.seed = seed
    out = {}
    t0 = time.perf_counter()
    sampler = ComposedSampler(graph, graph_schedule(graph), settings.sampler)
    raw = sampler.sample()
    t1 = time.perf_counter()
    best = raw[reports.score(graph, raw).order()[0]]
    out["diffusion"] = {**measure(graph, best), "seconds": t1 - t0,
                        "evals": sampler.stats.factor_evaluations}
    refined, _ = refine(graph, raw, settings.refine)
    t2 = time.perf_counter()
    best = refined[reports.score(graph, refined).order()[0]]
    budget = t2 - t0
    out["diffusion+refine"] = {**measure(graph, best), "seconds": budget,
                               "evals": sampler.stats.factor_evaluations}
    if refined_only:
        return len(relations), out
    rng = np.random.default_rng(seed)
    layouts = settings.sampler.candidates * sampler.stats.steps
    t3 = time.perf_counter()
    cand = np.concatenate([uniform_layouts(graph, 256, rng) for _ in range(-(-layouts // 256))])
    cand = cand[:layouts]
    best = cand[reports.score(graph, cand).order()[0]]
    out["rejection"] = {**measure(graph, best), "seconds": time.perf_counter() - t3,
                        "evals": 0}
    t4 = time.perf_counter()
    pool = [refine(graph, uniform_layouts(graph, settings.sampler.candidates, rng),
                   settings.refine)[0]]
    one = time.perf_counter() - t4
    best = pool[0][reports.score(graph, pool[0]).order()[0]]
    out["optimiser"] = {**measure(graph, best), "seconds": one, "evals": 0}
    while time.perf_counter() - t4 < budget:
        start = uniform_layouts(graph, settings.sampler.candidates, rng)
        pool.append(refine(graph, start, settings.refine)[0])
    pool = np.concatenate(pool)
    best = pool[reports.score(graph, pool).order()[0]]
    out["optimiser same time"] = {**measure(graph, best), "seconds": time.perf_counter() - t4,
                                  "evals": 0}
    return len(relations), out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--graphs", type=int, default=8, help="random graphs per object count")
    parser.add_argument("--quick", action="store_true", help="2 graphs per size, up to 16 objects")
    parser.add_argument("--skip-single", action="store_true")
    parser.add_argument("--refined-only", action="store_true",
                        help="only diffusion and diffusion+refine (no baselines)")
    parser.add_argument("--prefer-weight", type=float, default=None,
                        help="RefineSettings.prefer_weight (0: relations' preferences off)")
    args = parser.parse_args()
    torch.set_num_threads(max(1, min(2, os.cpu_count() or 1)))
    reg = get_registry()
    library = dict(reg.relations)
    if not args.skip_single:
        rates = single_relation(library.values())
        print("Single-relation success (256 samples, 50 levels, temperature 0.5)")
        for name, r in rates.items():
            print(f"  {name:<30}{r:>8.1%}")
        print(f"  {'lowest':<30}{min(rates.values()):>8.1%}\n")
    sizes = SIZES[:4] if args.quick else SIZES
    per_size = 2 if args.quick else args.graphs
    suites: list[tuple[str, Scene]] = [] if args.quick else reference_scenes()
    suites += [(f"random/{n}", random_scene(n, seed=1000 * n + i))
               for n in sizes for i in range(per_size)]
    settings = GroundingSettings()
    if args.prefer_weight is not None:
        settings.refine.prefer_weight = args.prefer_weight
    rows = defaultdict(lambda: defaultdict(list))
    for i, (label, scene) in enumerate(suites):
        n_rel, result = run_graph(scene, library, settings, seed=i,
                                  refined_only=args.refined_only)
        group = "reference" if not label.startswith("random") else f"{len(scene.objects)} objects"
        for method, m in result.items():
            rows[group][method].append(m)
        rows[group]["_relations"].append({"n": n_rel})
        print(f"  {label:<22}{len(scene.objects):>3} objects {n_rel:>4} relations  " + "  ".join(
            f"{k} {v['relations']:.0%}/{v['graph']:.0f}" for k, v in result.items()), flush=True)
    print(f"\nComposed grounding (K={settings.sampler.candidates}, "
          f"{settings.sampler.levels} levels x {settings.sampler.ula_steps} steps = "
          f"{settings.sampler.steps} sampler steps, refine {settings.refine.iterations} iters, "
          f"prefer_weight {settings.refine.prefer_weight})")
    head = (f"{'graphs':<12}{'n':>3}{'rels':>6} {'method':<21}{'rel sat':>8}{'graph ok':>9}"
            f"{'coll-free':>10}{'evals':>8}{'s/layout':>9}{'x opt':>7}")
    print(head)
    for group, methods in rows.items():
        n = len(methods["_relations"])
        mean_rel = np.mean([r["n"] for r in methods["_relations"]])
        unit = (float(np.mean([m["seconds"] for m in methods["optimiser"]]))
                if "optimiser" in methods else None)
        for method, ms in methods.items():
            if method == "_relations":
                continue
            avg = {k: float(np.mean([m[k] for m in ms])) for k in ms[0]}
            print(f"{group:<12}{n:>3}{mean_rel:>6.0f} {method:<21}{avg['relations']:>8.1%}"
                  f"{avg['graph']:>9.0%}{avg['collision_free']:>10.1%}{avg['evals']:>8.0f}"
                  f"{avg['seconds']:>9.2f}"
                  + (f"{avg['seconds'] / unit:>7.2f}" if unit else f"{'-':>7}"))
    print(f"\ncommit {commit()}")


if __name__ == "__main__":
    main()
