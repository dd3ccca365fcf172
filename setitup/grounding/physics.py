"""Physical feasibility as penalties with closed-form gradients: no overlaps, everything on
the table.

The SetItUp system had no collision factor; here every pair of objects that no ground relation
lets overlap gets one, and every object an on-table one. Both are exact rotated-box geometry
(separating-axis penetration depth, bounding-box overhang), so their gradients push boxes apart
along the axis of least penetration and back onto the table.

Numpy, like ``setitup.geometry``: sampling and refinement take the gradient at every step on a
few hundred box pairs, where each torch call's overhead cost about twice the arithmetic (the
sampler hands its denoised estimate over as an array, zero-copy on the CPU).
"""

from __future__ import annotations

import numpy as np

from setitup.models import Table


def _columns(columns: list[np.ndarray]) -> np.ndarray:
    """``np.stack(columns, -1)`` for arrays of one shape, written into one new array: at the
    few hundred elements physics works on, ``np.stack``'s own Python cost was a tenth of the
    energy's time."""
    out = np.empty((*np.shape(columns[0]), len(columns)), np.result_type(*columns))
    for i, col in enumerate(columns):
        out[..., i] = col
    return out


def near_pairs(sizes: np.ndarray, poses: np.ndarray, pairs: np.ndarray, margin: float
               ) -> tuple[np.ndarray, np.ndarray]:
    """Broad phase: ``(candidate, pair)`` indices of the pairs that may overlap within
    ``margin``; all others have ``penetration + margin <= 0`` and add nothing.

    Why the bound holds: positive ``penetration + margin`` needs overlap beyond ``-margin`` on
    both of box a's axes, i.e. ``|d . a_i| < half side a_i + diag_b / 2 + margin``, and then
    ``|d| < diag_a / 2 + sqrt(2) (diag_b / 2 + margin)``; the test uses the symmetric, looser
    ``sqrt(2) (diag_a / 2 + diag_b / 2 + margin)``. Most pairs of a layout are far apart, so
    the exact penetration (and its gradient) is computed for a few of them only.
    """
    diag = np.sqrt((sizes * sizes).sum(-1)) / 2
    reach = 1.4143 * (diag[pairs[:, 0]] + diag[pairs[:, 1]] + max(margin, 0.0))
    d = poses[:, pairs[:, 0], :2] - poses[:, pairs[:, 1], :2]
    near = (d * d).sum(-1) < reach * reach
    return np.nonzero(near)


def _near_penetrations(sizes: np.ndarray, poses: np.ndarray, pairs: np.ndarray, margin: float):
    """The pairs the broad phase keeps: their candidate and objects ``(M,)`` each, and
    ``max(penetration + margin, 0)`` with the penetration's gradients (``penetration_grad``)."""
    cand, pair = near_pairs(sizes, poses, pairs, margin)
    a, b = pairs[pair, 0], pairs[pair, 1]
    pen, ga, gb = penetration_grad(sizes[a], poses[cand, a], sizes[b], poses[cand, b])
    return cand, a, b, np.maximum(pen + margin, 0.0), ga, gb


def pair_penetration(sizes: np.ndarray, poses: np.ndarray, pairs: np.ndarray,
                     margin: float) -> tuple[np.ndarray, np.ndarray]:
    """``max(penetration + margin, 0)`` of the pairs the broad phase keeps, and the candidate
    each belongs to (for summing per candidate)."""
    cand, _, _, depth, _, _ = _near_penetrations(sizes, poses, pairs, margin)
    return depth, cand


def energy(sizes: np.ndarray, poses: np.ndarray, pairs: np.ndarray, table: Table,
           margin: float = 0.0, power: int = 2) -> np.ndarray:
    """``(C,)`` the sum of ``(penetration + margin)^power`` over ``pairs (P, 2)`` and of
    overhang^power of every object, for candidate layouts ``poses (C, N, 3)`` of boxes
    ``sizes (N, 2)`` (``power`` 2 for sampling; 1 is the refinement's linear penalty)."""
    return energy_grad(sizes, poses, pairs, table, margin, power)[0]


def penetration_grad(size_a: np.ndarray, pose_a: np.ndarray, size_b: np.ndarray,
                     pose_b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Separating-axis penetration depth of box pairs ``(M,)`` (``> 0``: overlapping; the
    depth of ``geometry.separation``) with its gradients ``(M, 3)`` with respect to
    ``pose_a`` and ``pose_b`` (the subgradient of the axis of least overlap).

    Written out in 2D components: with ``C = cos(tb - ta)``, ``S = sin(tb - ta)`` box b's
    half-extent along a's axes is ``(|C| Lb + |S| Wb) / 2`` and ``(|S| Lb + |C| Wb) / 2``, and
    symmetrically; ``q`` is the centre offset ``d = pb - pa`` projected on each axis.
    """
    ca, sa = np.cos(pose_a[:, 2]), np.sin(pose_a[:, 2])
    cb, sb = np.cos(pose_b[:, 2]), np.sin(pose_b[:, 2])
    la, wa, lb, wb = size_a[:, 0], size_a[:, 1], size_b[:, 0], size_b[:, 1]
    dx, dy = pose_b[:, 0] - pose_a[:, 0], pose_b[:, 1] - pose_a[:, 1]
    c, s = ca * cb + sa * sb, sb * ca - cb * sa
    ac, as_, gc, gs = np.abs(c), np.abs(s), np.sign(c), np.sign(s)
    # Axes a1, a2, b1, b2 (unit vectors) and the offset's projections on them.
    ux = _columns([ca, -sa, cb, -sb])
    uy = _columns([sa, ca, sb, cb])
    q = ux * dx[:, None] + uy * dy[:, None]  # (M, 4)
    gq = np.sign(q)
    ra = _columns([la / 2, wa / 2, (ac * la + as_ * wa) / 2, (as_ * la + ac * wa) / 2])
    rb = _columns([(ac * lb + as_ * wb) / 2, (as_ * lb + ac * wb) / 2, lb / 2, wb / 2])
    overlap = ra + rb - np.abs(q)
    # d|C|/dta = gc S, d|S|/dta = -gs C (and the negatives for tb).
    turn_b = _columns([gc * s * lb - gs * c * wb, -gs * c * lb + gc * s * wb]) / 2
    turn_a = _columns([gc * s * la - gs * c * wa, -gs * c * la + gc * s * wa]) / 2
    zero = np.zeros_like(c)
    # The axes of a turn with ta: q_a1' = q_a2, q_a2' = -q_a1; likewise for b with tb.
    turn = np.concatenate([turn_b, turn_a], -1)
    dta = turn - gq * _columns([q[:, 1], -q[:, 0], zero, zero])
    dtb = -turn - gq * _columns([zero, zero, q[:, 3], -q[:, 2]])
    row, j = np.arange(len(overlap)), overlap.argmin(-1)
    pen = overlap[row, j]
    sx = (gq * ux)[row, j]  # d|q| / d pb
    sy = (gq * uy)[row, j]
    grad_a = _columns([sx, sy, dta[row, j]])
    grad_b = _columns([-sx, -sy, dtb[row, j]])
    return pen, grad_a, grad_b


def overhang_grad(sizes: np.ndarray, poses: np.ndarray, table: Table, power: int
                  ) -> tuple[np.ndarray, np.ndarray]:
    """``(C,)`` summed overhang to the ``power`` (1 or 2) and its gradient ``(C, N, 3)``."""
    c, s = np.cos(poses[..., 2]), np.sin(poses[..., 2])
    ac, as_ = np.abs(c), np.abs(s)
    lx, ly = sizes[..., 0], sizes[..., 1]
    hx, hy = 0.5 * (ac * lx + as_ * ly), 0.5 * (as_ * lx + ac * ly)
    dhx = 0.5 * (np.sign(c) * -s * lx + np.sign(s) * c * ly)
    dhy = 0.5 * (np.sign(s) * c * lx + np.sign(c) * -s * ly)
    x, y = poses[..., 0], poses[..., 1]
    out = _columns([hx - x, x + hx - table.length, hy - y, y + hy - table.depth])
    out = np.maximum(out, 0.0)
    w = 2 * out if power == 2 else (out > 0).astype(out.dtype)  # d (out^power) / d out
    gx = -w[..., 0] + w[..., 1]
    gy = -w[..., 2] + w[..., 3]
    gt = (w[..., 0] + w[..., 1]) * dhx + (w[..., 2] + w[..., 3]) * dhy
    total = (out * out if power == 2 else out).sum((-1, -2))
    return total, _columns([gx, gy, gt])


def energy_grad(sizes: np.ndarray, poses: np.ndarray, pairs: np.ndarray, table: Table,
                margin: float = 0.0, power: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """``(C,)`` physical energy (``energy``) and its gradient ``(C, N, 3)``."""
    total, grad = overhang_grad(sizes, poses, table, power)
    if len(pairs):
        cand, a, b, depth, ga, gb = _near_penetrations(sizes, poses, pairs, margin)
        w = (2 * depth if power == 2 else (depth > 0).astype(depth.dtype))[:, None]
        total = total + np.bincount(cand, depth ** power, minlength=len(total))
        n = poses.shape[1]
        flat = grad.reshape(-1, 3)
        np.add.at(flat, cand * n + a, w * ga)
        np.add.at(flat, cand * n + b, w * gb)
    return total, grad
