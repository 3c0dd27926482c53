"""Stage layout: world-space boxes — the tight box of a placed instance and the Box value the
geometric predicates read (DESIGN §5: boxes are the transformed points of the visible meshes)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Box:
    """An axis-aligned world box; the predicates of `stdlib_relations` take these."""

    lo: tuple[float, float, float]
    hi: tuple[float, float, float]

    @property
    def c(self) -> tuple[float, float, float]:
        return tuple((a + b) / 2 for a, b in zip(self.lo, self.hi))

    def size(self, axis: int) -> float:
        return self.hi[axis] - self.lo[axis]

    def inside_xy(self, p, margin: float = 0.01) -> bool:
        return all(self.lo[i] - margin <= p[i] <= self.hi[i] + margin for i in (0, 1))

    def overlap(self, other: "Box", axis: int) -> float:
        """Length of the overlap of the two ranges on `axis` (negative: the gap between them)."""
        return min(self.hi[axis], other.hi[axis]) - max(self.lo[axis], other.lo[axis])

    def volume(self) -> float:
        return max(0.0, self.size(0)) * max(0.0, self.size(1)) * max(0.0, self.size(2))

    @staticmethod
    def of(lo, hi) -> "Box":
        return Box(tuple(float(v) for v in lo), tuple(float(v) for v in hi))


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


def box_of(placed) -> Box:
    lo, hi = world_box(placed)
    return Box(lo, hi)


def _unit(q):
    n = sum(c * c for c in q) ** 0.5 or 1.0
    return tuple(c / n for c in q)
