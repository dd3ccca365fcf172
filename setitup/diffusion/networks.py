"""Denoiser networks eps_R(p, g, t), as in the paper's appendix.

Shape and pose encoders (two layers with SiLU, to half then full hidden size), a sinusoidal time
embedding lifted to 4x hidden with Mish and back, and a pose decoder per object. Fixed-arity
relations use an MLP over the concatenated features; variable-arity relations use a transformer
over object tokens, with a padding mask and a reading-order position embedding.
"""

from __future__ import annotations

import math
from typing import Literal

import torch
from pydantic import BaseModel, Field
from torch import nn

from setitup.diffusion.encoding import POSE_DIM, SHAPE_DIM


class DenoiserConfig(BaseModel):
    """Everything needed to rebuild a denoiser; stored in the weights' metadata."""

    kind: Literal["mlp", "transformer"]
    objects: int = Field(ge=1, description="fixed arity, or the most objects (transformer)")
    hidden: int = Field(default=256, ge=8)
    layers: int = Field(default=4, ge=1)
    heads: int = Field(default=4, ge=1)
    time_width: int = Field(default=4, ge=1, description="time MLP width, x hidden")
    positional: bool = Field(default=True, description="transformer: learned slot embeddings "
                             "(argument order matters); False treats the objects as a set, "
                             "which carries to object counts never seen in training")


class TimeEmbedding(nn.Module):
    def __init__(self, hidden: int, width: int = 4):
        super().__init__()
        self.hidden = hidden
        self.net = nn.Sequential(nn.Linear(hidden, width * hidden), nn.Mish(),
                                 nn.Linear(width * hidden, hidden))

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        half = self.hidden // 2
        freqs = torch.exp(-math.log(10000.0) * torch.arange(half, dtype=torch.float32,
                                                            device=t.device) / half)
        args = (t.float() * 1000.0)[:, None] * freqs[None, :]
        emb = torch.cat([args.sin(), args.cos()], -1)
        if emb.shape[-1] < self.hidden:
            emb = torch.nn.functional.pad(emb, (0, self.hidden - emb.shape[-1]))
        return self.net(emb)


def encoder(inputs: int, hidden: int) -> nn.Module:
    return nn.Sequential(nn.Linear(inputs, hidden // 2), nn.SiLU(), nn.Linear(hidden // 2, hidden))


class Denoiser(nn.Module):
    """Predicts the noise on ``poses (B, K, 4)`` given ``shapes (B, K, 2)``, ``t (B,)`` in [0, 1)
    and ``mask (B, K)`` (True for real objects)."""

    def __init__(self, config: DenoiserConfig):
        super().__init__()
        self.config = config
        h = config.hidden
        self.shape_encoder = encoder(SHAPE_DIM, h)
        self.pose_encoder = encoder(POSE_DIM, h)
        self.time_embedding = TimeEmbedding(h, config.time_width)
        self.pose_decoder = nn.Sequential(nn.Linear(h, h // 2), nn.SiLU(),
                                          nn.Linear(h // 2, POSE_DIM))
        if config.kind == "mlp":
            k = config.objects
            layers: list[nn.Module] = [nn.Linear((2 * k + 1) * h, h), nn.SiLU()]
            for _ in range(config.layers - 1):
                layers += [nn.Linear(h, h), nn.SiLU()]
            layers.append(nn.Linear(h, k * h))
            self.backbone = nn.Sequential(*layers)
        else:
            self.token = nn.Linear(2 * h, h)
            self.position = nn.Embedding(config.objects, h) if config.positional else None
            layer = nn.TransformerEncoderLayer(h, config.heads, 2 * h, dropout=0.0,
                                               batch_first=True, norm_first=True)
            self.backbone = nn.TransformerEncoder(layer, config.layers,
                                                  enable_nested_tensor=False)
            self.norm = nn.LayerNorm(h)

    def forward(self, poses: torch.Tensor, shapes: torch.Tensor, t: torch.Tensor,
                mask: torch.Tensor | None = None) -> torch.Tensor:
        return self.denoise(poses, self.shape_encoder(shapes), self.time_embedding(t), mask)

    def denoise(self, poses: torch.Tensor, shape_features: torch.Tensor,
                time_features: torch.Tensor, mask: torch.Tensor | None = None) -> torch.Tensor:
        """``forward`` on precomputed shape features ``(B, K, h)`` and time features ``(B, h)``
        (or ``(1, h)``, broadcast): the composed sampler encodes the constant shapes once and
        the shared noise level once per step instead of once per row."""
        b, k = poses.shape[:2]
        g, p = shape_features, self.pose_encoder(poses)
        time = time_features.expand(b, -1)
        if self.config.kind == "mlp":
            feats = torch.cat([g.reshape(b, -1), p.reshape(b, -1), time], -1)
            hidden = self.backbone(feats).reshape(b, k, -1)
        else:
            if k > self.config.objects:
                raise ValueError(f"this denoiser takes at most {self.config.objects} objects, "
                                 f"got {k}")
            tokens = self.token(torch.cat([g, p], -1)) + time[:, None, :]
            if self.position is not None:
                tokens = tokens + self.position(torch.arange(k, device=tokens.device))[None]
            pad = None if mask is None else ~mask
            hidden = self.norm(self.backbone(tokens, src_key_padding_mask=pad))
        out = self.pose_decoder(hidden)
        return out if mask is None else out * mask[..., None]


def config_for(arity_min: int, arity_max: int | None, fixed: bool) -> DenoiserConfig:
    """The default architecture for a relation of this arity (sized for CPU training)."""
    if fixed:
        # time_width 1 (the paper lifts the time embedding to 4x hidden) trains ~1.5x faster on
        # the CPU with no measured loss in single-relation success. Hidden 128, not the
        # paper's 256: grounding runs every factor's network 99 times a request, and at 256
        # that was two thirds of a warm request. Trained twice as long (DEFAULT_STEPS), the
        # 128-wide networks reach the 256-wide ones' losses, and the composed layouts are as
        # good as those of another training of the 256-wide ones (docs/grounding.md).
        return DenoiserConfig(kind="mlp", objects=arity_min, hidden=128, layers=4, time_width=1)
    return DenoiserConfig(kind="transformer", objects=max(32, arity_max or 32), hidden=128,
                          layers=2, heads=4)
