import math

import pytest
from pydantic import ValidationError

from setitup.errors import InvalidInputError
from setitup.io import validate
from setitup.models import Arity, Example, GroundRelation, Plan, Pose, Scene


def scene(**over):
    data = {"table": {"length": 3.0, "depth": 2.0},
            "objects": [{"name": "fork_1", "size": [0.09, 0.44], "pose": [1.0, 0.3, 0.0]},
                        {"name": "plate_1", "size": [0.36, 0.36], "pose": [1.3, 0.3, 0.0]}]}
    data.update(over)
    return data


def test_scene_round_trips_through_json():
    s = Scene.model_validate(scene())
    again = Scene.model_validate_json(s.model_dump_json())
    assert again == s
    assert s.model_dump()["objects"][0]["pose"] == [1.0, 0.3, 0.0]
    assert s.objects[0].category == "fork"


def test_json_schema_is_exported():
    schema = Scene.model_json_schema()
    assert "objects" in schema["properties"]
    assert GroundRelation.model_json_schema()


def test_extra_keys_are_ignored():
    data = scene()
    data["objects"][0]["source_name"] = "fork"
    assert Scene.model_validate(data).objects[0].name == "fork_1"


def test_duplicate_names_are_rejected_with_the_name():
    data = scene()
    data["objects"][1]["name"] = "fork_1"
    with pytest.raises(ValidationError, match="duplicate object name 'fork_1'"):
        Scene.model_validate(data)


@pytest.mark.parametrize("size", [[0.0, 0.4], [-0.1, 0.4]])
def test_non_positive_sizes_name_the_field(size):
    data = scene()
    data["objects"][0]["size"] = size
    with pytest.raises(InvalidInputError, match=r"objects\[0\]\.size\[0\].*greater than 0"):
        validate(Scene, data, "scene.json")


def test_object_larger_than_table_is_rejected():
    data = scene()
    data["objects"][0]["size"] = [3.5, 0.4]
    with pytest.raises(ValidationError, match=r"'fork_1' of size 3.5x0.4 is larger than"):
        Scene.model_validate(data)


def test_rotated_fit_is_accepted():
    data = scene()
    data["objects"][0]["size"] = [0.4, 2.5]  # deeper than the 2.0 table: fits turned a quarter
    accepted = Scene.model_validate(data)
    assert list(accepted.objects[0].size) == [0.4, 2.5]
    data["objects"][0]["size"] = [3.2, 2.5]  # fits neither way
    with pytest.raises(ValidationError, match="larger than"):
        Scene.model_validate(data)


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_nan_or_infinite_poses_are_rejected(bad):
    data = scene()
    data["objects"][0]["pose"] = [bad, 0.3, 0.0]
    with pytest.raises(InvalidInputError, match=r"objects\[0\]\.pose\.x.*finite"):
        validate(Scene, data, "scene.json")


def test_plan_names_an_unknown_object_in_a_ground_relation():
    s = Scene.model_validate(scene())
    with pytest.raises(ValidationError, match="unknown object 'knife_1'"):
        Plan(family="f", planner="p", instruction="i", scene=s,
             relations=[["left_of", "fork_1", "knife_1"]])


def test_plan_with_poses_needs_every_object_and_no_other():
    s = Scene.model_validate(scene())
    names = s.names
    full = {n: [1.0, 1.0, 0.0] for n in names}
    plan = Plan(family="f", planner="p", instruction="i", scene=s, poses=full)
    assert plan.places_directly and plan.posed_scene().is_posed
    with pytest.raises(ValidationError, match="missing"):
        Plan(family="f", planner="p", instruction="i", scene=s, poses={names[0]: [1, 1, 0]})
    with pytest.raises(ValidationError, match="unknown objects"):
        Plan(family="f", planner="p", instruction="i", scene=s, poses={**full, "ghost": [1, 1]})


def test_ground_relation_reads_and_writes_lists():
    g = GroundRelation.model_validate(["left_of", "fork_1", "plate_1"])
    assert g.relation == "left_of" and g.objects == ["fork_1", "plate_1"]
    assert g.model_dump() == ["left_of", "fork_1", "plate_1"]
    with pytest.raises(ValidationError):
        GroundRelation.model_validate(["left_of"])


def test_pose_accepts_two_or_three_numbers():
    assert Pose.model_validate([1, 2]).theta == 0.0
    with pytest.raises(ValidationError):
        Pose.model_validate([1, 2, 3, 4])


def test_arity_bounds():
    assert Arity.fixed(2).accepts(2) and not Arity.fixed(2).accepts(3)
    assert Arity.variable(3).accepts(100)
    with pytest.raises(ValidationError):
        Arity(min=4, max=3)


def test_example_needs_poses():
    data = scene()
    del data["objects"][0]["pose"]
    with pytest.raises(ValidationError, match="must all have poses"):
        Example(instruction="set the table", scene=data)


def test_a_copied_plan_with_other_relations_carries_no_stale_graph():
    """``model_copy(update=...)`` keeps private attributes: the relaxed plan that
    ``arrangement`` builds carried the factor graph of the relations it dropped."""
    from setitup import api

    plan = api.plan("dining", "dinner for one", ["serving_plate_1", "fork_1", "knife_1"])
    assert plan.compiled is not None and plan.compiled.relations == plan.relations
    relaxed = plan.model_copy(update={"relations": plan.relations[:-1]})
    assert relaxed.compiled is None
    assert plan.model_copy().compiled is plan.compiled  # the same content: still its graph


def test_a_catalog_names_a_roles_objects_in_natural_or_scene_order():
    from setitup.family import Catalog

    catalog = Catalog.model_validate({"entries": [
        {"category": "fork", "size": [0.05, 0.2], "height": 0.02, "role": "cutlery"},
        {"category": "plate", "size": [0.3, 0.3], "height": 0.03, "role": "dish"}]})
    scene = Scene.model_validate({"objects": [
        {"name": n, "category": n.split("_")[0], "size": [0.05, 0.2]}
        for n in ("fork_10", "plate_1", "fork_2")]})
    assert catalog.names_of(scene, "cutlery") == ["fork_2", "fork_10"]
    assert catalog.names_of(scene, "cutlery", scene_order=True) == ["fork_10", "fork_2"]
    assert catalog.names_of(scene, "cutlery", "dish") == ["fork_2", "fork_10", "plate_1"]
