"""Stage catalog: mesh recipes for vehicles, buildings, fences, street furniture and garden objects.

Vehicles are long along Y with their front (bonnet, headlights) at −Y; buildings have their
door on the −Y wall. Same contract as the other recipes: the pieces touch all six box faces.
"""

from __future__ import annotations

import math

from .prims import beam, blob, box, collider, cyl, frustum, hull, lathe, legs, ring, rod, slab, sphere, vessel


def _wheels(w, d, ys, r, width=0.22, inset=0.0, color="rubber"):
    return [
        cyl("wheels", x0, x0 + width, y - r, y + r, 0, 2 * r, axis="x", color=color)
        for y in ys
        for x0 in (-w / 2 + inset, w / 2 - inset - width)
    ]


def car(w, d, h, kind, wheel=0.32, body=0.58, cabin=(0.28, 0.3), top=(0.12, 0.24)):
    """A modern car (or van, bus, pickup by its parameters): body, glass cabin with roof, wheels."""
    zb = h * body
    r = wheel
    y_axle = d / 2 - max(0.7, 2.2 * r)
    cy0, cy1 = -d / 2 + d * cabin[0], d / 2 - d * cabin[1]
    ty0, ty1 = -d / 2 + d * top[0], d / 2 - d * top[1]
    ty0, ty1 = max(ty0, cy0), min(ty1, cy1)
    cabin_pts = [
        (sx * x, y, z)
        for sx in (-1, 1)
        for x, y, z in (
            (w / 2 - 0.06, cy0, zb),
            (w / 2 - 0.06, cy1, zb),
            (w / 2 - 0.14, ty0, h - 0.05),
            (w / 2 - 0.14, ty1, h - 0.05),
        )
    ]
    roof = [(x, y, z + dz) for x, y, z in cabin_pts if z > zb for dz in (0.0, 0.05)]
    return [
        box("body", -w / 2 + 0.02, w / 2 - 0.02, -d / 2 + 0.06, d / 2 - 0.06, r * 0.7, zb),
        box("bumpers", -w / 2 + 0.06, w / 2 - 0.06, -d / 2, -d / 2 + 0.06, r * 0.7, r * 1.2, color="dark metal"),
        box("bumpers", -w / 2 + 0.06, w / 2 - 0.06, d / 2 - 0.06, d / 2, r * 0.7, r * 1.2, color="dark metal"),
        hull("cabin", cabin_pts, color="glass"),
        hull("roof", roof, color="main", collide=False),
        *[
            box(
                "lights", x0, x0 + 0.2, -d / 2 + 0.04, -d / 2 + 0.06, zb - 0.15, zb - 0.05, color="light", collide=False
            )
            for x0 in (-w / 2 + 0.12, w / 2 - 0.32)
        ],
        *_wheels(w, d, (-y_axle, y_axle), r),
    ]


def oldtimer(w, d, h, kind, r=0.36):
    """A 1930s car: separate fenders over big wheels, a long bonnet with a grille, an upright cabin,
    running boards and a spare wheel on the back."""
    yf, yr = -d / 2 + 0.75, d / 2 - 0.85
    fender = lambda y: [
        (sx * x, y + 0.5 * math.cos(a), r + 0.45 * math.sin(a))  # noqa: E731
        for a in (0.0, 0.6, 1.2, math.pi / 2, 1.9, 2.5, math.pi)
        for sx in (-1, 1)
        for x in (w / 2 - 0.25, w / 2)
    ]
    return [
        *_wheels(w, d, (yf, yr), r, width=0.18, inset=0.04),
        hull("fenders", fender(yf), color="black", collide=False),
        hull("fenders", fender(yr), color="black", collide=False),
        box("running boards", -w / 2, w / 2, yf + 0.4, yr - 0.4, r - 0.05, r + 0.02, color="black"),
        box("chassis", -w / 2 + 0.28, w / 2 - 0.28, -d / 2 + 0.3, d / 2 - 0.2, r - 0.05, r + 0.15, color="black"),
        box("bonnet", -w * 0.27, w * 0.27, -d / 2 + 0.14, -d * 0.08, r + 0.1, h * 0.6),
        box("grille", -w * 0.22, w * 0.22, -d / 2 + 0.08, -d / 2 + 0.14, r + 0.05, h * 0.63, color="silver"),
        *[
            cyl(
                "headlights",
                x - 0.09,
                x + 0.09,
                -d / 2,
                -d / 2 + 0.1,
                h * 0.5,
                h * 0.6,
                axis="y",
                color="silver",
                collide=False,
            )
            for x in (-w * 0.34, w * 0.34)
        ],
        box("cabin", -w / 2 + 0.26, w / 2 - 0.26, -d * 0.08, d * 0.3, r + 0.1, h - 0.06),
        box(
            "windows",
            -w / 2 + 0.25,
            w / 2 - 0.25,
            -d * 0.05,
            d * 0.27,
            h * 0.62,
            h * 0.88,
            color="glass",
            collide=False,
        ),
        box("roof", -w / 2 + 0.22, w / 2 - 0.22, -d * 0.1, d * 0.32, h - 0.06, h, color="black"),
        box("trunk", -w / 2 + 0.3, w / 2 - 0.3, d * 0.3, d / 2 - 0.14, r + 0.1, h * 0.6),
        cyl(
            "spare wheel", -r * 0.9, r * 0.9, d / 2 - 0.14, d / 2, h * 0.2, h * 0.2 + 1.8 * r, axis="y", color="rubber"
        ),
    ]


def truck(w, d, h, kind, r=0.5, cab=2.0):
    yc1 = -d / 2 + cab
    return [
        box("cab", -w / 2 + 0.05, w / 2 - 0.05, -d / 2, yc1, r + 0.1, h * 0.85),
        box(
            "windshield",
            -w / 2 + 0.15,
            w / 2 - 0.15,
            -d / 2 - 0.0,
            -d / 2 + 0.02,
            h * 0.55,
            h * 0.8,
            color="glass",
            collide=False,
        ),
        box("chassis", -w / 2 + 0.3, w / 2 - 0.3, -d / 2 + 0.3, d / 2 - 0.2, r, r + 0.45, color="dark metal"),
        box("cargo box", -w / 2, w / 2, yc1 + 0.1, d / 2, r + 0.45, h, color="white"),
        *_wheels(w, d, (-d / 2 + 1.2, d / 2 - 1.9, d / 2 - 0.85), r, width=0.3, inset=0.05),
    ]


def bicycle(w, d, h, kind, r=0.34):
    yf, yr = -d / 2 + r, d / 2 - r
    seat = (0, yr - 0.35, h * 0.85)
    bar = (0, yf + 0.2, h * 0.92)
    crank = (0, yr - 0.55, r)
    return [
        ring("wheels", -0.03, 0.03, yf - r, yf + r, 0, 2 * r, color="rubber"),
        ring("wheels", -0.03, 0.03, yr - r, yr + r, 0, 2 * r, color="rubber"),
        rod("frame", (0, yr, r), crank, 0.015),
        rod("frame", crank, seat, 0.015),
        rod("frame", crank, bar, 0.018),
        rod("frame", (0, yf, r), bar, 0.015),
        rod("frame", seat, bar, 0.015, collide=False),
        box("saddle", -0.07, 0.07, seat[1] - 0.14, seat[1] + 0.08, h * 0.85, h * 0.9, color="black"),
        rod("handlebar", (-w / 2 + 0.015, bar[1], h - 0.015), (w / 2 - 0.015, bar[1], h - 0.015), 0.015, color="black"),
        sphere(
            "grips", -w / 2, -w / 2 + 0.03, bar[1] - 0.015, bar[1] + 0.015, h - 0.03, h, color="black", collide=False
        ),
        sphere("grips", w / 2 - 0.03, w / 2, bar[1] - 0.015, bar[1] + 0.015, h - 0.03, h, color="black", collide=False),
    ]


def motorcycle(w, d, h, kind, r=0.32):
    yf, yr = -d / 2 + r, d / 2 - r
    return [
        cyl("wheels", -0.07, 0.07, yf - r, yf + r, 0, 2 * r, axis="x", color="rubber"),
        cyl("wheels", -0.08, 0.08, yr - r, yr + r, 0, 2 * r, axis="x", color="rubber"),
        blob("engine", -0.18, 0.18, yf + 0.3, yr - 0.25, r * 0.6, r * 1.8, roundness=0.4, color="dark metal"),
        blob("tank", -0.17, 0.17, yf + 0.35, yf + 0.85, r * 1.8, h * 0.88, roundness=0.6),
        box("seat", -0.14, 0.14, yf + 0.8, yr + 0.05, r * 1.9, h * 0.8, color="black"),
        rod("fork", (0, yf, r), (0, yf + 0.25, h - 0.02), 0.03, color="silver"),
        beam("handlebar", (-w / 2, yf + 0.25, h - 0.02), (w / 2, yf + 0.25, h - 0.02), 0.04, color="black"),
    ]


def tractor(w, d, h, kind):
    rr, rf = 0.75, 0.42
    return [
        cyl("wheels", -w / 2, -w / 2 + 0.4, d / 2 - 2 * rr, d / 2, 0, 2 * rr, axis="x", color="rubber"),
        cyl("wheels", w / 2 - 0.4, w / 2, d / 2 - 2 * rr, d / 2, 0, 2 * rr, axis="x", color="rubber"),
        *_wheels(w, d, (-d / 2 + rf,), rf, width=0.25, inset=0.25),
        box("hood", -w * 0.22, w * 0.22, -d / 2 + 0.1, d / 2 - 2 * rr + 0.2, rf * 1.2, h * 0.55),
        box("body", -w / 2 + 0.4, w / 2 - 0.4, d / 2 - 2 * rr - 0.1, d / 2 - 0.2, rf * 1.2, h * 0.55),
        box("cab", -w / 2 + 0.42, w / 2 - 0.42, d / 2 - 2 * rr, d / 2 - 0.4, h * 0.55, h, color="glass"),
        box("cab roof", -w / 2 + 0.4, w / 2 - 0.4, d / 2 - 2 * rr - 0.05, d / 2 - 0.35, h - 0.06, h, collide=False),
    ]


def house(w, d, h, kind, walls=0.5, overhang=0.3, chimney=True, floors=1, windows=True):
    """A house with a gable roof (ridge along X), a door and windows on the −Y wall, a chimney."""
    o = min(overhang, w * 0.1, d * 0.1)
    zw, zr = h * walls, h * (0.9 if chimney else 1.0)
    yf = -d / 2 + o
    roof = [(x, y, z) for x in (-w / 2, w / 2) for y, z in ((-d / 2, zw - 0.1), (d / 2, zw - 0.1), (0, zr))]
    roof += [(x, y, z + 0.12) for x, y, z in roof if z < zr]
    door_h, door_w = min(2.0, zw * 0.8), min(0.9, w * 0.3)
    win = min(1.0, w * 0.16)
    out = [
        box("walls", -w / 2 + o, w / 2 - o, yf, d / 2 - o, 0, zw, color="main"),
        hull("roof", roof, color="roof"),
        box(
            "door",
            -door_w / 2,
            door_w / 2,
            yf - 0.05 * min(1.0, w / 4),
            yf,
            0,
            door_h,
            color="charcoal" if not windows else "dark wood",
            collide=False,
        ),
    ]
    for f in range(floors if windows else 0):
        z0 = zw * (0.35 + f) / floors if floors > 1 else zw * 0.35
        z1 = z0 + min(1.2, zw * 0.3 / floors * 1.6)
        for x in (-w * 0.3, w * 0.3):
            out.append(box("windows", x - win / 2, x + win / 2, yf - 0.04, yf, z0, z1, color="glass", collide=False))
    if chimney:
        out.append(box("chimney", w * 0.18, w * 0.18 + 0.6, d * 0.05, d * 0.05 + 0.6, zw, h, color="brick"))
    return out


def tower(w, d, h, kind, taper=0.75, lantern=True):
    """A round tower (lighthouse, silo, water or watch tower): a plinth, a tapering shaft with a
    door at −Y, a gallery, a glazed lantern room (or none) and a conical roof."""
    zp, zg = min(0.6, h * 0.05), h * 0.78  # plinth top, gallery
    zl = zg + h * 0.02
    zroof = zl + (h * 0.1 if lantern else 0.0)
    r0 = 0.42  # the shaft's radius at the bottom, as a fraction of the width
    out = [
        cyl("plinth", -w / 2, w / 2, -d / 2, d / 2, 0, zp, color="stone"),
        frustum("shaft", -w * r0, w * r0, -d * r0, d * r0, zp, zg, top=taper),
        cyl("gallery", -w * 0.45, w * 0.45, -d * 0.45, d * 0.45, zg, zl, color="dark metal"),
        frustum("roof", -w * 0.3, w * 0.3, -d * 0.3, d * 0.3, zroof, h, top=0.0, color="roof"),
        box(
            "door",
            -min(0.5, w * 0.1),
            min(0.5, w * 0.1),
            -d * r0 - 0.02,
            -d * r0 + 0.1,
            zp,
            zp + min(2.1, h * 0.15),
            color="dark wood",
            collide=False,
        ),
    ]
    if lantern:
        out.append(cyl("lantern", -w * 0.25, w * 0.25, -d * 0.25, d * 0.25, zl, zroof, color="light"))
    for z in (h * 0.35, h * 0.6):  # small windows up the −Y side, on the tapering wall
        r = r0 * (1 - (1 - taper) * (z - zp) / (zg - zp))
        out.append(
            box(
                "windows",
                -w * 0.04,
                w * 0.04,
                -d * r - 0.02,
                -d * r + 0.1,
                z,
                z + h * 0.04,
                color="glass",
                collide=False,
            )
        )
    return out


def tent(w, d, h, kind):
    return [
        hull("canvas", [(x, y, 0) for x in (-w / 2, w / 2) for y in (-d / 2, d / 2)] + [(0, -d / 2, h), (0, d / 2, h)]),
        hull(
            "door",
            [
                (-w * 0.2, -d / 2 - 0.0, 0),
                (w * 0.2, -d / 2, 0),
                (0, -d / 2, h * 0.7),
                (-w * 0.2, -d / 2 + 0.01, 0),
                (w * 0.2, -d / 2 + 0.01, 0),
                (0, -d / 2 + 0.01, h * 0.7),
            ],
            color="charcoal",
            collide=False,
        ),
    ]


def fence(w, d, h, kind, pickets=True):
    """A fence segment along X: posts, two rails and pickets; one convex box collides for all."""
    n_posts = max(2, round(w / 1.2) + 1)
    out = [collider(-w / 2, w / 2, -d / 2, d / 2, 0, h)]
    for i in range(n_posts):
        x = -w / 2 + i * (w - 0.08) / (n_posts - 1)
        out.append(box("posts", x, x + 0.08, -d / 2, d / 2, 0, h, collide=False))
    for z in (h * 0.25, h * 0.7):
        out.append(box("rails", -w / 2, w / 2, -0.02, d / 2 - 0.01, z, z + 0.07, collide=False))
    if pickets:
        n = max(2, int(w / 0.15))
        for i in range(n):
            x = -w / 2 + 0.1 + i * (w - 0.28) / max(n - 1, 1)
            out.append(box("pickets", x, x + 0.08, -d / 2 + 0.005, -0.02, 0.05, h - 0.04, collide=False))
    return out


def garden_wall(w, d, h, kind):
    return [
        box("wall", -w / 2 + 0.03, w / 2 - 0.03, -d / 2 + 0.03, d / 2 - 0.03, 0, h - 0.06, color="main"),
        box("coping", -w / 2, w / 2, -d / 2, d / 2, h - 0.06, h, color="stone"),
    ]


def post_lamp(w, d, h, kind, head=0.22, post=0.1):
    """Garden lanterns and street lamps: a base, a post and a glazed head with a pointed cap."""
    hz = h * (1 - head)
    return [
        cyl("base", -w * 0.4, w * 0.4, -d * 0.4, d * 0.4, 0, min(0.15, h * 0.05), color="main"),
        cyl("post", -w * post, w * post, -d * post, d * post, 0, hz, color="main"),
        box("glass", -w * 0.3, w * 0.3, -d * 0.3, d * 0.3, hz, hz + (h - hz) * 0.6, color="light"),
        frustum("cap", -w / 2, w / 2, -d / 2, d / 2, hz + (h - hz) * 0.6, h * 0.98, top=0.0, sections=4, color="main"),
        sphere("finial", -0.02, 0.02, -0.02, 0.02, h * 0.98 - 0.01, h, color="main", collide=False),
    ]


def traffic_light(w, d, h, kind):
    hz = h - 0.9
    return [
        cyl("pole", -0.06, 0.06, -0.06 + d * 0.2, 0.06 + d * 0.2, 0, hz, color="dark metal"),
        box("head", -w / 2, w / 2, -d / 2 + 0.02, d / 2, hz, h, color="black"),
        *[
            cyl(
                "lamps",
                -w * 0.3,
                w * 0.3,
                -d / 2,
                -d / 2 + 0.02,
                hz + 0.05 + i * 0.28,
                hz + 0.05 + i * 0.28 + w * 0.6,
                axis="y",
                color=c,
                collide=False,
            )
            for i, c in enumerate(("green", "yellow", "red"))
        ],
    ]


def sign(w, d, h, kind, panel=0.35):
    return [
        cyl("pole", -0.03, 0.03, -d / 2, d / 2, 0, h * (1 - panel), color="dark metal"),
        box("panel", -w / 2, w / 2, -d / 2, d / 2, h * (1 - panel), h),
    ]


def mailbox(w, d, h, kind):
    z = h * 0.7
    return [
        box("post", -0.04, 0.04, -0.04, 0.04, 0, z, color="dark wood"),
        box("box", -w / 2, w / 2, -d / 2, d / 2, z, h - w / 2),
        cyl("top", -w / 2, w / 2, -d / 2, d / 2, h - w, h, axis="y"),
    ]


def hydrant(w, d, h, kind):
    return [
        lathe(
            "body",
            -d / 2,
            d / 2,
            -d / 2,
            d / 2,
            0,
            h,
            ((1.2, 0.0), (1.2, 0.06), (1.0, 0.08), (1.0, 0.8), (0.8, 0.9), (0.3, 1.0)),
        ),
        cyl("nozzles", -w / 2, w / 2, -d * 0.12, d * 0.12, h * 0.55, h * 0.7, axis="x"),
        cyl("nozzle", -d * 0.14, d * 0.14, -d / 2, 0, h * 0.45, h * 0.68, axis="y", collide=False),
    ]


def fire_pit(w, d, h, kind, ring_=True):
    """A stone ring with crossed logs and a flame; a campfire has no ring."""
    out = []
    if ring_:
        out.append(
            vessel(
                "ring",
                -w / 2,
                w / 2,
                -d / 2,
                d / 2,
                0,
                h * 0.6,
                profile=((1, 0), (0.95, 1)),
                wall=0.2,
                floor=0.15,
                color="stone",
                sectors=8,
            )
        )
        lw, z0 = w * 0.3, h * 0.09
    else:  # two crossed logs on the ground set the footprint, a teepee of sticks stands on them
        lw, z0 = w * 0.3, h * 0.25
        out.append(cyl("logs", -w / 2, w / 2, -d * 0.07, d * 0.07, 0, h * 0.12, axis="x", color="bark"))
        out.append(cyl("logs", -w * 0.07, w * 0.07, -d / 2, d / 2, h * 0.1, h * 0.25, axis="y", color="bark"))
    for a in (0.3, 1.3, 2.3):
        c, s = math.cos(a) * lw, math.sin(a) * lw
        out.append(rod("logs", (-c, -s, z0 + 0.05), (c * 0.2, s * 0.2, z0 + h * 0.35), 0.04, color="bark"))
    out.append(
        frustum("flame", -w * 0.15, w * 0.15, -d * 0.15, d * 0.15, z0 + 0.05, h, top=0.0, color="fire", collide=False)
    )
    return out


def rock(w, d, h, kind):
    return [sphere("rock", -w / 2, w / 2, -d / 2, d / 2, 0, h, color="main", detail=1)]


def log(w, d, h, kind):
    return [
        cyl("log", -w / 2, w / 2, -d / 2, d / 2, 0, h, axis="x", color="bark"),
        cyl(
            "ends",
            -w / 2,
            -w / 2 + 0.005,
            -d * 0.45,
            d * 0.45,
            h * 0.05,
            h * 0.95,
            axis="x",
            color="light wood",
            collide=False,
        ),
    ]


def parasol(w, d, h, kind, canopy=0.2):
    zc = h * (1 - canopy)
    return [
        cyl("base", -0.22, 0.22, -0.22, 0.22, 0, 0.08, color="dark metal"),
        cyl("pole", -0.02, 0.02, -0.02, 0.02, 0.08, h * 0.97, color="white"),
        frustum("canopy", -w / 2, w / 2, -d / 2, d / 2, zc, h, top=0.0, sections=8),
    ]


def grill(w, d, h, kind):
    z = h * 0.55
    return [
        vessel(
            "bowl",
            -w / 2,
            w / 2,
            -d / 2,
            d / 2,
            z,
            h * 0.8,
            profile=((0.55, 0), (1, 1)),
            wall=0.05,
            floor=0.15,
            color="black",
            sectors=6,
        ),
        sphere("lid", -w * 0.48, w * 0.48, -d * 0.48, d * 0.48, h * 0.72, h, color="black", collide=False),
        *legs("legs", -w * 0.2, w * 0.2, -d * 0.2, d * 0.2, 0, z + 0.03, 0.03, color="dark metal", round_=True),
    ]


def wheelbarrow(w, d, h, kind):
    return [
        hull(
            "tray",
            [
                (x * f, y, z)
                for x, y, z, f in (
                    (w / 2, -d * 0.25, h * 0.4, 0.7),
                    (w / 2, d * 0.2, h * 0.4, 0.7),
                    (w / 2, -d * 0.4, h, 1),
                    (w / 2, d * 0.25, h, 1),
                )
                for x in (x, -x)
            ]
            + [(0, -d * 0.25, h * 0.4)],
            color="main",
        ),
        cyl("wheel", -0.04, 0.04, -d / 2, -d / 2 + 0.36, 0, 0.36, axis="x", color="rubber"),
        *[
            beam("handles", (sx * w * 0.3, -d * 0.3, h * 0.42), (sx * w * 0.3, d / 2, h * 0.6), 0.04, color="dark wood")
            for sx in (-1, 1)
        ],
        *[
            box("legs", sx * w * 0.3 - 0.02, sx * w * 0.3 + 0.02, d * 0.15, d * 0.19, 0, h * 0.5, color="dark metal")
            for sx in (-1, 1)
        ],
    ]


def ladder(w, d, h, kind, rungs=6):
    """A step ladder: two inclined frames meeting at the top, rungs on the front one."""
    top = [(sx * w * 0.4, y, h) for sx in (-1, 1) for y in (-0.04, 0.04)]
    out = []
    for y in (-d / 2, d / 2):
        for sx in (-1, 1):
            out.append(
                beam(
                    "rails",
                    (sx * (w / 2 - 0.02), y - math.copysign(0.02, y), 0),
                    (sx * w * 0.4, y * 0.08, h - 0.04),
                    0.04,
                )
            )
    for i in range(1, rungs + 1):
        f = i / (rungs + 1)
        z = f * h
        y = -d / 2 * (1 - f) * 0.93
        out.append(
            box(
                "rungs",
                -w * 0.4 * (1 + 0.25 * (1 - f)) + 0.01,
                w * 0.4 * (1 + 0.25 * (1 - f)) - 0.01,
                y - 0.06,
                y + 0.02,
                z - 0.015,
                z + 0.015,
                collide=False,
            )
        )
    out.append(hull("top", top + [(x, y, h - 0.04) for x, y, _ in top], color="dark metal"))
    return out


def birdbath(w, d, h, kind):
    return [
        cyl("foot", -w * 0.3, w * 0.3, -d * 0.3, d * 0.3, 0, 0.05, color="stone"),
        frustum("pedestal", -w * 0.12, w * 0.12, -d * 0.12, d * 0.12, 0.05, h * 0.8, top=0.7, color="stone"),
        vessel(
            "basin",
            -w / 2,
            w / 2,
            -d / 2,
            d / 2,
            h * 0.78,
            h,
            profile=((0.4, 0), (1, 1)),
            wall=0.08,
            floor=0.35,
            color="stone",
            sectors=6,
        ),
    ]


def fountain(w, d, h, kind):
    return [
        vessel(
            "basin",
            -w / 2,
            w / 2,
            -d / 2,
            d / 2,
            0,
            h * 0.3,
            profile=((1, 0), (1, 1)),
            wall=0.06,
            floor=0.2,
            color="stone",
            sectors=8,
        ),
        cyl("column", -w * 0.06, w * 0.06, -d * 0.06, d * 0.06, h * 0.05, h * 0.8, color="stone"),
        frustum("bowl", -w * 0.25, w * 0.25, -d * 0.25, d * 0.25, h * 0.8, h, top=2.5, color="stone"),
        cyl("water", -w * 0.22, w * 0.22, -d * 0.22, d * 0.22, h * 0.98, h, color="water", collide=False),
    ]


def gnome(w, d, h, kind):
    return [
        frustum("body", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.5, top=0.6, color="blue"),
        sphere("head", -w * 0.3, w * 0.3, -d * 0.3, d * 0.3, h * 0.45, h * 0.68, color="skin"),
        hull(
            "beard",
            [
                (-w * 0.22, -d * 0.32, h * 0.55),
                (w * 0.22, -d * 0.32, h * 0.55),
                (0, -d * 0.4, h * 0.35),
                (-w * 0.22, -d * 0.1, h * 0.55),
                (w * 0.22, -d * 0.1, h * 0.55),
            ],
            color="white",
            collide=False,
        ),
        frustum("hat", -w * 0.32, w * 0.32, -d * 0.32, d * 0.32, h * 0.62, h, top=0.0, color="red"),
    ]


def deck_chair(w, d, h, kind):
    s = kind.surface_height * h
    return [
        box("seat", -w / 2, w / 2, -d / 2, d * 0.1, s - 0.04, s),
        slab("back", (0, d * 0.1, s), (0, d / 2 - 0.025, h), w, 0.05),
        *legs("legs", -w / 2, w / 2, -d / 2, d * 0.1, 0, s - 0.04, 0.04, color="light wood"),
        box("back legs", -w / 2, w / 2, d / 2 - 0.25, d / 2, 0, 0.04, color="light wood"),
    ]


RECIPES = {
    f.__name__: f
    for f in (
        car,
        oldtimer,
        truck,
        bicycle,
        motorcycle,
        tractor,
        house,
        tower,
        tent,
        fence,
        garden_wall,
        post_lamp,
        traffic_light,
        sign,
        mailbox,
        hydrant,
        fire_pit,
        rock,
        log,
        parasol,
        grill,
        wheelbarrow,
        ladder,
        birdbath,
        fountain,
        gnome,
        deck_chair,
    )
}
