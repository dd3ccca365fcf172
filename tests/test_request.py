"""The request model (``setitup.request``): what it accepts, and one line naming the field
for what it does not."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from setitup.calls import combine
from setitup.errors import InvalidInputError
from setitup.request import (
    WISH_KINDS,
    ExplicitRelation,
    Request,
    Wish,
    check,
    parse_relation,
)

NAMES = ["serving_plate_1", "fork_1", "knife_1", "glass_1", "seasoning_1"]


def _error(data: dict) -> str:
    with pytest.raises(ValidationError) as caught:
        Request.model_validate(data)
    return str(caught.value)


def test_a_wish_kind_that_does_not_exist_is_named_with_the_kinds_there_are():
    message = _error({"wishes": [{"kind": "levitate", "objects": ["glass_1"]}]})
    assert "no wish kind 'levitate'" in message and "corner" in message


def test_a_parameter_out_of_range_or_unknown_or_of_a_wrong_value_is_named():
    assert "out of range 1..12" in _error(
        {"wishes": [{"kind": "clock", "objects": ["glass_1"], "targets": ["serving_plate_1"],
                     "parameters": {"hour": 13}}]})
    assert "parameter 'colour'" in _error(
        {"wishes": [{"kind": "half", "objects": ["glass_1"], "parameters": {"colour": "red"}}]})
    assert "'up' is not one of" in _error(
        {"wishes": [{"kind": "half", "objects": ["glass_1"], "parameters": {"half": "up"}}]})


def test_every_wish_kind_takes_its_own_parameters_and_a_wish_without_words_is_described():
    for kind, spec in WISH_KINDS.items():
        assert spec.description
        wish = Wish(kind=kind, objects=["glass_1"])
        assert wish.text.startswith("glass_1: " + kind)


def test_people_must_agree_with_each_other():
    assert "named twice" in _error({"people": [{"name": "Sam"}, {"name": "Sam"}]})
    assert "more than one speaker" in _error(
        {"people": [{"name": "a", "speaker": True}, {"name": "b", "speaker": True}]})
    assert "who is not among the people" in _error(
        {"people": [{"name": "Sam", "beside": "Ana"}]})
    assert "needs split" in _error({"seating": "split"})


@pytest.mark.parametrize("text, fields", [
    ("left_of(fork_1, serving_plate_1)", {"relation": "left_of",
                                          "objects": ["fork_1", "serving_plate_1"]}),
    (" away_from( glass_1 ,seasoning_1, 0.4 ) ", {"relation": "away_from",
                                                 "objects": ["glass_1", "seasoning_1"],
                                                 "value": 0.4}),
])
def test_an_explicit_relation_is_read_from_its_text(text, fields):
    assert parse_relation(text) == fields
    assert ExplicitRelation.model_validate(text).model_dump(exclude_none=True) == fields


@pytest.mark.parametrize("text", ["left_of fork_1", "left_of()", "left_of(a,,b)", "(a, b)",
                                  "left_of(0.4)"])
def test_a_malformed_relation_says_what_is_wrong(text):
    with pytest.raises(ValueError):
        parse_relation(text)


def test_check_names_an_unknown_object_or_person_with_its_field(registry):
    request = Request.model_validate({"people": [{"name": "Sam"}], "wishes": [
        {"kind": "half", "objects": ["glass_1"], "parameters": {"half": "left"}},
        {"kind": "next", "objects": ["glas_1"], "targets": ["fork_1"]}]})
    with pytest.raises(InvalidInputError, match=r"wishes\[1\]\.objects\[0\]: no object "
                       r"'glas_1' in the scene"):
        check(request, NAMES, registry.relations)
    request = Request.model_validate({"people": [{"name": "Sam"}], "wishes": [
        {"kind": "reach", "objects": ["glass_1"], "people": ["Ana"]}]})
    with pytest.raises(InvalidInputError, match=r"wishes\[0\]\.people\[0\]: no person 'Ana'"):
        check(request, NAMES, registry.relations)
    request = Request.model_validate({"wishes": [{"kind": "between", "objects": ["glass_1"],
                                                  "targets": ["fork_1"]}]})
    with pytest.raises(InvalidInputError, match=r"needs 2 target"):
        check(request, NAMES, registry.relations)


@pytest.mark.parametrize("text, message", [
    ("leftof(fork_1, knife_1)", "no relation 'leftof' (did you mean left_of"),
    ("left_of(fork_1)", "left_of is binary: it takes 2 object(s), got 1"),
    ("left_of(fork_1, spoon_9)", "no object 'spoon_9' in the scene"),
    ("left_of(fork_1, knife_1, 0.3)", "left_of takes no value"),
    ("away_from(fork_1, knife_1, 4)", "value 4 is out of range 0..3"),
    ("left_of(fork_1, fork_1)", "an object appears twice"),
])
def test_check_names_a_relation_the_registry_does_not_take(registry, text, message):
    request = combine(None, [text])
    with pytest.raises(InvalidInputError) as caught:
        check(request, NAMES, registry.relations)
    assert str(caught.value).startswith(f"--relation {ExplicitRelation.model_validate(text)}")
    assert message in str(caught.value) and "\n" not in str(caught.value)


def test_a_request_that_says_nothing_is_empty_and_a_bad_one_names_the_field():
    assert Request().is_empty() and not Request(seating="across").is_empty()
    assert combine(None, []) is None
    with pytest.raises(InvalidInputError, match=r"^request: wishes\.0\.kind|request: wishes"):
        combine({"wishes": [{"kind": 3, "objects": ["a"]}]})
