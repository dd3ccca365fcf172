"""An edge touched (a person's own, or after an end), a half held by the whole footprint, a
bare way moved, a measured move, a clearance from the table's centre, a margin from every
edge, halfway between two things, a part of a pile counted off and the rest, things that
stay (heldout11's and kinds14's kinds of language; each test writes its own request)."""

from tests.planning.helpers import ONE, plan, texts, wishes

TWO = [*ONE, "serving_plate_2", "napkin_2", "fork_2", "knife_2", "spoon_2", "glass_2"]


def test_a_persons_own_edge_touched_is_that_edge_flush_from_their_seat():
    p = plan("dining", "My aunt is coming. Could her plate be brought right up to her edge of "
                       "the table, touching it?", TWO)
    (edge,) = wishes(p, "edge")
    assert edge.objects == ["serving_plate_2"]
    assert (edge.detail["table_edge"], edge.detail.get("flush")) == ("back", "yes")
    assert "near_back_edge(serving_plate_2)" in texts(p.explicit)
    assert not any("touching" in w or "edge" in w for w in p.warnings)


def test_touching_said_after_an_edge_makes_it_flush():
    p = plan("dining", "pull my plate right down to the edge so its touching it", ONE)
    (edge,) = wishes(p, "edge")
    assert (edge.detail["table_edge"], edge.detail.get("flush")) == ("front", "yes")
    assert not any("touching" in w for w in p.warnings)
    near = plan("dining", "put my plate near the front edge", ONE)
    assert not wishes(near, "edge")[0].detail.get("flush")


def test_a_thing_laid_lengthwise_along_an_edge_lies_against_it_turned():
    p = plan("study", "Would you mind laying the keyboard lengthwise along the desk's left "
                      "edge?")
    (edge,) = wishes(p, "edge")
    assert (edge.detail["table_edge"], edge.detail.get("flush")) == ("left", "yes")
    assert [w.detail["axis"] for w in wishes(p, "turned")] == ["depth"]


def test_none_of_it_past_the_middle_is_the_half_it_moves_to_wholly():
    p = plan("study", "Could the monitor shift left until none of it is past the middle of "
                      "the desk?")
    (half,) = wishes(p, "half")
    assert (half.objects, half.detail["half"], half.detail.get("wholly")) == (
        ["monitor"], "left", "yes")
    assert not p.warnings
    whole = plan("study", "put the lamp entirely in the right half")
    assert [w.detail.get("wholly") for w in wishes(whole, "half")] == ["yes"]
    part = plan("study", "put the lamp in the right half")
    assert [w.detail.get("wholly") for w in wishes(part, "half")] == [None]


def test_a_bare_way_after_a_verb_of_moving_is_a_shift_that_way():
    for text, way in (("slide the mug right a bit", "right"), ("move the monitor left", "left"),
                      ("Could the lamp shift left?", "left")):
        p = plan("study", text)
        assert [w.detail["dir"] for w in wishes(p, "shift")] == [way], text
    # 'right' as a word of degree, not a way
    assert not wishes(plan("study", "the lamp right next to the mug"), "shift")


def test_a_measured_move_is_a_shift_by_that_much_and_the_others_stay():
    p = plan("dining", "there's a table leg where my knees go. slide my whole setting about "
                       "30cm to the right pls, hers stays where it is", TWO)
    (shift,) = wishes(p, "shift")
    assert set(shift.objects) == set(ONE)
    assert (shift.detail["dir"], shift.detail["metres"]) == ("right", 0.3)
    assert "about" in shift.detail
    assert not any("hers stays" in w or "slide" in w for w in p.warnings)
    # a measure to the side *of* a thing is a place by it, not a move
    assert not wishes(plan("dining", "put the glass 10 cm to the right of the plate", ONE),
                      "shift")


def test_a_clearance_from_the_tables_centre_is_a_distance_from_that_point():
    p = plan("dining", "We're doing fondue tonight. Would you mind keeping everything else a "
                       "foot or more clear of that very center?", TWO)
    (d,) = wishes(p, "distance")
    assert set(d.objects) == set(TWO)
    assert (d.detail["point"], d.detail["metres"]) == ("centre", 0.3048)
    assert "at_least" in d.detail
    assert not any("keeping" in w for w in p.warnings)


def test_a_margin_from_every_edge_said_as_inside_or_nothing_within_keeps_all_clear():
    for text in ("Please keep every item minimum 10 cm inside from all the edges of the desk.",
                 "there should be nothing within 4 inches of any edge of the desk"):
        (clear,) = wishes(plan("study", text), "clear_edges")
        assert set(clear.objects) == {"monitor", "laptop", "keyboard", "mouse", "lamp", "mug"}
        assert clear.detail["at_least"] > 0.3, text


def test_halfway_between_with_the_same_gap_each_side_is_between_halfway():
    p = plan("study", "Could you set the laptop exactly halfway between the keyboard and the "
                      "monitor, with the same gap in front of it as behind it?")
    (between,) = wishes(p, "between")
    assert (between.objects, between.targets) == (["laptop"], ["keyboard", "monitor"])
    assert between.detail.get("halfway") == "yes"
    assert not p.warnings
    said = plan("study", "put the laptop halfway between the keyboard and the monitor")
    assert wishes(said, "between")[0].detail.get("halfway") == "yes"
    room = plan("study", "the lamp between the mug and the monitor, with as much room on its "
                         "left as on its right")
    assert wishes(room, "between")[0].detail.get("halfway") == "yes"
    plain = plan("study", "put the laptop between the keyboard and the monitor")
    assert not wishes(plain, "between")[0].detail.get("halfway")


def test_two_of_a_pile_counted_off_and_the_other_two_are_the_top_two_and_the_rest():
    p = plan("coffee", "I've finished two of the magazines and I'm passing them on. Could you "
                       "lay those two on the tray, and keep the other two stacked up?")
    (on,) = wishes(p, "on")
    assert (on.objects, on.targets) == (["magazine_3", "magazine_4"], ["tray"])
    (stack,) = wishes(p, "stack")
    assert stack.objects == ["magazine_1", "magazine_2"]


def test_the_kind_word_said_again_after_one_of_them_is_all_of_them():
    p = plan("coffee", "my hair caught one of the candles. both candles at least 70 cm from "
                       "me")
    (d,) = wishes(p, "distance")
    assert d.objects == ["candle_1", "candle_2"]
    assert not any("names 2 things" in w for w in p.warnings)


def test_the_tables_middle_said_with_its_name_is_the_centre():
    p = plan("coffee", "Could the magazines sit out in the table's middle, still in one stack?")
    assert wishes(p, "centre") and wishes(p, "stack")
    assert not any("middle" in w for w in p.warnings)


def test_an_end_then_its_edge_touched_is_that_edge_flush():
    p = plan("coffee", "The sofa is at the right end of the table. Could the remote come off "
                       "the tray and go right at that end, up against the edge?")
    (edge,) = wishes(p, "edge")
    assert (edge.objects, edge.detail["table_edge"], edge.detail.get("flush")) == (
        ["remote_controller"], "right", "yes")
    assert wishes(p, "not_on")
    alone = plan("coffee", "put the vase at the left end, right up against the edge")
    assert [(w.kind, w.detail.get("table_edge")) for w in alone.wishes] == [("edge", "left")]


def test_fronts_said_on_an_edge_are_each_on_that_edge_touching_it():
    p = plan("dressing", "The jewellery box, the palette and the hairbrush should all sit with "
                         "their fronts right on the table's front edge, level with each other.")
    (edge,) = wishes(p, "edge")
    assert set(edge.objects) == {"jewellery_box", "palette", "hairbrush"}
    assert (edge.detail["table_edge"], edge.detail.get("flush")) == ("front", "yes")
    # 'level' is of the fronts, which the edge makes level: no row of centres at one depth
    # (a 0.6-deep hairbrush and a 0.25-deep palette cannot keep both)
    assert not wishes(p, "row")
    assert not p.warnings


def test_a_thing_close_to_her_plate_is_by_her_plate_not_the_speakers():
    p = plan("dining", "Her glass please keep on her left side, close to her plate. My glass "
                       "no change.", TWO)
    (near,) = wishes(p, "next")
    assert (near.objects, near.targets) == (["glass_2"], ["serving_plate_2"])
    assert not any("no change" in w for w in p.warnings)


def test_right_up_beside_is_snug_beside():
    p = plan("dressing", "the serum has to sit right up beside the palette. any side is fine")
    (near,) = wishes(p, "next")
    assert (near.objects, near.targets, near.detail.get("snug")) == (["serum"], ["palette"],
                                                                    "yes")
    assert not p.warnings


def test_a_magazine_named_only_to_be_moved_is_no_one_reading():
    p = plan("coffee", "the fan keeps flipping the magazine pages. put my keys on top of the "
                       "pile")
    assert "on_top_of(keys, magazine_4)" in texts(p.relations)
    assert not any(n.startswith("activity read") for n in p.notes)
    assert any(n.startswith("activity read") for n in plan(
        "coffee", "I want to read a magazine").notes)


def test_the_new_readings_parameters_are_the_request_models_so_a_layout_keeps_them():
    import pytest
    from pydantic import ValidationError

    from setitup.planning.asked import wish_of
    from setitup.planning.grammar import Wish as Read

    for kind, detail in (("half", {"half": "left", "wholly": "yes"}),
                         ("between", {"halfway": "yes"}),
                         ("distance", {"at_least": 0.9, "point": "centre"}),
                         ("edge", {"table_edge": "back", "flush": "yes"}),
                         ("shift", {"dir": "right", "about": 0.94, "metres": 0.3})):
        read = Read(kind, ["mug"], "words", (0, 5), targets=["lamp", "monitor"] if
                    kind == "between" else [], detail=dict(detail))
        assert wish_of(read).parameters == detail, kind
    with pytest.raises(ValidationError, match="halfway"):
        wish_of(Read("between", ["mug"], "w", (0, 1), targets=["lamp", "monitor"],
                     detail={"halfway": "halfway"}))


def test_a_move_until_it_meets_an_edge_ends_at_that_edge_touching_it():
    p = plan("study", "push the lamp back till it hits the back edge")
    assert [(w.kind, w.detail.get("table_edge"), w.detail.get("flush")) for w in p.wishes] == [
        ("edge", "back", "yes")]
    mine = plan("study", "pull the mug towards me till its touching my side's edge of the desk")
    assert [(w.kind, w.detail.get("table_edge")) for w in mine.wishes] == [("edge", "front")]
    assert not mine.warnings


def test_their_sides_said_on_an_edge_put_each_on_it_and_level_is_of_those_sides():
    p = plan("study", "Could keyboard and mouse move so that their front edges sit right on "
                      "the front edge of the desk, level with one another?")
    (edge,) = wishes(p, "edge")
    assert set(edge.objects) == {"keyboard", "mouse"}
    assert (edge.detail["table_edge"], edge.detail.get("flush")) == ("front", "yes")
    assert not wishes(p, "row")
    assert not any("level" in w for w in p.warnings)


def test_a_way_said_before_its_measure_is_one_measured_move():
    for text, way in (("Shift the vase back by about 20 cm", "away"),
                      ("move the lamp left by 10 cm", "left")):
        family = "coffee" if "vase" in text else "study"
        (shift,) = wishes(plan(family, text), "shift")
        assert (shift.detail["dir"], "metres" in shift.detail) == (way, True), text


def test_half_of_a_pile_and_the_rest_are_the_top_half_and_the_others():
    p = plan("coffee", "Half the magazines onto the tray, please. The rest stays stacked in "
                       "its corner, same spot as now.")
    (on,) = wishes(p, "on")
    assert (on.objects, on.targets) == (["magazine_3", "magazine_4"], ["tray"])
    assert wishes(p, "stack")[0].objects == ["magazine_1", "magazine_2"]
    assert not p.warnings


def test_it_and_them_stand_for_the_thing_spoken_of_not_the_things_it_was_kept_off():
    p = plan("study", "mouse shouldnt sit on anything, not the laptop, not the keyboard. put "
                      "it at the far left end of the desk up against the edge")
    (edge,) = wishes(p, "edge")
    assert (edge.objects, edge.detail["table_edge"]) == (["mouse"], "left")
    keys = plan("coffee", "Keys off the tray, please, the tray's just for drinks now. Chuck "
                          "them in the front left corner.")
    assert wishes(keys, "corner")[0].objects == ["keys"]


def test_the_whole_of_it_on_one_side_of_the_centre_line_is_that_half_wholly():
    p = plan("coffee", "Vase please slide to left, so that whole of it is standing on left "
                       "side of centre line.")
    (half,) = wishes(p, "half")
    assert (half.objects, half.detail.get("wholly")) == (["vase"], "yes")
    laptop = plan("study", "Would you place the laptop so no part of it is over the middle "
                           "line, all of it on the left?")
    (half,) = wishes(laptop, "half")
    assert (half.objects, half.detail.get("wholly")) == (["laptop"], "yes")


def test_dead_centre_between_and_half_way_from_one_to_another_are_halfway():
    p = plan("dressing", "Pop the watch dead centre between the jewellery box and the palette, "
                         "yeah? Equal space either side of it.")
    (between,) = wishes(p, "between")
    assert (between.targets, between.detail.get("halfway")) == (
        ["jewellery_box", "palette"], "yes")
    assert not p.warnings
    pile = plan("coffee", "The vase I want exactly half way from the tray to the magazines "
                          "pile, same distance to both of them.")
    (between,) = wishes(pile, "between")
    assert between.targets[0] == "tray" and "magazine_1" in between.targets
    assert wishes(pile, "stack")[0].objects == ["magazine_1", "magazine_2", "magazine_3",
                                                "magazine_4"]  # not the tray


def test_clear_of_where_i_sit_and_that_edge_after_a_side_and_the_middle_across():
    seat = plan("dining", "Stand my glass a good 40 centimetres clear of where I sit, please.",
                ONE)
    assert wishes(seat, "distance")[0].detail.get("person")
    sitting = plan("coffee", "Could both candles stay two feet or more from where I'm sitting?")
    assert wishes(sitting, "distance")[0].objects == ["candle_1", "candle_2"]
    far = plan("coffee", "The couch is against the far side of the table now. Push the vase "
                         "back to that edge so it's touching it. Keep it in the middle left "
                         "to right.")
    assert wishes(far, "edge")[0].detail["table_edge"] == "back"
    assert wishes(far, "centre")[0].detail.get("only") == "across"
    assert not far.warnings


def test_things_said_to_stay_are_a_stay_wish_and_everything_else_is_what_no_wish_moves():
    p = plan("coffee", "move the vase left; the candles stay where they are")
    assert [w.objects for w in wishes(p, "stay")] == [["candle_1", "candle_2"]]
    assert not p.warnings
    rest = plan("coffee", "Shift the vase plus both candles back by about 20 cm, and leave "
                          "everything else exactly where it is.")
    (stay,) = wishes(rest, "stay")
    assert not {"vase", "candle_1", "candle_2"} & set(stay.objects)
    assert {"tray", "keys", "magazine_1"} <= set(stay.objects)
    hers = plan("dining", "slide my whole setting about 30cm to the right pls, hers stays "
                          "where it is", TWO)
    (stay,) = wishes(hers, "stay")
    assert set(stay.objects) == {"serving_plate_2", "napkin_2", "fork_2", "knife_2", "spoon_2",
                                 "glass_2"}
    mine = plan("dining", "Her glass please keep on her left side. My glass no change.", TWO)
    assert [w.objects for w in wishes(mine, "stay")] == [["glass_1"]]
    # a thing moved is not said to stay; leave given to the rest to stay asks no place of it
    assert not wishes(plan("coffee", "move the vase left"), "stay")
    leave = plan("dressing", "Keep the moisturiser, cleanser and serum out of a strip about 30 "
                             "cm wide along the left edge. The other things can stay.")
    assert not wishes(leave, "stay") and not leave.warnings
    creams = plan("dressing", "Keep the moisturiser, cleanser and serum out of a strip about "
                              "30 cm wide along the left edge, and leave everything else "
                              "exactly where it is.")
    (stay,) = wishes(creams, "stay")
    assert not {"moisturiser", "cleanser", "serum"} & set(stay.objects)


def test_a_clearance_from_that_corner_is_a_distance_from_the_corner_said_before():
    p = plan("dressing", "There's a radiator behind the back right corner of my dressing table. "
                         "Please keep all three perfume bottles at least 30 cm from that corner.")
    (d,) = wishes(p, "distance")
    assert (d.detail["point"], d.detail["fb"], d.detail["lr"]) == ("corner", "back", "right")
    assert len(d.objects) == 3


def test_a_thing_said_to_stay_that_the_family_places_by_a_moved_thing_is_said_so():
    p = plan("coffee", "Could the vase go down to the right-hand end? The candles can stay put.")
    assert [w.objects for w in wishes(p, "stay")] == [["candle_1", "candle_2"]]
    assert any("family places candle_1, candle_2 by vase" in w for w in p.warnings)
    alone = plan("coffee", "move the tray to the left end; the candles stay where they are")
    assert not any("family places" in w for w in alone.warnings)
