"""Stage layout: unconnected components side by side without overlap (paper Fig. 7), and a
ground that holds everything."""

from __future__ import annotations

import math

COMPONENT_GAP = 1.0  # metres between the footprints of two unconnected groups
GROUND_MARGIN = 2.0


def arrange(frames):
    """[(component, (dx, dy) or None)]: pinned components stay where their pins put them; the
    others are packed in rows from the viewer's side backwards, left to right in declaration
    order, the whole packing centred on the origin (or set to the right of the pinned ones)."""
    loose = [(c, ext) for c, ext, pinned in frames if not pinned and ext is not None]
    fixed = [ext for c, ext, pinned in frames if pinned and ext is not None]
    out = [(c, None) for c, ext, pinned in frames if pinned or ext is None]
    if not loose:
        return out
    sizes = [(ext[1][0] - ext[0][0], ext[1][1] - ext[0][1]) for _, ext in loose]
    area = sum((w + COMPONENT_GAP) * (d + COMPONENT_GAP) for w, d in sizes)
    width = max(max(w for w, _ in sizes), 2.0 * math.sqrt(area))
    slots, x, y, row_depth = [], 0.0, 0.0, 0.0
    for w, d in sizes:
        if x > 0 and x + w > width:
            x, y, row_depth = 0.0, y + row_depth + COMPONENT_GAP, 0.0
        slots.append((x, y))
        x += w + COMPONENT_GAP
        row_depth = max(row_depth, d)
    lo_x = 0.0
    hi_x = max(sx + w for (sx, _), (w, _) in zip(slots, sizes))
    hi_y = max(sy + d for (_, sy), (_, d) in zip(slots, sizes))
    if fixed:
        fx1 = max(e[1][0] for e in fixed)
        fy0 = min(e[0][1] for e in fixed)
        shift = (fx1 + COMPONENT_GAP - lo_x, fy0)
    else:
        shift = (-(lo_x + hi_x) / 2, -hi_y / 2)
    for (comp, ext), (sx, sy) in zip(loose, slots):
        out.append((comp, (sx + shift[0] - ext[0][0], sy + shift[1] - ext[0][1])))
    return out


def ground_size(bodies, settings, sink) -> tuple[float, float]:
    """The user's ground, else twice the farthest extent from the origin plus a margin."""
    ex = ey = 0.0
    for b in bodies:
        ex = max(ex, abs(float(b.lo[0])), abs(float(b.hi[0])))
        ey = max(ey, abs(float(b.lo[1])), abs(float(b.hi[1])))
    fit = (round(2 * ex + 2 * GROUND_MARGIN, 3), round(2 * ey + 2 * GROUND_MARGIN, 3))
    if settings.ground is not None:
        gx, gy = settings.ground
        if gx < 2 * ex or gy < 2 * ey:
            sink.warning(f"the ground ({gx:g} m × {gy:g} m) is smaller than the scene "
                         f"({2 * ex:.2f} m × {2 * ey:.2f} m around the origin)", settings.source, code="layout-ground")
        return (float(gx), float(gy))
    return fit
