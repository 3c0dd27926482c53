"""Stage export (USD): stage shape, instance prims, world boxes, materials, colliders, physics APIs
and camera, on a hand-built layout (the scene builders here are shared with test_usd_files.py)."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest
import trimesh
from pxr import Gf, Sdf, Usd, UsdGeom, UsdPhysics, UsdSemantics, UsdShade

from avdt_compiler.catalog.kind_types import Kind, ObjectModel, Part
from avdt_compiler.export import export
from avdt_compiler.export.usd import build_stage, export_usd, prim_names
from avdt_compiler.export.usd_geometry import corner_normals, quat_matrix
from avdt_compiler.ir import Attributes, Settings, Span
from avdt_compiler.layout.poses import Layout, Placed
from avdt_compiler.options import Options
from avdt_compiler.resolve.graph import Instance

CHECK_GEOMETRY = Path("/work/shared/tools/check_geometry.py")
PROVENANCE = {"generator": "avdtc test", "seed": 7, "input": "scene.txt", "input_sha256": "0" * 64}


def box(extents, at=(0.0, 0.0, 0.0)):
    """A trimesh box of `extents` whose bottom centre is at `at` (the catalog's local-frame convention)."""
    m = trimesh.creation.box(extents=extents)
    m.apply_translation((at[0], at[1], at[2] + extents[2] / 2))
    return m


def model(name, parts, collision, mass, *, color=(0.7, 0.7, 0.7), material="plastic", placeholder=False):
    lo = np.min([p.mesh.bounds[0] for p in parts], axis=0)
    hi = np.max([p.mesh.bounds[1] for p in parts], axis=0)
    dims = tuple(float(v) for v in hi - lo)
    kind = Kind(name=name, dims=dims, material=material, color=color)
    return ObjectModel(
        kind=kind,
        dims=dims,
        parts=tuple(parts),
        collision=tuple(collision),
        color=color,
        material=material,
        friction=0.5,
        mass=mass,
        placeholder=placeholder,
    )


def table_model():
    top = box((1.2, 0.8, 0.05), (0, 0, 0.7))
    legs = [box((0.05, 0.05, 0.7), (sx * 0.55, sy * 0.35, 0)) for sx in (-1, 1) for sy in (-1, 1)]
    brown = (0.45, 0.28, 0.15)
    parts = [Part("top", top, brown)] + [Part(f"leg_{i}", m, brown) for i, m in enumerate(legs)]
    return model("table", parts, [top, *legs], 20.0, color=brown, material="wood")


def bowl_model():
    wall = trimesh.creation.annulus(r_min=0.09, r_max=0.1, height=0.07, sections=12)
    wall.apply_translation((0, 0, 0.045))
    floor = trimesh.creation.cylinder(radius=0.1, height=0.01, sections=12)
    floor.apply_translation((0, 0, 0.005))
    white = (0.9, 0.9, 0.85)
    pieces = [floor] + [
        box((0.02, 0.2, 0.08), (0.09, 0, 0)),
        box((0.02, 0.2, 0.08), (-0.09, 0, 0)),
        box((0.2, 0.02, 0.08), (0, 0.09, 0)),
        box((0.2, 0.02, 0.08), (0, -0.09, 0)),
    ]
    return model(
        "bowl", [Part("wall", wall, white), Part("floor", floor, white)], pieces, 0.4, color=white, material="ceramic"
    )


def apple_model():
    ball = trimesh.creation.icosphere(subdivisions=1, radius=0.04)
    ball.apply_translation((0, 0, 0.04))
    red = (0.8, 0.1, 0.1)
    return model("apple", [Part("fruit", ball, red)], [ball.convex_hull], 0.15, color=red, material="organic")


def lamp_model():
    shade = trimesh.creation.cone(radius=0.2, height=0.25, sections=12)
    return model("lamp", [Part("shade", shade, (0.9, 0.8, 0.3))], [shade.convex_hull], 1.2, material="metal")


def instance(object_id, n, noun=None, sentence=None):
    return Instance(
        key=f"{object_id}#{n}",
        object_id=object_id,
        noun=noun or object_id,
        instance=n,
        attributes=Attributes(),
        source=Span(start=0, end=5) if sentence else None,
        sentence=sentence,
    )


def yaw(deg):
    a = math.radians(deg) / 2
    return (math.cos(a), 0.0, 0.0, math.sin(a))


def scene_layout() -> Layout:
    """The golden scene: a table, a bowl on it, two apples in the bowl, a lamp hanging above, a
    placeholder on the floor; one turned, one tumbled, one static."""
    s1 = "On the table stands a bowl and in the bowl lie 2 apples."
    tumbled = (1.6, 0.4, -0.8, 1.0)  # not unit on purpose: the exporter normalises
    placed = [
        Placed(instance("table", 1, sentence="A table."), table_model(), (0.0, 0.0, 0.0), yaw(10)),
        Placed(instance("bowl", 1, sentence=s1), bowl_model(), (0.05, -0.02, 0.75), yaw(30)),
        Placed(instance("apple", 1, sentence=s1), apple_model(), (0.08, -0.03, 0.76), tumbled),
        Placed(instance("apple", 2, sentence=s1), apple_model(), (0.0, 0.0, 0.76)),
        Placed(
            instance("lamp", 1, sentence="A lamp hangs above the table."), lamp_model(), (0.0, 0.0, 1.6), static=True
        ),
        Placed(
            instance("gizmo", 1),
            model(
                "placeholder",
                [Part("box", box((0.3, 0.3, 0.3)), (1, 0, 1))],
                [box((0.3, 0.3, 0.3))],
                2.0,
                placeholder=True,
            ),
            (1.5, 0.5, 0.0),
        ),
    ]
    return Layout(placed=placed, settings=Settings(seed=7), seed=7)


def expected_box(p: Placed):
    q = np.asarray(p.rotation) / np.linalg.norm(p.rotation)
    pts = np.vstack([part.mesh.vertices for part in p.model.parts]) @ quat_matrix(q).T + p.position
    return pts.min(0), pts.max(0)


def usd_box(prim):
    lo = hi = None
    for sub in Usd.PrimRange(prim, Usd.TraverseInstanceProxies()):
        if not sub.IsA(UsdGeom.Mesh):
            continue
        if UsdGeom.Imageable(sub).ComputePurpose() not in (UsdGeom.Tokens.default_, UsdGeom.Tokens.render):
            continue
        m = np.array(UsdGeom.Xformable(sub).ComputeLocalToWorldTransform(Usd.TimeCode.Default()))
        w = np.asarray(UsdGeom.Mesh(sub).GetPointsAttr().Get(), dtype=float) @ m[:3, :3] + m[3, :3]
        lo = w.min(0) if lo is None else np.minimum(lo, w.min(0))
        hi = w.max(0) if hi is None else np.maximum(hi, w.max(0))
    return lo, hi


@pytest.fixture(scope="module")
def layout():
    return scene_layout()


@pytest.fixture(scope="module")
def stage(layout, tmp_path_factory):
    path = tmp_path_factory.mktemp("usd") / "scene.usda"
    path.write_bytes(export_usd(layout, PROVENANCE, "usda"))
    return Usd.Stage.Open(str(path))


def instance_prims(stage):
    return [p for p in stage.Traverse() if p.HasAttribute("avdt:object")]


def model_of(prim):
    """The instanceable child that carries an instance's geometry (its children are instance proxies)."""
    child = prim.GetChild("model")
    assert child.IsInstance()
    return child


def children(prim):
    """Children of a prim, instance proxies included (GetChildren stops at an instance)."""
    return prim.GetFilteredChildren(Usd.TraverseInstanceProxies(Usd.PrimDefaultPredicate))


def test_stage_metadata_and_provenance(stage):
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert UsdPhysics.GetStageKilogramsPerUnit(stage) == 1.0
    assert stage.GetDefaultPrim().GetPath() == Sdf.Path("/World")
    data = stage.GetRootLayer().customLayerData
    assert data["seed"] == 7 and data["input_sha256"] == "0" * 64 and data["generator"] == "avdtc test"
    scene = UsdPhysics.Scene(stage.GetPrimAtPath("/World/PhysicsScene"))
    assert tuple(scene.GetGravityDirectionAttr().Get()) == (0, 0, -1)
    assert scene.GetGravityMagnitudeAttr().Get() == pytest.approx(9.81)


def test_one_sibling_xform_per_instance_with_avdt_attributes(stage, layout):
    prims = instance_prims(stage)
    assert [str(p.GetPath()) for p in prims] == [
        f"/World/Objects/{n}" for n in ("table_1", "bowl_1", "apple_1", "apple_2", "lamp_1", "gizmo_1")
    ]
    assert all(p.IsA(UsdGeom.Xform) and p.GetParent().GetPath() == Sdf.Path("/World/Objects") for p in prims)
    for prim, placed in zip(prims, layout.placed):
        inst = placed.instance
        assert prim.GetAttribute("avdt:object").Get() == inst.object_id
        assert prim.GetAttribute("avdt:noun").Get() == inst.noun
        assert prim.GetAttribute("avdt:instance").Get() == inst.instance
        assert prim.GetAttribute("avdt:instance").GetTypeName() == Sdf.ValueTypeNames.Int
        assert prim.GetAttribute("avdt:source").Get() == (inst.sentence or "")
        labels = UsdSemantics.LabelsAPI(prim, "class").GetLabelsAttr().Get()
        assert list(labels) == list(dict.fromkeys([inst.noun, placed.model.kind.name]))
        assert [op.GetOpName() for op in UsdGeom.Xformable(prim).GetOrderedXformOps()] == [
            "xformOp:translate",
            "xformOp:orient",
        ]
    assert prims[-1].GetAttribute("avdt:placeholder").Get() is True
    assert not stage.GetPrimAtPath("/World/Ground").HasAttribute("avdt:object")


def test_visual_world_boxes_match_the_layout(stage, layout):
    for prim, placed in zip(instance_prims(stage), layout.placed):
        lo, hi = usd_box(prim)
        elo, ehi = expected_box(placed)
        np.testing.assert_allclose(lo, elo, atol=2e-5)
        np.testing.assert_allclose(hi, ehi, atol=2e-5)


def test_meshes_carry_extent_colour_material_and_no_subdivision(stage):
    for prim in instance_prims(stage):
        visual = [c for c in children(model_of(prim)) if c.IsA(UsdGeom.Mesh)]
        assert visual
        for m in map(UsdGeom.Mesh, visual):
            assert m.GetSubdivisionSchemeAttr().Get() == UsdGeom.Tokens.none
            assert len(m.GetExtentAttr().Get()) == 2 and len(m.GetDisplayColorAttr().Get()) == 1
            normals = UsdGeom.PrimvarsAPI(m).GetPrimvar("normals")  # indexed face-varying: one per corner
            assert normals.GetInterpolation() == UsdGeom.Tokens.faceVarying and normals.IsIndexed()
            flat = np.asarray(normals.ComputeFlattened(), dtype=float)
            assert len(flat) == len(m.GetFaceVertexIndicesAttr().Get()) > len(normals.Get())
            np.testing.assert_allclose(np.linalg.norm(flat, axis=1), 1.0, atol=1e-3)
            bound, _ = UsdShade.MaterialBindingAPI(m.GetPrim()).ComputeBoundMaterial()
            assert bound and bound.GetPrim().GetChild("PreviewSurface").IsValid()


def test_collision_meshes_are_guide_purpose_convex_colliders(stage, layout):
    for prim, placed in zip(instance_prims(stage), layout.placed):
        hulls = [p for p in Usd.PrimRange(prim, Usd.TraverseInstanceProxies()) if p.HasAPI(UsdPhysics.CollisionAPI)]
        assert len(hulls) == len(placed.model.collision)
        for h in hulls:
            assert UsdGeom.Imageable(h).ComputePurpose() == UsdGeom.Tokens.guide
            assert UsdPhysics.MeshCollisionAPI(h).GetApproximationAttr().Get() == UsdPhysics.Tokens.convexHull
    ground = stage.GetPrimAtPath("/World/Ground")
    assert ground.HasAPI(UsdPhysics.CollisionAPI) and not ground.HasAPI(UsdPhysics.RigidBodyAPI)
    assert UsdGeom.Mesh(ground).GetExtentAttr().Get()[1][2] == 0.0


def test_rigid_body_and_mass_only_on_dynamic_bodies(stage, layout):
    for prim, placed in zip(instance_prims(stage), layout.placed):
        assert prim.HasAPI(UsdPhysics.RigidBodyAPI) == (not placed.static)
        assert prim.HasAPI(UsdPhysics.MassAPI) == (not placed.static)
        if not placed.static:
            assert UsdPhysics.MassAPI(prim).GetMassAttr().Get() == pytest.approx(placed.model.mass)
    assert not any(p.HasAPI(UsdPhysics.RigidBodyAPI) for p in stage.Traverse() if not p.HasAttribute("avdt:object"))


def test_camera_looks_at_the_scene_from_the_viewer_side(stage, layout):
    cam = UsdGeom.Camera(stage.GetPrimAtPath("/World/Camera"))
    m = cam.ComputeLocalToWorldTransform(Usd.TimeCode.Default())
    eye = np.array(m.ExtractTranslation())
    forward = -np.array(m.ExtractRotationMatrix().GetRow(2))  # cameras look down their −Z
    los, his = zip(*(expected_box(p) for p in layout.placed))
    centre = (np.min(los, 0) + np.max(his, 0)) / 2
    assert eye[1] < centre[1] and eye[2] > centre[2]
    to_centre = (centre - eye) / np.linalg.norm(centre - eye)
    assert np.dot(forward, to_centre) > 0.999 and forward[2] < 0
    near, far = cam.GetClippingRangeAttr().Get()
    assert 0 < near < np.linalg.norm(centre - eye) < far
    frustum = cam.GetCamera(Usd.TimeCode.Default()).frustum
    to_ndc = frustum.ComputeViewMatrix() * frustum.ComputeProjectionMatrix()
    lo, hi = np.min(los, 0), np.max(his, 0)
    ndc = np.array(
        [
            list(to_ndc.Transform(Gf.Vec3d(x, y, z)))[:2]
            for x in (lo[0], hi[0])
            for y in (lo[1], hi[1])
            for z in (lo[2], hi[2])
        ]
    )
    assert np.abs(ndc).max() <= 0.86  # the whole scene in frame, with a margin
    assert np.abs(ndc).max() >= 0.8  # and filling it, not a speck in the middle
    assert stage.GetPrimAtPath("/World/Sun").GetTypeName() == "DistantLight"


def test_prim_names_are_valid_unique_and_deterministic():
    keys = ["a_1#1", "a#1", "a#11", "a_1#1", "café#1", "3d printer#2", "chair#1"]
    names = prim_names(keys)
    assert len(set(names)) == len(names) and names == prim_names(keys)
    assert all(Sdf.Path.IsValidIdentifier(n) for n in names)
    assert names[0] == "a_1_1" and names[-1] == "chair_1"


def test_dispatcher_rejects_unknown_formats(layout):
    with pytest.raises(ValueError):
        export("obj", layout, PROVENANCE, Options())


def test_shared_check_geometry_reads_the_boxes(layout, tmp_path):
    if not CHECK_GEOMETRY.exists():
        pytest.skip("shared tools not present")
    spec = importlib.util.spec_from_file_location("check_geometry", CHECK_GEOMETRY)
    cg = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cg)
    path = tmp_path / "scene.usda"
    path.write_bytes(export_usd(layout, PROVENANCE, "usda"))
    boxes = cg.boxes_from_usd(str(path))
    assert sorted(boxes) == ["apple", "bowl", "gizmo", "lamp", "table"] and len(boxes["apple"]) == 2
    for placed, b in zip(
        layout.placed, [boxes["table"][0], boxes["bowl"][0], *boxes["apple"], boxes["lamp"][0], boxes["gizmo"][0]]
    ):
        lo, hi = expected_box(placed)
        np.testing.assert_allclose(b.lo, lo, atol=2e-5)
        np.testing.assert_allclose(b.hi, hi, atol=2e-5)


def test_corner_normals_keep_box_edges_hard_and_spheres_smooth():
    cube = trimesh.creation.box(extents=(1, 1, 1))
    np.testing.assert_allclose(corner_normals(cube), np.repeat(cube.face_normals, 3, axis=0), atol=1e-4)
    ball = trimesh.creation.icosphere(subdivisions=2)
    radial = ball.vertices[ball.faces.ravel()]
    assert np.min(np.sum(corner_normals(ball) * radial, axis=1)) > 0.99


def test_corner_normals_survive_degenerate_faces(caplog):
    cube = trimesh.creation.box(extents=(1, 1, 1))
    faces = np.vstack([cube.faces, [[0, 0, 1]]])  # a sliver that names one vertex twice
    bad = trimesh.Trimesh(cube.vertices, faces, process=False)
    n = corner_normals(bad)
    assert n.shape == (3 * len(faces), 3) and np.all(np.isfinite(n))
    np.testing.assert_allclose(n[:-3], np.repeat(cube.face_normals, 3, axis=0), atol=1e-4)
    assert not [r for r in caplog.records if r.name.startswith("trimesh")]


def test_clashing_part_and_material_names_stay_distinct():
    """A part called "collision" must not merge with the collision scope, and two material words
    that sanitise to one name must give two materials."""
    a = model(
        "crate",
        [Part("collision", box((0.4, 0.4, 0.3)), (0.5, 0.3, 0.1))],
        [box((0.4, 0.4, 0.3))],
        3.0,
        material="stainless steel",
    )
    b = model(
        "crate",
        [Part("lid", box((0.4, 0.4, 0.3)), (0.5, 0.3, 0.1))],
        [box((0.4, 0.4, 0.3))],
        3.0,
        material="stainless_steel",
    )
    layout = Layout(
        placed=[Placed(instance("crate", 1), a, (0, 0, 0)), Placed(instance("crate", 2), b, (1, 0, 0))],
        settings=Settings(),
        seed=0,
    )
    stage = build_stage(layout, PROVENANCE)
    first = model_of(stage.GetPrimAtPath("/World/Objects/crate_1"))
    assert sorted(c.GetName() for c in children(first)) == ["collision", "collision_2"]
    assert first.GetChild("collision_2").IsA(UsdGeom.Mesh) and first.GetChild("collision").GetTypeName() == "Scope"
    bound = [
        UsdShade.MaterialBindingAPI(stage.GetPrimAtPath(p)).ComputeBoundMaterial()[0].GetPath()
        for p in ("/World/Objects/crate_1/model/collision_2", "/World/Objects/crate_2/model/lid")
    ]
    assert bound[0] != bound[1]


def test_each_distinct_model_is_one_prototype(stage, layout):
    """Native instancing: the two apples (two model objects with equal content) share one prototype,
    every other model has its own; the prototype library is abstract, so it is neither traversed
    nor rendered, and every instance's geometry is an instance of one of the prototypes."""
    assert len(stage.GetPrototypes()) == 5  # table, bowl, apple, lamp, placeholder
    library = stage.GetPrimAtPath("/World/Prototypes")
    assert library.IsAbstract() and library.GetSpecifier() == Sdf.SpecifierClass
    assert not any(p.GetPath().HasPrefix(library.GetPath()) for p in stage.Traverse())
    protos = {str(model_of(p).GetPrototype().GetPath()) for p in instance_prims(stage)}
    assert protos == {str(p.GetPath()) for p in stage.GetPrototypes()}
    apples = [model_of(p) for p in instance_prims(stage) if p.GetAttribute("avdt:object").Get() == "apple"]
    assert len(apples) == 2 and apples[0].GetPrototype() == apples[1].GetPrototype()
    layer = stage.GetRootLayer()
    assert len(layer.GetPrimAtPath("/World/Prototypes").nameChildren) == 5
    assert not any(c.IsA(UsdGeom.Mesh) for p in instance_prims(stage) for c in p.GetChildren())


def test_colliders_inside_prototypes_belong_to_the_instance_body(stage, layout):
    """UsdPhysics allows collision prims inside instanceable prototypes: each instance proxy's
    collider finds its rigid body at the instance Xform above it (the body is never inside the
    prototype), and a static instance's colliders have no body."""
    for prim, placed in zip(instance_prims(stage), layout.placed):
        hulls = [p for p in Usd.PrimRange(prim, Usd.TraverseInstanceProxies()) if p.HasAPI(UsdPhysics.CollisionAPI)]
        assert hulls and all(h.IsInstanceProxy() for h in hulls)
        for h in hulls:
            bodies = [a for a in _ancestors(h) if a.HasAPI(UsdPhysics.RigidBodyAPI)]
            assert bodies == ([prim] if not placed.static else [])
    for proto in stage.GetPrototypes():
        assert not any(p.HasAPI(UsdPhysics.RigidBodyAPI) for p in Usd.PrimRange(proto))


def _ancestors(prim):
    while prim.GetPath() != Sdf.Path.absoluteRootPath:
        prim = prim.GetParent()
        yield prim
