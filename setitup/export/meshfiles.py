"""The mesh files URDF and MJCF exports reference: each body's visual mesh and collision hull
as OBJ, in the body's frame, metres, under ``meshes/``."""

from __future__ import annotations

from setitup.export.scene import Body

FOLDER = "meshes"


def obj_bytes(mesh) -> bytes:
    """A mesh as OBJ text: vertices and faces only (no materials, so no .mtl beside it)."""
    from trimesh.exchange.obj import export_obj

    return export_obj(mesh, include_normals=False, include_color=False,
                      include_texture=False, write_texture=False).encode("utf-8")


def visual_file(body: Body) -> str:
    return f"{FOLDER}/{body.name}.obj"


def collision_file(body: Body) -> str:
    return f"{FOLDER}/{body.name}.hull.obj"


def mesh_files(bodies: list[Body]) -> dict[str, bytes]:
    """``meshes/NAME.obj`` and ``meshes/NAME.hull.obj`` of every body."""
    out: dict[str, bytes] = {}
    for body in bodies:
        out[visual_file(body)] = obj_bytes(body.visual)
        out[collision_file(body)] = obj_bytes(body.collision)
    return out
