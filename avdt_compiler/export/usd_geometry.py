"""Stage export: the numeric side of the USD writer — rounded mesh arrays, crease normals, world
bounds and the framing of the preview camera (numpy only, no usd-core)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import trimesh

    from ..layout.poses import Layout, Placed

# Micrometres: far below anything a viewer or the geometry checks can see, far above the last-digit
# differences between CPUs, so golden files and byte-identical runs survive a change of machine.
DECIMALS = 6
NORMAL_DECIMALS = 4
CREASE_DEG = 40.0  # edges sharper than this stay hard (a box's corners); softer ones are smoothed

# The preview camera: a 35 mm lens on a 16:9 full-frame-width back, as a photographer of a room would use.
FOCAL_MM = 35.0
APERTURE_MM = (36.0, 20.25)
ELEVATION_DEG = 25.0  # raised above the scene, looking slightly down
FILL = 0.85  # the scene's box spans at most this fraction of the frame (a margin all round)
MIN_DISTANCE = 0.5  # metres: a lone cup is not filmed from 5 cm


def rounded(values, decimals: int = DECIMALS) -> np.ndarray:
    """`values` rounded to `decimals` places, with −0.0 turned into 0.0 so it prints as 0."""
    return np.round(np.asarray(values, dtype=float), decimals) + 0.0


def quat_matrix(q: tuple[float, float, float, float]) -> np.ndarray:
    """Rotation matrix (column-vector convention) of the quaternion (w, x, y, z); normalised first."""
    w, x, y, z = np.asarray(q, dtype=float) / (np.linalg.norm(q) or 1.0)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def pose(placed: Placed) -> tuple[np.ndarray, np.ndarray]:
    """The rounded translation and unit quaternion (w, x, y, z) the stage will carry for `placed`."""
    q = np.asarray(placed.rotation, dtype=float)
    q = q / (np.linalg.norm(q) or 1.0)
    if q[0] < 0:  # q and −q are the same rotation: keep one sign so the output is stable
        q = -q
    return rounded(placed.position), rounded(q, 8)


def world_points(placed: Placed) -> np.ndarray:
    """The visual vertices of `placed` in world space, computed from the rounded values the stage holds."""
    t, q = pose(placed)
    pts = [rounded(part.mesh.vertices) for part in placed.model.parts]
    if not pts:
        return np.zeros((0, 3))
    return np.vstack(pts) @ quat_matrix(q).T + t


def scene_bounds(layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """World box (lo, hi) of every visual mesh; a 1 m cube on the origin for an empty scene."""
    pts = [world_points(p) for p in layout.placed]
    pts = [p for p in pts if len(p)]
    if getattr(layout, "room", None) is not None:  # the whole interior, empty corners too
        W, D, H = layout.room.dims
        pts.append(np.array([[-W / 2, -D / 2, 0.0], [W / 2, D / 2, H]]))
    if not pts:
        return np.array([-0.5, -0.5, 0.0]), np.array([0.5, 0.5, 1.0])
    allp = np.vstack(pts)
    return allp.min(0), allp.max(0)


def camera_framing(lo: np.ndarray, hi: np.ndarray) -> dict:
    """Eye, target and clipping range of a camera at −Y (the viewer's side), raised ELEVATION_DEG and
    looking at the box centre, as close as it can be while every corner of the box stays inside FILL
    of the frame (solved per corner: depth ≥ lateral offset / (FILL · tan half-angle))."""
    centre = (lo + hi) / 2
    elev = math.radians(ELEVATION_DEG)
    forward = np.array([0.0, math.cos(elev), -math.sin(elev)])
    right, up = np.array([1.0, 0.0, 0.0]), np.array([0.0, math.sin(elev), math.cos(elev)])
    tan_w, tan_h = (a / 2 / FOCAL_MM for a in APERTURE_MM)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]) - centre
    need = np.maximum(np.abs(corners @ right) / (FILL * tan_w), np.abs(corners @ up) / (FILL * tan_h))
    dist = max(float(np.max(need - corners @ forward)), MIN_DISTANCE)
    eye = centre - dist * forward
    depths = dist + corners @ forward
    radius = float(np.linalg.norm(hi - lo)) / 2
    near = min(0.05, max(0.01, float(depths.min()) * 0.5))  # small: a user may fly the camera in
    far = float(depths.max()) + 2 * radius + 10.0  # the ground reaches beyond the objects
    return {"eye": rounded(eye, 4), "target": rounded(centre, 4), "clip": (round(near, 4), round(far, 2))}


def corner_normals(mesh: trimesh.Trimesh, crease_deg: float = CREASE_DEG) -> np.ndarray:
    """Face-varying normals (one per face corner, in face order): each corner averages the normals of
    the faces around its vertex that meet its own face at less than `crease_deg`, weighted by area.
    Shared-vertex boxes from trimesh would look like blobs with plain vertex normals, and cylinders
    faceted with face normals; this keeps both right."""
    faces = np.asarray(mesh.faces)
    fn = np.asarray(mesh.face_normals, dtype=float)
    area = np.asarray(mesh.area_faces, dtype=float)
    own = np.repeat(np.arange(len(faces)), 3)
    nb = _vertex_faces(faces.ravel(), own, len(mesh.vertices))[faces.ravel()]  # (3F, K), padded with −1
    valid = nb >= 0
    nbi = np.where(valid, nb, 0)
    nbn = fn[nbi]
    close = np.einsum("ckj,cj->ck", nbn, fn[own]) >= math.cos(math.radians(crease_deg))
    weight = np.where(valid & close, area[nbi], 0.0)
    n = np.einsum("ck,ckj->cj", weight, nbn)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.where(length > 1e-12, n / np.maximum(length, 1e-12), fn[own])
    return rounded(n, NORMAL_DECIMALS)


def _vertex_faces(corner_vertex: np.ndarray, corner_face: np.ndarray, n_vertices: int) -> np.ndarray:
    """(V, K) table of the faces around each vertex, padded with −1. trimesh's own `vertex_faces`
    logs a traceback and falls back to a slow loop on the degenerate faces some primitives have."""
    order = np.argsort(corner_vertex, kind="stable")
    vs, fs = corner_vertex[order], corner_face[order]
    counts = np.bincount(vs, minlength=n_vertices)
    starts = np.cumsum(counts) - counts
    table = np.full((n_vertices, max(int(counts.max(initial=0)), 1)), -1, dtype=np.int64)
    table[vs, np.arange(len(vs)) - starts[vs]] = fs
    return table
