"""The noise schedule: betas and the constants of the reverse and ULA steps. No weights.

Cosine schedule (Nichol & Dhariwal 2021), as the paper uses, with ``steps`` training levels. A
sampler may run on fewer levels: ``respaced`` keeps the cumulative alphas of chosen training
levels and recomputes the betas between them, so a denoiser trained on all levels samples on any
subset of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

#: Denoised pose features live in [-1, 1] (table-normalised x, y; cos and sin).
CLIP = 1.0


def cosine_alphas_cumprod(steps: int, s: float = 0.008) -> torch.Tensor:
    t = torch.arange(steps + 1, dtype=torch.float64) / steps
    f = torch.cos((t + s) / (1 + s) * math.pi / 2) ** 2
    alphas_cumprod = f / f[0]
    betas = (1 - alphas_cumprod[1:] / alphas_cumprod[:-1]).clamp(max=0.999)
    return torch.cumprod(1 - betas, 0)


@dataclass
class Schedule:
    """``alphas_cumprod[i]`` for levels ``timesteps[i]`` (training-level indices, increasing)."""

    alphas_cumprod: torch.Tensor  # float64, (L,)
    timesteps: torch.Tensor  # long, (L,)
    train_steps: int

    @classmethod
    def cosine(cls, steps: int = 1500) -> Schedule:
        return cls(cosine_alphas_cumprod(steps), torch.arange(steps), steps)

    def __len__(self) -> int:
        return len(self.timesteps)

    @property
    def betas(self) -> torch.Tensor:
        prev = torch.cat([torch.ones(1, dtype=torch.float64), self.alphas_cumprod[:-1]])
        return 1 - self.alphas_cumprod / prev

    def respaced(self, levels: int) -> Schedule:
        """The same schedule on ``levels`` evenly spaced training levels."""
        idx = torch.linspace(0, len(self) - 1, levels).round().long().unique()
        return Schedule(self.alphas_cumprod[idx], self.timesteps[idx], self.train_steps)

    def add_noise(self, x0: torch.Tensor, level: torch.Tensor, noise: torch.Tensor
                  ) -> torch.Tensor:
        """``q(x_t | x_0)`` at level indices ``level`` (one per batch row)."""
        a = self.alphas_cumprod[level].to(x0.dtype)
        shape = (-1,) + (1,) * (x0.dim() - 1)
        return a.sqrt().view(shape) * x0 + (1 - a).sqrt().view(shape) * noise

    def reverse_constants(self, i: int) -> tuple[float, float, float]:
        """``(B, C, D)`` of the paper's step ``x' = B (x - C eps + D xi)`` at level index ``i``.

        With ``alpha = 1 - beta``: ``B = 1/sqrt(alpha)``, ``C = beta / sqrt(1 - alpha_bar)``,
        ``D = sqrt(alpha) * sigma`` with the small-variance choice ``sigma^2`` = the posterior
        variance ``beta (1 - alpha_bar_prev) / (1 - alpha_bar)`` (``beta`` at the last level).
        """
        beta = float(self.betas[i])
        alpha_bar = float(self.alphas_cumprod[i])
        prev = float(self.alphas_cumprod[i - 1]) if i > 0 else 1.0
        alpha = 1 - beta
        var = beta * (1 - prev) / (1 - alpha_bar) if i > 0 else 0.0
        return 1 / math.sqrt(alpha), beta / math.sqrt(1 - alpha_bar), math.sqrt(alpha * var)

    def predict_x0(self, x: torch.Tensor, eps: torch.Tensor, i: int,
                   clip: float | None = CLIP) -> torch.Tensor:
        """The denoised estimate at level index ``i``, clipped to the feature range."""
        a = float(self.alphas_cumprod[i])
        x0 = (x - math.sqrt(1 - a) * eps) / math.sqrt(a)
        return x0 if clip is None else x0.clamp(-clip, clip)

    def reverse_step(self, x: torch.Tensor, eps: torch.Tensor, i: int, noise: torch.Tensor,
                     temperature: float = 1.0, clip: float | None = CLIP) -> torch.Tensor:
        """One reverse step from level index ``i`` to ``i - 1``.

        Unclipped this is the paper's ``B (x - C eps + D xi)``; with ``clip`` the posterior mean
        is formed from the clipped denoised estimate (as diffusers' DDPM scheduler does). The
        top levels of the cosine schedule have ``B`` near 30, so without the clip a small error
        of a denoiser there is amplified and a sample can run off to thousands.
        """
        big_b, c, d = self.reverse_constants(i)
        if clip is None:
            return big_b * (x - c * eps + temperature * d * noise)
        beta = float(self.betas[i])
        a = float(self.alphas_cumprod[i])
        prev = float(self.alphas_cumprod[i - 1]) if i > 0 else 1.0
        x0 = self.predict_x0(x, eps, i, clip)
        mean = (math.sqrt(prev) * beta / (1 - a)) * x0 + (
            math.sqrt(1 - beta) * (1 - prev) / (1 - a)) * x
        return mean + temperature * big_b * d * noise

    def noisy(self, i: int, quiet: float) -> float:
        """1 where level index ``i`` injects noise, 0 in the last ``quiet`` share of levels."""
        return 0.0 if i < quiet * len(self) else 1.0

    def time_input(self, i: int, batch: int) -> torch.Tensor:
        """What the network sees as ``t``: the training level, scaled to [0, 1)."""
        return torch.full((batch,), float(self.timesteps[i]) / self.train_steps)
