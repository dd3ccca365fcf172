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


def near_pairs(sizes: torch.Tensor, poses: torch.Tensor, pairs: torch.Tensor, margin: float
               ) -> tuple[torch.Tensor, torch.Tensor]:
    """Broad phase: ``(candidate, pair)`` indices of the pairs that may overlap within
    ``margin``; all others have ``penetration + margin <= 0`` and add nothing.

    Why the bound holds: positive ``penetration + margin`` needs overlap beyond ``-margin`` on
    both of box a's axes, i.e. ``|d . a_i| < half side a_i + diag_b / 2 + margin``, and then
    ``|d| < diag_a / 2 + sqrt(2) (diag_b / 2 + margin)``; the test uses the symmetric, looser
    ``sqrt(2) (diag_a / 2 + diag_b / 2 + margin)``. Most pairs of a layout are far apart, so
    the exact penetration (and its gradient) is computed for a few of them only.
    """
    with torch.no_grad():
        diag = sizes.norm(dim=-1) / 2
        reach = 1.4143 * (diag[pairs[:, 0]] + diag[pairs[:, 1]] + max(margin, 0.0))
        d = poses[:, pairs[:, 0], :2] - poses[:, pairs[:, 1], :2]
        near = (d * d).sum(-1) < reach * reach
        return near.nonzero(as_tuple=True)


def pair_penetration(sizes: torch.Tensor, poses: torch.Tensor, pairs: torch.Tensor,
                     margin: float) -> tuple[torch.Tensor, torch.Tensor]:
    """``(penetration + margin).clamp(min=0)`` of the pairs the broad phase keeps, and the
    candidate each belongs to (for summing per candidate)."""
    cand, pair = near_pairs(sizes, poses, pairs, margin)
    a, b = pairs[pair, 0], pairs[pair, 1]
    depth = penetration(sizes[a], poses[cand, a], sizes[b], poses[cand, b])
    return (depth + margin).clamp(min=0), cand


def energy(sizes: torch.Tensor, poses: torch.Tensor, pairs: torch.Tensor, table: Table,
           margin: float = 0.0) -> torch.Tensor:
    """``(C,)`` squared penetration (plus ``margin``) over ``pairs (P, 2)`` and squared overhang
    of every object, for candidate layouts ``poses (C, N, 3)`` of boxes ``sizes (N, 2)``."""
    total = overhang(sizes, poses, table).pow(2).sum((-1, -2))
    if len(pairs):
        depth, cand = pair_penetration(sizes, poses, pairs, margin)
        total = total.index_add(0, cand, depth.pow(2))
    return total


# -- the same penalties with their gradients in closed form ------------------------------------
# Autograd over these few dozen small ops costs more in bookkeeping than the maths; sampling and
# refinement take the gradient at every step, so they use the closed form below (checked
# against autograd in tests/grounding/test_physics_and_refine.py).


def penetration_grad(size_a: torch.Tensor, pose_a: torch.Tensor, size_b: torch.Tensor,
                     pose_b: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """``penetration`` of box pairs ``(M,)`` with its gradients ``(M, 3)`` with respect to
    ``pose_a`` and ``pose_b`` (the subgradient of the axis of least overlap).

    Written out in 2D components: with ``C = cos(tb - ta)``, ``S = sin(tb - ta)`` box b's
    half-extent along a's axes is ``(|C| Lb + |S| Wb) / 2`` and ``(|S| Lb + |C| Wb) / 2``, and
    symmetrically; ``q`` is the centre offset ``d = pb - pa`` projected on each axis.
    """
    ca, sa = torch.cos(pose_a[:, 2]), torch.sin(pose_a[:, 2])
    cb, sb = torch.cos(pose_b[:, 2]), torch.sin(pose_b[:, 2])
    la, wa, lb, wb = size_a[:, 0], size_a[:, 1], size_b[:, 0], size_b[:, 1]
    dx, dy = pose_b[:, 0] - pose_a[:, 0], pose_b[:, 1] - pose_a[:, 1]
    c, s = ca * cb + sa * sb, sb * ca - cb * sa
    ac, as_, gc, gs = c.abs(), s.abs(), torch.sign(c), torch.sign(s)
    # Axes a1, a2, b1, b2 (unit vectors) and the offset's projections on them.
    ux = torch.stack([ca, -sa, cb, -sb], -1)
    uy = torch.stack([sa, ca, sb, cb], -1)
    q = ux * dx[:, None] + uy * dy[:, None]  # (M, 4)
    gq = torch.sign(q)
    ra = torch.stack([la / 2, wa / 2, (ac * la + as_ * wa) / 2, (as_ * la + ac * wa) / 2], -1)
    rb = torch.stack([(ac * lb + as_ * wb) / 2, (as_ * lb + ac * wb) / 2, lb / 2, wb / 2], -1)
    overlap = ra + rb - q.abs()
    # d|C|/dta = gc S, d|S|/dta = -gs C (and the negatives for tb).
    turn_b = torch.stack([gc * s * lb - gs * c * wb, -gs * c * lb + gc * s * wb], -1) / 2
    turn_a = torch.stack([gc * s * la - gs * c * wa, -gs * c * la + gc * s * wa], -1) / 2
    zero = torch.zeros_like(c)
    # The axes of a turn with ta: q_a1' = q_a2, q_a2' = -q_a1; likewise for b with tb.
    dta = torch.cat([turn_b, turn_a], -1) - gq * torch.stack([q[:, 1], -q[:, 0], zero, zero],
                                                              -1)
    dtb = -torch.cat([turn_b, turn_a], -1) - gq * torch.stack([zero, zero, q[:, 3], -q[:, 2]],
                                                               -1)
    j = overlap.argmin(-1, keepdim=True)
    pen = overlap.gather(-1, j)[:, 0]
    sx, sy = (gq * ux).gather(-1, j), (gq * uy).gather(-1, j)  # d|q| / d pb
    grad_a = torch.cat([sx, sy, dta.gather(-1, j)], -1)
    grad_b = torch.cat([-sx, -sy, dtb.gather(-1, j)], -1)
    return pen, grad_a, grad_b


def overhang_grad(sizes: torch.Tensor, poses: torch.Tensor, table: Table, power: int
                  ) -> tuple[torch.Tensor, torch.Tensor]:
    """``(C,)`` summed overhang to the ``power`` (1 or 2) and its gradient ``(C, N, 3)``."""
    c, s = torch.cos(poses[..., 2]), torch.sin(poses[..., 2])
    ac, as_ = c.abs(), s.abs()
    lx, ly = sizes[..., 0], sizes[..., 1]
    hx, hy = 0.5 * (ac * lx + as_ * ly), 0.5 * (as_ * lx + ac * ly)
    dhx = 0.5 * (torch.sign(c) * -s * lx + torch.sign(s) * c * ly)
    dhy = 0.5 * (torch.sign(s) * c * lx + torch.sign(c) * -s * ly)
    x, y = poses[..., 0], poses[..., 1]
    out = torch.stack([hx - x, x + hx - table.length, hy - y, y + hy - table.depth], -1)
    out = out.clamp(min=0)
    w = 2 * out if power == 2 else (out > 0).to(out.dtype)  # d (out^power) / d out
    gx = -w[..., 0] + w[..., 1]
    gy = -w[..., 2] + w[..., 3]
    gt = (w[..., 0] + w[..., 1]) * dhx + (w[..., 2] + w[..., 3]) * dhy
    energy = (out.pow(2) if power == 2 else out).sum((-1, -2))
    return energy, torch.stack([gx, gy, gt], -1)


def energy_grad(sizes: torch.Tensor, poses: torch.Tensor, pairs: torch.Tensor, table: Table,
                margin: float = 0.0, power: int = 2) -> tuple[torch.Tensor, torch.Tensor]:
    """``(C,)`` physical energy and its gradient ``(C, N, 3)``: the sum of
    ``(penetration + margin)^power`` over ``pairs`` and of overhang^power over every object
    (``power`` 2 is ``energy``; 1 is the refinement's linear penalty)."""
    total, grad = overhang_grad(sizes, poses, table, power)
    if len(pairs):
        cand, pair = near_pairs(sizes, poses, pairs, margin)
        a, b = pairs[pair, 0], pairs[pair, 1]
        pen, ga, gb = penetration_grad(sizes[a], poses[cand, a], sizes[b], poses[cand, b])
        depth = (pen + margin).clamp(min=0)
        w = (2 * depth if power == 2 else (depth > 0).to(depth.dtype))[:, None]
        total = total.index_add(0, cand, depth.pow(power))
        n = poses.shape[1]
        flat = grad.reshape(-1, 3)
        flat.index_add_(0, cand * n + a, w * ga)
        flat.index_add_(0, cand * n + b, w * gb)
    return total, grad
