"""The end-to-end diffusion baseline: ``network`` (the denoiser), ``data`` (its training set),
``train`` (the loop), ``model`` (weights, sampling and ``arrange``)."""
