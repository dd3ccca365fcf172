"""The shipped weights are what ``setitup train`` makes today: the architecture and the recipe
recorded in each relation's metadata are the defaults the trainer would use, so retraining
from the command reproduces them, and a changed default cannot ship beside stale weights."""

import json

from setitup.diffusion.networks import config_for
from setitup.diffusion.train import DEFAULT_STEPS, TrainSettings


def _shipped(relations):
    for relation in relations.values():
        directory = relation.weights_dir()
        if directory is not None and (directory / f"{relation.name}.json").exists():
            yield relation, json.loads((directory / f"{relation.name}.json").read_text())


def test_every_shipped_denoiser_has_the_architecture_and_recipe_the_trainer_uses_now(relations):
    shipped = list(_shipped(relations))
    assert len(shipped) >= 35, [r.name for r, _ in shipped]
    defaults = TrainSettings()
    for relation, meta in shipped:
        arity = relation.denoiser_arity()
        config = config_for(arity.min, arity.max, arity.is_fixed)
        if relation.architecture:
            config = config.model_validate({**config.model_dump(), **relation.architecture})
        recorded = meta["architecture"]
        for field in ("kind", "objects", "hidden", "layers", "heads", "time_width"):
            assert recorded[field] == getattr(config, field), (relation.name, field)
        steps = (relation.training or {}).get("steps") or DEFAULT_STEPS[config.kind]
        training = meta["training"]
        assert training["steps"] == steps, relation.name
        assert (training["samples"], training["seed"]) == (defaults.samples, defaults.seed), (
            relation.name)
