"""Pose grounding: from a grounding graph to poses that satisfy it.

``graph`` compiles ground relations into batched factors, ``physics`` holds the analytic
collision and on-table penalties, ``sampler`` runs the composed annealed-ULA diffusion,
``refine`` polishes samples on the relations' own violations, ``report`` measures layouts, and
``ground`` ties them together.
"""

from setitup.grounding.ground import GroundingSettings, ground

__all__ = ["GroundingSettings", "ground"]
