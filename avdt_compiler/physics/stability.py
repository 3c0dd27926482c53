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

FOOT_BAND = 0.01  # m: collision vertices this close to the lowest one touch the ground
INSET = 0.15  # the centre of mass must lie inside the footprint shrunk by this fraction
MIN_FOOT_AREA = 1e-6  # m²: smaller footprints are points or lines (rounded bottoms)


@dataclass(frozen=True)
class Inertial:
    """Explicit body inertia: mass, centre of mass (model frame), principal moments."""

    mass: float
    com: tuple[float, float, float]
    inertia: tuple[float, float, float]


def even_com(pieces) -> np.ndarray:
    """Centre of mass of convex pieces of equal density."""
    vols = np.array([max(abs(float(p.volume)), 1e-12) for p in pieces])
    centres = np.array([p.center_mass if p.is_watertight else p.bounds.mean(axis=0) for p in pieces])
    return (centres * vols[:, None]).sum(axis=0) / vols.sum()


def footprint(pieces) -> np.ndarray | None:
    """XY corners (counter-clockwise) of the convex footprint the model stands on, or None when it
    touches the ground in a point or a line."""
    from scipy.spatial import ConvexHull, QhullError

    verts = np.vstack([np.asarray(p.vertices, dtype=np.float64) for p in pieces])
    low = verts[verts[:, 2] <= verts[:, 2].min() + FOOT_BAND][:, :2]
    if len(low) < 3:
        return None
    try:
        hull = ConvexHull(low)
    except QhullError:  # collinear points: a line
        return None
    if hull.volume < MIN_FOOT_AREA:  # in 2-D, qhull's "volume" is the area
        return None
    return low[hull.vertices]


def _inside(poly: np.ndarray, point: np.ndarray) -> bool:
    """Is `point` inside the convex counter-clockwise polygon?"""
    edges = np.roll(poly, -1, axis=0) - poly
    rel = point - poly
    return bool((edges[:, 0] * rel[:, 1] - edges[:, 1] * rel[:, 0] >= 0).all())


def standing_inertial(pieces, mass: float) -> Inertial | None:
    """An explicit inertial with the centre of mass over the footprint, or None when the even
    spread already stands (the common case)."""
    if not pieces or mass <= 0:
        return None
    com = even_com(pieces)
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
