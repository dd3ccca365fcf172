"""``plan``: run a registered planner for a family and validate what it returns.

Every planner's result is one ``Plan``. Relations are compiled against the relation registry
here (name, arity, objects), so a bad plan fails before the sampler, and the compiled factor
graph travels with the plan so grounding does not compile it again. A planner that places
objects itself must give every object a pose.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from setitup.errors import InvalidInputError
from setitup.family import TaskFamily
from setitup.models import GroundRelation, Plan, Scene
from setitup.planner import PLANNER_ALIASES, PlanRequest
from setitup.planning.asked import asking
from setitup.request import Request
from setitup.request import check as check_request

#: Other names people use for planners (the registry resolves them: ``Registry.planner``).
ALIASES = PLANNER_ALIASES


def plan(family: TaskFamily, instruction: str, scene: Scene, planner: str = "offline",
         registry=None, model: str | None = None, cache: bool = True, seed: int = 0,
         fixed: Iterable[str] = (), progress: Callable[[str], None] | None = None,
         options: dict | None = None, llm=None, request: Request | None = None) -> Plan:
    """The ``planner``'s plan for ``scene``; raises ``SetItUpError`` for what a user can fix.
    ``request``: the caller's request model, beside the prose (its facts win) or instead of
    it (``instruction`` empty); checked against the scene and the registry first."""
    from setitup.grounding.graph import compile_graph
    from setitup.registry import get_registry

    reg = registry or get_registry()
    method = reg.planner(planner)
    name = method.name
    if request is not None and request.is_empty():
        request = None
    if request is not None:
        check_request(request, scene.names, reg.relations)
        if not method.reads_requests:
            said = sorted(request.model_fields_set - {"version", "relations"})
            if said:
                raise InvalidInputError(
                    f"the {name} planner reads prose only: say the request's "
                    f"{', '.join(said)} in the instruction, or plan with the offline planner "
                    "(a request's relations go to any planner)")
    if not instruction.strip() and (request is None or not method.reads_requests):
        raise InvalidInputError("the instruction is empty")
    if method.needs_model and not model:
        raise InvalidInputError(f"the {name} planner calls a language model: give --model "
                                "(e.g. gpt-4o-mini, ollama_chat/llama3.1, script:FILE)")
    call = PlanRequest(family=family, instruction=instruction, scene=scene, registry=reg,
                          model=model, cache=cache, seed=seed, fixed=list(fixed),
                          progress=progress or (lambda _msg: None), options=options or {},
                          llm=llm, request=request if method.reads_requests else None)
    with asking(call.request):
        result = method.plan(call)
    if result.scene is None:
        result = result.model_copy(update={"scene": scene})
    if result.poses is not None:
        missing = [n for n in scene.names if n not in result.poses]
        if missing:
            raise InvalidInputError(f"the {name} planner gave no pose for "
                                    f"{', '.join(missing)}")
        return result
    if request is not None and request.relations and not method.reads_requests:
        result = with_relations(result, request, scene, reg.relations)
    result = ranked(result, request, reg.relations)
    return result.attach(compile_graph(scene, result.relations, reg.relations))


def ranked(result: Plan, request: Request | None, library) -> Plan:
    """The plan with every relation's source and rank recorded (``planning.relax.rank``):
    what gives way first when they cannot all hold, and what the report names."""
    from setitup.planning.relax import rank, source

    named = {str(GroundRelation(relation=r.relation, objects=r.objects))
             for r in (request.relations if request is not None else [])}
    asked = {str(g) for g in result.explicit}
    sources = {str(g): result.sources.get(str(g)) or (
        "explicit" if str(g) in named else source(g, asked)) for g in result.relations}
    return result.model_copy(update={
        "sources": sources,
        "ranks": {k: rank(g, library, asked, sources)
                  for k, g in zip(sources, result.relations, strict=True)}})


def with_relations(result: Plan, request: Request, scene: Scene, library) -> Plan:
    """A planner's plan with the request's relations added as explicit wishes (they win
    over the planner's own where the two contradict)."""
    from setitup.planning.asked import relation_wish
    from setitup.planning.predicates import of_relation
    from setitup.planning.relax import resolve_contradictions

    asked = [GroundRelation(relation=r.relation, objects=r.objects) for r in request.relations]
    kept, dropped = resolve_contradictions([*result.relations, *asked], scene, library, asked)
    wishes = [of_relation(relation_wish(r), None) for r in request.relations]
    return result.model_copy(update={
        "relations": kept, "explicit": [*result.explicit, *asked],
        "relaxed": [*result.relaxed, *dropped], "wishes": [*result.wishes, *wishes],
        "request": request})
