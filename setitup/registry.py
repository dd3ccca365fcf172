"""Plugin discovery and the registry of relations, task families, LLM providers and planners.

Plugins are found through one entry-point group per extension point; the built-in plugins under
``plugins/`` are separate distributions found the same way, so the core never imports them. Each
plugin is loaded in isolation: one that fails to import, targets another plugin API, implements
an unknown hook or raises while registering is recorded with its distribution and error, and
everything else still loads. ``SETITUP_STRICT_PLUGINS=1`` turns such failures into errors (for
plugin authors); ``SETITUP_LOAD_PLUGINS=a,b`` limits third-party plugins to those distributions
(empty: built-ins only). ``load_distributions`` loads the built-ins and named distributions only,
for a plugin's own tests (the ``setitup_registry`` pytest fixture).
"""

from __future__ import annotations

import difflib
import os
import re
import traceback
from collections.abc import Iterable
from dataclasses import dataclass, field
from importlib import metadata
from typing import Any

import pluggy

from setitup import hookspecs
from setitup.errors import DuplicateNameError, PluginError, UnknownNameError
from setitup.family import TaskFamily
from setitup.planner import PLANNER_ALIASES, Planner
from setitup.providers import LLMProvider
from setitup.relation import Relation

#: Distributions that ship with setitup; they always load and load first, so a third-party
#: plugin cannot silently replace a built-in name.
BUILTIN_DISTRIBUTIONS = frozenset({"setitup-relations", "setitup-families", "setitup-providers",
                                   "setitup-planners"})


@dataclass(frozen=True)
class ExtensionPoint:
    kind: str  # singular noun used in messages: "relation"
    group: str  # entry-point group
    hook: str  # hook name in hookspecs

    def base_class(self) -> type:
        return {"relation": Relation, "task family": TaskFamily, "planner": Planner,
                "LLM provider": LLMProvider}[self.kind]


RELATIONS = ExtensionPoint("relation", "setitup.relations", "register_relations")
TASK_FAMILIES = ExtensionPoint("task family", "setitup.task_families", "register_task_families")
LLM_PROVIDERS = ExtensionPoint("LLM provider", "setitup.llm_providers", "register_llm_providers")
PLANNERS = ExtensionPoint("planner", "setitup.planners", "register_planners")
EXTENSION_POINTS = (RELATIONS, TASK_FAMILIES, LLM_PROVIDERS, PLANNERS)
_BY_HOOK = {point.hook: point for point in EXTENSION_POINTS}


@dataclass
class PluginRecord:
    """One entry point as loaded: who it is, what it registered, and how it failed, if it did."""

    distribution: str
    version: str
    entry_point: str
    group: str
    value: str
    registered: list[str] = field(default_factory=list)
    error: str | None = None
    warnings: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.error is None

    def as_dict(self) -> dict[str, Any]:
        return {
            "distribution": self.distribution,
            "version": self.version,
            "entry_point": self.entry_point,
            "group": self.group,
            "value": self.value,
            "builtin": self.distribution in BUILTIN_DISTRIBUTIONS,
            "registered": list(self.registered),
            "error": self.error,
            "warnings": list(self.warnings),
        }


class Registry:
    """What the loaded plugins registered, by name, and the record of every plugin."""

    def __init__(self, strict: bool = False) -> None:
        self.strict = strict
        self.relations: dict[str, Any] = {}
        self.families: dict[str, Any] = {}
        self.providers: dict[str, Any] = {}
        self.planners: dict[str, Any] = {}
        self.plugins: list[PluginRecord] = []
        #: Problems of the whole load, not of one plugin (a misspelt SETITUP_LOAD_PLUGINS name).
        self.warnings: list[str] = []
        self._owners: dict[tuple[str, str], PluginRecord] = {}
        self._aliases: dict[str, str] = {}

    # -- lookup ---------------------------------------------------------------------------
    def relation(self, name: str) -> Any:
        try:
            return self.relations[name]
        except KeyError:
            raise UnknownNameError("relation", name, sorted(self.relations)) from None

    def family(self, name: str) -> Any:
        key = self._aliases.get(name, name)
        try:
            return self.families[key]
        except KeyError:
            raise UnknownNameError("task family", name, sorted(self.families)) from None

    @property
    def render_primitives(self) -> dict[str, Any]:
        """The render primitives the loaded families bring, by name (the first family to
        name one keeps it; ``setitup.render.meshes.BUILT_IN`` are setitup's own)."""
        out: dict[str, Any] = {}
        for family in self.families.values():
            for name, spec in family.render_primitives().items():
                out.setdefault(name, spec)
        return out

    def provider(self, name: str) -> Any:
        try:
            return self.providers[name]
        except KeyError:
            raise UnknownNameError("LLM provider", name, sorted(self.providers)) from None

    def planner(self, name: str) -> Any:
        """The planner ``name``, or the one it is another name for (``PLANNER_ALIASES``)."""
        try:
            return self.planners[PLANNER_ALIASES.get(name, name)]
        except KeyError:
            raise UnknownNameError("planner", name, sorted(self.planners)) from None

    def owner(self, kind: str, name: str) -> PluginRecord | None:
        return self._owners.get((kind, name))

    @property
    def errors(self) -> list[PluginRecord]:
        return [p for p in self.plugins if not p.ok]

    # -- registration -----------------------------------------------------------------------
    def _table(self, point: ExtensionPoint) -> dict[str, Any]:
        return {
            RELATIONS.kind: self.relations,
            TASK_FAMILIES.kind: self.families,
            LLM_PROVIDERS.kind: self.providers,
            PLANNERS.kind: self.planners,
        }[point.kind]

    def _add(self, point: ExtensionPoint, obj: Any, record: PluginRecord) -> None:
        base = point.base_class()
        if not isinstance(obj, base):
            raise PluginError(
                f"register() got {obj!r}, not a {base.__module__}.{base.__name__} instance"
            )
        name = obj.name
        table = self._table(point)
        names = [name, *getattr(obj, "aliases", ())] if point is TASK_FAMILIES else [name]
        for key in names:
            clash = self._owners.get((point.kind, key))
            if clash is None and (key in table or key in self._aliases):
                raise DuplicateNameError(f"{point.kind} name {key!r} is registered twice by "
                                         f"{record.distribution!r}")
            if clash is not None:
                if clash is record:
                    raise DuplicateNameError(f"{point.kind} name {key!r} is registered twice "
                                             f"by {record.distribution!r}")
                message = (f"{point.kind} name {key!r} is registered by both "
                           f"{clash.distribution!r} and {record.distribution!r} (entry point "
                           f"{record.entry_point!r}); {clash.distribution!r} keeps it (it loads "
                           "first)")
                if self.strict:
                    raise DuplicateNameError(message)
                clash.warnings.append(message)
                record.warnings.append(message + f"; this {point.kind} of "
                                       f"{record.distribution!r} is not used")
                return
        if point is RELATIONS:
            obj.distribution = record.distribution
        table[name] = obj
        self._owners[(point.kind, name)] = record
        for alias in names[1:]:
            self._aliases[alias] = name
            self._owners[(point.kind, alias)] = record
        record.registered.append(name)

    def _rollback(self, point: ExtensionPoint, record: PluginRecord) -> None:
        table = self._table(point)
        for key, owner in list(self._owners.items()):
            if owner is record and key[0] == point.kind:
                del self._owners[key]
                table.pop(key[1], None)
                self._aliases.pop(key[1], None)
        record.registered.clear()


def _env_flag(name: str) -> bool:
    return os.environ.get(name, "").strip().lower() in {"1", "true", "yes", "on"}


def _allowed_distributions() -> set[str] | None:
    raw = os.environ.get("SETITUP_LOAD_PLUGINS")
    if raw is None:
        return None
    return {part.strip() for part in raw.split(",") if part.strip()}


def _short_error(exc: BaseException) -> str:
    frames = traceback.extract_tb(exc.__traceback__)
    where = f" ({frames[-1].filename}:{frames[-1].lineno})" if frames else ""
    return f"{type(exc).__name__}: {exc}{where}"


def _entry_points(point: ExtensionPoint) -> list[metadata.EntryPoint]:
    eps = list(metadata.entry_points(group=point.group))

    def order(ep: metadata.EntryPoint) -> tuple[int, str, str]:
        dist = ep.dist.name if ep.dist else ""
        return (0 if dist in BUILTIN_DISTRIBUTIONS else 1, dist, ep.name)

    # The same distribution can be visible twice (e.g. an editable install plus a copy on
    # sys.path); keep the first of each (distribution, entry point) pair.
    seen: set[tuple[str, str]] = set()
    unique = []
    for ep in sorted(eps, key=order):
        key = (ep.dist.name if ep.dist else "", ep.name)
        if key not in seen:
            seen.add(key)
            unique.append(ep)
    return unique


def load_registry(
    strict: bool | None = None,
    only: Iterable[str] | None = None,
    extension_points: Iterable[ExtensionPoint] = EXTENSION_POINTS,
) -> Registry:
    """Discover and load every plugin; never raises for a broken plugin unless ``strict``.

    ``only`` (default: ``$SETITUP_LOAD_PLUGINS``) names the third-party distributions to load;
    built-ins always load. Relations load before families, so a family's
    ``requires_relations`` can be checked against what is there.
    """
    strict = _env_flag("SETITUP_STRICT_PLUGINS") if strict is None else strict
    allowed = set(only) if only is not None else _allowed_distributions()
    points = list(extension_points)
    registry = Registry(strict=strict)
    manager = pluggy.PluginManager(hookspecs.PROJECT)
    manager.add_hookspecs(hookspecs)
    listed = {point.group: _entry_points(point) for point in EXTENSION_POINTS}
    if allowed is not None:
        installed = {ep.dist.name for eps in listed.values() for ep in eps if ep.dist}
        for name in sorted(allowed - installed - BUILTIN_DISTRIBUTIONS):
            near = difflib.get_close_matches(name, sorted(installed), n=1)
            registry.warnings.append(
                f"SETITUP_LOAD_PLUGINS names {name!r}, which no installed setitup plugin "
                "distribution is called" + (f" (did you mean {near[0]!r}?)" if near else ""))

    for point in points:
        for ep in listed[point.group]:
            dist = ep.dist.name if ep.dist else "<unknown>"
            version = ep.dist.version if ep.dist else "?"
            if allowed is not None and dist not in BUILTIN_DISTRIBUTIONS and dist not in allowed:
                continue
            record = PluginRecord(dist, version, ep.name, point.group, ep.value)
            registry.plugins.append(record)
            try:
                _load_one(manager, registry, point, ep, record, listed)
            except Exception as exc:  # isolation: a broken plugin is reported, not fatal
                registry._rollback(point, record)
                record.error = _short_error(exc)
                if strict:
                    raise PluginError(
                        f"plugin {dist!r} (entry point {ep.name!r} in {point.group}) failed: "
                        f"{record.error}"
                    ) from exc
    if TASK_FAMILIES in points:
        _check_required_relations(registry, strict)
    return registry


def _normal(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _plugin_dependencies(names: set[str], installed: dict[str, str]) -> set[str]:
    """``names`` and, transitively, the installed plugin distributions they declare as
    dependencies (``Requires-Dist`` without an ``extra`` marker), all as ``installed`` spells
    them (``installed`` maps normalised to real names)."""
    found: set[str] = set()
    todo = [installed[n] for n in map(_normal, names) if n in installed]
    while todo:
        dist = todo.pop()
        if dist in found:
            continue
        found.add(dist)
        try:
            requires = metadata.distribution(dist).requires or []
        except metadata.PackageNotFoundError:  # seen through an entry point, but no metadata
            requires = []
        for line in requires:
            requirement, _, marker = line.partition(";")
            if "extra" in marker:
                continue
            head = re.match(r"\s*([A-Za-z0-9][A-Za-z0-9._-]*)", requirement)
            if head and _normal(head.group(1)) in installed:
                todo.append(installed[_normal(head.group(1))])
    return found


def load_distributions(distributions: Iterable[str], strict: bool = True,
                       dependencies: bool = True) -> Registry:
    """A registry of the built-ins and only the named third-party plugin distributions (plus,
    with ``dependencies``, the installed plugin distributions they depend on, such as the
    provider of a family's ``requires_relations``): what a plugin's own tests load.

    Names match as pip matches them (``setitup_foo`` is ``setitup-foo``). Other installed
    plugins are not imported at all, so a broken unrelated one cannot fail the load; neither
    ``$SETITUP_LOAD_PLUGINS`` nor ``$SETITUP_STRICT_PLUGINS`` applies. With ``strict``, a named
    distribution that is not installed (or declares no setitup entry point), fails to load or
    shares a name with another loaded plugin raises ``PluginError`` listing every such problem; a
    built-in's or a dependency's own failure stays in its record (it surfaces as the named
    plugin's failure where that plugin needs it).
    """
    wanted = {_normal(name): name for name in distributions}
    installed = {_normal(ep.dist.name): ep.dist.name for point in EXTENSION_POINTS
                 for ep in _entry_points(point) if ep.dist}
    load = _plugin_dependencies(set(wanted), installed) if dependencies else {
        installed[n] for n in wanted if n in installed}
    registry = load_registry(strict=False, only=load)
    if not strict:
        return registry
    problems = [f"distribution {name!r} is not installed or declares no setitup entry point "
                "(install it, e.g. `pip install -e .`)"
                for normal, name in sorted(wanted.items()) if normal not in installed]
    for record in registry.plugins:
        if _normal(record.distribution) not in wanted:
            continue
        where = (f"plugin {record.distribution!r} (entry point {record.entry_point!r} in "
                 f"{record.group})")
        if record.error:
            problems.append(f"{where} failed: {record.error}")
        problems.extend(f"{where}: {warning}" for warning in record.warnings)
    if problems:
        raise PluginError("; ".join(problems))
    return registry


def _check_required_relations(registry: Registry, strict: bool) -> None:
    """A family that needs another plugin's relation fails at load, saying which relation and
    which distribution provides it, instead of at planning time with 'unknown relation'."""
    for name, family in list(registry.families.items()):
        required = dict(getattr(family, "requires_relations", {}) or {})
        missing = {rel: dist for rel, dist in required.items() if rel not in registry.relations}
        if not missing:
            continue
        record = registry.owner(TASK_FAMILIES.kind, name)
        needs = "; ".join(f"relation {rel!r} from distribution {dist!r} (pip install {dist})"
                          for rel, dist in sorted(missing.items()))
        message = f"PluginError: task family {name!r} requires {needs}, which is not loaded"
        registry._rollback(TASK_FAMILIES, record)
        record.error = message
        if strict:
            raise PluginError(f"plugin {record.distribution!r}: {message}")


def _load_one(
    manager: pluggy.PluginManager,
    registry: Registry,
    point: ExtensionPoint,
    ep: metadata.EntryPoint,
    record: PluginRecord,
    listed: dict[str, list[metadata.EntryPoint]],
) -> None:
    plugin = ep.load()
    declared = getattr(plugin, "SETITUP_PLUGIN_API", None)
    supported = hookspecs.supported_apis(declared)
    if supported is None or hookspecs.PLUGIN_API not in supported:
        wanted = ("no SETITUP_PLUGIN_API" if declared is None else
                  f"setitup plugin API {declared!r}")
        raise PluginError(
            f"targets {wanted}, this setitup implements API {hookspecs.PLUGIN_API} (declare "
            f"SETITUP_PLUGIN_API = {hookspecs.PLUGIN_API}, or a range such as (1, 2); see "
            "docs/plugins.md)"
        )
    # One pluggy registration per module, even when it is listed in several groups.
    plugin_name = f"{record.distribution}:{ep.value}"
    if manager.get_plugin(plugin_name) is None:
        manager.register(plugin, name=plugin_name)
        try:
            manager.check_pending()  # rejects hook implementations with unknown names
        except pluggy.PluginValidationError:
            manager.unregister(name=plugin_name)
            raise
    hooks = {impl_hook for impl_hook, impls in _hooks_of(manager, plugin_name).items() if impls}
    if point.hook not in hooks:
        instead = ", ".join(f"{h} (group {_BY_HOOK[h].group})" for h in sorted(hooks))
        raise PluginError(f"is in group {point.group} but implements no {point.hook} hook"
                          + (f"; it implements {instead}" if instead else ""))
    for other in sorted(hooks - {point.hook}):
        group = _BY_HOOK[other].group
        if not any(e.value == ep.value and e.dist and e.dist.name == record.distribution
                   for e in listed.get(group, [])):
            raise PluginError(
                f"implements {other} but is listed only in {point.group}, so that hook would "
                f"never run; add an entry point for {ep.value!r} in the {group!r} group")

    def register(obj: Any) -> None:
        registry._add(point, obj, record)

    others = [p for name, p in manager.list_name_plugin() if name != plugin_name]
    caller = manager.subset_hook_caller(point.hook, remove_plugins=others)
    caller(register=register)


def _hooks_of(manager: pluggy.PluginManager, plugin_name: str) -> dict[str, list]:
    return {point.hook: [impl for impl in getattr(manager.hook, point.hook).get_hookimpls()
                         if impl.plugin_name == plugin_name]
            for point in EXTENSION_POINTS}


_default: Registry | None = None


def get_registry() -> Registry:
    """The process-wide registry, loaded on first use."""
    global _default
    if _default is None:
        _default = load_registry()
    return _default


def reset_registry() -> None:
    """Forget the cached registry (tests; after installing a plugin in-process)."""
    global _default
    _default = None

