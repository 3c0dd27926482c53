"""Stage catalog: mesh recipes for things people wear and carry — shoes and boots, hats, bags, wind instruments.

Same contract as the other recipes: pieces touch the six faces of [−w/2, w/2] × [−d/2, d/2] ×
[0, h]. Footwear points its toe at −Y; instruments lie on a table along Y, the trumpet's bell
and the flute's foot at −Y. A bag is a container: its handles do not collide, so the cavity
stays free.
"""

from __future__ import annotations

from .prims import box, collider, cyl, frustum, hull, lathe, open_box, rod

# The foot's outline from the toe (0) to the heel (1): half-width fractions of the width, and
# the upper's height there as a fraction of the collar's (a low toe rising to the instep).
_OUTLINE = (
    (0.0, 0.35, 0.4),
    (0.06, 0.7, 0.48),
    (0.18, 0.92, 0.58),
    (0.32, 1.0, 0.66),
    (0.5, 0.9, 0.8),
    (0.62, 0.84, 1.0),
    (0.85, 0.8, 1.0),
    (1.0, 0.62, 1.0),
)


def footwear(w, d, h, kind, shaft=False, heel=0.025):
    """A shoe: a sole, a heel and an upper rising from a low toe (at −Y) to the collar, with a
    dark insole in the opening; with `shaft`, a boot whose shaft rises from the heel to the top."""
    sole = 0.012
    top = h - 0.004 if not shaft else min(h * 0.3, 0.1)  # the collar, or the boot's instep
    y = lambda f: -d / 2 + 0.004 + f * (d - 0.008)  # noqa: E731 - outline fraction → y
    lift = lambda f: sole + heel * min(1.0, max(0.0, (f - 0.55) / 0.3))  # noqa: E731 - the sole's top: a heel
    upper = [
        (sx * w / 2 * hw * shrink, y(f), z)
        for f, hw, rise in _OUTLINE
        for sx in (-1, 1)
        for shrink, z in ((0.96, lift(f) - 0.002), (0.8, lift(f) + (top - lift(f)) * rise))
    ]
    out = [
        hull(
            "sole",
            [
                (sx * w / 2 * min(1.0, hw * 1.02), y(f) + dy, z)
                for f, hw, _ in _OUTLINE
                for sx in (-1, 1)
                for z in (0.0, lift(f))
                for dy in ((-0.004,) if f == 0 else (0.004,) if f == 1 else (0.0,))
            ],
            color="black",
        ),
        hull("upper", upper),
    ]
    if shaft:  # an elliptic shaft over the heel, open at the top
        y0 = d / 2 - d * 0.48
        out += [
            cyl("upper", -w * 0.42, w * 0.42, y0, d / 2 - 0.004, sole + heel - 0.004, h - 0.004),
            cyl(
                "opening",
                -w * 0.36,
                w * 0.36,
                y0 + d * 0.03,
                d / 2 - d * 0.03,
                h - 0.01,
                h,
                color="charcoal",
                collide=False,
            ),
        ]
    else:  # a dark insole shows through the opening; laces over the instep
        out += [
            cyl("opening", -w * 0.28, w * 0.28, y(0.58), y(0.95), h - 0.008, h, color="charcoal", collide=False),
            hull(
                "laces",
                [
                    (sx * w * 0.12, y(f), sole + (top - sole) * rise + dz)
                    for sx in (-1, 1)
                    for f, rise in ((0.34, 0.676), (0.5, 0.8))
                    for dz in (-0.004, 0.003)
                ],
                color="white",
                collide=False,
            ),
        ]
    return out


def hat(w, d, h, kind, brim=0.008):
    """A brimmed hat: an oval brim, a crown with a rounded top, a band around its foot."""
    return [
        cyl("brim", -w / 2, w / 2, -d / 2, d / 2, 0, brim),
        lathe(
            "crown",
            -w * 0.3,
            w * 0.3,
            -d * 0.34,
            d * 0.34,
            brim * 0.75,
            h,
            ((1.0, 0.0), (0.97, 0.7), (0.85, 0.93), (0.55, 1.0)),
        ),
        cyl("band", -w * 0.305, w * 0.305, -d * 0.345, d * 0.345, brim, brim + h * 0.2, color="black", collide=False),
    ]


def bag(w, d, h, kind, body=0.7, wall=0.006):
    """A handbag or tote: an open body (a container) and two handles arching over it."""
    zb = h * body
    r = 0.008
    out = [open_box("body", -w / 2, w / 2, -d / 2, d / 2, 0, zb, wall, kind.inner_floor * h)]
    for y in (-d * 0.25, d * 0.25):
        pts = [(-w * 0.3, y, zb - 0.01), (-w * 0.16, y, h - r), (w * 0.16, y, h - r), (w * 0.3, y, zb - 0.01)]
        out += [rod("handles", a, b, r, color="dark wood", collide=False) for a, b in zip(pts, pts[1:])]
    return out


def trumpet(w, d, h, kind, bell=0.4):
    """A trumpet lying with its valves up: the flared bell (its rim sets the width) at −Y, the
    lead pipe and the upper tube with their bends, three valves whose bottom caps touch the
    table (it rests on them and the bell's rim), the mouthpiece at +Y."""
    zc, zt = w / 2, w * 0.85  # the bell's axis and the upper tube's height
    yb = -d / 2 + d * bell  # where the bell's flare ends
    yv = (d * 0.0, d * 0.06, d * 0.12)  # valve positions
    tube = 0.006
    out = [
        lathe("bell", -w / 2, w / 2, -d / 2, yb, 0, w, ((0.1, 0.0), (0.16, 0.5), (0.4, 0.85), (1.0, 1.0)), axis="y"),
        cyl("tubing", -tube, tube, yb - 0.01, d / 2 - d * 0.08, zc - tube, zc + tube, axis="y", collide=False),
        cyl("tubing", -tube, tube, yb - d * 0.05, yv[-1] + d * 0.06, zt - tube, zt + tube, axis="y", collide=False),
        rod("tubing", (0, yb - d * 0.05, zt), (0, yb - d * 0.05, zc + 0.03), tube, collide=False),
        rod("tubing", (0, yv[-1] + d * 0.06, zt), (0, yv[-1] + d * 0.06, zc), tube, collide=False),
        *[cyl("valves", -0.009, 0.009, y - 0.009, y + 0.009, 0, h - 0.012, collide=False) for y in yv],
        *[cyl("buttons", -0.008, 0.008, y - 0.008, y + 0.008, h - 0.012, h, color="ivory", collide=False) for y in yv],
        collider(-0.009, 0.009, yv[0] - 0.009, yv[-1] + 0.009, 0, h),  # it rests on the bell and the valves
        collider(-tube, tube, yb - 0.01, d / 2, zc - tube, zt + tube),
        frustum(
            "mouthpiece",
            -0.0125,
            0.0125,
            d / 2 - d * 0.08,
            d / 2,
            zc - 0.0125,
            zc + 0.0125,
            top=0.4,
            axis="y",
            color="silver",
        ),
    ]
    return out


def flute(w, d, h, kind, bore=0.0095):
    """A flute lying along Y: the tube, the head joint's crown at +Y (its disc sets the width),
    a lip plate near it and keys along the top."""
    zt = 2 * bore  # the top of the tube
    out = [
        cyl("tube", -bore, bore, -d / 2, d / 2 - 0.02, 0, zt, axis="y"),
        cyl("crown", -w / 2, w / 2, d / 2 - 0.02, d / 2, 0, w, axis="y"),
        box("lip plate", -0.008, 0.008, d / 2 - 0.07, d / 2 - 0.045, zt - 0.002, zt + 0.003, collide=False),
    ]
    for i in range(7):  # keys from the foot joint up the body
        y = -d / 2 + 0.04 + i * d * 0.075
        out.append(box("keys", -0.005, 0.005, y, y + 0.012, zt - 0.003, h, collide=False))
    return out


RECIPES = {f.__name__: f for f in (footwear, hat, bag, trumpet, flute)}
