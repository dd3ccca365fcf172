"""Places said once and pointed back to, things said level, things beside others said in
many ways (heldout8's and kinds11's kinds of language; each test writes its own request)."""

from setitup.planning.instruction import normalise
from tests.planning.helpers import plan, texts


def test_a_colon_says_where_the_thing_its_clause_named_goes():
    p = plan("dressing", "The watch was my grandad's and I want it to stand out: right in the "
                         "middle, in front of the mirror.")
    assert {"centered_table(watch)", "in_front_of(watch, mirror)"} <= texts(p.explicit)


def test_there_points_back_to_a_region_said_though_nothing_was_placed_in_it():
    p = plan("study", "The afternoon sun hits the right end of my desk, so could the mug go "
                      "over there?")
    assert "near_right_edge(mug)" in texts(p.explicit)
    corner = plan("study", "My printer stands just off the front left corner of the desk. Put "
                           "the lamp there.")
    assert {"near_front_edge(lamp)", "near_left_edge(lamp)"} <= texts(corner.explicit)


def test_that_spot_points_back_to_a_place_by_a_thing():
    p = plan("coffee", "There's a gap just behind where the vase stands. The remote can go in "
                       "that spot.")
    assert "behind(remote_controller, vase)" in texts(p.explicit)


def test_the_furniture_word_is_not_an_object():
    p = plan("dressing", "The left end of my vanity gets the light, so I'd like the lipstick "
                         "over there.")
    assert "on_top_of(lipstick, mirror)" not in texts(p.explicit)
    assert "near_left_edge(lipstick)" in texts(p.explicit)


def test_an_end_gives_way_to_its_half_for_a_thing_with_another_beside_it_there():
    p = plan("dressing", "Put the hairbrush at the left end, snug against the jewellery box on "
                         "its right-hand side.")
    rel = texts(p.explicit)
    assert "right_of(hairbrush, jewellery_box)" in rel
    assert "left_half(hairbrush)" in rel and "near_left_edge(hairbrush)" not in rel


def test_adjacency_said_many_ways_is_beside():
    for said in ("snug against", "nestled beside", "butted up to", "hard up against"):
        p = plan("study", f"Have the mug {said} the lamp, please.")
        assert any(g.relation in ("left_of", "right_of") and g.objects == ["mug", "lamp"]
                   for g in p.explicit), said
    side = plan("study", "Please put the mouse on the left-hand side of the mug.")
    assert "left_of(mouse, mug)" in texts(side.explicit)


def test_the_side_of_an_object_is_beside_it_not_the_tables_half():
    p = plan("study", "Kindly move the mug to the right side of the laptop.")
    assert "right_of(mug, laptop)" in texts(p.explicit)
    assert "right_half(laptop)" not in texts(p.explicit)


def test_a_new_sentences_it_is_the_last_sentences_subject():
    p = plan("study", "These days the mug just holds the pens for the laptop. Can it live "
                      "behind the monitor?")
    assert "behind(mug, monitor)" in texts(p.explicit)


def test_where_a_thing_stands_now_is_no_wish():
    p = plan("study", "The lamp is standing right in front of the monitor. Kindly shift it to "
                      "the left of the monitor.")
    assert "in_front_of(lamp, monitor)" not in texts(p.explicit)
    assert "left_of(lamp, monitor)" in texts(p.explicit)


def test_things_said_level_keep_their_order_and_their_centres_are_judged():
    p = plan("dining", "Could everything sit on one straight line across, their middles all "
                       "level?", ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1",
                                  "glass_1"])
    rel = texts(p.relations)
    assert "left_of(napkin_1, serving_plate_1)" in rel  # the family's order stays
    assert "on_top_of(fork_1, napkin_1)" in rel
    level = [w for w in p.wishes if w.kind == "row" and w.detail.get("lvl")]
    assert level and set(level[0].objects) >= {"glass_1", "serving_plate_1"}
    two = plan("dining", "Put the two glasses level with each other.", [
        "serving_plate_1", "glass_1", "serving_plate_2", "glass_2"])
    assert "horizontally_aligned(glass_1, glass_2)" in texts(two.explicit)
    assert not {"left_of(glass_1, glass_2)", "left_of(glass_2, glass_1)"} & texts(two.explicit)


def test_each_thing_against_its_own_dish_is_placed_as_that_diner_sees_it():
    p = plan("dining", "Please the glasses, each one put straight behind its own plate.", [
        "serving_plate_1", "glass_1", "serving_plate_2", "glass_2"])
    assert {"behind(glass_1, serving_plate_1)", "in_front_of(glass_2, serving_plate_2)"} <= \
        texts(p.explicit)
    judged = [w for w in p.wishes if w.kind == "behind"]
    assert len(judged) == 2 and judged[0].frame != judged[1].frame


def test_a_holder_said_clear_has_nothing_on_it():
    p = plan("coffee", "Guests are bringing cake on the tray, so it needs to be completely "
                       "clear.")
    rel = texts(p.relations)
    assert "not_on_top_of(keys, tray)" in rel and "on_top_of(keys, tray)" not in rel


def test_the_outside_of_a_thing_is_further_out_than_what_was_put_beside_it():
    p = plan("dressing", "the brush shud be right by the palette, lipstick can go on the "
                         "outside of it")
    (w,) = [w for w in p.wishes if w.kind == "beyond"]
    assert set(w.targets) == {"palette", "makeup_brush"}
    assert "on_top_of(lipstick, palette)" not in texts(p.explicit)


def test_further_out_than_the_last_of_a_row_is_the_rows_new_end():
    p = plan("dining", "Could the knife go at the end of the row, further out than the glass?",
             ["serving_plate_1", "knife_1", "spoon_1", "glass_1"])
    rel = texts(p.relations)
    assert "right_of(knife_1, glass_1)" in rel
    assert "right_of(glass_1, knife_1)" not in rel


def test_the_whole_lot_is_the_things_just_named():
    p = plan("coffee", "Push the vase and both candles back to the far edge. Keep the whole lot "
                       "together.")
    (w,) = [w for w in p.wishes if w.kind == "together"]
    assert set(w.objects) == {"vase", "candle_1", "candle_2"}


def test_articles_left_out_before_a_place_are_read_as_if_said():
    assert normalise("medium on other side, at left end of table") == \
        " medium on the other side, at the left end of the table "
    for fixed in ("in front of the plate", "side by side", "from left to right", "end to end"):
        assert normalise(fixed) == f" {fixed} "


def test_the_one_in_the_middle_of_two_flanking_it_stands_between_them():
    p = plan("dressing", "the big perfume in middle, small one on one side of it and medium on "
                         "other side")
    rel = texts(p.relations)
    assert "between(perfume_large, perfume_small, perfume_medium)" in rel
    assert "centered_table(perfume_large)" not in rel


def test_a_strip_along_an_edge_runs_the_whole_edge():
    p = plan("dressing", "please leave a strip about 20 cm deep along the front with nothing "
                         "in it")
    (w,) = [w for w in p.wishes if w.kind == "clear_region"]
    assert w.detail["at"] == "front" and w.detail["whole"] == "length"


def test_a_thing_sitting_on_top_of_a_pile_is_on_its_top():
    p = plan("coffee", "I'd love a pile of magazines with the candle sitting on top.")
    assert "on_top_of(candle_1, magazine_4)" in texts(p.explicit)


def test_the_other_side_of_a_thing_is_the_side_the_family_does_not_use():
    p = plan("dining", "In my family the napkin is going on other side of plate.",
             ["serving_plate_1", "napkin_1", "fork_1", "knife_1"])
    assert "right_of(napkin_1, serving_plate_1)" in texts(p.explicit)


def test_there_after_a_refusal_keeps_the_region_clear_and_places_nothing_in_it():
    p = plan("study", "My cat sleeps on the left end of the desk, so don't put anything there.")
    assert not [w for w in p.wishes if w.kind == "end"]
    assert [w for w in p.wishes if w.kind == "clear_region"]


def test_a_band_down_the_middle_or_things_kept_out_of_a_strip():
    band = plan("coffee", "Please keep a band about 40 cm wide running front to back down the "
                          "middle, and keep everything off it.")
    (w,) = [w for w in band.wishes if w.kind == "clear_region"]
    assert (w.detail["at"], w.detail["whole"]) == ("centre", "depth")
    some = plan("dressing", "Keep the serum and cleanser out of a strip about 30 cm wide along "
                            "the left edge.")
    (w,) = [w for w in some.wishes if w.kind == "clear_region"]
    assert set(w.objects) == {"serum", "cleanser"} and w.detail["at"] == "left"


def test_a_group_word_after_a_kind_names_all_of_it_and_it_picks_it_up():
    p = plan("dressing", "The perfume line is a faff to reach. Could you bring it forward to the "
                         "front of the table?")
    assert {f"front_half(perfume_{s})" for s in ("small", "medium", "large")} <= texts(p.explicit)


def test_snug_against_is_judged_closer_than_next_to():
    from setitup.wishes import NEAR, SNUG

    p = plan("study", "Have the mug hard up against the lamp.")
    (w,) = [w for w in p.wishes if w.kind == "next"]
    assert w.detail.get("snug") and SNUG < NEAR
    (plain,) = [w for w in plan("study", "Have the mug next to the lamp.").wishes
                if w.kind == "next"]
    assert not plain.detail.get("snug")


def test_what_follows_a_plate_sent_to_the_middle_leaves_its_edge_with_it():
    p = plan("dining", "Put the serving plate bang in the centre of the table.",
             ["serving_plate_1", "knife_1", "spoon_1", "glass_1"])
    rel = texts(p.relations)
    assert "centered_table(serving_plate_1)" in rel
    assert "near_front_edge(glass_1)" not in rel and "right_of(knife_1, serving_plate_1)" in rel


def test_an_objects_name_with_a_letter_left_out_is_still_its_name():
    p = plan("study", "pls move monitr to right end of desk")
    assert "near_right_edge(monitor)" in texts(p.explicit)
    house = plan("study", "my house is cold, put the mug at the left end")  # not the mouse
    assert not any("mouse" in g.objects for g in house.explicit)


def test_a_group_named_as_a_pile_stays_one_pile_pushed_fully_into_a_corner():
    p = plan("coffee", "The magazine pile keeps drifting. Push it fully into the front right "
                       "corner.")
    rel = texts(p.relations)
    assert {"on_top_of(magazine_2, magazine_1)", "on_top_of(magazine_4, magazine_3)"} <= rel
    (corner,) = [w for w in p.wishes if w.kind == "corner"]
    assert corner.detail.get("flush") and set(corner.objects) >= {"magazine_1", "magazine_4"}
    loose = plan("coffee", "Put the vase in the front right corner.")
    (w,) = [w for w in loose.wishes if w.kind == "corner"]
    assert not w.detail.get("flush")


def test_a_move_till_it_touches_a_thing_stops_against_it_on_the_side_it_came_from():
    p = plan("study", "Could you push the mug right back till it's touching the lamp?")
    assert "in_front_of(mug, lamp)" in texts(p.explicit)
    (shift,) = [w for w in p.wishes if w.kind == "shift"] or [None]
    assert shift is None or shift.detail.get("where_said")


def test_a_group_kept_in_its_line_right_back_at_an_edge_keeps_the_familys_order():
    p = plan("coffee", "Shove the vase and both candles right back to the far edge. Keep them "
                       "in their line.")
    rel = texts(p.relations)
    assert {"left_of(candle_1, vase)", "left_of(vase, candle_2)"} <= rel
    edge = [w for w in p.wishes if w.kind == "edge"]
    assert edge and edge[0].detail.get("flush")


def test_a_place_said_without_a_verb_before_a_move_of_it_is_where_it_stands_now():
    p = plan("dining", "im a leftie. that knife and spoon row on the right of my plate - can u "
                       "move it over to the left side of the plate", [
                           "serving_plate_1", "knife_1", "spoon_1"])
    rel = texts(p.explicit)
    assert "left_of(knife_1, serving_plate_1)" in rel
    assert "right_of(knife_1, serving_plate_1)" not in rel and not p.warnings[:0]
    asked = plan("dining", "the knife should be on the right of my plate, can you move it "
                           "closer", ["serving_plate_1", "knife_1", "spoon_1"])
    assert "right_of(knife_1, serving_plate_1)" in texts(asked.explicit)  # a wish, kept


def test_a_sorted_row_sent_to_the_front_keeps_its_order():
    p = plan("dressing", "The perfume line is a faff to reach. Could you bring it forward to the "
                         "front of the table?")
    assert any(g.relation in ("sorted", "sorted_descending") for g in p.relations)


def test_a_corner_said_with_a_size_and_left_clear_is_a_patch_in_that_corner():
    from setitup.wishes import patch_box

    p = plan("study", "theres a crack in the front right corner of the desk, roughly a foot "
                      "square. leave it clear")
    (w,) = [w for w in p.wishes if w.kind == "clear_region"]
    assert w.detail["at"] == "front_right"
    x0, y0, x1, _y1 = patch_box(w.detail, 3.0, 2.0)
    assert x1 == 3.0 and y0 == 0.0 and abs((x1 - x0) - w.detail["width"]) < 1e-9


def test_the_pile_alone_is_not_a_group_named_as_one_pile():
    p = plan("coffee", "I am reading one magazine only these days. Keep that one separate, and "
                       "the other three can remain in the pile.")
    assert not [w for w in p.wishes if w.kind == "stack" and len(w.objects) == 4]


def test_on_top_of_a_pile_is_on_its_top_one():
    p = plan("coffee", "Put the TV remote on top of the magazine pile, please.")
    rel = texts(p.explicit)
    assert "on_top_of(remote_controller, magazine_4)" in rel
    assert "on_top_of(remote_controller, magazine_1)" not in rel
