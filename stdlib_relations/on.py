"""Relation `on` (stage: relation library): the dependent rests on the supporter's top."""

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
    "on",
    "on top of",
    "onto",
    "upon",
    "atop",
    "on the top of",
    "at the top of",
    "attached to",
    "connected to",
    "fixed to",
    "fastened to",
    # up what one climbs is on it ("a boy climbing up a ladder", "a cat climbs up the tree"); the
    # -ing form too, for a fragment's participle the small model tags as a noun
    "climb up",
    "climbs up",
    "climbing up",
    "climbed up",
)


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """Random spots on the supporter's holding surface (a table top, a chair seat, a carpet),
    the whole footprint inside it; turned like the supporter plus jitter."""
    from avdt_compiler.layout.placing import resting

    key = edge.supporters[0]
    yaw = ctx.yaw(key)
    # stack: a vase stands on the tablecloth or the napkin that already lies on the table top
    return resting(
        ctx,
        item,
        ctx.surface(key),
        rng,
        lambda r: ctx.orient(item, yaw + (ctx.jitter(r) if r else 0.0)),
        crowd=len(ctx.group(edge)),
        cursor="on",
        stack=True,
    )


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """Centre over the footprint; bottom at most 3 cm above the top and at least min(5 cm, h/2)
    above the supporter's bottom (docs/architecture.md §5)."""
    from avdt_compiler.layout.predicates import on

    return on(d, sups[0], tol)


RELATION = RelationSpec(
    name="on",
    phrases=PHRASES,
    arity=1,
    support="top",
    doc="the dependent rests on the supporter's top.",
    place=place,
    holds=holds,
    wall_reading="mount",  # on the wall, hanging from the ceiling (docs/architecture.md §13)
    module=__name__,
)
