"""``GeneratedRelation.generate``: proposals are filtered by feasibility and by the rule."""

import numpy as np

from setitup.plugin import Arity, GeneratedRelation, as_batch, info, relu


class RightThird(GeneratedRelation):
    """A deliberately broad generator: objects anywhere, the rule keeps the right third."""

    info = info("right_third_for_test", Arity.fixed(1), "in the right third",
                "centroid x at least 2/3 of the length")

    def violation(self, sizes, poses, table, mask=None):
        sizes, poses = as_batch(sizes, poses)
        return relu(2 * table.length / 3 - poses[:, 0, 0])

    def propose(self, rng, sizes, frame):
        m = sizes.shape[0]
        half = sizes[:, 0] / 2
        x = half[:, 0] + rng.uniform(size=m) * (frame.length - sizes[:, 0, 0])
        y = half[:, 1] + rng.uniform(size=m) * (frame.depth - sizes[:, 0, 1])
        return sizes, np.stack([x, y, np.zeros(m)], -1)[:, None]


def test_generated_examples_meet_the_rule_even_when_the_proposal_does_not():
    rel = RightThird()
    batch = rel.generate(300, seed=0)
    assert len(batch) == 300
    assert rel.classify(batch.sizes, batch.poses, batch.table).all()


def test_generation_counts_what_each_filter_kept():
    batch = RightThird().generate(300, seed=0)
    stats = batch.stats
    assert stats.accepted >= 300 and stats.feasible == stats.proposed  # all on the table
    # about a third of a uniform proposal lands in the right third
    assert 0.2 < stats.rule_share < 0.45, stats


def test_a_generation_margin_keeps_examples_that_far_inside_the_rule():
    class Inside(RightThird):
        margins = True
        generation_margin = 0.3

    rel = Inside()
    batch = rel.generate(200, seed=1)
    assert (batch.poses[:, 0, 0] >= 2.0 + 0.3).all()  # 2/3 of 3 m, plus the margin
    assert (RightThird().generate(200, seed=1).poses[:, 0, 0] < 2.3).any()
