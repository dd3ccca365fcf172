"""Each kind of wish is checked on a layout by its own meaning: a pose that does what the
words say holds it, one that does not is 'not held' with the measure that decided."""

from __future__ import annotations

import pytest

from setitup import api
from setitup.models import Pose
from setitup.registry import get_registry
from setitup.robot import SCALE
from setitup.wishes import PersonPlace, WishPredicate, check_wishes

FRONT = PersonPlace(label="you", point=(1.5, 0.0), forward=(0.0, 1.0))
BACK = PersonPlace(label="guest", point=(1.5, 2.0), forward=(0.0, -1.0))


def scene(family: str, poses: dict[str, tuple[float, float, float]]):
    """The family's objects of those names, at those poses (table 3.0 x 2.0 or 3.0 x 1.5)."""
    base = api.family_objects(family, list(poses))
    return base.model_copy(update={"objects": [
        o.model_copy(update={"pose": Pose.model_validate(list(poses[o.name]))})
        for o in base.objects]})


def held(wish: WishPredicate, layout) -> bool:
    (result,) = check_wishes([wish], layout)
    assert result.measure  # every verdict says what decided it
    return result.held


@pytest.mark.parametrize(("x", "far", "expected"), [
    (2.4, False, True), (1.8, False, True), (0.6, False, False),
    (2.4, True, True), (1.8, True, False)])
def test_a_side_of_the_table_is_the_speakers_and_the_far_side_its_outer_third(x, far, expected):
    wish = WishPredicate(text="the lamp on the (far) right", kind="half", objects=["lamp"],
                         frame=FRONT, detail={"half": "right", **({"far": "far"} if far else {})})
    assert held(wish, scene("study", {"lamp": (x, 1.0, 0.0)})) is expected


def test_the_right_seen_from_the_back_edge_is_the_tables_left():
    wish = WishPredicate(text="on my right", kind="half", objects=["lamp"], frame=BACK,
                         detail={"half": "right"})
    assert held(wish, scene("study", {"lamp": (0.5, 1.0, 0.0)}))
    assert not held(wish, scene("study", {"lamp": (2.5, 1.0, 0.0)}))


@pytest.mark.parametrize(("xy", "expected"), [
    ((0.3, 0.3), True),  # the front-left corner
    ((0.3, 1.0), False),  # the left end, but mid-depth: only half the wish
    ((1.5, 0.3), False),  # the front, but mid-length: the other half
    ((2.7, 0.3), False)])  # the front-right corner
def test_a_corner_needs_both_its_coordinates(xy, expected):
    wish = WishPredicate(text="in the front left corner", kind="corner", objects=["lamp"],
                         frame=FRONT, detail={"fb": "front", "lr": "left"})
    assert held(wish, scene("study", {"lamp": (*xy, 0.0)})) is expected


def test_a_fraction_of_the_table_is_its_outer_part():
    wish = WishPredicate(text="the plant in the back quarter", kind="fraction",
                         objects=["plant"], frame=FRONT, detail={"fside": "back",
                                                                  "part": "quarter"})
    assert held(wish, scene("coffee", {"plant": (1.5, 1.7, 0.0)}))
    assert not held(wish, scene("coffee", {"plant": (1.5, 1.2, 0.0)}))


def test_on_means_on_the_other_objects_footprint():
    wish = WishPredicate(text="keys on the tray", kind="on", objects=["keys"],
                         targets=["tray"], frame=FRONT)
    assert held(wish, scene("coffee", {"keys": (1.5, 1.0, 0.0), "tray": (1.5, 1.0, 0.0)}))
    assert not held(wish, scene("coffee", {"keys": (0.4, 1.0, 0.0), "tray": (1.5, 1.0, 0.0)}))


def test_a_thing_on_a_group_lies_on_one_of_them():
    wish = WishPredicate(text="remote on top of the magazines", kind="on",
                         objects=["remote_controller"], targets=["magazine_1", "magazine_2"],
                         frame=FRONT)
    on_one = scene("coffee", {"remote_controller": (1.0, 1.0, 0.0), "magazine_1": (1.0, 1.0, 0.0),
                              "magazine_2": (2.2, 1.0, 0.0)})
    on_none = scene("coffee", {"remote_controller": (1.6, 0.3, 0.0),
                               "magazine_1": (1.0, 1.0, 0.0), "magazine_2": (2.2, 1.0, 0.0)})
    assert held(wish, on_one) and not held(wish, on_none)


@pytest.mark.parametrize(("kind", "mouse_x", "expected"), [
    ("left", 0.9, True), ("left", 2.1, False), ("right", 2.1, True)])
def test_left_and_right_of_an_object_are_the_speakers(kind, mouse_x, expected):
    wish = WishPredicate(text=f"the mouse {kind} of the keyboard", kind=kind,
                         objects=["mouse"], targets=["keyboard"], frame=FRONT)
    layout = scene("study", {"mouse": (mouse_x, 0.5, 0.0), "keyboard": (1.5, 0.5, 0.0)})
    assert held(wish, layout) is expected


def test_closer_to_me_than_is_nearer_the_speakers_edge():
    wish = WishPredicate(text="the book closer to me than the tray", kind="front",
                         objects=["book"], targets=["tray"], frame=FRONT)
    assert held(wish, scene("coffee", {"book": (1.5, 0.4, 0.0), "tray": (1.0, 1.3, 0.0)}))
    assert not held(wish, scene("coffee", {"book": (1.5, 1.6, 0.0), "tray": (1.0, 1.0, 0.0)}))


def test_together_and_apart_measure_the_gaps_between_the_objects():
    near = scene("dressing", {"toner": (0.5, 0.4, 0.0), "cleanser": (0.7, 0.4, 0.0),
                              "serum": (0.9, 0.4, 0.0)})
    far = scene("dressing", {"toner": (0.3, 0.4, 0.0), "cleanser": (1.5, 0.4, 0.0),
                             "serum": (2.7, 0.4, 0.0)})
    together = WishPredicate(text="together", kind="together",
                             objects=["toner", "cleanser", "serum"], frame=FRONT)
    apart = together.model_copy(update={"kind": "apart", "text": "apart"})
    assert held(together, near) and not held(together, far)
    assert held(apart, far) and not held(apart, near)


def test_a_sorted_row_runs_left_to_right_in_the_order_asked():
    wish = WishPredicate(text="smallest to largest", kind="sorted", frame=FRONT,
                         objects=["perfume_small", "perfume_medium", "perfume_large"])
    in_order = scene("dressing", {"perfume_small": (0.5, 1.0, 0.0),
                                  "perfume_medium": (0.9, 1.0, 0.0),
                                  "perfume_large": (1.4, 1.0, 0.0)})
    reversed_ = scene("dressing", {"perfume_small": (1.4, 1.0, 0.0),
                                   "perfume_medium": (0.9, 1.0, 0.0),
                                   "perfume_large": (0.5, 1.0, 0.0)})
    assert held(wish, in_order) and not held(wish, reversed_)


def test_a_measured_distance_is_checked_in_metres():
    limit = 0.30 / SCALE  # 'no more than 30cm from it', in table units
    wish = WishPredicate(text="no more than 30cm from it", kind="distance",
                         objects=["mug"], targets=["laptop"], frame=FRONT,
                         detail={"at_most": limit, "said": "30cm"})
    close = scene("study", {"mug": (2.3, 0.5, 0.0), "laptop": (1.5, 0.5, 0.0)})
    far = scene("study", {"mug": (2.9, 1.8, 0.0), "laptop": (0.6, 0.5, 0.0)})
    assert held(wish, close)
    assert not held(wish, far)
    (result,) = check_wishes([wish], far)
    assert "cm" in result.measure and "30cm" in result.measure


def test_seating_is_checked_on_the_places_people_were_given():
    across = WishPredicate(text="facing each other", kind="seating", people=[FRONT, BACK],
                           detail={"seating": "across"})
    side = WishPredicate(text="side by side", kind="seating",
                         people=[FRONT, FRONT.model_copy(update={"point": (2.2, 0.0)})],
                         detail={"seating": "side_by_side"})
    empty = scene("dining", {"serving_plate_1": (1.5, 0.4, 0.0)})
    assert held(across, empty) and held(side, empty)
    assert not held(across.model_copy(update={"people": side.people}), empty)


def test_a_hand_side_object_is_on_the_side_of_that_persons_hand():
    wish = WishPredicate(text="left-handed (eat)", kind="handedness", objects=["knife_1"],
                         targets=["serving_plate_1"], frame=FRONT, detail={"hand": "left"})
    mirrored = scene("dining", {"serving_plate_1": (1.5, 0.4, 0.0), "knife_1": (1.1, 0.4, 0.0)})
    usual = scene("dining", {"serving_plate_1": (1.5, 0.4, 0.0), "knife_1": (1.9, 0.4, 0.0)})
    assert held(wish, mirrored) and not held(wish, usual)


def test_a_negated_wish_holds_where_its_kind_does_not():
    wish = WishPredicate(text="not in front of me", kind="front_of_person", negated=True,
                         objects=["lamp"], people=[FRONT], frame=FRONT)
    assert held(wish, scene("study", {"lamp": (0.3, 1.7, 0.0)}))
    assert not held(wish, scene("study", {"lamp": (1.5, 0.5, 0.0)}))


def test_a_wish_on_an_object_the_layout_lacks_is_not_held_and_says_so():
    wish = WishPredicate(text="the vase in the middle", kind="centre", objects=["vase"])
    (result,) = check_wishes([wish], scene("coffee", {"tray": (1.5, 1.0, 0.0)}))
    assert not result.held and "vase" in result.measure


def test_a_clock_position_is_checked_within_an_hour():
    wish = WishPredicate(text="glass at 10 o'clock from the plate", kind="clock",
                         objects=["glass_1"], targets=["serving_plate_1"], frame=FRONT,
                         detail={"hour": 10})
    ten = scene("dining", {"serving_plate_1": (1.5, 0.5, 0.0), "glass_1": (1.1, 0.75, 0.0)})
    two = scene("dining", {"serving_plate_1": (1.5, 0.5, 0.0), "glass_1": (1.9, 0.75, 0.0)})
    assert held(wish, ten) and not held(wish, two)


def test_nobody_at_a_blocked_side_is_checked_on_the_places():
    wish = WishPredicate(text="nobody at the back", kind="seating", people=[FRONT, BACK],
                         frame=FRONT, detail={"seating": "blocked", "sides": ["back"]})
    assert not held(wish, scene("dining", {"serving_plate_1": (1.5, 0.4, 0.0)}))
    assert held(wish.model_copy(update={"people": [FRONT]}),
                scene("dining", {"serving_plate_1": (1.5, 0.4, 0.0)}))


def test_the_wishes_tolerance_is_the_relations_own():
    from setitup.relation import SATISFIED_EPS
    from setitup.wishes import SATISFIED

    assert SATISFIED == SATISFIED_EPS


def test_not_on_each_other_is_checked_pair_by_pair():
    from setitup.models import Scene
    from setitup.wishes import WishPredicate, check_wishes

    def scene(second_x):
        return Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
            {"name": "magazine_1", "size": [0.5, 0.7], "pose": [0.5, 1.5, 0.0]},
            {"name": "magazine_2", "size": [0.5, 0.7], "pose": [second_x, 1.5, 0.0]}]})

    w = WishPredicate(text="not in a pile", kind="not_on", objects=["magazine_1", "magazine_2"],
                      targets=["magazine_1", "magazine_2"])
    assert check_wishes([w], scene(1.2))[0].held
    assert not check_wishes([w], scene(0.5))[0].held


def test_a_hand_side_leaves_out_what_a_wish_puts_to_a_side():
    p = api.plan("dressing", "im a lefty but weirdly i hold the hair dryer in my right hand",
                 ["mirror", "comb", "hair_dryer", "hairbrush"])
    hands = [w for w in p.wishes if w.kind == "handedness"]
    assert hands and all("hair_dryer" not in w.objects for w in hands)
    assert "comb" in hands[0].objects


def test_the_nearest_is_nearer_the_target_than_anything_else():
    wish = WishPredicate(text="spoon closest to the plate", kind="nearest", objects=["spoon_1"],
                         targets=["serving_plate_1"], frame=FRONT)
    base = {"serving_plate_1": (1.5, 0.4, 0.0), "knife_1": (1.85, 0.4, 0.0)}
    assert held(wish, scene("dining", {**base, "spoon_1": (1.78, 0.4, 0.0),
                                       "knife_1": (1.95, 0.4, 0.0)}))
    assert not held(wish, scene("dining", {**base, "spoon_1": (2.1, 0.4, 0.0)}))
    me = WishPredicate(text="mug the closest thing to me", kind="nearest", objects=["mug"],
                       people=[FRONT])
    assert held(me, scene("study", {"mug": (1.5, 0.2, 0.0), "lamp": (1.5, 1.0, 0.0)}))
    assert not held(me, scene("study", {"mug": (2.5, 1.2, 0.0), "lamp": (1.5, 0.3, 0.0)}))


def test_nearer_than_one_thing_is_judged_against_that_thing_only():
    wish = WishPredicate(text="spoon closer to the plate than the knife", kind="nearest",
                         objects=["spoon_1"], targets=["serving_plate_1"], frame=FRONT,
                         detail={"than": ["knife_1"]})
    base = {"serving_plate_1": (1.5, 0.4, 0.0), "fork_1": (1.25, 0.4, 0.0)}
    # nearer than the knife, though the fork is nearer still: held
    assert held(wish, scene("dining", {**base, "spoon_1": (1.78, 0.4, 0.0),
                                       "knife_1": (1.95, 0.4, 0.0)}))
    assert not held(wish, scene("dining", {**base, "spoon_1": (2.1, 0.4, 0.0),
                                           "knife_1": (1.8, 0.4, 0.0)}))


def test_a_swap_holds_where_each_stands_in_the_others_places():
    wish = WishPredicate(text="swap the knife and spoon", kind="swap",
                         objects=["knife_1", "spoon_1"],
                         detail={"relations": [["right_of", "spoon_1", "serving_plate_1"],
                                               ["right_of", "knife_1", "spoon_1"]]})
    base = {"serving_plate_1": (1.5, 0.4, 0.0)}
    swapped = scene("dining", {**base, "spoon_1": (1.78, 0.4, 0.0), "knife_1": (1.95, 0.4, 0.0)})
    usual = scene("dining", {**base, "knife_1": (1.78, 0.4, 0.0), "spoon_1": (1.95, 0.4, 0.0)})
    library = get_registry().relations
    assert [r.held for s in (swapped, usual) for r in check_wishes([wish], s, library)] == [
        True, False]


def test_the_end_opposite_a_thing_is_checked_against_where_it_stands():
    wish = WishPredicate(text="mug at the opposite end from the mouse", kind="end",
                         objects=["mug"], targets=["mouse"], frame=FRONT,
                         detail={"from": "opposite", "side": "left"})
    assert held(wish, scene("study", {"mug": (0.3, 1.0, 0.0), "mouse": (2.2, 0.5, 0.0)}))
    # the mouse went left after all: the right end is the opposite one, whatever was planned
    assert held(wish, scene("study", {"mug": (2.7, 1.0, 0.0), "mouse": (0.8, 0.5, 0.0)}))
    assert not held(wish, scene("study", {"mug": (2.7, 1.0, 0.0), "mouse": (2.2, 0.5, 0.0)}))


def test_not_next_to_it_is_a_gap_beyond_near_and_away_from_it_twice_that():
    base = {"keyboard": (1.5, 0.3, 0.0)}
    apart = scene("study", {**base, "mouse": (2.65, 0.3, 0.0)})  # a gap of 0.325
    kw = {"kind": "away", "objects": ["mouse"], "targets": ["keyboard"], "frame": FRONT}
    not_next = WishPredicate(text="instead of by the keyboard", detail={"asked": "next"}, **kw)
    away = WishPredicate(text="away from the keyboard", **kw)
    gap = check_wishes([away], apart)[0].measure
    assert held(not_next, apart) and not held(away, apart), gap


def test_not_in_front_of_a_thing_is_not_standing_in_its_way_beside_and_nearer_is_fine():
    wish = WishPredicate(text="I don't want the lamp in front of the monitor", kind="front",
                         objects=["lamp"], targets=["monitor"], frame=FRONT, negated=True)
    in_the_way = scene("study", {"lamp": (1.6, 0.8, 0.0), "monitor": (1.5, 1.7, 0.0)})
    beside = scene("study", {"lamp": (2.6, 0.8, 0.0), "monitor": (1.5, 1.7, 0.0)})
    assert not held(wish, in_the_way)
    assert held(wish, beside)
    # said as a wish, in front is nearer, in line or not (several stand side by side)
    asked = wish.model_copy(update={"negated": False})
    assert held(asked, beside) and held(asked, in_the_way)


def test_one_thing_on_each_side_of_another_is_level_with_it_and_close():
    wish = WishPredicate(text="the candles either side of the vase", kind="flank",
                         objects=["candle_1", "candle_2"], targets=["vase"], frame=FRONT)
    vase = (1.5, 1.0, 0.0)
    assert held(wish, scene("coffee", {"vase": vase, "candle_1": (1.1, 1.0, 0.0),
                                       "candle_2": (1.9, 1.05, 0.0)}))
    assert not held(wish, scene("coffee", {"vase": vase, "candle_1": (1.9, 1.0, 0.0),
                                           "candle_2": (2.3, 1.0, 0.0)}))  # both on the right
    assert not held(wish, scene("coffee", {"vase": vase, "candle_1": (1.1, 1.0, 0.0),
                                           "candle_2": (1.9, 1.7, 0.0)}))  # one not level


def test_a_move_is_held_when_the_thing_stands_that_far_that_way_from_its_old_place():
    wish = WishPredicate(text="push the lamp back a bit", kind="shift", objects=["lamp"],
                         frame=FRONT, detail={"dir": "away", "from": {"lamp": [1.5, 0.8]}})
    assert held(wish, scene("study", {"lamp": (1.5, 1.2, 0.0)}))
    assert not held(wish, scene("study", {"lamp": (1.5, 0.85, 0.0)}))  # hardly moved
    unmeasured = wish.model_copy(update={"detail": {"dir": "away"}})
    assert not held(unmeasured, scene("study", {"lamp": (1.5, 1.2, 0.0)}))


def test_a_half_said_wholly_holds_only_with_the_whole_footprint_past_the_middle():
    wish = WishPredicate(text="none of the monitor past the middle", kind="half",
                         objects=["monitor"], frame=FRONT,
                         detail={"half": "left", "wholly": "yes"})
    width = api.family_objects("study", ["monitor"]).objects[0].size[0]
    assert held(wish, scene("study", {"monitor": (1.5 - width / 2, 1.5, 0.0)}))
    assert not held(wish, scene("study", {"monitor": (1.5 - width / 2 + 0.1, 1.5, 0.0)}))
    # its centre on the left is not enough
    plain = wish.model_copy(update={"detail": {"half": "left"}})
    assert held(plain, scene("study", {"monitor": (1.4, 1.5, 0.0)}))
    assert not held(wish, scene("study", {"monitor": (1.4, 1.5, 0.0)}))


def test_a_distance_from_the_tables_centre_is_the_footprints_not_the_centres():
    wish = WishPredicate(text="the mug a foot clear of the centre", kind="distance",
                         objects=["mug"], detail={"at_least": 0.6, "point": "centre"})
    half = api.family_objects("study", ["mug"]).objects[0].size[0] / 2
    assert held(wish, scene("study", {"mug": (1.5 + 0.6 + half + 0.01, 1.0, 0.0)}))
    # the centre 0.6 away, but the footprint reaching nearer
    assert not held(wish, scene("study", {"mug": (2.1, 1.0, 0.0)}))


def test_halfway_between_needs_the_two_gaps_the_same():
    wish = WishPredicate(text="the laptop halfway between the keyboard and the monitor",
                         kind="between", objects=["laptop"], targets=["keyboard", "monitor"],
                         detail={"halfway": "yes"})
    sizes = {o.name: o.size for o in api.family_objects(
        "study", ["keyboard", "laptop", "monitor"]).objects}
    front, back = 0.3, 1.8  # the keyboard's back side and the monitor's front side
    kb, mon = front - sizes["keyboard"][1] / 2, back + sizes["monitor"][1] / 2
    middle = (front + back) / 2
    assert held(wish, scene("study", {"keyboard": (1.5, kb, 0.0), "laptop": (1.5, middle, 0.0),
                                      "monitor": (1.5, mon, 0.0)}))
    packed = front + sizes["laptop"][1] / 2 + 0.02  # tight against the keyboard
    assert not held(wish, scene("study", {"keyboard": (1.5, kb, 0.0),
                                          "laptop": (1.5, packed, 0.0),
                                          "monitor": (1.5, mon, 0.0)}))
    between = wish.model_copy(update={"detail": {}})
    assert held(between, scene("study", {"keyboard": (1.5, kb, 0.0),
                                         "laptop": (1.5, packed, 0.0),
                                         "monitor": (1.5, mon, 0.0)}))


def test_a_measured_move_holds_between_half_and_one_and_a_half_times_the_measure():
    wish = WishPredicate(text="slide the mug about 30 cm to the right", kind="shift",
                         objects=["mug"], frame=FRONT,
                         detail={"dir": "right", "about": 0.6, "from": {"mug": [1.0, 1.0]}})
    assert held(wish, scene("study", {"mug": (1.6, 1.0, 0.0)}))
    assert not held(wish, scene("study", {"mug": (1.2, 1.0, 0.0)}))  # too little
    assert not held(wish, scene("study", {"mug": (2.1, 1.0, 0.0)}))  # too far


def test_a_corner_is_only_an_edge_for_a_thing_too_big_for_its_outer_quarter():
    wish = WishPredicate(text="the hairbrush in the front left corner", kind="corner",
                         objects=["hairbrush"], frame=FRONT, detail={"fb": "front", "lr": "left"})
    # 0.6 deep on a 1.5-deep table: it fits a quarter in from the front, so it must be there
    assert held(wish, scene("dressing", {"hairbrush": (0.3, 0.33, 0.0)}))
    assert not held(wish, scene("dressing", {"hairbrush": (0.3, 0.43, 0.0)}))


def test_a_thing_said_to_stay_holds_only_near_where_the_family_put_it():
    wish = WishPredicate(text="the keys stay where they are", kind="stay", objects=["keys"],
                         detail={"from": {"keys": [1.0, 0.5]}})
    assert held(wish, scene("coffee", {"keys": (1.05, 0.5, 0.0)}))
    assert not held(wish, scene("coffee", {"keys": (1.4, 0.5, 0.0)}))
    unmeasured = wish.model_copy(update={"detail": {}})
    assert not held(unmeasured, scene("coffee", {"keys": (1.0, 0.5, 0.0)}))


def test_a_distance_from_a_corner_is_the_footprints_from_that_corner_as_the_speaker_sees_it():
    wish = WishPredicate(text="the mug 30 cm from the back right corner", kind="distance",
                         objects=["mug"], frame=FRONT,
                         detail={"at_least": 0.9, "point": "corner", "fb": "back", "lr": "right"})
    assert held(wish, scene("study", {"mug": (1.5, 1.0, 0.0)}))
    assert not held(wish, scene("study", {"mug": (2.6, 1.7, 0.0)}))
    # seen from the back edge, its back right is the table's front left
    behind = wish.model_copy(update={"frame": BACK})
    assert held(behind, scene("study", {"mug": (2.6, 1.7, 0.0)}))
    assert not held(behind, scene("study", {"mug": (0.3, 0.3, 0.0)}))


def test_a_strip_said_down_the_middle_front_to_back_stays_in_the_middle():
    wish = WishPredicate(text="a strip 20cm wide straight up the middle with nothing in it",
                         kind="clear_region", objects=["laptop"],
                         detail={"region": "patch", "at": "centre", "width": 0.6,
                                 "depth": 0.6, "whole": "depth"})
    # the laptop over the middle: a strip a third of a metre to the side would be clear,
    # but the one asked runs down the middle
    assert not held(wish, scene("study", {"laptop": (1.85, 1.0, 0.0)}))
    assert held(wish, scene("study", {"laptop": (2.5, 1.0, 0.0)}))


def test_a_group_sent_to_a_corner_whole_has_its_middle_there_and_all_of_it_in_that_quarter():
    wish = WishPredicate(text="the piles still in the back left", kind="corner",
                         objects=["magazine_1", "magazine_2"], frame=FRONT,
                         detail={"fb": "back", "lr": "left", "whole": True})
    side_by_side = {"magazine_1": (0.35, 1.6, 0.0), "magazine_2": (0.85, 1.6, 0.0)}
    assert held(wish, scene("coffee", side_by_side))
    one_each = {"magazine_1": (0.35, 1.6, 0.0), "magazine_2": (1.7, 1.6, 0.0)}
    assert not held(wish, scene("coffee", one_each))
    # said of each thing, every one of them is in the corner's outer quarter
    each = wish.model_copy(update={"detail": {"fb": "back", "lr": "left"}})
    assert not held(each, scene("coffee", side_by_side))


def test_a_measured_comparison_holds_only_within_its_band_beyond_the_other():
    wish = WishPredicate(text="the mug about 15 cm further back than the lamp", kind="beyond",
                         objects=["mug"], targets=["lamp"], frame=FRONT,
                         detail={"dir": "back", "about": 0.4688, "metres": 0.15})
    def at(dy: float):
        return scene("study", {"lamp": (2.0, 0.6, 0.0), "mug": (2.4, 0.6 + dy, 0.0)})
    assert held(wish, at(0.47)) and held(wish, at(0.3))
    assert not held(wish, at(0.1))  # further back, but by far less than said
    assert not held(wish, at(0.9))  # far more than 'about' allows
    assert not held(wish, at(-0.47))  # the other way
    bare = wish.model_copy(update={"detail": {"dir": "back"}})
    assert held(bare, at(0.1))  # no measure: any amount further
