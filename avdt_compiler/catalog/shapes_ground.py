"""Stage catalog: mesh recipes for grounds — hills and dunes, paved terraces and squares, grass and sand.

A ground is a thing the scene's other things stand on or in (docs/architecture.md §6, §8): its
holding surface is level, and what rises above it at the edges (a kerb, grass blades, ripples of
sand) is the rim below which "in the meadow" puts a thing's feet. Decorative blades and ripples do
not collide, so nothing stands on them.
"""

from __future__ import annotations

import math

import numpy as np

from .prims import box, frustum, hull
from .spec import SUPER

RING = 32  # points per level of a mound's outline


def _outline(rx: float, ry: float, z: float) -> np.ndarray:
    t = np.linspace(0.0, 2.0 * math.pi, RING, endpoint=False)
    c, s = np.cos(t), np.sin(t)
    e = 2.0 / SUPER
    x = rx * np.sign(c) * np.abs(c) ** e
    y = ry * np.sign(s) * np.abs(s) ** e
    return np.column_stack([x, y, np.full(RING, z)])


def mound(w, d, h, kind, top=0.6):
    """A hill or a dune: a convex rise with rounded sides and a level top (`top` × the footprint)
    that things stand on; the sides steepen towards the top like a worn hill's shoulders."""
    levels = ((0.0, 1.0), (0.3, 0.94), (0.62, 0.82), (0.86, 0.5 + 0.5 * top), (1.0, top))
    pts = np.vstack([_outline(w / 2 * r, d / 2 * r, h * z) for z, r in levels])
    return [hull("mound", pts)]


def paving(w, d, h, kind, kerb=0.12, edge="stone"):
    """A terrace, a square, a courtyard, a sidewalk, a platform: a slab (paving, or boards) inside
    a kerb or trim (`edge` its colour) that stands a little above it (the slab's top is
    Kind.surface_height × h)."""
    s = kind.surface_height * h
    k = min(kerb, 0.1 * min(w, d))
    out = [box("paving", -w / 2 + k, w / 2 - k, -d / 2 + k, d / 2 - k, 0, s)]
    for x0, x1, y0, y1 in (
        (-w / 2, w / 2, -d / 2, -d / 2 + k),
        (-w / 2, w / 2, d / 2 - k, d / 2),
        (-w / 2, -w / 2 + k, -d / 2 + k, d / 2 - k),
        (w / 2 - k, w / 2, -d / 2 + k, d / 2 - k),
    ):
        out.append(box("kerb", x0, x1, y0, y1, 0, h, color=edge))
    return out


def turf(w, d, h, kind, tuft="dark leaf", spacing=0.9, wide=0.12):
    """A lawn, a meadow, a beach: a level slab of ground (its top at Kind.surface_height × h) with
    tufts of grass — or low ripples of sand — rising to h across it, in a fixed jittered grid."""
    s = kind.surface_height * h
    out = [box("ground", -w / 2, w / 2, -d / 2, d / 2, 0, s)]
    nx, ny = max(2, round(w / spacing)), max(2, round(d / spacing))
    r = min(wide, 0.2 * min(w / nx, d / ny))
    for i in range(nx):
        for j in range(ny):
            # a fixed pattern (golden-ratio jitter) keeps the mesh the same on every build
            u = ((i * 0.618 + j * 0.382) % 1.0 - 0.5) * 0.6
            v = ((i * 0.382 + j * 0.618) % 1.0 - 0.5) * 0.6
            x = -w / 2 + (i + 0.5 + u) * w / nx
            y = -d / 2 + (j + 0.5 + v) * d / ny
            x, y = min(max(x, -w / 2 + r), w / 2 - r), min(max(y, -d / 2 + r), d / 2 - r)
            out.append(
                frustum("tufts", x - r, x + r, y - r, y + r, s, h, top=0.0, color=tuft, sections=5, collide=False)
            )
    return out


RECIPES = {f.__name__: f for f in (mound, paving, turf)}
