"""Stage layout: rotations as unit quaternions (w, x, y, z) — yaw, facing, random 3D, matrices."""

from __future__ import annotations

import math

Quat = tuple[float, float, float, float]
IDENTITY: Quat = (1.0, 0.0, 0.0, 0.0)


def yaw_quat(yaw_deg: float) -> Quat:
    """A turn of `yaw_deg` degrees about +Z (counter-clockwise seen from above)."""
    h = math.radians(yaw_deg) / 2
    return (math.cos(h), 0.0, 0.0, math.sin(h))


def facing_yaw(from_xy, to_xy) -> float:
    """Yaw in degrees that turns a model's front (−Y at zero yaw) from `from_xy` towards `to_xy`.

    The front after a yaw θ is (sin θ, −cos θ), so θ = atan2(ux, −uy) for the direction u.
    """
    ux, uy = to_xy[0] - from_xy[0], to_xy[1] - from_xy[1]
    if abs(ux) < 1e-12 and abs(uy) < 1e-12:
        return 0.0
    return math.degrees(math.atan2(ux, -uy))


def multiply(a: Quat, b: Quat) -> Quat:
    """The rotation `a` after `b` (Hamilton product a·b)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def axis_angle(axis, angle_rad: float) -> Quat:
    n = math.sqrt(sum(c * c for c in axis)) or 1.0
    s = math.sin(angle_rad / 2) / n
    return (math.cos(angle_rad / 2), axis[0] * s, axis[1] * s, axis[2] * s)


def random_quat(rng, max_tilt_deg: float = 180.0) -> Quat:
    """A random rotation: a uniform yaw, then a tilt of up to `max_tilt_deg` about a random
    horizontal axis (180° gives every orientation; uniform over the sphere of tilt directions)."""
    yaw = yaw_quat(rng.uniform(-180.0, 180.0))
    if max_tilt_deg <= 0:
        return yaw
    # Uniform on the spherical cap: cos(tilt) uniform in [cos(max), 1].
    cos_max = math.cos(math.radians(min(max_tilt_deg, 180.0)))
    tilt = math.acos(1.0 - rng.random() * (1.0 - cos_max))
    phi = rng.uniform(0.0, 2 * math.pi)
    return normalised(multiply(axis_angle((math.cos(phi), math.sin(phi), 0.0), tilt), yaw))


def normalised(q: Quat) -> Quat:
    n = math.sqrt(sum(c * c for c in q)) or 1.0
    q = tuple(c / n for c in q)
    return q if q[0] >= 0 else tuple(-c for c in q)  # one sign for one rotation: stable output


def matrix(q: Quat):
    """3×3 rotation matrix (column vectors) of the unit quaternion `q`, as a numpy array."""
    import numpy as np

    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def is_upright(q: Quat, tol: float = 1e-6) -> bool:
    """True when `q` only turns about Z (the model's up stays up)."""
    return abs(q[1]) < tol and abs(q[2]) < tol


def yaw_of(q: Quat) -> float:
    """Yaw in degrees of an upright rotation."""
    return math.degrees(2 * math.atan2(q[3], q[0]))
