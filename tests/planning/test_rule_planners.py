"""The offline rule planners generalise beyond the dev instructions."""

import itertools
from collections import Counter

import pytest

from setitup import api
from setitup.extract import check_relations
from setitup.planning import plan

CONTRADICTIONS = [("front_half", "back_half"), ("left_half", "right_half"),
                  ("near_front_edge", "near_back_edge"), ("near_left_edge", "near_right_edge"),
                  ("near_front_edge", "back_half"), ("near_back_edge", "front_half"),
                  ("centered_table", "left_half"), ("centered_table", "right_half")]


def unary(result):
    per = {}
    for g in result.relations:
        if len(g.objects) == 1:
            per.setdefault(g.objects[0], set()).add(g.relation)
    return per


def assert_consistent(result):
    for obj, rels in unary(result).items():
        for a, b in CONTRADICTIONS:
            assert not {a, b} <= rels, (obj, rels)
    pairs = Counter((g.relation, tuple(g.objects)) for g in result.relations)
    assert max(pairs.values()) == 1
    for g in result.relations:
        if g.relation in ("left_of", "right_of"):
            other = "right_of" if g.relation == "left_of" else "left_of"
            assert (other, tuple(g.objects)) not in pairs


def western(n):
    return [f"{c}_{i}" for i in range(1, n + 1)
            for c in ("serving_plate", "napkin", "fork", "knife", "spoon", "glass")]


@pytest.mark.slow
@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6])
def test_dining_planner_sets_a_place_for_every_diner(registry, n):
    words = {1: "one", 2: "two", 3: "three", 4: "four", 5: "5", 6: "six"}
    result = api.plan("dining", f"Dinner for {words[n]} please", western(n))
    unaries = unary(result)
    edges = [next(r for r in unaries[f"serving_plate_{i}"] if r.startswith("near_"))
             for i in range(1, n + 1)]
    assert sorted(Counter(edges).values()) == sorted(Counter(
        ["near_front_edge"] * ((n + 1) // 2) + ["near_back_edge"] * (n // 2)).values())
    for i in range(1, n + 1):
        assert ["on_top_of", f"fork_{i}", f"napkin_{i}"] in [g.model_dump()
                                                            for g in result.relations]
    assert_consistent(result)


def test_front_and_back_diners_get_mirrored_cutlery(registry):
    result = {str(g) for g in api.plan("dining", "dinner for two", western(2)).relations}
    assert "left_of(napkin_1, serving_plate_1)" in result
    assert "right_of(knife_1, serving_plate_1)" in result
    assert "right_of(napkin_2, serving_plate_2)" in result  # the back diner's left
    assert "left_of(knife_2, serving_plate_2)" in result


def test_a_left_handed_diner_gets_the_setting_swapped(registry):
    result = {str(g) for g in api.plan("dining", "Just me tonight, and I am left-handed",
                                       western(1)).relations}
    assert "right_of(napkin_1, serving_plate_1)" in result
    assert "left_of(knife_1, serving_plate_1)" in result


def test_mixed_handedness_among_four_diners(registry):
    result = api.plan("dining", "table for four; two of us are left-handed", western(4))
    notes = result.notes[0]
    assert notes.count("left-handed") == 2 and notes.count("right-handed") == 2


def test_parent_and_child_sit_together_with_the_baby_items(registry):
    objects = ["serving_plate", "fork", "knife", "baby_plate", "baby_bowl", "baby_spoon"]
    result = {str(g) for g in api.plan(
        "dining", "dinner for me and my little daughter", objects).relations}
    assert "on_top_of(baby_bowl, baby_plate)" in result
    assert "near_front_edge(baby_plate)" in result and "near_front_edge(serving_plate)" in result


def test_chinese_style_puts_the_rice_bowl_on_the_small_plate(registry):
    objects = ["small_plate_1", "rice_bowl_1", "chopsticks_1", "small_plate_2", "rice_bowl_2",
               "chopsticks_2", "medium_plate_1", "medium_plate_2", "medium_plate_3",
               "medium_plate_4"]
    result = {str(g) for g in api.plan("dining", "Chinese dinner for two", objects).relations}
    assert "on_top_of(rice_bowl_1, small_plate_1)" in result
    assert "right_of(chopsticks_1, small_plate_1)" in result
    assert any(r.startswith("regular_grid(medium_plate_1") for r in result)


@pytest.mark.slow
def test_unknown_objects_get_fallback_relations_and_are_listed(registry):
    result = api.plan("dining", "dinner for two", [*western(2), "candelabra:0.2x0.2"])
    assert result.fallback == ["candelabra"]
    assert unary(result)["candelabra"]


@pytest.mark.parametrize("instruction, expected", [
    ("Tidy up the coffee table", "tidy"),
    ("We're having friends over for a movie night", "party"),
    ("Coffee for three, please", "drinks"),
    ("Set up a game of chess", "game"),
    ("I want to answer emails on my laptop", "work"),
    ("Make space so I can read", "read"),
])
def test_coffee_table_activities(registry, instruction, expected):
    fam = registry.family("coffee")
    scene = fam.objects(["tray", "keys", "vase", "coffee_cup_1", "coffee_cup_2"])
    assert fam.parameters(instruction, scene)["activity"] == expected


def test_coffee_for_three_gives_each_participant_their_cup(registry):
    result = api.plan("coffee", "coffee for three", ["coffee_pot", "coffee_cup_1",
                                                     "coffee_cup_2", "coffee_cup_3", "vase"])
    per = unary(result)
    assert "centered_table" in per["coffee_pot"]
    assert all("near_front_edge" in per[f"coffee_cup_{i}"] for i in (1, 2, 3))
    assert "back_half" in per["vase"]
    assert_consistent(result)


def test_left_handed_study_desk_mirrors_the_mouse(registry):
    right = {str(g) for g in api.plan("study", "work on my computer",
                                      ["keyboard", "monitor", "mouse"]).relations}
    left = {str(g) for g in api.plan("study", "work on my computer, I'm left-handed",
                                     ["keyboard", "monitor", "mouse"]).relations}
    assert "right_of(mouse, keyboard)" in right and "left_of(mouse, keyboard)" in left
    assert "near_back_edge(monitor)" in right


@pytest.mark.slow
def test_planner_relations_of_the_dev_instructions_hold_on_the_reference_layouts(registry):
    """Not a target the planner was tuned on (it is tuned on training examples); reported."""
    held = total = 0
    for name in ("study", "coffee", "dining"):
        fam = registry.family(name)
        for case in fam.dev_cases():
            result = plan(fam, case.instruction, case.scene)
            res = check_relations(case.scene, result.relations, registry.relations)
            held += sum(h for _, h, _ in res)
            total += len(res)
    assert held / total >= 0.8


def test_a_diner_in_the_middle_of_an_edge_has_the_dish_on_the_centreline(registry):
    """The central column alone lets a setting slide a quarter of the table sideways; the
    diner's own pair mirrored about the centreline, in line with the dish, pins it there."""
    two = {str(g) for g in api.plan("dining", "dinner for two", western(2)).relations}
    assert "vertical_symmetry_on_table(napkin_1, knife_1)" in two
    assert "vertical_line_symmetry(serving_plate_1, napkin_1, knife_1)" in two
    ramen = {str(g) for g in api.plan(
        "dining", "Please prepare a table for one, set up for dining on ramen.",
        ["ramen_bowl", "chopsticks", "spoon", "medium_plate_1", "medium_plate_2"]).relations}
    # chopsticks and spoon are both on one side, and the shared plates stand in another row
    # (a line symmetry puts its axis object in the pair's row): the centre column it is
    assert "vertical_symmetry_on_table(medium_plate_1, medium_plate_2)" in ramen
    assert "central_column(ramen_bowl)" in ramen
    assert not any(r.startswith("vertical_line_symmetry(ramen_bowl") for r in ramen)
    # off the centreline a setting is still mirrored about its own dish (as people lay
    # one), but its pair is not mirrored about the table's centreline
    side = {str(g) for g in api.plan("dining", "dinner for two, side by side",
                                     western(2)).relations}
    assert "vertical_line_symmetry(serving_plate_1, napkin_1, knife_1)" in side
    assert "vertical_symmetry_on_table(napkin_1, knife_1)" not in side


def test_a_shared_grid_of_four_stays_compact_and_centred(registry):
    result = {str(g) for g in api.plan(
        "dining", "Please prepare a Chinese-style dining table for two guests.",
        [f"medium_plate_{i}" for i in range(1, 5)] + [
            f"{c}_{i}" for i in (1, 2) for c in ("small_plate", "rice_bowl", "chopsticks",
                                                 "spoon")]).relations}
    assert "regular_grid(medium_plate_1, medium_plate_2, medium_plate_3, medium_plate_4)" in result
    assert {"left_of(medium_plate_1, medium_plate_2)", "left_of(medium_plate_3, medium_plate_4)",
            "horizontal_symmetry_on_table(medium_plate_1, medium_plate_3)",
            "vertical_symmetry_on_table(medium_plate_1, medium_plate_2)"} <= result


def test_a_back_diners_items_and_every_glass_stay_near_their_edge(registry):
    result = {str(g) for g in api.plan("dining", "dinner for two", western(2)).relations}
    assert {"near_back_edge(knife_2)", "near_back_edge(napkin_2)",
            "near_back_edge(spoon_2)"} <= result
    # a glass stands a little behind the row: near the edge, not level with the dish
    assert "near_back_edge(glass_2)" in result and "near_front_edge(glass_1)" in result
    assert "horizontally_aligned(glass_1, serving_plate_1)" not in result


def test_a_back_diners_cutlery_is_level_with_the_plate_where_their_depths_agree(registry):
    """Bottoms level keep a back seat's near edges (the tops) level only between items of
    about the plate's depth: the fork, knife and spoon (0.44, 0.44, 0.40 against 0.36) are
    aligned with it, the napkin (0.48) is not, as in the authors' layouts."""
    result = {str(g) for g in api.plan("dining", "dinner for two", western(2)).relations}
    for item in ("fork", "knife", "spoon"):
        assert f"horizontally_aligned({item}_2, serving_plate_2)" in result
    assert "horizontally_aligned(napkin_2, serving_plate_2)" not in result
    assert "horizontally_aligned(napkin_1, serving_plate_1)" in result  # front: bottoms are near


def test_a_wish_the_family_already_holds_keeps_the_familys_other_relations(registry):
    """'so I can place my keys there' asks what the tidy plan does anyway (keys on the tray,
    the tray within reach): the keys stay beside the remote and the tray under the vase."""
    result = api.plan("coffee", "Could you please tidy up the coffee table to create more "
                      "space, and make sure the tray is within easy reach so I can place my "
                      "keys there?", ["tray", "keys", "remote_controller", "vase"])
    said = {str(g) for g in result.relations}
    assert "on_top_of(keys, tray)" in {str(g) for g in result.explicit}
    assert {"on_top_of(keys, tray)", "left_of(keys, remote_controller)",
            "vertically_aligned(tray, vase)"} <= said


def test_a_row_the_user_orders_keeps_the_familys_alignments_through_it(registry):
    """Perfumes 'in order of size' are the user's row now, still level with the mirror
    (they stood behind it when every family relation through the row was dropped)."""
    result = api.plan("dressing", "Set up my dressing table and keep my perfumes in order of "
                      "size.", ["mirror", "perfume_small", "perfume_medium", "perfume_large"])
    said = {str(g) for g in result.relations}
    assert "sorted(perfume_small, perfume_medium, perfume_large)" in said
    for p in ("perfume_small", "perfume_medium", "perfume_large"):
        assert f"horizontally_aligned(mirror, {p})" in said


def test_hair_tools_stand_at_the_dominant_end_of_the_front_row(registry):
    """Left-handed: the slimmest hair tool by the left edge, the hair dryer beside it."""
    result = {str(g) for g in api.plan("dressing", "I'm left-handed; set up the vanity.",
                                       ["mirror", "palette", "comb", "hair_dryer"]).relations}
    assert {"near_left_edge(comb)", "right_of(hair_dryer, comb)"} <= result


def test_coffee_work_item_sits_under_the_centrepiece(registry):
    result = {str(g) for g in api.plan(
        "coffee", "Could you please clear the coffee table for me? I need to work on my laptop.",
        ["laptop", "coffee_cup", "vase", "magazine_1"]).relations}
    assert {"centered_table(vase)", "vertically_aligned(laptop, vase)",
            "horizontally_aligned(coffee_cup, laptop)"} <= result


def test_party_drinks_stand_in_two_rows_mirrored_about_both_centrelines(registry):
    drinks = [f"beverage_{i}" for i in range(1, 7)]
    result = {str(g) for g in api.plan(
        "coffee", "Set up the coffee table for the party with snacks and drinks.",
        [*drinks, "snack_bowl_1", "snack_bowl_2"]).relations}
    front, back = drinks[:3], drinks[3:]
    assert {f"left_of({a}, {b})" for row in (front, back)
            for a, b in itertools.pairwise(row)} <= result
    assert {f"horizontal_symmetry_on_table({a}, {b})"
            for a, b in zip(front, back, strict=True)} <= result
    assert {f"in_front_of({a}, {b})" for a, b in zip(front, back, strict=True)} <= result
    assert {f"vertical_symmetry_on_table({row[0]}, {row[-1]})" for row in (front, back)} <= result


CHINESE_FOR_TWO = [*(f"medium_plate_{i}" for i in range(1, 5)),
                   *(f"{c}_{i}" for i in (1, 2)
                     for c in ("small_plate", "rice_bowl", "chopsticks", "spoon"))]


def test_shared_dishes_in_two_rows_stand_each_right_in_front_of_the_one_behind(registry):
    """Mirrored rows alone may spread apart in the central band, out of reach across it."""
    result = {str(g) for g in api.plan(
        "dining", "Please prepare a Chinese-style dining table for two guests.",
        CHINESE_FOR_TWO).relations}
    assert {"regular_grid(medium_plate_1, medium_plate_2, medium_plate_3, medium_plate_4)",
            "in_front_of(medium_plate_1, medium_plate_3)",
            "in_front_of(medium_plate_2, medium_plate_4)"} <= result


def test_a_diner_mid_edge_with_nothing_mirrored_either_side_has_the_dish_on_the_centreline(
        registry):
    chinese = {str(g) for g in api.plan(
        "dining", "Please prepare a Chinese-style dining table for two guests.",
        CHINESE_FOR_TWO).relations}
    assert {"on_vertical_centreline(small_plate_1)",
            "on_vertical_centreline(small_plate_2)"} <= chinese
    # fork and knife mirrored about the plate already hold it there
    western = {str(g) for g in api.plan(
        "dining", "Set the dining table for two facing each other.",
        ["serving_plate_1", "fork_1", "knife_1", "serving_plate_2", "fork_2", "knife_2"]
    ).relations}
    assert "vertical_line_symmetry(serving_plate_1, fork_1, knife_1)" in western
    assert not any(g.startswith("on_vertical_centreline") for g in western)


def test_a_tidy_coffee_table_has_its_tray_under_the_centrepiece_at_the_very_centre(registry):
    result = {str(g) for g in api.plan(
        "coffee", "Could you please tidy up the coffee table?",
        ["tray", "keys", "vase", "candle_1", "candle_2"]).relations}
    assert {"vertically_aligned(tray, vase)", "centered_table(vase)",
            "on_vertical_centreline(vase)", "on_horizontal_centreline(vase)"} <= result


def test_the_things_on_a_tidy_tables_tray_stand_centred_at_the_front(registry):
    """Three things too wide for one row on the tray: keys and remote in a row centred on it
    at the table's front edge, the glasses (the widest) in line with the tray's centre."""
    result = {str(g) for g in api.plan(
        "coffee", "Could you please tidy up the coffee table.",
        ["tray", "keys", "glasses", "remote_controller", "vase"]).relations}
    assert {"on_vertical_centreline(tray)", "left_of(keys, remote_controller)",
            "vertical_line_symmetry(tray, keys, remote_controller)",
            "near_front_edge(keys)", "near_front_edge(remote_controller)",
            "vertically_aligned(glasses, tray)"} <= result
    assert "near_front_edge(glasses)" not in result


def test_a_tray_out_of_the_activitys_way_keeps_its_things_off_the_front_edge(registry):
    result = {str(g) for g in api.plan(
        "coffee", "Set up the coffee table for the party with snacks.",
        ["tray", "keys", "remote_controller", "snack_bowl_1", "snack_bowl_2"]).relations}
    assert {"near_back_edge(tray)",
            "vertical_line_symmetry(tray, keys, remote_controller)"} <= result
    assert not any(g.startswith("near_front_edge(") for g in result
                   if "keys" in g or "remote" in g)


def test_a_game_moves_the_decorations_back_but_keeps_their_centrepiece_on_the_axis(registry):
    result = {str(g) for g in api.plan(
        "coffee", "Set up the coffee table for a game of chess with coffee for two.",
        ["chess_board", "coffee_cup_1", "coffee_cup_2", "vase", "candle_1", "candle_2"]
    ).relations}
    assert {"back_half(vase)", "on_vertical_centreline(vase)",
            "aligned_in_horizontal_line(candle_1, vase, candle_2)"} <= result
    assert "on_vertical_centreline(candle_1)" not in result


def test_the_study_drink_stands_in_the_middle_row_at_the_dominant_edge(registry):
    right = {str(g) for g in api.plan(
        "study", "Set up my desk for working on my laptop.", ["laptop", "mug"]).relations}
    assert {"central_row(mug)", "near_right_edge(mug)"} <= right
    left = {str(g) for g in api.plan(
        "study", "I'm left-handed; set up my desk for my laptop.", ["laptop", "mug"]).relations}
    assert "near_left_edge(mug)" in left


def test_a_lone_main_device_stands_on_the_centreline_in_front_of_the_user(registry):
    """Every reference layout puts it there; the centre column alone let a notepad stand 0.6
    to the side. Two of a kind share the middle instead, mirrored about it."""
    notepad = {str(g) for g in api.plan(
        "study", "I predominantly use my notepad for work.", ["notepad", "pen", "lamp"]
    ).relations}
    assert "on_vertical_centreline(notepad)" in notepad
    desk = {str(g) for g in api.plan(
        "study", "Set up my computer.", ["monitor", "keyboard", "mouse"]).relations}
    assert {"on_vertical_centreline(monitor)", "on_vertical_centreline(keyboard)"} <= desk
    two = {str(g) for g in api.plan(
        "study", "I work on two notepads at the same time.", ["notepad_1", "notepad_2"]
    ).relations}
    assert "vertical_symmetry_on_table(notepad_1, notepad_2)" in two
    assert not any(g.startswith("on_vertical_centreline") for g in two)


def test_reading_with_a_teapot_leaves_the_centre_to_the_centrepiece(registry):
    """Both pinned to the table's centre they cannot both hold (the layout came out
    best-effort): the vase takes it, the pot stands in the middle beside it."""
    result = {str(g) for g in api.plan(
        "coffee", "I'm left-handed and want to read my book with a cup of tea.",
        ["book", "tea_cup", "tea_pot", "vase", "tray", "keys"]).relations}
    assert {"on_vertical_centreline(vase)", "on_horizontal_centreline(vase)"} <= result
    assert not {"centered_table(tea_pot)", "on_vertical_centreline(tea_pot)"} & result
    assert {"central_row(tea_pot)", "central_column(tea_pot)"} <= result


def test_a_moved_object_leaves_what_stood_beside_it_where_it_stands():
    """The defaults keep the keys on the tray, left of the remote; the user moves the remote
    to the left end. The keys stay on the tray (nothing places them by the remote now), so
    the plan asks nothing that cannot hold together with the wish."""
    from setitup import api

    objects = ["tray", "keys", "remote_controller", "vase", "candle_1", "candle_2"]
    plan = api.plan("coffee", "put the remote on the left end of the table", objects)
    rels = set(map(str, plan.relations))
    assert "on_top_of(keys, tray)" in rels and "near_left_edge(remote_controller)" in rels
    assert not any("keys" in r and "remote_controller" in r for r in rels)
    default = set(map(str, api.plan("coffee", "tidy up the coffee table", objects).relations))
    assert any("keys" in r and "remote_controller" in r for r in default)  # the tie it drops


def test_a_setting_that_fills_its_share_of_the_edge_stands_its_glass_behind_the_row():
    # three a side, a glass each: plate, fork, knife and glass with the gaps between them
    # take more than 80 % of a diner's third of the edge
    names = [f"{k}_{i}" for i in range(1, 7) for k in ("serving_plate", "fork", "knife", "glass")]
    p = api.plan("dining", "table for six, all of us left-handed", names)
    rel = {str(g) for g in p.relations}
    assert "behind(glass_1, knife_1)" in rel or "in_front_of(glass_1, knife_1)" in rel
    # two a side have the room for the glass beside the knife
    two = api.plan("dining", "table for four", names[:16])
    assert not any(str(g).startswith(("behind(glass", "in_front_of(glass")) for g in two.relations)
