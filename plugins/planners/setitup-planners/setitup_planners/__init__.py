"""The built-in planners, registered through ``setitup.planners`` like any third party's.

- ``offline``: the family's hand-written rule program (no LLM; the default, what CI uses);
- ``setitup``: the paper's LLM pipeline (program induction, binding, self-reflection);
- ``llm-diffusion``: the paper's ablation (relations straight from an LLM, same grounding);
- ``direct-llm``: the TidyBot-style baseline (the LLM writes the poses);
- ``e2e-diffusion``: the end-to-end language-conditioned diffusion baseline.

Each class is a thin adapter: the work is in ``setitup.planning`` and ``setitup.baselines``.
"""

from __future__ import annotations

from setitup import hookimpl
from setitup.models import Plan
from setitup.planner import Planner, PlanRequest

SETITUP_PLUGIN_API = 1


class OfflinePlanner(Planner):
    name = "offline"
    description = "the family's hand-written rule program (no LLM, no network)"
    relaxes = True
    reads_requests = True

    def plan(self, request: PlanRequest) -> Plan:
        from setitup.planning.tidiness import HELD_OUT, INSTEAD, people_layouts, with_preferences

        result = request.family.rule_plan(request.instruction, request.scene)
        held_out = HELD_OUT.get()
        if held_out is not None and request.options.get("tidiness", True):
            # what people's layouts of the family keep together, under the rules and wishes
            result = with_preferences(result, people_layouts(request.family), request.scene,
                                      request.registry.relations, exclude=held_out,
                                      instead=INSTEAD.get())
        return result.model_copy(update={"scene": request.scene, "planner": self.name})


class SetItUpPlanner(Planner):
    name = "setitup"
    description = ("the paper's LLM pipeline: program induction from the sketch and examples, "
                   "binding with chain of thought, up to 3 rounds of self-reflection")
    needs_model = True

    def plan(self, request: PlanRequest) -> Plan:
        from setitup.planning.llm import setitup_plan

        return setitup_plan(request, self.name)


class LLMDiffusionPlanner(Planner):
    name = "llm-diffusion"
    description = ("the paper's ablation: relations straight from an LLM given the examples "
                   "(no sketch, no induction, no reflection), same grounding")
    needs_model = True
    label = "LLM-Diffusion ablation (measured)"

    def plan(self, request: PlanRequest) -> Plan:
        from setitup.planning.llm import llm_diffusion_plan

        return llm_diffusion_plan(request, self.name)


class DirectLLMPlanner(Planner):
    name = "direct-llm"
    description = "TidyBot-style baseline: the LLM writes every object's pose (the paper's prompt)"
    needs_model = True
    places_objects = True
    label = "Direct LLM baseline (measured)"

    def plan(self, request: PlanRequest) -> Plan:
        from setitup.planning.llm import direct_llm_plan

        return direct_llm_plan(request, self.name)


class E2EDiffusionPlanner(Planner):
    name = "e2e-diffusion"
    description = ("end-to-end language-conditioned diffusion baseline (StructDiffusion-style; "
                   "needs the e2e extra)")
    places_objects = True
    label = "e2e-diffusion baseline (measured)"

    def plan(self, request: PlanRequest) -> Plan:
        from setitup.baselines.e2e.model import plan
        from setitup.errors import InvalidInputError

        if request.fixed:
            raise InvalidInputError(f"the {self.name} baseline cannot keep objects fixed")
        return plan(request.family, request.instruction, request.scene, request.seed)


@hookimpl
def register_planners(register) -> None:
    for planner in (OfflinePlanner(), SetItUpPlanner(), LLMDiffusionPlanner(),
                    DirectLLMPlanner(), E2EDiffusionPlanner()):
        register(planner)
