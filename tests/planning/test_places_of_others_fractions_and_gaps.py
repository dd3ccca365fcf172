"""A thing put where another is now, a measured comparison, fractions of the table, a clear
strip by an end, every two of a group touching, a gap between named sides, everything but one
thing, a place laid as the mirror image (heldout12's and kinds15's kinds of language; each
test writes its own request)."""

from tests.planning.helpers import ONE, plan, texts, wishes

TWO = [*ONE, "serving_plate_2", "napkin_2", "fork_2", "knife_2", "spoon_2", "glass_2"]


def test_a_thing_put_where_another_is_now_stands_in_its_place_and_the_other_moves():
    p = plan("study", "Could the mug go where the lamp stands at the moment?")
    (instead,) = wishes(p, "instead")
    assert (instead.objects, instead.targets) == (["mug"], ["lamp"])
    # the lamp's own relations are what the family puts it by, kept to measure its place
    assert any(r[1:] == ["lamp"] for r in instead.detail["family"])
    assert not any(g.objects == ["lamp"] for g in p.relations)  # it gives its place up
    assert not p.warnings
    owned = plan("coffee", "I'd like the tray in the vase's spot")
    assert [(w.objects, w.targets) for w in wishes(owned, "instead")] == [(["tray"], ["vase"])]


def test_a_corner_of_the_table_said_as_its_own_keeps_both_its_ways():
    p = plan("study", "could the mug sit in the desk's back left corner")
    (corner,) = wishes(p, "corner")
    assert (corner.detail["fb"], corner.detail["lr"]) == ("back", "left")


def test_a_measured_comparison_is_beyond_the_other_thing_by_that_much():
    p = plan("study", "I'd like the mug roughly 20 cm further left than the lamp")
    (beyond,) = wishes(p, "beyond")
    assert (beyond.objects, beyond.targets, beyond.detail["dir"]) == (["mug"], ["lamp"], "left")
    assert beyond.detail["metres"] == 0.2 and "about" in beyond.detail
    either = plan("coffee", "stagger the candles: one at least a foot further back than the "
                            "other")
    (one,) = wishes(either, "beyond")
    assert (len(one.objects), len(one.targets), one.detail["dir"]) == (1, 1, "back")
    assert "at_least" in one.detail


def test_a_fraction_of_the_way_along_needs_no_of_the_way_and_may_come_from_each_end():
    p = plan("study", "the lamp two-thirds along from the right-hand end please")
    (along,) = wishes(p, "midway")
    assert (along.detail["axis"], along.detail["from"]) == ("length", "right")
    assert abs(along.detail["at"] - 2 / 3) < 1e-9
    each = plan("coffee", "put one candle a third of the way in from each end")
    assert sorted(w.detail["from"] for w in wishes(each, "midway")) == ["left", "right"]
    assert {o for w in wishes(each, "midway") for o in w.objects} == {"candle_1", "candle_2"}
    half = plan("coffee", "the vase centred on the left half of the table")
    (mid,) = wishes(half, "midway")
    assert (mid.detail["axis"], mid.detail["at"], mid.detail["from"]) == ("length", 0.25, "left")
    back = plan("dressing", "the watch halfway back from the front")
    assert [w.detail["axis"] for w in wishes(back, "midway")] == ["depth"]


def test_nothing_within_a_measure_of_an_end_keeps_that_strip_clear_of_everything():
    p = plan("coffee", "a heater stands by the right end, so nothing may sit within 20 cm of "
                       "that right end")
    (strip,) = wishes(p, "distance")
    assert (strip.detail["edge"], strip.detail.get("whole_table")) == ("right", True)
    assert set(strip.objects) == {o.name for o in p.scene.objects}
    kept = plan("coffee", "keep the vase at least 20 cm from the left end")
    assert [(w.objects, w.detail["edge"]) for w in wishes(kept, "distance")] == [
        (["vase"], "left")]


def test_every_two_of_a_group_touching_is_each_pair_at_a_touch():
    p = plan("dressing", "cluster the serum, moisturiser and cleanser, each one touching the "
                         "other two")
    (touch,) = wishes(p, "distance")
    assert set(touch.objects) == {"serum", "moisturiser", "cleanser"}
    assert touch.detail["apart"] and touch.detail["at_most"] <= 0.03
    assert wishes(p, "together") and not p.warnings


def test_a_gap_between_named_sides_is_the_gap_between_the_two_things_judged_only():
    p = plan("study", "the mug behind the laptop please, 4 cm between the back of the laptop "
                      "and the front of the mug")
    (gap,) = wishes(p, "distance")
    assert {*gap.objects, *gap.targets} == {"laptop", "mug"}
    assert gap.detail.get("sides_said")  # the side is the 'behind' wish's, not a beside
    assert not any(g.relation in ("left_of", "right_of") and set(g.objects) == {"laptop", "mug"}
                   for g in p.explicit)


def test_everything_but_one_thing_is_the_rest_in_measures_and_moves():
    p = plan("study", "keep everything except the lamp within 50 cm of me")
    (near,) = wishes(p, "distance")
    assert "lamp" not in near.objects and len(near.objects) == len(p.scene.objects) - 1
    moved = plan("study", "slide everything but the monitor to the left")
    assert all("monitor" not in w.objects for w in moved.wishes)


def test_a_stretch_of_weeks_is_not_a_count_of_people():
    p = plan("study", "I can't lift my arm for three weeks, keep the mug close to me")
    assert not any("people asked for" in w for w in p.warnings)


def test_the_middle_of_an_edge_is_at_that_edge_in_the_middle_along_it():
    p = plan("coffee", "the remote in the middle of the back edge please")
    assert [w.detail["table_edge"] for w in wishes(p, "edge")] == ["back"]
    assert [w.detail.get("only") for w in wishes(p, "centre")] == ["across"]


def test_one_in_each_of_the_four_corners_and_none_on_another():
    p = plan("coffee", "put one magazine in each of the four corners, none of them on top "
                       "of another")
    corners = {(w.detail["fb"], w.detail["lr"]) for w in wishes(p, "corner")}
    assert len(corners) == 4
    (off,) = wishes(p, "not_on")
    assert set(off.objects) == set(off.targets) == {f"magazine_{i}" for i in range(1, 5)}


def test_a_place_laid_as_the_mirror_image_of_the_usual_one_is_laid_for_the_left_hand():
    p = plan("dining", "please set my place as the mirror image of the usual one", ONE)
    assert {"right_of(napkin_1, serving_plate_1)", "left_of(knife_1, serving_plate_1)"} <= texts(
        p.relations)


def test_things_off_a_holder_then_put_by_a_thing_keep_both_parts():
    p = plan("coffee", "lift the remote off the tray and then put it beside the candles")
    assert [(w.objects, w.targets) for w in wishes(p, "not_on")] == [
        (["remote_controller"], ["tray"])]
    assert wishes(p, "next")
    chained = plan("coffee", "move the remote off the tray onto the table just next to the "
                             "vase")
    assert {(w.kind, tuple(w.objects)) for w in chained.wishes} == {
        ("not_on", ("remote_controller",)), ("next", ("remote_controller",))}


def test_not_with_said_after_a_place_keeps_the_thing_away_from_those():
    p = plan("dressing", "put the lipstick next to the palette and no longer with the "
                         "perfumes")
    assert [w.targets for w in wishes(p, "next")] == [["palette"]]
    (away,) = wishes(p, "away")
    assert set(away.targets) == {"perfume_small", "perfume_medium", "perfume_large"}
    assert not any(n.startswith("not wanted") for n in p.notes)  # still set out, elsewhere


def test_a_contracted_has_got_to_is_a_wish_not_a_possessive():
    p = plan("dressing", "the watch's gotta be at the left end")
    assert [(w.objects, w.detail["side"]) for w in wishes(p, "end")] == [(["watch"], "left")]


def test_each_one_by_its_own_thing_pairs_them_off():
    p = plan("dining", "both glasses closer together, each one staying next to its own plate",
             TWO)
    assert sorted((w.objects, w.targets) for w in wishes(p, "next")) == [
        (["glass_1"], ["serving_plate_1"]), (["glass_2"], ["serving_plate_2"])]
