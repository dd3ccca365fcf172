"""The Python API takes what its users write: relations as lists, as plans write them."""

from __future__ import annotations

import pytest

from setitup import api
from setitup.errors import InvalidInputError
from setitup.models import GroundRelation, Scene

SCENE = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
    {"name": "a", "size": [0.3, 0.3]}, {"name": "b", "size": [0.2, 0.4]}]})


def test_ground_accepts_relations_as_lists_and_as_ground_relations():
    as_lists = api.ground(SCENE, [["left_of", "a", "b"]], candidates=2)
    as_models = api.ground(SCENE, [GroundRelation(relation="left_of", objects=["a", "b"])],
                           candidates=2)
    assert as_lists.layout.relations == as_models.layout.relations
    assert as_lists.layout.report.relations[0].holds


@pytest.mark.parametrize(("relations", "message"), [
    ([["left_of"]], r"relations\[0\]: .*\[relation, object, \.\.\.\]"),
    ([["left_of", "a", 3]], r"relations\[0\]"),
    ("left_of(a, b)", "a list of ground relations"),
    (GroundRelation(relation="left_of", objects=["a", "b"]), "a list of ground relations"),
])
def test_ground_names_a_bad_relation_in_one_line(relations, message):
    with pytest.raises(InvalidInputError, match=message):
        api.ground(SCENE, relations, candidates=2)
