"""Stage layout: what the scene itself offers as a landmark — the stage that scene regions (arity 0,
DESIGN §15) are read against, their thirds, candidate spots in them — and which instances have an
explicit orientation (DESIGN §14's frame rule)."""

from __future__ import annotations

from collections.abc import Iterable

from ..ir import WALLS

GROUND_LEVEL = 0.05  # a box whose bottom is this close to z = 0 stands on the ground (the checkers' rule)
WALL_IDS = frozenset(WALLS + ("wall",))

Extent = tuple[tuple[float, float], tuple[float, float]]  # ((x0, y0), (x1, y1))


def room_interior(graph) -> Extent | None:
    """The room's interior on XY, centred on the origin (DESIGN §13), when the scene has a room of
    known size; None otherwise. The one place the layout asks for the room's floor plan: a room
    layout that sizes a room without `dims` (or grows it) answers here."""
    room = getattr(graph, "room", None)
    dims = getattr(room, "dims", None) if room is not None else None
    if not dims:
        return None
    w, d = float(dims[0]), float(dims[1])
    return ((-w / 2, -d / 2), (w / 2, d / 2))


def ground_extent(boxes: Iterable) -> Extent | None:
    """The extent on XY of the boxes that stand on the ground (None when none does)."""
    lo_x = lo_y = float("inf")
    hi_x = hi_y = float("-inf")
    for b in boxes:
        if b.lo[2] > GROUND_LEVEL:
            continue
        lo_x, lo_y = min(lo_x, b.lo[0]), min(lo_y, b.lo[1])
        hi_x, hi_y = max(hi_x, b.hi[0]), max(hi_y, b.hi[1])
    if lo_x > hi_x:
        return None
    return ((lo_x, lo_y), (hi_x, hi_y))


def stage_extent(graph, boxes: Iterable) -> Extent | None:
    """What a scene region is read against: the room's interior, else the ground extent."""
    return room_interior(graph) or ground_extent(boxes)


def stage_box(extent: Extent):
    """The stage as a Box (z from 0 to 0), the one 'supporter' a region's `holds` receives."""
    from .boxes import Box

    (x0, y0), (x1, y1) = extent
    return Box((float(x0), float(y0), 0.0), (float(x1), float(y1), 0.0))


def with_candidate(graph, boxes: list, cand_box) -> Extent | None:
    """The stage once `cand_box` stands there too (the ground extent grows with it)."""
    return stage_extent(graph, [*boxes, cand_box])


def in_thirds(d, stage, cell: tuple[int | None, int | None], tol: float = 0.02) -> bool:
    """Is `d`'s centre in third cell[0] (0 left, 1 middle, 2 right) along X and cell[1] (0 front,
    1 middle, 2 back) along Y of the `stage` box? None: any along that axis."""
    c = d.c
    for axis, third in enumerate(cell):
        if third is None:
            continue
        lo, hi = stage.lo[axis], stage.hi[axis]
        step = (hi - lo) / 3
        if not (lo + third * step - tol <= c[axis] <= lo + (third + 1) * step + tol):
            return False
    return True


def region_spots(ctx, item, cell: tuple[int | None, int | None], rng, tries: int = 60):
    """Spots on the ground with the item's centre in `cell` of the stage (room interior or ground
    extent), the middle of the cell first, then random ones; without a room then further out on
    the cell's side of everything (the far left for `on_left`), where the grown extent still has
    it in its third. The item faces the viewer, with the usual jitter."""
    ground = ctx.ground
    extent = ctx.stage()
    if extent is None:  # nothing stands yet: the stage is what this item makes of it
        extent = ((-0.5, -0.5), (0.5, 0.5))
    (x0, y0), (x1, y1) = extent
    lo, size = (x0, y0), (x1 - x0, y1 - y0)
    ranges = []
    for axis in (0, 1):
        third = cell[axis]
        if third is None:
            ranges.append((lo[axis], lo[axis] + size[axis]))
        else:
            ranges.append((lo[axis] + third * size[axis] / 3, lo[axis] + (third + 1) * size[axis] / 3))
    room = ctx.room_interior()
    for i in range(tries):
        q = ctx.orient(item, ctx.jitter(rng))
        if i == 0:
            x, y = ((a + b) / 2 for a, b in ranges)
        else:
            x, y = (rng.uniform(a, b) for a, b in ranges)
        if room is not None:  # the whole box inside the interior, where the room leaves a choice
            e_lo, e_hi = ctx.extents(item, q)
            half = (e_hi - e_lo) / 2
            x = _clamp(x, room[0][0] + float(half[0]), room[1][0] - float(half[0]))
            y = _clamp(y, room[0][1] + float(half[1]), room[1][1] - float(half[1]))
        yield ctx.pose(item, q, x, y, ground.z, ground, stack=True)
    if room is not None:
        return
    reach = max(float(item.geom.size[0]), float(item.geom.size[1]))
    outward = [(axis, -1 if cell[axis] == 0 else 1) for axis in (0, 1) if cell[axis] in (0, 2)]
    for step in range(1, 25):
        for axis, sign in outward:
            q = ctx.orient(item, ctx.jitter(rng))
            c = [0.0, 0.0]
            edge = lo[axis] if sign < 0 else lo[axis] + size[axis]
            c[axis] = edge + sign * (0.3 * step + reach / 2)
            other = 1 - axis
            a, b = ranges[other]
            c[other] = (a + b) / 2 if step == 1 else rng.uniform(a, b)
            yield ctx.pose(item, q, c[0], c[1], ground.z, ground, stack=True)


def _clamp(v: float, lo: float, hi: float) -> float:
    return v if lo > hi else min(max(v, lo), hi)


def oriented(item, registry, graph) -> bool:
    """Is the item's orientation explicit (DESIGN §14)? It has a relation that orients it (facing,
    against, opposite: the spec's `orients`), or it is mounted on (supported by) a wall."""
    for e in item.edges:
        spec = registry.get(e.relation)
        if spec is None:
            continue
        if spec.orients:
            return True
        if spec.support is not None and any(_object_id(graph, s) in WALL_IDS for s in e.supporters):
            return True
    return False


def _object_id(graph, key: str) -> str:
    inst = graph.instances.get(key)
    return inst.object_id if inst is not None else key.split("#")[0]
