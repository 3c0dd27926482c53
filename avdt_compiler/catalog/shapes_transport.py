"""Stage catalog: mesh recipes for aircraft, trains and ships.

Like the road vehicles, these are long along Y with their nose (propeller, cab, bow) at −Y.
Same contract as the other recipes: the pieces touch all six faces of the box. Small details
(propeller, struts, windows, wheels under a bogie) do not collide, which keeps each model
within a dozen convex collision pieces.
"""

from __future__ import annotations

from .prims import box, collider, cyl, frustum, hull, lathe, rod, sphere


def airplane(w, d, h, kind, wing=0.3):
    """A high-wing light aircraft: fuselage, wing across X, tailplane and fin at +Y, propeller
    and spinner at −Y, tricycle landing gear. `wing` is the chord as a fraction of the length."""
    zc, r = h * 0.46, h * 0.24  # fuselage axis height and half-height
    chord = d * wing
    y_wing = -d / 2 + d * 0.24
    y_main = y_wing + chord * 0.9  # main wheels just behind the wing
    wr = h * 0.075  # wheel radius
    zw = zc + r  # the wing sits on the cabin roof
    fin = [
        (x, y, z)
        for x in (-0.04, 0.04)
        for y, z in ((d / 2 - d * 0.2, zc), (d / 2, zc), (d / 2 - d * 0.08, h), (d / 2, h))
    ]
    return [
        lathe(
            "fuselage",
            -r * 0.85,
            r * 0.85,
            -d / 2 + d * 0.03,
            d / 2 - d * 0.02,
            zc - r,
            zc + r,
            ((0.15, 0.0), (0.45, 0.4), (1.0, 0.75), (0.9, 1.0)),
            axis="y",
        ),
        hull(
            "windows",
            [
                (sx * r * 0.8, y, z)
                for sx in (-1, 1)
                for y in (y_wing - d * 0.02, y_wing + chord * 0.8)
                for z in (zc + r * 0.2, zw)
            ],
            color="glass",
            collide=False,
        ),
        box("wing", -w / 2, w / 2, y_wing, y_wing + chord, zw, zw + h * 0.04),
        *[
            rod(
                "struts",
                (sx * r * 0.8, y_wing + chord * 0.4, zc - r * 0.6),
                (sx * w * 0.3, y_wing + chord * 0.4, zw),
                0.03,
                color="metal",
                collide=False,
            )
            for sx in (-1, 1)
        ],
        box("tailplane", -w * 0.16, w * 0.16, d / 2 - d * 0.13, d / 2 - d * 0.01, zc, zc + h * 0.03),
        hull("fin", fin),
        frustum(
            "spinner",
            -r * 0.3,
            r * 0.3,
            -d / 2,
            -d / 2 + d * 0.04,
            zc - r * 0.3,
            zc + r * 0.3,
            top=0.0,
            axis="y",
            color="dark metal",
        ),
        box(
            "propeller",
            -0.06,
            0.06,
            -d / 2 + d * 0.01,
            -d / 2 + d * 0.02,
            zc - h * 0.34,
            zc + h * 0.34,
            color="black",
            collide=False,
        ),
        *[
            cyl("wheels", x - 0.06, x + 0.06, y - wr, y + wr, 0, 2 * wr, axis="x", color="rubber")
            for x, y in ((-w * 0.11, y_main), (w * 0.11, y_main), (0.0, -d / 2 + d * 0.12))
        ],
        *[
            rod("gear", (x, y, wr), (x * 0.4, y, zc - r * 0.7), 0.03, color="metal", collide=False)
            for x, y in ((-w * 0.11, y_main), (w * 0.11, y_main), (0.0, -d / 2 + d * 0.12))
        ],
    ]


def helicopter(w, d, h, kind):
    """A light helicopter: a rounded cabin on two skids, a tail boom to a fin and tail rotor at +Y,
    a two-blade main rotor whose blades set the width (across X) and reach the front (−Y)."""
    r = w / 2  # rotor radius
    y_mast = -d / 2 + r
    zr = h - 0.08  # the blades' underside
    cab0, cab1 = y_mast - d * 0.15, y_mast + d * 0.1
    tail_r = d * 0.045
    return [
        sphere("cabin", -w * 0.065, w * 0.065, cab0, cab1, h * 0.14, h * 0.72),
        sphere(
            "windows", -w * 0.055, w * 0.055, cab0, cab0 + d * 0.1, h * 0.34, h * 0.68, color="glass", collide=False
        ),
        *[
            cyl("skids", x - 0.04, x + 0.04, cab0 - d * 0.02, cab1 + d * 0.03, 0, 0.08, axis="y", color="dark metal")
            for x in (-w * 0.1, w * 0.1)
        ],
        *[
            rod(
                "skid struts",
                (sx * w * 0.1, y, 0.08),
                (sx * w * 0.05, y, h * 0.2),
                0.03,
                color="dark metal",
                collide=False,
            )
            for sx in (-1, 1)
            for y in (y_mast - d * 0.07, y_mast + d * 0.06)
        ],
        box("engine", -w * 0.04, w * 0.04, y_mast - d * 0.05, y_mast + d * 0.08, h * 0.6, h * 0.8),
        frustum(
            "tail boom", -w * 0.02, w * 0.02, cab1 - d * 0.04, d / 2 - d * 0.05, h * 0.55, h * 0.67, top=2.5, axis="y"
        ),
        hull(
            "fin",
            [
                (x, y, z)
                for x in (-0.03, 0.03)
                for y, z in (
                    (d / 2 - d * 0.1, h * 0.55),
                    (d / 2 - d * 0.04, h * 0.55),
                    (d / 2 - d * 0.06, h * 0.9),
                    (d / 2 - d * 0.02, h * 0.9),
                )
            ],
        ),
        cyl(
            "tail rotor",
            w * 0.02,
            w * 0.02 + 0.04,
            d / 2 - 2 * tail_r,
            d / 2,
            h * 0.72 - tail_r,
            h * 0.72 + tail_r,
            axis="x",
            color="dark metal",
            collide=False,
        ),
        cyl("mast", -0.05, 0.05, y_mast - 0.05, y_mast + 0.05, h * 0.78, zr, color="dark metal", collide=False),
        box("rotor", -w / 2, w / 2, y_mast - 0.13, y_mast + 0.13, zr, h, color="dark metal", collide=False),
        box("rotor", -0.13, 0.13, -d / 2, y_mast + r, zr, h, color="dark metal", collide=False),
    ]


def train(w, d, h, kind, wheel=0.6):
    """A locomotive or railcar: a body with a sloped cab nose at −Y on two bogies, buffers at both
    ends, side windows and a lowered pantograph on the roof. Each bogie collides as one block
    with its wheels (sixteen wheel pieces would not fit the collision budget)."""
    zf, zb, zr = wheel * 1.6, wheel * 2.1, h * 0.94  # bogie top, underframe top, roof
    nose, bw = d * 0.06, w / 2 - 0.02  # the cab's length; the body's half-width (windows stand out)
    face = lambda z: -d / 2 + 0.35 + nose * 0.5 * (z - zb) / (zr - zb)  # noqa: E731 - the sloped cab front
    screen = (zr - h * 0.32, zr - 0.12)
    out = [
        box("underframe", -w / 2 + 0.1, w / 2 - 0.1, -d / 2 + 0.35, d / 2 - 0.35, zf, zb, color="dark metal"),
        box("body", -bw, bw, -d / 2 + nose, d / 2 - 0.35, zb, zr),
        hull(
            "cab",
            [
                (sx * x, y, z)
                for sx in (-1, 1)
                for x, y, z in (
                    (bw, -d / 2 + nose, zb),
                    (bw, -d / 2 + nose, zr),
                    (bw - 0.15, face(zb), zb),
                    (bw - 0.25, face(zr), zr),
                )
            ],
        ),
        hull(
            "windscreen",
            [(sx * (bw - 0.4), face(z) + dy, z) for sx in (-1, 1) for z in screen for dy in (-0.02, 0.03)],
            color="glass",
            collide=False,
        ),
        box(
            "roof",
            -bw + 0.2,
            bw - 0.2,
            -d / 2 + nose + 0.3,
            d / 2 - 0.6,
            zr,
            zr + h * 0.02,
            color="grey",
            collide=False,
        ),
        box("pantograph", -w * 0.25, w * 0.25, -d * 0.2, -d * 0.1, zr + h * 0.02, h, color="dark metal", collide=False),
        *[
            box(
                "windows",
                min(sx * bw, sx * w / 2),
                max(sx * bw, sx * w / 2),
                y,
                y + d * 0.05,
                zr - h * 0.3,
                zr - h * 0.12,
                color="glass",
                collide=False,
            )
            for sx in (-1, 1)
            for y in (-d * 0.3, -d * 0.1, d * 0.1, d * 0.3)
        ],
        *[
            cyl(
                "lights",
                x - 0.1,
                x + 0.1,
                face(zb + 0.3) - 0.04,
                face(zb + 0.3) + 0.02,
                zb + 0.2,
                zb + 0.4,
                axis="y",
                color="light",
                collide=False,
            )
            for x in (-w * 0.3, w * 0.3)
        ],
    ]
    for end in (-1, 1):  # bogies with their wheels, and the buffers
        yc, by = end * (d / 2 - d * 0.2), d * 0.08
        out.append(
            box("bogies", -w * 0.34, w * 0.34, yc - by, yc + by, wheel * 0.5, zf, color="dark metal", collide=False)
        )
        out.append(collider(-w * 0.42, w * 0.42, yc - by, yc + by, 0, zf))
        out += [
            cyl(
                "wheels",
                min(sx * w * 0.34, sx * w * 0.42),
                max(sx * w * 0.34, sx * w * 0.42),
                y - wheel * 0.95,
                y + wheel * 0.95,
                0,
                2 * wheel * 0.95,
                axis="x",
                color="dark metal",
                collide=False,
            )
            for sx in (-1, 1)
            for y in (yc - by * 0.5, yc + by * 0.5)
        ]
        y0, y1 = (-d / 2, -d / 2 + 0.35) if end < 0 else (d / 2 - 0.35, d / 2)
        out += [
            cyl("buffers", x - 0.2, x + 0.2, y0, y1, zf - 0.05, zf + 0.35, axis="y", color="metal")
            for x in (-w * 0.3, w * 0.3)
        ]
    return out


def ship(w, d, h, kind, hull_h=0.4):
    """A motor ship: a pointed hull (bow at −Y, keel at z = 0), cargo hatches on the fore deck, a
    superstructure with the bridge aft and a funnel; `hull_h` is the deck height over the height."""
    zd = h * hull_h
    deck = [
        (0.0, -d / 2),
        (w * 0.36, -d / 2 + d * 0.12),
        (w / 2, -d / 2 + d * 0.3),
        (w / 2, d / 2),
        (-w / 2, d / 2),
        (-w / 2, -d / 2 + d * 0.3),
        (-w * 0.36, -d / 2 + d * 0.12),
    ]
    keel = [(x * 0.7, y) for x, y in deck[1:]] + [(0.0, -d / 2 + d * 0.1)]
    y_house = d / 2 - d * 0.3
    return [
        hull("hull", [(x, y, zd) for x, y in deck] + [(x, min(y, d / 2 - d * 0.02), 0.0) for x, y in keel]),
        *[
            box("hatches", -w * 0.32, w * 0.32, y, y + d * 0.12, zd, zd + h * 0.04, color="dark metal", collide=False)
            for y in (-d / 2 + d * 0.2, -d / 2 + d * 0.35, -d / 2 + d * 0.5)
        ],
        box("superstructure", -w * 0.4, w * 0.4, y_house, d / 2 - d * 0.04, zd, zd + h * 0.3, color="white"),
        box(
            "bridge", -w / 2 + 0.1, w / 2 - 0.1, y_house, y_house + d * 0.1, zd + h * 0.3, zd + h * 0.42, color="white"
        ),
        box(
            "windows",
            -w * 0.4,
            w * 0.4,
            y_house - 0.02,
            y_house,
            zd + h * 0.34,
            zd + h * 0.39,
            color="glass",
            collide=False,
        ),
        cyl("funnel", -w * 0.12, w * 0.12, d / 2 - d * 0.15, d / 2 - d * 0.07, zd + h * 0.3, h, color="black"),
        rod(
            "mast", (0.0, -d / 2 + d * 0.12, zd), (0.0, -d / 2 + d * 0.12, h * 0.85), 0.12, color="white", collide=False
        ),
    ]


RECIPES = {f.__name__: f for f in (airplane, helicopter, train, ship)}
