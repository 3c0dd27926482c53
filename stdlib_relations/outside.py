"""Relation `outside` (stage: relation library): the dependent stands out of the supporter, close by it, at its level (docs/architecture.md §14).

"The cat is outside the car", "a pizza out of the oven", "drivers waiting outside their taxis":
not in it (the dependent's box does not overlap the supporter's in plan) and not far from it
(within a few metres: `far_from` is the relation for far). It is placed as `beside` places: on a
free side, at the level the supporter stands on, turned to it.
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
    "outside",
    "outside of",
    "out of",
    "just outside",
    "right outside",
    "detached from",
    "separated from",
    "separate from",
)
NEAR = 3.0  # the predicate's largest gap (or the supporter's own size, if larger): further is far_from


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """Close by, out of it: the spots of `beside` (a free side, unused sides first, at the gap the
    distance heuristic gives), on the level the supporter stands on, then the one below it."""
    from avdt_compiler.layout.placing import side_place

    yield from side_place(ctx, item, edge, rng)  # it has no fixed side: beside's free sides, level by level


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """Out of the supporter in plan (the boxes do not overlap; they may touch) and within 3 m of
    it, box to box (or within its own size, for a big supporter such as a house)."""
    from avdt_compiler.layout.predicates import outside_xy

    s = sups[0]
    return outside_xy(d, s, tol) and d.gap_xy(s) <= max(NEAR, s.size(0), s.size(1)) + tol


RELATION = RelationSpec(
    name="outside",
    phrases=PHRASES,
    arity=1,
    doc="the dependent stands out of the supporter (no overlap in plan), close by it (within 3 m), at its level.",
    place=place,
    holds=holds,
    module=__name__,
)
