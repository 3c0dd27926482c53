"""Relation `far_from` (stage: relation library): the dependent stands at least 3 m from the
supporter, box to box (docs/architecture.md §14: "a tent far from the lake")."""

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
    "far from",
    "far away from",
    "away from",
    "a long way from",
    "distant from",
    "at a distance from",
    "well away from",
    "far off from",
)
FAR = 3.0  # metres between the two boxes, at least
TRIES = 48


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """At the supporter's level, 3.2 to about 6 m from its box in a random direction (the viewer's
    left and right first: the scene stays in view), turned about like the scene plus jitter."""
    import math

    key = edge.supporters[0]
    sbox = ctx.body(key).box
    level = ctx.levels(key, item)[-1]  # far from it is not on the same table
    for i in range(TRIES):
        q = ctx.orient(item, ctx.jitter(rng))
        lo, hi = ctx.extents(item, q)
        hx, hy = float(hi[0] - lo[0]) / 2, float(hi[1] - lo[1]) / 2
        angle = (0.0 if i % 2 == 0 else math.pi) if i < 4 else rng.uniform(0.0, 2 * math.pi)
        gap = FAR + 0.2 + (0.0 if i < 2 else rng.uniform(0.0, 3.0))
        dx, dy = math.cos(angle), math.sin(angle)
        # from the box's edge in that direction, then the gap, then to the dependent's centre
        reach_x = (sbox.size(0) / 2 + gap + hx) if abs(dx) > 1e-9 else math.inf
        reach_y = (sbox.size(1) / 2 + gap + hy) if abs(dy) > 1e-9 else math.inf
        t = min(reach_x / abs(dx) if abs(dx) > 1e-9 else math.inf, reach_y / abs(dy) if abs(dy) > 1e-9 else math.inf)
        t = max(t, gap)
        x, y = sbox.c[0] + dx * t, sbox.c[1] + dy * t
        yield ctx.pose(item, q, x, y, level.z, level, stack=True)


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """At least 3 m from the supporter, box to box, on the ground plan."""
    return d.gap_xy(sups[0]) >= FAR - tol


RELATION = RelationSpec(
    name="far_from",
    phrases=PHRASES,
    arity=1,
    doc="the dependent stands at least 3 m from the supporter, box to box.",
    place=place,
    holds=holds,
    module=__name__,
)
