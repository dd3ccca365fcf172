"""The shape of the house: setitup's modules import in one direction (no circle, counting
imports inside functions too), the core never names a built-in plugin, and the built-in
plugins use only the public plugin API, as a third party's would."""

from __future__ import annotations

import ast
from pathlib import Path

from setitup.robot.ordering import strongly_connected

ROOT = Path(__file__).resolve().parents[1]
CORE = ROOT / "setitup"


def _modules() -> dict[str, Path]:
    out = {}
    for path in CORE.rglob("*.py"):
        parts = path.relative_to(ROOT).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = path
    return out


def _imports(path: Path, name: str, modules: dict[str, Path]) -> set[str]:
    """The setitup modules ``path`` imports anywhere (functions too), except under
    ``if TYPE_CHECKING:`` (annotations only, never run). Importing names from a package is an
    edge to the package, importing a submodule an edge to it; the root package, which every
    import runs and which imports nothing eagerly but the hooks, is left out."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    typing_only = {id(n) for node in ast.walk(tree)
                   if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)
                   for n in ast.walk(node)}
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name in modules}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(up + ([node.module] if node.module else []))
            subs = {f"{base}.{a.name}" for a in node.names} & set(modules)
            found |= subs or ({base} & set(modules))
    return found - {name, "setitup"}


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module."""
    edges = [(a, b) for a, targets in graph.items() for b in targets]
    return [sorted(c) for c in strongly_connected(list(graph), edges) if len(c) > 1]


def test_setitups_modules_import_in_one_direction():
    modules = _modules()
    graph = {name: _imports(path, name, modules) for name, path in modules.items()}
    assert _cycles(graph) == []


def test_the_cycle_finder_finds_a_circle_through_a_function_level_import():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert _cycles(graph) == [["a", "b", "c"]]


def test_the_core_names_no_built_in_family():
    families = ["study_desk", "coffee_table", "dining_table", "dressing_table"]
    allowed = {CORE / "baselines" / "e2e" / "model.py"}  # the shipped weights' training data
    for path in CORE.rglob("*.py"):
        if path in allowed:
            continue
        code = ast.parse(path.read_text(encoding="utf-8"))
        strings = {n.value for n in ast.walk(code)
                   if isinstance(n, ast.Constant) and isinstance(n.value, str)}
        named = [f for f in families if f in strings]  # a literal, not a word in prose
        assert not named, f"{path.relative_to(ROOT)} names {named}"


def test_built_in_plugins_import_only_the_public_plugin_api():
    """Their modules (tests and the planners' thin adapters aside) import ``setitup.plugin``
    and nothing else of setitup's, exactly as a third party's plugin would."""
    plugins = ROOT / "plugins"
    offenders = []
    for path in plugins.rglob("*.py"):
        if "tests" in path.parts or "setitup_planners" in path.parts:
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (isinstance(node, ast.ImportFrom) and node.level == 0 and node.module
                    and node.module.split(".")[0] == "setitup"
                    and node.module != "setitup.plugin"):
                offenders.append(f"{path.relative_to(plugins)}: {node.module}")
    assert offenders == []


def test_no_function_of_the_server_is_over_80_lines():
    """The server's routes were one 202-line closure; they stay small functions."""
    long = []
    for path in (CORE / "serve").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            is_function = isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef)
            if is_function and node.end_lineno - node.lineno + 1 > 80:
                long.append(f"{path.name}:{node.name}")
    assert long == []


#: The relation types the core's offline reader and checks name (placement grammar, plan
#: checks, prompts) come from the relation library shipped in plugins/relations: a family
#: plugin that wants the offline reader needs these distributions installed
#: (docs/architecture.md says so).
CORE_RELATION_FILES = ("planning", "evaluation", "api.py", "models.py")
RELATION_LIBRARY = {"setitup-relations", "setitup-sorted"}


def test_the_relation_names_the_core_uses_are_all_the_built_in_librarys(relations, registry):
    """The core names no built-in family; it does name relation types (the offline reader
    compiles wishes to them). Every one it names must be registered by the built-in relation
    library's distribution, so that dependency is explicit and checked, not accidental."""
    library = {name for name in relations
               if registry.owner("relation", name).distribution in RELATION_LIBRARY}
    named: dict[str, set[str]] = {}
    for path in CORE.rglob("*.py"):
        rel = path.relative_to(CORE).as_posix()
        if not rel.startswith(CORE_RELATION_FILES):
            continue
        strings = {n.value for n in ast.walk(ast.parse(path.read_text(encoding="utf-8")))
                   if isinstance(n, ast.Constant) and isinstance(n.value, str)}
        for name in strings & set(relations):
            named.setdefault(name, set()).add(rel)
    assert named, "the core names no relation type: update this test and the docs"
    outside = {n: sorted(p) for n, p in named.items() if n not in library}
    assert outside == {}, outside
