"""USD, as ``usd-core`` (``pxr``) writes and reads it: one self-contained ``scene.usda``, z up,
metres, with UsdPhysics (what Isaac Sim reads).

``/World`` (the default prim) holds a physics scene and one ``Xform`` per body, named after it
(a name USD cannot take, e.g. with ``-``, has the other characters turned to ``_``; the
layout's name is kept in the prim's ``customData`` as ``setitup:name``). Each body's
transform is its world pose; under it ``visual`` is its mesh and ``collision`` its convex
hull (purpose ``guide``, ``convexHull`` approximation). Objects are rigid bodies with their mass,
centre of mass and principal inertia; the table has collision only (static).
"""

from __future__ import annotations

import numpy as np

from setitup.export.scene import Body, ExportScene, safe_name

ROOT = "/World"


def _matrix(pose: np.ndarray):
    from pxr import Gf

    # USD's matrices act on row vectors: the transpose of ours.
    return Gf.Matrix4d(*[float(v) for v in np.asarray(pose).T.flatten()])


def _mesh(stage, path: str, mesh, rgba=None):
    from pxr import Gf, UsdGeom, Vt

    prim = UsdGeom.Mesh.Define(stage, path)
    prim.CreatePointsAttr(Vt.Vec3fArray([Gf.Vec3f(*map(float, v)) for v in mesh.vertices]))
    prim.CreateFaceVertexCountsAttr(Vt.IntArray([3] * len(mesh.faces)))
    prim.CreateFaceVertexIndicesAttr(Vt.IntArray([int(i) for i in np.ravel(mesh.faces)]))
    prim.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    if rgba is not None:
        prim.CreateDisplayColorAttr(Vt.Vec3fArray([Gf.Vec3f(*rgba[:3])]))
    return prim


def _principal(inertia: np.ndarray):
    """The principal moments and the rotation to their axes (a ``Gf.Quatf``)."""
    from pxr import Gf

    moments, axes = np.linalg.eigh(inertia)
    if np.linalg.det(axes) < 0:
        axes[:, 0] = -axes[:, 0]
    rotation = Gf.Matrix3d(*[float(v) for v in axes.T.flatten()])  # rows: the axes
    q = rotation.ExtractRotation().GetQuat()
    return moments, Gf.Quatf(float(q.GetReal()), Gf.Vec3f(*map(float, q.GetImaginary())))


def _body(stage, path: str, body: Body) -> None:
    from pxr import Gf, UsdGeom, UsdPhysics

    xform = UsdGeom.Xform.Define(stage, path)
    xform.AddTransformOp().Set(_matrix(body.pose))
    prim = xform.GetPrim()
    prim.SetCustomDataByKey("setitup:name", body.name)
    _mesh(stage, f"{path}/visual", body.visual, body.rgba)
    hull = _mesh(stage, f"{path}/collision", body.collision)
    hull.CreatePurposeAttr(UsdGeom.Tokens.guide)
    UsdPhysics.CollisionAPI.Apply(hull.GetPrim())
    UsdPhysics.MeshCollisionAPI.Apply(hull.GetPrim()).CreateApproximationAttr(
        UsdPhysics.Tokens.convexHull)
    if body.static:
        return
    UsdPhysics.RigidBodyAPI.Apply(prim)
    mass = UsdPhysics.MassAPI.Apply(prim)
    mass.CreateMassAttr(float(body.mass))
    mass.CreateCenterOfMassAttr(Gf.Vec3f(*map(float, body.com)))
    moments, axes = _principal(body.inertia)
    mass.CreateDiagonalInertiaAttr(Gf.Vec3f(*map(float, moments)))
    mass.CreatePrincipalAxesAttr(axes)


def files(scene: ExportScene) -> dict[str, bytes]:
    from pxr import Gf, Usd, UsdGeom, UsdPhysics

    stage = Usd.Stage.CreateInMemory("scene.usda")
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    world = UsdGeom.Xform.Define(stage, ROOT)
    stage.SetDefaultPrim(world.GetPrim())
    taken = {"physicsScene"}
    physics = UsdPhysics.Scene.Define(stage, f"{ROOT}/physicsScene")
    physics.CreateGravityDirectionAttr(Gf.Vec3f(0, 0, -1))
    physics.CreateGravityMagnitudeAttr(9.81)
    for body in scene.bodies:
        _body(stage, f"{ROOT}/{safe_name(body.name, taken)}", body)
    return {"scene.usda": stage.GetRootLayer().ExportToString().encode("utf-8")}
