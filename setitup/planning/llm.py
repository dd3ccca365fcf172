"""The LLM planners: the paper's pipeline (induction -> binding -> self-reflection), its
LLM-Diffusion ablation and the Direct-LLM baseline.

Every answer is parsed as data (``llm.parse``) and validated by the shared plan checker
(``planning.checks``); nothing a model writes is executed. Self-reflection sends the checker's
findings back, and, once a proposal passes the static checks, the relations a quick grounding
of it leaves unmet. After the last round the best proposal goes on, chosen by the weight of
its problems (``severity``), not their number, and the plan's ``unresolved`` lists what was
left.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from setitup.errors import InvalidInputError
from setitup.llm.client import LLMClient, connect
from setitup.llm.parse import parse_poses, parse_relations
from setitup.llm.settings import LLMSettings
from setitup.models import GroundRelation, Plan, PlanProblem, PlanRound, Pose
from setitup.planner import PlanRequest
from setitup.planning import prompts
from setitup.planning.checks import CheckResult, check_plan, validate_relations
from setitup.planning.induction import induce
from setitup.providers import Completion

#: Self-reflection rounds after the first proposal (the paper resolved every case within 3).
MAX_REFLECTIONS = 3
#: Candidates of the quick grounding that looks for unmet relations during reflection.
CHECK_CANDIDATES = 8


def client_for(request: PlanRequest) -> LLMClient:
    if not request.model:
        raise InvalidInputError("this planner calls a language model: give --model, e.g. "
                                "--model gpt-4o-mini, --model ollama_chat/llama3.1 or "
                                "--model script:answers.json")
    settings = request.llm if request.llm is not None else LLMSettings()
    return connect(request.model, request.registry, cache=request.cache, settings=settings)


def severity(problem: PlanProblem, objects: int) -> int:
    """How bad one problem is, in units of one relation the checker dropped: an answer that
    places nothing (unreadable or cut off) is worse than any that places something; each
    object left unplaced, each relation grounding left unmet, each contradiction counts."""
    if problem.kind in ("malformed", "truncated"):
        return 3 * objects + 10
    if problem.kind == "unplaced_object":
        return 3 * max(1, len(problem.objects))
    if problem.kind == "contradiction":
        return 4
    if problem.kind == "unmet":
        return 2 * max(1, len(problem.relations))
    if problem.kind == "collision":
        return max(1, len(problem.objects) // 2)
    return 1  # one relation dropped: unknown name, wrong arity, unknown object


@dataclass
class Proposal:
    """What one round produced."""

    result: CheckResult
    text: str
    objects: int

    @property
    def score(self) -> tuple[int, int, int]:
        weight = sum(severity(p, self.objects) for p in self.result.problems)
        return (weight, len(self.result.problems), -len(self.result.relations))


@dataclass
class Reflection:
    rounds: list[PlanRound] = field(default_factory=list)
    best: Proposal | None = None


def unmet_relations(request: PlanRequest, relations: list[GroundRelation]
                    ) -> list[PlanProblem]:
    """Ground the proposal quickly; the relations the best candidate leaves unmet, and
    collisions, as problems (the sampler's report)."""
    from setitup.grounding import GroundingSettings, ground

    settings = GroundingSettings.create(seed=request.seed, candidates=CHECK_CANDIDATES,
                                        retries=0)
    layout = ground(request.scene, relations, request.relations, request.fixed,
                    settings).layout
    failed = [str(c.relation) for c in layout.report.relations if not c.holds]
    problems = []
    if failed:
        problems.append(PlanProblem(
            kind="unmet", relations=failed,
            message=f"grounding the relations left {', '.join(failed)} unmet: they may "
                    "contradict each other or other relations, or ask for more room than "
                    "the table has"))
    if layout.report.collisions:
        pairs = [" & ".join(c.objects) for c in layout.report.collisions]
        problems.append(PlanProblem(
            kind="collision", relations=[],
            objects=[o for c in layout.report.collisions for o in c.objects],
            message=f"grounding the relations left colliding objects ({'; '.join(pairs)}): "
                    "the relations may pack them onto the same spot"))
    return problems


def propose(request: PlanRequest, client: LLMClient, messages: list[dict[str, str]],
            purpose: str, reflections: int = MAX_REFLECTIONS, ground_check: bool = True
            ) -> Reflection:
    """Ask for a relation list, check it, and reflect up to ``reflections`` times."""
    state = Reflection()
    messages = list(messages)
    structured = structured_output(client)
    for index in range(reflections + 1):
        label = purpose if index == 0 else f"reflection {index}"
        request.progress(f"{client.model.id}: {label}")
        answer = client.chat(messages, schema=prompts.RELATIONS_SCHEMA if structured else None,
                             purpose=label)
        result = read_answer(answer, request)
        if result.ok and ground_check:
            result.problems += unmet_relations(request, result.relations)
        proposal = Proposal(result, answer.text, len(request.scene.objects))
        state.rounds.append(PlanRound(index=index, relations=result.relations,
                                      problems=result.problems))
        if state.best is None or proposal.score < state.best.score:
            state.best = proposal
        if result.ok or index == reflections:
            break
        messages += [{"role": "assistant", "content": answer.text},
                     {"role": "user", "content": prompts.reflection_prompt(
                         result.problems, index + 1, reflections, structured)}]
    return state


def structured_output(client: LLMClient) -> bool:
    """Does the model answer in a given JSON schema? Then the schema is the one output
    contract of a call; otherwise the prompt's text format is."""
    return bool(getattr(client.model, "structured", False))


def read_answer(answer: Completion, request: PlanRequest) -> CheckResult:
    """An answer's relation list, checked; an answer cut off at its token cap, or one that
    holds no list, is one problem and no relations."""
    if answer.truncated:
        return CheckResult(problems=[PlanProblem(
            kind="truncated", message="the answer was cut off at its token cap "
            f"({answer.output_tokens} tokens) even after asking again with a higher cap: "
            "give the relation list first and keep the reasoning short")])
    try:
        items = parse_relations(answer.text, list(request.relations))
    except InvalidInputError as exc:
        return CheckResult(problems=[PlanProblem(kind="malformed", message=str(exc))])
    return check_plan(items, request.scene, request.relations, fixed=request.fixed)


def _notes(state: Reflection, reflections: int) -> list[str]:
    best = state.best
    used = len(state.rounds) - 1
    if best is None:
        return []
    if not best.result.problems:
        return [f"{len(best.result.relations)} relations; "
                f"{used} self-reflection round{'s' if used != 1 else ''}"]
    return [f"{len(best.result.problems)} problem(s) left unresolved after {used} "
            f"self-reflection round{'s' if used != 1 else ''} (at most {reflections}); "
            "the best proposal goes on: " + "; ".join(p.message for p in best.result.problems)]


def setitup_plan(request: PlanRequest, planner: str = "setitup",
                 reflections: int = MAX_REFLECTIONS) -> Plan:
    """The paper's pipeline."""
    client = client_for(request)
    request.progress(f"{client.model.id}: program induction for {request.family.name}")
    template = induce(request.family, request.relations, client, force=not request.cache)
    messages = [*prompts.induction_messages(request.family, request.relations),
                {"role": "assistant", "content": template.text},
                {"role": "user", "content": prompts.binding_prompt(
                    request.family, request.relations, request.instruction, request.scene,
                    request.fixed, structured_output(client))}]
    ground_check = bool(request.options.get("ground_check", True))
    state = propose(request, client, messages, "binding", reflections, ground_check)
    assert state.best is not None
    return Plan(family=request.family.name, planner=planner, instruction=request.instruction,
                scene=request.scene, relations=state.best.result.relations,
                model=client.model.id, template=template.text, rounds=state.rounds,
                unresolved=state.best.result.problems, usage=client.usage,
                notes=[f"rule template {template.path}", *_notes(state, reflections)])


def llm_diffusion_plan(request: PlanRequest, planner: str = "llm-diffusion") -> Plan:
    """The ablation: few-shot summary, then relations straight from the model; no sketch, no
    induction, no reflection. Relations that cannot be grounded at all (unknown names, wrong
    arity, unknown objects) are dropped and reported; contradictions are kept, as the
    ablation would keep them."""
    client = client_for(request)
    summary_msgs = prompts.summary_messages(request.family, request.relations)
    summary = client.chat(summary_msgs, purpose="summary")
    messages = [*summary_msgs, {"role": "assistant", "content": summary.text},
                {"role": "user", "content": prompts.llm_diffusion_prompt(
                    request.family, request.relations, request.instruction, request.scene,
                    request.fixed, structured_output(client))}]
    answer = client.chat(messages, purpose="relations", schema=prompts.RELATIONS_SCHEMA
                         if structured_output(client) else None)
    result = read_answer(answer, request)
    rounds = [PlanRound(index=0, relations=result.relations, problems=result.problems)]
    notes = [f"{len(result.relations)} relations, no self-reflection"]
    if result.problems:
        notes.append("not repaired (the ablation has no reflection): "
                     + "; ".join(p.message for p in result.problems))
    return Plan(family=request.family.name, planner=planner, instruction=request.instruction,
                scene=request.scene, relations=result.relations, model=client.model.id,
                rounds=rounds, unresolved=result.problems, usage=client.usage, notes=notes)


def direct_llm_plan(request: PlanRequest, planner: str = "direct-llm") -> Plan:
    """TidyBot-style: the model writes every object's pose. One follow-up asks for the poses
    it left out; objects still without one are an error (nothing is placed silently)."""
    client = client_for(request)
    summary_msgs = prompts.summary_messages(request.family, request.relations,
                                            with_shapes=True)
    summary = client.chat(summary_msgs, purpose="summary")
    messages = [*summary_msgs, {"role": "assistant", "content": summary.text},
                {"role": "user", "content": prompts.direct_prompt(
                    request.scene, request.instruction, request.fixed,
                    structured_output(client))}]
    names = set(request.scene.names)
    poses: dict[str, tuple[float, float, float]] = {}
    text = ""
    for attempt in range(2):
        answer = client.chat(messages, schema=prompts.POSES_SCHEMA
                             if structured_output(client) else None,
                             purpose="poses" if attempt == 0 else "missing poses")
        text = answer.text
        poses.update({k: v for k, v in parse_poses(answer.text).items() if k in names})
        missing = [n for n in request.scene.names if n not in poses]
        if not missing:
            break
        messages += [{"role": "assistant", "content": answer.text},
                     {"role": "user", "content": "These objects have no pose in your answer: "
                      f"{', '.join(missing)}. Give the complete dictionary again, every "
                      "object_name: [x, y, theta]."}]
    missing = [n for n in request.scene.names if n not in poses]
    if missing:
        raise InvalidInputError(f"the model gave no pose for {', '.join(missing)} "
                                f"(model {client.model.id})")
    for name in request.fixed:  # a fixed object keeps its given pose whatever the model says
        obj = request.scene.objects[request.scene.index()[name]]
        if obj.pose is not None:
            poses[name] = obj.pose.as_tuple()
    try:
        stated = validate_relations(parse_relations(text, list(request.relations)),
                                    request.scene, request.relations).relations
    except InvalidInputError:
        stated = []
    return Plan(family=request.family.name, planner=planner, instruction=request.instruction,
                scene=request.scene, relations=[],
                poses={n: Pose(x=p[0], y=p[1], theta=p[2]) for n, p in poses.items()},
                model=client.model.id, usage=client.usage,
                notes=["poses written by the model; grounding skipped",
                       f"relations the model said it meant (not enforced): "
                       f"{', '.join(map(str, stated)) or 'none'}"])
