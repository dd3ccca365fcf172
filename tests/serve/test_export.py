"""``GET /layouts/{id}/export`` and the meshes folder (``setitup serve --meshes DIR``): over a
fake pool in process, and with a real server on loopback (slow tier)."""

from __future__ import annotations

import io
import json
import re
import zipfile
from pathlib import Path

import pytest

pytest.importorskip("fastapi")
trimesh = pytest.importorskip("trimesh")

from tests.export.conftest import assert_poses, mesh_layout_document  # noqa: E402
from tests.export.test_gltf import poses as glb_poses  # noqa: E402
from tests.serve.test_routes import FakePool, client  # noqa: E402


def _relative(document: dict, folder: Path) -> dict:
    for obj in document["objects"]:
        if obj.get("mesh"):
            obj["mesh"]["file"] = Path(obj["mesh"]["file"]).relative_to(folder).as_posix()
    return document


@pytest.fixture
def meshes(tmp_path) -> Path:
    folder = tmp_path / "meshes"
    (folder / "cups").mkdir(parents=True)
    trimesh.creation.cylinder(radius=0.04, height=0.1).export(folder / "cups" / "mug.ply")
    (tmp_path / "secret.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    (folder / "link.obj").symlink_to(tmp_path / "secret.obj")
    return folder


def test_a_kept_layout_exports_as_glb_and_as_a_zip_its_meshes_from_the_folder(meshes,
                                                                              tmp_path):
    from tests.export.conftest import expected_poses

    document = _relative(mesh_layout_document(meshes), meshes)
    http = client(FakePool(), meshes=meshes, preload={"saved": document})
    glb = http.get("/layouts/saved/export", params={"format": "glb"})
    assert glb.status_code == 200, glb.text
    assert glb.headers["content-type"] == "model/gltf-binary"
    (tmp_path / "scene.glb").write_bytes(glb.content)
    (tmp_path / "layout.json").write_text(json.dumps(mesh_layout_document(meshes)))
    assert_poses(glb_poses(tmp_path / "scene.glb"),
                 expected_poses(tmp_path / "layout.json", (0.0, 0.0, 0.0, 0.0)))
    urdf = http.get("/layouts/saved/export", params={"format": "urdf"})
    assert urdf.headers["content-type"] == "application/zip"
    names = zipfile.ZipFile(io.BytesIO(urdf.content)).namelist()
    assert names[0] == "scene.urdf" and "meshes/box_1.obj" in names
    assert "objects/l_shape_1.urdf" in names


def test_export_errors_are_the_json_error_format(meshes):
    document = _relative(mesh_layout_document(meshes), meshes)
    http = client(FakePool(), meshes=meshes, preload={"saved": document})
    assert http.get("/layouts/nope/export", params={"format": "glb"}).status_code == 404
    bad = http.get("/layouts/saved/export", params={"format": "step"})
    assert bad.status_code == 422 and "unknown export format 'step'" in bad.json()["error"]
    elsewhere = client(FakePool(), preload={"saved": document})  # no meshes folder
    gone = elsewhere.get("/layouts/saved/export", params={"format": "glb"})
    assert gone.status_code == 422
    assert re.fullmatch(r"object '\w+': mesh file \w+\.\w+ not found", gone.json()["error"])


@pytest.mark.parametrize("spec", ["mug:../secret.obj", "mug:/etc/passwd.obj", "mug:link.obj",
                                  "mug:cups/../../secret.obj"])
def test_a_mesh_outside_the_folder_is_refused_naming_the_object(meshes, spec):
    pool = FakePool()
    http = client(pool, meshes=meshes)
    resp = http.post("/arrange", json={"family": "dining", "instruction": "tea",
                                       "objects": [spec]})
    assert resp.status_code == 422, resp.text
    assert "object 'mug'" in resp.json()["error"] and "meshes folder" in resp.json()["error"]
    scene = {"objects": [{"name": "mug", "mesh": spec.split(":", 1)[1]}]}
    resp = http.post("/arrange", json={"family": "dining", "instruction": "tea",
                                       "scene": scene})
    assert resp.status_code == 422 and "object 'mug'" in resp.json()["error"]
    assert pool.calls == []  # refused before any work


def test_without_a_meshes_folder_a_mesh_is_refused(meshes):
    pool = FakePool()
    resp = client(pool).post("/arrange", json={"family": "dining", "instruction": "tea",
                                                "objects": ["mug:cups/mug.ply"]})
    assert resp.status_code == 422 and "--meshes" in resp.json()["error"]
    assert pool.calls == []


def test_a_mesh_in_the_folder_reaches_the_worker_by_its_real_path(meshes):
    pool = FakePool(arrange_together_task={"document": {"objects": [], "format": "x"}})
    http = client(pool, meshes=meshes)
    resp = http.post("/arrange", json={"family": "dining", "instruction": "tea",
                                       "objects": ["plate_1", "mug:cups/mug.ply@z"]})
    assert resp.status_code == 200, resp.text
    ((_, args, _, _),) = pool.calls
    assert args[0]["objects"] == ["plate_1", f"mug:{(meshes / 'cups/mug.ply').resolve()}@z"]
    resp = http.post("/arrange", json={"family": "dining", "instruction": "tea", "scene": {
        "objects": [{"name": "mug", "mesh": {"file": "cups/mug.ply", "resting": "up"}}]}})
    assert resp.status_code == 200, resp.text
    sent = pool.calls[-1][1][0]["scene"]["objects"][0]
    assert sent["mesh"]["file"] == str((meshes / "cups/mug.ply").resolve())
    assert sent["size"][0] == pytest.approx(0.08 / 0.32, abs=0.005)  # sized from the mesh


@pytest.mark.slow
@pytest.mark.integration
def test_a_real_server_arranges_a_mesh_and_exports_it_to_mujoco(meshes, tmp_path):
    mujoco = pytest.importorskip("mujoco")
    from tests.serve.conftest import running

    body = {"family": "dining", "instruction": "a cup of tea", "candidates": 4,
            "scene": {"objects": [{"name": "mug_1", "category": "cup",
                                   "mesh": {"file": "cups/mug.ply", "resting": "up"}},
                                  {"name": "plate_1", "size": [0.6, 0.6], "height": 0.05,
                                   "render": "plate"}]}}
    with running(tmp_path, "--meshes", str(meshes)) as server, server.client() as http:
        doc = http.post("/arrange", json=body)
        assert doc.status_code == 200, doc.text
        doc = doc.json()
        (mug,) = [o for o in doc["objects"] if o["name"] == "mug_1"]
        assert mug["mesh"]["file"] == "cups/mug.ply"  # no server path in the answer
        resp = http.get(f"/layouts/{doc['id']}/export", params={"format": "mjcf"})
    assert resp.status_code == 200, resp.text
    zipfile.ZipFile(io.BytesIO(resp.content)).extractall(tmp_path / "mjcf")
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "mjcf" / "scene.xml"))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    for obj in doc["objects"]:
        x, y, _ = obj["pose"]
        position = data.xpos[model.body(obj["name"]).id]
        assert position[:2] == pytest.approx([x * 0.32, y * 0.32], abs=1e-3)
