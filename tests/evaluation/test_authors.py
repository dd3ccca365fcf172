"""The authors' classifier as we read it, and setitup's conformance with it on their layouts."""

from __future__ import annotations

import pytest

from benchmarks import conformance
from setitup.evaluation import authors
from setitup.models import GroundRelation, Scene


def scene(*objects):
    return Scene.model_validate({"objects": [
        {"name": n, "size": s, "pose": p} for n, s, p in objects]})


def test_a_fork_just_over_its_napkin_is_not_on_it_for_the_authors(relations):
    s = scene(("fork", [0.05, 0.3], [1.0, 0.5, 0.0]), ("napkin", [0.2, 0.3], [1.0753, 0.5, 0.0]))
    g = GroundRelation(relation="on_top_of", objects=["fork", "napkin"])
    # 0.0003 out over the napkin's left side: within setitup's tolerance, not the authors'
    assert relations["on_top_of"].classify(s.sizes()[None], s.poses()[None], s.table)[0]
    assert authors.judge(s, [g]) == [False]
    assert authors.explain(s, "on_top_of", ("fork", "napkin")).startswith("setitup STACK_TOL")
    inside = scene(("fork", [0.05, 0.3], [1.0, 0.5, 0.0]), ("napkin", [0.2, 0.3], [1.07, 0.5, 0.0]))
    assert authors.judge(inside, [g]) == [True]


def test_line_symmetry_needs_the_axis_object_in_line_with_the_pair(relations):
    low = scene(("plate", [0.3, 0.3], [1.5, 0.36, 0.0]), ("fork", [0.05, 0.3], [1.2, 0.5, 0.0]),
                ("knife", [0.05, 0.3], [1.8, 0.5, 0.0]))
    level = scene(("plate", [0.3, 0.3], [1.5, 0.47, 0.0]), ("fork", [0.05, 0.3], [1.2, 0.5, 0.0]),
                  ("knife", [0.05, 0.3], [1.8, 0.5, 0.0]))
    g = GroundRelation(relation="vertical_line_symmetry", objects=["plate", "fork", "knife"])
    rel = relations["vertical_line_symmetry"]
    for s, expected in ((low, False), (level, True)):
        assert authors.judge(s, [g]) == [expected]
        assert bool(rel.classify(s.sizes()[None], s.poses()[None], s.table)[0]) is expected


def test_the_authors_give_a_corner_object_one_edge_only():
    s = scene(("cup", [0.1, 0.1], [0.1, 1.9, 0.0]))
    assert authors.extract(s) >= {("near_back_edge", ("cup",))}
    assert ("near_left_edge", ("cup",)) not in authors.extract(s)
    assert authors.explain(s, "near_left_edge", ("cup",)).startswith("setitup: every edge")


def test_left_of_needs_a_gap_and_a_shared_row():
    s = scene(("a", [0.2, 0.2], [1.0, 1.0, 0.0]), ("b", [0.2, 0.2], [1.25, 1.0, 0.0]),
              ("c", [0.2, 0.2], [1.5, 1.0, 0.0]), ("d", [0.2, 0.2], [1.2, 1.2, 0.0]))
    found = authors.extract(s)
    assert ("left_of", ("a", "b")) in found and ("right_of", ("b", "a")) in found
    assert ("left_of", ("b", "a")) not in found
    assert ("left_of", ("a", "d")) not in found  # d's row overlaps a's by 0 < 0.6


def test_near_quarter_turns_swap_extents_and_other_angles_do_not():
    s = scene(("tray", [0.6, 0.2], [1.5, 1.0, 1.5]), ("book", [0.6, 0.2], [1.5, 1.0, 0.7]))
    tray, book = authors.boxes(s)
    assert (tray.w, tray.h) == (0.2, 0.6)
    assert (book.w, book.h) == (0.6, 0.2)


def test_not_square_lists_turned_objects_and_turned_round_ones():
    s = scene(("tray", [0.6, 0.2], [1.0, 1.0, 1.5708]), ("book", [0.6, 0.2], [2.0, 1.0, 0.3]),
              ("plate", [0.3, 0.3], [2.0, 0.5, 1.5708]), ("bowl", [0.2, 0.2], [0.5, 0.5, 0.0]))
    assert authors.not_square(s) == ["book", "plate"]


def test_every_disagreement_on_the_authors_layouts_has_a_named_cause(registry, shared_data):
    counts, lines, unexplained = conformance.compare(registry)
    assert not unexplained, unexplained[:10]
    agreed = sum(v for k, v in counts.items() if k[1] == "both")
    differ = sum(v for k, v in counts.items() if k[1] != "both")
    assert agreed > 10 * differ  # the two mostly agree; the rest are threshold choices
    # the authors' stacks and mirrored triples are all found by both
    for rel in ("on_top_of", "vertical_line_symmetry", "horizontal_line_symmetry"):
        assert counts[rel, "both", ""] > 0
        assert not [k for k in counts if k[0] == rel and k[1] != "both"]
    assert sum(lines.values()) > 0 and not [k for k in lines if k[1] == "rejected"]


@pytest.mark.parametrize("field", sorted(authors.SETITUP))
def test_each_named_rule_difference_is_a_real_switch(field):
    assert getattr(authors.AUTHORS, field) != authors.SETITUP[field][1]
