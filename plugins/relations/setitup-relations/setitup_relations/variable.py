"""Variable-arity relations: lines and grids of any number of objects.

Their classifiers are set-based (argument order does not change the truth), but arguments are
listed in reading order: lines left to right or front to back, grids row by row from the front
left. The generators produce that order, so the trained denoisers learn it, and relation
extraction reports it.
"""

from __future__ import annotations

import numpy as np

from setitup.plugin import (
    Arity,
    Frame,
    GeneratedRelation,
    Table,
    as_batch,
    boxes,
    geometry,
    info,
    relu,
    sample_thetas,
    uniform_between,
)

from .base import (
    ALIGN_TOL,
    ANGLE_TOL,
    SPACING_TOL,
)

MAX_OBJECTS = 32


def _masked_range(values: np.ndarray, mask: np.ndarray) -> np.ndarray:
    high = np.where(mask, values, -np.inf).max(1)
    low = np.where(mask, values, np.inf).min(1)
    return np.where(mask.any(1), high - low, 0.0)


def _angle_spread(theta: np.ndarray, mask: np.ndarray) -> np.ndarray:
    first = np.argmax(mask, axis=1)
    ref = np.take_along_axis(theta, first[:, None], 1)
    return _masked_range(geometry.wrap_angle(theta - ref), mask)


def _mask(sizes: np.ndarray, mask: np.ndarray | None) -> np.ndarray:
    return np.ones(sizes.shape[:2], dtype=bool) if mask is None else np.asarray(mask, bool)


def _clusters(values: np.ndarray, mask: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Each row's real values ``(B, n)`` clustered along the line: sorted, a new cluster where
    the gap to the previous value exceeds ``tol``. Labels ``(B, n)`` count from the smallest
    values (0) up (padding gets the last label; it is masked everywhere it is used) and the
    number of clusters ``(B,)``."""
    v = np.where(mask, values, np.inf)
    order = np.argsort(v, axis=1, kind="stable")
    ordered = np.take_along_axis(v, order, 1)
    real = np.take_along_axis(mask, order, 1)
    jumps = (np.diff(ordered, axis=1) > tol) & real[:, 1:]
    ranks = np.concatenate([np.zeros((len(v), 1), int), np.cumsum(jumps, 1)], 1)
    labels = np.empty_like(ranks)
    np.put_along_axis(labels, order, ranks, 1)
    return labels, np.where(mask.any(1), jumps.sum(1) + 1, 0)


def _distinct(keys: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``(B,)`` how many different keys each row's real entries hold."""
    k = np.sort(np.where(mask, keys, np.iinfo(keys.dtype).max), axis=1)
    real = np.sort(~mask, axis=1) == 0  # as many leading True as real entries
    new = np.concatenate([real[:, :1], (np.diff(k, axis=1) != 0) & real[:, 1:]], 1)
    return new.sum(1)


def _cluster_stats(labels: np.ndarray, values: np.ndarray, mask: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Per row and cluster label ``(B, n)``: the spread (max - min) of the cluster's values
    (0 for no cluster) and their mean (NaN for no cluster)."""
    b, n = labels.shape
    flat = (np.arange(b)[:, None] * n + labels)[mask]
    x = values[mask]
    high = np.full(b * n, -np.inf)
    low = np.full(b * n, np.inf)
    np.maximum.at(high, flat, x)
    np.minimum.at(low, flat, x)
    total = np.bincount(flat, x, minlength=b * n)
    count = np.bincount(flat, minlength=b * n)
    some = count > 0
    spread = np.where(some, high - low, 0.0).reshape(b, n)
    means = np.where(some, total / np.maximum(count, 1), np.nan).reshape(b, n)
    return spread, means


def _shrink_to_fit(sizes: np.ndarray, span: np.ndarray, room: float) -> np.ndarray:
    factor = np.minimum(1.0, 0.97 * room / np.maximum(span, 1e-9))
    return sizes * factor[:, None, None]


class Line(GeneratedRelation):
    """aligned_in_horizontal_line (bottoms aligned, equal x pitch) / aligned_in_vertical_line
    (centroid x aligned, equal y pitch)."""

    def __init__(self, direction: str, description: str):
        self.direction = direction
        if direction == "horizontal":
            aligned, order = "bottoms (smallest y of the bounding boxes)", "x"
        else:
            aligned, order = "centroid x coordinates", "y"
        self.info = info(
            f"aligned_in_{direction}_line",
            Arity.variable(3, MAX_OBJECTS),
            description,
            f"At least 3 objects. Their {aligned} span at most ALIGN_TOL = {ALIGN_TOL}; their "
            f"orientations span at most ANGLE_TOL = {ANGLE_TOL} rad; sorted by centroid "
            f"{order}, the pitches between neighbouring centroids differ by at most "
            f"SPACING_TOL = {SPACING_TOL} (equal spacing). Arguments are listed in reading "
            f"order (increasing {order})." + (" (The paper's table says 'centroid y' here; a "
                                                "vertical line means equal x.)"
                                                if direction == "vertical" else ""),
            {"ALIGN_TOL": ALIGN_TOL, "ANGLE_TOL": ANGLE_TOL, "SPACING_TOL": SPACING_TOL},
            symmetric=True,
            kind="aesthetic",
            argument_names=["obj_1", "...", "obj_n"],
        )

    def _keys(self, b: dict[str, np.ndarray], f: Frame):
        if self.direction == "horizontal":
            return b["ymin"], f.sy, b["cx"], f.sx
        return b["cx"], f.sx, b["cy"], f.sy

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        mask = _mask(sizes, mask)
        f = Frame.of(table)
        b = boxes(sizes, poses)
        align, align_scale, along, pitch_scale = self._keys(b, f)
        v = relu(_masked_range(align, mask) - ALIGN_TOL * align_scale)
        v = v + relu(_angle_spread(b["theta"], mask) - ANGLE_TOL)
        ordered = np.sort(np.where(mask, along, np.inf), axis=1)
        with np.errstate(invalid="ignore"):  # inf - inf between padding slots
            pitches = np.diff(ordered, axis=1)
        valid = np.arange(pitches.shape[1])[None, :] < (mask.sum(1) - 1)[:, None]
        return v + relu(_masked_range(pitches, valid) - SPACING_TOL * pitch_scale)

    def propose(self, rng, sizes, frame):
        m, k = sizes.shape[:2]
        theta = sample_thetas(rng, (m, 1)) + rng.uniform(-0.4, 0.4, (m, k)) * ANGLE_TOL
        horizontal = self.direction == "horizontal"
        room_along = frame.length if horizontal else frame.depth
        room_across = frame.depth if horizontal else frame.length
        s_along, s_across = (frame.sx, frame.sy) if horizontal else (frame.sy, frame.sx)
        gap = 0.05 * s_along  # wider than the jitter below, so neighbours never touch
        half = geometry.half_extents(sizes, theta)
        h_along = half[..., 0] if horizontal else half[..., 1]
        need = (h_along[:, :-1] + h_along[:, 1:]).max(1) * (k - 1) + h_along[:, 0] + h_along[:, -1]
        sizes = _shrink_to_fit(sizes, need, room_along - (k - 1) * gap)
        half = geometry.half_extents(sizes, theta)
        h_along, h_across = (half[..., 0], half[..., 1]) if horizontal else (
            half[..., 1], half[..., 0])
        p_min = (h_along[:, :-1] + h_along[:, 1:]).max(1) + gap
        span = (k - 1) * p_min + h_along[:, 0] + h_along[:, -1]
        slack = (room_along - span) / (k - 1)
        pitch = p_min + rng.uniform(size=m) * np.clip(slack, 0, 0.4 * s_along)
        start = uniform_between(rng, h_along[:, 0],
                                room_along - h_along[:, -1] - (k - 1) * pitch)
        jitter = rng.uniform(-0.15, 0.15, (m, k)) * SPACING_TOL * s_along
        along = start[:, None] + np.arange(k)[None, :] * pitch[:, None] + jitter
        align_jitter = rng.uniform(-0.4, 0.4, (m, k)) * ALIGN_TOL * s_across
        if horizontal:  # bottoms on one line y0
            width = (2 * h_across).max(1)
            base = uniform_between(rng, np.full(m, 0.05), room_across - width - 0.05)
            across = base[:, None] + h_across + align_jitter
        else:  # centroids on one line x0
            reach = h_across.max(1)
            base = uniform_between(rng, reach + 0.05, room_across - reach - 0.05)
            across = base[:, None] + align_jitter
        x, y = (along, across) if horizontal else (across, along)
        return sizes, np.stack([x, y, theta], -1)

    def candidate_sets(self, sizes: np.ndarray, poses: np.ndarray, table: Table):
        """Maximal equally spaced runs: from each aligned pair, extend by the same pitch."""
        f = Frame.of(table)
        b = boxes(sizes[None], poses[None])
        b = {k: v[0] for k, v in b.items()}
        align, align_scale, along, pitch_scale = self._keys(b, f)
        n = len(sizes)
        tol_align, tol_pitch = ALIGN_TOL * align_scale, SPACING_TOL * pitch_scale
        theta = b["theta"]
        ok_pair = (np.abs(align[:, None] - align[None, :]) <= tol_align) & (
            np.abs(geometry.wrap_angle(theta[:, None] - theta[None, :])) <= ANGLE_TOL
        )
        found: list[tuple[int, ...]] = []
        for a in range(n):
            for c in np.flatnonzero(ok_pair[a] & (along > along[a])):
                pitch = along[c] - along[a]
                run = [a, int(c)]
                while True:
                    want = along[run[-1]] + pitch
                    member = np.all(ok_pair[run], axis=0)
                    dist = np.where(member, np.abs(along - want), np.inf)
                    nxt = int(np.argmin(dist))
                    if not np.isfinite(dist[nxt]) or dist[nxt] > tol_pitch / 2 or nxt in run:
                        break
                    run.append(nxt)
                if len(run) >= 3:
                    found.append(tuple(run))
        return found


class RegularGrid(GeneratedRelation):
    def __init__(self, description: str):
        self.info = info(
            "regular_grid",
            Arity.variable(4, MAX_OBJECTS),
            description,
            f"Centroids cluster into rows (by y) and columns (by x), a new row or column "
            f"starting where the sorted coordinates jump by more than ALIGN_TOL = {ALIGN_TOL}. "
            f"The grid is full: at least 2 rows and 2 columns, rows x columns = number of "
            f"objects, one object per cell. Each row's centroid y (each column's x) spans at "
            f"most ALIGN_TOL; the pitches between neighbouring rows (columns) differ by at most "
            f"SPACING_TOL = {SPACING_TOL}; orientations span at most ANGLE_TOL = {ANGLE_TOL} rad. "
            "Arguments are listed row by row from the front left.",
            {"ALIGN_TOL": ALIGN_TOL, "ANGLE_TOL": ANGLE_TOL, "SPACING_TOL": SPACING_TOL},
            symmetric=True,
            kind="aesthetic",
            argument_names=["obj_1", "...", "obj_n"],
        )

    def violation(self, sizes, poses, table: Table, mask=None) -> np.ndarray:
        sizes, poses = as_batch(sizes, poses)
        mask = _mask(sizes, mask)
        f = Frame.of(table)
        n = mask.sum(1)
        rows, n_rows = _clusters(poses[..., 1], mask, ALIGN_TOL * f.sy)
        cols, n_cols = _clusters(poses[..., 0], mask, ALIGN_TOL * f.sx)
        width = mask.shape[1]
        cells = _distinct(rows * width + cols, mask)
        full = (n_rows >= 2) & (n_cols >= 2) & (n_rows * n_cols == n) & (cells == n)
        v = np.where(full, 0.0, 1.0 + np.abs(n_rows * n_cols - n) / np.maximum(n, 1))
        for labels, count, coord, tol, pitch_tol in (
                (rows, n_rows, poses[..., 1], ALIGN_TOL * f.sy, SPACING_TOL * f.sy),
                (cols, n_cols, poses[..., 0], ALIGN_TOL * f.sx, SPACING_TOL * f.sx)):
            spread, means = _cluster_stats(labels, coord, mask)
            v += np.maximum(spread - tol, 0.0).sum(1)
            pitch = np.diff(means, axis=1)  # NaN past the last cluster
            uneven = _masked_range(pitch, np.isfinite(pitch))
            v += np.where(count >= 3, np.maximum(uneven - pitch_tol, 0.0), 0.0)
        return v + np.maximum(_angle_spread(poses[..., 2], mask) - ANGLE_TOL, 0.0)

    def _draw_counts(self, rng, n, low, high):
        shapes = [(r, c) for r in range(2, high // 2 + 1) for c in range(2, high // 2 + 1)
                  if r * c <= high]
        picks = rng.integers(0, len(shapes), size=n)
        return np.array([shapes[i][0] * shapes[i][1] for i in picks])

    def _grid_shape(self, rng, k: int) -> tuple[int, int]:
        shapes = [(r, k // r) for r in range(2, k // 2 + 1) if k % r == 0 and k // r >= 2]
        if not shapes:
            raise ValueError(f"regular_grid cannot make a full grid of {k} objects")
        return shapes[int(rng.integers(0, len(shapes)))]

    def propose(self, rng, sizes, frame):
        m, k = sizes.shape[:2]
        n_rows, n_cols = self._grid_shape(rng, k)
        sizes = sizes.copy()
        same = rng.uniform(size=m) < 0.6  # grids are mostly of one kind of thing
        sizes[same] = sizes[same, :1]
        theta = sample_thetas(rng, (m, 1)) + rng.uniform(-0.4, 0.4, (m, k)) * ANGLE_TOL
        half = geometry.half_extents(sizes, theta)
        gap = 0.05
        fx = (frame.length - (n_cols - 1) * gap) / (n_cols * (2 * half[..., 0]).max(1))
        fy = (frame.depth - (n_rows - 1) * gap) / (n_rows * (2 * half[..., 1]).max(1))
        sizes = sizes * np.minimum(1.0, 0.97 * np.minimum(fx, fy))[:, None, None]
        half = geometry.half_extents(sizes, theta)
        px_min = np.maximum((2 * half[..., 0]).max(1) + gap, 1.5 * ALIGN_TOL * frame.sx)
        py_min = np.maximum((2 * half[..., 1]).max(1) + gap, 1.5 * ALIGN_TOL * frame.sy)
        span_x = (n_cols - 1) * px_min + (2 * half[..., 0]).max(1)
        span_y = (n_rows - 1) * py_min + (2 * half[..., 1]).max(1)
        hx, hy = half[..., 0].max(1), half[..., 1].max(1)
        slack_x = (frame.length - span_x) / max(n_cols - 1, 1)
        slack_y = (frame.depth - span_y) / max(n_rows - 1, 1)
        px = px_min + rng.uniform(size=m) * np.clip(slack_x, 0, 0.3 * frame.sx)
        py = py_min + rng.uniform(size=m) * np.clip(slack_y, 0, 0.3 * frame.sy)
        x0 = uniform_between(rng, hx, frame.length - hx - (n_cols - 1) * px)
        y0 = uniform_between(rng, hy, frame.depth - hy - (n_rows - 1) * py)
        r_idx, c_idx = np.divmod(np.arange(k), n_cols)
        jx = rng.uniform(-0.15, 0.15, (m, k)) * ALIGN_TOL * frame.sx
        jy = rng.uniform(-0.15, 0.15, (m, k)) * ALIGN_TOL * frame.sy
        x = x0[:, None] + c_idx[None, :] * px[:, None] + jx
        y = y0[:, None] + r_idx[None, :] * py[:, None] + jy
        return sizes, np.stack([x, y, theta], -1)

    def candidate_sets(self, sizes: np.ndarray, poses: np.ndarray, table: Table):
        """Full rectangles of lattice points a + i*u + j*v, from each anchor a, row neighbour
        (u = b - a) and column neighbour (v = c - a)."""
        f = Frame.of(table)
        c = poses[:, :2]
        n = len(c)
        tol = np.array([ALIGN_TOL * f.sx, ALIGN_TOL * f.sy])
        same_row = np.abs(c[:, None, 1] - c[None, :, 1]) <= tol[1]
        same_col = np.abs(c[:, None, 0] - c[None, :, 0]) <= tol[0]
        found: set[tuple[int, ...]] = set()

        def occupant(point: np.ndarray) -> int | None:
            d = np.abs(c - point) <= tol / 2
            hit = np.flatnonzero(d.all(1))
            return int(hit[0]) if len(hit) == 1 else None

        for a in range(n):
            rights = np.flatnonzero(same_row[a] & (c[:, 0] > c[a, 0] + tol[0]))
            ups = np.flatnonzero(same_col[a] & (c[:, 1] > c[a, 1] + tol[1]))
            for b in rights:
                for u in ups:
                    du, dv = c[b] - c[a], c[u] - c[a]
                    cells: dict[tuple[int, int], int] = {}
                    for j in range(n):
                        for i in range(n):
                            o = occupant(c[a] + i * du + j * dv)
                            if o is None:
                                break
                            cells[(i, j)] = o
                        if (1, j) not in cells:
                            break
                    width = 0
                    while (width, 0) in cells:
                        width += 1
                    for w in range(2, width + 1):
                        height = 0
                        while all((i, height) in cells for i in range(w)):
                            height += 1
                        if height >= 2:
                            members = tuple(cells[(i, j)] for j in range(height) for i in range(w))
                            if len(set(members)) == len(members):
                                found.add(members)
        return sorted(found)


def relations() -> list[GeneratedRelation]:
    return [
        Line("horizontal", "Objects aligned horizontally with equal spacing."),
        Line("vertical", "Objects aligned vertically with equal spacing."),
        RegularGrid("Arranged in a grid or matrix pattern."),
    ]

