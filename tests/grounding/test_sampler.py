"""The composed sampler on the shipped denoisers (small graphs, few candidates: fast)."""

import numpy as np
import pytest

from setitup.errors import InvalidInputError
from setitup.grounding import GroundingSettings, ground, pipeline
from setitup.grounding.graph import compile_graph
from setitup.models import GroundRelation, Scene

OBJECTS = [("plate", [0.3, 0.3]), ("fork", [0.05, 0.2]), ("knife", [0.05, 0.22]),
           ("cup", [0.1, 0.1]), ("napkin", [0.12, 0.2])]
RELATIONS = [["near_front_edge", "plate"], ["left_of", "fork", "plate"],
             ["right_of", "knife", "plate"]]


def make_scene(poses=None):
    return Scene.model_validate({"objects": [
        {"name": n, "size": s, **({"pose": poses[n]} if poses and n in poses else {})}
        for n, s in OBJECTS]})


def settings(seed=0, **kw):
    s = GroundingSettings.create(seed=seed, candidates=4)
    s.sampler.levels = 20
    for k, v in kw.items():
        setattr(s.sampler, k, v)
    return s


@pytest.fixture(scope="module")
def graph_relations():
    return [GroundRelation.model_validate(r) for r in RELATIONS]


def test_sampler_satisfies_a_small_dining_graph(relations, graph_relations):
    result = ground(make_scene(), graph_relations, relations, settings=settings())
    assert result.layout.report.ok, result.layout.report.summary()
    assert result.layout.scene.is_posed and len(result.candidates) == 4


def test_sampler_honours_fixed_objects_exactly(relations, graph_relations):
    pinned = {"plate": [2.2, 0.3, 0.0], "cup": [0.4, 1.7, 0.5]}
    result = ground(make_scene(pinned), graph_relations, relations, fixed=["plate", "cup"],
                    settings=settings())
    poses = {o.name: list(o.pose.as_tuple()) for o in result.layout.scene.objects}
    assert poses["plate"] == pinned["plate"] and poses["cup"] == pinned["cup"]
    assert np.all(result.candidates[:, 0] == np.array(pinned["plate"]))
    assert result.layout.fixed == ["plate", "cup"]


def test_sampling_is_reproducible_for_a_seed(relations, graph_relations):
    a = ground(make_scene(), graph_relations, relations, settings=settings(seed=3))
    b = ground(make_scene(), graph_relations, relations, settings=settings(seed=3))
    assert np.array_equal(a.candidates, b.candidates)


def test_objects_in_no_relation_are_placed_without_collisions(relations):
    result = ground(make_scene(), [], relations, settings=settings())
    rep = result.layout.report
    assert rep.feasible, rep.summary()


def test_a_fixed_object_without_a_pose_is_an_error(relations, graph_relations):
    with pytest.raises(InvalidInputError, match="'plate' has no pose"):
        ground(make_scene(), graph_relations, relations, fixed=["plate"], settings=settings())


def test_sampler_counts_one_forward_pass_per_relation_type_and_step(relations):
    rels = [GroundRelation.model_validate(r) for r in
            [["left_of", "fork", "plate"], ["left_of", "napkin", "fork"],
             ["near_front_edge", "plate"]]]
    result = ground(make_scene(), rels, relations, settings=settings())
    stats = result.stats
    assert stats.forward_passes == 2 * stats.steps
    assert stats.factor_evaluations == 3 * stats.steps


def test_an_easy_graph_takes_one_small_batch_when_asked(relations, graph_relations):
    s = settings()
    assert s.first_share is None  # off by default
    s.first_share = 0.5
    result = ground(make_scene(), graph_relations, relations, settings=s)
    # half the candidates, at the sampler's full steps
    assert result.seconds["batches"] == 1.0
    assert len(result.candidates) == 2 and result.layout.report.ok
    assert result.stats.steps == s.sampler.levels * s.sampler.ula_steps - 1  # none after the last
    s.first_share = None
    assert len(ground(make_scene(), graph_relations, relations, settings=s).candidates) == 4


@pytest.mark.slow
def test_a_plan_the_small_batch_misses_gets_a_full_batch_and_the_retries(relations):
    contradictory = [GroundRelation.model_validate(r) for r in
                     (["left_of", "fork", "plate"], ["left_of", "plate", "fork"])]
    s = settings()
    s.retries, s.polish_candidates, s.first_share = 1, 0, 0.5
    result = ground(make_scene(), contradictory, relations, settings=s)
    # the small batch, a full batch, and the retry of half as many
    assert result.seconds["batches"] == 3.0 and len(result.candidates) == 2 + 4 + 2
    assert not result.layout.report.ok


@pytest.mark.slow
def test_an_impossible_graph_is_polished_then_retried_and_reported(relations):
    contradictory = [GroundRelation.model_validate(r) for r in
                     (["left_of", "fork", "plate"], ["left_of", "plate", "fork"])]
    s = settings()
    s.retries, s.polish_candidates = 1, 2
    s.polish.iterations = 5
    result = ground(make_scene(), contradictory, relations, settings=s)
    # a batch of 4 and a retry of half as many (retry_share 0.5), each with its best 2 polished
    assert result.seconds["batches"] == 2.0 and len(result.candidates) == (4 + 2) + (2 + 2)
    s.retry_share = 1.0
    full = ground(make_scene(), contradictory, relations, settings=s)
    assert len(full.candidates) == 2 * (4 + 2)
    assert not result.layout.report.ok
    s.retries, s.polish_candidates = 0, 0
    assert len(ground(make_scene(), contradictory, relations, settings=s).candidates) == 4


def test_an_impossible_graph_gets_no_more_than_its_extra_share(relations):
    contradictory = [GroundRelation.model_validate(r) for r in
                     (["left_of", "fork", "plate"], ["left_of", "plate", "fork"])]
    s = settings()
    s.retries, s.polish_candidates = 1, 2
    s.extra_share = 0.0  # nothing may follow the first batch
    result = ground(make_scene(), contradictory, relations, settings=s)
    assert result.seconds["batches"] == 1.0 and len(result.candidates) == 4
    notes = result.layout.report.stopped_early
    assert any("polish not started" in n for n in notes), notes
    assert any("retry batch 1 not started" in n for n in notes), notes
    assert not result.layout.report.ok


def test_a_spent_time_budget_returns_the_denoised_estimate_marked_as_such(relations,
                                                                         graph_relations):
    s = settings()
    s.time_budget = 1e-4  # spent after the first level
    result = ground(make_scene(), graph_relations, relations, settings=s)
    assert result.stats.levels_skipped > 0
    assert result.layout.scene.is_posed and np.isfinite(result.candidates).all()
    assert any("sampling stopped" in n for n in result.layout.report.stopped_early)
    # with time to spare nothing is cut
    full = ground(make_scene(), graph_relations, relations, settings=settings())
    assert full.stats.levels_skipped == 0 and full.layout.report.stopped_early == []


def test_a_device_this_machine_lacks_is_a_clear_error(relations, graph_relations):
    import torch

    from setitup.diffusion.devices import DeviceError, resolve

    with pytest.raises(DeviceError, match="choose one of cpu, cuda, mps"):
        resolve("tpu")
    if not torch.cuda.is_available():
        s = GroundingSettings.create(candidates=4, device="cuda")
        with pytest.raises(DeviceError, match="no CUDA GPU"):
            ground(make_scene(), graph_relations, relations, settings=s)
    assert resolve("cpu") == torch.device("cpu")


def test_a_diverged_candidate_ranks_last_instead_of_breaking_the_report(relations,
                                                                      graph_relations,
                                                                      monkeypatch):
    """Crowded best-effort graphs can drive one candidate's chain to NaN; the others must
    still be answered (the baseline raised on the NaN pose instead)."""
    from setitup.grounding import sampler

    real = sampler.ComposedSampler.sample

    def diverging(self, deadline=None):
        poses = real(self, deadline)
        poses[0] = np.nan
        return poses

    monkeypatch.setattr(sampler.ComposedSampler, "sample", diverging)
    s = settings()
    s.refine.iterations = 0
    result = ground(make_scene(), graph_relations, relations, settings=s)
    assert np.isfinite(result.candidates).all()
    assert result.layout.report.ok, result.layout.report.summary()


def test_a_long_sorted_row_from_its_chain_alone_stays_on_one_line(relations):
    # Twelve objects, four runs' worth past what one run sees: with late noise on the row
    # (chain_quiet = quiet = 0.2) most of these rows tilt off the line (1 of 6 holds).
    from benchmarks.sorting import composed_only

    sorted_ = relations["sorted"]
    assert composed_only(sorted_, sorted_.denoiser(), 12, 6) == 6


def test_only_a_long_chained_relations_objects_settle_early(relations):
    from setitup.diffusion.schedule import Schedule
    from setitup.grounding.graph import compile_graph
    from setitup.grounding.sampler import ComposedSampler, SamplerSettings

    names = [f"o{i}" for i in range(10)]
    scene = Scene.model_validate({"objects": [{"name": n, "size": [0.1 + 0.02 * i, 0.1]}
                                              for i, n in enumerate(names)]})
    graph = compile_graph(scene, [GroundRelation(relation="sorted", objects=names[:6]),
                                  GroundRelation(relation="sorted", objects=names[6:9]),
                                  GroundRelation(relation="near_back_edge", objects=["o9"])],
                          relations)
    sampler = ComposedSampler(graph, Schedule.cosine(1500), SamplerSettings(
        levels=50, quiet=0.2, chain_quiet=0.6, chain_length=6))
    middle = sampler._temperature(20)  # a level inside chain_quiet's share, outside quiet's
    assert middle.flatten().tolist() == [0.0] * 6 + [0.5] * 4  # the row of 3 keeps its noise
    assert sampler._temperature(40) == 0.5 and sampler._temperature(5) == 0.0


@pytest.mark.parametrize("candidates", [3, 16])
def test_each_requests_rows_drawn_with_others_are_bit_for_bit_its_own(relations, one_thread,
                                                                       candidates):
    """1-4 requests drawn together, at the server's 16 candidates a request and at a small
    count: MLP and transformer denoisers, a fixed object. A BLAS picks kernels by a matrix's
    row count, so this fails on some CPUs (an AMD EPYC) when the requests' rows share
    matrices instead of each having its own."""
    from setitup.diffusion.schedule import Schedule
    from setitup.grounding.sampler import ComposedSampler, SamplerSettings

    names = [f"o{i}" for i in range(8)]
    scene = Scene.model_validate({"objects": [{"name": n, "size": [0.1 + 0.02 * i, 0.12]}
                                              for i, n in enumerate(names)]})
    rels = [["left_of", "o0", "o1"], ["right_of", "o2", "o1"], ["near_front_edge", "o1"],
            ["sorted", "o3", "o4", "o5", "o6"], ["near_back_edge", "o7"]]
    graph = compile_graph(scene, [GroundRelation.model_validate(r) for r in rels], relations)
    fixed = {7: np.array([1.5, 1.7, 0.0])}

    def draw(seeds):
        s = SamplerSettings(candidates=candidates, levels=8, seed=seeds[0])
        return ComposedSampler(graph, Schedule.cosine(1500), s, fixed, seeds).sample()

    seeds = [3, 11, 5, 8]
    alone = {seed: draw([seed]) for seed in seeds}
    for n in (2, 3, 4):
        together = draw(seeds[:n])
        for j, seed in enumerate(seeds[:n]):
            assert np.array_equal(together[j * candidates:(j + 1) * candidates], alone[seed])
    assert not np.array_equal(alone[3], alone[11])


def test_requests_drawn_together_get_exactly_what_each_draws_alone(relations, graph_relations,
                                                                   one_thread):
    """Every step is per candidate, so drawing two requests' first batches in one go (the
    server under load) must give each, bit for bit, its own batch and layout. Three
    candidates a request: the composition variants cycle within each request's own."""
    scene = make_scene({"cup": [2.4, 1.5, 0.3]})  # a fixed object: inpainting noise too
    alone = [settings(seed) for seed in (3, 11)]
    for s in alone:
        s.sampler.candidates = 3
    graph = compile_graph(scene, graph_relations, relations)
    batches = pipeline.first_batches(graph, alone, ["cup"])
    for s, batch in zip(alone, batches, strict=True):
        solo = ground(scene, graph_relations, relations, ["cup"], s, graph=graph)
        together = ground(scene, graph_relations, relations, ["cup"], s, graph=graph,
                          step=pipeline.GroundingStep(first=batch))
        assert np.array_equal(together.candidates, solo.candidates)
        assert together.layout == solo.layout
    assert not np.array_equal(batches[0].poses, batches[1].poses)


def test_only_requests_alike_but_for_the_seed_are_drawn_together(relations, graph_relations):
    graph = compile_graph(make_scene(), graph_relations, relations)
    other = settings(4)
    other.sampler.temperature = 0.3
    with pytest.raises(ValueError, match="differ beyond their seeds"):
        pipeline.first_batches(graph, [settings(3), other])
