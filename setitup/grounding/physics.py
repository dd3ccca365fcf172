"""Physical feasibility as differentiable penalties (torch): no overlaps, everything on the table.

The SetItUp system had no collision factor; here every pair of objects that no ground relation
lets overlap gets one, and every object an on-table one. Both are exact rotated-box geometry
(separating-axis penetration depth, bounding-box overhang), so their gradients push boxes apart
along the axis of least penetration and back onto the table.
"""

from __future__ import annotations

import torch

from setitup.models import Table


def _axes(theta: torch.Tensor) -> torch.Tensor:
    c, s = torch.cos(theta), torch.sin(theta)
    return torch.stack([torch.stack([c, s], -1), torch.stack([-s, c], -1)], -2)  # (..., 2, 2)


def penetration(size_a: torch.Tensor, pose_a: torch.Tensor, size_b: torch.Tensor,
                pose_b: torch.Tensor) -> torch.Tensor:
    """Separating-axis penetration depth of box pairs (``> 0``: overlapping), differentiable."""
    axes = torch.cat([_axes(pose_a[..., 2]), _axes(pose_b[..., 2])], -2)  # (..., 4, 2)

    def radius(size, theta):
        proj = torch.einsum("...ad,...kd->...ak", axes, _axes(theta)).abs()
        return 0.5 * (proj * size[..., None, :]).sum(-1)

    dist = torch.einsum("...ad,...d->...a", axes, pose_b[..., :2] - pose_a[..., :2]).abs()
    overlap = radius(size_a, pose_a[..., 2]) + radius(size_b, pose_b[..., 2]) - dist
    return overlap.min(-1).values


def overhang(sizes: torch.Tensor, poses: torch.Tensor, table: Table) -> torch.Tensor:
    """``(..., 4)`` how far each box's bounding box sticks out over each table edge (>= 0)."""
    c, s = torch.cos(poses[..., 2]).abs(), torch.sin(poses[..., 2]).abs()
    hx = 0.5 * (c * sizes[..., 0] + s * sizes[..., 1])
    hy = 0.5 * (s * sizes[..., 0] + c * sizes[..., 1])
    x, y = poses[..., 0], poses[..., 1]
    out = torch.stack([hx - x, x + hx - table.length, hy - y, y + hy - table.depth], -1)
    return out.clamp(min=0)


def energy(sizes: torch.Tensor, poses: torch.Tensor, pairs: torch.Tensor, table: Table,
           margin: float = 0.0) -> torch.Tensor:
    """``(C,)`` squared penetration (plus ``margin``) over ``pairs (P, 2)`` and squared overhang
    of every object, for candidate layouts ``poses (C, N, 3)`` of boxes ``sizes (N, 2)``."""
    total = overhang(sizes, poses, table).pow(2).sum((-1, -2))
    if len(pairs):
        a, b = pairs[:, 0], pairs[:, 1]
        depth = penetration(sizes[a], poses[:, a], sizes[b], poses[:, b])
        total = total + (depth + margin).clamp(min=0).pow(2).sum(-1)
    return total
