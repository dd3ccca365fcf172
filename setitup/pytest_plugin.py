"""pytest fixtures for plugin authors' tests; pytest loads this module wherever setitup is
installed (entry point ``setitup`` in the ``pytest11`` group).

``setitup_registry``
    The registry of setitup's built-in plugins and the distribution under test only (plus the
    installed plugin distributions it depends on, such as the provider of a family's
    ``requires_relations``), loaded strictly: a failure of the distribution under test fails
    the test with the loader's message, while a broken unrelated plugin installed beside it is
    never imported. Loaded once per distribution; a directory's ``conftest.py`` may override
    ``setitup_distribution`` for its tests (a repository of several plugins, as setitup's own).
``setitup_distribution``
    The name of the distribution under test: ``--setitup-distribution NAME`` on the command
    line, else ``setitup_distribution`` in the ini file (``[tool.pytest.ini_options]`` of
    ``pyproject.toml``), else the ``[project] name`` of ``pyproject.toml`` in pytest's rootdir.
``make_setitup_plugin``
    ``make_setitup_plugin(*objects)`` registers relations, families, planners or LLM
    providers as an in-memory plugin distribution (found through entry points and loaded like
    an installed one, for the rest of the test) and returns the registry of the built-ins, the
    distribution under test (``with_distribution=False`` leaves it out) and that plugin.

Fixtures only: no hooks with side effects, no autouse fixture, and setitup itself is imported
only when a fixture is used, so the plugin costs nothing in test runs that do not use it.
"""

from __future__ import annotations

import importlib
import itertools
import re
import sys
import tomllib
import types
from collections.abc import Iterator
from importlib import metadata
from pathlib import Path
from typing import Any

import pytest

OPTION = "--setitup-distribution"
INI = "setitup_distribution"


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("setitup", "setitup plugin authors")
    group.addoption(OPTION, dest="setitup_distribution", default=None, metavar="NAME",
                    help="the setitup plugin distribution under test (fixture "
                         "setitup_registry); default: the setitup_distribution ini option, "
                         "else [project] name in the rootdir's pyproject.toml")
    parser.addini(INI, "the setitup plugin distribution under test (fixture setitup_registry)",
                  default=None)


def distribution_under_test(config: pytest.Config) -> str | None:
    """The command-line option, the ini option or the rootdir's ``pyproject.toml`` name."""
    name = config.getoption("setitup_distribution", default=None) or config.getini(INI)
    if name:
        return str(name).strip()
    pyproject = Path(config.rootpath) / "pyproject.toml"
    try:
        project = tomllib.loads(pyproject.read_text(encoding="utf-8")).get("project", {})
    except (OSError, tomllib.TOMLDecodeError):
        return None
    return project.get("name") if isinstance(project.get("name"), str) else None


@pytest.fixture(scope="session")
def setitup_distribution(pytestconfig: pytest.Config) -> str:
    name = distribution_under_test(pytestconfig)
    if not name:
        pytest.fail(f"setitup: which distribution is under test? Set {INI} = \"my-plugin\" in "
                    f"[tool.pytest.ini_options] or pass {OPTION} NAME (no pyproject.toml with "
                    f"a [project] name in {pytestconfig.rootpath})", pytrace=False)
    return name


def _load(distributions: list[str]) -> Any:
    from setitup.errors import PluginError
    from setitup.registry import load_distributions

    try:
        return load_distributions(distributions, strict=True)
    except PluginError as exc:
        pytest.fail(f"setitup: {exc}", pytrace=False)


_LOADED: dict[str, Any] = {}


@pytest.fixture(scope="module")
def setitup_registry(setitup_distribution: str) -> Any:
    """Loaded once per distribution for the session, looked up per module: a directory's
    ``conftest.py`` may name another distribution (a repository of several plugins)."""
    if setitup_distribution not in _LOADED:
        _LOADED[setitup_distribution] = _load([setitup_distribution])
    return _LOADED[setitup_distribution]


class _Distribution(metadata.Distribution):
    """Metadata of an in-memory plugin distribution: a name and entry points, no files."""

    def __init__(self, name: str, entry_points: dict[str, dict[str, str]]) -> None:
        lines = []
        for group, eps in entry_points.items():
            lines.append(f"[{group}]")
            lines.extend(f"{ep} = {value}" for ep, value in eps.items())
        self._texts = {"METADATA": f"Metadata-Version: 2.1\nName: {name}\nVersion: 0.0.0\n",
                       "entry_points.txt": "\n".join(lines) + "\n"}

    def read_text(self, filename: str) -> str | None:
        return self._texts.get(filename)

    def locate_file(self, path: Any) -> Path:
        return Path(str(path))


class _Finder(metadata.DistributionFinder):
    """Makes the in-memory distributions visible to ``importlib.metadata``."""

    def __init__(self) -> None:
        self.distributions: list[_Distribution] = []

    def find_spec(self, *args: Any, **kwargs: Any) -> None:
        return None

    def find_distributions(self, context: Any = None) -> Iterator[_Distribution]:
        wanted = getattr(context, "name", None)
        for dist in self.distributions:
            if wanted is None or _normal(dist.name) == _normal(wanted):
                yield dist


def _normal(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


_counter = itertools.count(1)


@pytest.fixture
def make_setitup_plugin(request: pytest.FixtureRequest) -> Iterator[Any]:
    finder = _Finder()
    modules: list[str] = []
    sys.meta_path.insert(0, finder)

    def make(*objects: Any, distribution: str | None = None, api: Any = None,
             with_distribution: bool = True) -> Any:
        from setitup.hookspecs import PLUGIN_API, hookimpl
        from setitup.registry import EXTENSION_POINTS

        number = next(_counter)
        distribution = distribution or f"setitup-test-plugin-{number}"
        module = types.ModuleType(f"_setitup_test_plugin_{number}")
        module.SETITUP_PLUGIN_API = PLUGIN_API if api is None else api
        entry_points: dict[str, dict[str, str]] = {}
        for point in EXTENSION_POINTS:
            mine = [obj for obj in objects if isinstance(obj, point.base_class())]
            if not mine:
                continue

            def hook(register, _mine=tuple(mine)):
                for obj in _mine:
                    register(obj)

            hook.__name__ = point.hook
            setattr(module, point.hook, hookimpl(hook))
            entry_points[point.group] = {"test": module.__name__}
        kinds = tuple(point.base_class() for point in EXTENSION_POINTS)
        stray = [obj for obj in objects if not isinstance(obj, kinds)]
        if stray:
            raise TypeError(f"make_setitup_plugin takes Relation, TaskFamily, Planner or "
                            f"LLMProvider instances, not {stray!r}")
        sys.modules[module.__name__] = module
        modules.append(module.__name__)
        finder.distributions.append(_Distribution(distribution, entry_points))
        importlib.invalidate_caches()
        names = [distribution]
        if with_distribution:
            names.append(request.getfixturevalue("setitup_distribution"))
        return _load(names)

    yield make
    sys.meta_path.remove(finder)
    for name in modules:
        sys.modules.pop(name, None)
    importlib.invalidate_caches()
