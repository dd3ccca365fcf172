"""The kinds of language a helper wrote requests of before the mechanisms were built
(``benchmarks/requests/kinds``): each reading is asserted on the wish predicates it makes
(what the person asked), not on the relations they compile to."""

from __future__ import annotations

import pytest

from benchmarks import devsets
from setitup import api
from setitup.planning.structured import flatten
from setitup.robot import SCALE

REQUESTS = {rid: (family, text, objects)
            for rid, family, text, objects in devsets.load(devsets.KINDS)}


def plan(rid: str):
    family, text, objects = REQUESTS[rid]
    return api.plan(family, text, objects)


def wishes(p, kind: str) -> list:
    return [w for w in p.wishes if w.kind == kind]


# -- self-corrections -------------------------------------------------------------------------

def test_a_place_said_after_no_wait_replaces_the_first_one():
    p = plan("SC1")  # 'put the lamp on the right - no wait, on the left'
    (half,) = wishes(p, "half")
    assert half.objects == ["lamp"] and half.detail["half"] == "left"
    assert any("replaces" in n and "right" in n for n in p.notes)


def test_a_later_count_of_people_replaces_the_earlier_one():
    p = plan("SC6")  # 'Dinner for two tonight. Actually make it three people'
    assert len(p.understanding["persons"]) == 3
    assert any("(a correction)" in n for n in p.notes)


def test_a_corrected_handedness_gives_the_hand_to_the_person_said_last():
    p = plan("SC2")  # "My friend's left-handed -- oh sorry ... I'm the lefty, she isn't"
    hands = {x["name"]: x["handedness"] for x in p.understanding["persons"]}
    assert hands == {"you": "left", "guest 2": "right"}


def test_a_correction_about_one_object_leaves_the_others_wishes_standing():
    p = plan("SC5")  # books left ... the lamp at the back ... books: changed my mind, right
    halves = {tuple(w.objects): w.detail["half"] for w in wishes(p, "half")}
    assert halves == {("lamp",): "back", ("book_1", "book_2"): "right"}


# -- anaphora ---------------------------------------------------------------------------------

def test_it_stands_for_the_last_thing_spoken_of():
    p = plan("AN1")  # "There's a candle as well, put it in the middle of the table."
    (centre,) = wishes(p, "centre")
    assert centre.objects == ["candle"]


def test_there_after_a_region_is_the_same_region():
    p = plan("AN3")  # 'Candles on the left end. The vase can go there too.'
    ends = {tuple(w.objects): w.detail.get("side") for w in wishes(p, "end")}
    assert ends[("vase",)] == ends[("candle_1", "candle_2")] == "left"


def test_one_and_the_other_one_are_two_of_the_things_named():
    p = plan("AN6")  # 'Two books. One goes to the left of the laptop and the other one ...'
    (left,), (right,) = wishes(p, "left"), wishes(p, "right")
    assert {left.objects[0], right.objects[0]} == {"book_1", "book_2"}
    assert left.targets == right.targets == ["laptop"]


def test_them_stands_for_the_whole_list_before_it():
    p = plan("AN5")  # 'my comb and my hairbrush i want them at the left end of the table'
    (end,) = wishes(p, "end")
    assert set(end.objects) == {"comb", "hairbrush"}


# -- quantities -------------------------------------------------------------------------------

def test_a_limit_in_centimetres_is_a_distance_in_table_units_to_the_thing_named():
    p = plan("QT1")  # 'the candle close to my plate, no more than 30cm from it'
    (d,) = wishes(p, "distance")
    assert d.objects == ["candle"] and d.targets == ["serving_plate_1"]
    assert d.detail["at_most"] == pytest.approx(0.30 / SCALE, rel=1e-3)


def test_at_least_in_feet_after_the_wish_is_a_lower_limit():
    p = plan("QT3")  # 'keep both candles far from it, at least 2 feet away'
    (d,) = wishes(p, "distance")
    assert d.targets == ["plant"]
    assert d.detail["at_least"] == pytest.approx(2 * 0.3048 / SCALE, rel=1e-3)


def test_a_distance_from_a_table_edge_names_the_edge():
    p = plan("QT4")  # 'Hair dryer no more then 4 inches from the left edge'
    (d,) = wishes(p, "distance")
    assert d.objects == ["hair_dryer"] and d.detail["edge"] == "left"
    assert d.detail["at_most"] == pytest.approx(4 * 0.0254 / SCALE, rel=1e-3)


def test_a_rough_measure_is_about_that_distance():
    p = plan("QT2")  # "my mug about a hand's width away from the laptop"
    (d,) = wishes(p, "distance")
    assert "about" in d.detail and d.targets == ["laptop"]


# -- sequences, comparatives, fractions, other people's sides ----------------------------------

def test_a_fraction_of_the_table_is_read_with_its_side():
    p = plan("SQ3")  # 'plant -> back quarter of the table'
    (f,) = wishes(p, "fraction")
    assert f.detail == {"fside": "back", "part": "quarter"}


def test_nearer_to_me_than_another_object_is_a_comparison_with_it():
    p = plan("SQ6")  # 'the lamp should be nearer to me than the monitor'
    (nearer,) = wishes(p, "beyond")
    assert nearer.objects == ["lamp"] and nearer.targets == ["monitor"]
    assert nearer.detail["dir"] == "closer"


def test_my_guests_right_is_seen_from_the_guests_seat():
    p = plan("SQ4")  # "my guest sits across from me ... the candle on my guest's right"
    (right,) = wishes(p, "right")
    assert right.objects == ["candle"]
    assert right.frame.forward == (0.0, -1.0)  # the guest faces the speaker


# -- structured input ------------------------------------------------------------------------

def test_key_value_lines_are_read_as_sentences():
    assert flatten(REQUESTS["ST2"][1]) == ("for 3 people. Sam is left-handed. candle in the "
                                           "middle.")
    p = plan("ST2")
    assert len(p.understanding["persons"]) == 3
    assert sum(x["handedness"] == "left" for x in p.understanding["persons"]) == 1
    assert [w.objects for w in wishes(p, "centre")] == [["candle"]]


def test_a_json_like_spec_is_data_read_as_sentences():
    p = plan("ST3")  # '{"tray": "left end", "remote": "on the tray", "candles": "back"}'
    kinds = {w.kind: w.objects for w in p.wishes}
    assert kinds["end"] == ["tray"] and kinds["on"] == ["remote_controller"]
    assert set(kinds["half"]) == {"candle_1", "candle_2"}


def test_prose_with_a_colon_is_not_taken_for_a_spec():
    text = "Table for four tonight: Tom, Ana, Priya and me."
    assert flatten(text) == text


# -- people described ------------------------------------------------------------------------

def test_an_arm_in_a_cast_leaves_the_other_hand():
    p = plan("PD5")  # 'my son broke his right wrist ... use the mouse with his other hand'
    (hand,) = wishes(p, "handedness")
    assert hand.detail["hand"] == "left" and hand.objects == ["mouse"]


# -- wishes that could be narrowed -----------------------------------------------------------

@pytest.mark.parametrize("text", ["breakfast for one, left-handed",
                                  "left-handed breakfast for one",
                                  "breakfast for a left-hander",
                                  "Left-handed breakfast for one please"])
def test_handedness_before_or_after_the_meal_is_the_diners(text):
    p = api.plan("dining", text, ["serving_plate_1", "fork_1", "knife_1", "glass_1"])
    assert [x["handedness"] for x in p.understanding["persons"]] == ["left"]
    (hand,) = wishes(p, "handedness")
    assert hand.detail["hand"] == "left"


def test_a_corner_keeps_both_its_sides():
    p = plan("NW1")  # 'desk lamp in the front left corner pls'
    (corner,) = wishes(p, "corner")
    assert corner.detail == {"fb": "front", "lr": "left"}


def test_a_wish_with_two_parts_keeps_both():
    p = plan("NW5")  # 'vase in the middle of the table and away from the candles'
    assert {w.kind for w in p.wishes if w.objects == ["vase"]} >= {"centre", "away"}


def test_a_band_kept_empty_from_an_edge_is_a_lower_limit_for_every_object():
    p = plan("QT5")  # 'Leave the first 400mm of the desk from the front edge completely empty'
    (d,) = wishes(p, "distance")
    assert d.detail["edge"] == "front" and "about" not in d.detail
    assert d.detail["at_least"] == pytest.approx(0.4 / SCALE, rel=1e-3)
    assert len(d.objects) == len(REQUESTS["QT5"][2])


def test_a_clock_position_is_an_hour_around_the_thing_named():
    p = plan("SQ2")  # "I like my glass at 10 o'clock from the plate."
    (clock,) = wishes(p, "clock")
    assert clock.objects == ["glass_1"] and clock.targets == ["serving_plate_1"]
    assert clock.detail["hour"] == 10


def test_the_side_of_the_table_close_to_me_is_the_speakers_half():
    p = plan("NW2")  # 'Keep the perfume on the side of the table close to me'
    (half,) = wishes(p, "half")
    assert half.detail["half"] == "front" and half.objects == ["perfume_medium"]


def test_a_wall_at_the_back_means_nobody_sits_there():
    p = plan("RM1")  # "the table's pushed right up against the wall on the far side"
    (seating,) = wishes(p, "seating")
    assert seating.detail["sides"] == ["back"]
    assert all(s["edge"] != "back" for s in p.understanding["seats"])
