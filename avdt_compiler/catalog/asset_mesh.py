"""Stage catalog: read a user's model file into triangle meshes in the file's own frame and units.

glTF/GLB, OBJ, STL, PLY and OFF go through trimesh; USD through usd-core, whose Mesh prims are
read with their world transforms (under the default prim when the file names one). Each mesh keeps
its colour when the file gives one (a material's base colour, a texture's mean, vertex colours,
a USD displayColor or bound UsdPreviewSurface). Imported lazily (trimesh, numpy, pxr are heavy).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# trimesh gives materials without a colour this grey; reading it as "no colour" lets the
# manifest's colour apply (a file that really asks for 40 % grey loses nothing visible).
_TRIMESH_DEFAULT_GREY = (102, 102, 102)


@dataclass(frozen=True)
class RawMesh:
    """Triangles in the file's frame (after the file's own node/prim transforms), file units."""

    name: str
    vertices: np.ndarray  # (n, 3) float64
    faces: np.ndarray  # (m, 3) int64
    color: tuple[float, float, float] | None  # linear RGB, None when the file gives none


@dataclass(frozen=True)
class FileModel:
    """What one file holds: its meshes and the conventions it declares or implies."""

    meshes: tuple[RawMesh, ...]
    up: tuple[float, float, float]  # the format's up axis (a USD stage's upAxis)
    front: tuple[float, float, float]
    meters_per_unit: float = 1.0
    usd_prim: str | None = None  # the prim a USD reference would target (None: not referencable)


class AssetFileError(Exception):
    """A file that cannot be read as a model; the message says why."""


# Conventions when the manifest does not say: glTF is Y-up with the front at +Z (its spec); OBJ
# exporters (Blender, Maya) write Y-up with the front at +Z too; STL/PLY/OFF usually come Z-up.
FORMAT_AXES = {
    ".glb": ((0, 1, 0), (0, 0, 1)),
    ".gltf": ((0, 1, 0), (0, 0, 1)),
    ".obj": ((0, 1, 0), (0, 0, 1)),
    ".stl": ((0, 0, 1), (0, -1, 0)),
    ".ply": ((0, 0, 1), (0, -1, 0)),
    ".off": ((0, 0, 1), (0, -1, 0)),
}


def read_model(path: str) -> FileModel:
    """The meshes of `path`; raises AssetFileError for a file that holds no readable triangles."""
    suffix = path[path.rfind(".") :].lower()
    try:
        model = _read_usd(path) if suffix.startswith(".usd") else _read_trimesh(path, suffix)
    except AssetFileError:
        raise
    except Exception as exc:  # noqa: BLE001 - parsers raise anything on a broken file
        raise AssetFileError(f"cannot read it: {type(exc).__name__}: {exc}".rstrip(": ")) from exc
    if not any(len(m.faces) for m in model.meshes):
        raise AssetFileError("it holds no triangles")
    return model


def _read_trimesh(path: str, suffix: str) -> FileModel:
    import trimesh

    scene = trimesh.load_scene(path)
    meshes = []
    for node in scene.graph.nodes_geometry:
        transform, geometry = scene.graph[node]
        mesh = scene.geometry[geometry]
        if not isinstance(mesh, trimesh.Trimesh) or not len(mesh.faces):
            continue  # points and paths have no surface
        verts = trimesh.transform_points(np.asarray(mesh.vertices, float), transform)
        meshes.append(RawMesh(str(geometry), verts, np.asarray(mesh.faces, np.int64), _visual_color(mesh.visual)))
    up, front = FORMAT_AXES[suffix]
    return FileModel(tuple(meshes), up, front)


def _visual_color(visual) -> tuple[float, float, float] | None:
    """A trimesh visual's main colour as linear RGB, or None."""
    material = getattr(visual, "material", None)
    if material is not None:
        return _material_color(material)
    if getattr(visual, "kind", None) in ("face", "vertex"):
        rgb = np.asarray(visual.main_color[:3], float)
        return tuple(_srgb_to_linear(rgb / 255.0))
    return None


def _material_color(material) -> tuple[float, float, float] | None:
    # glTF's baseColorFactor and an MTL's Kd are linear already; a texture is sRGB: take its mean.
    factor = getattr(material, "baseColorFactor", None)
    if factor is None and hasattr(material, "diffuse"):
        factor = material.diffuse
    if factor is not None and tuple(int(c) for c in factor[:3]) != _TRIMESH_DEFAULT_GREY:
        return tuple(round(float(c) / 255.0, 4) for c in factor[:3])
    image = getattr(material, "baseColorTexture", None) or getattr(material, "image", None)
    if image is not None:
        pixels = np.asarray(image.convert("RGB"), float).reshape(-1, 3) / 255.0
        return tuple(round(float(c), 4) for c in _srgb_to_linear(pixels).mean(axis=0))
    return None


def _srgb_to_linear(c):
    c = np.asarray(c, float)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _read_usd(path: str) -> FileModel:
    from pxr import Usd, UsdGeom

    stage = Usd.Stage.Open(path, load=Usd.Stage.LoadAll)
    if stage is None:
        raise AssetFileError("usd-core cannot open it")
    root = stage.GetDefaultPrim()
    roots = [p for p in stage.GetPseudoRoot().GetChildren() if p.IsActive() and not p.IsAbstract()]
    target = root if root else (roots[0] if len(roots) == 1 else None)
    start = target if target else stage.GetPseudoRoot()
    cache = UsdGeom.XformCache()
    meshes = [m for m in (_usd_mesh(p, cache) for p in _renderable_meshes(start)) if m is not None]
    up = (0.0, 0.0, 1.0) if UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z else (0.0, 1.0, 0.0)
    front = (0.0, -1.0, 0.0) if up[2] else (0.0, 0.0, 1.0)
    target_path = str(target.GetPath()) if target else None
    return FileModel(tuple(meshes), up, front, float(UsdGeom.GetStageMetersPerUnit(stage)), target_path)


def _renderable_meshes(start):
    """Visible Mesh prims below `start` (instance proxies included): render and default purpose,
    or the proxies when the file has nothing else."""
    from pxr import Usd, UsdGeom

    found: dict[str, list] = {"default": [], "render": [], "proxy": [], "guide": []}
    for prim in Usd.PrimRange(start, Usd.TraverseInstanceProxies()):
        if not prim.IsA(UsdGeom.Mesh):
            continue
        img = UsdGeom.Imageable(prim)
        if img.ComputeVisibility() == UsdGeom.Tokens.invisible:
            continue
        found.setdefault(str(img.ComputePurpose()), []).append(prim)
    return found["default"] + found["render"] or found["proxy"]


def _usd_mesh(prim, cache) -> RawMesh | None:
    from pxr import UsdGeom

    mesh = UsdGeom.Mesh(prim)
    points = mesh.GetPointsAttr().Get()
    counts = mesh.GetFaceVertexCountsAttr().Get()
    indices = mesh.GetFaceVertexIndicesAttr().Get()
    if not points or not counts or indices is None:
        return None
    faces = _triangulate(np.asarray(counts, np.int64), np.asarray(indices, np.int64))
    m = np.asarray(cache.GetLocalToWorldTransform(prim), float)  # row vectors: p' = p · M
    pts = np.asarray(points, float)
    verts = pts @ m[:3, :3] + m[3, :3]
    if np.linalg.det(m[:3, :3]) < 0:
        faces = faces[:, ::-1]  # a mirroring transform flips the winding
    if mesh.GetOrientationAttr().Get() == UsdGeom.Tokens.leftHanded:
        faces = faces[:, ::-1]
    return RawMesh(prim.GetName(), verts, faces, _usd_color(prim))


def _triangulate(counts: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """Fan triangles of each polygon (holes are ignored; polygons of < 3 corners skipped)."""
    tris = []
    start = 0
    for n in counts:
        poly = indices[start : start + n]
        start += n
        tris.extend((poly[0], poly[i], poly[i + 1]) for i in range(1, n - 1))
    return np.asarray(tris, np.int64).reshape(-1, 3)


def _usd_color(prim) -> tuple[float, float, float] | None:
    """The mesh's displayColor (its mean), else its bound UsdPreviewSurface's diffuseColor."""
    from pxr import UsdGeom, UsdShade

    primvar = UsdGeom.PrimvarsAPI(prim).GetPrimvar("displayColor")
    if primvar and primvar.HasAuthoredValue():
        colors = primvar.Get()
        if colors:
            return tuple(round(float(c), 4) for c in np.asarray(colors, float).reshape(-1, 3).mean(axis=0))
    material, _ = UsdShade.MaterialBindingAPI(prim).ComputeBoundMaterial()
    if material:
        shader = material.ComputeSurfaceSource()[0]
        diffuse = shader.GetInput("diffuseColor") if shader else None
        if diffuse and diffuse.Get() is not None:
            return tuple(round(float(c), 4) for c in diffuse.Get())
    return None
