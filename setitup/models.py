"""The data model every stage shares: objects, poses, tables, scenes, relations and examples.

Frame (the paper's): origin at the table's front-left corner, x to the right along the length,
y away from the viewer along the depth, theta counter-clockwise in radians. An object's ``size``
is its extent along x and along y at theta = 0; its pose is the pose of its centroid.

These models sit at the boundaries (user files, LLM answers, CLI JSON), so validation errors name
the bad field and value. Numerical work happens on numpy arrays taken from them (``Scene.arrays``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PrivateAttr,
    field_validator,
    model_serializer,
    model_validator,
)

from setitup.request import Request
from setitup.wishes import WishPredicate, WishResult

NAME_PATTERN = r"^[A-Za-z][A-Za-z0-9_\-]*$"
_TRAILING_INDEX = re.compile(r"_\d+$")

FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
PositiveFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]


def category_of(name: str) -> str:
    """``fork_2`` -> ``fork``: numbered names resolve to their category."""
    return _TRAILING_INDEX.sub("", name)


class _Model(BaseModel):
    # User files may carry extra keys (e.g. ``source_name`` in the reference data): ignored.
    model_config = ConfigDict(extra="ignore", frozen=False)


class Table(_Model):
    """A rectangular table top, ``length`` along x and ``depth`` along y (table units)."""

    length: PositiveFloat = 3.0
    depth: PositiveFloat = 2.0

    @property
    def center(self) -> tuple[float, float]:
        return (self.length / 2.0, self.depth / 2.0)



def natural_key(name: str) -> tuple:
    """Sort key putting ``fork_2`` before ``fork_10``."""
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name))


def object_names(items: Iterable[str] | None) -> list[str]:
    """Object names or specs (``fork_1``, ``plate:0.3x0.3``) from items that may each be a
    comma-separated list, as ``--objects`` and request bodies give them."""
    return [n.strip() for item in items or [] for n in item.split(",") if n.strip()]


class Pose(_Model):
    """A planar pose; written as ``[x, y, theta]`` in layout documents."""

    x: FiniteFloat
    y: FiniteFloat
    theta: FiniteFloat = 0.0

    @model_validator(mode="before")
    @classmethod
    def _from_sequence(cls, value: Any) -> Any:
        if isinstance(value, Sequence) and not isinstance(value, str | bytes):
            if len(value) not in (2, 3):
                raise ValueError(f"a pose is [x, y] or [x, y, theta], got {list(value)!r}")
            keys = ("x", "y", "theta")
            return dict(zip(keys, value, strict=False))
        return value

    @model_serializer
    def _as_list(self) -> list[float]:
        return [self.x, self.y, self.theta]

    def as_tuple(self) -> tuple[float, float, float]:
        return (self.x, self.y, self.theta)


class ObjectMesh(_Model):
    """The mesh file an object is made from, and how it sits in the object's frame.

    Why a transform and not just a file: the planner works on a footprint rectangle
    (``SceneObject.size``, table units) whose axes need not be the mesh's own; exporters,
    the 3D render and the robot simulation must put the mesh back exactly where that
    rectangle was planned. ``transform`` is the rigid 4x4 matrix (row-major, metres) taking
    a point of the mesh file, multiplied by ``scale``, to the object's frame: origin at the
    footprint's centre on the table top, x along the footprint's length (``size[0]``), z up;
    ``transform @ [scale * p, 1]``. The up axis and the resting pose are inside it: a
    reader applies ``scale`` and then ``transform``, nothing else (``setitup.meshes``).
    """

    file: str = Field(min_length=1, description="the mesh file (OBJ, STL, PLY, GLB/glTF); "
                      "relative paths are relative to the scene or layout file's folder")
    scale: PositiveFloat = Field(default=1.0, description="metres per mesh unit (0.001 for "
                                 "a mesh in millimetres)")
    up: Literal["x", "y", "z", "-x", "-y", "-z"] = Field(
        default="z", description="the mesh's up axis, used when no stable pose is asked for")
    resting: Literal["stable", "up"] = Field(
        default="stable", description="stable: the most probable stable pose trimesh finds; "
        "up: the mesh stands on its ``up`` axis as given")
    transform: list[list[float]] | None = Field(
        default=None, description="mesh file frame to object frame (4x4, metres); filled "
        "in when the mesh is loaded")

    @field_validator("transform")
    @classmethod
    def _four_by_four(cls, value: list[list[float]] | None) -> list[list[float]] | None:
        if value is not None and (len(value) != 4 or any(len(r) != 4 for r in value)):
            raise ValueError("a mesh transform is a 4x4 matrix")
        return value


class SceneObject(_Model):
    """One object: a unique ``name`` (``fork_1``), its ``category`` (``fork``) and its box size
    (from its ``mesh`` where it has one)."""

    name: str = Field(pattern=NAME_PATTERN, max_length=64)
    category: str = Field(default="", pattern=r"^$|" + NAME_PATTERN, max_length=64)
    size: tuple[PositiveFloat, PositiveFloat]
    height: PositiveFloat | None = None
    render: str | None = Field(default=None, description="render primitive hint, e.g. 'plate'")
    pose: Pose | None = None
    mesh: ObjectMesh | None = None

    @model_validator(mode="after")
    def _default_category(self) -> SceneObject:
        if not self.category:
            self.category = category_of(self.name)
        return self


class Scene(_Model):
    """A table and the objects on it, optionally with their poses (a layout)."""

    table: Table = Field(default_factory=Table)
    objects: list[SceneObject]

    @field_validator("objects")
    @classmethod
    def _unique_names(cls, objects: list[SceneObject]) -> list[SceneObject]:
        seen: set[str] = set()
        for obj in objects:
            if obj.name in seen:
                raise ValueError(f"duplicate object name {obj.name!r}")
            seen.add(obj.name)
        return objects

    @model_validator(mode="after")
    def _fits_table(self) -> Scene:
        length, depth = self.table.length, self.table.depth
        for obj in self.objects:
            w, h = obj.size
            if not ((w <= length and h <= depth) or (h <= length and w <= depth)):
                raise ValueError(
                    f"object {obj.name!r} of size {w}x{h} is larger than the "
                    f"{length}x{depth} table"
                )
        return self

    @property
    def names(self) -> list[str]:
        return [o.name for o in self.objects]

    @property
    def is_posed(self) -> bool:
        return all(o.pose is not None for o in self.objects)

    def index(self) -> dict[str, int]:
        return {o.name: i for i, o in enumerate(self.objects)}

    def fixed_indices(self, fixed: Iterable[str], posed: bool = True) -> list[int]:
        """The indices of the objects named ``fixed``, checked once for everyone who fixes
        objects (arranging, grounding): each is among the objects and, where ``posed``,
        has a pose to keep. Raises ``InvalidInputError`` naming the object."""
        from setitup.errors import InvalidInputError

        index = self.index()
        out = []
        for name in fixed:
            if name not in index:
                raise InvalidInputError(f"fixed object {name!r} is not among the objects "
                                        f"({', '.join(self.names)})")
            if posed and self.objects[index[name]].pose is None:
                raise InvalidInputError(f"fixed object {name!r} has no pose to keep: give "
                                        "NAME=x,y,theta")
            out.append(index[name])
        return out

    def sizes(self) -> np.ndarray:
        """``(N, 2)`` array of sizes."""
        return np.array([o.size for o in self.objects], dtype=float).reshape(-1, 2)

    def poses(self) -> np.ndarray:
        """``(N, 3)`` array of poses; raises if any object is unposed."""
        missing = [o.name for o in self.objects if o.pose is None]
        if missing:
            raise ValueError(f"objects without a pose: {', '.join(missing)}")
        return np.array([o.pose.as_tuple() for o in self.objects], dtype=float).reshape(-1, 3)

    def with_poses(self, poses: np.ndarray) -> Scene:
        """A copy of the scene with the given ``(N, 3)`` poses."""
        poses = np.asarray(poses, dtype=float)
        objects = [
            o.model_copy(update={"pose": Pose(x=p[0], y=p[1], theta=p[2])})
            for o, p in zip(self.objects, poses, strict=True)
        ]
        return self.model_copy(update={"objects": objects})


class Arity(_Model):
    """How many objects a relation takes: fixed (``min == max``) or variable within bounds."""

    min: int = Field(ge=1)
    max: int | None = Field(default=None, ge=1, description="None: no upper bound")

    @model_validator(mode="after")
    def _ordered(self) -> Arity:
        if self.max is not None and self.max < self.min:
            raise ValueError(f"arity max {self.max} is below min {self.min}")
        return self

    @classmethod
    def fixed(cls, k: int) -> Arity:
        return cls(min=k, max=k)

    @classmethod
    def variable(cls, low: int, high: int | None = None) -> Arity:
        return cls(min=low, max=high)

    @property
    def is_fixed(self) -> bool:
        return self.max == self.min

    def accepts(self, k: int) -> bool:
        return k >= self.min and (self.max is None or k <= self.max)

    def __str__(self) -> str:
        if self.is_fixed:
            return {1: "unary", 2: "binary", 3: "ternary"}.get(self.min, f"{self.min}-ary")
        high = "∞" if self.max is None else str(self.max)
        return f"variable ({self.min}..{high})"


class RelationParameter(_Model):
    """A measured value a relation takes beside its objects (``away_from(cup, laptop, 0.4)``):
    a bound on the gap between the footprints, in metres. The relation's own rule stays as it
    is; the value is a refinement energy (``grounding.wish_terms.DistanceTerm``) and is
    checked on the layout."""

    name: str = Field(default="distance", pattern=r"^[a-z][a-z0-9_]*$")
    bound: Literal["at_most", "at_least"] = Field(description="the gap is at most / at least "
                                                  "the value")
    minimum: float = Field(default=0.0, ge=0)
    maximum: float = Field(default=3.0, gt=0)
    description: str = Field(default="", description="what the value means, for --help and "
                             "error messages")


class RelationInfo(_Model):
    """A relation type's metadata: what the registry lists and the LLM prompt shows."""

    name: str = Field(pattern=r"^[a-z][a-z0-9_]*$")
    arity: Arity
    description: str = Field(min_length=1, description="the text used in LLM prompts")
    rule: str = Field(default="", description="the exact geometric rule the classifier checks")
    thresholds: dict[str, float] = Field(
        default_factory=dict, description="named thresholds, in units of the paper's 3x2 table"
    )
    symmetric: bool = Field(
        default=False,
        description="truth does not depend on the order of the arguments (for ternary "
        "relations: of the two mirrored arguments after the axis object)",
    )
    argument_names: list[str] = Field(default_factory=list)
    kind: Literal["aesthetic", "region", "functional"] = Field(
        default="region",
        description="what a person notices when it is missed: a table less tidy (aesthetic: "
        "alignments, symmetries, lines), a thing in an odd place (region), or a wrong layout "
        "(functional: a fork on the wrong side, a plate off its diner's edge). When a plan "
        "cannot be met, aesthetic relations give way first and functional ones last")
    selective: bool = Field(
        default=False, description="it rules out most placements of its objects (left_of, "
        "on_top_of): the plan checker's search applies it first")
    parameter: RelationParameter | None = Field(
        default=None, description="a measured value it may take: NAME(a, b, value)")
    contrary: list[str] = Field(
        default_factory=list, description="relation types that say the opposite of it on the "
        "same objects (near an edge, against clear of the edges): the plan checker reports the "
        "two together as a contradiction, whatever their thresholds let through")


class GroundRelation(_Model):
    """A relation applied to concrete objects: ``left_of(fork_1, plate_1)``.

    Written as ``["left_of", "fork_1", "plate_1"]`` in layout documents and LLM answers.
    """

    relation: str = Field(pattern=r"^[a-z][a-z0-9_]*$")
    objects: list[str] = Field(min_length=1)

    @model_validator(mode="before")
    @classmethod
    def _from_list(cls, value: Any) -> Any:
        if isinstance(value, Sequence) and not isinstance(value, str | bytes):
            if len(value) < 2 or not all(isinstance(v, str) for v in value):
                raise ValueError(
                    f"a ground relation is [relation, object, ...] of strings, got {value!r}"
                )
            return {"relation": value[0], "objects": list(value[1:])}
        return value

    @model_serializer
    def _as_list(self) -> list[str]:
        return [self.relation, *self.objects]

    def __str__(self) -> str:
        return f"{self.relation}({', '.join(self.objects)})"

    def key(self) -> tuple[str, tuple[str, ...]]:
        return (self.relation, tuple(self.objects))


class PlanProblem(_Model):
    """One thing a plan checker found wrong with a proposed relation list."""

    kind: str = Field(description="unknown_relation, wrong_arity, unknown_object, "
                      "duplicate_object, duplicate_relation, unplaced_object, contradiction, "
                      "unmet, malformed, ...")
    message: str
    relations: list[str] = Field(default_factory=list, description="the relations concerned")
    objects: list[str] = Field(default_factory=list, description="the objects concerned "
                               "(those left unplaced, or colliding)")


class PlanRound(_Model):
    """One round of an LLM planner: what the model proposed and what the checker found."""

    index: int
    relations: list[GroundRelation] = Field(default_factory=list)
    problems: list[PlanProblem] = Field(default_factory=list)


class LLMUsage(_Model):
    """What the language-model calls of a plan cost."""

    model: str | None = None
    calls: int = 0
    cached_calls: int = 0
    input_tokens: int = 0
    output_tokens: int = 0
    cost_usd: float = 0.0
    cached_cost_usd: float = Field(default=0.0, description="what the answers that came from "
                                   "the cache cost when they were made (not spent again)")


class Plan(_Model):
    """The one contract between planning and grounding: the scene, the ground relations it
    must satisfy and, for methods that place objects themselves, their poses.

    Planners that propose relations (``offline``, ``setitup``, ``llm-diffusion``) leave
    ``poses`` empty and the composed sampler grounds ``relations``; planners that write poses
    directly (``direct-llm``, ``e2e-diffusion``) set ``poses`` for every object and grounding is
    skipped. ``planning.plan`` validates the relations against the relation registry and keeps
    the compiled factor graph (``compiled``) so grounding does not compile it again.
    """

    family: str
    planner: str
    instruction: str
    scene: Scene | None = None
    relations: list[GroundRelation] = Field(default_factory=list)
    poses: dict[str, Pose] | None = Field(default=None, description="direct placements")
    fallback: list[str] = Field(default_factory=list,
                                description="objects placed by commonsense fallback rules")
    notes: list[str] = Field(default_factory=list, description="what the planner inferred")
    model: str | None = Field(default=None, description="the language model, for LLM planners")
    template: str | None = Field(default=None, description="the induced rule template used")
    rounds: list[PlanRound] = Field(default_factory=list,
                                    description="each proposal round and its problems")
    unresolved: list[PlanProblem] = Field(default_factory=list,
                                          description="problems left after the last round")
    usage: LLMUsage | None = None
    understanding: dict[str, Any] | None = Field(
        default=None, description="what a rule planner took from the request "
        "(planning.understanding.Understanding)")
    warnings: list[str] = Field(default_factory=list,
                                description="what the planner saw but did not use")
    explicit: list[GroundRelation] = Field(default_factory=list,
                                           description="relations the user asked for")
    relaxed: list[dict[str, Any]] = Field(default_factory=list,
                                          description="relations dropped, and why")
    sources: dict[str, Literal["tidiness", "default", "wish", "explicit"]] = Field(
        default_factory=dict, description="who wanted each relation, by its text "
        "('left_of(fork_1, plate_1)'): a tidiness preference, a family default, a wish read "
        "from the request, or a relation asked for by name; one missing is a default, or a "
        "wish where it is among ``explicit`` (planning.relax.rank)")
    ranks: dict[str, int] = Field(
        default_factory=dict, description="each relation's rank, by its text: lowest gives "
        "way first when relations cannot hold together (planning.relax.rank)")
    wishes: list[WishPredicate] = Field(
        default_factory=list, description="what the request asked, each as a predicate the "
        "layout is checked against after grounding (setitup.wishes)")
    request: Request | None = Field(
        default=None, description="what the request asks, as the request model "
        "(setitup.request): what a rule planner read, with the caller's request laid over it")
    #: The factor graph ``planning.plan`` compiled while validating (grounding reuses it).
    _compiled: Any = PrivateAttr(default=None)

    @model_validator(mode="after")
    def _known_objects(self) -> Plan:
        if self.scene is None:
            return self
        names = set(self.scene.names)
        for i, rel in enumerate(self.relations):
            for obj in rel.objects:
                if obj not in names:
                    raise ValueError(
                        f"relations[{i}] {rel}: unknown object {obj!r} "
                        f"(scene objects: {', '.join(sorted(names))})"
                    )
        if self.poses is not None:
            unknown = sorted(set(self.poses) - names)
            missing = sorted(names - set(self.poses))
            if unknown or missing:
                raise ValueError(f"poses: unknown objects {unknown}, missing {missing}")
        return self

    @property
    def places_directly(self) -> bool:
        return self.poses is not None

    @property
    def compiled(self) -> Any:
        """The compiled factor graph (``grounding.graph.CompiledGraph``), once validated;
        None where this plan's scene or relations are no longer the graph's (a
        ``model_copy`` with other relations keeps the private attribute, not its truth)."""
        graph = self._compiled
        if graph is None or self.scene is None or not graph.compiled_from(self.scene,
                                                                          self.relations):
            return None
        return graph

    def attach(self, compiled: Any) -> Plan:
        self._compiled = compiled
        return self

    def posed_scene(self) -> Scene:
        """The scene with the planner's own poses (direct planners only)."""
        if self.scene is None or self.poses is None:
            raise ValueError("this plan carries no poses")
        return self.scene.model_copy(update={"objects": [
            o.model_copy(update={"pose": self.poses[o.name]}) for o in self.scene.objects]})


class Example(_Model):
    """A training example: an instruction and the hand-placed scene that fulfils it."""

    instruction: str = Field(min_length=1)
    scene: Scene
    index: int | None = None
    source: str | None = None

    @model_validator(mode="after")
    def _posed(self) -> Example:
        if not self.scene.is_posed:
            raise ValueError("a training example's objects must all have poses")
        return self


class RelationCheck(_Model):
    """One ground relation measured on a layout."""

    relation: GroundRelation
    holds: bool
    violation: float = Field(ge=0)
    margin: float | None = Field(
        default=None, description="how far inside the relation the layout is: the largest "
        "tightening of its thresholds it still meets (table units, capped at 0.2), negative "
        "(minus the violation) where it fails; None where the relation cannot say")


class Collision(_Model):
    """Two objects whose footprints overlap (penetration ``depth`` in table units, as every
    length of a scene)."""

    objects: tuple[str, str]
    depth: float


class LayoutReport(_Model):
    """What a layout satisfies: every ground relation, every colliding pair, off-table objects.

    Collisions exclude the pairs a ground relation lets overlap (``on_top_of``, ``centered``).
    """

    relations: list[RelationCheck] = Field(default_factory=list)
    collisions: list[Collision] = Field(default_factory=list)
    off_table: list[str] = Field(default_factory=list)
    stopped_early: list[str] = Field(
        default_factory=list, description="work the time budget cut short or left out (empty: "
        "the search ran as configured); the layout is then the best found in the time")
    wishes: list[WishResult] = Field(
        default_factory=list, description="each wish of the request checked on the layout by "
        "its own meaning (setitup.wishes), held or not, with its measure")

    @property
    def satisfied(self) -> int:
        return sum(c.holds for c in self.relations)

    @property
    def feasible(self) -> bool:
        return not self.collisions and not self.off_table

    @property
    def ok(self) -> bool:
        """All relations hold, every wish checked holds, and the layout is physically
        feasible."""
        return (self.feasible and self.satisfied == len(self.relations)
                and all(w.held for w in self.wishes))

    def summary(self) -> str:
        wishes = (f", {sum(w.held for w in self.wishes)}/{len(self.wishes)} wishes held"
                  if self.wishes else "")
        return (f"{self.satisfied}/{len(self.relations)} relations hold{wishes}, "
                f"{len(self.collisions)} colliding pairs, {len(self.off_table)} off the table")


class Layout(_Model):
    """A posed scene with the graph it was grounded from and how well it satisfies it."""

    scene: Scene
    relations: list[GroundRelation] = Field(default_factory=list)
    report: LayoutReport
    fixed: list[str] = Field(default_factory=list, description="objects whose poses were given")
