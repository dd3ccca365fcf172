"""Wishes that move what the family's defaults tie elsewhere: the plan keeps the wish and
lets the tie give way (benchmarks/requests/defaults has the measured set)."""

from setitup import api
from setitup.registry import get_registry


def plan(family: str, text: str):
    _, names = get_registry().family(family).default_request()
    return api.plan(family, text, names)


def texts(relations) -> set[str]:
    return {str(g) for g in relations}


def test_moving_a_thing_to_a_place_is_read_like_putting_it_there():
    for verb in ("Move", "Shift", "Put"):
        p = plan("coffee", f"{verb} the tray to the left end of the coffee table.")
        assert {"near_left_edge(tray)", "central_row(tray)"} <= texts(p.explicit), verb
    assert "on_top_of(remote_controller, tray)" in texts(
        plan("coffee", "the remote has to be on the tray").explicit)


def test_a_form_noun_after_an_object_word_names_all_of_that_kind():
    p = plan("dressing", "put the perfume bottles at the front")
    assert texts(p.explicit) == {"front_half(perfume_small)", "front_half(perfume_medium)",
                                 "front_half(perfume_large)"}
    assert p.understanding["clauses"][0]["status"] == "understood"


def test_my_thing_at_a_table_for_two_is_the_speakers_own():
    p = plan("dining", "Set the table for two, and put my spoon behind my plate for dessert.")
    assert texts(p.explicit) == {"behind(spoon_1, serving_plate_1)",
                                 "vertically_aligned(spoon_1, serving_plate_1)"}
    both = plan("dining", "Set the table for two, and put the spoons behind the plates.")
    assert "behind(spoon_2, serving_plate_2)" in texts(both.explicit)


def test_the_knife_asked_to_the_left_leaves_the_spoon_right_of_the_plate():
    p = plan("dining", "Just me for lunch. Put the knife on the left side of the plate.")
    rel = texts(p.relations)
    assert "left_of(knife_1, serving_plate_1)" in rel
    assert "right_of(knife_1, serving_plate_1)" not in rel
    assert "right_of(spoon_1, serving_plate_1)" in rel and "right_of(spoon_1, knife_1)" not in rel
    assert p.sources["left_of(knife_1, serving_plate_1)"] == "wish"
    assert p.sources["right_of(spoon_1, serving_plate_1)"] == "default"
    assert p.ranks["left_of(knife_1, serving_plate_1)"] > max(
        r for k, r in p.ranks.items() if p.sources[k] != "wish")


def test_a_relation_asked_by_name_is_recorded_as_explicit():
    p = api.plan("dining", "dinner for one", ["serving_plate_1", "fork_1", "knife_1"],
                 relations=["left_of(knife_1, serving_plate_1)"])
    assert p.sources["left_of(knife_1, serving_plate_1)"] == "explicit"
