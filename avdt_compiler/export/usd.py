"""Stage export: a Layout as a physics-ready USD stage (DESIGN §10), as usda, usdc or usdz bytes.

    /World                    Xform, kind assembly, the default prim
      PhysicsScene            gravity −Z 9.81 m/s²
      Looks/…                 UsdPreviewSurface and physics materials, shared
      Ground                  thin box mesh, top at z = 0, static collider
      Objects/<key>           one Xform per instance, siblings (never nested under supporters):
                                avdt:object, avdt:noun, avdt:instance, avdt:source, semantic labels,
                                translate + orient, RigidBodyAPI + MassAPI when dynamic
        <part>                visual Mesh per catalog part, displayColor, bound material
        collision/hull_<i>    guide-purpose convex Mesh, CollisionAPI (convexHull)
      Camera, Sun, Sky        a preview camera at −Y, a distant light and a dome light

Everything is written in layout order with rounded numbers and names derived from content, so the
same layout always gives the same bytes.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from pxr import Gf, Kind, Sdf, Tf, Usd, UsdGeom, UsdLux, UsdPhysics, UsdSemantics, Vt

from . import usd_geometry as geo
from .usd_materials import Looks, bind_physics, bind_visual
from .usd_package import stage_bytes

if TYPE_CHECKING:
    from ..layout.model import Layout, Placed

WORLD = Sdf.Path("/World")
OBJECTS = WORLD.AppendChild("Objects")
GRAVITY = 9.81
GROUND_THICKNESS = 0.1
GROUND_MARGIN = 1.0  # the ground reaches at least this far past every object
GROUND_COLOR = (0.42, 0.42, 0.4)
GROUND_FRICTION = 0.8
SEMANTIC_TAXONOMY = "class"


def export_usd(layout: "Layout", provenance: dict, fmt: str = "usda") -> bytes:
    """The stage of `layout` as `fmt` bytes ("usda", "usdc" or "usdz")."""
    return stage_bytes(build_stage(layout, provenance), fmt)


def build_stage(layout: "Layout", provenance: dict) -> Usd.Stage:
    """An in-memory stage holding `layout` as DESIGN §10 describes."""
    stage = Usd.Stage.CreateInMemory()
    _stage_metadata(stage, provenance, layout)
    world = UsdGeom.Xform.Define(stage, WORLD)
    Usd.ModelAPI(world).SetKind(Kind.Tokens.assembly)
    stage.SetDefaultPrim(world.GetPrim())
    _physics_scene(stage)
    looks = Looks(stage, str(WORLD.AppendChild("Looks")))
    lo, hi = geo.scene_bounds(layout)
    _ground(stage, layout, lo, hi, looks)
    objects = UsdGeom.Xform.Define(stage, OBJECTS)
    Usd.ModelAPI(objects).SetKind(Kind.Tokens.group)
    for name, placed in zip(prim_names([p.key for p in layout.placed]), layout.placed):
        _instance(stage, OBJECTS.AppendChild(name), placed, looks)
    _camera(stage, lo, hi)
    _lights(stage)
    return stage


def _stage_metadata(stage: Usd.Stage, provenance: dict, layout: "Layout") -> None:
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    UsdPhysics.SetStageKilogramsPerUnit(stage, 1.0)
    data = {str(k): v if isinstance(v, (bool, int, float)) else str(v) for k, v in provenance.items()}
    data["settled"] = bool(layout.settled)
    stage.GetRootLayer().customLayerData = dict(sorted(data.items()))


def prim_names(keys: list[str]) -> list[str]:
    """A valid, unique prim name per instance key ("apple#2" → apple_2), in order; a key whose name
    is taken (ids "a_1" and "a" with instances give "a_1_1" twice) gets a numbered suffix."""
    taken: set[str] = set()
    names = []
    for key in keys:
        base = Tf.MakeValidIdentifier(key.replace("#", "_")) or "object"
        name, n = base, 2
        while name in taken:
            name, n = f"{base}_{n}", n + 1
        taken.add(name)
        names.append(name)
    return names


def _physics_scene(stage: Usd.Stage) -> None:
    scene = UsdPhysics.Scene.Define(stage, WORLD.AppendChild("PhysicsScene"))
    scene.CreateGravityDirectionAttr(Gf.Vec3f(0.0, 0.0, -1.0))
    scene.CreateGravityMagnitudeAttr(GRAVITY)


def _instance(stage: Usd.Stage, path: Sdf.Path, placed: "Placed", looks: Looks) -> None:
    xform = UsdGeom.Xform.Define(stage, path)
    prim = xform.GetPrim()
    Usd.ModelAPI(prim).SetKind(Kind.Tokens.component)
    _identity(prim, placed)
    _set_pose(xform, *geo.pose(placed))
    model = placed.model
    part_names = prim_names([part.name or "part" for part in model.parts] + ["collision"])[:-1]
    for name, part in zip(part_names, model.parts):
        mesh = _mesh(stage, path.AppendChild(name), part.mesh, normals=True)
        mesh.CreateDisplayColorAttr(Vt.Vec3fArray([Gf.Vec3f(*geo.rounded(part.color, 4))]))
        bind_visual(mesh.GetPrim(), looks.visual(part.color, model.material))
    if model.collision:
        _colliders(stage, path.AppendChild("collision"), model.collision)
        bind_physics(prim, looks.physics(model.friction))
    if not placed.static:  # static objects are colliders without a body: they never move
        UsdPhysics.RigidBodyAPI.Apply(prim)
        UsdPhysics.MassAPI.Apply(prim).CreateMassAttr(round(float(model.mass), 6))


def _identity(prim: Usd.Prim, placed: "Placed") -> None:
    """The avdt: attributes and semantic labels that tie the prim back to the scene IR."""
    inst = placed.instance
    for name, value in (("avdt:object", inst.object_id), ("avdt:noun", inst.noun),
                        ("avdt:kind", placed.model.kind.name), ("avdt:source", inst.sentence or "")):
        prim.CreateAttribute(name, Sdf.ValueTypeNames.String, custom=True).Set(value)
    prim.CreateAttribute("avdt:instance", Sdf.ValueTypeNames.Int, custom=True).Set(int(inst.instance))
    if placed.model.placeholder:
        prim.CreateAttribute("avdt:placeholder", Sdf.ValueTypeNames.Bool, custom=True).Set(True)
    labels = list(dict.fromkeys([inst.noun, placed.model.kind.name]))  # noun first, no repeats
    UsdSemantics.LabelsAPI.Apply(prim, SEMANTIC_TAXONOMY).CreateLabelsAttr(Vt.TokenArray(labels))


def _set_pose(xform: UsdGeom.Xformable, t, q) -> None:
    xform.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble).Set(Gf.Vec3d(*map(float, t)))
    w, x, y, z = map(float, q)
    xform.AddOrientOp(UsdGeom.XformOp.PrecisionDouble).Set(Gf.Quatd(w, Gf.Vec3d(x, y, z)))


def _mesh(stage: Usd.Stage, path: Sdf.Path, tm, normals: bool) -> UsdGeom.Mesh:
    """A triangle Mesh of the trimesh `tm` with rounded points, extent and no subdivision."""
    import numpy as np

    mesh = UsdGeom.Mesh.Define(stage, path)
    points = Vt.Vec3fArray.FromNumpy(geo.rounded(tm.vertices).astype(np.float32))
    faces = np.asarray(tm.faces, dtype=np.int32)
    mesh.CreatePointsAttr(points)
    mesh.CreateFaceVertexCountsAttr(Vt.IntArray.FromNumpy(np.full(len(faces), 3, dtype=np.int32)))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(faces.ravel()))
    mesh.CreateExtentAttr(UsdGeom.Mesh.ComputeExtent(points))
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    if normals and len(faces):
        mesh.CreateNormalsAttr(Vt.Vec3fArray.FromNumpy(geo.corner_normals(tm).astype(np.float32)))
        mesh.SetNormalsInterpolation(UsdGeom.Tokens.faceVarying)
    return mesh


def _colliders(stage: Usd.Stage, path: Sdf.Path, pieces) -> None:
    """Guide-purpose convex meshes: invisible in renders and in the visual boxes, solid in physics.
    Several pieces keep a container hollow, so each is its own convex hull."""
    stage.DefinePrim(path, "Scope")
    for i, piece in enumerate(pieces):
        mesh = _mesh(stage, path.AppendChild(f"hull_{i}"), piece, normals=False)
        mesh.CreatePurposeAttr(UsdGeom.Tokens.guide)
        UsdPhysics.CollisionAPI.Apply(mesh.GetPrim())
        UsdPhysics.MeshCollisionAPI.Apply(mesh.GetPrim()).CreateApproximationAttr(UsdPhysics.Tokens.convexHull)


def _ground(stage: Usd.Stage, layout: "Layout", lo, hi, looks: Looks) -> None:
    """A thin box with its top at z = 0, covering the layout's ground and every object (plus a margin).
    It carries no avdt: attributes, so tools that collect instances skip it."""
    gx, gy = layout.ground
    x0, x1 = min(-gx / 2, lo[0] - GROUND_MARGIN), max(gx / 2, hi[0] + GROUND_MARGIN)
    y0, y1 = min(-gy / 2, lo[1] - GROUND_MARGIN), max(gy / 2, hi[1] + GROUND_MARGIN)
    corners = [(x, y, z) for z in (-GROUND_THICKNESS, 0.0) for y in (y0, y1) for x in (x0, x1)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    mesh = UsdGeom.Mesh.Define(stage, WORLD.AppendChild("Ground"))
    points = Vt.Vec3fArray([Gf.Vec3f(*map(float, geo.rounded(c))) for c in corners])
    mesh.CreatePointsAttr(points)
    mesh.CreateFaceVertexCountsAttr(Vt.IntArray([4] * len(quads)))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray([i for q in quads for i in q]))
    mesh.CreateExtentAttr(UsdGeom.Mesh.ComputeExtent(points))
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    mesh.CreateDisplayColorAttr(Vt.Vec3fArray([Gf.Vec3f(*GROUND_COLOR)]))
    bind_visual(mesh.GetPrim(), looks.visual(GROUND_COLOR, "ground"))
    UsdPhysics.CollisionAPI.Apply(mesh.GetPrim())
    UsdPhysics.MeshCollisionAPI.Apply(mesh.GetPrim()).CreateApproximationAttr(UsdPhysics.Tokens.convexHull)
    bind_physics(mesh.GetPrim(), looks.physics(GROUND_FRICTION))


def _look_at(xform: UsdGeom.Xformable, eye, target) -> None:
    """Pose `xform` at `eye` with its −Z axis (the view direction of USD cameras and distant lights)
    towards `target` and its +Y as close to world +Z as possible."""
    view = Gf.Matrix4d().SetLookAt(Gf.Vec3d(*map(float, eye)), Gf.Vec3d(*map(float, target)), Gf.Vec3d(0, 0, 1))
    to_world = view.GetInverse()
    q = to_world.ExtractRotationQuat()
    quat = geo.rounded([q.GetReal(), *q.GetImaginary()], 8)
    _set_pose(xform, geo.rounded(to_world.ExtractTranslation(), 4), quat)


def _camera(stage: Usd.Stage, lo, hi) -> None:
    frame = geo.camera_framing(lo, hi)
    camera = UsdGeom.Camera.Define(stage, WORLD.AppendChild("Camera"))
    camera.CreateProjectionAttr(UsdGeom.Tokens.perspective)
    camera.CreateFocalLengthAttr(geo.FOCAL_MM)
    camera.CreateHorizontalApertureAttr(geo.APERTURE_MM[0])
    camera.CreateVerticalApertureAttr(geo.APERTURE_MM[1])
    camera.CreateClippingRangeAttr(Gf.Vec2f(*frame["clip"]))
    _look_at(camera, frame["eye"], frame["target"])


def _lights(stage: Usd.Stage) -> None:
    """A sun from the viewer's upper left (shadows fall back and to the right) and a soft sky fill."""
    sun = UsdLux.DistantLight.Define(stage, WORLD.AppendChild("Sun"))
    sun.CreateIntensityAttr(3.0)
    sun.CreateAngleAttr(0.53)  # the sun's apparent diameter in degrees: soft-edged shadows
    _look_at(sun, (-0.45, -0.6, 1.0), (0.0, 0.0, 0.0))
    sky = UsdLux.DomeLight.Define(stage, WORLD.AppendChild("Sky"))
    sky.CreateIntensityAttr(0.4)
