"""Stage layout: unconnected components set down one by one without overlap (paper Fig. 7), and a
ground that holds everything.

Edit stability (docs/architecture.md §16): where a group goes depends only on the groups declared before it,
never on those after it or on the total, so adding an object or pinning one leaves the other
groups where they were. The first group keeps its own frame (its first root at the origin); each
later one takes the first free spot of a fixed lattice, row by row from the viewer's side
backwards and left to right. The lattice step gives slack: a group that grows by a few
centimetres does not push its neighbours.
"""

from __future__ import annotations

import math

from .grid import Grid

COMPONENT_GAP = 1.0  # metres between the footprints of two unconnected groups
GROUND_MARGIN = 2.0
STEP = 0.5  # the lattice a group's corner snaps to
ROW_WIDTH = 16.0  # a row of groups is this wide (a wider group gets a row of its own)


class Arranger:
    """Offsets for components, given one at a time in declaration order."""

    def __init__(self) -> None:
        self.taken = Grid(4.0)  # slots of earlier groups, and the bodies of their pins
        self.origin: tuple[float, float] | None = None  # the lattice's corner: the first group's
        # Lattice rows known to have no room for a (width, depth): a larger group has none either,
        # and rows only fill up, so a scene of a thousand groups does not rescan every row.
        self._full: dict[int, list[tuple[float, float]]] = {}

    def offset(self, ext) -> tuple[float, float]:
        """Where the component whose own extent is `ext` goes: (dx, dy) to add to it."""
        (x0, y0), (x1, y1) = ext
        if self.origin is None:
            self.origin = (math.floor(x0 / STEP) * STEP, math.floor(y0 / STEP) * STEP)
            return (0.0, 0.0)
        w, d = x1 - x0, y1 - y0
        ox, oy = self.origin
        row = 0
        while True:
            if any(fw <= w + 1e-9 and fd <= d + 1e-9 for fw, fd in self._full.get(row, ())):
                row += 1
                continue
            cy = oy + row * STEP
            cx = ox
            while cx == ox or cx + w <= ox + ROW_WIDTH:
                blocker = self._blocker((cx, cy), (cx + w, cy + d))
                if blocker is None:
                    return (cx - x0, cy - y0)
                # Jump past what is in the way, onto the lattice.
                cx = ox + math.ceil((blocker + COMPONENT_GAP - ox) / STEP - 1e-9) * STEP
            fails = self._full.setdefault(row, [])
            if len(fails) < 8:
                fails.append((w, d))
            row += 1

    def _blocker(self, lo, hi) -> float | None:
        """The right edge of the rightmost box within COMPONENT_GAP of [lo, hi], or None."""
        g = COMPONENT_GAP - 1e-9
        best = None
        for k in self.taken.near((lo[0] - g, lo[1] - g), (hi[0] + g, hi[1] + g)):
            (a0, b0, _), (a1, b1, _) = self.taken.boxes[k]
            if a0 < hi[0] + g and lo[0] - g < a1 and b0 < hi[1] + g and lo[1] - g < b1:
                best = a1 if best is None else max(best, a1)
        return best

    def occupy(self, key: str, lo, hi) -> None:
        """Nothing placed later comes within COMPONENT_GAP of this box."""
        self.taken.insert(key, (float(lo[0]), float(lo[1]), 0.0), (float(hi[0]), float(hi[1]), 0.0))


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
            sink.warning(
                f"the ground ({gx:g} m × {gy:g} m) is smaller than the scene "
                f"({2 * ex:.2f} m × {2 * ey:.2f} m around the origin)",
                settings.source,
                code="layout-ground",
            )
        return (float(gx), float(gy))
    return fit
