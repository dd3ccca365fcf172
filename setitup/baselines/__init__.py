"""Baselines the paper compares against, measured in the same ``setitup eval`` run.

``e2e`` is the end-to-end diffusion model (StructDiffusion-style, the paper's appendix): one
language-conditioned network that maps an instruction and object shapes straight to poses,
with no relations in between. It needs the optional ``e2e`` extra (a sentence encoder).
"""
