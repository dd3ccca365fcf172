"""The Planner interface: how a method turns a request into a ``Plan``.

Planners are plugins (``setitup.planners``) like relations, families and LLM providers. The
built-in ones (the family's rule program, the paper's LLM pipeline and its ablation, the
Direct-LLM and end-to-end diffusion baselines) register through the same entry point a third
party's would. A planner either proposes ground relations (the composed sampler grounds them)
or writes poses itself (``Plan.poses``; grounding is skipped) — one result type either way.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from setitup.llm.settings import LLMSettings
from setitup.models import Plan, Scene
from setitup.request import Request

if TYPE_CHECKING:
    from setitup.family import TaskFamily
    from setitup.registry import Registry


#: Other names people use for planners, resolved wherever a planner is looked up
#: (``Registry.planner``).
PLANNER_ALIASES = {"rules": "offline", "rule": "offline"}


@dataclass
class PlanRequest:
    """Everything a planner may read. ``model`` is a model spec for LLM planners
    (``gpt-4o-mini``, ``ollama_chat/llama3``, ``script:answers.json``); ``cache`` lets the LLM
    client answer repeated prompts from its cache; ``seed`` is the grounding seed (planners
    that ground a candidate plan while reflecting, or that sample poses, use it). ``llm``:
    how the model is reached and what its calls may spend (``setitup.llm.settings``)."""

    family: TaskFamily
    instruction: str
    scene: Scene
    registry: Registry
    model: str | None = None
    cache: bool = True
    seed: int = 0
    fixed: list[str] = field(default_factory=list)
    progress: Callable[[str], None] = field(default=lambda _msg: None)
    options: dict[str, Any] = field(default_factory=dict)
    llm: LLMSettings | None = None
    #: The caller's request model (``setitup.request``), beside or instead of the prose; a
    #: planner that reads it sets ``reads_requests``.
    request: Request | None = None

    @property
    def relations(self) -> dict[str, Any]:
        return self.registry.relations


class Planner(ABC):
    """Set ``name`` and ``description``; implement ``plan``.

    ``needs_model``: the planner calls a language model and needs ``--model``.
    ``places_objects``: its plans carry poses (``Plan.poses``) instead of relations to ground.
    ``label``: how reports name it (default ``setitup, <name> planner``).
    ``reads_requests``: it plans a structured request (``PlanRequest.request``: people,
    wishes); for the others ``planning.plan`` adds the request's relations to their plan and
    refuses the rest.
    ``relaxes``: when grounding leaves relations unmet, ``arrange`` drops the failed ones of
    the lowest priority (``planning.relax``) and grounds again (the rule planner's
    self-reflection; LLM planners reflect with the model instead).
    """

    name: str
    description: str = ""
    needs_model: bool = False
    places_objects: bool = False
    label: str | None = None
    relaxes: bool = False
    reads_requests: bool = False

    @abstractmethod
    def plan(self, request: PlanRequest) -> Plan:
        """The plan for ``request``; raise ``setitup.errors.SetItUpError`` subclasses for
        problems a user can fix (bad input, unreachable model)."""

    def display_name(self) -> str:
        return self.label or f"setitup, {self.name} planner"

    def __repr__(self) -> str:
        return f"<Planner {self.name}>"
