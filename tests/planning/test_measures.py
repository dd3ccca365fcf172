"""Measured distances (``planning.measures``): which edge or thing a measure is from, the
limit said before or after it, and a limit that is not a negation."""

from __future__ import annotations

import pytest

from setitup import api
from setitup.registry import get_registry
from setitup.robot import SCALE


def plan(family: str, text: str):
    _, names = get_registry().family(family).default_request()
    return api.plan(family, text, names)


def distance(p) -> object:
    (wish,) = [w for w in p.wishes if w.kind == "distance"]
    return wish


@pytest.mark.parametrize("said, edge", [
    ("the mug has to be at least 40 cm in from my edge", "near"),
    ("the mug has to be at least 40 cm in from our end of the desk", "near"),
    ("the mug has to be at least 40 cm from the back of the desk", "back"),
    ("the mug has to be at least 40 cm from the left-hand side", "left"),
    ("the mug has to be at least 40 cm back from the desk's front", "front"),
])
def test_an_edge_said_as_mine_or_as_the_front_of_the_table_is_that_edge(said, edge):
    w = distance(plan("study", said))
    assert w.objects == ["mug"] and w.detail["edge"] == edge
    assert w.detail["at_least"] == pytest.approx(0.4 / SCALE, abs=1e-3)
    assert not w.detail.get("whole_table")  # the mug's distance, not a strip kept empty


def test_that_edge_is_the_edge_named_before_it():
    w = distance(plan("study", "Shove the lamp to the right end. It should be within 20 cm of "
                               "that edge."))
    assert w.objects == ["lamp"] and w.detail["edge"] == "right"


def test_no_more_than_a_measure_is_a_limit_and_nothing_is_taken_as_unwanted():
    p = plan("study", "The lamp is too far back. Bring it forward so it's no more than a foot "
                      "and a half from the front of the desk.")
    w = distance(p)
    assert w.objects == ["lamp"] and w.detail["edge"] == "front"
    assert w.detail["at_most"] == pytest.approx(1.5 * 0.3048 / SCALE, abs=1e-3)
    assert p.understanding["unwanted"] == [] and p.understanding["negated"] == []


def test_a_measure_clear_of_a_thing_is_at_least_that_far_from_it():
    w = distance(plan("study", "could the lamp be set at least 25 centimetres clear of the "
                               "keyboard"))
    assert (w.objects, w.targets) == (["lamp"], ["keyboard"])
    assert w.detail["at_least"] == pytest.approx(0.25 / SCALE, abs=1e-3)


def test_a_limit_said_after_the_edge_and_a_comma_bounds_the_measure():
    p = plan("coffee", "The vase keeps getting knocked. Could it be moved further in - a good "
                       "20 cm from the left edge, at least?")
    w = distance(p)
    assert w.objects == ["vase"] and w.detail["edge"] == "left" and "at_least" in w.detail
    statuses = [c["status"] for c in p.understanding["clauses"]]
    assert "not understood" not in statuses  # ', at least' read with its measure


def test_a_verb_negated_does_not_take_away_the_thing_after_it():
    p = plan("study", "I'd rather not stretch out for my coffee, so the mug goes at the front.")
    assert p.understanding["unwanted"] == []
    assert plan("study", "we don't need the mug or the lamp tonight").understanding[
        "unwanted"] == ["lamp", "mug"]


def test_a_move_followed_by_where_it_ends_is_judged_by_where_it_ends():
    p = plan("study", "Pull the lamp forward so it's no more than 20 cm from the front of the "
                      "desk.")
    assert [w.kind for w in p.wishes] == ["distance"]  # the move itself is not judged
    assert any("the way to the place said after it" in n for n in p.notes)
    alone = plan("study", "Pull the lamp forward a bit.")
    assert [w.kind for w in alone.wishes] == ["shift"]
