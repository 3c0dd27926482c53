"""Stage layout: world-space boxes — the tight box of a placed instance and the Box value the
geometric predicates read (docs/architecture.md §5: boxes are the transformed points of the visible meshes)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Box:
    """An axis-aligned world box; the predicates of `stdlib_relations` take these.

    `front` is the instance's front direction on XY (its model's −Y turned by its pose), when
    known; `oriented` says its orientation is explicit (docs/architecture.md §14: it has a relation that orients
    it, or it stands against or hangs on a wall), so `own_frame` relations to it read its front.
    """

    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    front: tuple[float, float] | None = None
    oriented: bool = False

    @property
    def c(self) -> tuple[float, float, float]:
        return tuple((a + b) / 2 for a, b in zip(self.lo, self.hi))

    def size(self, axis: int) -> float:
        return self.hi[axis] - self.lo[axis]

    def inside_xy(self, p, margin: float = 0.01) -> bool:
        return all(self.lo[i] - margin <= p[i] <= self.hi[i] + margin for i in (0, 1))

    def overlap(self, other: Box, axis: int) -> float:
        """Length of the overlap of the two ranges on `axis` (negative: the gap between them)."""
        return min(self.hi[axis], other.hi[axis]) - max(self.lo[axis], other.lo[axis])

    def volume(self) -> float:
        return max(0.0, self.size(0)) * max(0.0, self.size(1)) * max(0.0, self.size(2))

    def gap_xy(self, other: Box) -> float:
        """Distance in plan between the two boxes (0 when they overlap on XY)."""
        dx = max(other.lo[0] - self.hi[0], self.lo[0] - other.hi[0], 0.0)
        dy = max(other.lo[1] - self.hi[1], self.lo[1] - other.hi[1], 0.0)
        return (dx * dx + dy * dy) ** 0.5

    @staticmethod
    def of(lo, hi, front=None, oriented: bool = False) -> Box:
        f = None if front is None else (float(front[0]), float(front[1]))
        return Box(tuple(float(v) for v in lo), tuple(float(v) for v in hi), f, oriented)


def front_of(rot) -> tuple[float, float]:
    """The unit front on XY of a rotation matrix (the model's −Y turned), (0, −1) when it points up."""
    fx, fy = -float(rot[0][1]), -float(rot[1][1])
    n = (fx * fx + fy * fy) ** 0.5
    return (fx / n, fy / n) if n > 1e-9 else (0.0, -1.0)


def world_points(placed):
    """The visual vertices of a `Placed` in world space (numpy array, N × 3)."""
    import numpy as np

    from .rotation import matrix

    pts = [np.asarray(p.mesh.vertices, dtype=float) for p in placed.model.parts if len(p.mesh.vertices)]
    if not pts:
        return np.zeros((0, 3))
    rot = matrix(_unit(placed.rotation))
    return np.vstack(pts) @ rot.T + np.asarray(placed.position, dtype=float)


def world_box(placed) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """Tight world box (lo, hi) of a `Placed`: the box of its transformed visual vertices."""
    pts = world_points(placed)
    if len(pts) == 0:
        p = tuple(float(v) for v in placed.position)
        return p, p
    return tuple(float(v) for v in pts.min(0)), tuple(float(v) for v in pts.max(0))


def box_of(placed, oriented: bool = False) -> Box:
    from .rotation import matrix

    lo, hi = world_box(placed)
    return Box(lo, hi, front_of(matrix(_unit(placed.rotation))), oriented)


def _unit(q):
    n = sum(c * c for c in q) ** 0.5 or 1.0
    return tuple(c / n for c in q)
