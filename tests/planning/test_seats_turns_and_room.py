"""Kinds of language kinds7 (``benchmarks/requests/kinds7``, written by a helper before these
mechanisms) found unread: someone else seated at an end or side, a thing kept a measured way
in from every edge, room round a thing, a thing turned, a corner apiece, a patch of a size
kept clear, things nearly touching, and the habits and complaints that only give a reason.
Each is asserted on the wish it makes and, where it is judged, on a layout that holds it and
one that does not."""

from __future__ import annotations

import math

import pytest

import setitup
from setitup import api
from setitup.models import Scene
from setitup.robot import SCALE
from setitup.wishes import check_wishes

STUDY = ["monitor", "laptop", "keyboard", "mouse", "lamp", "mug"]
COFFEE = ["tray", "keys", "remote_controller", "vase", "candle_1", "candle_2"]
DINING_TWO = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1",
              "serving_plate_2", "napkin_2", "fork_2", "knife_2", "spoon_2", "glass_2"]
DRESSING = ["mirror", "palette", "lipstick", "makeup_brush", "hairbrush", "watch",
            "jewellery_box"]


def wishes(p, kind: str) -> list:
    return [w for w in p.wishes if w.kind == kind]


def posed(names: list[str], poses: dict[str, tuple[float, ...]],
          sizes: dict[str, tuple[float, float]] | None = None) -> Scene:
    """A 3 x 2 table with ``names`` at ``poses`` ((x, y) or (x, y, theta)), 0.2 square but
    for ``sizes``."""
    sizes = sizes or {}
    return Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": n, "size": list(sizes.get(n, (0.2, 0.2))),
         "pose": [*poses[n], 0.0][:3] if len(poses[n]) == 2 else list(poses[n])}
        for n in names]})


def spread(names: list[str]) -> dict[str, tuple[float, float]]:
    return {n: (0.3 + 0.35 * i, 1.0) for i, n in enumerate(names)}


def test_someone_else_at_an_end_has_their_things_put_in_front_of_them_there():
    for family, names, text, objects, side in (
            ("study", STUDY, "My flatmate uses the desk in the mornings, she is sitting at the "
             "left end of it. Please put the laptop in front of her there.", ["laptop"], "left"),
            ("dressing", DRESSING, "My husband uses the right end of the dressing table, the "
             "watch and the jewellery box are his - could you put them right in front of where "
             "he sits?", ["watch", "jewellery_box"], "right")):
        p = api.plan(family, text, names)
        (w,) = wishes(p, "corner")
        assert (w.objects, w.detail["fb"], w.detail["lr"]) == (objects, "near", side), text
        assert not p.warnings, text
    p = api.plan("coffee", "my son sits on the floor on the far side of the table, the remote "
                 "goes in front of him", COFFEE)
    (w,) = wishes(p, "half")
    assert (w.objects, w.detail["half"], w.detail.get("centred")) == (
        ["remote_controller"], "back", "yes")


def test_someone_else_at_an_end_of_a_dining_table_is_seated_there():
    p = api.plan("dining", "Dinner for me and my dad. He always sits at the right-hand end of "
                 "the table, so his place wants laying down there, in front of his chair.",
                 DINING_TWO)
    assert not p.warnings
    assert sorted(s["edge"] for s in p.understanding["seats"]) == ["front", "right"]
    plates = {g.objects[0] for g in p.relations if g.relation == "near_right_edge"}
    assert "serving_plate_2" in plates  # his place laid at his end


def test_a_measure_in_from_every_edge_keeps_the_whole_footprint_that_far_in():
    p = api.plan("coffee", "Could the tray sit at least 15cm from every edge, please?", COFFEE)
    (w,) = wishes(p, "clear_edges")
    assert w.objects == ["tray"] and w.detail["at_least"] == pytest.approx(0.15 / SCALE, 1e-3)
    assert not p.warnings
    size = {"tray": (1.0, 0.6)}
    inside = {**spread(COFFEE), "tray": (1.5, 1.0)}  # 0.7 from the front and back
    near = {**spread(COFFEE), "tray": (1.5, 0.6)}  # 0.3 from the front: under 15 cm
    assert check_wishes([w], posed(COFFEE, inside, size))[0].held
    assert not check_wishes([w], posed(COFFEE, near, size))[0].held
    p = api.plan("study", "Reckon you could keep the mug well away from all four edges of the "
                 "desk? The cat does laps of it. 10 cm in, minimum.", STUDY)
    assert [w.objects for w in wishes(p, "clear_edges")] == [["mug"], ["mug"]]
    assert not p.warnings  # the cat's laps are a reason; 'minimum' says the limit


def test_away_from_the_edges_said_of_one_thing_is_that_things_not_the_whole_tables():
    p = api.plan("study", "keep the mug away from the edges", STUDY)
    (w,) = wishes(p, "clear_edges")
    assert w.objects == ["mug"] and not wishes(p, "aside")
    p = api.plan("coffee", "keep the edges clear", COFFEE)
    (w,) = wishes(p, "clear_edges")
    assert w.objects == COFFEE


def test_nothing_within_a_measure_of_a_thing_keeps_everything_else_that_far_from_it():
    p = api.plan("dressing", "Please give the palette some breathing room: I would like "
                 "nothing within 5 centimetres of it.", DRESSING)
    (w,) = wishes(p, "distance")
    assert w.objects == ["palette"] and set(w.targets) == set(DRESSING) - {"palette"}
    assert w.detail["at_least"] == pytest.approx(0.05 / SCALE, 1e-3)
    roomy = {**spread(DRESSING), "palette": (1.5, 1.7)}
    crowded = {**roomy, "watch": (1.5, 1.45)}  # 0.05 from the palette: under 5 cm
    assert check_wishes([w], posed(DRESSING, roomy))[0].held
    assert not check_wishes([w], posed(DRESSING, crowded))[0].held


def test_a_thing_turned_has_its_long_side_along_the_axis_asked():
    for family, names, text, thing, axis in (
            ("dining", DINING_TWO[:6], "Just one place. Could the knife lie crossways, "
             "parallel to my edge of the table, instead of pointing towards me?", "knife_1",
             "width"),
            ("study", STUDY, "can you rotate the laptop by ninety degree?", "laptop", "quarter"),
            ("coffee", COFFEE, "Turn the tray lengthways, so its long side runs away from the "
             "sofa.", "tray", "depth")):
        p = api.plan(family, text, names)
        turned = wishes(p, "turned")
        assert turned and {tuple(w.objects) for w in turned} == {(thing,)}, text
        assert axis in {w.detail["axis"] for w in turned} and not p.warnings, text
    (w,) = wishes(api.plan("study", "rotate the laptop by ninety degrees", STUDY), "turned")
    size = {"laptop": (1.0, 0.6)}
    lying = {**spread(STUDY), "laptop": (1.5, 1.0, 0.0)}
    turned_ = {**spread(STUDY), "laptop": (1.5, 1.0, math.pi / 2)}
    assert not check_wishes([w], posed(STUDY, lying, size))[0].held
    assert check_wishes([w], posed(STUDY, turned_, size))[0].held


def test_grounding_turns_the_thing_asked_and_nothing_else():
    a = setitup.arrange("study", "Please, can you rotate the laptop by ninety degrees?", STUDY,
                        seed=0)
    assert a.document()["report"]["status"] == "ok"
    theta = {o.name: o.pose.as_tuple()[2] for o in a.scene.objects}
    assert abs(math.cos(theta["laptop"])) < 0.02  # a quarter turn: long side front to back
    assert all(abs(math.sin(2 * theta[n])) < 0.02 for n in STUDY)  # all square


def test_one_in_each_corner_gives_each_thing_a_corner_of_its_own():
    p = api.plan("study", "lamp and mug in the two back corners of the desk, one each corner "
                 "- whichever way round", STUDY)
    corners = {(w.objects[0], w.detail["fb"], w.detail["lr"]) for w in wishes(p, "corner")}
    assert corners == {("lamp", "back", "left"), ("mug", "back", "right")}
    assert not p.warnings


def test_a_patch_of_a_size_kept_clear_is_judged_on_the_layout():
    p = api.plan("coffee", "could you keep a strip along the front edge clear - about 60 cm "
                 "long and 20 cm deep?", COFFEE)
    (w,) = wishes(p, "clear_region")
    assert (w.detail["region"], w.detail["at"]) == ("patch", "front")
    assert (w.detail["width"], w.detail["depth"]) == pytest.approx((0.6 / SCALE, 0.2 / SCALE),
                                                                   1e-3)
    assert not p.warnings
    back = {n: (0.3 + 0.45 * i, 1.6) for i, n in enumerate(COFFEE)}
    front = {**back, "vase": (1.5, 0.3)}  # in the middle of the front strip
    assert check_wishes([w], posed(COFFEE, back))[0].held
    assert not check_wishes([w], posed(COFFEE, front))[0].held
    (w,) = wishes(api.plan("study", "i need an empty bit in the centre of the desk for "
                           "sketching, at least 50cm across and 30cm deep, nothing in it",
                           STUDY), "clear_region")
    assert w.detail["at"] == "centre" and w.detail["width"] > w.detail["depth"]


def test_nearly_touching_keeps_two_things_together_at_most_a_sliver_apart():
    p = api.plan("coffee", "Could the two candles be close together - nearly touching, but "
                 "not quite?", COFFEE)
    (w,) = wishes(p, "distance")
    assert w.objects == ["candle_1", "candle_2"] and w.detail["at_most"] <= 0.1
    assert not p.warnings
    assert "away_from" not in {g.relation for g in p.relations}
    close = {**spread(COFFEE), "candle_1": (1.0, 1.5), "candle_2": (1.23, 1.5)}
    far = {**close, "candle_2": (1.6, 1.5)}
    assert check_wishes([w], posed(COFFEE, close))[0].held
    assert not check_wishes([w], posed(COFFEE, far))[0].held


def test_a_pets_habit_and_a_complaint_about_how_a_thing_looks_are_reasons():
    p = api.plan("coffee", "We've a Labrador whose tail clears anything near the edge of the "
                 "coffee table. Could the tray sit at least 15cm from every edge?", COFFEE)
    assert [w.kind for w in p.wishes] == ["clear_edges"]
    p = api.plan("dressing", "The hairbrush looks daft poking out towards me. Could it be "
                 "turned a quarter turn so it runs left to right?", DRESSING)
    assert {w.kind for w in p.wishes} == {"turned"} and not p.warnings


def test_room_round_a_thing_with_no_size_said_is_the_vocabularys_and_a_measure_wins():
    p = api.plan("dining", "could the plate have a bit more elbow room round it? I always "
                 "knock the glass", DINING_TWO[:6])
    (w,) = wishes(p, "distance")
    assert w.objects == ["serving_plate_1"] and w.detail["metres"] == 0.09
    assert not p.warnings
    p = api.plan("dining", "I'm a messy eater and like my plate to have room round it - "
                 "nothing closer than about 10 cm on any side, please.", DINING_TWO[:6])
    (w,) = wishes(p, "distance")
    assert w.detail["metres"] == 0.1 and not p.warnings  # and being messy is a reason


def test_round_the_corner_from_each_other_seats_the_other_at_the_end_said():
    p = api.plan("dining", "It's just me and my dad tonight and his hearing isn't what it was, "
                 "so we'd like to sit round the corner from each other: me on the long side as "
                 "usual, him at the right-hand end of the table.", DINING_TWO)
    assert not p.warnings  # his hearing is a reason; my seat is said as usual
    assert sorted(s["edge"] for s in p.understanding["seats"]) == ["front", "right"]


def test_a_thing_turned_away_from_pointing_at_another_is_turned_not_the_other_unwanted():
    p = api.plan("dressing", "lay the makeup brush sideways in front of the palette, running "
                 "along the edge of the table rather than pointing at the mirror", DRESSING)
    assert {(tuple(w.objects), w.detail["axis"]) for w in wishes(p, "turned")} == {
        (("makeup_brush",), "width")}
    assert wishes(p, "front") and not wishes(p, "unwanted") and not p.warnings


def test_each_of_the_back_corners_and_clearing_a_patch_are_read_as_said():
    p = api.plan("coffee", "One candle in each of the back corners, please, left and right.",
                 COFFEE)
    assert {(w.objects[0], w.detail["lr"]) for w in wishes(p, "corner")} == {
        ("candle_1", "left"), ("candle_2", "right")}
    p = api.plan("coffee", "Clear a patch in the middle of the table, about 40 cm square, with "
                 "nothing at all in it.", COFFEE)
    (w,) = wishes(p, "clear_region")
    assert w.detail["width"] == w.detail["depth"] and not wishes(p, "clear_centre")
    assert not p.warnings


def test_the_small_one_and_the_medium_one_are_the_kinds_things_by_their_size():
    p = api.plan("dressing", "the big perfume hides the labels on the little ones. can it go "
                 "at the back, behind the small one and the medium one?",
                 ["mirror", "perfume_small", "perfume_medium", "perfume_large", "palette"])
    (w,) = wishes(p, "behind")
    assert (w.objects, w.targets) == (["perfume_large"], ["perfume_small", "perfume_medium"])
    assert not p.warnings  # hiding the labels is why


def test_a_part_of_a_thing_stands_for_it_and_a_custom_is_a_reason():
    p = api.plan("dining", "Could the glass go where it would in a proper restaurant, just "
                 "above the tip of the knife?", DINING_TWO[:6])
    (w,) = wishes(p, "behind")
    assert (w.objects, w.targets) == (["glass_1"], ["knife_1"]) and not p.warnings


def test_on_the_table_itself_is_on_nothing_and_before_a_place_is_no_place():
    p = api.plan("dining", "The fork can just lie on the table on its own.", DINING_TWO[:6])
    (w,) = wishes(p, "not_on")
    assert w.objects == ["fork_1"] and "napkin_1" in w.targets and not p.warnings
    assert "on_top_of" not in {g.relation for g in p.relations if "fork_1" in g.objects}
    p = api.plan("coffee", "put the vase on the table in the middle", COFFEE)
    assert [w.kind for w in p.wishes] == ["centre"] and not p.warnings


def test_in_the_middle_said_with_a_place_in_front_is_the_middle_across():
    p = api.plan("study", "i do CAD all day, the mouse matters way more than the keys. put the "
                 "mouse right in front of me in the middle and slide the keyboard off to the "
                 "left of it", STUDY)
    (w,) = wishes(p, "centre")
    assert w.detail["only"] == "across" and not p.warnings


def test_kinds_said_in_other_words_are_read_alike():
    skincare = ["mirror", "moisturiser", "cleanser", "serum", "perfume_small", "perfume_large"]
    p = api.plan("dressing", "The most small bottle from my skincare, please bring it to the "
                 "front of the table, near to me.", skincare)
    assert {tuple(w.objects) for w in p.wishes} == {("serum",)}  # not the small perfume
    p = api.plan("coffee", "Would it be possible to keep the tray a good half a foot in from "
                 "all four sides of the table? The toddler's cruising round it and grabs "
                 "anything near the edge.", COFFEE)
    assert [w.kind for w in p.wishes] == ["clear_edges"] and not p.warnings
    p = api.plan("dressing", "Could the hairbrush be given a quarter turn?", DRESSING)
    assert [w.detail["axis"] for w in wishes(p, "turned")] == ["quarter"]
    p = api.plan("coffee", "reckon the tray would fit better running lengthways out from the "
                 "couch - long side going front to back. can you swing it round?", COFFEE)
    assert {w.detail["axis"] for w in wishes(p, "turned")} == {"depth", "quarter"}
    assert not p.warnings
    p = api.plan("dressing", "give the palette 3 fingers of space all round, nothing closer",
                 DRESSING)
    (w,) = wishes(p, "distance")
    assert w.objects == ["palette"] and w.detail["metres"] == pytest.approx(0.06)
    assert not p.warnings
    p = api.plan("dressing", "please keep the mirror one hand's width away from each edge of "
                 "the table, all around", DRESSING)
    (w,) = wishes(p, "clear_edges")
    assert w.detail["metres"] == 0.09 and not p.warnings


def test_more_words_for_someone_elses_seat_and_for_touching_and_turning():
    p = api.plan("study", "my son's gonna sit at the right hand end of the desk doing homework "
                 "on the laptop, so can the laptop go in front of him?", STUDY)
    (w,) = wishes(p, "corner")
    assert (w.objects, w.detail["lr"]) == (["laptop"], "right") and not p.warnings
    p = api.plan("coffee", "Nan always sits in the armchair at the left end of the coffee table "
                 "and she's the one who drives the telly, so the remote in front of her please",
                 COFFEE)
    (w,) = wishes(p, "corner")
    assert (w.objects, w.detail["lr"]) == (["remote_controller"], "left") and not p.warnings
    p = api.plan("study", "Could the mug sit right up against the laptop, almost touching? "
                 "saves me stretching across", STUDY)
    (w,) = wishes(p, "distance")
    assert (w.objects, w.targets) == (["mug"], ["laptop"]) and not p.warnings
    p = api.plan("dining", "table for 1 pls. can u lay the knife sideways so it runs left to "
                 "right, parallel w the edge? pointing at me is weird", DINING_TWO[:6])
    assert {w.detail["axis"] for w in wishes(p, "turned")} == {"width"} and not p.warnings
    p = api.plan("study", "lamp in the back left corner n the mug rite in front of it thx",
                 STUDY)
    assert {w.kind for w in p.wishes} == {"corner", "front"} and not p.warnings


def test_a_corner_is_the_outer_quarter_each_way_or_pushed_to_both_edges():
    p = api.plan("study", "put the mug in the back left corner", STUDY)
    (w,) = wishes(p, "corner")
    rest = {n: (1.2 + 0.3 * i, 0.3) for i, n in enumerate(STUDY)}
    assert check_wishes([w], posed(STUDY, {**rest, "mug": (0.4, 1.65)}))[0].held
    assert not check_wishes([w], posed(STUDY, {**rest, "mug": (0.4, 1.3)}))[0].held  # mid-way


def test_the_centre_where_everyone_can_reach_it_stays_the_centre():
    p = api.plan("coffee", "the vase goes in the centre where everyone can reach it", COFFEE)
    (w,) = wishes(p, "centre")
    assert not w.detail.get("only")  # within everyone's reach is why, not a place in front


def test_a_request_to_hide_a_thing_and_people_sitting_along_an_edge_are_no_reasons_or_turns():
    p = api.plan("coffee", "Hide the keys behind the vase, I don't want them on show.", COFFEE)
    assert [w.kind for w in p.wishes] == ["behind"]  # a request, not what hides what
    p = api.plan("dining", "Dinner for two - we'd like to sit side by side along my edge of "
                 "the table rather than facing each other across it.", DINING_TWO)
    assert not wishes(p, "turned")  # people sit and face; things lie, run and point


@pytest.mark.parametrize("said", [
    "Would you mind setting my place on the far side of the table tonight?",
    "do my place over on the opposite side of the table, I want to see the garden",
    "move my setting to the back side of the table please",
])
def test_my_place_set_at_another_side_seats_me_there(said):
    one = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1"]
    p = api.plan("dining", said, one)
    assert [x["seat"] for x in p.understanding["persons"]] == ["back"]
    assert "near_back_edge(serving_plate_1)" in {str(g) for g in p.relations}


def test_a_user_at_the_far_side_of_the_desk_gets_the_layout_turned_to_face_them():
    p = api.plan("study", "I'll work from the back side of the desk today. Put the mug in "
                          "front of me.", STUDY)
    rel = {str(g) for g in p.relations}
    assert {"back_half(keyboard)", "near_front_edge(monitor)",
            "left_of(mouse, keyboard)"} <= rel  # a right-hander's mouse on their right
    assert "near_back_edge(mug)" in {str(g) for g in p.explicit}
    front = api.plan("study", "Put the mug in front of me.", STUDY)
    assert "front_half(keyboard)" in {str(g) for g in front.relations}
