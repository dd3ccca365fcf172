"""The asked-for relations of the built-in library (``setitup_relations.asked``)."""

import numpy as np
import pytest

from setitup import geometry
from setitup.extract import active_relations
from setitup.models import Scene, Table

ASKED = ["between", "away_from", "not_on_top_of", "in_front_of", "behind", "clear_of_edges",
         "clear_of_centre", "on_vertical_centreline", "on_horizontal_centreline"]


#: Relations whose rule (with their generation margin) does part of the keeping (asked.py).
FILTERED = {"away_from", "not_on_top_of", "clear_of_centre"}


def _scene(poses: dict[str, tuple[float, float, float]], size=(0.1, 0.1), table=(3.0, 2.0)):
    return Scene.model_validate({"table": {"length": table[0], "depth": table[1]}, "objects": [
        {"name": n, "size": list(size), "pose": {"x": p[0], "y": p[1], "theta": p[2]}}
        for n, p in poses.items()]})


def _holds(rel, scene, names):
    idx = [scene.index()[n] for n in names]
    return bool(rel.classify(scene.sizes()[idx][None], scene.poses()[idx][None],
                             scene.table)[0])


@pytest.mark.parametrize("name", ASKED)
def test_generated_examples_are_constructed_to_meet_the_rule_on_the_table(relations, name):
    rel = relations[name]
    batch = rel.generate(500, seed=3)
    assert rel.classify(batch.sizes, batch.poses, batch.table).all()
    if name not in FILTERED:  # constructed, not merely filtered by the rule
        assert batch.stats.rule_share >= 0.99, batch.stats
    k = batch.sizes.shape[1]
    assert geometry.inside_table(batch.sizes, batch.poses, 3.0, 2.0).all()
    if k > 1:
        assert not geometry.pairwise_overlaps(batch.sizes, batch.poses).any()


def test_between_holds_on_the_segment_and_not_beyond_its_ends(relations):
    rel = relations["between"]
    s = _scene({"a": (1.5, 1.0, 0), "b": (0.5, 1.0, 0), "c": (2.5, 1.0, 0), "d": (2.9, 1.0, 0),
                "e": (1.5, 1.4, 0)})
    assert _holds(rel, s, ["a", "b", "c"]) and _holds(rel, s, ["a", "c", "b"])
    assert not _holds(rel, s, ["d", "b", "c"])  # beyond C
    assert not _holds(rel, s, ["e", "b", "c"])  # off the line, across it


def test_away_from_scales_with_the_table(relations):
    rel = relations["away_from"]
    assert _holds(rel, _scene({"a": (0.5, 1.0, 0), "b": (1.3, 1.0, 0)}), ["a", "b"])
    # the same 0.8 m on a table twice as long is only 0.4 reference units
    assert not _holds(rel, _scene({"a": (0.5, 1.0, 0), "b": (1.3, 1.0, 0)}, table=(6.0, 2.0)),
                      ["a", "b"])


def test_not_on_top_of_fails_for_a_stack_and_holds_beside(relations):
    rel = relations["not_on_top_of"]
    stacked = _scene({"fork": (1.0, 1.0, 0), "napkin": (1.02, 1.0, 0)}, size=(0.15, 0.3))
    beside = _scene({"fork": (1.0, 1.0, 0), "napkin": (1.3, 1.0, 0)}, size=(0.15, 0.3))
    assert not _holds(rel, stacked, ["fork", "napkin"])
    assert _holds(rel, beside, ["fork", "napkin"])
    assert not _holds(relations["on_top_of"], beside, ["fork", "napkin"])


def test_clearance_relations_keep_their_areas_empty(relations):
    edges, centre = relations["clear_of_edges"], relations["clear_of_centre"]
    s = _scene({"mid": (1.5, 1.0, 0), "edge": (0.06, 1.0, 0), "front": (1.5, 0.2, 0)})
    assert _holds(edges, s, ["mid"]) and not _holds(edges, s, ["edge"])
    assert not _holds(centre, s, ["mid"]) and _holds(centre, s, ["edge"])
    assert _holds(centre, s, ["front"])


def test_centrelines_are_the_tables_axes(relations):
    v, h = relations["on_vertical_centreline"], relations["on_horizontal_centreline"]
    s = _scene({"a": (3.0, 1.02, 0), "b": (2.02, 0.4, 0)}, table=(4.0, 2.0))
    assert _holds(v, s, ["b"]) and not _holds(v, s, ["a"])
    assert _holds(h, s, ["a"]) and not _holds(h, s, ["b"])


def test_extraction_does_not_report_relations_that_hold_by_accident(relations):
    s = _scene({"a": (0.5, 0.5, 0), "b": (2.5, 1.5, 0), "c": (1.5, 1.0, 0)})
    found = {g.relation for g in active_relations(s, relations.values())}
    assert not found & set(ASKED)
    assert _holds(relations["away_from"], s, ["a", "b"])  # it holds; it is just not reported


def test_behind_and_in_front_of_need_a_small_gap_and_an_overlap_across(relations):
    behind, front = relations["behind"], relations["in_front_of"]
    s = _scene({"knife": (1.0, 1.0, 0), "glass": (1.0, 1.2, 0), "far": (1.0, 1.6, 0),
                "aside": (1.3, 1.2, 0)})
    assert _holds(behind, s, ["glass", "knife"]) and _holds(front, s, ["knife", "glass"])
    assert not _holds(front, s, ["glass", "knife"])  # the other way round
    assert not _holds(behind, s, ["far", "knife"])  # behind, but not immediately
    assert not _holds(behind, s, ["aside", "knife"])  # no overlap across


def test_in_front_of_iff_behind_reversed(relations):
    rng = np.random.default_rng(0)
    sizes = rng.uniform(0.05, 0.6, (5000, 2, 2))
    poses = np.concatenate([rng.uniform(0, 2, (5000, 2, 2)), np.zeros((5000, 2, 1))], -1)
    front = relations["in_front_of"].classify(sizes, poses, Table())
    behind_rev = relations["behind"].classify(sizes[:, ::-1], poses[:, ::-1], Table())
    assert front.any() and np.array_equal(front, behind_rev)


def test_the_shipped_not_on_top_of_denoiser_alone_keeps_footprints_apart(relations):
    """Its examples are kept 0.7 inside the rule (asked.BROAD_MARGIN): trained 0.4 inside,
    the same network met the rule in 91% of these samples, its leak landing on the other
    object."""
    from setitup.diffusion.schedule import Schedule
    from setitup.diffusion.train import success_rate

    rel = relations["not_on_top_of"]
    assert success_rate(rel, rel.denoiser(), Schedule.cosine(1500), 256, 50, seed=1) >= 0.97
