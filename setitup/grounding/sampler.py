"""Composed annealed-ULA sampling: the paper's pose generation over a whole grounding graph.

At each noise level every relation type runs its denoiser once, batched over all of its ground
relations and all candidates; the predicted noises are summed per object (optionally weighted per
relation type, corrected for the pose prior every factor repeats, and normalised by a power of
the object's factor weight, as set by the candidate's composition variant), the physical
penalties add their gradient, and the state takes one reverse step to the next level and then
``ula_steps - 1`` unadjusted-Langevin steps there (step size ``beta``, the paper's appendix).
Objects no relation names follow a broad Gaussian prior over the table; fixed objects are
inpainted: at every level they are reset to their true pose noised to that level.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import torch

from setitup.diffusion.encoding import POSE_DIM, decode_poses, encode_poses, encode_sizes
from setitup.diffusion.schedule import Schedule
from setitup.grounding import physics
from setitup.grounding.graph import CompiledGraph

#: Prior of an object no relation constrains: mean and spread of its features (x, y, cos, sin).
FREE_MEAN = (0.0, 0.0, 1.0, 0.0)
FREE_STD = (0.58, 0.58, 0.4, 0.4)  # x, y ~ uniform over the table; theta mostly 0


@dataclass
class SamplerSettings:
    candidates: int = 16
    levels: int = 50
    ula_steps: int = 2  # sampler steps per level: one reverse step plus ula_steps - 1 ULA steps
    ula_step_scale: float = 1.0
    temperature: float = 0.5  # scale of the injected noise (1: the paper's small variance)
    quiet: float = 0.2  # the last share of levels injects no noise (their steps only sharpen)
    # Composition variants, cycled over the candidates (ranking keeps the best): (power, prior
    # correction). Each object's summed noise is divided by (its factor weight)^power: 0 is the
    # plain product of experts, 0.5 the authors' square-root normalisation. Prior correction
    # composes over one shared pose prior (see ``_eps``): it is what sparse planner graphs need,
    # while densely constrained graphs do a little better without it.
    variants: tuple[tuple[float, bool], ...] = ((0.0, True), (0.5, True), (0.0, False),
                                                (0.5, False))
    weights: dict[str, float] = field(default_factory=dict)  # per relation type, default 1
    physics_weight: float = 30.0
    physics_margin: float = 0.005  # metres of clearance the collision factor asks for
    physics_from: float = 1e-3  # act only once alpha_bar exceeds this
    seed: int = 0

    @property
    def steps(self) -> int:
        return self.levels * self.ula_steps


@dataclass
class SampleStats:
    steps: int = 0
    forward_passes: int = 0
    factor_evaluations: int = 0  # ground-relation denoiser evaluations, per candidate


@dataclass
class _Factor:
    """One relation type's batched instances, with what sampling reuses at every step."""

    factor: object
    weight: float
    model: torch.nn.Module
    index: torch.Tensor  # (n, k)
    mask: torch.Tensor  # (n, k)
    shapes: torch.Tensor  # (C * n, k, h) encoded shapes, or the MLP's shape term (C * n, h)
    rows_mask: torch.Tensor | None  # (C * n, k) for variable arity


class ComposedSampler:
    """Draws ``candidates`` layouts for one compiled graph."""

    def __init__(self, graph: CompiledGraph, schedule: Schedule, settings: SamplerSettings,
                 fixed: dict[int, np.ndarray] | None = None):
        self.graph, self.settings = graph, settings
        self.schedule = schedule.respaced(settings.levels)
        table = graph.scene.table
        self.table = table
        self.sizes = torch.as_tensor(graph.sizes, dtype=torch.float32)
        self.shapes = encode_sizes(graph.sizes, table.length, table.depth)
        self.pairs = torch.as_tensor(graph.pairs, dtype=torch.long).reshape(-1, 2)
        self.fixed = fixed or {}
        n = graph.num_objects
        self.fixed_idx = torch.as_tensor(sorted(self.fixed), dtype=torch.long)
        self.fixed_x0 = (encode_poses(np.stack([self.fixed[i] for i in sorted(self.fixed)]),
                                      table.length, table.depth)
                         if self.fixed else torch.zeros(0, POSE_DIM))
        weight = np.zeros(n)
        self.factors = []
        c = settings.candidates
        for f in graph.factors:
            w = float(settings.weights.get(f.name, 1.0))
            np.add.at(weight, f.index[f.mask], w)
            model = f.relation.denoiser()
            idx, mask = torch.as_tensor(f.index), torch.as_tensor(f.mask)
            k = idx.shape[1]
            with torch.no_grad():  # shapes never change while sampling: encode them once
                shapes = model.shape_encoder(self.shapes[idx])
                if f.relation.info.arity.is_fixed:
                    shapes = model.shape_term(shapes)  # (n, h)
            shapes = shapes[None].expand(c, *shapes.shape).reshape(-1, *shapes.shape[1:])
            m = None if f.relation.info.arity.is_fixed else (
                mask[None].expand(c, -1, -1).reshape(-1, k))
            self.factors.append(_Factor(f, w, model, idx, mask, shapes, m))
        self.free = torch.as_tensor(weight == 0)
        self.weight = torch.as_tensor(weight, dtype=torch.float32)[None, :, None]
        cycle = [settings.variants[j % len(settings.variants)] for j in range(c)]
        powers = np.array([p for p, _ in cycle], float)
        self.norm = torch.as_tensor(np.maximum(weight, 1.0)[None, :] ** powers[:, None],
                                    dtype=torch.float32)[:, :, None]
        self.corrected = torch.as_tensor([corr for _, corr in cycle])[:, None, None]
        self.stats = SampleStats()

    def _eps(self, x: torch.Tensor, i: int) -> torch.Tensor:
        c, _n = x.shape[:2]
        eps = torch.zeros_like(x)
        t = self.schedule.time_input(i, 1)
        for fac in self.factors:
            k = fac.index.shape[1]
            xs = x[:, fac.index].reshape(-1, k, POSE_DIM)
            time = fac.model.time_embedding(t)
            if fac.rows_mask is None:
                out = fac.model.denoise_split(xs, fac.shapes, fac.model.time_term(time))
            else:
                out = fac.model.denoise(xs, fac.shapes, time, fac.rows_mask)
            out = out.reshape(c, -1, k, POSE_DIM) * fac.mask[None, :, :, None]
            eps.index_add_(1, fac.index.reshape(-1), (fac.weight * out).reshape(c, -1, POSE_DIM))
            self.stats.forward_passes += 1
            self.stats.factor_evaluations += len(fac.index)
        # Every factor's denoiser has learned its objects' marginal (a broad spread over the
        # table) along with the relation; a product of W factors counts that marginal W times and
        # squeezes well-connected objects to the middle. Subtracting it W - 1 times composes the
        # relations over one shared prior (an unconstrained object, W = 0, gets the prior alone).
        prior = self._prior(x, i)
        eps = torch.where(self.corrected, eps - (self.weight - 1.0) * prior,
                          torch.where(self.free[None, :, None], prior, eps))
        eps = eps / self.norm
        return eps + self._physics(x, eps, i)

    def _prior(self, x: torch.Tensor, i: int) -> torch.Tensor:
        """Noise prediction of the Gaussian that approximates an object's pose marginal."""
        a = float(self.schedule.alphas_cumprod[i])
        mean = torch.tensor(FREE_MEAN) * math.sqrt(a)
        var = torch.tensor(FREE_STD) ** 2 * a + (1 - a)
        return math.sqrt(1 - a) * (x - mean) / var

    def _physics(self, x: torch.Tensor, eps: torch.Tensor, i: int) -> torch.Tensor:
        if self.settings.physics_weight <= 0:
            return torch.zeros_like(x)
        a = float(self.schedule.alphas_cumprod[i])
        if a < self.settings.physics_from:  # the denoised estimate is too blurred to push
            return torch.zeros_like(x)
        x0 = self.schedule.predict_x0(x, eps, i).detach().requires_grad_(True)
        with torch.enable_grad():
            poses = self._decode(x0)
            e = physics.energy(self.sizes, poses, self.pairs, self.table,
                               self.settings.physics_margin).sum()
            (grad,) = torch.autograd.grad(e, x0)
        return self.settings.physics_weight * math.sqrt(1 - a) * grad

    def _decode(self, f: torch.Tensor) -> torch.Tensor:
        x = (f[..., 0] + 1) * self.table.length / 2
        y = (f[..., 1] + 1) * self.table.depth / 2
        theta = torch.atan2(f[..., 3], f[..., 2])
        return torch.stack([x, y, theta], -1)

    def _inpaint(self, x: torch.Tensor, i: int | None, gen: torch.Generator) -> torch.Tensor:
        if not self.fixed:
            return x
        if i is None:
            x[:, self.fixed_idx] = self.fixed_x0
            return x
        a = float(self.schedule.alphas_cumprod[i])
        noise = torch.randn((x.shape[0], *self.fixed_x0.shape), generator=gen)
        x[:, self.fixed_idx] = math.sqrt(a) * self.fixed_x0 + math.sqrt(1 - a) * noise
        return x

    @torch.no_grad()
    def sample(self) -> np.ndarray:
        """``(candidates, N, 3)`` poses."""
        s = self.settings
        gen = torch.Generator().manual_seed(s.seed)
        sch = self.schedule
        x = torch.randn(s.candidates, self.graph.num_objects, POSE_DIM, generator=gen)
        top = len(sch) - 1
        x = self._inpaint(x, top, gen)
        for i in reversed(range(len(sch))):
            eps = self._eps(x, i)
            temp = s.temperature * sch.noisy(i, s.quiet)
            x = sch.reverse_step(x, eps, i, torch.randn(x.shape, generator=gen), temp)
            self.stats.steps += 1
            if i == 0:
                break
            x = self._inpaint(x, i - 1, gen)
            a = float(sch.alphas_cumprod[i - 1])
            eta = min(s.ula_step_scale * float(sch.betas[i - 1]), 0.5 * (1 - a))
            temp = s.temperature * sch.noisy(i - 1, s.quiet)
            for _ in range(s.ula_steps - 1):
                eps = self._eps(x, i - 1)
                noise = torch.randn(x.shape, generator=gen)
                x = x - eta * eps / math.sqrt(1 - a) + temp * math.sqrt(2 * eta) * noise
                x = self._inpaint(x, i - 1, gen)
                self.stats.steps += 1
        x = self._inpaint(x, None, gen)
        return decode_poses(x, self.table.length, self.table.depth)
