"""Relation `beside` (stage: relation library): the dependent is on a random free side of the supporter (paper Table 2)."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "beside", "next to", "near", "by", "nearby", "close to", "alongside", "alongside of", "along",
    "adjacent to", "at the side of", "by the side of", "on the side of", "near to",
    "on either side of", "on each side of", "on both sides of", "to the side of",
)


def place(ctx, item, edge, rng):
    """A random side of the supporter, unused sides first (paper Table 2), on the supporter's
    own surface when it fits."""
    from avdt_compiler.layout.placing import side_spots, sides_in_order

    key = edge.supporters[0]
    for level in ctx.levels(key, item):
        for axis, sign in sides_in_order(ctx, item, key, rng):
            yield from side_spots(ctx, item, key, axis, sign, rng, level, tries=12)


def holds(d, sups, group=None, tol=0.02):
    """One of the four sides holds."""
    from avdt_compiler.layout.predicates import any_side

    return any_side(d, sups[0], tol)


RELATION = RelationSpec(
    name="beside",
    phrases=PHRASES,
    arity=1,
    support=False,
    doc="the dependent is on a random free side of the supporter (paper Table 2).",
    place=place,
    holds=holds,
    module=__name__,
)
