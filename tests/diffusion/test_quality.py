"""What ``setitup train`` says about a denoiser: shares, refined success and the warnings."""

import numpy as np

from setitup.diffusion import quality
from setitup.relation import GenerationStats


def test_a_generator_the_rule_mostly_rejects_is_named_as_disagreeing():
    q = quality.Quality(0.95, 1.0, GenerationStats(1000, 900, 200), 0.0)
    [line] = quality.warnings(q, "far_apart", 3500, 3500)
    assert "rule and the generator disagree" in line and "22%" in line


def test_a_short_run_is_told_to_train_longer():
    q = quality.Quality(0.13, 1.0, GenerationStats(100, 100, 100), 0.0)
    [line] = quality.warnings(q, "far_apart", 400, 3500)
    assert "too few steps" in line and "--steps 3500" in line


def test_a_weak_prior_that_refinement_rescues_is_told_apart_from_a_wrong_rule():
    rescued = quality.Quality(0.4, 0.97, None, 0.0)
    assert "weak prior" in quality.warnings(rescued, "r", 3500, 3500)[0]
    lost = quality.Quality(0.4, 0.2, None, 0.0)
    assert "does not rescue" in quality.warnings(lost, "r", 3500, 3500)[0]
    assert quality.warnings(quality.Quality(0.97, 1.0, None, 0.0), "r", 3500, 3500) == []


def test_a_falling_loss_counts_as_a_short_run():
    losses = list(np.linspace(1.0, 0.5, 1000))
    assert quality.loss_drop(losses) > quality.STILL_FALLING
    assert quality.loss_drop([0.3] * 1000) == 0.0


def test_refinement_turns_near_misses_into_hits(relations):
    rel = relations["near_front_edge"]
    batch = rel.generate(8, seed=0)
    off = batch.poses.copy()
    off[:, 0, 1] += 0.3  # every object pushed back, out of the front band
    assert not rel.classify(batch.sizes, off, batch.table).any()
    assert quality.refined_success(rel, batch, off) == 1.0
