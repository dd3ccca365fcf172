"""Kinds of language kinds4 and kinds5 (``benchmarks/requests/``, written by helpers before
these mechanisms) and heldout3's first run found unread: superlatives and comparisons of
place, two things across the table, lines going back, piles, contrasts ('not beside it',
'rather than'), a wish said again from the other side, counts, reasons and regions kept
clear. Each is asserted on the wish it makes and, where it is judged, on a layout that holds
it and one that does not."""

from __future__ import annotations

import itertools

from setitup import api
from setitup.models import Scene
from setitup.wishes import check_wishes

STUDY = ["monitor", "laptop", "keyboard", "mouse", "lamp", "mug"]
COFFEE = ["tray", "keys", "remote_controller", "vase", "candle_1", "candle_2"]
DINING_TWO = ["serving_plate_1", "fork_1", "knife_1", "glass_1",
              "serving_plate_2", "fork_2", "knife_2", "glass_2"]


def wishes(p, kind: str) -> list:
    return [w for w in p.wishes if w.kind == kind]


def posed(names: list[str], poses: dict[str, tuple[float, float]]) -> Scene:
    return Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": n, "size": [0.2, 0.2], "pose": [*poses[n], 0.0]} for n in names]})


def test_the_furthest_or_most_of_anything_is_an_extreme_toward_that_side():
    for text, obj, side in (
            ("make the mug the leftmost thing on the desk", "mug", "left"),
            ("I'd like the lamp to be the furthest back of anything", "lamp", "back"),
            ("the mouse closer to the front edge than anything else please", "mouse", "front"),
            ("nothing should be further right than the mug", "mug", "right")):
        (w,) = wishes(api.plan("study", text, STUDY), "extreme")
        assert (w.objects, w.detail["side"]) == ([obj], side), text


def test_an_extreme_holds_only_where_nothing_else_is_further_that_way():
    p = api.plan("study", "make the mug the leftmost thing on the desk", STUDY)
    (w,) = wishes(p, "extreme")
    far_left = {n: (1.0 + 0.3 * i, 1.0) for i, n in enumerate(STUDY)}
    far_left["mug"] = (0.3, 1.5)
    beaten = {**far_left, "lamp": (0.2, 0.5)}
    (held,) = check_wishes([w], posed(STUDY, far_left))
    (lost,) = check_wishes([w], posed(STUDY, beaten))
    assert held.held and not lost.held and "lamp" in lost.measure


def test_two_things_across_the_table_from_each_other_overlap_side_to_side():
    p = api.plan("dining", "Dinner for two, our glasses directly across the table from "
                 "each other please", DINING_TWO)
    (w,) = wishes(p, "across")
    assert w.objects == ["glass_1", "glass_2"]
    spread = {n: (0.3 + 0.3 * i, 1.0) for i, n in enumerate(DINING_TWO)}
    facing = {**spread, "glass_1": (1.5, 0.4), "glass_2": (1.55, 1.6)}
    askew = {**spread, "glass_1": (1.5, 0.4), "glass_2": (2.5, 1.6)}
    assert check_wishes([w], posed(DINING_TWO, facing))[0].held
    assert not check_wishes([w], posed(DINING_TWO, askew))[0].held


def test_one_behind_the_other_and_a_queue_going_away_are_a_line_front_to_back():
    p = api.plan("coffee_table", "put the two candles one behind the other", COFFEE)
    (w,) = wishes(p, "sequence")
    assert w.objects == ["candle_1", "candle_2"] and w.detail["axis"] == "depth"
    p = api.plan("dressing_table", "the perfumes in a queue going away from me, biggest at "
                 "the front", ["mirror", "perfume_small", "perfume_medium", "perfume_large"])
    (w,) = wishes(p, "sequence")
    assert w.objects == ["perfume_large", "perfume_medium", "perfume_small"]
    assert not p.warnings


def test_lined_up_with_a_thing_behind_it_is_a_column_with_it():
    p = api.plan("study", "the mug straight behind the mouse, lined up with it", STUDY)
    assert [w.objects for w in wishes(p, "behind")] == [["mug"]]
    (line,) = wishes(p, "relation")
    assert line.objects == ["mug", "mouse"] and line.detail["relation"] == "vertically_aligned"
    assert not p.warnings


def test_a_count_that_names_more_things_than_were_given_is_said():
    one_screen = [n for n in STUDY if n != "laptop"]  # (a laptop is a screen too)
    p = api.plan("study", "both screens on the left please", one_screen)
    assert any("'both screens' names 2 things" in w for w in p.warnings)
    p = api.plan("coffee_table", "the two candles at the back please", COFFEE)
    assert not p.warnings


def test_not_beside_after_a_place_of_another_kind_denies_its_side_not_its_nearness():
    p = api.plan("study", "the mouse behind the keyboard rather than beside it", STUDY)
    (w,) = [w for w in p.wishes if w.detail.get("asked") == "beside"]
    assert w.negated and w.objects == ["mouse"] and w.targets == ["keyboard"]
    assert not any(g.relation == "away_from" for g in p.relations)
    spread = {n: (0.3 + 0.4 * i, 1.0) for i, n in enumerate(STUDY)}
    behind = {**spread, "keyboard": (1.5, 0.4), "mouse": (1.5, 0.7)}
    beside = {**spread, "keyboard": (1.5, 0.4), "mouse": (1.75, 0.4)}
    assert check_wishes([w], posed(STUDY, behind))[0].held
    assert not check_wishes([w], posed(STUDY, beside))[0].held
    p = api.plan("study", "the mouse not beside the keyboard", STUDY)  # alone: a distance
    assert any(g.relation == "away_from" for g in p.relations)


def test_mustnt_and_shouldnt_negate_and_a_right_hand_edge_is_that_side():
    p = api.plan("study", "the mug mustn't go by the right-hand edge", STUDY)
    (w,) = wishes(p, "half")
    assert w.detail["half"] == "left" and not p.warnings
    (w,) = wishes(api.plan("study", "the lamp shouldn't be on the left", STUDY), "half")
    assert w.detail["half"] == "right"


def test_in_the_gap_between_two_things_is_between_them():
    p = api.plan("study", "stand the lamp in the space between the laptop and the mug", STUDY)
    (w,) = wishes(p, "between")
    assert w.objects == ["lamp"] and w.targets == ["laptop", "mug"] and not p.warnings


def test_a_comparison_with_another_thing_is_judged_the_way_it_says():
    p = api.plan("study", "the lamp left of the laptop, and a bit further back than it", STUDY)
    (w,) = wishes(p, "beyond")
    assert (w.objects, w.targets, w.detail["dir"]) == (["lamp"], ["laptop"], "back")
    spread = {n: (0.3 + 0.4 * i, 1.0) for i, n in enumerate(STUDY)}
    back = {**spread, "laptop": (1.5, 0.8), "lamp": (1.0, 1.2)}
    front = {**spread, "laptop": (1.5, 0.8), "lamp": (1.0, 0.5)}
    assert check_wishes([w], posed(STUDY, back))[0].held
    assert not check_wishes([w], posed(STUDY, front))[0].held
    p = api.plan("study", "the mug nearer to me than the lamp", STUDY)
    (w,) = wishes(p, "beyond")
    assert w.detail["dir"] == "closer" and not any(g.relation == "in_front_of"
                                                   for g in p.explicit)


def test_further_out_goes_the_way_the_things_other_place_points_and_keeps_its_owner():
    p = api.plan("dining", "Dinner for two, with my knife on the left of my plate, further "
                 "out than my fork.", DINING_TWO)
    (w,) = wishes(p, "beyond")
    assert (w.objects, w.targets, w.detail["dir"]) == (["knife_1"], ["fork_1"], "left")


def test_a_thing_in_the_gap_between_two_others_is_on_neither_of_them():
    p = api.plan("coffee_table", "leave the remote in the gap between the tray and the vase",
                 COFFEE)
    (w,) = wishes(p, "between")
    spread = {n: (0.3 + 0.4 * i, 1.6) for i, n in enumerate(COFFEE)}
    gap = {**spread, "tray": (1.5, 0.4), "vase": (1.5, 1.2), "remote_controller": (1.5, 0.8)}
    on_tray = {**gap, "remote_controller": (1.5, 0.45)}
    assert check_wishes([w], posed(COFFEE, gap))[0].held
    (lost,) = check_wishes([w], posed(COFFEE, on_tray))
    assert not lost.held and "on tray" in lost.measure


def test_a_thing_on_another_is_not_behind_it_when_behind_it_is_what_to_avoid():
    p = api.plan("coffee_table", "sit the vase on the tray rather than behind it", COFFEE)
    (w,) = [w for w in p.wishes if w.negated and w.kind == "behind"]
    spread = {n: (0.3 + 0.4 * i, 1.6) for i, n in enumerate(COFFEE)}
    on = {**spread, "tray": (1.5, 0.4), "vase": (1.5, 0.45)}
    behind = {**spread, "tray": (1.5, 0.4), "vase": (1.5, 0.9)}
    assert check_wishes([w], posed(COFFEE, on))[0].held
    assert not check_wishes([w], posed(COFFEE, behind))[0].held


MAGAZINES = [f"magazine_{i}" for i in range(1, 5)]


def test_piles_of_a_group_split_it_evenly_and_are_judged_by_whats_on_what():
    for text in ("split the magazines into two piles of two",
                 "make two little piles of the magazines, two apiece"):
        p = api.plan("coffee_table", text, ["tray", *MAGAZINES])
        (w,) = wishes(p, "piles")
        assert w.objects == MAGAZINES and w.detail["count"] == 2 and not p.warnings, text
    names = ["tray", *MAGAZINES]
    two = {"tray": (2.5, 0.4), "magazine_1": (0.5, 1.5), "magazine_2": (0.5, 1.5),
           "magazine_3": (1.0, 1.5), "magazine_4": (1.0, 1.5)}
    one = {**two, "magazine_3": (0.5, 1.5), "magazine_4": (0.5, 1.5)}
    assert check_wishes([w], posed(names, two))[0].held
    assert not check_wishes([w], posed(names, one))[0].held


def test_the_verb_of_a_stack_is_read_and_a_thing_lying_shut_is_still_the_target():
    p = api.plan("dining", "Dinner for two, but stack the two plates on top of each other",
                 DINING_TWO)
    assert wishes(p, "stack") and not p.warnings
    p = api.plan("study", "stack the mouse on top of the closed laptop", STUDY)
    (w,) = wishes(p, "on")
    assert w.targets == ["laptop"]


def test_a_holder_said_first_is_where_the_thing_said_next_goes():
    p = api.plan("coffee_table", "tidy up, and on the tray put the keys in front of the "
                 "remote", COFFEE)
    assert [(w.objects, w.targets) for w in wishes(p, "on")] == [(["keys"], ["tray"])]
    assert [w.targets for w in wishes(p, "front")] == [["remote_controller"]]


def test_a_consequence_clause_asks_for_nothing_and_is_not_read_by_example():
    text = ("Just me tonight. The glass right of my plate please. I keep reaching over "
            "the cutlery otherwise.")
    p = api.plan("dining", text, ["serving_plate_1", "fork_1", "knife_1", "glass_1"])
    assert not p.warnings
    assert all(x["handedness"] == "right" for x in p.understanding["persons"])
    clause = next(c for c in p.understanding["clauses"] if "otherwise" in c["text"])
    assert clause["status"] == "understood" and clause["readings"][0].startswith("reason")
    p = api.plan("study", "the mug on the left, or I'll knock it over", STUDY)
    assert not p.warnings


def test_instead_of_a_place_keeps_the_thing_and_them_is_the_group_said():
    p = api.plan("coffee_table", "Instead of one on each side of the vase, I'd like both "
                 "candles in front of it, with the vase behind them.", COFFEE)
    assert "vase" not in (p.understanding.get("unwanted") or [])
    (behind,) = wishes(p, "behind")
    assert behind.objects == ["vase"] and behind.targets == ["candle_1", "candle_2"]
    p = api.plan("coffee_table", "no vase please", COFFEE)
    assert p.understanding["unwanted"] == ["vase"]


def test_lining_a_group_up_from_front_to_back_reads_the_verb_and_the_ends():
    p = api.plan("dressing_table", "Line the perfumes up from front to back, smallest at "
                 "the front nearest me and the biggest at the back.",
                 ["mirror", "perfume_small", "perfume_medium", "perfume_large"])
    (w,) = wishes(p, "sequence")
    assert w.objects == ["perfume_small", "perfume_medium", "perfume_large"]
    assert not p.warnings


def test_a_pile_of_things_stays_one_and_its_places_are_the_piles():
    p = api.plan("coffee_table", "could the pile of magazines go behind the vase, in the "
                 "middle at the back?", ["vase", *MAGAZINES])
    (stack,) = wishes(p, "stack")
    assert stack.objects == MAGAZINES
    (behind,) = wishes(p, "behind")
    assert behind.objects == ["magazine_1"]
    (centre,) = wishes(p, "centre")
    assert centre.detail["only"] == "across"  # the middle of the back, not the centre
    assert not any("cannot hold" in w for w in p.warnings)


def test_not_at_an_edge_is_out_of_that_band_not_the_other_half():
    p = api.plan("coffee_table", "the tray smack in the middle, not at the front edge", COFFEE)
    assert not p.warnings
    assert not any(g.relation == "back_half" for g in p.relations)


def test_a_wish_said_again_from_the_other_side_is_judged_and_asks_nothing_more():
    p = api.plan("coffee_table", "both candles in front of the vase, with the vase behind "
                 "them", COFFEE)
    (again,) = wishes(p, "behind")
    assert again.detail.get("converse_of") and not p.warnings
    assert not any(g.relation == "behind" for g in p.relations)


def test_an_end_kept_clear_is_its_outer_third_judged_not_the_other_half():
    p = api.plan("study", "The right-hand end of the desk is for my sketchbook, so keep that "
                 "end completely clear. Nothing there at all.", STUDY)
    (w,) = wishes(p, "clear_region")
    assert w.detail["region"] == "end"
    assert not any("keep that end" in x or "nothing there" in x for x in p.warnings)
    assert not any(g.relation == "left_half" and p.sources.get(str(g)) == "wish"
                   for g in p.relations)
    spread = {n: (0.3 + 0.3 * i, 1.0) for i, n in enumerate(STUDY)}
    assert check_wishes([w], posed(STUDY, spread))[0].held  # all left of x = 1.9
    assert not check_wishes([w], posed(STUDY, {**spread, "mug": (2.5, 1.0)}))[0].held


def test_two_in_front_of_one_thing_are_not_both_lined_up_with_it():
    p = api.plan("coffee_table", "both candles in front of the vase", COFFEE)
    assert not any(g.relation == "vertically_aligned" and "vase" in g.objects
                   for g in p.explicit)
    p = api.plan("dressing_table", "the three perfumes in front of the mirror",
                 ["mirror", "perfume_small", "perfume_medium", "perfume_large"])
    assert sum(g.relation == "vertically_aligned" for g in p.explicit) == 1


DINING_ONE = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1"]


def test_everything_for_my_place_beside_a_thing_of_it_is_the_rest_in_a_row():
    p = api.plan("dining", "could you put everything for my place on the left of the plate? "
                 "Nothing on the right, please.", DINING_ONE)
    first, again = wishes(p, "left")
    assert first.targets == ["serving_plate_1"] and "serving_plate_1" not in first.objects
    assert again.detail.get("converse_of") and not p.warnings
    assert ["left_of", "fork_1", "napkin_1"] in [[g.relation, *g.objects] for g in p.explicit]


def test_a_list_after_the_way_it_runs_is_in_that_order_and_cutlery_names_the_cutlery():
    p = api.plan("coffee_table", "tidy up - going left to right: remote, vase, keys", COFFEE)
    (w,) = wishes(p, "sequence")
    assert w.objects == ["remote_controller", "vase", "keys"] and not p.warnings
    p = api.plan("dining", "every piece of cutlery goes to the left of the plate", DINING_ONE)
    (w,) = wishes(p, "left")
    assert w.objects == ["fork_1", "knife_1", "spoon_1"] and not p.warnings


def test_rather_than_a_side_is_judged_not_read_as_the_other_side():
    p = api.plan("dressing_table", "Rather than having the lipstick and the makeup brush off "
                 "to the right of the palette, lay them both just in front of it, please.",
                 ["mirror", "palette", "lipstick", "makeup_brush"])
    (was,) = wishes(p, "right")
    assert was.negated and not wishes(p, "left") and not p.warnings
    assert not any(g.relation == "left_of" for g in p.explicit)


def test_further_than_usual_is_a_move_and_further_than_a_thing_a_comparison():
    (w,) = wishes(api.plan("study", "the mouse a bit further right than usual", STUDY), "shift")
    assert w.detail["dir"] == "right"
    (w,) = wishes(api.plan("study", "the lamp further left than the mug", STUDY), "beyond")
    assert w.targets == ["mug"] and w.detail["dir"] == "left"


def test_a_place_said_after_a_clause_that_placed_nothing_goes_on_with_its_thing():
    p = api.plan("dining", "Set the table for two, and lay my fork straight on the table, not "
                 "on the napkin.", [*DINING_TWO, "napkin_1", "napkin_2"])
    (w,) = [w for w in wishes(p, "not_on") if not w.detail.get("bare")]  # ('straight on the
    assert "fork_1" in w.objects and set(w.targets) == {"napkin_1", "napkin_2"}  # table' too)
    assert not p.understanding.get("unwanted")


def test_closer_to_a_thing_than_another_is_judged_against_that_one_only():
    one = ["serving_plate_1", "napkin_1", "fork_1", "knife_1", "spoon_1", "glass_1"]
    p = api.plan("dining", "could the spoon be closer to the plate than the knife is?", one)
    (w,) = wishes(p, "nearest")
    assert (w.objects, w.targets, w.detail["than"]) == (["spoon_1"], ["serving_plate_1"],
                                                         ["knife_1"])
    assert not p.warnings


def test_the_pile_moved_somewhere_stays_one_pile_of_them_all():
    coffee = ["tray", "keys", "remote_controller", "vase", *MAGAZINES]
    p = api.plan("coffee_table", "i read the magazines every night. keep the pile within 2 feet "
                 "of me", coffee)
    (stack,) = wishes(p, "stack")
    assert sorted(stack.objects) == MAGAZINES
    rel = {str(g) for g in p.relations}
    assert all(f"on_top_of({b}, {a})" in rel for a, b in itertools.pairwise(MAGAZINES))


def test_an_order_of_time_is_not_an_order_of_place():
    dressing = ["mirror", "moisturiser", "cleanser", "serum", "palette", "lipstick"]
    p = api.plan("dressing", "My routine is skincare first, then make-up, so put the palette "
                 "in front of the serum.", dressing)
    assert not wishes(p, "sequence")
    placed = api.plan("dressing", "the serum first, then the cleanser, then the moisturiser, "
                      "left to right", dressing)
    assert wishes(placed, "sequence")


def test_one_thing_behind_two_is_behind_each_of_them():
    dressing = ["mirror", "perfume_small", "perfume_medium", "perfume_large"]
    p = api.plan("dressing", "can the big perfume go behind the small one and the medium one?",
                 dressing)
    rel = {str(g) for g in p.explicit}
    assert {"behind(perfume_large, perfume_small)", "behind(perfume_large, perfume_medium)"} \
        <= rel
    assert not any(g.startswith("vertically_aligned(perfume_large") for g in rel)
