"""Objects given by mesh files (issue 51): footprints, the transform, scene files, the CLI, bad
meshes, and the mesh itself in the 3D render and the robot simulation.

The meshes are made here with trimesh; the expected footprints are found independently of
``setitup.meshes`` by trying every angle (brute force), not by rotating calipers."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from typer.testing import CliRunner

trimesh = pytest.importorskip("trimesh")

from setitup.errors import InvalidInputError  # noqa: E402
from setitup.io import load_scene  # noqa: E402
from setitup.meshes import mesh_spec, object_from_mesh, placed_mesh  # noqa: E402
from setitup.models import Pose, Scene, Table  # noqa: E402
from setitup.robot import SCALE  # noqa: E402
from setitup_cli.app import app  # noqa: E402

MM = 0.001
runner = CliRunner()


def rz(angle, about=(0, 0, 1)):
    return trimesh.transformations.rotation_matrix(angle, about)


def l_shape(arm=0.22, leg=0.14, width=0.06, thickness=0.03):
    """An L lying flat: two arms of ``width``, extruded ``thickness`` (watertight)."""
    outline = np.array([[0, 0], [arm, 0], [arm, width], [width, width], [width, leg], [0, leg]])
    faces = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5]])  # a fan from the corner
    return trimesh.creation.extrude_triangulation(outline, faces, thickness)


def brute_rectangle(points: np.ndarray) -> tuple[float, float]:
    """The sides (longer first) of the minimum-area rectangle around 2D ``points``, found by
    trying angles every 0.002 degrees over a quarter turn."""
    angles = np.radians(np.arange(0.0, 90.0, 0.002))
    u = points @ np.stack([np.cos(angles), np.sin(angles)])
    v = points @ np.stack([-np.sin(angles), np.cos(angles)])
    a, b = np.ptp(u, axis=0), np.ptp(v, axis=0)
    best = int(np.argmin(a * b))
    return tuple(sorted((float(a[best]), float(b[best])), reverse=True))


@pytest.fixture(scope="module")
def three(tmp_path_factory):
    """A box (OBJ), a cylinder (STL) and an L (PLY), each at rest on its largest face but
    turned and moved in its file, and the cylinder again as a y-up GLB."""
    folder = tmp_path_factory.mktemp("meshes")
    box = trimesh.creation.box([0.24, 0.1, 0.05])
    box.apply_transform(rz(0.5))
    box.apply_translation([0.3, -0.2, 0.7])
    cylinder = trimesh.creation.cylinder(radius=0.05, height=0.09, sections=48)
    cylinder.apply_translation([0.0, 0.0, 0.045])
    ell = l_shape()
    ell.apply_transform(rz(0.6))
    ell.apply_translation([-0.4, 0.1, 0.0])
    lying = cylinder.copy()
    lying.apply_transform(rz(-math.pi / 2, (1, 0, 0)))  # its axis along +y, as glTF has up
    files = {"box": folder / "box.obj", "can": folder / "can.stl", "ell": folder / "ell.ply",
             "jar": folder / "jar.glb"}
    box.export(files["box"])
    cylinder.export(files["can"])
    ell.export(files["ell"])
    lying.export(files["jar"])
    expected = {name: brute_rectangle(m.convex_hull.vertices[:, :2])
                for name, m in (("box", box), ("can", cylinder), ("ell", ell))}
    expected["jar"] = expected["can"]
    heights = {"box": 0.05, "can": 0.09, "ell": 0.03, "jar": 0.09}
    return folder, files, expected, heights


def hull_in_object_frame(obj):
    v, f = placed_mesh(obj.mesh)
    return trimesh.Trimesh(v, f).convex_hull.vertices


def assert_on_its_footprint(obj):
    """Every hull vertex the transform maps inside the footprint box (1 mm), the bottom at
    z = 0, and the box tight (each side touched)."""
    hull = hull_in_object_frame(obj)
    half = np.array(obj.size) * SCALE / 2
    assert (np.abs(hull[:, :2]) <= half + MM).all()
    assert np.abs(hull[:, :2]).max(0) == pytest.approx(half, abs=MM)
    assert hull[:, 2].min() == pytest.approx(0.0, abs=1e-6)
    assert hull[:, 2].max() == pytest.approx(obj.height * SCALE, abs=MM)


@pytest.mark.parametrize("name", ["box", "can", "ell", "jar"])
def test_a_footprint_is_the_minimum_rectangle_of_the_projected_hull(three, name):
    _, files, expected, heights = three
    options = {"up": "y", "resting": "up"} if name == "jar" else {}
    obj = object_from_mesh(f"{name}_1", files[name], **options)
    sides = sorted((obj.size[0] * SCALE, obj.size[1] * SCALE), reverse=True)
    assert sides == pytest.approx(expected[name], abs=MM)
    assert obj.height * SCALE == pytest.approx(heights[name], abs=MM)
    assert obj.category == name and obj.mesh.file == str(files[name])
    assert_on_its_footprint(obj)


def test_x_stays_along_the_meshs_own_x_and_the_stable_pose_lays_a_tall_box_down(tmp_path):
    along_y = trimesh.creation.box([0.08, 0.3, 0.02])
    along_y.apply_transform(rz(0.35))
    along_y.export(tmp_path / "fork.stl")
    fork = object_from_mesh("fork_1", tmp_path / "fork.stl")
    assert fork.size[0] * SCALE == pytest.approx(0.08, abs=MM)  # as a catalog's fork: x short
    assert fork.size[1] * SCALE == pytest.approx(0.3, abs=MM)
    standing = trimesh.creation.box([0.05, 0.12, 0.3])  # stands on its smallest face
    standing.export(tmp_path / "tall.obj")
    lying = object_from_mesh("tall_1", tmp_path / "tall.obj")
    assert lying.height * SCALE == pytest.approx(0.05, abs=MM)
    assert sorted(lying.size) == pytest.approx(sorted([0.12 / SCALE, 0.3 / SCALE]), abs=MM)
    assert_on_its_footprint(lying)
    upright = object_from_mesh("tall_1", tmp_path / "tall.obj", resting="up")
    assert upright.height * SCALE == pytest.approx(0.3, abs=MM)


def test_scale_turns_mesh_units_into_metres(tmp_path):
    trimesh.creation.box([240, 100, 50]).export(tmp_path / "mm.obj")  # millimetres
    obj = object_from_mesh("tray_1", tmp_path / "mm.obj", scale=0.001)
    assert np.array(obj.size) * SCALE == pytest.approx([0.24, 0.1], abs=MM)
    assert_on_its_footprint(obj)


def _write(tmp_path, kind):
    if kind == "missing":
        return tmp_path / "nothing_here.obj", "no such file"
    if kind == "unreadable":
        (tmp_path / "broken.ply").write_bytes(b"not a ply at all")
        return tmp_path / "broken.ply", "cannot be read as a mesh"
    if kind == "empty":
        (tmp_path / "empty.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\n")
        return tmp_path / "empty.obj", "has no triangles"
    if kind == "flat":
        (tmp_path / "flat.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\n"
                                           "f 2 4 3\n")
        return tmp_path / "flat.obj", "no extent"
    trimesh.creation.box([1.2, 0.3, 0.1]).export(tmp_path / "bench.stl")  # 1.2 m > 0.96 m
    return tmp_path / "bench.stl", "larger than the 3 x 2 table"


@pytest.mark.parametrize("kind", ["missing", "unreadable", "empty", "flat", "large"])
def test_a_bad_mesh_is_one_line_naming_the_object_and_the_file(tmp_path, kind):
    path, says = _write(tmp_path, kind)
    with pytest.raises(InvalidInputError) as caught:
        object_from_mesh("thing_1", path, table=Table())
    message = str(caught.value)
    assert says in message and "'thing_1'" in message and str(path) in message
    assert "\n" not in message


def test_a_mesh_with_a_hole_has_no_stable_pose_and_the_message_says_to_stand_it_up(tmp_path):
    box = trimesh.creation.box([0.2, 0.1, 0.05])
    box.update_faces(np.arange(len(box.faces)) != 0)  # one triangle gone
    box.export(tmp_path / "open.obj")
    with pytest.raises(InvalidInputError, match=r"not watertight.*resting up"):
        object_from_mesh("tray_1", tmp_path / "open.obj")
    obj = object_from_mesh("tray_1", tmp_path / "open.obj", resting="up")
    assert np.array(obj.size) * SCALE == pytest.approx([0.2, 0.1], abs=MM)


@pytest.mark.parametrize("kind", ["missing", "unreadable", "empty", "large"])
def test_the_cli_says_a_bad_mesh_in_one_line_and_exits_2(tmp_path, kind):
    path, says = _write(tmp_path, kind)
    out = tmp_path / "out"
    result = runner.invoke(app, ["arrange", "-f", "dining", "-i", "dinner for one", "-o",
                                 f"fork_1,thing_1:{path}", "--out", str(out)])
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and says in lines[0] and "thing_1" in lines[0], result.stderr
    assert not out.exists()


def test_an_objects_spec_names_a_mesh_by_its_suffix_with_scale_and_up_after_at():
    assert mesh_spec("mug_1", "meshes/Mug.OBJ") == ("meshes/Mug.OBJ", {})
    assert mesh_spec("mug_1", "mug.glb@0.001@y") == (
        "mug.glb", {"scale": 0.001, "up": "y", "resting": "up"})
    assert mesh_spec("plate_1", "0.3x0.3") is None
    with pytest.raises(InvalidInputError, match="neither a scale"):
        mesh_spec("mug_1", "mug.obj@big")


def test_a_catalog_name_given_a_mesh_keeps_its_category_and_render(three):
    from setitup.registry import get_registry

    _, files, _, _ = three
    obj = get_registry().family("dining").scene_object(f"glass_1:{files['can']}")
    assert (obj.category, obj.render) == ("glass", "cylinder") and obj.mesh is not None


def test_a_scene_file_gives_meshes_relative_to_its_folder(three, tmp_path):
    folder, files, expected, _ = three
    scene_path = folder / "scene.json"
    scene_path.write_text(json.dumps({"table": {"length": 3, "depth": 2}, "objects": [
        {"name": "box_1", "mesh": "box.obj"},
        {"name": "jar_1", "mesh": {"file": "jar.glb", "up": "y", "resting": "up"},
         "pose": [1.0, 1.0, 0.0]},
        {"name": "plate_1", "size": [0.3, 0.3]}]}))
    scene = load_scene(scene_path)
    box, jar, plate = scene.objects
    assert box.mesh.file == str(files["box"]) and jar.pose.as_tuple() == (1.0, 1.0, 0.0)
    assert sorted(np.array(jar.size) * SCALE, reverse=True) == pytest.approx(expected["jar"],
                                                                             abs=MM)
    assert plate.mesh is None
    # a size agreeing with the mesh's is accepted, one contradicting it refused
    agreeing = {"name": "box_1", "mesh": "box.obj", "size": list(box.size)}
    scene_path.write_text(json.dumps({"objects": [agreeing]}))
    assert load_scene(scene_path).objects[0].size == box.size
    scene_path.write_text(json.dumps({"objects": [{**agreeing, "size": [0.5, 0.5]}]}))
    with pytest.raises(InvalidInputError, match="contradicts its mesh's footprint"):
        load_scene(scene_path)


def test_a_layout_with_a_transform_is_read_back_as_it_was_written(three, tmp_path):
    _, files, _, _ = three
    obj = object_from_mesh("ell_1", files["ell"]).model_copy(
        update={"pose": Pose(x=1.0, y=1.0, theta=0.3)})
    path = tmp_path / "layout.json"
    path.write_text(json.dumps({"objects": [obj.model_dump()]}))
    assert load_scene(path).objects[0] == obj


def test_a_mesh_file_gone_since_the_layout_is_one_line_naming_the_object(tmp_path):
    trimesh.creation.box([0.2, 0.1, 0.05]).export(tmp_path / "tray.obj")
    obj = object_from_mesh("tray_1", tmp_path / "tray.obj")
    (tmp_path / "tray.obj").unlink()
    with pytest.raises(InvalidInputError, match=r"^object 'tray_1': mesh .*tray.obj: no such"):
        placed_mesh(obj.mesh, obj.name)


def test_the_3d_render_draws_the_mesh_not_its_box(three):
    pytest.importorskip("pybullet")
    from setitup.render.scene3d import Renderer

    _, files, _, _ = three
    ell = object_from_mesh("ell_1", files["ell"]).model_copy(
        update={"pose": Pose(x=1.5, y=1.0, theta=0.0)})
    as_box = ell.model_copy(update={"mesh": None})
    renderer = Renderer()
    try:
        images = [renderer.render(Scene(objects=[o]), 160, 120).astype(int)
                  for o in (ell, as_box, ell)]
    finally:
        renderer.close()
    assert np.array_equal(images[0], images[2])
    # the L's missing corner shows the table where the box covers it
    assert (np.abs(images[0] - images[1]).sum(-1) > 30).sum() > 20


@pytest.mark.sim
def test_the_simulation_collides_a_mesh_object_as_its_hull(three):
    pytest.importorskip("pybullet")
    from setitup.robot.sim import SimSettings, Simulation

    _, files, _, _ = three
    ell = object_from_mesh("ell_1", files["ell"]).model_copy(
        update={"pose": Pose(x=1.5, y=1.0, theta=0.0)})
    sim = Simulation(Scene(objects=[ell]), SimSettings(frames=False))
    try:
        count, vertices = sim.p.getMeshData(sim.bodies["ell_1"], -1,
                                            physicsClientId=sim.client)
        pose, _, tilt = sim.pose("ell_1")
        com = sim.com["ell_1"]
    finally:
        sim.close()
    hull = hull_in_object_frame(ell)
    assert count == len(hull) != 8  # the L's hull, not a box
    # Bullet gives the shape's vertices about the centre of mass
    gaps = np.linalg.norm((np.array(vertices) + com)[:, None] - hull[None], axis=-1)
    assert gaps.min(0).max() < 1e-4 and gaps.min(1).max() < 1e-4
    assert tilt < 1 and pose[:2] == pytest.approx([1.5, 1.0], abs=0.01)  # at rest, upright


@pytest.mark.integration
def test_three_meshes_arrange_on_their_footprints_and_the_layout_records_them(three, tmp_path):
    import setitup

    _, files, expected, _ = three
    jar = f"{files['jar']}@y"
    result = setitup.arrange(family="dining", instruction="dinner for one", seed=0,
                             objects=["serving_plate_1", f"box_1:{files['box']}",
                                      f"glass_1:{jar}", f"ell_1:{files['ell']}"],
                             candidates=4)
    result.save(tmp_path, renders=False)
    doc = json.loads((tmp_path / "layout.json").read_text())
    by_name = {o["name"]: o for o in doc["objects"]}
    assert by_name["serving_plate_1"]["mesh"] is None
    for name, key in (("box_1", "box"), ("glass_1", "jar"), ("ell_1", "ell")):
        entry = by_name[name]
        assert entry["mesh"]["file"] == str(files[key]) and len(entry["mesh"]["transform"]) == 4
        sides = sorted((entry["size"][0] * SCALE, entry["size"][1] * SCALE), reverse=True)
        assert sides == pytest.approx(expected[key], abs=MM)
    scene = load_scene(tmp_path / "layout.json")
    for obj in scene.objects:
        if obj.mesh is not None:
            assert_on_its_footprint(obj)
