"""Edges touched, ways halved, ends of things, offsets from a centre, space kept clear in
front of a thing and a thing's own side (heldout9's and kinds12's kinds of language; each
test writes its own request)."""

from setitup.planning.instruction import normalise
from setitup.registry import get_registry
from tests.planning.helpers import ONE, plan, texts, wishes


def test_touching_an_edge_said_as_a_state_is_flush_with_it():
    p = plan("study", "My charger is short, so set the lamp down so it touches the left edge "
                      "of the desk.")
    (edge,) = wishes(p, "edge")
    assert edge.objects == ["lamp"] and edge.detail.get("flush") == "yes"
    assert "near_left_edge(lamp)" in texts(p.explicit)
    against = plan("dressing", "Slide the watch along the right edge, right up against that "
                               "edge.")
    assert all(w.detail.get("table_edge") == "right" for w in wishes(against, "edge"))


def test_a_side_of_the_thing_flush_with_an_unnamed_edge_is_that_edge():
    assert normalise("its left side flush with the edge") == " it flush with the left edge "
    p = plan("study", "The monitor goes to the right end now, its right end flush with the "
                      "edge, still at the back.")
    rel = texts(p.explicit)
    assert {"near_right_edge(monitor)", "near_back_edge(monitor)"} <= rel
    # the end's middle front to back gives way to the depth said: nothing is dropped
    assert "central_row(monitor)" not in rel
    assert not any("cannot hold" in w for w in p.warnings)


def test_halfway_between_front_and_back_is_the_middle_of_the_depth():
    p = plan("coffee", "Put the vase against the left edge, about halfway between the front "
                       "and the back.")
    (mid,) = wishes(p, "midway")
    assert mid.detail["axis"] == "depth"
    assert "central_row(vase)" in texts(p.explicit)
    along = plan("dressing", "Move the watch along the left edge to about halfway.")
    assert [w.detail["axis"] for w in wishes(along, "midway")] == ["depth"]


def test_one_at_each_end_of_a_thing_is_at_its_ends_on_it():
    p = plan("coffee", "Could the remote sit at one end of the tray, and the keys at the "
                       "other end?")
    ends = wishes(p, "end_of")
    assert sorted((w.objects[0], w.detail["side"]) for w in ends) == [
        ("keys", "right"), ("remote_controller", "left")]
    assert all(w.targets == ["tray"] for w in ends)
    assert {"on_top_of(keys, tray)", "on_top_of(remote_controller, tray)"} <= texts(p.explicit)
    assert not any(g.relation.startswith("near_") and g.objects[0] in ("keys",
                                                                       "remote_controller")
                   for g in p.explicit)  # the tray's ends, not the table's


def test_a_things_own_side_is_beside_it_but_a_persons_is_theirs():
    assert normalise("on the lamp's left") == " on the left side of the lamp "
    assert normalise("on my guest's right") == " on my guest's right "
    p = plan("dressing", "Move the skincare bottles so they're on the mirror's right.")
    assert "right_of(cleanser, mirror)" in texts(p.explicit)


def test_nothing_further_to_a_side_than_a_thing_makes_it_the_furthest_that_way():
    p = plan("study", "Nothing should stick out further to the left than the lamp, please.")
    (extreme,) = wishes(p, "extreme")
    assert extreme.objects == ["lamp"] and extreme.detail["side"] == "left"


def test_nothing_in_front_of_a_thing_is_judged_and_only_what_stands_on_its_line_gives_way():
    p = plan("dressing", "I need to see myself properly, so nothing at all straight in front "
                         "of the mirror.")
    (kept,) = [w for w in p.wishes if w.kind == "front" and w.negated]
    assert kept.targets == ["mirror"] and "mirror" not in kept.objects
    rel = texts(p.relations)
    assert "central_column(palette)" not in rel  # the palette stood in front of it
    assert "horizontally_aligned(mirror, perfume_small)" in rel  # the perfumes stay in line
    assert any("kept as a check" in n for n in p.understanding["notes"])


def test_on_a_holder_along_with_another_thing_puts_both_on_it():
    p = plan("dining", "Keep the spoon on the napkin along with the fork.")
    assert {"on_top_of(spoon_1, napkin_1)", "on_top_of(fork_1, napkin_1)"} <= texts(p.explicit)


def test_a_thing_put_between_two_on_their_line_leaves_their_order():
    p = plan("study", "Put the mug between the keyboard and the mouse, in line with them.")
    rel = texts(p.relations)
    assert "between(mug, keyboard, mouse)" in rel
    assert "right_of(mouse, keyboard)" in rel  # the family's order of the two stays


def test_an_end_kept_beside_its_own_is_that_ends_half():
    p = plan("dining", "Both glasses at the same end of the table, but each still right by "
                       "its own plate.")
    rel = texts(p.explicit)
    assert not {"near_left_edge(glass_1)", "near_right_edge(glass_1)"} & rel
    sides = {g.relation for g in p.explicit if g.objects[0] in ("glass_1", "glass_2")
             and g.relation in ("left_of", "right_of")}
    halves = {g.relation for g in p.explicit if g.objects[0] in ("glass_1", "glass_2")
              and g.relation.endswith("_half")}
    assert len(sides) == 1 and len(halves) == 1  # both the same way, at the same half
    assert sides.pop().removesuffix("_of") == halves.pop().removesuffix("_half")


def test_an_offset_from_a_centre_is_measured_and_a_gap_from_a_side_is_not_an_offset():
    p = plan("dining", "Shift the plate about 20 cm right of centre.")
    (off,) = wishes(p, "offset")
    assert off.detail["side"] == "right" and not off.targets
    assert abs(off.detail["about"] - 0.2 / 0.32) < 1e-3
    thing = plan("study", "The lamp 4 inches left of the monitor's centre, please.")
    (off,) = wishes(thing, "offset")
    assert off.targets == ["monitor"] and off.detail["side"] == "left"
    assert not wishes(plan("study", "The mug 10 cm left of the keyboard."), "offset")


def test_a_whole_setting_moved_to_a_side_of_centre_keeps_its_edge_and_its_shape():
    p = plan("dining", "Could you move my whole place setting over, about 20 cm left of "
                       "center?", ONE)
    rel = texts(p.relations)
    assert "near_front_edge(serving_plate_1)" in rel  # its diner's edge
    assert "left_of(napkin_1, serving_plate_1)" in rel  # its ties


def test_may_remain_keeps_a_thing_on_the_side_said():
    p = plan("dressing", "Keep the makeup brush on the left of the palette. The lipstick may "
                         "remain on the right side of it.")
    assert "right_of(lipstick, palette)" in texts(p.explicit)


def test_a_fraction_of_the_way_from_an_edge_is_that_far_along_from_it():
    p = plan("coffee", "Could the vase sit about a third of the way along from the right end?")
    (way,) = wishes(p, "midway")
    assert way.detail["axis"] == "length" and way.detail["from"] == "right"
    assert abs(way.detail["at"] - 1 / 3) < 1e-9
    assert "right_half(vase)" in texts(p.explicit)
    back = plan("dining", "Put my plate roughly a quarter of the way from my edge to the far "
                          "edge.", ONE)
    (way,) = wishes(back, "midway")
    assert (way.detail["axis"], way.detail["from"], way.detail["at"]) == ("depth", "front", 0.25)


def test_to_the_edge_of_a_side_is_that_edge_not_its_half():
    p = plan("dressing", "The moisturiser to the front edge please.")
    assert "near_front_edge(moisturiser)" in texts(p.explicit)


def test_the_table_kept_clear_on_one_side_of_a_thing_is_that_stretch_judged():
    assert normalise("keep the table to the left of my plate completely clear") == (
        " not anything to the left of my plate ")
    p = plan("dining", "My little one sits on my left, so keep the table to the left of my "
                       "plate completely clear.", ONE)
    (kept,) = [w for w in p.wishes if w.kind == "left" and w.negated]
    assert kept.targets == ["serving_plate_1"]
    assert not any(g.relation == "right_of" and g.objects[1] == "serving_plate_1"
                   and g.objects[0] in ("napkin_1", "fork_1") for g in p.explicit)
    rel = texts(p.relations)
    assert "left_of(napkin_1, serving_plate_1)" not in rel  # what stood there gives way
    assert "right_of(knife_1, serving_plate_1)" in rel  # what stands on the other side stays


def test_room_all_round_a_thing_and_no_closer_than_are_at_least_that_far():
    p = plan("dressing", "Please leave at least 10 cm of bare table all round the watch.")
    (room,) = [w for w in p.wishes if w.kind == "distance"]
    assert room.objects == ["watch"] and room.detail.get("round")
    closer = plan("dressing", "Keep the palette no closer than a hand's width to the lipstick "
                              "or the makeup brush.")
    (d,) = [w for w in closer.wishes if w.kind == "distance"]
    assert d.targets == ["lipstick", "makeup_brush"] and "at_least" in d.detail
    both = plan("study", "The mug stays at least a foot from the keyboard and a foot from the "
                         "mouse.")
    assert [("at_least" in w.detail) for w in both.wishes if w.kind == "distance"] == [
        True, True]


def test_a_list_read_as_one_target_gives_its_last_part_to_the_next_place():
    p = plan("study", "Could the lamp stand on one end of the laptop and my mug on the other "
                      "end?")
    ends = sorted((w.objects, w.targets, w.detail.get("side")) for w in wishes(p, "end_of"))
    assert ends == [(["lamp"], ["laptop"], "left"), (["mug"], ["laptop"], "right")]
    assert {"on_top_of(lamp, laptop)", "on_top_of(mug, laptop)"} <= texts(p.explicit)
    assert not any(g.objects[0] == "laptop" for g in p.explicit)  # the laptop is not moved


def test_things_named_first_then_placed_by_both_and_each_other():
    p = plan("dressing", "The jewellery box is flat on top. Watch and lipstick I want both "
                         "sitting on it, next to each other.")
    rel = texts(p.explicit)
    assert {"on_top_of(watch, jewellery_box)", "on_top_of(lipstick, jewellery_box)"} <= rel
    assert any(w.kind == "row" and set(w.objects) == {"watch", "lipstick"} for w in p.wishes)
    assert p.understanding["seating"] is None  # not people sitting side by side


def test_a_measure_from_the_middle_of_a_thing_is_an_offset_from_it():
    p = plan("dining", "My glass behind the plate, about 20 cm back from the middle of my "
                       "plate.", ONE)
    (off,) = wishes(p, "offset")
    assert off.objects == ["glass_1"] and off.targets == ["serving_plate_1"]
    assert not wishes(p, "clear_centre")
    big = plan("dressing", "The lipstick roughly 6 inches left of the big mirror's middle.")
    (off,) = wishes(big, "offset")
    assert off.targets == ["mirror"]


def test_a_place_after_a_thing_kept_where_it_is_is_that_things():
    p = plan("dining", "Move the glass to the left of my plate; the spoon can stay where it "
                       "is, on the right.", ONE)
    rel = texts(p.explicit)
    assert "right_half(spoon_1)" in rel and "right_half(glass_1)" not in rel


def test_the_first_thing_on_a_side_of_a_thing_stands_before_what_the_family_put_there():
    p = plan("dining", "The glass should be the first thing to the right of my plate, knife "
                       "and spoon can go further out past it.", ONE)
    rel = texts(p.relations)
    assert "right_of(glass_1, serving_plate_1)" in rel
    assert "right_of(knife_1, glass_1)" in rel and "right_of(knife_1, serving_plate_1)" not in rel
    assert [w.objects for w in wishes(p, "beyond")] == [["knife_1", "spoon_1"]]


def test_one_of_us_is_one_of_the_diners_not_how_many():
    _, names = get_registry().family("dining").default_request()
    p = plan("dining", "One of us at each end of the table tonight, facing each other.", names)
    assert p.notes[0].startswith("2 diner(s)")


def test_things_kept_far_apart_leave_the_familys_places():
    p = plan("coffee", "Keep the candles at least two feet apart, with the vase between them.")
    rel = texts(p.relations)
    assert "central_row(candle_1)" not in rel  # the family's middle row cannot hold them
    near = plan("coffee", "Keep the candles at least 5 cm apart.")
    assert "central_row(candle_1)" in texts(near.relations)


def test_lined_up_with_my_chair_is_on_my_line_not_at_my_edge():
    p = plan("dining", "Could the plate go roughly a third of the way from my edge to the far "
                       "edge, but still lined up with my chair?", ONE)
    (lined,) = [w for w in p.wishes if w.detail.get("lined")]
    assert lined.kind == "front_of_person"
    assert "near_front_edge(serving_plate_1)" not in texts(p.explicit)


def test_at_or_to_an_edge_is_against_it_and_by_it_is_near_it():
    at = plan("coffee", "Could the vase sit at the back edge?")
    assert [w.detail.get("flush") for w in wishes(at, "edge")] == ["yes"]
    by = plan("coffee", "Could the vase sit by the back edge?")
    assert [w.detail.get("flush") for w in wishes(by, "edge")] == [None]


def test_no_part_of_a_thing_left_of_anothers_middle_is_an_offset_that_unaligns_them():
    p = plan("study", "Keep the laptop in front of the monitor, but none of it left of the "
                      "monitor's middle.")
    (off,) = wishes(p, "offset")
    assert off.objects == ["laptop"] and off.targets == ["monitor"]
    assert off.detail["side"] == "right" and off.detail["at_least"] > 0
    rel = texts(p.explicit)
    assert "in_front_of(laptop, monitor)" in rel
    assert "vertically_aligned(laptop, monitor)" not in rel


def test_sides_said_after_a_row_are_sides_within_it():
    p = plan("dining", "Keep the fork and spoon on the plate, side by side, fork on the left and "
                       "spoon on the right.", ONE)
    rel = texts(p.explicit)
    assert "left_of(fork_1, spoon_1)" in rel
    assert "left_half(fork_1)" not in rel and "right_half(spoon_1)" not in rel


def test_a_mishap_said_on_without_its_subject_asks_for_nothing():
    p = plan("dining", "My little guy sits beside me and swipes at anything in reach. Put my "
                       "glass behind the plate.", ONE)
    assert not wishes(p, "reach")


def test_so_as_a_degree_does_not_cut_a_clause():
    p = plan("coffee", "Keys and remote stay on the tray, but please not so close together.")
    assert not [w for w in p.wishes if w.kind in ("together", "row") and not w.negated]
