"""Objects from mesh files over HTTP: only files under the server's meshes folder
(``setitup serve --meshes DIR``), never an arbitrary path of the server's machine.

A request names a mesh by a path relative to that folder, either as an ``objects`` spec
(``"mug:cups/mug.obj"``, with ``@SCALE`` or ``@AXIS`` as on the command line) or as a scene
object's ``"mesh": "cups/mug.obj"`` (or ``{"file": ..., "scale": ..., "up": ...,
"resting": ...}``). An absolute path, one with ``..``, or one whose real path (symlinks
followed) leaves the folder is refused, 422, naming the object; so is any mesh where the
server has no meshes folder. The worker is sent the file's real path; the layout document
answered and kept names it relative to the folder again (``relative_document``), and the
export of a kept layout finds it there.
"""

from __future__ import annotations

import asyncio
import json
from pathlib import Path, PurePosixPath
from typing import Any

from fastapi import Request
from fastapi.routing import APIRoute

from setitup.models import object_names
from setitup.serve.problems import HTTPProblem


def inside(root: Path | None, file: Any, name: str) -> Path:
    """The real path of mesh ``file`` of object ``name`` under ``root``, or a 422."""
    if root is None:
        raise HTTPProblem(422, f"object {name!r}: this server takes no mesh files (start it "
                               "with setitup serve --meshes DIR)")
    text = str(file)
    pure = PurePosixPath(text.replace("\\", "/"))
    base = root.resolve()
    found = (base / pure).resolve() if text and not pure.is_absolute() else None
    if (found is None or ".." in pure.parts or text.startswith("~")
            or not found.is_relative_to(base)):
        raise HTTPProblem(422, f"object {name!r}: mesh {text!r} is not a file inside the "
                               "server's meshes folder (give a path relative to it)")
    if not found.is_file():
        raise HTTPProblem(422, f"object {name!r}: mesh {text!r}: no such file in the "
                               "server's meshes folder")
    return found


def _spec(root: Path | None, item: str) -> str:
    """An ``objects`` spec with its mesh file made the real path under ``root``."""
    from setitup.meshes import mesh_spec

    name, sep, rest = item.partition(":")
    if not sep:
        return item
    file, *options = rest.split("@")
    if mesh_spec(name.strip(), rest) is None:
        return item
    return "@".join([f"{name.strip()}:{inside(root, file.strip(), name.strip())}", *options])


def _scene_object(root: Path | None, item: Any) -> Any:
    if not isinstance(item, dict) or item.get("mesh") is None:
        return item
    mesh = item["mesh"]
    name = str(item.get("name"))
    if isinstance(mesh, str):
        return {**item, "mesh": str(inside(root, mesh, name))}
    if isinstance(mesh, dict):
        return {**item, "mesh": {**mesh, "file": str(inside(root, mesh.get("file", ""),
                                                            name))}}
    return item


def resolved(body: Any, root: Path | None) -> Any:
    """An arrange or plan body with every mesh it names checked and made a real path under
    ``root``, and its scene's mesh objects sized from their meshes
    (``setitup.meshes.scene_data``). Blocking (meshes are read): run it in a thread."""
    if not isinstance(body, dict):
        return body
    out = dict(body)
    if isinstance(body.get("objects"), list) and all(isinstance(o, str)
                                                    for o in body["objects"]):
        out["objects"] = [_spec(root, o) for o in object_names(body["objects"])]
    scene = body.get("scene")
    if isinstance(scene, dict) and isinstance(scene.get("objects"), list):
        from setitup.meshes import scene_data

        objects = [_scene_object(root, o) for o in scene["objects"]]
        if objects != scene["objects"]:
            out["scene"] = scene_data({**scene, "objects": objects}, root or ".",
                                      "request: scene")
    return out


def relative_document(document: dict[str, Any], root: Path | None) -> dict[str, Any]:
    """``document`` with each mesh file under ``root`` named relative to it (no server path
    in an answer)."""
    if root is None:
        return document
    base = root.resolve()
    objects = []
    for obj in document.get("objects") or []:
        mesh = obj.get("mesh") if isinstance(obj, dict) else None
        if isinstance(mesh, dict) and Path(str(mesh.get("file", ""))).is_relative_to(base):
            rel = Path(mesh["file"]).relative_to(base).as_posix()
            obj = {**obj, "mesh": {**mesh, "file": rel}}
        objects.append(obj)
    return {**document, "objects": objects}


class MeshRoute(APIRoute):
    """An API route whose JSON body's mesh files are checked and resolved (``resolved``, in a
    thread) before FastAPI validates it: the models stay the CLI's, and a path outside the
    meshes folder is refused before any work."""

    def get_route_handler(self):
        handler = super().get_route_handler()

        async def checked(request: Request):
            if request.method == "POST":
                raw = await request.body()
                try:
                    body = json.loads(raw) if raw else None
                except ValueError:
                    body = None  # FastAPI's own error says what is wrong with it
                if isinstance(body, dict) and ("objects" in body or "scene" in body):
                    root = request.app.state.config.meshes
                    new = await asyncio.to_thread(resolved, body, root)
                    if new != body:
                        request._body = json.dumps(new).encode("utf-8")
            return await handler(request)

        return checked
