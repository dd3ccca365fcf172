"""GLB (binary glTF 2.0), as trimesh writes and reads it: one self-contained ``scene.glb``.

glTF's up axis is +Y (the format says so, and viewers follow it), the world's is +Z: the root
node ``world_z_up`` turns one into the other (a quarter turn about x), and under it every body
is a node named after it whose transform is the body's world pose, its mesh the visual one. No
masses: glTF carries none.
"""

from __future__ import annotations

import numpy as np

from setitup.export.scene import ExportScene

ROOT = "world_z_up"
#: The world (z up) in glTF's frame (y up): x stays, z goes to y, y to -z.
Z_UP_TO_Y_UP = np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]])


def files(scene: ExportScene) -> dict[str, bytes]:
    import trimesh

    out = trimesh.Scene()
    names = {b.name for b in scene.bodies} | {out.graph.base_frame}
    root = ROOT if ROOT not in names else "setitup_world_z_up"
    out.graph.update(frame_from=out.graph.base_frame, frame_to=root, matrix=Z_UP_TO_Y_UP)
    for body in scene.bodies:
        mesh = body.visual.copy()
        mesh.visual = trimesh.visual.ColorVisuals(
            mesh, face_colors=np.round(np.array(body.rgba) * 255).astype(np.uint8))
        out.add_geometry(mesh, node_name=body.name, geom_name=f"{body.name}_mesh",
                         parent_node_name=root, transform=body.pose)
    return {"scene.glb": out.export(file_type="glb")}
