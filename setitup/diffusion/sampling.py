"""The single-relation reverse process (the paper's eq. 1): used to measure a trained denoiser
on its own relation. The composed sampler builds on the same schedule constants."""

from __future__ import annotations

import torch

from setitup.diffusion.networks import Denoiser
from setitup.diffusion.schedule import Schedule


@torch.no_grad()
def reverse_sample(model: Denoiser, schedule: Schedule, shapes: torch.Tensor,
                   mask: torch.Tensor | None, generator: torch.Generator,
                   temperature: float = 1.0, quiet: float = 0.0) -> torch.Tensor:
    """Draw poses ``(B, K, 4)`` for ``shapes (B, K, 2)`` from noise, level by level.

    ``temperature`` scales the injected noise: below 1 the chain samples a sharpened
    distribution (the paper's appendix notes the same for ULA), which keeps samples inside the
    relation's tolerances instead of in the blurred tails of the learned density. The last
    ``quiet`` share of the levels injects no noise at all: those steps only sharpen.
    """
    b, k = shapes.shape[:2]
    x = torch.randn(b, k, 4, generator=generator)
    for i in reversed(range(len(schedule))):
        eps = model(x, shapes, schedule.time_input(i, b), mask)
        noise = torch.randn(x.shape, generator=generator)
        x = schedule.reverse_step(x, eps, i, noise, temperature * schedule.noisy(i, quiet))
    return x
