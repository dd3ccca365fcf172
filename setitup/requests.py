"""One arrange request as data: a batch line and a ``POST /arrange`` body are the same model.

The fields are ``setitup.arrange``'s arguments, validated at the boundary (unknown keys
refused), so a file, a server and the Python API agree on what a request may say.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from setitup.models import Pose, Scene


class ArrangeRequest(BaseModel):
    """What to arrange and how: the arguments of ``setitup.arrange``."""

    model_config = ConfigDict(extra="forbid")

    family: str = Field(max_length=100, description="task family or alias, e.g. dining")
    instruction: str | None = Field(default=None, max_length=4000,
                                    description="what the user asked (default: the family's "
                                    "shipped request, with its objects)")
    objects: list[str] | None = Field(default=None, max_length=200,
                                      description="catalog names (fork_1) or name:LxD")
    scene: Scene | None = Field(default=None, description="table and objects with sizes "
                                "(instead of objects)")
    fixed: dict[str, Pose] | list[str] | None = Field(
        default=None, description="objects kept exactly where they are: name -> [x, y, theta], "
        "or names of scene objects that keep their given pose")
    planner: str = Field(default="offline", max_length=100)
    model: str | None = Field(default=None, max_length=500)
    api_base: str | None = Field(default=None, max_length=2000,
                                 description="the model's server (overrides the caller's)")
    seed: int = Field(default=0, ge=0, le=2**31 - 1)
    candidates: int = Field(default=16, ge=1, le=256)
    time_budget: float | None = Field(default=None, gt=0, le=3600,
                                      description="seconds the grounding may take")

    def run(self, llm=None, registry=None, time_budget: float | None = None):
        """``arrange`` this request (its ``Arrangement``). ``llm``: the caller's
        ``LLMSettings``, this request's ``api_base`` laid over them; ``time_budget``: a
        caller's ceiling on the request's own."""
        from setitup.arrangement import arrange

        return arrange(**self.arguments(llm, registry, time_budget))

    def arguments(self, llm=None, registry=None, time_budget: float | None = None
                  ) -> dict[str, Any]:
        """The keyword arguments of ``arrange`` for this request (see ``run``), for one call
        or for ``arrange_together``."""
        from setitup.llm.settings import LLMSettings

        settings = (llm or LLMSettings()).for_request(self.api_base)
        budgets = [b for b in (self.time_budget, time_budget) if b is not None]
        return {"family": self.family, "instruction": self.instruction,
                "objects": self.objects, "scene": self.scene, "fixed": self.fixed,
                "planner": self.planner, "seed": self.seed, "candidates": self.candidates,
                "registry": registry, "model": self.model,
                "time_budget": min(budgets) if budgets else None, "llm": settings}
