"""What gives way when relations cannot all hold: ranks by source, then kind; the user's
wishes never give way (planning.relax)."""

from setitup.models import GroundRelation, Scene
from setitup.planning.relax import rank, relax_failed, resolve_contradictions, source


def g(*args):
    return GroundRelation(relation=args[0], objects=list(args[1:]))


def test_a_wish_outranks_every_default_and_a_default_every_tidiness_preference(relations):
    wish = {str(g("near_left_edge", "mirror"))}
    sources = {str(g("horizontally_aligned", "a", "b")): "tidiness"}
    ranks = {
        "tidiness": rank(g("horizontally_aligned", "a", "b"), relations, wish, sources),
        "default region": rank(g("central_column", "mirror"), relations, wish),
        "default functional": rank(g("right_of", "perfume_small", "mirror"), relations, wish),
        "wish region": rank(g("near_left_edge", "mirror"), relations, wish),
    }
    assert list(ranks) == sorted(ranks, key=ranks.get)
    assert len(set(ranks.values())) == 4
    assert source(g("near_left_edge", "mirror"), wish) == "wish"
    assert source(g("central_column", "mirror"), wish) == "default"


def test_the_failed_defaults_on_a_failed_wish_give_way_whatever_their_kind(relations):
    plan = [g("right_of", "perfume_small", "mirror"), g("left_of", "serum", "mirror"),
            g("near_back_edge", "perfume_small"), g("near_left_edge", "mirror")]
    wish = [g("near_left_edge", "mirror")]
    failed = [g("right_of", "perfume_small", "mirror"), g("left_of", "serum", "mirror"),
              g("near_left_edge", "mirror")]
    kept, dropped = relax_failed(plan, failed, set(), relations, wish)
    assert [d["relation"] for d in dropped] == [["right_of", "perfume_small", "mirror"],
                                                ["left_of", "serum", "mirror"]]
    assert all(d["source"] == "default" and d["level"] == "functional" for d in dropped)
    assert "your wish on mirror" in dropped[0]["why"]
    assert kept == [g("near_back_edge", "perfume_small"), g("near_left_edge", "mirror")]
    # without the wish the same functional defaults stay (a fork is never moved off its side)
    assert relax_failed(plan, failed[:2], set(), relations)[1] == []


def test_the_regions_of_what_a_failed_wish_touches_give_way(relations):
    plan = [g("near_back_edge", "keyboard"), g("central_column", "monitor"),
            g("on_vertical_centreline", "monitor"), g("right_half", "mug")]
    wish = [g("near_back_edge", "keyboard")]
    near = {"keyboard": {"monitor"}, "monitor": {"keyboard"}, "mug": set()}
    kept, dropped = relax_failed(plan, [g("near_back_edge", "keyboard")], set(), relations,
                                 wish, near=near)
    assert [d["relation"] for d in dropped] == [["central_column", "monitor"],
                                                ["on_vertical_centreline", "monitor"]]
    assert "where your wish on keyboard needed room" in dropped[0]["why"]
    assert g("right_half", "mug") in kept and g("near_back_edge", "keyboard") in kept
    # with nothing touching it, nothing of others gives way
    assert relax_failed(plan, [g("near_back_edge", "keyboard")], set(), relations, wish,
                        near={})[1] == []


def test_a_tidiness_preference_that_failed_gives_way_before_a_default(relations):
    plan = [g("right_of", "cup", "plate"), g("horizontally_aligned", "cup", "plate")]
    sources = {str(g("right_of", "cup", "plate")): "tidiness"}
    _kept, dropped = relax_failed(plan, [g("right_of", "cup", "plate")], set(), relations,
                                  sources=sources)
    assert [d["relation"] for d in dropped] == [["right_of", "cup", "plate"]]
    assert dropped[0]["source"] == "tidiness"


def test_a_contradiction_between_a_wish_and_a_default_drops_the_default(relations):
    scene = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": "knife_1", "size": [0.05, 0.4]},
        {"name": "serving_plate_1", "size": [0.5, 0.5]}]})
    wish = g("left_of", "knife_1", "serving_plate_1")
    default = g("right_of", "knife_1", "serving_plate_1")
    kept, dropped = resolve_contradictions([default, wish], scene, relations, [wish])
    assert kept == [wish]
    assert dropped[0]["relation"] == ["right_of", "knife_1", "serving_plate_1"]
    assert dropped[0]["source"] == "default" and dropped[0]["rank"] < rank(
        wish, relations, {str(wish)})


def test_a_row_keeps_its_order_when_one_of_it_is_moved_out():
    from setitup.models import GroundRelation
    from setitup.planning.placements import override

    def r(*a):
        return GroundRelation(relation=a[0], objects=list(a[1:]))

    defaults = [r("right_of", "knife_1", "plate_1"), r("right_of", "spoon_1", "knife_1"),
                r("right_of", "glass_1", "spoon_1"), r("left_of", "napkin_1", "plate_1")]
    kept = override(defaults, moved={"knife_1"})
    assert r("right_of", "spoon_1", "plate_1") in kept  # re-targeted past the knife
    assert r("right_of", "glass_1", "spoon_1") in kept
    assert not any("knife_1" in x.objects for x in kept)
    # two moved in a row: past both
    kept = override(defaults, moved={"knife_1", "spoon_1"})
    assert r("right_of", "glass_1", "plate_1") in kept
    # a reference with no default on that side: the placed one follows it
    kept = override([r("right_of", "perfume_small", "mirror"), r("central_column", "mirror")],
                    moved={"mirror"})
    assert kept == [r("right_of", "perfume_small", "mirror")]


def test_what_ties_others_to_a_failed_wishs_object_gives_way_before_any_region(relations):
    plan = [g("left_of", "serum", "mirror"), g("right_of", "perfume_small", "mirror"),
            g("near_left_edge", "mirror"), g("central_column", "palette")]
    wish = [g("near_left_edge", "mirror")]
    kept, dropped = relax_failed(plan, [g("near_left_edge", "mirror")], set(), relations, wish,
                                 near={"mirror": {"palette"}})
    assert [d["relation"] for d in dropped] == [["left_of", "serum", "mirror"],
                                                ["right_of", "perfume_small", "mirror"]]
    assert kept == [g("near_left_edge", "mirror"), g("central_column", "palette")]


def test_anything_of_what_touches_a_failed_wish_gives_way_lowest_rank_first(relations):
    plan = [g("near_front_edge", "moisturiser"), g("near_right_edge", "moisturiser"),
            g("near_front_edge", "hairbrush"), g("front_half", "hairbrush")]
    wish = plan[:2]
    near = {"moisturiser": {"hairbrush"}}
    _kept, dropped = relax_failed(plan, [plan[1]], set(), relations, wish, near=near)
    assert [d["relation"] for d in dropped] == [["front_half", "hairbrush"]]  # region first
    _kept, dropped = relax_failed(plan[:3], [plan[1]], set(), relations, wish, near=near)
    assert [d["relation"] for d in dropped] == [["near_front_edge", "hairbrush"]]


def test_a_follower_of_a_moved_object_loses_the_regions_of_its_old_place():
    from setitup.planning.placements import override

    defaults = [g("central_column", "serving_plate_2"), g("right_of", "napkin_2",
                                                           "serving_plate_2"),
                g("central_column", "napkin_2"), g("near_back_edge", "napkin_2"),
                g("left_of", "spoon_2", "napkin_2"), g("central_column", "spoon_2"),
                g("vertical_symmetry_on_table", "napkin_2", "spoon_2"),
                g("central_column", "glass_1")]
    kept = override(defaults, moved={"serving_plate_2"})
    assert kept == [g("right_of", "napkin_2", "serving_plate_2"),
                    g("near_back_edge", "napkin_2"), g("left_of", "spoon_2", "napkin_2"),
                    g("central_column", "glass_1")]


def test_of_a_contradiction_the_relation_whose_going_ends_it_gives_way(relations):
    # the checker names every relation on the stuck pair; the tray's alignment and place
    # rank lower than the default keeping the glasses on it, but only that default's going
    # lets the user's "nothing on the tray" hold
    scene = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": "tray", "size": [0.8, 0.5]}, {"name": "glasses", "size": [0.2, 0.1]}]})
    wish = g("not_on_top_of", "glasses", "tray")
    plan = [g("near_front_edge", "tray"), g("central_column", "tray"),
            g("on_top_of", "glasses", "tray"), g("vertically_aligned", "glasses", "tray"), wish]
    kept, dropped = resolve_contradictions(plan, scene, relations, [wish])
    assert [d["relation"] for d in dropped] == [["on_top_of", "glasses", "tray"]]
    assert g("vertically_aligned", "glasses", "tray") in kept
    assert g("central_column", "tray") in kept and wish in kept


def test_relations_whose_types_say_the_opposite_contradict_whatever_their_bands(relations):
    scene = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": "remote", "size": [0.15, 0.24]}]})
    wish = g("clear_of_edges", "remote")
    kept, dropped = resolve_contradictions([g("near_front_edge", "remote"), wish], scene,
                                           relations, [wish])
    assert kept == [wish]
    assert "say the opposite" in dropped[0]["why"]


def test_what_gave_way_to_a_wish_is_told_from_what_gave_way_for_itself(relations):
    from setitup.planning.relax import for_a_wish

    plan = [g("right_of", "perfume_small", "mirror"), g("near_left_edge", "mirror"),
            g("horizontally_aligned", "cup", "plate")]
    wish = [g("near_left_edge", "mirror")]
    _, for_wish = relax_failed(plan, [g("right_of", "perfume_small", "mirror"),
                                      g("near_left_edge", "mirror")], set(), relations, wish)
    _, for_itself = relax_failed(plan, [g("horizontally_aligned", "cup", "plate")], set(),
                                 relations)
    assert for_a_wish(for_wish) and for_itself and not for_a_wish(for_itself)


def test_a_wish_whose_relations_hold_and_whose_check_does_not_frees_what_holds_others_by_it(
        relations):
    # 'the laptop the closest thing to me': every relation held, the laptop squeezed off
    # the front edge by the keyboard the defaults keep in the front half
    plan = [g("near_front_edge", "laptop"), g("front_half", "keyboard"),
            g("central_column", "keyboard"), g("near_back_edge", "monitor")]
    wish = plan[:1]
    near = {"laptop": {"keyboard"}, "keyboard": {"laptop"}}
    kept, dropped = relax_failed(plan, [], {"laptop"}, relations, wish, near=near,
                                 unmet={"laptop"})
    assert {tuple(d["relation"]) for d in dropped} <= {("front_half", "keyboard"),
                                                       ("central_column", "keyboard")}
    assert dropped and all("your wish on laptop" in d["why"] for d in dropped)
    assert g("near_front_edge", "laptop") in kept and g("near_back_edge", "monitor") in kept
    # without the wish's objects named, nothing a wish stands on gives way for it
    _kept, none = relax_failed(plan, [], set(), relations, wish, near=near)
    assert none == []


def test_a_failed_wish_relation_says_which_objects_are_stuck_before_the_unmet_wishes_do(
        relations):
    plan = [g("clear_of_centre", "candle_1"), g("left_of", "candle_1", "vase"),
            g("central_row", "vase")]
    wish = plan[:1]
    _kept, dropped = relax_failed(plan, [plan[0]], set(), relations, wish,
                                  unmet={"candle_1", "vase"})
    assert [d["relation"] for d in dropped] == [["left_of", "candle_1", "vase"]]


def test_a_failed_default_of_what_stands_against_a_wishs_objects_gives_way_whatever_its_kind(
        relations):
    # the magazines asked right of the vase take the place of the candle the row keeps there
    plan = [g("right_of", "magazine_1", "vase"), g("left_of", "vase", "candle_2"),
            g("central_row", "candle_1")]
    wish = plan[:1]
    near = {"candle_2": {"magazine_1"}, "magazine_1": {"candle_2"}}
    _kept, dropped = relax_failed(plan, [plan[1]], set(), relations, wish, near=near)
    assert [d["relation"] for d in dropped] == [["left_of", "vase", "candle_2"]]
    assert "your wish on magazine_1" in dropped[0]["why"]
    # not against the wish's objects: a functional default stays
    _kept, none = relax_failed(plan, [plan[1]], set(), relations, wish, near={})
    assert none == []


def test_the_held_places_of_a_failed_wishs_own_objects_give_way_last(relations):
    # the lamp asked behind the monitor that the defaults keep at the back edge
    plan = [g("behind", "lamp", "monitor"), g("near_back_edge", "monitor"),
            g("central_column", "monitor")]
    wish = plan[:1]
    _kept, dropped = relax_failed(plan, [plan[0]], set(), relations, wish, near={})
    assert {tuple(d["relation"]) for d in dropped} == {("central_column", "monitor")}
    assert all("your wish" in d["why"] for d in dropped)  # lowest rank first: the column


def test_a_failed_default_on_a_held_wishs_own_objects_gives_way_whatever_its_kind(relations):
    # the lamp asked and put behind the monitor, which the defaults keep at the back edge
    plan = [g("behind", "lamp", "monitor"), g("near_back_edge", "monitor"),
            g("central_column", "monitor"), g("right_of", "mouse", "keyboard")]
    wish = plan[:1]
    _kept, dropped = relax_failed(plan, [plan[1], plan[3]], set(), relations, wish, near={})
    assert [d["relation"] for d in dropped] == [["near_back_edge", "monitor"]]
    assert "your wish on monitor" in dropped[0]["why"]


def test_what_stands_on_a_failed_wishs_object_keeps_its_tie_while_anything_else_can_go(
        relations):
    plan = [g("on_top_of", "keys", "tray"), g("vertically_aligned", "tray", "vase"),
            g("central_row", "vase"), g("clear_of_edges", "tray")]
    wish = [g("clear_of_edges", "tray")]
    kept, dropped = relax_failed(plan, [], set(), relations, wish, unmet={"tray"},
                                 near={"tray": {"vase"}})
    assert [d["relation"] for d in dropped] == [["vertically_aligned", "tray", "vase"]]
    kept, dropped = relax_failed(kept, [], set(), relations, wish, unmet={"tray"},
                                 near={"tray": {"vase"}})
    assert [d["relation"] for d in dropped] == [["central_row", "vase"]]  # the thing in the way
    kept, dropped = relax_failed(kept, [], set(), relations, wish, unmet={"tray"})
    assert [d["relation"] for d in dropped] == [["on_top_of", "keys", "tray"]]  # the last tie


def test_a_failed_default_tying_a_held_wishs_object_to_another_thing_gives_way(relations):
    # the candles kept well clear of the magazines (held), the row keeping them by the vase
    plan = [g("away_from", "candle_1", "magazine_1"), g("left_of", "candle_1", "vase"),
            g("left_of", "vase", "candle_2"), g("central_column", "vase")]
    wish = plan[:1]
    _kept, dropped = relax_failed(plan, [plan[1], plan[3]], set(), relations, wish, near={})
    assert [d["relation"] for d in dropped] == [["left_of", "candle_1", "vase"]]
    assert "your wish" in dropped[0]["why"]  # given way for the wish, and said so


def test_a_failed_default_on_the_objects_of_a_wish_judged_and_held_gives_way(relations):
    # 'nothing within 15 cm of the left end': held by its own check (no relation says it), the
    # family's 'jewellery box at the left edge' failing beside it
    plan = [g("near_left_edge", "jewellery_box"), g("right_of", "watch", "jewellery_box")]
    failed = [g("near_left_edge", "jewellery_box")]
    kept, dropped = relax_failed(plan, failed, set(), relations, [],
                                 held={"jewellery_box", "watch", "mirror"})
    assert [d["relation"] for d in dropped] == [["near_left_edge", "jewellery_box"]]
    assert "your wish" in dropped[0]["why"]
    assert kept == [g("right_of", "watch", "jewellery_box")]
    # no wish held on it: the default stays (an edge default is never dropped to pass)
    assert relax_failed(plan, failed, set(), relations, [])[1] == []
