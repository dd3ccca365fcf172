"""The TaskFamily interface: what a task-family plugin ships to teach setitup a kind of scene.

A family holds the program sketch the LLM prompt embeds, the table, an object catalog, the
few-shot training examples (whose active relations the extractor computes), a dev test set with
functionality rules, and an offline rule planner. ``PackagedFamily`` reads the data files from
the plugin's own package, so a third-party family is a folder of JSON and text plus two
functions: its rules and its planner.
"""

from __future__ import annotations

import json
import re
from abc import ABC, abstractmethod
from functools import cached_property
from importlib import resources
from typing import Annotated, Any, ClassVar, Literal

from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, RootModel

from setitup.errors import InvalidInputError
from setitup.io import validate
from setitup.meshes import mesh_spec, object_from_mesh
from setitup.models import NAME_PATTERN, Example, Plan, Scene, SceneObject, Table, natural_key
from setitup.render.meshes import BUILT_IN, RenderPrimitive
from setitup.vocabulary import Vocabulary

#: A render primitive's name: setitup's own (``setitup.render.meshes.BUILT_IN``) or one the
#: family brings (``TaskFamily.render_primitives``); checked when the catalog loads.
Render = Annotated[str, Field(pattern=NAME_PATTERN, max_length=64)]


class CatalogEntry(BaseModel):
    """One object category a family knows: its footprint, height, render primitive, role."""

    model_config = ConfigDict(extra="forbid")

    category: str = Field(pattern=NAME_PATTERN)
    size: tuple[PositiveFloat, PositiveFloat]
    height: PositiveFloat
    render: Render = "box"
    role: str = Field(description="the family's functional group, e.g. 'input_device'")
    aliases: list[str] = Field(default_factory=list)
    description: str = ""


class Catalog(BaseModel):
    model_config = ConfigDict(extra="forbid")

    entries: list[CatalogEntry]
    hands: dict[str, list[str]] = Field(
        default_factory=dict, description="activity -> the roles laid on the side of the "
        "hand that does it ('eat': knife): what a request's handedness is checked on")
    vocabulary: Vocabulary | None = Field(
        default=None, description="words the family adds to the rule readers' core "
        "vocabulary (a packaged family's vocabulary.json)")

    @cached_property
    def _by_name(self) -> dict[str, CatalogEntry]:
        out = {}
        for e in self.entries:
            out[e.category] = e
            for a in e.aliases:
                out.setdefault(a, e)
        return out

    @property
    def categories(self) -> list[str]:
        return [e.category for e in self.entries]

    def find(self, name: str) -> CatalogEntry | None:
        """The entry for an object name (``fork_2`` -> ``fork``) or a category alias."""
        if name in self._by_name:
            return self._by_name[name]
        base = re.sub(r"_\d+$", "", name)
        return self._by_name.get(base)

    def entry(self, name: str) -> CatalogEntry:
        found = self.find(name)
        if found is None:
            raise InvalidInputError(
                f"unknown object {name!r}: not in this family's catalog "
                f"({', '.join(self.categories)}); give its size as {name}:LENGTHxDEPTH, "
                f"e.g. --objects \"{name}:0.3x0.3\"")
        return found

    def role_of(self, obj: SceneObject) -> str:
        found = self.find(obj.name) or self.find(obj.category)
        return found.role if found else "other"

    def names_of(self, scene: Scene, *roles: str, scene_order: bool = False) -> list[str]:
        """The names of ``scene``'s objects of ``roles``: in natural order (``fork_2``
        before ``fork_10``), or in the order the scene lists them (``scene_order``: where a
        person's order decides, as a dressing table's bottles)."""
        names = [o.name for o in scene.objects if self.role_of(o) in roles]
        return names if scene_order else sorted(names, key=natural_key)


class InstructionSplit(BaseModel):
    """Whether a dev case's instruction resembles a training instruction (the paper's
    seen / novel split for its generalisation study), and which one."""

    model_config = ConfigDict(extra="forbid")

    label: Literal["seen", "novel"]
    similar_to: int | None = Field(default=None, description="nearest training example")
    why: str = ""


class DevCase(BaseModel):
    """A dev test case: the instruction, the reference layout and the case's parameters
    (diners, handedness, activity, ...), which the family's functionality rules read."""

    model_config = ConfigDict(extra="forbid")

    index: int
    instruction: str
    scene: Scene
    parameters: dict[str, Any] = Field(default_factory=dict)
    source: str | None = None
    split: InstructionSplit | None = None


class RuleCheck(BaseModel):
    """One functionality check on a layout (the paper's 'basic functionality')."""

    rule: str
    objects: list[str] = Field(default_factory=list)
    passed: bool
    detail: str = ""


class TaskFamily(ABC):
    """A kind of scene (``dining_table``): set ``name``, ``aliases``, ``description``, ``table``
    and implement the data accessors, ``functionality`` and ``rule_plan``."""

    name: str
    aliases: tuple[str, ...] = ()
    description: str = ""
    table: Table = Table()
    #: Relations from other plugins this family's planner uses, ``{relation: distribution}``:
    #: checked when the family loads, so a missing one is reported with what to install.
    requires_relations: ClassVar[dict[str, str]] = {}
    #: How reports show the family: its place among the families (then by name), its column
    #: heading and its colour in plots.
    display_order: int = 100
    short_name: str = ""
    colour: str = "#444444"

    def render_primitives(self) -> dict[str, RenderPrimitive]:
        """Render primitives this family brings, by name (a packaged family reads
        ``primitives.json``): solids as data, drawn in the 3D view and simulated. None by
        default."""
        return {}

    @abstractmethod
    def sketch(self) -> str:
        """The program sketch (Python-like text) the LLM prompt embeds."""

    def prompt_notes(self) -> str:
        """What a model should be told about this family's relations beside the sketch (the
        dining table: the diners at the back edge see left and right mirrored); it reaches
        this family's binding prompts only. Empty by default."""
        return ""

    @abstractmethod
    def catalog(self) -> Catalog: ...

    @abstractmethod
    def examples(self) -> list[Example]:
        """The few-shot training examples with their hand-placed layouts."""

    @abstractmethod
    def dev_cases(self) -> list[DevCase]: ...

    @abstractmethod
    def parameters(self, instruction: str, scene: Scene) -> dict[str, Any]:
        """The case parameters (diners, handedness, activity...) an instruction implies."""

    @abstractmethod
    def functionality(self, scene: Scene, parameters: dict[str, Any]) -> list[RuleCheck]:
        """Basic-functionality checks of a posed scene for a case's parameters."""

    @abstractmethod
    def rule_plan(self, instruction: str, scene: Scene) -> Plan:
        """The offline rule planner: the sketch instantiated in plain Python, no LLM (the
        ``offline`` planner calls it)."""

    def default_request(self) -> tuple[str, list[str]]:
        """The instruction and object names ``setitup arrange`` uses when given none."""
        raise NotImplementedError(f"family {self.name} ships no default request")

    def published(self) -> dict[str, dict[str, tuple[float, float]]]:
        """Numbers a publication reports for this family, printed beside ours by ``setitup
        eval``: ``{method: {"feasibility": (mean, std), "functionality": (mean, std)}}`` in
        percent. None by default."""
        return {}

    def objects(self, names: list[str]) -> Scene:
        """A scene of catalog objects from names (``fork_1``), ``name:LxD`` specs or mesh
        files (``mug_1:mug.obj``, ``setitup.meshes``)."""
        objects = [self.scene_object(n) for n in names]
        seen: set[str] = set()
        for obj in objects:
            if obj.name in seen:
                raise InvalidInputError(
                    f"object {obj.name!r} is listed twice: give each object its own name "
                    f"(e.g. {obj.category}_1, {obj.category}_2)")
            seen.add(obj.name)
        return validate(Scene, {"table": self.table.model_dump(),
                                "objects": [o.model_dump() for o in objects]}, "objects")

    def scene_object(self, spec: str) -> SceneObject:
        spec = spec.strip()
        name, _, size = spec.partition(":")
        mesh = mesh_spec(name, size) if size else None
        if mesh is not None:  # name:FILE[@SCALE][@AXIS], a mesh file (setitup.meshes)
            found = self.catalog().find(name)
            known = {"category": found.category, "render": found.render} if found else {}
            return object_from_mesh(name, mesh[0], table=self.table, **mesh[1], **known)
        if size:
            m = re.fullmatch(r"\s*([0-9.]+)\s*[xX*]\s*([0-9.]+)\s*(?:[xX*]\s*([0-9.]+))?\s*", size)
            if not m:
                raise InvalidInputError(f"object {spec!r}: a size is LENGTHxDEPTH[xHEIGHT], "
                                        f"e.g. {name}:0.3x0.3, or a mesh file (.obj, .stl, "
                                        ".ply, .glb, .gltf)")
            found = self.catalog().find(name)
            height = float(m.group(3)) if m.group(3) else (found.height if found else 0.1)
            data = {"name": name, "size": (float(m.group(1)), float(m.group(2))),
                    "height": height}
            if found:
                data |= {"category": found.category, "render": found.render}
            return validate(SceneObject, data, f"object {spec!r}")
        entry = self.catalog().entry(name)
        return validate(SceneObject, {"name": name, "category": entry.category,
                                      "size": entry.size, "height": entry.height,
                                      "render": entry.render}, f"object {spec!r}")

    def score(self, scene: Scene, parameters: dict[str, Any]) -> float:
        checks = self.functionality(scene, parameters)
        return sum(c.passed for c in checks) / len(checks) if checks else 1.0

    def __repr__(self) -> str:
        return f"<TaskFamily {self.name}>"


class _Published(RootModel[dict[str, dict[Literal["feasibility", "functionality"],
                                           tuple[float, float]]]]):
    pass


class PackagedFamily(TaskFamily):
    """A family whose data live as files in its plugin package (``data_package``):
    ``sketch.txt``, ``catalog.json``, ``examples.json``, ``dev.json`` and ``default.json``.

    Its Python is three functions, each taking the family's catalog last:
    ``infer_parameters(instruction, scene, catalog) -> parameters_model``,
    ``check_rules(scene, parameters, catalog) -> list[RuleCheck]`` and
    ``rule_program(instruction, scene, catalog) -> Plan`` (set them with ``staticmethod``).
    """

    data_package: str
    parameters_model: type[BaseModel]
    infer_parameters: Any
    check_rules: Any
    rule_program: Any

    def parameters(self, instruction: str, scene: Scene) -> dict[str, Any]:
        return self.infer_parameters(instruction, scene, self.catalog()).model_dump()

    def functionality(self, scene: Scene, parameters: dict[str, Any]) -> list[RuleCheck]:
        params = validate(self.parameters_model, parameters, f"{self.name} case parameters")
        return self.check_rules(scene, params, self.catalog())

    def rule_plan(self, instruction: str, scene: Scene) -> Plan:
        return self.rule_program(instruction, scene, self.catalog())

    def _read(self, name: str) -> str:
        return resources.files(self.data_package).joinpath(name).read_text(encoding="utf-8")

    def _json(self, name: str) -> Any:
        try:
            return json.loads(self._read(name))
        except json.JSONDecodeError as exc:
            raise InvalidInputError(f"{self.data_package}/{name}: not JSON ({exc})") from None

    def sketch(self) -> str:
        return self._read("sketch.txt")

    def prompt_notes(self) -> str:
        """``prompt_notes.txt`` where the package ships one."""
        if not resources.files(self.data_package).joinpath("prompt_notes.txt").is_file():
            return ""
        return self._read("prompt_notes.txt")

    def published(self) -> dict[str, dict[str, tuple[float, float]]]:
        """``published.json`` where the package ships one (``{"source": ..., "methods":
        {method: {"feasibility": [mean, std], "functionality": [mean, std]}}}``)."""
        if not resources.files(self.data_package).joinpath("published.json").is_file():
            return {}
        data = self._json("published.json")
        methods = data.get("methods", {}) if isinstance(data, dict) else data
        return validate(_Published, methods, f"{self.data_package}/published.json").root

    def default_request(self) -> tuple[str, list[str]]:
        data = self._json("default.json")
        return str(data["instruction"]), [str(n) for n in data["objects"]]

    def catalog(self) -> Catalog:
        cached = self.__dict__.get("_catalog")
        if cached is None:
            source = f"{self.data_package}/catalog.json"
            cached = validate(Catalog, self._json("catalog.json"), source)
            if resources.files(self.data_package).joinpath("vocabulary.json").is_file():
                words = validate(Vocabulary, self._json("vocabulary.json"),
                                 f"{self.data_package}/vocabulary.json")
                cached = cached.model_copy(update={"vocabulary": cached.vocabulary.merged(
                    words) if cached.vocabulary else words})
            known = set(BUILT_IN) | set(self.render_primitives())
            for entry in cached.entries:
                if entry.render not in known:
                    raise InvalidInputError(
                        f"{source}: {entry.category}: unknown render primitive "
                        f"{entry.render!r} (known: {', '.join(sorted(known))})")
            self.__dict__["_catalog"] = cached
        return cached

    def render_primitives(self) -> dict[str, RenderPrimitive]:
        """``primitives.json`` where the package ships one: ``{name: {"parts": [...]}}``."""
        cached = self.__dict__.get("_primitives")
        if cached is None:
            cached = {}
            if resources.files(self.data_package).joinpath("primitives.json").is_file():
                data = self._json("primitives.json")
                source = f"{self.data_package}/primitives.json"
                if not isinstance(data, dict):
                    raise InvalidInputError(f"{source}: an object of named primitives")
                cached = {name: validate(RenderPrimitive, spec, f"{source}: {name}")
                          for name, spec in data.items()}
            self.__dict__["_primitives"] = cached
        return cached

    def examples(self) -> list[Example]:
        data = self._json("examples.json")
        return [validate(Example, {**ex, "scene": {"table": self.table.model_dump(),
                                                   "objects": ex["objects"]}},
                         f"{self.data_package}/examples.json[{i}]")
                for i, ex in enumerate(data["examples"])]

    def dev_cases(self) -> list[DevCase]:
        data = self._json("dev.json")
        return [validate(DevCase, {**{k: v for k, v in case.items() if k != "objects"},
                                   "scene": {"table": self.table.model_dump(),
                                             "objects": case["objects"]}},
                         f"{self.data_package}/dev.json[{i}]")
                for i, case in enumerate(data["cases"])]
