"""Stage catalog: primitive part builders (box, cylinder, frustum, ellipsoid, hull, open box, vessel, legs).

Every builder returns `Piece`s in the model's local frame (metres, Z up, front at −Y). Solid
builders fit their mesh exactly into the axis-aligned box they are given, so a recipe that
touches the six faces of the kind's box yields a tight box equal to the kind's dims. Hollow
builders (open box, vessel) carry their own convex collision pieces (a bottom plus walls) so a
container's cavity stays free; every other piece collides as the convex hull of its mesh.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import trimesh

Color = str | tuple[float, float, float]  # "main" (the object's colour), a PALETTE name, or linear RGB


@dataclass(frozen=True)
class Piece:
    """One primitive of a recipe; pieces that share a name are one visual part."""

    name: str
    mesh: trimesh.Trimesh
    color: Color = "main"
    collision: tuple[trimesh.Trimesh, ...] | None = None  # None: hull of mesh; (): decorative, no collision
    visual: bool = True  # False: a collision-only stand-in (one box for a radiator's dozen fins)


def fit(mesh: trimesh.Trimesh, lo, hi) -> trimesh.Trimesh:
    """Scale and move `mesh` so its bounds are exactly the box [lo, hi] (flat axes are only moved)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    b = mesh.bounds
    size = b[1] - b[0]
    scale = np.where(size > 1e-12, (hi - lo) / np.where(size > 1e-12, size, 1.0), 1.0)
    mesh.vertices = (mesh.vertices - b[0]) * scale + lo
    return mesh


def _box_args(x0, x1, y0, y1, z0, z1):
    lo, hi = (min(x0, x1), min(y0, y1), min(z0, z1)), (max(x0, x1), max(y0, y1), max(z0, z1))
    if any(h - l <= 0 for l, h in zip(lo, hi)):
        raise ValueError(f"empty primitive box {lo}..{hi}")
    return lo, hi


def box(name, x0, x1, y0, y1, z0, z1, color: Color = "main", collide=True) -> Piece:
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)
    mesh = fit(trimesh.creation.box(extents=(1, 1, 1)), lo, hi)
    return _solid(name, mesh, color, collide)


def collider(x0, x1, y0, y1, z0, z1) -> Piece:
    """An invisible convex box that collides in place of many small decorative pieces."""
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)
    return Piece("collision", fit(trimesh.creation.box(extents=(1, 1, 1)), lo, hi), "main", None, visual=False)


def _axis_turn(axis: str):
    """Rotation taking +Z to `axis` (primitives are made along Z, then turned)."""
    if axis == "x":
        return trimesh.transformations.rotation_matrix(math.pi / 2, (0, 1, 0))
    if axis == "y":
        return trimesh.transformations.rotation_matrix(math.pi / 2, (1, 0, 0))
    return np.eye(4)


def revolved(profile, axis="z", sections=24) -> trimesh.Trimesh:
    """A closed counter-clockwise (radius, height) profile revolved about Z, then turned to `axis`."""
    mesh = trimesh.creation.revolve(np.asarray(profile, float), sections=sections)
    mesh.apply_transform(_axis_turn(axis))
    return mesh


def cyl(name, x0, x1, y0, y1, z0, z1, axis="z", color: Color = "main", sections=24, collide=True) -> Piece:
    """A cylinder (elliptic when the box is not square) filling the box along `axis`."""
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)
    mesh = fit(revolved([(0, 0), (1, 0), (1, 1), (0, 1)], axis, sections), lo, hi)
    return _solid(name, mesh, color, collide)


def frustum(name, x0, x1, y0, y1, z0, z1, top=0.5, axis="z", color: Color = "main", sections=24, collide=True) -> Piece:
    """A truncated cone whose top radius is `top` × its bottom radius (0 gives a cone)."""
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)
    prof = [(0, 0), (1, 0), (top, 1), (0, 1)] if top > 0 else [(0, 0), (1, 0), (0, 1)]
    mesh = fit(revolved(prof, axis, sections), lo, hi)
    return _solid(name, mesh, color, collide)


def lathe(name, x0, x1, y0, y1, z0, z1, radii, axis="z", color: Color = "main", sections=24, collide=True) -> Piece:
    """A solid of revolution: `radii` are (radius, height) fractions from bottom to top."""
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)
    prof = [(0.0, radii[0][1])] + [tuple(p) for p in radii] + [(0.0, radii[-1][1])]
    mesh = fit(revolved(prof, axis, sections), lo, hi)
    return Piece(name, mesh, color, None if collide else ())


def ring(name, x0, x1, y0, y1, z0, z1, axis="x", thickness=0.12, color: Color = "main", collide=True) -> Piece:
    """A torus filling the box (a bicycle tyre, a lifebuoy); it collides as its convex hull (a disc)."""
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)
    mesh = trimesh.creation.torus(major_radius=1.0, minor_radius=thickness, major_sections=24, minor_sections=8)
    mesh.apply_transform(_axis_turn(axis))
    return Piece(name, fit(mesh, lo, hi), color, None if collide else ())


def sphere(name, x0, x1, y0, y1, z0, z1, color: Color = "main", detail=2, collide=True) -> Piece:
    """An ellipsoid filling the box (detail 1 gives a faceted rock)."""
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)
    mesh = fit(trimesh.creation.icosphere(subdivisions=detail), lo, hi)
    return _solid(name, mesh, color, collide)


def blob(name, x0, x1, y0, y1, z0, z1, roundness=0.5, color: Color = "main", collide=True) -> Piece:
    """A rounded box (superellipsoid; roundness 1 is an ellipsoid, towards 0 a box): cushions, loaves."""
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)

    def f(a, e):
        c = np.cos(a)
        return np.sign(c) * np.abs(c) ** e

    def g(a, e):
        s = np.sin(a)
        return np.sign(s) * np.abs(s) ** e

    u, v = np.meshgrid(np.linspace(-math.pi / 2, math.pi / 2, 9), np.linspace(-math.pi, math.pi, 16, endpoint=False))
    pts = np.column_stack(
        [
            (f(u, roundness) * f(v, roundness)).ravel(),
            (f(u, roundness) * g(v, roundness)).ravel(),
            g(u, roundness).ravel(),
        ]
    )
    mesh = fit(_hull(pts, 1e-6), lo, hi)
    return _solid(name, mesh, color, collide)


def hull(name, points, color: Color = "main", collide=True) -> Piece:
    """The convex hull of `points`: wedges, roofs, slanted panels."""
    return _solid(name, _hull(points), color, collide)


def _hull(points, grid=1e-7) -> trimesh.Trimesh:
    """Convex hull of points snapped to a grid (near-duplicates such as a sphere's poles break a hull).

    scipy's qhull directly, with faces turned outwards by its plane equations: several times
    faster than trimesh's hull with repair, which matters for a catalog of a few thousand pieces.
    """
    from scipy.spatial import ConvexHull

    pts = np.unique(np.round(np.asarray(points, float) / grid) * grid, axis=0)
    q = ConvexHull(pts)
    faces = q.simplices.copy()
    v = pts
    normals = np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]])
    flip = np.einsum("ij,ij->i", normals, q.equations[:, :3]) < 0
    faces[flip] = faces[flip][:, ::-1]
    used, faces = np.unique(faces, return_inverse=True)
    return trimesh.Trimesh(v[used], faces.reshape(-1, 3), process=False)


def convex_hull(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """The convex hull of a mesh's vertices (a collision piece)."""
    return _hull(mesh.vertices)


def _solid(name, mesh, color, collide) -> Piece:
    """A piece whose mesh is convex already: it collides as itself, no hull to compute."""
    return Piece(name, mesh, color, (mesh,) if collide else ())


def slab(name, p0, p1, width, thickness, color: Color = "main", collide=True) -> Piece:
    """A board in a Y-Z plane from p0 to p1 (its centre line), `width` along X: tilted lids and backs.

    The thickness is taken along Y for a steep board and along Z for a flat one, so the board's
    extent is exactly its end points ± half the thickness on that axis (tight boxes stay exact).
    """
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    off = (
        np.array([0.0, thickness / 2, 0.0])
        if abs(p1[2] - p0[2]) > abs(p1[1] - p0[1])
        else np.array([0.0, 0.0, thickness / 2])
    )
    corners = [p + (sx * width / 2, 0, 0) + s * off for p in (p0, p1) for sx in (-1, 1) for s in (-1, 1)]
    return hull(name, corners, color, collide)


def beam(name, p0, p1, size, color: Color = "main", collide=True) -> Piece:
    """A square bar from p0 to p1 whose end faces are axis-aligned squares of side `size` across the
    bar's main axis: ladder rails, handles. Its extent is exactly the end squares'."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    axis = int(np.argmax(np.abs(p1 - p0)))
    a, b = [i for i in range(3) if i != axis]
    corners = []
    for p in (p0, p1):
        for sa in (-1, 1):
            for sb in (-1, 1):
                q = p.copy()
                q[a] += sa * size / 2
                q[b] += sb * size / 2
                corners.append(q)
    return hull(name, corners, color, collide)


def rod(name, p0, p1, radius, color: Color = "main", sections=12, collide=True) -> Piece:
    """A round bar between two points: lamp arms, bicycle frames, table braces."""
    mesh = trimesh.creation.cylinder(radius=radius, segment=np.array([p0, p1], float), sections=sections)
    return Piece(name, mesh, color, None if collide else ())


def legs(name, x0, x1, y0, y1, z0, z1, size, color: Color = "main", round_=False) -> list[Piece]:
    """Four legs of side (or diameter) `size` standing in the corners of the footprint."""
    out = []
    for xa, xb in ((x0, x0 + size), (x1 - size, x1)):
        for ya, yb in ((y0, y0 + size), (y1 - size, y1)):
            out.append((cyl if round_ else box)(name, xa, xb, ya, yb, z0, z1, color=color))
    return out


def open_box(name, x0, x1, y0, y1, z0, z1, wall, floor, color: Color = "main") -> Piece:
    """A box open at the top: one watertight shell (outer, rim, inner), collision bottom + 4 walls."""
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)
    (ax, ay, az), (bx, by, bz) = lo, hi
    ix0, iy0, ix1, iy1, iz = ax + wall, ay + wall, bx - wall, by - wall, az + floor
    if ix1 - ix0 <= 1e-6 or iy1 - iy0 <= 1e-6 or bz - iz <= 1e-6:
        raise ValueError(f"open box {lo}..{hi} has no cavity with wall {wall} and floor {floor}")
    outer = [
        (ax, ay, az),
        (bx, ay, az),
        (bx, by, az),
        (ax, by, az),
        (ax, ay, bz),
        (bx, ay, bz),
        (bx, by, bz),
        (ax, by, bz),
    ]
    inner = [
        (ix0, iy0, iz),
        (ix1, iy0, iz),
        (ix1, iy1, iz),
        (ix0, iy1, iz),
        (ix0, iy0, bz),
        (ix1, iy0, bz),
        (ix1, iy1, bz),
        (ix0, iy1, bz),
    ]
    faces = [(0, 2, 1), (0, 3, 2)]  # outer bottom, facing down
    for i in range(4):
        j = (i + 1) % 4
        faces += [(i, j, j + 4), (i, j + 4, i + 4)]  # outer wall, facing out
        faces += [(8 + i, 12 + j, 8 + j), (8 + i, 12 + i, 12 + j)]  # inner wall, facing in
        faces += [(4 + i, 4 + j, 12 + j), (4 + i, 12 + j, 12 + i)]  # rim, facing up
    faces += [(8, 9, 10), (8, 10, 11)]  # inner floor, facing up
    mesh = trimesh.Trimesh(np.array(outer + inner, float), np.array(faces), process=True)
    walls = [
        (ax, bx, ay, by, az, iz),
        (ax, ix0, ay, by, iz, bz),
        (ix1, bx, ay, by, iz, bz),
        (ix0, ix1, ay, iy0, iz, bz),
        (ix0, ix1, iy1, by, iz, bz),
    ]
    coll = tuple(fit(trimesh.creation.box(extents=(1, 1, 1)), (a, c, e), (b, d, f)) for a, b, c, d, e, f in walls)
    return Piece(name, mesh, color, coll)


def vessel(
    name,
    x0,
    x1,
    y0,
    y1,
    z0,
    z1,
    profile=((1.0, 0.0), (1.0, 1.0)),
    wall=0.1,
    floor=0.1,
    color: Color = "main",
    sections=32,
    sectors=8,
) -> Piece:
    """A hollow body of revolution open at the top (bowl, cup, vase, pot, bucket).

    `profile` is the outer contour as (radius, height) fractions from the bottom (height 0) to the
    rim (height 1); `wall` is the wall thickness as a fraction of the radius, `floor` the bottom
    thickness as a fraction of the height. Collision: the bottom plus `sectors` wall slabs per
    profile segment, each convex, so the cavity stays free.
    """
    lo, hi = _box_args(x0, x1, y0, y1, z0, z1)
    prof = [(float(r), float(z)) for r, z in profile]
    r_floor = float(np.interp(floor, [z for _, z in prof], [r for r, _ in prof]))
    inner = [(r - wall, z) for r, z in prof if z > floor][::-1] + [(r_floor - wall, floor)]
    outline = [(0.0, 0.0)] + prof + inner + [(0.0, floor)]
    mesh = revolved(outline, "z", sections)
    rmax = max(r for r, _ in prof)
    # Normalised frame: radius ≤ rmax, height 0..1 → the target box.
    sx, sy = (hi[0] - lo[0]) / (2 * rmax), (hi[1] - lo[1]) / (2 * rmax)
    cx, cy, sz = (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2] - lo[2]
    to_box = np.diag([sx, sy, sz, 1.0])
    to_box[:3, 3] = (cx, cy, lo[2])
    mesh.apply_transform(to_box)
    fit(mesh, lo, hi)  # removes the last tessellation error
    coll = [
        _ring_piece(
            [(0.0, 0.0), (r_floor, 0.0), (r_floor - wall, floor), (0.0, floor)], 0, 2 * math.pi, to_box, sections=16
        )
    ]
    wall_line = [(r, z) for r, z in prof]
    for (ra, za), (rb, zb) in zip(wall_line, wall_line[1:]):
        if zb <= floor:
            continue
        za_in = max(za, floor)
        ra_in = float(np.interp(za_in, [za, zb], [ra, rb])) - wall
        quad = [(ra, za), (rb, zb), (rb - wall, zb), (ra_in, za_in)]
        for k in range(sectors):
            a0, a1 = 2 * math.pi * k / sectors, 2 * math.pi * (k + 1) / sectors
            coll.append(_ring_piece(quad, a0, a1, to_box, sections=2))
    return Piece(name, mesh, color, tuple(coll))


def _ring_piece(quad, a0, a1, to_box, sections) -> trimesh.Trimesh:
    """Convex hull of a (radius, height) polygon swept from angle a0 to a1, mapped to the box."""
    pts = [(r * math.cos(a), r * math.sin(a), z) for a in np.linspace(a0, a1, sections + 1) for r, z in quad]
    pts = trimesh.transform_points(np.asarray(pts, float), to_box)
    return _hull(pts)
