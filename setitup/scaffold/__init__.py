"""``setitup add-relation`` and ``add-family``: a new plugin distribution, ready to install.

The templates (``templates/``) are plain files with ``${placeholders}`` (``string.Template``),
so what a new plugin starts from can be read and diffed. The folder is written whole or not at
all: files go to a temporary sibling that is renamed into place at the end.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from string import Template

from setitup.errors import InvalidInputError
from setitup.hookspecs import PLUGIN_API

ARITIES = ("1", "2", "3", "variable")
_NAME = re.compile(r"^[a-z][a-z0-9_]*$")


@dataclass(frozen=True)
class Scaffold:
    """What was written: the distribution folder and its files, relative to it."""

    directory: Path
    distribution: str
    package: str
    files: list[str]


def _setitup_version() -> str:
    from setitup import __version__

    found = re.match(r"\d+\.\d+", __version__)
    return found.group(0) if found else "0.1"


def _template(kind: str, name: str) -> str:
    return resources.files("setitup.scaffold").joinpath(f"templates/{kind}/{name}").read_text(
        encoding="utf-8")


def _check_name(name: str, what: str) -> None:
    if not _NAME.match(name):
        raise InvalidInputError(f"{what} name {name!r}: use lower-case letters, digits and "
                                "underscores, starting with a letter (e.g. in_front_of)")


def _write_all(target: Path, files: dict[str, str], force: bool) -> list[str]:
    """Write ``files`` into ``target`` all at once: staged in a sibling folder, then moved in,
    so a failure leaves nothing half-written. An existing empty ``target`` (``--dir .`` in a
    new folder) is filled in place; ``force`` replaces a non-empty one's contents, but never
    the folder the user is in or one above it."""
    target = target.expanduser().resolve()
    if target.exists() and not target.is_dir():
        raise InvalidInputError(f"{target} is a file: choose a folder for --dir")
    filled = target.exists() and any(target.iterdir())
    if filled and not force:
        raise InvalidInputError(f"{target} exists and is not empty: choose another --dir, or "
                                "remove it first")
    if filled and Path.cwd().resolve().is_relative_to(target):
        raise InvalidInputError(f"{target} is the folder you are in (or holds it): --force "
                                "will not replace it; choose another --dir")
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
    try:
        for rel, text in files.items():
            path = staging / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
        if not target.exists():
            os.replace(staging, target)
            return sorted(files)
        for old in list(target.iterdir()):  # only with force: the check above
            if old.is_dir() and not old.is_symlink():
                shutil.rmtree(old)
            else:
                old.unlink()
        for entry in staging.iterdir():
            os.replace(entry, target / entry.name)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return sorted(files)


def add_relation(name: str, arity: str, directory: Path | None = None,
                 force: bool = False) -> Scaffold:
    """Write a relation plugin distribution for ``name`` with a working example rule."""
    _check_name(name, "relation")
    if arity not in ARITIES:
        raise InvalidInputError(f"--arity {arity!r}: choose one of {', '.join(ARITIES)}")
    dist = f"setitup-{name.replace('_', '-')}"
    package = f"setitup_{name}"
    target = Path(directory) if directory else Path.cwd() / dist
    values = {
        "name": name, "dist": dist, "package": package, "api": str(PLUGIN_API),
        "class_name": "".join(part.title() for part in name.split("_")),
        "arity": arity, "min_objects": "2",
        "arity_text": {"1": "unary", "2": "binary", "3": "ternary"}.get(arity,
                                                                           "variable arity"),
        "setitup_version": _setitup_version(),
    }
    body = "relation_variable.py" if arity == "variable" else f"relation_{arity}.py"

    def fill(template: str) -> str:
        return Template(_template("relation", template)).substitute(values)

    files = {
        "pyproject.toml": fill("pyproject.toml.tmpl"),
        "README.md": fill("README.md.tmpl"),
        f"{package}/__init__.py": fill("__init__.py.tmpl"),
        f"{package}/relation.py": fill(f"{body}.tmpl"),
        f"{package}/weights/README.md": (
            f"Trained weights of `{name}` go here: `setitup train --relation {name}` writes "
            f"`{name}.safetensors` and `{name}.json`. The wheel includes them "
            "(`[tool.setuptools.package-data]` in pyproject.toml).\n"),
        "tests/test_contract.py": fill("test_contract.py.tmpl"),
    }
    return Scaffold(target, dist, package, _write_all(target, files, force))


FAMILY_FILES = ("pyproject.toml", "README.md", "__init__.py", "params.py", "rules.py",
                "planner.py", "sketch.txt", "catalog.json", "examples.json", "dev.json",
                "default.json", "test_contract.py")


def add_family(name: str, directory: Path | None = None, force: bool = False) -> Scaffold:
    """Write a task-family plugin distribution for ``name``: sketch, catalog, examples, dev
    cases, default request, rules and offline planner, each a working placeholder."""
    _check_name(name, "family")
    short = name.removesuffix("_table").removesuffix("_desk") or name
    dist = f"setitup-{short.replace('_', '-')}"
    package = f"setitup_{short}"
    target = Path(directory) if directory else Path.cwd() / dist
    values = {"name": name, "short": short, "dist": dist, "package": package,
              "api": str(PLUGIN_API), "setitup_version": _setitup_version(),
              "class_name": "".join(part.title() for part in name.split("_"))}
    files = {}
    for file in FAMILY_FILES:
        text = Template(_template("family", f"{file}.tmpl")).substitute(values)
        if file in ("pyproject.toml", "README.md"):
            files[file] = text
        elif file == "test_contract.py":
            files[f"tests/{file}"] = text
        else:
            files[f"{package}/{file}"] = text
    return Scaffold(target, dist, package, _write_all(target, files, force))
