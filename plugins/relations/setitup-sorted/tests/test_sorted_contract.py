"""The contract every setitup relation keeps, checked by setitup's own reusable checks."""

import pytest

from setitup.plugin import (
    check_generator_is_deterministic,
    check_generator_satisfies_classifier,
    check_objects_on_table,
    check_scales_with_table,
    check_weights,
)


@pytest.fixture(scope="module")
def relation(setitup_registry):
    """The relation as setitup loads it, through the installed entry point (the registry of
    this distribution and the built-ins: the ``setitup_registry`` fixture)."""
    return setitup_registry.relation("sorted")


def test_generated_examples_satisfy_the_classifier(relation):
    check_generator_satisfies_classifier(relation)


def test_generation_is_deterministic_for_a_seed(relation):
    check_generator_is_deterministic(relation)


def test_generated_objects_lie_on_the_table_without_collisions(relation):
    check_objects_on_table(relation)


def test_generation_scales_with_the_table(relation):
    check_scales_with_table(relation)


def test_trained_weights_are_present_and_load(relation):
    if not relation.weights_status()["trained"]:
        pytest.skip("not trained yet: run `setitup train --relation sorted`")
    check_weights(relation)
