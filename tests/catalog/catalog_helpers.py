"""Catalog test helpers: geometric checks on convex collision pieces."""

from __future__ import annotations


def inside_convex(mesh, point, eps=1e-9) -> bool:
    """Whether `point` is inside a convex mesh (behind every face plane)."""
    import numpy as np

    d = np.einsum("ij,ij->i", mesh.face_normals, np.asarray(point) - mesh.triangles[:, 0])
    return bool(np.all(d <= eps))
