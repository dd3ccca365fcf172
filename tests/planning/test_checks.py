"""The shared plan checker: well-formedness, completeness and contradictions."""

from __future__ import annotations

import pytest

from setitup import api
from setitup.planning.checks import check_plan

OBJECTS = ["serving_plate_1", "fork_1", "knife_1", "glass_1"]


@pytest.fixture(scope="module")
def scene():
    return api.family_objects("dining", OBJECTS)


def kinds(result):
    return [p.kind for p in result.problems]


def test_a_sound_complete_plan_has_no_problems(scene, relations):
    r = check_plan([["near_front_edge", "serving_plate_1"],
                    ["left_of", "fork_1", "serving_plate_1"],
                    ["right_of", "knife_1", "serving_plate_1"],
                    ["right_of", "glass_1", "knife_1"]], scene, relations)
    assert r.ok and len(r.relations) == 4


def test_an_unknown_relation_suggests_the_nearest_names(scene, relations):
    r = check_plan([["left_off", "fork_1", "serving_plate_1"]], scene, relations,
                   require_complete=False)
    assert kinds(r) == ["unknown_relation"] and "did you mean left_of" in r.problems[0].message


def test_wrong_arity_unknown_and_repeated_objects_are_named(scene, relations):
    r = check_plan([["left_of", "fork_1"], ["near_front_edge", "teapot_1"],
                    ["left_of", "fork_1", "fork_1"]], scene, relations, require_complete=False)
    assert kinds(r) == ["wrong_arity", "unknown_object", "duplicate_object"]
    assert "'teapot_1' is not in the object list" in r.problems[1].message


def test_a_unique_category_name_resolves_to_its_object(scene, relations):
    r = check_plan([["left_of", "fork", "serving_plate"]], scene, relations,
                   require_complete=False)
    assert r.ok and str(r.relations[0]) == "left_of(fork_1, serving_plate_1)"


def test_duplicates_and_symmetric_repeats_are_kept_once(scene, relations):
    r = check_plan([["near_front_edge", "fork_1"], ["near_front_edge", "fork_1"],
                    ["horizontally_aligned", "fork_1", "knife_1"],
                    ["horizontally_aligned", "knife_1", "fork_1"]], scene, relations,
                   require_complete=False)
    assert r.ok and len(r.relations) == 2


def test_objects_no_relation_places_make_the_plan_incomplete(scene, relations):
    r = check_plan([["near_front_edge", "serving_plate_1"]], scene, relations)
    assert kinds(r) == ["unplaced_object"]
    assert "fork_1, knife_1, glass_1" in r.problems[0].message
    fixed = check_plan([["near_front_edge", "serving_plate_1"]], scene, relations,
                       fixed=["fork_1", "knife_1", "glass_1"])
    assert fixed.ok


@pytest.mark.parametrize(("items", "named"), [
    ([["near_front_edge", "glass_1"], ["near_back_edge", "glass_1"]],
     {"near_front_edge(glass_1)", "near_back_edge(glass_1)"}),
    ([["left_half", "fork_1"], ["near_right_edge", "fork_1"]],
     {"left_half(fork_1)", "near_right_edge(fork_1)"}),
    ([["left_of", "fork_1", "knife_1"], ["right_of", "fork_1", "knife_1"]],
     {"left_of(fork_1, knife_1)", "right_of(fork_1, knife_1)"}),
    ([["left_of", "fork_1", "knife_1"], ["left_of", "knife_1", "glass_1"],
      ["left_of", "glass_1", "fork_1"]],
     {"left_of(fork_1, knife_1)", "left_of(knife_1, glass_1)", "left_of(glass_1, fork_1)"}),
    ([["on_top_of", "serving_plate_1", "glass_1"]], {"on_top_of(serving_plate_1, glass_1)"}),
    ([["left_half", "fork_1"], ["right_half", "knife_1"], ["right_of", "fork_1", "knife_1"]],
     {"right_of(fork_1, knife_1)"}),
])
def test_contradictions_are_found_and_name_their_relations(scene, relations, items, named):
    r = check_plan(items, scene, relations, require_complete=False)
    found = [p for p in r.problems if p.kind == "contradiction"]
    assert found, f"no contradiction found in {items}"
    assert any(named <= set(p.relations) for p in found)


def test_relations_that_can_hold_together_are_not_called_contradictions(scene, relations):
    r = check_plan([["near_front_edge", "serving_plate_1"], ["central_column", "serving_plate_1"],
                    ["left_of", "fork_1", "serving_plate_1"], ["near_front_edge", "fork_1"],
                    ["on_top_of", "glass_1", "serving_plate_1"], ["left_half", "fork_1"],
                    ["horizontally_aligned", "fork_1", "knife_1"]], scene, relations,
                   require_complete=False)
    assert r.ok, [p.message for p in r.problems]


def test_the_default_requests_of_every_family_pass_the_checker(registry):
    for name in ("dining", "study", "coffee"):
        fam = registry.family(name)
        instruction, objects = fam.default_request()
        plan = api.plan(name, instruction, objects)
        r = check_plan([g.model_dump() for g in plan.relations], plan.scene, registry.relations)
        assert r.ok, (name, [p.message for p in r.problems])
