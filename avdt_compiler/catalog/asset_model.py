"""Stage catalog: a user's model file normalised to avdtc's conventions — visual parts, collision, size.

The file's up axis turns to +Z and its front to −Y, its units become metres (a USD stage's
metersPerUnit, then the manifest's scale or sizes), and the tight box of its triangles is moved
so that its bottom centre is the origin: the box is then exactly [−w/2, w/2] × [−d/2, d/2] × [0, h]
(docs/architecture.md §2). One visual part per colour the file gives (else the manifest's colour, else grey);
collision from `decompose`. Imported lazily (numpy, trimesh).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import trimesh

from . import decompose
from .asset_manifest import AssetEntry
from .asset_mesh import AssetFileError, FileModel, read_model
from .kind_types import Part

GREY = (0.6, 0.6, 0.6)
MIN_EXTENT = 1e-6  # metres; a file flat along an axis has no box to fit
TARGET_AXES = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]).T  # images of x', front, up


@dataclass(frozen=True)
class AssetGeometry:
    """A normalised model at `dims`: parts and convex pieces in the local frame, plus what the
    exporters need to reference the file instead (`transform`: file → local, column vectors)."""

    parts: tuple[Part, ...]
    collision: tuple[trimesh.Trimesh, ...]
    dims: tuple[float, float, float]
    volume: float  # m³ of the closed mesh, else of the convex pieces
    transform: np.ndarray
    surface_height: float  # the first surface from above at the footprint centre, fraction of h
    usd_prim: str | None
    warnings: tuple[str, ...] = ()


def axes_rotation(up, front) -> np.ndarray:
    """The rotation taking the file's `up` to +Z and its `front` to −Y."""
    up, front = np.asarray(up, float), np.asarray(front, float)
    source = np.column_stack([np.cross(up, front), front, up])
    return TARGET_AXES @ source.T


def build(entry: AssetEntry) -> AssetGeometry:
    """Read and normalise `entry`'s file at the manifest's size; raises AssetFileError."""
    model = read_model(entry.file)
    turn = axes_rotation(entry.up or model.up, entry.front or model.front)
    linear = turn * (model.meters_per_unit * (entry.scale or 1.0))
    points = np.vstack([m.vertices for m in model.meshes]) @ linear.T
    extent = points.max(axis=0) - points.min(axis=0)
    if np.any(extent < MIN_EXTENT):
        axis = "xyz"[int(np.argmin(extent))]
        raise AssetFileError(f"it is flat along avdtc's {axis} axis (check 'up' and 'front'): no box to fit")
    factors = _size_factors(entry, extent)
    scaled = points * factors
    lo, hi = scaled.min(axis=0), scaled.max(axis=0)
    transform = np.eye(4)
    transform[:3, :3] = np.diag(factors) @ linear
    transform[:3, 3] = (-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2])
    return _assemble(entry, model, transform)


def _size_factors(entry: AssetEntry, extent: np.ndarray) -> np.ndarray:
    """Per-axis scale: given sizes exactly; the other axes by the geometric mean of those factors."""
    given = {i: size / extent[i] for i, size in enumerate(entry.sizes) if size is not None}
    if not given:
        return np.ones(3)
    mean = float(np.prod(list(given.values())) ** (1.0 / len(given)))
    return np.array([given.get(i, mean) for i in range(3)])


def _moved(vertices: np.ndarray, transform: np.ndarray) -> np.ndarray:
    return np.asarray(vertices, float) @ transform[:3, :3].T + transform[:3, 3]


def _assemble(entry: AssetEntry, model: FileModel, transform: np.ndarray) -> AssetGeometry:
    parts = _parts(entry, model, transform)
    verts = np.vstack([p.mesh.vertices for p in parts])
    lo, hi = verts.min(axis=0), verts.max(axis=0)
    dims = tuple(float(v) for v in hi - lo)
    raw = trimesh.Trimesh(np.vstack([m.vertices for m in model.meshes]), _stacked_faces(model), process=True)
    raw_pieces, warning = decompose.pieces(raw, entry.collision)
    collision = tuple(p for p in (_clipped(piece, transform, lo, hi) for piece in raw_pieces) if p is not None)
    whole = trimesh.util.concatenate([p.mesh for p in parts])
    volume = abs(float(whole.volume)) if whole.is_watertight else float(sum(p.volume for p in collision))
    top = first_hit_from_above(whole)
    return AssetGeometry(
        parts,
        collision,
        dims,
        volume,
        transform,
        (top / dims[2]) if top is not None else 1.0,
        model.usd_prim,
        (warning,) if warning else (),
    )


def _stacked_faces(model: FileModel) -> np.ndarray:
    out, offset = [], 0
    for m in model.meshes:
        out.append(m.faces + offset)
        offset += len(m.vertices)
    return np.vstack(out)


def _parts(entry: AssetEntry, model: FileModel, transform: np.ndarray) -> tuple[Part, ...]:
    """One part per colour (meshes sharing a colour are one part), named after the first mesh."""
    groups: dict[tuple, list] = {}
    for m in model.meshes:
        if len(m.faces):
            groups.setdefault(tuple(m.color or entry.color or GREY), []).append(m)
    parts, used = [], set()
    for color, meshes in groups.items():
        name = base = re.sub(r"\W+", "_", meshes[0].name).strip("_").lower() or "part"
        n = 2
        while name in used or name == "collision":
            name, n = f"{base}_{n}", n + 1
        used.add(name)
        offset, faces = 0, []
        for m in meshes:
            faces.append(m.faces + offset)
            offset += len(m.vertices)
        verts = _moved(np.vstack([m.vertices for m in meshes]), transform)
        parts.append(Part(name, trimesh.Trimesh(verts, np.vstack(faces), process=False), color))
    return tuple(parts)


def _clipped(piece: trimesh.Trimesh, transform: np.ndarray, lo, hi) -> trimesh.Trimesh | None:
    """A convex piece moved into the local frame and kept inside the visual box: a piece that
    pokes out below the bottom would lift the model off what it stands on."""
    verts = np.clip(_moved(piece.vertices, transform), lo, hi)
    try:
        hull = trimesh.Trimesh(verts, piece.faces, process=False).convex_hull
    except Exception:  # noqa: BLE001 - a piece flattened by the clip has no hull
        return None
    return hull if hull.volume > 1e-12 else None


def first_hit_from_above(mesh: trimesh.Trimesh, x: float = 0.0, y: float = 0.0) -> float | None:
    """The height of the highest triangle above (x, y): a table's top, a chair's seat, a bowl's
    inner bottom. None when the vertical line misses every triangle."""
    tri = np.asarray(mesh.triangles, float)
    a, b, c = tri[:, 0, :2] - (x, y), tri[:, 1, :2] - (x, y), tri[:, 2, :2] - (x, y)
    d = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    ok = np.abs(d) > 1e-15
    # barycentric weights of the origin in each triangle's XY projection
    w1 = np.where(ok, (a[:, 1] * c[:, 0] - a[:, 0] * c[:, 1]) / np.where(ok, d, 1), -1)
    w2 = np.where(ok, (a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]) / np.where(ok, d, 1), -1)
    w0 = 1 - w1 - w2
    inside = ok & (w0 >= -1e-9) & (w1 >= -1e-9) & (w2 >= -1e-9)
    if not inside.any():
        return None
    z = w0 * tri[:, 0, 2] + w1 * tri[:, 1, 2] + w2 * tri[:, 2, 2]
    return float(z[inside].max())


def resized(geo: AssetGeometry, dims: tuple[float, float, float]) -> AssetGeometry:
    """The same model stretched onto other dims (a size word, explicit dimensions)."""
    if np.allclose(dims, geo.dims, rtol=0, atol=1e-12):
        return geo
    k = np.array(dims) / np.array(geo.dims)
    scale = np.diag([*k, 1.0])

    def moved(mesh):
        out = mesh.copy()
        out.apply_transform(scale)
        return out

    parts = tuple(Part(p.name, moved(p.mesh), p.color) for p in geo.parts)
    return AssetGeometry(
        parts,
        tuple(moved(c) for c in geo.collision),
        tuple(float(v) for v in dims),
        geo.volume * float(np.prod(k)),
        scale @ geo.transform,
        geo.surface_height,
        geo.usd_prim,
        geo.warnings,
    )
