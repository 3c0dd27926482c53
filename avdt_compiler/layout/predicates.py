"""Stage layout: the shared math of the geometric predicates (DESIGN §5), pure Python.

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


def any_side(d, s, tol: float = TOL) -> bool:
    return any(side(d, s, a, g, tol) for a in (0, 1) for g in (-1, 1))


def on(d, s, tol: float = TOL) -> bool:
    floor = s.lo[2] + min(0.05, 0.5 * s.size(2)) - tol
    return floor <= d.lo[2] <= s.hi[2] + 0.03 and s.inside_xy(d.c)


def inside(d, s, tol: float = TOL) -> bool:
    return s.inside_xy(d.c) and d.lo[2] >= s.lo[2] - tol and d.lo[2] <= s.hi[2]


def under(d, s, tol: float = TOL) -> bool:
    return s.inside_xy(d.c, margin=0.05) and d.hi[2] <= s.hi[2] + tol


def above(d, s, tol: float = TOL) -> bool:
    return d.lo[2] >= s.hi[2] + 0.05 - tol and s.inside_xy(d.c, margin=0.1 * max(s.size(0), s.size(1)))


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
