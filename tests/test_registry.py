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
    make_plugin("setitup-broken", "raise RuntimeError('boom at import')\n",
                {"setitup.relations": {"broken": "setitup_broken"}})
    reg = load_registry()
    bad = [p for p in reg.plugins if p.distribution == "setitup-broken"]
    assert len(bad) == 1 and "boom at import" in bad[0].error
    assert len(reg.relations) == 24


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


def test_duplicate_relation_names_name_both_packages(make_plugin, monkeypatch):
    make_plugin("setitup-clash", relation_plugin("left_of"),
                {"setitup.relations": {"clash": "setitup_clash"}})
    reg = load_registry()
    record = next(p for p in reg.plugins if p.distribution == "setitup-clash")
    assert "'setitup-relations'" in record.error and "'setitup-clash'" in record.error
    assert reg.owner("relation", "left_of").distribution == "setitup-relations"
    monkeypatch.setenv("SETITUP_STRICT_PLUGINS", "1")
    with pytest.raises(PluginError, match="DuplicateNameError"):
        load_registry()
    assert issubclass(DuplicateNameError, PluginError)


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
