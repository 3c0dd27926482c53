"""Stage physics: recognise boxes and spheres among convex collision pieces, so MuJoCo can use its
analytic colliders (exact, faster and steadier at rest than mesh–mesh contacts)."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np

_ORTHO_TOL = 1e-6  # |cos| between box edges
_SPHERE_TOL = 0.02  # spread of vertex radii, relative to the mean radius
_SPHERE_EXTENT = 0.95  # every half-extent of a sphere's box is about its radius
_MIN_SPHERE_VERTS = 30  # fewer vertices: a polyhedron, keep it a mesh
_MIN_THICKNESS = 1e-3  # m: a thinner collision piece is flat to qhull (a picture's canvas)


@dataclass(frozen=True)
class Shape:
    """One collision piece as MuJoCo will see it, in the model's local frame."""

    kind: str  # "box" | "sphere" | "mesh"
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    size: tuple[float, float, float] = (0.0, 0.0, 0.0)  # box half-extents, or (radius, 0, 0)
    volume: float = 0.0
    centroid: tuple[float, float, float] = (0.0, 0.0, 0.0)  # centre of mass at uniform density
    mesh_key: str = ""  # content hash of the mesh (meshes are shared between geoms by it)


def mesh_key(mesh) -> str:
    """A content hash of a trimesh's vertices and faces: equal meshes share one MuJoCo asset."""
    h = hashlib.blake2b(digest_size=12)
    h.update(np.ascontiguousarray(mesh.vertices, dtype=np.float64).tobytes())
    h.update(np.ascontiguousarray(mesh.faces, dtype=np.int64).tobytes())
    return h.hexdigest()


def classify(mesh, cache: dict[str, Shape] | None = None) -> Shape:
    """Box, sphere or general convex mesh; cached by content (many instances share pieces)."""
    key = mesh_key(mesh)
    if cache is not None and key in cache:
        return cache[key]
    verts = np.asarray(mesh.vertices, dtype=np.float64)
    shape = _as_box(verts) or _as_sphere(verts)
    if shape is None:
        faces = np.asarray(mesh.faces, dtype=np.int64)
        if _flat(verts, faces):  # MuJoCo cannot hull coplanar or collinear points: a thin box
            shape = _bounding_box(verts)
        else:
            volume, centroid = convex_mass(verts, faces)
            shape = Shape("mesh", volume=volume, centroid=centroid, mesh_key=key)
    if cache is not None:
        cache[key] = shape
    return shape


def convex_mass(verts: np.ndarray, faces: np.ndarray) -> tuple[float, tuple[float, float, float]]:
    """Volume and centroid of a convex piece from its own triangles: tetrahedra from an interior
    point to each face, sizes taken unsigned so face winding does not matter (measured: qhull via
    scipy costs ~1.7 ms a piece, trimesh's convex_hull 14 ms, this ~30 µs). A flat or open piece
    that encloses nothing gets its bounding box."""
    lo, hi = verts.min(axis=0), verts.max(axis=0)
    fallback = float(np.prod(np.maximum(hi - lo, 1e-3))), _floats((lo + hi) / 2.0)
    if len(faces) < 4:
        return fallback
    inner = verts.mean(axis=0)  # inside a convex piece
    tri = verts[faces] - inner
    vols = np.abs(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2]))) / 6.0
    volume = float(vols.sum())
    if not np.isfinite(volume) or volume <= 1e-12:
        return fallback
    centres = tri.sum(axis=1) / 4.0 + inner
    return volume, _floats((centres * vols[:, None]).sum(axis=0) / volume)


def _flat(verts: np.ndarray, faces: np.ndarray) -> bool:
    """Coplanar or collinear within _MIN_THICKNESS: MuJoCo's qhull cannot hull it."""
    if len(verts) < 4 or len(faces) < 4:
        return True
    centred = verts - verts.mean(axis=0)
    return float(np.linalg.svd(centred, compute_uv=False)[-1]) < _MIN_THICKNESS  # spread along the thinnest axis


def _bounding_box(verts: np.ndarray) -> Shape:
    """The oriented box around a flat piece (principal axes), at least _MIN_THICKNESS thick: a
    canvas becomes a thin slab, a wire a thin rod."""
    mean = verts.mean(axis=0)
    _, _, vt = np.linalg.svd(verts - mean)
    axes = vt.T.copy()
    if np.linalg.det(axes) < 0:
        axes[:, 2] = -axes[:, 2]
    local = (verts - mean) @ axes
    lo, hi = local.min(axis=0), local.max(axis=0)
    half = np.maximum((hi - lo) / 2.0, _MIN_THICKNESS / 2.0)
    centre = mean + axes @ ((lo + hi) / 2.0)
    return Shape("box", _floats(centre), _quat_of(axes), _floats(half), float(8 * half.prod()), _floats(centre))


def _as_box(verts: np.ndarray) -> Shape | None:
    """Eight corners spanned by three orthogonal edges from one corner: a (rotated) box."""
    if len(verts) != 8:
        return None
    rel = verts - verts[0]
    edges = _orthogonal_triple(rel[1:])
    if edges is None:
        return None
    lengths = np.linalg.norm(edges, axis=1)
    axes = edges / lengths[:, None]
    corners = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], dtype=np.float64) @ edges
    scale = float(lengths.max())
    for c in corners:  # every corner sum must be a vertex
        if np.min(np.linalg.norm(rel - c, axis=1)) > 1e-6 * scale:
            return None
    if np.linalg.det(axes) < 0:  # keep a right-handed frame
        axes[2] = -axes[2]
    centre = verts.mean(axis=0)
    return Shape(
        "box", _floats(centre), _quat_of(axes.T), _floats(lengths / 2.0), float(np.prod(lengths)), _floats(centre)
    )


def _orthogonal_triple(rel: np.ndarray) -> np.ndarray | None:
    """Three mutually orthogonal vectors among a corner's seven neighbours: the box edges."""
    from itertools import combinations

    lengths = np.linalg.norm(rel, axis=1)
    if lengths.min() <= 1e-9:
        return None
    unit = rel / lengths[:, None]
    for i, j, k in combinations(range(len(rel)), 3):
        if max(abs(unit[i] @ unit[j]), abs(unit[i] @ unit[k]), abs(unit[j] @ unit[k])) < _ORTHO_TOL:
            return rel[[i, j, k]].copy()
    return None


def _as_sphere(verts: np.ndarray) -> Shape | None:
    """Every vertex at the same distance from the bounding-box centre: a tessellated sphere."""
    if len(verts) < _MIN_SPHERE_VERTS:
        return None
    centre = (verts.max(axis=0) + verts.min(axis=0)) / 2.0
    radii = np.linalg.norm(verts - centre, axis=1)
    mean = float(radii.mean())
    if mean <= 0.0 or float(radii.max() - radii.min()) > _SPHERE_TOL * mean:
        return None
    # A cylinder's rim vertices are equidistant from its centre too; a sphere's box is a cube of
    # side 2r (measured: ≥ 0.97 r on every axis for icospheres and trimesh UV spheres).
    if float(((verts.max(axis=0) - verts.min(axis=0)) / 2.0).min()) < _SPHERE_EXTENT * mean:
        return None
    return Shape(
        "sphere",
        _floats(centre),
        size=(mean, 0.0, 0.0),
        volume=float(4.0 / 3.0 * np.pi * mean**3),
        centroid=_floats(centre),
    )


def _floats(v) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def _quat_of(rot: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z) of a rotation matrix, w ≥ 0."""
    from .mujoco_setup import load_mujoco

    q = np.zeros(4)
    load_mujoco().mju_mat2Quat(q, np.ascontiguousarray(rot, dtype=np.float64).reshape(9))
    if q[0] < 0:
        q = -q
    return tuple(float(v) for v in q)
