"""Poses and sizes as network features, normalised to the table.

A pose (x, y, theta) becomes 4 numbers: x and y scaled to [-1, 1] over the table, and theta as
(cos, sin) so the angle has no wrap-around. A size becomes its extents divided by the table's.
"""

from __future__ import annotations

import numpy as np
import torch

POSE_DIM = 4
SHAPE_DIM = 2


def encode_poses(poses: np.ndarray, length: float, depth: float) -> torch.Tensor:
    poses = np.asarray(poses, dtype=np.float64)
    out = np.stack([2 * poses[..., 0] / length - 1, 2 * poses[..., 1] / depth - 1,
                    np.cos(poses[..., 2]), np.sin(poses[..., 2])], -1)
    return torch.as_tensor(out, dtype=torch.float32)


def decode_poses(features: torch.Tensor, length: float, depth: float) -> np.ndarray:
    f = features.detach().double().cpu().numpy()
    x = (f[..., 0] + 1) * length / 2
    y = (f[..., 1] + 1) * depth / 2
    theta = np.arctan2(f[..., 3], f[..., 2])
    return np.stack([x, y, theta], -1)


def encode_sizes(sizes: np.ndarray, length: float, depth: float) -> torch.Tensor:
    sizes = np.asarray(sizes, dtype=np.float64)
    return torch.as_tensor(sizes / np.array([length, depth]), dtype=torch.float32)
