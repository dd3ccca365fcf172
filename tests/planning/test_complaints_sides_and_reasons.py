"""Kinds of language heldout6's misses (``benchmarks/requests/heldout6``, held out at Stop 54,
a development set since) and kinds9 (written by a helper before these mechanisms) found
unread or misread: a complaint of how near two things stand said as the wish's opposite, the
reasons a request gives (by kind), body measures said as widths and hedged ('or so', 'a good
foot'), a distance from the speaker, the side of another thing said after 'beside' or as its
possessive, a thing kept in a region where it already stands, and a role a thing plays.
Each is asserted on the wish it makes and, where it is judged, on a layout."""

from __future__ import annotations

import re

from setitup import api
from setitup.models import Scene
from setitup.planning import grammar
from setitup.robot import SCALE
from setitup.wishes import check_wishes

STUDY = ["monitor", "laptop", "keyboard", "mouse", "lamp", "mug"]
COFFEE = ["tray", "keys", "remote_controller", "vase", "candle_1", "candle_2"]
DINING = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1"]


def wishes(p, kind: str) -> list:
    return [w for w in p.wishes if w.kind == kind]


def relations(p) -> set[tuple[str, ...]]:
    return {(g.relation, *g.objects) for g in p.relations}


def posed(names: list[str], poses: dict[str, tuple[float, float]]) -> Scene:
    return Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": n, "size": [0.2, 0.2], "pose": [*poses[n], 0.0]} for n in names]})


def test_a_complaint_that_two_things_are_too_close_asks_for_more_room_not_for_them_together():
    for text in ("the mug is too close to the laptop", "the mug's practically touching the "
                 "laptop"):
        p = api.plan("study", text, STUDY)
        (w,) = wishes(p, "distance")
        assert (w.objects, w.targets) == (["mug"], ["laptop"]), text
        assert w.detail["at_least"] > 0 and "at_most" not in w.detail, text
        assert not wishes(p, "next"), text
        # more room, and the mug keeps the family's place for it
        assert ("near_right_edge", "mug") in relations(p), text
    p = api.plan("dining", "the glass is way too far from my plate", DINING)
    (w,) = wishes(p, "next")
    assert (w.objects, w.targets) == (["glass_1"], ["serving_plate_1"])
    p = api.plan("study", "the lamp is way too far from me", STUDY)
    assert [w.objects for w in wishes(p, "reach")] == [["lamp"]]


def test_the_reasons_a_request_gives_are_read_by_kind_and_ask_for_nothing():
    for text, kind in (("the remote keeps getting buried under the keys", "habit of a thing"),
                       ("that old bulb gets properly hot", "what a thing gets like"),
                       ("i'm chronically late in the mornings", "how we are of late"),
                       ("i'd actually see the time", "what it lets us do"),
                       ("there are dried flowers in the vase at the moment",
                        "what is there now"),
                       ("i get nervous with naked flames that close", "how it makes us feel"),
                       ("i run the laptop as a second screen now", "what it serves as"),
                       ("my hand hits always the arrow keys", "habit of someone")):
        assert grammar.reason_kind(text) == kind, text
    for text in ("please keep everything off that join", "keep it on the tray",
                 "just keep them together", "i'm sitting at the left end"):
        assert grammar.reason_kind(text) is None, text
    p = api.plan("coffee", "remote keeps gettin buried on the tray under the keys n stuff. "
                 "leave it lying on the table just off the right end of the tray insted", COFFEE)
    assert not wishes(p, "on"), "a complaint of where it is now is no wish to put it there"
    assert [(w.objects, w.targets) for w in wishes(p, "right")] == [
        (["remote_controller"], ["tray"])]
    assert ("on_top_of", "remote_controller", "tray") not in relations(p)
    assert not p.warnings


def test_a_reason_said_after_and_in_one_clause_is_its_own_clause():
    p = api.plan("study", "The lamp's practically touching the monitor and that old bulb gets "
                 "properly hot. Could you give it a hand or so of clear space from the screen?",
                 STUDY)
    assert not p.warnings
    assert {(tuple(w.objects), tuple(w.targets)) for w in wishes(p, "distance")} == {
        (("lamp",), ("monitor",))}


def test_body_measures_said_as_widths_and_hedged_measures_read_as_people_mean_them():
    p = api.plan("dining", "keep the glass within a palm's width of the plate", DINING)
    (w,) = wishes(p, "distance")
    assert w.detail["at_most"] == round(0.08 / SCALE, 4)
    p = api.plan("coffee", "could each candle be kept a good foot away from the vase", COFFEE)
    (w,) = wishes(p, "distance")
    assert (w.objects, w.targets) == (["candle_1", "candle_2"], ["vase"])
    assert w.detail["at_least"] == round(0.3048 / SCALE, 4)
    p = api.plan("study", "the lamp needs a hand or so of clear space from the monitor", STUDY)
    (w,) = wishes(p, "distance")
    assert "at_least" in w.detail and "about" not in w.detail
    p = api.plan("study", "the mouse is too close at the keyboard. please keep it on the right "
                 "but with minimum 10 cm space between them", STUDY)
    said = [w for w in wishes(p, "distance") if w.detail.get("said") == "10 cm"]
    assert {(tuple(w.objects), tuple(w.targets)) for w in said} == {(("mouse",), ("keyboard",))}
    p = api.plan("study", "if the laptop sat to the left of the monitor rather than in front of "
                 "it", STUDY)
    assert not wishes(p, "distance"), "'than in front' says no inch"


def test_a_distance_from_the_speaker_is_judged_from_their_seat():
    for text in ("keep the lamp within 50cm of me",
                 "bring the lamp in so its within about 50cm of me"):
        p = api.plan("study", text, STUDY)
        (w,) = wishes(p, "distance")
        assert w.detail.get("person") and w.detail["at_most"] == round(0.5 / SCALE, 4), text
        assert w.objects == ["lamp"] and not p.warnings, text
    (w,) = wishes(api.plan("study", "keep the lamp within 50cm of me", STUDY), "distance")
    near = {n: (0.3 + 0.4 * i, 1.8) for i, n in enumerate(STUDY)} | {"lamp": (1.5, 0.5)}
    far = near | {"lamp": (2.8, 1.9)}
    assert check_wishes([w], posed(STUDY, near))[0].held
    assert not check_wishes([w], posed(STUDY, far))[0].held


def test_the_side_said_after_beside_is_the_side_of_the_thing_beside_not_of_the_table():
    for text in ("put the laptop beside the monitor on the left",
                 "I'd like the laptop sitting beside the monitor on the monitor's left"):
        p = api.plan("study", text, STUDY)
        (w,) = wishes(p, "next")
        assert (w.objects, w.targets, w.detail.get("side")) == (["laptop"], ["monitor"],
                                                                 "left"), text
        assert not wishes(p, "half"), f"{text}: neither is sent to the table's left half"
        assert ("left_of", "laptop", "monitor") in relations(p)
    p = api.plan("coffee", "move the vase down to the tray's left, alongside it", COFFEE)
    assert {(tuple(w.objects), tuple(w.targets), w.detail.get("side"))
            for w in wishes(p, "next")} == {(("vase",), ("tray",), "left")}


def test_a_thing_kept_in_a_region_keeps_the_rest_of_its_place():
    p = api.plan("study", "please keep the mouse on the right side", STUDY)
    assert {("right_half", "mouse"), ("right_of", "mouse", "keyboard")} <= relations(p)
    moved = api.plan("study", "put the mouse on the right side", STUDY)
    assert ("right_of", "mouse", "keyboard") not in relations(moved)


def test_a_role_a_thing_plays_is_no_mention_of_another_thing():
    p = api.plan("study", "I run the laptop as a second screen now, so I'd like it beside the "
                 "monitor", STUDY)
    assert [(w.objects, w.targets) for w in wishes(p, "next")] == [(["laptop"], ["monitor"])]
    assert not re.search(r"monitor.*monitor", " ".join(w.text for w in p.wishes))


DRESSING = ["mirror", "perfume_small", "perfume_medium", "perfume_large", "moisturiser",
            "cleanser", "serum", "palette", "lipstick", "makeup_brush", "hairbrush",
            "jewellery_box", "watch"]
DINING_TWO = [*DINING, "serving_plate_2", "napkin_2", "fork_2", "knife_2", "spoon_2", "glass_2"]


def test_a_whole_group_goes_down_an_end_keeping_its_own_shape():
    for text in ("Could my whole place setting go down the left end of the table, please?",
                 "Kindly shift my full place setting to the left-hand end only."):
        p = api.plan("dining", text, DINING)
        (w,) = wishes(p, "end")
        assert set(w.objects) == set(DINING) and w.detail["side"] == "left", text
        rels = relations(p)
        assert ("left_of", "napkin_1", "serving_plate_1") in rels, f"{text}: the setting's shape"
        assert ("near_left_edge", "serving_plate_1") not in rels, "that half, not all by the edge"
    p = api.plan("dressing", "could you shove all my skincare down the right end", DRESSING)
    (w,) = wishes(p, "end")
    assert set(w.objects) == {"moisturiser", "cleanser", "serum"} and w.detail["side"] == "right"


def test_things_gathered_in_one_pile_stand_biggest_at_the_bottom():
    p = api.plan("coffee", "keys n remote in one pile in the front left corner thx", COFFEE)
    (w,) = wishes(p, "stack")
    assert w.objects == ["remote_controller", "keys"] and not p.warnings
    p = api.plan("dining", "Don't bother putting a napkin out at each place. Just stack both of "
                 "them in one pile at the left end of the table.", DINING_TWO)
    (w,) = wishes(p, "stack")
    assert set(w.objects) == {"napkin_1", "napkin_2"}
    assert not p.understanding["unwanted"], "napkins a later wish places are wanted"
    p = api.plan("dressing", "Could you pop the palette on top of the jewellery box, so the two "
                 "make one stack in the front left corner?", DRESSING)
    assert {tuple(w.objects) for w in wishes(p, "corner")} == {("palette", "jewellery_box")}


def test_room_from_an_edge_said_as_between_a_thing_and_the_edge():
    p = api.plan("dressing", "Can you bring it forward so there's about 4 inches between the "
                 "mirror and the back edge?", DRESSING)
    (w,) = wishes(p, "distance")
    assert (w.objects, w.detail["edge"]) == (["mirror"], "back") and "about" in w.detail
    p = api.plan("dressing", "The little perfume is the one I use every morning, so I'd love it "
                 "no more than a foot from where I sit.", DRESSING)
    (w,) = wishes(p, "distance")
    assert w.objects == ["perfume_small"] and w.detail.get("person")


def test_a_line_across_the_table_said_before_is_kept_clear_of_every_footprint():
    p = api.plan("dining", "We've pulled the extension leaf out and there's a ridge where it "
                 "joins, running front to back right down the middle of the table. Please keep "
                 "everything off that join - glasses wobble on it.", DINING_TWO)
    (w,) = wishes(p, "clear_region")
    assert (w.detail["region"], w.detail["axis"]) == ("line", "depth") and not p.warnings
    on = {n: (0.3 + 0.2 * i, 0.5) for i, n in enumerate(DINING_TWO)}  # spans x = 1.5
    off = {n: ((0.3 if i < 6 else 1.8) + 0.2 * (i % 6), 0.5) for i, n in enumerate(DINING_TWO)}
    assert not check_wishes([w], posed(DINING_TWO, on))[0].held
    assert check_wishes([w], posed(DINING_TWO, off))[0].held


def test_a_region_said_in_keep_it_clear_is_the_region_kept_clear():
    p = api.plan("dining", "Keep the right half of the table clear please", DINING)
    (w,) = wishes(p, "clear_region")
    assert (w.detail["region"], w.detail["half"]) == ("half", "right")
    p = api.plan("coffee", "could the left third of the table be kept completely empty?", COFFEE)
    (w,) = wishes(p, "clear_region")
    assert (w.detail["region"], w.detail["fside"], w.detail["part"]) == ("fraction", "left",
                                                                          "third")


COFFEE_ALL = [*COFFEE, "magazine_1", "magazine_2", "magazine_3", "magazine_4"]


def test_a_line_made_to_run_front_to_back_is_a_line_that_way_not_each_thing_turned():
    p = api.plan("coffee", "The vase and the two candles, could they make a line running from "
                 "the front to the back of the table instead of across it?", COFFEE)
    (w,) = wishes(p, "sequence")
    assert set(w.objects) == {"vase", "candle_1", "candle_2"} and w.detail["axis"] == "depth"
    assert not wishes(p, "turned")
    p = api.plan("coffee", "The two candles and the vase make a row straight across my view of "
                 "the television. Please turn that row so it runs from the front of the table to "
                 "the back, each one behind the one before.", COFFEE)
    (w,) = wishes(p, "sequence")
    assert w.detail["axis"] == "depth" and not p.warnings
    p = api.plan("study", "I'd like the mouse, the mug and the lamp lined up along the "
                 "right-hand edge of the desk: mouse nearest me, then the mug, then the lamp.",
                 STUDY)
    assert not wishes(p, "row"), "the line along the edge is that line, not a row across"


def test_turning_said_then_which_way_is_the_way_said_and_keeps_the_thing_where_it_stands():
    p = api.plan("dressing", "Can you turn the palette sideways, so its long side goes from "
                 "front to back?", DRESSING)
    assert [w.detail["axis"] for w in wishes(p, "turned")] == ["depth"] and not p.warnings
    p = api.plan("study", "turn the laptop, so it runs left to right", STUDY)
    assert [w.detail["axis"] for w in wishes(p, "turned")] == ["width"] and not p.warnings
    p = api.plan("coffee", "turn the magazine pile round sideways so the spines face me",
                 COFFEE_ALL)
    (w,) = wishes(p, "turned")
    assert len(w.objects) == 4 and not p.warnings
    assert ("on_top_of", "magazine_2", "magazine_1") in relations(p), "the pile stays a pile"


def test_nothing_on_a_region_but_some_things_and_what_a_wish_on_everything_excepts():
    p = api.plan("study", "nothing on the back half of the desk except the monitor pls", STUDY)
    (w,) = wishes(p, "clear_region")
    assert w.detail["half"] == "back" and "monitor" not in w.objects and len(w.objects) == 5
    assert not p.understanding["unwanted"], "'nothing on ... except' takes nothing away"
    p = api.plan("study", "Would you be so kind as to keep the front half of the desk free for "
                 "my notebook? Apart from the keyboard and mouse, everything else should go "
                 "back past the middle.", STUDY)
    (clear,) = wishes(p, "clear_region")
    assert set(clear.objects) == {"monitor", "laptop", "lamp", "mug"}
    (back,) = wishes(p, "half")
    assert back.detail["half"] == "back" and set(back.objects) == set(clear.objects)
    assert not wishes(p, "away") and not p.warnings, "'apart from' there is no 'away from'"


def test_a_list_typed_without_commas_and_real_words_that_are_no_typos():
    p = api.plan("dining", "so all the knives forks n spoons go in the centre of the table plz, "
                 "not at the places", DINING_TWO)
    (w,) = wishes(p, "centre")
    assert set(w.objects) == {"knife_1", "knife_2", "fork_1", "fork_2", "spoon_1", "spoon_2"}
    assert not p.understanding["unwanted"], "'the places' are no plates"


def test_off_one_thing_and_left_of_it_and_what_stands_on_a_thing_going_with_it():
    p = api.plan("dining", "take the fork off the napkin n put it just left of the napkin",
                 DINING)
    assert [(w.objects, w.targets) for w in wishes(p, "left")] == [(["fork_1"], ["napkin_1"])]
    p = api.plan("coffee", "Kindly shift the tray along with all the things kept on it to the "
                 "back right corner of the coffee table.", COFFEE)
    (w,) = wishes(p, "corner")
    assert w.objects == ["tray"] and not p.warnings
    assert ("on_top_of", "keys", "tray") in relations(p)


def test_things_too_tight_together_and_the_kind_word_said_again_stands_for_them():
    p = api.plan("dressing", "The perfume bottles are standing too tight together, when I lift "
                 "one the other ones also fall. Please do keep at least two fingers of space "
                 "between each of the bottles.", DRESSING)
    perfumes = {"perfume_small", "perfume_medium", "perfume_large"}
    assert {frozenset(w.objects) for w in wishes(p, "distance")} == {frozenset(perfumes)}, \
        "'the bottles' are the perfume bottles, not the skincare too"
    assert all(w.detail.get("apart") for w in wishes(p, "distance")) and not p.warnings


def test_things_picked_up_together_is_a_habit_not_a_row():
    coffee = ["tray", "keys", "remote_controller", "vase", "magazine_1", "magazine_2"]
    p = api.plan("coffee", "Put the remote on top of the magazines. Every evening I pick up a "
                 "magazine and the remote together.", coffee)
    assert not [w for w in p.wishes if w.kind in ("together", "row")]
    readings = [r for c in p.understanding["clauses"] for r in c.get("readings", [])]
    assert any("what is used together" in r for r in readings)
