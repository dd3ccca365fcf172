"""Relation extraction speed: ``python -m benchmarks.extraction``.

Times ``active_relations`` on scenes of 8 to 32 objects drawn from the relation generators'
shape catalogue (tidy rows of objects, the worst case for the line and grid searches) and on the
shipped example layout, with all registered relations.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

from setitup.extract import active_relations
from setitup.io import load_scene
from setitup.models import Scene
from setitup.registry import get_registry


def tidy_scene(n: int, seed: int) -> Scene:
    """Objects in rows of up to 8, equally spaced: many alignments, lines and grids hold."""
    rng = np.random.default_rng(seed)
    per_row = 8
    objects = []
    for i in range(n):
        row, col = divmod(i, per_row)
        w, h = rng.uniform(0.1, 0.25, 2)
        objects.append({"name": f"obj_{i}", "size": [w, h],
                        "pose": [0.2 + 0.35 * col, 0.2 + 0.45 * row, 0.0]})
    return Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": objects})


def timed(scene: Scene, relations, repeats: int = 5) -> tuple[float, int]:
    times, count = [], 0
    for _ in range(repeats):
        start = time.perf_counter()
        count = len(active_relations(scene, relations))
        times.append(time.perf_counter() - start)
    return statistics.median(times), count


def main() -> None:
    relations = list(get_registry().relations.values())
    print(f"{'scene':<28}{'objects':>8}{'active':>8}{'median s':>10}")
    example = Path(__file__).resolve().parents[1] / "examples" / "dining_for_two.json"
    scene = load_scene(example)
    t, c = timed(scene, relations)
    print(f"{example.name:<28}{len(scene.objects):>8}{c:>8}{t:>10.4f}")
    for n in (8, 16, 24, 32):
        scene = tidy_scene(n, seed=n)
        t, c = timed(scene, relations)
        print(f"{'tidy rows':<28}{n:>8}{c:>8}{t:>10.4f}")


if __name__ == "__main__":
    main()
