"""Pose grounding: from a grounding graph to poses that satisfy it.

``graph`` compiles ground relations into batched factors, ``physics`` holds the analytic
collision and on-table penalties, ``sampler`` runs the composed annealed-ULA diffusion,
``refine`` polishes samples on the relations' own violations, ``report`` measures layouts, and
``ground`` ties them together.
"""

from typing import Any

__all__ = ["GroundingSettings", "GroundingStep", "ground"]


def __getattr__(name: str) -> Any:
    # ``graph`` and ``report`` are numpy only; ``ground`` pulls in torch, so it loads on first
    # use (plugin discovery imports the planners, which compile graphs, not the sampler).
    if name in __all__:
        from setitup.grounding import pipeline

        return getattr(pipeline, name)
    raise AttributeError(name)
