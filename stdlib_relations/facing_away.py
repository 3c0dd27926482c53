"""Relation `facing_away` (stage: relation library): the dependent stands near the supporter with its back turned to it (docs/architecture.md §14).

"A chair facing away from the window", "the dog faces away from the camera": the turn of `facing`
the other way round. It stands where `facing` would (before the supporter's front, a natural
distance away), turned so that its front points away from the supporter's centre; its turn is
explicit, so `in_front_of` / `behind` relations to it are read in its own frame.
"""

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
    "facing away from",
    "faces away from",
    "face away from",
    "faced away from",
    "turned away from",
    "turns away from",
    "turn away from",
    "looking away from",
    "looks away from",
    "look away from",
    "pointing away from",
    "points away from",
    "pointed away from",
    "with its back turned to",
    "with their backs turned to",
    "with his back turned to",
    "with her back turned to",
)
AWAY = 25.0  # degrees: its back points at the supporter's centre within this (the facing cone, reversed)


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """The spots `facing` proposes (before the supporter, a viewing distance away), turned round."""
    from avdt_compiler.layout.placing import facing_spots

    key = edge.supporters[0]
    for cand in facing_spots(ctx, item, key, rng):
        x, y = (float(v) for v in cand.centre_xy())
        q = ctx.orient(item, orient(ctx, item, edge, (x, y)))
        yield ctx.pose(item, q, x, y, float(cand.lo[2]), cand.support, stack=True, static=cand.static)


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """Not inside the supporter in plan, its front pointing away from the supporter's centre."""
    from avdt_compiler.layout.predicates import angle_between, outside_xy

    s = sups[0]
    if not outside_xy(d, s, tol):
        return False
    return d.front is None or angle_between(d.front, d.c, s.c) >= 180.0 - AWAY


def orient(ctx, item, edge, centre_xy) -> float:
    """The yaw that turns the back to the supporter's centre: `facing`'s yaw plus a half turn."""
    from avdt_compiler.layout.rotation import facing_yaw

    return (facing_yaw(centre_xy, ctx.box(edge.supporters[0]).c[:2]) + 180.0) % 360.0


RELATION = RelationSpec(
    name="facing_away",
    phrases=PHRASES,
    arity=1,
    orients=True,  # it turns its dependent: an explicit orientation (docs/architecture.md §14 frame rule)
    doc="the dependent stands near the supporter, its back turned to the supporter's centre (docs/architecture.md §14).",
    place=place,
    holds=holds,
    orient=orient,
    module=__name__,
)
