"""Stage catalog: mesh recipes for the workshop and the bathroom — hand and power tools, a toolbox,
a workbench, a pallet, a forklift, a helmet, a broom, a towel rail, a toothbrush and a bar of soap.

Same contract as the other recipes: pieces touch the six faces of [−w/2, w/2] × [−d/2, d/2] ×
[0, h]. Hand tools lie flat along Y like the cutlery, the handle towards the viewer (−Y) and the
working end at +Y; the drill stands on its battery with its chuck at −Y, the forklift's forks
point at −Y, a wall-mounted rail has its back (+Y) to the wall. The toolbox is a container whose
handle does not collide, so its cavity stays free.
"""

from __future__ import annotations

from .prims import blob, box, collider, cyl, hull, lathe, legs, open_box, rod


def toothbrush(w, d, h, kind):
    """Lying on its back: a rounded handle at −Y, a slim neck, the head at +Y with its bristles up."""
    t = h * 0.4  # the handle's thickness
    head = d / 2 - d * 0.14
    return [
        blob("handle", -w / 2, w / 2, -d / 2, -d / 2 + d * 0.6, 0, t, roundness=0.4),
        box("neck", -w * 0.22, w * 0.22, -d / 2 + d * 0.55, head + 0.004, 0, t * 0.8),
        box("head", -w * 0.36, w * 0.36, head, d / 2, 0, t * 0.8),
        box("bristles", -w * 0.3, w * 0.3, head + 0.002, d / 2 - 0.003, t * 0.8, h, color="white"),
    ]


def screwdriver(w, d, h, kind, handle=0.45):
    """Lying on its side: a fluted handle at −Y (its diameter sets width and height), a steel shaft
    and a flat tip at +Y."""
    y1 = -d / 2 + d * handle
    r, zc = 0.0032, h / 2
    return [
        lathe(
            "handle",
            -w / 2,
            w / 2,
            -d / 2,
            y1,
            0,
            h,
            ((0.6, 0.0), (0.75, 0.12), (0.95, 0.35), (1.0, 0.8), (0.8, 1.0)),
            axis="y",
        ),
        cyl("shaft", -r, r, y1 - 0.004, d / 2 - 0.012, zc - r, zc + r, axis="y", color="silver"),
        hull(
            "tip",
            [
                (sx * r * 1.15, y, zc + sz * dz)
                for sx in (-1, 1)
                for sz in (-1, 1)
                for y, dz in ((d / 2 - 0.014, r), (d / 2, 0.0008))
            ],
            color="silver",
        ),
    ]


def hand_saw(w, d, h, kind, handle=0.26, blade=0.002):
    """Lying flat: a tapering blade (its teeth along −X) from the handle at −Y to the toe at +Y,
    and a closed handle with a grip hole."""
    y0 = -d / 2 + d * handle  # where the blade leaves the handle
    bar = 0.028
    out = [
        hull(
            "blade",
            [
                (x, y, z)
                for x, y in (
                    (-w / 2, y0 - 0.02),
                    (w / 2 - 0.01, y0 - 0.02),
                    (-w / 2, d / 2),
                    (-w / 2 + w * 0.32, d / 2),
                )
                for z in (0, blade)
            ],
            color="silver",
        ),
        box("handle", -w / 2 + 0.005, w / 2, y0 - 0.035, y0, 0, h),  # the cheek riveted to the blade
        box("handle", -w / 2 + 0.01, -w / 2 + 0.01 + bar, -d / 2 + 0.01, y0 - 0.03, 0, h),  # the lower bar
        box("handle", w / 2 - bar, w / 2, -d / 2 + 0.02, y0 - 0.03, 0, h),  # the upper bar
        hull(  # the grip closing the loop at the back
            "handle",
            [
                (x, y, z)
                for x, y in (
                    (-w / 2 + 0.01, -d / 2),
                    (w / 2 - 0.01, -d / 2 + 0.012),
                    (w / 2, -d / 2 + 0.05),
                    (-w / 2 + 0.01, -d / 2 + 0.035),
                )
                for z in (0, h)
            ],
        ),
    ]
    return out


def hammer(w, d, h, kind, head=0.036):
    """A claw hammer lying on its side: the handle from −Y, the head across X at +Y with the round
    striking face at −X and the claw at +X."""
    y0 = d / 2 - head
    zc = h / 2
    return [
        hull(
            "handle",
            [
                (sx * hw, y, z)
                for sx in (-1, 1)
                for y, hw in ((-d / 2, 0.016), (-d / 2 + 0.11, 0.015), (y0, 0.011))
                for z in (0, h * 0.75)
            ],
        ),
        box("head", -w / 2 + 0.03, w / 2 - 0.045, y0, d / 2, 0, h, color="dark metal"),
        cyl(
            "head",
            -w / 2,
            -w / 2 + 0.03,
            y0 + 0.002,
            d / 2 - 0.002,
            zc - head / 2 + 0.002,
            zc + head / 2 - 0.002,
            axis="x",
            color="dark metal",
        ),
        hull(
            "claw",
            [(w / 2 - 0.045, y, z) for y in (y0, d / 2) for z in (0, h)]
            + [(w / 2, y, z) for y in (y0 + 0.006, d / 2 - 0.006) for z in (0, h * 0.25)],
            color="dark metal",
        ),
    ]


def wrench(w, d, h, kind, jaw=0.019):
    """An open-end wrench lying flat: a ring end at −Y, the flat handle, the open jaws at +Y."""
    ring = 0.03
    return [
        cyl("ring", -ring / 2, ring / 2, -d / 2, -d / 2 + ring, 0, h * 0.85),
        box("handle", -w * 0.2, w * 0.2, -d / 2 + ring * 0.6, d / 2 - w * 0.8, 0, h * 0.75),
        cyl("head", -w / 2, w / 2, d / 2 - w * 1.05, d / 2 - w * 0.35, 0, h),
        box("jaws", -w / 2 + 0.004, -jaw / 2, d / 2 - w * 0.6, d / 2, 0, h),
        box("jaws", jaw / 2, w / 2 - 0.004, d / 2 - w * 0.6, d / 2, 0, h),
    ]


def power_drill(w, d, h, kind, battery=0.07):
    """A cordless drill standing on its battery: the motor housing on top, the chuck at −Y, the
    pistol grip with its trigger down to the battery at the back."""
    body = 0.07  # the housing's height
    zc = h - body / 2
    grip_front = d / 2 - 0.095
    return [
        box("battery", -w / 2, w / 2, d / 2 - 0.135, d / 2, 0, battery, color="charcoal"),
        hull(
            "grip",
            [
                (sx * 0.02, y, z)
                for sx in (-1, 1)
                for y, z in (
                    (grip_front, h - body),
                    (d / 2 - 0.03, h - body),
                    (grip_front - 0.01, battery),
                    (d / 2 - 0.045, battery),
                )
            ],
            color="black",
        ),
        box("body", -0.03, 0.03, -d / 2 + 0.055, d / 2, h - body, h),
        cyl("chuck", -0.019, 0.019, -d / 2, -d / 2 + 0.058, zc - 0.019, zc + 0.019, axis="y", color="black"),
        box(
            "trigger",
            -0.008,
            0.008,
            grip_front - 0.022,
            grip_front - 0.008,
            h - body - 0.035,
            h - body - 0.008,
            color="black",
            collide=False,
        ),
    ]


def toolbox(w, d, h, kind, body=0.72, wall=0.004):
    """An open tool tote: a box to about 70 % of the height, end boards rising to the top and a
    bar handle across between them (the handle does not collide: the cavity stays free)."""
    zb = h * body
    out = [open_box("box", -w / 2, w / 2, -d / 2, d / 2, 0, zb, wall, kind.inner_floor * h)]
    for x0, x1 in ((-w / 2, -w / 2 + 0.012), (w / 2 - 0.012, w / 2)):
        out.append(box("handle posts", x0, x1, -0.03, 0.03, zb - 0.01, h))
    out.append(
        rod(
            "handle", (-w / 2 + 0.012, 0, h - 0.013), (w / 2 - 0.012, 0, h - 0.013), 0.012, color="black", collide=False
        )
    )
    return out


def workbench(w, d, h, kind, top=0.05, leg=0.07):
    """A heavy wooden top on four square legs, a shelf low down and a vise at the front left."""
    jaw = 0.03  # the vise's front jaw stands proud of the top's front edge
    return [
        box("top", -w / 2, w / 2, -d / 2 + jaw, d / 2, h - top, h),
        *legs("legs", -w / 2 + 0.04, w / 2 - 0.04, -d / 2 + jaw + 0.04, d / 2 - 0.04, 0, h - top, leg),
        box("shelf", -w / 2 + 0.04, w / 2 - 0.04, -d / 2 + jaw + 0.04, d / 2 - 0.04, 0.14, 0.17),
        box("vise", -w / 2 + 0.1, -w / 2 + 0.36, -d / 2, -d / 2 + jaw, h - 0.16, h, color="dark metal"),
        rod(
            "vise",
            (-w / 2 + 0.23, -d / 2 + 0.01, h - 0.1),
            (-w / 2 + 0.23, -d / 2 + jaw + 0.06, h - 0.1),
            0.008,
            color="silver",
            collide=False,
        ),
    ]


def helmet(w, d, h, kind, brim=0.012):
    """A hard hat: a domed shell with a ridge along its top, on a rim that runs out into a peak at −Y."""
    rim = [(0.5 * w * c, 0.5 * (d - 0.05) * s + 0.025, z) for c, s in _CIRCLE for z in (0, brim)]
    peak = [(sx * w * 0.3, -d / 2, z) for sx in (-1, 1) for z in (0, brim * 0.6)]
    return [
        hull("brim", rim + peak),
        lathe(
            "shell",
            -w * 0.44,
            w * 0.44,
            -d / 2 + 0.06,
            d / 2 - 0.012,
            brim * 0.5,
            h - 0.01,
            ((1.0, 0.0), (0.98, 0.3), (0.88, 0.6), (0.62, 0.87), (0.25, 1.0)),
        ),
        box("ridge", -0.012, 0.012, -d * 0.22, d * 0.28, h - 0.035, h),
    ]


_CIRCLE = tuple(
    (c, s)
    for c, s in (
        (1.0, 0.0),
        (0.92388, 0.38268),
        (0.70711, 0.70711),
        (0.38268, 0.92388),
        (0.0, 1.0),
        (-0.38268, 0.92388),
        (-0.70711, 0.70711),
        (-0.92388, 0.38268),
        (-1.0, 0.0),
        (-0.92388, -0.38268),
        (-0.70711, -0.70711),
        (-0.38268, -0.92388),
        (0.0, -1.0),
        (0.38268, -0.92388),
        (0.70711, -0.70711),
        (0.92388, -0.38268),
    )
)


def forklift(w, d, h, kind, forks=1.15, front=0.33, rear=0.25):
    """A counterbalance forklift: two forks at −Y on their carriage, the mast, the chassis on big
    front and small rear wheels, the rounded counterweight at +Y, the seat under the overhead guard."""
    ym = -d / 2 + forks  # the mast's front face
    yf, yr = ym + 0.45, d / 2 - 0.42  # the wheel centres
    out = []
    for yc, r in ((yf, front), (yr, rear)):
        for x0, x1 in ((-w / 2, -w / 2 + 0.24), (w / 2 - 0.24, w / 2)):
            out.append(cyl("wheels", x0, x1, yc - r, yc + r, 0, 2 * r, axis="x", color="rubber"))
    out += [
        box("chassis", -w / 2 + 0.06, w / 2 - 0.06, ym + 0.14, d / 2 - 0.25, 0.16, 0.95),
        blob("counterweight", -w / 2 + 0.03, w / 2 - 0.03, d / 2 - 0.55, d / 2, 0.16, 1.2, roundness=0.25),
        box("seat", -0.22, 0.22, d / 2 - 1.0, d / 2 - 0.6, 0.95, 1.35, color="black", collide=False),
        rod("steering", (0, ym + 0.55, 0.95), (0, ym + 0.7, 1.3), 0.02, color="black", collide=False),
    ]
    guard = ((ym + 0.25, ym + 0.3), (d / 2 - 0.5, d / 2 - 0.45))
    for y0, y1 in guard:
        for x0, x1 in ((-w / 2 + 0.08, -w / 2 + 0.13), (w / 2 - 0.13, w / 2 - 0.08)):
            out.append(box("overhead guard", x0, x1, y0, y1, 0.95, h - 0.05, color="dark metal", collide=False))
    out.append(
        box(
            "overhead guard",
            -w / 2 + 0.08,
            w / 2 - 0.08,
            guard[0][0],
            guard[1][1],
            h - 0.05,
            h - 0.01,
            color="dark metal",
        )
    )
    # Physics sees the mast as one block and each fork as its tine: a dozen convex pieces in all.
    for x0, x1 in ((-0.36, -0.28), (0.28, 0.36)):
        out.append(box("mast", x0, x1, ym, ym + 0.12, 0.05, h, collide=False))
    out += [
        box("mast", -0.36, 0.36, ym, ym + 0.12, h - 0.08, h, collide=False),
        collider(-0.36, 0.36, ym, ym + 0.12, 0.05, h),
        box("carriage", -0.45, 0.45, ym - 0.05, ym, 0.08, 1.0, color="dark metal"),
    ]
    for x0, x1 in ((-0.32, -0.21), (0.21, 0.32)):
        out += [
            box("forks", x0, x1, -d / 2, ym - 0.05, 0.02, 0.07, color="dark metal"),
            box("forks", x0, x1, ym - 0.1, ym - 0.05, 0.02, 0.6, color="dark metal", collide=False),
        ]
    return out


def pallet(w, d, h, kind, board=0.022, block=0.078):
    """A EUR pallet (EN 13698-1): three bottom boards, nine blocks, three cross boards and five deck
    boards. Physics sees the deck as one slab and each column of blocks with its cross board as one
    block (seven convex pieces instead of twenty)."""
    z1, z2, z3 = board, board + block, 2 * board + block
    rows = ((-d / 2, -d / 2 + 0.1), (-0.0725, 0.0725), (d / 2 - 0.1, d / 2))
    cols = ((-w / 2, -w / 2 + 0.145), (-0.0725, 0.0725), (w / 2 - 0.145, w / 2))
    out = [box("boards", -w / 2, w / 2, y0, y1, 0, z1) for y0, y1 in rows]
    out += [box("blocks", x0, x1, y0, y1, z1, z2, color="wood", collide=False) for x0, x1 in cols for y0, y1 in rows]
    out += [box("boards", x0, x1, -d / 2, d / 2, z2, z3, collide=False) for x0, x1 in cols]
    out += [collider(x0, x1, -d / 2, d / 2, z1, z3) for x0, x1 in cols]
    decks = ((-d / 2, -d / 2 + 0.145), (-0.28, -0.18), (-0.05, 0.05), (0.18, 0.28), (d / 2 - 0.145, d / 2))
    out += [box("deck", -w / 2, w / 2, y0, y1, z3, h, collide=False) for y0, y1 in decks]
    out.append(collider(-w / 2, w / 2, -d / 2, d / 2, z3, h))
    return out


def broom(w, d, h, kind, head=0.04):
    """A broom standing on its bristles: the bristles, the head they are set in and a long round handle."""
    zb = 0.09  # the bristles' length
    return [
        box("bristles", -w / 2, w / 2, -d / 2, d / 2, 0, zb, color="tan"),
        box("head", -w / 2 + 0.005, w / 2 - 0.005, -d / 2 + 0.006, d / 2 - 0.006, zb, zb + head),
        cyl("handle", -0.012, 0.012, -0.012, 0.012, zb + head - 0.005, h, color="light wood"),
    ]


def towel_rail(w, d, h, kind, bar=0.0125):
    """A bar on two arms whose round roses are screwed to the wall behind (+Y)."""
    zc, rose = h / 2, h / 2
    out = []
    for sx in (-1, 1):
        xc = sx * (w / 2 - rose)
        out += [
            cyl("roses", xc - rose, xc + rose, d / 2 - 0.01, d / 2, 0, h, axis="y"),
            cyl("arms", xc - 0.009, xc + 0.009, -d / 2 + bar, d / 2 - 0.01, zc - 0.009, zc + 0.009, axis="y"),
        ]
    out.append(cyl("bar", -w / 2 + 0.02, w / 2 - 0.02, -d / 2, -d / 2 + 2 * bar, zc - bar, zc + bar, axis="x"))
    return out


def soap(w, d, h, kind):
    """A bar of soap: a rounded block."""
    return [blob("bar", -w / 2, w / 2, -d / 2, d / 2, 0, h, roundness=0.3)]


RECIPES = {
    f.__name__: f
    for f in (
        toothbrush,
        screwdriver,
        hand_saw,
        hammer,
        wrench,
        power_drill,
        toolbox,
        workbench,
        helmet,
        forklift,
        pallet,
        broom,
        towel_rail,
        soap,
    )
}
