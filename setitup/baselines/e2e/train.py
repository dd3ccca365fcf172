"""Training the end-to-end baseline on the CPU, reproducible from a seed.

The data are the paper's: synthetic single-relation scenes (``per_relation`` of each relation,
30,000 in all by default, as in the paper) and the families' 15 training examples. Those 15
would be 0.05% of uniformly drawn batches, so ``example_share`` of every batch is drawn from
them instead; the paper only says the two sources were mixed.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import asdict, dataclass

import numpy as np
import torch

from setitup.baselines.e2e.data import E2EData, training_data
from setitup.baselines.e2e.network import E2EConfig, LanguageConditionedDenoiser
from setitup.baselines.text import SentenceEncoder
from setitup.diffusion.schedule import Schedule
from setitup.models import Scene
from setitup.relation import Relation

Progress = Callable[[int, int, float], None]


@dataclass
class E2ETrainSettings:
    per_relation: int = 1250
    steps: int = 5000
    batch: int = 128
    example_share: float = 0.25
    lr: float = 1e-3
    seed: int = 0
    schedule_steps: int = 1500
    max_objects: int = 16


@dataclass
class Embeddings:
    names: torch.Tensor  # (V_names, E)
    texts: torch.Tensor  # (V_texts, E)


def embed(data: E2EData, encoder: SentenceEncoder) -> Embeddings:
    return Embeddings(torch.as_tensor(encoder.encode(data.name_vocab)),
                      torch.as_tensor(encoder.encode(data.text_vocab)))


def _batch_rows(scene_rows: torch.Tensor, synthetic_rows: torch.Tensor,
                settings: E2ETrainSettings, gen: torch.Generator) -> torch.Tensor:
    n_scene = round(settings.batch * settings.example_share) if len(scene_rows) else 0
    pick = [synthetic_rows[torch.randint(0, len(synthetic_rows), (settings.batch - n_scene,),
                                         generator=gen)]]
    if n_scene:
        pick.append(scene_rows[torch.randint(0, len(scene_rows), (n_scene,), generator=gen)])
    return torch.cat(pick)


def train(relations: Iterable[Relation], examples: Iterable[tuple[str, Scene]],
          encoder: SentenceEncoder, settings: E2ETrainSettings | None = None,
          progress: Progress | None = None
          ) -> tuple[LanguageConditionedDenoiser, dict, E2EData, Embeddings]:
    """Train and return the network, a training record (for the metadata), the data and their
    embeddings (for measuring the result)."""
    s = settings or E2ETrainSettings()
    relations, examples = list(relations), list(examples)
    torch.manual_seed(s.seed)
    gen = torch.Generator().manual_seed(s.seed)
    t_data = time.perf_counter()
    data = training_data(relations, examples, s.per_relation, s.seed, s.max_objects)
    emb = embed(data, encoder)
    data_seconds = time.perf_counter() - t_data
    model = LanguageConditionedDenoiser(E2EConfig(objects=s.max_objects, text_dim=encoder.dim))
    schedule = Schedule.cosine(s.schedule_steps)
    opt = torch.optim.AdamW(model.parameters(), lr=s.lr)
    lr_schedule = torch.optim.lr_scheduler.CosineAnnealingLR(opt, s.steps)
    losses: list[float] = []
    start = time.perf_counter()
    scene_rows = torch.nonzero(data.scene_level).flatten()
    synthetic_rows = torch.nonzero(~data.scene_level).flatten()
    model.train()
    for step in range(1, s.steps + 1):
        rows = _batch_rows(scene_rows, synthetic_rows, s, gen)
        x0, g, m = data.poses[rows], data.shapes[rows], data.mask[rows]
        level = torch.randint(0, s.schedule_steps, (len(rows),), generator=gen)
        noise = torch.randn(x0.shape, generator=gen) * m[..., None]
        xt = schedule.add_noise(x0, level, noise)
        pred = model(xt, g, emb.names[data.names[rows]], emb.texts[data.texts[rows]],
                     level.float() / s.schedule_steps, m)
        loss = ((pred - noise) ** 2 * m[..., None]).sum() / (m.sum() * 4)
        opt.zero_grad()
        loss.backward()
        opt.step()
        lr_schedule.step()
        losses.append(float(loss.detach()))
        if progress is not None:
            progress(step, s.steps, losses[-1])
    model.eval()
    record = {
        "settings": asdict(s),
        "data": {"synthetic": int((~data.scene_level).sum()),
                 "scene_examples": int(data.scene_level.sum()),
                 "relations": [r.name for r in relations],
                 "spec": "relation.generate(per_relation, seed + 7919 * index) for each "
                         "relation, scenes over max_objects dropped; plus every family's "
                         "examples.json", "distinct_texts": len(data.text_vocab),
                 "distinct_names": len(data.name_vocab)},
        "wall_seconds": round(time.perf_counter() - start, 1),
        "data_seconds": round(data_seconds, 1),
        "final_loss": float(np.mean(losses[-100:])),
        "first_loss": losses[0],
    }
    return model, record, data, emb


def relation_success(model: LanguageConditionedDenoiser, relations: Iterable[Relation],
                     encoder: SentenceEncoder, samples: int = 32, seed: int = 0,
                     schedule_steps: int = 1500, levels: int = 50, temperature: float = 0.5,
                     quiet: float = 0.2) -> dict[str, float]:
    """Per relation, the share of fresh synthetic scenes (shapes from its generator, its
    description as the instruction) whose sampled poses the relation's classifier accepts."""
    from setitup.baselines.e2e.data import describe
    from setitup.diffusion.encoding import decode_poses, encode_sizes
    from setitup.diffusion.sampling import reverse_process
    from setitup.models import Table

    table = Table()
    schedule = Schedule.cosine(schedule_steps).respaced(levels)
    out = {}
    for offset, relation in enumerate(relations):
        batch = relation.generate(samples, seed=seed + 50_000 + offset, table=table)
        counts = batch.mask.sum(1)
        keep = counts <= model.config.objects
        sizes, mask = batch.sizes[keep], batch.mask[keep]
        k = min(sizes.shape[1], model.config.objects)
        sizes, mask = sizes[:, :k], mask[:, :k]
        names = torch.as_tensor(encoder.encode([f"object {i + 1}" for i in range(k)]))
        texts = torch.as_tensor(encoder.encode([describe(relation, int(c))
                                                for c in mask.sum(1)]))
        b = len(sizes)
        shapes = encode_sizes(sizes, table.length, table.depth)
        m = torch.as_tensor(mask)
        name_emb = names[None].expand(b, -1, -1)
        gen = torch.Generator().manual_seed(seed + offset)
        feats = reverse_process(lambda x, t, s=shapes, n=name_emb, e=texts, mm=m:
                                model(x, s, n, e, t, mm), schedule, (b, k, 4), gen,
                                temperature, quiet)
        poses = decode_poses(feats, table.length, table.depth)
        out[relation.name] = float(relation.classify(sizes, poses, table, mask).mean())
    return out
