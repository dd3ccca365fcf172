"""The placement grammar: clauses, mentions (objects, lists, plurals, aliases, pronouns,
people) and what each spatial word compiles to."""

from __future__ import annotations

import pytest

from setitup import api
from setitup.planning import grammar
from setitup.planning.instruction import normalise
from setitup.planning.understanding import ObjectIndex, negated_spans
from tests.planning.request_suite import basic


def _read(family: str, text: str, objects: list[str]):
    """Clauses, groups and wishes of ``text`` about ``objects``."""
    fam = api.registry().family(family)
    scene = fam.objects(objects)
    t = normalise(text)
    index = ObjectIndex(scene, fam.catalog())
    everything = [o.name for o in scene.objects]
    groups = grammar.object_groups(t, index, everything)
    parts = grammar.split_clauses(t, groups)
    sizes = {o.name: float(o.size[0]) for o in scene.objects}
    wishes = grammar.read_wishes(t, parts, groups, negated_spans(t), sizes, everything)
    return [t[c.start:c.end].strip(" ,") for c in parts], groups, wishes


def _relations(family: str, text: str, objects: list[str]) -> set[str]:
    return {str(g) for g in api.plan(family, text, objects).explicit}


COFFEE = ["tray", "keys", "remote_controller", "vase", "candle_1", "candle_2"]


# -- clauses ------------------------------------------------------------------------------------

def test_clauses_split_at_punctuation_dashes_and_conjunctions():
    clauses, _g, _w = _read("coffee", "Tidy up - put the keys on the tray; the vase in the "
                            "middle, but keep the candles together so it looks nice", COFFEE)
    assert clauses == ["tidy up", "put the keys on the tray", "the vase in the middle",
                       "keep the candles together", "it looks nice"]


def test_a_list_of_objects_is_never_split_and_and_splits_only_before_a_new_clause():
    clauses, _g, _w = _read("coffee", "put the keys, the remote and the vase on the tray and "
                            "keep the candles apart", COFFEE)
    assert clauses == ["put the keys, the remote and the vase on the tray",
                       "keep the candles apart"]


def test_a_bare_comma_before_an_object_with_its_own_placement_starts_a_clause():
    clauses, _g, wishes = _read("coffee", "keys on the tray, vase in the middle", COFFEE)
    assert clauses == ["keys on the tray", "vase in the middle"]
    assert [(w.kind, w.objects) for w in wishes] == [("on", ["keys"]), ("centre", ["vase"])]


# -- mentions -----------------------------------------------------------------------------------

def test_plurals_lists_aliases_and_collective_words_name_objects():
    _c, groups, _w = _read("coffee", "the candles, the remote and my keys; everything else",
                           COFFEE)
    assert groups[0].objects == ["candle_1", "candle_2", "remote_controller", "keys"]
    assert set(groups[1].objects) == set(COFFEE)


def test_the_furniture_is_not_an_object_and_a_food_names_its_dish():
    _c, groups, _w = _read("coffee", "put the cake on the coffee table",
                           ["coffee_cup_1", "cake_plate_1"])
    assert [g.objects for g in groups] == [["cake_plate_1"]]


def test_a_role_is_a_collective_word():
    _c, groups, _w = _read("dressing", "keep the skincare at the back",
                           ["mirror", "moisturiser", "serum", "palette"])
    assert groups[0].objects == ["moisturiser", "serum"]


def test_it_and_there_point_at_the_last_object_named():
    _c, _g, wishes = _read("coffee", "put the vase in the middle and the candles next to it, "
                           "and leave the tray where i can put my keys there", COFFEE)
    targets = {w.kind: w.targets for w in wishes}
    assert targets["next"] == ["vase"] and targets["on"] == ["tray"]


def test_it_is_the_thing_spoken_of_not_the_one_it_points_toward():
    dressing = ["mirror", "hairbrush", "makeup_brush", "watch", "palette"]
    _c, _g, wishes = _read("dressing", "the watch keeps sliding toward the palette. put it in "
                           "the corner", dressing)
    assert [w.objects for w in wishes if w.kind == "corner"] == [["watch"]]
    _c, _g, wishes = _read("dressing", "my hairbrush points at the mirror all day. turn it so "
                           "it lies along the front edge", dressing)
    assert {tuple(w.objects) for w in wishes} == {("hairbrush",)}


def test_a_word_right_after_i_or_we_is_a_verb_not_a_thing():
    dressing = ["mirror", "hairbrush", "makeup_brush", "watch"]
    _c, groups, wishes = _read("dressing", "the watch goes on after we brush our teeth, so put "
                               "it beside the mirror", dressing)
    assert [g.objects for g in groups][:2] == [["watch"], ["watch"]]
    assert [w.objects for w in wishes if w.kind == "next"] == [["watch"]]


def test_it_is_not_what_a_clause_of_time_spoke_of():
    dressing = ["mirror", "hairbrush", "perfume_small", "watch", "palette"]
    _c, _g, wishes = _read("dressing", "The watch goes on last, when the perfume has dried. "
                           "Put it in front of the mirror.", dressing)
    assert [w.objects for w in wishes if w.kind == "front"] == [["watch"]]


def test_all_three_names_the_three_things_named_together_before():
    dressing = ["mirror", "moisturiser", "cleanser", "serum", "palette"]
    _c, _g, wishes = _read("dressing", "I use the serum, the cleanser and the moisturiser every "
                           "morning. All three at the left end, please.", dressing)
    (end,) = [w for w in wishes if w.kind == "end"]
    assert sorted(end.objects) == ["cleanser", "moisturiser", "serum"]


def test_a_word_ending_in_on_before_a_thing_is_not_the_word_on():
    _c, groups, wishes = _read("dining", "Reckon the spoon and the glass could sit one each "
                               "side of my plate?", ["serving_plate_1", "spoon_1", "glass_1"])
    assert groups[0].objects == ["spoon_1", "glass_1"]
    assert [(w.kind, w.objects) for w in wishes] == [("flank", ["spoon_1", "glass_1"])]


def test_a_singular_form_noun_is_part_of_the_things_name():
    dressing = ["mirror", "perfume_small", "perfume_large", "serum", "hairbrush"]
    _c, groups, wishes = _read("dressing", "the big perfume bottle should sit behind the "
                               "hairbrush", dressing)
    assert groups[0].objects == ["perfume_large"]
    assert [(w.kind, w.objects) for w in wishes] == [("behind", ["perfume_large"])]


def test_two_words_for_one_thing_are_one_mention():
    study = ["monitor", "laptop", "lamp", "mug"]
    _c, groups, wishes = _read("study", "the lamp glares onto the monitor screen. move it to "
                               "the left end", study)
    assert [g.text for g in groups][:2] == ["lamp", "monitor screen"]
    assert [w.objects for w in wishes if w.kind == "end"] == [["lamp"]]


def test_a_word_the_scene_does_not_know_before_a_target_leaves_it_the_target():
    dressing = ["mirror", "watch", "jewellery_box", "palette"]
    _c, _g, wishes = _read("dressing", "watch next to the sparkly jewellery box please",
                           dressing)
    assert [(w.kind, w.objects, w.targets) for w in wishes] == [
        ("next", ["watch"], ["jewellery_box"])]


def test_a_thing_touching_another_is_right_next_to_it():
    study = ["monitor", "laptop", "lamp", "mug"]
    _c, _g, wishes = _read("study", "the mug touching the lamp, please", study)
    assert [(w.kind, w.objects, w.targets) for w in wishes] == [("next", ["mug"], ["lamp"])]


def test_person_words_name_people():
    assert grammar.person_at(" me") == ("speaker", 3)
    assert grammar.person_at(" us")[0] == "all"
    assert grammar.person_at(" my wife")[0] == "other"
    assert grammar.person_at(" the kids")[0] == "child"
    assert grammar.person_at(" the tray") is None


# -- the placement grammar ------------------------------------------------------------------

@pytest.mark.parametrize(("text", "relation"), [
    ("put the keys on the tray", "on_top_of(keys, tray)"),
    ("the keys go off the tray", "not_on_top_of(keys, tray)"),
    ("keep the vase away from the tray", "away_from(vase, tray)"),
    ("the vase left of the tray", "left_of(vase, tray)"),
    ("the vase to the right of the tray", "right_of(vase, tray)"),
    ("put the vase between the candles", "between(vase, candle_1, candle_2)"),
    ("the vase in the middle", "centered_table(vase)"),
    ("the vase down the middle of the table", "on_vertical_centreline(vase)"),
    ("the vase in the back left corner", "near_left_edge(vase)"),
    ("the vase at the left end", "near_left_edge(vase)"),
    ("the vase on the left", "left_half(vase)"),
    ("the vase at the back", "back_half(vase)"),
    ("the vase by the front edge", "near_front_edge(vase)"),
    ("the vase out of the way", "near_back_edge(vase)"),
    ("keep the candles apart", "away_from(candle_1, candle_2)"),
    ("stack the candles", "on_top_of(candle_2, candle_1)"),
])
def test_each_spatial_word_compiles_to_its_relation(text, relation):
    assert relation in _relations("coffee", text, COFFEE)


def test_a_row_by_size_goes_either_way():
    objs = ["candle_1:0.2x0.2", "candle_2:0.12x0.12", "candle_3:0.16x0.16"]
    up = "sorted(candle_2, candle_3, candle_1)"
    down = "sorted_descending(candle_1, candle_3, candle_2)"
    assert up in _relations("coffee", "line up the candles from smallest to largest", objs)
    assert up in _relations("coffee", "candles by size", objs)
    assert down in _relations("coffee", "line up the candles from largest to smallest", objs)
    assert down in _relations("coffee", "candles by size, biggest first", objs)
    assert down in _relations("coffee", "candles in order of size please, largest on the left",
                              objs)


def test_a_group_in_the_middle_puts_the_biggest_at_the_centre_and_the_rest_round_it():
    got = _relations("coffee", "the plant and the candles in the middle",
                     ["plant", "candle_1", "candle_2", "tray"])
    assert "centered_table(plant)" in got
    assert {"central_column(candle_1)", "central_row(candle_2)"} <= got
    assert "centered_table(candle_1)" not in got


def test_negation_scope_turns_a_placement_into_its_opposite_and_wants_the_object_still():
    plan = api.plan("coffee", "don't put the keys on the tray", COFFEE)
    assert [str(g) for g in plan.explicit] == ["not_on_top_of(keys, tray)"]
    assert plan.understanding["unwanted"] == []
    plan = api.plan("coffee", "no keys, and the vase in the middle", COFFEE)
    assert plan.understanding["unwanted"] == ["keys"]
    assert "not in the middle" and "clear_of_centre(vase)" in {
        str(g) for g in api.plan("coffee", "the vase not in the middle", COFFEE).explicit}


def test_wishes_for_the_whole_table_apply_to_every_object():
    got = _relations("coffee", "keep the middle of the table clear", COFFEE)
    assert got == {f"clear_of_centre({o})" for o in COFFEE}
    got = _relations("coffee", "nothing near the edges please", COFFEE)
    assert got == {f"clear_of_edges({o})" for o in COFFEE}


def test_places_relative_to_people_point_at_their_dishes():
    objs = [*basic(2), "seasoning_1"]
    got = _relations("dining", "Dinner for two; the salt goes between us.", objs)
    assert got == {"between(seasoning_1, serving_plate_1, serving_plate_2)"}
    got = _relations("dining", "Dinner for three, keep the salt away from the kid.",
                     [*basic(2), "baby_plate_1", "baby_spoon_1", "seasoning_1"])
    assert got == {"away_from(seasoning_1, baby_plate_1)"}


def test_the_other_end_is_the_end_the_first_did_not_take():
    got = _relations("coffee", "the vase at one end and the tray at the other", COFFEE)
    assert {"near_left_edge(vase)", "near_right_edge(tray)"} <= got
