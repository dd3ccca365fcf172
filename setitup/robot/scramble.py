"""A cluttered, collision-free start state for a layout's objects (for demos and tests)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from setitup import geometry
from setitup.errors import SetItUpError
from setitup.models import Scene

#: Gap kept between scrambled objects and to the table's edges (table units; 2.6 cm at
#: 0.32 m per unit: room for the robot's fingers).
CLEARANCE = 0.08


def scramble(layout: Scene, seed: int = 0,
             reachable: Callable[[np.ndarray], np.ndarray] | None = None,
             tries: int = 400) -> Scene:
    """The layout's objects dropped at random, collision-free, at any angle, nothing stacked.

    Larger objects go down first; each is placed at the first random pose (of ``tries``) that
    keeps ``CLEARANCE`` from the table's edges and everything placed so far, and whose centre
    ``reachable`` accepts (table units, e.g. a robot's reach). A table too full to scramble on
    raises ``SetItUpError`` after a few restarts.
    """
    t = layout.table
    order = sorted(range(len(layout.objects)), key=lambda i: -np.prod(layout.objects[i].size))
    for attempt in range(10):
        rng = np.random.default_rng([seed, attempt])
        poses = np.zeros((len(layout.objects), 3))
        placed: list[int] = []
        for i in order:
            size = np.array(layout.objects[i].size, float)
            theta = rng.uniform(-np.pi, np.pi, tries)
            half = geometry.half_extents(size[None], theta)
            lo, hi = half + CLEARANCE, np.array([t.length, t.depth]) - half - CLEARANCE
            xy = lo + rng.uniform(size=(tries, 2)) * np.maximum(hi - lo, 0)
            cand = np.concatenate([xy, theta[:, None]], -1)
            ok = np.all(hi > lo, -1)
            if reachable is not None:
                ok &= reachable(xy)
            for j in placed:
                sj = np.array(layout.objects[j].size, float)
                depth, _ = geometry.separation(np.broadcast_to(size, (tries, 2)), cand,
                                               np.broadcast_to(sj, (tries, 2)),
                                               np.broadcast_to(poses[j], (tries, 3)))
                ok &= depth < -CLEARANCE
            if not ok.any():
                break
            poses[i] = cand[int(np.flatnonzero(ok)[0])]
            placed.append(i)
        else:
            return layout.with_poses(poses)
    raise SetItUpError(f"could not scramble {len(layout.objects)} objects on the "
                       f"{t.length} x {t.depth} table without collisions (too full)")
