import pytest

from setitup.errors import DuplicateNameError, PluginError, UnknownNameError
from setitup.registry import load_registry

RELATION_PLUGIN = """
import numpy as np
from setitup import hookimpl
from setitup.models import Arity, RelationInfo
from setitup.relation import Relation, RelationBatch

SETITUP_PLUGIN_API = 1

class Far(Relation):
    info = RelationInfo(name="{name}", arity=Arity.fixed(2), description="far apart")

    def violation(self, sizes, poses, table, mask=None):
        d = np.hypot(*(poses[:, 0, :2] - poses[:, 1, :2]).T)
        return np.maximum(1.0 - d, 0.0)

    def generate(self, n, seed=0, table=None, num_objects=None):
        raise NotImplementedError

@hookimpl
def register_relations(register):
    register(Far())
"""


def relation_plugin(name="far_apart"):
    return RELATION_PLUGIN.replace("{name}", name)


def test_throwaway_distribution_is_discovered_through_its_entry_point(make_plugin):
    make_plugin("setitup-far", relation_plugin(), {"setitup.relations": {"far": "setitup_far"}})
    reg = load_registry()
    assert "far_apart" in reg.relations
    assert "left_of" in reg.relations  # the built-ins load beside it
    record = reg.owner("relation", "far_apart")
    assert (record.distribution, record.version, record.entry_point) == ("setitup-far", "1.0",
                                                                         "far")


def test_plugin_that_raises_on_import_is_reported_and_skipped(make_plugin):
    before = set(load_registry().relations)
    make_plugin("setitup-broken", "raise RuntimeError('boom at import')\n",
                {"setitup.relations": {"broken": "setitup_broken"}})
    reg = load_registry()
    bad = [p for p in reg.plugins if p.distribution == "setitup-broken"]
    assert len(bad) == 1 and "boom at import" in bad[0].error
    assert set(reg.relations) == before and before  # the rest all loaded


def test_strict_mode_turns_a_broken_plugin_into_an_error(make_plugin, monkeypatch):
    make_plugin("setitup-broken", "raise RuntimeError('boom at import')\n",
                {"setitup.relations": {"broken": "setitup_broken"}})
    monkeypatch.setenv("SETITUP_STRICT_PLUGINS", "1")
    with pytest.raises(PluginError, match=r"setitup-broken.*boom at import"):
        load_registry()


def test_plugin_that_raises_while_registering_leaves_nothing_behind(make_plugin):
    source = relation_plugin().replace("    register(Far())",
                                       "    register(Far())\n    raise ValueError('half way')")
    make_plugin("setitup-half", source, {"setitup.relations": {"half": "setitup_half"}})
    reg = load_registry()
    record = next(p for p in reg.plugins if p.distribution == "setitup-half")
    assert "half way" in record.error
    assert "far_apart" not in reg.relations and record.registered == []


def test_a_clash_with_a_builtin_name_is_reported_on_both_and_the_builtin_keeps_it(
        make_plugin, monkeypatch):
    make_plugin("setitup-clash", relation_plugin("left_of"),
                {"setitup.relations": {"clash": "setitup_clash"}})
    reg = load_registry()
    record = next(p for p in reg.plugins if p.distribution == "setitup-clash")
    builtin = reg.owner("relation", "left_of")
    assert builtin.distribution == "setitup-relations"
    assert record.ok and record.registered == []
    assert any("'setitup-relations'" in w and "'setitup-clash'" in w for w in record.warnings)
    assert any("'setitup-clash'" in w for w in builtin.warnings)
    monkeypatch.setenv("SETITUP_STRICT_PLUGINS", "1")
    with pytest.raises(PluginError, match="DuplicateNameError"):
        load_registry()
    assert issubclass(DuplicateNameError, PluginError)


def test_between_third_parties_the_first_distribution_alphabetically_keeps_a_name(make_plugin):
    two = relation_plugin().replace("register(Far())", "register(Far())\n    register(Other())")
    two = two.replace("@hookimpl", "class Other(Far):\n    info = RelationInfo(name='other_far', "
                      "arity=Arity.fixed(2), description='x')\n\n@hookimpl")
    make_plugin("setitup-zed", two, {"setitup.relations": {"zed": "setitup_zed"}})
    make_plugin("setitup-abc", relation_plugin(), {"setitup.relations": {"abc": "setitup_abc"}})
    reg = load_registry()
    abc = next(p for p in reg.plugins if p.distribution == "setitup-abc")
    zed = next(p for p in reg.plugins if p.distribution == "setitup-zed")
    assert reg.owner("relation", "far_apart") is abc
    assert zed.registered == ["other_far"]  # the rest of the later plugin still loads
    assert abc.warnings and zed.warnings and "'setitup-abc' keeps it" in zed.warnings[0]


def test_a_hook_for_a_group_the_module_is_not_listed_in_is_an_error(make_plugin):
    source = relation_plugin() + ("\n@hookimpl\ndef register_task_families(register):\n"
                                  "    pass\n")
    make_plugin("setitup-mixed", source, {"setitup.relations": {"mixed": "setitup_mixed"}})
    record = next(p for p in load_registry().plugins if p.distribution == "setitup-mixed")
    assert "register_task_families" in record.error and "setitup.task_families" in record.error


def test_a_module_listed_in_two_groups_runs_both_hooks(make_plugin):
    source = relation_plugin() + """
from setitup_families.coffee_table import CoffeeTable

class Picnic(CoffeeTable):
    name = "picnic_table"
    aliases = ()

@hookimpl
def register_task_families(register):
    register(Picnic())
"""
    make_plugin("setitup-both", source, {"setitup.relations": {"both": "setitup_both"},
                                         "setitup.task_families": {"both": "setitup_both"}})
    reg = load_registry(strict=True)
    assert "far_apart" in reg.relations and "picnic_table" in reg.families


def test_hooks_are_called_through_pluggy_so_wrappers_run(make_plugin):
    source = relation_plugin() + """
import pluggy

CALLS = []

@hookimpl(wrapper=True)
def register_relations(register):
    CALLS.append("before")
    result = yield
    CALLS.append("after")
    return result
"""
    # Two implementations of one hook in one module: pluggy needs them under distinct names.
    source = source.replace("@hookimpl\ndef register_relations(register):\n    register(Far())",
                            "@hookimpl(specname='register_relations')\n"
                            "def plain(register):\n    register(Far())")
    make_plugin("setitup-wrap", source, {"setitup.relations": {"wrap": "setitup_wrap"}})
    reg = load_registry(strict=True)
    import setitup_wrap

    assert "far_apart" in reg.relations and setitup_wrap.CALLS == ["before", "after"]


def test_a_family_missing_a_required_relation_fails_at_load_naming_the_provider(make_plugin):
    source = """
from setitup.plugin import hookimpl
from setitup_families.coffee_table import CoffeeTable

SETITUP_PLUGIN_API = 1

class Vanity(CoffeeTable):
    name = "vanity_table"
    aliases = ()
    requires_relations = {"sorted_by_hue": "setitup-hues", "left_of": "setitup-relations"}

@hookimpl
def register_task_families(register):
    register(Vanity())
"""
    make_plugin("setitup-vanity", source, {"setitup.task_families": {"v": "setitup_vanity"}})
    reg = load_registry()
    record = next(p for p in reg.plugins if p.distribution == "setitup-vanity")
    assert "vanity_table" not in reg.families
    assert "'sorted_by_hue'" in record.error and "setitup-hues" in record.error
    assert "left_of" not in record.error


def test_plugin_api_ranges_are_accepted_and_a_missing_declaration_is_reported(make_plugin):
    ranged = relation_plugin().replace("SETITUP_PLUGIN_API = 1", "SETITUP_PLUGIN_API = (1, 3)")
    make_plugin("setitup-ranged", ranged, {"setitup.relations": {"r": "setitup_ranged"}})
    bare = relation_plugin("far_b").replace("SETITUP_PLUGIN_API = 1", "")
    make_plugin("setitup-bare", bare, {"setitup.relations": {"b": "setitup_bare"}})
    reg = load_registry()
    assert "far_apart" in reg.relations
    record = next(p for p in reg.plugins if p.distribution == "setitup-bare")
    assert "no SETITUP_PLUGIN_API" in record.error and "far_b" not in reg.relations


def test_unknown_hook_names_are_rejected(make_plugin):
    source = relation_plugin() + "\n@hookimpl\ndef register_relationz(register):\n    pass\n"
    make_plugin("setitup-typo", source, {"setitup.relations": {"typo": "setitup_typo"}})
    reg = load_registry()
    record = next(p for p in reg.plugins if p.distribution == "setitup-typo")
    assert "register_relationz" in record.error
    assert "far_apart" not in reg.relations


def test_incompatible_plugin_api_is_reported_not_loaded(make_plugin):
    source = relation_plugin().replace("SETITUP_PLUGIN_API = 1", "SETITUP_PLUGIN_API = 99")
    make_plugin("setitup-future", source, {"setitup.relations": {"future": "setitup_future"}})
    reg = load_registry()
    record = next(p for p in reg.plugins if p.distribution == "setitup-future")
    assert "plugin API 99" in record.error
    assert "far_apart" not in reg.relations


def test_registering_the_wrong_type_is_an_error(make_plugin):
    source = ("from setitup import hookimpl\nSETITUP_PLUGIN_API = 1\n"
              "@hookimpl\ndef register_relations(register):\n    register('left_of')\n")
    make_plugin("setitup-wrong", source, {"setitup.relations": {"wrong": "setitup_wrong"}})
    record = next(p for p in load_registry().plugins if p.distribution == "setitup-wrong")
    assert "not a setitup.relation.Relation instance" in record.error


def test_load_plugins_variable_limits_third_party_distributions(make_plugin, monkeypatch):
    make_plugin("setitup-far", relation_plugin(), {"setitup.relations": {"far": "setitup_far"}})
    monkeypatch.setenv("SETITUP_LOAD_PLUGINS", "")
    reg = load_registry()
    assert "far_apart" not in reg.relations and "left_of" in reg.relations
    monkeypatch.setenv("SETITUP_LOAD_PLUGINS", "setitup-far, other")
    assert "far_apart" in load_registry().relations


def test_load_plugins_warns_about_names_no_distribution_has(make_plugin, monkeypatch):
    make_plugin("setitup-far", relation_plugin(), {"setitup.relations": {"far": "setitup_far"}})
    monkeypatch.setenv("SETITUP_LOAD_PLUGINS", "setitup-fra")
    reg = load_registry()
    assert "far_apart" not in reg.relations
    assert any("'setitup-fra'" in w and "'setitup-far'" in w for w in reg.warnings)


def test_families_resolve_aliases_and_unknown_names_list_the_known(registry):
    assert registry.family("dining").name == "dining_table"
    with pytest.raises(UnknownNameError, match="known task families: coffee_table"):
        registry.family("picnic")
    with pytest.raises(UnknownNameError, match="left_of"):
        registry.relation("leftof")


def test_builtin_plugins_are_registered_through_entry_points(registry):
    dists = {p.distribution for p in registry.plugins}
    assert {"setitup-relations", "setitup-families", "setitup-providers"} <= dists
    assert all(p.ok for p in registry.plugins if p.distribution.startswith("setitup-"))


def test_plugin_discovery_does_not_import_torch_or_pybullet():
    import subprocess
    import sys

    code = ("import sys; from setitup.registry import get_registry; get_registry(); "
            "print('torch' in sys.modules, 'pybullet' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


def test_a_planner_alias_resolves_in_the_registry_as_in_plan(registry):
    """``Registry.planner("rules")`` raised while ``api.plan`` accepted it: one place now."""
    assert registry.planner("rules") is registry.planner("offline")
    from setitup import api

    plan = api.plan("dining", "dinner for one", ["serving_plate_1", "fork_1"], "rules")
    assert plan.planner == "offline"
