"""Relation `behind` (stage: relation library): the dependent is on the far side (+Y) of the supporter from the viewer."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "behind", "at the back of", "in back of", "on the back side of", "at the rear of", "in the rear of",
    "to the rear of", "on the far side of", "back of",
    "beyond",
)


def place(ctx, item, edge, rng):
    """On the supporter's fixed side, facing it: on the surface the supporter stands on when it
    fits there (a spoon beside a plate on the table), else one level down."""
    from avdt_compiler.layout.placing import side_spots

    for level in ctx.levels(edge.supporters[0], item):
        yield from side_spots(ctx, item, edge.supporters[0], 1, 1, rng, level)


def holds(d, sups, group=None, tol=0.02):
    """On that side, within reach, overlapping on the other axis, at the same level."""
    from avdt_compiler.layout.predicates import side

    return side(d, sups[0], 1, 1, tol)


RELATION = RelationSpec(
    name="behind",
    phrases=PHRASES,
    arity=1,
    support=False,
    doc="the dependent is on the far side (+Y) of the supporter from the viewer.",
    place=place,
    holds=holds,
    module=__name__,
)
