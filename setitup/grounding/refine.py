"""A short deterministic polish of sampled layouts on the relations' own violations.

Relations only promise a numpy ``violation``; its gradient is taken here by batched central
differences over the arguments of each ground relation (one violation call per relation type
per iteration), so third-party relations get refined without writing any torch. The physical
penalties contribute exact autograd gradients. Each candidate keeps its best iterate, so
refining never makes a layout worse by its own objective.

The same routine from random starting poses is the "standard non-linear optimisation" peer of
the benchmark.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import torch

from setitup.grounding import physics
from setitup.grounding.graph import CompiledGraph

FD_STEP = 1e-4


@dataclass
class RefineSettings:
    iterations: int = 100
    step: float = 0.04  # metres (radians for theta) at the first iteration, decaying linearly
    final_step: float = 0.002
    physics_weight: float = 1.0
    physics_margin: float = 0.003
    # Tidiness: objects within ``square_within`` rad of a quarter turn are pulled onto it.
    square_weight: float = 0.1
    square_within: float = 0.3


def _violation_terms(graph: CompiledGraph, poses: np.ndarray, weights: dict[str, float]
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Total weighted violation ``(C,)`` and its central-difference gradient ``(C, N, 3)``.

    Every ground relation is perturbed, satisfied or not: one at the edge of its threshold is
    satisfied at the poses but not a step away, and its (small) gradient is what keeps it
    inside. Perturbing only the violated ones was tried: about 10% faster refinement, but that
    benchmark run fully satisfied fewer graphs (83% of the reference layouts against 93%), so
    the exact version stays.
    """
    c, _n = poses.shape[:2]
    total = np.zeros(c)
    grad = np.zeros_like(poses)
    table = graph.scene.table
    for f in graph.factors:
        w = float(weights.get(f.name, 1.0))
        m, k = f.index.shape
        variable = not f.relation.info.arity.is_fixed
        base = poses[:, f.index]  # (C, m, k, 3)
        # Perturbations: slot a, coordinate d, sign +/-: (2 k 3) copies plus the unperturbed one.
        delta = np.zeros((2 * k * 3 + 1, k, 3))
        for j in range(k * 3):
            delta[2 * j, j // 3, j % 3], delta[2 * j + 1, j // 3, j % 3] = FD_STEP, -FD_STEP
        batch = base[:, :, None] + delta[None, None]  # (C, m, P, k, 3)
        p = len(delta)
        sizes = np.broadcast_to(graph.sizes[f.index][None, :, None], (c, m, p, k, 2))
        mask = np.broadcast_to(f.mask[None, :, None], (c, m, p, k))
        v = f.relation.violation(sizes.reshape(-1, k, 2), batch.reshape(-1, k, 3), table,
                                 mask.reshape(-1, k) if variable else None)
        v = np.asarray(v, float).reshape(c, m, p)
        total += w * v[..., -1].sum(1)
        g = (v[..., 0:-1:2] - v[..., 1:-1:2]) / (2 * FD_STEP)  # (C, m, k*3)
        g = (w * g).reshape(c, m, k, 3) * f.mask[None, :, :, None]
        np.add.at(grad, (slice(None), f.index), g)
    return total, grad


def _physics_terms(graph: CompiledGraph, poses: np.ndarray, settings: RefineSettings
                   ) -> tuple[np.ndarray, np.ndarray]:
    sizes = torch.as_tensor(graph.sizes)
    pairs = torch.as_tensor(graph.pairs, dtype=torch.long).reshape(-1, 2)
    e, g = physics.energy_grad(sizes, torch.as_tensor(poses), pairs, graph.scene.table,
                               settings.physics_margin, power=1)
    return settings.physics_weight * e.numpy(), settings.physics_weight * g.numpy()


def refine(graph: CompiledGraph, poses: np.ndarray, settings: RefineSettings | None = None,
           fixed: np.ndarray | None = None, weights: dict[str, float] | None = None,
           deadline: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Polish ``poses (C, N, 3)``; returns the best iterate per candidate and its objective.

    ``fixed (N,)`` marks objects that must not move. Past ``deadline`` (a
    ``time.perf_counter()`` value) no further iteration starts.
    """
    settings = settings or RefineSettings()
    weights = weights or {}
    x = np.array(poses, dtype=float)
    movable = np.ones(x.shape[1], bool) if fixed is None else ~np.asarray(fixed, bool)
    best, best_obj = x.copy(), np.full(len(x), np.inf)
    steps = np.linspace(settings.step, settings.final_step, max(settings.iterations, 1))
    for it in range(settings.iterations + 1):
        v, gv = _violation_terms(graph, x, weights)
        e, ge = _physics_terms(graph, x, settings)
        off = x[..., 2] - np.round(x[..., 2] / (np.pi / 2)) * (np.pi / 2)
        near = np.abs(off) < settings.square_within
        obj = v + e + settings.square_weight * (np.abs(off) * near).sum(1)
        ge[..., 2] += settings.square_weight * np.sign(off) * near
        better = obj < best_obj
        best[better], best_obj[better] = x[better], obj[better]
        if it == settings.iterations or (deadline is not None
                                         and time.perf_counter() > deadline):
            break
        g = (gv + ge) * movable[None, :, None]
        # Normalised per object: hinge violations have piecewise-constant gradients, so a
        # fixed-length step per object converges where a raw gradient step would oscillate.
        norm = np.linalg.norm(g, axis=-1, keepdims=True)
        x = x - steps[it] * g / np.maximum(norm, 1e-12) * (norm > 1e-12)
    return best, best_obj
