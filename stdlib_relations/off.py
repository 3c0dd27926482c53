"""Relation `off` (stage: relation library): the dependent is down from the supporter, not on it, close by on the level the supporter stands on (docs/architecture.md §14).

"The cat is off the sofa", "a towel fallen off the rail", "the lid is off the pot": not resting on
it (its centre is not over the supporter's top, or it is lower than that top) and close by, on the
level below the supporter's top: the floor by the sofa, the counter beside the pot. It is placed
as `beside` places, at the supporter's own level first.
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

PHRASES = ("off", "off of", "down off")


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """Close by, at the level the supporter stands on (then the one below): the spots of `beside`."""
    from avdt_compiler.layout.placing import side_place

    yield from side_place(ctx, item, edge, rng)  # it has no fixed side: beside's free sides, level by level


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """Out of the supporter in plan, within the side relations' reach of it, its bottom below the
    supporter's top (down from it, not on it)."""
    from avdt_compiler.layout.predicates import near_gap, outside_xy

    s = sups[0]
    return outside_xy(d, s, tol) and d.gap_xy(s) <= near_gap(d, s) + tol and d.lo[2] < s.hi[2] - 0.05 + tol


RELATION = RelationSpec(
    name="off",
    phrases=PHRASES,
    arity=1,
    doc="the dependent is down from the supporter: not on it, close by, its bottom below the supporter's top.",
    place=place,
    holds=holds,
    module=__name__,
)
