"""Relation `right_of` (stage: relation library): the dependent is on the viewer's right (+X) of the supporter."""

from avdt_compiler.relations import RelationSpec

PHRASES = (
    "right of",
    "to the right of",
    "on the right of",
    "on the right side of",
    "at the right side of",
    "to the right side of",
    "on the right-hand side of",
    "right to",
    "right from",
    "at the right of",
    "rightward of",
)


RELATION = RelationSpec(
    name="right_of",
    phrases=PHRASES,
    arity=1,
    side=(0, 1),  # no place/holds hooks: the standard side placement and predicate read this
    inverse="left_of",
    doc="the dependent is on the viewer's right (+X) of the supporter.",
    module=__name__,
)
