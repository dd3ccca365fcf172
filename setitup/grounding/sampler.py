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
import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import torch

from setitup.diffusion import devices
from setitup.diffusion.encoding import POSE_DIM, decode_poses, encode_poses, encode_sizes
from setitup.diffusion.schedule import Schedule
from setitup.diffusion.stacked import Member, StackedDenoisers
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
    # The same for the objects of a long chained relation (``Relation.window``: ``sorted``, one
    # factor per run; long: at least ``chain_length`` objects). A chain of local factors has
    # global modes with almost no restoring force (the whole row tilting: every run stays inside
    # its tolerance while the line's span grows), so noise injected late is a random walk along
    # them that no later step undoes. Settling those objects noiselessly over more levels keeps
    # rows straight (rows of 12 sorted objects: 3 of 10 on one line at 0.2, 10 of 10 at 0.6,
    # ``benchmarks.sorting``). Short rows held at 0.2 (10 of 10 up to 7 objects), and their
    # objects in graphs of many relations need the late noise to settle the rest: quieting the
    # 3-4 books of a study desk too cost the sampler alone 5-13 points of its relations there.
    chain_quiet: float = 0.6
    chain_length: int = 6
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
    device: str = "cpu"  # where the stacked denoisers and the state live (see ``devices``)

    @property
    def steps(self) -> int:
        return self.levels * self.ula_steps


@dataclass
class SampleStats:
    steps: int = 0
    forward_passes: int = 0
    factor_evaluations: int = 0  # ground-relation denoiser evaluations, per candidate
    #: Levels left undone because the time budget ran out (0: the chain ran to the end).
    levels_skipped: int = 0


#: Below this length of (cos, sin) an object's angle gets no physics gradient beyond the cap.
MIN_ANGLE_NORM = 0.2



class ComposedSampler:
    """Draws ``candidates`` layouts for one compiled graph, or that many for each of
    ``seeds``: several requests of one graph drawn together (``setitup serve`` under load),
    each seed's candidates what that seed draws alone. Every step is per candidate and the
    stacked denoisers give each seed's rows matrices of their own, of the shapes they have
    alone, so only the calls are shared: bit for bit with one torch thread, to float rounding
    with several (``setitup.diffusion.stacked``)."""

    def __init__(self, graph: CompiledGraph, schedule: Schedule, settings: SamplerSettings,
                 fixed: dict[int, np.ndarray] | None = None, seeds: Sequence[int] = ()):
        self.graph, self.settings = graph, settings
        self.seeds = list(seeds) or [settings.seed]
        self.device = dev = devices.resolve(settings.device)
        self.schedule = schedule.respaced(settings.levels)
        table = graph.scene.table
        self.table = table
        self.sizes = graph.sizes.astype(np.float32)
        self.shapes = encode_sizes(graph.sizes, table.length, table.depth)
        self.pairs = graph.pairs.reshape(-1, 2)
        self.fixed = fixed or {}
        n, k = graph.num_objects, settings.candidates
        c = k * len(self.seeds)
        self.fixed_idx = torch.as_tensor(sorted(self.fixed), dtype=torch.long, device=dev)
        self.fixed_x0 = (encode_poses(np.stack([self.fixed[i] for i in sorted(self.fixed)]),
                                      table.length, table.depth)
                         if self.fixed else torch.zeros(0, POSE_DIM)).to(dev)
        self.free_mean = torch.tensor(FREE_MEAN, device=dev)
        self.free_var = torch.tensor(FREE_STD, device=dev) ** 2
        weight = np.zeros(n)
        chained = np.zeros(n, bool)
        members = []
        instances = 0
        for f in graph.factors:
            w = float(settings.weights.get(f.name, 1.0))
            index, mask = f.denoiser_rows()
            np.add.at(weight, index[mask], w)
            if f.relation.window:
                long = f.mask.sum(1) >= settings.chain_length
                chained[f.index[long][f.mask[long]]] = True
            members.append(Member(f.relation.denoiser(), torch.as_tensor(index),
                                  torch.as_tensor(mask), w))
            instances += len(index)
        times = torch.cat([self.schedule.time_input(i, 1) for i in range(len(self.schedule))])
        self.denoisers = StackedDenoisers(members, self.shapes, k, times, self.device,
                                          requests=len(self.seeds))
        self.instances = instances
        self.free = torch.as_tensor(weight == 0, device=dev)
        self.chained = torch.as_tensor(chained, device=dev)[None, :, None]
        self.any_chained = bool(chained.any())
        self.weight = torch.as_tensor(weight, dtype=torch.float32, device=dev)[None, :, None]
        cycle = [settings.variants[j % k % len(settings.variants)] for j in range(c)]
        powers = np.array([p for p, _ in cycle], float)
        self.norm = torch.as_tensor(np.maximum(weight, 1.0)[None, :] ** powers[:, None],
                                    dtype=torch.float32, device=dev)[:, :, None]
        self.corrected = torch.as_tensor([corr for _, corr in cycle], device=dev)[:, None, None]
        self.stats = SampleStats()

    def _eps(self, x: torch.Tensor, i: int) -> torch.Tensor:
        eps = self.denoisers(x, i)
        self.stats.forward_passes += self.denoisers.forward_passes
        self.stats.factor_evaluations += self.instances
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
        mean = self.free_mean * math.sqrt(a)
        var = self.free_var * a + (1 - a)
        return math.sqrt(1 - a) * (x - mean) / var

    def _physics(self, x: torch.Tensor, eps: torch.Tensor, i: int) -> torch.Tensor:
        if self.settings.physics_weight <= 0:
            return torch.zeros_like(x)
        a = float(self.schedule.alphas_cumprod[i])
        if a < self.settings.physics_from:  # the denoised estimate is too blurred to push
            return torch.zeros_like(x)
        f = self.schedule.predict_x0(x, eps, i)
        _, g = physics.energy_grad(self.sizes, self._decode(f).cpu().numpy(), self.pairs,
                                   self.table, self.settings.physics_margin)
        g = torch.from_numpy(g).to(self.device)
        # Chain rule through the decoding: x, y scale; theta = atan2(sin, cos). Where (cos, sin)
        # is near zero the angle is undefined and its gradient unbounded: it is capped there
        # (an exact 1/r^2 made crowded best-effort graphs diverge to NaN poses).
        r2 = (f[..., 2] ** 2 + f[..., 3] ** 2).clamp(min=MIN_ANGLE_NORM ** 2)
        grad = torch.stack([g[..., 0] * self.table.length / 2, g[..., 1] * self.table.depth / 2,
                            -g[..., 2] * f[..., 3] / r2, g[..., 2] * f[..., 2] / r2], -1)
        return self.settings.physics_weight * math.sqrt(1 - a) * grad

    def _decode(self, f: torch.Tensor) -> torch.Tensor:
        x = (f[..., 0] + 1) * self.table.length / 2
        y = (f[..., 1] + 1) * self.table.depth / 2
        theta = torch.atan2(f[..., 3], f[..., 2])
        return torch.stack([x, y, theta], -1)

    def _inpaint(self, x: torch.Tensor, i: int | None, gens: list[torch.Generator]
                 ) -> torch.Tensor:
        if not self.fixed:
            return x
        if i is None:
            x[:, self.fixed_idx] = self.fixed_x0
            return x
        a = float(self.schedule.alphas_cumprod[i])
        noise = self._noise(self.fixed_x0.shape, gens)
        x[:, self.fixed_idx] = math.sqrt(a) * self.fixed_x0 + math.sqrt(1 - a) * noise
        return x

    def _temperature(self, i: int) -> float | torch.Tensor:
        """The scale of the noise injected at level index ``i``: per object ``(1, N, 1)`` where
        a long chained relation's objects are quiet already (``SamplerSettings.chain_quiet``)."""
        s, sch = self.settings, self.schedule
        noisy, chain = sch.noisy(i, s.quiet), sch.noisy(i, s.chain_quiet)
        if noisy == chain or not self.any_chained:
            return s.temperature * noisy
        return s.temperature * torch.where(self.chained, chain, noisy)

    def _noise(self, tail: tuple[int, ...], gens: list[torch.Generator]) -> torch.Tensor:
        """``(C, *tail)``: each seed's candidates from its own generator. Drawn on the CPU
        generator whatever the device, so a seed gives the same noise (and, up to float
        rounding, the same layouts) on every device."""
        k = self.settings.candidates
        draws = [torch.randn((k, *tail), generator=g) for g in gens]
        return (draws[0] if len(draws) == 1 else torch.cat(draws)).to(self.device)

    @torch.no_grad()
    def sample(self, deadline: float | None = None) -> np.ndarray:
        """``(C, N, 3)`` poses, ``C = candidates x len(seeds)``, seed by seed.

        ``deadline`` (a ``time.perf_counter()`` value): when it passes, the chain stops at the
        level it reached and returns its denoised estimate there (``stats.levels_skipped``
        says how many levels were left), instead of running to the end.
        """
        s = self.settings
        gens = [torch.Generator().manual_seed(seed) for seed in self.seeds]
        sch = self.schedule
        x = self._noise((self.graph.num_objects, POSE_DIM), gens)
        top = len(sch) - 1
        x = self._inpaint(x, top, gens)
        for i in reversed(range(len(sch))):
            eps = self._eps(x, i)
            if deadline is not None and i > 0 and time.perf_counter() > deadline:
                x = sch.predict_x0(x, eps, i)
                self.stats.levels_skipped = i
                break
            temp = self._temperature(i)
            x = sch.reverse_step(x, eps, i, self._noise(x.shape[1:], gens), temp)
            self.stats.steps += 1
            if i == 0:
                break
            x = self._inpaint(x, i - 1, gens)
            a = float(sch.alphas_cumprod[i - 1])
            eta = min(s.ula_step_scale * float(sch.betas[i - 1]), 0.5 * (1 - a))
            temp = self._temperature(i - 1)
            for _ in range(s.ula_steps - 1):
                eps = self._eps(x, i - 1)
                noise = self._noise(x.shape[1:], gens)
                x = x - eta * eps / math.sqrt(1 - a) + temp * math.sqrt(2 * eta) * noise
                x = self._inpaint(x, i - 1, gens)
                self.stats.steps += 1
        x = self._inpaint(x, None, gens)
        return decode_poses(x, self.table.length, self.table.depth)
