"""Planning: from an instruction and an object list to a ``Plan`` (ground relations to
satisfy, or poses). Planners are plugins (``setitup.planners``); this package holds what they
share: ``plan()`` (run and validate one), the plan checker (``checks``), the paper's prompts
(``prompts``), program induction (``induction``), the LLM pipelines (``llm``), and the rule
planners' helpers (``builder``, ``instruction``)."""

from setitup.planning.plan import ALIASES, plan

__all__ = ["ALIASES", "plan"]
