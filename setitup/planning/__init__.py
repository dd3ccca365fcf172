"""Planners: from an instruction and an object list to the ground relations a layout must
satisfy. The offline rule planners live with their families (``TaskFamily.rule_plan``); the LLM
pipeline (program induction, binding, self-reflection) will slot in beside them here."""

from setitup.planning.plan import PLANNERS, plan

__all__ = ["PLANNERS", "plan"]
