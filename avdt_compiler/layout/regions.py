"""Stage layout: what the scene itself offers as a landmark — the stage that scene regions (arity 0,
docs/architecture.md §15) are read against, their thirds, candidate spots in them — and which instances have an
explicit orientation (docs/architecture.md §14's frame rule)."""

from __future__ import annotations

from collections.abc import Iterable

from ..ir import WALLS

GROUND_LEVEL = 0.05  # a box whose bottom is this close to z = 0 stands on the ground (the checkers' rule)
WALL_IDS = frozenset(WALLS + ("wall",))

Extent = tuple[tuple[float, float], tuple[float, float]]  # ((x0, y0), (x1, y1))


def room_interior(graph) -> Extent | None:
    """The room's interior on XY, centred on the origin (docs/architecture.md §13), when the scene has a room of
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


STAGE_GAP = 0.5  # between the scene's other things and a region's object set beside them


def plan_stage(graph, registry, items, placed_boxes) -> Extent | None:
    """The stage the scene regions are laid out against when there is no room: the ground extent of
    what is placed (None: nothing), grown on each side that a region's object will take, by that
    object's size plus a gap, and to at least three such objects across, so that an object set
    against that side of it is in its third once it stands there (the ground extent then ends
    with it)."""
    extent = ground_extent(placed_boxes)
    (x0, y0), (x1, y1) = extent if extent is not None else ((0.0, 0.0), (0.0, 0.0))
    lo, hi = [x0, y0], [x1, y1]
    need = {}  # (axis, third) → the largest object's size along that axis
    for item in items:
        for e in item.edges:
            spec = registry.get(e.relation)
            cell = spec.region if spec is not None and spec.arity == 0 else None
            if cell is None:
                continue
            for axis, third in enumerate(cell):
                if third is not None:
                    size = float(max(item.geom.size[0], item.geom.size[1]))
                    need[(axis, third)] = max(need.get((axis, third), 0.0), size)
    for axis in (0, 1):
        if (axis, 0) in need:
            lo[axis] -= need[(axis, 0)] + STAGE_GAP
        if (axis, 2) in need:
            hi[axis] += need[(axis, 2)] + STAGE_GAP
        widest = max((v for (a, _), v in need.items() if a == axis), default=0.0)
        short = 3 * (widest + STAGE_GAP) - (hi[axis] - lo[axis])
        if short > 0:  # room for a third on each side: grow both ways
            lo[axis] -= short / 2
            hi[axis] += short / 2
    return ((lo[0], lo[1]), (hi[0], hi[1]))


def region_spots(ctx, item, cell: tuple[int | None, int | None], rng, tries: int = 60):
    """Ground spots with the item's centre in `cell` of the stage (the room's interior, or the
    planned stage of `plan_stage`): an outer third from its outer edge inwards (the object that
    stands against the stage's edge is the one the ground extent ends with), the middle third
    from its centre; then random ones in the cell; without a room then further out on the cell's
    side. The item faces the viewer, with the usual jitter."""
    ground = ctx.ground
    extent = ctx.stage()
    if extent is None:  # nothing stands yet: the stage is what this item makes of it
        extent = ((0.0, 0.0), (0.0, 0.0))
    (x0, y0), (x1, y1) = extent
    lo, size = (x0, y0), (x1 - x0, y1 - y0)
    room = ctx.room_interior()
    q0 = ctx.orient(item, 0.0)
    e_lo, e_hi = ctx.extents(item, q0)
    half = (e_hi - e_lo) / 2
    ranges, starts = [], []
    for axis in (0, 1):
        third = cell[axis]
        a, b = (
            (lo[axis], lo[axis] + size[axis])
            if third is None
            else (lo[axis] + third * size[axis] / 3, lo[axis] + (third + 1) * size[axis] / 3)
        )
        h = float(half[axis])
        inner = (lo[axis] + h, lo[axis] + size[axis] - h)  # the whole box on the stage
        a2, b2 = max(a, inner[0]), min(b, inner[1])
        if a2 <= b2:
            a, b = a2, b2
        ranges.append((a, b))
        starts.append(a if third == 0 else b if third == 2 else (a + b) / 2)
    for i in range(tries):
        q = ctx.orient(item, ctx.jitter(rng))
        if i == 0:
            x, y = starts
        elif i < tries // 3:  # near the preferred edge or centre first
            x, y = (s + rng.uniform(-0.25, 0.25) * (b - a) for s, (a, b) in zip(starts, ranges))
            x, y = (_clamp(v, a, b) for v, (a, b) in zip((x, y), ranges))
        else:
            x, y = (rng.uniform(a, b) for a, b in ranges)
        if room is not None:  # the whole turned box inside the interior, where the room leaves a choice
            t_lo, t_hi = ctx.extents(item, q)
            hx, hy = (float(t_hi[k] - t_lo[k]) / 2 for k in (0, 1))
            x = _clamp(x, room[0][0] + hx, room[1][0] - hx)
            y = _clamp(y, room[0][1] + hy, room[1][1] - hy)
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
            c[axis] = edge + sign * (0.3 * step - reach / 2)
            other = 1 - axis
            a, b = ranges[other]
            c[other] = (a + b) / 2 if step == 1 else rng.uniform(a, b)
            yield ctx.pose(item, q, c[0], c[1], ground.z, ground, stack=True)


def _clamp(v: float, lo: float, hi: float) -> float:
    return v if lo > hi else min(max(v, lo), hi)


def oriented(item, registry, graph) -> bool:
    """Is the item's orientation explicit (docs/architecture.md §14)? It has a relation that orients it (facing,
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
