"""``setitup.relation``: windowed relations (a chain of local conditions, one factor per run)."""

import numpy as np

from setitup.diffusion.train import arity_dict, windowed
from setitup.grounding.graph import compile_graph
from setitup.models import GroundRelation, Scene
from setitup.relation import runs


def test_runs_cut_every_row_into_its_consecutive_windows():
    index = np.array([[4, 2, 7, 1, 0], [3, 5, 6, 0, 0]])
    mask = np.array([[True, True, True, True, False], [True, True, True, False, False]])
    assert runs(index, mask, 3).tolist() == [[4, 2, 7], [2, 7, 1], [3, 5, 6]]


def test_a_windowed_relation_is_grounded_as_one_factor_per_run(relations):
    rel = relations["sorted"]
    assert rel.window == 3 and arity_dict(rel) == {"min": 3, "max": 3}
    names = [f"o{i}" for i in range(6)]
    scene = Scene.model_validate({"objects": [{"name": n, "size": [0.1 + 0.02 * i, 0.1]}
                                              for i, n in enumerate(names)]})
    graph = compile_graph(scene, [GroundRelation(relation="sorted", objects=names)], relations)
    [factor] = graph.factors
    index, mask = factor.denoiser_rows()
    assert index.tolist() == [[0, 1, 2], [1, 2, 3], [2, 3, 4], [3, 4, 5]] and mask.all()
    # the classifier still judges the whole row: the factor keeps all six objects
    assert factor.index.tolist() == [list(range(6))]


def test_windowed_training_data_are_runs_that_meet_the_rule(relations):
    rel = relations["sorted"]
    batch = rel.generate(20, seed=0, num_objects=5)
    cut = windowed(batch, 3)
    assert cut.sizes.shape == (60, 3, 2) and cut.mask.all()  # 3 runs of each row of 5
    assert rel.classify(cut.sizes, cut.poses, cut.table).all()
    assert not relations["sorted_descending"].classify(cut.sizes, cut.poses, cut.table).any()
