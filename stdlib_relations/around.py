"""Relation `around` (stage: relation library): the dependents stand evenly on a circle around the supporter."""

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
    "around",
    "round",
    "surrounding",
    "all around",
    "encircling",
    "surround",
    "surrounded by",
    "encircle",
    "encircled by",
)


def place(ctx: PlacementContext, item: Item, edge: Edge, rng: random.Random) -> Iterator[Candidate]:
    """Dependent i of n at angle phase + 2πi/n on one circle clear of the supporter, facing it."""
    from avdt_compiler.layout.placing import circle

    return circle(ctx, item, edge, rng)


def holds(d: Box, sups: Sequence[Box], group: Sequence[Box] | None = None, tol: float = 0.02) -> bool:
    """With the whole `group` of dependents: radii within 25 %, no angular gap over 1.6 × 360°/n,
    none over the supporter. For one candidate alone (group None): clear of the supporter."""
    from avdt_compiler.layout.predicates import around, outside_xy

    if group is None:
        return outside_xy(d, sups[0], tol)
    return around(list(group), sups[0], tol)


RELATION = RelationSpec(
    name="around",
    phrases=PHRASES,
    arity=1,
    groups=True,  # one circle of all the dependents round the supporter's first instance
    inverse="beside",  # the supporter, placed after one of them, stands beside it
    doc="the dependents stand evenly on a circle around the supporter.",
    place=place,
    holds=holds,
    module=__name__,
)
