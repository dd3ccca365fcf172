"""The single-network reverse process (the paper's eq. 1): used to measure a trained denoiser
on its own relation, and by the end-to-end baseline. The composed sampler builds on the same
schedule constants."""

from __future__ import annotations

from collections.abc import Callable

import torch

from setitup.diffusion.networks import Denoiser
from setitup.diffusion.schedule import Schedule

#: ``eps(x, t)``: the noise a network predicts on ``x (B, K, 4)`` at network time ``t (B,)``.
NoiseFn = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


@torch.no_grad()
def reverse_process(eps: NoiseFn, schedule: Schedule, shape: tuple[int, ...],
                    generator: torch.Generator, temperature: float = 1.0,
                    quiet: float = 0.0) -> torch.Tensor:
    """Draw pose features of ``shape`` from noise, level by level.

    ``temperature`` scales the injected noise: below 1 the chain samples a sharpened
    distribution (the paper's appendix notes the same for ULA), which keeps samples inside the
    relation's tolerances instead of in the blurred tails of the learned density. The last
    ``quiet`` share of the levels injects no noise at all: those steps only sharpen.
    """
    x = torch.randn(shape, generator=generator)
    for i in reversed(range(len(schedule))):
        e = eps(x, schedule.time_input(i, shape[0]))
        noise = torch.randn(x.shape, generator=generator)
        x = schedule.reverse_step(x, e, i, noise, temperature * schedule.noisy(i, quiet))
    return x


def reverse_sample(model: Denoiser, schedule: Schedule, shapes: torch.Tensor,
                   mask: torch.Tensor | None, generator: torch.Generator,
                   temperature: float = 1.0, quiet: float = 0.0) -> torch.Tensor:
    """Draw poses ``(B, K, 4)`` for ``shapes (B, K, 2)`` from one relation's denoiser."""
    b, k = shapes.shape[:2]
    return reverse_process(lambda x, t: model(x, shapes, t, mask), schedule, (b, k, 4),
                           generator, temperature, quiet)
