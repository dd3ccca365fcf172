"""The three built-in families: data, training examples, dev cases, rules and rule planner."""

import json
from collections import Counter

import numpy as np
import pytest

from setitup import geometry
from setitup.extract import active_relations, check_relations

FAMILIES = ["study_desk", "coffee_table", "dining_table"]
SKETCH_FUNCTIONS = {
    "study_desk": ["extract_main_devices", "categorize_main_devices_based_on_functions",
                   "locate_input_devices_and_their_associates"],
    "coffee_table": ["infer_main_activities", "infer_the_number_of_participants",
                     "locate_shared_objects", "locate_individual_objects"],
    "dining_table": ["infer_the_number_of_diners", "categorize_objects_based_on_ownership",
                     "locate_individual_cutleries", "add_inter_group_relationships"],
}


@pytest.fixture(params=FAMILIES)
def family(request, registry):
    return registry.family(request.param)


def test_families_are_registered_with_their_short_aliases(registry):
    for alias, name in [("study", "study_desk"), ("coffee", "coffee_table"),
                        ("dining", "dining_table")]:
        assert registry.family(alias).name == name
        assert registry.owner("task family", name).distribution == "setitup-families"


def test_sketch_is_the_papers_program_sketch(family):
    sketch = family.sketch()
    assert sketch.startswith(f"def {family.name}_layout(")
    for fn in SKETCH_FUNCTIONS[family.name]:
        assert fn in sketch


def test_catalog_sizes_are_the_authors(family, shared_data):
    sizes = json.loads((shared_data / "object_sizes.json").read_text())["families"][family.name]
    cat = family.catalog()
    for category, size in sizes.items():
        entry = cat.find(category)
        assert entry is not None, category
        if entry.category == category:
            assert list(entry.size) == size, category


def test_object_names_resolve_through_numbers_and_aliases(registry):
    dining, coffee = registry.family("dining"), registry.family("coffee")
    assert dining.catalog().entry("fork_2").category == "fork"
    assert coffee.catalog().entry("magazine_3").category == "book"
    assert coffee.catalog().entry("notepad_1").category == "book"
    assert registry.family("study").catalog().entry("notepad").category == "paper"


def test_unknown_category_error_says_how_to_give_a_size(registry):
    from setitup.errors import InvalidInputError

    with pytest.raises(InvalidInputError, match=r'teapot_9:LENGTHxDEPTH.*"teapot_9:0.3x0.3"'):
        registry.family("dining").objects(["teapot_9"])
    scene = registry.family("dining").objects(["teapot_9:0.3x0.25", "fork_1"])
    assert scene.objects[0].size == (0.3, 0.25) and scene.objects[1].category == "fork"


def test_training_examples_are_the_authors_five_layouts(family, train_layouts):
    examples = family.examples()
    assert len(examples) == 5
    authors = train_layouts["families"][family.name]["examples"]
    for ex, ref in zip(examples, authors, strict=True):
        assert ex.instruction == ref["instruction"]
        assert [o.name for o in ex.scene.objects] == [o["name"] for o in ref["objects"]]


def test_training_layouts_collide_only_where_relations_stack_objects(family, relations):
    for ex in family.examples():
        active = active_relations(ex.scene, relations.values())
        stacked = {frozenset(g.objects) for g in active if g.relation in ("on_top_of",
                                                                           "centered")}
        sizes, poses, names = ex.scene.sizes(), ex.scene.poses(), ex.scene.names
        hits = geometry.pairwise_overlaps(sizes, poses)
        for i, j in zip(*np.nonzero(np.triu(hits)), strict=True):
            area = geometry.overlap_area(sizes[i], poses[i], sizes[j], poses[j])
            assert frozenset((names[i], names[j])) in stacked or area <= 0.012, (
                ex.index, names[i], names[j])


def planner_share(family, relations) -> float:
    held = total = 0
    for ex in family.examples():
        plan = family.rule_plan(ex.instruction, ex.scene)
        results = check_relations(ex.scene, plan.relations, relations)
        held += sum(h for _, h, _ in results)
        total += len(results)
    return held / total


@pytest.mark.slow
def test_rule_planner_relations_hold_on_the_authors_training_layouts(family, relations):
    assert planner_share(family, relations) >= 0.9


def test_functionality_rules_accept_the_authors_dev_layouts(family):
    for case in family.dev_cases():
        checks = family.functionality(case.scene, case.parameters)
        assert checks, case.index
        assert family.score(case.scene, case.parameters) >= 0.95, (
            case.index, [c for c in checks if not c.passed])


def _moved(scene, moves):
    poses = scene.poses().copy()
    index = scene.index()
    for name, pose in moves.items():
        poses[index[name]] = pose
    return scene.with_poses(poses)


def _swap(scene, a, b):
    i = scene.index()
    p = scene.poses()
    return _moved(scene, {a: p[i[b]], b: p[i[a]]})


def test_forks_and_knives_swapped_score_clearly_lower(registry):
    fam = registry.family("dining")
    case = next(c for c in fam.dev_cases() if c.index == 1)
    broken = _swap(_swap(case.scene, "fork_1", "knife_1"), "fork_2", "knife_2")
    assert fam.score(broken, case.parameters) <= fam.score(case.scene, case.parameters) - 0.1


def test_left_handed_diner_wants_the_mirrored_setting(registry):
    fam = registry.family("dining")
    case = next(c for c in fam.dev_cases() if c.index == 1)
    params = json.loads(json.dumps(case.parameters))
    for d in params["diners"]:
        d["handedness"] = "left"
    assert fam.score(case.scene, params) < fam.score(case.scene, case.parameters) - 0.1


def test_monitor_at_the_front_scores_clearly_lower(registry):
    fam = registry.family("study")
    case = next(c for c in fam.dev_cases() if c.index == 3)
    broken = _swap(case.scene, "monitor", "keyboard")
    assert fam.score(broken, case.parameters) <= fam.score(case.scene, case.parameters) - 0.1


def test_tray_out_of_reach_scores_clearly_lower(registry):
    fam = registry.family("coffee")
    case = next(c for c in fam.dev_cases() if c.index == 1)
    broken = _moved(case.scene, {"tray": [1.5, 1.6, 0.0]})
    assert fam.score(broken, case.parameters) <= fam.score(case.scene, case.parameters) - 0.1


def _canonical(params):
    out = dict(params)
    if "diners" in out:
        out["diners"] = sorted(Counter(json.dumps(d, sort_keys=True)
                                       for d in out["diners"]).items())
    return out


def test_instruction_parser_recovers_each_dev_cases_parameters(family):
    for case in family.dev_cases():
        derived = family.parameters(case.instruction, case.scene)
        assert _canonical(derived) == _canonical(case.parameters), case.index


def test_an_item_overhanging_the_tray_by_a_centimetre_is_still_on_it(registry):
    """The rule uses on_top_of's own tolerance, so the planner's relation and the metric agree."""
    fam = registry.family("coffee")
    case = next(c for c in fam.dev_cases() if c.index == 1)

    def on_tray(x):
        checks = fam.functionality(_moved(case.scene, {"glasses": [x, 0.47, 0.0]}),
                                   case.parameters)
        return next(c.passed for c in checks
                    if c.rule == "small item on the tray" and c.objects == ["glasses"])

    assert on_tray(1.22)  # left edge 0.01 past the tray's (tray spans x 1.05-1.95)
    assert not on_tray(1.17)  # 0.06 past it


def test_every_dev_case_is_labelled_seen_or_novel(family):
    examples = {e.index: e.instruction for e in family.examples()}
    labels = []
    for case in family.dev_cases():
        assert case.split is not None and case.split.why
        labels.append(case.split.label)
        if case.split.similar_to is not None:
            assert case.split.similar_to in examples
        # an instruction a training example repeats word for word is seen
        same = [i for i, text in examples.items()
                if text.rstrip(".?").lower() == case.instruction.rstrip(".?").lower()]
        if same:
            assert case.split.label == "seen" and case.split.similar_to in same
    assert {"seen", "novel"} <= set(labels)


@pytest.mark.slow
def test_a_party_pair_of_large_bowls_stands_clear_of_every_edge(registry):
    """Coffee case 3 (two 0.48 m snack bowls at a party): the central band alone let a bowl
    stand within 0.3 of the front edge (the family's rule) at seeds 0 and 8; the pair's row
    now stands on the table's middle line."""
    from setitup.evaluation.runner import evaluate_run

    fam = registry.family("coffee_table")
    for seed in (0, 8):
        _run, (a, case) = evaluate_run("offline", fam.name, 3, seed, 16, None, True, True,
                                       registry=registry)
        assert any(r.relation == "on_horizontal_centreline" for r in a.relations)
        failed = [c for c in fam.functionality(a.scene, case.parameters) if not c.passed]
        assert not failed, (seed, failed)


@pytest.mark.slow
def test_chinese_dinner_for_two_keeps_every_dish_within_every_diners_reach(registry):
    """Dining case 2 (four shared plates, chopsticks and spoon both right of each small
    plate): the shared grid spread 0.6 deep, its far row out of one diner's reach, at 4 of 5
    seeds, and a small plate drifted 0.45 aside within the centre column at another."""
    from setitup.evaluation.runner import evaluate_run

    fam = registry.family("dining_table")
    for seed in range(5):
        _run, (a, case) = evaluate_run("offline", fam.name, 2, seed, 16, None, True, True,
                                       registry=registry)
        failed = [c for c in fam.functionality(a.scene, case.parameters) if not c.passed]
        assert not failed, (seed, failed)
