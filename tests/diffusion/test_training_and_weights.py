import json

import numpy as np
import pytest
import torch

from setitup.diffusion import weights
from setitup.diffusion.networks import Denoiser, DenoiserConfig
from setitup.diffusion.schedule import Schedule
from setitup.diffusion.train import TrainSettings, arity_dict, success_rate, train

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def trained(relations):
    settings = TrainSettings(samples=2000, steps=300, seed=0, schedule_steps=200,
                             eval_samples=128, eval_levels=30)
    return train(relations["near_front_edge"], settings)


def test_training_reduces_the_loss(trained):
    _, meta = trained
    assert meta.metrics["final_loss"] < 0.6 * meta.metrics["first_loss"]


def test_trained_samples_beat_random_poses(relations, trained):
    model, _ = trained
    rel = relations["near_front_edge"]
    rng = np.random.default_rng(0)
    batch = rel.generate(400, seed=5)
    noise = np.stack([rng.uniform(0, 3, 400), rng.uniform(0, 2, 400), np.zeros(400)], -1)
    baseline = rel.classify(batch.sizes, noise[:, None], batch.table).mean()
    rate = success_rate(rel, model, Schedule.cosine(200), 200, 30, seed=1)
    assert rate > baseline + 0.2, (rate, baseline)


def test_training_records_how_good_the_denoiser_is_and_why(trained):
    _, meta = trained
    m = meta.metrics
    assert m["generator_feasible_share"] > 0.5 and m["generator_rule_share"] == 1.0
    assert 0.0 <= m["success_rate"] <= 1.0 and 0.0 <= m["refined_success_rate"] <= 1.0
    assert m["refined_success_rate"] >= m["success_rate"] - 0.1
    # 300 steps is far below the MLP default: a weak result says so
    if m["success_rate"] < 0.9:
        assert any("too few steps" in w for w in meta.warnings), meta.warnings


def test_transformer_handles_padding():
    model = Denoiser(DenoiserConfig(kind="transformer", objects=32, hidden=32, layers=1))
    poses, shapes = torch.randn(3, 5, 4), torch.rand(3, 5, 2)
    mask = torch.tensor([[True] * 5, [True] * 3 + [False] * 2, [True] * 4 + [False]])
    out = model(poses, shapes, torch.rand(3), mask)
    assert out.shape == (3, 5, 4) and torch.all(out[1, 3:] == 0)
    changed = poses.clone()
    changed[1, 4] += 5.0  # a padded slot must not change the real objects' predictions
    assert torch.allclose(model(changed, shapes, torch.zeros(3) + 0.5, mask)[1, :3],
                          model(poses, shapes, torch.zeros(3) + 0.5, mask)[1, :3], atol=1e-5)


DIST = "setitup-relations"


def test_weights_round_trip_with_metadata_checks(tmp_path, relations, trained, monkeypatch):
    model, meta = trained
    monkeypatch.setenv("SETITUP_WEIGHTS_DIR", str(tmp_path))
    weights.save(tmp_path / DIST, model, meta)
    loaded, meta2 = weights.load("near_front_edge", arity_dict(relations["near_front_edge"]),
                                 None, distribution=DIST)
    assert meta2.metrics == meta.metrics and meta2.sha256
    x, g, t = torch.randn(2, 1, 4), torch.rand(2, 1, 2), torch.rand(2)
    assert torch.allclose(loaded(x, g, t), model(x, g, t))
    assert json.loads((tmp_path / DIST / "near_front_edge.json").read_text())["relation"] == (
        "near_front_edge")


def test_corrupted_or_mismatched_weights_are_rejected(tmp_path, trained, monkeypatch):
    model, meta = trained
    monkeypatch.setenv("SETITUP_WEIGHTS_DIR", str(tmp_path))
    weights.save(tmp_path / DIST, model, meta)
    arity = {"min": 1, "max": 1}
    with pytest.raises(weights.WeightsError, match=r"arity .* does not match"):
        weights.load("near_front_edge", {"min": 2, "max": 2}, None, distribution=DIST)
    path = tmp_path / DIST / "near_front_edge.safetensors"
    data = bytearray(path.read_bytes())
    data[-10] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(weights.WeightsError,
                       match=r"SHA-256.*setitup train --relation near_front_edge"):
        weights.load("near_front_edge", arity, None, distribution=DIST)
    path.write_bytes(b"not a safetensors file")
    meta_path = tmp_path / DIST / "near_front_edge.json"
    doc = json.loads(meta_path.read_text())
    doc["sha256"] = ""
    meta_path.write_text(json.dumps(doc))
    with pytest.raises(weights.WeightsError, match="do not load"):
        weights.load("near_front_edge", arity, None, distribution=DIST)


def test_weights_are_found_per_owning_distribution_only(tmp_path, trained, monkeypatch):
    """An override folder serves the distribution it is named after, and weights trained for
    another distribution's relation of the same name are refused."""
    from setitup.diffusion.locations import find

    model, meta = trained
    monkeypatch.setenv("SETITUP_WEIGHTS_DIR", str(tmp_path))
    weights.save(tmp_path / DIST, model, meta.model_copy(update={"distribution": DIST}))
    assert find("near_front_edge", None, DIST) == tmp_path / DIST
    assert find("near_front_edge", None, "setitup-other") is None
    weights.save(tmp_path / "setitup-other", model,
                 meta.model_copy(update={"distribution": DIST}))
    with pytest.raises(weights.WeightsError, match="trained for distribution 'setitup-relations'"):
        weights.load("near_front_edge", {"min": 1, "max": 1}, None, distribution="setitup-other")


def test_missing_weights_name_the_relation_and_the_command(tmp_path, monkeypatch):
    monkeypatch.setenv("SETITUP_WEIGHTS_DIR", str(tmp_path))
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    with pytest.raises(weights.WeightsError,
                       match=r"no trained denoiser for relation 'left_of'.*setitup train"):
        weights.load("left_of", {"min": 2, "max": 2}, tmp_path / "nothing")


def test_schedule_constants_match_ddpm():
    s = Schedule.cosine(100)
    b, c, d = s.reverse_constants(50)
    beta = float(s.betas[50])
    assert np.isclose(b, 1 / np.sqrt(1 - beta))
    assert np.isclose(c, beta / np.sqrt(1 - float(s.alphas_cumprod[50])))
    posterior = beta * (1 - float(s.alphas_cumprod[49])) / (1 - float(s.alphas_cumprod[50]))
    assert np.isclose(b * d, np.sqrt(posterior))  # B * D is the DDPM step's sigma
    short = s.respaced(10)
    assert len(short) == 10 and short.timesteps[-1] == 99
    assert torch.allclose(short.alphas_cumprod, s.alphas_cumprod[short.timesteps])


def test_saving_the_same_weights_twice_gives_the_same_file(tmp_path, trained):
    model, meta = trained
    weights.save(tmp_path / "a", model, meta)
    weights.save(tmp_path / "b", model, meta)
    name = f"{meta.relation}.safetensors"
    assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
