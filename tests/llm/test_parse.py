"""Model answers are read as data: the forms models actually write parse, nothing else does."""

from __future__ import annotations

import functools
import random
import time

import pytest

from setitup.errors import InvalidInputError
from setitup.llm import parse
from setitup.llm.parse import (
    MAX_DEPTH,
    parse_poses,
    parse_relations,
    relation_calls,
    relation_lists,
)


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


def test_non_finite_pose_numbers_are_skipped():
    poses = parse_poses('{"plate_1": [1e999, 0.3, 0], "fork_1": [1.0, -1e999], '
                        '"knife_1": [1.9, 0.3, 0.0]}')
    assert list(poses) == ["knife_1"]


def test_relation_calls_and_poses_read_names_with_hyphens_and_quotes():
    assert relation_calls("left_of('cup-1', \"plate_1\")", ["left_of"]) == [
        ["left_of", "cup-1", "plate_1"]]
    assert parse_poses("'cup-1' = (0.5, 0.5)") == {"cup-1": (0.5, 0.5, 0.0)}


def test_a_list_broken_by_a_stray_token_is_skipped_and_a_later_one_found():
    text = '[["left_of", "a", "b"] oops ["x"]] then [["right_of", "a", "b"]]'
    assert relation_lists(text) == [[["right_of", "a", "b"]]]
    assert relation_lists('[["left_of", "a" "b"]]') == []  # a missing comma


@functools.cache
def _adversarial(size: int) -> dict[str, str]:
    """Inputs that made the old backtracking readers slow, and others of the same family."""
    rng = random.Random(0)
    return {
        "spaces after a call": "left_of(" + " " * size,
        "a long identifier": "a" * size,
        "an identifier then a colon": "x" * size + ":",
        "open brackets": "[" * size,
        "nested pairs": "[[" * (size // 2),
        "unbalanced": "[(" * (size // 2),
        "an unclosed flat list": "[" + "a," * (size // 2),
        "an unclosed string": "['" + "a" * size,
        "alternating quotes": "'\"" * (size // 2),
        "terminal escapes": "\x1b[2J[" * (size // 5),
        "repeated open calls": "left_of(a, " * (size // 11),
        "repeated pose heads": "a: [1e999, " * (size // 11),
        "repeated relation items": '[["left_of", "a", "b"], ' * (size // 24),
        "long quoted pose names": ('"' + "n" * 5000 + '": [1, ') * (size // 5008),
        "random punctuation": "".join(rng.choices("[](),:='\"ab1 .e-\n\x1b", k=size)),
    }


@pytest.mark.parametrize("name", list(_adversarial(10)))
def test_a_megabyte_of_adversarial_text_parses_in_well_under_a_second(name):
    """A backtracking reader takes minutes on these; the linear ones take milliseconds. The
    best of three runs under half a second holds on a loaded machine (two cores, four busy
    processes) and still fails any reader that is worse than linear."""
    text = _adversarial(1_000_000)[name]
    for reader in (relation_lists, lambda t: relation_calls(t, ["left_of"]), parse_poses):
        best = float("inf")
        for _ in range(3):
            started = time.perf_counter()
            reader(text)
            best = min(best, time.perf_counter() - started)
        assert best < 0.5, f"{name}: {reader}"


@pytest.mark.slow
def test_reading_time_grows_linearly_not_quadratically(monkeypatch):
    """Without the answer cap, four times the text takes about four times as long (the old
    readers took sixteen times as long and more)."""
    monkeypatch.setattr(parse, "MAX_ANSWER_CHARS", 10**8)

    def seconds(text: str) -> float:
        best = float("inf")
        for _ in range(3):
            started = time.perf_counter()
            relation_lists(text)
            relation_calls(text, ["left_of"])
            parse_poses(text)
            best = min(best, time.perf_counter() - started)
        return best

    for pattern in ("left_of(" + " " * 50_000, "x" * 50_000 + ":", "[(" * 25_000):
        small, large = seconds(pattern), seconds(pattern * 4)
        assert large < 10 * max(small, 1e-3), pattern[:10]
