"""Planners are entry-point plugins: the built-ins register like a third party's, a third
party's planner is found, used by ``plan``/``arrange`` and listed, and a broken one is reported."""

from __future__ import annotations

import pytest

from setitup import api
from setitup.errors import InvalidInputError, UnknownNameError
from setitup.registry import load_registry
from tests.test_registry import relation_plugin

PLANNER_PLUGIN = """
from setitup import hookimpl
from setitup.models import Plan, Pose
from setitup.planner import Planner

SETITUP_PLUGIN_API = 1

class AllCentre(Planner):
    name = "all-front"
    description = "every object near the front edge"

    def plan(self, request):
        return Plan(family=request.family.name, planner=self.name,
                    instruction=request.instruction,
                    relations=[["near_front_edge", n] for n in request.scene.names])

class Broken(Planner):
    name = "bad-relations"

    def plan(self, request):
        return Plan(family=request.family.name, planner=self.name,
                    instruction=request.instruction, relations=[["hovering", "fork_1"]])

@hookimpl
def register_planners(register):
    register(AllCentre())
    register(Broken())
"""


def test_the_built_in_planners_come_from_their_own_distribution(registry):
    assert set(registry.planners) >= {"offline", "setitup", "llm-diffusion", "direct-llm",
                                      "e2e-diffusion"}
    for name in registry.planners:
        assert registry.owner("planner", name).distribution == "setitup-planners"
    assert registry.planner("direct-llm").places_objects
    assert registry.planner("setitup").needs_model


def test_a_third_party_planner_is_found_and_used(make_plugin):
    make_plugin("setitup-front", PLANNER_PLUGIN, {"setitup.planners": {"front": "setitup_front"}})
    reg = load_registry()
    assert reg.owner("planner", "all-front").distribution == "setitup-front"
    plan = api.plan("dining", "anything", ["serving_plate_1", "fork_1"], "all-front", registry=reg)
    assert {str(g) for g in plan.relations} == {"near_front_edge(serving_plate_1)",
                                                "near_front_edge(fork_1)"}
    assert plan.scene is not None and plan.compiled is not None


def test_a_planners_relations_are_validated_against_the_registry(make_plugin):
    make_plugin("setitup-front", PLANNER_PLUGIN, {"setitup.planners": {"front": "setitup_front"}})
    reg = load_registry()
    with pytest.raises(InvalidInputError, match="unknown relation 'hovering'"):
        api.plan("dining", "anything", ["serving_plate_1", "fork_1"], "bad-relations", registry=reg)


def test_a_planner_module_in_the_wrong_group_is_reported(make_plugin):
    make_plugin("setitup-lost", relation_plugin(), {"setitup.planners": {"lost": "setitup_lost"}})
    reg = load_registry()
    bad = [p for p in reg.plugins if p.distribution == "setitup-lost"]
    assert "implements no register_planners hook" in bad[0].error
    assert "offline" in reg.planners


def test_an_unknown_planner_lists_the_known_ones():
    with pytest.raises(UnknownNameError, match=r"unknown planner 'magic'.*offline"):
        api.plan("dining", "dinner", ["serving_plate_1"], "magic")


def test_rules_is_an_alias_of_the_offline_planner():
    plan = api.plan("dining", "dinner for one", ["serving_plate_1", "fork_1"], "rules")
    assert plan.planner == "offline" and plan.relations
