"""Relation `around` (stage: relation library): the dependents stand evenly on a circle around the supporter."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "around", "round", "surrounding", "all around", "encircling",
    "surround", "surrounded by", "encircle", "encircled by",
)


def place(ctx, item, edge, rng):
    """Dependent i of n at angle phase + 2πi/n on one circle clear of the supporter, facing it."""
    from avdt_compiler.layout.placing import circle

    return circle(ctx, item, edge, rng)


def holds(d, sups, group=None, tol=0.02):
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
    support=False,
    doc="the dependents stand evenly on a circle around the supporter.",
    place=place,
    holds=holds,
    module=__name__,
)
