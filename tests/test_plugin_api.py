"""What a plugin author imports and tests with: ``setitup.plugin``'s errors and contract checks,
and the pytest fixtures of ``setitup.pytest_plugin`` (run here in inner pytest sessions)."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest

from setitup import errors, testing
from setitup.registry import load_distributions

pytest_plugins = ["pytester"]

GOOD_PLUGIN = """
import numpy as np
from setitup.plugin import Arity, Relation, RelationInfo, hookimpl

SETITUP_PLUGIN_API = 1

class Apart(Relation):
    info = RelationInfo(name="apart_probe", arity=Arity.fixed(2), description="far apart")

    def violation(self, sizes, poses, table, mask=None):
        d = np.hypot(*(poses[:, 0, :2] - poses[:, 1, :2]).T)
        return np.maximum(1.0 - d, 0.0)

    def generate(self, n, seed=0, table=None, num_objects=None):
        raise NotImplementedError

@hookimpl
def register_relations(register):
    register(Apart())
"""


def test_the_public_errors_and_checks_are_setitups_own():
    from setitup.plugin import (
        DuplicateNameError,
        InvalidInputError,
        PluginError,
        SetItUpError,
        UnknownNameError,
        check_family,
        check_relation,
    )

    assert SetItUpError is errors.SetItUpError and InvalidInputError is errors.InvalidInputError
    assert (PluginError, DuplicateNameError, UnknownNameError) == (
        errors.PluginError, errors.DuplicateNameError, errors.UnknownNameError)
    assert check_relation is testing.check_relation and check_family is testing.check_family
    import setitup.plugin

    for name in ("SetItUpError", "InvalidInputError", "PluginError", "check_relation"):
        assert name in setitup.plugin.__all__


def test_importing_the_plugin_api_and_the_pytest_plugin_stays_cheap():
    code = ("import sys, setitup.plugin, setitup.pytest_plugin; "
            "print('torch' in sys.modules, 'setitup.registry' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


def test_load_distributions_skips_a_broken_unrelated_plugin(make_plugin):
    make_plugin("setitup-good", GOOD_PLUGIN, {"setitup.relations": {"good": "setitup_good"}})
    make_plugin("setitup-broken", "raise RuntimeError('boom at import')\n",
                {"setitup.relations": {"broken": "setitup_broken"}})
    reg = load_distributions(["setitup_good"])  # spelt as pip would accept it
    assert "apart_probe" in reg.relations and "left_of" in reg.relations
    assert "setitup-broken" not in {p.distribution for p in reg.plugins}
    assert "setitup_broken" not in sys.modules  # never imported
    with pytest.raises(errors.PluginError, match=r"setitup-broken.*boom at import"):
        load_distributions(["setitup-broken"])
    with pytest.raises(errors.PluginError, match="'setitup-nowhere' is not installed"):
        load_distributions(["setitup-nowhere"])


def test_load_distributions_brings_the_plugins_a_distribution_depends_on():
    reg = load_distributions(["setitup-dressing"])
    assert "dressing_table" in reg.families and "sorted" in reg.relations


def _dist_on_disk(pytester, dist: str, module: str, source: str, group: str) -> None:
    root = pytester.mkdir(f"site_{module}")
    (root / f"{module}.py").write_text(textwrap.dedent(source))
    info = root / f"{module}-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[{group}]\nx = {module}\n")
    pytester.syspathinsert(root)


INNER_TESTS = """
import pytest
from setitup.plugin import GeneratedRelation, PluginError, check_relation


def test_the_registry_holds_the_distribution_and_the_builtins(setitup_registry,
                                                              setitup_distribution):
    assert setitup_distribution == "setitup-good"
    assert "apart_probe" in setitup_registry.relations and "left_of" in setitup_registry.relations
    assert "setitup-broken" not in {p.distribution for p in setitup_registry.plugins}
    assert all(p.ok for p in setitup_registry.plugins)


def test_make_setitup_plugin_registers_objects(make_setitup_plugin, setitup_registry):
    relation = type(setitup_registry.relation("apart_probe"))()
    relation.info = relation.info.model_copy(update={"name": "made_probe"})
    reg = make_setitup_plugin(relation)
    assert "made_probe" in reg.relations and "apart_probe" in reg.relations
    assert reg.owner("relation", "made_probe").distribution.startswith("setitup-test-plugin")
    with pytest.raises(TypeError, match="takes Relation"):
        make_setitup_plugin(object())


def test_make_setitup_plugin_reports_a_clash(make_setitup_plugin, setitup_registry):
    clash = type(setitup_registry.relation("apart_probe"))()
    with pytest.raises(pytest.fail.Exception, match="registered by both"):
        make_setitup_plugin(clash)
"""


@pytest.fixture
def inner(pytester, monkeypatch):
    monkeypatch.delenv("PYTEST_DISABLE_PLUGIN_AUTOLOAD", raising=False)
    _dist_on_disk(pytester, "setitup-good", "setitup_good", GOOD_PLUGIN, "setitup.relations")
    _dist_on_disk(pytester, "setitup-broken", "setitup_broken",
                  "raise RuntimeError('boom at import')\n", "setitup.relations")
    return pytester


@pytest.mark.slow  # inner pytest sessions / re-rendering the whole CLI: seconds
def test_the_fixtures_load_the_distribution_under_test_and_ignore_a_broken_one(inner):
    inner.makeini("[pytest]\nsetitup_distribution = setitup-good\n")
    inner.makepyfile(test_inner=INNER_TESTS)
    result = inner.runpytest("-p", "no:cacheprovider")
    result.assert_outcomes(passed=3)


@pytest.mark.slow  # inner pytest sessions / re-rendering the whole CLI: seconds
def test_the_distribution_defaults_to_the_rootdirs_project_and_a_missing_one_fails_clearly(
        inner):
    inner.makepyprojecttoml('[project]\nname = "setitup_good"\nversion = "1.0"\n')
    inner.makepyfile(test_default="""
        def test_it(setitup_registry, setitup_distribution):
            assert setitup_distribution == "setitup_good"
            assert "apart_probe" in setitup_registry.relations
    """)
    inner.runpytest("-p", "no:cacheprovider").assert_outcomes(passed=1)
    result = inner.runpytest("-p", "no:cacheprovider", "--setitup-distribution",
                             "setitup-broken")
    result.assert_outcomes(errors=1)
    result.stdout.fnmatch_lines(["*plugin 'setitup-broken'*failed*boom at import*"])
