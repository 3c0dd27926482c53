"""Stage catalog: convex collision pieces for a user's mesh — V-HACD decomposition, cached on disk.

Decomposing takes seconds, so the pieces are kept in the user's cache directory
(`$XDG_CACHE_HOME/avdtc/collision`, else `~/.cache/avdtc/collision`; asset folders may be
read-only), keyed by a hash of the triangles in the file's own frame and the settings below.
Scaling and turning a convex piece keeps it convex, so one decomposition serves every size and
axis convention of the same file. A mesh that is (nearly) convex is its own hull and skips the
decomposition; without the `vhacdx` package the hull stands in, with a warning.
"""

from __future__ import annotations

import hashlib
import os
import tempfile

import numpy as np
import trimesh

VERSION = 1  # bump when the settings or the method change: old cache entries are then ignored
VHACD = {"maxConvexHulls": 16, "resolution": 20000, "maxNumVerticesPerCH": 32}
CONVEX_ENOUGH = 0.97  # volume / hull volume above which a closed mesh collides as its hull


def cache_dir() -> str:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "avdtc", "collision")


def mesh_key(mesh: trimesh.Trimesh) -> str:
    h = hashlib.sha256()
    h.update(f"v{VERSION} {sorted(VHACD.items())}".encode())
    h.update(np.ascontiguousarray(mesh.vertices, dtype=np.float64).tobytes())
    h.update(np.ascontiguousarray(mesh.faces, dtype=np.int64).tobytes())
    return h.hexdigest()


def pieces(mesh: trimesh.Trimesh, method: str) -> tuple[list[trimesh.Trimesh], str | None]:
    """Convex pieces for `mesh` ("decompose" | "hull" | "box") and a warning, if any."""
    if method == "box":
        return [trimesh.creation.box(bounds=mesh.bounds)], None
    hull = mesh.convex_hull
    if method == "hull" or _nearly_convex(mesh, hull):
        return [hull], None
    key = mesh_key(mesh)
    path = os.path.join(cache_dir(), f"{key}.npz")
    cached = _read(path)
    if cached is not None:
        return cached, None
    try:
        found = _run_vhacd(mesh)
    except ImportError:
        return [hull], (
            "convex decomposition needs the 'vhacdx' package (pip install vhacdx): colliding as the convex hull"
        )
    found = [p for p in found if len(p.faces) >= 4 and p.volume > 0] or [hull]
    _write(path, found)
    return found, None


def _nearly_convex(mesh: trimesh.Trimesh, hull: trimesh.Trimesh) -> bool:
    return bool(mesh.is_watertight and hull.volume > 0 and abs(mesh.volume) / hull.volume >= CONVEX_ENOUGH)


def _run_vhacd(mesh: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    """V-HACD through vhacdx (the module attribute tests replace to count calls)."""
    from vhacdx import compute_vhacd

    # vhacdx takes faces as VTK cells: a count (3) before each triangle's indices.
    cells = np.column_stack((np.full(len(mesh.faces), 3), mesh.faces)).ravel().astype(np.uint32)
    out = []
    for verts, faces in compute_vhacd(np.asarray(mesh.vertices, np.float64), cells, **VHACD):
        faces = np.asarray(faces).reshape(-1, 4)[:, 1:] if np.asarray(faces).ndim == 1 else faces
        out.append(trimesh.Trimesh(verts, faces).convex_hull)
    return out


def _read(path: str) -> list[trimesh.Trimesh] | None:
    try:
        with np.load(path) as data:
            counts, verts, faces = data["counts"], data["vertices"], data["faces"]
    except (OSError, KeyError, ValueError):
        return None  # missing or damaged: decompose again
    out, v0, f0 = [], 0, 0
    for nv, nf in counts:
        out.append(trimesh.Trimesh(verts[v0 : v0 + nv], faces[f0 : f0 + nf], process=False))
        v0, f0 = v0 + nv, f0 + nf
    return out


def _write(path: str, found: list[trimesh.Trimesh]) -> None:
    """Atomically (a reader never sees half a file); a cache that cannot be written is skipped."""
    counts = np.array([(len(p.vertices), len(p.faces)) for p in found], np.int64)
    tmp = None
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            np.savez(
                f,
                counts=counts,
                vertices=np.vstack([p.vertices for p in found]),
                faces=np.vstack([p.faces for p in found]),
            )
        os.replace(tmp, path)
        tmp = None
    except OSError:
        pass
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)
