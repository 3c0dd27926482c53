"""Stage layout: spots found by searching rather than by a relation — a root next to what is
already placed, and the nearest free spot when a relation finds no room (with a warning)."""

from __future__ import annotations

import math

import numpy as np

from .support import GROUND

ROOT_GAP = 0.3  # between a new root's own reach and what stands there already


def spiral(engine, item, q, centre, r0: float, step: float, support, r_max: float, prefer_x: bool = False):
    """Candidates on rings of growing radius around `centre` at `support`'s level, nearest first.
    With `prefer_x`, each ring is walked from ±X inwards (side by side, as the viewer sees it)."""
    make = engine.ctx.poser(item, q)
    phase = engine.rng.uniform(0.0, 2 * math.pi)
    r = r0
    while r <= r_max + 1e-9:
        n = 1 if r < 1e-9 else max(6, int(math.ceil(2 * math.pi * r / step)))
        angles = [phase + 2 * math.pi * i / n for i in range(n)]
        if prefer_x:
            angles = sorted((2 * math.pi * i / n for i in range(n)), key=lambda a: abs(math.sin(a)))
        for a in angles:
            x, y = centre[0] + r * math.cos(a), centre[1] + r * math.sin(a)
            yield make(x, y, support.z, support, stack=True)
        r += step


def _first(engine, item, cands):
    for cand in cands:
        got = engine.checker.admit(item, cand)
        if got is not None:
            return got
    return None


def _bound(engine, centre, item) -> float:
    """A radius beyond which nothing is placed: the spiral always ends with a free spot."""
    ext = engine.grid.extent()
    far = 0.0 if ext is None else max(math.hypot(x - centre[0], y - centre[1])
                                      for x in (ext[0][0], ext[1][0]) for y in (ext[0][1], ext[1][1]))
    return far + 2 * float(np.hypot(*item.geom.size[:2])) + 1.0


def nearest_free(engine, item, anchor):
    """The free spot nearest `anchor`: on the levels a side-dependent of it could use (its
    table top), then on the ground, where a spot always exists."""
    ctx = engine.ctx
    q = ctx.orient(item, ctx.jitter(engine.rng))
    step = max(0.03, 0.5 * item.geom.footprint())
    centre = anchor.centre[:2]
    for level in ctx.levels(anchor.key, item):
        if level.mode == "air":
            continue
        # Later overflow of the same anchor starts where the last one found room: the rings
        # inside are full, and searching them again would make a pile of 50 apples quadratic.
        memo = engine.ctx.memo.setdefault(("nearest", anchor.key, level.host), {})
        r0 = max(0.0, memo.get(item.model.kind.name, 0.0) - step)
        r_max = float(np.hypot(*(level.hi2 - level.lo2))) if level.bounded else _bound(engine, centre, item)
        got = _first(engine, item, spiral(engine, item, q, centre, r0, step, level, r_max))
        if got is not None:
            memo[item.model.kind.name] = float(np.hypot(*(got.centre_xy() - centre)))
            return got
    return _first(engine, item, spiral(engine, item, q, centre, 0.0, step, GROUND, _bound(engine, centre, item) * 2))


def root_spot(engine, item):
    """A root: at the origin in an empty component, else beside what is already placed, far
    enough that both keep room for their side-dependents."""
    ctx = engine.ctx
    q = ctx.orient(item, ctx.jitter(engine.rng))
    step = max(0.05, 0.5 * item.geom.footprint())
    ext = engine.grid.extent()
    if ext is None:
        return _first(engine, item, spiral(engine, item, q, (0.0, 0.0), 0.0, step, GROUND, _bound(engine, (0, 0), item)))
    got = _first(engine, item, _between_spots(engine, item, q))
    if got is not None:
        return got
    (x0, y0), (x1, y1) = ext
    centre = ((x0 + x1) / 2, (y0 + y1) / 2)
    half = float(np.hypot(*item.geom.size[:2])) / 2
    reach = engine.plan.reach.get(item.key, 0.0) + max(engine.plan.reach.get(k, 0.0) for k in engine.grid.boxes)
    r0 = math.hypot(x1 - x0, y1 - y0) / 2 + reach + half + ROOT_GAP
    return _first(engine, item, spiral(engine, item, q, centre, r0, step, GROUND,
                                       r0 + _bound(engine, centre, item), prefer_x=True))


def _between_spots(engine, item, q):
    """A root that is the second end of a `between`: across from the first end along X, with
    the gap the in-between object needs, so it lands in the middle 70 % of the segment."""
    for edge in engine.graph.edges:
        if edge.relation != "between" or item.key not in edge.supporters:
            continue
        other = next((s for s in edge.supporters if s != item.key and s in engine.bodies), None)
        if other is None:
            continue
        a = engine.bodies[other]
        dep = engine.items[edge.dependent].geom
        lo, hi = engine.ctx.extents(item, q)
        half_a, half_b = float(a.hi[0] - a.lo[0]) / 2, float(hi[0] - lo[0]) / 2
        gap = max(dep.footprint() + 0.25, (0.2 * half_a - 0.8 * half_b) / 0.3 + 0.1)
        for sign in (1, -1):
            cx = (a.hi[0] + gap + half_b) if sign > 0 else (a.lo[0] - gap - half_b)
            yield engine.ctx.pose(item, q, float(cx), float(a.centre[1]), GROUND.z, GROUND, stack=True)
