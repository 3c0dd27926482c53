"""Stage layout: the geometry of a model the layout needs — hull points, solid pieces, SAT tests.

A model's tight box under any rotation is the box of its rotated visual vertices; the extreme
points of a linear map lie on the convex hull, so the hull's vertices give the same tight box
for a fraction of the cost. Solid pieces are the model's convex collision parts (a bowl's floor
and wall slabs, a table's top and legs): they decide whether a dependent fits on a chair seat,
inside a bowl or between a table's legs, where the model's box alone would say "no room".
"""

from __future__ import annotations

import numpy as np

EPS = 1e-3  # 1 mm: boxes closer than this touch, they do not interpenetrate


class Piece:
    """One convex solid: its points, its face planes (n·x + d ≤ 0 inside) and its box. A moved
    piece turns its planes only when a test needs them (most tests end at the points)."""

    __slots__ = ("points", "_planes", "_frame", "_sides", "lo", "hi", "box")

    def __init__(self, points: np.ndarray, planes: np.ndarray | None, lo=None, hi=None, frame=None) -> None:
        self.points = points
        self._planes = planes  # (F, 4): unit normal, offset; None until turned from `frame`
        self._frame = frame  # (local planes, rotation, position) of a moved piece
        self._sides = None  # (normals.T, offsets): views of the planes for the SAT products
        self.lo = np.minimum.reduce(points, 0) if lo is None else lo
        self.hi = np.maximum.reduce(points, 0) if hi is None else hi
        self.box = (tuple(self.lo.tolist()), tuple(self.hi.tolist()))  # fast reject, in Python floats

    @property
    def planes(self) -> np.ndarray:
        if self._planes is None:
            local, rot, pos = self._frame
            normals = local[:, :3] @ rot.T
            self._planes = np.column_stack([normals, local[:, 3] - normals @ pos])
        return self._planes

    def sides(self) -> tuple[np.ndarray, np.ndarray]:
        """The planes' normals (transposed) and offsets, as the separating-axis test multiplies them."""
        if self._sides is None:
            planes = self.planes
            self._sides = (planes[:, :3].T, planes[:, 3])
        return self._sides

    def moved(self, rot: np.ndarray, pos: np.ndarray) -> Piece:
        return Piece(self.points @ rot.T + pos, None, frame=(self.planes, rot, pos))

    def hits_piece(self, other: Piece, eps: float = EPS) -> bool:
        """Do two convex pieces interpenetrate by more than `eps`? Separating-axis test on the
        face normals of both (edge × edge axes left out: it may only err towards a hit)."""
        if not boxes_meet(self.box, other.box, eps):
            return False
        normals, offsets = self.sides()
        if (np.minimum.reduce(other.points @ normals + offsets, 0) >= -eps).any():
            return False
        normals, offsets = other.sides()
        return not bool((np.minimum.reduce(self.points @ normals + offsets, 0) >= -eps).any())


def boxes_meet(a, b, eps: float = EPS) -> bool:
    """Do two (lo, hi) tuples of floats overlap by more than `eps` on every axis?"""
    (a0, a1, a2), (b0, b1, b2) = a
    (c0, c1, c2), (d0, d1, d2) = b
    return a0 < d0 - eps and c0 < b0 - eps and a1 < d1 - eps and c1 < b1 - eps and a2 < d2 - eps and c2 < b2 - eps


def _corners(lo, hi) -> np.ndarray:
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])


def _piece(points: np.ndarray) -> Piece | None:
    pts = np.asarray(points, dtype=float)
    if len(pts) < 4:
        return None
    try:
        from scipy.spatial import ConvexHull

        hull = ConvexHull(pts)
        planes = np.unique(np.round(hull.equations, 9), axis=0)
        pts = pts[hull.vertices]
    except Exception:  # flat or degenerate: its box is the best convex stand-in
        planes = _box_planes(pts.min(0), pts.max(0))
    if len(planes) > len(_DOP):
        # A sphere's 320 faces make every test slow; the 26 planes of its k-DOP enclose it, so
        # a separation they prove is real (at worst a near miss counts as a touch).
        offsets = (pts @ _DOP.T).max(axis=0)
        planes = np.column_stack([_DOP, -offsets])
    return Piece(pts, planes, pts.min(0), pts.max(0))


def _dop_directions() -> np.ndarray:
    dirs = {tuple(v) for v in np.array(np.meshgrid([-1, 0, 1], [-1, 0, 1], [-1, 0, 1])).T.reshape(-1, 3) if any(v)}
    d = np.array(sorted(dirs), dtype=float)
    return d / np.linalg.norm(d, axis=1)[:, None]


_DOP = _dop_directions()


def _box_planes(lo, hi) -> np.ndarray:
    rows = []
    for axis in range(3):
        n = np.zeros(3)
        n[axis] = 1.0
        rows.append([*n, -hi[axis]])
        rows.append([*(-n), lo[axis]])
    return np.array(rows)


class Geom:
    """What the layout keeps of one model: hull points, local tight box, solid pieces."""

    def __init__(self, model) -> None:
        parts = [np.asarray(p.mesh.vertices, dtype=float) for p in model.parts if len(p.mesh.vertices)]
        verts = np.vstack(parts) if parts else _corners(*_dims_box(model.dims))
        self.points = _hull_points(verts)
        self.lo, self.hi = verts.min(0), verts.max(0)
        pieces = [_piece(np.asarray(m.vertices)) for m in model.collision]
        pieces = [p for p in pieces if p is not None]
        self.pieces = pieces or [
            _piece(self.points) or Piece(self.points, _box_planes(self.lo, self.hi), self.lo, self.hi)
        ]
        self.size = self.hi - self.lo
        self._ridge = False  # the band along its ridge, once layout.support asked (None: no ridge)

    def box(self, rot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tight box offsets (lo, hi) of the model turned by `rot`, relative to its origin."""
        pts = self.points @ rot.T
        return np.minimum.reduce(pts, 0), np.maximum.reduce(pts, 0)

    def footprint(self) -> float:
        """Largest horizontal size at zero rotation."""
        return float(max(self.size[0], self.size[1]))


def _dims_box(dims) -> tuple[np.ndarray, np.ndarray]:
    w, d, h = dims
    return np.array([-w / 2, -d / 2, 0.0]), np.array([w / 2, d / 2, h])


def _hull_points(verts: np.ndarray) -> np.ndarray:
    if len(verts) <= 16:
        return verts
    try:
        from scipy.spatial import ConvexHull

        return verts[ConvexHull(verts).vertices]
    except Exception:
        return verts


def fingerprint(model) -> tuple:
    """A cheap key under which two models have the same geometry (colour and mass do not matter),
    so a scene of 5,000 chairs computes one hull, not 5,000."""
    out = []
    for meshes in ([p.mesh for p in model.parts], list(model.collision)):
        for m in meshes:
            v = np.asarray(m.vertices)
            out.append((len(v), *np.round(v.sum(0), 7), float(np.round(np.abs(v).sum(), 7))))
        out.append(None)
    return tuple(out) + tuple(model.dims)


class GeomCache:
    """Geometry per model for one lay_out call (no state between compiles)."""

    def __init__(self) -> None:
        self._by_id: dict[int, tuple[object, Geom]] = {}
        self._by_print: dict[tuple, Geom] = {}

    def get(self, model) -> Geom:
        hit = self._by_id.get(id(model))
        if hit is not None and hit[0] is model:
            return hit[1]
        key = fingerprint(model)
        geom = self._by_print.get(key)
        if geom is None:
            geom = self._by_print[key] = Geom(model)
        self._by_id[id(model)] = (model, geom)
        return geom
