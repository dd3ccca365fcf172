"""Training a relation's denoiser on its synthetic generator's examples, on the CPU.

Reproducible from a seed: the data (the relation's generator), the initialisation and the batch
order all derive from it.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from datetime import UTC, datetime
from functools import reduce

import numpy as np
import torch

from setitup.diffusion import devices, quality
from setitup.diffusion.encoding import decode_poses, encode_poses, encode_sizes
from setitup.diffusion.networks import Denoiser, DenoiserConfig, config_for
from setitup.diffusion.sampling import reverse_sample
from setitup.diffusion.schedule import Schedule
from setitup.diffusion.weights import WeightsMetadata
from setitup.models import Table
from setitup.relation import GenerationStats, Relation, RelationBatch, runs

#: Default optimiser steps and batch per architecture, sized so the 35 built-in relations train
#: in about 25 minutes on 2 CPU cores. The 128-wide MLP takes 7000 steps at batch 256 to reach
#: the final losses 3500 steps gave the 256-wide one (-2.5 % to +3.7 % over 32 relations);
#: the transformer runs ~15 steps/s at batch 128.
DEFAULT_STEPS = {"mlp": 7000, "transformer": 1500}
DEFAULT_BATCH = {"mlp": 256, "transformer": 128}


@dataclass
class TrainSettings:
    samples: int = 20000
    steps: int | None = None  # None: DEFAULT_STEPS of the relation's architecture
    batch: int | None = None  # None: DEFAULT_BATCH
    lr: float = 1e-3
    seed: int = 0
    schedule_steps: int = 1500
    eval_samples: int = 256
    eval_levels: int = 50
    eval_temperature: float = 0.5
    eval_quiet: float = 0.2  # the last 20% of levels inject no noise
    #: Variable arity: draw training examples with exactly these object counts, in equal
    #: shares (None: the generator's own spread of counts).
    object_counts: tuple[int, ...] | None = None
    #: Where the network trains (``cpu``, ``cuda``, ``mps``). Batches and noise are drawn on
    #: the CPU generator and moved, so a seed gives the same data on every device.
    device: str = "cpu"
    #: Also measure single-relation success after grounding's refinement (what the warnings
    #: use to tell a weak prior from a wrong rule; ~1 s).
    refined_eval: bool = True


Progress = Callable[[int, int, float], None]  # (step, total, loss)


def arity_dict(relation: Relation) -> dict[str, int | None]:
    """The denoiser's arity as weights metadata records it (``{"min": k, "max": k or None}``;
    a windowed relation's is its window's)."""
    return relation.denoiser_arity().model_dump()


def windowed(batch: RelationBatch, window: int) -> RelationBatch:
    """Every run of ``window`` consecutive objects of every example, as fixed-arity examples
    (a windowed relation's training data and evaluation shapes)."""
    index = np.broadcast_to(np.arange(batch.sizes.shape[1]), batch.mask.shape)
    rows = np.repeat(np.arange(len(batch)), np.maximum(batch.counts - window + 1, 0))
    cut = runs(index, batch.mask, window)
    sizes = batch.sizes[rows[:, None], cut]
    return RelationBatch(sizes, batch.poses[rows[:, None], cut],
                         np.ones(cut.shape, bool), batch.table, batch.stats)


def _encoded(relation: Relation, n: int, seed: int, table: Table,
             counts: tuple[int, ...] | None = None):
    if not counts:
        batches = [relation.generate(n, seed=seed, table=table)]
    else:
        shares = [n // len(counts) + (i < n % len(counts)) for i in range(len(counts))]
        batches = [relation.generate(m, seed=seed + i, table=table, num_objects=k)
                   for i, (k, m) in enumerate(zip(counts, shares, strict=True)) if m]
    if relation.window:
        batches = [windowed(b, relation.window) for b in batches]
    width = max(b.poses.shape[1] for b in batches)

    def pad(a: np.ndarray, value: float = 0.0) -> np.ndarray:
        extra = [(0, 0), (0, width - a.shape[1])] + [(0, 0)] * (a.ndim - 2)
        return np.pad(a, extra, constant_values=value)

    poses = np.concatenate([pad(b.poses) for b in batches])
    sizes = np.concatenate([pad(b.sizes, 1.0) for b in batches])
    mask = np.concatenate([pad(b.mask, False) for b in batches])
    stats = [b.stats for b in batches if b.stats is not None]
    drawn = reduce(GenerationStats.add, stats) if stats else None
    return (encode_poses(poses, table.length, table.depth),
            encode_sizes(sizes, table.length, table.depth),
            torch.as_tensor(mask), drawn)


def _data_spec(relation: Relation, settings: TrainSettings) -> str:
    if settings.object_counts:
        return (f"{relation.name}.generate(samples / {len(settings.object_counts)}, seed + i, "
                f"num_objects=k) for i, k in enumerate({list(settings.object_counts)})")
    return f"{relation.name}.generate(samples, seed)"


def single_samples(relation: Relation, model: Denoiser, schedule: Schedule, n: int,
                   levels: int, seed: int, table: Table | None = None, temperature: float = 0.5,
                   quiet: float = 0.2, num_objects: int | None = None
                   ) -> tuple[RelationBatch, np.ndarray]:
    """``n`` single-relation samples of the denoiser alone, for the shapes of ``n`` fresh
    generator examples: the batch (its shapes) and the sampled poses ``(n, K, 3)``."""
    table = table or Table()
    batch = relation.generate(n, seed=seed + 10_000, table=table, num_objects=num_objects)
    if relation.window:  # the denoiser alone judged on what it models: runs of its window
        batch = windowed(batch, relation.window)
        batch = RelationBatch(batch.sizes[:n], batch.poses[:n], batch.mask[:n], table,
                              batch.stats)
    shapes = encode_sizes(batch.sizes, table.length, table.depth)
    mask = None if relation.denoiser_arity().is_fixed else torch.as_tensor(batch.mask)
    gen = torch.Generator().manual_seed(seed)
    feats = reverse_sample(model, schedule.respaced(levels), shapes, mask, gen, temperature,
                           quiet)
    return batch, decode_poses(feats, table.length, table.depth)


def success_rate(relation: Relation, model: Denoiser, schedule: Schedule, n: int, levels: int,
                 seed: int, table: Table | None = None, temperature: float = 0.5,
                 quiet: float = 0.2, num_objects: int | None = None) -> float:
    """Share of ``n`` single-relation samples (shapes from the generator) the classifier accepts;
    ``num_objects`` fixes the object count of a variable-arity relation's samples."""
    batch, poses = single_samples(relation, model, schedule, n, levels, seed, table,
                                  temperature, quiet, num_objects)
    return float(relation.classify(batch.sizes, poses, batch.table, batch.mask).mean())


def recipe(relation: Relation, settings: TrainSettings
           ) -> tuple[DenoiserConfig, TrainSettings]:
    """The architecture and the settings ``train`` uses for ``relation``: the defaults of its
    arity with the relation's own overrides (``Relation.architecture``, ``Relation.training``)
    wherever the caller left a setting unset, and the architecture's default steps and batch."""
    own = relation.training or {}
    settings = replace(settings, **{k: v for k, v in own.items() if getattr(settings, k) is None})
    arity = relation.denoiser_arity()
    config = config_for(arity.min, arity.max, arity.is_fixed)
    if relation.architecture:
        config = config.model_validate({**config.model_dump(), **relation.architecture})
    settings = replace(settings, steps=settings.steps or DEFAULT_STEPS[config.kind],
                       batch=settings.batch or DEFAULT_BATCH[config.kind])
    return config, settings


def train(relation: Relation, settings: TrainSettings, progress: Progress | None = None,
          table: Table | None = None) -> tuple[Denoiser, WeightsMetadata]:
    table = table or Table()
    config, settings = recipe(relation, settings)
    torch.manual_seed(settings.seed)
    gen = torch.Generator().manual_seed(settings.seed)
    poses, shapes, mask, drawn = _encoded(relation, settings.samples, settings.seed, table,
                                          settings.object_counts)
    arity = relation.denoiser_arity()
    device = devices.resolve(settings.device)
    model = Denoiser(config).to(device)
    schedule = Schedule.cosine(settings.schedule_steps)
    opt = torch.optim.AdamW(model.parameters(), lr=settings.lr)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, settings.steps)
    losses: list[float] = []
    start = time.perf_counter()
    model.train()
    for step in range(1, settings.steps + 1):
        idx = torch.randint(0, len(poses), (settings.batch,), generator=gen)
        x0, g, m = poses[idx], shapes[idx], mask[idx]
        level = torch.randint(0, settings.schedule_steps, (settings.batch,), generator=gen)
        noise = torch.randn(x0.shape, generator=gen) * m[..., None]
        xt = schedule.add_noise(x0, level, noise)
        xt, g, m, noise = (v.to(device) for v in (xt, g, m, noise))
        pred = model(xt, g, (level.float() / settings.schedule_steps).to(device),
                     None if arity.is_fixed else m)
        loss = ((pred - noise) ** 2 * m[..., None]).sum() / (m.sum() * 4)
        opt.zero_grad()
        loss.backward()
        opt.step()
        sched.step()
        losses.append(float(loss.detach()))
        if progress is not None:
            progress(step, settings.steps, losses[-1])
    wall = time.perf_counter() - start
    model = model.cpu().eval()  # measured and saved on the CPU, where the weights are used
    batch, sampled = single_samples(relation, model, schedule, settings.eval_samples,
                                    settings.eval_levels, settings.seed, table,
                                    settings.eval_temperature, settings.eval_quiet)
    rate = float(relation.classify(batch.sizes, sampled, table, batch.mask).mean())
    refined = quality.refined_success(relation, batch, sampled) if settings.refined_eval else None
    measured = quality.Quality(rate, refined, drawn, quality.loss_drop(losses))
    measured.warnings = quality.warnings(measured, relation.name, settings.steps,
                                         DEFAULT_STEPS[config.kind])
    metadata = WeightsMetadata(
        relation=relation.name,
        arity=arity_dict(relation),
        architecture=config,
        schedule={"kind": "cosine", "steps": settings.schedule_steps},
        training={**asdict(settings), "data": _data_spec(relation, settings),
                  "wall_seconds": round(wall, 1),
                  "trained_at": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ")},
        distribution=relation.distribution or "",
        metrics={"final_loss": float(np.mean(losses[-100:])), "first_loss": losses[0],
                 **measured.metrics()},
        warnings=measured.warnings,
    )
    return model, metadata
