"""Contract checks a plugin's own tests run: part of the public plugin API.

Each ``check_*`` function raises ``AssertionError`` with a message naming the relation or family
and what broke, and returns nothing; pytest shows the message as the failure. They hold a plugin
to what setitup relies on:

relations
    ``check_generator_satisfies_classifier``, ``check_generator_is_deterministic``,
    ``check_objects_on_table``, ``check_scales_with_table``, ``check_weights``;
    ``check_relation`` runs them all.
families
    ``check_family``: the data files validate, the training examples' objects are in the
    catalog, the dev cases' reference layouts pass the family's own functionality rules, and
    the offline planner's plan for the default request uses only registered relations with
    the right arity and objects of the scene.

``setitup.plugin`` exports them all, so a plugin's tests import that alone. Example (a relation
plugin's ``tests/test_contract.py``; ``setitup_registry`` is a fixture of setitup's pytest
plugin, ``setitup.pytest_plugin``: the built-ins and the distribution under test)::

    from setitup.plugin import check_relation

    def test_in_front_of_keeps_the_contract(setitup_registry):
        check_relation(setitup_registry.relation("in_front_of"))
"""

from __future__ import annotations

import numpy as np

from setitup import geometry
from setitup.models import Table
from setitup.relation import Relation

#: Tables other than the authors' 3 x 2 that generators and classifiers must handle.
OTHER_TABLES = (Table(length=2.0, depth=1.2), Table(length=4.5, depth=2.5))


def check_generator_satisfies_classifier(relation: Relation, n: int = 64, seed: int = 0,
                                         table: Table | None = None,
                                         object_counts: tuple[int | None, ...] = (None,)
                                         ) -> None:
    """Every generated example satisfies the relation's own classifier (for variable arity,
    with the generator's own spread of object counts unless ``object_counts`` names some).
    A ``GeneratedRelation`` keeps only the proposals the rule accepts, so for it this fails when
    the rule accepts (almost) none of them: ``generate`` then gives up."""
    for k in object_counts:
        where = "" if k is None else f" with {k} objects"
        try:
            batch = relation.generate(n, seed=seed, table=table, num_objects=k)
        except RuntimeError as exc:
            raise AssertionError(f"{relation.name}: the generator's examples{where} fail its "
                                 f"classifier: {exc}") from None
        ok = relation.classify(batch.sizes, batch.poses, batch.table, batch.mask)
        bad = np.flatnonzero(~ok)
        if len(bad):
            gap = relation.violation(batch.sizes, batch.poses, batch.table, batch.mask)[bad[0]]
            raise AssertionError(f"{relation.name}: {len(bad)} of {n} generated examples{where} "
                                 f"fail its classifier (first: example {bad[0]}, violation "
                                 f"{gap:.4f})")


def check_generator_is_deterministic(relation: Relation, n: int = 16, seed: int = 3) -> None:
    """The same integer seed gives the same examples; another seed gives other ones."""
    a = relation.generate(n, seed=seed)
    b = relation.generate(n, seed=seed)
    c = relation.generate(n, seed=seed + 1)
    assert np.array_equal(a.poses, b.poses) and np.array_equal(a.sizes, b.sizes), (
        f"{relation.name}: generate(n, seed={seed}) differs between two calls")
    assert not np.array_equal(a.poses, c.poses), (
        f"{relation.name}: seeds {seed} and {seed + 1} give identical examples")


def check_objects_on_table(relation: Relation, n: int = 64, seed: int = 1,
                           table: Table | None = None) -> None:
    """Generated objects lie wholly on the table and collide only where the relation lets
    them (``Relation.overlapping``)."""
    batch = relation.generate(n, seed=seed, table=table)
    t = batch.table
    for i in range(len(batch)):
        m = batch.mask[i]
        sizes, poses = batch.sizes[i][m], batch.poses[i][m]
        on = geometry.inside_table(sizes, poses, t.length, t.depth)
        assert on.all(), (f"{relation.name}: example {i} has objects {np.flatnonzero(~on)} "
                          f"off the {t.length} x {t.depth} table")
        hits = geometry.pairwise_overlaps(sizes, poses)
        for a, b in relation.overlapping:
            if a < len(hits) and b < len(hits):
                hits[a, b] = hits[b, a] = False
        if relation.stacks is not None:
            upper, lower = relation.stacks
            hits[upper, lower] = hits[lower, upper] = False
        pairs = np.argwhere(np.triu(hits))
        assert not len(pairs), (f"{relation.name}: example {i} has colliding objects "
                                f"{[tuple(p) for p in pairs[:3]]}")


def check_scales_with_table(relation: Relation, n: int = 32, seed: int = 2,
                            tables: tuple[Table, ...] = OTHER_TABLES) -> None:
    """On tables other than the authors' 3 x 2, examples still pass the classifier and lie on
    the table, and they spread over that table (not over a 3 x 2 corner of it)."""
    reference = relation.generate(n, seed=seed).stats
    for table in tables:
        check_generator_satisfies_classifier(relation, n=n, seed=seed, table=table)
        check_objects_on_table(relation, n=n, seed=seed, table=table)
        stats = relation.generate(n, seed=seed, table=table).stats
        # The rule filters the proposals, so a generator that ignores the table still yields
        # valid examples, but the rule accepts far fewer of its proposals there.
        if reference is not None and stats is not None and reference.rule_share > 0:
            assert stats.rule_share >= 0.5 * reference.rule_share, (
                f"{relation.name}: on a {table.length} x {table.depth} table the rule accepts "
                f"{stats.rule_share:.0%} of the generator's proposals, against "
                f"{reference.rule_share:.0%} on the 3 x 2: does the generator ignore the "
                "table size?")
    small, large = tables[0], tables[-1]
    spread = []
    for t in (small, large):
        batch = relation.generate(4 * n, seed=seed, table=t)
        xs = batch.poses[..., 0][batch.mask]
        spread.append(float(np.ptp(xs)) / t.length)
    assert spread[1] > 0.5 * spread[0], (
        f"{relation.name}: on a {large.length}-long table the examples span "
        f"{spread[1]:.0%} of its length, against {spread[0]:.0%} on a {small.length}-long "
        "one: does the generator ignore the table size?")


def check_weights(relation: Relation, min_success: float = 0.8) -> None:
    """Trained weights are present where loading looks, load into the recorded architecture
    (torch), match the relation's arity, and scored at least ``min_success`` single-relation
    success when trained."""
    status = relation.weights_status()
    assert status["trained"], (f"{relation.name}: no trained weights (searched "
                               f"{', '.join(status['searched'])}); run `setitup train "
                               f"--relation {relation.name}`")
    model = relation.denoiser()  # raises WeightsError with the reason when they do not load
    assert model is not None
    meta = relation.denoiser_metadata()
    rate = meta.metrics.get("success_rate")
    assert rate is not None and rate >= min_success, (
        f"{relation.name}: recorded single-relation success {rate} is below {min_success}")


def check_relation(relation: Relation, trained: bool = True) -> None:
    """All relation checks; ``trained=False`` skips the weights (before the first training)."""
    assert relation.info.name and relation.info.description, (
        f"{relation!r}: give the relation a name and a description (the LLM reads it)")
    check_generator_satisfies_classifier(relation)
    check_generator_is_deterministic(relation)
    check_objects_on_table(relation)
    check_scales_with_table(relation)
    if trained:
        check_weights(relation)


def check_family(family, registry=None) -> None:
    """The family's data validate, its reference layouts pass its own rules, and its offline
    planner plans the default request with registered relations only."""
    from setitup.planning.plan import plan
    from setitup.registry import get_registry

    reg = registry or get_registry()
    catalog = family.catalog()
    sketch = family.sketch()
    assert f"def {family.name}_layout(" in sketch, (
        f"{family.name}: sketch.txt should define {family.name}_layout(...) (the paper's "
        "program sketch form)")
    examples = family.examples()
    assert len(examples) >= 1, f"{family.name}: examples.json has no examples"
    for i, ex in enumerate(examples):
        unknown = [o.name for o in ex.scene.objects if catalog.find(o.name) is None
                   and catalog.find(o.category) is None]
        assert not unknown, f"{family.name}: example {i} has objects not in the catalog: {unknown}"
    for case in family.dev_cases():
        checks = family.functionality(case.scene, case.parameters)
        failed = [c.rule for c in checks if not c.passed]
        assert checks and not failed, (
            f"{family.name}: dev case {case.index}'s reference layout fails its own rules "
            f"{failed or '(no rules ran)'}")
    instruction, names = family.default_request()
    scene = family.objects(names)
    result = plan(family, instruction, scene, registry=reg)
    for g in result.relations:
        assert g.relation in reg.relations, (
            f"{family.name}: the offline plan uses unregistered relation {g.relation!r}; "
            "declare it in requires_relations and install its plugin")
        assert reg.relations[g.relation].info.arity.accepts(len(g.objects)), (
            f"{family.name}: {g} has the wrong number of objects")
        missing = [o for o in g.objects if o not in scene.names]
        assert not missing, f"{family.name}: {g} names objects not in the scene: {missing}"
