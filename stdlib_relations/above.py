"""Relation `above` (stage: relation library): the dependent hangs in the air above the supporter's centre."""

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
    "above",
    "over",
    "overhead of",
    "high above",
)


CLEARANCE = 0.5  # a pendant lamp hangs about half a metre over a table; never less than 5 cm


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """In the air over the supporter's centre (then elsewhere over its footprint, then higher),
    no contact; static, it hangs there."""
    key = edge.supporters[0]
    box = ctx.box(key)
    yaw = ctx.yaw(key)
    for level in range(6):
        for i in range(12):
            q = ctx.orient(item, yaw + ctx.jitter(rng))
            lo, hi = ctx.extents(item, q)
            gap = max(0.08, min(CLEARANCE, 0.5 * float(hi[2] - lo[2])) if level == 0 else CLEARANCE) + 0.2 * level
            fx, fy = (0.0, 0.0) if i == 0 else (rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4))
            x = box.c[0] + fx * box.size(0)
            y = box.c[1] + fy * box.size(1)
            yield ctx.pose(item, q, x, y, box.hi[2] + gap, None, static=True)


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """Bottom at least 5 cm over the supporter's top; centre over its footprint."""
    from avdt_compiler.layout.predicates import above

    return above(d, sups[0], tol)


RELATION = RelationSpec(
    name="above",
    phrases=PHRASES,
    arity=1,
    support="hanging",
    doc="the dependent hangs in the air above the supporter's centre.",
    place=place,
    holds=holds,
    module=__name__,
)
