"""URDF, as PyBullet loads it: ``scene.urdf``, one robot whose base link is the table, and
``objects/NAME.urdf``, each object alone, for free bodies.

``scene.urdf``: the base link ``table`` is the world frame (load it with ``useFixedBase=True``
at the origin); its slab sits in it at the table pose; every object is a link on a *fixed*
joint from the table at its world pose (PyBullet turns URDF's floating joints into fixed ones
anyway): the layout as one static thing, for viewers, planners and collision checks.
``objects/NAME.urdf`` is the same link alone (its frame the object's), and ``objects.json``
lists each with its world pose: ``p.loadURDF(urdf, position, orientation_xyzw)`` gives a body
that falls, slides and can be picked up. Meshes: ``meshes/NAME.obj`` (visual) and
``meshes/NAME.hull.obj`` (collision, convex), in the link's frame.
"""

from __future__ import annotations

import json
from xml.etree import ElementTree as ET

from setitup.export.meshfiles import collision_file, mesh_files, visual_file
from setitup.export.scene import Body, ExportScene

MANIFEST = "objects.json"


def _f(values) -> str:
    return " ".join(f"{float(v):.9g}" for v in values)


def _origin(parent: ET.Element, xyz=(0.0, 0.0, 0.0), yaw: float = 0.0) -> None:
    ET.SubElement(parent, "origin", xyz=_f(xyz), rpy=_f((0.0, 0.0, yaw)))


def _link(robot: ET.Element, body: Body, prefix: str, offset=None) -> None:
    """``body``'s link; its geometry at ``offset`` (xyz, yaw) in the link's frame (the table's
    slab inside the world-frame base link), its mass properties unless it is static."""
    link = ET.SubElement(robot, "link", name=body.name)
    xyz, yaw = offset or ((0.0, 0.0, 0.0), 0.0)
    if not body.static:
        inertial = ET.SubElement(link, "inertial")
        _origin(inertial, body.com)
        ET.SubElement(inertial, "mass", value=f"{body.mass:.9g}")
        i = body.inertia
        ET.SubElement(inertial, "inertia", ixx=f"{i[0, 0]:.9g}", ixy=f"{i[0, 1]:.9g}",
                      ixz=f"{i[0, 2]:.9g}", iyy=f"{i[1, 1]:.9g}", iyz=f"{i[1, 2]:.9g}",
                      izz=f"{i[2, 2]:.9g}")
    for tag, file in (("visual", visual_file(body)), ("collision", collision_file(body))):
        part = ET.SubElement(link, tag, name=f"{body.name}_{tag}")
        _origin(part, xyz, yaw)
        geometry = ET.SubElement(part, "geometry")
        ET.SubElement(geometry, "mesh", filename=prefix + file)
        if tag == "visual":
            material = ET.SubElement(part, "material", name=f"{body.name}_colour")
            ET.SubElement(material, "color", rgba=_f(body.rgba))


def _xml(robot: ET.Element) -> bytes:
    ET.indent(robot)
    return b'<?xml version="1.0"?>\n' + ET.tostring(robot, encoding="utf-8") + b"\n"


def scene_urdf(scene: ExportScene) -> bytes:
    robot = ET.Element("robot", name="setitup_layout")
    t = scene.table_pose
    _link(robot, scene.table, "", ((t.x, t.y, t.z), t.yaw))
    for body in scene.objects:
        _link(robot, body, "")
        joint = ET.SubElement(robot, "joint", name=f"{body.name}_joint", type="fixed")
        ET.SubElement(joint, "parent", link=scene.table.name)
        ET.SubElement(joint, "child", link=body.name)
        _origin(joint, body.position, body.yaw)
    return _xml(robot)


def object_urdf(body: Body) -> bytes:
    robot = ET.Element("robot", name=body.name)
    _link(robot, body, "../")
    return _xml(robot)


def files(scene: ExportScene) -> dict[str, bytes]:
    out = {"scene.urdf": scene_urdf(scene)}
    manifest = []
    for body in scene.objects:
        out[f"objects/{body.name}.urdf"] = object_urdf(body)
        w, x, y, z = body.quaternion
        manifest.append({"name": body.name, "urdf": f"objects/{body.name}.urdf",
                         "position": [float(v) for v in body.position],
                         "orientation_xyzw": [x, y, z, w], "mass": body.mass})
    out[MANIFEST] = (json.dumps({"table": "scene.urdf (its base link)", "objects": manifest},
                                indent=2) + "\n").encode("utf-8")
    out.update(mesh_files(scene.bodies))
    return out
