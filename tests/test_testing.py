"""``setitup.testing``: the contract checks pass the shipped plugins and catch broken ones."""

from __future__ import annotations

import numpy as np
import pytest

from setitup.models import Arity, Table
from setitup.plugin import Frame, GeneratedRelation, as_batch, boxes, info, relu
from setitup.testing import (
    check_family,
    check_generator_is_deterministic,
    check_generator_satisfies_classifier,
    check_objects_on_table,
    check_relation,
    check_scales_with_table,
    check_weights,
)


class LeftThird(GeneratedRelation):
    """A correct unary relation; the broken variants below each break one promise."""

    info = info("left_third", Arity.fixed(1), "in the left third", "xmax <= length / 3")

    def violation(self, sizes, poses, table, mask=None):
        sizes, poses = as_batch(sizes, poses)
        return relu(boxes(sizes, poses)["xmax"][:, 0] - table.length / 3)

    def propose(self, rng, sizes, frame: Frame):
        m = len(sizes)
        hx, hy = sizes[:, 0, 0] / 2, sizes[:, 0, 1] / 2
        x = hx + rng.uniform(size=m) * (frame.length / 3 - 2 * hx)
        y = hy + rng.uniform(size=m) * (frame.depth - 2 * hy)
        return sizes, np.stack([x, y, np.zeros(m)], -1)[:, None]


class WrongGenerator(LeftThird):
    def propose(self, rng, sizes, frame):
        sizes, poses = super().propose(rng, sizes, frame)
        poses[:, 0, 0] += frame.length / 2  # lands in the middle: the classifier says no
        return sizes, poses


class Unseeded(LeftThird):
    def generate(self, n, seed=0, table=None, num_objects=None):
        return super().generate(n, seed=np.random.default_rng(), table=table)


class FixedTable(LeftThird):
    """Ignores the table it is given: always the authors' 3 x 2."""

    def propose(self, rng, sizes, frame):
        return super().propose(rng, sizes, Frame(3.0, 2.0))


@pytest.mark.slow
def test_the_shipped_relations_and_families_keep_the_contract(registry):
    for relation in registry.relations.values():
        check_relation(relation)
    for family in registry.families.values():
        check_family(family, registry)


def test_a_correct_relation_passes_before_training():
    check_relation(LeftThird(), trained=False)


def test_a_generator_that_breaks_its_own_rule_is_caught():
    with pytest.raises(AssertionError, match=r"left_third: .* fail its classifier"):
        check_generator_satisfies_classifier(WrongGenerator())


def test_an_unseeded_generator_is_caught():
    with pytest.raises(AssertionError, match="differs between two calls"):
        check_generator_is_deterministic(Unseeded())


def test_a_generator_that_ignores_the_table_size_is_caught():
    check_objects_on_table(FixedTable())  # fine on the default table
    with pytest.raises(AssertionError, match="left_third"):
        check_scales_with_table(FixedTable())


class OffTable(LeftThird):
    """Skips the propose-and-reject loop and hands out poses past the right edge."""

    def generate(self, n, seed=0, table=None, num_objects=None):
        batch = super().generate(n, seed=seed, table=table)
        batch.poses[:, 0, 0] += batch.table.length
        return batch


def test_objects_off_the_table_are_caught():
    with pytest.raises(AssertionError, match=r"off the 2\.0 x 1\.2 table"):
        check_objects_on_table(OffTable(), table=Table(length=2.0, depth=1.2))


def test_missing_weights_name_the_training_command():
    with pytest.raises(AssertionError, match="setitup train --relation left_third"):
        check_weights(LeftThird())


def test_a_family_whose_reference_layout_breaks_its_rules_is_caught(registry):
    dining = registry.family("dining")

    class Broken(type(dining)):
        def functionality(self, scene, parameters):
            return [check.model_copy(update={"passed": False})
                    for check in super().functionality(scene, parameters)]

    with pytest.raises(AssertionError, match="reference layout fails its own rules"):
        check_family(Broken(), registry)
