"""The paper's table "Success Rate for Sorting N objects (out of 10 trials)", and its three
composed ``sorted`` cases: ``python -m benchmarks.sorting [--out DIR] [--trials 10]``.

Three training regimes of the ``sorted`` relation (plugin ``setitup-sorted``), each trained here
from scratch with seed 0 and the relation's own recipe (the default transformer, 6000 steps):
- 10 synthetic examples with N = 3 (the paper's 10 were collected by hand; ours are drawn from
  the generator, so this row measures data size only);
- 100 synthetic examples with N = 3;
- 1000 synthetic examples with N = 3, 4, 5 (a third each);
and the shipped weights (the plugin's ``weights/``). Each is evaluated for
N = 3..12: ``--trials`` object sets of N shapes from the generator (seed 10000 + N), one
denoiser sample each (50 levels, temperature 0.5, the last 20% noiseless, as training's own
success metric), judged by the relation's classifier, with no refinement: the learned
denoiser's figure. The full pipeline (``api.ground``: K = 16 candidates, the composed sampler
and refinement) is run with the 1000-sample model, the shipped weights, and, as a control, an
untrained network of the same architecture (what refinement alone reaches).

The composed cases run the full pipeline (``api.ground``: composed sampler plus refinement) on
the paper's three graphs, and write a top-down render of each to ``--out``.
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import time
from pathlib import Path

import torch

from benchmarks import commit
from setitup.diffusion.networks import Denoiser
from setitup.diffusion.schedule import Schedule
from setitup.diffusion.train import TrainSettings, success_rate, train
from setitup.models import GroundRelation, Scene
from setitup.registry import load_registry

REGIMES = [
    ("10 samples, N = 3, synthetic", 10, (3,)),
    ("100 samples, N = 3, synthetic", 100, (3,)),
    ("1000 samples, N = 3, 4, 5, synthetic", 1000, (3, 4, 5)),
]
COUNTS = range(3, 17)

#: Architectures measured side by side on the paper's regime (1000 samples of N = 3, 4, 5):
#: (label, window, architecture overrides).
CANDIDATES = [
    ("transformer, learned slot embeddings", None, {}),
    ("transformer, no slot embeddings (a set model)", None, {"positional": False}),
    ("chain of 3-object runs (ternary MLP, composed per run; shipped)", 3, None),
]
PAPER = {  # N = 3..8
    "10 samples, N = 3 objects, manual collection": [8, 2, 1, 0, 0, 0],
    "100 samples, N = 3 objects, synthetic data": [10, 9, 3, 2, 0, 0],
    "1000 samples, N = 3, 4, 5 objects, synthetic data": [10, 10, 10, 10, 9, 9],
}

#: The paper's composed cases (appendix, "Summary of cases and object placement"). Sizes are
#: the authors' catalog sizes where they have one; the plates and vases get distinct widths
#: so that sorting means something.
CASES = {
    "3 plates sorted at the centre of the table": (
        {"medium_plate_1": (0.34, 0.34), "medium_plate_2": (0.26, 0.26),
         "medium_plate_3": (0.3, 0.3)},
        [("sorted", ["medium_plate_2", "medium_plate_3", "medium_plate_1"])]
        + [(r, [p]) for p in ("medium_plate_1", "medium_plate_2", "medium_plate_3")
           for r in ("central_column", "central_row")]),
    "5 vases sorted in the central column near the back edge": (
        {f"vase_{i}": (w, w) for i, w in enumerate((0.16, 0.1, 0.2, 0.12, 0.14), 1)},
        [("sorted", ["vase_2", "vase_4", "vase_5", "vase_1", "vase_3"])]
        + [(r, [f"vase_{i}"]) for i in range(1, 6) for r in ("near_back_edge",
                                                             "central_column")]),
    "4 forks sorted in the left half, 4 spoons in the right half, near the front edge": (
        {**{f"fork_{i}": (w, 0.3) for i, w in enumerate((0.05, 0.07, 0.09, 0.11), 1)},
         **{f"spoon_{i}": (w, 0.3) for i, w in enumerate((0.06, 0.08, 0.1, 0.12), 1)}},
        [("sorted", [f"fork_{i}" for i in range(1, 5)]),
         ("sorted", [f"spoon_{i}" for i in range(1, 5)])]
        + [(r, [f"fork_{i}"]) for i in range(1, 5) for r in ("near_front_edge", "left_half")]
        + [(r, [f"spoon_{i}"]) for i in range(1, 5) for r in ("near_front_edge",
                                                              "right_half")]),
}


def variant(relation, window: int | None, architecture: dict | None):
    """The relation with another denoiser design (its rule and generator unchanged)."""
    other = copy.copy(relation)
    other.window, other.architecture, other._denoiser = window, architecture, None
    return other


def _row(relation, model, trials: int) -> list[int]:
    """Denoiser only, for rows of N: one sample per trial (the variable-arity models sample
    the whole row at once; a windowed one composes its runs, see ``composed_only``)."""
    if relation.window:
        return [composed_only(relation, model, n, trials) for n in COUNTS]
    schedule = Schedule.cosine(1500)
    return [round(trials * success_rate(relation, model, schedule, trials, 50, seed=n,
                                        num_objects=n))
            for n in COUNTS]


def composed_only(relation, model, n: int, trials: int) -> int:
    """A windowed relation's denoiser alone on rows of ``n``: the composed sampler over the
    row's runs (one candidate, the plain product of the runs' experts, no physics, no
    refinement), the same shapes as ``success_rate`` draws (seed 10000 + n), each trial its own
    sampler seed, the sampler's settings otherwise (50 levels, temperature 0.5, the chain's
    objects noiseless from 60% of the levels on: ``SamplerSettings.chain_quiet``), judged by
    the whole relation's classifier. The plain product is the chain's
    own composition: with the sampler's shared-prior correction (its other variants) an inner
    object, in three runs, has the prior taken out twice and the row crowds (at N = 8, 0 of 5
    against 5 of 5)."""
    from setitup.grounding.graph import compile_graph
    from setitup.grounding.sampler import ComposedSampler, SamplerSettings

    batch = relation.generate(trials, seed=10_000 + n, num_objects=n)
    saved = getattr(relation, "_denoiser", None)
    relation._denoiser = (model, None)
    ok = 0
    try:
        for i in range(trials):
            names = [f"o{j}" for j in range(n)]
            scene = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
                {"name": name, "size": [float(v) for v in batch.sizes[i, j]]}
                for j, name in enumerate(names)]})
            graph = compile_graph(scene, [GroundRelation(relation=relation.name,
                                                         objects=names)],
                                  {relation.name: relation})
            # A seed per trial: one seed for the row's trials drew the same initial noise
            # each time, so its 10 trials were one (all 10 tilted off the line, or none).
            settings = SamplerSettings(candidates=1, physics_weight=0.0, seed=1000 * n + i,
                                       variants=((0.0, False),))
            poses = ComposedSampler(graph, Schedule.cosine(1500), settings).sample()
            ok += bool(relation.classify(batch.sizes[i:i + 1], poses, batch.table)[0])
    finally:
        relation._denoiser = saved
    return ok


def _pipeline_row(registry, relation, model, meta, trials: int) -> list[int]:
    """The full pipeline (K = 16 candidates + refinement) on one ``sorted`` ground relation,
    with ``model`` as the relation's denoiser."""
    from setitup import api

    saved = getattr(relation, "_denoiser", None)
    relation._denoiser = (model, meta)
    try:
        row = []
        for n in COUNTS:
            batch = relation.generate(trials, seed=10_000 + n, num_objects=n)
            ok = 0
            for i in range(trials):
                names = [f"o{j}" for j in range(n)]
                scene = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0},
                                              "objects": [
                    {"name": name, "size": [float(v) for v in batch.sizes[i, j]]}
                    for j, name in enumerate(names)]})
                result = api.ground(scene, [GroundRelation(relation="sorted", objects=names)],
                                    seed=i, registry=registry)
                ok += int(all(c.holds for c in result.layout.report.relations))
            row.append(ok)
        return row
    finally:
        relation._denoiser = saved


def composed(registry, out: Path | None) -> list[dict]:
    from setitup import api

    results = []
    for title, (objects, relations) in CASES.items():
        scene = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
            {"name": n, "size": list(s), "category": n.rsplit("_", 1)[0]}
            for n, s in objects.items()]})
        ground = [GroundRelation(relation=r, objects=o) for r, o in relations]
        result = api.ground(scene, ground, seed=0, registry=registry)
        report = result.layout.report
        held = sum(c.holds for c in report.relations)
        sorted_held = [c.holds for c in report.relations if c.relation.relation == "sorted"]
        row = {"case": title, "relations": len(report.relations), "held": held,
               "sorted_held": sorted_held, "feasible": not report.collisions}
        if out is not None:
            from setitup.render.topdown import render_topdown

            out.mkdir(parents=True, exist_ok=True)
            name = title.split()[1] + ".png"
            (out / name).write_bytes(render_topdown(result.layout.scene, report))
            row["render"] = str(out / name)
        results.append(row)
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--out", type=Path, default=None, help="folder for the case renders")
    parser.add_argument("--skip-training", action="store_true",
                        help="evaluate the shipped weights only")
    parser.add_argument("--no-regimes", action="store_true",
                        help="skip the data-size regimes (10, 100, 1000 samples)")
    parser.add_argument("--no-pipeline", action="store_true",
                        help="skip the full-pipeline rows and the composed cases")
    parser.add_argument("--candidates", default=",".join(str(i) for i in range(len(CANDIDATES))),
                        help="which architectures to train and compare (indices into "
                             "CANDIDATES; '' for none)")
    args = parser.parse_args()
    torch.set_num_threads(max(1, min(2, os.cpu_count() or 1)))
    registry = load_registry(strict=True)
    relation = registry.relation("sorted")
    rows = []
    trained = []
    if not args.skip_training and not args.no_regimes:
        for label, samples, counts in REGIMES:
            t0 = time.perf_counter()
            model, meta = train(relation, TrainSettings(samples=samples, seed=0,
                                                        object_counts=counts))
            trained.append((label, model, meta))
            rows.append((f"{label}, denoiser only", _row(relation, model, args.trials),
                         round(time.perf_counter() - t0)))
    chosen = [CANDIDATES[int(i)] for i in args.candidates.split(",") if i.strip()]
    if not args.skip_training:
        for label, window, architecture in chosen:
            other = variant(relation, window, architecture)
            t0 = time.perf_counter()
            model, _ = train(other, TrainSettings(samples=1000, seed=0, object_counts=(3, 4, 5)))
            rows.append((f"1000 samples, N = 3, 4, 5: {label}, denoiser only",
                         _row(other, model, args.trials), round(time.perf_counter() - t0)))
    shipped = relation.denoiser_metadata()
    label = (f"shipped weights ({shipped.training.get('samples')} samples, N = "
             f"{shipped.training.get('object_counts') or 'generator spread 3-16'}, "
             f"{shipped.training.get('steps')} steps)")
    rows.append((label + ", denoiser only", _row(relation, relation.denoiser(), args.trials), 0))
    pipelines = [(f"{trained[-1][0]}, full pipeline", trained[-1][1], trained[-1][2])
                 ] if trained else []
    pipelines.append((label + ", full pipeline", relation.denoiser(), shipped))
    # Control: an untrained network of the same architecture. What the pipeline reaches with
    # it is the refinement's share, not the learned relation's.
    untrained = Denoiser(shipped.architecture).eval()
    pipelines.append(("control: untrained denoiser, full pipeline", untrained, shipped))
    if args.no_pipeline:
        pipelines = []
    for name, model, meta in pipelines:
        rows.append((name, _pipeline_row(registry, relation, model, meta, args.trials), 0))

    print(f"# Success rate for sorting N objects (out of {args.trials} trials); commit "
          f"{commit()}")
    print("| Training data | " + " | ".join(f"N = {n}" for n in COUNTS) + " |")
    print("|---|" + "---|" * len(COUNTS))
    for label, values, _secs in rows:
        print(f"| {label} | " + " | ".join(str(v) for v in values) + " |")
    for label, values in PAPER.items():
        cells = [str(v) for v in values] + ["-"] * (len(COUNTS) - len(values))
        print(f"| paper: {label} | " + " | ".join(cells) + " |")
    if args.no_pipeline:
        return
    print()
    print("# Composed cases (full pipeline: composed sampler + refinement, seed 0)")
    for row in composed(registry, args.out):
        print(json.dumps(row))


if __name__ == "__main__":
    main()
