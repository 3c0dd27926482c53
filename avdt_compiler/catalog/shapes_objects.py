"""Stage catalog: mesh recipes for household objects (containers, tableware, food, office, electronics, lamps, decor).

Same contract as the furniture recipes: pieces touch the six faces of [−w/2, w/2] × [−d/2, d/2]
× [0, h]; fronts (screens, speaker cones, clock faces) face −Y; long thin things lying on a table
(cutlery, pens) point along Y.
"""

from __future__ import annotations

from .prims import blob, box, cyl, frustum, hull, lathe, open_box, rod, slab, sphere, vessel


def crate(w, d, h, kind, wall=0.015, posts=False):
    out = [open_box("shell", -w / 2, w / 2, -d / 2, d / 2, 0, h, wall, kind.inner_floor * h)]
    if posts:  # corner posts and a mid band read as a slatted crate
        p = min(0.04, w * 0.08, d * 0.08)
        for x0, y0 in ((-w / 2, -d / 2), (w / 2 - p, -d / 2), (-w / 2, d / 2 - p), (w / 2 - p, d / 2 - p)):
            out.append(box("posts", x0, x0 + p, y0, y0 + p, 0, h, color="dark wood", collide=False))
    return out


def basket(w, d, h, kind, handle=True):
    body = h * 0.62 if handle else h
    out = [
        vessel(
            "body",
            -w / 2,
            w / 2,
            -d / 2,
            d / 2,
            0,
            body,
            profile=((0.82, 0), (1, 1)),
            wall=0.04,
            floor=kind.inner_floor * h / body,
            sectors=8,
        )
    ]
    if handle:
        pts = [(-w * 0.46, 0, body * 0.9), (-w * 0.3, 0, h - 0.012), (w * 0.3, 0, h - 0.012), (w * 0.46, 0, body * 0.9)]
        for a, b in zip(pts, pts[1:]):
            out.append(rod("handle", a, b, 0.012, collide=False))
    return out


def bowl_like(w, d, h, kind, profile=((0.6, 0), (1, 1)), wall=0.07, sectors=8, handle=None):
    """Bowls, cups, glasses, vases, pots, buckets, bins: a vessel, optionally with handles."""
    hw = 0.0 if handle is None else min(w * 0.22, 0.05 if handle == "side" else w * 0.2)
    if handle == "long":
        hw = w * 0.45
    x0 = -w / 2 + (hw if handle == "two" else 0.0)
    x1 = w / 2 - hw
    out = [
        vessel("body", x0, x1, -d / 2, d / 2, 0, h, profile=profile, wall=wall, floor=kind.inner_floor, sectors=sectors)
    ]
    if handle == "side":  # a bracket: two arms from the wall and a grip
        bar = min(0.01, hw * 0.3)
        for z0, z1 in ((h * 0.22, h * 0.22 + bar), (h * 0.8 - bar, h * 0.8)):
            out.append(box("handle", x1 - 0.004, w / 2, -0.006, 0.006, z0, z1, collide=False))
        out.append(box("handle", w / 2 - bar, w / 2, -0.006, 0.006, h * 0.22, h * 0.8, collide=False))
    elif handle == "two":
        for a, b in ((-w / 2, x0 + 0.01), (x1 - 0.01, w / 2)):
            out.append(box("handles", a, b, -d * 0.1, d * 0.1, h * 0.78, h * 0.86, color="dark metal"))
    elif handle == "long":
        out.append(box("handle", x1 - 0.01, w / 2, -0.015, 0.015, h * 0.6, h, color="black"))
    return out


def wine_glass(w, d, h, kind):
    cup0 = h * 0.5
    return [
        cyl("foot", -w * 0.4, w * 0.4, -d * 0.4, d * 0.4, 0, 0.004, color="glass"),
        cyl("stem", -0.004, 0.004, -0.004, 0.004, 0.004, cup0, color="glass"),
        vessel(
            "bowl",
            -w / 2,
            w / 2,
            -d / 2,
            d / 2,
            cup0,
            h,
            profile=((0.35, 0), (1, 1)),
            wall=0.06,
            floor=(kind.inner_floor * h - cup0) / (h - cup0),
            color="glass",
            sectors=8,
        ),
    ]


def lathe_solid(w, d, h, kind, radii=((1, 0), (1, 1)), cap=None, cap_color="dark metal", extra=None):
    """Bottles, jars, barrels, fruit and other round solids, optionally with a cap or flame on top."""
    top = h - cap if cap else h
    out = [lathe("body", -w / 2, w / 2, -d / 2, d / 2, 0, top, radii)]
    if cap:
        r = min(radii[-1][0], 1.0) * 0.5
        out.append(cyl("cap", -w * r, w * r, -d * r, d * r, top, h, color=cap_color))
    if extra == "flame":
        out[-1] = frustum(
            "flame", -w * 0.12, w * 0.12, -d * 0.12, d * 0.12, top, h, top=0.0, color="fire", collide=False
        )
    return out


def fruit(w, d, h, kind, shape="sphere", stem=0.1):
    body = h * (1 - stem)
    if shape == "egg":
        radii = ((0.0, 0.0), (0.6, 0.08), (0.92, 0.25), (1.0, 0.42), (0.92, 0.62), (0.7, 0.82), (0.4, 0.95), (0.0, 1.0))
        return [lathe("body", -w / 2, w / 2, -d / 2, d / 2, 0, h, radii[1:-1])]
    if shape == "pear":
        radii = ((0.55, 0.04), (0.95, 0.2), (1.0, 0.35), (0.7, 0.6), (0.45, 0.8), (0.25, 1.0))
        out = [lathe("body", -w / 2, w / 2, -d / 2, d / 2, 0, body, radii)]
    else:
        out = [sphere("body", -w / 2, w / 2, -d / 2, d / 2, 0, body)]
    if stem:
        out.append(cyl("stem", -0.004, 0.004, -0.004, 0.004, body * 0.9, h, color="bark", collide=False))
    return out


def banana(w, d, h, kind):
    pts = [(-w / 2, h * 0.9), (-w * 0.25, h * 0.25), (w * 0.25, h * 0.25), (w / 2, h * 0.9)]
    out = []
    for (xa, za), (xb, zb) in zip(pts, pts[1:]):
        corners = [
            (x, y, z + dz) for x, z in ((xa, za), (xb, zb)) for y in (-d / 2, d / 2) for dz in (-h * 0.25, h * 0.1)
        ]
        out.append(hull("body", [(x, y, min(max(z, 0.0), h)) for x, y, z in corners]))
    return out


def loaf(w, d, h, kind):
    return [
        box("base", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.45),
        cyl("crust", -w / 2, w / 2, -d / 2, d / 2, h * 0.1, h, axis="x"),
    ]


def cake(w, d, h, kind):
    return [
        cyl("sponge", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.85, color="cream"),
        cyl("icing", -w * 0.48, w * 0.48, -d * 0.48, d * 0.48, h * 0.85, h),
    ]


def cutlery(w, d, h, kind, head="knife"):
    """Knife, fork, spoon lying flat, pointing along +Y (the handle towards the viewer)."""
    handle_len = d * 0.45
    out = [
        box(
            "handle",
            -w * 0.3,
            w * 0.3,
            -d / 2,
            -d / 2 + handle_len,
            0,
            h if head == "knife" else h * 0.5,
            color="metal",
        )
    ]
    y0 = -d / 2 + handle_len
    if head == "knife":
        out.append(
            hull(
                "blade",
                [
                    (x, y, z)
                    for x, y in ((-w / 2, y0), (w / 2, y0), (w / 2, d / 2 - 0.02), (0, d / 2))
                    for z in (0, h * 0.3)
                ],
                color="silver",
            )
        )
    elif head == "fork":
        out.append(box("head", -w / 2, w / 2, y0, y0 + d * 0.25, 0, h * 0.5, color="silver"))
        for i in range(4):
            x = -w / 2 + i * w / 3.7
            out.append(box("tines", x, x + w * 0.12, y0 + d * 0.25, d / 2, 0, h * 0.5, color="silver", collide=False))
        out.append(box("tines", -w / 2, w / 2, y0 + d * 0.25, y0 + d * 0.3, h * 0.6, h, color="silver", collide=False))
    else:
        out.append(sphere("bowl", -w / 2, w / 2, y0, d / 2, 0, h, color="silver"))
    return out


def book(w, d, h, kind, pages="paper"):
    return [
        box("cover", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.15),
        box("cover", -w / 2, w / 2, -d / 2, d / 2, h * 0.85, h),
        box("cover", -w / 2, -w / 2 + h * 0.15, -d / 2, d / 2, h * 0.15, h * 0.85),
        box("pages", -w / 2 + h * 0.15, w / 2 - 0.004, -d / 2 + 0.004, d / 2 - 0.004, h * 0.15, h * 0.85, color=pages),
    ]


def pen(w, d, h, kind, tip=0.15):
    return [
        cyl("body", -w / 2, w / 2, -d / 2 + d * tip, d / 2, 0, h, axis="y"),
        frustum("tip", -w / 2, w / 2, -d / 2, -d / 2 + d * tip, 0, h, top=0.2, axis="y", color="silver"),
    ]


def screen(w, d, h, kind, stand=0.12, panel=0.06, foot=0.6):
    """TVs and monitors: a panel with a dark screen on −Y, on a neck and foot."""
    py0, py1 = -panel / 2, panel / 2
    return [
        box("foot", -w * foot / 2, w * foot / 2, -d / 2, d / 2, 0, 0.02, color="dark metal"),
        box("neck", -w * 0.05, w * 0.05, py1, py1 + 0.03, 0.02, stand + 0.05, color="dark metal"),
        box("panel", -w / 2, w / 2, py0 + 0.003, py1, stand, h, color="black"),
        box(
            "screen",
            -w / 2 + 0.01,
            w / 2 - 0.01,
            py0,
            py0 + 0.003,
            stand + 0.03,
            h - 0.01,
            color="screen",
            collide=False,
        ),
    ]


def laptop(w, d, h, kind, base=0.02):
    hinge = d / 2 - 0.07
    lid = [
        (x, y, z)
        for x in (-w / 2, w / 2)
        for y, z in ((hinge, base), (hinge + 0.01, base), (d / 2 - 0.008, h), (d / 2, h))
    ]
    face = [
        (x, y - 0.002, z)
        for x in (-w / 2 + 0.01, w / 2 - 0.01)
        for y, z in ((hinge + 0.003, base + 0.015), (d / 2 - 0.01, h - 0.01))
    ]
    face += [(x, y + 0.004, z) for x, y, z in face]
    return [
        box("base", -w / 2, w / 2, -d / 2, hinge + 0.01, 0, base, color="silver"),
        box(
            "keyboard",
            -w / 2 + 0.02,
            w / 2 - 0.02,
            -d / 2 + 0.1,
            hinge - 0.01,
            base,
            base + 0.001,
            color="black",
            collide=False,
        ),
        hull("lid", lid, color="silver"),
        hull("screen", face, color="screen", collide=False),
    ]


def speaker(w, d, h, kind, drivers=((0.8, 0.12),), grille=False, knobs=0):
    """Loudspeakers, subwoofers, amplifiers: a cabinet with round drivers or a grille on −Y."""
    out = [box("cabinet", -w / 2, w / 2, -d / 2 + 0.008, d / 2, 0, h, color="main")]
    for z, size in drivers:  # (height fraction, diameter fraction of width)
        r = w * size / 2
        out.append(
            cyl(
                "drivers",
                -r,
                r,
                -d / 2,
                -d / 2 + 0.008,
                h * z - r,
                h * z + r,
                axis="y",
                color="charcoal",
                collide=False,
            )
        )
    if grille:
        out.append(
            box(
                "grille",
                -w / 2 + 0.03,
                w / 2 - 0.03,
                -d / 2,
                -d / 2 + 0.008,
                0.03,
                h * 0.72,
                color="charcoal",
                collide=False,
            )
        )
    for i in range(knobs):
        x = -w / 2 + (i + 1) * w / (knobs + 1)
        out.append(
            cyl(
                "knobs",
                x - 0.012,
                x + 0.012,
                -d / 2,
                -d / 2 + 0.008,
                h * 0.84,
                h * 0.84 + 0.024,
                axis="y",
                color="silver",
                collide=False,
            )
        )
    return out


def appliance(w, d, h, kind, face="panel", top=None):
    """Boxy devices: printers, scanners, microwaves, towers, cameras; a front detail (panel, window,
    slot, lens) and optionally a paper tray or a lid on top."""
    out = [box("body", -w / 2, w / 2, -d / 2 + 0.005, d / 2, 0, h * (0.8 if top == "tray" else 1.0))]
    if face == "window":
        out.append(
            box(
                "window",
                -w / 2 + 0.03,
                w * 0.15,
                -d / 2,
                -d / 2 + 0.005,
                h * 0.15,
                h * 0.85,
                color="screen",
                collide=False,
            )
        )
    elif face == "slot":
        out.append(
            box(
                "slot", -w * 0.35, w * 0.35, -d / 2, -d / 2 + 0.005, h * 0.45, h * 0.55, color="charcoal", collide=False
            )
        )
    elif face == "lens":
        out.append(
            cyl(
                "lens",
                -w * 0.15,
                w * 0.15,
                -d / 2,
                -d / 2 + 0.005,
                h * 0.2,
                h * 0.8,
                axis="y",
                color="charcoal",
                collide=False,
            )
        )
    else:
        out.append(
            box(
                "panel",
                w * 0.1,
                w / 2 - 0.02,
                -d / 2,
                -d / 2 + 0.005,
                h * 0.6,
                h * 0.9,
                color="charcoal",
                collide=False,
            )
        )
    if top == "tray":  # a paper tray leaning back
        out.append(slab("tray", (0, d * 0.05, h * 0.8), (0, d / 2, h - 0.006), w * 0.7, 0.012, color="charcoal"))
    elif top == "lid":
        out[0] = box("body", -w / 2, w / 2, -d / 2 + 0.005, d / 2, 0, h * 0.8)
        out.append(box("lid", -w / 2, w / 2, -d / 2 + 0.005, d / 2, h * 0.8, h, color="charcoal"))
    return out


def telephone(w, d, h, kind):
    return [
        hull(
            "base",
            [
                (x, y, z)
                for x in (-w / 2, w / 2)
                for y, z in ((-d / 2, 0), (d / 2, 0), (-d / 2, h * 0.3), (d / 2, h * 0.6))
            ],
        ),
        box("handset", -w / 2, w / 2, d * 0.05, d * 0.3, h * 0.6, h, color="main"),
        box("keypad", -w * 0.3, w * 0.3, -d * 0.4, -d * 0.05, h * 0.3, h * 0.45, color="charcoal", collide=False),
    ]


def slab_device(w, d, h, kind, face="screen", margin=0.1):
    """Smartphones, tablets, keyboards, game consoles: a flat body with a face on top."""
    m = min(w, d) * margin
    return [
        box("body", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.85),
        box("face", -w / 2 + m, w / 2 - m, -d / 2 + m, d / 2 - m, h * 0.85, h, color=face, collide=False),
    ]


def lamp(w, d, h, kind, shade=0.45, base=0.6, shade_top=0.65):
    """Table and floor lamps: a base, a stem and a shade whose rim sets the width."""
    sh0 = h * (1 - shade)
    return [
        cyl(
            "base", -w * base / 2, w * base / 2, -d * base / 2, d * base / 2, 0, min(0.04, h * 0.08), color="dark metal"
        ),
        cyl("stem", -0.012, 0.012, -0.012, 0.012, 0.02, sh0 + (h - sh0) * 0.6, color="dark metal"),
        frustum("shade", -w / 2, w / 2, -d / 2, d / 2, sh0, h, top=shade_top, color="main"),
    ]


def desk_lamp(w, d, h, kind):
    base_y = d / 2 - w / 2
    elbow = (0, d / 2 - w * 0.3, h * 0.75)
    head = (0, -d / 2 + w * 0.35, h * 0.9)
    return [
        cyl("base", -w / 2, w / 2, base_y - w / 2, d / 2, 0, 0.03, color="dark metal"),
        rod("arm", (0, base_y, 0.03), elbow, 0.01, color="dark metal"),
        rod("arm", elbow, head, 0.01, color="dark metal"),
        frustum("head", -w * 0.35, w * 0.35, -d / 2, -d / 2 + w * 0.7, h * 0.62, h, top=0.35, color="main"),
    ]


def pendant(w, d, h, kind, shade=0.4):
    return [
        cyl("cord", -0.005, 0.005, -0.005, 0.005, h * shade, h, color="black", collide=False),
        frustum("shade", -w / 2, w / 2, -d / 2, d / 2, 0, h * shade, top=0.35, color="main"),
        sphere("bulb", -w * 0.12, w * 0.12, -d * 0.12, d * 0.12, h * 0.02, h * 0.12, color="light", collide=False),
    ]


def wall_screen(w, d, h, kind):
    """A TV on a wall: the panel and its bracket (+Y, the wall side), the screen facing −Y."""
    return [
        box("bracket", -w * 0.15, w * 0.15, d / 2 - 0.02, d / 2, h * 0.3, h * 0.7, color="dark metal"),
        box("panel", -w / 2, w / 2, -d / 2 + 0.003, d / 2 - 0.02, 0, h, color="black"),
        box(
            "screen", -w / 2 + 0.01, w / 2 - 0.01, -d / 2, -d / 2 + 0.003, 0.01, h - 0.01, color="screen", collide=False
        ),
    ]


def sconce(w, d, h, kind):
    """A wall lamp: a back plate on the wall (+Y), an arm, a shade opening up."""
    return [
        box("plate", -w * 0.25, w * 0.25, d / 2 - 0.02, d / 2, 0, h * 0.5, color="dark metal"),
        cyl("arm", -0.01, 0.01, -d * 0.1, d / 2 - 0.02, h * 0.25, h * 0.3, axis="y", color="dark metal"),
        frustum("shade", -w / 2, w / 2, -d / 2, -d / 2 + w, h * 0.25, h, top=1.5, color="main"),
        sphere(
            "bulb",
            -w * 0.15,
            w * 0.15,
            -d / 2 + w * 0.35,
            -d / 2 + w * 0.65,
            h * 0.35,
            h * 0.55,
            color="light",
            collide=False,
        ),
    ]


def chandelier(w, d, h, kind, arms=8):
    """A chain from the ceiling (the top), a body, arms in a ring with a candle bulb on each."""
    out = [
        cyl("chain", -0.01, 0.01, -0.01, 0.01, h * 0.55, h, color="main", collide=False),
        sphere("body", -w * 0.12, w * 0.12, -d * 0.12, d * 0.12, h * 0.15, h * 0.55),
    ]
    import math

    for i in range(arms):
        a = 2 * math.pi * i / arms
        x, y = (w / 2 - 0.025) * math.cos(a), (d / 2 - 0.025) * math.sin(a)
        out.append(
            box(
                "arms",
                min(0, x) - 0.01,
                max(0, x) + 0.01,
                min(0, y) - 0.01,
                max(0, y) + 0.01,
                h * 0.2,
                h * 0.24,
                collide=False,
            )
        )
        out.append(
            cyl("candles", x - 0.02, x + 0.02, y - 0.02, y + 0.02, h * 0.24, h * 0.36, color="white", collide=False)
        )
        out.append(
            sphere(
                "bulbs", x - 0.025, x + 0.025, y - 0.025, y + 0.025, h * 0.36, h * 0.44, color="light", collide=False
            )
        )
    out.append(cyl("drop", -0.03, 0.03, -0.03, 0.03, 0, h * 0.15, color="glass", collide=False))
    return out


def ceiling_fan(w, d, h, kind, blades=4):
    """A downrod from the ceiling (the top), a motor housing, four blades and a light under it."""
    import math

    out = [
        cyl("downrod", -0.015, 0.015, -0.015, 0.015, h * 0.55, h, color="main"),
        cyl("motor", -0.12, 0.12, -0.12, 0.12, h * 0.3, h * 0.55),
        sphere("light", -0.09, 0.09, -0.09, 0.09, 0, h * 0.32, color="light", collide=False),
    ]
    for i in range(blades):
        a = 2 * math.pi * i / blades
        cx, cy = (w / 4) * math.cos(a), (d / 4) * math.sin(a)
        half_l, half_w = w / 4, 0.06
        dx = abs(math.cos(a)) * half_l + abs(math.sin(a)) * half_w
        dy = abs(math.sin(a)) * half_l + abs(math.cos(a)) * half_w
        out.append(box("blades", cx - dx, cx + dx, cy - dy, cy + dy, h * 0.38, h * 0.42, color="wood", collide=False))
    return out


def clock(w, d, h, kind, stand=True):
    foot = 0.03 if stand else 0.0
    return [
        *([box("foot", -w * 0.3, w * 0.3, -d / 2, d / 2, 0, foot, color="dark wood")] if stand else []),
        cyl("case", -w / 2, w / 2, -d / 2 + 0.005, d / 2 - (d * 0.2 if stand else 0.0), foot, h, axis="y"),
        cyl(
            "face",
            -w * 0.42,
            w * 0.42,
            -d / 2,
            -d / 2 + 0.005,
            foot + (h - foot) * 0.08,
            h - (h - foot) * 0.08,
            axis="y",
            color="white",
            collide=False,
        ),
        box(
            "hands",
            -0.004,
            0.004,
            -d / 2 - 0.0,
            -d / 2 + 0.004,
            (foot + h) / 2,
            (foot + h) / 2 + (h - foot) * 0.3,
            color="black",
            collide=False,
        ),
    ]


def statue(w, d, h, kind, plinth=0.2):
    """A figure on a plinth: a statuette on a shelf or a monument in a park, by its size."""
    p = h * plinth
    fh = h - p
    return [
        box("plinth", -w / 2, w / 2, -d / 2, d / 2, 0, p, color="stone"),
        cyl("legs", -w * 0.18, w * 0.18, -d * 0.15, d * 0.15, p, p + fh * 0.45),
        frustum("torso", -w * 0.3, w * 0.3, -d * 0.2, d * 0.2, p + fh * 0.45, p + fh * 0.82, top=1.4),
        sphere("head", -w * 0.14, w * 0.14, -d * 0.14, d * 0.14, p + fh * 0.82, h),
        rod("arm", (w * 0.25, 0, p + fh * 0.78), (w * 0.36, -d * 0.1, h * 0.98), min(w, d) * 0.05),
    ]


def globe(w, d, h, kind):
    return [
        cyl("stand", -w * 0.35, w * 0.35, -d * 0.35, d * 0.35, 0, 0.02, color="dark wood"),
        cyl("axis", -0.008, 0.008, -0.008, 0.008, 0.02, h * 0.2, color="gold"),
        sphere("globe", -w / 2, w / 2, -d / 2, d / 2, h * 0.15, h, color="main"),
    ]


def guitar(w, d, h, kind):
    """An acoustic guitar standing on its bottom, top facing −Y."""
    return [
        cyl("lower bout", -w / 2, w / 2, -d / 2, d / 2, 0, w, axis="y"),
        cyl("upper bout", -w * 0.38, w * 0.38, -d / 2, d / 2, w * 0.62, w * 0.62 + w * 0.76, axis="y"),
        cyl(
            "sound hole",
            -w * 0.12,
            w * 0.12,
            -d / 2 - 0.0,
            -d / 2 + 0.002,
            w * 0.85,
            w * 1.09,
            axis="y",
            color="black",
            collide=False,
        ),
        box("neck", -0.025, 0.025, -d * 0.25, d * 0.2, w * 1.3, h * 0.88, color="dark wood"),
        box("head", -0.04, 0.04, -d * 0.2, d * 0.2, h * 0.88, h, color="dark wood"),
    ]


def drum(w, d, h, kind):
    return [
        cyl("shell", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.95),
        cyl("head", -w * 0.49, w * 0.49, -d * 0.49, d * 0.49, h * 0.95, h, color="white"),
    ]


def teddy(w, d, h, kind):
    return [
        sphere("body", -w * 0.4, w * 0.4, -d * 0.35, d / 2, 0, h * 0.6),
        sphere("head", -w * 0.3, w * 0.3, -d * 0.3, d * 0.3, h * 0.5, h * 0.92),
        sphere("ears", -w * 0.32, -w * 0.12, -d * 0.1, d * 0.1, h * 0.82, h, collide=False),
        sphere("ears", w * 0.12, w * 0.32, -d * 0.1, d * 0.1, h * 0.82, h, collide=False),
        sphere("feet", -w / 2, -w * 0.1, -d / 2, d * 0.1, 0, h * 0.2),
        sphere("feet", w * 0.1, w / 2, -d / 2, d * 0.1, 0, h * 0.2),
    ]


def luggage(w, d, h, kind, handle="top"):
    out = [blob("body", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.9, roundness=0.25)]
    if handle == "top":
        out.append(box("handle", -w * 0.2, w * 0.2, -0.012, 0.012, h * 0.9, h, color="black", collide=False))
    else:  # a backpack: a front pocket
        out[0] = blob("body", -w / 2, w / 2, -d / 2 + d * 0.3, d / 2, 0, h, roundness=0.35)
        out.append(blob("pocket", -w * 0.38, w * 0.38, -d / 2, -d / 2 + d * 0.4, h * 0.08, h * 0.5, roundness=0.4))
    return out


def chest(w, d, h, kind):
    return [
        box("body", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.7),
        cyl("lid", -w / 2, w / 2, -d / 2, d / 2, h * 0.4, h, axis="x"),
        box("lock", -0.03, 0.03, -d / 2 - 0.0, -d / 2 + 0.01, h * 0.55, h * 0.68, color="gold", collide=False),
    ]


def cushion(w, d, h, kind, roundness=0.3):
    return [blob("body", -w / 2, w / 2, -d / 2, d / 2, 0, h, roundness=roundness)]


def kettle(w, d, h, kind):
    """Kettles and teapots: a body, a lid knob, a handle on top and a spout towards −X."""
    x0 = -w / 2 + w * 0.28  # the body's left side; the spout reaches −w/2
    cx, bw = (x0 + w / 2) / 2, w / 2 - x0
    spout = [
        (x, y, z)
        for y in (-0.012, 0.012)
        for x, z in ((x0 + 0.02, h * 0.25), (x0 + 0.02, h * 0.45), (-w / 2, h * 0.68), (-w / 2, h * 0.74))
    ]
    return [
        frustum("body", x0, w / 2, -d / 2, d / 2, 0, h * 0.8, top=0.75),
        cyl("lid", cx - bw * 0.15, cx + bw * 0.15, -d * 0.15, d * 0.15, h * 0.8, h * 0.86, color="black"),
        box("handle", cx - bw * 0.3, cx + bw * 0.3, -0.012, 0.012, h * 0.9, h, color="black", collide=False),
        box("handle", cx - bw * 0.3, cx - bw * 0.25, -0.012, 0.012, h * 0.78, h, color="black", collide=False),
        hull("spout", spout, collide=False),
    ]


RECIPES = {
    f.__name__: f
    for f in (
        crate,
        basket,
        bowl_like,
        wine_glass,
        lathe_solid,
        fruit,
        banana,
        loaf,
        cake,
        cutlery,
        book,
        pen,
        screen,
        laptop,
        speaker,
        appliance,
        telephone,
        slab_device,
        lamp,
        desk_lamp,
        pendant,
        clock,
        statue,
        globe,
        guitar,
        drum,
        teddy,
        luggage,
        chest,
        cushion,
        kettle,
        wall_screen,
        sconce,
        chandelier,
        ceiling_fan,
    )
}
