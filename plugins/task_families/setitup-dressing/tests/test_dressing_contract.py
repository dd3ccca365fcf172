"""The dressing-table family keeps the family contract, and its planner does what its
examples show."""

import pytest

from setitup.plugin import check_family


@pytest.fixture(scope="module")
def registry(setitup_registry):
    """This distribution, what it depends on (setitup-sorted) and the built-ins."""
    return setitup_registry


def test_the_family_keeps_the_contract(registry):
    check_family(registry.family("dressing"), registry)


def test_perfumes_are_sorted_by_width_whatever_order_they_are_listed_in(registry):
    family = registry.family("dressing")
    scene = family.objects(["perfume_large", "mirror", "perfume_mini", "perfume_medium"])
    plan = family.rule_plan("Set up my dressing table.", scene)
    sorted_rel = [g for g in plan.relations if g.relation == "sorted"]
    assert [g.objects for g in sorted_rel] == [["perfume_mini", "perfume_medium",
                                                "perfume_large"]]


def test_skincare_stands_left_to_right_in_the_order_it_is_listed(registry):
    family = registry.family("dressing")
    scene = family.objects(["mirror", "serum", "moisturiser", "cleanser"])
    plan = {str(g) for g in family.rule_plan("Set up my dressing table.", scene).relations}
    assert {"left_of(serum, moisturiser)", "left_of(moisturiser, cleanser)"} <= plan


def test_skincare_on_a_tray_stands_in_a_row_centred_on_it(registry):
    family = registry.family("dressing")
    scene = family.objects(["mirror", "tray", "serum", "moisturiser"])
    plan = {str(g) for g in family.rule_plan("Keep the skincare on the tray.", scene).relations}
    assert {"on_top_of(serum, tray)", "left_of(serum, moisturiser)",
            "vertical_line_symmetry(tray, serum, moisturiser)"} <= plan


def test_a_left_handed_user_gets_hair_tools_on_the_left(registry):
    family = registry.family("dressing")
    scene = family.objects(["hairbrush", "mirror", "palette"])
    right = family.rule_plan("Set up my dressing table.", scene)
    left = family.rule_plan("I'm left-handed, set up my dressing table.", scene)
    assert any(g.relation == "right_half" and g.objects == ["hairbrush"] for g in right.relations)
    assert any(g.relation == "left_half" and g.objects == ["hairbrush"] for g in left.relations)


def test_the_reference_layouts_fail_the_rules_when_perfumes_are_unsorted(registry):
    family = registry.family("dressing")
    case = family.dev_cases()[0]
    objects = [o.model_copy() for o in case.scene.objects]
    small = next(o for o in objects if o.name == "perfume_small")
    large = next(o for o in objects if o.name == "perfume_large")
    small.pose, large.pose = large.pose, small.pose
    swapped = case.scene.model_copy(update={"objects": objects})
    failed = [c.rule for c in family.functionality(swapped, case.parameters) if not c.passed]
    assert failed == ["perfumes in a line sorted by width"]


def test_the_hand_made_layouts_are_feasible_and_their_perfumes_sorted(registry):
    """The five examples and the dev references: on the table, no collisions (but with the
    tray things stand on), and wherever
    three or more perfumes stand, the ``sorted`` classifier accepts them."""
    import numpy as np

    from setitup import geometry

    family = registry.family("dressing")
    sorted_rel = registry.relation("sorted")
    scenes = [e.scene for e in family.examples()] + [c.scene for c in family.dev_cases()]
    assert len(family.examples()) == 5
    for scene in scenes:
        sizes = np.array([o.size for o in scene.objects])
        poses = np.array([o.pose.as_tuple() for o in scene.objects])
        t = scene.table
        assert geometry.inside_table(sizes, poses, t.length, t.depth).all()
        hits = geometry.pairwise_overlaps(sizes, poses)
        trays = [i for i, o in enumerate(scene.objects) if o.name.startswith("tray")]
        hits[trays, :] = hits[:, trays] = False  # what stands on a tray overlaps it
        assert not hits.any()
        perfumes = [i for i, o in enumerate(scene.objects) if o.name.startswith("perfume")]
        if len(perfumes) >= 3:
            order = sorted(perfumes, key=lambda i: poses[i, 0])
            assert sorted_rel.classify(sizes[order], poses[order], t)[0]


def test_the_back_row_joins_the_mirror_on_the_users_sides(registry):
    """The skincare on the non-dominant side of the mirror, the fragrances on the other, the
    nearest of each immediately beside it and the bottles' bases level with the mirror's."""
    family = registry.family("dressing")
    scene = family.objects(["mirror", "serum", "moisturiser", "perfume_small", "perfume_large"])
    for instruction, skincare_side, fragrance_side in (
            ("Set up my dressing table.", "left", "right"),
            ("I'm left-handed, set up my dressing table.", "right", "left")):
        plan = family.rule_plan(instruction, scene)
        row = {(g.relation, *g.objects) for g in plan.relations if "mirror" in g.objects}
        beside = {(r, a) for r, a, b in (g for g in row if len(g) == 3) if b == "mirror"}
        assert (f"{skincare_side}_of", "serum") in beside or (
            f"{skincare_side}_of", "moisturiser") in beside, row
        nearest = "perfume_small" if fragrance_side == "right" else "perfume_large"
        assert (f"{fragrance_side}_of", nearest) in beside, row
        assert {("horizontally_aligned", "mirror", n) for n in
                ("serum", "moisturiser", "perfume_small", "perfume_large")} <= row


def test_the_mirrors_level_bases_hold_in_the_authors_layouts(registry):
    """Where the planner levels bottles with the mirror (an explicit wish for the perfumes
    replaces it), the authors' own five layouts have them level: our ``left_of`` is stricter
    about the gap than the authors' reading, so the beside relations are not checked here."""
    from setitup.extract import check_relations

    family = registry.family("dressing")
    aligned = []
    for example in family.examples():
        plan = family.rule_plan(example.instruction, example.scene)
        level = [g for g in plan.relations
                 if g.relation == "horizontally_aligned" and "mirror" in g.objects]
        aligned += check_relations(example.scene, level, registry.relations)
    assert len(aligned) >= 10
    # measured: 16 of 18 (the two misses: a moisturiser 0.025 off the mirror's base line)
    assert sum(h for _, h, _ in aligned) >= 0.85 * len(aligned), aligned


def test_makeup_stands_in_the_middle_and_hair_tools_at_the_front_edge(registry):
    family = registry.family("dressing")
    scene = family.objects(["mirror", "palette", "lipstick", "hairbrush", "comb"])
    plan = {(g.relation, *g.objects) for g in family.rule_plan("Set up my dressing table.",
                                                               scene).relations}
    assert {("central_row", "palette"), ("central_row", "lipstick"),
            ("central_column", "lipstick")} <= plan
    assert {("near_front_edge", "hairbrush"), ("near_front_edge", "comb")} <= plan
