"""One arrange call's options as data: ``setitup.arrange``'s arguments, a batch line, a
``POST /arrange`` body, the CLI's options and the calls drawn together are one model.

``ArrangeCall`` says *how to run* one call (which family, which objects, which planner and
model, which seed, how many candidates, how long, on which device). It is not the request's
meaning (who sits where, what is wanted): that is what the planner reads from the instruction.
Adding an option means adding a field here and using it where it acts; everything that takes
a call takes this model.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, create_model

from setitup.errors import InvalidInputError
from setitup.models import Pose, Scene
from setitup.request import ExplicitRelation, Request, sourced


class ArrangeCall(BaseModel):
    """What to arrange and how: the options of one ``setitup.arrange`` call."""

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
    device: str = Field(default="cpu", max_length=20,
                        description="where the denoisers run: cpu, cuda, cuda:N, mps")
    cache: bool = Field(default=True, description="reuse cached LLM answers")
    request: Request | None = Field(default=None, description="what is asked, said exactly "
                                    "(setitup.request; setitup schema request): beside the "
                                    "instruction its facts win, or instead of it")
    relations: list[ExplicitRelation] = Field(
        default_factory=list, max_length=100, description="relations asked for by name: "
        "'NAME(a, b[, value])' (validated against the registry, added to the plan)")
    first_share: float | None = Field(
        default=None, gt=0, le=1, description="draw a first batch of this share of the "
        "candidates, and a full one only where it has no clean candidate (faster, a little "
        "less tidy: GroundingSettings.first_share)")

    @classmethod
    def of(cls, **options: Any) -> ArrangeCall:
        """A call from Python values (any iterable of names, a mapping of poses as tuples),
        validated; a bad one raises ``InvalidInputError`` naming the field."""
        from setitup.io import describe_validation_error

        if isinstance(options.get("objects"), Iterable) and not isinstance(
                options["objects"], str | list):
            options["objects"] = list(options["objects"])
        fixed = options.get("fixed")
        if isinstance(fixed, Mapping):
            options["fixed"] = {k: v if isinstance(v, Pose) else list(v)
                                for k, v in fixed.items()}
        elif fixed is not None and not isinstance(fixed, str | list):
            options["fixed"] = list(fixed)
        try:
            return cls.model_validate(options)
        except ValidationError as exc:
            raise InvalidInputError(describe_validation_error(exc, "arrange")) from None

    def asked(self) -> Request | None:
        """The request model this call gives the planner: ``request`` with ``relations``
        added (each part marked with where it came from), or None when it says nothing."""
        return combine(self.request, self.relations)

    def capped(self, time_budget: float | None) -> ArrangeCall:
        """This call under a caller's ceiling on its time budget (a server's ``--max-time``,
        a batch's): the smaller of the two."""
        budgets = [b for b in (self.time_budget, time_budget) if b is not None]
        return self.model_copy(update={"time_budget": min(budgets) if budgets else None})

    def llm_settings(self, llm=None):
        """The caller's ``LLMSettings`` (None: the defaults) with this call's own
        ``api_base`` laid over them, where it names one."""
        if not self.api_base:
            return llm
        from setitup.llm.settings import LLMSettings

        return (llm or LLMSettings()).for_request(self.api_base)


#: The options of one plan call (``setitup plan``, ``POST /plan``): the planning options of
#: ``ArrangeCall``, the same fields (one definition each).
PLAN_OPTIONS = ("family", "objects", "scene", "planner", "model", "api_base", "seed",
                "request", "relations")
PlanCall = create_model(
    "PlanCall", __config__=ConfigDict(extra="forbid"),
    __doc__="``POST /plan``: what ``setitup plan`` takes (the planning options of "
            "``ArrangeCall``; not the planner plugins' ``setitup.planner.PlanRequest``).",
    instruction=(str | None, Field(default=None, max_length=4000, description="what the user "
                                   "asked (may be left out when a request is given)")),
    **{name: (ArrangeCall.model_fields[name].annotation, ArrangeCall.model_fields[name])
       for name in PLAN_OPTIONS})


def combine(request: Request | dict | None, relations=()) -> Request | None:
    """The request model a call gives: ``request`` (a model or its JSON as a dict) marked as
    the caller's, with the ``relations`` of an option ('left_of(a, b)' strings or
    ``ExplicitRelation``) added; None when neither says anything. A bad one raises
    ``InvalidInputError`` naming the field."""
    from setitup.io import describe_validation_error

    try:
        if isinstance(request, dict):
            request = Request.model_validate(request)
        extra = [r if isinstance(r, ExplicitRelation) else ExplicitRelation.model_validate(r)
                 for r in relations or ()]
    except ValidationError as exc:
        raise InvalidInputError(describe_validation_error(exc, "request")) from None
    if request is None and not extra:
        return None
    out = sourced(request or Request(), "request")  # the caller's, whatever it says
    if extra:
        extra = [r.model_copy(update={"source": r.source or "option"}) for r in extra]
        out = out.model_copy(update={"relations": [*out.relations, *extra]})
    return out
