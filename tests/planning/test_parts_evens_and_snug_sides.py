"""Edges made even, a part of a holder, a side said snug, moves that come up to an edge, a
corner's two edges touched, a turn said by which end faces the speaker, complaints of how it
is now and words for the furniture (heldout10's and kinds13's kinds of language; each test
writes its own request)."""

from setitup.planning.instruction import normalise
from tests.planning.helpers import ONE, plan, texts, wishes


def test_a_side_said_level_with_another_things_side_is_an_even_wish_on_that_side():
    p = plan("study", "Could the mouse shift back until its far edge is level with the back "
                      "edge of the keyboard?")
    (even,) = wishes(p, "even")
    assert (even.objects, even.targets, even.detail["side"]) == (["mouse"], ["keyboard"], "back")
    assert not any("did not turn" in w and "level" in w for w in p.warnings)
    owner = plan("dressing", "I'd like the lipstick's left side flush with the palette's "
                             "left edge.")
    (even,) = wishes(owner, "even")
    assert (even.objects, even.targets, even.detail["side"]) == (["lipstick"], ["palette"],
                                                                 "left")
    # 'near' and 'front' name one way: the thing's near end even with the other's front
    near = plan("coffee", "pull the remote forward so its near end lines up with the front "
                          "edge of the tray")
    assert [w.detail["side"] for w in wishes(near, "even")] == ["front"]


def test_sides_said_even_of_two_things_take_the_pair_the_sentence_placed():
    p = plan("study", "the lamp beside the mug please, with the back edges of the two lined "
                      "up")
    (even,) = wishes(p, "even")
    assert (even.objects, even.targets, even.detail["side"]) == (["lamp"], ["mug"], "back")


def test_a_part_of_a_tray_said_is_on_the_tray_at_that_end():
    p = plan("coffee", "Could the keys go over on the left-hand half of the tray?")
    (end,) = wishes(p, "end_of")
    assert (end.objects, end.targets, end.detail["side"]) == (["keys"], ["tray"], "left")
    assert "on_top_of(keys, tray)" in texts(p.explicit)
    front = plan("coffee", "put the remote on the front part of the tray")
    assert [w.detail["side"] for w in wishes(front, "end_of")] == ["near"]
    # a side of a tray said with 'to' is beside it, and a plate's side is beside it
    beside = plan("coffee", "move the vase to the tray's right, next to it")
    assert not wishes(beside, "end_of")
    plate = plan("dining", "the knife on the right side of the plate", ONE)
    assert not wishes(plate, "end_of")


def test_snug_said_with_a_side_of_the_same_two_things_is_that_side_snug():
    p = plan("study", "tuck the mug behind the lamp, hard up against it")
    assert {w.kind for w in p.wishes if w.objects == ["mug"]} == {"behind"}
    assert all(w.detail.get("snug") == "yes" for w in wishes(p, "behind"))
    face = plan("dressing", "the watch snug against the mirror's front please")
    (front,) = wishes(face, "front")
    assert (front.objects, front.targets, front.detail.get("snug")) == (["watch"], ["mirror"],
                                                                        "yes")
    brought = plan("study", "have the mug brought right up to the lamp")
    assert [(w.kind, w.targets) for w in brought.wishes] == [("next", ["lamp"])]


def test_a_move_that_comes_up_to_an_edge_touches_it():
    for text in ("can the mouse come right up to the right edge?",
                 "the lamp could edge forward to the front edge"):
        p = plan("study", text)
        (edge,) = wishes(p, "edge")
        assert edge.detail.get("flush") == "yes", text


def test_a_corner_with_both_its_edges_touched_is_flush_in_it():
    p = plan("study", "there's a coaster glued in the back right corner. could the mug go "
                      "in that corner, pressed against both edges?")
    (corner,) = wishes(p, "corner")
    assert corner.detail.get("flush") == "yes"
    assert not any("both edges" in w for w in p.warnings)


def test_halfway_back_along_a_side_edge_is_the_middle_of_the_depth_by_that_edge():
    p = plan("dressing", "the watch halfway back along the left-hand edge pls, lying flat "
                         "against that edge")
    (mid,) = wishes(p, "midway")
    assert (mid.detail["axis"], mid.detail.get("edge")) == ("depth", "left")
    assert not wishes(p, "half")
    # lying flat against a side edge runs front to back
    assert [w.detail["axis"] for w in wishes(p, "turned")] == ["depth"]


def test_the_end_said_to_face_the_speaker_says_the_turn():
    narrow = plan("coffee", "Please turn the tray so its short end faces me.")
    assert [w.detail["axis"] for w in wishes(narrow, "turned")] == ["depth"]
    wide = plan("study", "turn the laptop so the long side is facing me")
    assert [w.detail["axis"] for w in wishes(wide, "turned")] == ["width"]


def test_keeping_a_whole_half_clear_and_fitting_everything_onto_the_other():
    p = plan("study", "my sketchbook lives on the left half, so keep that entire half clear "
                      "and squeeze everything onto the right half")
    assert wishes(p, "clear_region") or wishes(p, "half")
    assert all(w.detail.get("half") == "right" for w in wishes(p, "half"))
    assert "right_half(mug)" in texts(p.explicit)


def test_a_complaint_of_how_it_is_now_places_nothing():
    p = plan("study", "It annoys me that the mug sits in front of the lamp. Move the mug to "
                      "the right end.")
    assert not wishes(p, "front")
    assert wishes(p, "end")
    pet = plan("coffee", "puppy chews anything near the vase. put the remote on the tray")
    assert not any(w.kind == "next" and w.targets == ["vase"] for w in pet.wishes)


def test_the_desk_and_a_resting_arm_are_not_objects():
    p = plan("study", "I rest my wrists on the desk edge, not the desk. keyboard to the front "
                      "edge.")
    assert not p.understanding["unwanted"]
    assert all(w.objects == ["keyboard"] for w in p.wishes)


def test_its_before_a_near_side_stays_possessive():
    assert "its near end" in normalise("so its near end is even with it")


def test_a_half_said_after_a_thing_is_put_on_another_is_a_part_of_that_other():
    p = plan("study", "put the mug on the laptop, on the left half of it")
    (end,) = wishes(p, "end_of")
    assert (end.objects, end.targets, end.detail["side"]) == (["mug"], ["laptop"], "left")
    alone = plan("study", "the mouse can sit on top of the laptop, on the far half")
    assert [(w.targets, w.detail["side"]) for w in wishes(alone, "end_of")] == [(["laptop"],
                                                                                "far")]
    assert not wishes(alone, "half")


def test_a_sized_part_of_the_table_itself_kept_uncovered_is_a_patch():
    p = plan("study", "There is a little socket panel at the back edge, about 12 cm across. "
                      "Please make sure nothing goes on top of it.")
    (patch, again) = wishes(p, "clear_region")
    assert patch.detail["region"] == "patch" and patch.detail["at"] == "back"
    assert patch.detail["width"] == patch.detail["depth"] > 0
    assert patch.detail.get("fixed") is True  # a part of the table stays where it is
    assert again.detail == patch.detail
    assert not any("nothing goes on top of it" in w for w in p.warnings)


def test_a_thing_named_for_what_it_serves_is_not_that_thing():
    p = plan("study", "my new mug warmer sits on the left edge. the lamp goes right of the "
                      "keyboard")
    assert all(w.objects == ["lamp"] for w in p.wishes)
    assert [w.targets for w in p.wishes] == [["keyboard"]]


def test_a_gap_wider_than_beside_between_two_things_is_a_measure_not_a_neighbour():
    p = plan("dining", "please leave a gap of about 20 cm between the knife and the spoon", ONE)
    (d,) = wishes(p, "distance")
    # (the spoon, which the family stands beside the knife, is the one that moves)
    assert (d.objects, d.targets) == (["spoon_1"], ["knife_1"])
    rel = texts(p.relations)
    assert "right_of(spoon_1, knife_1)" not in rel and "left_of(spoon_1, knife_1)" not in rel
    assert not p.warnings  # 'please leave a gap of' is the asking


def test_what_a_thing_holds_or_serves_names_another_thing():
    p = plan("dining", "the water jug sits by the plate", ONE)
    assert not any("glass_1" in w.objects for w in p.wishes)
    hair = plan("dressing", "my hair dryer lives in the back left corner, so keep the "
                            "watch at the front")
    assert not any("hairbrush" in w.objects for w in hair.wishes)


def test_an_ordinal_picks_one_of_the_things_a_name_names():
    two = [*ONE, "serving_plate_2", "napkin_2", "fork_2", "knife_2", "spoon_2", "glass_2"]
    p = plan("dining", "could the second glass go at the right end", two)
    assert [w.objects for w in p.wishes] == [["glass_2"]]


def test_a_thing_on_its_own_on_the_table_still_takes_its_place():
    p = plan("dining", "the spoon can lie alone on the table to the right of the plate", ONE)
    assert [(w.kind, w.targets) for w in p.wishes] == [("right", ["serving_plate_1"])]


def test_this_side_of_a_thing_is_in_front_of_it():
    p = plan("study", "the mug just this side of the lamp please")
    assert [(w.kind, w.targets) for w in p.wishes] == [("front", ["lamp"])]


def test_a_holder_a_sentence_opens_with_frames_its_parts_and_its_pronouns():
    p = plan("coffee", "On the tray, please put the keys at the back and the remote in front "
                       "of them.")
    kinds = {(w.kind, tuple(w.objects), tuple(w.targets)) for w in p.wishes}
    assert ("end_of", ("keys",), ("tray",)) in kinds
    assert ("front", ("remote_controller",), ("keys",)) in kinds


def test_a_sized_patch_in_that_corner_is_in_the_corner_named_before():
    p = plan("study", "my cat naps in the back right corner. keep a patch of about 25 cm "
                      "by 25 cm in that corner empty, nothing should go there.")
    (patch,) = wishes(p, "clear_region")
    assert patch.detail["at"] == "back_right"
    assert not any("nothing should go there" in w for w in p.warnings)


def test_halfway_back_alone_is_the_middle_of_the_depth():
    p = plan("coffee", "shove the vase over so it's hard against the left edge, about "
                       "halfway back")
    assert [w.detail["axis"] for w in wishes(p, "midway")] == ["depth"]
    assert not wishes(p, "half")
    assert [w.detail.get("flush") for w in wishes(p, "edge")] == ["yes"]
    past = plan("coffee", "the vase at least halfway back")
    assert wishes(past, "half") and not wishes(past, "midway")


def test_a_turn_said_as_which_way_it_is_longer():
    p = plan("study", "could you swivel the keyboard round so it's longer front to back "
                      "than left to right")
    assert {w.detail["axis"] for w in wishes(p, "turned")} == {"depth"}


def test_touching_said_after_a_side_is_that_side_snug():
    p = plan("study", "the mouse against the right end of the keyboard, touching it")
    (right,) = wishes(p, "right")
    assert right.targets == ["keyboard"] and right.detail.get("snug") == "yes"
    assert not p.warnings


def test_two_sizes_said_before_one_name_are_two_things():
    p = plan("dressing", "the large and the small perfume to the right of the mirror")
    (right,) = wishes(p, "right")
    assert sorted(right.objects) == ["perfume_large", "perfume_small"]


def test_a_gap_between_two_things_moves_the_one_the_family_places_by_the_other():
    p = plan("dining", "leave a gap of about 20 cm between the plate and the napkin", ONE)
    (d,) = wishes(p, "distance")
    assert (d.objects, d.targets) == (["napkin_1"], ["serving_plate_1"])
    rel = texts(p.relations)
    assert "central_column(serving_plate_1)" in rel  # the plate keeps its place
    assert "left_of(napkin_1, serving_plate_1)" not in rel


def test_one_of_a_pile_and_the_rest_of_it():
    p = plan("coffee", "one of the magazines is mine, put it beside the vase, and keep the "
                       "rest of the pile where it is")
    (nxt,) = [w for w in p.wishes if w.targets == ["vase"]]
    assert nxt.objects == ["magazine_4"]
    top = plan("coffee", "take the magazine on top of the stack and lay it on the tray")
    assert [w.objects for w in wishes(top, "on")] == [["magazine_4"]]


def test_laid_across_a_thing_is_on_it_and_crosswise():
    p = plan("dining", "the knife laid across the plate please", ONE)
    assert [(w.kind, w.targets) for w in wishes(p, "on")] == [("on", ["serving_plate_1"])]
    assert [w.detail["axis"] for w in wishes(p, "turned")] == ["width"]
