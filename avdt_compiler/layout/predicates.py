"""Stage layout: the shared math of the geometric predicates (docs/architecture.md §5), pure Python.

The relation modules in `stdlib_relations/` build their `holds` hooks from these, and
`../shared/tools/check_geometry.py` computes the same numbers on the exported stage. `tol` is
the checker's 2 cm; the layout itself validates its candidates with `tol=0` so that a little
settling in physics still leaves the relation holding.
"""

from __future__ import annotations

import math

TOL = 0.02  # metres
LEVEL = 0.05  # side relations: bottoms within 5 cm stand "at the same level"


def near_gap(d, s) -> float:
    """Largest lateral gap still read as "next to": 1 m, or 0.75 × the larger object's size."""
    big = max(d.size(0), d.size(1), s.size(0), s.size(1))
    return max(1.0, 0.75 * big)


def side(d, s, axis: int, sign: int, tol: float = TOL) -> bool:
    """`d` lies on the `sign` side of `s` along `axis`, within reach, overlapping on the other
    horizontal axis, at the same level."""
    other = 1 - axis
    gap = s.lo[axis] - d.hi[axis] if sign < 0 else d.lo[axis] - s.hi[axis]
    level = abs(d.lo[2] - s.lo[2]) <= LEVEL - max(0.0, TOL - tol)  # stricter when the layout validates
    return gap >= -tol and gap <= near_gap(d, s) and d.overlap(s, other) > -tol and level


def touching(d, s, reach: float, tol: float = TOL) -> bool:
    """`d` touches one side of `s` (gap at most `reach`), overlapping it along that side."""
    for axis in (0, 1):
        for gap in (s.lo[axis] - d.hi[axis], d.lo[axis] - s.hi[axis]):
            if -tol <= gap <= reach and d.overlap(s, 1 - axis) > -tol:
                return True
    return False


def any_side(d, s, tol: float = TOL) -> bool:
    return any(side(d, s, a, g, tol) for a in (0, 1) for g in (-1, 1))


def on(d, s, tol: float = TOL) -> bool:
    floor = s.lo[2] + min(0.05, 0.5 * s.size(2)) - tol
    return floor <= d.lo[2] <= s.hi[2] + 0.03 and s.inside_xy(d.c)


def inside(d, s, tol: float = TOL) -> bool:
    return s.inside_xy(d.c) and d.lo[2] >= s.lo[2] - tol and d.lo[2] <= s.hi[2]


def under(d, s, tol: float = TOL) -> bool:
    return s.inside_xy(d.c, margin=0.05) and d.hi[2] <= s.hi[2] + tol


def under_thin(d, s, tol: float = TOL) -> bool:
    """Under a thin thing high on a wall (a window, a picture): top below its bottom, overlapping
    it along the wall, within 0.6 m of it in plan."""
    if min(s.size(0), s.size(1)) >= 0.2 or s.lo[2] < 0.3:
        return False
    along = 0 if s.size(0) >= s.size(1) else 1
    dx = max(s.lo[0] - d.hi[0], d.lo[0] - s.hi[0], 0.0)
    dy = max(s.lo[1] - d.hi[1], d.lo[1] - s.hi[1], 0.0)
    return d.hi[2] <= s.lo[2] + tol and d.overlap(s, along) > 0 and math.hypot(dx, dy) <= 0.6 - tol


def on_mounted(d, s, tol: float = TOL) -> bool:
    """On a thing mounted on a wall (curtains on the window, a poster on the door): hanging on the
    same wall at it, overlapping it along the wall by a quarter of the narrower and in height,
    within 0.3 m of it across."""
    along = 0 if s.size(0) >= s.size(1) else 1
    across = 1 - along
    gap = max(s.lo[across] - d.hi[across], d.lo[across] - s.hi[across], 0.0)
    share = 0.25 * min(d.size(along), s.size(along))
    return d.overlap(s, along) >= share - tol and d.overlap(s, 2) > 0 and gap <= 0.3 - tol


def above(d, s, tol: float = TOL, reach: float = 0.0) -> bool:
    """Bottom 5 cm over the top, centre over the footprint (a tenth of its size beyond it, plus
    `reach`: a mirror on the wall above a desk's end, docs/architecture.md §13)."""
    return d.lo[2] >= s.hi[2] + 0.05 - tol and s.inside_xy(d.c, margin=0.1 * max(s.size(0), s.size(1)) + reach)


def between(d, a, b) -> bool:
    (ax, ay), (bx, by) = a.c[:2], b.c[:2]
    px, py = d.c[:2]
    length2 = (bx - ax) ** 2 + (by - ay) ** 2
    if length2 < 1e-9:
        return False
    t = ((px - ax) * (bx - ax) + (py - ay) * (by - ay)) / length2
    dist = abs((px - ax) * (by - ay) - (py - ay) * (bx - ax)) / math.sqrt(length2)
    return 0.15 <= t <= 0.85 and dist <= 0.5 * math.sqrt(length2) + 0.1


def outside_xy(d, s, tol: float = TOL) -> bool:
    """`d` does not overlap `s` in plan (it may touch)."""
    return d.overlap(s, 0) <= tol or d.overlap(s, 1) <= tol


def around(ds, s, tol: float = TOL) -> bool:
    """≥ 2 dependents at radii within 25 %, no angular gap over 1.6 × 360°/n, none over `s`;
    one dependent reads as beside."""
    if len(ds) < 2:
        return all(any_side(d, s, tol) for d in ds)
    cx, cy = s.c[:2]
    radii = [math.hypot(d.c[0] - cx, d.c[1] - cy) for d in ds]
    angles = sorted(math.atan2(d.c[1] - cy, d.c[0] - cx) for d in ds)
    gaps = [b - a for a, b in zip(angles, angles[1:])] + [angles[0] + 2 * math.pi - angles[-1]]
    mean = sum(radii) / len(radii)
    even = max(radii) - min(radii) <= 0.25 * mean + 0.05
    spread = max(gaps) <= 1.6 * 2 * math.pi / len(ds)
    return even and spread and all(outside_xy(d, s, tol) for d in ds)


def side_direction(side, front) -> tuple[float, float]:
    """The world direction of side (axis, sign) in the frame of a supporter whose front is `front`:
    in_front_of's (1, −1) is the front itself, the others turn with it (docs/architecture.md §14)."""
    axis, sign = side
    vx, vy = (float(sign), 0.0) if axis == 0 else (0.0, float(sign))
    # the yaw that turns the model's front (0, −1) onto `front`: (sin θ, −cos θ) = front
    s, c = front[0], -front[1]
    return (vx * c - vy * s, vx * s + vy * c)


def angle_between(u, src, dst) -> float:
    """Degrees between direction `u` and the direction from point `src` to point `dst` on XY."""
    dx, dy = dst[0] - src[0], dst[1] - src[1]
    length = math.hypot(dx, dy)
    if length < 1e-9:
        return 0.0
    cos = max(-1.0, min(1.0, (u[0] * dx + u[1] * dy) / (length * (math.hypot(*u) or 1.0))))
    return math.degrees(math.acos(cos))


ELONGATED = 1.15  # a box whose long side is this much longer than its short side has a long axis


def long_axis(b) -> tuple[float, float] | None:
    """The direction on XY of the box's long horizontal side in its own frame; None when it is
    about square, or turned near 45° (where its world box cannot tell its width from its depth).

    With a front f, its width w (across the front) and depth d (along it) follow from the world
    extents: X = w·|fy| + d·|fx| and Y = w·|fx| + d·|fy|."""
    sx, sy = b.size(0), b.size(1)
    if b.front is None:
        if max(sx, sy) < ELONGATED * min(sx, sy):
            return None
        return (1.0, 0.0) if sx > sy else (0.0, 1.0)
    fx, fy = abs(b.front[0]), abs(b.front[1])
    det = fy * fy - fx * fx
    if abs(det) < 0.2:
        return None
    w, d = (sx * fy - sy * fx) / det, (sy * fy - sx * fx) / det
    if max(w, d) < ELONGATED * max(min(w, d), 1e-6):
        return None
    f = b.front
    return (f[0], f[1]) if d > w else (-f[1], f[0])


def main_axis(b) -> tuple[float, float] | None:
    """The axis `parallel_to` and `perpendicular_to` compare: the long side's, or for a square
    box with a front, its width's (across the front, as the layout turns it); None for neither."""
    a = long_axis(b)
    if a is None and b.front is not None:
        return (-b.front[1], b.front[0])
    return a


def axes_angle(u, v) -> float:
    """Degrees between two undirected axes on XY, from 0 (parallel) to 90 (perpendicular)."""
    cos = abs(u[0] * v[0] + u[1] * v[1]) / ((math.hypot(*u) * math.hypot(*v)) or 1.0)
    return math.degrees(math.acos(min(1.0, cos)))


OWN_FRAME_CONE = 45.0  # degrees off the supporter's own side still read as that side


def side_holds(which, own_frame: bool, d, s, tol: float = TOL) -> bool:
    """The predicate of a side relation of side `which` ((axis, sign) or "any"): in the viewer frame the
    fixed side of `s`'s box (`side` above); an `own_frame` side of a supporter whose orientation is
    explicit is read in its frame: `d`'s centre within 45° of that side's direction from `s`'s
    centre, within reach, at the same level."""
    if not isinstance(which, tuple):
        return any_side(d, s, tol)
    if own_frame and getattr(s, "oriented", False) and getattr(s, "front", None) is not None:
        level = abs(d.lo[2] - s.lo[2]) <= LEVEL - max(0.0, TOL - tol)
        u = side_direction(which, s.front)
        return angle_between(u, s.c, d.c) <= OWN_FRAME_CONE and d.gap_xy(s) <= near_gap(d, s) and level
    return side(d, s, which[0], which[1], tol)


def snapped_side(side, front) -> tuple[int, int]:
    """The world (axis, sign) nearest to `side` turned into the frame of `front` (what the box-side
    placement can aim at; exact for a supporter turned by a multiple of 90°, e.g. against a wall)."""
    ux, uy = side_direction(side, front)
    return (0, 1 if ux > 0 else -1) if abs(ux) >= abs(uy) else (1, 1 if uy > 0 else -1)
