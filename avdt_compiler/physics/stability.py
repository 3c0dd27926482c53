"""Stage physics: keep models that real objects would keep standing from toppling over in MuJoCo.

The physics model spreads an object's mass evenly over its collision pieces. For most catalog
models that is fine, but some put their centre of mass outside their footprint: a desk lamp's arm
reaches beyond its base, a toilet's tank overhangs its pedestal, a bird stands on thin legs
(measured on the catalog: 9 of 208 models tipped over alone on the ground). Real objects of
those kinds stand by themselves (heavy bases, bolts, balance), so such a model gets its centre of
mass over the middle of its footprint, at the same height. Models with a rounded bottom (a
single lowest point) keep the even spread: they rock until they rest, as a real one would.

A centre of mass over the footprint is not enough for a model that stands on a point or a thin
line (the catalog's backpack is a rounded blob, its rabbit a ball of fur: measured, both fall over
alone on the ground). So while settling, a body the layout stood upright gets `keep_standing`
joints: it moves, falls and turns as freely as before but cannot tip over.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

FOOT_BAND = 0.01  # m, and at most 2 % of the height: vertices this close to the lowest one touch the ground
INSET = 0.15  # the centre of mass must lie inside the footprint shrunk by this fraction
MIN_FOOT_AREA = 1e-6  # m²: smaller footprints are points or lines (rounded bottoms)
TILT_LIMIT = 10.0  # degrees a body laid out upright may lean while it settles
# degrees a body laid out in a deliberate lean (Placed.keep_pose: flowers fanned out in a vase)
# may turn from it: their lean is already the look the layout chose, and a narrow vase holds them
KEPT_TILT = 4.0
UPRIGHT_SPRING = 1.0  # × m·g·h: the righting spring's stiffness, per radian of tilt
GRAVITY = 9.81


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


def keep_standing(body, name: str, mass: float, com_height: float, tilt: float = TILT_LIMIT) -> None:
    """Six joints in place of a free one for a body laid out upright: three slides and a yaw
    hinge move it as freely as before, two hinges about its own x and y axes tilt it by at most
    `tilt` (TILT_LIMIT), against a spring that rights it (to the pose it was laid out in: the
    joints are in its own frame, so a body laid out leaning is kept near that lean). The spring's stiffness m·g·h makes the upright
    pose stable even on a single point of contact (gravity's tipping torque about it is
    m·g·h·sin θ ≤ m·g·h·θ), so a catalog model with a rounded bottom (a backpack, a rabbit) stands
    as its real counterpart does; the damping is critical for a rod pivoting at its foot."""
    from .mujoco_setup import load_mujoco

    mujoco = load_mujoco()
    jt = mujoco.mjtJoint
    for axis, label in (((1, 0, 0), "x"), ((0, 1, 0), "y"), ((0, 0, 1), "z")):
        body.add_joint(name=f"{name}_slide{label}", type=jt.mjJNT_SLIDE, axis=list(axis))
    body.add_joint(name=f"{name}_yaw", type=jt.mjJNT_HINGE, axis=[0.0, 0.0, 1.0])
    h = max(com_height, 0.01)
    stiffness = UPRIGHT_SPRING * mass * GRAVITY * h
    damping = 2.0 * (stiffness * mass * h * h * 4.0 / 3.0) ** 0.5
    for axis, label in (((1, 0, 0), "x"), ((0, 1, 0), "y")):
        j = body.add_joint(
            name=f"{name}_tilt{label}",
            type=jt.mjJNT_HINGE,
            axis=list(axis),
            range=[-tilt, tilt],
            stiffness=[stiffness, 0.0, 0.0],
            damping=[damping, 0.0, 0.0],
        )
        j.limited = mujoco.mjtLimited.mjLIMITED_TRUE
