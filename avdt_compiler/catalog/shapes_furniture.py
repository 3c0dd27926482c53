"""Stage catalog: mesh recipes for furniture and room elements (tables, seats, beds, cabinets, shelves, doors).

A recipe takes the actual size (w, d, h), the kind (for its surface height and inner floor) and
its table parameters, and returns `Piece`s whose union touches the six faces of the box
[−w/2, w/2] × [−d/2, d/2] × [0, h]. Fronts face −Y; backrests and headboards are at +Y.
"""

from __future__ import annotations

from .prims import box, collider, cyl, frustum, hull, legs, open_box, sphere, vessel


def table(w, d, h, kind, top=0.04, leg=0.06, round_legs=False):
    t = min(top, h * 0.3)
    s = min(leg, w * 0.2, d * 0.2)
    inset = min(0.04, w * 0.05, d * 0.05)
    return [
        box("top", -w / 2, w / 2, -d / 2, d / 2, h - t, h),
        *legs("legs", -w / 2 + inset, w / 2 - inset, -d / 2 + inset, d / 2 - inset, 0, h - t, s, round_=round_legs),
        *[
            box("apron", x0, x1, y0, y1, h - t - 0.08 * h, h - t, collide=False)
            for x0, x1, y0, y1 in (
                (-w / 2 + inset, w / 2 - inset, -d / 2 + inset, -d / 2 + inset + 0.02),
                (-w / 2 + inset, w / 2 - inset, d / 2 - inset - 0.02, d / 2 - inset),
            )
        ],
    ]


def round_table(w, d, h, kind, top=0.04):
    t = min(top, h * 0.3)
    return [
        cyl("top", -w / 2, w / 2, -d / 2, d / 2, h - t, h),
        cyl("pedestal", -w * 0.05, w * 0.05, -d * 0.05, d * 0.05, 0.03, h - t, color="dark wood"),
        cyl("base", -w * 0.3, w * 0.3, -d * 0.3, d * 0.3, 0, 0.03, color="dark wood"),
    ]


def desk(w, d, h, kind, top=0.03):
    t = top
    ped = w * 0.32
    out = [
        box("top", -w / 2, w / 2, -d / 2, d / 2, h - t, h),
        box("pedestal", w / 2 - ped, w / 2 - 0.01, -d / 2 + 0.03, d / 2 - 0.02, 0, h - t),
        *legs("legs", -w / 2 + 0.02, -w / 2 + 0.07, -d / 2 + 0.03, d / 2 - 0.03, 0, h - t, 0.05),
        box("modesty panel", -w / 2 + 0.07, w / 2 - ped, d / 2 - 0.05, d / 2 - 0.03, h * 0.45, h - t),
    ]
    n = 3
    dh = (h - t) / n
    for i in range(n):
        z0 = i * dh + 0.01
        out.append(
            box(
                "drawers",
                w / 2 - ped + 0.01,
                w / 2 - 0.02,
                -d / 2 + 0.01,
                -d / 2 + 0.03,
                z0,
                z0 + dh - 0.02,
                color="light wood",
                collide=False,
            )
        )
    return out


def chair(w, d, h, kind, leg=0.04, back=0.04, seat=0.05):
    s = kind.surface_height * h
    return [
        box("seat", -w / 2, w / 2, -d / 2, d / 2, s - seat, s),
        box("back", -w / 2 + 0.01, w / 2 - 0.01, d / 2 - back, d / 2, s, h),
        *legs("legs", -w / 2 + 0.01, w / 2 - 0.01, -d / 2 + 0.01, d / 2 - 0.01, 0, s - seat, leg),
    ]


def office_chair(w, d, h, kind):
    s = kind.surface_height * h
    return [
        cyl("base", -w / 2, w / 2, -d / 2, d / 2, 0, 0.06, color="black"),
        cyl("column", -0.03, 0.03, -0.03, 0.03, 0.06, s - 0.08, color="dark metal"),
        box("seat", -w / 2 + 0.03, w / 2 - 0.03, -d / 2 + 0.02, d / 2 - 0.08, s - 0.08, s),
        box("back", -w / 2 + 0.06, w / 2 - 0.06, d / 2 - 0.08, d / 2, s + 0.04, h),
        box("back support", -0.03, 0.03, d / 2 - 0.08, d / 2 - 0.04, s - 0.08, s + 0.06, color="dark metal"),
    ]


def stool(w, d, h, kind, seat=0.04, leg=0.035):
    return [
        cyl("seat", -w / 2, w / 2, -d / 2, d / 2, h - seat, h),
        *legs("legs", -w * 0.36, w * 0.36, -d * 0.36, d * 0.36, 0, h - seat, leg, round_=True),
        box("footrest", -w * 0.33, w * 0.33, -0.01, 0.01, h * 0.3, h * 0.3 + 0.02, collide=False),
    ]


def bench(w, d, h, kind, back=True):
    s = kind.surface_height * h
    seat_d = d * 0.75 if back else d
    out = []
    for i in range(3):  # seat slats
        y0 = -d / 2 + i * seat_d / 3
        gap0, gap1 = (0.0 if i == 0 else 0.005), 0.005
        out.append(box("seat", -w / 2, w / 2, y0 + gap0, y0 + seat_d / 3 - gap1, s - 0.04, s, collide=False))
    y_end = -d / 2 + seat_d
    out.append(collider(-w / 2, w / 2, -d / 2, y_end, s - 0.04, s))  # the slats' gaps are only visual
    for x in (-w / 2, w / 2 - 0.06):
        out.append(box("frame", x, x + 0.06, -d / 2 + 0.02, y_end - 0.02, 0, s - 0.04, color="dark metal"))
    if back:
        out.append(box("back posts", -w / 2 + 0.02, -w / 2 + 0.08, y_end, d / 2, 0, h, color="dark metal"))
        out.append(box("back posts", w / 2 - 0.08, w / 2 - 0.02, y_end, d / 2, 0, h, color="dark metal"))
        for z0 in (s + 0.06, h - 0.12):
            out.append(box("back", -w / 2 + 0.01, w / 2 - 0.01, y_end, d / 2, z0, z0 + 0.11))
    return out


def sofa(w, d, h, kind, seats=3, arm=0.18):
    s = kind.surface_height * h
    a = min(arm, w * 0.15)
    b = min(0.22, d * 0.28)
    cush = min(0.16, s * 0.4)
    inner = w - 2 * a
    out = [
        box("base", -w / 2 + a, w / 2 - a, -d / 2, d / 2 - b, 0.04, s - cush),
        box("back", -w / 2, w / 2, d / 2 - b, d / 2, 0.04, h),
        box("arms", -w / 2, -w / 2 + a, -d / 2, d / 2 - b, 0.04, min(h, s + 0.2)),
        box("arms", w / 2 - a, w / 2, -d / 2, d / 2 - b, 0.04, min(h, s + 0.2)),
        *legs("feet", -w / 2 + 0.02, w / 2 - 0.02, -d / 2 + 0.03, d / 2 - 0.03, 0, 0.04, 0.05, color="dark wood"),
    ]
    for i in range(seats):  # the seams between cushions are only visual: one seat box collides
        x0 = -w / 2 + a + i * inner / seats
        out.append(
            box("seat cushions", x0 + 0.005, x0 + inner / seats - 0.005, -d / 2, d / 2 - b, s - cush, s, collide=False)
        )
    out.append(collider(-w / 2 + a, w / 2 - a, -d / 2, d / 2 - b, s - cush, s))
    return out


def bed(w, d, h, kind, head=0.06):
    s = kind.surface_height * h
    mat = min(0.22, s * 0.45)
    return [
        box("frame", -w / 2, w / 2, -d / 2, d / 2 - head, 0.1, s - mat, color="wood"),
        *legs("legs", -w / 2, w / 2, -d / 2, d / 2 - head, 0, 0.1, 0.07, color="wood"),
        box("mattress", -w / 2 + 0.03, w / 2 - 0.03, -d / 2 + 0.03, d / 2 - head, s - mat, s, color="white"),
        box("headboard", -w / 2, w / 2, d / 2 - head, d / 2, 0, h, color="wood"),
        box("blanket", -w / 2 + 0.02, w / 2 - 0.02, -d / 2 + 0.02, d * 0.15, s - 0.03, s + 0.01, collide=False),
        *[
            sphere(
                "pillows",
                x0,
                x1,
                d / 2 - head - 0.42,
                d / 2 - head - 0.04,
                s - 0.02,
                s + 0.1,
                color="white",
                collide=False,
            )
            for x0, x1 in _pillow_spans(w)
        ],
    ]


def _pillow_spans(w):
    if w < 1.2:
        return [(-w / 2 + 0.1, w / 2 - 0.1)]
    return [(-w / 2 + 0.08, -0.04), (0.04, w / 2 - 0.08)]


def cabinet(w, d, h, kind, fronts="doors", n=2, plinth=0.06, countertop=0.0, handle=True, burners=False):
    """Wardrobes, dressers, counters and appliances: a body with door or drawer fronts on −Y."""
    hd = 0.015 if handle else 0.0  # handle depth in front of the fronts
    fd = 0.018  # front panel thickness
    if burners:  # a cooker: four hot plates on top
        countertop = 0.0
    top = h - countertop - (0.002 if burners else 0.0)
    body_y0 = -d / 2 + hd + fd + (0.03 if countertop else 0.0)
    out = [box("body", -w / 2, w / 2, body_y0, d / 2, plinth, top)]
    if plinth:
        out.append(
            box(
                "plinth",
                -w / 2 + 0.02,
                w / 2 - 0.02,
                body_y0 + 0.03,
                d / 2 - 0.02,
                0,
                plinth,
                color="dark wood" if kind.material == "wood" else "dark metal",
            )
        )
    if countertop:
        out.append(box("countertop", -w / 2, w / 2, -d / 2, d / 2, top, h, color="stone"))
    out += _fronts(w, body_y0, plinth, top, fronts, n, fd, hd)
    if burners:
        r = min(w, d) * 0.12
        for x in (-w * 0.22, w * 0.22):
            for y in (body_y0 + (d / 2 - body_y0) * 0.28, body_y0 + (d / 2 - body_y0) * 0.72):
                out.append(cyl("burners", x - r, x + r, y - r, y + r, top - 0.004, h, color="black", collide=False))
    return out


def sink(w, d, h, kind, cabinet_top=0.6, ledge=0.08):
    """A vanity: a cabinet, a basin (open box) on it, a back ledge with a tap."""
    zc = h * cabinet_top
    rim = h * 0.9
    floor = kind.inner_floor * h - zc
    tap_x = 0.025
    return [
        box("cabinet", -w / 2 + 0.02, w / 2 - 0.02, -d / 2 + 0.03, d / 2, 0, zc),
        box(
            "doors",
            -w / 2 + 0.03,
            w / 2 - 0.03,
            -d / 2 + 0.012,
            -d / 2 + 0.03,
            0.05,
            zc - 0.02,
            color="light wood",
            collide=False,
        ),
        open_box("basin", -w / 2, w / 2, -d / 2, d / 2 - ledge, zc, rim, wall=0.03, floor=floor, color="white"),
        box("ledge", -w / 2, w / 2, d / 2 - ledge, d / 2, zc, rim, color="white"),
        cyl("tap", -tap_x, tap_x, d / 2 - ledge / 2 - tap_x, d / 2 - ledge / 2 + tap_x, rim, h, color="metal"),
        box("spout", -0.012, 0.012, d / 2 - ledge - 0.1, d / 2 - ledge / 2, h - 0.03, h, color="metal", collide=False),
    ]


def _fronts(w, y_face, z0, z1, fronts, n, fd, hd):
    """Door/drawer panels on the body's front face and their handles (decorative, no collision)."""
    out, gap = [], 0.006
    yf0, yf1 = y_face - fd, y_face
    if fronts == "doors":
        cells = [(-w / 2 + i * w / n, -w / 2 + (i + 1) * w / n, z0, z1) for i in range(n)]
    elif fronts == "fridge":
        split = z0 + (z1 - z0) * 0.3
        cells = [(-w / 2, w / 2, z0, split), (-w / 2, w / 2, split, z1)]
    else:  # drawers, stacked
        cells = [(-w / 2, w / 2, z0 + i * (z1 - z0) / n, z0 + (i + 1) * (z1 - z0) / n) for i in range(n)]
    for i, (x0, x1, c0, c1) in enumerate(cells):
        out.append(box("fronts", x0 + gap, x1 - gap, yf0, yf1, c0 + gap, c1 - gap, collide=False))
        if hd:
            if fronts == "doors":
                hx = x1 - 0.05 if i % 2 == 0 and n > 1 else x0 + 0.03
                hz = (c0 + c1) / 2
                out.append(
                    box("handles", hx, hx + 0.02, yf0 - hd, yf0, hz - 0.08, hz + 0.08, color="metal", collide=False)
                )
            else:
                hz = c1 - min(0.06, (c1 - c0) * 0.3)
                half = min(0.1, (x1 - x0) * 0.25)
                out.append(
                    box("handles", -half, half, yf0 - hd, yf0, hz - 0.012, hz + 0.012, color="metal", collide=False)
                )
    return out


def appliance_round_door(w, d, h, kind):
    """Washing machine / dryer: a white box with a round door."""
    r = min(w, h) * 0.32
    return [
        box("body", -w / 2, w / 2, -d / 2 + 0.03, d / 2, 0, h),
        cyl(
            "door",
            -r,
            r,
            -d / 2,
            -d / 2 + 0.03,
            h * 0.42 - r,
            h * 0.42 + r,
            axis="y",
            color="dark metal",
            collide=False,
        ),
        box(
            "panel",
            -w / 2 + 0.02,
            w / 2 - 0.02,
            -d / 2 + 0.02,
            -d / 2 + 0.03,
            h - 0.12,
            h - 0.02,
            color="grey",
            collide=False,
        ),
    ]


def shelving(w, d, h, kind, shelves=5, side=0.02, back=True, books=False):
    out = [
        box("sides", -w / 2, -w / 2 + side, -d / 2, d / 2, 0, h),
        box("sides", w / 2 - side, w / 2, -d / 2, d / 2, 0, h),
    ]
    if back:
        out.append(box("back", -w / 2 + side, w / 2 - side, d / 2 - 0.008, d / 2, 0, h))
    step = (h - side) / (shelves - 1)
    for i in range(shelves):
        z = i * step
        out.append(box("shelves", -w / 2 + side, w / 2 - side, -d / 2, d / 2 - (0.008 if back else 0), z, z + side))
    if books:
        for i in range(shelves - 1):
            z = i * step + side
            x = -w / 2 + side + 0.02
            width = (w - 2 * side) * 0.55
            out.append(
                box(
                    "books",
                    x,
                    x + width,
                    -d / 2 + 0.05,
                    d / 2 - 0.03,
                    z,
                    z + min(0.24, step * 0.75),
                    color=("red", "blue", "green", "beige", "brown")[i % 5],
                    collide=False,
                )
            )
    return out


def rack(w, d, h, kind, shelves=4):
    post = 0.03
    out = legs("posts", -w / 2, w / 2, -d / 2, d / 2, 0, h, post, color="dark metal", round_=True)
    for i in range(shelves):  # the bottom shelf 8 cm up, the top one flush with the posts
        z = 0.08 + i * (h - 0.1) / (shelves - 1)
        out.append(box("shelves", -w / 2 + 0.005, w / 2 - 0.005, -d / 2 + 0.005, d / 2 - 0.005, z, z + 0.02))
    return out


def wall_shelf(w, d, h, kind, board=0.025):
    out = [box("board", -w / 2, w / 2, -d / 2, d / 2, h - board, h)]
    for x in (-w * 0.35, w * 0.35):
        pts = [
            (x + dx, y, z)
            for dx in (-0.01, 0.01)
            for y, z in ((d / 2 - 0.02, 0), (d / 2, 0), (d / 2, h - board), (-d / 2 + 0.03, h - board))
        ]
        out.append(hull("brackets", pts, color="dark metal"))
    return out


def flat(w, d, h, kind, border=True):
    """Carpets, rugs, mats: a thin slab, with an inset pattern for rugs."""
    if not border:
        return [box("slab", -w / 2, w / 2, -d / 2, d / 2, 0, h)]
    b = min(w, d) * 0.08
    return [
        box("slab", -w / 2, w / 2, -d / 2, d / 2, 0, h * 0.9),
        box("pattern", -w / 2 + b, w / 2 - b, -d / 2 + b, d / 2 - b, h * 0.9, h, color="cream"),
    ]


def mirror(w, d, h, kind, feet=True):
    fr = 0.04
    y0, y1 = (-0.02, 0.02) if feet else (-d / 2, d / 2)
    out = [
        box("frame", -w / 2, w / 2, y0 + 0.005, y1, 0.05 if feet else 0, h),
        box(
            "glass",
            -w / 2 + fr,
            w / 2 - fr,
            y0,
            y0 + 0.005,
            (0.05 if feet else 0) + fr,
            h - fr,
            color="glass",
            collide=False,
        ),
    ]
    if feet:
        for x in (-w / 2 + 0.02, w / 2 - 0.08):
            out.append(box("feet", x, x + 0.06, -d / 2, d / 2, 0, 0.05, color="dark wood"))
    return out


def picture(w, d, h, kind, frame=0.03):
    return [
        box("frame", -w / 2, w / 2, -d / 2 + 0.005, d / 2, 0, h, color="dark wood"),
        box("canvas", -w / 2 + frame, w / 2 - frame, -d / 2, -d / 2 + 0.005, frame, h - frame, collide=False),
    ]


def door(w, d, h, kind, hinge=None):
    """A frame, a leaf, hinges on the `hinge` side (seen from the room, −Y; the kind's `swing`,
    else left) and the handle on the other: the leaf swings into the room about its hinges."""
    hinge = hinge or getattr(kind, "swing", "") or "left"
    j = 0.07  # jamb width
    s = -1 if hinge == "left" else 1  # the hinge side's sign on x
    hx = s * (w / 2 - j)  # the leaf's hinged edge
    knob = -s * (w / 2 - j - 0.09)
    out = [
        box("frame", -w / 2, -w / 2 + j, -d / 2, d / 2, 0, h, color="white"),
        box("frame", w / 2 - j, w / 2, -d / 2, d / 2, 0, h, color="white"),
        box("frame", -w / 2 + j, w / 2 - j, -d / 2, d / 2, h - j, h, color="white"),
        box("leaf", -w / 2 + j, w / 2 - j, -0.02, 0.02, 0, h - j),
        cyl(
            "handle",
            knob - 0.03,
            knob + 0.03,
            -d / 2 + 0.01,
            -0.02,
            h * 0.48 - 0.03,
            h * 0.48 + 0.03,
            axis="y",
            color="metal",
            collide=False,
        ),
    ]
    for z in (0.2, h - j - 0.3):
        out.append(cyl("hinges", hx - 0.012, hx + 0.012, -0.035, -0.02, z, z + 0.1, color="metal", collide=False))
    return out


def hooks(w, d, h, kind, n=3):
    """A rail on the wall (+Y) with `n` pegs reaching into the room (−Y)."""
    rail = 0.02
    out = [box("rail", -w / 2, w / 2, d / 2 - rail, d / 2, 0, h)]
    for i in range(n):
        x = -w / 2 + (i + 0.5) * w / n
        out.append(cyl("pegs", x - 0.012, x + 0.012, -d / 2, d / 2 - rail, h * 0.35, h * 0.65, axis="y", color="metal"))
    return out


def window(w, d, h, kind):
    f = 0.06
    out = [
        box("frame", -w / 2, -w / 2 + f, -0.04, d / 2, 0.04, h),
        box("frame", w / 2 - f, w / 2, -0.04, d / 2, 0.04, h),
        box("frame", -w / 2 + f, w / 2 - f, -0.04, d / 2, h - f, h),
        box("frame", -w / 2 + f, w / 2 - f, -0.04, d / 2, 0.04, 0.04 + f),
        box("mullion", -0.02, 0.02, -0.03, d / 2 - 0.01, 0.04 + f, h - f, collide=False),
        box("glass", -w / 2 + f, w / 2 - f, 0.0, 0.01, 0.04 + f, h - f, color="glass", collide=False),
        box("sill", -w / 2, w / 2, -d / 2, d / 2, 0, 0.04, color="stone"),
    ]
    return out


def fireplace(w, d, h, kind):
    o_w, o_h = w * 0.5, h * 0.55  # opening
    body_d = d * 0.8
    y0 = -d / 2 + (d - body_d) / 2
    return [
        box("hearth", -w / 2, w / 2, -d / 2, d / 2, 0, 0.05, color="stone"),
        box("jambs", -w / 2 + 0.05, -o_w / 2, y0, d / 2, 0.05, h - 0.06, color="brick"),
        box("jambs", o_w / 2, w / 2 - 0.05, y0, d / 2, 0.05, h - 0.06, color="brick"),
        box("lintel", -o_w / 2, o_w / 2, y0, d / 2, 0.05 + o_h, h - 0.06, color="brick"),
        box("firebox", -o_w / 2, o_w / 2, d / 2 - 0.1, d / 2, 0.05, 0.05 + o_h, color="charcoal"),
        box("mantel", -w / 2, w / 2, -d / 2 + 0.02, d / 2, h - 0.06, h, color="dark wood"),
        frustum(
            "fire",
            -o_w * 0.2,
            o_w * 0.2,
            -0.05,
            0.05 + (d / 2 - 0.1) * 0.3,
            0.05,
            0.05 + o_h * 0.45,
            top=0.0,
            color="fire",
            collide=False,
        ),
    ]


def radiator(w, d, h, kind, fins=10, foot=0.08):
    """A panel radiator: fins between two headers on two feet; one convex box collides for all."""
    fw = w / fins * 0.7
    out = [collider(-w / 2, w / 2, -d / 2, d / 2, 0, h)]
    for i in range(fins):
        x = -w / 2 + i * (w - fw) / (fins - 1)
        out.append(box("fins", x, x + fw, -d / 2, d / 2, foot, h, collide=False))
    for z in (foot + 0.02, h - 0.05):
        out.append(box("headers", -w / 2, w / 2, -d * 0.2, d * 0.2, z, z + 0.03, collide=False))
    for x in (-w / 2, w / 2 - fw):
        out.append(box("feet", x, x + fw, -d / 2, d / 2, 0, foot, collide=False))
    return out


def bathtub(w, d, h, kind):
    return [open_box("tub", -w / 2, w / 2, -d / 2, d / 2, 0, h, wall=0.06, floor=kind.inner_floor * h)]


def toilet(w, d, h, kind):
    seat = kind.surface_height * h
    return [
        frustum("pedestal", -w * 0.3, w * 0.3, -d / 2 + 0.08, d / 2 - 0.2, 0, seat - 0.08, top=1.3, color="white"),
        vessel(
            "bowl",
            -w / 2,
            w / 2,
            -d / 2,
            d / 2 - 0.18,
            seat - 0.18,
            seat - 0.02,
            profile=((0.7, 0), (1, 1)),
            wall=0.08,
            floor=0.3,
            color="white",
            sectors=6,
        ),
        cyl("seat", -w / 2, w / 2, -d / 2, d / 2 - 0.18, seat - 0.02, seat, color="white"),  # a closed lid
        box("tank", -w / 2 + 0.02, w / 2 - 0.02, d / 2 - 0.18, d / 2, seat - 0.1, h, color="white"),
    ]


def piano(w, d, h, kind):
    key_h = h * 0.58
    return [
        box("body", -w / 2, w / 2, d / 2 - d * 0.55, d / 2, 0, h),
        box("keybed", -w / 2 + 0.04, w / 2 - 0.04, -d / 2, d / 2 - d * 0.55, key_h - 0.08, key_h),
        box(
            "keys",
            -w / 2 + 0.08,
            w / 2 - 0.08,
            -d / 2 + 0.01,
            d / 2 - d * 0.55,
            key_h,
            key_h + 0.015,
            color="white",
            collide=False,
        ),
        box("toes", -w / 2 + 0.04, -w / 2 + 0.1, -d / 2, d / 2 - d * 0.55, 0, key_h - 0.08),
        box("toes", w / 2 - 0.1, w / 2 - 0.04, -d / 2, d / 2 - d * 0.55, 0, key_h - 0.08),
    ]


RECIPES = {
    f.__name__: f
    for f in (
        table,
        round_table,
        desk,
        chair,
        office_chair,
        stool,
        bench,
        sofa,
        bed,
        cabinet,
        sink,
        appliance_round_door,
        shelving,
        rack,
        wall_shelf,
        flat,
        mirror,
        picture,
        door,
        hooks,
        window,
        fireplace,
        radiator,
        bathtub,
        toilet,
        piano,
    )
}
