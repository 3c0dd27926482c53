"""Relation `against` (stage: relation library): the dependent stands with its back to the supporter, touching it (docs/architecture.md §14)."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "against",
    "with its back against",
    "with its back to",
    "leaning against",
    "leans against",
    "leant against",
    "pushed against",
    "up against",
    "touching",
    "flush against",
    "right against",
    "lean against",
    "push against",
    "backed against",
    "back against",
    "lean on",
    "leaning on",
    "leant on",
    "propped against",
    "propped up against",
    "resting against",
)
TOUCH = 0.05  # the largest gap still read as touching
TRIES = 12  # per side and level


def place(ctx, item, edge, rng):
    """On a side of the supporter's box, the long sides first, touching it, its front turned away."""
    from avdt_compiler.layout.placing import against_spots

    key = edge.supporters[0]
    for level in ctx.levels(key, item):
        yield from against_spots(ctx, item, key, rng, level, TRIES)


def holds(d, sups, group=None, tol=0.02):
    """Touching one side of the supporter (gap at most 5 cm) and overlapping it along that side;
    the turn (its back to the supporter) is set by `orient`."""
    from avdt_compiler.layout.predicates import touching

    return touching(d, sups[0], TOUCH, tol)


def orient(ctx, item, edge, centre_xy):
    """Its front away from the supporter: the way from the side it touches."""
    from avdt_compiler.layout.placing import away_yaw

    return away_yaw(ctx.box(edge.supporters[0]), centre_xy)


RELATION = RelationSpec(
    name="against",
    phrases=PHRASES,
    arity=1,
    orients=True,  # it turns its dependent: an explicit orientation (docs/architecture.md §14 frame rule)
    doc="the dependent stands with its back to the supporter, touching it (docs/architecture.md §14).",
    place=place,
    holds=holds,
    orient=orient,
    wall_reading="back",  # its back to the wall, touching it (docs/architecture.md §13)
    module=__name__,
)
