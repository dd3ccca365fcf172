"""Model answers are read as data: the forms models actually write parse, nothing else does."""

from __future__ import annotations

import pytest

from setitup.errors import InvalidInputError
from setitup.llm.parse import MAX_DEPTH, parse_poses, parse_relations, relation_lists


def test_the_last_list_in_prose_and_code_fences_is_the_answer():
    text = ('Draft: [["left_of", "a", "b"]]\nFinal:\n```json\n[["right_of", "a", "b"],\n'
            ' ["near_front_edge", "a"]]\n```\nDone.')
    assert parse_relations(text) == [["right_of", "a", "b"], ["near_front_edge", "a"]]


def test_single_quotes_tuples_bare_names_and_trailing_commas_are_accepted():
    text = "[('left_of', fork_1, 'plate_1',), [\"near_front_edge\", 'plate_1'],]"
    assert parse_relations(text) == [["left_of", "fork_1", "plate_1"],
                                     ["near_front_edge", "plate_1"]]


def test_a_json_object_with_a_relations_field_parses():
    text = '{"intended_arrangement": "x", "relations": [["centered_table", "vase"]], "ok": 1}'
    assert parse_relations(text) == [["centered_table", "vase"]]


def test_relation_calls_of_known_relations_are_a_fallback():
    text = "I propose left_of(fork_1, plate_1) and near_front_edge('plate_1'); print(x)"
    assert parse_relations(text, ["left_of", "near_front_edge"]) == [
        ["left_of", "fork_1", "plate_1"], ["near_front_edge", "plate_1"]]


def test_an_answer_without_a_list_is_an_error_quoting_its_start():
    with pytest.raises(InvalidInputError, match=r"holds no relation list.*The plate goes"):
        parse_relations("The plate goes in front.")


def test_lists_that_are_not_relation_lists_are_ignored():
    assert relation_lists("[1, 2] [[\"a\"]] [[\"left_of\", 3]]") == []


def test_deep_nesting_does_not_recurse_without_bound():
    deep = "[" * 5000 + "]" * 5000
    assert relation_lists(deep) == []
    assert MAX_DEPTH < 100


def test_poses_from_a_python_dict_json_and_lines():
    text = ("{'plate_1': [1.5, 0.35, 0.0], \"fork_1\": [1.1, 0.3]}\n"
            "knife_1: (1.9, 0.3, 1.57)\nplate_1: [1.4, 0.3, 0]")
    poses = parse_poses(text)
    assert poses["plate_1"] == (1.4, 0.3, 0.0)
    assert poses["fork_1"] == (1.1, 0.3, 0.0)
    assert poses["knife_1"] == pytest.approx((1.9, 0.3, 1.57))
