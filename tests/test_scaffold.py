"""``setitup add-relation`` / ``add-family``: what they write works as a third party's plugin.

The end-to-end test runs the whole author's flow in a fresh virtual environment (one that sees
this environment's packages, so nothing is downloaded): scaffold, install, strict plugin
check, train briefly, ground a graph that uses the new relation, build the wheel and find the
weights inside it.
"""

from __future__ import annotations

import json
import site
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import pytest
from typer.testing import CliRunner

from setitup import scaffold
from setitup.errors import InvalidInputError
from setitup_cli.app import app

runner = CliRunner()


@pytest.fixture
def fresh_env(tmp_path):
    """A new venv whose interpreter also sees this environment's site-packages."""
    root = tmp_path / "env"
    venv.EnvBuilder(with_pip=False).create(root)
    python = root / "bin" / "python"
    own_site = subprocess.run([str(python), "-c", "import site; print(site.getsitepackages()[0])"],
                              capture_output=True, text=True, check=True).stdout.strip()
    parent = site.getsitepackages()[0]
    Path(own_site, "_setitup_parent.pth").write_text(f"import site; site.addsitedir({parent!r})\n")
    return python


def _run(python: Path, *args: str, cwd: Path, env_extra: dict | None = None, timeout=300):
    import os

    env = {**os.environ, **(env_extra or {})}
    env.pop("SETITUP_LOAD_PLUGINS", None)
    result = subprocess.run([str(python), *args], cwd=cwd, capture_output=True, text=True,
                            timeout=timeout, env=env)
    tail = f"{result.stdout[-2000:]}\n{result.stderr[-3000:]}"
    assert result.returncode == 0, f"{args} failed:\n{tail}"
    return result


SETITUP = ["-c", "from setitup_cli.app import main; main()"]


def _install_broken_plugin(python: Path, root: Path) -> Path:
    """A plugin distribution that raises on import, on ``python``'s path; returns the .pth
    file that puts it there."""
    root.mkdir()
    (root / "setitup_broken.py").write_text("raise RuntimeError('boom at import')\n")
    info = root / "setitup_broken-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: setitup-broken\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[setitup.relations]\nbroken = setitup_broken\n")
    own_site = subprocess.run([str(python), "-c", "import site; print(site.getsitepackages()[0])"],
                              capture_output=True, text=True, check=True).stdout.strip()
    pth = Path(own_site, "_setitup_broken.pth")
    pth.write_text(f"{root}\n")
    return pth

GROUND = """
import json
from setitup.registry import load_registry
from setitup import api
from setitup.models import GroundRelation, Scene

reg = load_registry(strict=True)
scene = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
    {"name": "a", "size": [0.3, 0.3]}, {"name": "b", "size": [0.2, 0.4]},
    {"name": "c", "size": [0.25, 0.25]}]})
rels = [GroundRelation(relation="row_of_three", objects=["a", "b", "c"])]
arr = api.ground(scene, rels, seed=0, candidates=4, registry=reg)
print(json.dumps({"satisfied": [r.holds for r in arr.layout.report.relations],
                  "used": reg.relation("row_of_three").weights_status()["directory"]}))
"""


@pytest.mark.slow
def test_the_whole_relation_authoring_flow_in_a_fresh_environment(tmp_path, fresh_env):
    made = scaffold.add_relation("row_of_three", "variable", tmp_path / "setitup-row")
    src = made.directory
    assert (src / "setitup_row_of_three" / "weights").is_dir()
    assert _setitup_imports(src / "tests" / "test_contract.py") == {"setitup.plugin"}
    _run(fresh_env, "-m", "pip", "install", "-q", "--no-deps", "--no-build-isolation", "-e",
         str(src), cwd=tmp_path)
    listed = _run(fresh_env, *SETITUP, "plugins", "--json", cwd=tmp_path,
                  env_extra={"SETITUP_STRICT_PLUGINS": "1"})
    records = json.loads(listed.stdout)["plugins"]
    mine = [r for r in records if r["distribution"] == "setitup-row-of-three"]
    assert mine and mine[0]["registered"] == ["row_of_three"] and mine[0]["error"] is None
    # The plugin's own tests load only it and the built-ins: a broken plugin installed beside
    # it does not fail them (it would fail strict `setitup plugins`, so it is removed after).
    broken = _install_broken_plugin(fresh_env, tmp_path / "broken")
    seen = _run(fresh_env, "-c", "from setitup.registry import load_registry; print([p.error "
                "for p in load_registry().plugins if p.distribution == 'setitup-broken'])",
                cwd=tmp_path)
    assert "boom at import" in seen.stdout
    _run(fresh_env, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests", cwd=src)
    broken.unlink()
    _run(fresh_env, *SETITUP, "train", "--relation", "row_of_three", "--samples", "1500",
         "--steps", "150", cwd=tmp_path)
    weights = src / "setitup_row_of_three" / "weights"
    assert (weights / "row_of_three.safetensors").exists()
    meta = json.loads((weights / "row_of_three.json").read_text())
    assert meta["distribution"] == "setitup-row-of-three" and meta["training"]["trained_at"]
    shown = _run(fresh_env, *SETITUP, "relations", "show", "row_of_three", "--json",
                 cwd=tmp_path)
    assert json.loads(shown.stdout)["weights"]["trained"] is True
    grounded = json.loads(_run(fresh_env, "-c", GROUND, cwd=tmp_path).stdout)
    assert grounded["satisfied"] == [True] and Path(grounded["used"]) == weights
    _run(fresh_env, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "-w",
         str(tmp_path / "dist"), str(src), cwd=tmp_path)
    wheel = next((tmp_path / "dist").glob("setitup_row_of_three-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    assert "setitup_row_of_three/weights/row_of_three.safetensors" in names
    assert "setitup_row_of_three/weights/row_of_three.json" in names


@pytest.mark.slow
@pytest.mark.parametrize("arity", ["1", "2", "3", "variable"])
def test_each_arity_scaffold_keeps_the_relation_contract(tmp_path, arity):
    """The example rule and generator of every arity pass setitup.testing as written."""
    import importlib.util

    from setitup.testing import (
        check_generator_is_deterministic,
        check_generator_satisfies_classifier,
        check_objects_on_table,
        check_scales_with_table,
    )

    made = scaffold.add_relation("probe", arity, tmp_path / "p")
    module_path = made.directory / made.package / "relation.py"
    spec = importlib.util.spec_from_file_location(f"probe_{arity}", module_path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    relation = module.Probe()
    expected = {"1": 1, "2": 2, "3": 3}.get(arity)
    assert relation.info.arity.is_fixed == (expected is not None)
    check_generator_satisfies_classifier(relation)
    check_generator_is_deterministic(relation)
    check_objects_on_table(relation)
    check_scales_with_table(relation)


def _setitup_imports(path: Path) -> set[str]:
    """The setitup modules a file imports (``import x`` and ``from x import y``)."""
    import ast

    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        names = ([node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 else
                 [a.name for a in node.names] if isinstance(node, ast.Import) else [])
        found.update(n for n in names if n and n.split(".")[0] == "setitup")
    return found


@pytest.mark.parametrize("kind", ["1", "2", "3", "variable", "family"])
def test_the_generated_tests_use_only_the_public_plugin_api_and_the_fixtures(tmp_path, kind):
    """A plugin's tests import ``setitup.plugin`` alone and load through ``setitup_registry``
    (its own distribution and the built-ins), not ``setitup.registry``."""
    made = (scaffold.add_family("bedside_table", tmp_path / "f") if kind == "family" else
            scaffold.add_relation("probe", kind, tmp_path / "r"))
    tests = list((made.directory / "tests").glob("*.py"))
    assert tests
    for path in tests:
        assert _setitup_imports(path) == {"setitup.plugin"}, path.name
        assert "setitup_registry" in path.read_text()
    pyproject = (made.directory / "pyproject.toml").read_text()
    assert f'setitup_distribution = "{made.distribution}"' in pyproject


def test_the_scaffold_declares_weights_as_package_data_and_the_entry_point(tmp_path):
    made = scaffold.add_relation("in_front_of", "2", tmp_path / "x")
    text = (made.directory / "pyproject.toml").read_text()
    assert '[project.entry-points."setitup.relations"]' in text
    assert 'in_front_of = "setitup_in_front_of"' in text
    assert 'setitup_in_front_of = ["weights/*"]' in text
    assert "setitup train --relation in_front_of" in (made.directory / "README.md").read_text()


def test_scaffolding_refuses_a_non_empty_folder_and_bad_names(tmp_path):
    target = tmp_path / "taken"
    target.mkdir()
    (target / "keep.txt").write_text("mine")
    with pytest.raises(InvalidInputError, match="not empty"):
        scaffold.add_relation("fine_name", "2", target)
    assert (target / "keep.txt").read_text() == "mine"
    with pytest.raises(InvalidInputError, match="lower-case"):
        scaffold.add_relation("Bad-Name", "2", tmp_path / "y")
    result = runner.invoke(app, ["add-relation", "ok_name", "--arity", "7", "--dir",
                                 str(tmp_path / "z")])
    assert result.exit_code == 2 and "choose one of 1, 2, 3, variable" in result.stderr
    assert not (tmp_path / "z").exists()  # nothing half-written


def test_dir_dot_in_an_empty_folder_fills_it_in_place(tmp_path, monkeypatch):
    here = tmp_path / "new-plugin"
    here.mkdir()
    monkeypatch.chdir(here)
    result = runner.invoke(app, ["add-relation", "far_apart", "--arity", "2", "--dir", "."])
    assert result.exit_code == 0, result.stderr
    assert (here / "pyproject.toml").exists() and here.is_dir()
    assert [p.name for p in tmp_path.iterdir()] == ["new-plugin"]  # no staging left behind


def test_force_never_replaces_the_folder_the_user_is_in(tmp_path, monkeypatch):
    here = tmp_path / "work"
    here.mkdir()
    (here / "mine.txt").write_text("keep")
    monkeypatch.chdir(here)
    result = runner.invoke(app, ["add-relation", "far_apart", "--arity", "2", "--dir", ".",
                                 "--force"])
    assert result.exit_code == 2 and "the folder you are in" in result.stderr
    assert (here / "mine.txt").read_text() == "keep"
    elsewhere = tmp_path / "old"
    elsewhere.mkdir()
    (elsewhere / "stale.txt").write_text("x")
    made = scaffold.add_relation("far_apart", "2", elsewhere, force=True)
    assert not (elsewhere / "stale.txt").exists() and (made.directory / "README.md").exists()


def test_the_family_scaffold_loads_plans_and_passes_its_contract(tmp_path, make_plugin):
    """The scaffolded family, imported as an installed plugin, keeps the family contract."""
    from setitup.registry import load_registry
    from setitup.testing import check_family

    made = scaffold.add_family("bedside_table", tmp_path / "fam")
    pkg = made.directory / made.package
    assert (pkg / "sketch.txt").read_text().startswith("def bedside_table_layout(")
    sys.path.insert(0, str(made.directory))
    try:
        make_plugin("setitup-bedside", "from setitup_bedside import *\n"
                    "from setitup_bedside import register_task_families, SETITUP_PLUGIN_API\n",
                    {"setitup.task_families": {"bedside_table": "setitup_bedside_shim"}},
                    module="setitup_bedside_shim")
        reg = load_registry(strict=True)
        family = reg.family("bedside")
        check_family(family, reg)
        plan = family.rule_plan("I'm left-handed.", family.objects(["brush", "tray"]))
        assert any(g.relation == "left_half" and g.objects == ["brush"] for g in plan.relations)
    finally:
        sys.path.remove(str(made.directory))
        for name in [m for m in sys.modules if m.startswith("setitup_bedside")]:
            del sys.modules[name]
