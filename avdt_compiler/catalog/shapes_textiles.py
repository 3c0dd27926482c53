"""Stage catalog: mesh recipes for household textiles and clothes — towels, sheets, napkins, curtains, garments.

Same contract as the other recipes: pieces touch the six faces of [−w/2, w/2] × [−d/2, d/2] ×
[0, h]. Cloth lies flat, its top end (a sheet's hem, a garment's collar or waistband, a glove's
fingertips) at +Y, so it reads the right way up from the viewer at −Y; only a curtain stands,
its rod at the back (+Y, against the wall). Thin cloth collides as one box; trims are
decorative. A garment laid flat that the layout folded (much thicker than its kind: see
layout/folding.py) is drawn as a folded garment instead of a squashed outline.
"""

from __future__ import annotations

from .prims import Piece, blob, box, collider, cyl, hull

FOLDED = 1.6  # a flat garment this many times its kind's thickness has been folded


def _prism(name, poly, z0, z1, color="main", collide=False):
    """A vertical prism over a convex polygon of (x, y) points."""
    return hull(name, [(x, y, z) for x, y in poly for z in (z0, z1)], color, collide)


def _sheet(w, d, h):
    return collider(-w / 2, w / 2, -d / 2, d / 2, 0, h)


def towel(w, d, h, kind, band=0.035, inset=0.07, band_color="white"):
    """A towel lying flat: woven bands across both short ends (the dobby borders)."""
    cuts = (
        -d / 2,
        -d / 2 + d * inset,
        -d / 2 + d * (inset + band),
        d / 2 - d * (inset + band),
        d / 2 - d * inset,
        d / 2,
    )
    colors = ("main", band_color, "main", band_color, "main")
    return [_sheet(w, d, h)] + [
        box("bands" if c != "main" else "body", -w / 2, w / 2, y0, y1, 0, h, color=c, collide=False)
        for (y0, y1, c) in zip(cuts, cuts[1:], colors)
    ]


def tablecloth(w, d, h, kind, margin=0.05, stripe=0.025, stripe_color="red"):
    """A flat cloth with a woven stripe framing it a little in from the edge."""
    m, s = margin * min(w, d), stripe * min(w, d)
    outer = (-w / 2 + m, w / 2 - m, -d / 2 + m, d / 2 - m)
    inner = (outer[0] + s, outer[1] - s, outer[2] + s, outer[3] - s)
    return [
        _sheet(w, d, h),
        *_frame("body", (-w / 2, w / 2, -d / 2, d / 2), outer, h),
        *_frame("stripes", outer, inner, h, stripe_color),
        box("body", inner[0], inner[1], inner[2], inner[3], 0, h, collide=False),
    ]


def _frame(name, out, inn, h, color="main"):
    """The four boxes between rectangle `out` and the rectangle `inn` inside it (x0, x1, y0, y1)."""
    (ax, bx, ay, by), (cx, dx, cy, dy) = out, inn
    return [
        box(name, ax, cx, ay, by, 0, h, color=color, collide=False),
        box(name, dx, bx, ay, by, 0, h, color=color, collide=False),
        box(name, cx, dx, ay, cy, 0, h, color=color, collide=False),
        box(name, cx, dx, dy, by, 0, h, color=color, collide=False),
    ]


def bed_sheet(w, d, h, kind, hem=0.12):
    """A sheet spread flat, its top turned down over itself at the head end (+Y): twice as thick there."""
    yh = d / 2 - d * hem
    return [
        _sheet(w, d, h),
        box("body", -w / 2, w / 2, -d / 2, yh, 0, h / 2, collide=False),
        box("hem", -w / 2, w / 2, yh, d / 2, 0, h, collide=False),
    ]


def napkin(w, d, h, kind):
    """A napkin folded in quarters and then across: a triangle, its fold along the back (+Y)
    and its point at the diner (−Y); the top layer stops short of the point, showing the folds."""

    def tri(inset):
        return [(-w / 2 + w * inset, d / 2), (w / 2 - w * inset, d / 2), (0.0, -d / 2 + d * 2 * inset)]

    solid = hull("collision", [(x, y, z) for x, y in tri(0.0) for z in (0.0, h)])
    return [
        Piece("collision", solid.mesh, visual=False),
        _prism("body", tri(0.0), 0, h / 2),
        _prism("fold", tri(0.06), h / 2 - h * 0.05, h),
    ]


def scarf(w, d, h, kind, fringe=0.03, tassels=6):
    """A long strip with fringed ends; a folded scarf (much thicker) keeps its fringes at both ends."""
    f, tw = min(fringe, d * 0.1), w / tassels * 0.6
    out = [_sheet(w, d, h), box("body", -w / 2, w / 2, -d / 2 + f, d / 2 - f, 0, h, collide=False)]
    for i in range(tassels):  # the outer tassels reach the strip's sides
        x0 = -w / 2 + i * (w - tw) / (tassels - 1)
        out += [
            box("fringe", x0, x0 + tw, y0, y1, 0, h * 0.6, collide=False)
            for y0, y1 in ((-d / 2, -d / 2 + f), (d / 2 - f, d / 2))
        ]
    return out


def curtain(w, d, h, kind, pleats=7, rod=0.015):
    """A curtain panel hanging from a rod: soft pleats alternately deep and shallow, the rod at
    the back (+Y) along the top."""
    yr = d / 2 - 2 * rod  # the pleats hang in front of the rod
    top = h - 2 * rod - 0.01  # below the rod, from rings hidden in the gap
    step = w / pleats
    out = [
        cyl("rod", -w / 2, w / 2, yr, d / 2, h - 2 * rod, h, axis="x", color="dark metal", sections=12, collide=False),
        collider(-w / 2, w / 2, -d / 2, yr, 0, top),
    ]
    for i in range(pleats):
        x0, x1 = max(-w / 2, -w / 2 + (i - 0.1) * step), min(w / 2, -w / 2 + (i + 1.1) * step)
        y0 = -d / 2 if i % 2 == 0 else -d / 2 + (yr + d / 2) * 0.4
        out.append(cyl("panel", x0, x1, y0, yr, 0, top, sections=12, collide=False))
    return out


def folded_garment(w, d, h, kind, neck="crew", ribs=False, belt=False):
    """A folded garment: a soft low slab with its neck at the top end (+Y) — a shirt's collar
    and button placket, a sweater's round neck and ribbed hem, a robe's shawl collar and belt,
    a jacket's lapels, a waistband for trousers. Trims stand a few millimetres proud of the
    slab whatever its thickness (a garment the layout folded is thicker, not its collar)."""
    trim = min(h * 0.2, 0.008)
    zb, z0 = h - trim, h - 2.5 * trim  # the slab's top; trims sink into its soft top
    out = [blob("body", -w / 2, w / 2, -d / 2, d / 2, 0, zb, roundness=0.25)]
    out += _NECKS[neck](w, d, h, z0)
    if ribs:  # a knitted hem at the bottom end
        out += [
            box(
                "ribs",
                -w * 0.42,
                w * 0.42,
                -d / 2 + d * (0.05 + 0.04 * i),
                -d / 2 + d * (0.07 + 0.04 * i),
                z0,
                zb + trim * 0.5,
                collide=False,
            )
            for i in range(3)
        ]
    if belt:
        out.append(
            box("belt", -w / 2 + w * 0.03, w / 2 - w * 0.03, -d * 0.06, d * 0.06, z0, zb + trim * 0.6, collide=False)
        )
    return out


def _collar(w, d, h, z0):
    yb, yp = d / 2 - d * 0.1, d / 2 - d * 0.36  # the back band's front edge; the collar points
    wing = lambda s: _prism(
        "collar",
        [
            (s * w * 0.32, d / 2 - d * 0.04),
            (s * w * 0.32, yb - d * 0.04),  # noqa: E731
            (s * w * 0.015, yp),
            (s * w * 0.1, yb),
        ],
        z0,
        h,
    )
    return [
        box("collar", -w * 0.3, w * 0.3, yb, d / 2 - d * 0.04, z0, h, collide=False),
        wing(-1),
        wing(1),
        box(
            "placket",
            -w * 0.035,
            w * 0.035,
            -d / 2 + d * 0.06,
            yp,
            z0,
            h - (h - z0) * 0.5,
            color="ivory",
            collide=False,
        ),
    ]


def _crew(w, d, h, z0):
    yc = d / 2 - d * 0.16
    return [
        cyl(
            "neck",
            -w * 0.22,
            w * 0.22,
            yc - d * 0.11,
            yc + d * 0.11,
            z0,
            h - (h - z0) * 0.3,
            sections=16,
            collide=False,
        ),
        cyl(
            "opening",
            -w * 0.17,
            w * 0.17,
            yc - d * 0.08,
            yc + d * 0.08,
            z0,
            h,
            color="charcoal",
            sections=16,
            collide=False,
        ),
    ]


def _lapels(w, d, h, z0):
    yp = -d * 0.1  # where the lapels meet, over the buttons
    lapel = lambda s: _prism(
        "lapels",
        [
            (s * w * 0.04, yp),
            (s * w * 0.3, d / 2 - d * 0.04),  # noqa: E731
            (s * w * 0.14, d / 2 - d * 0.04),
        ],
        z0,
        h,
    )
    return [
        lapel(-1),
        lapel(1),
        box("collar", -w * 0.16, w * 0.16, d / 2 - d * 0.1, d / 2 - d * 0.03, z0, h, collide=False),
        *[
            cyl(
                "buttons",
                -w * 0.025,
                w * 0.025,
                y - w * 0.025,
                y + w * 0.025,
                z0,
                h - (h - z0) * 0.3,
                color="black",
                sections=8,
                collide=False,
            )
            for y in (yp - d * 0.1, yp - d * 0.25)
        ],
    ]


def _shawl(w, d, h, z0):
    """A robe's shawl collar: a V of lapels meeting low, in the robe's own cloth."""
    side = lambda s: _prism(
        "collar",
        [
            (s * w * 0.02, -d * 0.1),
            (s * w * 0.36, d / 2 - d * 0.05),  # noqa: E731
            (s * w * 0.22, d / 2 - d * 0.05),
        ],
        z0,
        h,
    )
    return [side(-1), side(1)]


def _waistband(w, d, h, z0):
    return [
        box("waistband", -w / 2 + w * 0.04, w / 2 - w * 0.04, d / 2 - d * 0.16, d / 2 - d * 0.04, z0, h, collide=False),
        box(
            "fly",
            -w * 0.02,
            w * 0.02,
            d * 0.05,
            d / 2 - d * 0.16,
            z0,
            h - (h - z0) * 0.4,
            color="dark metal",
            collide=False,
        ),
    ]


_NECKS = {"collar": _collar, "crew": _crew, "lapels": _lapels, "shawl": _shawl, "waistband": _waistband}


def flat_garment(w, d, h, kind, cut="jacket"):
    """A garment laid flat, front up, its top at +Y: a jacket with its sleeves down its sides,
    trousers, a dress, a skirt. Folded by the layout (much thicker than its kind) it is a folded garment."""
    if h > FOLDED * kind.dims[2]:
        return folded_garment(w, d, h, kind, neck=_FOLDED_NECK[cut])
    return _CUTS[cut](w, d, h)


def _jacket(w, d, h):
    cw, ysh, yp = w * 0.34, d / 2 - d * 0.17, -d * 0.02  # chest half-width, shoulder line, lapels' foot
    z1 = h * 0.7
    sleeve = lambda s: _prism(
        "sleeves",
        [
            (s * cw, ysh),
            (s * w / 2, ysh - d * 0.12),  # noqa: E731
            (s * w / 2, -d * 0.3),
            (s * (w / 2 - w * 0.12), -d * 0.34),
            (s * cw, ysh - d * 0.24),
        ],
        0,
        z1,
        collide=True,
    )
    lapel = lambda s: _prism(
        "lapels",
        [
            (s * w * 0.1, d / 2 - d * 0.03),
            (s * w * 0.21, d / 2 - d * 0.16),  # noqa: E731
            (s * w * 0.01, yp),
        ],
        h * 0.5,
        h,
    )
    return [
        _prism(
            "body",
            [
                (-cw, -d / 2),
                (cw, -d / 2),
                (cw, ysh),
                (w * 0.1, d / 2 - d * 0.03),
                (-w * 0.1, d / 2 - d * 0.03),
                (-cw, ysh),
            ],
            0,
            z1,
            collide=True,
        ),
        sleeve(-1),
        sleeve(1),
        lapel(-1),
        lapel(1),
        box("collar", -w * 0.1, w * 0.1, d / 2 - d * 0.06, d / 2, h * 0.5, h, collide=False),
        *[
            box(
                "pockets",
                s * w * 0.27,
                s * w * 0.1,
                -d * 0.28,
                -d * 0.24,
                h * 0.5,
                h * 0.85,
                color="black",
                collide=False,
            )
            for s in (-1, 1)
        ],
        *[
            cyl(
                "buttons",
                -w * 0.018,
                w * 0.018,
                y - w * 0.018,
                y + w * 0.018,
                h * 0.5,
                h * 0.9,
                color="black",
                sections=8,
                collide=False,
            )
            for y in (yp - d * 0.08, yp - d * 0.22)
        ],
    ]


def _trousers(w, d, h):
    yw, yc = d / 2 - d * 0.05, d / 2 - d * 0.3  # the waistband's foot; the crotch
    z1 = h * 0.8
    leg = lambda s: _prism(
        "legs",
        [
            (s * w * 0.46, yc),
            (s * w * 0.01, yc),
            (s * w * 0.06, -d / 2),  # noqa: E731
            (s * w / 2, -d / 2),
        ],
        0,
        z1,
        collide=True,
    )
    return [
        _prism("hips", [(-w * 0.4, yw), (w * 0.4, yw), (w * 0.46, yc), (-w * 0.46, yc)], 0, z1, collide=True),
        leg(-1),
        leg(1),
        box("waistband", -w * 0.4, w * 0.4, yw, d / 2, 0, h, collide=False),
        box("fly", -w * 0.015, w * 0.015, yc + d * 0.04, yw, z1 - h * 0.2, h * 0.95, color="dark metal", collide=False),
    ]


def _dress(w, d, h):
    yw, ysh = d / 2 - d * 0.38, d / 2 - d * 0.06  # waist, shoulders
    z1 = h * 0.8
    sleeve = lambda s: _prism(
        "sleeves",
        [
            (s * w * 0.27, ysh),
            (s * w * 0.4, ysh - d * 0.07),  # noqa: E731
            (s * w * 0.35, ysh - d * 0.15),
            (s * w * 0.25, ysh - d * 0.12),
        ],
        0,
        z1,
        collide=True,
    )
    return [
        _prism(
            "bodice",
            [(-w * 0.22, yw), (w * 0.22, yw), (w * 0.28, ysh), (w * 0.1, d / 2), (-w * 0.1, d / 2), (-w * 0.28, ysh)],
            0,
            z1,
            collide=True,
        ),
        _prism("skirt", [(-w * 0.22, yw), (w * 0.22, yw), (w / 2, -d / 2), (-w / 2, -d / 2)], 0, z1, collide=True),
        sleeve(-1),
        sleeve(1),
        box("sash", -w * 0.23, w * 0.23, yw - d * 0.025, yw + d * 0.025, z1 - h * 0.2, h, color="white", collide=False),
    ]


def _skirt(w, d, h):
    yw = d / 2 - d * 0.1  # the waistband's foot
    return [
        _prism("body", [(-w * 0.3, yw), (w * 0.3, yw), (w / 2, -d / 2), (-w / 2, -d / 2)], 0, h * 0.8, collide=True),
        box("waistband", -w * 0.3, w * 0.3, yw, d / 2, 0, h, collide=False),
    ]


_CUTS = {"jacket": _jacket, "trousers": _trousers, "dress": _dress, "skirt": _skirt}
_FOLDED_NECK = {"jacket": "lapels", "trousers": "waistband", "dress": "crew", "skirt": "waistband"}


def sock(w, d, h, kind, leg=0.36, foot=0.31):
    """One sock laid flat on its side: the leg up to a ribbed cuff at +Y, the foot to the toe at
    +X, heel and toe knitted in a darker yarn."""
    xl, yf = -w / 2 + w * leg, -d / 2 + d * foot  # the leg's inner side; the foot's upper edge
    xt, yc, z1 = w / 2 - w * 0.18, d / 2 - d * 0.15, h * 0.8  # where the toe begins; the cuff; the knit's top
    toe = [(xt, -d / 2), (xt, yf)] + [
        (xt + (w / 2 - xt) * c, -d / 2 + (yf + d / 2) * (0.5 + s / 2))
        for c, s in ((0.7, 0.85), (1.0, 0.35), (1.0, -0.35), (0.7, -0.85))
    ]
    return [
        collider(-w / 2, xl, -d / 2, d / 2, 0, h),
        collider(xl, w / 2, -d / 2, yf, 0, z1),
        box("cuff", -w / 2, xl, yc, d / 2, 0, h, collide=False),
        box("body", -w / 2, xl, yf, yc, 0, z1, collide=False),
        box("body", xl, xt, -d / 2, yf, 0, z1, collide=False),
        box("heel", -w / 2, xl, -d / 2, yf, 0, z1, color="charcoal", collide=False),
        _prism("toe", toe, 0, z1, color="charcoal"),
    ]


def gloves(w, d, h, kind, gap=0.08):
    """A pair of gloves lying flat side by side, fingers at +Y, thumbs towards each other."""
    g = w * gap / 2  # each glove's inner edge, from the middle
    gw = w / 2 - g
    yp, z1 = -d / 2 + d * 0.58, h * 0.8  # the knuckles; the top of the glove's body
    out = []
    for s in (-1, 1):
        x = lambda u: s * (g + u * gw)  # noqa: E731, B023 - called within this iteration; 0 at the thumb side, 1 at the little finger
        out += [
            collider(*sorted((x(0.0), x(1.0))), -d / 2, d / 2, 0, h),
            box("cuffs", *sorted((x(0.25), x(0.97))), -d / 2, -d / 2 + d * 0.22, 0, h, collide=False),
            box("body", *sorted((x(0.22), x(1.0))), -d / 2 + d * 0.22, yp, 0, z1, collide=False),
            _prism(
                "body",
                [
                    (x(0.22), -d / 2 + d * 0.26),
                    (x(0.22), -d / 2 + d * 0.5),
                    (x(0.06), -d / 2 + d * 0.7),
                    (x(0.0), -d / 2 + d * 0.64),
                ],
                0,
                z1,
            ),
        ]
        for i, reach in enumerate((0.93, 1.0, 0.93, 0.78)):  # index (thumb side) to little finger
            u0 = 0.22 + i * 0.195
            out.append(
                box(
                    "fingers",
                    *sorted((x(u0 + 0.01), x(u0 + 0.185 if i < 3 else 1.0))),
                    yp,
                    yp + (d / 2 - yp) * reach,
                    0,
                    z1,
                    collide=False,
                )
            )
    return out


def hanging_towel(w, d, h, kind, rail=0.02):
    """A towel folded over a rail on the wall (+Y): two layers hanging, the front one a little shorter."""
    return [
        cyl("rail", -w / 2, w / 2, d / 2 - rail, d / 2, h - rail, h, axis="x", color="metal"),
        box("back", -w / 2 + 0.02, w / 2 - 0.02, d / 2 - rail - 0.012, d / 2 - rail, 0, h - rail / 2),
        box("front", -w / 2 + 0.02, w / 2 - 0.02, -d / 2, -d / 2 + 0.012, h * 0.25, h - rail / 2),
        box(
            "fold", -w / 2 + 0.02, w / 2 - 0.02, -d / 2, d / 2 - rail, h - rail / 2 - 0.01, h - rail / 2, collide=False
        ),
    ]


RECIPES = {
    f.__name__: f
    for f in (
        towel,
        tablecloth,
        bed_sheet,
        napkin,
        scarf,
        curtain,
        folded_garment,
        flat_garment,
        sock,
        gloves,
        hanging_towel,
    )
}
