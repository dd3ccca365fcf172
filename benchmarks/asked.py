"""The asked-for relations from their shipped weights: ``python -m benchmarks.asked [--seeds 3]``.

Between, away from, not on, in front of, behind, clearances, centrelines, descending sort.

1. Single-relation success of each denoiser alone (256 samples, 50 levels, temperature 0.5, the
   training metric), and for the windowed ``sorted`` relations that of their runs.
2. Composed: the default dining request's plan (37 relations over 12 objects) with one asked
   relation added, grounded by the full pipeline (``api.ground``, K = 16) for ``--seeds``
   seeds: does the added relation hold, and does every other relation still hold with nothing
   colliding? The same plan alone is the baseline row.
"""

from __future__ import annotations

import argparse
import os

import torch

from benchmarks import commit
from setitup import api
from setitup.arrangement import arrange
from setitup.diffusion.schedule import Schedule
from setitup.diffusion.train import success_rate
from setitup.models import GroundRelation
from setitup.registry import load_registry

ASKED = ["between", "away_from", "not_on_top_of", "in_front_of", "behind", "clear_of_edges",
         "clear_of_centre",
         "on_vertical_centreline", "on_horizontal_centreline", "sorted", "sorted_descending"]

#: One asked relation added to the dining plan: what a person might say of a setting.
ADDED = [
    ("none (the plan alone)", None),
    ("the glasses away from each other", ["away_from", "glass_1", "glass_2"]),
    ("plate 1 on the vertical centreline", ["on_vertical_centreline", "serving_plate_1"]),
    ("glass 2 clear of the edges", ["clear_of_edges", "glass_2"]),
    ("glass 1 out of the middle", ["clear_of_centre", "glass_1"]),
    ("the fork not on the napkin (its on_top_of dropped)", ["not_on_top_of", "fork_1",
                                                            "napkin_1"]),
    ("glass 1 behind its plate (what placed the glass dropped)", ["behind", "glass_1",
                                                                  "serving_plate_1"]),
]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3)
    args = parser.parse_args()
    torch.set_num_threads(max(1, min(2, os.cpu_count() or 1)))
    reg = load_registry(strict=True)
    print(f"# benchmarks.asked at {commit()}")
    print("## single-relation success from the shipped weights (denoiser alone, 256 samples)")
    for name in ASKED:
        rel = reg.relation(name)
        steps = int(rel.denoiser_metadata().schedule["steps"])
        rate = success_rate(rel, rel.denoiser(), Schedule.cosine(steps), 256, 50, seed=1)
        what = f" (runs of {rel.window})" if rel.window else ""
        print(f"{name}{what}: {rate:.1%}")
    print("## composed with the default dining plan (full pipeline, K = 16)")
    base = arrange("dining", registry=reg, seed=0, candidates=2)
    # its poses are not used: nothing is fixed, every object is placed anew
    scene, plan = base.layout.scene, list(base.plan.relations)
    for label, extra in ADDED:
        relations = list(plan)
        if extra is not None:
            added = GroundRelation(relation=extra[0], objects=extra[1:])
            if extra[0] == "not_on_top_of":
                relations = [g for g in relations if not (
                    g.relation == "on_top_of" and g.objects == extra[1:])]
            if extra[0] == "behind":  # as a wish: the placed object loses what placed it
                relations = [g for g in relations if g.objects[0] != extra[1]]
            relations.append(added)
        held = clean = 0
        for seed in range(args.seeds):
            report = api.ground(scene, relations, seed=seed, registry=reg).layout.report
            last = report.relations[-1]
            held += extra is None or last.holds
            clean += report.ok
        print(f"{label}: added relation held {held}/{args.seeds}, every relation held with "
              f"nothing colliding {clean}/{args.seeds}")


if __name__ == "__main__":
    main()
