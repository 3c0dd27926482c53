"""Relation `left_of` (stage: relation library): the dependent is on the viewer's left (-X) of the supporter."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "left of",
    "to the left of",
    "on the left of",
    "on the left side of",
    "at the left side of",
    "to the left side of",
    "on the left-hand side of",
    "left to",
    "left from",
    "at the left of",
    "leftward of",
)


RELATION = RelationSpec(
    name="left_of",
    phrases=PHRASES,
    arity=1,
    side=(0, -1),  # no place/holds hooks: the standard side placement and predicate read this
    inverse="right_of",
    doc="the dependent is on the viewer's left (-X) of the supporter.",
    module=__name__,
)
