"""Stage layout: spots found by searching rather than by a relation — rings of growing radius,
and the nearest free spot when a relation finds no room (the engine then warns)."""

from __future__ import annotations

import math

import numpy as np

from .support import GROUND


def spiral(
    engine,
    item,
    q,
    centre,
    r0: float,
    step: float,
    support,
    r_max: float,
    prefer_x: bool = False,
    phase: float | None = None,
):
    """Candidates on rings of growing radius around `centre` at `support`'s level, nearest first,
    each ring walked from angle `phase` (random when None). With `prefer_x`, each ring is walked
    from ±X inwards (side by side, as the viewer sees it)."""
    make = engine.ctx.poser(item, q)
    if phase is None:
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


def first_free(engine, item, cands):
    for cand in cands:
        got = engine.checker.admit(item, cand)
        if got is not None:
            return got
    return None


def bound(engine, centre, item) -> float:
    """A radius beyond which nothing is placed: the spiral always ends with a free spot."""
    ext = engine.grid.extent()
    far = (
        0.0
        if ext is None
        else max(
            math.hypot(x - centre[0], y - centre[1]) for x in (ext[0][0], ext[1][0]) for y in (ext[0][1], ext[1][1])
        )
    )
    return far + 2 * float(np.hypot(*item.geom.size[:2])) + 1.0


def nearest_free(engine, item, anchor):
    """The free spot nearest `anchor`: on the levels a side-dependent of it could use (its
    table top), then on the ground, where a spot always exists."""
    ctx = engine.ctx
    step = max(0.03, 0.5 * item.geom.footprint())
    centre = anchor.centre[:2]
    for level in ctx.levels(anchor.key, item):
        if level.mode == "air":
            continue
        # Later overflow of the same anchor goes on along the same spiral: the spots before are
        # taken, and searching them again would make a pile of 1,000 apples quadratic.
        memo = ctx.memo.setdefault(("nearest", anchor.key, level.host), {})
        walk = memo.get(id(item.geom))
        if walk == "full":
            continue  # this table top had no room left for one of these: it has none now
        if walk is None:
            q = ctx.orient(item, ctx.jitter(engine.rng))
            r_max = float(np.hypot(*(level.hi2 - level.lo2))) if level.bounded else _floor_reach(engine, centre)
            walk = memo[id(item.geom)] = spiral(engine, item, q, centre, 0.0, step, level, r_max)
        got = first_free(engine, item, walk)
        if got is not None:
            return got
        memo[id(item.geom)] = "full"
    q = ctx.orient(item, ctx.jitter(engine.rng))
    return first_free(engine, item, spiral(engine, item, q, centre, 0.0, step, GROUND, bound(engine, centre, item) * 2))


def _floor_reach(engine, centre) -> float:
    """How far out a spot on the floor may be: anywhere outdoors, within the walls in a room
    (else a full room would be searched for ever)."""
    if engine.room is None or not engine.room_check:
        return 1e9
    return float(np.hypot(engine.room.W, engine.room.D)) + float(np.hypot(*centre))
