"""The layout document (``setitup-layout/1``): what ``layout.json``, ``setitup arrange --json``
and ``POST /arrange`` carry, as pydantic models.

One place builds it (``Arrangement.layout_document``) and everything else reads it by
attribute; ``setitup schema layout`` prints its JSON Schema, and docs/layout-format.md
describes it. Why typed: the document was a dict built by hand and read by string keys in
four places, so a renamed field broke readers silently, and its docs drifted (an example
showed ``"status": "ok"`` beside a collision, which the code never writes: the validator
below refuses it).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from setitup.models import GroundRelation, LLMUsage, ObjectMesh, PlanProblem, Table
from setitup.request import Request
from setitup.wishes import WishResult

LAYOUT_FORMAT = "setitup-layout/1"


class _Document(BaseModel):
    model_config = ConfigDict(extra="forbid")


class DocumentObject(_Document):
    """One object at its pose: ``pose`` is ``[x, y, theta]`` in table units and radians."""

    name: str
    category: str | None = None
    size: list[float] = Field(min_length=2, max_length=2, description="length, depth")
    height: float | None = None
    render: str | None = None
    pose: list[float] = Field(min_length=3, max_length=3, description="x, y, theta")
    fixed: bool = False
    mesh: ObjectMesh | None = Field(default=None, description="the mesh the object is made "
                                    "from, with the transform from its frame to the "
                                    "object's (docs/layout-format.md, Frames)")


class CheckedRelation(_Document):
    """A proposed relation measured on the layout."""

    relation: GroundRelation
    holds: bool
    violation: float
    margin: float | None = None
    source: Literal["tidiness", "default", "wish", "explicit"] = Field(
        default="default", description="who wanted it: a tidiness preference, the family's "
        "default, a wish from the request, a relation asked for by name")
    rank: int = Field(default=3, ge=0, le=6, description="what gives way first when "
                      "relations cannot hold together: lowest first (planning.relax.rank)")


class Collision(_Document):
    objects: list[str] = Field(min_length=2, max_length=2)
    depth: float = Field(description="how far the two footprints overlap (table units)")


class Relaxed(_Document):
    """A relation dropped so the rest could hold, and why."""

    relation: GroundRelation
    level: str
    source: Literal["tidiness", "default", "wish", "explicit"] = "default"
    rank: int = Field(default=3, ge=0, le=6)
    why: str


class LayoutReportDocument(_Document):
    """How the layout fares, and what the planner understood and did."""

    status: Literal["ok", "best-effort"]
    relations: list[CheckedRelation]
    satisfied: int = Field(ge=0)
    total: int = Field(ge=0)
    failed: list[GroundRelation]
    wishes: list[WishResult] = Field(
        default_factory=list, description="each wish of the request checked on the layout "
        "by its own meaning: held or not held, with the measure that decided")
    collisions: list[Collision]
    off_table: list[str]
    stopped_early: list[str] = Field(default_factory=list)
    planner: str
    model: str | None = None
    planner_notes: list[str] = Field(default_factory=list)
    fallback: list[str] = Field(default_factory=list)
    unresolved: list[PlanProblem] = Field(default_factory=list)
    understanding: dict[str, Any] | None = None
    warnings: list[str] = Field(default_factory=list)
    explicit: list[GroundRelation] = Field(default_factory=list)
    relaxed: list[Relaxed] = Field(default_factory=list)
    reflection_rounds: int = Field(default=0, ge=0)
    usage: LLMUsage | None = None
    seed: int
    candidates: int = Field(ge=1)
    timings: dict[str, float] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _consistent(self) -> LayoutReportDocument:
        """``ok`` means every relation and every wish holds and nothing collides or
        overhangs; the counts
        and ``failed`` agree with ``relations``."""
        if self.total != len(self.relations):
            raise ValueError(f"total {self.total} but {len(self.relations)} relations")
        holding = [c for c in self.relations if c.holds]
        if self.satisfied != len(holding):
            raise ValueError(f"satisfied {self.satisfied} but {len(holding)} relations hold")
        if self.failed != [c.relation for c in self.relations if not c.holds]:
            raise ValueError("failed is not the relations that do not hold")
        ok = (self.satisfied == self.total and not self.collisions and not self.off_table
              and all(w.held for w in self.wishes))
        if (self.status == "ok") != ok:
            raise ValueError(f"status {self.status!r} but {self.satisfied}/{self.total} hold, "
                             f"{len(self.collisions)} collisions, {len(self.off_table)} off "
                             f"the table, {sum(not w.held for w in self.wishes)} wishes not "
                             "held")
        return self


class LayoutDocument(_Document):
    """A whole layout: the request, the table, every object at its pose, the relations the
    planner proposed and the report."""

    format: Literal["setitup-layout/1"] = LAYOUT_FORMAT
    family: str
    instruction: str | None = None
    request: Request | None = Field(default=None, description="what was asked, as the "
                                    "request model (setitup schema request): the reading of "
                                    "the instruction with the caller's request laid over it")
    table: Table
    objects: list[DocumentObject]
    relations: list[GroundRelation]
    report: LayoutReportDocument

    @model_validator(mode="after")
    def _known_objects(self) -> LayoutDocument:
        names = {o.name for o in self.objects}
        for g in self.relations:
            unknown = [o for o in g.objects if o not in names]
            if unknown:
                raise ValueError(f"relation {g} names unknown objects {unknown}")
        return self
