"""The stacked forward must give each denoiser's own noise prediction, summed per object."""

import pytest
import torch

from setitup.diffusion.networks import Denoiser, DenoiserConfig
from setitup.diffusion.stacked import Member, StackedDenoisers, buckets


def reference(members, x, shapes, t):
    """Sum of every member's plain ``Denoiser.forward`` over its ground relations."""
    c = x.shape[0]
    eps = torch.zeros_like(x)
    for m in members:
        idx, mask = m.index, m.mask
        rows, k = idx.shape
        xs = x[:, idx].reshape(-1, k, 4)
        sh = shapes[idx][None].expand(c, -1, -1, -1).reshape(-1, k, 2)
        rmask = mask[None].expand(c, -1, -1).reshape(-1, k)
        variable = m.model.config.kind == "transformer"
        with torch.no_grad():
            out = m.model(xs, sh, t.expand(len(xs)), rmask if variable else None)
        out = out.reshape(c, rows, k, 4) * mask[None, :, :, None] * m.weight
        for j in range(k):
            eps.index_add_(1, idx[:, j], out[:, :, j])
    return eps


def members(seed=0):
    torch.manual_seed(seed)
    mlp1 = [Denoiser(DenoiserConfig(kind="mlp", objects=1, hidden=32, layers=3, time_width=1))
            for _ in range(3)]
    mlp2 = [Denoiser(DenoiserConfig(kind="mlp", objects=2, hidden=32, layers=3, time_width=1))
            for _ in range(2)]
    mlp3 = Denoiser(DenoiserConfig(kind="mlp", objects=3, hidden=32, layers=3, time_width=1))
    tf_pos = Denoiser(DenoiserConfig(kind="transformer", objects=8, hidden=32, layers=2, heads=4))
    tf_set = Denoiser(DenoiserConfig(kind="transformer", objects=8, hidden=32, layers=2, heads=4,
                                     positional=False))
    for m in [*mlp1, *mlp2, mlp3, tf_pos, tf_set]:
        m.eval()

    def member(model, index, mask=None, weight=1.0):
        index = torch.tensor(index)
        mask = (torch.ones_like(index, dtype=torch.bool) if mask is None
                else torch.tensor(mask, dtype=torch.bool))
        return Member(model, index, mask, weight)

    return [
        member(mlp1[0], [[0], [3], [5]]),
        member(mlp1[1], [[1]], weight=2.0),
        member(mlp1[2], [[i] for i in range(7)]),
        member(mlp2[0], [[0, 1], [2, 3], [4, 1]]),
        member(mlp2[1], [[6, 2]], weight=0.5),
        member(mlp3, [[0, 1, 2], [3, 4, 5]]),
        member(tf_pos, [[0, 1, 2, 0], [3, 4, 5, 6]], [[1, 1, 1, 0], [1, 1, 1, 1]]),
        member(tf_set, [[6, 5, 4]]),
    ]


@pytest.mark.parametrize("level", [0, 3])
def test_stacked_forward_equals_each_denoisers_own_forward(level):
    ms = members()
    c, n = 5, 7
    shapes = torch.rand(n, 2)
    times = torch.tensor([0.01, 0.2, 0.5, 0.9])
    x = torch.randn(c, n, 4)
    stacked = StackedDenoisers(ms, shapes, c, times)
    got = stacked(x, level)
    want = reference(ms, x, shapes, times[level:level + 1])
    assert want.abs().max() > 0.1
    torch.testing.assert_close(got, want, atol=2e-5, rtol=1e-4)
    # Fewer forward passes than relation types: that is the point of stacking.
    assert stacked.forward_passes < len(ms)


@pytest.mark.slow
def test_stacked_forward_equals_reference_for_shipped_weights():
    from setitup.registry import get_registry

    rels = get_registry().relations
    names = ["left_of", "right_of", "front_half", "near_back_edge", "horizontal_line_symmetry",
             "aligned_in_horizontal_line", "regular_grid"]
    torch.manual_seed(1)
    n, c = 9, 4
    ms = []
    for name in names:
        rel = rels[name]
        k = rel.info.arity.min if rel.info.arity.is_fixed else 4
        idx = torch.stack([torch.randperm(n)[:k] for _ in range(3)])
        ms.append(Member(rel.denoiser(), idx, torch.ones_like(idx, dtype=torch.bool)))
    shapes = torch.rand(n, 2) * 0.2
    times = torch.tensor([0.05, 0.6])
    x = torch.randn(c, n, 4)
    got = StackedDenoisers(ms, shapes, c, times)(x, 1)
    torch.testing.assert_close(got, reference(ms, x, shapes, times[1:2]), atol=1e-4, rtol=1e-4)


def test_buckets_keep_very_different_row_counts_apart():
    groups = buckets([16, 640, 32, 608, 16], call_cost=32)
    assert sorted(sorted(g) for g in groups) == [[0, 2, 4], [1, 3]]
    assert buckets([16, 16, 16]) == [[0, 1, 2]]
