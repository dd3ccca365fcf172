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
    assert texts(p.explicit) == {f"{r}(perfume_{size})" for size in ("small", "medium", "large")
                                 for r in ("front_half", "near_front_edge")}  # along the front
    assert p.understanding["clauses"][0]["status"] == "understood"


def test_my_thing_at_a_table_for_two_is_the_speakers_own():
    p = plan("dining", "Set the table for two, and put my spoon behind my plate for dessert.")
    assert texts(p.explicit) == {"behind(spoon_1, serving_plate_1)",
                                 "vertically_aligned(spoon_1, serving_plate_1)"}
    both = plan("dining", "Set the table for two, and put the spoons behind the plates.")
    # each spoon behind its own plate as that plate's diner sees it: the guest across the
    # table has hers toward the middle (in front of her plate, as the camera sees it)
    assert {"behind(spoon_1, serving_plate_1)", "in_front_of(spoon_2, serving_plate_2)"} <= \
        texts(both.explicit)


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


def test_where_the_speaker_says_they_sit_is_their_seat():
    p = plan("dining", "Just me tonight, set my place at the left end of the table.")
    assert p.understanding["persons"][0]["seat"] == "left"
    assert p.understanding["seats"][0]["edge"] == "left"
    assert [c["status"] for c in p.understanding["clauses"]] == ["understood", "understood"]
    assert any(w.kind == "seat" for w in p.wishes)
    two = plan("dining", "Dinner for two, I'll sit at the far side.")
    assert two.understanding["seats"][0]["edge"] == "back"
    # a left or right *side* is not an edge: not read as a seat
    side = plan("dining", "Just me; I'll sit on the left side of the table.")
    assert side.understanding["persons"][0].get("seat") is None


def test_the_other_side_for_a_person_of_the_other_hand_is_their_own_hand_side():
    names = [f"{k}_{i}" for i in (1, 2, 3) for k in ("ramen_bowl", "chopsticks", "spoon")]
    p = api.plan("dining", "noodle soup for three: my mum, my dad and me. Dad's a leftie so "
                 "his chopsticks go on the other side", names)
    assert texts(p.explicit) == {"right_of(chopsticks_3, ramen_bowl_3)"}  # the back edge's left
    assert p.warnings == []
    one = api.plan("dining", "Dinner for one. I'm left-handed so my glass goes on the other "
                   "side.", ["serving_plate_1", "fork_1", "knife_1", "glass_1"])
    assert texts(one.explicit) == {"left_of(glass_1, serving_plate_1)"}


def test_a_thing_of_someone_named_is_theirs():
    p = plan("dining", "Table for two, but my guest's plate should be on the right side of the "
                       "table, not straight across from mine.")
    assert texts(p.explicit) == {"right_half(serving_plate_2)"}
    assert p.warnings == []


def test_a_row_along_an_edge_not_in_a_pile():
    p = plan("coffee", "lay the magazines out side by side along the back of the table, not "
                       "in a pile")
    rel = texts(p.explicit)
    assert {f"near_back_edge(magazine_{i})" for i in range(1, 5)} <= rel
    assert "not_on_top_of(magazine_1, magazine_2)" in rel
    assert any(r.startswith("aligned_in_horizontal_line(") for r in rel)
    assert p.warnings == []


def test_a_thing_said_to_go_under_another_carries_it_where_it_fits():
    p = plan("dining", "Table for two please. I'd like my napkin under my knife rather than "
                       "under the fork.")
    rel = texts(p.relations)
    assert "on_top_of(knife_1, napkin_1)" in rel
    assert "not_on_top_of(fork_1, napkin_1)" in rel and "on_top_of(fork_1, napkin_1)" not in rel
    assert [c["status"] for c in p.understanding["clauses"]][1:] == ["understood"] * 2
    # as big as what it is under: in front of it, as one sees the two from above
    desk = plan("study", "the keyboard under the monitor")
    assert texts(desk.explicit) == {"in_front_of(keyboard, monitor)",
                                    "vertically_aligned(keyboard, monitor)"}


def test_rather_than_and_instead_of_rule_out_the_place_after_them():
    for contrast in ("rather than", "instead of"):
        p = plan("coffee", f"the vase at the right end {contrast} in the middle")
        assert "clear_of_centre(vase)" in texts(p.explicit), contrast
        assert {c["status"] for c in p.understanding["clauses"]} == {"understood"}


def test_a_verb_of_moving_between_the_thing_and_its_place_is_read_through():
    for text in ("put the vase down at the right end", "the vase pushed over to the right end",
                 "tidy up with the vase pushed over to the right end"):
        p = plan("coffee", text)
        assert {"near_right_edge(vase)", "central_row(vase)"} <= texts(p.explicit), text
        assert p.warnings == [], text


def test_the_order_said_wins_over_the_order_things_were_named_in():
    p = plan("study", "Please put the monitor and the laptop side by side, with the monitor "
                      "to the right of the laptop.")
    assert texts(p.explicit) == {"horizontally_aligned(monitor, laptop)",
                                 "right_of(monitor, laptop)"}


def test_a_front_to_back_order_takes_the_depth_bands_of_all_but_its_ends():
    p = api.plan("dressing", "perfumes from the smallest at the front to the biggest at the back",
                 ["mirror", "perfume_mini", "perfume_small", "perfume_large"])
    rel = texts(p.relations)
    assert "near_back_edge(perfume_mini)" not in rel
    assert "near_back_edge(perfume_large)" in rel or "back_half(perfume_large)" in rel
    assert {"in_front_of(perfume_mini, perfume_small)",
            "in_front_of(perfume_small, perfume_large)"} <= rel


def test_nothing_near_the_edges_drops_the_defaults_that_keep_things_by_one():
    p = plan("coffee", "Nothing near the edges please, my cat knocks everything off.")
    rel = texts(p.relations)
    assert not any(r.startswith("near_") and r.endswith("_edge(tray)") for r in rel)
    assert "clear_of_edges(tray)" in rel
    gave_way = [d for d in p.relaxed if d["relation"][0].startswith("near_")]
    assert gave_way and "say the opposite" in gave_way[0]["why"]


def test_things_not_wanted_share_the_places_out_of_everyones_way():
    names = [f"{k}_{i}" for i in (1, 2, 3) for k in ("serving_plate", "fork", "knife", "spoon")]
    p = api.plan("dining", "were only having dessert so no forks or knives. 3 people", names)
    aside = [g for g in p.relations if g.objects[0].startswith(("fork", "knife"))
             and g.relation.startswith("near_")]
    corners = {tuple(sorted(r.relation for r in aside if r.objects == g.objects))
               for g in aside}
    assert len(corners) == 2  # six things: two corners, not one pile


def test_swapping_two_things_gives_each_the_others_places():
    one = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1"]
    p = api.plan("dining", "Could you lay a place for one, and swap the knife and spoon round "
                           "so the spoon sits closest to the plate?", one)
    rel = texts(p.relations)
    assert {"right_of(spoon_1, serving_plate_1)", "right_of(knife_1, spoon_1)"} <= rel
    assert "right_of(knife_1, serving_plate_1)" not in rel
    assert {c["status"] for c in p.understanding["clauses"]} == {"understood"}
    # of two diners, each swaps their own
    two = plan("dining", "dinner for two, swap the forks and knives")
    assert {"on_top_of(knife_1, napkin_1)", "on_top_of(knife_2, napkin_2)"} <= texts(
        two.relations)


def test_laying_the_table_or_a_place_places_nothing():
    one = ["serving_plate_1", "fork_1", "knife_1"]
    for text in ("lay the table for one", "could you lay a place for one"):
        p = api.plan("dining", text, one)
        assert p.warnings == [], text


def test_a_pile_moved_whole_stays_a_pile_and_its_place_names_no_person():
    p = plan("coffee", "Could you tidy up the coffee table and keep the magazines at the front "
                       "on my right?")
    rel = texts(p.relations)
    assert {"on_top_of(magazine_2, magazine_1)", "right_half(magazine_1)",
            "front_half(magazine_4)"} <= rel
    assert p.understanding["neighbour_side"] is None and p.understanding["seating"] is None
    # said of a person it is still where they sit
    assert plan("coffee", "movie night for two, my wife on my right").understanding[
        "neighbour_side"] == "right"


def test_the_opposite_end_from_a_thing_is_the_end_away_from_its_side():
    right = plan("study", "Put my coffee mug at the opposite end of the desk from the mouse.")
    assert "near_left_edge(mug)" in texts(right.explicit)
    lefty = plan("study", "I'm left-handed. Put the mug at the other end of the desk to the "
                          "mouse")
    assert "near_right_edge(mug)" in texts(lefty.explicit)


def test_a_swap_said_after_the_things_keeps_what_stands_on_them_and_a_lefties_own_pair():
    desk = plan("study", "Could the mug and the lamp trade places?")
    lamp_place = {str(g).replace("lamp", "mug") for g in plan("study", "set up my desk").relations
                  if g.objects == ["lamp"]}
    assert lamp_place <= texts(desk.relations)
    table = plan("coffee", "swap the tray and the vase over")
    assert "on_top_of(keys, tray)" in texts(table.relations)  # the keys go with the tray
    lefty = plan("dining", "Dinner for two. I'm a leftie, so switch my fork and knife round.")
    assert "left_of(knife_1, serving_plate_1)" in texts(lefty.relations)  # laid for the left


def test_letters_swapped_in_a_word_of_place_or_a_short_word_are_set_right():
    p = plan("study", "cuold you put the lamp rigth next to teh keyboard, thx")
    assert texts(p.explicit) == {"right_of(lamp, keyboard)", "horizontally_aligned(lamp, keyboard)"}
    assert p.warnings == []


def test_nearest_without_to_and_the_one_nearest_are_superlatives():
    for text in ("put the lipstick nearest the mirror",
                 "the lipstick should be the one nearest the mirror"):
        p = api.plan("dressing", text, ["mirror", "lipstick", "palette"])
        assert "horizontally_aligned(lipstick, mirror)" in texts(p.explicit), text
        assert p.warnings == [], text


def test_a_size_said_before_a_thing_picks_the_one_of_that_size():
    names = ["mirror", "perfume_small", "perfume_medium", "perfume_large", "jewellery_box"]
    p = api.plan("dressing", "put the jewellery box under the small perfume", names)
    assert texts(p.explicit) == {"on_top_of(perfume_small, jewellery_box)"}
    big = api.plan("dressing", "the large perfume at the left end", names)
    assert "near_left_edge(perfume_large)" in texts(big.explicit)


def test_as_far_from_as_possible_and_sliding_along_to_a_place_are_read():
    far = plan("coffee", "Could the vase sit as far from the magazines as possible?")
    assert "away_from(vase, magazine_1)" in texts(far.explicit) and far.warnings == []
    slide = plan("study", "slide the laptop along to the right end of the desk")
    assert "near_right_edge(laptop)" in texts(slide.explicit) and slide.warnings == []


def test_put_away_in_a_place_said_is_that_place_not_an_aside_of_its_own():
    for text in ("Tuck the hairbrush away in the back left corner, I hardly use it.",
                 "put the hairbrush away at the left end"):
        p = plan("dressing", text)
        kinds = [w.kind for w in p.wishes if "hairbrush" in w.objects]
        assert "aside" not in kinds and kinds, (text, kinds)
        assert not any("away" in w for w in p.warnings), p.warnings
    aside = plan("dressing", "put the hairbrush away, I hardly use it")
    assert [w.kind for w in aside.wishes if "hairbrush" in w.objects] == ["aside"]


def test_a_negation_no_relation_says_is_judged_on_the_layout_not_warned():
    p = plan("study", "I don't want the lamp standing in front of the monitor.")
    (wish,) = [w for w in p.wishes if w.objects == ["lamp"]]
    assert wish.kind == "front" and wish.negated and wish.targets == ["monitor"]
    assert p.warnings == []
    assert any("judged" in n for n in p.understanding["notes"]), p.understanding["notes"]


def test_above_and_below_a_thing_and_the_top_of_the_table_are_words_of_a_plan():
    one = ["serving_plate_1", "fork_1", "knife_1", "spoon_1", "glass_1", "napkin_1"]
    above = api.plan("dining", "lay the spoon above the plate, dessert style", one)
    assert [(w.kind, w.objects, w.targets) for w in above.wishes] == [
        ("behind", ["spoon_1"], ["serving_plate_1"])]
    below = plan("dressing", "my watch just below the palette please")
    assert [(w.kind, w.targets) for w in below.wishes] == [("front", ["palette"])]
    bottom = plan("study", "could the lamp go at the bottom of the desk?")
    assert [(w.kind, w.detail.get("half")) for w in bottom.wishes] == [("half", "front")]
    on_top = plan("coffee", "put the keys on top of the magazines")
    assert [w.kind for w in on_top.wishes] == ["on"]  # what stands on a thing is 'on' it


def test_one_thing_on_each_side_of_another_is_a_flank_of_the_two():
    for text in ("the candles either side of the vase please",
                 "put a candle on each side of the vase"):
        p = plan("coffee", text)
        (w,) = [w for w in p.wishes if w.kind == "flank"]
        assert w.objects == ["candle_1", "candle_2"] and w.targets == ["vase"], text
        assert {"left_of(candle_1, vase)", "right_of(candle_2, vase)"} <= texts(p.explicit)
    other = plan("dressing", "the lipstick on one side of the palette and the makeup brush "
                             "on the other")
    assert [(w.kind, w.objects) for w in other.wishes] == [
        ("flank", ["lipstick", "makeup_brush"])] and other.warnings == []


def test_how_a_thing_lies_between_it_and_its_place_is_read_through():
    for family, text, kind in (
            ("dining", "leave the napkin rolled up beside the glass", "next"),
            ("dressing", "the hairbrush laid flat behind the jewellery box", "behind"),
            ("study", "laptop folded shut and tucked away at the left end", "end")):
        p = plan(family, text)
        assert [w.kind for w in p.wishes] == [kind] and p.warnings == [], (text, p.warnings)
    stacked = plan("coffee", "the magazines stacked on the left")
    assert [w.kind for w in stacked.wishes] == ["stack", "half"]  # a participle of place stays


def test_a_letter_changed_in_a_things_name_or_a_word_of_place_is_set_right():
    p = plan("dressing", "put the cleamser nezt to the palette")
    assert [(w.kind, w.objects, w.targets) for w in p.wishes] == [
        ("next", ["cleanser"], ["palette"])] and p.warnings == []
    magazines = plan("coffee", "keep the magazimes to the right of the vase")
    assert [w.objects for w in magazines.wishes] == [
        ["magazine_1", "magazine_2", "magazine_3", "magazine_4"]]


def test_a_move_from_the_familys_place_is_a_shift_judged_on_the_layout():
    for text, way in (("push my glass back a bit", "away"),
                      ("bring the lamp closer to me", "closer"),
                      ("nudge the lamp toward the middle", "centre"),
                      ("the lamp a bit further left", "left")):
        p = plan("dining" if "glass" in text else "study", text)
        (w,) = p.wishes
        assert (w.kind, w.detail["dir"]) == ("shift", way), text
        assert p.warnings == [] and any("judged" in n for n in p.understanding["notes"]), text
    back_on = plan("coffee", "put the keys back on the tray")
    assert [(w.kind, w.targets) for w in back_on.wishes] == [("on", ["tray"])]


def test_several_beside_one_thing_stand_in_a_row_going_outward_and_instead_is_no_warning():
    p = plan("dressing", "Could my perfumes go on the left of the mirror instead?")
    beside = [g for g in p.explicit if g.relation == "left_of"]
    assert beside[0].objects[1] == "mirror"
    assert sum(g.objects[1] == "mirror" for g in beside) == 1  # one right beside it
    assert len(beside) == 3 and p.warnings == []


def test_swapping_the_places_of_two_things_and_smack_in_the_middle_are_read():
    swap = plan("dressing", "Can you swap the places of the hairbrush and the jewellery box?")
    assert [(w.kind, w.objects) for w in swap.wishes] == [
        ("swap", ["hairbrush", "jewellery_box"])] and swap.warnings == []
    middle = plan("coffee", "tidy up, tray smack in the middle of the table")
    assert [(w.kind, w.objects) for w in middle.wishes] == [("centre", ["tray"])]
    assert middle.warnings == []


def test_next_to_a_thing_on_its_left_side_puts_the_moved_thing_on_that_side_of_it():
    p = plan("study", "Bring the mouse to the front, next to the laptop on its left side.")
    assert "left_of(mouse, laptop)" in texts(p.explicit)
    assert not any(g.relation.endswith("_of") and g.objects[0] == "laptop" for g in p.explicit)


def test_both_of_them_with_a_place_after_it_are_the_two_things_named_before():
    p = plan("coffee", "The keys go to the right of the remote. Both of them still on the "
                       "tray, please.")
    assert {"on_top_of(keys, tray)", "on_top_of(remote_controller, tray)"} <= texts(p.explicit)
    assert p.understanding["persons"] == [] or len(p.understanding["persons"]) <= 1
    readings = [r for c in p.understanding["clauses"] for r in c.get("readings", [])]
    assert not any(r.startswith("people") for r in readings)


def test_one_on_its_left_one_on_its_right_gives_each_of_the_two_its_own_side():
    p = plan("coffee", "Put the candles by the vase: one on its left, the other on its right, "
                       "no more than 10 cm from it.")
    rel = texts(p.explicit)
    assert {"left_of(candle_1, vase)", "right_of(candle_2, vase)"} <= rel
    assert not {"right_of(candle_1, vase)", "left_of(candle_2, vase)"} & rel
    (d,) = [w for w in p.wishes if w.kind == "distance"]
    assert d.objects == ["candle_1", "candle_2"] and d.targets == ["vase"]
    ahead = plan("coffee", "the candles go next to the tray, one in front of it and one "
                           "behind it")
    assert {"in_front_of(candle_1, tray)", "behind(candle_2, tray)"} <= texts(ahead.explicit)


def test_centred_on_a_thing_is_in_line_with_it_not_on_it_nor_the_tables_centre():
    p = plan("study", "Could the lamp go behind the laptop, centred on it?")
    rel = texts(p.explicit)
    assert {"behind(lamp, laptop)", "vertically_aligned(lamp, laptop)"} <= rel
    assert "on_top_of(lamp, laptop)" not in rel and "centered_table(lamp)" not in rel


def test_the_pair_of_them_with_a_place_is_understood_whole_and_desk_needs_no_article():
    p = plan("study", "The mouse and the mug are in my way. The pair of them on the left side "
                      "of desk please.")
    assert {"left_half(mouse)", "left_half(mug)"} <= texts(p.explicit)
    last = p.understanding["clauses"][-1]
    assert last["status"] == "understood" and not last.get("unused")


def test_a_stack_verb_with_a_place_makes_one_pile_there():
    p = plan("dining", "We're serving from my end tonight. Stack both plates in front of me.")
    rel = texts(p.explicit)
    assert "on_top_of(serving_plate_2, serving_plate_1)" in rel
    assert {"near_front_edge(serving_plate_1)", "near_front_edge(serving_plate_2)"} <= rel


def test_moved_down_the_far_right_end_is_that_end():
    p = plan("dressing", "the perfumes need to scoot down the far right end, please")
    (end,) = [w for w in p.wishes if w.kind == "end"]
    assert sorted(end.objects) == ["perfume_large", "perfume_medium", "perfume_small"]
    # the sorted row goes whole: to that half, keeping its order, the end wish's own check
    # and term taking it to the end (three in a row cannot all stand at the right edge)
    assert "right_half(perfume_small)" in texts(p.explicit)
    assert "sorted(perfume_small, perfume_medium, perfume_large)" in texts(p.relations)


def test_a_row_the_other_way_round_reverses_the_familys_order():
    p = plan("dressing", "Could the perfumes go the other way round, please?")
    rel = texts(p.relations)
    assert "sorted_descending(perfume_large, perfume_medium, perfume_small)" in rel
    assert "right_of(perfume_large, mirror)" in rel and "right_of(perfume_small, mirror)" \
        not in rel
    before = texts(plan("dressing", "Set up my dressing table, please.").relations)
    assert "sorted(perfume_small, perfume_medium, perfume_large)" in before
