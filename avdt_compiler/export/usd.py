"""Stage export: a Layout as a physics-ready USD stage (docs/architecture.md §10), as usda, usdc or usdz bytes.

    /World                    Xform, kind assembly, the default prim
      PhysicsScene            gravity −Z 9.81 m/s²
      Looks/…                 UsdPreviewSurface and physics materials, shared
      Ground                  thin box mesh, top at z = 0, static collider
      Prototypes              a `class` prim: abstract, so neither traversed nor rendered by itself
        <model>               Xform, one per distinct model (prototypes.py), in the model's frame:
          <part>              visual Mesh per catalog part: indexed face-varying primvars:normals,
                              displayColor, bound material
          collision/hull_<i>  guide-purpose convex Mesh, CollisionAPI (convexHull)
      Objects/<name>          one Xform per instance, siblings (never nested under supporters):
                                avdt:object, avdt:noun, avdt:kind, avdt:instance, avdt:source,
                                semantic labels, translate + orient, RigidBodyAPI + MassAPI when
                                dynamic, the physics material
        model                 instanceable, references </World/Prototypes/<model>>: USD native
                              instancing, so the stage holds one prototype per distinct model
      Camera, Sun, Sky        a preview camera at −Y, a distant light and a dome light

Everything is written in layout order with rounded numbers and names derived from content, so the
same layout always gives the same bytes. Specs are authored in Sdf (see usd_sdf) and opened as a
stage at the end.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from pxr import Gf, Sdf, Usd, UsdGeom, Vt

from . import usd_geometry as geo
from .names import safe_names
from .prototypes import ModelKeys, Prototypes
from .usd_materials import Looks, bind_physics, bind_visual
from .usd_package import stage_bytes
from .usd_room import author_room
from .usd_sdf import T, apply_api, attr, prim, set_pose

if TYPE_CHECKING:
    from ..layout.poses import Layout, Placed

GRAVITY = 9.81
GROUND_THICKNESS = 0.1
GROUND_MARGIN = 1.0  # the ground reaches at least this far past every object
GROUND_COLOR = (0.42, 0.42, 0.4)
GROUND_FRICTION = 0.8
SEMANTIC_TAXONOMY = "class"


def export_usd(layout: Layout, provenance: dict, fmt: str = "usda") -> bytes:
    """The stage of `layout` as `fmt` bytes ("usda", "usdc" or "usdz"). A usdz package must be
    self-contained, so it inlines the users' USD models that usda/usdc reference."""
    return stage_bytes(build_stage(layout, provenance, reference_assets=fmt != "usdz"), fmt)


def build_stage(layout: Layout, provenance: dict, reference_assets: bool = True) -> Usd.Stage:
    """An in-memory stage holding `layout` as docs/architecture.md §10 describes; with `reference_assets`, a
    model from a user's USD file references that file (docs/assets.md) instead of inlining it."""
    layer = Sdf.Layer.CreateAnonymous("avdtc.usda")
    lo, hi = geo.scene_bounds(layout)
    with Sdf.ChangeBlock():
        _layer_metadata(layer, provenance, layout)
        world = prim(layer.pseudoRoot, "World", "Xform", kind="assembly")
        _physics_scene(world)
        looks = Looks(world)
        _ground(world, layout, lo, hi, looks)
        author_room(world, layout, looks)
        library = _Library(world, looks, reference_assets)
        objects = prim(world, "Objects", "Xform", kind="group")
        for name, placed in zip(safe_names([p.key for p in layout.placed]), layout.placed):
            _instance(objects, name, placed, looks, library)
        _camera(world, lo, hi)
        _lights(world)
    return Usd.Stage.Open(layer)


def _layer_metadata(layer: Sdf.Layer, provenance: dict, layout: Layout) -> None:
    root = layer.pseudoRoot
    root.SetInfo("upAxis", UsdGeom.Tokens.z)
    root.SetInfo("metersPerUnit", 1.0)
    root.SetInfo("kilogramsPerUnit", 1.0)
    layer.defaultPrim = "World"
    data = {str(k): v if isinstance(v, (bool, int, float)) else str(v) for k, v in provenance.items()}
    data["settled"] = bool(layout.settled)
    layer.customLayerData = dict(sorted(data.items()))


def prim_names(keys: list[str]) -> list[str]:
    """A valid, unique prim name per instance key, in order: the mangling every output shares (names.py)."""
    return safe_names(keys)


def _physics_scene(world: Sdf.PrimSpec) -> None:
    scene = prim(world, "PhysicsScene", "PhysicsScene")
    attr(scene, "physics:gravityDirection", T.Vector3f, Gf.Vec3f(0.0, 0.0, -1.0))
    attr(scene, "physics:gravityMagnitude", T.Float, GRAVITY)


def _instance(parent: Sdf.PrimSpec, name: str, placed: Placed, looks: Looks, library: _Library) -> None:
    """The instance's own Xform (identity, pose, body) and its instanceable reference to the model."""
    spec = prim(parent, name, "Xform", kind="component")
    _identity(spec, placed)
    set_pose(spec, *geo.pose(placed))
    model = placed.model
    holder = Sdf.PrimSpec(spec, "model", Sdf.SpecifierDef)
    holder.referenceList.Prepend(Sdf.Reference(primPath=library.prototype(model)))
    holder.instanceable = True
    if model.collision:  # binds the colliders inside the prototype, which inherit it through `model`
        bind_physics(spec, looks.physics(model.friction))
    if not placed.static:  # static objects are colliders without a body: they never move
        apply_api(spec, "PhysicsRigidBodyAPI", "PhysicsMassAPI")
        attr(spec, "physics:mass", T.Float, round(float(model.mass), 6))


class _Library:
    """The prototypes of one stage under /World/Prototypes, authored on first use."""

    def __init__(self, world: Sdf.PrimSpec, looks: Looks, reference_assets: bool) -> None:
        self.scope = Sdf.PrimSpec(world, "Prototypes", Sdf.SpecifierClass)
        self.looks, self.reference_assets = looks, reference_assets
        self.protos = Prototypes(ModelKeys(reference_assets))
        self.meshes = _MeshCache()

    def prototype(self, model) -> Sdf.Path:
        name, new = self.protos.name_of(model)
        path = self.scope.path.AppendChild(name)
        if new:
            spec = prim(self.scope, name, "Xform")
            if self.reference_assets and getattr(model, "asset_prim", None):
                _asset_reference(spec, model)
            else:
                _visual_parts(spec, model, self.looks, self.meshes)
            if model.collision:
                _colliders(prim(spec, "collision", "Scope"), model.collision, self.meshes)
        return path


def _visual_parts(spec: Sdf.PrimSpec, model, looks: Looks, meshes: _MeshCache) -> None:
    part_names = safe_names(["collision"] + [part.name or "part" for part in model.parts], frozenset())[
        1:
    ]  # scope first
    for part_name, part in zip(part_names, model.parts):
        mesh = meshes.author(prim(spec, part_name, "Mesh"), part.mesh, normals=True)
        attr(mesh, "primvars:displayColor", T.Color3fArray, Vt.Vec3fArray([Gf.Vec3f(*geo.rounded(part.color, 4))]))
        bind_visual(mesh, looks.visual(part.color, model.material))


def _asset_reference(spec: Sdf.PrimSpec, model) -> None:
    """The user's USD file by reference, its looks and detail kept: `asset` carries the matrix from
    the file's space to the model's frame; `file` references the file's prim, whose own transform
    stays (a local opinion on the referencing prim would replace it). The collision pieces are
    still authored here: they come from the same triangles."""
    holder = prim(spec, "asset", "Xform")
    matrix = np.array(model.asset_transform, dtype=float).T  # column vectors → USD's row vectors
    attr(holder, "xformOp:transform", T.Matrix4d, Gf.Matrix4d(*matrix.ravel().tolist()))
    attr(holder, "xformOpOrder", T.TokenArray, Vt.TokenArray(["xformOp:transform"]), uniform=True)
    file = prim(holder, "file")
    file.referenceList.Prepend(Sdf.Reference(model.asset_file, model.asset_prim))


def _identity(spec: Sdf.PrimSpec, placed: Placed) -> None:
    """The avdt: attributes and semantic labels that tie the prim back to the scene IR."""
    inst = placed.instance
    for name, value in (
        ("avdt:object", inst.object_id),
        ("avdt:noun", inst.noun),
        ("avdt:kind", placed.model.kind.name),
        ("avdt:source", inst.sentence or ""),
    ):
        attr(spec, name, T.String, value, custom=True)
    attr(spec, "avdt:instance", T.Int, int(inst.instance), custom=True)
    if placed.model.placeholder:
        attr(spec, "avdt:placeholder", T.Bool, True, custom=True)
    labels = list(dict.fromkeys([inst.noun, placed.model.kind.name]))  # noun first, no repeats
    apply_api(spec, f"SemanticsLabelsAPI:{SEMANTIC_TAXONOMY}")
    attr(spec, f"semantics:labels:{SEMANTIC_TAXONOMY}", T.TokenArray, Vt.TokenArray(labels))


class _MeshCache:
    """The Vt arrays of each trimesh, built once per export: instances of one object share their
    model, so a hundred chairs cost one conversion (keyed by identity; the layout outlives the call)."""

    def __init__(self) -> None:
        self._arrays: dict[tuple[int, bool], tuple] = {}

    def author(self, spec: Sdf.PrimSpec, tm, normals: bool) -> Sdf.PrimSpec:
        key = (id(tm), normals)
        if key not in self._arrays:
            self._arrays[key] = (tm, *_mesh_arrays(tm, normals))  # tm kept alive so its id stays unique
        _, points, counts, indices, extent, corner_normals = self._arrays[key]
        attr(spec, "points", T.Point3fArray, points)
        attr(spec, "faceVertexCounts", T.IntArray, counts)
        attr(spec, "faceVertexIndices", T.IntArray, indices)
        attr(spec, "extent", T.Float3Array, extent)
        attr(spec, "subdivisionScheme", T.Token, UsdGeom.Tokens.none, uniform=True)
        if corner_normals is not None:  # indexed: a box's 36 corners share 6 normals
            values, indices = corner_normals
            attr(spec, "primvars:normals", T.Normal3fArray, values, interpolation=UsdGeom.Tokens.faceVarying)
            attr(spec, "primvars:normals:indices", T.IntArray, indices)
        return spec


def _mesh_arrays(tm, normals: bool):
    """Rounded points, triangle counts and indices, extent and (optionally) crease normals of `tm`."""
    points = Vt.Vec3fArray.FromNumpy(geo.rounded(tm.vertices).astype(np.float32))
    faces = np.asarray(tm.faces, dtype=np.int32)
    counts = Vt.IntArray.FromNumpy(np.full(len(faces), 3, dtype=np.int32))
    indices = Vt.IntArray.FromNumpy(faces.ravel())
    extent = UsdGeom.Mesh.ComputeExtent(points)
    corner = None
    if normals and len(faces):
        unique, inverse = np.unique(geo.corner_normals(tm).astype(np.float32), axis=0, return_inverse=True)
        corner = (Vt.Vec3fArray.FromNumpy(unique), Vt.IntArray.FromNumpy(inverse.ravel().astype(np.int32)))
    return points, counts, indices, extent, corner


def _colliders(scope: Sdf.PrimSpec, pieces, meshes: _MeshCache) -> None:
    """Guide-purpose convex meshes: invisible in renders and in the visual boxes, solid in physics.
    Several pieces keep a container hollow, so each is its own convex hull."""
    attr(scope, "purpose", T.Token, UsdGeom.Tokens.guide, uniform=True)  # inherited by every hull below
    for i, piece in enumerate(pieces):
        mesh = meshes.author(prim(scope, f"hull_{i}", "Mesh"), piece, normals=False)
        _convex_collider(mesh)


def _convex_collider(mesh: Sdf.PrimSpec) -> None:
    apply_api(mesh, "PhysicsCollisionAPI", "PhysicsMeshCollisionAPI")
    attr(mesh, "physics:approximation", T.Token, "convexHull", uniform=True)


def _ground(world: Sdf.PrimSpec, layout: Layout, lo, hi, looks: Looks) -> None:
    """A thin box with its top at z = 0, covering the layout's ground and every object (plus a margin).
    It carries no avdt: attributes, so tools that collect instances skip it."""
    gx, gy = layout.ground
    x0, x1 = min(-gx / 2, lo[0] - GROUND_MARGIN), max(gx / 2, hi[0] + GROUND_MARGIN)
    y0, y1 = min(-gy / 2, lo[1] - GROUND_MARGIN), max(gy / 2, hi[1] + GROUND_MARGIN)
    corners = [(x, y, z) for z in (-GROUND_THICKNESS, 0.0) for y in (y0, y1) for x in (x0, x1)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    mesh = prim(world, "Ground", "Mesh")
    points = Vt.Vec3fArray([Gf.Vec3f(*map(float, geo.rounded(c))) for c in corners])
    attr(mesh, "points", T.Point3fArray, points)
    attr(mesh, "faceVertexCounts", T.IntArray, Vt.IntArray([4] * len(quads)))
    attr(mesh, "faceVertexIndices", T.IntArray, Vt.IntArray([i for q in quads for i in q]))
    attr(mesh, "extent", T.Float3Array, UsdGeom.Mesh.ComputeExtent(points))
    attr(mesh, "subdivisionScheme", T.Token, UsdGeom.Tokens.none, uniform=True)
    attr(mesh, "primvars:displayColor", T.Color3fArray, Vt.Vec3fArray([Gf.Vec3f(*GROUND_COLOR)]))
    bind_visual(mesh, looks.visual(GROUND_COLOR, "ground"))
    _convex_collider(mesh)
    bind_physics(mesh, looks.physics(GROUND_FRICTION))


def _look_at(spec: Sdf.PrimSpec, eye, target) -> None:
    """Pose `spec` at `eye` with its −Z axis (the view direction of USD cameras and distant lights)
    towards `target` and its +Y as close to world +Z as possible."""
    view = Gf.Matrix4d().SetLookAt(Gf.Vec3d(*map(float, eye)), Gf.Vec3d(*map(float, target)), Gf.Vec3d(0, 0, 1))
    to_world = view.GetInverse()
    q = to_world.ExtractRotationQuat()
    quat = geo.rounded([q.GetReal(), *q.GetImaginary()], 8)
    set_pose(spec, geo.rounded(to_world.ExtractTranslation(), 4), quat)


def _camera(world: Sdf.PrimSpec, lo, hi) -> None:
    frame = geo.camera_framing(lo, hi)
    camera = prim(world, "Camera", "Camera")
    attr(camera, "projection", T.Token, UsdGeom.Tokens.perspective)
    attr(camera, "focalLength", T.Float, geo.FOCAL_MM)
    attr(camera, "horizontalAperture", T.Float, geo.APERTURE_MM[0])
    attr(camera, "verticalAperture", T.Float, geo.APERTURE_MM[1])
    attr(camera, "clippingRange", T.Float2, Gf.Vec2f(*frame["clip"]))
    _look_at(camera, frame["eye"], frame["target"])


def _lights(world: Sdf.PrimSpec) -> None:
    """A sun from the viewer's upper left (shadows fall back and to the right) and a soft sky fill."""
    sun = prim(world, "Sun", "DistantLight")
    attr(sun, "inputs:intensity", T.Float, 3.0)
    attr(sun, "inputs:angle", T.Float, 0.53)  # the sun's apparent diameter in degrees: soft shadows
    _look_at(sun, (-0.45, -0.6, 1.0), (0.0, 0.0, 0.0))
    sky = prim(world, "Sky", "DomeLight")
    attr(sky, "inputs:intensity", T.Float, 0.4)
