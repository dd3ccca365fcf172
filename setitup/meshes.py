"""Objects given by mesh files: footprint, height and the transform into the object's frame.

The planner works on footprint rectangles (``SceneObject.size``, table units); a user with a
mesh of their mug should not have to measure it. This module reads the mesh (OBJ, STL, PLY,
GLB/glTF through trimesh; a glTF scene is concatenated into one mesh), puts it at rest on the
table, and takes as footprint the minimum-area rectangle of its convex hull projected on the
table, as height its vertical extent. The transform it records (``ObjectMesh.transform``)
lets the 3D render, the robot simulation and the exporters put the mesh back exactly over the
rectangle the planner placed.

The transform, ``object point = transform @ [scale * file point, 1]`` (rigid, metres):

1. the up axis is turned onto +z (``up``: ``z`` leaves the mesh as it is);
2. ``resting="stable"``: the most probable stable pose trimesh finds
   (``trimesh.poses.compute_stable_poses``), with its arbitrary turn about z taken out so the
   mesh's own x axis (or, where that points up, its y axis) stays along x;
   ``resting="up"``: none, the mesh stands as step 1 left it;
3. a turn about z by at most 45 degrees, to the side of the minimum rectangle nearest the
   mesh's x axis: a mesh modelled in a catalog's orientation (a fork along y) keeps it, so
   ``size[0]`` is the rectangle's extent along that side, ``size[1]`` the other;
4. a translation putting the rectangle's centre at the origin and the lowest point at z = 0.

trimesh (the ``render`` extra) is imported only here, when a mesh is given.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from setitup.errors import InvalidInputError, SetItUpError
from setitup.models import ObjectMesh, SceneObject, Table
from setitup.robot import SCALE

#: The suffixes read as meshes (case-insensitive).
MESH_SUFFIXES = (".obj", ".stl", ".ply", ".glb", ".gltf")
#: How far a size given beside a mesh may differ from the mesh's before it is refused
#: (table units: 1 mm).
SIZE_TOLERANCE = 0.001 / SCALE

_UP = {  # the rotation turning each up axis onto +z
    "z": np.eye(3),
    "-z": np.diag([1.0, -1.0, -1.0]),  # half a turn about x
    "y": np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]]),  # a quarter turn about x
    "-y": np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]),
    "x": np.array([[0.0, 0, -1], [0, 1, 0], [1, 0, 0]]),  # a quarter turn about y
    "-x": np.array([[0.0, 0, 1], [0, 1, 0], [-1, 0, 0]]),
}


def is_mesh_file(text: str) -> bool:
    """Whether ``text`` names a mesh file by its suffix (``mug.OBJ``, ``meshes/a.glb``)."""
    return text.strip().lower().endswith(MESH_SUFFIXES)


def _trimesh():
    try:
        import trimesh
    except ImportError:
        raise SetItUpError("objects from mesh files need trimesh: pip install "
                           "'setitup[render]'") from None
    return trimesh


def _resolve(file: str | Path, base_dir: str | Path | None) -> Path:
    path = Path(file).expanduser()
    if not path.is_absolute():
        path = Path(base_dir or ".") / path
    return path.resolve()


@lru_cache(maxsize=64)
def _load(path: str, mtime_ns: int, size: int, name: str):
    """The mesh of ``path`` as one trimesh (a glTF scene's meshes concatenated with their
    node transforms), vertices merged by position; cached by the file's time and size."""
    trimesh = _trimesh()
    where = f"object {name!r}: mesh {path}"
    try:
        mesh = trimesh.load(path, force="mesh", process=True)
    except Exception as exc:  # trimesh raises anything from ValueError to KeyError
        detail = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise InvalidInputError(f"{where}: cannot be read as a mesh ({detail[:120]})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise InvalidInputError(f"{where}: has no triangles (empty, or not a mesh file)")
    mesh = mesh.copy()
    mesh.merge_vertices(merge_tex=True, merge_norm=True)  # texture seams are not holes
    return mesh


def load_mesh(path: Path, name: str):
    """A user's mesh file as one trimesh; missing, unreadable or empty is one line naming
    the object and the file."""
    where = f"object {name!r}: mesh {path}"
    if not path.is_file():
        raise InvalidInputError(f"{where}: no such file")
    if not is_mesh_file(path.name):
        raise InvalidInputError(f"{where}: not a mesh file (give one of "
                                f"{', '.join(MESH_SUFFIXES)})")
    stat = path.stat()
    return _load(str(path), stat.st_mtime_ns, stat.st_size, name)


def min_area_rectangle(points: np.ndarray) -> tuple[float, tuple[float, float],
                                                     tuple[float, float]]:
    """The minimum-area rectangle around 2D ``points``: ``(angle, centre, (a, b))``, ``a``
    its extent along the direction ``angle`` (radians, in (-pi/4, pi/4]) and ``b`` across.

    Rotating calipers: the minimum rectangle has a side along an edge of the convex hull,
    so every hull edge's direction is tried. Ties (a cylinder's polygon has many) go to the
    smallest turn (areas within a millionth: files hold float32), so a symmetric mesh keeps
    its own axes."""
    from scipy.spatial import ConvexHull

    hull = points[ConvexHull(points).vertices]
    edges = np.roll(hull, -1, axis=0) - hull
    angles = np.mod(np.arctan2(edges[:, 1], edges[:, 0]), math.pi / 2)  # one per side pair
    angles = np.where(angles > math.pi / 4, angles - math.pi / 2, angles)  # (-pi/4, pi/4]
    found = []
    for a in np.unique(np.round(angles, 12)):
        c, s = math.cos(a), math.sin(a)
        u, v = hull @ np.array([c, s]), hull @ np.array([-s, c])
        found.append((float(np.ptp(u) * np.ptp(v)), abs(float(a)), float(a), u, v))
    least = min(f[0] for f in found)
    _, _, a, u, v = min((f for f in found if f[0] <= least * (1 + 1e-6)),
                        key=lambda f: f[1])
    mid_u, mid_v = (u.max() + u.min()) / 2, (v.max() + v.min()) / 2
    c, s = math.cos(a), math.sin(a)
    centre = (c * mid_u - s * mid_v, s * mid_u + c * mid_v)
    return a, (float(centre[0]), float(centre[1])), (float(np.ptp(u)), float(np.ptp(v)))


def _rz(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _stable_rotation(mesh, name: str, path: Path) -> np.ndarray:
    """The rotation of the most probable stable pose, its turn about z taken out."""
    trimesh = _trimesh()
    if not mesh.is_watertight:
        raise InvalidInputError(
            f"object {name!r}: mesh {path} is not watertight, so its stable pose (which needs "
            "its centre of mass) cannot be found; give resting up to stand it on its up axis "
            "(name:FILE@z on the command line, \"resting\": \"up\" in a scene file)")
    transforms, _ = trimesh.poses.compute_stable_poses(mesh)
    if len(transforms) == 0:
        raise InvalidInputError(f"object {name!r}: mesh {path}: no stable pose found; give "
                                "resting up")
    rot = np.asarray(transforms[0])[:3, :3]
    x_axis = rot[:, 0]
    if math.hypot(x_axis[0], x_axis[1]) > 0.1:
        yaw = math.atan2(x_axis[1], x_axis[0])
    else:  # the mesh's x points (nearly) up: keep its y along y instead
        yaw = math.atan2(rot[1, 1], rot[0, 1]) - math.pi / 2
    return _rz(-yaw) @ rot


def analyse(mesh, name: str, path: Path, scale: float, up: str, resting: str
            ) -> tuple[np.ndarray, tuple[float, float], float]:
    """``(transform, (a, b), height)`` of a loaded mesh, in metres (module docstring)."""
    vertices = np.asarray(mesh.vertices, float)
    spread = np.linalg.svd(vertices - vertices.mean(0), compute_uv=False)
    if len(vertices) < 4 or spread[-1] <= 1e-9 * spread[0]:  # before qhull fails on it
        raise InvalidInputError(f"object {name!r}: mesh {path} has no extent in some "
                                "direction (a flat or degenerate mesh)")
    rot = _UP[up]
    if resting == "stable":
        turned = mesh.copy()
        turned.apply_scale(scale)
        turned.vertices = turned.vertices @ rot.T
        rot = _stable_rotation(turned, name, path) @ rot
    try:
        points = mesh.convex_hull.vertices * scale @ rot.T
        angle, centre, extents = min_area_rectangle(points[:, :2])
    except Exception:  # a flat or degenerate hull: qhull cannot build it
        raise InvalidInputError(f"object {name!r}: mesh {path} has no extent in some "
                                "direction (a flat or degenerate mesh)") from None
    height = float(np.ptp(points[:, 2]))
    if min(*extents, height) <= 1e-6:
        raise InvalidInputError(f"object {name!r}: mesh {path} has no extent in some "
                                "direction (a flat or degenerate mesh)")
    turn = _rz(-angle)
    transform = np.eye(4)
    transform[:3, :3] = turn @ rot
    shift = turn @ np.array([centre[0], centre[1], 0.0])
    transform[:3, 3] = [-shift[0], -shift[1], -float(points[:, 2].min())]
    return transform, extents, height


def object_from_mesh(name: str, file: str | Path, *, scale: float = 1.0, up: str = "z",
                     resting: str = "stable", base_dir: str | Path | None = None,
                     table: Table | None = None, **fields: Any) -> SceneObject:
    """A ``SceneObject`` from a mesh file: size and height (table units) from its footprint,
    its ``mesh`` with the file made absolute (a layout read from anywhere still finds it) and
    the transform filled in. ``fields`` (category, render, pose) go to the object as given.
    A relative ``file`` is relative to ``base_dir`` (default: the working directory)."""
    path = _resolve(file, base_dir)
    spec = _checked(ObjectMesh, {"file": str(path), "scale": scale, "up": up,
                                 "resting": resting}, f"object {name!r}: mesh {path}")
    mesh = load_mesh(path, name)
    transform, (a, b), height = analyse(mesh, name, path, spec.scale, spec.up, spec.resting)
    size = (a / SCALE, b / SCALE)
    if table is not None and not ((size[0] <= table.length and size[1] <= table.depth)
                                  or (size[1] <= table.length and size[0] <= table.depth)):
        raise InvalidInputError(
            f"object {name!r}: mesh {path} has a {a:.3f} x {b:.3f} m footprint "
            f"({size[0]:.2f} x {size[1]:.2f} table units), larger than the "
            f"{table.length:g} x {table.depth:g} table ({table.length * SCALE:.2f} x "
            f"{table.depth * SCALE:.2f} m); is its scale right (metres per mesh unit, "
            f"{spec.scale:g} now)?")
    matrix = [[round(float(x), 12) + 0.0 for x in row] for row in transform]
    spec = spec.model_copy(update={"transform": matrix})
    return _checked(SceneObject, {"name": name, **fields, "size": size,
                                  "height": height / SCALE, "mesh": spec.model_dump()},
                    f"object {name!r}")


def _checked(model, data: dict, source: str):
    """``model`` of ``data``, a validation error one line naming ``source`` (not
    ``setitup.io.validate``: ``io`` reads scene files through this module)."""
    from pydantic import ValidationError

    try:
        return model.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        field = ".".join(str(p) for p in first["loc"])
        message = first["msg"].removeprefix("Value error, ")
        raise InvalidInputError(f"{source}: {field}: {message} (got {first.get('input')!r})"
                                ) from None


def scene_data(data: Any, base_dir: str | Path, source: str) -> Any:
    """A scene file's data with its mesh objects resolved, before it is validated.

    An object may give ``"mesh": "FILE"`` or ``"mesh": {"file", "scale", "up", "resting"}``,
    relative to the scene file's folder (``base_dir``): its size and height come from the
    mesh. A size or height given beside it must agree with the mesh's within 1 mm, or the
    object is refused (two sources of one number). A mesh that already has its
    ``transform`` (a layout ``setitup arrange`` wrote) is taken as it is, its file made
    absolute."""
    if not isinstance(data, dict) or not isinstance(data.get("objects"), list):
        return data
    table = None
    if isinstance(data.get("table"), dict):
        from pydantic import ValidationError

        try:
            table = Table.model_validate(data["table"])
        except ValidationError:
            table = None  # the scene's own validation says what is wrong with it
    elif data.get("table") is None:
        table = Table()
    objects = []
    for i, item in enumerate(data["objects"]):
        if not isinstance(item, dict) or item.get("mesh") is None:
            objects.append(item)
            continue
        objects.append(_scene_object(item, i, Path(base_dir), source, table))
    return {**data, "objects": objects}


def _scene_object(item: dict, i: int, base_dir: Path, source: str,
                  table: Table | None) -> dict:
    where = f"{source}: objects[{i}]"
    name = item.get("name")
    mesh = item["mesh"]
    if isinstance(mesh, str):
        mesh = {"file": mesh}
    if not isinstance(mesh, dict) or not isinstance(mesh.get("file"), str) or not mesh["file"]:
        raise InvalidInputError(f"{where}.mesh: a mesh is \"FILE\" or {{\"file\": FILE, "
                                "\"scale\": ..., \"up\": ..., \"resting\": ...}")
    if not isinstance(name, str):
        return item  # the scene's validation names the missing name
    if mesh.get("transform") is not None and "size" in item:
        return {**item, "mesh": {**mesh, "file": str(_resolve(mesh["file"], base_dir))}}
    unknown = set(mesh) - {"file", "scale", "up", "resting", "transform"}
    if unknown:
        raise InvalidInputError(f"{where}.mesh: unknown field(s) {', '.join(sorted(unknown))} "
                                "(file, scale, up, resting)")
    fields = {k: item[k] for k in ("category", "render", "pose") if k in item}
    obj = object_from_mesh(name, mesh["file"], scale=mesh.get("scale", 1.0),
                           up=mesh.get("up", "z"), resting=mesh.get("resting", "stable"),
                           base_dir=base_dir, table=table, **fields)
    given = item.get("size")
    if given is not None:
        ok = (isinstance(given, list | tuple) and len(given) == 2
              and all(isinstance(v, int | float) for v in given)
              and max(abs(given[0] - obj.size[0]), abs(given[1] - obj.size[1]))
              <= SIZE_TOLERANCE)
        if not ok:
            raise InvalidInputError(
                f"{where} ({name!r}): size {given} contradicts its mesh's footprint "
                f"[{obj.size[0]:.4f}, {obj.size[1]:.4f}] (table units); leave size out, "
                "the mesh gives it")
    height = item.get("height")
    if height is not None and (not isinstance(height, int | float)
                               or abs(height - obj.height) > SIZE_TOLERANCE):
        raise InvalidInputError(
            f"{where} ({name!r}): height {height} contradicts its mesh's height "
            f"{obj.height:.4f} (table units); leave height out, the mesh gives it")
    extra = {k: v for k, v in item.items() if k not in ("mesh", "size", "height")}
    return {**extra, **obj.model_dump(exclude_none=True)}


@lru_cache(maxsize=64)
def _placed(file: str, scale: float, up: str, resting: str,
            transform: tuple[tuple[float, ...], ...] | None,
            name: str) -> tuple[np.ndarray, np.ndarray]:
    path = Path(file)
    mesh = load_mesh(path, name)
    if transform is None:
        matrix = analyse(mesh, name, path, scale, up, resting)[0]
    else:
        matrix = np.array(transform, dtype=float)
    v = np.asarray(mesh.vertices, float) * scale
    v = v @ matrix[:3, :3].T + matrix[:3, 3]
    v.setflags(write=False)
    f = np.asarray(mesh.faces, dtype=np.int64)
    f.setflags(write=False)
    return v, f


def placed_mesh(mesh: ObjectMesh, name: str | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``(vertices (V, 3), faces (F, 3))`` of an object's mesh in its object frame, metres:
    what the 3D render and the robot simulation draw and collide (read-only, cached). A
    file gone since is one line naming the object (``name``; the file's stem if not given)."""
    transform = tuple(tuple(row) for row in mesh.transform) if mesh.transform else None
    return _placed(mesh.file, mesh.scale, mesh.up, mesh.resting, transform,
                   name or Path(mesh.file).stem)


def mesh_spec(name: str, spec: str) -> tuple[str, dict[str, Any]] | None:
    """``FILE[@SCALE][@AXIS]`` of an ``--objects name:...`` spec as ``(file, options)``, or
    None where it names no mesh file. ``@0.001``: metres per mesh unit; ``@y`` (or ``z``,
    ``-x``, ...): stand the mesh on that axis as given (``resting: up``) instead of its most
    stable pose."""
    parts = spec.strip().split("@")
    file, options = parts[0], parts[1:]
    if not is_mesh_file(file):
        return None
    out: dict[str, Any] = {}
    for option in options:
        option = option.strip()
        if option in _UP:
            out |= {"up": option, "resting": "up"}
            continue
        try:
            value = float(option)
        except ValueError:
            value = float("nan")
        if not (value > 0 and math.isfinite(value)):
            raise InvalidInputError(
                f"object {name!r}: {option!r} after '@' is neither a scale (metres per mesh "
                "unit, e.g. @0.001) nor an up axis (x, y, z, -x, -y, -z)")
        out["scale"] = value
    return file.strip(), out
