"""The shipped weights are what ``setitup train`` makes today: the architecture and the recipe
recorded in each relation's metadata are the defaults the trainer would use, so retraining
from the command reproduces them, and a changed default cannot ship beside stale weights."""

import json

from setitup.diffusion.train import TrainSettings, recipe


def _shipped(relations):
    for relation in relations.values():
        directory = relation.weights_dir()
        if directory is not None and (directory / f"{relation.name}.json").exists():
            yield relation, json.loads((directory / f"{relation.name}.json").read_text())


def test_every_shipped_denoiser_has_the_architecture_and_recipe_the_trainer_uses_now(relations):
    shipped = list(_shipped(relations))
    assert len(shipped) >= 35, [r.name for r, _ in shipped]
    for relation, meta in shipped:
        config, settings = recipe(relation, TrainSettings())
        recorded = meta["architecture"]
        for field in ("kind", "objects", "hidden", "layers", "heads", "time_width"):
            assert recorded[field] == getattr(config, field), (relation.name, field)
        training = meta["training"]
        assert training["steps"] == settings.steps, relation.name
        assert (training["samples"], training["seed"]) == (settings.samples, settings.seed), (
            relation.name)
