"""Relation `under` (stage: relation library): the dependent stands below the supporter; the supporter is lifted if needed."""

from __future__ import annotations

from typing import TYPE_CHECKING

from avdt_compiler.relations import RelationSpec

if TYPE_CHECKING:  # hints only: a relation module imports nothing heavy at load time
    import random
    from collections.abc import Iterator, Sequence

    from avdt_compiler.layout.boxes import Box
    from avdt_compiler.layout.context import Candidate, Item
    from avdt_compiler.relations import PlacementContext
    from avdt_compiler.resolve.graph import Edge

PHRASES = (
    "under",
    "underneath",
    "below",
    "beneath",
    "underneath of",
    "at the bottom of",
    "down from",
)


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """Spots under the supporter, at the level it stands on, clear of its legs or trunk; when the
    dependent is taller than the room there, the supporter (and what rests on it) is lifted."""
    from avdt_compiler.layout.support import GROUND, under_spots

    key = edge.supporters[0]
    if ctx.room is not None and ctx.on_wall(key):  # under the window: on the floor by its wall
        yield from ctx.below_on_wall(item, key)
        return
    s = ctx.body(key)
    q = ctx.orient(item, ctx.yaw(key) + ctx.jitter(rng))
    lo, hi = ctx.extents(item, q, s.rot)
    level = s.support or GROUND
    raised = float(s.lo[2]) - level.z  # an earlier lift already made this much room
    spots = under_spots(s, (hi[:2] - lo[:2]) / 2, float(hi[2] - lo[2]))
    need = max(0.0, spots[0][1] - raised)
    if need > 0:
        ctx.lift(key, need, rests=bool(item.kind.flat))
        s = ctx.body(key)
    for xy, lift in spots:
        if lift - raised > need + 1e-6:
            break
        w = s.rot[:2, :2] @ xy + s.pos[:2]
        yield ctx.pose(item, q, float(w[0]), float(w[1]), level.z, level, pieces_of=(key,), stack=True)
    box = s.box
    for _ in range(24):
        q = ctx.orient(item, ctx.yaw(key) + ctx.jitter(rng))
        x = rng.uniform(box.lo[0], box.hi[0])
        y = rng.uniform(box.lo[1], box.hi[1])
        yield ctx.pose(item, q, x, y, level.z, level, pieces_of=(key,), stack=True)


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """Centre under the footprint; top not above the supporter's top (under a window or a picture
    on a wall, layout.room_place reads it along the wall instead)."""
    from avdt_compiler.layout.predicates import under

    return under(d, sups[0], tol)


RELATION = RelationSpec(
    name="under",
    phrases=PHRASES,
    arity=1,
    support="below",
    doc="the dependent stands below the supporter; the supporter is lifted if needed.",
    place=place,
    holds=holds,
    wall_reading="below",  # "a desk under the window": on the floor below it, along its wall (docs/architecture.md §13)
    module=__name__,
)
