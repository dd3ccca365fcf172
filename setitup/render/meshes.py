"""Object meshes from render primitives, in plain numpy: the bodies the 3D view draws and the
robot simulation picks up.

Why not trimesh here: importing it (and the SciPy it pulls in) costs about 0.4 s, more than
drawing a whole table, for a handful of boxes, discs and rings. The meshes are small triangle
soups: ``(vertices (V, 3), faces (F, 3))``, built at unit footprint and scaled to the object's
extents, origin at the centre of the footprint on the table, z up. The simulation hands them to
trimesh for exact mass properties, where the import is paid once per episode.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, NonNegativeFloat, PositiveFloat

Mesh = tuple[np.ndarray, np.ndarray]


def box(ex: float, ey: float, ez: float, z0: float = 0.0) -> Mesh:
    """An axis-aligned box of extents ``(ex, ey, ez)`` standing on ``z = z0``."""
    c = np.array([[x, y, z] for z in (0, 1) for y in (-0.5, 0.5) for x in (-0.5, 0.5)], float)
    v = c * [ex, ey, ez] + [0, 0, z0]
    f = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                  [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]])
    return v, f


def _ring(r: float, z: float, sections: int) -> np.ndarray:
    a = np.linspace(0, 2 * math.pi, sections, endpoint=False)
    return np.stack([r * np.cos(a), r * np.sin(a), np.full(sections, z)], -1)


def frustum(r_bottom: float, r_top: float, height: float, z0: float = 0.0,
            sections: int = 32) -> Mesh:
    """A closed cylinder (``r_bottom == r_top``), cone (``r_top == 0``) or frustum."""
    s = sections
    v = np.concatenate([_ring(r_bottom, z0, s), _ring(max(r_top, 1e-6), z0 + height, s),
                        [[0, 0, z0], [0, 0, z0 + height]]])
    i = np.arange(s)
    j = (i + 1) % s
    side = np.concatenate([np.stack([i, j, s + i], -1), np.stack([j, s + j, s + i], -1)])
    bottom = np.stack([np.full(s, 2 * s), j, i], -1)
    top = np.stack([np.full(s, 2 * s + 1), s + i, s + j], -1)
    return v, np.concatenate([side, bottom, top])


def annulus(r_in: float, r_out: float, height: float, z0: float = 0.0,
            sections: int = 32) -> Mesh:
    """A ring wall (a bowl's rim) between radii ``r_in`` and ``r_out``."""
    s = sections
    v = np.concatenate([_ring(r_out, z0, s), _ring(r_out, z0 + height, s),
                        _ring(r_in, z0, s), _ring(r_in, z0 + height, s)])
    i = np.arange(s)
    j = (i + 1) % s
    quads = [(0, 1, False), (2, 3, True), (1, 3, False), (0, 2, True)]  # out, in, top, bottom
    faces = []
    for a, b, flip in quads:
        t1 = np.stack([a * s + i, a * s + j, b * s + i], -1)
        t2 = np.stack([a * s + j, b * s + j, b * s + i], -1)
        t = np.concatenate([t1, t2])
        faces.append(t[:, ::-1] if flip else t)
    return v, np.concatenate(faces)


def ellipsoid(rx: float, ry: float, rz: float, z_centre: float, rings: int = 8,
              sections: int = 16) -> Mesh:
    """A UV ellipsoid (a plant's leaves)."""
    phi = np.linspace(0, math.pi, rings + 1)[1:-1]
    a = np.linspace(0, 2 * math.pi, sections, endpoint=False)
    ring = np.stack([np.outer(np.sin(phi), np.cos(a)), np.outer(np.sin(phi), np.sin(a)),
                     np.repeat(np.cos(phi)[:, None], sections, 1)], -1).reshape(-1, 3)
    v = np.concatenate([[[0, 0, 1]], ring, [[0, 0, -1]]]) * [rx, ry, rz] + [0, 0, z_centre]
    last = len(v) - 1
    faces = []
    for k in range(sections):
        k2 = (k + 1) % sections
        faces.append([0, 1 + k, 1 + k2])
        for r in range(rings - 2):
            a0, a1 = 1 + r * sections + k, 1 + r * sections + k2
            b0, b1 = a0 + sections, a1 + sections
            faces += [[a0, b0, a1], [a1, b0, b1]]
        base = 1 + (rings - 2) * sections
        faces.append([base + k, last, base + k2])
    return v, np.array(faces)


def rotated_x(mesh: Mesh, angle: float) -> Mesh:
    """Turned by ``angle`` about the x axis through the origin."""
    v, f = mesh
    c, s = math.cos(angle), math.sin(angle)
    out = v.copy()
    out[:, 1], out[:, 2] = c * v[:, 1] - s * v[:, 2], s * v[:, 1] + c * v[:, 2]
    return out, f


def concatenate(parts: list[Mesh]) -> Mesh:
    vs, fs, offset = [], [], 0
    for v, f in parts:
        vs.append(v)
        fs.append(f + offset)
        offset += len(v)
    return np.concatenate(vs), np.concatenate(fs)


#: The render primitives setitup draws itself; a family brings more as data
#: (``RenderPrimitive``, ``TaskFamily.render_primitives``).
BUILT_IN = ("box", "cylinder", "bowl", "plate", "flat", "cutlery", "lamp", "plant", "laptop",
            "screen")


class PrimitivePart(BaseModel):
    """One solid of a family's render primitive, at unit footprint (x, y from -0.5 to 0.5)
    and unit height (z from 0 to 1): a ``box`` of ``size`` (x, y, z) centred at ``at`` (x, y)
    standing on ``at`` z, or a ``cylinder`` of radius ``size[0]`` (a cone where ``size[1]``,
    the top radius, differs) and height ``size[2]``."""

    model_config = ConfigDict(extra="forbid")

    shape: Literal["box", "cylinder"]
    size: tuple[PositiveFloat, NonNegativeFloat, PositiveFloat]
    at: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def mesh(self, h: float) -> Mesh:
        x, y, z = self.at
        if self.shape == "box":
            v, f = box(self.size[0], self.size[1], self.size[2] * h, z0=z * h)
        else:
            v, f = frustum(self.size[0], self.size[1], self.size[2] * h, z0=z * h)
        return v + np.array([x, y, 0.0]), f


class RenderPrimitive(BaseModel):
    """A render primitive as data: the solids a family's object is drawn (and simulated) as,
    over its footprint and height."""

    model_config = ConfigDict(extra="forbid")

    parts: list[PrimitivePart] = Field(min_length=1, max_length=32)


def primitive(kind: str, sx: float, sy: float, h: float,
              extra: dict[str, RenderPrimitive] | None = None) -> Mesh:
    """The mesh of a render primitive (``plate``, ``bowl``, ``laptop``, ... ``box``, or one of
    ``extra``: the families' own, ``Registry.render_primitives``) over a footprint ``sx`` x
    ``sy`` (metres) and height ``h``, standing on ``z = 0``. An unknown kind is a box."""
    if kind not in BUILT_IN:
        found = (extra or {}).get(kind)
        if found is not None:
            v, f = concatenate([p.mesh(h) for p in found.parts])
            return v * [sx, sy, 1.0], f
    if kind in ("plate", "cylinder"):
        parts = [frustum(0.5, 0.5, h)]
    elif kind == "bowl":
        parts = [annulus(0.42, 0.5, h), frustum(0.5, 0.5, 0.15 * h)]
    elif kind == "laptop":
        base_h = 0.1 * h + 0.01
        lid = rotated_x(box(1, 0.04, 0.8, z0=-0.4), -0.25)  # tilted back about its centre
        parts = [box(1, 1, base_h), (lid[0] + [0, 0.5, 0.4], lid[1])]
    elif kind == "screen":
        parts = [box(0.2, 0.5, 0.4 * h), box(1, 0.15, 0.6 * h, z0=0.4 * h)]
    elif kind == "lamp":
        parts = [frustum(0.5, 0.5, 0.1 * h), frustum(0.06, 0.06, 0.7 * h, z0=0.1 * h),
                 frustum(0.5, 0.0, 0.3 * h, z0=0.55 * h)]
    elif kind == "plant":
        parts = [frustum(0.5, 0.5, 0.4 * h), ellipsoid(0.5, 0.5, 0.3 * h, 0.7 * h)]
    else:  # box, flat, cutlery
        parts = [box(1, 1, h)]
    v, f = concatenate(parts)
    return v * [sx, sy, 1.0], f


def flat_shaded(mesh: Mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(vertices, indices, normals)`` with one vertex per face corner, so every face gets its
    own normal (crisp box edges in TinyRenderer)."""
    v, f = mesh
    tri = v[f]  # (F, 3, 3)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-12)
    return tri.reshape(-1, 3), np.arange(3 * len(f)), np.repeat(n, 3, 0)
