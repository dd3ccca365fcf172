"""A relation written the way a plugin author writes a first one, trained with the defaults:
``python -m benchmarks.authoring [--steps 3500,400]``.

``far_apart(A, B)``: centroids at least 1.2 apart (reference-table units). The generator draws
both objects uniformly over the table and leaves the rest to the rule, the natural first try.
Before ``generate`` filtered proposals by the rule, the denoiser learned "anywhere" and reached
12.9 % single-relation success (at 1771a22, ``setitup train --relation far_apart`` on a scaffold
with this rule). Each run here prints what ``setitup train`` prints and records: success alone
and after refinement, the generator's shares and the warnings.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from benchmarks import commit
from setitup.diffusion.quality import summary
from setitup.diffusion.train import TrainSettings, train
from setitup.plugin import Arity, Frame, GeneratedRelation, as_batch, info, relu, scaled_distance

APART = 1.2


class FarApart(GeneratedRelation):
    margins = True
    info = info("far_apart", Arity.fixed(2), "Obj_A and Obj_B stand far apart.",
                f"The centroids are at least APART = {APART} apart (reference units).",
                {"APART": APART}, argument_names=["obj_a", "obj_b"])

    def violation(self, sizes, poses, table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        f = Frame.of(table)
        d = scaled_distance(poses[:, 0, 0] - poses[:, 1, 0], poses[:, 0, 1] - poses[:, 1, 1], f)
        return relu(APART - d)

    def propose(self, rng, sizes, frame: Frame):
        m = sizes.shape[0]
        poses = np.zeros((m, 2, 3))
        poses[..., 0] = rng.uniform(0, frame.length, (m, 2))
        poses[..., 1] = rng.uniform(0, frame.depth, (m, 2))
        return sizes, poses


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", default="3500,400",
                        help="comma-separated step counts (3500: the MLP default)")
    args = parser.parse_args()
    torch.set_num_threads(2)
    print(f"# benchmarks.authoring at {commit()}: far_apart, uniform proposal, default "
          "settings except the steps")
    for steps in (int(s) for s in args.steps.split(",")):
        t0 = time.perf_counter()
        _, meta = train(FarApart(), TrainSettings(steps=steps))
        print(f"steps {steps}: {summary('far_apart', meta.metrics, meta.training['wall_seconds'])}"
              f" (total {time.perf_counter() - t0:.0f} s)")
        for line in meta.warnings:
            print(f"  warning: {line}")


if __name__ == "__main__":
    main()
