"""Stage catalog: mesh recipes for people, animals and plants.

People stand facing −Y (feet and nose forward); animals are long along Y with the head at −Y and
the tail at +Y. Same contract as the other recipes: the pieces touch all six faces of the box.
"""

from __future__ import annotations

import math

from .prims import blob, box, collider, cyl, frustum, hull, rod, sphere


def person(w, d, h, kind, head=0.13, skirt=False, hair="hair", legs_color="jeans"):
    """Legs, feet, torso, arms with hands, neck, head with hair and nose (so the front reads)."""
    z_hip, z_sh, z_head = 0.47 * h, (1 - head - 0.05) * h, (1 - head) * h
    out = [
        box("feet", -w * 0.22, -w * 0.03, -d / 2, d / 2, 0, 0.04 * h, color="black"),
        box("feet", w * 0.03, w * 0.22, -d / 2, d / 2, 0, 0.04 * h, color="black"),
        cyl("legs", -w * 0.21, -w * 0.03, -d * 0.3, d * 0.3, 0.04 * h, z_hip + 0.02 * h, color=legs_color),
        cyl("legs", w * 0.03, w * 0.21, -d * 0.3, d * 0.3, 0.04 * h, z_hip + 0.02 * h, color=legs_color),
        frustum("torso", -w * 0.3, w * 0.3, -d * 0.36, d * 0.36, z_hip, z_sh, top=1.15),
        cyl("arms", -w / 2, -w * 0.31, -d * 0.16, d * 0.16, z_hip - 0.02 * h, z_sh - 0.01 * h),
        cyl("arms", w * 0.31, w / 2, -d * 0.16, d * 0.16, z_hip - 0.02 * h, z_sh - 0.01 * h),
        sphere("hands", -w / 2, -w * 0.32, -d * 0.15, d * 0.15, z_hip - 0.08 * h, z_hip, color="skin", collide=False),
        sphere("hands", w * 0.32, w / 2, -d * 0.15, d * 0.15, z_hip - 0.08 * h, z_hip, color="skin", collide=False),
        cyl(
            "neck",
            -w * 0.06,
            w * 0.06,
            -d * 0.12,
            d * 0.12,
            z_sh - 0.01 * h,
            z_head + 0.02 * h,
            color="skin",
            collide=False,
        ),
        sphere("head", -w * 0.15, w * 0.15, -d * 0.36, d * 0.36, z_head, h * 0.985, color="skin"),
        sphere("hair", -w * 0.16, w * 0.16, -d * 0.26, d * 0.4, z_head + head * h * 0.45, h, color=hair, collide=False),
        box(
            "nose",
            -w * 0.02,
            w * 0.02,
            -d * 0.4,
            -d * 0.3,
            z_head + head * h * 0.35,
            z_head + head * h * 0.5,
            color="skin",
            collide=False,
        ),
    ]
    if skirt:
        out.append(
            frustum(
                "skirt",
                -w * 0.3,
                w * 0.3,
                -d * 0.42,
                d * 0.42,
                z_hip - 0.18 * h,
                z_hip + 0.03 * h,
                top=0.7,
                collide=False,
            )
        )
    return out


def quadruped(w, d, h, kind, leg=0.5, body=0.3, head=0.25, head_z=0.65, tail=0.15, ears=0.06, snout=0.4):
    """Dogs, cats, horses, cows: a body on four legs, a neck up to the head at −Y, a tail at +Y."""
    z_leg = leg * h
    z_top = z_leg + body * h
    y_front = -d / 2 + head * d * 0.6
    y_back = d / 2 - tail * d
    length = y_back - y_front
    lw = min(w * 0.22, length * 0.1)
    hz0, hz1 = head_z * h, h - ears * h
    hy1 = -d / 2 + head * d
    leg_top = z_leg + body * h * 0.5  # legs reach into the body, whose rounded belly rises at the ends
    out = [
        blob("body", -w / 2, w / 2, y_front, y_back, z_leg - 0.02 * h, z_top, roundness=0.75),
        *[
            cyl("legs", x, x + lw, y, y + lw, 0, leg_top)
            for x in (-w * 0.36, w * 0.36 - lw)
            for y in (y_front + length * 0.14, y_back - length * 0.14 - lw)
        ],
        hull(
            "neck",
            [
                (x, y, z)
                for x in (-w * 0.22, w * 0.22)
                for y, z in (
                    (y_front + 0.02 * d, z_top - 0.05 * h),
                    (y_front + 0.12 * d, z_leg + 0.5 * body * h),
                    (hy1 - 0.02 * d, (hz0 + hz1) / 2),
                    (hy1 - 0.1 * head * d, hz1),
                )
            ],
        ),
        blob("head", -w * 0.3, w * 0.3, hy1 - head * d * (1 - snout), hy1, hz0, hz1, roundness=0.8),
        blob(
            "snout",
            -w * 0.17,
            w * 0.17,
            -d / 2,
            hy1 - head * d * (1 - snout) + 0.02 * d,
            hz0,
            hz0 + (hz1 - hz0) * 0.55,
            roundness=0.8,
        ),
        sphere(
            "nose",
            -w * 0.06,
            w * 0.06,
            -d / 2 - 0.0,
            -d / 2 + 0.02 * d,
            hz0 + (hz1 - hz0) * 0.35,
            hz0 + (hz1 - hz0) * 0.55,
            color="black",
            collide=False,
        ),
    ]
    for x in (-w * 0.24, w * 0.12):
        out.append(
            hull(
                "ears",
                [
                    (x + dx, y, z)
                    for dx in (0, w * 0.12)
                    for y in (hy1 - 0.5 * head * d, hy1 - 0.35 * head * d)
                    for z in (hz1 - 0.02 * h, h)
                ],
                collide=False,
            )
        )
    out.append(
        rod(
            "tail",
            (0, y_back - 0.02 * d, z_top - 0.04 * h),
            (0, d / 2 - 0.012, z_top - 0.12 * h - tail * h * 0.2),
            0.012,
            collide=False,
        )
    )
    out.append(
        sphere(
            "tail tip",
            -0.014,
            0.014,
            d / 2 - 0.028,
            d / 2,
            z_top - 0.135 * h - tail * h * 0.2,
            z_top - 0.107 * h - tail * h * 0.2,
            collide=False,
        )
    )
    return out


def bird(w, d, h, kind, leg=0.25):
    """A small bird, duck or chicken: body, head forward (−Y), beak, tail, two legs."""
    z = leg * h
    return [
        blob("body", -w / 2, w / 2, -d * 0.3, d * 0.3, z, h * 0.72, roundness=0.8),
        sphere("head", -w * 0.3, w * 0.3, -d * 0.42, -d * 0.05, h * 0.62, h),
        frustum(
            "beak",
            -w * 0.1,
            w * 0.1,
            -d / 2,
            -d * 0.38,
            h * 0.76,
            h * 0.86,
            top=0.0,
            axis="y",
            color="orange",
            collide=False,
        ),
        hull(
            "tail",
            [
                (x, y, zz)
                for x in (-w * 0.2, w * 0.2)
                for y, zz in ((d * 0.2, h * 0.45), (d * 0.2, h * 0.6), (d / 2, h * 0.6), (d / 2, h * 0.68))
            ],
            collide=False,
        ),
        *[
            cyl("legs", x - 0.006, x + 0.006, -0.006, 0.006, 0, z + 0.02 * h, color="orange")
            for x in (-w * 0.15, w * 0.15)
        ],
    ]


def rabbit(w, d, h, kind):
    return [
        blob("body", -w / 2, w / 2, -d * 0.2, d / 2, 0, h * 0.55, roundness=0.8),
        sphere("head", -w * 0.32, w * 0.32, -d / 2, -d * 0.05, h * 0.35, h * 0.72),
        blob("ears", -w * 0.2, -w * 0.04, -d * 0.3, -d * 0.2, h * 0.65, h, roundness=0.8, collide=False),
        blob("ears", w * 0.04, w * 0.2, -d * 0.3, -d * 0.2, h * 0.65, h, roundness=0.8, collide=False),
    ]


def fish(w, d, h, kind):
    """A fish upright on its belly, head at −Y: a spindle body, a forked tail fin at +Y, a dorsal
    fin on the back (the top of the box) and eyes on both sides of the head."""
    zb = h * 0.78  # the back; the dorsal fin rises above it
    tail = [(x, y, z) for x in (-w * 0.08, w * 0.08) for y, z in ((d * 0.14, zb * 0.38), (d * 0.14, zb * 0.62))]
    tail += [(x, d / 2, z) for x in (-w * 0.03, w * 0.03) for z in (h * 0.02, zb * 0.98)]
    dorsal = [
        (x, y, z)
        for x in (-w * 0.06, w * 0.06)
        for y, z in ((-d * 0.12, zb * 0.9), (d * 0.08, zb * 0.9), (-d * 0.02, h), (d * 0.04, h))
    ]
    return [
        sphere("body", -w / 2, w / 2, -d / 2, d * 0.22, 0, zb),
        hull("tail", tail),
        hull("fins", dorsal, collide=False),
        *[
            sphere("eyes", x0, x0 + w * 0.14, -d * 0.4, -d * 0.36, zb * 0.55, zb * 0.67, color="black", collide=False)
            for x0 in (-w * 0.44, w * 0.3)
        ],
    ]


def rodent(w, d, h, kind):
    """A squirrel on all fours, head at −Y: a crouched body on haunches, a round head with ears,
    and a bushy tail rising behind it to the top of the box."""
    return [
        blob("body", -w * 0.4, w * 0.4, -d * 0.32, d * 0.14, h * 0.06, h * 0.46, roundness=0.8),
        *[sphere("haunches", x0, x0 + w * 0.35, -d * 0.02, d * 0.18, 0, h * 0.32) for x0 in (-w * 0.45, w * 0.1)],
        *[cyl("legs", x0, x0 + w * 0.16, -d * 0.3, -d * 0.24, 0, h * 0.22) for x0 in (-w * 0.3, w * 0.14)],
        sphere("head", -w * 0.34, w * 0.34, -d / 2, -d * 0.2, h * 0.28, h * 0.62),
        sphere("nose", -w * 0.06, w * 0.06, -d / 2, -d * 0.47, h * 0.4, h * 0.46, color="black", collide=False),
        *[
            hull(
                "ears",
                [
                    (x0, -d * 0.3, h * 0.58),
                    (x0 + w * 0.1, -d * 0.3, h * 0.58),
                    (x0 + w * 0.05, -d * 0.3, h * 0.7),
                    (x0 + w * 0.05, -d * 0.27, h * 0.58),
                ],
                collide=False,
            )
            for x0 in (-w * 0.25, w * 0.15)
        ],
        blob("tail", -w / 2, w / 2, d * 0.22, d / 2, h * 0.05, h * 0.82, roundness=0.7),
        blob("tail", -w * 0.42, w * 0.42, d * 0.02, d * 0.42, h * 0.7, h, roundness=0.7, collide=False),
    ]


def tree(w, d, h, kind, trunk=0.1, crown=0.38):
    """A deciduous tree: a trunk and a crown of three overlapping spheres."""
    tw = min(w * trunk, 0.5)
    z0 = h * crown
    return [
        cyl("trunk", -tw / 2, tw / 2, -tw / 2, tw / 2, 0, z0 + (h - z0) * 0.4, color="bark"),
        sphere("crown", -w / 2, w * 0.3, -d / 2, d * 0.3, z0, h * 0.9, color="main"),
        sphere("crown", -w * 0.3, w / 2, -d * 0.3, d / 2, z0 + (h - z0) * 0.1, h, color="main"),
        sphere(
            "crown",
            -w * 0.35,
            w * 0.35,
            -d * 0.35,
            d * 0.35,
            z0 + (h - z0) * 0.25,
            h * 0.98,
            color="dark leaf",
            collide=False,
        ),
    ]


def conifer(w, d, h, kind, tiers=3):
    tw = min(w * 0.12, 0.4)
    out = [cyl("trunk", -tw / 2, tw / 2, -tw / 2, tw / 2, 0, h * 0.3, color="bark")]
    for i in range(tiers):
        f = 1 - i / (tiers + 0.5)
        z0 = h * (0.15 + i * 0.8 / tiers * 0.9)
        z1 = h if i == tiers - 1 else z0 + h * 0.45
        out.append(frustum("crown", -w * f / 2, w * f / 2, -d * f / 2, d * f / 2, z0, z1, top=0.0, sections=16))
    return out


def palm(w, d, h, kind, fronds=8):
    z = h * 0.88
    out = [
        frustum("trunk", -w * 0.05, w * 0.05, -d * 0.05, d * 0.05, 0, z + 0.1, top=0.7, color="bark"),
        collider(-w * 0.3, w * 0.3, -d * 0.3, d * 0.3, z - 0.2, h),
    ]
    for i in range(fronds):
        a = 2 * math.pi * i / fronds
        c, s = math.cos(a), math.sin(a)
        tip = (c * w / 2, s * d / 2, h * 0.7)
        side = (-s * 0.12, c * 0.12)
        pts = [
            (0, 0, h),
            (0, 0, h - 0.06),
            tip,
            (c * w * 0.25 + side[0], s * d * 0.25 + side[1], h - 0.05),
            (c * w * 0.25 - side[0], s * d * 0.25 - side[1], h - 0.05),
        ]
        out.append(hull("fronds", pts, collide=False))
    return out


def bush(w, d, h, kind):
    return [
        sphere("foliage", -w / 2, w * 0.3, -d / 2, d * 0.3, 0, h),
        sphere("foliage", -w * 0.15, w / 2, -d * 0.2, d / 2, 0, h * 0.8, color="dark leaf"),
    ]


def hedge(w, d, h, kind):
    return [
        box("base", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.8),
        blob("top", -w / 2, w / 2, -d / 2, d / 2, h * 0.6, h, roundness=0.5),
    ]


def potted_plant(w, d, h, kind, pot=0.35, foliage="blob"):
    """A pot with soil and foliage (or a cactus column)."""
    ph = h * pot
    out = [frustum("pot", -w * 0.3, w * 0.3, -d * 0.3, d * 0.3, 0, ph, top=1.25, color="coral")]
    if foliage == "cactus":
        out[0] = frustum("pot", -w * 0.3, w * 0.3, -d / 2, d / 2, 0, ph, top=1.0, color="coral")
        return out + [
            cyl("cactus", -w * 0.14, w * 0.14, -d * 0.3, d * 0.3, ph, h),
            cyl("arms", -w / 2, -w * 0.32, -d * 0.15, d * 0.15, h * 0.6, h * 0.85),
            cyl("arms", w * 0.32, w / 2, -d * 0.15, d * 0.15, h * 0.5, h * 0.75),
            box("arms", -w * 0.4, -w * 0.1, -d * 0.08, d * 0.08, h * 0.6, h * 0.66, collide=False),
            box("arms", w * 0.1, w * 0.4, -d * 0.08, d * 0.08, h * 0.5, h * 0.56, collide=False),
        ]
    out += [
        cyl("stem", -0.01, 0.01, -0.01, 0.01, ph, h * 0.6, color="bark", collide=False),
        sphere("foliage", -w / 2, w / 2, -d / 2, d / 2, h * 0.45, h, color="main"),
    ]
    return out


def flower(w, d, h, kind, blossom=0.22):
    z = h * (1 - blossom)
    return [
        cyl("stem", -0.004, 0.004, -0.004, 0.004, 0, z + 0.01, color="leaf"),
        hull(
            "leaf",
            [
                (0, 0, h * 0.3),
                (w * 0.45, 0.0, h * 0.45),
                (w * 0.25, 0.004, h * 0.5),
                (w * 0.25, -0.004, h * 0.5),
                (0, 0, h * 0.36),
            ],
            color="leaf",
            collide=False,
        ),
        sphere("petals", -w / 2, w / 2, -d / 2, d / 2, z, h - h * blossom * 0.25),
        sphere(
            "centre", -w * 0.18, w * 0.18, -d * 0.18, d * 0.18, h - h * blossom * 0.45, h, color="yellow", collide=False
        ),
    ]


RECIPES = {
    f.__name__: f
    for f in (person, quadruped, bird, rabbit, fish, rodent, tree, conifer, palm, bush, hedge, potted_plant, flower)
}
