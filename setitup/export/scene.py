"""The export scene: a layout document as rigid bodies in metres, in a world frame.

Every exporter (``urdf``, ``mjcf``, ``gltf``, ``usd``) writes this one scene, so the frames,
the stacking, the shapes and the masses are decided once, here (docs/layout-format.md, Frames):

- **World frame**: z up, metres. The table frame sits in it at ``TablePose`` (``--table-pose
  x,y,z,yaw``; default the world origin), like the robot simulation's (``robot.sim``).
- **Table frame**: origin at the front-left corner of the table *top*, x along the length, y
  along the depth, z up; the top is the plane z = 0 and the table a slab
  ``TABLE_THICKNESS`` thick below it. Layout poses are in this frame in table units
  (1 unit = ``setitup.robot.SCALE`` = 0.32 m).
- **Object (body) frame**: origin at the footprint's centre on the surface the object stands
  on (the table top, or the top of the object it is stacked on, as the 3D render stacks them:
  ``render.scene3d.stacked``), x along ``size[0]``, z up, turned by ``theta`` about z. Each
  body's pose is this frame's pose in the world; its meshes are given in this frame.

Shapes: an object with a mesh is that mesh (``ObjectMesh.transform`` applied to the file's
vertices times ``scale``), colliding as its convex hull. One without is drawn as the renderer
draws it (``render.meshes.primitive``) and collides as its footprint extruded to its height,
a cylinder for round things, as in the robot simulation. Mass and inertia come from the
collision hull (trimesh) at the simulation's density.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from setitup.document import LayoutDocument
from setitup.errors import InvalidInputError

#: The formats ``setitup export`` writes, and the file each writes its scene to.
FORMATS = {"urdf": "scene.urdf", "mjcf": "scene.xml", "glb": "scene.glb", "usd": "scene.usda"}
#: An object's height where the layout gives none (table units): the renderer's and the
#: simulation's (``render.scene3d``, ``robot.sim``).
DEFAULT_HEIGHT = 0.1
#: The table body's name (``setitup_table`` where an object is called ``table``).
TABLE = "table"
TABLE_COLOUR = (0.78, 0.64, 0.45, 1.0)
#: The lightest body (kg), as in the simulation: a napkin of a few grams would make the
#: solvers stiff.
MIN_MASS = 0.02


@dataclass(frozen=True)
class TablePose:
    """Where the table frame (the top's front-left corner) is in the world: metres, and
    radians about the world's z."""

    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    yaw: float = 0.0

    @classmethod
    def parse(cls, text: str | None) -> TablePose:
        """``x,y,z,yaw`` (metres, radians), as ``--table-pose`` takes it."""
        if text is None or not text.strip():
            return cls()
        try:
            values = [float(p) for p in text.split(",")]
        except ValueError:
            values = []
        if len(values) != 4 or not all(math.isfinite(v) for v in values):
            raise InvalidInputError(f"--table-pose {text!r}: write x,y,z,yaw (metres and "
                                    "radians: where the table top's front-left corner is)")
        return cls(*values)

    def matrix(self) -> np.ndarray:
        return pose_matrix((self.x, self.y, self.z), self.yaw)


@dataclass
class Body:
    """One rigid body: its world pose (4x4, metres), its visual and collision meshes in its own
    frame, and its mass properties (centre of mass and inertia tensor about it, in the body's
    axes)."""

    name: str
    pose: np.ndarray
    visual: object  # trimesh.Trimesh
    collision: object  # trimesh.Trimesh, convex
    rgba: tuple[float, float, float, float]
    mass: float = 0.0
    com: np.ndarray = field(default_factory=lambda: np.zeros(3))
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))
    static: bool = False
    source: str | None = None  # the mesh file the object was made from
    #: The collision solid as a primitive where it is one, in the body's frame standing on
    #: z = 0: ``("box", (x, y, z))`` extents or ``("cylinder", (radius, height))``; None: the
    #: ``collision`` hull. Formats with primitives collide better on them (MuJoCo's box-box).
    solid: tuple[str, tuple[float, ...]] | None = None

    @property
    def position(self) -> np.ndarray:
        return self.pose[:3, 3]

    @property
    def yaw(self) -> float:
        return math.atan2(self.pose[1, 0], self.pose[0, 0])

    @property
    def quaternion(self) -> tuple[float, float, float, float]:
        """The body's orientation as ``(w, x, y, z)`` (a turn about z only)."""
        half = self.yaw / 2
        return (math.cos(half), 0.0, 0.0, math.sin(half))


@dataclass
class ExportScene:
    """The table and the objects, ready to write."""

    table: Body
    objects: list[Body]
    table_pose: TablePose
    scale: float  # metres per table unit
    thickness: float  # of the table slab, below its top (metres)

    @property
    def bodies(self) -> list[Body]:
        return [self.table, *self.objects]


def pose_matrix(position, yaw: float) -> np.ndarray:
    """The 4x4 transform of a translation and a turn about z."""
    c, s = math.cos(yaw), math.sin(yaw)
    m = np.eye(4)
    m[:2, :2] = [[c, -s], [s, c]]
    m[:3, 3] = position
    return m


def read_layout(path: str | Path) -> LayoutDocument:
    """The layout document of ``path`` (``layout.json``), or one clear ``InvalidInputError``."""
    from setitup.io import read_json, validate

    data = read_json(path)
    if not isinstance(data, dict):
        raise InvalidInputError(f"{path}: a layout is a JSON object (setitup arrange's "
                                f"layout.json), got {type(data).__name__}")
    return validate(LayoutDocument, data, str(path))


def build(doc: LayoutDocument, base_dir: str | Path = ".", table_pose: TablePose | None = None,
          scale: float | None = None) -> ExportScene:
    """The export scene of ``doc``: relative mesh files are found under ``base_dir`` (the
    layout file's folder, or a server's meshes folder). An object whose mesh file is missing
    or unreadable raises ``InvalidInputError`` naming the object and the file."""
    import trimesh

    from setitup.models import Scene
    from setitup.render.scene3d import TABLE_THICKNESS, stacked
    from setitup.robot import SCALE

    k = float(scale or SCALE)
    table_pose = table_pose or TablePose()
    world = table_pose.matrix()
    from setitup.io import validate

    scene = validate(Scene, {"table": doc.table.model_dump(),
                             "objects": [o.model_dump() for o in doc.objects]}, "layout")
    names = [o.name for o in doc.objects]
    table_name = TABLE if TABLE not in names else "setitup_table"
    length, depth = doc.table.length * k, doc.table.depth * k
    slab = trimesh.creation.box(extents=(length, depth, TABLE_THICKNESS))
    slab.apply_translation((length / 2, depth / 2, -TABLE_THICKNESS / 2))
    table = Body(table_name, world, slab, slab, TABLE_COLOUR, static=True)
    table.solid = ("box", (length, depth, TABLE_THICKNESS))
    by_name = {o.name: o for o in doc.objects}
    bodies = []
    for obj, base in stacked(scene):
        entry = by_name[obj.name]
        x, y, theta = entry.pose
        local = pose_matrix((x * k, y * k, base * k), theta)
        visual, collision, source, solid = _shapes(entry, k, Path(base_dir))
        body = Body(obj.name, world @ local, visual, collision, _colour(entry.category or ""),
                    source=source, solid=solid)
        _mass(body)
        bodies.append(body)
    order = {n: i for i, n in enumerate(names)}
    bodies.sort(key=lambda b: order[b.name])
    return ExportScene(table, bodies, table_pose, k, TABLE_THICKNESS)


def _colour(category: str) -> tuple[float, float, float, float]:
    from setitup.render.topdown import colour

    r, g, b = colour(category)
    return (r / 255, g / 255, b / 255, 1.0)


def _shapes(obj, k: float, base_dir: Path):
    """``(visual, collision, source file, solid)`` of one object, in its frame, metres."""
    import trimesh

    if obj.mesh is not None:
        mesh = load_mesh(obj, base_dir)
        return mesh, mesh.convex_hull, obj.mesh.file, None
    from setitup.render import meshes
    from setitup.render.scene3d import _render_kind, family_primitives
    from setitup.robot.sim import ROUND

    sx, sy = obj.size[0] * k, obj.size[1] * k
    h = float(obj.height or DEFAULT_HEIGHT) * k
    kind = _render_kind(obj)
    v, f = meshes.primitive(kind, sx, sy, h, family_primitives())
    visual = trimesh.Trimesh(v, f, process=True)
    if kind in ROUND:
        v, f = meshes.frustum(0.5, 0.5, h)
        v = v * [sx, sy, 1.0]
        solid = ("cylinder", (sx / 2, h)) if abs(sx - sy) < 1e-9 else None
    else:
        v, f = meshes.box(sx, sy, h)
        solid = ("box", (sx, sy, h))
    collision = trimesh.Trimesh(v, f, process=True).convex_hull
    return visual, collision, None, solid


def mesh_path(obj, base_dir: Path) -> Path:
    """Where an object's mesh file is: its ``file``, relative to ``base_dir`` unless
    absolute."""
    path = Path(obj.mesh.file).expanduser()
    return path if path.is_absolute() else base_dir / path


def load_mesh(obj, base_dir: Path):
    """The object's mesh in its frame (metres): ``setitup.meshes.placed_mesh``, the file's
    vertices times ``scale`` through ``transform``. A missing file raises
    ``InvalidInputError`` naming the object and the file."""
    import trimesh

    from setitup.meshes import placed_mesh

    path = mesh_path(obj, base_dir)
    if not path.is_file():
        raise InvalidInputError(f"object {obj.name!r}: mesh file {path} not found")
    try:
        v, f = placed_mesh(obj.mesh.model_copy(update={"file": str(path.resolve())}))
    except InvalidInputError as exc:  # named after the file's stem: name the object
        text = str(exc)
        if text.startswith("object "):
            text = text.split(": ", 1)[-1]
        raise InvalidInputError(f"object {obj.name!r}: {text}") from None
    return trimesh.Trimesh(np.array(v), np.array(f), process=True)


def _mass(body: Body, density: float | None = None) -> None:
    """Mass, centre of mass and inertia of the body's collision hull, at the simulation's
    density (``robot.sim.SimSettings.density``), no lighter than ``MIN_MASS``."""
    from setitup.robot.sim import SimSettings

    hull = body.collision
    volume = max(float(hull.volume), 1e-9)
    body.mass = max((density or SimSettings().density) * volume, MIN_MASS)
    hull.density = body.mass / volume
    body.com = np.asarray(hull.center_mass, float)
    body.inertia = np.asarray(hull.moment_inertia, float)


def safe_name(name: str, taken: set[str]) -> str:
    """``name`` as an identifier (letters, digits, ``_``; not starting with a digit), unique
    among ``taken`` (which it joins): what USD prim names need."""
    out = re.sub(r"\W", "_", name, flags=re.ASCII)
    if not out or out[0].isdigit():
        out = "_" + out
    base, n = out, 1
    while out in taken:
        n += 1
        out = f"{base}_{n}"
    taken.add(out)
    return out
