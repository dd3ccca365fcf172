"""The grounding pipeline's repairs between sampling and ranking."""

import numpy as np

from setitup.grounding import pipeline
from setitup.grounding import report as reports
from setitup.grounding.graph import compile_graph
from setitup.grounding.pipeline import GroundingSettings, alike_pairs, swap_misordered
from setitup.models import GroundRelation, Scene

# A place setting's dominant side, camera frame: plate, then knife, then spoon to its right.
OBJECTS = [("plate", [0.36, 0.36]), ("knife", [0.09, 0.44]), ("spoon", [0.09, 0.4])]
PLAN = [["right_of", "knife", "plate"], ["right_of", "spoon", "knife"],
        ["horizontally_aligned", "knife", "plate"], ["horizontally_aligned", "spoon", "plate"]]


def setting(knife_x: float, spoon_x: float) -> Scene:
    poses = {"plate": [1.5, 0.3, 0.0], "knife": [knife_x, 0.34, 0.0], "spoon": [spoon_x, 0.32, 0.0]}
    return Scene.model_validate({"objects": [{"name": n, "size": s, "pose": poses[n]}
                                             for n, s in OBJECTS]})


def graph_of(scene: Scene, relations):
    return compile_graph(scene, [GroundRelation.model_validate(r) for r in PLAN], relations)


def test_only_alike_objects_named_together_may_change_places(relations):
    graph = graph_of(setting(1.75, 1.87), relations)
    assert alike_pairs(graph, []) == [(1, 2)]  # knife and spoon; the plate is not alike
    assert alike_pairs(graph, [2]) == []  # a fixed object keeps its place


def test_a_knife_and_spoon_sampled_in_each_others_place_are_exchanged(relations):
    swapped = setting(1.87, 1.75)  # the spoon between plate and knife
    graph = graph_of(swapped, relations)
    before = reports.score(graph, swapped.poses()[None])
    assert before.failed[0] > 0
    after = swap_misordered(graph, swapped.poses()[None], [])
    assert np.allclose(after[0, 1, :2], swapped.poses()[2, :2])  # knife where the spoon was
    assert reports.score(graph, after).violation.sum() < before.violation.sum()
    # a right layout and a pinned object are left alone
    right = setting(1.75, 1.87).poses()[None]
    assert np.array_equal(swap_misordered(graph, right, []), right)
    pinned = swap_misordered(graph, swapped.poses()[None], [1])
    assert np.array_equal(pinned, swapped.poses()[None])


def test_a_batch_that_all_misorders_two_alike_objects_is_polished_clean(relations):
    """Refinement alone cannot pass the knife through the spoon: the polish of a batch with
    no clean candidate exchanges them first."""
    swapped = setting(1.87, 1.75)
    graph = graph_of(swapped, relations)
    batch = np.repeat(swapped.poses()[None], 2, axis=0)
    mask = np.zeros(graph.num_objects, bool)
    out = pipeline._polish_unclean(graph, batch, GroundingSettings(), {}, mask, None, [], 0)
    assert pipeline._any_clean(graph, out)


def test_a_graph_compiled_for_other_relations_is_not_reused(relations):
    """``ground(graph=...)`` takes a caller's compiled graph only where it is this scene's
    and these relations' (it was reused by the scene's identity alone)."""
    scene = setting(1.75, 1.87)
    stale = graph_of(scene, relations)  # four relations
    asked = [GroundRelation.model_validate(r) for r in PLAN[:1]]
    s = GroundingSettings.create(seed=0, candidates=2)
    s.sampler.levels = 5
    result = pipeline.ground(scene, asked, relations, settings=s, graph=stale)
    assert [c.relation for c in result.layout.report.relations] == asked
    assert stale.compiled_from(scene, stale.relations)
    assert not stale.compiled_from(scene, asked)
    assert stale.compiled_from(scene.model_copy(), stale.relations)  # equal content: reused


def test_a_callers_later_rounds_share_the_budget_and_the_extra_share():
    import time

    s = GroundingSettings.create(time_budget=10.0)
    assert s.later_rounds_deadline(100.0, 2.0) == 110.0
    s.extra_share = 0.5
    assert s.later_rounds_deadline(100.0, 2.0) == 103.0
    assert GroundingSettings.create().later_rounds_deadline(100.0, 2.0) is None
    now = time.perf_counter()
    assert pipeline.batch_fits(16, None, 5.0) and pipeline.batch_fits(16, now + 100, 1.0)
    assert not pipeline.batch_fits(16, now + 0.01, 10.0)
    assert pipeline.attempt_seed(3, 2) == 3 + 2 * pipeline.SEED_STRIDE


def test_fixed_objects_are_checked_in_one_place_with_one_message(relations):
    import pytest

    import setitup
    from setitup.errors import InvalidInputError

    scene = setting(1.75, 1.87)
    with pytest.raises(InvalidInputError, match="'nope' is not among the objects") as grounded:
        pipeline.ground(scene, [], relations, fixed=["nope"])
    with pytest.raises(InvalidInputError, match="'nope' is not among the objects") as arranged:
        setitup.arrange(family="dining", instruction="dinner for one", candidates=2,
                        objects=["serving_plate_1", "fork_1"], fixed={"nope": (1, 1, 0)})
    assert str(grounded.value).split(" (")[0] == str(arranged.value).split(" (")[0]


def test_pinning_leaves_the_callers_poses_as_they_were():
    poses = np.zeros((2, 3, 3))
    pinned = pipeline._pin(poses, {1: np.array([1.0, 2.0, 0.5])})
    assert np.all(poses == 0) and np.all(pinned[:, 1] == [1.0, 2.0, 0.5])


def test_among_candidates_holding_every_relation_the_one_holding_the_wish_ranks_first(
        relations):
    from setitup.grounding.pipeline import ground

    scene = setting(1.75, 1.87)
    plan = [GroundRelation.model_validate(r) for r in PLAN]
    graph = graph_of(scene, relations)

    def rightmost_clean_plate(poses):  # a wish no relation says, held by one candidate only
        unmet = np.ones(len(poses), int)
        clean = np.flatnonzero(reports.score(graph, poses).failures == 0)
        if len(clean):
            unmet[clean[np.argmax(poses[clean, 0, 0])]] = 0
        return unmet

    plain = ground(scene, plan, relations, settings=GroundingSettings.create(seed=3))
    judged = GroundingSettings.create(seed=3)
    judged.judge = rightmost_clean_plate
    chosen = ground(scene, plan, relations, settings=judged)
    assert plain.layout.report.ok and chosen.layout.report.ok
    assert rightmost_clean_plate(chosen.candidates)[0] == 0  # the wish's one, ranked first
    assert not np.array_equal(plain.candidates[0], chosen.candidates[0])
    # a judge no candidate satisfies draws what a failed relation would, and still returns
    never = GroundingSettings.create(seed=3)
    never.judge = lambda poses: np.ones(len(poses), int)
    assert ground(scene, plan, relations, settings=never).seconds["batches"] > 1
