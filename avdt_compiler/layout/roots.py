"""Stage layout: where a root goes — the origin of an empty component, else next to what is there.

A root placed after others usually has a dependent waiting for it that already stands in
relation to something placed ("the chair is left of the desk; the chair is in front of the
window"): the root is then put where that dependent's relations can all hold — across a
`between`, on the far side of the dependent's likely spot (the inverse relation), or in its
place when the dependent rests on the root. Otherwise it stands beside the group, far enough
that both keep room for their side-dependents.
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from itertools import islice

import numpy as np

from ..resolve.graph import Edge
from .context import Body
from .fallback import bound, first_free, spiral
from .room import WALL_AXES, along_axis, inward_yaw, is_backed, is_part
from .search import holds
from .support import GROUND

ROOT_GAP = 0.3  # between a new root's own reach and what stands there already
TENTATIVE = 60  # candidates looked at for the waiting dependent's likely spot


def root_spot(engine, item, waiting_only: bool = False):
    """With `waiting_only`, only the spots that serve a waiting dependent (None if none is free)."""
    ctx = engine.ctx
    q = ctx.orient(item, ctx.jitter(engine.rng))
    step = max(0.05, 0.5 * item.geom.footprint())
    ext = engine.frame_extent()
    if ext is None and waiting_only:
        return None
    if ext is None:
        return first_free(
            engine, item, spiral(engine, item, q, (0.0, 0.0), 0.0, step, GROUND, bound(engine, (0, 0), item))
        )
    for spots in (_between_spots(engine, item, q), _same_side_spots(engine, item, q), _for_waiting(engine, item)):
        got = first_free(engine, item, spots)
        if got is not None:
            return got
    if waiting_only:
        return None
    (x0, y0), (x1, y1) = ext
    centre = ((x0 + x1) / 2, (y0 + y1) / 2)
    half = float(np.hypot(*item.geom.size[:2])) / 2
    reach = engine.plan.reach.get(item.key, 0.0) + engine.plan.max_reach
    r0 = math.hypot(x1 - x0, y1 - y0) / 2 + reach + half + ROOT_GAP
    return first_free(
        engine, item, spiral(engine, item, q, centre, r0, step, GROUND, r0 + bound(engine, centre, item), prefer_x=True)
    )


def _waiting_edges(engine, item):
    """(dependent item, its edge to this root) for unplaced dependents whose other supporters
    are all placed, in declaration order."""
    seen = set()
    for key in engine.dependents_of.get(item.key, ()):
        if key in engine.bodies or key in seen:
            continue
        seen.add(key)
        dep = engine.items[key]
        others = [s for e in dep.edges for s in e.supporters if s != item.key]
        if others and all(s in engine.bodies for s in others):
            for e in dep.edges:
                if item.key in e.supporters:
                    yield dep, e


def _between_spots(engine, item, q):
    """The second end of a `between`: across from the first end along X, with the gap the
    in-between object needs, so that it lands in the middle 70 % of the segment."""
    for dep, edge in _waiting_edges(engine, item):
        spec = engine.registry.get(edge.relation)
        if spec is None or spec.arity != 2:  # the second end of a relation that stands between two
            continue
        a = engine.bodies[next(s for s in edge.supporters if s != item.key)]
        if engine.room is not None:
            yield from _along_wall_spots(engine, item, dep, a)
        lo, hi = engine.ctx.extents(item, q)
        half_a, half_b = float(a.hi[0] - a.lo[0]) / 2, float(hi[0] - lo[0]) / 2
        gap = max(dep.geom.footprint() + 0.25, (0.2 * half_a - 0.8 * half_b) / 0.3 + 0.1)
        for sign in (1, -1):
            cx = (a.hi[0] + gap + half_b) if sign > 0 else (a.lo[0] - gap - half_b)
            yield engine.ctx.pose(item, q, float(cx), float(a.centre[1]), GROUND.z, GROUND, stack=True)


def _along_wall_spots(engine, item, dep, a):
    """In a room, the second end of a `between` whose first end stands at a wall stands at that
    wall too, turned the same way, beside the first with the gap the in-between object needs ("a
    nightstand between the beds": the beds side by side, their heads to the wall). When the wall
    is too short for both and the gap, the room is noted as short along it: it grows if the
    in-between object then finds no spot (layout.room_grow)."""
    frame = engine.room
    w = frame.nearest_wall(a.lo, a.hi)
    if abs(frame.wall_gap(w, a.lo, a.hi)) > AT_WALL or float(a.lo[2]) > AT_WALL:
        return
    ctx = engine.ctx
    axis, sign = WALL_AXES[w]
    al = along_axis(w)
    q = ctx.orient(item, inward_yaw(w) if is_backed(item.kind) else ctx.yaw(a.key))
    lo, hi = ctx.extents(item, q)
    ext = hi - lo
    gap = engine.plan.gaps.get(frozenset((a.key, item.key)), dep.geom.footprint() + 0.2)
    fits = False
    for toward in (1, -1):
        c = [0.0, 0.0]
        c[al] = float(a.hi[al]) + gap + ext[al] / 2 if toward > 0 else float(a.lo[al]) - gap - ext[al] / 2
        c[axis] = frame.plane(w) - sign * (0.002 + ext[axis] / 2)
        cand = ctx.pose(item, q, c[0], c[1], GROUND.z, GROUND, stack=True)
        if frame.inside(cand.lo, cand.hi):
            fits = True
            yield cand
    if not fits:
        engine.short_walls.setdefault(frozenset((a.key, item.key)), set()).add(al)


AT_WALL = 0.05  # a first end this close to a wall (and on the floor) stands at it

SIDE_BY_SIDE_GAP = 0.05  # between two landmarks a dependent stands on the same side of


def _same_side_spots(engine, item, q):
    """The second landmark of one side relation ("in front of the sofa and the chair"): beside the
    first, across the side's axis, its face on that side level with the first's and a small gap
    between, so that one spot on that side is on the side of both (the dependent straddles it)."""
    for dep, edge in _waiting_edges(engine, item):
        rel = engine.registry.get(edge.relation)
        if rel is None or rel.arity != 1 or not isinstance(rel.side, tuple):
            continue
        axis, sign = rel.side
        firsts = [
            e.supporters[0]
            for e in dep.edges
            if e.relation == edge.relation and len(e.supporters) == 1 and e.supporters[0] != item.key
        ]
        a = engine.bodies.get(firsts[0]) if firsts else None
        if a is None or is_part(firsts[0]) or a.support is None or a.support.mode != "ground":
            continue  # a landmark on a table or a wall: the root, on the ground, would not be beside it
        lo, hi = engine.ctx.extents(item, q)
        size = hi - lo
        across = 1 - axis
        face = a.lo[axis] if sign < 0 else a.hi[axis]  # the first landmark's face on that side
        depth = face + size[axis] / 2 if sign < 0 else face - size[axis] / 2
        for toward in (1, -1):
            c = (
                a.hi[across] + SIDE_BY_SIDE_GAP + size[across] / 2
                if toward > 0
                else a.lo[across] - SIDE_BY_SIDE_GAP - size[across] / 2
            )
            xy = (c, depth) if across == 0 else (depth, c)
            yield engine.ctx.pose(item, q, float(xy[0]), float(xy[1]), GROUND.z, GROUND, stack=True)


def _for_waiting(engine, item):
    """Spots that let a waiting dependent satisfy its relation to this root as well."""
    ctx, registry = engine.ctx, engine.registry
    for dep, edge in _waiting_edges(engine, item):
        first = next((e for e in dep.edges if item.key not in e.supporters), None)
        if first is not None and any(is_part(s) for s in first.supporters):
            continue  # a mirror on the wall above the desk: the desk does not go onto the wall
        spec = registry.get(first.relation) if first is not None else None
        if spec is None or spec.place is None:
            continue
        rel = registry.get(edge.relation)
        if rel is not None and rel.support:
            # The dependent rests on (or hangs over) this root: the root takes the dependent's place.
            yield from islice(
                spec.place(ctx, item, Edge(item.key, first.relation, first.supporters, first.source), engine.rng),
                TENTATIVE,
            )
            continue
        inverse = registry.get(rel.inverse) if rel is not None and rel.inverse else None
        if inverse is None or inverse.place is None:
            continue
        spot = _likely_spot(engine, dep, spec, first)
        if spot is None:
            continue
        found = None
        with _phantom(engine, dep, spot):  # the root must leave the dependent's spot free
            virtual = Edge(item.key, inverse.name, (dep.key,), edge.source)
            for cand in islice(inverse.place(ctx, item, virtual, engine.rng), TENTATIVE):
                if engine.checker.admit(item, cand) is not None:
                    found = cand
                    break
        if found is not None:
            yield found


def _likely_spot(engine, dep, spec, edge):
    """The first candidate the dependent's own placement would accept now."""
    for cand in islice(spec.place(engine.ctx, dep, edge, engine.rng), TENTATIVE):
        cand = engine.checker.admit(dep, cand)
        if cand is not None and all(
            holds(engine, e, cand) for e in dep.edges if all(s in engine.bodies for s in e.supporters)
        ):
            return cand
    return None


@contextmanager
def _phantom(engine, item, cand):
    """The dependent stands at `cand` while the root is placed against it, then leaves again."""
    engine.bodies[item.key] = Body(item, cand.q, cand.rot, cand.pos, cand.lo, cand.hi, cand.support)
    engine.grid.insert(item.key, cand.lo, cand.hi)
    try:
        yield
    finally:
        engine.grid.remove(item.key)
        del engine.bodies[item.key]
        engine.checker.forget(item.key)
