"""The public plugin API: everything a relation, task-family, planner or LLM-provider plugin
imports comes from here (plugin API ``PLUGIN_API``; the policy is in docs/plugins.md).

    from setitup.plugin import GeneratedRelation, hookimpl, info, Arity

Importing it is cheap (numpy and pydantic; no torch, no PyBullet), so a plugin module can import
it at registration time. It also exports the errors a plugin raises or catches (every one a
``SetItUpError``) and the contract checks of ``setitup.testing`` that a plugin's tests run
(with the pytest fixtures of ``setitup.pytest_plugin``: ``setitup_registry`` and
``make_setitup_plugin``).
"""

from __future__ import annotations

from setitup import geometry
from setitup.errors import (
    DuplicateNameError,
    InvalidInputError,
    PluginError,
    SetItUpError,
    UnknownNameError,
)
from setitup.family import (
    Catalog,
    CatalogEntry,
    DevCase,
    InstructionSplit,
    PackagedFamily,
    RuleCheck,
    TaskFamily,
)
from setitup.functionality import (
    Seat,
    assign,
    best_seating,
    blockers,
    box_distance,
    centre,
    check,
    lateral_gap,
    overlapping,
    reach,
)
from setitup.generation import (
    MAX_GENERATED_OBJECTS,
    REFERENCE_DEPTH,
    REFERENCE_LENGTH,
    Frame,
    GeneratedRelation,
    angle_gap,
    as_batch,
    boxes,
    info,
    sample_sizes,
    sample_thetas,
    scaled_distance,
    size_catalog,
    uniform_between,
)
from setitup.hinges import relu
from setitup.hookspecs import PLUGIN_API, hookimpl
from setitup.io import write_text_atomic
from setitup.llm.redact import redact
from setitup.models import (
    Arity,
    Example,
    GroundRelation,
    Plan,
    Pose,
    RelationInfo,
    RelationParameter,
    Scene,
    SceneObject,
    Table,
)
from setitup.planner import Planner, PlanRequest
from setitup.planning.asked import seat_as_asked
from setitup.planning.builder import PlanBuilder
from setitup.planning.context import RuleContext, finish, read_request
from setitup.planning.instruction import mentions, natural_key
from setitup.planning.understanding import Person, dominant_left, make_persons
from setitup.providers import ChatModel, Completion, LLMError, LLMProvider, estimate_tokens
from setitup.relation import SATISFIED_EPS, Relation, RelationBatch
from setitup.render.meshes import BUILT_IN as BUILT_IN_PRIMITIVES
from setitup.render.meshes import PrimitivePart, RenderPrimitive
from setitup.testing import (
    check_family,
    check_generator_is_deterministic,
    check_generator_satisfies_classifier,
    check_objects_on_table,
    check_relation,
    check_scales_with_table,
    check_weights,
)

__all__ = [
    "BUILT_IN_PRIMITIVES",
    "MAX_GENERATED_OBJECTS",
    "PLUGIN_API",
    "REFERENCE_DEPTH",
    "REFERENCE_LENGTH",
    "SATISFIED_EPS",
    "Arity",
    "Catalog",
    "CatalogEntry",
    "ChatModel",
    "Completion",
    "DevCase",
    "DuplicateNameError",
    "Example",
    "Frame",
    "GeneratedRelation",
    "GroundRelation",
    "InstructionSplit",
    "InvalidInputError",
    "LLMError",
    "LLMProvider",
    "PackagedFamily",
    "Person",
    "Plan",
    "PlanBuilder",
    "PlanRequest",
    "Planner",
    "PluginError",
    "Pose",
    "PrimitivePart",
    "Relation",
    "RelationBatch",
    "RelationInfo",
    "RelationParameter",
    "RenderPrimitive",
    "RuleCheck",
    "RuleContext",
    "Scene",
    "SceneObject",
    "Seat",
    "SetItUpError",
    "Table",
    "TaskFamily",
    "UnknownNameError",
    "angle_gap",
    "as_batch",
    "assign",
    "best_seating",
    "blockers",
    "box_distance",
    "boxes",
    "centre",
    "check",
    "check_family",
    "check_generator_is_deterministic",
    "check_generator_satisfies_classifier",
    "check_objects_on_table",
    "check_relation",
    "check_scales_with_table",
    "check_weights",
    "dominant_left",
    "estimate_tokens",
    "finish",
    "geometry",
    "hookimpl",
    "info",
    "lateral_gap",
    "make_persons",
    "mentions",
    "natural_key",
    "overlapping",
    "reach",
    "read_request",
    "redact",
    "relu",
    "sample_sizes",
    "sample_thetas",
    "scaled_distance",
    "seat_as_asked",
    "size_catalog",
    "uniform_between",
    "write_text_atomic",
]
