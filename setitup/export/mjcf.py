"""MJCF, as MuJoCo loads it: ``scene.xml`` with the table a static body and every object a
free body (``freejoint``) at its world pose, and ``meshes/`` beside it.

Each object body has its inertia given (``inertial``: trimesh's, of its collision hull), a
visual geom (its mesh, group 1, colliding with nothing) and a collision geom (group 3): a
box or a cylinder where the object's collision solid is one (MuJoCo's own box-box and
cylinder contacts, steadier than mesh-mesh), else its convex hull. The file is compiled by
``mujoco`` before it is written, so what is written loads.
"""

from __future__ import annotations

from xml.etree import ElementTree as ET

from setitup.errors import InvalidInputError
from setitup.export.meshfiles import FOLDER, collision_file, mesh_files, visual_file
from setitup.export.scene import Body, ExportScene

#: Simulation options that keep a laid table at rest: MuJoCo's default step, an elliptic
#: friction cone and a higher impedance ratio (no creeping on the table), and gravity.
OPTION = {"timestep": "0.002", "gravity": "0 0 -9.81", "cone": "elliptic", "impratio": "10"}
FRICTION = "0.8 0.01 0.001"


def _f(values) -> str:
    return " ".join(f"{float(v):.9g}" for v in values)


def _quat(body: Body) -> str:
    return _f(body.quaternion)


def _solid(parent: ET.Element, body: Body, **attrs: str) -> None:
    """The collision geom of ``body``: its primitive where it has one, else its hull."""
    if body.solid is not None and body.solid[0] == "box":
        x, y, z = body.solid[1]
        ET.SubElement(parent, "geom", type="box", size=_f((x / 2, y / 2, z / 2)),
                      pos=_f((0, 0, z / 2)), **attrs)
    elif body.solid is not None and body.solid[0] == "cylinder":
        r, h = body.solid[1]
        ET.SubElement(parent, "geom", type="cylinder", size=_f((r, h / 2)),
                      pos=_f((0, 0, h / 2)), **attrs)
    else:
        ET.SubElement(parent, "geom", type="mesh", mesh=f"{body.name}_hull", **attrs)


def scene_xml(scene: ExportScene) -> bytes:
    root = ET.Element("mujoco", model="setitup_layout")
    ET.SubElement(root, "compiler", angle="radian", meshdir=".", inertiafromgeom="auto")
    ET.SubElement(root, "option", **OPTION)
    asset = ET.SubElement(root, "asset")
    for body in scene.objects:
        ET.SubElement(asset, "mesh", name=body.name, file=visual_file(body))
        if body.solid is None:
            ET.SubElement(asset, "mesh", name=f"{body.name}_hull", file=collision_file(body))
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", name="setitup_light", pos="0 0 3", dir="0 0 -1",
                  directional="true")
    table = scene.table
    node = ET.SubElement(world, "body", name=table.name, pos=_f(table.position),
                         quat=_quat(table))
    length, depth, thick = table.solid[1]
    ET.SubElement(node, "geom", name=f"{table.name}_top", type="box",
                  size=_f((length / 2, depth / 2, thick / 2)),
                  pos=_f((length / 2, depth / 2, -thick / 2)), rgba=_f(table.rgba),
                  friction=FRICTION)
    for body in scene.objects:
        node = ET.SubElement(world, "body", name=body.name, pos=_f(body.position),
                             quat=_quat(body))
        ET.SubElement(node, "freejoint", name=f"{body.name}_free")
        i = body.inertia
        ET.SubElement(node, "inertial", pos=_f(body.com), mass=f"{body.mass:.9g}",
                      fullinertia=_f((i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2], i[1, 2])))
        ET.SubElement(node, "geom", name=f"{body.name}_visual", type="mesh", mesh=body.name,
                      contype="0", conaffinity="0", group="1", rgba=_f(body.rgba),
                      mass="0")
        _solid(node, body, name=f"{body.name}_collision", group="3", friction=FRICTION,
               rgba=_f((*body.rgba[:3], 0.3)), mass="0")
    ET.indent(root)
    return ET.tostring(root, encoding="utf-8") + b"\n"


def files(scene: ExportScene) -> dict[str, bytes]:
    out = {"scene.xml": scene_xml(scene)}
    meshes = mesh_files(scene.objects)
    needed = {visual_file(b) for b in scene.objects}
    needed |= {collision_file(b) for b in scene.objects if b.solid is None}
    out.update({k: v for k, v in meshes.items() if k in needed})
    check(out)
    return out


def check(written: dict[str, bytes]) -> None:
    """Compile the scene with MuJoCo (in memory): an error is one ``InvalidInputError``."""
    import mujoco

    assets = {k: v for k, v in written.items() if k.startswith(f"{FOLDER}/")}
    try:
        mujoco.MjModel.from_xml_string(written["scene.xml"].decode("utf-8"), assets)
    except ValueError as exc:
        raise InvalidInputError(f"MuJoCo refuses the exported scene: "
                                f"{str(exc).splitlines()[0]}") from None
