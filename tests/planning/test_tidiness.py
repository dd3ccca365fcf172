"""Tidiness preferences from the family's example layouts (planning.tidiness)."""

from setitup import api
from setitup.models import GroundRelation, Scene
from setitup.planning.tidiness import (
    holding_out,
    mapping,
    people_layouts,
    preferences,
    similarity,
)
from setitup.registry import get_registry


def dining():
    family = get_registry().family("dining")
    return family, family.examples()


def test_an_example_shares_its_neighbours_relations_with_a_request_like_it():
    _family, examples = dining()
    ex = examples[0].scene
    request = ex.model_copy(update={"objects": [o.model_copy(update={"pose": None})
                                                for o in ex.objects]})
    assert similarity(request, ex) == 1.0
    prefs = preferences([("example 1", ex)], request)
    assert prefs, "an example's own objects get its relations"
    # each holds in the example itself, read the same way
    from setitup.evaluation.authors import extract
    held = extract(ex)
    assert all((g.relation, tuple(g.objects)) in held or (
        g.relation, tuple(sorted(g.objects))) in held for g in prefs)


def test_a_held_out_example_gives_nothing_and_an_unlike_request_gets_nothing():
    _family, examples = dining()
    ex = examples[0]
    assert preferences([("example 1", ex.scene)], ex.scene, exclude=["example 1"]) == []
    unlike = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": "laptop", "size": [1.0, 0.6]}, {"name": "lamp", "size": [0.2, 0.3]}]})
    assert preferences(people_layouts(_family), unlike) == []


def test_peoples_layouts_are_the_examples_and_the_posed_dev_cases_by_key():
    family, examples = dining()
    keys = [key for key, _ in people_layouts(family)]
    assert keys[:len(examples)] == [f"example {ex.index or i}" for i, ex in
                                    enumerate(examples, 1)]
    assert [k for k in keys if k.startswith("dev ")] == [
        f"dev {c.index}" for c in family.dev_cases() if c.scene.is_posed]


def test_instead_the_familys_aesthetic_relations_give_way_to_the_layouts():
    family, _ = dining()
    _, names = family.default_request()
    from setitup.planning.relax import level
    library = get_registry().relations
    with holding_out(()):
        under = api.plan("dining", "Dinner for two.", names)
    with holding_out((), instead=True):
        instead = api.plan("dining", "Dinner for two.", names)
    aesthetic = [g for g in under.relations if under.sources.get(str(g)) == "default"
                 and level(g, library) == 0]
    assert aesthetic, "the family's rules ask aesthetic relations of their own"
    assert not [g for g in instead.relations if instead.sources.get(str(g)) == "default"
                and level(g, library) == 0]
    assert "tidiness" in instead.sources.values()
    kinds = {g.relation for g in instead.relations if instead.sources.get(str(g)) == "tidiness"}
    assert kinds & {"vertical_line_symmetry", "vertical_symmetry_on_table"}


def test_objects_map_category_by_category_in_name_order():
    ex = Scene.model_validate({"objects": [{"name": "fork_2", "size": [0.1, 0.4]},
                                           {"name": "fork_1", "size": [0.1, 0.4]},
                                           {"name": "cup_1", "size": [0.2, 0.2]}]})
    ours = Scene.model_validate({"objects": [{"name": "fork_10", "size": [0.1, 0.4]},
                                             {"name": "fork_3", "size": [0.1, 0.4]}]})
    assert mapping(ex, ours) == {"fork_1": "fork_3", "fork_2": "fork_10"}


def test_preferences_rank_lowest_and_give_way_to_what_the_user_placed():
    family, _ = dining()
    _, names = family.default_request()
    with holding_out(()):
        plan = api.plan("dining", "Dinner for two.", names)
        placed = api.plan("dining", "Dinner for two, put my knife on the left of my plate.",
                          names)
    tidy = [k for k, v in plan.sources.items() if v == "tidiness"]
    assert tidy and all(plan.ranks[k] <= 2 for k in tidy)
    wish = GroundRelation(relation="left_of", objects=["knife_1", "serving_plate_1"])
    assert wish in placed.relations and placed.sources[str(wish)] == "wish"
    tidy = [g for g in placed.relations if placed.sources.get(str(g)) == "tidiness"]
    assert tidy and not [g for g in tidy if set(g.objects) == {"knife_1", "serving_plate_1"}
                         and g.relation in ("right_of", "left_of")]
    # the layouts of people keep the knife right of the plate: that gave way to the wish
    gave_way = [r for r in placed.relaxed if r["source"] == "tidiness"]
    assert ["right_of", "knife_1", "serving_plate_1"] in [r["relation"] for r in gave_way]
    off = api.plan("dining", "Dinner for two.", names)  # off unless asked for
    assert "tidiness" not in off.sources.values()
    assert GroundRelation(relation="right_of", objects=["knife_1", "serving_plate_1"]) in \
        off.relations


def test_a_name_both_layouts_have_maps_to_itself_before_name_order():
    ex = Scene.model_validate({"objects": [{"name": "fork_2", "size": [0.1, 0.4]},
                                           {"name": "fork_3", "size": [0.1, 0.4]}]})
    ours = Scene.model_validate({"objects": [{"name": "fork_3", "size": [0.1, 0.4]},
                                             {"name": "fork_7", "size": [0.1, 0.4]}]})
    assert mapping(ex, ours) == {"fork_3": "fork_3", "fork_2": "fork_7"}


def _posed(objects):
    return Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": n, "size": s, "pose": p} for n, s, p in objects]})


def test_a_layout_without_an_object_has_no_say_on_where_it_goes():
    # both layouts hold the plate and the glass; only the first holds the chopsticks
    first = _posed([("serving_plate", [0.5, 0.5], [1.5, 0.5, 0.0]),
                    ("glass", [0.2, 0.2], [1.5, 1.0, 0.0]),
                    ("chopsticks", [0.05, 0.4], [1.9, 0.5, 0.0])])
    second = _posed([("serving_plate", [0.5, 0.5], [1.0, 0.5, 0.0]),
                     ("glass", [0.2, 0.2], [1.0, 1.0, 0.0]),
                     ("napkin", [0.3, 0.3], [0.5, 0.5, 0.0])])
    request = Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": "serving_plate", "size": [0.5, 0.5]}, {"name": "glass", "size": [0.2, 0.2]},
        {"name": "chopsticks", "size": [0.05, 0.4]}]})
    prefs = {(g.relation, tuple(g.objects)) for g in preferences(
        [("example 1", first), ("example 2", second)], request)}
    assert ("vertically_aligned", ("glass", "serving_plate")) in prefs  # both agree
    assert ("left_of", ("serving_plate", "chopsticks")) in prefs  # the only one that can say


def test_instead_the_rules_keep_the_objects_no_layout_holds():
    from setitup.planning.relax import level
    from setitup.planning.tidiness import spoken_for
    family = get_registry().family("coffee")
    library = get_registry().relations
    names = ["tray", "remote_controller", "keys", "vase", "beverage_1", "beverage_2"]
    with holding_out((), instead=True):
        plan = api.plan("coffee", "Set the coffee table for a party.", names)
    spoken = spoken_for(people_layouts(family), plan.scene)
    assert "tray" in spoken and not spoken & {"beverage_1", "beverage_2"}
    aesthetic = [g for g in plan.relations if plan.sources.get(str(g)) == "default"
                 and level(g, library) == 0]
    assert aesthetic and all(set(g.objects) - spoken for g in aesthetic)


def test_the_layouts_laid_out_as_the_plan_lays_the_request_are_chosen_first():
    from setitup.evaluation.authors import _key
    from setitup.planning.tidiness import _chosen, agreement

    family = get_registry().family("dining")
    layouts = dict(people_layouts(family))
    across, side_by_side = layouts["dev 1"], layouts["dev 3"]  # the same things, laid two ways
    request = across.model_copy(update={"objects": [
        o.model_copy(update={"pose": None}) for o in across.objects]})
    assert similarity(request, across) == similarity(request, side_by_side) == 1.0
    plan = api.plan("dining", "a table for two, we'd like to sit side by side", request)
    keys = frozenset(_key(g.relation, tuple(g.objects)) for g in plan.relations)
    assert agreement(side_by_side, request, keys) > agreement(across, request, keys)
    pool = list(layouts.items())
    assert _chosen(pool, request)[0] is across  # by likeness alone: the first of the two
    chosen = _chosen(pool, request, anchors=keys)
    assert side_by_side in chosen and across not in chosen  # and the examples laid alike
    assert all(agreement(c, request, keys) > agreement(across, request, keys) for c in chosen)
