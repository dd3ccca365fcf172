"""Edges made even, a part of a holder, a side said snug, moves that come up to an edge, a
corner's two edges touched, a turn said by which end faces the speaker, complaints of how it
is now and words for the furniture (heldout10's and kinds13's kinds of language; each test
writes its own request)."""

from setitup.planning.instruction import normalise
from tests.planning.helpers import plan, texts

ONE = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1"]


def wishes(p, kind: str):
    return [w for w in p.wishes if w.kind == kind]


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
    assert again.detail == patch.detail
    assert not any("nothing goes on top of it" in w for w in p.warnings)


def test_a_thing_named_for_what_it_serves_is_not_that_thing():
    p = plan("study", "my new mug warmer sits on the left edge. the lamp goes right of the "
                      "keyboard")
    assert all(w.objects == ["lamp"] for w in p.wishes)
    assert [w.targets for w in p.wishes] == [["keyboard"]]
