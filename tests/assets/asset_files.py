"""Asset test helpers: small model files (teapot-ish OBJ, GLB, USD) in known orientations, and manifests."""

from __future__ import annotations

from pathlib import Path

import numpy as np

# avdtc frame (x, y, z) → a file frame with Y up and the front at −Z: file = (−x, z, y).
Z_UP_TO_Y_UP_FRONT_MINUS_Z = np.array([[-1.0, 0, 0, 0], [0, 0, 1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])


def teapot_mesh():
    """A teapot in avdtc's frame: flat-bottomed body of revolution, spout towards −Y (the front),
    handle at +Y, a lid; 0.2 wide (x), ~0.27 deep (y), 0.175 high (z). Not convex."""
    import trimesh

    body = trimesh.creation.revolve(
        [(0, 0), (0.07, 0), (0.10, 0.06), (0.09, 0.13), (0.04, 0.16), (0, 0.16)], sections=32
    )
    spout = trimesh.creation.cylinder(radius=0.012, height=0.10)
    spout.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 3, (1, 0, 0)))
    spout.apply_translation((0, -0.10, 0.11))
    handle = trimesh.creation.box(extents=(0.02, 0.05, 0.09))
    handle.apply_translation((0, 0.10, 0.09))
    lid = trimesh.creation.cylinder(radius=0.03, height=0.02)
    lid.apply_translation((0, 0, 0.165))
    return trimesh.util.concatenate([body, spout, handle, lid])


def write_teapot_obj(folder: Path, name: str = "teapot.obj", units: float = 100.0, offset=(5.0, 3.0, -2.0)) -> Path:
    """The teapot as an OBJ in centimetres, Y up, front at −Z, off-centre: the loader must undo it all."""
    mesh = teapot_mesh()
    mesh.apply_transform(Z_UP_TO_Y_UP_FRONT_MINUS_Z)
    mesh.apply_scale(units)
    mesh.apply_translation(offset)
    folder.mkdir(parents=True, exist_ok=True)
    mesh.export(folder / name)
    return folder / name


def write_box_obj(folder: Path, name: str, extents=(0.3, 0.2, 0.1)) -> Path:
    """A box, Z-up extents given in avdtc order, written Y-up (file y = avdtc z)."""
    import trimesh

    mesh = trimesh.creation.box(extents=extents)
    mesh.apply_transform(Z_UP_TO_Y_UP_FRONT_MINUS_Z)
    folder.mkdir(parents=True, exist_ok=True)
    mesh.export(folder / name)
    return folder / name


def write_manifest(folder: Path, text: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "assets.toml"
    path.write_text(text, encoding="utf-8")
    return path


TEAPOT_ENTRY = """
[[model]]
noun = "teapot"
synonyms = ["kettle"]
file = "teapot.obj"
height = 0.25
up = "Y"
front = "-Z"
container = false
mass = 0.8
"""


def teapot_folder(folder: Path, extra: str = "") -> Path:
    write_teapot_obj(folder)
    write_manifest(folder, TEAPOT_ENTRY + extra)
    return folder


def write_usd_box(path: Path, meters_per_unit: float = 0.01, up: str = "Y", color=(0.8, 0.1, 0.1)) -> Path:
    """A USD stage: a default prim Xform (translated, scaled ×2) holding a 30 × 10 × 20-unit box
    mesh (x × up × front depth) with a displayColor, plus a second prim outside the default prim
    that must be ignored."""
    from pxr import Gf, Usd, UsdGeom

    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y if up == "Y" else UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, meters_per_unit)
    root = UsdGeom.Xform.Define(stage, "/Model")
    root.AddTranslateOp().Set(Gf.Vec3d(7, 8, 9))
    root.AddScaleOp().Set(Gf.Vec3f(2, 2, 2))
    stage.SetDefaultPrim(root.GetPrim())
    _usd_box(stage, "/Model/Body", (15, 5, 10) if up == "Y" else (15, 10, 5), color)
    _usd_box(stage, "/Elsewhere", (100, 100, 100), (0, 1, 0))
    stage.GetRootLayer().Save()
    return path


def _usd_box(stage, prim_path: str, half, color):
    from pxr import Gf, UsdGeom, Vt

    hx, hy, hz = half
    corners = [(x, y, z) for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    mesh = UsdGeom.Mesh.Define(stage, prim_path)
    mesh.CreatePointsAttr(Vt.Vec3fArray([Gf.Vec3f(*c) for c in corners]))
    mesh.CreateFaceVertexCountsAttr(Vt.IntArray([4] * 6))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray([i for q in quads for i in q]))
    mesh.CreateDisplayColorAttr(Vt.Vec3fArray([Gf.Vec3f(*color)]))
    return mesh
