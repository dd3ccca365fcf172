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
from setitup.models import Plan, Scene
from setitup.planner import PLANNER_ALIASES, PlanRequest

#: Other names people use for planners (the registry resolves them: ``Registry.planner``).
ALIASES = PLANNER_ALIASES


def plan(family: TaskFamily, instruction: str, scene: Scene, planner: str = "offline",
         registry=None, model: str | None = None, cache: bool = True, seed: int = 0,
         fixed: Iterable[str] = (), progress: Callable[[str], None] | None = None,
         options: dict | None = None, llm=None) -> Plan:
    """The ``planner``'s plan for ``scene``; raises ``SetItUpError`` for what a user can fix."""
    from setitup.grounding.graph import compile_graph
    from setitup.registry import get_registry

    reg = registry or get_registry()
    method = reg.planner(planner)
    name = method.name
    if not instruction.strip():
        raise InvalidInputError("the instruction is empty")
    if method.needs_model and not model:
        raise InvalidInputError(f"the {name} planner calls a language model: give --model "
                                "(e.g. gpt-4o-mini, ollama_chat/llama3.1, script:FILE)")
    request = PlanRequest(family=family, instruction=instruction, scene=scene, registry=reg,
                          model=model, cache=cache, seed=seed, fixed=list(fixed),
                          progress=progress or (lambda _msg: None), options=options or {},
                          llm=llm)
    result = method.plan(request)
    if result.scene is None:
        result = result.model_copy(update={"scene": scene})
    if result.poses is not None:
        missing = [n for n in scene.names if n not in result.poses]
        if missing:
            raise InvalidInputError(f"the {name} planner gave no pose for "
                                    f"{', '.join(missing)}")
        return result
    return result.attach(compile_graph(scene, result.relations, reg.relations))
