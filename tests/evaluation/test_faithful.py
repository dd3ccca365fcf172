"""benchmarks.faithful: the cases it measures, and its rule for the reference relations it judges
incidental."""

from benchmarks.faithful import _cases, incidental
from setitup.evaluation.authors import extract
from setitup.models import Scene

ROLES = {"lamp": "light", "book": "reference", "mug": "drink", "book_2": "reference"}


def desk(**poses):
    sizes = {"lamp": [0.3, 0.3], "book": [0.3, 0.4], "mug": [0.15, 0.15], "book_2": [0.3, 0.4]}
    return Scene.model_validate({"objects": [{"name": n, "size": sizes[n], "pose": p}
                                             for n, p in poses.items()]})


def test_far_apart_objects_of_different_roles_lining_up_is_incidental():
    # a lamp and a book mirrored at the two ends of the desk, level with each other
    scene = desk(lamp=[0.4, 1.5, 0.0], book=[2.6, 1.5, 0.0], book_2=[1.5, 0.4, 0.0])
    reference = extract(scene)
    chance = incidental(reference, scene, ROLES)
    assert chance == {("vertical_symmetry_on_table", ("book", "lamp")),
                      ("horizontally_aligned", ("book", "lamp"))}
    assert chance <= reference
    # the two books are alike in role: whatever lines them up is counted
    assert not any(set(objs) == {"book", "book_2"} for _, objs in chance)


def test_neighbours_and_three_object_symmetries_always_count():
    # the mug right beside the book, level with it: a neighbour, so its alignment counts
    scene = desk(book=[1.0, 0.5, 0.0], mug=[1.3, 0.375, 0.0], lamp=[1.55, 0.5, 0.0])
    reference = extract(scene)
    assert any(r == "horizontally_aligned" and set(o) == {"book", "mug"} for r, o in reference)
    chance = incidental(reference, scene, ROLES)
    assert not any(set(o) == {"book", "mug"} for _, o in chance)
    assert not any(r.endswith("_line_symmetry") for r, _ in chance)


def test_the_examples_set_is_every_training_example_with_its_own_instruction(registry):
    cases = list(_cases(registry, ["dressing_table", "study_desk"], "examples"))
    examples = [ex for name in ("dressing_table", "study_desk")
                for ex in registry.families[name].examples()]
    assert [(c[2], c[3]) for c in cases] == [(ex.instruction, ex.scene) for ex in examples]
    assert [c[1] for c in cases] == [1, 2, 3, 4, 5] * 2
    dev = list(_cases(registry, ["dressing_table"], "dev"))
    assert [c[2] for c in dev] == [d.instruction for d in registry.families["dressing_table"]
                                   .dev_cases() if d.scene.is_posed]
