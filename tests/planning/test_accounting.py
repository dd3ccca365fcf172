"""Accounting: every clause of a request is understood, not needed, or warned about."""

from __future__ import annotations

from setitup import api
from tests.planning.request_suite import basic, western

COFFEE = ["tray", "keys", "remote_controller", "vase", "candle_1", "candle_2"]


def _clauses(plan) -> list[tuple[str, str]]:
    return [(c["text"], c["status"]) for c in plan.understanding["clauses"]]


def test_every_clause_is_listed_with_its_status_and_reading():
    plan = api.plan("dining", "Dinner for two please, I'm a lefty, and put the glasses on the "
                    "right.", western(2))
    clauses = plan.understanding["clauses"]
    assert [c["text"] for c in clauses] == ["dinner for two please", "i'm a lefty",
                                            "put the glasses on the right"]
    assert all(c["status"] == "understood" for c in clauses)
    readings = [r for c in clauses for r in c["readings"]]
    assert any(r.startswith("people: 2") for r in readings)
    assert any(r.startswith("handedness") for r in readings)
    assert any(r.startswith("placement") for r in readings)


def test_courtesy_is_not_needed_and_an_unknown_clause_is_a_warning_quoting_it():
    plan = api.plan("coffee", "Hi there, thanks! Arrange it like a zen garden.", COFFEE)
    assert ("hi there", "not needed") in _clauses(plan)
    assert ("thanks", "not needed") in _clauses(plan)
    assert ("arrange it like a zen garden", "not understood") in _clauses(plan)
    assert "did not understand 'arrange it like a zen garden'" in plan.warnings


def test_an_object_and_a_spatial_word_that_compile_to_nothing_are_warned_about():
    plan = api.plan("coffee", "put the keys somewhere sensible near the edge of the sofa",
                    COFFEE)
    assert any("keys" in w and "into relations" in w for w in plan.warnings), plan.warnings


def test_an_object_named_but_not_given_is_warned_about():
    plan = api.plan("dining", "Dinner for one with a glass of wine.", basic(1)[:3])
    assert any("'glass'" in w and "no glass is among the objects" in w for w in plan.warnings)


def test_a_wish_that_cannot_hold_with_the_rest_is_reported_not_dropped_silently():
    plan = api.plan("coffee", "put the vase on the tray and the vase in the middle", COFFEE)
    explicit = {str(g) for g in plan.explicit}
    assert {"on_top_of(vase, tray)", "centered_table(vase)"} <= explicit
    kept = {str(g) for g in plan.relations}
    if not explicit <= kept:  # one of them had to go: the plan says so as a warning
        assert any("your wish" in w and "dropped" in w for w in plan.warnings), plan.warnings


def test_the_families_keywords_count_as_understood():
    plan = api.plan("dining", "Chinese dinner for three.",
                    [f"{c}_{i}" for i in (1, 2, 3) for c in ("small_plate", "rice_bowl",
                                                             "chopsticks")])
    (reading,) = plan.understanding["clauses"]
    assert reading["status"] == "understood"
    assert any("chinese" in r for r in reading["readings"])


def test_a_typo_of_a_keyword_still_reads_and_counts():
    plan = api.plan("study", "desk for writting", ["paper", "pen", "mug"])
    assert api.registry().family("study").parameters(
        "desk for writting", api.family_objects("study", ["paper", "pen", "mug"]))[
        "activity"] == "notepad"
    assert _clauses(plan) == [("desk for writting", "understood")]


def test_a_clause_with_words_no_reader_used_is_partly_understood_and_quotes_them():
    plan = api.plan("coffee", "put the vase in the middle with flair and pizzazz", COFFEE)
    (reading,) = plan.understanding["clauses"]
    assert reading["status"] == "partly understood"
    assert reading["unused"] == ["with flair and pizzazz"]
    assert any("'with flair and pizzazz'" in w for w in plan.warnings), plan.warnings


def test_a_second_place_after_the_first_is_read_not_dropped():
    plan = api.plan("dressing", "keep all my perfumes together on the left",
                    ["mirror", "perfume_small", "perfume_medium", "perfume_large"])
    (reading,) = plan.understanding["clauses"]
    assert reading["status"] == "understood", reading
    assert {w.kind for w in plan.wishes} == {"together", "half"}


def test_the_words_describing_an_object_belong_to_its_mention():
    plan = api.plan("dining", "put the chili oil and soy sauce within reach",
                    ["ramen_bowl_1", "chopsticks_1", "spoon_1", "sauce_1", "sauce_2"])
    (reading,) = plan.understanding["clauses"]
    assert reading["status"] == "understood", reading


def test_a_negator_that_governs_nothing_read_is_not_consumed():
    plan = api.plan("coffee", "the vase not too showy", COFFEE)
    (reading,) = plan.understanding["clauses"]
    assert reading["status"] == "partly understood"
    assert any("not" in u for u in reading["unused"]), reading


def test_a_mistyped_filler_leaves_the_clause_understood():
    from setitup import api

    p = api.plan("coffee", "can you tidy the coffee tabel", ["tray", "vase"])
    assert p.understanding["clauses"][0]["status"] != "partly understood"
    assert p.warnings == []
