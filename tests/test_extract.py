import pytest

from setitup.extract import active_relations
from setitup.models import Scene


def make(objects):
    return Scene.model_validate({"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": n, "size": s, "pose": p} for n, s, p in objects]})


def test_two_objects_side_by_side_exact_set(relations):
    scene = make([("a", [0.2, 0.2], [1.0, 1.0, 0.0]), ("b", [0.2, 0.2], [1.3, 1.0, 0.0])])
    got = {str(g) for g in active_relations(scene, relations.values())}
    assert got == {
        "central_column(a)", "central_column(b)", "central_row(a)", "central_row(b)",
        "left_half(a)", "left_half(b)",
        "horizontally_aligned(a, b)", "left_of(a, b)", "right_of(b, a)",
    }


def test_line_reports_only_the_maximal_set(relations):
    books = [(f"book_{i}", [0.12, 0.4], [0.21 + 0.18 * i, 1.4, 0.0]) for i in range(5)]
    scene = make(books)
    lines = [g for g in active_relations(scene, relations.values())
             if g.relation == "aligned_in_horizontal_line"]
    assert [g.objects for g in lines] == [[f"book_{i}" for i in range(5)]]


def test_grid_is_found_in_reading_order(relations):
    plates = [(f"p{r}{c}", [0.3, 0.3], [1.0 + 0.5 * c, 0.6 + 0.5 * r, 0.0])
              for r in range(2) for c in range(3)]
    scene = make(plates)
    grids = [g for g in active_relations(scene, relations.values())
             if g.relation == "regular_grid"]
    assert [g.objects for g in grids] == [["p00", "p01", "p02", "p10", "p11", "p12"]]


def test_extraction_is_deterministic_and_sorted_by_relation_order(relations):
    scene = make([("a", [0.2, 0.2], [0.2, 0.2, 0.0]), ("b", [0.2, 0.2], [2.8, 0.2, 0.0]),
                  ("c", [0.2, 0.2], [1.5, 0.25, 0.0])])
    first = active_relations(scene, relations.values())
    assert first == active_relations(scene, relations.values())
    order = list(relations)
    ranks = [order.index(g.relation) for g in first]
    assert ranks == sorted(ranks)
    assert "vertical_line_symmetry(c, a, b)" in {str(g) for g in first}
    # the axis object out of the pair's row: mirrored, but not a line symmetry (the authors')
    off = make([("a", [0.2, 0.2], [0.2, 0.2, 0.0]), ("b", [0.2, 0.2], [2.8, 0.2, 0.0]),
                ("c", [0.2, 0.2], [1.5, 1.0, 0.0])])
    assert not any(g.relation == "vertical_line_symmetry"
                   for g in active_relations(off, relations.values()))


def test_training_layouts_translate_without_unintended_collisions(relations, train_layouts):
    for family in train_layouts["families"].values():
        for ex in family["examples"]:
            scene = Scene.model_validate({"table": family["table"], "objects": ex["objects"]})
            active = active_relations(scene, relations.values())
            assert active, ex["instruction"]
            stacked = {frozenset(g.objects) for g in active if g.relation == "on_top_of"}
            from setitup import geometry

            hits = geometry.pairwise_overlaps(scene.sizes(), scene.poses())
            names = scene.names
            for i, j in zip(*hits.nonzero(), strict=True):
                if i < j and frozenset((names[i], names[j])) not in stacked:
                    area = geometry.overlap_area(scene.sizes()[i], scene.poses()[i],
                                                 scene.sizes()[j], scene.poses()[j])
                    assert area <= 0.012 + 1e-9, (names[i], names[j])


@pytest.mark.parametrize("n", [24])
def test_large_scene_extraction_completes(relations, n):
    objs = [(f"o{i}", [0.1, 0.1], [0.2 + 0.12 * (i % 20), 0.3 + 0.5 * (i // 20), 0.0])
            for i in range(n)]
    assert active_relations(make(objs), relations.values())
