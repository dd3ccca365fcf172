"""Diffusion over object poses, split the way diffusion libraries split it: the noise
``schedule`` (no weights), the denoiser ``networks``, the ``trainer``, ``weights`` storage, and
the sampling loops (``setitup.sampler``). Importing this package imports torch."""
