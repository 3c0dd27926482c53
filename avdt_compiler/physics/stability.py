"""Stage physics: keep models that real objects would keep standing from toppling over in MuJoCo.

The physics model spreads an object's mass evenly over its collision pieces. For most catalog
models that is fine, but some put their centre of mass outside their footprint: a desk lamp's arm
reaches beyond its base, a toilet's tank overhangs its pedestal, a bird stands on thin legs
(measured on the catalog: 9 of 208 models tipped over alone on the ground). Real objects of
those kinds stand by themselves (heavy bases, bolts, balance), so such a model gets its centre of
mass over the middle of its footprint, at the same height. Models with a rounded bottom (a
single lowest point) keep the even spread: they rock until they rest, as a real one would.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

FOOT_BAND = 0.01  # m, and at most 2 % of the height: vertices this close to the lowest one touch the ground
INSET = 0.15  # the centre of mass must lie inside the footprint shrunk by this fraction
MIN_FOOT_AREA = 1e-6  # m²: smaller footprints are points or lines (rounded bottoms)


@dataclass(frozen=True)
class Inertial:
    """Explicit body inertia: mass, centre of mass (model frame), principal moments."""

    mass: float
    com: tuple[float, float, float]
    inertia: tuple[float, float, float]


def even_com(shapes) -> np.ndarray:
    """Centre of mass of convex pieces (`shapes.Shape`) of equal density."""
    vols = np.array([max(s.volume, 1e-12) for s in shapes])
    centres = np.array([s.centroid for s in shapes], dtype=np.float64)
    return (centres * vols[:, None]).sum(axis=0) / vols.sum()


def footprint(pieces) -> np.ndarray | None:
    """XY corners (counter-clockwise) of the convex footprint the model stands on, or None when it
    touches the ground in a point or a line."""
    verts = np.vstack([np.asarray(p.vertices, dtype=np.float64) for p in pieces])
    z0, z1 = verts[:, 2].min(), verts[:, 2].max()
    low = verts[verts[:, 2] <= z0 + min(FOOT_BAND, 0.02 * (z1 - z0))][:, :2]
    if len(low) < 3:
        return None
    hull = _hull_2d(np.unique(np.round(low, 9), axis=0))
    if len(hull) < 3 or _area(hull) < MIN_FOOT_AREA:
        return None
    return hull


def _hull_2d(points: np.ndarray) -> np.ndarray:
    """Andrew's monotone chain on sorted unique points (a few dozen: cheaper than scipy's qhull,
    whose call overhead was most of this module's time)."""
    pts = [tuple(p) for p in points]  # np.unique sorted them by x, then y

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def half(seq):
        out = []
        for p in seq:
            while len(out) >= 2 and cross(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(pts) + half(reversed(pts)))


def _area(poly: np.ndarray) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return float(abs(x @ np.roll(y, -1) - y @ np.roll(x, -1)) / 2.0)


def _inside(poly: np.ndarray, point: np.ndarray) -> bool:
    """Is `point` inside the convex counter-clockwise polygon?"""
    edges = np.roll(poly, -1, axis=0) - poly
    rel = point - poly
    return bool((edges[:, 0] * rel[:, 1] - edges[:, 1] * rel[:, 0] >= 0).all())


def standing_inertial(pieces, shapes, mass: float) -> Inertial | None:
    """An explicit inertial with the centre of mass over the footprint, or None when the even
    spread already stands (the common case). `shapes` are the pieces' `shapes.classify` results."""
    if not pieces or mass <= 0:
        return None
    com = even_com(shapes)
    foot = footprint(pieces)
    if foot is None:
        return None
    centre = foot.mean(axis=0)
    shrunk = centre + (foot - centre) * (1.0 - INSET)
    if _inside(shrunk, com[:2]):
        return None
    lo = np.min([p.bounds[0] for p in pieces], axis=0)
    hi = np.max([p.bounds[1] for p in pieces], axis=0)
    dx, dy, dz = np.maximum(hi - lo, 1e-3)
    moments = (mass / 12.0 * (dy * dy + dz * dz), mass / 12.0 * (dx * dx + dz * dz), mass / 12.0 * (dx * dx + dy * dy))
    return Inertial(float(mass), (float(centre[0]), float(centre[1]), float(com[2])), tuple(float(v) for v in moments))
